"""Renderings of reports: text and JSON (LaTeX in :mod:`kovrod.report.latex`, the choice of one in
:mod:`kovrod.report.formats`).  Output is deterministic.

Text never shows a Python repr: values are said through :func:`say`.  JSON
follows one rule for numbers: exact values (sympy numbers and expressions) are
strings in sympy's ``str`` form, measured values (floats) are JSON numbers,
a value computed at more than double precision is ``{"value": its decimal
string, "dps": its digits}`` (:func:`decimal`; a JSON number would round it to
a double), counts and settings are JSON integers.  Each check appears once, in its
target's ``checks`` list, with a stable ``id`` (``target:n``); every other
place that refers to it holds that id.

>>> import sympy as sp
>>> from kovrod.report.model import Report, Step, Equation
>>> x = sp.Symbol("x")
>>> print(to_text([Report("demo", {"a": sp.Integer(1)}, [Step("Step", equations=[Equation("y", x**2)])])]))
== demo (a = 1) ==
-- Step
   y = x**2
<BLANKLINE>
0 checks: 0 proved, 0 paper claims that differ, 0 negative controls refuted as designed, 0 undecided
>>> say(sp.Matrix([[1, x], [0, 1]])), say({"k1": 1, "g1": None}), say(sp.Eq(x, 2))
('[1, x; 0, 1]', 'k1: 1, g1: -', 'x = 2')
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping, Sequence
from functools import lru_cache
from typing import Any

import mpmath
import sympy as sp

from kovrod.core.version import __version__
from kovrod.core.checks import OUTCOMES, Check, outcome, summary
from kovrod.report.model import Report, Table, Tag


@lru_cache(maxsize=4096)
def _str(expr: sp.Basic) -> str:
    """``str(expr)``, remembered: reports show the same expressions in several places (a claim's
    transcription in the audit table and beside its derivation, a System's right-hand sides...).
    Equal sympy trees are equal argument by argument, so they print alike."""
    return str(expr)

# ---------------------------------------------------------------- JSON


def jsonable(value: Any, refs: Mapping[int, str] | None = None) -> Any:
    """Convert sympy objects, checks and containers into JSON-ready values.

    Exact values become sympy ``str`` form (parseable by ``sympy.parse_expr``);
    floats and mpmath numbers (measurements) become JSON numbers.  A check is
    replaced by its id when ``refs`` (``id(check) -> id``) knows it.
    """
    if isinstance(value, Check):
        if refs is not None and id(value) in refs:
            return refs[id(value)]
        return value.as_dict()
    if isinstance(value, sp.Eq):
        return {"lhs": _str(value.lhs), "rhs": _str(value.rhs)}
    if isinstance(value, sp.Float):
        return float(value)
    if isinstance(value, sp.Basic):
        return _str(value)
    if isinstance(value, Mapping):
        return {str(k): jsonable(v, refs) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [jsonable(v, refs) for v in value]
    if isinstance(value, (str, int, bool)) or value is None:
        return value
    if isinstance(value, (float, mpmath.mpf)):
        return float(value)
    raise TypeError(f"cannot put a {type(value).__name__} into JSON")


def decimal(value: mpmath.mpf, dps: int) -> dict[str, Any]:
    """A number computed at ``dps`` digits, for JSON: its ``dps`` significant digits as a decimal string
    (``sympy.Rational(value)`` reads it back exactly) and the precision it was computed at.

    >>> with mpmath.workdps(20):
    ...     third = mpmath.mpf(1) / 3
    >>> decimal(third, 20), decimal(-mpmath.mpf(2) ** -70, 20)["value"]
    ({'value': '0.33333333333333333333', 'dps': 20}, '-8.4703294725430033907e-22')
    """
    with mpmath.workdps(dps):
        return {"value": mpmath.nstr(value, dps), "dps": dps}


def _nested_checks(value: Any) -> Iterable[Check]:
    if isinstance(value, Check):
        yield value
    elif isinstance(value, Mapping):
        for v in value.values():
            yield from _nested_checks(v)
    elif isinstance(value, (list, tuple)):
        for v in value:
            yield from _nested_checks(v)


def all_checks(report: Report) -> list[Check]:
    """The checks of the steps, then any check that only the data holds; each once."""
    found: dict[int, Check] = {id(c): c for c in report.checks}
    for check in _nested_checks(report.data):
        found.setdefault(id(check), check)
    return list(found.values())


def report_dict(report: Report) -> dict[str, Any]:
    """The JSON object of one target: parameters, the data, and every check once (with its id)."""
    checks = all_checks(report)
    refs = {id(check): f"{report.target}:{n}" for n, check in enumerate(checks, 1)}
    out = {"parameters": jsonable(report.parameters)}
    out.update(jsonable(report.data, refs))
    out["checks"] = [{"id": refs[id(check)], **check.as_dict()} for check in checks]
    return out


def summary_counts(checks: Iterable[Check]) -> dict[str, int]:
    """The JSON summary: the total, the counts by status, and by outcome (status read with the role)."""
    checks = list(checks)
    counts = {"checks": len(checks), **summary(checks)}
    outcomes = [outcome(c) for c in checks]
    counts.update({name.replace(" ", "_"): outcomes.count(name) for name in OUTCOMES})
    return counts


def schema() -> dict[str, Any]:
    """The JSON Schema of ``--format json`` (shipped as ``kovrod/schema/derive.schema.json``).

    >>> check = schema()["$defs"].get("check")
    >>> " | ".join(check["properties"].get("status")["enum"])
    'proved | refuted | undecided'
    """
    from importlib.resources import files

    return json.loads(files("kovrod").joinpath("schema/derive.schema.json").read_text(encoding="utf-8"))


def to_json(reports: Sequence[Report]) -> str:
    """One JSON object with the kovrod version and one key per target."""
    document: dict[str, Any] = {"kovrod": __version__}
    for report in reports:
        document[report.target] = report_dict(report)
    document["summary"] = summary_counts(check for report in reports for check in all_checks(report))
    return json.dumps(document, indent=2, sort_keys=False, ensure_ascii=False) + "\n"


# ---------------------------------------------------------------- text


def say(value: Any) -> str:
    """A value as a reader writes it: ``x = 2`` for an equation, ``[1, x; 0, 1]`` for a matrix, ``-`` for none."""
    if isinstance(value, sp.Eq):
        return f"{say(value.lhs)} = {say(value.rhs)}"
    if isinstance(value, sp.MatrixBase):
        return "[" + "; ".join(", ".join(say(x) for x in value.row(i)) for i in range(value.rows)) + "]"
    if isinstance(value, Mapping):
        return ", ".join(f"{k}: {say(v)}" for k, v in value.items())
    if isinstance(value, (list, tuple)):
        return "(" + ", ".join(say(v) for v in value) + ")"
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, (float, mpmath.mpf)):
        return mpmath.nstr(value, 4)
    return _str(value) if isinstance(value, sp.Basic) else str(value)


def parameters_text(parameters: Mapping[str, Any]) -> str:
    """``a = 1/2, b symbolic``: symbolic parameters said as such."""
    exact = [f"{k} = {say(v)}" for k, v in parameters.items() if not _symbolic(k, v)]
    symbolic = [k for k, v in parameters.items() if _symbolic(k, v)]
    if symbolic:
        exact.append(", ".join(symbolic) + " symbolic")
    return ", ".join(exact)


def _symbolic(name: str, value: Any) -> bool:
    return isinstance(value, sp.Symbol) and value.name == name


def paper_tag(number: str, reports: Sequence[Report] = ()) -> Tag | None:
    """The tag of the paper's ``number`` carried by ``reports`` (:attr:`Report.tags`, set by the paper layer
    through :func:`kovrod.targets.tagged`); ``None`` when no report carries one (not audited).

    >>> paper_tag("4.1a") is None
    True
    """
    return next((report.tags[number] for report in reports if number in report.tags), None)


def paper_number(number: str, reports: Sequence[Report] = ()) -> tuple[str, bool]:
    """The tag of a derived equation corresponding to the printed ``number``: the paper's number
    when the audit says it agrees, otherwise (or when no report carries its tag) the number with a prime
    (and ``False``)."""
    tag = paper_tag(number, reports)
    agrees = tag is not None and tag.agrees
    return (number if agrees else number + "′"), agrees


def _equation_tag(number: str, reports: Sequence[Report]) -> str:
    if not number:
        return ""
    tag = paper_tag(number, reports)
    if tag is None:
        return f"   [({number}′): not audited in this report]"
    if tag.agrees:
        return f"   [paper ({number})]"
    if not tag.claim:
        return f"   [({number}′): the paper has no audited equation ({number})]"
    return f"   [({number}′): the paper prints ({number}) as {say(tag.printed)}]"


def _check_line(check: Check) -> str:
    subjects = ", ".join(check.subjects)
    role = "" if check.role == "claim" else f" [{check.role}]"
    line = f"   [{check.status}]{role} {check.kind} ({subjects}): {check.claim}"
    evidence = f"      {check.method}: {check.detail}"
    if check.witness is not None:
        evidence += "; witness " + (", ".join(f"{k} = {say(v)}" for k, v in check.witness.items()) or "every point")
    if check.numeric is not None:
        n = check.numeric
        verdict = "agrees" if n.agrees else "DISAGREES"
        points = f"{n.points} random point{'s' if n.points != 1 else ''}"
        evidence += f"\n      mpmath, {n.dps} digits, {points}: {n.quantity} {n.max_abs} ({verdict})"
    return line + "\n" + evidence


def _table_text(table: Table) -> list[str]:
    widths = [max(len(row[i]) for row in (table.header, *table.rows)) for i in range(len(table.header) - 1)]
    if sum(widths) > 100:  # too wide for columns: one block per row
        return [line for row in table.rows for line in
                [f"   {row[0]}"] + [f"       {h}: {c}" for h, c in zip(table.header[1:], row[1:])]]

    def line(cells: Sequence[str]) -> str:
        return "   " + "  ".join(c.ljust(w) for c, w in zip(cells, widths)) + "  " + cells[-1]
    return [line(table.header), line(["-" * w for w in widths] + ["-" * len(table.header[-1])])] + [
        line(row) for row in table.rows]


# outcome -> (one, several): the words of the summary line.
_WORDS = {"proved": ("proved", "proved"),
          "paper claim that differs": ("paper claim that differs", "paper claims that differ"),
          "negative control refuted as designed": ("negative control refuted as designed",
                                                   "negative controls refuted as designed"),
          "undecided": ("undecided", "undecided"),
          "test finding": ("test finding", "test findings"),
          "refuted claim": ("claim refuted", "claims refuted"),  # the witness, where there is one, is on the check
          "negative control not refuted": ("negative control not refuted (a defect)",
                                           "negative controls not refuted (a defect)")}


def summary_line(checks: Iterable[Check]) -> str:
    """``N checks: p proved, d paper claims that differ, c negative controls refuted as designed, u undecided``
    (and what the tests found, any unexpected refutation or control that held).

    >>> from kovrod.core.checks import Check
    >>> found = Check("exponents", ["balance 1"], "integer exponents", "refuted", "symbolic", "1/2", role="finding",
    ...               extra={"finding": "no Painlevé property"})
    >>> summary_line([found, found])
    '2 checks: 0 proved, 0 paper claims that differ, 0 negative controls refuted as designed, 0 undecided, 2 test findings (no Painlevé property)'
    """
    checks = list(checks)
    outcomes = [outcome(c) for c in checks]
    counts = {name: outcomes.count(name) for name in OUTCOMES}
    parts = [f"{counts[name]} {_WORDS[name][counts[name] != 1]}" for name in OUTCOMES
             if OUTCOMES.index(name) < 4 or counts[name]]
    found = list(dict.fromkeys(str(c.extra["finding"]) for c, o in zip(checks, outcomes)
                               if o == "test finding" and "finding" in c.extra))
    if found:
        index = [name for name in OUTCOMES if OUTCOMES.index(name) < 4 or counts[name]].index("test finding")
        parts[index] += " (" + "; ".join(found) + ")"
    return f"{len(outcomes)} check{'s' * (len(outcomes) != 1)}: " + ", ".join(parts)


def to_text(reports: Sequence[Report]) -> str:
    """A readable derivation per target, then a one-line summary of the verdicts."""
    lines: list[str] = []
    for report in reports:
        header = f"== {report.target}"
        if report.title:
            header += f": {report.title}"
        if report.parameters:
            header += f" ({parameters_text(report.parameters)})"
        lines.append(header + " ==")
        for step in report.steps:
            lines.append(f"-- {step.title}")
            if step.text:
                lines.extend(f"   {line}" for line in step.text.splitlines())
            width = max((len(say(e.lhs)) for e in step.equations), default=0)
            for equation in step.equations:
                note = f"   [{equation.note}]" if equation.note else ""
                joiner = ":" if isinstance(equation.rhs, sp.Eq) else " ="
                lines.append(f"   {say(equation.lhs).rjust(width)}{joiner} {say(equation.rhs)}"
                             f"{_equation_tag(equation.number, reports)}{note}")
            if step.table is not None:
                lines.extend(_table_text(step.table))
            lines.extend(_check_line(check) for check in step.checks)
        lines.append("")
    lines.append(summary_line(check for report in reports for check in report.checks))
    return "\n".join(lines)


__all__ = ["all_checks", "jsonable", "schema", "paper_number", "paper_tag", "parameters_text", "report_dict", "say",
           "summary_counts", "summary_line", "to_json", "to_text"]
