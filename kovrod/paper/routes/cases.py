"""The paper's list of integrable cases and Fig. 6 derived from the rigid-body cases (:mod:`kovrod.analysis.cases`)."""

from __future__ import annotations

import sympy as sp
from functools import cache

from kovrod.analysis.cases import _points, _primitive, _solved, Case, CASES, convert, same_curve
from kovrod.core.symbols import a, b

from kovrod.core.parse import expression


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


def printed_conditions(case: Case) -> dict[str, list]:
    """The paper's printed condition for ``case`` (from :mod:`kovrod.paper.claims`), as points and curves."""
    from kovrod.paper.claims import CLAIMS

    if case.printed is None:
        return {"points": [], "curves": []}
    if "+" in case.printed:
        parts = [printed_conditions(Case(case.name, "", (), "", "", "complete", "", p)) for p in case.printed.split("+")]
        return {"points": [x for part in parts for x in part["points"]],
                "curves": [x for part in parts for x in part["curves"]]}
    number, _, key = case.printed.partition(":")
    value = CLAIMS[number].expr
    if key:
        value = value[key]
    if isinstance(value, sp.Eq):
        lhs = value.lhs - value.rhs
        factors = [f for f, _ in sp.factor_list(lhs)[1] if f.free_symbols <= {a, b}]
        return {"points": [], "curves": [_primitive(sp.Mul(*factors))]}
    if all(expression(v).is_number for v in value):
        return {"points": [tuple(expression(v) for v in value)], "curves": []}
    if len(value) >= 2:
        (solution,) = _points(list(value))
        return {"points": [(solution[a], solution[b])], "curves": []}
    return {"points": [], "curves": [_primitive(value[0])]}


@cache
def compare_with_print(case: Case) -> dict:
    """The catalogue row: derived (a, b) conditions beside the printed ones and whether they agree.

    Cached (the catalogue and the audit both need it): the row must not be modified.
    """
    derived = convert(case)
    printed = printed_conditions(case)
    printed_curves = printed["curves"]
    missing = [c for c in derived.curves if not any(same_curve(c, p) for p in printed_curves)]
    extra = [p for p in printed_curves if not any(same_curve(c, p) for c in derived.curves)]
    points_match = sorted(map(str, derived.points)) == sorted(map(str, printed["points"]))
    if case.printed is None:
        agrees, difference = None, "not printed in section 4.1 / Fig. 6"
    elif not case.relations:
        agrees, difference = None, "no rigid-body condition to convert; nothing derived"
    elif case.from_print:
        same = points_match and not missing and not extra
        agrees, difference = None, ("by construction: the rigid-body relation was inferred from the printed curve, "
                                    f"so the conversion {'returns it' if same else 'does not even return it'}")
    else:
        agrees = points_match and not missing and not extra
        parts = []
        if missing:
            parts.append("derived but not printed: " + "; ".join(f"{c} = 0 (b = {_solved(c)})" for c in missing))
        if extra:
            parts.append("printed but not derived: " + "; ".join(f"{p} = 0" for p in extra))
        if not points_match:
            parts.append(f"points: derived {derived.points}, printed {printed['points']}")
        difference = "; ".join(parts) if parts else "none"
    return {
        "name": case.name,
        "rigid_body": case.rigid_body,
        "centre_of_mass": case.centre,
        "restriction": case.restriction,
        "integrability": case.integrability,
        "source": case.source,
        "evidence": case.evidence,
        "curves": derived.curves,
        "points": derived.points,
        "branches": derived.branches,
        "printed": {"claim": case.printed, **printed},
        "agrees": agrees,
        "difference": difference,
    }


def catalogue() -> list[dict]:
    """Every case of :data:`CASES` converted and compared with the print."""
    return [compare_with_print(case) for case in CASES.values()]
