"""The paper's scaling claims (2.6)-(2.9), Table 1 derived from :mod:`kovrod.models.scaling`."""

from __future__ import annotations

import sympy as sp

from kovrod.models.scaling import (circle_scaled_radius, dimension, E, FACTORS, FORCE, I1, I2, J, L, M, MOMENT, mu,
                                   scaled_inertia, scaled_law, SCALES, T)


def _worded(row, difference: str):
    """``row`` with its difference said in the section's words when it ``differs``."""
    from dataclasses import replace

    return replace(row, difference=difference) if row.status == "differs" else row


def audit_rows() -> list:
    """The prose of section 2.3 and the remarks on special points, against the derivations."""
    from kovrod.paper.audit import compare
    from kovrod.analysis.cases import CASES, convert, steklov_meeting_point
    from kovrod.paper.claims import CLAIMS

    rows = []
    targets = {"[L]": L, "[T]": T, "[m]": M}
    residuals = [dimension(SCALES[name]) / unit - 1 for name, unit in targets.items()]
    rows.append(compare("2.6", tuple(targets.values()), tuple(dimension(SCALES[n]) for n in targets),
                        residuals=residuals))
    units = {"d/ds": 1 / L, "k": 1 / L, "d2/dt2": 1 / T**2, "g": FORCE, "m": MOMENT}
    derived = tuple(dimension(FACTORS[n]) for n in units)
    rows.append(compare("2.7", tuple(units.values()), derived,
                        residuals=[d / u - 1 for d, u in zip(derived, units.values())]))
    law, inertia = scaled_law(), scaled_inertia()
    rows.append(_worded(compare("2.8-a", CLAIMS["2.8-a"].expr, law[1], describe=False),
                        f"(2.4) scaled by (2.7) gives a = {law[1]} (the inertia term of (2.3b) gives the same "
                        f"{inertia[0]}); the sentence says I1/I2"))
    # With d1 carrying the larger bending stiffness (I1 >= I2), 1 - a = (I1 - I2)/I1 >= 0: (2.9) holds.
    rows.append(compare("2.9", CLAIMS["2.9"].expr, 1 - law[1], residuals=[(1 - law[1]) - (I1 - I2) / I1]))
    rows.append(compare("2.9-circle", CLAIMS["2.9-circle"].expr, circle_scaled_radius()))
    # (2.10) at A = B against b = mu J/(E I1) for the circle (2.5), J = 2 I1, with mu = E/(2(1 + sigma)).
    from kovrod.paper.claims import sigma as poisson

    circle_b = law[2].xreplace({J: 2 * I1, mu: E / (2 * (1 + poisson))})
    rows.append(compare("2.8-b", CLAIMS["2.8-b"].expr, circle_b,
                        via="b = mu J/(E I1) from (2.4) and (2.7), at J = 2 I1 (2.5)"))
    kovalevskaya = [tuple(p) for p in convert(CASES["Kovalevskaya"]).points]
    meeting = steklov_meeting_point()
    printed = CLAIMS["4-meet"].expr
    # The printed point is a Kovalevskaya point iff its distance to one of the derived points is zero.
    distance = sp.Mul(*((printed[0] - p[0]) ** 2 + (printed[1] - p[1]) ** 2 for p in kovalevskaya))
    rows.append(_worded(compare("4-meet", printed, meeting["point"], residuals=[distance], describe=False,
                                via="the catalogue's Kovalevskaya points "
                                + ", ".join(f"({p[0]}, {p[1]})" for p in kovalevskaya)), meeting["reading"]))
    # Table 1 (Kirchhoff's analogy): d3 along the top's symmetry axis, a and b the moments orthogonal to and along
    # d3 scaled by I1 as in the derived (2.8c).  Kovalevskaya's top I1 = I2 = 2 I3.
    top = (2, 2, 1)
    table1 = (sp.Rational(top[1], top[0]), sp.Rational(top[2], top[0]))
    rows.append(_worded(compare("3-table1", CLAIMS["3-table1"].expr, table1, describe=False),
                        f"Table 1 with the derived a = I2/I1, b = I3/I1 gives {table1} for I1 = I2 = 2 I3; (1, 2) "
                        "needs b = I1/I3, the inverse convention of the sentence after (2.8)"))
    return rows
