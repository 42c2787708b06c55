"""The linearised dynamic rod about travelling waves: derivation, essential spectrum, point spectrum, witness."""

import json
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp

from kovrod import Rod
from kovrod.core.errors import InputError
from kovrod.models.static import StaticRod
from kovrod.analysis.stability import (LAMBDA, Q, Wave, dispersion, dispersion_curves, essential_spectrum, evolve, linear_system,
                              refine, spectrum, stability, translation_check)


def test_the_translation_mode_is_a_neutral_mode_for_every_wave():
    """Proved for symbolic (a, b, c) and at a point; the linearisation at another speed refutes it (negative control)."""
    from kovrod.core.symbols import G, K
    from kovrod.analysis.waves import travelling_system

    assert translation_check(StaticRod()).status == "proved"
    assert translation_check(StaticRod("1/2", "15/8"), "1/2").status == "proved"
    half, other = sp.Rational(1, 2), sp.Rational(3, 5)
    rod = StaticRod(half, sp.Rational(15, 8))
    rates = dict(zip(K + G, travelling_system(rod, half).rhs))
    mode = sp.Matrix([rates[x] for x in K + G] + [-half * rates[x] for x in K] + [0, 0, 0])
    along = [sum(sp.diff(m, x) * rates[x] for x in K + G) for m in mode]
    for speed_value, vanishes in ((half, True), (other, False)):
        A0 = linear_system(rod, speed_value).xreplace({LAMBDA: 0})
        residual = [sp.cancel(x - y) for x, y in zip(along, A0 * mode)]
        assert all(x == 0 for x in residual) is vanishes


def test_linearisation_at_rest_by_hand():
    """At c = 0 about the straight untwisted rod: w' = lambda k (frame), v' = w x e3 (position), g' = lambda v."""
    A = linear_system(StaticRod(1, 1), 0).xreplace({s: 0 for s in sp.symbols("k1 k2 k3 g1 g2 g3", real=True)})
    y = sp.Matrix(sp.symbols("y1:13"))
    rows = A * y
    k, _, w, v = y[0:3], y[3:6], y[6:9], y[9:12]
    assert [sp.expand(x) for x in rows[3:6]] == [LAMBDA * x for x in v]
    assert [sp.expand(x) for x in rows[6:9]] == [LAMBDA * x for x in k]
    assert [sp.expand(x) for x in rows[9:12]] == [w[1], -w[0], 0]


def test_far_field_dispersion_is_the_rayleigh_beam_and_torsion():
    """At tau = 0 the straight rod under tension T: in the lab frequency Lam = lambda - c Q, two Rayleigh beams
    Lam^2 (1 - J Q^2) + B Q^4 - T Q^2 (B = J = 1 and a), torsion (1 + a) Lam^2 = b Q^2, and the axial Q^2."""
    for a_value, b_value, c_value, T in [(sp.Rational(1, 2), sp.Rational(3, 2), sp.Rational(1, 3), sp.Rational(2, 5)),
                                         (sp.Rational(1, 3), sp.Rational(5, 4), sp.Rational(0), sp.Rational(1, 7))]:
        P = dispersion(StaticRod(a_value, b_value), c_value, (0, 0, 0), (0, 0, T)).as_expr()
        lam = LAMBDA - c_value * Q
        expected = (Q**2 * ((1 + a_value) * lam**2 - b_value * Q**2) * (lam**2 * (1 - Q**2) + Q**4 - T * Q**2)
                    * (lam**2 * (1 - a_value * Q**2) + a_value * Q**4 - T * Q**2))
        ratio = sp.cancel(P / expected)
        assert ratio.is_number and ratio != 0
        # a wrong tension is not a factor (negative control)
        wrong = lam**2 * (1 - Q**2) + Q**4 - (T + 1) * Q**2
        assert sp.rem(sp.Poly(P, LAMBDA, Q), sp.Poly(wrong, LAMBDA, Q)) != 0


@pytest.mark.parametrize("b_value, tau_value, T", [("1", "1", "1/5"), ("3/2", "1/2", "1/10"), ("1/2", "1", "1/20"),
                                                     ("1", "1", "3/10"), ("2", "1/2", "1/2")])
def test_twisted_straight_rod_is_greenhill(b_value, tau_value, T):
    """The isotropic (a = 1) straight rod at rest with twist tau under tension T: a circularly polarised bending
    wave of lab wavenumber q has energy q^2 (q^2 - M q + T), M = b tau the twisting moment, and inertia 1 + q^2
    (mass and rotary), so lambda^2 = -q^2 (q^2 - M q + T) / (1 + q^2): unstable iff M^2 > 4 T (Greenhill), at
    the rate below.  The body wavenumbers are the lab ones shifted by tau; the maximum over a wide range is the same."""
    b_value, tau_value, T = (sp.Rational(x) for x in (b_value, tau_value, T))
    q = np.linspace(-4, 4, 1601)
    P = dispersion(StaticRod(1, b_value), sp.Integer(0), (0, 0, tau_value), (0, 0, T))
    found = np.nanmax(dispersion_curves(P, q).real)
    M = float(b_value * tau_value)
    expected = np.sqrt(max(0.0, np.max(-q**2 * (q**2 - M * q + float(T)) / (1 + q**2))))
    assert bool(expected > 0) == (M**2 > 4 * float(T))
    assert abs(found - expected) < 1e-8


def test_essential_spectrum_of_both_branches_is_on_the_imaginary_axis():
    """The torsional branch lambda = i q (c +- sqrt(b / (1 + a))) is among the curves (closed form)."""
    wave = Wave.on_branch("1/2", "1/2", "binormal")
    q = np.linspace(-3, 3, 13)
    curves = essential_spectrum(wave, q)
    assert np.nanmax(np.abs(curves.real)) < 1e-8
    speed = 0.5 + np.sqrt(float(wave.model.b) / 1.5)
    torsion = 1j * q * speed
    assert all(np.min(np.abs(row - t)) < 1e-8 for row, t in zip(curves, torsion) if abs(t) > 0)


def test_branch_b_and_refusals():
    with pytest.raises(InputError, match="not on the normal branch"):
        Wave.on_branch("1/2", "1/2", "normal", b="9/8")
    with pytest.raises(InputError, match="branch must be one of"):
        Wave.on_branch("1/2", "1/2", "planar")
    with pytest.raises(InputError, match="nu"):
        Wave.on_branch("1/2", "1/2", "normal", nu=0)
    with pytest.raises(InputError, match="even"):
        spectrum(Wave.on_branch("1/2", "1/2", "normal"), 7, 4.0)


def test_normal_branch_is_unstable_by_bending_about_the_soft_axis_at_the_centre():
    """The leading eigenvalue is real, converges in N (same L) and in L, and its mode is k2 near chi = 0."""
    result = stability(Wave.on_branch("1/2", "1/2", "normal"))
    assert result.verdict == "unstable"
    values = [x for _, _, x in result.table]
    assert all(abs(x.imag) < 1e-8 for x in values)
    (n1, l1, x1), (n2, l2, x2) = result.table[1], result.table[2]
    assert l1 == l2 and n2 > n1 and abs(x1 - x2) < 1e-6  # spectral convergence in N
    longer = refine(result.wave, values[-1], 96, 32.0).eigenvalue
    assert abs(longer - values[-1]) < abs(values[-1] - values[1])  # the L-differences shrink
    component, where = result.leading.peak()
    assert component == "k2" and abs(where) < 1.0
    assert 0.25 < result.growth_rate < 0.35


def test_binormal_branch_has_no_unstable_eigenvalue_and_artefacts_are_filtered():
    result = stability(Wave.on_branch("1/2", "1/2", "binormal"))
    assert result.verdict == "no unstable eigenvalue found" and result.growth_rate == 0.0
    # the coarse normal-branch grid has a second real eigenvalue (~0.04) that moves when L grows: filtered
    coarse = spectrum(Wave.on_branch("1/2", "1/2", "normal"), 64, 16.0).candidates()
    assert len(coarse) >= 2
    moved = refine(Wave.on_branch("1/2", "1/2", "normal"), coarse[1], 96, 24.0).eigenvalue
    assert abs(moved - coarse[1]) > 0.1 * abs(coarse[1])


@pytest.mark.slow
@pytest.mark.parametrize("branch", ["normal", "binormal"])
def test_time_integration_of_the_linearised_pde_matches_the_spectrum(branch):
    """Finite differences and implicit Euler in time: the measured growth against the leading eigenvalue."""
    wave = Wave.on_branch("1/2", "1/2", branch)
    measured = evolve(wave).growth_rate
    if branch == "normal":
        assert abs(measured - stability(wave).growth_rate) < 0.02 * 0.3
    else:
        assert measured < 0.05  # polynomial growth of the neutral modes only, no exponential


@pytest.mark.parametrize("branch", ["normal", "binormal"])
def test_static_localized_rods_are_equilibria_with_a_real_or_imaginary_spectrum(branch):
    """c = 0: the twistless sech rods at rest solve the dynamic (2.8) (40-digit residual, and not off the branch),
    translation is a neutral mode (proved), and the spectrum is that of a Lagrangian system at an equilibrium
    (no base motion, no gyroscopic term): symmetric under lambda -> -lambda and on the real or imaginary axis."""
    from kovrod.analysis.waves import dynamic_witness

    wave = Wave.on_branch("1/2", 0, branch)
    assert wave.model.b == {"normal": 2, "binormal": 1}[branch]
    half, third = sp.Rational(1, 2), sp.Rational(1, 3)
    moved = StaticRod(wave.model.a, wave.model.b + half)
    assert max(dynamic_witness(wave.model, wave.c, half, third, branch=branch).values()) < 1e-30
    assert max(dynamic_witness(moved, wave.c, half, third, branch=branch).values()) > 1e-3
    assert translation_check(wave.model, wave.c).status == "proved"
    values = spectrum(wave, 64, 16.0).eigenvalues
    values = values[np.abs(values) < 2]
    assert np.max(np.minimum(np.abs(values.real), np.abs(values.imag))) < 1e-6
    assert max(np.min(np.abs(values + x)) for x in values) < 1e-6


def test_rod_wave_stability_and_refusal_off_the_curves():
    with pytest.raises(InputError, match="no twistless curve"):
        Rod("1/2", 1).wave("1/2").stability()


@pytest.mark.slow
def test_command_json_and_bad_b(tmp_path):
    run = subprocess.run([sys.executable, "-m", "kovrod.derive", "stability", "--a", "1/2", "--c", "1/2", "--branch",
                          "normal", "--format", "json"], capture_output=True, text=True, check=False)
    assert run.returncode == 0, run.stderr
    document = json.loads(run.stdout)["stability"]
    assert document["verdict"] == "unstable" and document["growth_rate"] > 0.25
    assert document["evidence"]["eigenfunction"]["largest_component"] == "k2"
    from kovrod.report.export import schema
    import jsonschema

    jsonschema.validate(json.loads(run.stdout), schema())
    bad = subprocess.run([sys.executable, "-m", "kovrod.derive", "stability", "--a", "1/2", "--c", "1/2", "--branch",
                          "binormal", "--b", "1"], capture_output=True, text=True, check=False)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "give b = 9/8" in bad.stderr


def test_a_zero_twist_is_computed_and_a_zero_decay_refused(derived):
    """--tau 0 is the untwisted wave (not the default 1/3); --nu 0 is refused as the API refuses it."""
    status, out, err = derived("stability", "--a", "1/2", "--c", "1/2", "--tau", "0", "--format", "json")
    assert status == 0, err
    document = json.loads(out)["stability"]
    assert document["far_field"]["tau"] == "0" and document["parameters"]["tau"] == "0"
    status, out, err = derived("stability", "--a", "1/2", "--c", "1/2", "--nu", "0")
    assert status == 2 and out == "" and "nu (the sech's decay rate) must be positive" in err


@pytest.mark.parametrize("nu, why", [("1/100", "not localized on the domain"), ("1e-30", "not localized on the domain"),
                                     ("1000", "narrower than the grid resolves")])
def test_a_wave_wider_than_the_domain_or_narrower_than_the_grid_is_undecided_with_the_reason(nu, why):
    """sech(nu L) near 1 on the domain: periodic copies of the wave overlap; a pulse of width 1/1000 on a grid of
    spacing 1/2: never a verdict (nu = 1e-30 once read 'unstable, growth rate 0.0' from a purely imaginary
    eigenvalue; nu = 1000 printed numpy's overflow warnings and a verdict)."""
    result = stability(Wave.on_branch("1/2", "1/2", "normal", nu))
    assert result.verdict == "undecided" and why in result.reason
    assert result.evidence()["reason"] == result.reason


@pytest.mark.parametrize("a_value, tau_value", [("100000000000000000000", "1/3"), ("1/2", "1" + "0" * 58)])
def test_numbers_beyond_double_precision_are_undecided_not_computed(a_value, tau_value, derived):
    """a = 1e20 once read 'unstable' from an essential spectrum of rounding noise (Re lambda ~ 2e-6); tau = 1e58
    ended in numpy's LinAlgError. Both are undecided, growth_rate null, an undecided check, exit 1."""
    status, out, err = derived("stability", "--a", a_value, "--c", "1/2", "--tau", tau_value, "--format", "json")
    assert status == 1, err
    document = json.loads(out)["stability"]
    assert document["verdict"] == "undecided" and document["growth_rate"] is None
    assert "double precision" in document["evidence"]["reason"]
    assert [c["status"] for c in document["checks"]].count("undecided") == 1


@pytest.mark.parametrize("options, message", [({"points": 10**6}, "points must be"), ({"points": 8}, "points must be"),
                                              ({"half_length": float("nan")}, "half_length must be"),
                                              ({"half_length": -1}, "half_length must be"),
                                              ({"tolerance": -1}, "tolerance must be")])
def test_the_discretisation_is_bounded(options, message):
    """points = 10**6 tried to allocate 4 TiB; a negative or NaN half_length and a negative tolerance ran."""
    with pytest.raises(InputError, match=message):
        stability(Wave.on_branch("1/2", "1/2", "normal"), **options)
    with pytest.raises(InputError, match="stability takes a Wave"):
        stability("x")
