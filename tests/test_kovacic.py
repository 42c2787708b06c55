"""Tests of kovrod.galois.kovacic on textbook equations with known Galois groups, including negative controls."""

import pytest
import sympy as sp

from kovrod.galois.kovacic import X as x
from kovrod.galois.kovacic import kovacic, normal_form, normal_form_residual
from kovrod.core.errors import NotSplit

R = sp.Rational


def bessel(order):
    """x^2 y'' + x y' + (x^2 - order^2) y = 0."""
    return normal_form(1 / x, 1 - order**2 / x**2)


def gauss(a, b, c):
    """x(1 - x) y'' + (c - (a + b + 1) x) y' - a b y = 0: differences 1 - c, c - a - b, a - b."""
    return normal_form((c - (a + b + 1) * x) / (x * (1 - x)), -a * b / (x * (1 - x)))


def _solves(r, omega):
    """exp(int omega) solves y'' = r y iff omega' + omega^2 = r (Riccati)."""
    return sp.cancel(sp.diff(omega, x) + omega**2 - r) == 0


def test_airy_has_no_liouvillian_solution():
    assert kovacic(x).case == 4


def test_exponential_solution_case1():
    """y'' = (x^2 + 1) y has y = exp(x^2/2); y'' = (x^2 - 1) y has y = exp(-x^2/2) -- by hand."""
    for r in (x**2 + 1, x**2 - 1):
        result = kovacic(r)
        assert result.case == 1 and _solves(r, result.omega)


def test_reducible_with_regular_singularity():
    """y'' = 2/x^2 y has y = x^2 (and 1/x): omega = 2/x."""
    result = kovacic(2 / x**2)
    assert result.case == 1 and _solves(2 / x**2, result.omega)


@pytest.mark.parametrize("order", [R(1, 2), R(3, 2), R(5, 2)])
def test_bessel_half_integer_order_is_reducible(order):
    """Half-integer Bessel functions are elementary (sin, cos times powers): case 1."""
    r = bessel(order)
    result = kovacic(r)
    assert result.case == 1 and _solves(r, result.omega)


@pytest.mark.parametrize("order", [0, 1, 2, R(1, 3)])
def test_bessel_integer_order_is_not_liouvillian(order):
    """Negative controls: integer (and 1/3) order, SL(2, C) (Kolchin)."""
    assert kovacic(bessel(order)).case == 4


def test_dihedral_case2():
    """y'' = (1/x - 3/(16 x^2)) y: y = x^(1/4) exp(+-2 sqrt(x)), omega of degree 2: case 2."""
    result = kovacic(1 / x - R(3, 16) / x**2)
    assert result.case == 2 and "dihedral" in result.group


@pytest.mark.parametrize("abc,n", [((R(-1, 12), R(1, 4), R(2, 3)), 4),      # (1/3, 1/2, 1/3) tetrahedral
                                   ((R(5, 24), R(-1, 24), R(1, 2)), 6),     # (1/2, 1/3, 1/4) octahedral
                                   ((R(11, 60), R(-1, 60), R(1, 2)), 12)])  # (1/2, 1/3, 1/5) icosahedral
def test_schwarz_list_case3(abc, n):
    result = kovacic(gauss(*abc))
    assert result.case == 3 and result.n == n


@pytest.mark.parametrize("abc", [(R(13, 84), R(1, 84), R(1, 2)),   # (1/2, 1/3, 1/7): hyperbolic
                                 (R(1, 3), R(1, 5), R(1, 2))])     # (1/2, 1/30, 2/15): not on the list
def test_hypergeometric_outside_the_list(abc):
    assert kovacic(gauss(*abc)).case == 4


def test_normal_form_is_proved():
    p, q = (R(2, 3) - 2 * x) / (x * (1 - x)), -R(1, 5) / (x * (1 - x))
    assert sp.expand(sp.fraction(sp.together(normal_form_residual(p, q)))[0]) == 0


def test_irrational_poles_are_refused():
    with pytest.raises(NotSplit):
        kovacic(1 / (x**2 - 2))


def test_user_input_is_adopted_at_the_boundary():
    """Text is parsed safely and a plain Symbol('x') with other assumptions is the variable; others are refused."""
    import sympy as sp

    from kovrod.galois.kovacic import kovacic
    from kovrod.core.errors import InputError

    x = sp.Symbol("x", positive=True)
    assert kovacic("1/x - 3/(16*x^2)").case == kovacic(1 / x - sp.Rational(3, 16) / x**2).case == 2
    with pytest.raises(InputError, match="unknown symbol y"):
        kovacic("1/y")
    with pytest.raises(InputError, match="not a known function"):
        kovacic("__import__('os')")


def test_degree_bound_gives_undecided_with_the_bound_named():
    """y'' = (x^2 + 3) y has y = x exp(x^2/2) (by hand: a polynomial of degree 1): below that bound, undecided."""
    assert kovacic(x**2 + 3).case == 1
    result = kovacic(x**2 + 3, max_degree=0)
    assert result.case is None and result.liouvillian is None
    assert "degree 1 exceeds max_degree = 0" in result.detail


def test_candidate_bound_gives_undecided_with_the_bound_named():
    result = kovacic(gauss(R(11, 60), R(-1, 60), R(1, 2)), max_candidates=1)   # icosahedral: many exponents
    assert result.case is None and "more than 1 combinations" in result.detail


def test_huge_degree_is_refused_not_searched():
    """The (1e-30, 1) rod's NVE asks case 2 for a polynomial of degree ~1e15 (it once took 23 GB): undecided."""
    from kovrod.analysis.nonintegrability import nve, z
    from kovrod.models.static import StaticRod

    rod = StaticRod(R(1, 10**30), 1)
    plane = next(p for p in rod.planes if not nve(rod, p).triangular)
    p, q = nve(rod, plane).separatrix()
    result = kovacic(normal_form(p, q, z).xreplace({z: x}))
    assert result.case is None and "exceeds max_degree = 60" in result.detail


def test_riemann_p_with_differences_two_two_two_finishes():
    """Issue 25: exponent differences (2, 2, 2) (Gauss a = -1/2, b = -5/2, c = -1) ran 8 CPU minutes in case 3.
    Kimura: no signed sum is odd and (2, 2, 2) is no Schwarz triple, so SL(2, C): case 4 from all three cases."""
    from kovrod.galois.kimura import kimura

    assert not kimura(2, 2, 2).solvable
    result = kovacic(gauss(R(-1, 2), R(-5, 2), -1))
    assert result.case == 4 and result.detail == "cases tried: 1, 2, 3"


@pytest.mark.parametrize("bad", [-1, 1.5, "3", True])
def test_bounds_must_be_non_negative_integers(bad):
    from kovrod.core.errors import InputError

    with pytest.raises(InputError, match="must be a non-negative integer"):
        kovacic(x, max_degree=bad)
