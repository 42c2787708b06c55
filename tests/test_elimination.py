"""Tests of kovrod.algebra.elimination against sympy's own arithmetic (an independent oracle)."""

import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from kovrod.algebra.elimination import Field, eliminate, factors, powers, primitive, substitute
from kovrod.core.poly import to_flint, to_sympy

x, y, t, u = sp.symbols("x y t u")
FIELD = Field((x, y), (t, u))
SYMBOLS = FIELD.variables + FIELD.parameters
small = st.integers(-3, 3)


@st.composite
def polynomials(draw):
    """Random polynomials in x, y, t, u: sums of up to four terms of degree <= 2 in each symbol."""
    terms = draw(st.lists(st.tuples(small, *(st.integers(0, 2) for _ in SYMBOLS)), min_size=1, max_size=4))
    return sp.Add(*(c * sp.Mul(*(s**e for s, e in zip(SYMBOLS, exps))) for c, *exps in terms))


def flint_(expr):
    return to_flint(sp.expand(expr), SYMBOLS)


@settings(max_examples=40, deadline=None)
@given(polynomials(), polynomials(), polynomials())
def test_substitute_is_the_cleared_substitution(p, numerator, denominator):
    """p(x = N/D) D^deg_x(p), against sympy's subs and cancel."""
    if sp.expand(denominator) == 0:
        denominator = sp.Integer(1)
    degree = sp.Poly(p, x).degree() if p.has(x) else 0
    expected = sp.expand(sp.cancel(p.subs(x, numerator / denominator) * denominator**degree))
    got = substitute(flint_(p), 0, flint_(numerator), flint_(denominator))
    assert sp.expand(to_sympy(got, SYMBOLS) - expected) == 0


@settings(max_examples=40, deadline=None)
@given(polynomials())
def test_powers_reassemble_the_polynomial(p):
    parts = powers(flint_(p), 1)
    assert sp.expand(sum(to_sympy(q, SYMBOLS) * y**k for k, q in enumerate(parts)) - p) == 0
    assert all(q.degrees()[1] <= 0 for q in parts)


def test_eliminate_solves_by_hand():
    """t x + y^2 = 0 and x + y - u = 0: x = -y^2/t from the first (coefficient t in K*); the second becomes
    t (-y^2/t) + t y - t u = -y^2 + t y - t u (cleared by t).  y appears squared: it is not solved."""
    solved, rest = eliminate([flint_(t * x + y**2), flint_(x + y - u)], 2, (0, 1))
    (h, d), = solved.values()
    assert sp.cancel(to_sympy(h, SYMBOLS) / to_sympy(d, SYMBOLS) + y**2 / t) == 0
    assert len(rest) == 1 and sp.cancel(to_sympy(rest[0], SYMBOLS) / (-y**2 + t * y - t * u)).is_Rational


def test_eliminate_refuses_a_coefficient_that_depends_on_the_variables():
    """x y - 1 = 0 is linear in x but its coefficient y is not in K, and x^2 y - t is quadratic: nothing is solved."""
    solved, rest = eliminate([flint_(x * y - 1), flint_(x**2 * y - t)], 2, (0,))
    assert solved == {} and len(rest) == 2


def test_eliminate_substitutes_into_earlier_solutions():
    """y = u (second equation) after x = y t: x = u t, with no y left anywhere."""
    solved, rest = eliminate([flint_(x - y * t), flint_(y - u), flint_(x**2 - t**2 * u**2)], 2, (0, 1))
    assert {i: sp.cancel(to_sympy(h, SYMBOLS) / to_sympy(d, SYMBOLS)) for i, (h, d) in solved.items()} == \
        {0: t * u, 1: u}
    assert rest == []


def test_factors_agree_with_sympy_over_the_rational_function_field():
    p = sp.expand((t * x - y**2) ** 2 * (x + u) * t * (u - 1))
    ours = sorted((sp.factor(sp.Poly(to_sympy(f, SYMBOLS), x, y).monic().as_expr()) for f, _ in
                   factors(flint_(p), 2)), key=sp.default_sort_key)
    domain = sp.QQ.frac_field(t, u)
    theirs = sorted((sp.factor(sp.Poly(f, x, y, domain=domain).monic().as_expr())
                     for f, _ in sp.factor_list(p, x, y, domain=domain)[1]), key=sp.default_sort_key)
    assert ours == theirs
    assert sorted(m for _, m in factors(flint_(p), 2)) == [1, 2]


def test_primitive_matches_sympys_normal_form_of_factors():
    """Integer content removed and the lex-leading coefficient positive, as sympy's factor_list gives them."""
    for q in (2 * t - u, -t + 2, sp.Rational(-3, 4) * t * u + sp.Rational(1, 2) * u**2 - 6):
        (theirs, _), = sp.factor_list(q)[1]
        assert to_sympy(primitive(flint_(q)), SYMBOLS) == theirs


@settings(max_examples=30, deadline=None)
@given(polynomials(), polynomials())
def test_ring_round_trip(p, q):
    """flint -> sympy's ring over Q(t, u) -> flint: the same element of K[x, y] (up to a unit of K)."""
    if sp.expand(q) == 0 or sp.expand(q).has(x, y):
        q = sp.Integer(1) + t**2
    ring = FIELD.ring((0, 1))
    element = FIELD.to_ring(flint_(p), ring, (0, 1)) * (1 / FIELD.scalar(flint_(q)))
    assert sp.cancel(element.as_expr() - p / q) == 0
    numerator, denominator = FIELD.from_ring(element, (0, 1))
    assert sp.cancel(to_sympy(numerator, SYMBOLS) / to_sympy(denominator, SYMBOLS) - p / q) == 0


def test_a_field_without_parameters_is_the_rationals():
    field = Field((x,), ())
    ring = field.ring((0,))
    element = field.to_ring(to_flint(x / 2 + 3, (x,)), ring, (0,))
    assert element.as_expr() == x / 2 + 3 and field.domain == sp.QQ
    assert field.from_ring(element, (0,))[1] == 1


def test_reduce_is_sympys_normal_form_over_the_field():
    """r / m equals sympy's remainder modulo the same (Gröbner) basis over Q(t, u), lex with y > x."""
    from kovrod.algebra.elimination import reduce

    domain = sp.QQ.frac_field(t, u)
    basis = sp.groebner([t * x**2 - u, y**2 - t * x * y + u], y, x, order="lex", domain=domain)
    numerators = [flint_(sp.fraction(sp.together(g))[0]) for g in basis.exprs]
    p = y**3 * x + t * x**3 - u * y + x * y**2 * u**2
    r, m = reduce(flint_(p), numerators, (1, 0))
    expected = basis.reduce(p)[1]
    assert sp.cancel(to_sympy(r, SYMBOLS) / to_sympy(m, SYMBOLS) - expected) == 0


def test_specialise_is_the_substitution():
    """N/D over Q(t, u) with t = 2 s/(s - 1), u = 3: the same rational function as sympy's substitution."""
    s = sp.Symbol("s")
    curve = Field((x, y), (s,))
    expr = (x * t - y**2 / u) / (t + u)
    values = {t: 2 * s / (s - 1), u: sp.Integer(3)}
    numerator, denominator = curve.specialise(FIELD.fraction(expr), FIELD, values)
    symbols = curve.variables + curve.parameters
    assert sp.cancel(to_sympy(numerator, symbols) / to_sympy(denominator, symbols) - expr.subs(values)) == 0
