"""The paper audit: each printed claim of :mod:`kovrod.paper.claims` against what the code derives.

Each module that derives something the paper prints provides ``audit_rows()
-> list[Row]``; :func:`audit` collects them and marks every claim no module
covers as ``not-checked``.  A row's status is one of

* ``agrees``: derived and printed are equal (canonical form) under the stated assumptions;
* ``differs``: they are not, with the derived form beside the printed one and
  the smallest description of the difference (a sign, a factor, ...);
* ``equivalent-up-to``: equal after an explicit, stated renaming or rescaling;
* ``not-checked``: with the reason.

>>> import sympy as sp
>>> x = sp.Symbol("x")
>>> describe_difference(-x, x)
'sign: printed = -(derived)'
>>> describe_difference(x + 1, x - 1)
'sign of the term 1: printed +(1), derived -(1)'
>>> compare("demo", printed=2 * x, derived=x).status
'differs'
"""

from __future__ import annotations

import functools
import importlib
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from dataclasses import replace as dc_replace
from typing import Any, Literal

import sympy as sp

from kovrod.core.errors import InternalError
from kovrod.core.parse import expression
from kovrod.core.checks import Check, identity_check
from kovrod.report.model import Tag
from kovrod.core.poly import expanded, factor
from kovrod.core.system import canonical_form

RowStatus = Literal["agrees", "differs", "equivalent-up-to", "not-checked"]

# The route modules (kovrod.paper.routes.<deriving module>), each with the claims its ``audit_rows()`` covers (in its order).
# A tag lookup (:func:`rows_for`) derives only the modules that cover the claim asked for.
SOURCES: dict[str, tuple[str, ...]] = {
    "kovrod.paper.routes.kirchhoff": ("4.1a", "4.1b", "4.1c", "4.1d", "4.1e", "4.1f"),
    "kovrod.paper.routes.integrals": ("3.3a", "3.3b", "3.3c", "3.3d", "3.2"),
    "kovrod.paper.routes.twistless": ("2.2", "4.2", "4.3a", "4.3b", "4.3c", "4.4", "4.4'", "4.5", "4.6'", "4.6"),
    "kovrod.paper.routes.waves": ("5.1a", "5.1b", "5.2", "5.3", "5-loc"),
    "kovrod.paper.routes.rigid": ("1.1a", "1.1b", "1.2a", "1.2b", "1.2c", "1.3", "1.4", "1.5", "1.6"),
    "kovrod.paper.routes.analogy": ("3.1", "3.2", "3.2'", "3.3a", "3.3b", "3.3c", "3.3d"),
    "kovrod.paper.routes.cases": ("4.1-list", "fig6"),
    "kovrod.paper.routes.sections": ("2.10",),
    "kovrod.paper.routes.scaling": ("2.6", "2.7", "2.8-a", "2.9", "2.9-circle", "2.8-b", "4-meet", "3-table1"),
}


@dataclass(frozen=True)
class Row:
    """One printed claim compared with its derivation."""

    number: str
    status: RowStatus
    derived: Any
    difference: str = ""
    check: Check | None = None
    via: str = ""
    route: str = ""  # the deriving module (``integrals``, ``analogy``...), set by :func:`rows_for`


def _sides(value: Any) -> list[sp.Expr]:
    """The expressions compared: an equation ``lhs = rhs`` as ``rhs - lhs``, so that for equations solved
    for the same quantity (``g3 = P`` printed, ``g3 = D`` derived) printed minus derived is ``P - D``."""
    if isinstance(value, sp.Eq):
        return [value.rhs - value.lhs]
    if isinstance(value, sp.MatrixBase):
        return list(value)
    if isinstance(value, (list, tuple)):
        return [e for v in value for e in _sides(v)]
    return [expression(value)]


def describe_difference(printed: Any, derived: Any) -> str:
    """The smallest description of how ``printed`` differs from ``derived``.

    Recognises an overall sign, a constant factor, and otherwise gives the
    difference ``printed - derived`` in canonical form.
    """
    p, d = _sides(printed), _sides(derived)
    if len(p) != len(d):
        return f"printed has {len(p)} components, derived has {len(d)}"
    parts = []
    for i, (x, y) in enumerate(zip(p, d)):
        delta = canonical_form(x - y)
        if delta == 0:
            continue
        label = f"component {i + 1}: " if len(p) > 1 else ""
        total = canonical_form(x + y)
        if total == 0:
            parts.append(f"{label}sign: printed = -(derived)")
            continue
        # Canonical forms name only the symbols they depend on: x = r y (r != +-1) makes x - y and x + y
        # depend on the same ones, and 2 t = x - y needs the term t to hold all of those.
        ratio = canonical_form(x / y) if y != 0 and delta.free_symbols == total.free_symbols else None
        if ratio is not None and ratio.is_number:
            parts.append(f"{label}factor: printed = {ratio} * (derived)")
            continue
        flipped = [t for t in sp.Add.make_args(expanded(x))
                   if delta.free_symbols <= t.free_symbols and canonical_form(2 * t - delta) == 0]
        if flipped:
            parts.append(f"{label}sign of the term {flipped[0]}: printed +({flipped[0]}), derived -({flipped[0]})")
            continue
        parts.append(f"{label}printed - derived = {factor(delta)}")
    return "; ".join(parts) if parts else "none"


def compare(number: str, printed: Any, derived: Any, *, renaming: str = "",
            residuals: Sequence[sp.Expr] | None = None, via: str = "", describe: bool = True) -> Row:
    """Compare a printed claim with a derived expression (both sympy, same shape).

    ``residuals`` overrides the default residuals ``printed - derived`` (e.g.
    when equality holds only modulo the equations of motion).  A proved
    equality is ``agrees``, or ``equivalent-up-to`` when a ``renaming`` was
    needed (say which); a refuted one ``differs``; an undecided one (not a
    rational identity, no witness) is ``not-checked`` with the check's detail.  ``via`` names the
    route of the derivation when a claim is checked more than one way.  ``describe=False`` leaves
    the difference of a ``differs`` row empty, for a caller that words it itself.
    """
    if residuals is None:
        residuals = [x - y for x, y in zip(_sides(printed), _sides(derived))]
        if len(_sides(printed)) != len(_sides(derived)):
            return Row(number, "differs", derived, describe_difference(printed, derived), via=via)
    check = identity_check("equivalent", [number], f"printed ({number}) = derived", list(residuals),
                           role="paper comparison")
    if check.status == "proved":
        return Row(number, "equivalent-up-to" if renaming else "agrees", derived, renaming, check, via)
    if check.status == "undecided":
        return Row(number, "not-checked", derived, f"undecided: {check.detail}", check, via)
    return Row(number, "differs", derived, describe_difference(printed, derived) if describe else "", check, via)


@functools.cache
def source_rows(name: str) -> tuple[Row, ...]:
    """The rows of one module of :data:`SOURCES`, derived once per process (rows are immutable).

    Raises ``KeyError`` for a row of a claim the module does not declare in :data:`SOURCES`.

    >>> tuple(row.number for row in source_rows("kovrod.paper.routes.kirchhoff"))[:2]
    ('4.1a', '4.1b')
    """
    from kovrod.paper.claims import CLAIMS

    rows = tuple(importlib.import_module(name).audit_rows())
    for row in rows:
        if row.number not in CLAIMS:
            raise InternalError(f"{name}.audit_rows() names unknown claim {row.number!r}")
        if row.number not in SOURCES[name]:
            raise InternalError(f"{name}.audit_rows() gives claim {row.number!r}, which SOURCES does not list for it")
    return rows


def rows_for(number: str) -> list[Row]:
    """The audit's rows of the claim ``number``: only the modules that cover it are derived.

    In the order of :data:`SOURCES`; a claim no module covers has one ``not-checked`` row, a
    number that is no claim has none.

    >>> tuple((row.status, row.via) for row in rows_for("4.1e"))
    (('differs', 'projected balance laws'),)
    """
    from kovrod.paper.claims import CLAIMS

    if number not in CLAIMS:
        return []
    found = [dc_replace(row, route=name.rsplit(".", 1)[1]) for name, numbers in SOURCES.items() if number in numbers
             for row in source_rows(name) if row.number == number]
    return found or [Row(number, "not-checked", None, "no derivation of this claim yet")]


def audit() -> list[Row]:
    """Every claim of :data:`kovrod.paper.claims.CLAIMS`, compared wherever a module derives it.

    A claim checked by several routes has several rows (in the order of
    :data:`SOURCES`); a claim no module covers has one ``not-checked`` row.
    Each module's rows are derived once per process (:func:`source_rows`).
    """
    from kovrod.paper.claims import CLAIMS

    return [row for number in CLAIMS for row in rows_for(number)]


def label(row: Row, rows: Sequence[Row]) -> str:
    """How a row is named in the table: its claim's number, with the deriving route when the claim has several rows.

    >>> rows = rows_for("3.2")
    >>> tuple(label(row, rows) for row in rows)
    ('3.2 (integrals)', '3.2 (analogy)')
    """
    several = sum(other.number == row.number for other in rows) > 1
    return f"{row.number} ({row.route})" if several and row.route else row.number


def paper_status(number: str) -> str:
    """The audit's verdict on the printed equation ``number``, over every route that derives it.

    ``agrees`` when every route agrees or is equivalent up to a stated renaming; otherwise the first
    status of the last route that does not (``differs``, ``not-checked``).  Only the modules deriving it are audited
    (:func:`rows_for`, each module once per process).

    >>> paper_status("4.1a"), paper_status("4.1e")
    ('agrees', 'differs')
    """
    rows = rows_for(number)
    status = "agrees" if rows else "not-checked"
    for row in rows:
        if row.status not in ("agrees", "equivalent-up-to"):
            status = row.status
    return status


def tags(numbers: Iterable[str]) -> dict[str, Tag]:
    """The tags of derived equations labelled with the paper's ``numbers``: what the renderers show.

    >>> tags(["4.1a"])["4.1a"].agrees, tags(["4.1e"])["4.1e"].claim
    (True, True)
    """
    from kovrod.paper.claims import CLAIMS

    return {number: Tag(paper_status(number) == "agrees", number in CLAIMS,
                        CLAIMS[number].expr if number in CLAIMS else None,
                        CLAIMS[number].printed if number in CLAIMS else "")
            for number in dict.fromkeys(numbers) if number}


__all__ = ["Row", "RowStatus", "SOURCES", "audit", "compare", "describe_difference", "label", "paper_status", "rows_for", "source_rows", "tags"]
