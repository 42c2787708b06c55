"""The ``numeric`` target: integrals along orbits integrated in double precision and at 30 digits
(:mod:`kovrod.analysis.witness`).

>>> from kovrod.report.model import Query
>>> result = report(Query(a="1/3", b=1))
>>> tuple((c.subjects[0], c.status, c.method) for c in result.checks if c.subjects[0] == "C4")
(('C4', 'refuted', 'symbolic'), ('C4', 'refuted', 'numeric'))
>>> at30 = result.data["drift"].get("digits30")
>>> at30["H"].get("within_bound")
True
"""

from __future__ import annotations

import mpmath
import sympy as sp
from typing import Any

from kovrod.analysis.witness import _changes, _drift_check, _KEY, _orbit, AGREEMENT_BOUND, BOUNDS, S_END, START
from kovrod.core.checks import Check
from kovrod.core.symbols import STATE

from kovrod.models.static import StaticRod
from kovrod.report.model import Equation, Report, Step


def _candidates(model: StaticRod) -> dict[str, sp.Expr]:
    from kovrod.paper.routes.integrals import kovalevskaya_candidates

    return {"H": model.hamiltonian, **model.casimirs, "C4": kovalevskaya_candidates()["C4"]}


def report(query: Any) -> Any:
    """The ``numeric`` target (``--a``, ``--b``; default the Kovalevskaya point (1/2, 1))."""
    from kovrod.report.export import decimal
    from kovrod.analysis.integrals import conservation_check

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
