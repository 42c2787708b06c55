"""The paper's claims (4.1a-f) derived from the vector form of the static rod (:mod:`kovrod.models.kirchhoff`)."""

from __future__ import annotations

import sympy as sp
from typing import TYPE_CHECKING

from kovrod.core.params import stiffness
from kovrod.core.poly import expanded
from kovrod.core.symbols import DSTATE, STATE
from kovrod.core.system import canonical_form
from kovrod.models.kirchhoff import balance_equations

if TYPE_CHECKING:
    from kovrod.paper.audit import Row


def audit_rows() -> list[Row]:
    """The paper's (4.1 a-f) against the derived balance laws (symbolic a, b).

    A printed equation that isolates a force component (``g1 = ...``) is
    compared with the derived row solved for it; one printed as ``... = 0`` is
    compared after dividing both by the coefficient of the derivative.
    """
    from dataclasses import replace

    from kovrod.paper.audit import compare
    from kovrod.paper.claims import CLAIMS

    rows = []
    for number, derived in zip(("4.1a", "4.1b", "4.1c", "4.1d", "4.1e", "4.1f"), balance_equations(*stiffness())):
        printed = CLAIMS[number].expr
        if printed.lhs in STATE:
            solved = canonical_form(printed.lhs - derived / sp.diff(derived, printed.lhs))  # linear in it
            printed_side, derived_side = printed.rhs, solved
            shown = sp.Eq(printed.lhs, expanded(solved), evaluate=False)  # shown, not decided
        else:
            residual = printed.lhs - printed.rhs
            (derivative,) = [x for x in DSTATE if residual.has(x)]
            printed_side, derived_side = residual / residual.coeff(derivative), derived / derived.coeff(derivative)
            shown = sp.Eq(derived, 0, evaluate=False)
        rows.append(replace(compare(number, printed_side, derived_side, via="projected balance laws"), derived=shown))
    return rows
