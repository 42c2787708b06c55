"""Twistless rods (section 4 of the paper): the ansatz phi = j pi/2, derived from the System.

Writing the twist vector as ``(k sin phi, k cos phi, tau + phi')`` (paper's
(2.2), derived here from the Frenet frame), a constant twist angle
``phi = j pi/2`` makes ``k1 k2 = 0``, so ``k3 = tau`` is constant.  The
branches are

* ``"binormal"``: ``phi = 0 (mod pi)``, i.e. ``k = (0, k, tau)``;
* ``"normal"``: ``phi = pi/2 (mod pi)``, i.e. ``k = (k, 0, tau)``.

On each branch the static System (:func:`kovrod.models.kirchhoff.static_system`) is
solved for the forces ``g1, g2`` (from the moment balance) and ``g3`` (one
integration: ``T`` is the value of ``g3`` where ``k = 0``); of the two force
equations left, one is the curvature equation ``k'' = lam k - k^3/2`` and the
other a compatibility condition whose factors, after removing ``tau`` and
``k'`` (non-planar, non-constant solutions), are a condition on ``(a, b)``.
Nothing of the paper's section 4 is typed in.

Symbols: ``k, dk, ddk`` are the Frenet curvature and its arc-length
derivatives, ``tau`` the torsion (= ``k3``), ``T`` the integration constant of
``g3``, ``E`` the energy of the Duffing oscillator.

>>> branch_conditions(StaticRod())
{'binormal': -2*a + b, 'normal': b - 2}
>>> branch_conditions(StaticRod("1/2", 1))
{'binormal': 0, 'normal': -1}
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from collections.abc import Callable
from functools import cache

from typing import TYPE_CHECKING

import sympy as sp

from kovrod.algebra.jacobi import CN, DN, SN, JacobiRing, chain_rate, fraction_variables, m, omega, replace_squares
from kovrod.core.parse import expression
from kovrod.core.checks import Check, Numeric, mpmath_evaluator, identity_check
from kovrod.models.kirchhoff import static_system
from kovrod.core.params import Exact, derived_once, exact
from kovrod.core.errors import InputError, InternalError, NumericalError
from kovrod.core.poly import (Fraction, Poly, affine_solution, factor, fraction,
                         from_fraction, generator_order, substitute)
from kovrod.core.errors import NotRational
from kovrod.core.symbols import G, K, a, b, g1, g2, g3, k3
from kovrod.core.system import System, canonical_form, gradient
from kovrod.models.static import StaticRod, straight_only

if TYPE_CHECKING:
    import mpmath


# Curvature, its derivatives, torsion, twist angle (the same symbols as kovrod.paper.claims's claims).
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


#: sin(phi), cos(phi) as the symbols ``sine``, ``cosine`` (for flint, and the witnesses' unit circle), and back.
_SINE, _COSINE = sp.symbols("sine cosine")
_TRIG = {sp.sin(phi): _SINE, sp.cos(phi): _COSINE}
_UNTRIG = {_SINE: sp.sin(phi), _COSINE: sp.cos(phi)}


def _reduce_trig(expr: sp.Expr) -> sp.Expr:
    """Canonical form of a polynomial in sin(phi), cos(phi) modulo sin^2 + cos^2 = 1: on flint, sin^2
    replaced by 1 - cos^2 (:func:`replace_squares`), expanded."""
    poly = expr.xreplace(_TRIG)
    symbols = generator_order(poly.free_symbols | {_SINE, _COSINE})
    variables = fraction_variables(symbols)
    one = variables[_SINE].den
    square = Fraction(one - variables[_COSINE].num**2, one)
    remainder = replace_squares(substitute(poly, variables, one), {symbols.index(_SINE): square})
    return remainder.expr(symbols).xreplace(_UNTRIG)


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
    # Entry by entry: sp.diff of a Matrix goes through sympy's array derivatives (slower, more imports).
    rate = directors.applyfunc(lambda entry: sp.diff(entry, phi)) * dphi + directors * frenet
    w = rate * directors.T
    return tuple(_reduce_trig(x) for x in (w[1, 2], w[2, 0], w[0, 1]))


@derived_once
@straight_only
def twist_equation(model: StaticRod) -> sp.Expr:
    """The k3 equation of the rod's System in terms of the twist angle (paper's (4.2)), as ``lhs = 0``.

    ``dk3`` is ``k3'``; the equation is ``b (k3' - f_k3) = 0`` on the twist vector (2.2).

    >>> twist_equation(StaticRod())
    a*k**2*sin(phi)*cos(phi) + b*dk3 - k**2*sin(phi)*cos(phi)
    """
    vector = dict(zip(K, twist_vector()))
    rhs = model.system.field[k3].xreplace(vector)
    # canonical with sin(phi), cos(phi) as symbols: on flint (the same expression sympy's expand gives).
    return canonical_form((model.b * (dk3 - rhs)).xreplace(_TRIG)).xreplace(_UNTRIG)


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


@cache
def reduction(j: int) -> Reduction:
    """Derive the twistless reduction for ``phi = j pi/2`` from the symbolic System.

    >>> r = reduction(0)
    >>> r.forces
    (-a*dk, -a*k*tau + b*k*tau, T - a*k**2/2)
    >>> r.condition
    -2*a + b
    """
    if not isinstance(j, int) or j not in range(4):
        raise InputError(f"j must be 0, 1, 2 or 3 (phi = j pi/2), got {j!r}")
    field = static_system().field
    angle = j * sp.pi / 2
    shape = (sp.sin(angle), sp.cos(angle))  # exact 0, +-1
    ansatz = (shape[0] * k, shape[1] * k, tau)
    rates = (shape[0] * dk, shape[1] * dk, sp.Integer(0))
    # On flint, in sympy's generator order (the canonical forms are those of kovrod.core.system.canonical).
    symbols = generator_order(set().union(*(f.free_symbols for f in field.values())) - set(K) | {k, dk, ddk, tau, T})
    variables = fraction_variables(symbols)
    one, index = variables[k].den, {x: symbols.index(x) for x in (k, dk, ddk, g1, g2, g3)}
    on = {x: substitute(v, variables, one) for x, v in zip(K, ansatz)}
    known = {**variables, **on}
    # Moment balance: k_i' = f_i(k, g) on the ansatz, linear in g1, g2.
    moment = [substitute(field[x], known, one) - substitute(r, variables, one) for x, r in zip(K, rates)]
    solution = affine_solution([e.num for e in moment if e.num.degrees()[index[g1]] or e.num.degrees()[index[g2]]],
                               [index[g1], index[g2]])
    if solution is None:
        raise InternalError(f"the moment balance on branch j = {j} does not fix g1, g2")
    g12 = dict(zip((g1, g2), solution))
    k3_rate = substitute(field[k3], known, one).expr(symbols)
    # Axial force: g3' = f_g3 is a total derivative p(k) k'; integrate once.
    axial = substitute(field[g3], {**known, **g12}, one)
    density = Fraction(axial.num.derivative(index[dk]), axial.den)
    if (axial.num != density.num * variables[dk].num or axial.den.degrees()[index[dk]]
            or any(density.num.degrees()[index[x]] for x in (dk, g3))):
        raise InternalError(f"g3' = {axial.expr(symbols)} is not of the form p(k) k' on branch j = {j}")
    g3_value = sp.Poly(density.expr(symbols), k).integrate().as_expr() + T
    forces = (g12[g1].expr(symbols), g12[g2].expr(symbols), g3_value)
    state = {**on, g1: g12[g1], g2: g12[g2], g3: substitute(g3_value, variables, one)}
    on_state = {**variables, **state}

    def residual(x: sp.Symbol, curvature: Fraction) -> Fraction:
        """d/ds of the force minus its field, with k' = dk and dk' = ``curvature``."""
        return chain_rate(state[x], {index[k]: variables[dk], index[dk]: curvature}) - substitute(field[x], on_state, one)

    residuals = {x: residual(x, variables[ddk]) for x in (g1, g2)}
    with_ddk = [x for x, r in residuals.items() if r.num.degrees()[index[ddk]]]
    top = residuals[with_ddk[0]]
    if top.num.degrees()[index[ddk]] != 1 or top.den.degrees()[index[ddk]]:
        raise InternalError(f"the force equation {top.expr(symbols)} is not linear in k''")
    slope = top.num.derivative(index[ddk])
    rule = Fraction(slope * variables[ddk].num - top.num, slope)
    curvature = rule.expr(symbols)
    compatibility = [residual(x, rule) for x in residuals if x != with_ddk[0]][0]
    compatibility = compatibility.expr(symbols)
    # sympy's factors of the numerator, in sympy's order (that of the factors of together's product).
    numerator, _ = sp.fraction(sp.together(compatibility))
    _, pairs = sp.factor_list(numerator)
    factors = tuple(f for f, _ in pairs)
    # Non-planar (tau != 0) and non-constant (k' != 0): drop those factors; the rest must be in a, b.
    kept = [f for f in factors if f.free_symbols - {tau, dk}]
    for f in kept:
        if f.free_symbols - {a, b}:
            raise InternalError(f"compatibility factor {f} on branch j = {j} is not a condition on (a, b)")
    condition = sp.Mul(*kept)
    if condition.free_symbols:
        leading = sp.Poly(condition, b, a).LC()
        condition = sp.expand(condition / leading) if leading.is_number else condition
    branch = "binormal" if j % 2 == 0 else "normal"
    return Reduction(branch, j, ansatz, forces, curvature, compatibility, factors, condition, k3_rate)


@straight_only
def branch_conditions(model: StaticRod) -> dict[str, sp.Expr]:
    """Branch name -> the derived compatibility condition on the rod's ``(a, b)`` (zero on the branch).

    The model's ``a``, ``b`` may be numbers or symbolic expressions (e.g. the effective
    stiffnesses of travelling waves); the symbolic derivation is done once and
    the parameters are substituted with ``xreplace``.

    >>> from kovrod.core.symbols import c
    >>> branch_conditions(StaticRod(b=(b - (a + 1) * c**2) / (1 - c**2)))["binormal"]
    (-a*c**2 + 2*a - b + c**2)/(c**2 - 1)
    """
    values = {a: model.a, b: model.b}
    out = {}
    for name, j in BRANCHES.items():
        out[name] = canonical_form(reduction(j).condition.xreplace(values))
    return out


# ---------------------------------------------------------------- on a branch

#: The arc length and the exponential variable z = exp(mu s) of the closed forms.
s = sp.Symbol("s", real=True)
mu = sp.Symbol("mu", positive=True)
_z = sp.Symbol("z", positive=True)


def _index(branch: str) -> int:
    if branch not in BRANCHES:
        raise InputError(f"branch must be one of {', '.join(BRANCHES)}, got {branch!r}")
    return BRANCHES[branch]


@derived_once
@straight_only
def branch_point(model: StaticRod, branch: str) -> StaticRod | None:
    """The rod on the branch: ``model`` if the condition vanishes, else the condition solved for a symbolic ratio.

    Returns None when ``model`` lies on no point of the branch.

    >>> branch_point(StaticRod(), "binormal"), branch_point(StaticRod(1), "normal"), branch_point(StaticRod(1, 1), "normal")
    (StaticRod(a=a, b=2*a), StaticRod(a=1, b=2), None)
    """
    a_, b_ = model.stiffness
    condition = canonical_form(reduction(_index(branch)).condition.xreplace({a: a_, b: b_}))
    if condition == 0:
        return model
    for unknown in (x for x in (b_, a_) if isinstance(x, sp.Symbol)):
        poly = sp.Poly(sp.fraction(condition)[0], unknown)
        if poly.degree() == 1:
            value = canonical_form(-poly.coeff_monomial(1) / poly.coeff_monomial(unknown))
            if value.is_number and value <= 0:
                return None
            return StaticRod(a_, value) if unknown == b_ else StaticRod(value, b_)
    return None


def _on_branch(model: StaticRod, branch: str) -> StaticRod:
    """The rod on the branch (:func:`branch_point`), or a clear InputError."""
    point = branch_point(model, branch)
    if point is None:
        raise InputError(f"(a, b) = ({model.a}, {model.b}) is not on the {branch} branch "
                         f"(its condition {reduction(_index(branch)).condition} = 0 fails)")
    return point


@derived_once
@straight_only
def curvature_equation(model: StaticRod, branch: str) -> sp.Expr:
    """The right-hand side of ``k''`` on the branch (paper's (4.5) and its ``b = 2`` analogue).

    >>> curvature_equation(StaticRod(), "binormal")
    (2*T*k - a*k**3 - 2*a*k*tau**2)/(2*a)
    >>> curvature_equation(StaticRod(), "normal")
    T*k - k**3/2 - k*tau**2
    """
    rod = _on_branch(model, branch)
    return canonical_form(reduction(_index(branch)).curvature.xreplace({a: rod.a, b: rod.b}))


@straight_only
def duffing_system(model: StaticRod, branch: str) -> System:
    """The curvature equation as a first-order System in ``(k, dk)``.

    >>> duffing_system(StaticRod(), "normal").variables
    (k, dk)
    """
    rhs = curvature_equation(model, branch)
    parameters = tuple(sorted(rhs.free_symbols - {k}, key=str))
    return System((k, dk), (dk, rhs), parameters, name=f"Duffing oscillator, {branch} branch")


@derived_once
@straight_only
def energy(model: StaticRod, branch: str) -> sp.Expr:
    """The first integral ``k'^2/2 - V``, ``V' = k''``, of the curvature equation.

    >>> energy(StaticRod(), "normal")
    -T*k**2/2 + dk**2/2 + k**4/8 + k**2*tau**2/2
    """
    powers, denominator, symbols = _powers_of_k(curvature_equation(model, branch))
    potential = sp.Add(*(from_fraction(p, denominator * (d + 1), symbols) * k**(d + 1) for d, p in powers.items()))
    return sp.expand(dk**2 / 2 - potential)


@derived_once
@straight_only
def lift(model: StaticRod, branch: str) -> dict[sp.Symbol, sp.Expr]:
    """The six variables ``(k1, k2, k3, g1, g2, g3)`` on the branch, in ``k, dk, tau, T``.

    >>> lift(StaticRod(1, 2), "normal")[g1]
    k*tau
    """
    rod = _on_branch(model, branch)
    r = reduction(_index(branch))
    return {x: canonical_form(v.xreplace({a: rod.a, b: rod.b})) for x, v in zip(K + G, r.ansatz + r.forces)}


def _reduced_lift(model: StaticRod, branch: str) -> dict[sp.Symbol, sp.Expr]:
    """The lift with the model's (a, b), whether or not on the branch (for negative controls)."""
    r = reduction(_index(branch))
    return {x: v.xreplace({a: model.a, b: model.b}) for x, v in zip(K + G, r.ansatz + r.forces)}


@straight_only
def lift_check(model: StaticRod, branch: str) -> Check:
    """Decide that every twistless state solves the System when ``k`` follows the curvature equation.

    Along ``(k, dk)' = (dk, F)`` with ``F`` derived at ``(a, b)`` before imposing
    the condition, the residuals ``d/ds lift - f(lift)`` vanish identically
    exactly on the branch; off it the compatibility residual is left.

    >>> lift_check(StaticRod("1/2", 1), "binormal").status, lift_check(StaticRod(1, 1), "binormal").status
    ('proved', 'refuted')
    """
    a_, b_ = model.stiffness
    r = reduction(_index(branch))
    curvature = r.curvature.xreplace({a: a_, b: b_})
    field = model.system.field
    state = _reduced_lift(model, branch)
    slopes = {x: gradient(state[x], (k, dk)) for x in K + G}
    residuals = [slopes[x][0] * dk + slopes[x][1] * curvature - field[x].xreplace(state) for x in K + G]
    return identity_check("solution", [branch, "static"],
                          f"the {branch} twistless lift with k'' = {curvature} solves the System at (a, b) = ({a_}, {b_})",
                          residuals)


# ---------------------------------------------------------------- closed forms

FAMILIES = {"cn": CN, "dn": DN}
_LAM = sp.Symbol("lam", real=True)


@derived_once
@straight_only
def duffing_coefficients(model: StaticRod, branch: str) -> tuple[sp.Expr, sp.Expr]:
    """``(lam, beta)`` with ``k'' = lam k + beta k^3`` on the branch (raises if of another form).

    >>> duffing_coefficients(StaticRod("1/2", 1), "binormal")
    (2*T - tau**2, -1/2)
    """
    rhs = curvature_equation(model, branch)
    powers, denominator, symbols = _powers_of_k(rhs)
    if set(powers) - {1, 3}:
        raise InternalError(f"k'' = {rhs} is not of Duffing form lam k + beta k^3")
    zero = denominator * 0
    return tuple(from_fraction(powers.get(d, zero), denominator, symbols) for d in (1, 3))


def _powers_of_k(expr: sp.Expr) -> tuple[dict[int, Poly], Poly, tuple[sp.Symbol, ...]]:
    """A rational function polynomial in ``k``, on flint: degree in ``k`` -> the numerator's coefficient
    (free of ``k``), the denominator, and the context's symbols (:func:`kovrod.core.poly.fraction`)."""
    found = fraction(expr)
    symbols = None if found is None else found[2]
    if found is None or k not in symbols or found[1].degrees()[symbols.index(k)]:
        raise InternalError(f"{expr} is not a polynomial in k over rational functions")
    numerator, denominator, _ = found
    i = symbols.index(k)
    groups: dict[int, dict[tuple[int, ...], object]] = {}
    for exps, coeff in numerator.terms():
        rest = [int(e) for e in exps]
        degree, rest[i] = rest[i], 0
        groups.setdefault(degree, {})[tuple(rest)] = coeff
    ctx = numerator.context()
    return {d: ctx.from_dict(terms) for d, terms in groups.items()}, denominator, symbols


@straight_only
def eigenvalue(model: StaticRod, branch: str) -> sp.Expr:
    """``lam``, the coefficient of ``k`` in ``k''``, in the integration constants.

    >>> eigenvalue(StaticRod("1/2", 1), "binormal")
    2*T - tau**2
    """
    return duffing_coefficients(model, branch)[0]


def periodic_family(kind: str, beta: sp.Expr) -> dict[str, sp.Expr]:
    """The elliptic solutions ``k = A X(omega s | m)`` (``X`` = cn or dn) of ``k'' = lam k + beta k^3``.

    Derived by the ansatz: the residual, reduced modulo the Jacobi relations, is
    ``A X (c1 + c3 X^2)``; ``c3 = 0`` fixes ``A^2`` and ``c1 = 0`` fixes ``lam``.
    ``E`` is the energy ``k'^2/2 - lam k^2/2 - beta k^4/4`` (at ``s = 0``: ``X = 1``, ``k' = 0``).

    >>> periodic_family("cn", sp.Rational(-1, 2))
    {'A': 2*sqrt(m)*omega, 'lam': omega**2*(2*m - 1), 'E': -2*m*omega**4*(m - 1)}
    >>> periodic_family("dn", sp.Rational(-1, 2))["lam"]
    -omega**2*(m - 2)
    """
    if kind not in FAMILIES:
        raise InputError(f"kind must be one of {', '.join(FAMILIES)}, got {kind!r}")
    return dict(_periodic_family(kind, expression(beta)))


@cache
def _periodic_family(kind: str, beta: sp.Expr) -> tuple[tuple[str, sp.Expr], ...]:
    amplitude = sp.Symbol("A", positive=True)
    function = FAMILIES[kind]
    curve = amplitude * function
    ring = JacobiRing.over([curve, _LAM, beta], m)
    residual = ring.rate(ring.rate(ring.of(curve))) - ring.of(_LAM * curve + beta * curve**3)
    form = ring.normal_form(residual, function)
    # The residual is A X (c1 + c3 X^2): group its terms by the degrees of X, A and lam.
    x, big_a, small_l = (ring.symbols.index(v) for v in (function, amplitude, _LAM))
    others = [ring.symbols.index(v) for v in (SN, CN, DN) if v != function]
    pieces: dict[tuple[int, int, int], dict[tuple[int, ...], object]] = {}
    for exps, coeff in form.num.terms():
        rest = [int(e) for e in exps]
        if any(rest[i] for i in others):
            raise InternalError(f"the {kind} ansatz leaves the residual {ring.expr(form)}")
        key = (rest[x], rest[big_a], rest[small_l])
        rest[x] = rest[big_a] = rest[small_l] = 0
        pieces.setdefault(key, {})[tuple(rest)] = coeff
    ctx = form.num.context()
    cubic = {(d_a, d_l): ctx.from_dict(terms) for (d_x, d_a, d_l), terms in pieces.items() if d_x == 3}
    linear = {(d_a, d_l): ctx.from_dict(terms) for (d_x, d_a, d_l), terms in pieces.items() if d_x == 1}
    if ({d_x for d_x, _, _ in pieces} - {1, 3} or set(cubic) - {(1, 0), (3, 0)} or (3, 0) not in cubic
            or set(linear) - {(1, 0), (1, 1)} or (1, 1) not in linear):
        raise InternalError(f"the {kind} ansatz leaves the residual {ring.expr(form)}, not A X (c1 + c3 X^2) "
                              "with c3 = p A^2 + q and c1 linear in lam")
    zero = ctx.constant(0)
    a_square = ring.expr(Fraction(-cubic.get((1, 0), zero), cubic[(3, 0)]))
    value = factor(sp.sqrt(factor(a_square)))
    lam = factor(ring.expr(Fraction(-linear.get((1, 0), zero), linear[(1, 1)])))
    energy_at_0 = factor(-lam * value**2 / 2 - beta * value**4 / 4)
    return (("A", value), ("lam", lam), ("E", energy_at_0))


@derived_once
@straight_only
def homoclinic(model: StaticRod, branch: str) -> sp.Expr:
    """The homoclinic orbit ``k(s)`` on the branch (paper's (4.6)), for ``lam > 0``.

    The ``m -> 1`` limit of the cn family (``cn(u | 1) = sech u``): ``lam = omega^2``,
    ``A = 2 omega``; proved by substitution in :func:`homoclinic_check`.

    >>> homoclinic(StaticRod("1/2", 1), "binormal")
    2*sqrt(2*T - tau**2)*sech(s*sqrt(2*T - tau**2))
    """
    lam, beta = duffing_coefficients(model, branch)
    family = dict(_periodic_family("cn", beta))
    rate = _solve_rate(family["lam"].xreplace({m: 1}), lam)
    return family["A"].xreplace({m: 1, omega: rate}) * sp.sech(rate * s)


def _solve_rate(lam_of_omega: sp.Expr, lam: sp.Expr) -> sp.Expr:
    """``omega > 0`` from ``lam(omega) = lam`` where ``lam(omega) = c omega^2``."""
    coefficient = canonical_form(lam_of_omega / omega**2)
    if coefficient.has(omega):
        raise InternalError(f"lam(omega) = {lam_of_omega} is not c omega^2")
    return sp.sqrt(canonical_form(lam / coefficient))


def _exponential_form(expr: sp.Expr, rate: sp.Expr) -> sp.Expr:
    """Rewrite sech, tanh, exp of ``q rate s`` through ``z = exp(rate s)``: a rational function of z.

    Only these functions are rewritten (``rewrite(exp)`` would also turn powers into exponentials).
    """
    def power(arg: sp.Expr) -> sp.Expr:
        q = canonical_form(arg / (rate * s))
        if not q.is_Rational:
            raise InternalError(f"{arg} is not a rational multiple of {rate} s")
        return _z**q

    rewrite = {sp.sech: lambda x: 2 / (power(x) + 1 / power(x)),
               sp.tanh: lambda x: (power(x) - 1 / power(x)) / (power(x) + 1 / power(x)), sp.exp: power}
    # One substitution of every such function, as replace() would rebuild the tree (an argument holding one
    # of them is no rational multiple of rate*s and is refused either way).
    out = expr.xreplace({f: rewrite[f.func](f.args[0]) for f in expr.atoms(*rewrite)})
    if out.has(s):
        raise InternalError(f"{expr} is not rational in exp({rate} s)")
    return out


def _unevaluated(expr: sp.Expr, images: dict[sp.Basic, sp.Expr]) -> sp.Expr:
    """``expr`` with the symbols in ``images`` replaced, its sums, products and powers rebuilt unevaluated."""
    def walk(node: sp.Basic) -> sp.Basic:
        if node in images:
            return images[node]
        if not node.args:
            return node
        args = [walk(arg) for arg in node.args]
        return node.func(*args, evaluate=False) if node.is_Add or node.is_Mul or node.is_Pow else node.func(*args)

    return walk(expr)


def _difference(left: sp.Expr, right: sp.Expr) -> sp.Expr:
    """``left - right``, unevaluated."""
    return sp.Add(left, sp.Mul(-1, right, evaluate=False), evaluate=False)


def _exponential_rates(curve: sp.Expr, rate: sp.Expr) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """``k, k', k''`` of ``k = curve(s)`` through ``z = exp(rate s)`` (:func:`_exponential_form`), where
    ``d/ds = rate z d/dz``: on flint (:func:`chain_rate`) for a rational function of z, else by sympy's diff."""
    value = _exponential_form(curve, rate)
    symbols = generator_order(value.free_symbols | rate.free_symbols | {_z})
    try:
        f = Fraction.of(value, symbols)
    except NotRational:
        first = rate * _z * sp.diff(value, _z)
        return value, first, rate * _z * sp.diff(first, _z)
    chain = {symbols.index(_z): substitute(rate * _z, fraction_variables(symbols), f.den.context().constant(1))}
    first = chain_rate(f, chain)
    return value, first.expr(symbols), chain_rate(first, chain).expr(symbols)


def _homoclinic_in_mu(model: StaticRod, branch: str) -> tuple[sp.Expr, dict[sp.Symbol, sp.Expr]]:
    """k(s) with sqrt(lam) renamed mu, and T eliminated through lam = mu^2."""
    lam = eigenvalue(model, branch)
    t_value = _tension(model, branch, mu**2)
    curve = homoclinic(model, branch).xreplace({T: t_value})
    return curve.xreplace({sp.sqrt(canonical_form(lam.xreplace({T: t_value}))): mu}), {T: t_value}


@straight_only
def homoclinic_check(model: StaticRod, branch: str, curve: sp.Expr | None = None) -> Check:
    """Prove by substitution that the homoclinic (or ``curve``) solves the six-variable System.

    ``sech`` is rewritten through ``exp``; with ``z = exp(mu s)`` (``mu = sqrt(lam)``, ``d/ds = mu z d/dz``
    for k' and k'', the chain rule in ``(k, k')`` for the lift)
    the residuals of the lift ``d/ds x - f(x)``, of the curvature equation and of
    the integrals ``I(x(s)) - I(tau, T, E = 0)`` (H, |g|^2, m.g) are rational
    functions of ``z, mu, tau, a`` decided in canonical form.
    ``curve`` replaces the derived ``k(s)`` (a function of ``mu s``), for controls.

    >>> homoclinic_check(StaticRod(), "normal").status
    'proved'
    """
    rod = _on_branch(model, branch)
    derived, elimination = _homoclinic_in_mu(rod, branch)
    curve = derived if curve is None else curve
    rates = _exponential_rates(curve, mu)
    along = {**elimination, k: rates[0], dk: rates[1]}
    lifted = lift(rod, branch)
    # The residuals as unevaluated trees of the inputs (sympy's evaluation would query the signs of the positive
    # z and mu at every product): d/ds of the lift by the chain rule in (k, k'), minus the field on the lift.
    state = {x: _unevaluated(v, along) for x, v in lifted.items()}
    field = rod.system.field
    slopes = {x: [_unevaluated(g, along) for g in gradient(v, (k, dk))] for x, v in lifted.items()}
    residuals = [_difference(sp.Add(sp.Mul(slopes[x][0], rates[1], evaluate=False),
                                    sp.Mul(slopes[x][1], rates[2], evaluate=False), evaluate=False),
                             _unevaluated(field[x], state)) for x in K + G]
    curvature = _unevaluated(curvature_equation(rod, branch), {**elimination, k: rates[0]})
    residuals.append(_difference(rates[2], curvature))
    values = integral_values(rod, branch)
    functions = {"H": rod.hamiltonian, **rod.casimirs}
    residuals += [_difference(_unevaluated(functions[n], state), _unevaluated(values[n], {**elimination, E: 0}))
                  for n in functions]
    return identity_check("solution", [branch, "homoclinic"],
                          f"k = {curve} (mu = sqrt(lam)) lifted to (k, g) solves the System and k'' = lam k - k^3/2; "
                          "H, |g|^2, m.g take their values at E = 0", residuals)


@derived_once
@straight_only
def integral_values(model: StaticRod, branch: str) -> dict[str, sp.Expr]:
    """The values of ``H``, ``|g|^2``, ``m.g`` on the branch, as functions of ``tau, T, E``.

    ``I(lift)`` is reduced modulo ``energy - E`` (division by a quadratic in ``k'``);
    the remainder must be free of ``k`` and ``k'`` (else InternalError).

    >>> integral_values(StaticRod(), "normal")
    {'H': T + tau**2, '|g|^2': 2*E + T**2, 'm.g': 2*T*tau}
    """
    rod = _on_branch(model, branch)
    state = lift(rod, branch)
    functions = {"H": rod.hamiltonian, **rod.casimirs}
    # energy - E = k'^2/2 - (V + E) is monic in k' up to 1/2: the remainder replaces k'^2 by 2 (V + E)
    # (on flint; then canonical: the coefficients may be rational in a, b).
    square = 2 * (dk**2 / 2 - energy(rod, branch) + E)
    free = set().union(square.free_symbols, *(v.free_symbols for v in [*state.values(), *functions.values()]))
    symbols = generator_order((free | {dk}) - set(K + G))
    variables = fraction_variables(symbols)
    one, slope = variables[dk].den, symbols.index(dk)
    lifted = {x: substitute(v, variables, one) for x, v in state.items()}
    image = substitute(square, variables, one)
    if image.num.degrees()[slope] or image.den.degrees()[slope]:
        raise InternalError(f"2 (V + E) = {square} involves k' on the {branch} branch")
    out = {}
    for name, function in functions.items():
        value = replace_squares(substitute(function, {**variables, **lifted}, one), {slope: image}).expr(symbols)
        if value.has(k, dk):
            raise InternalError(f"{name} is not a function of the constants on the {branch} branch: {value}")
        out[name] = factor(value) if value.free_symbols else value
    return out


@cache
def _tension(model: StaticRod, branch: str, lam: sp.Expr) -> sp.Expr:
    """``T`` such that the branch's ``lam(tau, T)`` equals ``lam``."""
    eigen = eigenvalue(model, branch)
    found = fraction(eigen - lam)
    if found is None or T not in found[2]:
        raise InternalError(f"lam = {eigen} is not a rational function linear in T")
    numerator, denominator, symbols = found
    i = symbols.index(T)
    if numerator.degrees()[i] != 1 or denominator.degrees()[i]:
        raise InternalError(f"lam = {eigen} is not linear in T")
    slope = numerator.derivative(i)
    return from_fraction(slope * numerator.context().gens()[i] - numerator, slope, symbols)


@straight_only
def periodic_check(model: StaticRod, branch: str, kind: str, *, sample: tuple[Exact, Exact, Exact] = ("3/4", "4/5", "1/3"), dps: int = 50,
                   digits: int = 30, points: tuple[Exact, ...] = ("3/10", "17/10", "41/10"),
                   sample_a: Exact = "3/5") -> Check:
    """The elliptic family lifted to (k, g) solves the System and carries the derived integral values.

    Symbolic verdict: with ``k = A X(omega s | m)`` the residuals (System, and
    ``I(state) - I(tau, T, E)`` for H, |g|^2, m.g) reduce to zero modulo the
    Jacobi relations (``m = n^2`` keeps ``A`` polynomial).  Numeric witness:
    mpmath's ``ellipfun`` at ``dps`` digits at ``points`` for ``sample = (omega, m, tau)``
    (and ``a = sample_a`` if ``a`` is symbolic), agreeing when the relative
    residual is below ``10**-digits``.

    >>> periodic_check(StaticRod(1, 2), "normal", "dn").status
    'proved'
    """
    import mpmath

    rod = _on_branch(model, branch)
    a_, b_ = rod.stiffness
    family = periodic_family(kind, duffing_coefficients(rod, branch)[1])
    n = sp.Symbol("n", positive=True)
    root = {m: n**2}
    # On flint: k = A X (m = n^2 keeps A polynomial), k' its rate, T and E the family's, then the lift.
    constants = {T: _tension(rod, branch, family["lam"]).xreplace(root), E: family["E"].xreplace(root)}
    curve = (family["A"] * FAMILIES[kind]).xreplace(root)
    state = lift(rod, branch)
    values = integral_values(rod, branch)
    field = rod.system.field
    functions = {"H": rod.hamiltonian, **rod.casimirs}
    inputs = [curve, *constants.values(), *state.values(), *values.values(), *field.values(), *functions.values()]
    ring = JacobiRing.over(inputs, n**2, {k, dk, T, E, m, *K, *G})
    known = {x: ring.of(v) for x, v in constants.items()}
    k_value = ring.of(curve)
    lifted = {x: ring.of(v, {**known, k: k_value, dk: ring.rate(k_value)}) for x, v in state.items()}
    residuals = [ring.rate(lifted[x]) - ring.of(field[x], lifted) for x in K + G]
    residuals += [ring.of(functions[name], lifted) - ring.of(values[name], known) for name in functions]
    forms = [ring.normal_form(r, FAMILIES[kind]) for r in residuals]
    proved = all(not f.num for f in forms)

    numbers = dict(zip((omega, m, tau), (exact(x) for x in sample)))
    free_a = {a: exact(sample_a)} if a_.free_symbols else {}
    numbers[a] = a_.xreplace(free_a)
    numbers[b] = b_.xreplace(free_a)
    worst = _periodic_residual(branch, kind, numbers, [exact(x) for x in points], dps)
    numeric = Numeric(dps, len(points), mpmath.nstr(worst, 3), (worst < mpmath.mpf(10) ** -digits) == proved,
                      quantity="max relative residual (System and integrals), mpmath ellipfun")
    detail = ("every residual is zero modulo sn^2 + cn^2 = 1, dn^2 + m sn^2 = 1" if proved
              else f"non-zero normal form {ring.expr(next(f for f in forms if f.num))}")
    return Check("solution", [branch, kind], f"k = {family['A']} {kind}(omega s | m), lam = {family['lam']}, "
                 f"E = {family['E']}, lifted to (k, g), solves the System with H, |g|^2, m.g as derived",
                 "proved" if proved else "refuted", "symbolic", detail, numeric=numeric,
                 # A non-zero normal form is a non-zero function of s (sn, cn, dn satisfy no other relation);
                 # the sample point, where mpmath evaluates the residual, is the witness of a refutation.
                 witness=None if proved else {**{str(x): str(v) for x, v in numbers.items()},
                                              "s": ", ".join(str(x) for x in points)},
                 extra={"sample": {str(x): str(v) for x, v in numbers.items()}})


def _central_differences(f: Callable[[mpmath.mpf], mpmath.mpf], x: mpmath.mpf,
                         wide: int) -> tuple[mpmath.mpf, mpmath.mpf, mpmath.mpf]:
    """``(f(x), f'(x), f''(x))`` from the three values ``f(x - h), f(x), f(x + h)`` at ``wide`` bits.

    ``h = 2**-(prec + 20)`` at the current precision ``prec``, and ``wide = 3 (prec + 20)``: the second
    difference loses ``2 (prec + 20)`` bits, the truncation errors are ``O(h^2)`` (mpmath.diff's choice of
    step and precision for ``n = 2``, with its three values shared by the three orders).
    """
    import mpmath

    h = mpmath.ldexp(1, -(mpmath.mp.prec + 20))
    with mpmath.workprec(wide):
        below, at, above = (f(x + i * h) for i in (-1, 0, 1))
        first, second = (above - below) / (2 * h), (above - 2 * at + below) / h**2
    return +at, +first, +second


def _periodic_residual(branch: str, kind: str, numbers: dict[sp.Symbol, sp.Rational], points: list[sp.Rational],
                       dps: int, function: str | None = None):
    """Max relative residual of the lifted elliptic solution at exact parameter values, with mpmath.

    ``k', k''`` are central differences of mpmath's ``ellipfun`` values (:func:`_central_differences`), not the
    Jacobi rates the symbolic proof uses.  ``function`` evaluates another Jacobi function than ``kind`` with the
    same constants (a control).
    """
    import mpmath

    rod = StaticRod(numbers[a], numbers[b])
    beta = duffing_coefficients(rod, branch)[1]
    family = {name: v.xreplace(numbers) for name, v in periodic_family(kind, beta).items()}
    constants = {tau: numbers[tau], T: _tension(rod, branch, family["lam"]).xreplace(numbers), E: family["E"]}
    state = [v.xreplace(constants) for v in lift(rod, branch).values()]
    rates = [list(gradient(v, (k, dk))) for v in state]
    functions = [rod.hamiltonian, *rod.casimirs.values()]
    values = [v.xreplace(constants) for v in integral_values(rod, branch).values()]
    field = rod.system.rhs
    with mpmath.workdps(dps + 10):
        # Straight-line mpmath programs (kovrod.core.checks): (state, its gradient) of (k, k'); (flow, integrals) of the state.
        _, lifted = mpmath_evaluator([state, [g for pair in rates for g in pair]], [k, dk])
        _, balance = mpmath_evaluator([list(field), [f - v for f, v in zip(functions, values)]], K + G)
        amplitude, rate, modulus = (mpmath.mpmathify(sp.N(x, dps + 10)) for x in (family["A"], numbers[omega], numbers[m]))
        wide = 3 * (mpmath.mp.prec + 20)  # the central differences' working precision (see _central_differences)
        with mpmath.workprec(wide + 10):
            nome = mpmath.qfrom(m=modulus)  # ellipfun(m=...) would compute it on every call

        def curvature(u):
            return amplitude * mpmath.ellipfun(function or kind, rate * u, q=nome)

        worst = mpmath.mpf(0)
        for point in points:
            kv, dkv, ddkv = _central_differences(curvature, mpmath.mpf(point.p) / point.q, wide)
            x, slopes = lifted([kv, dkv])
            scale = max([mpmath.mpf(1)] + [abs(v) for v in x])
            left = [slopes[2 * i] * dkv + slopes[2 * i + 1] * ddkv for i in range(len(x))]
            flow, integrals = balance(x)
            worst = max([worst] + [abs(l - r) / scale for l, r in zip(left, flow)]
                        + [abs(r) / scale**2 for r in integrals])
    return worst


# ---------------------------------------------------------------- numerical witnesses


@dataclass(frozen=True)
class HomoclinicOrbit:
    """A homoclinic twistless rod at exact parameters: the System, its state at the peak, the closed form."""

    branch: str
    system: System
    initial: tuple[sp.Rational, ...]
    closed_form: tuple[sp.Expr, ...]
    rate: sp.Rational

    def exact_state(self, arc_lengths, dps: int):
        """The closed-form state at ``arc_lengths`` as mpmath numbers (``dps`` digits)."""
        import mpmath

        with mpmath.workdps(dps):
            function = sp.lambdify([s], list(self.closed_form), modules="mpmath", docstring_limit=0)
            return [function(mpmath.mpf(x.p) / x.q if isinstance(x, sp.Rational) else mpmath.mpmathify(x))
                    for x in arc_lengths]


@straight_only
def homoclinic_orbit(model: StaticRod = StaticRod("1/2", 1), branch: str = "binormal", lam: Exact = 1,
                     torsion: Exact = "1/2") -> HomoclinicOrbit:
    """The homoclinic rod with ``lam = mu^2`` (``mu`` rational) and torsion ``tau`` for the rod ``model`` at an exact point.

    >>> orbit = homoclinic_orbit()
    >>> orbit.initial
    (0, 2, 1/2, 0, 1/2, -3/8)
    """
    if not model.exact_point:
        raise InputError("a numerical orbit needs exact numbers for a and b")
    rod = _on_branch(model, branch)
    lam_value, tau_value = exact(lam), exact(torsion)
    rate = sp.sqrt(lam_value)
    if lam_value <= 0 or not rate.is_Rational:
        raise InputError(f"lam must be the square of a positive rational, got {lam_value}")
    constants = {tau: tau_value, T: _tension(rod, branch, lam_value).xreplace({tau: tau_value})}
    curve = homoclinic(rod, branch).xreplace(constants)
    state = lift(rod, branch)
    along = {k: curve, dk: sp.diff(curve, s)}
    closed = tuple(v.xreplace(constants).xreplace(along) for v in state.values())
    initial = tuple(canonical_form(v.xreplace({s: 0})) for v in closed)
    return HomoclinicOrbit(branch, rod.system, initial, closed, rate)


def _relative_errors(orbit: HomoclinicOrbit, solution, dps: int):
    """Per output arc length: (max state error / max |state|, relative error of the curvature)."""
    import mpmath

    component = 1 if orbit.branch == "binormal" else 0
    exact_states = orbit.exact_state(solution.s, dps)
    out = []
    with mpmath.workdps(dps):
        for numeric, exact_x in zip(solution.x, exact_states):
            numeric = [mpmath.mpf(v) for v in numeric]
            scale = max(abs(v) for v in exact_x)
            state_error = max(abs(u - v) for u, v in zip(numeric, exact_x)) / scale
            out.append((state_error, abs(numeric[component] - exact_x[component]) / abs(exact_x[component])))
    return out


def witness(dps: int = 40, s_end: Exact = 10, samples: int = 101, **orbit) -> dict[str, object]:
    """Integrate the six-variable System at ``dps`` digits from the homoclinic peak; compare with the closed form.

    Returns the digits of agreement (``-log10`` of the worst relative error of
    the state and of the curvature) over ``[0, s_end]``, with the integrator's report.
    """
    import mpmath

    from kovrod.numeric import integrate

    path = homoclinic_orbit(**orbit)
    end = exact(s_end)
    grid = [end * i / (samples - 1) for i in range(samples)]
    solution = integrate(path.system, list(path.initial), end, s_eval=grid, dps=dps)
    errors = _relative_errors(path, solution, dps)
    worst_state = max(e[0] for e in errors)
    worst_k = max(e[1] for e in errors)
    digits = [float(-mpmath.log10(x)) if x > 0 else float(dps) for x in (worst_state, worst_k)]
    return {"dps": dps, "s_end": str(end), "digits_state": digits[0], "digits_curvature": digits[1],
            "steps": solution.steps, "method": solution.method, "local_error": str(solution.local_error)}


def departure(dps: int | None = None, *, threshold: float = 1e-3, tol: float | None = None, step: Exact = "1/10",
              **orbit) -> float:
    """The arc length where the numerical homoclinic's relative curvature error first exceeds ``threshold``.

    The orbit lies on the unstable manifold of the straight rod: an error
    ``delta`` grows like ``delta e^(mu s)`` while ``k ~ 4 mu e^(-mu s)``, so the
    departure is near ``(D ln 10 + ln(4 mu threshold)) / (2 mu)`` for ``D`` digits
    (:func:`departure_prediction`).  ``dps=None`` integrates in double precision.
    Log-linear interpolation between output points of spacing ``step``.
    """
    import numpy as np

    from kovrod.numeric import integrate

    path = homoclinic_orbit(**orbit)
    digits = 16 if dps is None else dps
    span = departure_prediction(digits + 4, float(path.rate), threshold) + 2
    spacing = exact(step)
    count = int(span / spacing) + 1
    if dps is None:
        grid = np.arange(count) * float(spacing)
        solution = integrate(path.system, np.array([float(v) for v in path.initial]), float(grid[-1]), s_eval=grid, tol=tol)
        dps_eval = 30
    else:
        grid = [spacing * i for i in range(count)]
        solution = integrate(path.system, list(path.initial), grid[-1], s_eval=grid, dps=dps, tol=tol)
        dps_eval = dps + 10
    errors = [float(e[1]) for e in _relative_errors(path, solution, dps_eval)]
    for i, e in enumerate(errors):
        if e > threshold:
            if i == 0:
                return 0.0
            before, after = math.log(max(errors[i - 1], 1e-300)), math.log(e)
            fraction = (math.log(threshold) - before) / (after - before)
            return float(grid[i - 1]) + fraction * float(spacing)
    raise NumericalError(f"the relative error stayed below {threshold} up to s = {float(grid[-1])}", reached=float(grid[-1]))


def departure_prediction(digits: float, rate: float, threshold: float = 1e-3) -> float:
    """``(digits ln 10 + ln(4 mu threshold)) / (2 mu)``: where an error ``10**-digits`` reaches ``threshold``.

    >>> round(departure_prediction(16, 1.0), 2)
    15.66
    """
    return (digits * math.log(10) + math.log(4 * rate * threshold)) / (2 * rate)


# ---------------------------------------------------------------- counting constants


@straight_only
def constants_check(model: StaticRod, branch: str, sample_a: Exact = "3/5", at: dict[sp.Symbol, Exact] | None = None) -> Check:
    """Count the free constants of the branch's solutions, by exact ranks at a rational point.

    The lift ``(k, k', tau, T) -> (k1, ..., g3)`` has rank 4, so the twistless
    solutions fill a 4-dimensional invariant set: a three-parameter family of orbits
    ``(tau, T, E)`` plus the shift ``s0`` along each.  The map
    ``(tau, T, E) -> (H, |g|^2, m.g)`` has rank 3: the three constants are the
    values of the three classical integrals.  ``at`` overrides coordinates of
    the rational point ``k = 3/2, k' = 1/3, tau = 1/2, T = 2, E = 1/5``.

    >>> constants_check(StaticRod(), "binormal").status
    'proved'
    """
    rod = _on_branch(model, branch)
    point = {a: exact(sample_a)} if rod.a.free_symbols else {}
    point.update({k: sp.Rational(3, 2), dk: sp.Rational(1, 3), tau: sp.Rational(1, 2), T: sp.Integer(2), E: sp.Rational(1, 5)})
    point.update({x: exact(v) for x, v in (at or {}).items()})
    from kovrod.analysis.integrals import jacobian_at, rank

    jacobians = [jacobian_at(list(lift(rod, branch).values()), point, (k, dk, tau, T)),
                 jacobian_at(list(integral_values(rod, branch).values()), point, (tau, T, E))]
    if any(j is None for j in jacobians):
        raise InternalError(f"the lift or the integral values are not rational functions fixed by {point}")
    lift_rank, value_rank = map(rank, jacobians)
    # Full ranks at one point prove the generic ranks; a drop at one point decides nothing.
    status = "proved" if (lift_rank, value_rank) == (4, 3) else "undecided"
    return Check("count", [branch], "the twistless solutions form a three-parameter family of orbits (tau, T, E) plus the "
                 "shift s0, and (tau, T, E) are equivalent to the values of H, |g|^2, m.g",
                 status, "symbolic", f"rank of the lift map {lift_rank} (of 4), of the integral values {value_rank} (of 3)",
                 witness={str(x): str(v) for x, v in sorted(point.items(), key=lambda kv: kv[0].name)},
                 extra={"free_constants": ["tau", "T", "E"], "shift": "s0"})


# ---------------------------------------------------------------- the CLI target

_PHI_TEXT = {"binormal": "0 (mod pi)", "normal": "pi/2 (mod pi)"}


# ---------------------------------------------------------------- audit

#: How the paper's section-4 integration constants map onto the derivation's.
RENAMING = "C1 = tau (the constant torsion k3), a*C2 = T (g3 where k = 0); paper's C1, C2 of section 4, not (3.3)"


__all__ = ["BRANCHES", "CONSTANTS", "E", "FAMILIES", "HomoclinicOrbit", "RENAMING", "Reduction", "T",
           "branch_conditions", "branch_point", "constants_check", "curvature_equation", "departure",
           "departure_prediction", "duffing_coefficients", "duffing_system", "eigenvalue", "energy", "homoclinic",
           "homoclinic_check", "homoclinic_orbit", "integral_values", "lift", "lift_check", "periodic_check",
           "periodic_family", "reduction", "twist_equation", "twist_vector", "witness"]
