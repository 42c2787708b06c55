"""Chaos indicators: variational equations, MEGNO, level-set initial states, controls, sections."""

import mpmath
import numpy as np
import pytest
import sympy as sp

from kovrod.analysis.chaos import (
    REGULAR_BELOW,
    Levels,
    chaos_indicators,
    integral_values,
    level_states,
    megno,
    poincare_section,
    rod_variational_system,
    section_coordinates,
    spread_angles,
    variational_system,
)
from kovrod.core.checks import identity_check
from kovrod.paper.routes.integrals import kovalevskaya_candidates
from kovrod.models.kirchhoff import static_system
from kovrod.numeric import function_of
from kovrod.core.errors import InputError
from kovrod.models.poisson import casimirs, hamiltonian
from kovrod.core.symbols import STATE, a
from kovrod.core.system import System


def _linearised(function, system):
    """dF(x) . v, the derivative of F along the tangent vector v of the variational system."""
    tangent = system.variables[6:]
    return sp.Add(*(sp.diff(function, x) * v for x, v in zip(STATE, tangent)))


def test_variational_system_is_polynomial_and_linear_in_the_tangent():
    """The tangent right-hand sides are J(x) v: polynomial in x, homogeneous of degree 1 in v."""
    system = rod_variational_system()
    tangent = system.variables[6:]
    assert system.variables[:6] == STATE and system.parameters == static_system().parameters
    for f in system.rhs[6:]:
        assert f.is_polynomial(*system.variables)
        assert sp.Poly(f, *tangent).is_homogeneous and sp.Poly(f, *tangent).total_degree() == 1


@pytest.mark.parametrize("name", ["H", "|g|^2", "m.g"])
def test_linearised_integrals_are_conserved(name):
    """If F(x(s)) is constant for every orbit, differentiating along a family of orbits x(s; e)
    (with v = dx/de) gives d/ds [dF(x) . v] = 0: the linearised integral is an integral of the
    variational equations.  Proved exactly for H and both Casimirs at symbolic (a, b)."""
    function = {"H": hamiltonian(), **casimirs()}[name]
    system = rod_variational_system()
    lie = sp.Add(*(sp.diff(_linearised(function, system), x) * f for x, f in zip(system.variables, system.rhs)))
    assert identity_check("integral", [name], "d/ds dF.v = 0", [lie]).status == "proved"


def test_linearised_k3_conserved_only_at_a_equal_1():
    """k3' = (1 - a) k1 k2 / b, so v_k3' = (1 - a)(v_k1 k2 + k1 v_k2) / b: zero exactly at a = 1
    (positive control), a non-zero polynomial at symbolic a (negative control)."""
    symbolic = rod_variational_system()
    lagrange = variational_system(static_system(1))
    assert identity_check("integral", ["v_k3"], "v_k3' = 0", [lagrange.field[lagrange.variables[8]]]).status == "proved"
    check = identity_check("integral", ["v_k3"], "v_k3' = 0", [symbolic.field[symbolic.variables[8]]])
    assert check.status == "refuted"
    assert sp.factor(symbolic.field[symbolic.variables[8]]).has(a - 1) or sp.factor(
        symbolic.field[symbolic.variables[8]]).has(1 - a)


def test_the_flow_direction_solves_the_variational_equations():
    """v(s) = f(x(s)) solves v' = J(x) v, since d/ds f(x(s)) = J(x) x' = J(x) f(x)."""
    system = rod_variational_system()
    base = static_system()
    at_flow = dict(zip(system.variables[6:], base.rhs))
    residuals = [f.xreplace(at_flow) - base.lie(g) for f, g in zip(system.rhs[6:], base.rhs)]
    assert identity_check("equivalent", ["v = f"], "J f = d/ds f", residuals).status == "proved"


def test_variational_system_of_a_scalar_field():
    """x' = x^3 has J = 3 x^2, so v' = 3 x^2 v."""
    x = sp.Symbol("x")
    system = variational_system(System((x,), (x**3,)))
    v = system.variables[1]
    assert sp.expand(system.rhs[1] - 3 * x**2 * v) == 0


def test_megno_of_exponential_growth():
    """L(s) = lam s: Y(t) = 2 (lam t - lam t / 2) = lam t, <Y>(t) = lam t / 2; the trapezoidal
    rule is exact for these linear integrands, so the values are exact up to rounding."""
    s = np.linspace(0.0, 40.0, 81)
    Y, mean = megno(s, 0.3 * s)
    assert np.allclose(Y, 0.3 * s, atol=1e-12)
    assert np.allclose(mean, 0.15 * s, atol=1e-12)


def test_megno_of_linear_growth_against_the_closed_form():
    """L(s) = ln(1 + s) (|v| grows linearly: a torus).  By hand,
    int_0^t ln(1+s) ds = (1+t) ln(1+t) - t, so Y(t) = 2 (1 - ln(1+t)/t) -> 2, and
    <Y>(t) = 2 - (2/t) int_0^t ln(1+s)/s ds = 2 + 2 Li2(-t)/t (Li2 the dilogarithm).
    At t = 100: Y = 1.90770, <Y> = 1.75524; the trapezoidal error on a 0.01 grid is < 1e-5."""
    t = 100.0
    s = np.linspace(0.0, t, 10001)
    Y, mean = megno(s, np.log1p(s))
    assert Y[-1] == pytest.approx(2 * (1 - np.log1p(t) / t), abs=1e-5)
    assert mean[-1] == pytest.approx(2 + 2 * float(mpmath.polylog(2, -t)) / t, abs=1e-5)


def test_megno_of_bounded_growth_tends_to_zero():
    """|v| bounded (a stable periodic orbit, v along the flow): L = sin(s) / 10 gives
    Y(t) = 2 (sin(t)/10 - (1 - cos t)/(10 t)), so |Y| <= 2 (0.1 + 0.0725) (max of (1 - cos t)/t
    is 0.7246 at t = 2.33), and <Y>(t) = (2/t) [(1 - cos t)/10 - Cin(t)/10] = O(ln t / t) -> 0
    (Cin(t) = int_0^t (1 - cos u)/u du ~ ln t + 0.58): at t = 400, |<Y>| < 0.2 * 6.6 / 400 < 0.004."""
    s = np.linspace(0.0, 400.0, 40001)
    Y, mean = megno(s, np.sin(s) / 10)
    assert abs(mean[-1]) < 0.004
    assert np.max(np.abs(Y)) <= 0.345


def test_megno_refuses_bad_samples():
    with pytest.raises(ValueError, match="starting at 0"):
        megno([1.0, 2.0], [0.0, 1.0])
    with pytest.raises(ValueError, match="increase"):
        megno([0.0, 2.0, 1.0], [0.0, 1.0, 2.0])


@pytest.mark.parametrize("ab", [(0.5, 1.0), (0.13, 2.4), (1.0, 0.3)])
@pytest.mark.parametrize("mu", ["0", "1/3"])
def test_level_states_lie_on_the_level(ab, mu):
    """Every state built from the angles has |g| = 1, m.g = mu and H = 2 (by construction:
    the circle rho (cos psi e1 + sin psi e2) lies in n-perp and has |w|^2 = 2 (H - g3))."""
    levels = Levels(mg=mu, energy=2)
    x = level_states(*ab, spread_angles(12), levels)
    values = integral_values(*ab, x)
    assert np.allclose(values[:, 0], 2.0, atol=1e-12)
    assert np.allclose(values[:, 1], 1.0, atol=1e-12)
    assert np.allclose(values[:, 2], float(sp.Rational(mu)), atol=1e-12)


def test_level_states_depend_continuously_on_a_and_b():
    """The same angles at nearby (a, b) give nearby states (the frame e1, e2 is chosen smoothly)."""
    angles = spread_angles(16)
    near = level_states(0.5, 1.0, angles) - level_states(0.5 + 1e-6, 1.0 - 1e-6, angles)
    assert np.max(np.abs(near)) < 1e-4


def test_level_states_refuse_an_empty_level():
    """With m.g = 0 the level needs H > g3; H = 0 is empty for g pointing up (g3 = 1)."""
    with pytest.raises(InputError, match="raise the energy"):
        level_states(0.5, 1.0, [[0.0, 0.0, 0.0]], Levels(energy=0))
    with pytest.raises(InputError, match="positive"):
        level_states(0.0, 1.0, [[1.0, 1.0, 1.0]])


def test_spread_angles_cover_the_sphere():
    """Fibonacci lattice: cos(theta) = 1 - (2j + 1)/n, equally spaced in (-1, 1)."""
    theta = spread_angles(5)[:, 0]
    assert np.allclose(np.cos(theta), [0.8, 0.4, 0.0, -0.4, -0.8])
    with pytest.raises(InputError):
        spread_angles(0)


def _indicators(ab, count=6, levels=Levels(), s_end=200.0):
    x0 = level_states(*ab, spread_angles(count), levels)
    return chaos_indicators(*ab, x0, s_end=s_end, samples=401)


@pytest.mark.parametrize("ab", [(1.0, 0.7), (1.0, 2.0), (0.5, 1.0)], ids=["lagrange", "lagrange-b2", "kovalevskaya"])
def test_integrable_controls_are_regular(ab):
    """a = 1 (Lagrange-Poisson: k3 is a fourth integral) and (1/2, 1) (Kovalevskaya) are
    integrable: every orbit lies on a torus, |v| grows linearly and <Y> -> 2; at s = 200
    the values lie well inside (1, 3)."""
    result = _indicators(ab)
    assert np.all(result.megno > 1.0) and np.all(result.megno < REGULAR_BELOW)
    assert np.all(result.drift < 1e-8)


@pytest.mark.parametrize("ab", [(0.3, 0.7), (0.4, 0.4)])
def test_chaotic_controls(ab):
    """Generic rods far from every integrable curve: most orbits of the level are chaotic
    (the phase space is mixed, so a few may sit in regular islands), with <Y> ~ lam s / 2 and
    FLI ~ lam s both large (lam of order 0.3 gives <Y> ~ 30 at s = 200)."""
    result = _indicators(ab)
    chaotic = result.megno > 10.0
    assert chaotic.sum() >= 4
    assert np.all(result.fli[chaotic] > 2 * result.megno[chaotic] - 10)  # FLI ~ lam s, <Y> ~ lam s / 2
    assert np.all(result.drift < 1e-8)


def test_goryachev_chaplygin_is_regular_only_on_its_level():
    """Goryachev-Chaplygin (a, b) = (1/4, 1) has its fourth integral only on m.g = 0: there
    every orbit is regular (positive control); on m.g = 1/2 some orbits are chaotic (negative
    control), while Kovalevskaya (1/2, 1) stays regular on both levels."""
    on_level = _indicators((0.25, 1.0), count=8)
    off_level = _indicators((0.25, 1.0), count=8, levels=Levels(mg="1/2"))
    kovalevskaya = _indicators((0.5, 1.0), count=8, levels=Levels(mg="1/2"))
    assert np.all(on_level.regular)
    assert np.sum(~off_level.regular) >= 3
    assert np.all(kovalevskaya.regular)


def test_renormalisation_does_not_change_the_indicator():
    """v' = J(x) v is linear, so rescaling v at segment ends changes L only by the recorded
    offset: one segment and eight segments agree to the integration accuracy."""
    x0 = level_states(0.6, 1.5, spread_angles(3))
    once = chaos_indicators(0.6, 1.5, x0, s_end=80.0, samples=161, renormalize=80.0)
    often = chaos_indicators(0.6, 1.5, x0, s_end=80.0, samples=161, renormalize=10.0)
    assert np.allclose(once.log_growth, often.log_growth, rtol=1e-6, atol=1e-6)


@pytest.mark.parametrize("ab", [(1.0, 0.7), (0.5, 1.0), (0.3, 0.7)], ids=["lagrange", "kovalevskaya", "generic"])
def test_engines_agree(ab):
    """heyoka's batch integrator and the built-in Taylor method integrate the same derived equations
    on the same sample grid: the regular/chaotic verdict is the same orbit by orbit; on the tori of the
    integrable rods (<Y> near 2) the samples of ln |v| agree to the integration error (1e-6 at tol 1e-10
    over s = 60); each Indicators names its engine."""
    x0 = level_states(*ab, spread_angles(5))
    fast = chaos_indicators(*ab, x0, s_end=60.0, samples=121, tol=1e-10, engine="heyoka")
    slow = chaos_indicators(*ab, x0, s_end=60.0, samples=121, tol=1e-10, engine="taylor")
    assert (fast.engine, slow.engine) == ("heyoka", "taylor")
    assert np.array_equal(fast.regular, slow.regular)
    if ab != (0.3, 0.7):
        assert np.abs(fast.log_growth - slow.log_growth).max() < 1e-6
    assert fast.drift.max() < 1e-8 and slow.drift.max() < 1e-8


def test_auto_engine_falls_back_to_taylor_without_heyoka(monkeypatch):
    """engine="auto" is heyoka when it imports, else the built-in method; "heyoka" then names the extra."""
    import kovrod.numeric.backends as backends

    x0 = level_states(1.0, 0.7, spread_angles(1))
    assert chaos_indicators(1.0, 0.7, x0, s_end=5.0, samples=11).engine == "heyoka"

    def hidden(name):
        raise ImportError(f"No module named {name!r}")

    monkeypatch.setattr(backends, "import_module", hidden)
    assert chaos_indicators(1.0, 0.7, x0, s_end=5.0, samples=11).engine == "taylor"
    with pytest.raises(ImportError, match=r"kovrod\[fast\]"):
        chaos_indicators(1.0, 0.7, x0, s_end=5.0, samples=11, engine="heyoka")
    with pytest.raises(InputError, match="integrator must be one of"):
        chaos_indicators(1.0, 0.7, x0, s_end=5.0, samples=11, engine="rk4")


def test_indicator_input_errors():
    x0 = level_states(0.5, 1.0, spread_angles(1))
    with pytest.raises(InputError, match="samples"):
        chaos_indicators(0.5, 1.0, x0, samples=2)
    with pytest.raises(InputError, match="positive"):
        chaos_indicators(0.5, 1.0, x0, s_end=-1.0)


def test_poincare_section_points_lie_on_the_section_and_the_level():
    """Crossings have g1 = 0 (Hermite interpolation, error O(h^4) ~ 1e-9 for h = 0.02), move
    upwards (g1' = g2 k3 - g3 k2 > 0), and keep H, |g|^2, m.g of the initial state."""
    x0 = level_states(0.3, 0.7, spread_angles(2))
    sections = poincare_section("3/10", "7/10", x0, 60.0)
    start = integral_values(0.3, 0.7, x0)
    for points, initial in zip(sections, start):
        assert len(points) >= 5
        assert np.max(np.abs(points[:, 3])) < 1e-7
        assert np.all(points[:, 4] * points[:, 2] - points[:, 5] * points[:, 1] > 0)
        assert np.allclose(integral_values(0.3, 0.7, points), initial, atol=1e-7)
        alpha, k1 = section_coordinates(points)
        assert np.all(np.abs(alpha) <= np.pi) and np.array_equal(k1, points[:, 0])


def test_kovalevskaya_section_points_keep_c4():
    """At (1/2, 1) the Kovalevskaya integral C4 (paper's (3.3d); its conservation there is proved
    by kovrod.analysis.integrals) is constant along each orbit, so the orbit's section points share one
    C4 value; at the generic (3/10, 7/10) the same function spreads."""
    c4 = function_of([kovalevskaya_candidates()["C4"]], STATE, (), "numpy")
    x0 = level_states(0.5, 1.0, spread_angles(1))
    (points,) = poincare_section("1/2", 1, x0, 60.0)
    (values,) = c4(list(points.T))
    assert len(points) >= 5 and np.ptp(values) < 1e-6 * max(1.0, abs(values[0]))
    x0 = level_states(0.3, 0.7, spread_angles(1))
    (points,) = poincare_section("3/10", "7/10", x0, 60.0)
    assert np.ptp(c4(list(points.T))[0]) > 1e-2


def test_fig6_curves_from_the_catalogue_and_from_the_paper():
    """Both sources give the Lagrange line a = 1 and the Kovalevskaya point (1/2, 1) as
    completely integrable (catalogue) or printed (paper), and the Steklov-Bobylev lines."""
    from kovrod.plots.chaos import _zero_set_key, fig6_curves

    for source in ("catalogue", "paper"):
        keys = {_zero_set_key(c) for c in fig6_curves(source)}
        assert ("a - 1",) in keys and ("a - 1/2", "b - 1") in keys
        assert ("a - b/2",) in keys and ("b - 2",) in keys
    complete = {_zero_set_key(c) for c in fig6_curves("catalogue") if c.integrability == "complete"}
    assert ("a - 1/4", "b - 1") not in complete  # Goryachev-Chaplygin: only on a level set
    with pytest.raises(ValueError):
        fig6_curves("elsewhere")


def test_curve_branches():
    """b = 2a on [0, 1] x [0, 3] is one segment from (0, 0) to (1, 2); the printed Chaplygin II
    curve 4a = 9 (2a - b)(2 - b) is quadratic in b: at a = 1/2 it reads 2 = 9 (1 - b)(2 - b),
    i.e. 9 b^2 - 27 b + 16 = 0, so b = (27 -+ sqrt(729 - 576))/18 = (27 -+ sqrt(153))/18;
    a = 1 (no b) is a vertical segment; the Kovalevskaya point is one point."""
    from kovrod.plots.chaos import Curve, curve_branches
    from kovrod.core.symbols import b

    (line,) = curve_branches(Curve("", (b - 2 * a,), "derived"), (0, 1), (0, 3))
    assert np.allclose(line[[0, -1]], [[0, 0], [1, 2]])
    branches = curve_branches(Curve("", (4 * a - 9 * (2 * a - b) * (2 - b),), "printed"), (0.01, 1), (0, 3), count=199)
    at_half = sorted(br[np.argmin(np.abs(br[:, 0] - 0.5)), 1] for br in branches
                     if np.min(np.abs(br[:, 0] - 0.5)) < 1e-12)
    assert np.allclose(at_half, [(27 - np.sqrt(153)) / 18, (27 + np.sqrt(153)) / 18])
    (vertical,) = curve_branches(Curve("", (a - 1,), "printed"), (0, 1), (0, 2))
    assert np.allclose(vertical, [[1, 0], [1, 2]])
    (point,) = curve_branches(Curve("", (a - sp.Rational(1, 2), b - 1), "printed"), (0, 1), (0, 2))
    assert point.tolist() == [[0.5, 1.0]]


def test_map_and_section_figures(tmp_path):
    """The figures render (Agg) from a map file and from orbits, and refuse an unknown quantity."""
    import matplotlib

    matplotlib.use("Agg")
    from kovrod.chaosmap import MapSpec, chaos_map
    from kovrod.plots.chaos import chaos_map_figure, section_figure

    spec = MapSpec(("1/2", 1), ("1/2", 2), 2, ics=1, s_end=10, samples=21)
    chaos_map(spec, tmp_path / "m.npz", workers=1, progress=False)
    for quantity in ("megno", "regular"):
        chaos_map_figure(tmp_path / "m.npz", quantity=quantity, path=tmp_path / f"{quantity}.png")
        assert (tmp_path / f"{quantity}.png").stat().st_size > 1000
    with pytest.raises(ValueError, match="quantity"):
        chaos_map_figure(tmp_path / "m.npz", quantity="lyapunov")
    section_figure("1/2", 1, level_states(0.5, 1.0, spread_angles(1)), 20.0, path=tmp_path / "s.png")
    assert (tmp_path / "s.png").stat().st_size > 1000


def _derive(*args):
    import subprocess
    import sys

    return subprocess.run([sys.executable, "-m", "kovrod.derive", "chaos", *args], capture_output=True, text=True,
                          timeout=300)


def test_derive_chaos_target_at_kovalevskaya_and_at_a_generic_rod():
    """At (1/2, 1) all 8 orbits are regular: a numeric observation, so it is data (regular_fraction 1,
    the sentence "8/8 ..."), not a proved check; only the 4 exact checks remain.  At (3/10, 7/10) most
    orbits are chaotic: the numeric check is refuted, with the initial state of the orbit of largest
    <Y> as witness (a state on the level: |g|^2 = 1, m.g = 0, H = 3/2).  The exit code is 0 in both
    (everything decided)."""
    import json

    result = _derive("--a", "1/2", "--b", "1", "--format", "json")
    assert result.returncode == 0, result.stderr
    data = json.loads(result.stdout)["chaos"]
    assert set(data) >= {"variational", "levels", "s_end", "orbits", "regular_fraction", "observation", "checks"}
    assert data["regular_fraction"] == 1.0 and len(data["orbits"]) == 8
    assert data["observation"].startswith("8/8 sampled orbits") and "not a proof" in data["observation"]
    assert [(c["status"], c["method"]) for c in data["checks"]] == [("proved", "symbolic")] * 4
    done = _derive("--a", "3/10", "--b", "7/10", "--format", "json")
    assert done.returncode == 0, done.stderr
    generic = json.loads(done.stdout)["chaos"]
    assert [c["status"] for c in generic["checks"]] == ["proved"] * 4 + ["refuted"]
    assert generic["regular_fraction"] <= 0.5
    refutation = generic["checks"][-1]
    assert refutation["method"] == "numeric"
    worst = int(np.argmax([orbit["megno"] for orbit in generic["orbits"]]))
    assert f"orbit {worst}" in refutation["detail"]
    state = np.array([float(refutation["witness"][name]) for name in ("k1", "k2", "k3", "g1", "g2", "g3")])
    np.testing.assert_allclose(integral_values(0.3, 0.7, state), [1.5, 1.0, 0.0], atol=1e-12)


def test_chaotic_check_needs_a_chaotic_orbit():
    """Synthetic indicators: <Y> = (2.0, 2.1) (both regular, below 3) gives no check; <Y> = (2.0, 7.5)
    refutes "all regular" with orbit 1's initial state (the second row) as witness."""
    from kovrod.analysis.chaos import Indicators, _chaotic_check

    x0 = np.array([[1.0, 0.0, 0.0, 0.0, 0.0, 1.0], [0.5, 0.25, 0.0, 0.0, 0.6, 0.8]])

    def indicators(values):
        return Indicators(megno=np.array(values), fli=np.zeros(2), drift=np.zeros(2), s=np.zeros(3),
                          log_growth=np.zeros((2, 3)))

    assert _chaotic_check(x0, indicators([2.0, 2.1])) is None
    check = _chaotic_check(x0, indicators([2.0, 7.5]))
    assert check.status == "refuted" and check.method == "numeric" and "1/2 orbits" in check.detail
    assert check.witness == {"k1": "0.5", "k2": "0.25", "k3": "0.0", "g1": "0.0", "g2": "0.6", "g3": "0.8"}


def test_derive_chaos_symbolic_and_bad_input():
    """Symbolic (a, b): only the exact part (no orbits); a = 0 is refused with exit 2."""
    import json

    data = json.loads(_derive("--format", "json").stdout)["chaos"]
    assert "orbits" not in data and len(data["checks"]) == 4
    assert data["observation"].startswith("MEGNO not computed") and "pass --a and --b" in data["observation"]
    only_b = json.loads(_derive("--a", "1/3", "--format", "json").stdout)["chaos"]
    assert "pass --b " in only_b["observation"] and "--a and" not in only_b["observation"]
    bad = _derive("--a", "0")
    assert bad.returncode == 2 and "a must be positive" in bad.stderr


def test_public_surface():
    """Every public name of the chaos modules is exported once and exists."""
    import kovrod.analysis.chaos
    import kovrod.chaosmap
    import kovrod.plots.chaos

    for module in (kovrod.analysis.chaos, kovrod.chaosmap, kovrod.plots.chaos):
        assert len(set(module.__all__)) == len(module.__all__)
        assert all(hasattr(module, name) for name in module.__all__)


@pytest.mark.parametrize("a_value, b_value", [(-0.5, 1.0), (0.5, 0.0), (float("nan"), 1.0), ([0.5, -1.0], 1.0)])
def test_chaos_indicators_refuse_a_non_positive_stiffness(a_value, b_value):
    from kovrod.analysis.chaos import chaos_indicators, level_states, spread_angles
    from kovrod.core.errors import InputError

    x0 = np.repeat(level_states(0.5, 1.0, spread_angles(1)), 2, axis=0)
    with pytest.raises(InputError, match="must be a positive finite number"):
        chaos_indicators(a_value, b_value, x0, s_end=10.0, samples=11)
    with pytest.raises(InputError, match="must be numbers"):
        chaos_indicators("abc", b_value, x0)
