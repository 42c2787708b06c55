"""The adoption boundary: user expressions in any spelling meet kovrod's own symbols, or are refused.

The property suite decides "is this polynomial in the span of the known integrals?" on its own, by
exact linear algebra (python-flint) on coefficient vectors of the integrals written out here from
their definitions, and holds every check of the API to that verdict.
"""

import flint
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from kovrod.core.parse import adopt_residual, parse_expression
from kovrod.core.system import adopt, adopt_point
from kovrod.core.checks import identity_check
from kovrod.analysis.integrals import conservation_check, independence_check, involution_check
from kovrod.models.kirchhoff import static_system
from kovrod.models.static import StaticRod
from kovrod.core.errors import InputError
from kovrod.models.poisson import bracket
from kovrod.core.symbols import STATE

# Plain symbols, no assumptions: what sp.Symbol("k1") and sp.parse_expr give a user.
PLAIN = sp.symbols("k1 k2 k3 g1 g2 g3")
k1, k2, k3, g1, g2, g3 = PLAIN
MONOMIALS = [m for m in sp.itermonomials(PLAIN, 4)]
INDEX = {m: i for i, m in enumerate(sorted(MONOMIALS, key=sp.default_sort_key))}


def known(a, b, kovalevskaya):
    """H, |g|^2, m.g (and C4 at (1/2, 1)) from their definitions, in plain symbols."""
    h = (k1**2 + a * k2**2 + b * k3**2) / 2 + g3
    c2 = g1**2 + g2**2 + g3**2
    c3 = k1 * g1 + a * k2 * g2 + b * k3 * g3
    generators = [h, c2, c3]
    products = [p * q for i, p in enumerate(generators) for q in generators[i:]]
    basis = [sp.Integer(1), *generators, *products]
    if kovalevskaya:
        basis.append((k3**2 - k1**2 - 2 * g3) ** 2 + (2 * k1 * k3 - 2 * g1) ** 2)
    return [sp.expand(f) for f in basis]


def vector(expr):
    row = [0] * len(INDEX)
    for monomial, coefficient in sp.Poly(sp.expand(expr), *PLAIN).as_dict().items():
        row[INDEX[sp.Mul(*(x**e for x, e in zip(PLAIN, monomial)))]] = coefficient
    return [flint.fmpq(int(sp.Rational(c).p), int(sp.Rational(c).q)) for c in row]


def in_span(expr, basis):
    """The independent oracle: rank of the basis rows with and without ``expr``."""
    rows = [vector(f) for f in basis]
    return flint.fmpq_mat([*rows, vector(expr)]).rank() == flint.fmpq_mat(rows).rank()


KOVALEVSKAYA = known(sp.Rational(1, 2), 1, True)
GENERIC_POINTS = [(sp.Rational(1, 3), sp.Rational(2, 5)), (sp.Rational(3, 7), sp.Rational(5, 3)),
                  (sp.Rational(2, 3), sp.Rational(3, 4))]

small = st.integers(-3, 3)
rationals = st.builds(sp.Rational, st.integers(-5, 5).filter(bool), st.integers(1, 4))
perturbation = st.dictionaries(st.sampled_from(sorted(MONOMIALS, key=sp.default_sort_key)), rationals, max_size=3)
spelling = st.sampled_from(["kovrod", "plain", "string", "assumed"])
ASSUMED = sp.symbols("k1 k2 k3 g1 g2 g3", complex=True)  # other assumptions than kovrod's real=True, implied by it


def spelled(expr, how):
    """The same polynomial as kovrod symbols, plain symbols, symbols with other assumptions, or text."""
    if how in ("kovrod", "assumed"):
        return expr.xreplace(dict(zip(PLAIN, STATE if how == "kovrod" else ASSUMED)))
    return str(expr) if how == "string" else expr


def polynomial(basis, weights, extra):
    return sp.expand(sum(w * f for w, f in zip(weights, basis)) + sum(c * m for m, c in extra.items()))


def assert_refuted_with_witness(check, derivative):
    assert check.status == "refuted", check.detail
    point = {x: sp.Rational(check.witness[x.name]) for x in STATE if x.name in check.witness}
    value = derivative.xreplace(point)
    assert value.is_Rational and value != 0


# Examples per property: the profile of tests/conftest.py (10, or 25 under CI).
property_settings = settings(deadline=None, suppress_health_check=[HealthCheck.too_slow])


@property_settings
@given(st.lists(small, min_size=11, max_size=11), perturbation, spelling)
def test_conserved_exactly_when_in_the_span_of_the_known_integrals(weights, extra, how):
    rod = static_system("1/2", 1)
    expr = polynomial(KOVALEVSKAYA, weights, extra)
    check = conservation_check("P", spelled(expr, how), rod)
    if in_span(expr, KOVALEVSKAYA):
        assert check.status == "proved"
    else:
        assert_refuted_with_witness(check, rod.lie(spelled(expr, "kovrod")))


@property_settings
@given(st.lists(small, min_size=10, max_size=10), perturbation, spelling, st.sampled_from(GENERIC_POINTS))
def test_at_generic_stiffnesses_only_energy_casimirs_and_products_are_conserved(weights, extra, how, point):
    basis = known(*point, False)
    rod = static_system(*point)
    expr = polynomial(basis, weights, extra)
    check = conservation_check("P", spelled(expr, how), rod)
    assert check.status == ("proved" if in_span(expr, basis) else "refuted")


@property_settings
@given(st.sampled_from(sorted(MONOMIALS, key=sp.default_sort_key)), rationals, spelling)
def test_c4_plus_a_monomial_is_refuted_with_a_witness(monomial, coefficient, how):
    rod = static_system("1/2", 1)
    expr = sp.expand(KOVALEVSKAYA[-1] + coefficient * monomial)
    check = conservation_check("C4 + m", spelled(expr, how), rod)
    if in_span(expr, KOVALEVSKAYA):  # only the constant monomial
        assert monomial == 1 and check.status == "proved"
    else:
        assert_refuted_with_witness(check, rod.lie(spelled(expr, "kovrod")))


@property_settings
@given(st.lists(small, min_size=11, max_size=11), perturbation, spelling, spelling)
def test_bracket_with_the_energy_vanishes_exactly_on_the_span(weights, extra, how, how_h):
    """{P, H} = -dP/ds, so the oracle of conservation decides involution with H."""
    expr = polynomial(KOVALEVSKAYA, weights, extra)
    check = involution_check(StaticRod("1/2", 1), ("P", "H"), spelled(expr, how), spelled(KOVALEVSKAYA[1], how_h))
    assert check.status == ("proved" if in_span(expr, KOVALEVSKAYA) else "refuted")


@property_settings
@given(st.lists(small, min_size=11, max_size=11).filter(lambda w: any(w[1:])), spelling)
def test_a_function_of_the_integrals_is_never_proved_independent_of_them(weights, how):
    integrals = KOVALEVSKAYA[1:4] + KOVALEVSKAYA[-1:]
    functions = {f"C{i}": spelled(f, how) for i, f in enumerate(integrals, 1)}
    functions["P"] = spelled(polynomial(KOVALEVSKAYA, weights, {}), how)
    point = {name: value for name, value in zip("k1 k2 k3 g1 g2 g3".split(), (1, 2, 3, "1/2", "1/3", 2))}
    assert independence_check(functions, point).status != "proved"


@pytest.mark.parametrize("how", ["plain", "string", "kovrod", "assumed"])
def test_true_integrals_in_any_spelling_are_proved_and_independent(how):
    rod = static_system("1/2", 1)
    names = ["C1", "C2", "C3", "C4"]
    integrals = dict(zip(names, (spelled(f, how) for f in KOVALEVSKAYA[1:4] + KOVALEVSKAYA[-1:])))
    assert all(conservation_check(n, f, rod).status == "proved" for n, f in integrals.items())
    assert involution_check(StaticRod("1/2", 1), ("C1", "C4"), integrals["C1"], integrals["C4"]).status == "proved"
    point = dict(zip(PLAIN, (1, 2, 3, sp.Rational(1, 2), sp.Rational(1, 3), 2)))
    assert independence_check(integrals, point).status == "proved"


@pytest.mark.parametrize("user", ["k1**2+k2", sp.Symbol("k1") ** 2 + sp.Symbol("k2"),
                                  sp.parse_expr("k1**2+k2")])
def test_the_reported_false_proof_is_refuted(user):
    check = conservation_check("X", user, static_system("1/2", 1))
    assert check.status == "refuted" and check.numeric.agrees


def test_system_lie_and_bracket_adopt_plain_symbols():
    rod = static_system("1/2", 1)
    assert rod.lie(sp.Symbol("g1")) == rod.rhs[3]
    assert bracket(sp.Symbol("k1"), sp.Symbol("k2"), 1, 1) == -STATE[2]


@pytest.mark.parametrize("expr, names", [("k1 + x", "x"), ("k1*y + z", "y, z"), ("a*k1", "a"),
                                         (sp.Symbol("q") * STATE[0], "q")])
def test_unknown_symbols_are_refused_by_name(expr, names):
    """At (1/2, 1) the symbol a is no longer a parameter: it is refused, not taken as a constant."""
    with pytest.raises(InputError, match=rf"unknown symbols? {names}:"):
        conservation_check("X", expr, static_system("1/2", 1))


def test_symbolic_parameters_are_matched_by_name_whatever_their_assumptions():
    rod = static_system()
    adopted = adopt(sp.Symbol("a") * sp.Symbol("k2"), rod)
    assert adopted.free_symbols == {rod.parameters[0], rod.variables[1]}
    assert conservation_check("H", "(k1**2 + a*k2**2 + b*k3**2)/2 + g3", rod).status == "proved"


def test_floats_and_undefined_functions_are_refused():
    rod = static_system("1/2", 1)
    with pytest.raises(InputError, match="floats are not exact"):
        adopt(sp.Float(0.5) * STATE[0], rod)
    with pytest.raises(InputError, match="unknown function f"):
        adopt(sp.Function("f")(STATE[0]), rod)


@pytest.mark.parametrize("text, message", [
    ("__import__('os').system('true')", "system is not a known function"),
    ("k1.__class__", "Attribute is not allowed"),
    ("(lambda: 1)()", "not a known function"),
    ("k1 if k2 else k3", "IfExp is not allowed"),
    ("k1 +", "not an expression"),
    ("0x10*k1", "decimal digits, not 0x10"),
    ("2j*k1", "Constant is not allowed"),
    ("k\u0661 + 1", "only ASCII"),
    ("\uff4b1", "only ASCII"),
    ("k1**10**9", "exponents are at most 100"),
    ("9" * 1001, "at most 1000 digits; this one has 1001"),
    ("1e999*k1", "at most 60 digits"),
    ("k1 " * 10_000, "at most 20000 characters"),
])
def test_text_is_never_evaluated_and_bounded(text, message):
    with pytest.raises(InputError, match=message):
        adopt(text, static_system("1/2", 1))


def test_decimals_in_text_are_exact_and_powers_may_be_written_with_a_caret():
    x = sp.Symbol("x")
    assert parse_expression("0.1*x^2", {"x": x}) == x**2 / 10
    assert parse_expression("sqrt(x)*pi", {"x": x}) == sp.sqrt(x) * sp.pi


def test_points_and_residuals_adopt_names():
    rod = static_system("1/2", 1)
    assert adopt_point({"k1": "1/2", sp.Symbol("g3"): 2}, rod) == {STATE[0]: sp.Rational(1, 2), STATE[5]: 2}
    with pytest.raises(InputError, match="unknown symbol x"):
        adopt_point({"x": 1}, rod)
    assert adopt_residual("k1 - k1") == 0
    assert identity_check("equivalent", ["t"], "text", ["(k1 + 1)**2 - k1**2 - 2*k1 - 1"]).status == "proved"
    with pytest.raises(InputError, match="unknown symbol zz"):
        identity_check("equivalent", ["t"], "text", ["zz - 1"])


def test_api_misuse_says_what_to_pass():
    with pytest.raises(InputError, match="expected a kovrod System"):
        conservation_check("H", "k1", "static_system")
    with pytest.raises(InputError, match="residuals must be a list"):
        identity_check("equivalent", ["t"], "text", "k1 - k1")
    with pytest.raises(InputError, match="expected an exact number"):
        adopt([1, 2], static_system())


@pytest.mark.parametrize("text", ["nan", "zoo", "oo", "-oo", "I*k1", "k1 + inf"])
def test_the_names_of_what_is_not_a_finite_real_number_are_refused(text):
    """canonical read 'nan', 'zoo', 'oo' as plain symbols of those names and 'pi' as a symbol named pi."""
    from kovrod.core.system import canonical

    with pytest.raises(InputError, match="is not a finite real number"):
        canonical(text)
    assert canonical("pi*k1").has(sp.pi) and canonical("E - E") == 0


@pytest.mark.parametrize("text", ["sqrt(-1)", "log(-1)", "sqrt(k1**2 - k1**2 - 1)"])
def test_a_value_that_is_not_real_is_refused(text):
    """sqrt(-1) was read as I (while 'I' itself was refused), so an imaginary constant was 'proved' conserved."""
    from kovrod.core.system import canonical

    with pytest.raises(InputError, match="not real"):
        canonical(text)


def test_canonical_refuses_floats_as_the_checks_do():
    from kovrod.core.system import canonical

    with pytest.raises(InputError, match="canonical forms are exact"):
        canonical(sp.Float(0.5) * sp.Symbol("k1"))
    assert canonical(sp.Rational(1, 2) * sp.Symbol("k1")) == sp.Symbol("k1") / 2
