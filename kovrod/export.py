"""Renderings of reports: text and JSON (LaTeX in :mod:`kovrod.latex`).  Output is deterministic.

>>> import sympy as sp
>>> from kovrod.report import Report, Step, Equation
>>> x = sp.Symbol("x")
>>> print(to_text([Report("demo", {"a": sp.Integer(1)}, [Step("Step", equations=[Equation("y", x**2)])])]))
== demo (a = 1) ==
-- Step
   y = x**2
<BLANKLINE>
0 checks: 0 proved, 0 refuted, 0 undecided
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import sympy as sp

from kovrod import __version__
from kovrod.checks import Check, summary
from kovrod.report import Report, Table

# ---------------------------------------------------------------- JSON


def jsonable(value: Any) -> Any:
    """Convert sympy objects, checks and containers into JSON-ready values.

    Expressions become sympy ``str`` form (parseable by ``sympy.parse_expr``).
    """
    if isinstance(value, Check):
        return value.as_dict()
    if isinstance(value, sp.Eq):
        return {"lhs": str(value.lhs), "rhs": str(value.rhs)}
    if isinstance(value, sp.Basic):
        return str(value)
    if isinstance(value, Mapping):
        return {str(k): jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v) for v in value]
    if isinstance(value, (str, int, bool)) or value is None:
        return value
    if isinstance(value, float):
        return value
    raise TypeError(f"cannot put a {type(value).__name__} into JSON")


def report_dict(report: Report) -> dict[str, Any]:
    """The JSON object of one target: parameters, the data, and every check."""
    out = {"parameters": jsonable(report.parameters)}
    out.update(jsonable(report.data))
    out["checks"] = [check.as_dict() for check in report.checks]
    return out


def to_json(reports: Sequence[Report]) -> str:
    """One JSON object with the kovrod version and one key per target."""
    document: dict[str, Any] = {"kovrod": __version__}
    for report in reports:
        document[report.target] = report_dict(report)
    counts = summary(check for report in reports for check in report.checks)
    document["summary"] = counts
    return json.dumps(document, indent=2, sort_keys=False, ensure_ascii=False) + "\n"


# ---------------------------------------------------------------- text


def _parameters_text(parameters: Mapping[str, Any]) -> str:
    return ", ".join(f"{k} = {v}" for k, v in parameters.items())


def _check_line(check: Check) -> str:
    subjects = ", ".join(check.subjects)
    line = f"   [{check.status}] {check.kind} ({subjects}): {check.claim}"
    evidence = f"      {check.method}: {check.detail}"
    if check.witness:
        evidence += "; witness " + ", ".join(f"{k}={v}" for k, v in check.witness.items())
    if check.numeric is not None:
        n = check.numeric
        verdict = "agrees" if n.agrees else "DISAGREES"
        evidence += f"\n      mpmath, {n.dps} digits, {n.points} random points: {n.quantity} {n.max_abs} ({verdict})"
    return line + "\n" + evidence


def _rhs_text(value: Any) -> str:
    if isinstance(value, sp.Eq):
        return f"{value.lhs} = {value.rhs}"
    if isinstance(value, (list, tuple)):
        return "(" + ", ".join(str(v) for v in value) + ")"
    return str(value)


def _table_text(table: Table) -> list[str]:
    widths = [max(len(row[i]) for row in (table.header, *table.rows)) for i in range(len(table.header) - 1)]
    def line(cells: Sequence[str]) -> str:
        return "   " + "  ".join(c.ljust(w) for c, w in zip(cells, widths)) + "  " + cells[-1]
    return [line(table.header), line(["-" * w for w in widths] + ["-" * len(table.header[-1])])] + [
        line(row) for row in table.rows]


def to_text(reports: Sequence[Report]) -> str:
    """A readable derivation per target, then a one-line summary of the verdicts."""
    lines: list[str] = []
    for report in reports:
        header = f"== {report.target}"
        if report.title:
            header += f": {report.title}"
        if report.parameters:
            header += f" ({_parameters_text(report.parameters)})"
        lines.append(header + " ==")
        for step in report.steps:
            lines.append(f"-- {step.title}")
            if step.text:
                lines.extend(f"   {line}" for line in step.text.splitlines())
            width = max((len(str(e.lhs)) for e in step.equations), default=0)
            for equation in step.equations:
                tag = f"   [paper {equation.number}]" if equation.number else ""
                note = f"   [{equation.note}]" if equation.note else ""
                joiner = ":" if isinstance(equation.rhs, sp.Eq) else " ="
                lines.append(f"   {str(equation.lhs).rjust(width)}{joiner} {_rhs_text(equation.rhs)}{tag}{note}")
            if step.table is not None:
                lines.extend(_table_text(step.table))
            lines.extend(_check_line(check) for check in step.checks)
        lines.append("")
    counts = summary(check for report in reports for check in report.checks)
    total = sum(counts.values())
    lines.append(f"{total} checks: " + ", ".join(f"{n} {status}" for status, n in counts.items()))
    return "\n".join(lines)


def render(reports: Iterable[Report], fmt: str) -> str:
    """Render reports in ``fmt`` (``text``, ``json`` or ``latex``: a standalone document)."""
    reports = list(reports)
    if fmt == "text":
        return to_text(reports) + "\n"
    if fmt == "json":
        return to_json(reports)
    if fmt == "latex":
        from kovrod.latex import document

        return document(reports)
    raise ValueError(f"unknown format {fmt!r}; expected text, json or latex")


__all__ = ["jsonable", "render", "report_dict", "to_json", "to_text"]
