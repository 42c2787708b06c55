"""Tests of kovrod.analysis.search: the polynomial first-integral search and its conditions on (a, b)."""

import json

import pytest
import sympy as sp

from kovrod.analysis.integrals import conservation_check
from kovrod.paper.routes.integrals import kovalevskaya_candidates
from kovrod.models.kirchhoff import static_system
from kovrod.core.errors import InputError
from kovrod.models.poisson import casimirs, hamiltonian
from kovrod.models.static import StaticRod
from kovrod.report.model import Query
from kovrod.analysis.search import (SYMMETRIES, Component, conditions, curve, generators, level_check, lie_matrix,
                                    new_integrals, nullspace, point, search, weighted_degree, weighted_monomials)
from kovrod.targets.search import report
from kovrod.core.symbols import STATE, a, b, g1, g2, g3, k1, k2, k3


def test_monomial_counts():
    """By hand: weight 2 = k-degree 2 (6 monomials) + one g (3) = 9; weight 4 = k^4 (15) + k^2 g (6*3 = 18)
    + g^2 (6) = 39; modulo m.g the 3 monomials k1 g1 * (k1, k2, k3) are dropped: 36."""
    assert len(weighted_monomials(2)) == 9
    assert len(weighted_monomials(4)) == 39
    assert len(weighted_monomials(4, level=True)) == 36
    assert weighted_degree(k1**2 * g1 + g3**2) == 4
    with pytest.raises(ValueError):
        weighted_degree(k1 + g1)


def test_symmetries_commute_with_the_flow():
    """By hand for (k1, -k2, -k3, -g1, g2, g3): k1' = (a-b) k2 k3 + g2 is unchanged, k2' = ((b-1) k1 k3 - g1)/a
    and k3' = (1-a) k1 k2 / b change sign, g1' = g2 k3 - g3 k2 changes sign, g2' = g3 k1 - g1 k3 and
    g3' = g1 k2 - g2 k1 are unchanged: f(S x) = S f(x).  A sign change that is NOT a symmetry
    (only k1 -> -k1) must fail."""
    system = static_system()
    for signs in SYMMETRIES + ((-1, 1, 1, 1, 1, 1),):
        flip = {x: s * x for x, s in zip(STATE, signs)}
        ok = all(sp.expand(f.xreplace(flip) - s * f) == 0 for f, s in zip(system.rhs, signs))
        assert ok == (signs in SYMMETRIES)


def test_matrix_blocks_cover_all_columns():
    matrix = lie_matrix(3)
    columns = sorted(j for cols, _ in matrix.blocks for j in cols)
    assert columns == list(range(len(weighted_monomials(3))))


def test_energy_is_the_only_weight_two_integral_at_a_generic_point():
    """At (2, 3): H = (k1^2 + 2 k2^2 + 3 k3^2)/2 + g3, so the primitive form is k1^2 + 2k2^2 + 3k3^2 + 2 g3."""
    assert nullspace(2, point(StaticRod(2, 3))) == [k1**2 + 2 * k2**2 + 3 * k3**2 + 2 * g3]


def test_lagrange_integral_k3_on_a_equal_one():
    """By hand: k3' = (1 - a) k1 k2 / b vanishes identically iff a = 1, so k3 is the weight-1 integral there."""
    assert new_integrals(StaticRod(1, sp.Rational(3, 5)), 1) == [k3]
    assert new_integrals(StaticRod(sp.Rational(3, 5), sp.Rational(3, 5)), 1) == []


@pytest.mark.parametrize("point_", [(sp.Rational(1, 3), sp.Rational(2, 7)), (sp.Rational(3, 5), sp.Rational(7, 4)),
                                    (sp.Rational(1, 3), 1)])
def test_negative_controls_no_new_integral_at_generic_points(point_):
    """Off a = 1 and the Kovalevskaya point nothing beyond H, m.g, |g|^2 up to weight 4, also on the level
    m.g = 0 up to weight 3 ((1/3, 1) lies on b = 1 like the Kovalevskaya and Goryachev-Chaplygin points)."""
    place = point(StaticRod(*point_))
    assert len(generators(place, 4)) == 3
    assert len(generators(place, 3, level=True)) == 2


def test_kovalevskaya_point_rediscovered_with_c4():
    """At (1/2, 1) one new weight-4 integral F appears.  The paper's C4 is conserved there and lies in
    span(F, H^2, |g|^2) with a non-zero coefficient on F: C4 is not in span(H^2, |g|^2), since C4 has the
    monomial k1^2 k3^2 with coefficient -2 + 4 = 2 (from (k3^2 - k1^2)^2 and (2 k1 k3)^2) while H^2 has
    k1^2 k3^2 / 2 and k1^4 / 4, so matching k1^4 (C4: 1) forces 4 H^2 whose k1^2 k3^2 is 2, then
    k1^2 k2^2 (C4: 0, 4 H^2: 1) cannot be cancelled by |g|^2."""
    fresh = new_integrals(StaticRod(sp.Rational(1, 2), 1), 4)
    assert len(fresh) == 1
    system = static_system(sp.Rational(1, 2), 1)
    assert conservation_check("F", fresh[0], system).status == "proved"
    c4 = kovalevskaya_candidates()["C4"]
    h, gg = hamiltonian(sp.Rational(1, 2), 1), casimirs(sp.Rational(1, 2), 1)["|g|^2"]
    x, y, z = sp.symbols("x y z")
    residual = sp.Poly(sp.expand(c4 - x * fresh[0] - y * h**2 - z * gg), *STATE).coeffs()
    (solution,) = sp.solve(residual, [x, y, z], dict=True)
    assert solution[x] != 0
    assert sp.solve(sp.Poly(sp.expand(c4 - y * h**2 - z * gg), *STATE).coeffs(), [y, z], dict=True) == []


def test_goryachev_chaplygin_conditional_integral():
    """At (1/4, 1) a weight-3 polynomial L is conserved on m.g = 0 but not on the whole space (a conditional
    integral): dL/ds is a non-zero multiple of m.g.  Negative control: at (1/3, 1) nothing on the level."""
    (found,) = new_integrals(StaticRod(sp.Rational(1, 4), 1), 3, level=True)
    assert weighted_degree(found) == 3
    assert level_check(StaticRod(sp.Rational(1, 4), sp.Integer(1)), "L", found).status == "proved"
    assert conservation_check("L", found, static_system(sp.Rational(1, 4), 1)).status == "refuted"
    assert new_integrals(StaticRod(sp.Rational(1, 3), 1), 3, level=True) == []


def test_symbolic_search_weight_four_finds_lagrange_and_kovalevskaya():
    """With no hint: the line a = 1 from weight 1, the point (1/2, 1) and its image (2, 2) under the swap
    (a, b) -> (1/a, b/a) (proved in kovrod.models.kirchhoff) at weight 4; nothing else in a, b > 0."""
    found = {(c.kind, c.equations, c.weight) for c in search(StaticRod(), 4)}
    assert found == {("curve", (a - 1,), 1), ("point", (a - sp.Rational(1, 2), b - 1), 4),
                     ("point", (a - 2, b - 2), 4)}
    assert all(not conditions(StaticRod(), w)[1] for w in range(1, 5))


def test_symbolic_level_search_finds_goryachev_chaplygin():
    """On m.g = 0, weight 3: (1/4, 1) (the paper's Goryachev-Chaplygin point) and its swap image (4, 4)."""
    found = {c.equations for c in conditions(StaticRod(), 3, level=True)[0]}
    assert (a - sp.Rational(1, 4), b - 1) in found and (a - 4, b - 4) in found
    assert (a - sp.Rational(1, 3), b - 1) not in found


def test_line_search_on_b_equal_one():
    """On b = 1 the weight-4 integrals grow at a = 1 (the Lagrange line) and a = 1/2 (Kovalevskaya) only."""
    points = {c.equations for c in conditions(StaticRod(None, 1), 4, False)[0]}
    assert points == {(a - 1, b - 1), (a - sp.Rational(1, 2), b - 1)}


def test_curve_parametrisation_and_refusal():
    assert curve(b - 2 * a).ab == (a, 2 * a)
    with pytest.raises(NotImplementedError):
        curve(a**2 + b**2 - 1)
    assert Component("point", (a - sp.Rational(1, 2), b - 1), 4).place().ab == (sp.Rational(1, 2), 1)


def test_report_rejects_bad_weight():
    with pytest.raises(InputError, match="--weight must be an integer from 1 to 9 at a point"):
        report(Query(weight=0))
    with pytest.raises(InputError, match="1 to 8 over a line or the plane; got 9"):
        report(Query(weight=9))
    with pytest.raises(InputError, match="got 10"):
        report(Query(a="1/2", b=1, weight=10))


def test_cli_search_json_at_the_kovalevskaya_point(derived):
    status, out, err = derived("search", "--a", "1/2", "--b", "1", "--weight", "4", "--format", "json")
    assert status == 0, err
    data = json.loads(out)["search"]
    assert data["weight"] == 4
    assert [entry["weight"] for entry in data["integrals"]] == [4]
    polynomial = sp.parse_expr(data["integrals"][0]["polynomial"], {str(x): x for x in STATE})
    assert static_system(sp.Rational(1, 2), 1).lie(polynomial) == 0
    assert all(c["status"] == "proved" for c in data["checks"])


def test_cli_search_latex_and_bad_weight(derived):
    status, out, _ = derived("search", "--a", "1/4", "--b", "1", "--weight", "3", "--format", "latex")
    assert status == 0 and r"\section{search" in out
    status, out, err = derived("search", "--weight", "0")
    assert status == 2 and out == "" and err.count("\n") == 1 and "--weight" in err


def test_user_expressions_are_adopted():
    """Plain symbols and text name kovrod's a, b, k, g (before, plain a made curve() fail and weighted_degree 0)."""
    assert curve(sp.Symbol("a") - 1).ab == (1, b) and curve("b - 2*a").ab == (a, 2 * a)
    assert weighted_degree(sp.Symbol("k1") ** 2 + sp.Symbol("g1")) == 2 and weighted_degree("k1*g2") == 3
    with pytest.raises(InputError, match="on a and b alone"):
        curve("a - k1")
    with pytest.raises(InputError, match="unknown symbol z"):
        curve("a - z")


@pytest.mark.parametrize("weight", [0, -1, 9, "4.5", None])
def test_search_refuses_weights_outside_the_one_bound(weight):
    """search(0) and search(-1) returned [] silently and search(10) ran unbounded: one bound (kovrod.core.params.weight)."""
    from kovrod.analysis.search import search

    with pytest.raises(InputError, match="max_weight must be an integer"):
        search(StaticRod(), weight)


def test_search_accepts_an_exact_string_weight():
    from kovrod.analysis.search import search

    assert search(StaticRod(), "2") == search(StaticRod(), 2)


@pytest.mark.parametrize("text", ["\u0663", "\uff14", "3.5"])
def test_cli_weight_in_ascii_digits_only(derived, text):
    status, out, err = derived("search", "--a", "1/2", "--b", "1", "--weight", text)
    assert status == 2 and out == "" and err.count("\n") == 1 and "--weight" in err


def test_lie_matrix_is_built_once_however_called():
    """lie_matrix(w) and lie_matrix(w, False) are the same (cached) object."""
    assert lie_matrix(3) is lie_matrix(3, False) is lie_matrix(3, level=False)


def test_level_check_of_a_large_power_is_divided_on_flint(monkeypatch):
    """(g1 + k1)**50: its quotient by m.g has 20 800 terms (sympy.reduced and the residual built from it
    took about 27 s).  The work is bounded by what runs, not by a clock: a polynomial with rational
    coefficients is divided by one flint divmod and never reaches sympy.reduced (made to fail here).
    Refuted, which the test sees by itself: at k = (1, 0, 0), g = (0, 1, 0), on the level m.g = 0, dF/ds
    is not zero (sympy's own derivative along the rod's right-hand sides)."""
    def sympy_division(*args, **kwargs):
        raise AssertionError("sympy.reduced was called")

    function = (g1 + k1) ** 50
    rod = static_system(sp.Rational(1, 4), 1)
    at = dict(zip(STATE, (1, 0, 0, 0, 1, 0)))
    assert sp.Add(*(sp.diff(function, x) * f for x, f in zip(STATE, rod.rhs))).xreplace(at) != 0
    monkeypatch.setattr(sp, "reduced", sympy_division)
    check = level_check(StaticRod(sp.Rational(1, 4), 1), "F", function)
    assert check.status == "refuted" and check.method == "symbolic"
    with pytest.raises(AssertionError, match="sympy.reduced"):  # the control: the patch is live
        level_check(StaticRod(sp.Rational(1, 4), 1), "F", sp.pi * k1)


def test_level_check_proves_a_multiple_of_the_level():
    """m.g times anything is conserved on m.g = 0 (m.g itself is conserved): m.g = g1 k1 + g2 k2/4 + g3 k3 at
    (1/4, 1), written here; the quotient is the derivative of the other factor."""
    mg = g1 * k1 + g2 * k2 / 4 + g3 * k3
    assert level_check(StaticRod(sp.Rational(1, 4), 1), "F", mg * (k1 + g2) ** 3).status == "proved"
    assert level_check(StaticRod(sp.Rational(1, 4), 1), "F", mg * (k1 + g2) ** 3 + k1).status == "refuted"


@pytest.mark.parametrize("function", ["pi*k1", "k1*log(512)", "pi**50*(g3 + pi)"])
def test_level_check_of_a_polynomial_with_irrational_coefficients(function):
    """Still a polynomial in the variables: decided (by sympy's division), not a NotRational traceback.
    Each is pi (or log 512) times a polynomial that the rational route refutes."""
    rational = {"pi*k1": "k1", "k1*log(512)": "k1", "pi**50*(g3 + pi)": "g3"}[function]
    assert level_check(StaticRod(sp.Rational(1, 4), 1), "F", rational).status == "refuted"
    assert level_check(StaticRod(sp.Rational(1, 4), 1), "F", function).status == "refuted"
