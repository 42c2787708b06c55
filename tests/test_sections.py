"""Cross-sections: exact ellipse (2.10), Saint-Venant rectangle, numerical triangle and limaçon, against independent limits."""

import math

import mpmath
import numpy as np
import pytest
import sympy as sp

from kovrod.core.errors import InputError
from kovrod.models.sections import (domain, ellipse, limacon, limacon_torsion, limacon_torsion_exact, rectangle,
                                    rectangle_torsion, triangle, triangle_moments, triangle_torsion)
from kovrod.paper.routes.sections import audit_rows
from kovrod.core.errors import NumericalError


def test_row_210():
    """Pinned: I_x = pi A B^3/4, I_y = pi A^3 B/4, J = pi A^3 B^3/(A^2 + B^2) give a = A^2/B^2 and
    b = (2/(1+sigma)) A^2/(A^2 + B^2) = 2a/((1+sigma)(1+a)): the print."""
    (row,) = audit_rows()
    assert row.number == "2.10" and row.status == "agrees"


@pytest.mark.parametrize("poisson", [0.0, 0.3, 0.5])
def test_circle(poisson):
    """Circle: J = 2 I (polar moment), so b = 2I / (2 (1 + sigma) I) = 1/(1 + sigma), a = 1."""
    section = ellipse(1.0, poisson)
    assert section.a == 1.0 and math.isclose(section.b, 1 / (1 + poisson), rel_tol=1e-15)


def test_thin_limits_agree():
    """Thin strips: ellipse b = 2a/((1+sigma)(1+a)) and rectangle b = 2a/(1+sigma) (1 - 0.63 t) both tend to 2a/(1+sigma)."""
    for t in (1e-2, 1e-3):
        for family in (ellipse, rectangle):
            section = family(t, 0.25)
            assert abs(section.b / (2 * section.a / 1.25) - 1) < 0.7 * t + 1e-12


def test_rectangle_thin_asymptote():
    """beta = J/(w^3 h) = 1/3 - (64/pi^5)(31/32) zeta(5) t + O(exp(-pi/t)): the tanh sum is (31/32) zeta(5) up to e^{-pi/t}."""
    t = 0.05
    slope = 64 / math.pi**5 * (31 / 32) * float(mpmath.zeta(5))
    beta, error = rectangle_torsion(t)
    assert abs(beta - (1 / 3 - slope * t)) < 1e-15 + 3 * t * math.exp(-math.pi / t)
    assert error < 1e-12


def test_rectangle_series_independent_sum():
    """The series summed term by term in 40-digit arithmetic (tanh directly, 2000 odd terms) agrees to 1e-12."""
    for t in (0.3, 1.0):
        with mpmath.workdps(40):
            total = mpmath.nsum(lambda k: mpmath.tanh((2 * k + 1) * mpmath.pi / (2 * t)) / (2 * k + 1) ** 5, [0, mpmath.inf])
            reference = (1 - 192 * t / mpmath.pi**5 * total) / 3
        assert abs(rectangle_torsion(t)[0] - float(reference)) < 1e-12


def test_square_table_value():
    """Square: beta = 0.1406 (Timoshenko & Goodier's table, 4 digits), so b(sigma=0) = 12 beta / 2 = 0.8435."""
    assert abs(rectangle(1.0, 0.0).torsion - 0.1406) < 5e-5


def test_triangle_moments_by_hand():
    """Legs 1, 1: I_xx = I_yy = 1/36, I_xy = -1/72: principal 1/36 -+ 1/72 = 1/72, 3/72, so a = 1/3."""
    I_min, I_max = triangle_moments(1.0)
    assert math.isclose(I_min, 1 / 72) and math.isclose(I_max, 3 / 72)


def test_isosceles_triangle_table_value():
    """Isosceles right triangle with legs 1: J = 0.0261 (engineering tables, 3 digits)."""
    J, error = triangle_torsion(1.0)
    assert abs(J - 0.0261) < 5e-5 and error < 1e-6


@pytest.mark.slow
def test_triangle_error_estimate_is_honest():
    """The estimate from the grids (8, 16, 32) bounds the change to the default grids (16, 32, 64)."""
    for t in (1.0, 0.4):
        coarse, error = triangle_torsion(t, grids=(8, 16, 32))
        J, _ = triangle_torsion(t)
        assert abs(J - coarse) < error


def test_triangle_tolerance_refused():
    with pytest.raises(NumericalError, match="exceeds rtol"):
        triangle(0.1, 0.0)


def test_limacon_exact_circle():
    """eps = 0 is the unit disk: J = pi R^4 / 2 = pi/2."""
    eps = sp.Symbol("eps", nonnegative=True)
    assert limacon_torsion_exact().subs(eps, 0) == sp.pi / 2


@pytest.mark.parametrize("value", [0.0, 0.3, 0.7, 1.0])
def test_limacon_numeric_vs_exact(value):
    """The numerical solution agrees with the exact polynomial one within its stated error estimate."""
    eps = sp.Symbol("eps", nonnegative=True)
    J, error = limacon_torsion(value)
    exact = float(limacon_torsion_exact().subs(eps, value))
    assert abs(J - exact) <= error + 1e-13 and error < 1e-6 * exact


def test_limacon_circle_section():
    section = limacon(0.0, 0.0)
    assert math.isclose(section.a, 1.0) and abs(section.b - 1.0) < 1e-6


def test_domain_band():
    """b is proportional to 1/(1 + sigma): the sigma = 1/2 edge is 2/3 of the sigma = 0 edge."""
    region = domain("ellipse", np.array([0.5, 1.0]))
    assert np.allclose(region["b_sigma_half"], region["b_sigma0"] * 2 / 3)


def test_bad_input():
    with pytest.raises(InputError, match=r"must lie in \(0, 1\]"):
        ellipse(0.0, 0.3)
    with pytest.raises(InputError, match="Poisson ratio"):
        rectangle(0.5, 0.7)
    with pytest.raises(InputError, match="eps must lie"):
        limacon(1.5, 0.3)
    with pytest.raises(InputError, match="unknown cross-section family"):
        domain("hexagon")


def test_exact_ellipse_gives_the_exact_ratios_of_210():
    """A/B = 1/2, sigma = 3/10: a = 1/4, b = 2a/((1 + sigma)(1 + a)) = (1/2)/((13/10)(5/4)) = 4/13."""
    from fractions import Fraction

    for aspect, poisson in (("1/2", "3/10"), (Fraction(1, 2), Fraction(3, 10)), (sp.Rational(1, 2), "0.3")):
        section = ellipse(aspect, poisson)
        assert section.exact and section.ratios == (sp.Rational(1, 4), sp.Rational(4, 13))
        assert section.a == 0.25 and math.isclose(section.b, 4 / 13, rel_tol=1e-15)


@pytest.mark.parametrize(("aspect", "poisson"), [(0.5, 0.3), (0.1, 0.0), (0.7, 0.49), (1.0, 0.3)])
def test_float_ellipse_states_its_rounding_error(aspect, poisson):
    """Float input: b is the formula evaluated in floats, and b_error bounds its distance from the exact
    (2.10) at the floats' exact binary values (computed in rationals): never the claim "error 0"."""
    from kovrod.models.sections import ellipse_ratios, semi_A, semi_B, sigma

    section = ellipse(aspect, poisson)
    exact_b = ellipse_ratios()[1].xreplace({semi_A: sp.Rational(aspect), semi_B: 1, sigma: sp.Rational(poisson)})
    assert not section.exact and section.b_error > 0
    assert abs(sp.Rational(section.b) - exact_b) <= sp.Rational(section.b_error)
    assert abs(section.ratios[1] - exact_b) <= 2 * sp.Rational(section.b_error)  # the decimal it warrants


@pytest.mark.parametrize("make", [lambda: ellipse(0.5, 0.3), lambda: ellipse("1/2", "3/10"),
                                  lambda: rectangle(0.5, 0.3), lambda: triangle(0.5, 0.3),
                                  lambda: limacon(0.5, 0.3), lambda: rectangle("1/2", 0)])
def test_every_section_goes_straight_into_static_system(make):
    from kovrod.models.kirchhoff import static_system

    section = make()
    a_value, b_value = section
    assert isinstance(a_value, sp.Rational) and isinstance(b_value, sp.Rational)
    assert abs(float(b_value) - section.b) <= max(section.b_error, 1e-16 * section.b)
    from kovrod.core.symbols import g2, k1, k2, k3

    assert static_system(*section).field[k1] == sp.expand((a_value - b_value) * k2 * k3 + g2)  # k1' = (a - b) k2 k3 + g2
    assert not section.exact or section.family == "ellipse"


@pytest.mark.parametrize("value", ["abc", [1], None, float("nan")])
def test_sections_refuse_what_is_not_a_number_with_one_message(value):
    for family in (ellipse, rectangle, triangle, limacon):
        with pytest.raises(InputError):
            family(value, 0.3)


def test_ellipse_ratios_on_flint_are_the_sympy_derivation():
    """The flint derivation of (2.10) gives the very trees of the same derivation in sympy (Poly terms,
    gamma functions, factor of the ratios)."""
    from kovrod.models.sections import ellipse_ratios, semi_A, semi_B, sigma

    x, y, c, X, Y = sp.symbols("x y c X Y", real=True)
    phi = c * (1 - x**2 / semi_A**2 - y**2 / semi_B**2)
    (c_value,) = sp.solve(sp.diff(phi, x, 2) + sp.diff(phi, y, 2) + 2, c)

    def integral(f):
        total = sp.Integer(0)
        for (i, j), coefficient in sp.Poly(sp.expand(f.xreplace({x: semi_A * X, y: semi_B * Y})), X, Y).terms():
            if i % 2 == 0 and j % 2 == 0:
                total += coefficient * 2 * sp.gamma(sp.Rational(i + 1, 2)) * sp.gamma(sp.Rational(j + 1, 2)) / (
                    (i + j + 2) * sp.gamma(sp.Rational(i + j + 2, 2)))
        return semi_A * semi_B * total

    I_x, I_y, J = integral(y**2), integral(x**2), 2 * integral(phi.xreplace({c: c_value}))
    expected = (sp.factor(I_y / I_x), sp.factor(J / (2 * (1 + sigma) * I_x)))
    assert [sp.srepr(e) for e in ellipse_ratios()] == [sp.srepr(e) for e in expected]
