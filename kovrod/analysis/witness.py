"""The integrals of a rod, witnessed along a computed orbit (the ``numeric`` target, :mod:`kovrod.targets.numeric`).

A generic orbit of the rod ``(a, b)`` is integrated over ``[0, 10]`` in double
precision and at 30 digits.  The verdicts on the candidate integrals (the energy,
the two Casimirs and the Kovalevskaya C4) are the exact checks of
:func:`kovrod.analysis.integrals.conservation_check`; the computed orbits are evidence
beside them, never a proof.  Their drift ``max |F(s) - F(0)|`` is data, compared
with a bound (``1e-9`` in double precision, ``1e-25`` at 30 digits); a drift beyond
the bound becomes a numeric ``refuted`` check, "F keeps its value along the computed
orbit", whose witness is the arc length and state where the drift is largest (at
(1/3, 1) C4 drifts by order one: a negative control).  Only exactly conserved
candidates are followed in double precision.  The gap between the double and
30-digit end states is data too, and a refuted check when it exceeds ``1e-9``.
Each end state is kept at its precision: the double one as numbers, the 30-digit
one as 30-digit decimals (:func:`kovrod.report.export.decimal`), not rounded to doubles.
An orbit that cannot be integrated within :data:`TIME_BUDGET` seconds or the step
limit, or along which an exactly conserved integral drifts beyond its bound (lost
accuracy), raises :class:`~kovrod.core.errors.NumericalError` naming the rod (the CLI
prints one line and exits 3: the input was valid).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import mpmath
import sympy as sp

from kovrod.core.checks import Check
from kovrod.numeric.driver import integrate
from kovrod.numeric.lambdify import integral_functions
from kovrod.numeric.solution import Solution
from kovrod.core.errors import NumericalError
from kovrod.models.static import StaticRod
from kovrod.core.symbols import STATE

START = (1, sp.Rational(1, 2), sp.Rational(1, 5), sp.Rational(3, 10), sp.Rational(1, 10), sp.Rational(9, 10))
S_END = 10
BOUNDS = {"double": 1e-9, "30 digits": 1e-25}
# Key of each precision in the JSON data (``double``, ``digits30``).
_KEY = {"double": "double", "30 digits": "digits30"}
AGREEMENT_BOUND = 1e-9
TIME_BUDGET = 5.0  # seconds per integration


def _drift_check(name: str, precision: str, s: list[Any], changes: list[Any], states: list[list[Any]]) -> Check | None:
    """A numeric refutation of "``name`` keeps its value along the computed orbit", or ``None``.

    ``changes[i] = |F(x(s_i)) - F(x(0))|``.  ``None`` when the largest change is within
    ``BOUNDS[precision]`` (a bounded drift proves nothing); otherwise ``refuted`` with the
    arc length and state ``states[i]`` of the largest change as witness.

    >>> _drift_check("F", "double", [0, 1], [0, 1e-14], [[1.0], [1.0]]) is None
    True
    >>> _drift_check("F", "double", [0, 1], [0, 1e-3], [[1.0], [1.5]]).witness
    {'s': '1.0', 'k1': '1.5'}
    """
    bound = BOUNDS[precision]
    worst = max(range(len(changes)), key=lambda i: changes[i])
    if not changes[worst] > bound:
        return None
    shown = mpmath.nstr(mpmath.mpf(changes[worst]), 3)
    where = mpmath.nstr(mpmath.mpf(s[worst]), 6)
    witness = {"s": where, **{x.name: mpmath.nstr(mpmath.mpf(v), 20) for x, v in zip(STATE, states[worst])}}
    return Check("conserved-numerically", [name], f"{name} keeps its value along the computed orbit ({precision})",
                 "refuted", "numeric", f"|{name}(s) - {name}(0)| = {shown} > {bound} at s = {where}",
                 witness=witness, extra={"drift": shown, "bound": bound})


def _changes(solution: Solution, integrals: Mapping[str, sp.Expr], system: Any) -> dict[str, list[Any]]:
    """``name -> [|F(x(s_i)) - F(x(0))|]`` over the outputs, in mpmath at the working precision."""
    f = integral_functions(integrals, system, "mpmath")
    values = [f([mpmath.mpf(v) for v in state]) for state in solution.x]
    return {name: [abs(row[i] - values[0][i]) for row in values] for i, name in enumerate(integrals)}


def _orbit(model: StaticRod, x0: list[Any], grid: list[Any], precision: str,
           conserved: Mapping[str, sp.Expr]) -> Solution:
    """The orbit from ``x0`` along which the exactly ``conserved`` integrals stay within ``BOUNDS[precision]``.

    An integration failure (time budget, step limit, lost accuracy) is raised again as an
    :class:`NumericalError` naming the rod (one sentence; the CLI exits 3).
    """
    dps = None if precision == "double" else 30
    try:
        return integrate(model.system, x0, grid[-1], s_eval=grid, dps=dps, integrals=conserved,
                         drift_tol=BOUNDS[precision], time_budget=TIME_BUDGET)
    except NumericalError as error:
        precision = "double precision" if dps is None else f"{dps} digits"
        raise NumericalError(f"the orbit of the rod (a, b) = ({model.a}, {model.b}) could not be integrated in "
                               f"{precision} ({error}); stiffness ratios far from 1 make the rod stiff",
                               reached=error.reached) from None


__all__ = ["AGREEMENT_BOUND", "BOUNDS", "START", "TIME_BUDGET"]
