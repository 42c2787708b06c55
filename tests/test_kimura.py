"""Tests of kovrod.galois.kimura: Kimura's theorem on textbook hypergeometric equations, with negative controls."""

import pytest
import sympy as sp

from kovrod.galois.kimura import SCHWARZ, integer_part, kimura, parity_is_redundant, rational_value

R = sp.Rational
x = sp.Symbol("z")


@pytest.mark.parametrize("number,slots,parity,group", SCHWARZ)
def test_every_schwarz_family_is_solvable(number, slots, parity, group):
    """Each row of the list (the arbitrary slot of family 1 set to an irrational) is a finite/dihedral case."""
    values = [v if v is not None else sp.sqrt(2) for v in slots]
    verdict = kimura(*values)
    assert verdict.solvable and verdict.case == "B" and verdict.group == group


@pytest.mark.parametrize("values", [(R(1, 2), R(1, 3), R(1, 7)), (R(1, 3), R(1, 4), R(1, 5)),
                                    (R(7, 5), R(2, 5), R(2, 5)), (R(1, 2), sp.sqrt(3), sp.sqrt(17) / 2)])
def test_negative_controls(values):
    """Hyperbolic triangles (angle sum < 1), a Schwarz row shifted by an odd total (parity matters for family
    11), and irrational differences: none is solvable."""
    assert not kimura(*values).solvable


def test_parity_shifts():
    """(2/5, 2/5, 2/5) shifted by (1, 1, 0) (even total) stays icosahedral; by (1, 0, 0) it does not (above)."""
    assert kimura(R(7, 5), R(7, 5), R(2, 5)).family == 11
    assert all(parity_is_redundant(number) for number, slots, _, _ in SCHWARZ if R(1, 2) in slots)


def test_condition_a_reducible():
    """F(1, 1; 2; z) = -log(1 - z)/z: differences 1 - c = -1, c - a - b = 0, a - b = 0; -1 + 0 + 0 is odd."""
    verdict = kimura(-1, 0, 0)
    assert verdict.solvable and verdict.case == "A"
    assert kimura(R(1, 2), 2, R(5, 2)).case == "A"


def test_dihedral_with_irrational_third_difference():
    assert kimura(R(1, 2), sp.sqrt(2), R(3, 2)).family == 1
    assert kimura(R(1, 2), sp.sqrt(2), sp.sqrt(3)).solvable is False


def test_exact_integer_tests():
    """sqrt(8)/sqrt(2) = 2 exactly; 1/2 + sqrt(2) - sqrt(2) is 1/2; a number within 1e-30 of 1 is not 1."""
    assert rational_value(sp.sqrt(8) / sp.sqrt(2)) == 2
    assert integer_part(R(1, 2) + sp.sqrt(2) - sp.sqrt(2), R(1, 2)) == 0
    assert integer_part(1 + sp.sqrt(2) * R(1, 10**30), 0) is None


def test_gauss_equation_on_the_schwarz_list():
    """2F1(-1/12, 1/4; 2/3): 1 - c = 1/3, c - a - b = 1/2, a - b = -1/3: tetrahedral (family 2)."""
    a, b, c = R(-1, 12), R(1, 4), R(2, 3)
    verdict = kimura(1 - c, c - a - b, a - b)
    assert verdict.family == 2


def test_exponent_differences_are_exact_numbers():
    import sympy as sp

    from kovrod.core.errors import InputError

    text = kimura("1/2", "sqrt(2)", "3/2")
    assert text.differences == (sp.Rational(1, 2), sp.sqrt(2), sp.Rational(3, 2)) and text.family == 1
    for bad in (("a", 1, 1), (0.5, 1, 1), ("__import__('os')", 1, 1)):
        with pytest.raises(InputError):
            kimura(*bad)
