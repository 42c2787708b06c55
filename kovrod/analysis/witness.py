"""The ``numeric`` target: the integrals of a rod, witnessed along a computed orbit.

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

>>> from kovrod.report.model import Query
>>> result = report(Query(a="1/3", b=1))
>>> tuple((c.subjects[0], c.status, c.method) for c in result.checks if c.subjects[0] == "C4")
(('C4', 'refuted', 'symbolic'), ('C4', 'refuted', 'numeric'))
>>> at30 = result.data["drift"].get("digits30")
>>> at30["H"].get("within_bound")
True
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


def _candidates(model: StaticRod) -> dict[str, sp.Expr]:
    from kovrod.analysis.integrals import kovalevskaya_candidates

    return {"H": model.hamiltonian, **model.casimirs, "C4": kovalevskaya_candidates()["C4"]}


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


def report(query: Any) -> Any:
    """The ``numeric`` target (``--a``, ``--b``; default the Kovalevskaya point (1/2, 1))."""
    from kovrod.report.export import decimal
    from kovrod.analysis.integrals import conservation_check
    from kovrod.report.model import Equation, Report, Step

    defaulted = query.a is None or query.b is None
    model = StaticRod(query.a if query.a is not None else "1/2", query.b if query.b is not None else 1)
    system = model.system
    candidates = _candidates(model)
    symbolic = {name: conservation_check(name, expr, system) for name, expr in candidates.items()}
    grid = [sp.Integer(i) for i in range(S_END + 1)]
    conserved = {n: e for n, e in candidates.items() if symbolic[n].status == "proved"}
    double = _orbit(model, [float(v) for v in START], [float(s) for s in grid], "double", conserved)
    multi = _orbit(model, list(START), grid, "30 digits", conserved)
    followed = {"double": conserved, "30 digits": candidates}
    numeric, drift = [], {}
    for precision, solution in (("double", double), ("30 digits", multi)):
        with mpmath.workdps(30):
            changes = _changes(solution, followed[precision], system)
            numeric += [c for c in (_drift_check(name, precision, list(solution.s), change, solution.x)
                                    for name, change in changes.items()) if c is not None]
            drift[_KEY[precision]] = {name: {"max": float(max(change)), "bound": BOUNDS[precision],
                                             "within_bound": bool(max(change) <= BOUNDS[precision])}
                                      for name, change in changes.items()}
    gaps = [abs(float(u) - v) for u, v in zip(multi.final, double.final)]
    gap = max(gaps)
    if not gap <= AGREEMENT_BOUND:
        worst = gaps.index(gap)
        numeric.append(Check("agrees", ["double", "30 digits"],
                             "the double-precision orbit agrees with the 30-digit one", "refuted", "numeric",
                             f"max |x_double(10) - x_30(10)| = {gap:.2e} > {AGREEMENT_BOUND}",
                             witness={"s": str(S_END), "variable": STATE[worst].name,
                                      "double": repr(float(double.final[worst])),
                                      "30 digits": mpmath.nstr(multi.final[worst], 20)}))
    text = ("Start x0 = (1, 1/2, 1/5, 3/10, 1/10, 9/10), s in [0, 10], outputs at s = 0, 1, ..., 10; "
            "kovrod's Taylor method (tol 1e-12 in double precision, 1e-28 at 30 digits).")
    if defaulted:
        text += "\nNo (a, b) given: the Kovalevskaya point (1/2, 1)."
    observed = "; ".join(f"{precision}: " + ", ".join(f"{name} {row['max']:.3g}" for name, row in drift[key].items())
                         for precision, key in _KEY.items())
    bounds = ", ".join(f"{bound:g} ({precision})" for precision, bound in BOUNDS.items())
    steps = [
        Step("A computed orbit", text, equations=[Equation(name, expr) for name, expr in candidates.items()]),
        Step("The candidate integrals: exact verdicts", checks=list(symbolic.values())),
        Step("Their drift along the computed orbits (evidence, not proof)",
             f"max |F(s) - F(0)|, {observed}; bounds {bounds}; max |x_double(10) - x_30(10)| = {gap:.2e}. "
             "Only a drift or gap beyond its bound is a (numeric) check.", checks=numeric),
    ]

    def summary(sol: Any, dps: int | None) -> dict[str, Any]:
        """The end state at its precision: JSON numbers in double precision, ``dps``-digit decimals else."""
        final = [float(v) for v in sol.final] if dps is None else [decimal(v, dps) for v in sol.final]
        return {"final": final, "steps": sol.steps, "local_error": float(sol.local_error)}

    data = {"start": [str(v) for v in START], "s_end": S_END, "symbolic": {k: c.status for k, c in symbolic.items()},
            "double": summary(double, None), "digits30": summary(multi, 30), "drift": drift,
            "agreement": float(gap), "agreement_bound": AGREEMENT_BOUND}
    return Report("numeric", {"a": model.a, "b": model.b}, steps, data, title="integrals along computed orbits")


__all__ = ["AGREEMENT_BOUND", "BOUNDS", "START", "TIME_BUDGET", "report"]
