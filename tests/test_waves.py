"""Kovalevskaya waves: the travelling-wave reduction of the dynamic rod (paper's section 5)."""

import json

import mpmath
import pytest
import sympy as sp
from hypothesis import assume, given
from hypothesis import strategies as st
from sympy.parsing.sympy_parser import parse_expr

from kovrod.core.checks import identity_check
from kovrod.models.dynamics import V, W
from kovrod.core.frame import vec
from kovrod.models.kirchhoff import static_system
from kovrod.models.static import StaticRod
from kovrod.core.errors import InputError
from kovrod.core.symbols import G, K, a, b, c, g1, g2, g3, k1, k2, k3
from kovrod.core.system import canonical, pushforward_residual
from kovrod.analysis.waves import (ansatz, conditions, decay_rates, domain_notes, dynamic_witness, effective_ratios,
                                   effective_stiffness, WITNESS, equivalence_checks, family, modified_moment,
                                   reduction_checks, shifted_force, speed, static_limit_checks, travelling_system,
                                   witness_checks)
from kovrod.paper.routes.waves import audit_rows, localization_checks

R = sp.Rational
ROD = StaticRod()
TINY = mpmath.mpf(10) ** -25


def zero(values):
    return all(canonical(x) == 0 for x in values)


def test_ansatz_spin_and_velocity_by_hand():
    """d_i(s, t) = D_i(s - c t): d_i_t = -c d_i', i.e. (w + c k) x e_i = 0 for i = 1, 2, 3, so w = -c k.
    R(s, t) = rho(s - c t): v = R_t = -c R' = -c d3, body components (0, 0, -c)."""
    mapping = ansatz()
    assert [mapping[x] for x in W] == [-c * k1, -c * k2, -c * k3]
    assert [mapping[x] for x in V] == [0, 0, -c]


def test_shifted_force_and_modified_moment_by_hand():
    """g~ = g + c v = g - c^2 d3.  m~ = m + c I w = m - c^2 I k with I = diag(1, a, 1 + a):
    ((1 - c^2) k1, a (1 - c^2) k2, (b - (1 + a) c^2) k3).  Paper (5.1b): (1 - c^2) m - (a + 1 - b) c^2 k3 d3 has
    third component (1 - c^2) b k3 - (a + 1 - b) c^2 k3 = (b - (a + 1) c^2) k3: the same."""
    assert zero(shifted_force() - vec([g1, g2, g3 - c**2]))
    assert zero(modified_moment(ROD) - vec([(1 - c**2) * k1, a * (1 - c**2) * k2, (b - (1 + a) * c**2) * k3]))


def test_effective_stiffness_and_ratios_symbolic_and_at_a_point():
    """B~ = (1 - c^2, a (1 - c^2), b - (1 + a) c^2); b~ = (b - (1 + a) c^2)/(1 - c^2).
    At (1/2, 9/8, 1/2): B~ = (3/4, 3/8, 9/8 - 3/8) = (3/4, 3/8, 3/4), ratios (1/2, 1) = (a, 2a): on the binormal curve."""
    assert zero([x - y for x, y in zip(effective_stiffness(ROD), (1 - c**2, a * (1 - c**2), b - (1 + a) * c**2))])
    assert effective_ratios(ROD)[0] == a
    assert canonical(effective_ratios(ROD)[1] - (b - (1 + a) * c**2) / (1 - c**2)) == 0
    assert effective_stiffness(StaticRod(R(1, 2), R(9, 8)), R(1, 2)) == (R(3, 4), R(3, 8), R(3, 4))
    assert effective_ratios(StaticRod("1/2", "9/8"), "1/2") == (R(1, 2), 1)
    assert effective_ratios(ROD, 0) == (a, b)  # c = 0: the static rod itself


@given(st.fractions(min_value=R(1, 20), max_value=1), st.fractions(min_value=R(-3), max_value=R(3)))
def test_binormal_curve_gives_b_tilde_2a(a_value, c_value):
    """On b = 2a + c^2 (1 - a): b - (1 + a) c^2 = 2a - 2a c^2 = 2a (1 - c^2), so b~ = 2a exactly (c^2 != 1)."""
    a_value, c_value = R(a_value.numerator, a_value.denominator), R(c_value.numerator, c_value.denominator)
    assume(c_value**2 != 1)
    b_value = 2 * a_value + c_value**2 * (1 - a_value)
    assert effective_ratios(StaticRod(a_value, b_value), c_value) == (a_value, 2 * a_value)


def test_at_rest_the_travelling_system_is_the_static_system():
    """c = 0: w = v = 0, g~ = g, m~ = m, so the chi-flow is the static Kirchhoff flow itself."""
    assert all(canonical(x - y) == 0 for x, y in zip(travelling_system(ROD, 0).rhs, static_system().rhs))


def test_reduction_is_proved_for_symbolic_a_b_c():
    checks = reduction_checks(ROD)
    assert [ch.status for ch in checks] == ["proved"] * 3
    assert all(ch.consistent for ch in checks)


def test_travelling_waves_are_exactly_static_rods():
    """Both directions of (k, g) -> (k, (g - c^2 e3)/(1 - c^2)) are proved, symbolic and at a c^2 > 1 point."""
    assert [ch.status for ch in equivalence_checks(ROD)] == ["proved", "proved"]
    assert [ch.status for ch in equivalence_checks(StaticRod(R(1, 3), R(10, 3)), 2)] == ["proved", "proved"]


def test_wrong_reductions_are_refuted():
    """Negative controls: the unshifted force g/(1 - c^2), and the unmodified ratios (a, b), both fail (c != 0)."""
    wave = travelling_system(ROD)
    ratios = effective_ratios(ROD)
    unshifted = tuple(K) + tuple(x / (1 - c**2) for x in G)
    assert identity_check("pushforward", ["demo"], "unshifted",
                          pushforward_residual(wave, static_system(*ratios), unshifted)).status == "refuted"
    shifted = tuple(K) + (g1 / (1 - c**2), g2 / (1 - c**2), (g3 - c**2) / (1 - c**2))
    assert identity_check("pushforward", ["demo"], "static ratios",
                          pushforward_residual(wave, static_system(a, b), shifted)).status == "refuted"


def test_conditions_by_hand():
    """Static branch conditions (twistless): binormal b = 2a, normal b = 2.  At (a, b~):
    binormal b - (1 + a) c^2 = 2a (1 - c^2), i.e. b - 2a - c^2 (1 - a) = 0;
    normal b - (1 + a) c^2 = 2 (1 - c^2), i.e. b - 2 - c^2 (a - 1) = 0."""
    found = conditions(ROD)
    assert canonical(found["binormal"] - (b - 2 * a - c**2 * (1 - a))) == 0
    assert canonical(found["normal"] - (b - 2 - c**2 * (a - 1))) == 0
    # At (1/2, 9/8, 1/2): normal 9/8 - 2 - (1/4)(-1/2) = -3/4.
    assert conditions(StaticRod("1/2", "9/8"), "1/2") == {"binormal": 0, "normal": R(-3, 4)}
    assert conditions(StaticRod("1/2", "15/8"), "1/2")["normal"] == 0  # 2 + (1/4)(-1/2) = 15/8


def test_conditions_reduce_to_the_static_ones_at_c_zero():
    assert [ch.status for ch in static_limit_checks()] == ["proved", "proved"]
    assert conditions(ROD, 0) == {"binormal": b - 2 * a, "normal": b - 2}


def test_printed_localization_condition_is_refuted():
    """Printed: 2b = a + 2c^2 (a + 1).  Derived (times 2): 2b = 4a + 2c^2 (1 - a).  Difference of the right sides:
    a + 2c^2 a + 2c^2 - 4a - 2c^2 + 2c^2 a = -3a + 4ac^2, i.e. printed - derived (of lhs - rhs) = 3a - 4ac^2 != 0.
    At c = 0 the print gives b = a/2, not the static b = 2a.  The printed (5.3) itself, with b~ = 2a~, gives the
    derived curve: b - (a + 1)c^2 = 2a(1 - c^2)."""
    consistent, printed = localization_checks()
    assert consistent.status == "proved"
    assert printed.status == "refuted"


def test_audit_rows_are_pinned():
    """(5.1a), (5.1b), (5.3) agree (hand derivation above), (5.2) agrees (the reduction is proved),
    (5-loc) differs by 3a - 4ac^2 (hand derivation in the previous test)."""
    rows = {row.number: row for row in audit_rows()}
    assert {n: r.status for n, r in rows.items()} == {"5.1a": "agrees", "5.1b": "agrees", "5.2": "agrees",
                                                     "5.3": "agrees", "5-loc": "differs"}
    assert "b = a/2" in rows["5-loc"].difference and "b = 2*a" in rows["5-loc"].difference
    assert canonical(rows["5-loc"].derived.lhs - rows["5-loc"].derived.rhs - 2 * (b - 2 * a - c**2 * (1 - a))) == 0


def test_refusals():
    """c^2 = 1 is refused with one sentence; floats are not exact; a singular torsional stiffness
    b = (1 + a) c^2 (here 3/8 at a = c = 1/2) and b~ <= 0 are refused where the static machinery is needed."""
    for bad in (1, -1, "1", "-1.0"):
        with pytest.raises(InputError, match=r"c\^2 != 1"):
            speed(bad)
    with pytest.raises(TypeError):
        speed(0.5)
    with pytest.raises(InputError, match="d3 stiffness"):
        travelling_system(StaticRod(R(1, 2), R(3, 8)), R(1, 2))
    for refused in (conditions, equivalence_checks):
        with pytest.raises(InputError, match="b~ = -11/30"):
            refused(StaticRod(R(1, 2), R(1, 10)), R(1, 2))


def test_domain_is_stated_explicitly():
    """c^2 > 1 (here c = 2) and b~ <= 0 (b~ = (1/10 - 3/8)/(3/4) = -11/30) each produce a sentence."""
    assert any("c^2 = 4 > 1" in note for note in domain_notes(StaticRod(R(1, 3), R(10, 3)), R(2)))
    assert any("b~ = -11/30 <= 0" in note for note in domain_notes(StaticRod(R(1, 2), R(1, 10)), R(1, 2)))
    assert domain_notes(StaticRod(R(1, 2), R(9, 8)), R(1, 2)) == []


def test_decay_rates_by_hand():
    """Binormal static curvature equation k'' = (T^ - (b - a) tau^2)/a k - k^3/2; on b~ = 2a it is T^/a - tau^2.
    Normal: k'' = (T^ - (b - 1) tau^2) k - k^3/2, on b~ = 2: T^ - tau^2.  The static end force is
    T^ = (T - c^2)/(1 - c^2) with T the wave's g3 at the straight ends.  At c = 0: T/a - tau^2 and T - tau^2."""
    from kovrod.analysis.twistless import T, tau

    rates = decay_rates()
    static_end = (T - c**2) / (1 - c**2)
    assert canonical(rates["binormal"] - (static_end / a - tau**2)) == 0
    assert canonical(rates["normal"] - (static_end - tau**2)) == 0
    assert canonical(rates["binormal"].xreplace({c: 0}) - (T / a - tau**2)) == 0


def test_family_count():
    """tau, T, E from the static twistless family (the paper's three constants) plus c: four."""
    assert family()["count"] == 4
    assert set(family()["constants"]) == {"tau", "T", "E", "c"}


ONE_POINT = (("1/3", "1/5"),)


@pytest.mark.parametrize("a_value, b_value, c_value, branch", [
    (R(1, 2), R(9, 8), R(1, 2), "binormal"),    # b = 2a + c^2 (1 - a) = 1 + 1/8
    (R(1, 2), R(15, 8), R(1, 2), "normal"),     # b = 2 + c^2 (a - 1) = 2 - 1/8
    (R(1, 3), R(10, 3), R(2), "binormal"),      # c^2 > 1: b = 2/3 + 4 (2/3) = 10/3
])
def test_closed_form_wave_solves_the_dynamic_equations(a_value, b_value, c_value, branch):
    result = dynamic_witness(StaticRod(a_value, b_value), c_value, R(1, 2), R(1, 3), branch=branch, points=ONE_POINT)
    assert max(result.values()) < TINY, result


def test_off_the_curve_the_wave_fails():
    """Negative controls at c = 1/2 + 1/10 (binormal curve needs b = 1 + 9/50 there, not 9/8), and at the
    printed curve's point b = (a + 2c^2(a + 1))/2 = 5/8: the force balance fails, the frame still fits."""
    moved = dynamic_witness(StaticRod(R(1, 2), R(9, 8)), R(3, 5), R(1, 2), R(1, 3), points=ONE_POINT)
    printed = dynamic_witness(StaticRod(R(1, 2), R(5, 8)), R(1, 2), R(1, 2), R(1, 3), points=ONE_POINT)
    for result in (moved, printed):
        assert result["force"] > mpmath.mpf(10) ** -6 and result["frame"] < TINY


def test_witness_checks_at_two_points():
    """On the curve the residual is an observation within its bound; off it, the wave is refuted with its points."""
    observation, checks = witness_checks(points=(("1/3", "1/5"), ("-7/10", "3/4")))
    assert observation["on_within_bound"] and observation["off_beyond_bound"]
    (off,) = checks
    assert (off.status, off.method) == ("refuted", "numeric") and "negative control" in off.subjects
    assert off.witness["c"] == str(WITNESS["c"] + R(1, 10)) and "(s, t) = (1/3, 1/5)" in off.witness["points"]


def test_witness_control_at_a_equal_one_moves_b():
    """At a = 1 both conditions are c-free (b = 2): moving c stays on the curve, so the control moves b."""
    observation, (off,) = witness_checks(StaticRod(R(1), R(2)), R(1, 3), points=ONE_POINT)
    assert observation["control"] == "b + 1/10" and "b + 1/10" in off.claim
    assert observation["on_within_bound"] and off.status == "refuted" and off.witness["b"] == "21/10"


def test_cli_json_and_refusal(derived):
    status, out, err = derived("waves", "--a", "1/2", "--b", "9/8", "--c", "1/2", "--format", "json")
    assert status == 0, err
    waves = json.loads(out)["waves"]
    names = {x.name: x for x in (a, b, c)}
    assert [parse_expr(x, local_dict=names) for x in waves["effective_stiffness"]] == [R(3, 4), R(3, 8), R(3, 4)]
    assert [(e["name"], parse_expr(e["condition"])) for e in waves["conditions"]] == [("binormal", 0), ("normal", R(-3, 4))]
    assert waves["on_curve"] == "binormal"
    statuses = [ch["status"] for ch in waves["checks"]]
    # Refuted: the printed curve 2b = a + 2c^2(a + 1) (see the audit) and the off-curve control wave.
    assert "undecided" not in statuses and statuses.count("refuted") == 2
    assert waves["witness"]["on_within_bound"] and waves["witness"]["off_beyond_bound"]
    status, out, err = derived("waves", "--c", "1")
    assert status == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and "c^2 != 1" in err


def test_derivations_are_shared_between_call_forms():
    """``f(model)``, ``f(model, c)`` and keyword calls are one cached derivation (the same objects; a dict is
    handed out as a fresh copy of the cached one, so its values are the cached objects), also for equal models."""
    from kovrod.analysis import waves

    first, second = waves.travelling_equations(ROD), waves.travelling_equations(StaticRod(), c)
    assert first is not second and list(first) == list(second)
    assert all(x is y for x, y in zip(first.values(), second.values()))
    assert waves.modified_moment(ROD) is waves.modified_moment(model=StaticRod(a, b))
    assert waves.shifted_force() is waves.shifted_force(c_value=c)
    assert waves.static_change(ROD) is not waves.static_change(ROD, sp.Rational(1, 2))


def test_sech_wave_returns_fresh_matrices_over_the_shared_filament():
    """The filament is derived once per (nu, tau); a caller altering a result does not alter the next."""
    from kovrod.analysis.waves import WITNESS, sech_wave, witness_point

    point = witness_point()
    first = sech_wave(*point, WITNESS["nu"], WITNESS["tau"])
    expected = first["bend"].copy()
    first["bend"][0] = sp.Integer(7)
    first["position"][1] = sp.Integer(7)
    again = sech_wave(point[0], point[1] + sp.Rational(1, 10), WITNESS["nu"], WITNESS["tau"])
    assert again["bend"] == expected
    assert again["tangent"] == again["position"].diff(sp.Symbol("chi", real=True))
    assert again["position"][1] != 7


def test_parameters_given_as_text_are_read_as_exact_numbers():
    """'1/2' is the number 1/2 (the same law as the symbolic one with the values put in by the test);
    text that is not a number is one InputError, not a SympifyError from inside the derivation."""
    from kovrod.analysis.waves import effective_stiffness, travelling_system

    values = {a: sp.Rational(1, 2), b: sp.Rational(9, 8), c: sp.Rational(1, 3)}
    expected = tuple(sp.expand(x.xreplace(values)) for x in effective_stiffness(ROD))
    assert effective_stiffness(StaticRod("1/2", "9/8"), "1/3") == expected
    with pytest.raises(InputError, match="exact number"):
        StaticRod("k1")
    with pytest.raises(InputError, match="exact number"):
        travelling_system(ROD, c_value="1/x")


def test_the_closed_form_wave_reads_its_numbers_given_as_text():
    from kovrod.analysis.waves import sech_wave

    rod = StaticRod("1/2", "9/8")
    given = sech_wave(rod, "1/2", "1/2", "1/3")["position"]
    assert given == sech_wave(rod, *(sp.Rational(p, q) for p, q in ((1, 2), (1, 2), (1, 3))))["position"]
    with pytest.raises(InputError, match="exact number"):
        sech_wave(rod, "1/2", "nu", "1/3")
