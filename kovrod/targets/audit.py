"""The ``audit`` target: the table of the paper's printed claims against their derivations."""

from __future__ import annotations

import sympy as sp
from dataclasses import replace as dc_replace

from kovrod.core.checks import Check
from kovrod.paper.audit import audit, label, RowStatus
from kovrod.report.model import Equation, Query, Report, Step, Table


def report(query: Query) -> Report:
    """The ``audit`` target: the table of printed claims against derivations."""
    from kovrod.paper.claims import CLAIMS

    marked: dict[int, Check] = {}
    rows = [row if row.check is None else dc_replace(row, check=marked.setdefault(
        id(row.check), dc_replace(row.check, role="paper comparison"))) for row in audit()]
    counts = {status: sum(row.status == status for row in rows) for status in RowStatus.__args__}
    labels = [label(row, rows) for row in rows]
    table = [
        {
            "number": row.number,
            "label": shown,
            "status": row.status,
            "what": CLAIMS[row.number].what,
            "assumptions": CLAIMS[row.number].assumptions,
            "printed": CLAIMS[row.number].printed,
            "transcribed": CLAIMS[row.number].expr,
            "derived": row.derived,
            "difference": row.difference,
            "via": row.via,
            **({"check": row.check} if row.check is not None else {}),
        }
        for row, shown in zip(rows, labels)
    ]
    summary = ", ".join(f"{n} {status}" for status, n in counts.items())
    cells = tuple((shown, row.status, CLAIMS[row.number].what, row.difference or "-") for row, shown in zip(rows, labels))
    step = Step("Printed claims against derivations", f"{len(rows)} rows: {summary}.",
                table=Table(("eq.", "status", "claim", "difference / renaming / reason"), cells))
    beside = [
        equation
        for row in rows if row.status in ("differs", "equivalent-up-to") and isinstance(row.derived, sp.Basic)
        for equation in (Equation(f"({row.number}) printed", CLAIMS[row.number].expr),
                         Equation(f"({row.number}) derived", row.derived))
    ]
    differences = Step("Printed and derived forms side by side", equations=beside)
    unique = {id(row.check): row.check for row in rows if row.check is not None}
    checks = Step("The checks behind the rows", checks=list(unique.values()))
    return Report("audit", {}, [step, differences, checks], {"rows": table, "counts": counts},
                  title="the paper's equations")
