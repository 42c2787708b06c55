"""First integrals: the Kovalevskaya point and its negative controls."""

import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from kovrod.analysis.integrals import conservation_check, conservation_conditions, independence_check, involution_check
from kovrod.paper.routes.integrals import kovalevskaya_candidates
from kovrod.models.kirchhoff import static_system
from kovrod.models.static import StaticRod
from kovrod.models.poisson import casimirs, hamiltonian
from kovrod.core.symbols import STATE, a, b, g1, g3, k1, k3

HALF, ONE = sp.Rational(1, 2), sp.Integer(1)


def test_energy_and_casimirs_are_conserved_for_symbolic_a_b():
    system = static_system()
    for name, function in {"H": hamiltonian(), **casimirs()}.items():
        assert conservation_check(name, function, system).status == "proved"


def test_kovalevskaya_integrals_are_conserved_and_in_involution():
    system = static_system(HALF, ONE)
    candidates = kovalevskaya_candidates()
    assert all(conservation_check(n, f, system).status == "proved" for n, f in candidates.items())
    names = list(candidates)
    for i, p in enumerate(names):
        for q in names[i + 1:]:
            check = involution_check(StaticRod(HALF, ONE), (p, q), candidates[p], candidates[q])
            assert check.status == "proved" and check.consistent


def test_independence_is_proved_and_a_dependent_set_is_not():
    """C4 -> C1^2 + 3 C2 makes the fourth gradient 2 C1 grad C1 + 3 grad C2: rank 3 everywhere.
    A rank drop at one point cannot prove dependence, so the verdict is undecided, not proved."""
    point = dict(zip(STATE, (1, 2, 3, sp.Rational(1, 2), sp.Rational(1, 3), 2)))
    candidates = kovalevskaya_candidates()
    assert independence_check(candidates, point).status == "proved"
    dependent = dict(candidates, C4=candidates["C1"] ** 2 + 3 * candidates["C2"])
    check = independence_check(dependent, point)
    assert check.status == "undecided" and "rank 3 of 4" in check.detail and check.numeric.agrees


def test_c4_is_refuted_off_the_kovalevskaya_point_with_a_true_witness():
    system = static_system(sp.Rational(1, 3), ONE)
    check = conservation_check("C4", kovalevskaya_candidates()["C4"], system)
    assert check.status == "refuted" and check.numeric.agrees
    state = {sp.Symbol(k, real=True): sp.Rational(v) for k, v in check.witness.items()}
    state = {x: state.get(x, 0) for x in STATE}
    assert system.lie(kovalevskaya_candidates()["C4"]).xreplace(state) != 0


def test_perturbed_c4_is_not_conserved_even_at_the_kovalevskaya_point():
    perturbed = (k3**2 - k1**2 - 3 * g3) ** 2 + (2 * k1 * k3 - 2 * g1) ** 2
    assert conservation_check("C4'", perturbed, static_system(HALF, ONE)).status == "refuted"


def test_conditions_single_out_the_kovalevskaya_point():
    """dC4/ds has coefficients polynomial in a, b; their only common positive zero is (1/2, 1)."""
    assert conservation_conditions(kovalevskaya_candidates()["C4"], [a, b], static_system()) == [{a: HALF, b: ONE}]
    u, v = sp.symbols("u v")
    family = (k3**2 - k1**2 + u * g3) ** 2 + (2 * k1 * k3 + v * g1) ** 2
    assert conservation_conditions(family, [a, b, u, v], static_system()) == [{a: HALF, b: ONE, u: -2, v: -2}]


@given(st.fractions(min_value="1/10", max_value=3, max_denominator=12),
       st.fractions(min_value="1/10", max_value=3, max_denominator=12))
def test_symbolic_verdict_and_mpmath_agree_at_random_rational_points(p, q):
    system = static_system(p, q)
    check = conservation_check("C4", kovalevskaya_candidates()["C4"], system)
    expected = "proved" if (p, q) == (HALF, ONE) else "refuted"
    assert check.status == expected
    assert check.consistent


def _family():
    u, v = sp.symbols("u v")
    k1, _, k3, g1, _, g3 = STATE
    return (k3**2 - k1**2 + u * g3) ** 2 + (2 * k1 * k3 + v * g1) ** 2, [u, v]


@pytest.mark.parametrize("where, which", [(w, c) for w in ("plane", "a = 1/2", "b = 1", "a = 1/3") for c in ("C4", "F(u, v)")]
                         + [("(1/2, 1)", "F(u, v)")])
def test_conditions_by_elimination_are_the_groebner_ones(where, which):
    """The flint elimination finds exactly the solutions (same trees) of sympy's lex Groebner basis."""
    from kovrod.analysis.integrals import _groebner_conditions, _ordered, _rational_conditions
    from kovrod.paper.routes.integrals import kovalevskaya_candidates
    from kovrod.models.kirchhoff import static_system
    from kovrod.core.symbols import a, b

    values = {"plane": (a, b), "a = 1/2": (sp.Rational(1, 2), b), "b = 1": (a, 1), "(1/2, 1)": (sp.Rational(1, 2), 1),
              "a = 1/3": (sp.Rational(1, 3), b)}[where]
    family, coefficients = _family()
    candidate, extra = (kovalevskaya_candidates()["C4"], []) if which == "C4" else (family, coefficients)
    unknowns = tuple(x for x in values if isinstance(x, sp.Symbol)) + tuple(extra)
    equations = static_system(*values).lie_coefficients(candidate, unknowns)
    positive = [x for x in unknowns if x.is_positive]
    found = _rational_conditions(equations, unknowns, positive)
    assert found is not None
    expected = _groebner_conditions(equations, unknowns, positive)
    assert [sp.srepr(s) for s in _ordered(found)] == [sp.srepr(s) for s in expected]


def test_jacobian_on_flint_is_sympys():
    """The gradients at an exact point, from flint, equal sympy's diff + xreplace entry for entry; a
    point that leaves a symbol free is left to sympy (None)."""
    from kovrod.analysis.integrals import _GENERIC_STATE, jacobian_at
    from kovrod.paper.routes.integrals import kovalevskaya_candidates

    functions = list(kovalevskaya_candidates().values()) + [a * k1**2 * g3 - b * k3 / 7]
    point = {**_GENERIC_STATE, a: sp.Rational(1, 2), b: sp.Integer(3)}
    expected = sp.Matrix([[sp.diff(f, x) for x in STATE] for f in functions]).xreplace(point)
    assert jacobian_at(functions, point).tolist() == expected.tolist()
    assert jacobian_at(functions, _GENERIC_STATE) is None


def test_jacobian_at_a_point_of_rational_functions_is_sympys():
    """The quotient rule at the point (twistless counts its constants with it) against sympy's diff."""
    from kovrod.analysis.integrals import jacobian_at
    from kovrod.core.symbols import a, g1, k1, k2

    functions = [k1 / (a * k2) + g1**2, (k1 - g1) / (1 + k2**2)]
    variables = (k1, k2, g1)
    point = {k1: sp.Rational(3, 2), k2: sp.Rational(-1, 3), g1: sp.Integer(2), a: sp.Rational(5, 7)}
    expected = sp.Matrix([[sp.diff(f, x) for x in variables] for f in functions]).xreplace(point)
    assert jacobian_at(functions, point, variables) == expected
