"""The dynamic Kirchhoff rod (paper's (2.1), (2.8)): fields of arc length ``s`` and time ``t``.

Every vector is written in the moving director frame.  Two rotation rates act
on it: the twist vector ``k`` along ``s`` (``d_i' = k x d_i``) and the spin
vector ``w`` along ``t`` (``d_i_t = w x d_i``).  The transport theorem
(:func:`kovrod.core.frame.transport`) turns a derivative of a space vector into
derivatives of its body components; partial derivatives of the components are
plain symbols (``k1_t`` is dk1/dt, ``w1_s`` is dw1/ds; ``dk1``, ``dg1`` from
:mod:`kovrod.core.symbols` are the s-derivatives of ``k1`` and ``g1``).

Everything the dynamic equations need is derived here, nothing is typed in:

* the inertia of a cross-section and its bending stiffness, from the second
  moments of area (:func:`section_laws`): with ``a = J11/J22`` the angular
  momentum density is ``w1 d1 + a w2 d2 + (1 + a) w3 d3`` and the right-hand
  side of (2.8b) is ``a d1 x d1_tt + d2 x d2_tt``;
* the compatibility of ``k`` and ``w`` (mixed derivatives of the frame):
  ``k_t - w_s = k x w`` in body components (``k_t - w' = w x k`` for the
  space vectors), :func:`frame_compatibility`;
* the compatibility of the velocity ``v = R_t`` with ``R' = d3``.

>>> frame_compatibility().T   # k_t - w_s - k x w
Matrix([[k1_t - k2*w3 + k3*w2 - w1_s, k1*w3 + k2_t - k3*w1 - w2_s, -k1*w2 + k2*w1 + k3_t - w3_s]])
>>> inertia_matrix(a)
Matrix([
[1, 0,     0],
[0, a,     0],
[0, 0, a + 1]])
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import cache
from typing import Literal

import mpmath
import sympy as sp

from kovrod.core.errors import InternalError
from kovrod.core.checks import Check, identity_check
from kovrod.core.frame import E1, E2, E3, cross, transport, vec
from kovrod.models.kirchhoff import stiffness_matrix
from kovrod.core.params import Param, reads_numbers
from kovrod.core.poly import Poly, affine_solution, coefficients, expanded, factor, fraction, fraction_in, ring, to_flint
from kovrod.core.symbols import DG, DK, G, K, a, b
from kovrod.core.system import gradient

Direction = Literal["s", "t"]

# The spin vector w (d_i_t = w x d_i) and the velocity v = R_t, in body components.
W = sp.symbols("w1 w2 w3", real=True)
V = sp.symbols("v1 v2 v3", real=True)
# Partial derivatives of the components, as plain symbols.
K_T = sp.symbols("k1_t k2_t k3_t", real=True)
W_S = sp.symbols("w1_s w2_s w3_s", real=True)
W_T = sp.symbols("w1_t w2_t w3_t", real=True)
V_S = sp.symbols("v1_s v2_s v3_s", real=True)
V_T = sp.symbols("v1_t v2_t v3_t", real=True)

# Which symbol is the s- or t-derivative of which component (the g_t are never needed).
RATES: dict[Direction, dict[sp.Symbol, sp.Symbol]] = {
    "s": dict(zip(K + G + W + V, DK + DG + W_S + V_S)),
    "t": dict(zip(K + W + V, K_T + W_T + V_T)),
}
ROTATION: dict[Direction, tuple[sp.Symbol, ...]] = {"s": K, "t": W}

# Cross-section coordinates and second moments of area (principal, centroidal axes).
x1, x2 = sp.symbols("x1 x2", real=True)
J11, J22 = sp.symbols("J11 J22", positive=True)


def derivative(v: sp.Matrix, direction: Direction) -> sp.Matrix:
    """Body components of the s- or t-derivative of the space vector with body components ``v``.

    The components are differentiated by the chain rule through :data:`RATES`,
    the frame's rotation (``k`` along s, ``w`` along t) is added by the
    transport theorem.

    >>> derivative(E3, "t").T
    Matrix([[w2, -w1, 0]])
    """
    return transport(v, vec([chain_rule(x, direction) for x in v]), vec(ROTATION[direction]))


def chain_rule(x: sp.Expr, direction: Direction) -> sp.Expr:
    """The s- or t-derivative of a scalar function of the components, by the chain rule through :data:`RATES`.

    >>> chain_rule(K[0] * W[1], "s")
    dk1*w2 + k1*w2_s
    """
    rates = RATES[direction]
    present = tuple(symbol for symbol in rates if symbol in x.free_symbols)
    # The partial derivatives sp.diff gives (the same trees), on flint for an expanded polynomial.
    return sp.Add(*(d * rates[symbol] for symbol, d in zip(present, gradient(x, present))))


def linear_solution(equations: Sequence[sp.Expr], unknowns: Sequence[sp.Symbol]) -> tuple[sp.Expr, ...]:
    """The unique solution of ``equations`` (``= 0``), affine in ``unknowns``, for generic values of the
    other symbols (as ``sympy.linsolve``), in canonical form (:func:`kovrod.core.system.canonical`).

    Solved on flint (:func:`kovrod.core.poly.affine_solution`, the numerators of the equations over their
    common denominators).  Raises ``InternalError`` when the equations are not rational in plain
    symbols, not affine in ``unknowns``, or do not fix them.

    >>> x, y, p = sp.symbols("x y p")
    >>> linear_solution([p * x - y, x + y - 1], [x, y])
    (1/(p + 1), p/(p + 1))
    """
    found = fraction(sp.Add(*equations, *unknowns, evaluate=False))
    solution = None
    if found is not None:
        symbols = found[2]
        solution = affine_solution([fraction_in(e, symbols)[0] for e in equations], [symbols.index(x) for x in unknowns])
    if solution is None:
        raise InternalError(f"the equations {list(equations)} do not fix {list(unknowns)} as an affine system")
    return tuple(x.expr(symbols) for x in solution)


def _cross(u: Sequence, v: Sequence) -> list:
    """The cross product of two 3-vectors with entries of any ring (mpmath numbers, flint polynomials)."""
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def _section_integral(integrand: Poly, symbols: Sequence[sp.Symbol]) -> sp.Expr:
    """Integrate a quadratic form in the section coordinates (a flint polynomial in ``symbols``) over the
    cross-section.

    Centroidal principal axes: the first moments and the product moment vanish,
    ``x1**2`` and ``x2**2`` integrate to ``J11`` and ``J22``.
    """
    moments = {(2, 0): J11, (0, 2): J22, (1, 1): 0}
    total = sp.Integer(0)
    # The coefficients sp.Poly(integrand, x1, x2).terms() gives (the same trees).
    for powers, coefficient in coefficients(integrand, symbols, (x1, x2)).items():
        if powers not in moments:
            raise InternalError(f"expected a quadratic form in x1, x2, got the monomial x1**{powers[0]}*x2**{powers[1]}")
        total += coefficient * moments[powers]
    return total


@cache
def section_laws() -> dict[str, sp.Matrix]:
    """Bending moment, angular momentum density and inertia torque of a cross-section.

    A material point sits at ``p = x1 d1 + x2 d2`` from the centreline.  Its
    axial strain is ``(k x p) . d3`` and its stress ``E`` times that along
    ``d3``, so the bending moment is ``E * integral(p x (strain d3))``; its
    velocity relative to the centreline is ``w x p``, so the angular momentum
    density is ``rho * integral(p x (w x p))``, and its time derivative is
    ``rho * integral(p x p_tt)``.  Returned per unit ``E`` and ``rho``.  The
    integrands are polynomials, computed on flint.

    >>> section_laws()["bending moment"].T
    Matrix([[J22*k1, J11*k2, 0]])
    >>> section_laws()["angular momentum"].T
    Matrix([[J22*w1, J11*w2, w3*(J11 + J22)]])
    """
    symbols = (x1, x2, *K, *W, *W_T)
    ctx = ring(symbols)
    lift = lambda v: [to_flint(x, symbols) for x in v]  # noqa: E731
    zero = ctx.constant(0)
    p = [ctx.gens()[0], ctx.gens()[1], zero]
    strain = _cross(lift(K), p)[2]
    directors_tt = [lift(derivative(derivative(e, "t"), "t")) for e in (E1, E2)]
    p_tt = [p[0] * u + p[1] * v for u, v in zip(*directors_tt)]
    integral = lambda v: vec([_section_integral(x, symbols) for x in v])  # noqa: E731
    return {
        "bending moment": integral(_cross(p, [zero, zero, strain])),
        "angular momentum": integral(_cross(p, _cross(lift(W), p))).applyfunc(factor),
        "inertia torque": integral(_cross(p, p_tt)),
    }


def _scaled(v: sp.Matrix, a_value: Param) -> sp.Matrix:
    """Scale by the d1 quantities (``E J22``, ``rho J22``): ``J11/J22 -> a``."""
    return v.xreplace({J11: a_value, J22: sp.Integer(1)}).applyfunc(expanded)


@cache
def inertia_matrix(a_value: Param = a) -> sp.ImmutableMatrix:
    """The rotational inertia ``I`` of the cross-section, scaled: angular momentum ``= I w``."""
    h = _scaled(section_laws()["angular momentum"], a_value)
    return sp.ImmutableMatrix([gradient(x, W) for x in h])  # the jacobian, on flint


@reads_numbers
def bending_stiffness(a_value: Param = a) -> sp.Matrix:
    """The bending part of the constitutive law derived from the section (scaled 2x2 block).

    >>> bending_stiffness(a)
    Matrix([
    [1, 0],
    [0, a]])
    """
    m = _scaled(section_laws()["bending moment"], a_value)
    return sp.Matrix([gradient(x, K) for x in m])[:2, :2]  # the jacobian, on flint


@cache
def inertia_torque(a_value: Param = a) -> sp.ImmutableMatrix:
    """Body components of the right-hand side of (2.8b), ``a d1 x d1_tt + d2 x d2_tt``, from the section."""
    return sp.ImmutableMatrix(_scaled(section_laws()["inertia torque"], a_value))


@reads_numbers
def euler_check(a_value: Param = a) -> Check:
    """Prove that the inertia torque is the time derivative of the angular momentum ``I w``."""
    residuals = inertia_torque(a_value) - derivative(inertia_matrix(a_value) * vec(W), "t")
    return identity_check("equivalent", ["2.8b", "section"],
                          "a d1 x d1_tt + d2 x d2_tt = d/dt (w1 d1 + a w2 d2 + (1 + a) w3 d3)", list(residuals))


@cache
def frame_compatibility() -> sp.Matrix:
    """The compatibility of ``k`` and ``w`` (rows ``= 0``), solved for the time derivatives of ``k``.

    Derived from the mixed derivatives of the directors: ``(d_i')_t = (d_i_t)'``
    for ``i = 1, 2, 3`` are nine equations, linear in ``k_t``; their unique
    solution is returned as ``k_t - (w_s + k x w)``.
    """
    mixed = [derivative(derivative(e, "s"), "t") - derivative(derivative(e, "t"), "s") for e in (E1, E2, E3)]
    solution = linear_solution([x for m in mixed for x in m], K_T)
    return vec([kt - x for kt, x in zip(K_T, solution)])


@cache
def position_compatibility() -> sp.ImmutableMatrix:
    """The compatibility of the velocity ``v = R_t`` with ``R' = d3`` (rows ``= 0``): ``(R')_t = (R_t)'``."""
    return sp.ImmutableMatrix((derivative(vec(V), "s") - derivative(E3, "t")).applyfunc(expanded))


@reads_numbers
def dynamic_equations(a_value: Param = a, b_value: Param = b) -> dict[str, sp.MatrixBase]:
    """The dimensionless dynamic Kirchhoff equations (2.8) in body components, as rows ``= 0``.

    ``force``: ``g' - R_tt``; ``moment``: ``m' + d3 x g - (a d1 x d1_tt + d2 x d2_tt)``
    with ``m = k1 d1 + a k2 d2 + b k3 d3``; ``frame`` and ``position``: the
    compatibility conditions.
    """
    moment = stiffness_matrix(a_value, b_value) * vec(K)
    return {
        "force": derivative(vec(G), "s") - derivative(vec(V), "t"),
        "moment": derivative(moment, "s") + cross(E3, vec(G)) - inertia_torque(a_value),
        "frame": frame_compatibility(),
        "position": position_compatibility(),
    }


# ---------------------------------------------------------------- numerical witness

Field = Callable[[mpmath.mpf, mpmath.mpf], Sequence[mpmath.mpf]]


def _partial(field: Field, s: mpmath.mpf, t: mpmath.mpf, orders: tuple[int, int]) -> list:
    return [mpmath.diff(lambda x, y, i=i: field(x, y)[i], (s, t), orders) for i in range(3)]


@reads_numbers
def dynamic_residual(
    position: Field,
    directors: Sequence[Field],
    twist: Field,
    force: Field,
    a_value: sp.Rational,
    b_value: sp.Rational,
    points: Sequence[tuple[mpmath.mpf, mpmath.mpf]],
) -> dict[str, mpmath.mpf]:
    """Largest residuals of (2.1a) and (2.8) for a motion given as space vectors of ``(s, t)``.

    ``position`` is R, ``directors`` are d1, d2, d3 and ``force`` is g (space
    components); ``twist`` gives the body components ``(k1, k2, k3)``.  All
    derivatives are taken numerically with ``mpmath.diff`` at the current
    precision, independently of the symbolic derivation.  Keys: ``frame``
    (``d_i' - k x d_i``), ``tangent`` (``R' - d3``), ``force``, ``moment``.
    """
    a_mp, b_mp = (mpmath.mpf(x.p) / x.q for x in (sp.Rational(a_value), sp.Rational(b_value)))

    def moment(s, t):
        k, d = twist(s, t), [f(s, t) for f in directors]
        return [k[0] * d[0][i] + a_mp * k[1] * d[1][i] + b_mp * k[2] * d[2][i] for i in range(3)]

    worst = {"frame": mpmath.mpf(0), "tangent": mpmath.mpf(0), "force": mpmath.mpf(0), "moment": mpmath.mpf(0)}
    for s, t in points:
        d = [f(s, t) for f in directors]
        k_body = twist(s, t)
        k_space = [sum(k_body[j] * d[j][i] for j in range(3)) for i in range(3)]
        g = force(s, t)
        rows = {
            "frame": [x - y for f, di in zip(directors, d) for x, y in zip(_partial(f, s, t, (1, 0)), _cross(k_space, di))],
            "tangent": [x - y for x, y in zip(_partial(position, s, t, (1, 0)), d[2])],
            "force": [x - y for x, y in zip(_partial(force, s, t, (1, 0)), _partial(position, s, t, (0, 2)))],
        }
        inertia = [a_mp * x + y for x, y in zip(_cross(d[0], _partial(directors[0], s, t, (0, 2))),
                                                  _cross(d[1], _partial(directors[1], s, t, (0, 2))))]
        rows["moment"] = [x + y - z for x, y, z in zip(_partial(moment, s, t, (1, 0)), _cross(d[2], g), inertia)]
        for name, values in rows.items():
            worst[name] = max(worst[name], max(abs(x) for x in values))
    return worst


__all__ = [
    "J11", "J22", "K_T", "RATES", "V", "V_S", "V_T", "W", "W_S", "W_T",
    "bending_stiffness", "chain_rule", "derivative", "dynamic_equations", "dynamic_residual", "euler_check",
    "frame_compatibility", "inertia_matrix", "inertia_torque", "linear_solution", "position_compatibility", "section_laws",
]
