"""The static Kirchhoff rod, derived from its vector form.

The model (paper's (2.1), (2.8) with no time dependence) is

* the frame: ``d_i' = k x d_i``;
* the balance of forces: ``g' = 0`` in space;
* the balance of moments: ``m' + d3 x g = 0``;
* the constitutive law: ``m = k1 d1 + a k2 d2 + b k3 d3``.

Projected onto the moving frame with the transport theorem
(:func:`kovrod.core.frame.transport`), these are six linear equations for the
derivatives of ``(k1, k2, k3, g1, g2, g3)``; solving them gives the
:class:`~kovrod.core.system.System`.  Nothing in it is typed in by hand.

>>> sys = static_system("1/2", 1)
>>> sys.field[k3]
k1*k2/2
"""

from __future__ import annotations

from functools import cache

import sympy as sp

from kovrod.core.adopt import expression
from kovrod.core.checks import Check, identity_check
from kovrod.core.frame import E3, cross, transport, vec
from kovrod.core.params import Exact, Param, stiffness
from kovrod.core.poly import expanded
from kovrod.core.symbols import DG, DK, DSTATE, G, K, STATE, g1, g2, g3, k1, k2, k3  # noqa: F401
from kovrod.core.system import System, diagonal_solution, pushforward_residual


def stiffness_matrix(a: sp.Expr, b: sp.Expr) -> sp.Matrix:
    """The diagonal stiffness ``B = diag(1, a, b)`` of the constitutive law ``m = B k``."""
    return sp.diag(1, expression(a), expression(b))


@cache
def balance_equations(a: Param, b: Param) -> tuple[sp.Expr, ...]:
    """The six projected balance laws as residuals (``= 0``) in ``k, g`` and ``dk, dg``.

    Rows: the force balance ``[g]' + k x g`` (three rows), then the moment
    balance ``[m]' + k x m + e3 x g`` with ``m = B k``.
    Derived once per ``(a, b)`` (the System, the audit and the report read the same rows).
    """
    k, g = vec(K), vec(G)
    stiffness = stiffness_matrix(a, b).diagonal()  # B k componentwise: B is diagonal
    moment = vec([B * x for B, x in zip(stiffness, K)])
    moment_rate = vec([B * x for B, x in zip(stiffness, DK)])
    force = transport(g, vec(DG), k)
    torque = transport(moment, moment_rate, k) + cross(E3, g)
    return tuple(expanded(e) for e in list(force) + list(torque))


@cache
def _static(a: Param, b: Param) -> System:
    symbolic = stiffness()
    if (a, b) != symbolic:  # derived once for symbolic (a, b), then specialised exactly
        return _static(*symbolic).subs(dict(zip(symbolic, (a, b))))
    equations = balance_equations(a, b)
    # Moment rows hold dk (diagonal stiffness), force rows dg: one rate per row, solved on flint (the
    # canonical forms of linsolve's solution; a and b are symbols here).
    rhs = diagonal_solution(equations[3:] + equations[:3], DSTATE)
    return System(STATE, rhs, (a, b), name="static Kirchhoff rod")


def static_system(a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None) -> System:
    """The static Kirchhoff system for stiffness ratios ``a``, ``b`` (symbolic where omitted).

    >>> static_system().field[k1]
    a*k2*k3 - b*k2*k3 + g2
    """
    a_value, b_value = stiffness(a, b)
    return _static(a_value, b_value)


def swap_change(a: sp.Expr) -> tuple[sp.Expr, ...]:
    """The change of variables of the swap ``(d1, d2, d3) -> (d2, -d1, d3)``.

    Components turn with the frame, and the force is divided by ``a`` because
    the moment is: ``m / a = k2 d1' + (1/a) k1 d2' ...`` in the new frame.
    """
    return (k2, -k1, k3, g2 / a, -g1 / a, g3 / a)


def swap_check(a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None) -> Check:
    """Prove that swapping d1 and d2 maps the rod ``(a, b)`` onto the rod ``(1/a, b/a)``.

    >>> swap_check().status
    'proved'
    """
    a_value, b_value = stiffness(a, b)
    residuals = pushforward_residual(
        static_system(a_value, b_value),
        static_system(1 / a_value, b_value / a_value),
        swap_change(a_value),
    )
    return identity_check(
        "symmetry",
        ["static"],
        "(k, g) -> (k2, -k1, k3, g2/a, -g1/a, g3/a) maps the rod (a, b) onto the rod (1/a, b/a)",
        residuals,
    )


__all__ = ["balance_equations", "static_system", "stiffness_matrix", "swap_change", "swap_check"]
