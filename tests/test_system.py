"""The System type: Lie derivative, divergence, substitution, pushforward."""

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from kovrod.core.errors import InputError
from kovrod.core.symbols import k2, k3
from kovrod.core.system import System, canonical, diff, monomials_of, pushforward_residual

x, y, p = sp.symbols("x y p")


def test_lie_derivative_and_divergence_of_a_rotation_and_a_saddle():
    rotation = System((x, y), (-y, x))
    assert rotation.lie(x**2 + y**2) == 0
    assert rotation.lie(x * y) == x**2 - y**2
    assert rotation.divergence() == 0
    saddle = System((x, y), (x, -2 * y))
    assert saddle.divergence() == -1


def test_subs_is_exact_and_tracks_remaining_parameters():
    q = sp.Symbol("q")
    system = System((x,), (p * x + q,), (p, q))
    fixed = system.subs({p: sp.Rational(1, 3)})
    assert fixed.rhs == (x / 3 + q,)
    assert fixed.parameters == (q,)
    with pytest.raises(TypeError, match="exact"):
        system.subs({p: sp.Float(0.5)})


def test_mismatched_lengths_are_refused():
    with pytest.raises(ValueError, match="one right-hand side per variable"):
        System((x, y), (x,))


def test_pushforward_detects_a_true_and_a_false_conjugacy():
    """x' = x is carried by y = x^2 onto y' = 2y, but not onto y' = y."""
    source = System((x,), (x,))
    assert [canonical(r) for r in pushforward_residual(source, System((y,), (2 * y,)), (x**2,))] == [0]
    assert [canonical(r) for r in pushforward_residual(source, System((y,), (y,)), (x**2,))] == [x**2]
    with pytest.raises(ValueError, match="one expression per target variable"):
        pushforward_residual(source, System((y,), (y,)), (x, x))


def test_canonical_decides_rational_identities():
    assert canonical((x**2 - 1) / (x - 1) - (x + 1)) == 0
    assert canonical(1 / x + 1 / y - (x + y) / (x * y)) == 0
    assert canonical(x / (x + 1)) != 0


def test_monomials_of_reads_coefficients():
    assert monomials_of(3 * x**2 * y + p * y, (x, y)) == {(2, 1): 3, (0, 1): p}


def test_latex_and_strings():
    system = System((x, y), (-y, x))
    assert system.as_strings() == {"x": "-y", "y": "x"}
    assert "x' &= - y" in system.latex()


def test_rate_adopts_names_refuses_strangers_and_counts_explicit_dependence():
    """A plain Symbol('x') is the system's x; an unknown symbol is refused unless declared a constant; a
    function of s gets its explicit derivative: d/ds (s x) = x + s x' along x' = x."""
    from kovrod.core.errors import InputError

    xr, s = sp.Symbol("x", real=True), sp.Symbol("s", real=True)
    growth = System((xr,), (xr,))
    assert growth.lie(sp.Symbol("x") ** 2) == 2 * xr**2
    assert growth.lie("x^2") == 2 * xr**2
    with pytest.raises(InputError, match="unknown symbols p, q"):
        growth.lie(p * xr + sp.Symbol("q"))
    assert growth.lie(p * xr, constants=[p]) == p * xr
    assert canonical(growth.rate(s * xr) - (xr + s * xr)) == 0


def test_right_hand_sides_given_as_text_are_parsed_safely():
    from kovrod.core.errors import InputError

    system = System((x, y), ("-y", "x/3 + p"), (p,))
    assert system.rhs == (-y, x / 3 + p)
    with pytest.raises(InputError, match="unknown symbol z"):
        System((x,), ("z",))


# The flint Lie derivative against the sympy route it replaces (sympy alone): the same expression, tree for tree.
FIELDS = [
    System((x, y), (-y, x)),
    System((x, y), (x * y / p - y, x**2 / (p + 1)), (p,)),
    System((x, y), (sp.Rational(1, 2) * x - y**2, 3 * x * y - p), (p,)),
]
FUNCTIONS = [x**2 + y**2, (x - p * y) ** 3 / 2, x / (y + 1), (x**2 - y) / (p * x + 1) + sp.Symbol("s", real=True) * x]


@pytest.mark.parametrize("system", FIELDS)
@pytest.mark.parametrize("function", FUNCTIONS)
def test_flint_lie_derivative_is_the_canonical_rate(system, function):
    constants = (p,) if p not in system.parameters else ()
    assert system.lie_fraction(function) is not None
    # sympy alone (canonical and rate now run on flint themselves): sp.diff, then expand or cancel(together)
    rate = sp.diff(function, system.independent) + sp.Add(*(sp.diff(function, v) * f
                                                            for v, f in zip(system.variables, system.rhs)))
    expected = sp.expand(rate) if rate.is_polynomial() else sp.cancel(sp.together(rate))
    assert sp.srepr(system.lie(function, constants)) == sp.srepr(expected)
    numerator = sp.fraction(sp.together(expected))[0]
    assert system.lie_coefficients(function, constants) == [e for e in monomials_of(numerator, (x, y)).values() if e != 0]


def test_lie_falls_back_to_sympy_outside_rational_functions():
    rotation = System((x, y), (-y, x))
    assert rotation.lie_fraction(sp.sin(x)) is None
    assert rotation.lie(sp.sin(x) ** 2 + sp.cos(y)) == canonical(rotation.rate(sp.sin(x) ** 2 + sp.cos(y)))
    assert rotation.lie_coefficients(sp.sin(p) * y, (p,)) == [sp.sin(p)]  # d/ds sin(p) y = sin(p) x


def test_gradient_is_sympy_diff():
    from kovrod.core.system import gradient

    f = (x - p * y) ** 3 / (y + 1)
    assert gradient(f, (x, y, p)) == tuple(sp.diff(f, v) for v in (x, y, p))


_X, _Y = sp.Symbol("x"), sp.Symbol("y", positive=True)
_LEAVES = st.sampled_from([_X, _Y, sp.Integer(2), sp.Rational(-1, 3), sp.Integer(-1)])


@st.composite
def _expressions(draw, depth=3):
    """Sums, products, powers (integer, rational, symbolic exponents) and functions of x and a positive y."""
    if depth == 0:
        return draw(_LEAVES)
    kind = draw(st.sampled_from(("leaf", "add", "mul", "pow", "function")))
    if kind == "leaf":
        return draw(_LEAVES)
    if kind in ("add", "mul"):
        parts = draw(st.lists(_expressions(depth=depth - 1), min_size=2, max_size=3))
        return sp.Add(*parts) if kind == "add" else sp.Mul(*parts)
    if kind == "pow":
        exponent = draw(st.sampled_from([sp.Integer(2), sp.Integer(-1), sp.Integer(3), sp.Rational(1, 2), _Y]))
        return sp.Pow(draw(_expressions(depth=depth - 1)), exponent)
    return draw(st.sampled_from([sp.sin, sp.exp, sp.sech]))(draw(_expressions(depth=depth - 1)))


@settings(max_examples=500, deadline=None)
@given(_expressions())
def test_diff_builds_the_very_tree_of_sympy_diff(expr):
    """Unflattened products too (sp.Mul of three factors keeps 2*(x + y) undistributed)."""
    for x in (_X, _Y):
        assert sp.srepr(diff(expr, x)) == sp.srepr(sp.diff(expr, x))


def test_diff_of_the_unexpanded_kovalevskaya_integral_is_sympys():
    from kovrod.paper.routes.integrals import kovalevskaya_candidates
    from kovrod.core.symbols import STATE

    c4 = kovalevskaya_candidates()["C4"]
    assert all(sp.srepr(diff(c4, x)) == sp.srepr(sp.diff(c4, x)) for x in STATE)


@pytest.mark.parametrize("tree, limit", [
    (sp.exp(-(sp.sin(k2)**2 + sp.cos(k2)**2 - 1)**50), "bits in a number"),  # ran for ever in sympy's cancel
    ((k3 + sp.Rational(1, 2))**61, "total degree"),
    (sp.Function("f")((k3 + sp.Float(0.5))**2500), "unknown function f"),
])
def test_canonical_sizes_a_users_tree_as_text(tree, limit):
    with pytest.raises(InputError, match=limit):
        canonical(tree)


def test_canonical_does_not_size_kovrods_own_trees():
    from kovrod.rod import Rod
    from kovrod.core.system import canonical_form

    # a tree beyond the input bounds (degree 61) that kovrod may build itself is still reduced
    assert canonical_form((x + 1)**61 - (x + 1)**61) == 0
    # the NVE's own residuals are beyond the input bounds: the classification still proves its five checks
    assert [c.status for c in Rod("1/2", 1).classify().checks] == ["proved"] * 5


def test_subs_refuses_what_is_not_a_parameter_value():
    """Keys must be the system's parameters (by symbol or name), values exact and free of the variables; a value
    that zeroes a denominator leaves the system undefined (it once held zoo); each is one InputError."""
    from kovrod.models.kirchhoff import static_system

    rod = static_system(None, None)
    assert rod.subs({"a": "1/2", "b": 1}).rhs == static_system(sp.Rational(1, 2), 1).rhs
    for values, message in (({"a": "0"}, "not defined"), ({"a": "k1"}, "must not depend on the variables"),
                            ({"zz": 1}, "'zz' is not a parameter"), ({"a": 0.5}, "must be exact"),
                            ("a=1/2", "takes a mapping"), ({"a": "nan"}, "not a finite real number")):
        with pytest.raises(InputError, match=message):
            rod.subs(values)
