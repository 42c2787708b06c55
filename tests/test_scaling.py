"""Section 2.3's scales and the prose claims derived from the printed (2.3b), (2.4)-(2.7), Table 1."""

import sympy as sp

from kovrod.models import scaling
from kovrod.paper.audit import compare
from kovrod.paper.routes.scaling import audit_rows as scaling_rows
from kovrod.models.scaling import FACTORS, SCALES, E, I1, I2, J, L, M, T, area, dimension, mu, rho


def test_scales_have_the_dimensions_the_prose_gives():
    """By hand: I1/A is L^4/L^2; rho I1/(E A) = (M L^-3 L^4)/(M L^-1 T^-2 L^2) = T^2; rho sqrt(A I1) = M L^-3 L^3."""
    assert [dimension(SCALES[n]) for n in ("[L]", "[T]", "[m]")] == [L, T, M]
    assert dimension(FACTORS["g"]) == M * L / T**2 and dimension(FACTORS["m"]) == M * L**2 / T**2
    assert dimension(sp.sqrt(I1)) == L**2  # a wrong scale is caught (positive control)


def test_scaled_constitutive_law_and_inertia_give_a_equal_I2_over_I1():
    """(2.4) m = E I1 k1 d1 + E I2 k2 d2 + mu J k3 d3 with k = sqrt(A/I1) k~, m = E sqrt(A I1) m~:
    m~ = k1 d1 + (I2/I1) k2 d2 + (mu J/(E I1)) k3 d3; the inertia of (2.3b) scales to (I2/I1, 1)."""
    assert scaling.scaled_law() == (1, I2 / I1, mu * J / (E * I1))
    assert scaling.scaled_inertia() == (I2 / I1, 1)
    assert scaling.circle_scaled_radius() == 2  # R / sqrt((pi R^4/4)/(pi R^2)) = R/(R/2)
    assert dimension(rho) == M / L**3 and dimension(area) == L**2


def test_prose_claims_in_the_audit():
    rows = {row.number: row for row in scaling_rows()}
    assert rows["2.6"].status == rows["2.7"].status == "agrees"
    assert rows["2.8-a"].status == "differs" and "I2/I1" in rows["2.8-a"].difference
    assert rows["2.9"].status == "agrees" and rows["2.9-circle"].status == "agrees"
    assert rows["2.8-b"].status == "agrees"
    assert rows["3-table1"].status == "differs" and rows["3-table1"].derived == (1, sp.Rational(1, 2))
    assert rows["4-meet"].status == "differs" and rows["4-meet"].check.status == "refuted"


def test_a_correct_sentence_would_agree():
    """Negative control of the 2.8-a row: the sentence with I2/I1 agrees with the derivation."""
    assert compare("2.8-a", I2 / I1, scaling.scaled_law()[1]).status == "agrees"
    assert compare("2.8-a", I1 / I2, scaling.scaled_law()[1]).status == "differs"
