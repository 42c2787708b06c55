"""Tests of kovrod.analysis.nonintegrability: the planes, the NVE derived by hand, verdicts against the literature."""

import json
import subprocess
import sys

import pytest
import sympy as sp

from kovrod.analysis.nonintegrability import (catalogue_check, exceptional_set, families, h, invariance_check,
                                              line_points, nve, obstruction, pendulum, pendulum_verdict, z)
from kovrod.targets.nonintegrability import report
from kovrod.models.static import Plane, StaticRod
from kovrod.galois.fuchsian import singular_points
from kovrod.report.model import Query
from kovrod.core.symbols import a, b, g1, g2, g3, k1, k2, k3

R = sp.Rational
ROD = StaticRod()
ELASTICA, SWAPPED = ROD.planes


def test_planes_are_invariant_and_a_wrong_plane_is_not():
    assert all(invariance_check(ROD, plane).status == "proved" for plane in ROD.planes)
    wrong = Plane("k1 = k2 = g1 = 0", (k1, k2, g1), k3, g2, g1, k2)
    check = invariance_check(ROD, wrong)
    assert check.status == "refuted" and check.witness


def test_the_pendulum():
    """On k2 = k3 = g1 = 0: k1' = g2, g2' = g3 k1, g3' = -g2 k1 (read off the field by hand)."""
    flow = pendulum(ROD, ELASTICA)
    assert flow.field == {k1: g2, g2: g3 * k1, g3: -g2 * k1}


def test_every_derivation_step_is_proved():
    for plane in ROD.planes:
        checks = nve(ROD, plane).checks
        assert len(checks) == 8 and all(c.status == "proved" and c.consistent for c in checks)


def test_nve_by_hand():
    """By hand along the elastica: on m.g = 0, xi_g1 = -(a g2 u + b g3 v)/k1 (u = xi_k2, v = xi_k3), so
    u' = ((b - 1) k1 v + (a g2 u + b g3 v)/k1)/a and v' = (1 - a) k1 u / b; eliminating u,
    v'' - 2 (g2/k1) v' - ((1 - a)/a) ((b - 1) k1^2/b + g3) v = 0.  With z = g3, k1^2 = 2 (h - z), g2^2 = 1 - z^2:
    2 (h - z)(1 - z^2) V'' + (1 - 2 h z + z^2) V' - ((1 - a)/a) (2 (b - 1)(h - z)/b + z) V = 0."""
    P1, P0 = nve(ROD, ELASTICA).s_form
    assert sp.cancel(P1 - 2 * g2 / k1) == 0
    assert sp.cancel(P0 - (1 - a) / a * ((b - 1) * k1**2 / b + g3)) == 0
    p, q = nve(ROD, ELASTICA).z_form
    lead = 2 * (h - z) * (1 - z**2)
    assert sp.cancel(p - (1 - 2 * h * z + z**2) / lead) == 0
    assert sp.cancel(q + (1 - a) / a * (2 * (b - 1) * (h - z) / b + z) / lead) == 0


def test_separatrix_is_riemann_p_with_hand_exponents():
    """At h = 1, divide by (1 - z)^2: 2 (1 + z) V'' + V' - ((1 - a)/a) (2 (b - 1)/(b (1 - z)) + z/(1 - z)^2) V = 0.
    z = -1: 2 rho (rho - 1) + rho = 0, difference 1/2.  z = 1: 4 rho (rho - 1) = (1 - a)/a, difference^2 1/a.
    oo: 2 s^2 - s - k = 0 with k = (1 - a)(2 - b)/(a b), difference^2 (1 + 8 k)/4."""
    p, q = nve(ROD, ELASTICA).separatrix()
    points = singular_points(p, q)
    assert [pt.where for pt in points] == [-1, 1, sp.oo] and all(pt.regular for pt in points)
    kappa = (1 - a) * (2 - b) / (a * b)
    expected = [R(1, 4), 1 / a, (1 + 8 * kappa) / 4]
    assert all(sp.cancel(pt.difference_squared - e) == 0 for pt, e in zip(points, expected))


def test_swap_exchanges_the_planes():
    """The swap (a, b) -> (1/a, b/a) maps one plane onto the other: the squared exponent differences agree."""
    def squares(plane, av, bv):
        p, q = nve(ROD, plane).separatrix()
        return [sp.cancel(pt.difference_squared.xreplace({a: av, b: bv})) for pt in singular_points(p, q)]
    assert all(sp.cancel(s - t) == 0 for s, t in zip(squares(SWAPPED, a, b), squares(ELASTICA, 1 / a, b / a)))


SLOW = pytest.mark.slow
INTEGRABLE = [pytest.param((R(1, 2), 1), marks=SLOW), pytest.param((2, 2), marks=SLOW), (R(1, 4), 1), (4, 4),
              (1, 1), (1, R(3, 7)), (1, 2), (1, R(5, 2))]


@pytest.mark.parametrize("point", INTEGRABLE)
def test_never_non_integrable_at_integrable_points(point):
    """Lagrange (a = 1), Kovalevskaya (1/2, 1), (2, 2), Goryachev-Chaplygin on m.g = 0 (1/4, 1), (4, 4)."""
    check = obstruction(StaticRod(*point))
    assert check.status == "undecided" and check.extra["verdict"] == "no obstruction"


SYMMETRIC = [(R(1, 3), 1), (R(2, 3), 1), (R(3, 5), 1), (3, 1), (R(7, 2), 1),
             (R(1, 3), R(1, 3)), (R(3, 5), R(3, 5)), (3, 3), (R(5, 7), R(5, 7))]


@pytest.mark.parametrize("point", SYMMETRIC)
def test_symmetric_lines_are_non_integrable(point):
    """Maciejewski & Przybylska (2005): A = B (b = 1) and its swap image (b = a) are non-integrable off
    Kovalevskaya, Lagrange (and Goryachev-Chaplygin on the level)."""
    check = obstruction(StaticRod(*point))
    assert check.status == "proved" and check.extra["verdict"] == "non-integrable"
    assert "meromorphic" in check.extra["scope"]


def test_asymmetric_point_and_steklov_line():
    assert obstruction(StaticRod(R(3, 7), R(5, 11))).status == "proved"
    assert obstruction(StaticRod(R(1, 2), 2)).status == "proved"   # on b = 2 (Steklov-Bobylev: particular solutions only)


def test_family_member_is_unobstructed_along_its_plane():
    """Plane 1, dihedral family sqrt(Y) = 5/2 (n = 2): at a = 1/3, (9ab - 16a - 8b + 16)/(4ab) = 25/4 gives
    -5b + 32/3 = 25b/3, b = 4/5 (by hand)."""
    (family,) = [f for f in families(ROD, ELASTICA) if f.kind.startswith("B1 ") and f.meaning.startswith("Y")]
    (equation,) = family.equations
    (b_value,) = sp.solve(equation.xreplace({a: R(1, 3), sp.Symbol("n", integer=True, nonnegative=True): 2}), b)
    assert b_value == R(4, 5)
    verdict = pendulum_verdict(StaticRod(R(1, 3), b_value), ELASTICA)
    assert not verdict.obstructed and verdict.kimura.family == 1


def test_bad_input():
    from kovrod.core.errors import InputError

    with pytest.raises(InputError):
        obstruction(StaticRod(0, 1))
    with pytest.raises(TypeError):
        obstruction(StaticRod(0.5, 1))
    with pytest.raises(InputError, match="exact numbers"):
        obstruction(StaticRod("1/2"))


def test_report_at_a_point():
    rep = report(Query(a=R(1, 3), b=1))
    assert rep.data["verdict"] == "non-integrable"
    assert all(c.status == "proved" for c in rep.checks)


@pytest.mark.slow
def test_exceptional_set_of_the_plane():
    exceptional = exceptional_set(ROD)
    assert exceptional.common_curves == [a - 1]
    assert (R(1, 2), 1) in exceptional.points and (R(1, 4), 1) in exceptional.points
    assert catalogue_check(exceptional).status == "proved"


@pytest.mark.slow
def test_symmetric_lines_exceptional_points():
    """On b = 1 at least the Kovalevskaya, Goryachev-Chaplygin and Lagrange values; on b = a their swap images.
    a = 4 on b = 1: the swapped plane has differences 1/2, 2, 5/2 (1/2 + 2 + 5/2 = 5, odd: (A)) and the
    elastica 1/2, 1/2, 1 at h = 1, so h = 1 leaves it open; the generic level h = 3 settles it (Kovacic case 4),
    in agreement with the literature (non-integrable); likewise its swap image (1/4, 1/4)."""
    on_b1 = line_points(ROD, b - 1)
    assert {R(1, 4), R(1, 2), 1, 4} <= set(on_b1)
    assert {R(1, 4), 1, 2, 4} <= set(line_points(ROD, b - a))
    for point in ((4, 1), (R(1, 4), R(1, 4))):
        check = obstruction(StaticRod(*point))
        assert check.status == "proved" and any(level["obstructed"] for level in check.extra["levels"])


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "kovrod.derive", "nonintegrability", *args],
                          capture_output=True, text=True, timeout=300)


def test_cli_json_and_exit_codes():
    done = _cli("--a", "1/3", "--b", "1", "--format", "json")
    assert done.returncode == 0
    assert json.loads(done.stdout)["nonintegrability"]["verdict"] == "non-integrable"
    done = _cli("--a", "1/2", "--b", "1", "--format", "json")
    assert done.returncode == 1 and json.loads(done.stdout)["nonintegrability"]["verdict"] == "no obstruction"
    done = _cli("--a", "0", "--b", "1")
    assert done.returncode == 2 and done.stdout == "" and "positive" in done.stderr


def test_cli_latex():
    done = _cli("--a", "1/3", "--b", "1", "--format", "latex")
    assert done.returncode == 0 and "\\begin{document}" in done.stdout


@pytest.mark.parametrize("point", [(R(1, 3), 1), (R(1, 2), 1), (R(1, 4), 1), (R(3, 7), R(5, 11)), (R(1, 2), 2)])
def test_kovacic_agrees_with_kimura(point):
    from kovrod.analysis.nonintegrability import kovacic_check

    for plane in ROD.planes:
        check = kovacic_check(StaticRod(*point), plane)
        assert check.status == "proved", check.detail


def test_dihedral_curves_are_the_kovalevskaya_exponent_conditions():
    """The note's cross-check between two modules: along each plane, 'the exponent difference at infinity is in
    1/2 + Z' is exactly 'a Kovalevskaya exponent is the integer N = n + 1' of kovrod.analysis.painleve."""
    from kovrod.analysis.nonintegrability import n
    from kovrod.analysis.painleve import N, balances

    conditions = [c for bal in balances(ROD) for c in bal.conditions()]
    for plane in ROD.planes:
        (family,) = [f for f in families(ROD, plane) if f.kind.startswith("B1 ") and f.meaning.startswith("Y")]
        curve = family.equations[0]
        assert any(sp.expand(c.xreplace({N: n + 1}) - s * curve) == 0 for c in conditions for s in (1, -1))


def test_kovacic_cross_check_is_undecided_at_its_bound():
    """At (1e-30, 1) Kovacic's case 2 would need degree ~1e15: the cross-check says undecided (no refutation),
    while Kimura still decides the point."""
    from kovrod.analysis.nonintegrability import kovacic_check, obstruction

    rod = StaticRod(R(1, 10**30), 1)
    checks = [kovacic_check(rod, plane) for plane in rod.planes if not nve(rod, plane).triangular]
    assert "undecided" in {c.status for c in checks} and "refuted" not in {c.status for c in checks}
    assert any("exceeds max_degree" in c.detail for c in checks)
    assert obstruction(rod).status == "proved"


def test_equal_models_share_one_derivation():
    """nve is cached on (model, plane): two StaticRods with the same ratios, given as text and as numbers, are one key;
    another rod is another derivation."""
    plane = ROD.planes[0]
    first = nve(StaticRod("1/3", 1), plane)
    assert nve(StaticRod(R(1, 3), sp.Integer(1)), plane) is first
    assert nve(StaticRod("1/3", 2), plane) is not first
