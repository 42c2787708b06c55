"""Tests of kovrod.algebra.locus: where a matrix of polynomials in (a, b) loses rank, decided exactly."""

import sympy as sp

from kovrod.algebra.locus import Place, _number_field, has_positive_point, rank_drop_locus
from kovrod.core.poly import ring
from kovrod.core.symbols import a, b


def test_rank_drop_locus_hand_examples():
    """diag(a - 1, b - 2) has rank 2 except on the lines a = 1, b = 2; the row (a - 1, b - 1) has rank 1
    except at the point (1, 1); the row (a, b) never loses rank for a, b > 0 (a unit pivot)."""
    A, B = ring((a, b)).gens()
    locus = rank_drop_locus([[A - 1, 0 * A], [0 * A, B - 2]])
    assert locus.rank == 2 and set(locus.curves) == {a - 1, b - 2} and locus.points == ()
    locus = rank_drop_locus([[A - 1, B - 1]])
    assert locus.rank == 1 and locus.curves == () and locus.points == ((1, 1),)
    locus = rank_drop_locus([[A, B]])
    assert locus.rank == 1 and locus.curves == () and locus.points == ()


def test_rank_drop_at_an_algebraic_point_on_a_curve_not_linear_in_a_or_b():
    """The row (a^2 + b^2 - 3, a^2 - b^2 + a b - 1) loses rank where both vanish.  By hand: b^2 = 3 - a^2 turns
    the second into a b = 4 - 2a^2, squared a^2 (3 - a^2) = (4 - 2a^2)^2, i.e. 5a^4 - 19a^2 + 16 = 0 (a^2 =
    (19 +- sqrt(41))/10, irrational); a b = 4 - 2a^2 > 0 for a^2 = (19 - sqrt(41))/10, so one point has
    a, b > 0.  Negative controls: (a^2 + b^2 + 1, a b - 1) has no real zero; (a^2 + b^2 - 3, a b + 1) has
    real zeros (a^4 - 3a^2 + 1 = 0), all with a b = -1 < 0."""
    A, B = ring((a, b)).gens()
    locus = rank_drop_locus([[A**2 + B**2 - 3, A**2 - B**2 + A * B - 1]])
    assert locus.algebraic == ((a**2 + b**2 - 3, 5 * a**4 - 19 * a**2 + 16),)
    assert locus.points == () and locus.curves == () and locus.unresolved == ()
    assert rank_drop_locus([[A**2 + B**2 + 1, A * B - 1]]).algebraic == ()
    # a b = -1: every real zero has a b < 0, so none with a > 0 and b > 0
    assert rank_drop_locus([[A**2 + B**2 - 3, A * B + 1]]).algebraic == ()


def test_rank_drop_at_a_rational_a_and_an_irrational_b_is_settled_exactly():
    """(a^2 + b^2 - 3, a^2 b^2 + b^2 - 4): both vanish where b^2 = 3 - a^2 and (3 - a^2)(a^2 + 1) = 4, i.e.
    (a^2 - 1)^2 = 0, so only at a = 1, b = sqrt(2) in the quadrant (by hand).  Neither entry is linear in a
    or b; the candidate a = 1 from the resultant has the irrational b^2 = 2, verified over Q(sqrt 2).
    Negative control: (a^2 + b^2 - 3, a^2 b^2 + b^2 - 5) has its common zeros at a^2 = 1 +- i, none real."""
    A, B = ring((a, b)).gens()
    locus = rank_drop_locus([[A**2 + B**2 - 3, A**2 * B**2 + B**2 - 4]])
    assert locus.algebraic == ((a - 1, b**2 - 2),)
    assert locus.points == () and locus.curves == () and locus.unresolved == ()
    control = rank_drop_locus([[A**2 + B**2 - 3, A**2 * B**2 + B**2 - 5]])
    assert control.algebraic == () and control.points == () and control.unresolved == ()


def test_positive_points_of_irrational_roots_on_a_curve():
    """On b = a - 1: a = sqrt 2 gives b = sqrt 2 - 1 > 0; a = 1/sqrt 2 gives b < 0 (by hand); a = 1 gives b = 0
    (not in the open quadrant)."""
    field = sp.QQ.frac_field(a)
    place = Place(field, (field.from_sympy(a), field.from_sympy(a - 1)), (b - a + 1,), a)
    assert has_positive_point(place, a**2 - 2)
    assert not has_positive_point(place, 2 * a**2 - 1)
    assert not has_positive_point(place, a - 1)


def test_number_field_on_its_minimal_polynomial_is_sympys():
    """The field built on an irreducible polynomial is sympy's own Q(CRootOf(poly, 0)) (sympy computes the
    minimal polynomial itself there), with the same element for the root, and the root satisfies poly."""
    for expr in (3 * a**2 - 2 * a - 7, a**3 - 5 * a + 1, 4 * a**4 - 3 * a + 1):
        field_, root = _number_field(sp.Poly(expr, a))
        reference = sp.QQ.algebraic_field(sp.CRootOf(expr, 0))
        assert field_ == reference
        assert root.to_list() == reference.from_sympy(sp.CRootOf(expr, 0)).to_list()
        coefficients = sp.Poly(expr, a).all_coeffs()
        value = field_.zero
        for c in coefficients:
            value = value * root + field_.convert(c)
        assert value == field_.zero
