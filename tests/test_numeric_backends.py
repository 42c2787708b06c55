"""The optional backends behind integrate(..., method=...): same call, same result type, same answers.

Expected values are the closed forms of test_numeric (rotation, sech homoclinic orbit); the
missing-dependency message is tested by hiding the module.
"""

from __future__ import annotations

import itertools
import types

import mpmath
import numpy as np
import pytest
import sympy as sp

import kovrod.numeric.taylor as taylor
from kovrod.models.kirchhoff import static_system
from kovrod.numeric import integrate
from kovrod.core.errors import NumericalError
from kovrod.numeric.backends import require
from kovrod.core.errors import InputError
from kovrod.core.system import System

x, y = sp.symbols("x y", real=True)
ROTATION = System((x, y), (-y, x))
RICCATI = System((x,), (x**2,))
# The sech orbit at (a, b) = (1/3, 2/3), tau = 1/2, lambda = 1 (derivation in test_numeric.homoclinic_state):
# state(0) = (0, 2, 1/2, 0, 2 a tau, a (tau^2 + 1) - 2a) = (0, 2, 1/2, 0, 1/3, -1/4);
# at s: k = 2 sech s, g1 = -a k' = (2/3) sech s tanh s, g2 = a tau k, g3 = (5/12) - k^2/6.
HOMOCLINIC = static_system("1/3", "2/3")
START = [0, 2, sp.Rational(1, 2), 0, sp.Rational(1, 3), sp.Rational(-1, 4)]


def sech_state(s: float) -> list[float]:
    k = 2 / np.cosh(s)
    return [0.0, k, 0.5, (2 / 3) * np.tanh(s) / np.cosh(s), k / 6, 5 / 12 - k**2 / 6]


@pytest.mark.parametrize("method", ["dop853", "heyoka"])
def test_double_backends_on_rotation_batch(method):
    """(cos s, sin s) and (-2 sin s, 2 cos s) at s = 0..5, for a batch of two trajectories."""
    grid = np.linspace(0, 5, 6)
    sol = integrate(ROTATION, [[1.0, 0.0], [0.0, 2.0]], 5.0, s_eval=grid, method=method, tol=1e-12)
    assert sol.method == method and sol.x.shape == (2, 6, 2)
    np.testing.assert_allclose(sol.x[0], np.c_[np.cos(grid), np.sin(grid)], atol=1e-9)
    np.testing.assert_allclose(sol.x[1], np.c_[-2 * np.sin(grid), 2 * np.cos(grid)], atol=1e-9)
    assert np.isnan(sol.local_error).all() and (sol.steps > 0).all()


@pytest.mark.parametrize("method", ["taylor", "dop853", "heyoka"])
def test_double_backends_on_the_homoclinic_orbit(method):
    """The sech orbit at the non-dyadic point (1/3, 2/3) (heyoka gets 1/3 as a runtime parameter)."""
    grid = np.linspace(0, 6, 7)
    sol = integrate(HOMOCLINIC, [float(v) for v in START], 6.0, s_eval=grid, method=method, tol=1e-12)
    assert np.abs(sol.x - np.array([sech_state(s) for s in grid])).max() < 1e-9


@pytest.mark.parametrize("method", ["heyoka", "odefun"])
def test_multiprecision_backends(method):
    """At 30 digits, (x, y)(1) from (1, 0) is (cos 1, sin 1), and the sech orbit at s = 1 is exact to 1e-25."""
    sol = integrate(ROTATION, [1, 0], 1, dps=30, method=method)
    with mpmath.workdps(40):
        assert abs(sol.final[0] - mpmath.cos(1)) < mpmath.mpf(10) ** -26
        assert abs(sol.final[1] - mpmath.sin(1)) < mpmath.mpf(10) ** -26
    sol = integrate(HOMOCLINIC, START, 1, dps=30, method=method)
    with mpmath.workdps(40):
        k = 2 * mpmath.sech(1)
        assert abs(sol.final[1] - k) < mpmath.mpf(10) ** -25
        assert abs(sol.final[5] - (mpmath.mpf(5) / 12 - k**2 / 6)) < mpmath.mpf(10) ** -25
    assert all(isinstance(v, mpmath.mpf) for v in sol.final)


def test_backend_failures_raise(monkeypatch):
    """Blow-up of x' = x^2 (x = 1/(1 - s)) and the budgets raise NumericalError in every backend."""
    for method in ("dop853", "heyoka"):
        with pytest.raises(NumericalError):
            integrate(RICCATI, [1.0], 2.0, method=method)
    with pytest.raises(NumericalError, match="max_steps=5"):
        integrate(ROTATION, [1.0, 0.0], 100.0, method="heyoka", max_steps=5)
    ticks = itertools.count()  # a budget clock advancing 1 s per reading: deterministically over 0.2 s
    with monkeypatch.context() as patch:
        patch.setattr(taylor, "time", types.SimpleNamespace(perf_counter=lambda: float(next(ticks))))
        with pytest.raises(NumericalError, match="time_budget=0.2"):
            integrate(ROTATION, [1, 0], 1000, dps=30, method="odefun", time_budget=0.2)
    with pytest.raises(InputError, match="no double-precision version"):
        integrate(ROTATION, [1.0, 0.0], 1.0, method="odefun")
    with pytest.raises(InputError, match="no arbitrary-precision version"):
        integrate(ROTATION, [1, 0], 1, dps=20, method="dop853")


def test_missing_dependency_names_the_extra(monkeypatch):
    """With heyoka hidden, the call says which extra to install (scipy is a dependency of kovrod)."""

    def hidden(name):
        raise ImportError(f"No module named {name!r}")

    monkeypatch.setattr("kovrod.numeric.backends.import_module", hidden)
    with pytest.raises(ImportError, match=r"pip install 'kovrod\[fast\]'"):
        require("heyoka")


def test_heyoka_batch_mode_pads_and_takes_parameters_per_trajectory():
    """Five trajectories (one SIMD group of 4 plus a padded one) with per-trajectory parameters:
    x' = -w y, y' = w x from (1, 0) is (cos ws, sin ws); the end-point-only path (propagate_until)
    and the dense-output path (propagate_grid) give the same end state; the integrator is compiled once."""
    from kovrod.numeric.backends import heyoka_batch_integrator, simd_size

    w = sp.Symbol("w")
    spinning = System((x, y), (-w * y, w * x), (w,))
    rates = np.array([[0.5], [1.0], [1.5], [2.0], [3.0]])
    grid = np.linspace(0, 2, 5)
    dense = integrate(spinning, [1.0, 0.0], 2.0, s_eval=grid, params=rates, method="heyoka", tol=1e-13)
    assert dense.x.shape == (5, 5, 2) and dense.info["batch_size"] == simd_size()
    phase = rates * grid[None, :]
    np.testing.assert_allclose(dense.x[..., 0], np.cos(phase), atol=1e-11)
    np.testing.assert_allclose(dense.x[..., 1], np.sin(phase), atol=1e-11)
    end = integrate(spinning, [1.0, 0.0], 2.0, params=rates, method="heyoka", tol=1e-13)
    np.testing.assert_allclose(end.final, dense.x[:, -1], atol=1e-13)
    assert heyoka_batch_integrator(spinning, 1e-13, simd_size()) is heyoka_batch_integrator(spinning, 1e-13, simd_size())


def test_heyoka_batch_mode_returns_what_heyoka_called_directly_returns():
    """Nine Kovalevskaya trajectories (two SIMD groups of 4 and a padded one) through integrate against
    heyoka's batch integrator driven here on heyoka's own API, group by group from s = 0 to 10: the
    same final states bit for bit and the same steps per trajectory (heyoka's propagate_res)."""
    hy = require("heyoka")
    from kovrod.numeric.backends import simd_size

    system = static_system("1/2", 1)
    starts = np.array([1.0, 0.5, 0.2, 0.3, 0.1, 0.9]) + 0.05 * np.arange(9 * 6).reshape(9, 6) % 0.3
    sol = integrate(system, starts, 10.0, tol=1e-12, method="heyoka")
    variables = hy.make_vars(*[v.name for v in system.variables])
    mapping = dict(zip(system.variables, variables))
    size = simd_size()
    ta = hy.taylor_adaptive_batch([(v, hy.from_sympy(f, mapping)) for v, f in zip(variables, system.rhs)],
                                  np.zeros((6, size)), tol=1e-12)
    padded = np.vstack([starts, np.repeat(starts[-1:], -len(starts) % size, axis=0)])
    finals, steps = [], []
    for group in padded.reshape(-1, size, 6):
        ta.set_time(np.zeros(size))
        ta.state[:] = group.T
        ta.propagate_until(10.0)
        finals.append(ta.state.T.copy())
        steps += [taken for *_, taken in ta.propagate_res]
    assert np.array_equal(sol.final, np.vstack(finals)[:9])
    assert np.array_equal(sol.steps, np.array(steps[:9]))


def test_heyoka_batch_mode_failures_name_the_trajectory():
    """A blow-up (x' = x^2 from x = 2 reaches infinity at s = 1/2) in the third trajectory of a batch is
    an NumericalError naming it; so are the step limit and the time budget."""
    with pytest.raises(NumericalError, match="trajectory 2"):
        integrate(RICCATI, [[0.1], [0.2], [2.0]], 1.0, method="heyoka")
    with pytest.raises(NumericalError, match="max_steps=5"):
        integrate(ROTATION, [[1.0, 0.0], [0.0, 1.0]], 100.0, method="heyoka", max_steps=5)
    with pytest.raises(NumericalError, match="time_budget=0.01"):
        integrate(ROTATION, [[1.0, 0.0], [0.0, 1.0]], 1e7, method="heyoka", max_steps=10**9, time_budget=0.01)


def test_auto_method_is_heyoka_when_installed():
    """integrate(method="auto") runs heyoka here (it is installed); an unknown method is refused."""
    assert integrate(ROTATION, [[1.0, 0.0], [0.0, 1.0]], 1.0, method="auto").method == "heyoka"
    with pytest.raises(InputError, match="method must be one of"):
        integrate(ROTATION, [1.0, 0.0], 1.0, method="rk4")


def test_taylor_overflow_in_a_low_order_is_refused():
    """x' = y^2, y' = 0 from y = 1e200: the first-order coefficient of x overflows while every higher
    order is 0, so only the new state (the sum of the orders) shows it; the built-in method raises at
    that step and names the trajectory, for a small batch and for one past VIEW_BATCH."""
    for batch in (2, taylor.VIEW_BATCH):
        x0 = np.zeros((batch, 2))
        x0[:, 1] = 1.0
        x0[1, 1] = 1e200
        with pytest.raises(NumericalError, match="trajectory 1 became non-finite near s = 0"), \
                np.errstate(over="ignore", invalid="ignore"):  # numpy's warnings on the way to the error
            integrate(System((x, y), (y**2, sp.Integer(0))), x0, 1.0)


def test_one_engine_registry_with_its_capabilities(monkeypatch):
    """The registry says what each engine can do (by hand from the implementations: DOP853 is scipy's
    float64 method, odefun mpmath's arbitrary-precision one, heyoka and the Taylor method do both and
    integrate a batch at once); every engine returns the one typed result, a Solution named after it;
    with heyoka and scipy hidden, engines() lists only kovrod's own."""
    from kovrod.numeric import ENGINES, Solution, engines
    from kovrod.numeric.backends import BATCH_CHOICES

    assert {name: e.precisions for name, e in ENGINES.items()} == {
        "taylor": ("double", "arbitrary"), "dop853": ("double",), "heyoka": ("double", "arbitrary"),
        "odefun": ("arbitrary",)}
    assert [name for name, e in ENGINES.items() if e.batch] == ["taylor", "heyoka"]
    assert BATCH_CHOICES == ("auto", "taylor", "heyoka")
    assert {name: e.requires for name, e in ENGINES.items()} == {"taylor": None, "dop853": "scipy",
                                                               "heyoka": "heyoka", "odefun": None}
    for e in engines():
        sol = integrate(ROTATION, [1, 0], 1, dps=20, method=e.name) if e.double is None else \
            integrate(ROTATION, [1.0, 0.0], 1.0, method=e.name)
        assert isinstance(sol, Solution) and sol.method == e.name
    monkeypatch.setattr("kovrod.numeric.backends.find_spec", lambda name: None)
    assert [e.name for e in engines()] == ["taylor", "odefun"]
