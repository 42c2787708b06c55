"""The integration contract of kovrod.numeric, against solutions derived by hand.

Every expected value below is a closed-form solution worked out in the test's
docstring, never an output of the code under test.
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import numpy as np
import pytest
import sympy as sp

from kovrod.models.kirchhoff import static_system
from kovrod.numeric import Solution, compile_system, integrate
from kovrod.core.errors import NumericalError
from kovrod.numeric.taylor import VIEW_BATCH, float_numbers, taylor_coefficients
from kovrod.core.errors import InputError
from kovrod.models.poisson import casimirs, hamiltonian
from kovrod.core.symbols import a, b
from kovrod.core.system import System

x, y, p = sp.symbols("x y p", real=True)
ROTATION = System((x, y), (-y, x), name="rotation")
RICCATI = System((x,), (x**2,), name="riccati")
CUBIC = System((x,), (x**3,), name="cubic")
GROWTH = System((x,), (p * x,), (p,), name="growth")


def test_rotation_batch_matches_cos_sin():
    """x' = -y, y' = x: (x, y)(s) = R(s) (x0, y0) with R the rotation by the angle s.

    From (1, 0): (cos s, sin s); from (0, 2): (-2 sin s, 2 cos s).
    """
    s_eval = np.linspace(0.0, 7.0, 15)
    sol = integrate(ROTATION, [[1.0, 0.0], [0.0, 2.0]], 7.0, s_eval=s_eval)
    assert isinstance(sol, Solution) and sol.x.shape == (2, 15, 2)
    np.testing.assert_allclose(sol.s, s_eval)
    np.testing.assert_allclose(sol.x[0], np.c_[np.cos(s_eval), np.sin(s_eval)], atol=1e-11)
    np.testing.assert_allclose(sol.x[1], np.c_[-2 * np.sin(s_eval), 2 * np.cos(s_eval)], atol=1e-11)
    assert sol.local_error.shape == (2,) and (sol.local_error < 1e-10).all()
    assert sol.method == "taylor" and (sol.steps > 0).all() and (sol.evaluations >= sol.steps).all()


def test_rotation_backwards():
    """Integrating to s_end = -1 from (1, 0) gives (cos 1, -sin 1)."""
    sol = integrate(ROTATION, [1.0, 0.0], -1.0)
    np.testing.assert_allclose(sol.final, [np.cos(1.0), -np.sin(1.0)], atol=1e-12)


def test_per_trajectory_params():
    """x' = p x: x(s) = x0 exp(p s); three rates in one batch, one shared x0."""
    rates = np.array([[-1.0], [0.5], [2.0]])
    sol = integrate(GROWTH, [1.0], 1.5, params=rates)
    np.testing.assert_allclose(sol.final[:, 0], np.exp(1.5 * rates[:, 0]), rtol=1e-11)


def test_riccati_dense_output():
    """x' = x^2, x(0) = 1/2: x(s) = 1/(2 - s) (separation of variables); dense output inside steps."""
    s_eval = np.linspace(0.0, 1.9, 39)
    sol = integrate(RICCATI, [0.5], 1.9, s_eval=s_eval, tol=1e-13)
    np.testing.assert_allclose(sol.x[:, 0], 1 / (2 - s_eval), rtol=1e-10)


def test_cubic_uses_chained_products():
    """x' = x^3, x(0) = 1: x(s) = (1 - 2 s)^(-1/2); the monomial x^3 is the chain (x*x)*x."""
    program = compile_system(CUBIC)
    assert program.nodes == ((0, 0), (1, 0)) and program.stages == ((0,), (1,))
    sol = integrate(CUBIC, [1.0], 0.3)
    assert abs(sol.final[0] - 0.4 ** -0.5) < 1e-12


@pytest.mark.parametrize("batch", [2, VIEW_BATCH])  # the gathered path and the path on views
def test_cubic_taylor_coefficients_are_the_binomial_series(batch):
    """x' = x^3, x(0) = x0: x = x0 (1 - z)^(-1/2), x^2 = x0^2 / (1 - z), x^3 = x0^3 (1 - z)^(-3/2) with
    z = 2 x0^2 t, and (1 - z)^(-1/2) = sum_m binom(2m, m) (z/4)^m, (1 - z)^(-3/2) = sum_m (2m + 1)
    binom(2m, m) (z/4)^m: the coefficients of t^m are x0 binom(2m, m) w^m, x0^2 (2 x0^2)^m and
    x0^3 (2m + 1) binom(2m, m) w^m with w = x0^2 / 2.  The products at the last order enter no
    coefficient and are left NaN."""
    order, x0 = 15, 0.5
    state = np.full((1, batch), x0)
    coefficients = taylor_coefficients(float_numbers(compile_system(CUBIC)), state, order, workspace={})
    w = x0**2 / 2
    for m in range(order + 1):
        np.testing.assert_allclose(coefficients[m, 0], x0 * math.comb(2 * m, m) * w**m, rtol=1e-14)
    for m in range(order):
        np.testing.assert_allclose(coefficients[m, 1], x0**2 * (2 * x0**2) ** m, rtol=1e-14)
        np.testing.assert_allclose(coefficients[m, 2], x0**3 * (2 * m + 1) * math.comb(2 * m, m) * w**m, rtol=1e-14)
    assert np.isnan(coefficients[order, 1:]).all()


def test_kovalevskaya_coefficients_agree_between_the_two_recurrence_paths():
    """The rod's eight products (k x g and two of k) share operands, and the path on views sums pairs of
    them in one call: its coefficients, at VIEW_BATCH copies of two starts, equal those of the gathered
    path (two trajectories) to rounding, at every order and for every term (the last order's products
    excepted: NaN in both)."""
    numbers = float_numbers(compile_system(static_system("1/2", 1)))
    starts = np.array([[1.0, 0.5, 0.2, 0.3, 0.1, 0.9], [-0.4, 1.2, 0.7, -0.5, 0.3, 0.2]]).T
    gathered = taylor_coefficients(numbers, starts, 15).copy()
    views = taylor_coefficients(numbers, np.tile(starts, VIEW_BATCH // 2), 15, workspace={})
    np.testing.assert_allclose(views[:, :, :2], gathered, rtol=1e-13, atol=1e-300)
    np.testing.assert_array_equal(np.isnan(views[:, :, :2]), np.isnan(gathered))


def test_view_path_with_the_public_einsum_fallback(monkeypatch):
    """taylor imports numpy's private C entry point ``c_einsum`` and falls back to ``np.einsum`` when numpy
    moves it: with the fallback in its place the path on views gives the very same coefficients (two-operand
    ``np.einsum`` without ``optimize`` is that C call), so the private import may go at no cost in values."""
    from kovrod.numeric import taylor

    numbers = float_numbers(compile_system(static_system("1/2", 1)))
    state = np.tile(np.array([[1.0, 0.5, 0.2, 0.3, 0.1, 0.9], [-0.4, 1.2, 0.7, -0.5, 0.3, 0.2]]).T, VIEW_BATCH // 2)
    held: tuple[dict, dict] = ({}, {})  # both workspaces alive: the second call cannot reuse the first's buffers
    private = taylor_coefficients(numbers, state, 15, workspace=held[0])
    monkeypatch.setattr(taylor, "_einsum", np.einsum)
    public = taylor_coefficients(numbers, state, 15, workspace=held[1])
    assert public is not private and not np.shares_memory(public, private)
    np.testing.assert_array_equal(public, private)


def test_blow_up_is_detected():
    """x' = x^2 from x(0) = 1 blows up at s = 1 (x = 1/(1 - s)); asking for s = 2 must raise."""
    with pytest.raises(NumericalError, match="blows up|underflow") as info:
        integrate(RICCATI, [1.0], 2.0)
    assert abs(info.value.reached - 1.0) < 1e-6
    with pytest.raises(NumericalError, match="blows up|underflow"):
        integrate(RICCATI, [1], 2, dps=20, max_steps=5000)


def test_mpmath_40_digits_rotation():
    """At 40 digits, (x, y)(1) from (1, 0) is (cos 1, sin 1) to about 38 digits (tol = 1e-38)."""
    sol = integrate(ROTATION, [1, 0], 1, dps=40)
    with mpmath.workdps(50):
        assert abs(sol.final[0] - mpmath.cos(1)) < mpmath.mpf(10) ** -37
        assert abs(sol.final[1] - mpmath.sin(1)) < mpmath.mpf(10) ** -37
    assert all(isinstance(v, mpmath.mpf) for row in sol.x for v in row)


def test_mpmath_exact_conversion_of_x0():
    """x' = x^2 with x(0) = 1/3 (a string, a Fraction, a Rational): x(1) = 1/(3 - 1) = 1/2 exactly."""
    for start in ("1/3", Fraction(1, 3), sp.Rational(1, 3)):
        sol = integrate(RICCATI, [start], 1, dps=30)
        assert abs(sol.final[0] - mpmath.mpf(1) / 2) < mpmath.mpf(10) ** -27


def homoclinic_state(s: mpmath.mpf, a_value, tau, lam=1):
    """The twistless homoclinic orbit of the rod (a, b = 2a) with k1 = 0, k3 = tau, derived by hand.

    With k1 = 0 and k3 = tau the derived system (kovrod.models.kirchhoff.static_system) reads
    k1' = (a - b) k2 tau + g2 = 0      ->  g2 = (b - a) tau k = a tau k   (b = 2a),
    k2' = ((b - 1) k1 k3 - g1)/a        ->  g1 = -a k',
    g1' = k3 g2 - k2 g3                 ->  -a k'' = a tau^2 k - k g3, so g3 = a tau^2 + a k''/k,
    g3' = k2 g1 - k1 g2 = -a k k'       ->  g3 = G - a k^2/2;  together k'' = k (G/a - tau^2) - k^3/2.
    The Duffing equation k'' = lam k - k^3/2 has k = 2 sqrt(lam) sech(sqrt(lam) s) (u = sech x obeys
    u'' = u - 2 u^3), and then G = a (tau^2 + lam).  k3' = (1 - a) k1 k2 / b = 0 and
    g2' = k1 g3 - k3 g1 = a tau k' hold identically.
    """
    r = mpmath.sqrt(lam)
    k = 2 * r * mpmath.sech(r * s)
    dk = -2 * lam * mpmath.sech(r * s) * mpmath.tanh(r * s)
    return [0, k, tau, -a_value * dk, a_value * tau * k, a_value * (tau**2 + lam) - a_value * k**2 / 2]


@pytest.mark.parametrize("a_value", [sp.Rational(1, 2), sp.Rational(1, 3)])
def test_homoclinic_double_and_40_digits(a_value):
    """The sech orbit (see homoclinic_state) at (a, 2a): double precision to 1e-10 over [0, 8],
    40 digits to 1e-30 over [0, 4]; the start (0, 2, 1/2, 0, a, a (1/4 + 1) - 2 a) is exact."""
    system = static_system(a_value, 2 * a_value)
    tau = sp.Rational(1, 2)
    start = [0, 2, tau, 0, a_value * tau * 2, a_value * (tau**2 + 1) - 2 * a_value]
    assert [sp.nsimplify(v) for v in homoclinic_state(mpmath.mpf(0), a_value, tau)] == start
    sol = integrate(system, [float(v) for v in start], 8.0, s_eval=np.linspace(0, 8, 9))
    with mpmath.workdps(30):
        exact = np.array([[float(v) for v in homoclinic_state(mpmath.mpf(s), float(a_value), 0.5)] for s in sol.s])
    assert np.abs(sol.x - exact).max() < 1e-10
    with mpmath.workdps(40):
        mp_a = mpmath.mpf(a_value.p) / a_value.q
        high = integrate(system, start, 4, s_eval=[0, 2, 4], dps=40)
        for s, state in zip(high.s, high.x):
            expected = homoclinic_state(s, mp_a, mpmath.mpf(1) / 2)
            assert max(abs(u - v) for u, v in zip(state, expected)) < mpmath.mpf(10) ** -30


def test_periodic_cn_orbit_double_and_40_digits():
    """The periodic (elliptic) twistless orbit at (1/2, 1), tau = 1/2, derived by hand.

    y = cn(x | m) obeys y'' = -(1 - 2m) y - 2m y^3, so k = A cn(w s | m) obeys
    k'' = w^2 (2m - 1) k - (2 m w^2 / A^2) k^3; the Duffing equation k'' = lam k - k^3/2 of
    homoclinic_state needs A^2 = 4 m w^2 and lam = w^2 (2m - 1).  With w = 1, m = 1/2: lam = 0 and
    k = sqrt(2) cn(s | 1/2); the lift is the same as for the sech orbit (g1 = -a k', g2 = a tau k,
    g3 = a (tau^2 + lam) - a k^2/2), so the start is (0, sqrt 2, 1/2, 0, sqrt(2)/4, -3/8), and
    k' = -sqrt(2) sn dn.  Checked over two periods (4 K(1/2) = 7.416...).
    """
    system = static_system(sp.Rational(1, 2), 1)
    root2 = sp.sqrt(2)
    start = [0, root2, sp.Rational(1, 2), 0, root2 / 4, sp.Rational(-3, 8)]

    def exact(s):
        k = mpmath.sqrt(2) * mpmath.ellipfun("cn", s, m=mpmath.mpf(1) / 2)
        dk = -mpmath.sqrt(2) * mpmath.ellipfun("sn", s, m=mpmath.mpf(1) / 2) * mpmath.ellipfun("dn", s, m=mpmath.mpf(1) / 2)
        return [0, k, mpmath.mpf(1) / 2, -dk / 2, k / 4, mpmath.mpf(1) / 8 - k**2 / 4]

    grid = np.linspace(0, 15, 16)
    sol = integrate(system, [float(v) for v in start], 15.0, s_eval=grid)
    with mpmath.workdps(30):
        expected = np.array([[float(v) for v in exact(mpmath.mpf(s))] for s in grid])
    assert np.abs(sol.x - expected).max() < 1e-10
    high = integrate(system, start, 15, s_eval=[5, 10, 15], dps=40)
    with mpmath.workdps(40):
        for s, state in zip(high.s, high.x):
            assert max(abs(u - v) for u, v in zip(state, exact(s))) < mpmath.mpf(10) ** -30


def test_kovalevskaya_integrals_drift_small_and_perturbed_one_not():
    """Along the Kovalevskaya rod (1/2, 1), H, |g|^2, m.g and C4 are conserved (proved in
    kovrod.analysis.integrals), so their drift is at the tolerance level; C4 + k3 is not conserved
    (k3' = k1 k2 / 2 is not zero at this start), so its 'drift' is of order one (negative control)."""
    from kovrod.paper.routes.integrals import kovalevskaya_candidates

    system = static_system("1/2", 1)
    c4 = kovalevskaya_candidates()["C4"]
    integrals = {"H": hamiltonian("1/2", 1), **casimirs("1/2", 1), "C4": c4, "C4+k3": c4 + system.variables[2]}
    sol = integrate(system, [1.0, 0.5, 0.2, 0.3, 0.1, 0.9], 20.0, s_eval=np.linspace(0, 20, 41), integrals=integrals)
    for name in ("H", "|g|^2", "m.g", "C4"):
        assert sol.drift[name] < 1e-10, name
    assert sol.drift["C4+k3"] > 0.1
    with pytest.raises(NumericalError, match="C4\\+k3 drifted"):
        integrate(system, [1.0, 0.5, 0.2, 0.3, 0.1, 0.9], 20.0, s_eval=np.linspace(0, 20, 41),
                  integrals=integrals, drift_tol=1e-8)


def test_batched_params_match_separate_runs():
    """The symbolic system with per-trajectory (a, b) equals separate runs of the exact systems."""
    system = static_system()
    assert system.parameters == (a, b)
    start = np.array([[1.0, 0.5, 0.2, 0.3, 0.1, 0.9], [0.1, -0.4, 1.0, 0.0, 0.2, 1.0]])
    values = np.array([[0.5, 1.0], [0.25, 1.0]])
    batch = integrate(system, start, 3.0, params=values)
    for row, (x0, (pa, pb)) in enumerate(zip(start, [("1/2", 1), ("1/4", 1)])):
        single = integrate(static_system(pa, pb), x0, 3.0)
        np.testing.assert_allclose(batch.final[row], single.final, atol=1e-11)


def test_budgets_raise(monkeypatch):
    """max_steps and time_budget bound every call; the message says what to change.  The budget's clock is
    replaced by one that advances 1 s per reading, so a 0.05 s budget is spent at the first step's check
    (deterministic: no dependence on the machine's speed), while a 10^6 s budget is not (positive control:
    the straight rod k = 0, g = e3 is an equilibrium, so the state stays exactly (0, 0, 0, 0, 0, 1))."""
    import itertools
    import types

    import kovrod.numeric.taylor as taylor

    system = static_system("1/2", 1)
    with pytest.raises(NumericalError, match="max_steps=3"):
        integrate(system, [1.0, 0.5, 0.2, 0.3, 0.1, 0.9], 50.0, max_steps=3)
    ticks = itertools.count()
    monkeypatch.setattr(taylor, "time", types.SimpleNamespace(perf_counter=lambda: float(next(ticks))))
    with pytest.raises(NumericalError, match="time_budget=0.05"):
        integrate(system, [1, 0, 0, 0, 0, 1], 10, dps=30, time_budget=0.05)
    assert integrate(system, [0, 0, 0, 0, 0, 1], 1, dps=30, time_budget=1e6).final == [0, 0, 0, 0, 0, 1]


def test_time_budget_is_checked_inside_a_high_precision_step(monkeypatch):
    """At 1000 digits one Taylor step (order ~1150) takes many seconds: the budget is read once per order inside
    the step, so the call stops before the first step ends (at s = 0), not after it.  Same 1-s-per-reading
    clock as above: deterministic."""
    import itertools
    import types

    import kovrod.numeric.taylor as taylor

    ticks = itertools.count()
    monkeypatch.setattr(taylor, "time", types.SimpleNamespace(perf_counter=lambda: float(next(ticks))))
    with pytest.raises(NumericalError, match="time_budget=60") as error:
        integrate(static_system("1/2", 1), [1, "1/2", "1/5", "3/10", "1/10", "9/10"], 10, dps=1000, time_budget=60)
    assert error.value.reached == 0


def test_bad_input():
    """Bad input raises InputError (a ValueError) with one sentence, and floats stay out of mpmath."""
    system = static_system("1/2", 1)
    cases = [
        (dict(x0=[1.0, 0.5, 0.2, 0.3, 0.1, 0.9], dps=30), "exact in arbitrary precision"),
        (dict(x0=[1.0, 0.5]), "shape"),
        (dict(x0=[1.0] * 6, tol=1e-20), "cannot be met in double precision"),
        (dict(x0=[1] * 6, tol="1e-40", dps=30), "cannot be met in 30 digits"),
        (dict(x0=[1.0] * 6, s_eval=[0.0, 2.0, 1.0]), "sorted"),
        (dict(x0=[1.0] * 6, method="rk4"), "method must be one of"),
        (dict(x0=[1.0] * 6, dps=2), "dps must be"),
        (dict(x0=[1.0] * 6, s_eval=[0.0, float("nan")]), "finite number"),
    ]
    for kwargs, message in cases:
        with pytest.raises(InputError, match=message):
            integrate(system, s_end=1.0, **kwargs)
    with pytest.raises(InputError, match="still has the parameters"):
        integrate(static_system(), [1.0] * 6, 1.0)
    with pytest.raises(InputError, match="params must be finite numbers of shape \\(batch, 2\\)"):
        integrate(static_system(), [1.0] * 6, 1.0, params=[["a", "b"]])
    with pytest.raises(InputError, match="double precision only"):
        integrate(static_system(), [1] * 6, 1, dps=20, params=[[0.5, 1.0]])
    with pytest.raises(ValueError, match="polynomial right-hand sides"):
        integrate(System((x,), (1 / (1 + x**2),)), [0.0], 1.0)


from hypothesis import given, strategies as st  # noqa: E402

RATIOS = st.fractions(min_value=Fraction(1, 10), max_value=Fraction(2), max_denominator=12)
COORDINATES = st.fractions(min_value=-1, max_value=1, max_denominator=8)


@given(RATIOS, RATIOS, st.lists(COORDINATES, min_size=6, max_size=6))
def test_batched_double_agrees_with_20_digits_and_conserves(a_value, b_value, start):
    """For random rational (a, b) and starts: the double run with per-trajectory params agrees with the
    20-digit run of the exact system over [0, 2], and H, |g|^2 and m.g (conserved for every rod, proved
    in kovrod.analysis.integrals) drift by less than 1e-10 relative to their size."""
    exact_system = static_system(a_value, b_value)
    high = integrate(exact_system, start, 2, dps=20, max_steps=20_000)
    low = integrate(static_system(), [float(v) for v in start], 2.0, params=[[float(a_value), float(b_value)]],
                    integrals={"H": hamiltonian(), **casimirs()}, max_steps=20_000)
    scale = 1 + max(abs(float(v)) for v in high.final)
    assert low.x.shape == (2, 6)  # one start, one parameter row: not a batch
    assert np.abs(low.final - np.array([float(v) for v in high.final])).max() < 1e-9 * scale**3
    assert all(low.drift[name] < 1e-10 * scale**2 for name in ("H", "|g|^2", "m.g"))


def test_public_surface():
    """Every public name of kovrod.numeric is exported once, exists, and the conversions are exact."""
    import kovrod.numeric as numeric

    assert len(set(numeric.__all__)) == len(numeric.__all__)
    assert all(hasattr(numeric, name) for name in numeric.__all__)
    assert set(numeric.ENGINES) == {"taylor", "dop853", "heyoka", "odefun"}
    with mpmath.workdps(30):
        assert numeric.exact_mpf(Fraction(1, 3), "x") * 3 == 1
        assert numeric.exact_mpf(sp.sqrt(2), "x") ** 2 - 2 < mpmath.mpf(10) ** -29
        with pytest.raises(InputError, match="exact real number"):
            numeric.exact_mpf(sp.Symbol("q"), "x")


def test_verify_flags_a_chaotic_orbit_that_the_local_estimate_calls_accurate():
    """(a, b) = (3/10, 7/10), tol 1e-14, s = 200: the accumulated local estimate stays near 1e-12 while
    the state has left the true orbit; the verifying 32-digit rerun measures a global error of O(1)."""
    system = static_system("3/10", "7/10")
    sol = integrate(system, [1.0, 0.5, 0.2, 0.3, 0.1, 0.9], 200.0, tol=1e-14, verify=True)
    assert sol.local_error < 1e-10
    assert sol.global_error > 1e-2
    assert sol.info["verify"]["dps"] == 32 and sol.info["verify"]["s_of_largest_difference"] == 200.0
    # A bound turns the measurement into a refusal (over [0, 50] the orbit has already lost 1e-8).
    with pytest.raises(NumericalError, match=r"global error is .* > verify = 1e-10 \(largest at s = 50"):
        integrate(system, [1.0, 0.5, 0.2, 0.3, 0.1, 0.9], 50.0, tol=1e-14, verify=1e-10)


def test_verified_error_is_the_true_error_on_a_kovalevskaya_orbit():
    """Within 10x of the true global error, measured against an independent 50-digit run from the same
    (binary) start; in double precision and at 20 digits."""
    system = static_system("1/2", 1)
    start = [1.0, 0.5, 0.2, 0.3, 0.1, 0.9]
    grid = [Fraction(k, 2) for k in range(21)]
    exact_start = [Fraction(v) for v in start]
    truth = integrate(system, exact_start, 10, s_eval=grid, dps=50, tol="1e-48")
    double = integrate(system, start, 10.0, s_eval=[float(v) for v in grid], tol=1e-12, verify=True)
    true_error = max(abs(float(u - mpmath.mpf(w))) for row, ref in zip(double.x, truth.x) for u, w in zip(row, ref))
    assert true_error > 0 and true_error / 10 <= double.global_error <= 10 * true_error
    twenty = integrate(system, exact_start, 10, s_eval=grid, dps=20, verify=True)
    with mpmath.workdps(50):
        true_error = max(abs(u - w) for row, ref in zip(twenty.x, truth.x) for u, w in zip(row, ref))
    assert twenty.info["verify"]["dps"] == 40
    assert true_error / 10 <= twenty.global_error <= 10 * true_error
    assert integrate(system, start, 1.0).global_error is None


@pytest.mark.parametrize("kwargs, message", [
    (dict(x0=[1, "1/2", "1/5", "3/10", "1/10", "9/10"]), "in double precision .* not strings; pass floats"),
    (dict(x0=[1.0] * 6, tol=[1e-8]), "tol must be a positive number such as 1e-12"),
    (dict(x0=[1] * 6, dps=5), "dps must be an integer from 16 to 1000 digits"),
    (dict(x0=[1] * 6, dps=15), "dps must be an integer from 16 to 1000 digits"),
    (dict(x0=[1] * 6, dps=1001), "dps must be an integer from 16 to 1000 digits"),
    (dict(x0=[1] * 6, dps="30"), "dps must be an integer"),
    (dict(x0=[1.0] * 6, max_steps=10.0), "max_steps must be a positive integer"),
    (dict(x0=[1.0] * 6, time_budget="1"), "time_budget must be a positive number"),
    (dict(x0=[1.0] * 6, drift_tol="1e-3"), "drift_tol must be a positive number"),
    (dict(x0=[1.0] * 6, method=3), "method must be one of"),
    (dict(x0=[1.0] * 6, verify="yes"), "verify must be True, False or a positive bound"),
])
def test_api_misuse_says_what_to_pass(kwargs, message):
    with pytest.raises(InputError, match=message):
        integrate(static_system("1/2", 1), s_end=1.0, **kwargs)


def test_tolerance_as_text_and_numpy_integers_are_accepted():
    system = static_system("1/2", 1)
    text = integrate(system, [1.0, 0.5, 0.2, 0.3, 0.1, 0.9], 1.0, tol="1e-8")
    number = integrate(system, [1.0, 0.5, 0.2, 0.3, 0.1, 0.9], 1.0, tol=1e-8)
    assert np.array_equal(text.final, number.final)
    assert integrate(system, [np.int64(0)] * 5 + [np.int64(1)], 1, dps=np.int64(20), max_steps=np.int64(50)).final \
        == [0, 0, 0, 0, 0, 1]


def test_a_verifying_rerun_that_cannot_finish_says_so(monkeypatch):
    """A failure of the 32-digit rerun (here injected) is reported as the verification's, with where it stopped."""
    import kovrod.numeric.driver as driver

    def failing(*args, **kwargs):
        raise NumericalError("exceeded max_steps=240 at s = 7.5 of 10.0", reached=7.5)

    monkeypatch.setattr(driver, "integrate_mp", failing)
    with pytest.raises(NumericalError, match="the verifying rerun at 32 digits could not be finished") as error:
        integrate(static_system("1/2", 1), [1.0, 0.5, 0.2, 0.3, 0.1, 0.9], 10.0, verify=True)
    assert error.value.reached == 7.5


def test_per_trajectory_stiffness_must_be_positive():
    """The symbols a, b are positive (stiffness ratios): a per-trajectory value <= 0 is refused, not integrated."""
    from kovrod.core.symbols import a, b

    system = static_system(a, b)
    order = [str(p) for p in system.parameters]
    good = [0.5 if name == "a" else 1.0 for name in order]
    bad = [-0.5 if name == "a" else 1.0 for name in order]
    assert integrate(system, [1.0, 0.5, 0.2, 0.3, 0.1, 0.9], 1.0, params=[good, good]).x.shape[0] == 2
    with pytest.raises(InputError, match="a is positive .*got -0.5"):
        integrate(system, [1.0, 0.5, 0.2, 0.3, 0.1, 0.9], 1.0, params=[good, bad])
