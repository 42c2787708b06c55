"""The flint polynomial layer against sympy's own arithmetic (an independent oracle)."""

import pytest
import sympy as sp
from hypothesis import assume, given
from hypothesis import strategies as st

from kovrod.core.poly import cancel, derivatives, expand, factor, factor_list, is_zero, primitive_numerator, reduced, ring, to_flint, to_sympy
from kovrod.core.errors import NotRational
from kovrod.core.symbols import a, b, k1, k2

SYMBOLS = (k1, k2, a, b)
small = st.fractions(min_value=-3, max_value=3, max_denominator=4).map(lambda q: sp.Rational(q.numerator,
                                                                                             q.denominator))


@st.composite
def polynomials(draw, depth=2):
    """Random unexpanded polynomials: sums and products of powers of sums."""
    if depth == 0:
        return draw(st.one_of(small, st.sampled_from(SYMBOLS)))
    parts = draw(st.lists(polynomials(depth=depth - 1), min_size=1, max_size=3))
    combine = draw(st.sampled_from(("add", "mul", "pow")))
    if combine == "add":
        return sp.Add(*parts)
    if combine == "mul":
        return sp.Mul(*parts)
    return sp.Pow(sp.Add(*parts), draw(st.integers(0, 3)))


@given(polynomials())
def test_round_trip_is_sympy_expand(expr):
    assert to_sympy(to_flint(expr, SYMBOLS), SYMBOLS) == sp.expand(expr)
    assert expand(expr) == sp.expand(expr)


@given(polynomials())
def test_to_sympy_builds_the_flattened_tree(expr):
    """The direct builder gives sympy's own Add of Muls, argument by argument (srepr), whatever the
    symbols' assumptions (a, b are positive) and the signs, constants and single terms."""
    p = to_flint(expr, SYMBOLS)
    flattened = sp.Add(*(sp.Mul(sp.Rational(int(c.numerator), int(c.denominator)),
                                *(x**int(e) for x, e in zip(SYMBOLS, exps))) for exps, c in p.terms()))
    assert sp.srepr(to_sympy(p, SYMBOLS)) == sp.srepr(flattened)
    assert sp.srepr(to_sympy(-p + 7, SYMBOLS)) == sp.srepr(sp.expand(7 - flattened))


@given(polynomials(), polynomials())
def test_zero_test_agrees_with_sympy_cancel(p, q):
    assume(sp.expand(q) != 0)
    for expr in (p / q - p / q, p / q + 1 - (p + q) / q, p / q - (p + 1) / q):
        assert is_zero(expr) == (sp.cancel(sp.together(expr)) == 0)


@given(polynomials(), polynomials(), polynomials())
def test_cancel_builds_the_very_expression_of_sympy_cancel(p, q, r):
    """Not only equal: the same tree (srepr), so that what is displayed does not change."""
    assume(sp.expand(q) != 0 and sp.expand(r) != 0)
    for expr in (p / q, p / q + r, (p * r) / (q * r), 1 / q - 1 / r, -p / (2 * q), p / 3):
        assert sp.srepr(cancel(expr)) == sp.srepr(sp.cancel(sp.together(expr)))


@given(polynomials(), polynomials())
def test_factor_builds_the_very_expression_of_sympy_factor(p, q):
    assume(sp.expand(q) != 0)
    for expr in (p, p / q, sp.cancel(sp.together(p / q - 1))):
        assert sp.srepr(factor(expr)) == sp.srepr(sp.factor(expr))


@given(polynomials(), polynomials())
def test_primitive_numerator_is_sympys(p, q):
    """Against Poly.primitive of the cancelled numerator in the order (b, a), sign made positive."""
    p, q = (x.xreplace({k1: 2, k2: sp.Rational(-1, 3)}) for x in (p, q))
    assume(sp.expand(q) != 0 and sp.expand(p) != 0)
    _, primitive = sp.Poly(sp.fraction(sp.cancel(p / q))[0], b, a).primitive()
    expected = sp.expand((-primitive if primitive.LC() < 0 else primitive).as_expr())
    assert sp.srepr(primitive_numerator(p / q, (b, a))) == sp.srepr(expected)


@given(polynomials(), polynomials())
def test_factor_list_is_sympys_in_its_order(p, q):
    """Against sympy.factor_list in (b, a): the same factors (made primitive, positive), in the same order."""
    expr = sp.expand((p * q).xreplace({k1: a + 1, k2: b - a}))
    assume(expr.free_symbols and not expr.is_number)
    expected = [(f if sp.Poly(f, b, a).LC() > 0 else -f, k) for f, k in sp.factor_list(expr, b, a)[1]]
    assert factor_list(expr, (b, a)) == [(sp.expand(f), k) for f, k in expected]


@given(polynomials())
def test_derivatives_of_expanded_polynomials_are_sympys_trees(p):
    expanded = sp.expand(p)
    assert [sp.srepr(d) for d in derivatives(expanded, SYMBOLS)] == [sp.srepr(sp.diff(expanded, x)) for x in SYMBOLS]
    assert derivatives(sp.sin(a) * k1, (k1,)) is None


def test_reduced_normalises_like_sympy():
    """Integer sides with coprime contents, and a denominator with a positive leading coefficient."""
    K1, A = ring((k1, a)).gens()
    assert reduced(-(2 * K1 + 2) / 3, (4 - 6 * A) * (K1 + 1)) == (1, 9 * A - 6)
    assert cancel(-(2 * k1 + 2) / 3 / ((4 - 6 * a) * (k1 + 1))) == 1 / (9 * a - 6)


def test_refusals_and_fallbacks():
    with pytest.raises(NotRational):
        to_flint(sp.sqrt(a), (a,))
    with pytest.raises(NotRational):
        to_flint(k1 + a, (k1,))  # a symbol outside the context
    assert expand(sp.sin(a) * k1) is None and is_zero(sp.sin(a) - sp.sin(a)) is True  # sympy folds it to 0
    assert is_zero(sp.exp(a) * k1) is None and expand(1.5 * k1) is None
    assert cancel(1 / sp.sqrt(a)) is None and cancel(k1 / (1.5 * a)) is None and factor(sp.exp(a)) == sp.exp(a)


def test_same_names_different_assumptions_stay_apart():
    plain = sp.Symbol("a")
    assert is_zero(a - plain) is False
    assert expand((a + plain) ** 2) == sp.expand((a + plain) ** 2)


def test_context_is_named_after_the_symbols():
    A, B = ring((a, b)).gens()
    assert str(A * B - 1) == "a*b - 1"


# ---------------------------------------------------------------- linear systems and rational points


def _flint(equations, symbols):
    return [to_flint(sp.expand(e), symbols) for e in equations]


@given(st.lists(st.lists(small, min_size=4, max_size=4), min_size=1, max_size=4))
def test_affine_solution_matches_linsolve(rows):
    """Random affine systems in x, y, z with a parameter p in the constants: flint's unique solution is
    sympy's ``linsolve`` solution (and ``None`` exactly when linsolve finds none or a family)."""
    from kovrod.core.poly import affine_consistent, affine_solution

    x, y, z, p = sp.symbols("x y z p")
    equations = [r[0] * x + r[1] * y + r[2] * z + r[3] * p + 1 for r in rows]
    solutions = sp.linsolve(equations, [x, y, z])
    found = affine_solution(_flint(equations, (x, y, z, p)), (0, 1, 2))
    unique = bool(solutions) and not set().union(*(sp.sympify(v).free_symbols for v in next(iter(solutions)))) & {x, y, z}
    assert affine_consistent(_flint(equations, (x, y, z, p)), (0, 1, 2)) == bool(solutions)
    if not unique:
        assert found is None
    else:
        (expected,) = solutions
        assert [f.expr((x, y, z, p)) for f in found] == [sp.cancel(e) for e in expected]


def test_affine_solution_over_a_parameter_field():
    """Coefficients in Q[p]: the solution is a rational function of p, as linsolve's."""
    from kovrod.core.poly import affine_solution

    x, y, p = sp.symbols("x y p")
    equations = [p * x - y, x + y - 1, (p + 1) * x - 1]
    found = affine_solution(_flint(equations, (x, y, p)), (0, 1))
    ((ex, ey),) = sp.linsolve(equations, [x, y])
    assert [f.expr((x, y, p)) for f in found] == [sp.cancel(ex), sp.cancel(ey)]
    assert affine_solution(_flint([x * y - 1, x - 1], (x, y, p)), (0, 1)) is None  # not affine


@pytest.mark.parametrize("equations, positive, expected", [
    ("x + y - 2, y**2 - 1", (), {(1, 1), (3, -1)}),
    ("x*y - y, y*(x + 2*y - 3)", (1,), {(1, 1)}),
    ("x**2 - 4, x*y - 2, y - x/4 - 1/2", (), {(2, 1)}),
    ("x - 1, y - 2, x + y", (), set()),
])
def test_rational_points_against_groebner(equations, positive, expected):
    """The zeros found by elimination are those of sympy's lex Groebner basis (saturated by the positive ones)."""
    from kovrod.core.poly import rational, rational_points

    x, y, t = sp.symbols("x y t")
    eqs = list(sp.sympify(f"[{equations}]", locals={"x": x, "y": y}))
    found = rational_points([to_flint(sp.expand(e * 4), (x, y)) for e in eqs], positive)
    extra = [t * sp.Mul(*[(x, y)[i] for i in positive]) - 1] if positive else []
    oracle = sp.solve_poly_system(eqs + extra, x, y, *([t] if positive else [])) or []
    assert {tuple(map(rational, point)) for point in found} == {tuple(point[:2]) for point in oracle} == \
        {tuple(map(sp.Integer, point)) for point in expected}


@pytest.mark.parametrize("equations", ["x**2 - 2, y - 1", "x*y", "x*y - 1, x**2*y - y"])
def test_rational_points_declines(equations):
    """Irrational zeros, a curve of zeros, or no variable to eliminate: left to the Groebner basis (None)."""
    from kovrod.core.poly import rational_points

    x, y = sp.symbols("x y")
    eqs = list(sp.sympify(f"[{equations}]", locals={"x": x, "y": y}))
    assert rational_points([to_flint(e, (x, y)) for e in eqs]) is None


@given(polynomials(), polynomials())
def test_expanded_is_sympy_expand_tree_for_tree(p, q):
    """Polynomials through flint, anything else through sympy: the very tree of ``sympy.expand``."""
    from kovrod.core.poly import expanded

    for expr in (p, p * q / 3, p + sp.sin(q)):
        assert sp.srepr(expanded(expr)) == sp.srepr(sp.expand(expr))
