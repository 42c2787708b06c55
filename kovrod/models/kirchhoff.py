"""The static Kirchhoff rod, derived from its vector form.

The model (paper's (2.1), (2.8) with no time dependence) is

* the frame: ``d_i' = k x d_i``;
* the balance of forces: ``g' = 0`` in space;
* the balance of moments: ``m' + d3 x g = 0``;
* the constitutive law: ``m = K (k - k0)`` with ``K = diag(1, a, b)``: for the
  straight rod (``k0 = 0``) ``m = k1 d1 + a k2 d2 + b k3 d3``; a pre-curved and
  pre-twisted rod has the intrinsic curvature and twist ``k0 = (k01, k02, k03)``
  (constant body components: the unstressed rod's twist vector).

Projected onto the moving frame with the transport theorem
(:func:`kovrod.core.frame.transport`), these are six linear equations for the
derivatives of ``(k1, k2, k3, g1, g2, g3)``; solving them gives the
:class:`~kovrod.core.system.System`.  Nothing in it is typed in by hand.

>>> sys = static_system("1/2", 1)
>>> sys.field[k3]
k1*k2/2
>>> static_system("1/2", 1, intrinsic=(1, 0, 0)).field[k3]
k1*k2/2 - k2
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cache

import sympy as sp

from kovrod.core.parse import bounded, expression
from kovrod.core.checks import Check, identity_check
from kovrod.core.frame import E3, cross, transport, vec
from kovrod.core.errors import InputError
from kovrod.core.params import Exact, Param, parameter, stiffness
from kovrod.core.poly import expanded
from kovrod.core.symbols import DG, DK, DSTATE, G, K, K0, STATE, g1, g2, g3, k1, k2, k3  # noqa: F401
from kovrod.core.symbols import a as A
from kovrod.core.symbols import b as B
from kovrod.core.system import System, diagonal_solution, pushforward_residual


def stiffness_matrix(a: sp.Expr, b: sp.Expr) -> sp.Matrix:
    """The diagonal stiffness ``B = diag(1, a, b)`` of the constitutive law ``m = B k``."""
    return sp.diag(1, expression(a), expression(b))


Intrinsic = tuple[Param, Param, Param]

#: The intrinsic curvature and twist of the straight rod.
STRAIGHT: Intrinsic = (sp.Integer(0), sp.Integer(0), sp.Integer(0))


def intrinsic_curvature(value: Sequence[Exact | sp.Expr | None] | None = None) -> Intrinsic:
    """The intrinsic curvature and twist ``k0 = (k01, k02, k03)``, each read by :func:`kovrod.core.params.parameter`.

    ``None`` is the straight rod :data:`STRAIGHT`; otherwise three components, each an exact number
    (text such as ``"1/2"`` read by the one parser; any sign), an expression in the shared symbols
    ``a, b, k01, k02, k03`` (kept symbolic), or ``None`` for its own symbol.

    >>> intrinsic_curvature(), intrinsic_curvature(("1/2", None, 0))
    ((0, 0, 0), (1/2, k02, 0))
    >>> intrinsic_curvature((1, 0))
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: the intrinsic curvature and twist k0 = (k01, k02, k03) has 3 components, got 2
    """
    if value is None:
        return STRAIGHT
    if isinstance(value, (str, sp.Basic)) or not isinstance(value, Sequence):
        raise InputError("the intrinsic curvature and twist k0 = (k01, k02, k03) is a sequence of three exact "
                         f"numbers such as (1, 0, '1/2'), got {type(value).__name__}")
    if len(value) != 3:
        raise InputError(f"the intrinsic curvature and twist k0 = (k01, k02, k03) has 3 components, got {len(value)}")
    components = tuple(parameter(x, symbol.name, symbol) for x, symbol in zip(value, K0))
    allowed = {A, B, *K0}
    for symbol, component in zip(K0, components):
        bounded(component)  # a sympy tree is held to the parser's bounds, as text is
        if not component.free_symbols <= allowed:
            raise InputError(f"{symbol} may hold only the parameters a, b, k01, k02, k03, got {component}")
        if not component.is_rational_function(*allowed):
            raise InputError(f"{symbol} must be a rational function of a, b, k01, k02, k03 (the System stays "
                             f"polynomial in the state), got {component}")
    return components  # type: ignore[return-value]


def balance_equations(a: Param, b: Param,
                      intrinsic: Sequence[Exact | sp.Expr | None] | None = None) -> tuple[sp.Expr, ...]:
    """The six projected balance laws as residuals (``= 0``) in ``k, g`` and ``dk, dg``.

    Rows: the force balance ``[g]' + k x g`` (three rows), then the moment
    balance ``[m]' + k x m + e3 x g`` with ``m = B (k - k0)`` (``k0`` read by
    :func:`intrinsic_curvature`; straight where omitted).
    Derived once per ``(a, b, k0)`` (the System, the audit and the report read the same rows).

    >>> balance_equations(1, 1, (0, 0, "1/2"))[3]
    dk1 - g2 - k2/2
    """
    return _balance_equations(a, b, intrinsic_curvature(intrinsic))


@cache
def _balance_equations(a: Param, b: Param, intrinsic: Intrinsic) -> tuple[sp.Expr, ...]:
    k, g = vec(K), vec(G)
    stiffness = stiffness_matrix(a, b).diagonal()  # B (k - k0) componentwise: B is diagonal
    moment = vec([B * (x - x0) for B, x, x0 in zip(stiffness, K, intrinsic)])
    moment_rate = vec([B * x for B, x in zip(stiffness, DK)])  # B and k0 are constant along the rod
    force = transport(g, vec(DG), k)
    torque = transport(moment, moment_rate, k) + cross(E3, g)
    return tuple(expanded(e) for e in list(force) + list(torque))


@cache
def _static(a: Param, b: Param, intrinsic: Intrinsic) -> System:
    symbolic = stiffness()
    # Derived once for symbolic (a, b) -- and symbolic k0 unless the rod is straight -- then specialised exactly.
    base = STRAIGHT if intrinsic == STRAIGHT else K0
    if (a, b, intrinsic) != (*symbolic, base):
        values = dict(zip(symbolic, (a, b)))
        if base == K0:
            values.update(zip(K0, intrinsic))
        return _static(*symbolic, base).subs(values)
    equations = balance_equations(a, b, intrinsic)
    # Moment rows hold dk (diagonal stiffness), force rows dg: one rate per row, solved on flint (the
    # canonical forms of linsolve's solution; a and b are symbols here).
    rhs = diagonal_solution(equations[3:] + equations[:3], DSTATE)
    if base == STRAIGHT:
        return System(STATE, rhs, (a, b), name="static Kirchhoff rod")
    return System(STATE, rhs, (a, b, *K0), name="static pre-curved Kirchhoff rod")


def static_system(a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None,
                  intrinsic: Sequence[Exact | sp.Expr | None] | None = None) -> System:
    """The static Kirchhoff system for stiffness ratios ``a``, ``b`` (symbolic where omitted) and the
    intrinsic curvature and twist ``intrinsic = k0`` (:func:`intrinsic_curvature`; straight where omitted).

    ``intrinsic=(0, 0, 0)`` is the straight rod: the very System (one cache entry).

    >>> static_system().field[k1]
    a*k2*k3 - b*k2*k3 + g2
    >>> static_system(intrinsic=K0).field[k1]
    -a*k02*k3 + a*k2*k3 + b*k03*k2 - b*k2*k3 + g2
    >>> static_system(1, 1, (0, 0, 0)) is static_system(1, 1)
    True
    """
    a_value, b_value = stiffness(a, b)
    return _static(a_value, b_value, intrinsic_curvature(intrinsic))


def swap_change(a: sp.Expr) -> tuple[sp.Expr, ...]:
    """The change of variables of the swap ``(d1, d2, d3) -> (d2, -d1, d3)``.

    Components turn with the frame, and the force is divided by ``a`` because
    the moment is: ``m / a = k2 d1' + (1/a) k1 d2' ...`` in the new frame.
    """
    return (k2, -k1, k3, g2 / a, -g1 / a, g3 / a)


def swapped_intrinsic(intrinsic: Sequence[Exact | sp.Expr | None] | None = None) -> Intrinsic:
    """``k0`` in the swapped frame ``(d2, -d1, d3)``: the twist components of :func:`swap_change` applied to ``k0``.

    >>> swapped_intrinsic((1, 2, 3))
    (2, -1, 3)
    """
    k0 = intrinsic_curvature(intrinsic)
    return tuple(x.xreplace(dict(zip(K, k0))) for x in swap_change(A)[:3])  # type: ignore[return-value]


def swap_check(a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None,
               intrinsic: Sequence[Exact | sp.Expr | None] | None = None) -> Check:
    """Prove that swapping d1 and d2 maps the rod ``(a, b)`` onto the rod ``(1/a, b/a)`` (and ``k0`` to
    :func:`swapped_intrinsic` ``(k0)``).

    >>> swap_check().status, swap_check(intrinsic=K0).status
    ('proved', 'proved')
    """
    a_value, b_value = stiffness(a, b)
    k0 = intrinsic_curvature(intrinsic)
    residuals = pushforward_residual(
        static_system(a_value, b_value, k0),
        static_system(1 / a_value, b_value / a_value, swapped_intrinsic(k0)),
        swap_change(a_value),
    )
    claim = "(k, g) -> (k2, -k1, k3, g2/a, -g1/a, g3/a) maps the rod (a, b) onto the rod (1/a, b/a)"
    if k0 != STRAIGHT:
        claim += f", k0 = {k0} onto {swapped_intrinsic(k0)}"
    return identity_check("symmetry", ["static"], claim, residuals)


__all__ = ["STRAIGHT", "Intrinsic", "balance_equations", "intrinsic_curvature", "static_system", "stiffness_matrix",
           "swap_change", "swap_check", "swapped_intrinsic"]
