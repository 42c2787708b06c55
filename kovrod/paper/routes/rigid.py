"""The paper's claims (1.1a)-(1.6) derived from the rigid body (:mod:`kovrod.models.rigid`)."""

from __future__ import annotations

import sympy as sp

from kovrod.core.poly import expanded
from kovrod.core.symbols import I1, I3, X3
from kovrod.core.system import System
from kovrod.models.rigid import (_expanded_real, _in_span, balance_equations, euler_poisson, integrals,
                                 kinetic_integrals, kovalevskaya_integral, linear_integrals)


def _span_row(number: str, basis: list[sp.Expr], system: System, what: str):
    from kovrod.paper.audit import Row
    from kovrod.analysis.integrals import conservation_check
    from kovrod.paper.claims import CLAIMS

    printed = expanded(CLAIMS[number].expr)
    check = conservation_check(f"eq. {number}", printed, system)
    inside = _in_span(printed, basis)
    if check.status == "proved" and inside:
        return Row(number, "agrees", basis, f"the printed integral lies in the span of the derived {what}", check)
    return Row(number, "differs", basis, f"derived {what}: {basis}; printed conserved: {check.status}", check)


def audit_rows() -> list:
    """Rows for (1.1a), (1.1b), (1.2a-c), (1.3)-(1.6): the print against the derivation."""
    from kovrod.paper.audit import Row, compare
    from kovrod.analysis.integrals import conservation_check
    from kovrod.paper.claims import CLAIMS

    rows = []
    equations = balance_equations()
    printed_1a = CLAIMS["1.1a"].expr
    printed_1a = list(printed_1a.lhs - printed_1a.rhs)
    printed_1b = CLAIMS["1.1b"].expr
    printed_1b = list(printed_1b.lhs - printed_1b.rhs)
    rows.append(compare("1.1a", printed_1a, list(equations[:3])))
    rows.append(compare("1.1b", printed_1b, list(equations[3:])))
    derived = integrals()
    for number, name in (("1.2a", "C1"), ("1.2b", "C2"), ("1.2c", "C3")):
        row = compare(number, CLAIMS[number].expr, derived[name])
        if row.status == "differs":
            along = conservation_check(f"eq. {number} as printed", CLAIMS[number].expr, euler_poisson())
            row = Row(number, "differs", derived[name],
                      f"{row.difference}; the printed form is not conserved along (1.1) as printed "
                      f"({along.status}: {along.detail}); with z1 pointing up it would be, but then "
                      "(1.1a), (1.6) and (3.1) change sign", along)
        rows.append(row)
    symmetric = linear_integrals((I1, I1, I1), None)
    rows.append(_span_row("1.3", symmetric, euler_poisson((I1, I1, I1), None),
                          "linear integrals of the spherical top I1 = I2 = I3"))
    rows.append(_span_row("1.4", kinetic_integrals(), euler_poisson(None, (0, 0, 0)),
                          "quadratic integrals in kappa of the free top X = 0"))
    rows.append(_span_row("1.5", linear_integrals((I1, I1, I3), (0, 0, X3)),
                          euler_poisson((I1, I1, I3), (0, 0, X3)), "linear integrals of the Lagrange top"))
    printed = _expanded_real(CLAIMS["1.6"].expr)
    derived_16 = kovalevskaya_integral()
    row = compare("1.6", printed, derived_16.xreplace({I3: 1}), renaming="I3 = 1 (time unit); derived: X1 -> X1/I3")
    rows.append(Row("1.6", row.status, derived_16,
                    "the print takes I3 = 1: the derived integral has X1/I3 where the print has X1; "
                    "at I3 = 1 they are equal" if row.status == "equivalent-up-to" else row.difference, row.check))
    return rows
