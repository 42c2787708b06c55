"""Where the integrators lose accuracy, the law by which they do, and how the toolkit notices.

These tests assert scaling laws (derived in the docstrings) and failure detection, never timings.
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
import sympy as sp

from kovrod.paper.routes.integrals import kovalevskaya_candidates
from kovrod.models.kirchhoff import static_system
from kovrod.models.static import StaticRod
from kovrod.numeric import integral_functions, integrate
from kovrod.core.errors import NumericalError
from kovrod.models.poisson import hamiltonian
from kovrod.core.symbols import STATE, g3, k3
from kovrod.core.system import System

GENERIC = [1.0, 0.5, 0.2, 0.3, 0.1, 0.9]

# The homoclinic orbit at (a, b) = (1/2, 1) (b = 2a), tau = 1/2, lambda = 1, from the exact start
# (0, 2, 1/2, 0, 1/2, -3/8); along it k2 = 2 sech s (derivation: test_numeric.homoclinic_state).
HALF = sp.Rational(1, 2)
HOMOCLINIC_START = [0, 2, HALF, 0, HALF, sp.Rational(-3, 8)]
EQUILIBRIUM = {**dict.fromkeys(STATE, sp.Integer(0)), k3: HALF, g3: sp.Rational(5, 8)}


def departure(sol_s, k_values, threshold=1e-2) -> float:
    """The first output arc length where |k2 - 2 sech s| exceeds the threshold."""
    deviation = np.abs(np.asarray(k_values, dtype=float) - 2 / np.cosh(np.asarray(sol_s, dtype=float)))
    assert (deviation > threshold).any(), "the orbit did not depart within the interval"
    return float(np.asarray(sol_s, dtype=float)[np.argmax(deviation > threshold)])


def test_homoclinic_departure_law():
    """The computed orbit leaves the homoclinic orbit after an arc length linear in the digits carried.

    Law: an error e0 ~ 10^-d made near the start grows like e0 exp(mu s) along the unstable direction of
    the equilibrium k = (0, 0, 1/2), g = (0, 0, 5/8) (g3 = a (tau^2 + lambda)), where mu is the largest
    real eigenvalue of the Jacobian there; the deviation reaches a threshold theta at
    s_dep = (d ln 10 + ln(theta / C)) / mu, so d s_dep / d d = ln(10) / mu.  mu is computed exactly from
    the characteristic polynomial of the derived system's Jacobian (its roots: 0, 0, +-1, +-sqrt(5/8),
    so mu = 1 = sqrt(lambda)).  Double precision (tol 1e-12) departs first.
    """
    system = static_system(HALF, 1)
    eigen = sp.Symbol("eigen")
    jacobian = system.jacobian().xreplace(EQUILIBRIUM)
    roots = sp.Poly((jacobian - eigen * sp.eye(6)).det(), eigen).real_roots()
    mu = float(max(roots))
    assert mu == 1.0
    grid = [sp.Rational(i, 20) for i in range(1, 1201)]  # s = 0.05 .. 60
    arcs = {}
    for digits in (16, 20, 25):
        sol = integrate(system, HOMOCLINIC_START, 60, s_eval=grid, dps=digits, max_steps=10**5)
        arcs[digits] = departure(sol.s, [row[1] for row in sol.x])
    slope = (arcs[25] - arcs[16]) / 9
    assert abs(slope - math.log(10) / mu) < 0.05 * math.log(10) / mu, arcs
    double = integrate(system, [float(v) for v in HOMOCLINIC_START], 60.0, s_eval=np.array(grid, dtype=float))
    assert departure(double.s, double.x[:, 1]) < arcs[16]


def test_departure_is_invisible_to_the_integrals():
    """The departed orbit is still a solution of the equations (the instability is the orbit's, not the
    integrator's): H and C4 keep their values to ~tol, and the error estimate stays ~tol per step, while
    k2 is off by order one before s = 40 (the double-precision departure is near s = 30)."""
    system = static_system(HALF, 1)
    integrals = {"H": hamiltonian(HALF, 1), "C4": kovalevskaya_candidates()["C4"]}
    grid = np.linspace(0, 40, 401)
    sol = integrate(system, [float(v) for v in HOMOCLINIC_START], 40.0, s_eval=grid, integrals=integrals)
    assert np.abs(sol.x[:, 1] - 2 / np.cosh(grid)).max() > 0.5
    assert sol.drift["H"] < 1e-10 and sol.drift["C4"] < 1e-9
    assert sol.local_error < 1e-9


def test_drift_scales_with_tolerance_and_at_most_linearly_with_arc_length():
    """Each Taylor step's local error is ~tol (Jorba-Zou step), so the drift of an integral I is
    ~ |grad I| tol per step: a log-log slope of about 1 against tol, and at most linear growth in s
    (errors of successive steps add at worst coherently: 10x the arc length gives at most ~10x)."""
    system = static_system(HALF, 1)
    candidates = kovalevskaya_candidates()
    drift = {tol: integrate(system, GENERIC, 10.0, tol=tol, s_eval=np.linspace(0, 10, 101),
                            integrals=candidates).drift["C4"] for tol in (1e-6, 1e-12)}
    slope = math.log10(drift[1e-6] / drift[1e-12]) / 6
    assert 0.8 < slope < 1.3, drift
    sol = integrate(system, GENERIC, 100.0, s_eval=np.linspace(0, 100, 1001))
    c4 = integral_functions({"C4": candidates["C4"]}, system, "numpy")
    values = c4(list(sol.x.T))[0]
    running = np.maximum.accumulate(np.abs(values - values[0]))
    assert running[1000] <= 20 * running[100]


@pytest.mark.parametrize("which", ["a", "b"])
def test_steps_grow_like_the_inverse_square_root_of_a_vanishing_stiffness(which):
    """a -> 0: k2' = ((b-1) k1 k3 - g1)/a with g1' = k3 g2 - k2 g3 gives k2'' ~ (g3/a) k2, a time scale
    sqrt(a/|g3|).  b -> 0: the energy b k3^2/2 <= H keeps k3 ~ b^(-1/2), and (k1, k2) turn at the rate
    k3.  A Taylor step is a fixed fraction of the radius of convergence ~ the time scale, so the number
    of steps over [0, 10] grows like p^(-1/2): x10 for p / 100.  Past the step budget the call raises."""
    steps = {}
    for value in ("1/25", "1/2500"):
        system = static_system(value, 1) if which == "a" else static_system(HALF, value)
        steps[value] = integrate(system, GENERIC, 10.0, max_steps=10**5).steps
    ratio = steps["1/2500"] / steps["1/25"]
    assert 7 < ratio < 14, steps
    tiny = static_system("1/1000000", 1) if which == "a" else static_system(HALF, "1/1000000")
    with pytest.raises(NumericalError, match="max_steps=500"):
        integrate(tiny, GENERIC, 10.0, max_steps=500)


def test_travelling_waves_near_the_sound_speed_need_ever_more_steps():
    """Near c^2 = 1 the effective ratio b~ = (b - (1 + a) c^2)/(1 - c^2) of the wave diverges
    (kovrod.analysis.waves), the wave system stiffens, and the step count grows without bound as c -> 1;
    the step budget turns that into an NumericalError instead of an endless run."""
    from kovrod.analysis.waves import travelling_system

    steps = [integrate(travelling_system(StaticRod(HALF, 1), c), GENERIC, 10.0).steps
             for c in (sp.Rational(9, 10), sp.Rational(99, 100), sp.Rational(999, 1000))]
    assert steps[0] < steps[1] < steps[2]
    with pytest.raises(NumericalError, match="max_steps=300"):
        integrate(travelling_system(StaticRod(HALF, 1), sp.Rational(99999, 100000)), GENERIC, 10.0, max_steps=300)


def frame_system() -> System:
    """The static rod (1/2, 1) with its frame: d_i' = k x d_i for the space components of d1, d2, d3.

    With k = k1 d1 + k2 d2 + k3 d3: k x d1 = k2 d2 x d1 + k3 d3 x d1 = k3 d2 - k2 d3, and likewise
    d2' = k1 d3 - k3 d1, d3' = k2 d1 - k1 d2 (componentwise, quadratic).  The Gram matrix d_i . d_j is
    conserved exactly (d/ds (d_i . d_j) = (k x d_i) . d_j + d_i . (k x d_j) = 0).
    """
    rod = static_system(HALF, 1)
    d = [sp.symbols(f"d{i}x d{i}y d{i}z", real=True) for i in (1, 2, 3)]
    kk = rod.variables[:3]
    rates = [[kk[2] * d[1][c] - kk[1] * d[2][c] for c in range(3)],
             [kk[0] * d[2][c] - kk[2] * d[0][c] for c in range(3)],
             [kk[1] * d[0][c] - kk[0] * d[1][c] for c in range(3)]]
    variables = rod.variables + tuple(v for row in d for v in row)
    return System(variables, rod.rhs + tuple(r for row in rates for r in row), name="rod with frame")


def test_frame_orthonormality_is_kept_to_tolerance_and_lost_when_loosened():
    """The frame starts orthonormal (d_i = e_i); the Gram entries drift by ~tol per step: below 1e-10
    over [0, 50] at tol = 1e-12, and well above that at tol = 1e-5 (the drift report shows it)."""
    system = frame_system()
    d = system.variables[6:]
    gram = {f"d{i + 1}.d{j + 1}": sum(d[3 * i + c] * d[3 * j + c] for c in range(3))
            for i in range(3) for j in range(i, 3)}
    start = GENERIC + [1.0, 0, 0, 0, 1.0, 0, 0, 0, 1.0]
    tight = integrate(system, start, 50.0, s_eval=np.linspace(0, 50, 101), integrals=gram)
    assert max(tight.drift.values()) < 1e-10
    loose = integrate(system, start, 50.0, s_eval=np.linspace(0, 50, 101), integrals=gram, tol=1e-5)
    assert max(loose.drift.values()) > 1e-8
    with pytest.raises(NumericalError, match="drifted"):
        integrate(system, start, 50.0, s_eval=np.linspace(0, 50, 101), integrals=gram, tol=1e-5, drift_tol=1e-8)


def test_tolerance_beyond_the_precision_is_refused_and_met_in_mpmath():
    """tol = 1e-20 cannot be met in double precision (unit roundoff 2.2e-16): refused up front; at 30 digits
    it is met: the rotation x' = -y, y' = x returns (cos 2, sin 2) to 1e-19."""
    x, y = sp.symbols("x y")
    rotation = System((x, y), (-y, x))
    with pytest.raises(ValueError, match="cannot be met in double precision"):
        integrate(rotation, [1.0, 0.0], 2.0, tol=1e-20)
    sol = integrate(rotation, [1, 0], 2, dps=30, tol="1e-20")
    with mpmath.workdps(30):
        assert abs(sol.final[0] - mpmath.cos(2)) < mpmath.mpf(10) ** -19
