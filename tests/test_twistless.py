"""Tests for kovrod.analysis.twistless: the twistless reduction of section 4, derived from the System.

Hand derivation used throughout (static System, m = (k1, a k2, b k3)):
    k1' = g2 + (a - b) k2 k3,  a k2' = -g1 + (b - 1) k1 k3,  b k3' = (1 - a) k1 k2,
    g1' = k3 g2 - k2 g3,  g2' = k1 g3 - k3 g1,  g3' = k2 g1 - k1 g2.
Binormal branch k = (0, k, tau):  g1 = -a k',  g2 = (b - a) k tau,  g3' = -a k k' so g3 = T - a k^2/2;
    g2' = k1 g3 - k3 g1 gives (b - a) tau k' = a tau k', i.e. (b - 2a) tau k' = 0;
    g1' = k3 g2 - k2 g3 gives -a k'' = (b - a) tau^2 k - T k + a k^3/2.
Normal branch k = (k, 0, tau):  g2 = k',  g1 = (b - 1) k tau,  g3 = T - k^2/2;
    g1' = k3 g2 - k2 g3 gives (b - 1) tau k' = tau k', i.e. (b - 2) tau k' = 0;
    g2' = k1 g3 - k3 g1 gives k'' = T k - k^3/2 - (b - 1) tau^2 k.
"""

import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from kovrod.core.errors import InputError
from kovrod.core.symbols import a, b, c
from kovrod.core.system import canonical
from kovrod.analysis import twistless as tw
from kovrod.paper.routes.twistless import audit_rows as twistless_rows
from kovrod.targets.twistless import report as twistless_report
from kovrod.models.static import StaticRod


def test_branch_conditions_symbolic():
    """By the hand derivation above: b - 2a on the binormal branch, b - 2 on the normal one."""
    conditions = tw.branch_conditions(StaticRod())
    assert canonical(conditions["binormal"] - (b - 2 * a)) == 0
    assert canonical(conditions["normal"] - (b - 2)) == 0


@pytest.mark.parametrize(
    "point, on",
    [
        (("1/2", 1), {"binormal"}),  # Kovalevskaya point: b = 2a
        ((1, 2), {"binormal", "normal"}),  # where the two lines meet
        (("3/4", 2), {"normal"}),
        (("1/2", "1/2"), set()),  # negative control: on no branch
        (("1/3", "7/5"), set()),
    ],
)
def test_branch_conditions_at_points(point, on):
    """A branch holds exactly where its condition vanishes (b = 2a resp. b = 2, by hand)."""
    conditions = tw.branch_conditions(StaticRod(*point))
    assert {name for name, value in conditions.items() if value == 0} == on


def test_branch_conditions_effective_stiffness():
    """Travelling waves: a~ = a, b~ = (b - (a+1) c^2)/(1 - c^2); b~ - 2a~ = (b - 2a - c^2 + a c^2)/(1 - c^2)."""
    b_eff = (b - (a + 1) * c**2) / (1 - c**2)
    conditions = tw.branch_conditions(StaticRod(a, b_eff))
    assert canonical(conditions["binormal"] * (1 - c**2) - (b - 2 * a - c**2 + a * c**2)) == 0
    assert canonical(conditions["normal"] * (1 - c**2) - (b - (a + 1) * c**2 - 2 * (1 - c**2))) == 0


def test_branch_conditions_bad_input():
    with pytest.raises(InputError, match="a must be positive"):
        tw.branch_conditions(StaticRod(0, 1))
    with pytest.raises(TypeError, match="floats are not exact"):
        tw.branch_conditions(StaticRod(0.5, 1))


@pytest.mark.parametrize("j", range(4))
def test_reduction_forces(j):
    """Forces by hand (see module docstring); phi = pi, 3 pi/2 flip the sign of k (k -> -k)."""
    sign = 1 if j < 2 else -1
    r = tw.reduction(j)
    k, dk, tau, T = tw.k, tw.dk, tw.tau, tw.T
    if j % 2 == 0:
        expected = (-a * sign * dk, (b - a) * sign * k * tau, T - a * k**2 / 2)
    else:
        expected = ((b - 1) * sign * k * tau, sign * dk, T - k**2 / 2)
    assert all(canonical(x - y) == 0 for x, y in zip(r.forces, expected))
    assert r.k3_rate == 0  # k1 k2 = 0 on the ansatz, so k3 = tau is a first integral
    assert set(r.factors) >= {tau, dk}  # the condition came with the factors tau k'


def test_reduction_mod_pi():
    """j and j + 2 describe the same branch (k -> -k): same condition and curvature equation."""
    for j in (0, 1):
        assert tw.reduction(j).condition == tw.reduction(j + 2).condition
        assert canonical(tw.reduction(j).curvature - tw.reduction(j + 2).curvature) == 0
    with pytest.raises(ValueError):
        tw.reduction(4)


# ---------------------------------------------------------------- (2.2), (4.2)


def test_twist_vector_from_frenet():
    """d1 = cos N + sin B, d2 = cos B - sin N, d3 = t.  d3' = k N = k2 d1 - k1 d2 with N = cos d1 - sin d2
    gives k1 = k sin(phi), k2 = k cos(phi); d1' . d2 = phi' + tau gives k3."""
    k, phi, dphi, tau = tw.k, tw.phi, tw.dphi, tw.tau
    assert tw.twist_vector() == (k * sp.sin(phi), k * sp.cos(phi), tau + dphi)


def test_twist_equation():
    """b k3' = (1 - a) k1 k2 and k1 k2 = k^2 sin cos: b k3' + (a - 1) k^2 sin(phi) cos(phi) = 0 (the print has k)."""
    k, phi = tw.k, tw.phi
    expected = b * tw.dk3 + (a - 1) * k**2 * sp.sin(phi) * sp.cos(phi)
    assert sp.expand(tw.twist_equation(StaticRod()) - expected) == 0
    assert sp.expand(tw.twist_equation(StaticRod()) - (b * tw.dk3 + (a - 1) * k * sp.sin(phi) * sp.cos(phi))) != 0


# ---------------------------------------------------------------- curvature equation, energy


def test_curvature_equations():
    """From the module docstring: binormal (b = 2a) k'' = (T/a - tau^2) k - k^3/2; normal (b = 2) (T - tau^2) k - k^3/2."""
    k, tau, T = tw.k, tw.tau, tw.T
    assert canonical(tw.curvature_equation(StaticRod(), "binormal") - ((T / a - tau**2) * k - k**3 / 2)) == 0
    assert canonical(tw.curvature_equation(StaticRod(), "normal") - ((T - tau**2) * k - k**3 / 2)) == 0
    assert tw.duffing_coefficients(StaticRod("1/3", 2), "normal") == (T - tau**2, sp.Rational(-1, 2))
    with pytest.raises(InputError, match="not on the binormal branch"):
        tw.curvature_equation(StaticRod(1, 1), "binormal")
    with pytest.raises(InputError, match="branch must be one of"):
        tw.curvature_equation(StaticRod(), "helical")


def test_branch_point():
    """b = 2a: a symbolic -> (a, 2a); b = 1 given -> a = 1/2.  b = 2 fixes nothing about a; b = 1 is off the normal branch."""
    assert tw.branch_point(StaticRod(), "binormal") == StaticRod(b=2 * a)
    assert tw.branch_point(StaticRod(None, 1), "binormal") == StaticRod("1/2", 1)
    assert tw.branch_point(StaticRod("1/3"), "normal") == StaticRod("1/3", 2)
    assert tw.branch_point(StaticRod(None, 1), "normal") is None
    assert tw.branch_point(StaticRod("1/2", "1/2"), "binormal") is None


def test_energy_conserved():
    """E = k'^2/2 - lam k^2/2 + k^4/8: dE/ds = k'(k'' - lam k + k^3/2) = 0; E + k^2 is not conserved (d/ds = 2 k k')."""
    from kovrod.analysis.integrals import conservation_check

    for branch in tw.BRANCHES:
        system = tw.duffing_system(tw.branch_point(StaticRod(), branch), branch)
        energy = tw.energy(tw.branch_point(StaticRod(), branch), branch)
        lam = tw.eigenvalue(tw.branch_point(StaticRod(), branch), branch)
        assert canonical(energy - (tw.dk**2 / 2 - lam * tw.k**2 / 2 + tw.k**4 / 8)) == 0
        assert conservation_check("E", energy, system).status == "proved"
        assert conservation_check("E + k^2", energy + tw.k**2, system).status == "refuted"


# ---------------------------------------------------------------- lift, closed forms


@pytest.mark.parametrize("branch", list(tw.BRANCHES))
def test_lift_on_and_off_branch(branch):
    """On the branch the lift solves the System; off it the residual is the compatibility (b - 2a) tau k'
    (binormal) resp. (b - 2) tau k' (normal): at (a, b) = (1, 1) both equal -tau k'."""
    assert tw.lift_check(tw.branch_point(StaticRod(), branch), branch).status == "proved"
    off = tw.lift_check(StaticRod(1, 1), branch)
    assert off.status == "refuted" and off.consistent
    assert "-dk*tau" in off.detail


def test_homoclinic():
    """(4.6): lam = mu^2, k = 2 mu sech(mu s); binormal at (1/2, 1): lam = 2T - tau^2."""
    lam = 2 * tw.T - tw.tau**2
    assert tw.homoclinic(StaticRod("1/2", 1), "binormal") == 2 * sp.sqrt(lam) * sp.sech(sp.sqrt(lam) * tw.s)
    for branch in tw.BRANCHES:
        check = tw.homoclinic_check(tw.branch_point(StaticRod(), branch), branch)
        assert check.status == "proved" and check.consistent


def test_homoclinic_negative_controls():
    """3 mu sech(mu s): k'' - mu^2 k + k^3/2 = (27/2 - 6) mu^3 sech^3 != 0; sech(2 mu s) * 2 mu: wrong rate."""
    mu, s = tw.mu, tw.s
    for curve in (3 * mu * sp.sech(mu * s), 2 * mu * sp.sech(2 * mu * s)):
        check = tw.homoclinic_check(StaticRod("1/2", 1), "binormal", curve=curve)
        assert check.status == "refuted" and check.consistent
    with pytest.raises(InputError):
        tw.homoclinic_check(StaticRod("1/2", 1), "normal")


def test_periodic_families():
    """cn'' = -(1 - 2m) cn - 2m cn^3 (in u): A cn(w s) solves k'' = lam k - k^3/2 iff lam = (2m - 1) w^2, A^2 = 4 m w^2;
    dn'' = (2 - m) dn - 2 dn^3: A = 2 w, lam = (2 - m) w^2.  E at s = 0 (k = A, k' = 0): -lam A^2/2 + A^4/8,
    i.e. 2 m (1 - m) w^4 (cn) and -2 (1 - m) w^4 (dn).  At m = 1 both are 2 w sech(w s) with lam = w^2."""
    w, m = tw.omega, tw.m
    half = sp.Rational(-1, 2)
    cn, dn = tw.periodic_family("cn", half), tw.periodic_family("dn", half)
    assert canonical(cn["A"] ** 2 - 4 * m * w**2) == 0 and canonical(cn["lam"] - (2 * m - 1) * w**2) == 0
    assert canonical(cn["E"] - 2 * m * (1 - m) * w**4) == 0
    assert canonical(dn["A"] - 2 * w) == 0 and canonical(dn["lam"] - (2 - m) * w**2) == 0
    assert canonical(dn["E"] + 2 * (1 - m) * w**4) == 0
    for family in (cn, dn):
        assert (family["A"].subs(m, 1), family["lam"].subs(m, 1), family["E"].subs(m, 1)) == (2 * w, w**2, 0)


@pytest.mark.parametrize("branch", list(tw.BRANCHES))
@pytest.mark.parametrize("kind", list(tw.FAMILIES))
def test_periodic_check(branch, kind):
    """Proved modulo the Jacobi relations; mpmath's ellipfun at 50 digits agrees to better than 30 digits."""
    check = tw.periodic_check(tw.branch_point(StaticRod(), branch), branch, kind)
    assert check.status == "proved" and check.consistent
    assert float(check.numeric.max_abs) < 1e-30


def test_periodic_numeric_negative_control():
    """The cn constants evaluated with dn (not a solution: dn^3 and dn terms do not balance) leave an O(1e-2) residual."""
    numbers = {tw.omega: sp.Rational(3, 4), tw.m: sp.Rational(4, 5), tw.tau: sp.Rational(1, 3), a: sp.Rational(1, 2), b: 1}
    assert tw._periodic_residual("binormal", "cn", numbers, [sp.Rational(3, 10)], 50) < 1e-30
    assert tw._periodic_residual("binormal", "cn", numbers, [sp.Rational(3, 10)], 50, function="dn") > 1e-3


def test_integral_values():
    """Binormal, b = 2a, state (0, k, tau, -a k', a tau k, T - a k^2/2) with k'^2 = 2E + lam k^2 - k^4/4:
    H = a k^2/2 + a tau^2 + g3 = T + a tau^2;  |g|^2 = a^2 k'^2 + a^2 tau^2 k^2 + (T - a k^2/2)^2 = T^2 + 2 a^2 E;
    m.g = a k (a tau k) + 2 a tau (T - a k^2/2) = 2 a tau T.  Normal (b = 2): T + tau^2, T^2 + 2E, 2 tau T."""
    tau, T, E = tw.tau, tw.T, tw.E
    binormal = tw.integral_values(tw.branch_point(StaticRod(), "binormal"), "binormal")
    assert binormal == {"H": T + a * tau**2, "|g|^2": T**2 + 2 * a**2 * E, "m.g": 2 * a * T * tau}
    assert tw.integral_values(StaticRod("1/2"), "normal") == {"H": T + tau**2, "|g|^2": T**2 + 2 * E, "m.g": 2 * T * tau}


def test_free_constants():
    """3 orbit constants (tau, T, E) and the shift: the lift (k, k', tau, T) -> state has rank 4 (k1 = 0, g2 = a tau k
    cut 6 down to 4).  At tau = T = 0 the integral values (T + a tau^2, T^2 + 2a^2 E, 2 a tau T) have rank 2: refuted."""
    for branch in tw.BRANCHES:
        assert tw.constants_check(tw.branch_point(StaticRod(), branch), branch).status == "proved"
    # At tau = T = 0 the integral-value map drops rank; a drop at one point proves nothing either way.
    assert tw.constants_check(StaticRod(), "binormal", at={tw.tau: 0, tw.T: 0}).status == "undecided"


# ---------------------------------------------------------------- numerical witnesses


def test_homoclinic_orbit_initial_state():
    """a = 1/2, b = 1, lam = 1, tau = 1/2: T = a (lam + tau^2) = 5/8; at the peak k = 2, k' = 0:
    (k1, k2, k3, g1, g2, g3) = (0, 2, 1/2, 0, (b - a) k tau = 1/2, T - a k^2/2 = -3/8)."""
    orbit = tw.homoclinic_orbit()
    assert orbit.initial == (0, 2, sp.Rational(1, 2), 0, sp.Rational(1, 2), sp.Rational(-3, 8))
    with pytest.raises(InputError, match="square of a positive rational"):
        tw.homoclinic_orbit(lam=2)


def test_witness_40_digits():
    """40-digit Taylor integration over [0, 10] agrees with the closed form to at least 30 digits (lam = 1)."""
    result = tw.witness(dps=40, s_end=10)
    assert result["digits_state"] >= 30 and result["digits_curvature"] >= 30
    low = tw.witness(dps=20, s_end=10)  # control: 20 digits cannot give 30
    assert low["digits_curvature"] < 25


@pytest.mark.slow
def test_departure_law():
    """Error delta grows like delta e^(mu s), k ~ 4 mu e^(-mu s): the relative error reaches 1e-3 at
    s* = (D ln 10 + ln(4 mu 1e-3)) / (2 mu).  D_eff = (2 mu s* - ln(4 mu 1e-3)) / ln 10 must be close to the
    working precision (double with tol 1e-15: 16; mpmath: dps, whose Taylor steps may do a little better), and
    10 more digits must push s* out by 10 ln 10 / (2 mu) (within 10 %)."""
    import math

    def effective(s_star, rate):
        return (2 * rate * s_star - math.log(4 * rate * 1e-3)) / math.log(10)

    for lam, rate, torsion in ((1, 1.0, "1/2"), ("1/4", 0.5, "1/2"), (4, 2.0, 1)):
        double = tw.departure(None, tol=1e-15, lam=lam, torsion=torsion)
        assert 15 <= effective(double, rate) <= 17.5
        for dps in (20, 30):
            assert dps - 1 <= effective(tw.departure(dps, lam=lam, torsion=torsion), rate) <= dps + 4
    slope = (tw.departure(30) - tw.departure(20)) / 10
    assert abs(slope / (math.log(10) / 2) - 1) < 0.1
    assert tw.departure(None) < tw.departure(20) < tw.departure(30)


# ---------------------------------------------------------------- audit and CLI


def test_audit_rows():
    """(2.2), (4.3a), (4.3b), (4.4), (4.4') agree (see the hand derivation in the module docstring);
    (4.2) differs: the print has (a - 1) k sin cos, the System gives (a - 1) k1 k2 = (a - 1) k^2 sin cos;
    (4.3c) differs: with a C2 = T the print has -k^2/a, the derivation -a k^2/2 (g3' = k2 g1 = -a k k');
    (4.5), (4.6'), (4.6) equal the derivation after C1 = tau, a C2 = T (binormal lam = T/a - tau^2 = C2 - C1^2,
    normal lam = T - tau^2 = a C2 - C1^2)."""
    rows = {row.number: row for row in twistless_rows()}
    expected = {"2.2": "agrees", "4.2": "differs", "4.3a": "agrees", "4.3b": "agrees", "4.3c": "differs",
                "4.4": "agrees", "4.4'": "agrees", "4.5": "equivalent-up-to", "4.6": "equivalent-up-to",
                "4.6'": "equivalent-up-to"}
    assert {n: r.status for n, r in rows.items()} == expected
    assert "(1/k) * derived" in rows["4.2"].difference
    assert "k**2*(a**2 - 2)/(2*a)" in rows["4.3c"].difference
    assert all(r.check.consistent for r in rows.values())


def test_cli_json_on_branch(derived):
    """At (1/2, 1) only the binormal branch applies (b - 2a = 0, b - 2 = -1); lam = T/a - tau^2 = 2T - tau^2."""
    import json

    status, out, _ = derived("twistless", "--a", "1/2", "--b", "1", "--format", "json")
    data = json.loads(out)["twistless"]
    assert status == 0
    assert data["on_branch"] == ["binormal"]
    block = data["binormal"]
    for key in ("phi", "condition", "duffing", "homoclinic", "constants", "checks"):
        assert key in block
    assert sp.sympify(block["condition"], locals={"a": a, "b": b}) == b - 2 * a
    assert sp.expand(sp.sympify(block["duffing"], locals={"T": tw.T, "k": tw.k, "tau": tw.tau}) - ((2 * tw.T - tw.tau**2) * tw.k - tw.k**3 / 2)) == 0
    listed = {c["id"]: c for c in data["checks"]}  # the branch refers to its checks by id
    assert all(listed[i]["status"] == "proved" for i in block["checks"])
    assert data["normal"]["applies"] is False and data["normal"]["condition_here"] == "-1"


def test_cli_off_branch_and_bad_input(derived):
    """(1/2, 1/2) is on no branch: b - 2a = -1/2, b - 2 = -3/2; the lift is refuted on both (a decided verdict: exit 0)."""
    import json

    status, out, _ = derived("twistless", "--a", "1/2", "--b", "1/2", "--format", "json")
    data = json.loads(out)["twistless"]
    assert status == 0 and data["on_branch"] == []
    listed = {c["id"]: c for c in data["checks"]}  # the branch refers to its checks by id
    assert [listed[i]["status"] for i in data["binormal"]["checks"]] == ["proved", "refuted"]
    assert "lies on no twistless branch" in derived("twistless", "--a", "1/2", "--b", "1/2")[1]
    status, out, err = derived("twistless", "--a", "0")
    assert status == 2 and out == "" and err.count("\n") == 1


# ---------------------------------------------------------------- property: verdict <-> condition

_RATIONALS = st.fractions(min_value=sp.Rational(1, 8), max_value=3, max_denominator=12)


@given(_RATIONALS, _RATIONALS, st.booleans(), st.sampled_from(sorted(tw.BRANCHES)))
def test_lift_verdict_follows_condition(a_value, b_value, snap, branch):
    """At random rational (a, b) (snapped onto the branch half of the time: b = 2a resp. b = 2), the lift is
    proved exactly where the derived condition vanishes, refuted elsewhere, and the mpmath witness agrees."""
    if snap:
        b_value = 2 * a_value if branch == "binormal" else 2
    check = tw.lift_check(StaticRod(a_value, b_value), branch)
    on = b_value == (2 * a_value if branch == "binormal" else 2)  # the paper's lines, independent of the code
    assert check.status == ("proved" if on else "refuted") and check.consistent


@pytest.mark.parametrize("branch", ["binormal", "normal"])
def test_the_orbits_flint_derivatives_are_sympys(branch):
    """homoclinic_check and row (4.6) differentiate the orbit on flint in z = exp(mu s): the same
    rational functions of z as sympy's diff in s, rewritten in z (an oracle outside the engine)."""
    from kovrod.analysis.twistless import _exponential_form, _exponential_rates, _homoclinic_in_mu, mu, s

    curve, _ = _homoclinic_in_mu(tw._on_branch(StaticRod(), branch), branch)
    rates = _exponential_rates(curve, mu)
    for order, rate in enumerate(rates):
        oracle = _exponential_form(sp.diff(curve, s, order), mu)
        assert sp.cancel(sp.together(rate - oracle)) == 0


def test_off_a_branch_the_lift_is_a_negative_control_refuted_as_designed():
    from kovrod.core.checks import outcome
    from kovrod.report.model import Query

    report = twistless_report(Query(a=sp.Rational(1, 2), b=sp.Integer(1), c=None, weight=None, budget=None))
    (control,) = [c for c in report.data["normal"]["checks"] if c.subjects == ("normal", "static")]
    assert outcome(control) == "negative control refuted as designed"
    assert all(outcome(c) != "refuted claim" for step in report.steps for c in step.checks)
