"""The paper's claims (3.2), (3.3a-d) derived from the integrals (:mod:`kovrod.analysis.integrals`)."""

from __future__ import annotations

import sympy as sp
from typing import TYPE_CHECKING

from kovrod.analysis.integrals import conservation_check, conservation_conditions
from kovrod.models.kirchhoff import static_system
from kovrod.models.poisson import casimirs, hamiltonian
from kovrod.core.symbols import a, b

if TYPE_CHECKING:
    from kovrod.paper.audit import Row


def audit_rows() -> list[Row]:
    """The paper's (3.2) and (3.3 a-d) against the energy, the Casimirs and the conservation conditions."""
    from kovrod.paper.audit import Row, compare
    from kovrod.paper.claims import CLAIMS

    half, one = CLAIMS["3.2"].expr
    candidates = kovalevskaya_candidates()
    rows = [
        compare("3.3a", candidates["C1"], 2 * hamiltonian(half, one), via="2H at (1/2, 1)"),
        compare("3.3b", candidates["C2"], casimirs(half, one)["|g|^2"], via="Casimir |g|^2"),
        compare("3.3c", candidates["C3"], casimirs(half, one)["m.g"], via="Casimir m.g at (1/2, 1)"),
    ]
    points = conservation_conditions(candidates["C4"], [a, b], static_system())
    derived_points = [(p[a], p[b]) for p in points]
    check = conservation_check("C4", candidates["C4"], static_system(half, one))
    if derived_points == [(half, one)] and check.status == "proved":
        rows.append(Row("3.3d", "agrees", derived_points[0],
                        "conserved exactly at (a, b) = (1/2, 1) and at no other positive (a, b)", check,
                        "conservation conditions of the printed C4"))
        rows.append(Row("3.2", "agrees", derived_points[0], "the only positive (a, b) conserving (3.3 d)", check,
                        "conservation conditions of the printed C4"))
    else:
        rows.append(Row("3.3d", "differs", derived_points, f"the printed C4 is conserved at {derived_points}", check,
                        "conservation conditions of the printed C4"))
    return rows


def kovalevskaya_candidates() -> dict[str, sp.Expr]:
    """The paper's printed integrals (3.3 a-d), taken from :mod:`kovrod.paper.claims` as claims to check."""
    from kovrod.paper.claims import CLAIMS

    return {f"C{i}": CLAIMS[f"3.3{letter}"].expr for i, letter in enumerate("abcd", 1)}
