"""Reports: what a target of ``python -m kovrod.derive`` returns, and their text form.

A :class:`Report` is a short derivation: a list of :class:`Step` (a title, a
sentence, equations, checks) plus ``data``, the structured payload of the
JSON output.  Every renderer (text here, JSON in :mod:`kovrod.report.export`, LaTeX,
notebooks) reads the same records, so they cannot disagree; the text is what ``print(report)``
shows, so it lives beside the records (no renderer is imported back).  Text never shows a
Python repr: values are said through :func:`say`.

>>> import sympy as sp
>>> x = sp.Symbol("x")
>>> r = Report("demo", {"a": sp.Rational(1, 2)}, [Step("One step", equations=[Equation("y", x + 1)])])
>>> r.checks
[]
>>> r.tags  # the paper's tags of numbered equations come from the paper layer (kovrod.targets.tagged)
{}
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

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import mpmath
import sympy as sp

from kovrod.core.checks import OUTCOMES, Check, outcome
from kovrod.core.params import Exact


@dataclass(frozen=True)
class Query:
    """What the user asked for: exact parameters (``None`` = symbolic) and target options."""

    a: Exact | None = None
    b: Exact | None = None
    c: Exact | None = None
    weight: int | None = None
    budget: float | None = None
    branch: str | None = None
    nu: Exact | None = None
    tau: Exact | None = None


@dataclass(frozen=True)
class Equation:
    """``lhs = rhs``, optionally labelled with the paper's equation number."""

    lhs: sp.Expr | str
    rhs: Any
    number: str = ""
    note: str = ""


@dataclass(frozen=True)
class Table:
    """A table of plain-text cells (e.g. the audit), rendered aligned in text and as a longtable in LaTeX."""

    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class Tag:
    """How an equation labelled with the paper's ``number`` is tagged, as the paper layer decided it.

    ``agrees``: the audit says every route agrees (the paper's number is shown); otherwise the number
    gets a prime, and ``claim`` says whether the paper prints an audited equation of that number
    (``printed``: its transcription, ``latex``: the paper's LaTeX).  Renderers read tags, never the paper.
    """

    agrees: bool
    claim: bool = False
    printed: Any = None
    latex: str = ""


@dataclass
class Step:
    """One step of a derivation: what was done, what came out, what was checked."""

    title: str
    text: str = ""
    equations: list[Equation] = field(default_factory=list)
    checks: list[Check] = field(default_factory=list)
    table: Table | None = None


@dataclass
class Report:
    """The result of one target."""

    target: str
    parameters: dict[str, Any]
    steps: list[Step]
    data: dict[str, Any] = field(default_factory=dict)
    title: str = ""
    tags: dict[str, Tag] = field(default_factory=dict)  # number -> tag, set by kovrod.targets.tagged

    def __str__(self) -> str:
        """The report as ``python -m kovrod.derive`` prints it (``print(rod.classify())``)."""
        return to_text([self])

    @property
    def checks(self) -> list[Check]:
        """Every check of every step, in order, each once (a check shown in two steps counts once)."""
        seen: dict[int, Check] = {}
        for step in self.steps:
            for check in step.checks:
                seen.setdefault(id(check), check)
        return list(seen.values())


@lru_cache(maxsize=4096)
def _str(expr: sp.Basic) -> str:
    """``str(expr)``, remembered: reports show the same expressions in several places (a claim's
    transcription in the audit table and beside its derivation, a System's right-hand sides...).
    Equal sympy trees are equal argument by argument, so they print alike."""
    return str(expr)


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


__all__ = ["Equation", "Query", "Report", "Step", "Table", "Tag", "say", "parameters_text", "paper_tag", "paper_number",
           "summary_line", "to_text"]
