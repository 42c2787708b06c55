"""The output formats of ``python -m kovrod.derive``: one rendering of a list of reports, by name.

Text comes from :mod:`kovrod.report.model`, JSON from :mod:`kovrod.report.export`, LaTeX from
:mod:`kovrod.report.latex` (which reads the text helpers of ``model``): the choice of one lives above them all.

>>> from kovrod.report.model import Report, Step
>>> render([Report("demo", {}, [Step("Step")])], "text").splitlines()[1]
'-- Step'
"""

from __future__ import annotations

from collections.abc import Iterable

from kovrod.core.errors import InputError
from kovrod.report.export import to_json
from kovrod.report.model import Report, to_text


def render(reports: Iterable[Report], fmt: str) -> str:
    """Render reports in ``fmt`` (``text``, ``json`` or ``latex``: a standalone document)."""
    reports = list(reports)
    if fmt == "text":
        return to_text(reports) + "\n"
    if fmt == "json":
        return to_json(reports)
    if fmt == "latex":  # LaTeX is loaded only when asked for
        from kovrod.report.latex import document

        return document(reports)
    raise InputError(f"unknown format {fmt!r}; expected text, json or latex")


__all__ = ["render"]
