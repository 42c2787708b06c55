"""The ``cases`` target: the rigid-body integrable cases as conditions on (a, b)."""

from __future__ import annotations

import sympy as sp
from typing import TYPE_CHECKING

from kovrod.analysis.cases import (free_rod_check, goryachev_chaplygin_checks, invariant_manifold_check, steklov_check,
                                   steklov_meeting_point)
from kovrod.core.symbols import a, b
from kovrod.paper.routes.cases import catalogue

from kovrod.models.static import StaticRod
from kovrod.report.model import Equation, Report, Step, Table

if TYPE_CHECKING:
    from kovrod.report.model import Query, Report


def _conditions_text(points: list, curves: list) -> str:
    parts = [f"(a, b) = ({p[0]}, {p[1]})" for p in points] + [f"{c} = 0" for c in curves]
    return "; ".join(parts) if parts else "-"


def _comparison_text(agrees: bool | None, difference: str) -> str:
    """The comparison with the print in words (``agrees`` is ``None`` where there is nothing to compare)."""
    verdict = {True: "agrees", False: "differs", None: "not compared"}[agrees]
    return f"{verdict} ({difference})" if difference and difference != "none" else verdict


def report(query: Query) -> Report:
    """The ``cases`` target: the catalogue table, the analogy proof of (3.1), the Steklov–Bobylev lines."""
    from kovrod.models.analogy import PAPER_31, analogy_check

    rows = catalogue()
    table = Step(
        "The catalogue (A: moment about the centre-of-mass axis -> d3; ordering 1: a = C/B, b = A/B; "
        "ordering 2: a = B/C, b = A/C; folded into 0 < a <= 1)",
        table=Table(("case", "rigid body", "restriction", "source", "derived", "printed", "comparison"),
                    tuple((r["name"], f"{r['rigid_body']}; centre of mass {r['centre_of_mass']}", r["restriction"],
                           r["source"], _conditions_text(r["points"], r["curves"]),
                           _conditions_text(r["printed"]["points"], r["printed"]["curves"]),
                           _comparison_text(r["agrees"], r["difference"])) for r in rows)),
    )
    meeting = steklov_meeting_point()
    checks = Step("Checks: the analogy (3.1), the Steklov-Bobylev lines, the restrictions",
                  equations=[Equation(sp.Tuple(a, b), sp.Tuple(*meeting["point"]),
                                     note="where b = 2a and b = 2 meet: " + meeting["reading"])],
                  checks=[analogy_check(PAPER_31), steklov_check(), invariant_manifold_check(StaticRod(b=2 * a), 1),
                          invariant_manifold_check(StaticRod(b=2), 2), free_rod_check(), *goryachev_chaplygin_checks()])
    data = {"cases": rows, "steklov_meeting_point": meeting}
    return Report("cases", {}, [table, checks], data, title="integrable heavy tops as integrable rods")
