"""The JSON rendering of reports (text in :mod:`kovrod.report.model`, LaTeX in :mod:`kovrod.report.latex`, the
choice of one in :mod:`kovrod.report.formats`).  Output is deterministic.

JSON follows one rule for numbers: exact values (sympy numbers and expressions) are
strings in sympy's ``str`` form, measured values (floats) are JSON numbers,
a value computed at more than double precision is ``{"value": its decimal
string, "dps": its digits}`` (:func:`decimal`; a JSON number would round it to
a double), counts and settings are JSON integers.  Each check appears once, in its
target's ``checks`` list, with a stable ``id`` (``target:n``); every other
place that refers to it holds that id.

>>> import sympy as sp
>>> from kovrod.report.model import Report, Step, Equation
>>> x = sp.Symbol("x")
>>> jsonable(Report("demo", {"a": sp.Integer(1)}, [Step("Step", equations=[Equation("y", x**2)])]).parameters)
{'a': '1'}
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import mpmath
import sympy as sp

from kovrod.core.version import __version__
from kovrod.core.checks import OUTCOMES, Check, outcome, summary
from kovrod.report.model import Report, _str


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


__all__ = ["all_checks", "jsonable", "schema", "report_dict", "summary_counts", "to_json"]
