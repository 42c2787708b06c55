"""Twistless rods (section 4 of the paper): the ansatz phi = j pi/2, derived from the System.

Writing the twist vector as ``(k sin phi, k cos phi, tau + phi')`` (paper's
(2.2), derived here from the Frenet frame), a constant twist angle
``phi = j pi/2`` makes ``k1 k2 = 0``, so ``k3 = tau`` is constant.  The
branches are

* ``"binormal"``: ``phi = 0 (mod pi)``, i.e. ``k = (0, k, tau)``;
* ``"normal"``: ``phi = pi/2 (mod pi)``, i.e. ``k = (k, 0, tau)``.

On each branch the static System (:func:`kovrod.kirchhoff.static_system`) is
solved for the forces ``g1, g2`` (from the moment balance) and ``g3`` (one
integration: ``T`` is the value of ``g3`` where ``k = 0``); of the two force
equations left, one is the curvature equation ``k'' = lam k - k^3/2`` and the
other a compatibility condition whose factors, after removing ``tau`` and
``k'`` (non-planar, non-constant solutions), are a condition on ``(a, b)``.
Nothing of the paper's section 4 is typed in.

Symbols: ``k, dk, ddk`` are the Frenet curvature and its arc-length
derivatives, ``tau`` the torsion (= ``k3``), ``T`` the integration constant of
``g3``, ``E`` the energy of the Duffing oscillator.

>>> branch_conditions()
{'binormal': -2*a + b, 'normal': b - 2}
>>> branch_conditions("1/2", 1)
{'binormal': 0, 'normal': -1}
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import sympy as sp

from kovrod.kirchhoff import static_system
from kovrod.params import Exact, Param, stiffness
from kovrod.symbols import G, K, a, b, g1, g2, g3, k1, k2, k3
from kovrod.system import System, canonical

# Curvature, its derivatives, torsion, twist angle (the same symbols as kovrod.paper's claims).
k, dk, ddk = sp.symbols("k dk ddk", real=True)
phi, dphi, tau = sp.symbols("phi dphi tau", real=True)
dk3 = sp.Symbol("dk3", real=True)
#: ``T``: the value of ``g3`` where ``k = 0`` (on a homoclinic, the axial force of the straight ends).
T = sp.Symbol("T", real=True)
#: ``E``: the energy of the Duffing oscillator, ``k'^2/2 - lam k^2/2 + k^4/8``.
E = sp.Symbol("E", real=True)

#: Branch name -> j in phi = j pi/2 (j and j + 2 give the same branch, see :func:`reduction`).
BRANCHES: dict[str, int] = {"binormal": 0, "normal": 1}

#: What the constants of the reduced problem mean.
CONSTANTS: dict[str, str] = {
    "tau": "torsion = twist density k3, a first integral on the branch",
    "T": "g3 where k = 0: the integration constant of the axial force (the end tension of a homoclinic)",
    "E": "energy of the Duffing oscillator, k'^2/2 - lam*k^2/2 + k^4/8 (0 on the homoclinic)",
    "s0": "shift of arc length (the flow is autonomous)",
}


def _reduce_trig(expr: sp.Expr) -> sp.Expr:
    """Canonical form of a polynomial in sin(phi), cos(phi) modulo sin^2 + cos^2 = 1."""
    sine, cosine = sp.symbols("sine cosine")
    poly = sp.expand(expr).xreplace({sp.sin(phi): sine, sp.cos(phi): cosine})
    remainder = sp.rem(poly, sine**2 + cosine**2 - 1, sine)
    return sp.expand(remainder).xreplace({sine: sp.sin(phi), cosine: sp.cos(phi)})


@cache
def twist_vector() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The body components of the twist vector in terms of curvature, torsion and twist angle.

    The Frenet frame ``(t, N, B)`` turns by ``F' = A F`` (curvature ``k``, torsion
    ``tau``); the directors are ``d1 = cos(phi) N + sin(phi) B``, ``d2 = d3 x d1``,
    ``d3 = t`` (``phi`` measured from ``N`` towards ``B``).  Then ``D' = W D`` with
    ``W = (P' + P A) P^T`` and ``W_ij = eps_ijl k_l`` (paper's (2.2)).

    >>> twist_vector()
    (k*sin(phi), k*cos(phi), dphi + tau)
    """
    frenet = sp.Matrix([[0, k, 0], [-k, 0, tau], [0, -tau, 0]])
    c, s_ = sp.cos(phi), sp.sin(phi)
    directors = sp.Matrix([[0, c, s_], [0, -s_, c], [1, 0, 0]])  # rows d1, d2, d3 in (t, N, B)
    rate = sp.diff(directors, phi) * dphi + directors * frenet
    w = rate * directors.T
    return tuple(_reduce_trig(x) for x in (w[1, 2], w[2, 0], w[0, 1]))


def twist_equation(a_value: Exact | sp.Expr | None = None, b_value: Exact | sp.Expr | None = None) -> sp.Expr:
    """The k3 equation of the System in terms of the twist angle (paper's (4.2)), as ``lhs = 0``.

    ``dk3`` is ``k3'``; the equation is ``b (k3' - f_k3) = 0`` on the twist vector (2.2).

    >>> twist_equation()
    a*k**2*sin(phi)*cos(phi) + b*dk3 - k**2*sin(phi)*cos(phi)
    """
    a_, b_ = stiffness(a_value, b_value)
    vector = dict(zip(K, twist_vector()))
    rhs = static_system(a_, b_).field[k3].xreplace(vector)
    return canonical(b_ * (dk3 - rhs))


@dataclass(frozen=True)
class Reduction:
    """The System restricted to one twistless branch (symbolic ``a``, ``b``).

    ``forces`` are ``(g1, g2, g3)`` in ``k, dk, tau, T``; ``curvature`` is the
    right-hand side of ``k''`` (in ``k, tau, T, a, b``); ``compatibility`` the
    remaining force equation (``= 0``), ``factors`` its factors and
    ``condition`` the product of those that involve only ``a`` and ``b``.
    """

    branch: str
    j: int
    ansatz: tuple[sp.Expr, sp.Expr, sp.Expr]
    forces: tuple[sp.Expr, sp.Expr, sp.Expr]
    curvature: sp.Expr
    compatibility: sp.Expr
    factors: tuple[sp.Expr, ...]
    condition: sp.Expr
    k3_rate: sp.Expr

    @property
    def phi(self) -> sp.Expr:
        """The twist angle ``j pi/2``."""
        return self.j * sp.pi / 2


def _total_derivative(expr: sp.Expr) -> sp.Expr:
    """d/ds of an expression in ``k, dk`` (``tau``, ``T`` constant)."""
    return sp.diff(expr, k) * dk + sp.diff(expr, dk) * ddk


@cache
def reduction(j: int) -> Reduction:
    """Derive the twistless reduction for ``phi = j pi/2`` from the symbolic System.

    >>> r = reduction(0)
    >>> r.forces
    (-a*dk, -a*k*tau + b*k*tau, T - a*k**2/2)
    >>> r.condition
    -2*a + b
    """
    if j not in range(4):
        raise ValueError(f"j must be 0, 1, 2 or 3 (phi = j pi/2), got {j!r}")
    field = static_system().field
    angle = j * sp.pi / 2
    shape = (sp.sin(angle), sp.cos(angle))  # exact 0, +-1
    ansatz = (shape[0] * k, shape[1] * k, tau)
    rates = (shape[0] * dk, shape[1] * dk, sp.Integer(0))
    on = dict(zip(K, ansatz))
    # Moment balance: k_i' = f_i(k, g) on the ansatz, linear in g1, g2.
    moment = [canonical(field[x].xreplace(on) - r) for x, r in zip(K, rates)]
    (solution,) = sp.linsolve([e for e in moment if e.has(g1, g2)], [g1, g2])
    g12 = dict(zip((g1, g2), (canonical(x) for x in solution)))
    k3_rate = canonical(field[k3].xreplace(on))
    # Axial force: g3' = f_g3 is a total derivative p(k) k'; integrate once.
    axial = canonical(field[g3].xreplace(on).xreplace(g12))
    density = sp.diff(axial, dk)
    if canonical(axial - density * dk) != 0 or density.has(dk, g3):
        raise ArithmeticError(f"g3' = {axial} is not of the form p(k) k' on branch j = {j}")
    g3_value = sp.Poly(density, k).integrate().as_expr() + T
    forces = (g12[g1], g12[g2], g3_value)
    state = {**on, g1: forces[0], g2: forces[1], g3: forces[2]}
    residuals = [canonical(_total_derivative(state[x]) - field[x].xreplace(state)) for x in (g1, g2)]
    with_ddk = [r for r in residuals if r.has(ddk)]
    slope = sp.diff(with_ddk[0], ddk)
    if slope.has(ddk):
        raise ArithmeticError(f"the force equation {with_ddk[0]} is not linear in k''")
    curvature = canonical(-with_ddk[0].xreplace({ddk: 0}) / slope)
    compatibility = canonical(sp.Add(*[r for r in residuals if r is not with_ddk[0]]).xreplace({ddk: curvature}))
    numerator, _ = sp.fraction(sp.together(compatibility))
    _, pairs = sp.factor_list(numerator)
    factors = tuple(f for f, _ in pairs)
    # Non-planar (tau != 0) and non-constant (k' != 0): drop those factors; the rest must be in a, b.
    kept = [f for f in factors if f.free_symbols - {tau, dk}]
    for f in kept:
        if f.free_symbols - {a, b}:
            raise ArithmeticError(f"compatibility factor {f} on branch j = {j} is not a condition on (a, b)")
    condition = sp.Mul(*kept)
    if condition.free_symbols:
        leading = sp.Poly(condition, b, a).LC()
        condition = sp.expand(condition / leading) if leading.is_number else condition
    branch = "binormal" if j % 2 == 0 else "normal"
    return Reduction(branch, j, ansatz, forces, curvature, compatibility, factors, condition, k3_rate)


def branch_conditions(a_value: Exact | sp.Expr | None = None, b_value: Exact | sp.Expr | None = None) -> dict[str, sp.Expr]:
    """Branch name -> the derived compatibility condition on ``(a, b)`` (zero on the branch).

    ``a``, ``b`` may be numbers or symbolic expressions (e.g. the effective
    stiffnesses of travelling waves); the symbolic derivation is done once and
    the parameters are substituted with ``xreplace``.

    >>> from kovrod.symbols import c
    >>> branch_conditions(None, (b - (a + 1) * c**2) / (1 - c**2))["binormal"]
    (-a*c**2 + 2*a - b + c**2)/(c**2 - 1)
    """
    a_, b_ = stiffness(a_value, b_value)
    values = {a: a_, b: b_}
    out = {}
    for name, j in BRANCHES.items():
        out[name] = canonical(reduction(j).condition.xreplace(values))
    return out


__all__ = [
    "BRANCHES",
    "CONSTANTS",
    "E",
    "Reduction",
    "T",
    "branch_conditions",
    "reduction",
    "twist_equation",
    "twist_vector",
]
