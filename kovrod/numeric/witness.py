"""The ``numeric`` target: the integrals of a rod, witnessed along a computed orbit.

A generic orbit of the rod ``(a, b)`` is integrated over ``[0, 10]`` in double
precision and at 30 digits.  For each candidate integral (the energy, the two
Casimirs and the Kovalevskaya C4) the drift along each orbit is a numeric
:class:`~kovrod.checks.Check`: ``proved`` when it stays below the bound
(``1e-9`` in double precision, ``1e-25`` at 30 digits) and the symbolic verdict of
:func:`kovrod.integrals.conservation_check` is ``proved``; ``refuted`` when it exceeds
the bound and the symbolic verdict is ``refuted`` (at (1/3, 1) C4 drifts by order one: a
negative control); ``undecided`` when the two disagree.  Only symbolically conserved
candidates are followed in double precision.  A last check compares the double and
30-digit end states.

>>> from kovrod.report import Query
>>> result = report(Query(a="1/3", b=1))
>>> [(c.subjects[0], c.status) for c in result.checks if "30 digits" in c.claim]
[('H', 'proved'), ('|g|^2', 'proved'), ('m.g', 'proved'), ('C4', 'refuted')]
"""

from __future__ import annotations

from typing import Any

import mpmath
import sympy as sp

from kovrod.checks import Check
from kovrod.numeric.driver import integrate
from kovrod.params import stiffness

START = (1, sp.Rational(1, 2), sp.Rational(1, 5), sp.Rational(3, 10), sp.Rational(1, 10), sp.Rational(9, 10))
S_END = 10
BOUNDS = {"double": 1e-9, "30 digits": 1e-25}


def _candidates(a_value: sp.Expr, b_value: sp.Expr) -> dict[str, sp.Expr]:
    from kovrod.integrals import kovalevskaya_candidates
    from kovrod.poisson import casimirs, hamiltonian

    return {"H": hamiltonian(a_value, b_value), **casimirs(a_value, b_value), "C4": kovalevskaya_candidates()["C4"]}


def _drift_check(name: str, precision: str, drift: Any, symbolic: Check) -> Check:
    """``proved``/``refuted`` when the drift and the symbolic verdict agree, ``undecided`` when they conflict."""
    bound = BOUNDS[precision]
    kept = drift <= bound
    if kept == (symbolic.status == "proved"):
        status = "proved" if kept else "refuted"
    else:
        status = "undecided"
    shown = mpmath.nstr(mpmath.mpf(drift), 3)
    return Check("conserved-numerically", [name], f"{name} keeps its value along the orbit ({precision})", status,
                 "numeric", f"max |{name}(s) - {name}(0)| over s = 0, 1, ..., 10 is {shown} "
                 f"({'<=' if kept else '>'} {bound}); the symbolic verdict is {symbolic.status}",
                 extra={"drift": shown, "bound": bound, "symbolic": symbolic.status})


def report(query: Any) -> Any:
    """The ``numeric`` target (``--a``, ``--b``; default the Kovalevskaya point (1/2, 1))."""
    from kovrod.integrals import conservation_check
    from kovrod.kirchhoff import static_system
    from kovrod.report import Equation, Report, Step

    defaulted = query.a is None or query.b is None
    a_value, b_value = stiffness(query.a if query.a is not None else "1/2", query.b if query.b is not None else 1)
    system = static_system(a_value, b_value)
    candidates = _candidates(a_value, b_value)
    symbolic = {name: conservation_check(name, expr, system) for name, expr in candidates.items()}
    grid = [sp.Integer(i) for i in range(S_END + 1)]
    double = integrate(system, [float(v) for v in START], float(S_END), s_eval=[float(s) for s in grid],
                       integrals=candidates)
    multi = integrate(system, list(START), S_END, s_eval=grid, dps=30, integrals=candidates)
    checks = [_drift_check(name, "double", double.drift[name], symbolic[name]) for name in candidates
              if symbolic[name].status == "proved"]
    checks += [_drift_check(name, "30 digits", multi.drift[name], symbolic[name]) for name in candidates]
    gap = max(abs(float(u) - v) for u, v in zip(multi.final, double.final))
    checks.append(Check("agrees", ["double", "30 digits"], "the double-precision orbit agrees with the 30-digit one",
                        "proved" if gap < 1e-9 else "refuted", "numeric",
                        f"max |x_double(10) - x_30(10)| = {gap:.2e} (bound 1e-9)"))
    text = ("Start x0 = (1, 1/2, 1/5, 3/10, 1/10, 9/10), s in [0, 10], outputs at s = 0, 1, ..., 10; "
            "kovrod's Taylor method (tol 1e-12 in double precision, 1e-28 at 30 digits).")
    if defaulted:
        text += "\nNo (a, b) given: the Kovalevskaya point (1/2, 1)."
    steps = [
        Step("A computed orbit", text, equations=[Equation(name, expr) for name, expr in candidates.items()]),
        Step("The integrals along it: numeric drift beside the symbolic verdict", checks=checks),
    ]

    def summary(sol: Any) -> dict[str, Any]:
        return {"final": [mpmath.nstr(mpmath.mpf(v), 20) for v in sol.final], "steps": sol.steps,
                "error_estimate": mpmath.nstr(mpmath.mpf(sol.error_estimate), 3),
                "drift": {k: mpmath.nstr(mpmath.mpf(v), 3) for k, v in sol.drift.items()}}

    data = {"start": [str(v) for v in START], "s_end": S_END, "symbolic": {k: c.status for k, c in symbolic.items()},
            "double": summary(double), "digits30": summary(multi), "agreement": f"{gap:.3e}"}
    return Report("numeric", {"a": a_value, "b": b_value}, steps, data, title="integrals along computed orbits")


__all__ = ["BOUNDS", "START", "report"]
