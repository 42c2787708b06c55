"""Reports: what a target of ``python -m kovrod.derive`` returns.

A :class:`Report` is a short derivation: a list of :class:`Step` (a title, a
sentence, equations, checks) plus ``data``, the structured payload of the
JSON output.  Every renderer (text, JSON, LaTeX, notebooks) reads the same
records, so they cannot disagree.

>>> import sympy as sp
>>> x = sp.Symbol("x")
>>> r = Report("demo", {"a": sp.Rational(1, 2)}, [Step("One step", equations=[Equation("y", x + 1)])])
>>> r.checks
[]
>>> r.tags  # the paper's tags of numbered equations come from the paper layer (kovrod.targets.tagged)
{}
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from kovrod.core.checks import Check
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
        from kovrod.report.export import to_text

        return to_text([self])

    @property
    def checks(self) -> list[Check]:
        """Every check of every step, in order, each once (a check shown in two steps counts once)."""
        seen: dict[int, Check] = {}
        for step in self.steps:
            for check in step.checks:
                seen.setdefault(id(check), check)
        return list(seen.values())


__all__ = ["Equation", "Query", "Report", "Step", "Table", "Tag"]
