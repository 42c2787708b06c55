"""Tests of kovrod.galois.fuchsian: singular points, exponents and the Riemann P checks on textbook equations."""

import pytest
import sympy as sp

from kovrod.galois.fuchsian import riemann_checks, singular_points

R = sp.Rational
x = sp.Symbol("z")


@pytest.mark.parametrize("abc", [(R(1, 3), R(2, 3), R(3, 2)), (R(1, 4), R(3, 4), R(2, 3)), (R(-1, 5), R(1, 7), R(1, 2))])
def test_indicial_data_of_the_gauss_equation(abc):
    """z(1 - z) y'' + (c - (a + b + 1) z) y' - a b y = 0 has exponent differences 1 - c (at 0), c - a - b (at 1)
    and a - b (at oo), textbook values; singular_points must find exactly these (squared)."""
    a, b, c = abc
    p = (c - (a + b + 1) * x) / (x * (1 - x))
    q = -a * b / (x * (1 - x))
    points = singular_points(p, q, x)
    assert [pt.where for pt in points] == [0, 1, sp.oo] and all(pt.regular for pt in points)
    assert [pt.difference_squared for pt in points] == [(1 - c) ** 2, (c - a - b) ** 2, (a - b) ** 2]


def test_an_irregular_point_is_no_riemann_p_equation():
    """V'' - V/z^3 = 0: z^2 q = -1/z is infinite at 0, so 0 is irregular (by hand); infinity is regular
    (z^2 q -> 0, exponents 0 and -1).  The Riemann check is refuted and Fuchs' relation is not claimed."""
    points = singular_points(sp.Integer(0), -1 / x**3, x)
    assert [(pt.where, pt.regular) for pt in points] == [(0, False), (sp.oo, True)]
    checks = riemann_checks(points, "test")
    assert [check.status for check in checks] == ["refuted"]


def test_fuchs_relation_on_the_gauss_equation():
    """Gauss: exponents 0, 1 - c at 0; 0, c - a - b at 1; a, b at infinity: they add up to 1 = 3 - 2."""
    a, b, c = R(1, 3), R(1, 5), R(3, 7)
    p = (c - (a + b + 1) * x) / (x * (1 - x))
    q = -a * b / (x * (1 - x))
    checks = riemann_checks(singular_points(p, q, x), "gauss")
    assert [(check.kind, check.status) for check in checks] == [("riemann", "proved"), ("fuchs", "proved")]
