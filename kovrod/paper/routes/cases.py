"""The paper's list of integrable cases and Fig. 6 derived from the rigid-body cases (:mod:`kovrod.analysis.cases`)."""

from __future__ import annotations

from kovrod.analysis.cases import _primitive, CASES, compare_with_print, convert
from kovrod.core.adopt import expression


def audit_rows() -> list:
    """Rows (4.1-list) and (fig6): the catalogue's conversions against the print."""
    from kovrod.paper.audit import Row
    from kovrod.paper.claims import CLAIMS

    rows = []
    listed = [CASES[name] for name in CLAIMS["4.1-list"].expr if name in CASES]
    compared = [compare_with_print(case) for case in listed]
    verdicts = "; ".join(f"{row['name']}: {'agrees' if row['agrees'] else row['difference']}" for row in compared)
    status = "agrees" if all(row["agrees"] for row in compared) else "differs"
    derived = {row["name"]: (row["points"], row["curves"]) for row in compared}
    rows.append(Row("4.1-list", status, derived, verdicts))
    complete = [case for case in CASES.values() if case.integrability == "complete"]
    derived_complete = {case.name: (convert(case).points, convert(case).curves) for case in complete}
    printed = CLAIMS["fig6"].expr
    kovalevskaya = derived_complete["Kovalevskaya"][0] == [tuple(expression(v) for v in printed["Kovalevskaya"])]
    lagrange = derived_complete["Lagrange-Poisson"][1] == [_primitive(printed["Lagrange-Poisson"][0])]
    symmetric_on_line = all(p[0] == 1 for p in derived_complete["complete symmetry"][0])
    ok = kovalevskaya and lagrange and symmetric_on_line
    rows.append(Row("fig6", "agrees" if ok else "differs", derived_complete,
                    "completely integrable rods: Lagrange-Poisson a = 1 and Kovalevskaya (1/2, 1); the complete "
                    "symmetry (1, 1) lies on a = 1; Euler-Poinsot has no rod counterpart but g = 0"
                    if ok else "the completely integrable set differs from the caption"))
    return rows
