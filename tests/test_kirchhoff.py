"""The static Kirchhoff system derived from the vector equations."""

import pytest
import sympy as sp

from kovrod.core.checks import identity_check
from kovrod.models.kirchhoff import balance_equations, static_system, swap_change, swap_check
from kovrod.core.symbols import STATE, a, b, g1, g2, g3, k1, k2, k3
from kovrod.core.system import canonical, pushforward_residual


def test_derived_system_matches_the_hand_projection():
    """Hand projection of the vector equations onto the frame.

    g' = 0 in space: g_i' + (k x g)_i = 0, so g1' = k3 g2 - k2 g3, g2' = k1 g3 - k3 g1, g3' = k2 g1 - k1 g2.
    m = (k1, a k2, b k3); m' + d3 x g = 0 reads m_i' + (k x m)_i + (e3 x g)_i = 0 with
    k x m = ((b - a) k2 k3, (1 - b) k1 k3, (a - 1) k1 k2) and e3 x g = (-g2, g1, 0):
    k1' = g2 - (b - a) k2 k3,  a k2' = (b - 1) k1 k3 - g1,  b k3' = (1 - a) k1 k2.
    """
    by_hand = {
        k1: g2 - (b - a) * k2 * k3,
        k2: ((b - 1) * k1 * k3 - g1) / a,
        k3: (1 - a) * k1 * k2 / b,
        g1: k3 * g2 - k2 * g3,
        g2: k1 * g3 - k3 * g1,
        g3: k2 * g1 - k1 * g2,
    }
    derived = static_system()
    assert derived.variables == STATE
    assert all(canonical(derived.field[v] - by_hand[v]) == 0 for v in STATE)
    assert derived.parameters == (a, b)


def test_exact_parameters_give_the_substituted_system():
    half = static_system("1/2", 1)
    assert half.parameters == ()
    assert half.field[k2] == -2 * g1
    assert static_system(sp.Rational(1, 2), 1) is half  # cached on exact parameters
    assert all(canonical(f - g.xreplace({a: sp.Rational(1, 2), b: 1})) == 0
               for f, g in zip(half.rhs, static_system().rhs))


def test_balance_equations_are_linear_in_the_derivatives():
    rows = balance_equations(a, b)
    assert len(rows) == 6
    assert all(sp.Poly(row, *sp.symbols("dk1 dk2 dk3 dg1 dg2 dg3", real=True)).total_degree() == 1 for row in rows)


def test_volume_is_preserved_for_all_a_b():
    assert static_system().divergence() == 0


def test_swap_symmetry_is_proved_symbolically_and_at_a_point():
    assert swap_check().status == "proved"
    assert swap_check("1/3", 2).status == "proved"


def test_swap_without_force_rescaling_is_refuted():
    """Negative control: the map must divide g by a; dropping the factor breaks the conjugacy (a != 1)."""
    wrong = (k2, -k1, k3, g2, -g1, g3)
    residuals = pushforward_residual(static_system(), static_system(1 / a, b / a), wrong)
    check = identity_check("symmetry", ["static"], "swap without force rescaling", residuals)
    assert check.status == "refuted"
    assert swap_change(a)[3] == g2 / a


@pytest.mark.parametrize("a, b", [(None, None), ("1/2", 1), (2, "3/7")])
def test_rates_solved_on_flint_are_linsolves(a, b):
    """The static rates from the diagonal flint solve equal sympy's linsolve, in canonical form."""
    from kovrod.models.kirchhoff import balance_equations
    from kovrod.core.params import stiffness
    from kovrod.core.symbols import DSTATE
    from kovrod.core.system import canonical

    a_value, b_value = stiffness(a, b)
    (solution,) = sp.linsolve(list(balance_equations(a_value, b_value)), list(DSTATE))
    assert [sp.srepr(e) for e in static_system(a, b).rhs] == [sp.srepr(canonical(e)) for e in solution]
