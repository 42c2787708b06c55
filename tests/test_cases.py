"""The catalogue: each conversion pinned with its hand derivation; restrictions verified."""

import json

import pytest
import sympy as sp

from kovrod.analysis.cases import (CASES, body_moments, convert, fold_curve, free_rod_check, invariant_manifold_check,
                                   particular_solution, particular_solution_check, rod_relations, same_curve,
                                   steklov_check, steklov_meeting_point)
from kovrod.paper.routes.cases import audit_rows, catalogue, compare_with_print
from kovrod.core.symbols import a, b
from kovrod.models.static import StaticRod

half, quarter = sp.Rational(1, 2), sp.Rational(1, 4)


def test_lagrange():
    """B = C: ordering 1 gives a = C/B = 1, ordering 2 a = B/C = 1: the line a = 1 (any b)."""
    assert convert(CASES["Lagrange-Poisson"]).curves == [a - 1]


def test_kovalevskaya():
    """A = B = 2C. Ordering 1 (B = 1, C = a, A = b): b = 1, a = 1/2. Ordering 2 (C = 1, B = a, A = b):
    a = 2, b = 2, folded (1/a, b/a) = (1/2, 1).  One point."""
    conversion = convert(CASES["Kovalevskaya"])
    assert conversion.points == [(half, 1)]
    assert {tuple(br["point"]) for br in conversion.branches} == {(half, 1), (2, 2)}


def test_goryachev_chaplygin():
    """A = B = 4C: ordering 1 b = 1, a = 1/4; ordering 2 (4, 4) -> (1/4, 1)."""
    assert convert(CASES["Goryachev-Chaplygin"]).points == [(quarter, 1)]


def test_complete_symmetry():
    """A = B = C: a = b = 1 in both orderings."""
    assert convert(CASES["complete symmetry"]).points == [(1, 1)]


def test_steklov_bobylev():
    """A = 2C: ordering 1 b = 2a (A/B = 2 C/B), ordering 2 b = 2 (A/C = 2)."""
    curves = convert(CASES["Steklov-Bobylev"]).curves
    assert curves == [b - 2 * a, b - 2]


def test_goryachev_ii():
    """A(8C - 9B) = 16C(C - B). Ordering 1: b(8a - 9) = 16a(a - 1), the print's curve.
    Ordering 2: b(8 - 9a) = 16(1 - a), i.e. b = 16(1 - a)/(8 - 9a) on 0 < a < 8/9: not printed."""
    row = compare_with_print(CASES["Goryachev II"])
    assert same_curve(row["curves"][0], b * (8 * a - 9) - 16 * a * (a - 1))
    assert same_curve(row["curves"][1], b * (8 - 9 * a) - 16 * (1 - a))
    assert row["agrees"] is False and "derived but not printed" in row["difference"]


def test_n_kowalewski():
    """A(9C - 10B) = 18C(C - B). Ordering 1: b(9a - 10) = 18a(a - 1) (printed); ordering 2:
    b(9 - 10a) = 18(1 - a) (not printed)."""
    row = compare_with_print(CASES["N. Kowalewski"])
    assert same_curve(row["curves"][0], b * (9 * a - 10) - 18 * a * (a - 1))
    assert same_curve(row["curves"][1], b * (9 - 10 * a) - 18 * (1 - a))
    assert row["agrees"] is False


def test_chaplygin_ii_symmetric():
    """9(2B - A)(2C - A) = 4BC is symmetric in B, C: both orderings give 9(2 - b)(2a - b) = 4a, the print.
    The relation itself was inferred from the print, so the agreement is reported as by construction (None)."""
    row = compare_with_print(CASES["Chaplygin II"])
    assert len(row["curves"]) == 1 and same_curve(row["curves"][0], 9 * (2 - b) * (2 * a - b) - 4 * a)
    assert row["agrees"] is None and row["difference"].startswith("by construction")


def test_corlis_field_duplicate_of_goryachev_ii_in_print():
    """The print gives Corlis-Field the very curve of Goryachev II; no condition is known, nothing derived."""
    gor, corlis = compare_with_print(CASES["Goryachev II"]), compare_with_print(CASES["Corlis-Field"])
    assert corlis["printed"]["curves"] == gor["printed"]["curves"]
    assert corlis["agrees"] is None and corlis["curves"] == []


def test_fold_swaps_orderings():
    """By homogeneity, P(b, a, 1) is P(b, 1, a) at (1/a, b/a), up to a power of a: folding ordering 1 gives ordering 2."""
    for case in CASES.values():
        for r1, r2 in zip(rod_relations(case.relations, 1), rod_relations(case.relations, 2)):
            assert same_curve(fold_curve(r1), r2)


def test_rows():
    """Pinned: (4.1-list) differs (missing ordering-2 branches, Corlis-Field not derivable); (fig6) agrees."""
    rows = {r.number: r for r in audit_rows()}
    assert rows["4.1-list"].status == "differs"
    assert rows["fig6"].status == "agrees"


def test_catalogue_json_fields():
    for row in catalogue():
        assert {"name", "rigid_body", "restriction", "source", "curves", "printed", "agrees"} <= set(row)


def test_invariant_manifolds_on_and_off():
    """On k1 = 0 the residual is g1 k3 (b - 2a)/a (zero exactly on b = 2a); on k2 = 0 it is g2 k3 (b - 2)."""
    assert invariant_manifold_check(StaticRod(a, 2 * a), 1).status == "proved"
    assert invariant_manifold_check(StaticRod(a, 2), 2).status == "proved"
    assert invariant_manifold_check(StaticRod(a, 3 * a), 1).status == "refuted"
    assert invariant_manifold_check(StaticRod(a, 3), 2).status == "refuted"


def test_free_rod():
    """g = 0: B k' = B k x k, so (|B k|^2)' = 2 B k . (B k x k) = 0 for every (a, b)."""
    assert free_rod_check().status == "proved"


def test_steklov_lines_match_twistless():
    assert steklov_check().status == "proved"


def test_meeting_point():
    """b = 2a and b = 2 meet at a = 1: (1, 2) lies on a = 1 (Lagrange), not at the Kovalevskaya point."""
    meeting = steklov_meeting_point()
    assert meeting["point"] == (1, 2)
    assert "Lagrange-Poisson" in meeting["on_curves_of"] and "Kovalevskaya" not in meeting["at_points_of"]


@pytest.mark.slow
@pytest.mark.parametrize("name, degrees", [("Goryachev II", (2, 4)), ("N. Kowalewski", (2, 3))])
def test_particular_solutions_on_and_off(name, degrees):
    """On the relation (B = 1, C = 1/3: A = 32/57 resp. 4/7) a polynomial particular solution exists and is
    an invariant set of the derived System; moving A off the relation by 1/7, none exists."""
    moments = body_moments(CASES[name], sp.Rational(1, 3))
    solution = particular_solution(moments, degrees)
    assert solution is not None
    assert particular_solution_check(solution).status == "proved"
    off = (moments[0] + sp.Rational(1, 7), moments[1], moments[2])
    assert particular_solution(off, degrees) is None


@pytest.mark.slow
def test_n_kowalewski_relation_is_the_only_one():
    """With A unknown as well (B = 1, C = 1/3), the only A admitting the (2, 3) ansatz is 4/7: on the relation
    A(9C - 10B) = 18C(C - B), i.e. A (3 - 10) = 6 (1/3 - 1), A = -4 / -7 = 4/7 (by hand)."""
    from kovrod.analysis.cases import particular_solutions

    unknown = sp.Symbol("A_unknown", positive=True)
    found = particular_solutions((unknown, 1, sp.Rational(1, 3)), (2, 3), solve_for=[unknown])
    assert [s["moments"][0] for s in found] == [sp.Rational(4, 7)]


@pytest.mark.slow
def test_real_motions_exist():
    """Reality: Q(0) > 0 and R(0) > 0 give real q, r near p = 0.  Goryachev II needs a negative leading
    coefficient of R (with +1 its Q is negative everywhere, so q is imaginary); N. Kowalewski works with +1."""
    from kovrod.models.rigid import kappa1

    for name, degrees, leading in (("Goryachev II", (2, 4), -1), ("N. Kowalewski", (2, 3), 1)):
        solution = particular_solution(body_moments(CASES[name], sp.Rational(1, 3)), degrees, leading)
        assert solution["Q"].subs(kappa1, 0) > 0 and solution["R"].subs(kappa1, 0) > 0
        assert particular_solution_check(solution).status == "proved"


def test_moments_on_relation():
    """Goryachev II with B = 1, C = 1/3: A(8/3 - 9) = 16/3 (1/3 - 1), so A = (-32/9)/(-19/3) = 32/57."""
    assert body_moments(CASES["Goryachev II"], sp.Rational(1, 3)) == (sp.Rational(32, 57), 1, sp.Rational(1, 3))


def test_cli_json(derived):
    status, out, err = derived("cases", "--format", "json")
    assert status == 0, err
    cases = {row["name"]: row for row in json.loads(out)["cases"]["cases"]}
    assert cases["Steklov-Bobylev"]["curves"] == ["-2*a + b", "b - 2"]
    assert cases["Kovalevskaya"]["agrees"] is True


def test_realisability():
    """Hand bounds: an ellipse has b <= 2a/(1+a) < 2a and a rectangle b <= 2a/(1+sigma) (1 - 0.63 t) < 2a, so the
    Steklov-Bobylev lines b = 2a, b = 2 are out of reach for sigma >= 0; circles (a = 1, b = 1/(1+sigma) in [2/3, 1])
    realise the Lagrange line; near a = 0 Goryachev II has b ~ 16a/9, inside the ellipse band [4a/3, 2a]."""
    from kovrod.analysis.cases import realisable

    families = ("ellipse", "rectangle", "limaçon")
    assert not any(realisable(CASES["Steklov-Bobylev"], families).values())
    assert realisable(CASES["Lagrange-Poisson"], families)["ellipse"] == [(1.0, 1.0)]
    (low, _), = realisable(CASES["Goryachev II"], families=("ellipse",))["ellipse"]
    assert low < 0.05


def test_goryachev_chaplygin_level_integral():
    """I = (4, 4, 1), X = (1, 0, 0), torque X x gamma = (0, -gamma3, gamma2).  By hand:
    4 k1' = 3 k2 k3, 4 k2' = -3 k1 k3 - g3, k3' = g2, g3' = g1 k2 - g2 k1 (k = kappa, g = gamma), so for
    F = k3 (k1^2 + k2^2) + k1 g3:  F' = g2 (k1^2 + k2^2) + 2 k3 (3 k1 k2 k3 - 3 k1 k2 k3 - k2 g3)/4 + 3 k2 k3 g3/4
    + k1 (g1 k2 - g2 k1) = g2 k2^2 + k2 k3 g3/4 + k1 k2 g1 = (k2/4)(4 k1 g1 + 4 k2 g2 + k3 g3) = (k2/4) C3.
    On the rod (1/4, 1) the mapped F is conserved on m.g = 0 and refuted off it (positive and negative control)."""
    from kovrod.analysis.cases import goryachev_chaplygin_checks, goryachev_chaplygin_integral
    from kovrod.models.rigid import euler_poisson, gamma3, integrals, kappa1, kappa2, kappa3

    F, multiplier = goryachev_chaplygin_integral()
    assert sp.expand(F - (kappa3 * (kappa1**2 + kappa2**2) + kappa1 * gamma3)) == 0
    system = euler_poisson((4, 4, 1), (1, 0, 0))
    assert sp.expand(system.lie(F) - kappa2 / 4 * integrals((4, 4, 1), (1, 0, 0))["C3"]) == 0
    on, off = goryachev_chaplygin_checks()
    assert on.status == "proved" and off.status == "refuted"


def test_in_domain_counts_roots_as_sympy_finds_them():
    """The exact Sturm count on flint against sympy's real roots on the same grid of a."""
    from kovrod.analysis.cases import _in_domain
    from kovrod.core.symbols import a, b

    def by_sympy(curve):
        if not curve.has(b):
            return any(0 < r <= 1 for r in sp.Poly(curve, a).real_roots())
        return any(r > 0 for k in range(1, 21) for r in sp.Poly(curve.xreplace({a: sp.Rational(k, 20)}), b).real_roots())

    curves = [b - 2 * a, b - 2, b + 1, a - 1, a - 2, 2 * a - 1, b**2 - a, b**2 + a, (b - a) ** 2 - 4, a * b + 1,
              16 * a**2 - 16 * a - 8 * a * b + 9 * b, (a - 3) * b - 1, 4 * a**2 - 1]
    assert [_in_domain(c) for c in curves] == [by_sympy(c) for c in curves]


def test_goryachev_chaplygin_ansatz_solved_as_linsolve_solves_it():
    """The ansatz's linear system solved on flint gives linsolve's solution: the same F and multiplier trees."""
    from kovrod.analysis.cases import goryachev_chaplygin_integral
    from kovrod.models.rigid import BODY_STATE, euler_poisson, gamma1, gamma3, integrals, kappa1, kappa2, kappa3

    system = euler_poisson((4, 4, 1), (1, 0, 0))
    u, v, w = sp.symbols("u v w")
    cs = sp.symbols("c1:7")
    ansatz = kappa3 * (kappa1**2 + kappa2**2) + u * kappa1 * gamma3 + v * kappa3 * gamma1 + w * kappa2 * gamma3
    multiplier = sum(c * x for c, x in zip(cs, BODY_STATE))
    residual = sp.expand(system.rate(ansatz, (u, v, w)) - multiplier * integrals((4, 4, 1), (1, 0, 0))["C3"])
    (values,) = sp.linsolve(sp.Poly(residual, *BODY_STATE).coeffs(), [u, v, w, *cs])
    solution = dict(zip([u, v, w, *cs], values))
    expected = (sp.expand(ansatz.xreplace(solution)), sp.expand(multiplier.xreplace(solution)))
    assert sp.srepr(goryachev_chaplygin_integral()) == sp.srepr(expected)


def test_points_and_solved_curves_on_flint_match_sympy():
    """Every catalogue relation pair solved on flint as sympy.solve solves it, and b(a) on each curve
    as factor(-c0/c1) of sympy's Poly in b: the same trees."""
    from kovrod.analysis.cases import CASES, ORDERINGS, _points, _solved, convert, rod_relations
    from kovrod.core.poly import factor

    pairs = [rod_relations(case.relations, o) for case in CASES.values() for o in ORDERINGS]
    pairs = [r for r in pairs if len(r) >= 2] + [[b - 1, a - 2, a - b], [b - 2 * a, b - 2]]
    assert len(pairs) >= 6
    for relations in pairs:
        assert sp.srepr(_points(relations)) == sp.srepr(sp.solve(relations, [a, b], dict=True, simplify=False))
    curves = [c for case in CASES.values() for c in convert(case).curves] + [a * b**2 - 1]
    for curve in curves:
        poly = sp.Poly(curve, b)
        expected = "implicit" if poly.degree() != 1 else factor(-poly.all_coeffs()[1] / poly.all_coeffs()[0])
        assert sp.srepr(_solved(curve)) == sp.srepr(expected)
