"""The dynamic Kirchhoff equations (2.8): section laws, compatibility, and the numeric residual."""

import mpmath
import pytest
import sympy as sp

from kovrod.core.checks import identity_check
from kovrod.models.dynamics import (
    J11, J22, K_T, V, V_S, V_T, W, W_S, W_T, bending_stiffness, derivative, dynamic_equations, dynamic_residual,
    euler_check, frame_compatibility, inertia_matrix, inertia_torque, position_compatibility, section_laws,
)
from kovrod.core.frame import vec
from kovrod.core.symbols import DG, DK, K, a, b
from kovrod.core.system import canonical

k1, k2, k3 = K
w1, w2, w3 = W


def zero(m):
    return all(canonical(x) == 0 for x in m)


def test_section_laws_by_hand():
    """p = (x1, x2, 0).  k x p = (-k3 x2, k3 x1, k1 x2 - k2 x1), so the axial strain is k1 x2 - k2 x1 and
    p x (strain e3) = strain (x2, -x1, 0): integrated (x1^2 -> J11, x2^2 -> J22, x1 x2 -> 0) it is (J22 k1, J11 k2, 0).
    w x p = (-w3 x2, w3 x1, w1 x2 - w2 x1); p x (w x p) = (x2 (w1 x2 - w2 x1), -x1 (w1 x2 - w2 x1), w3 (x1^2 + x2^2)),
    integrated (J22 w1, J11 w2, (J11 + J22) w3).  Scaled by J22 with a = J11/J22: stiffness diag(1, a), inertia
    diag(1, a, 1 + a): the torsional inertia is the polar moment, not the torsional stiffness b.
    """
    laws = section_laws()
    assert zero(laws["bending moment"] - vec([J22 * k1, J11 * k2, 0]))
    assert zero(laws["angular momentum"] - vec([J22 * w1, J11 * w2, (J11 + J22) * w3]))
    assert bending_stiffness(a) == sp.diag(1, a)
    assert inertia_matrix(a) == sp.diag(1, a, 1 + a)
    assert inertia_matrix(sp.Rational(1, 2)) == sp.diag(1, sp.Rational(1, 2), sp.Rational(3, 2))


def test_inertia_torque_is_the_printed_right_side_of_2_8b():
    """By hand: d1_t = w x e1 = (0, w3, -w2), d1_tt = (0, w3_t, -w2_t) + w x (0, w3, -w2)
    = (-w2^2 - w3^2, w3_t + w1 w2, -w2_t + w1 w3), so e1 x d1_tt = (0, w2_t - w1 w3, w3_t + w1 w2);
    d2_t = (-w3, 0, w1), d2_tt = (w1 w2 - w3_t, -w1^2 - w3^2, w1_t + w2 w3), e2 x d2_tt = (w1_t + w2 w3, 0, w3_t - w1 w2).
    The printed (2.8b) side a d1 x d1_tt + d2 x d2_tt is therefore
    (w1_t + w2 w3, a (w2_t - w1 w3), (1 + a) w3_t + (a - 1) w1 w2): a multiplies d1 x d1_tt, as printed,
    when a = J11/J22 is the constitutive ratio of (2.8c) (so the printed 'a = I1/I2' is I2/I1 in (2.3)'s names).
    """
    w1t, w2t, w3t = W_T
    by_hand = vec([w1t + w2 * w3, a * (w2t - w1 * w3), (1 + a) * w3t + (a - 1) * w1 * w2])
    assert zero(inertia_torque(a) - by_hand)
    # Negative control: the other assignment, d1 x d1_tt + a d2 x d2_tt, is a different vector (a != 1).
    swapped = vec([a * (w1t + w2 * w3), w2t - w1 * w3, (1 + a) * w3t + (1 - a) * w1 * w2])
    assert not zero(inertia_torque(a) - swapped)


def test_euler_form_of_the_inertia_torque_and_a_negative_control():
    """Euler: d/dt (I w) = I w_t + w x I w with I = diag(1, a, 1 + a): w x I w = (w2 w3, -a w1 w3, (a - 1) w1 w2),
    the hand vector above.  Dropping the polar inertia (I33 = a instead of 1 + a) changes the third row by w3_t."""
    assert euler_check().status == "proved"
    assert euler_check(sp.Rational(1, 3)).status == "proved"
    wrong = identity_check("equivalent", ["demo"], "torsional inertia a",
                           list(inertia_torque(a) - derivative(sp.diag(1, a, a) * vec(W), "t")))
    assert wrong.status == "refuted"


def test_frame_compatibility_by_hand():
    """For space vectors, with d' = k x d and d_t = w x d:
    (k x d)_t - (w x d)' = (k_t - w') x d + k x (w x d) - w x (k x d) = (k_t - w' + k x w) x d (Jacobi), so
    k_t - w' = w x k for space vectors; with k_t = [k]_t + w x k and w' = [w]_s + k x w this is
    [k]_t - [w]_s = k x w in body components: rows k_t - w_s - (k2 w3 - k3 w2, k3 w1 - k1 w3, k1 w2 - k2 w1)."""
    cross = vec([k2 * w3 - k3 * w2, k3 * w1 - k1 * w3, k1 * w2 - k2 * w1])
    assert zero(frame_compatibility() - (vec(K_T) - vec(W_S) - cross))
    assert not zero(frame_compatibility() - (vec(K_T) - vec(W_S) + cross))


def test_position_compatibility_by_hand():
    """(R')_t = d3_t = w x e3 = (w2, -w1, 0); (R_t)' = [v]_s + k x v.  Rows: v_s + k x v - (w2, -w1, 0)."""
    v1, v2, v3 = V
    k_cross_v = vec([k2 * v3 - k3 * v2, k3 * v1 - k1 * v3, k1 * v2 - k2 * v1])
    assert zero(position_compatibility() - (vec(V_S) + k_cross_v - vec([w2, -w1, 0])))


def test_static_limit_of_the_dynamic_equations_is_the_static_balance():
    """With w = v = 0 (and their derivatives), (2.8) is the static balance of kovrod.models.kirchhoff."""
    from kovrod.models.kirchhoff import balance_equations

    rest = {x: 0 for x in W + V + W_T + W_S + V_S + V_T}
    equations = dynamic_equations(a, b)
    rows = list(equations["force"].xreplace(rest)) + list(equations["moment"].xreplace(rest))
    assert all(canonical(x - y) == 0 for x, y in zip(rows, balance_equations(a, b)))
    assert DK[0] in equations["moment"][0].free_symbols and DG[0] in equations["force"][0].free_symbols


def _spinning_twisted_rod(force_along_d1: bool):
    """A straight rod along z, twisted (k = (0, 0, 1)) and spinning about z at rate 1/3; tension g = d3 (exact
    solution: m = b d3 is constant, d_i x d_i_tt = 0, g' = 0 = R_tt) or the wrong force g = d1 (g' = d2 != 0)."""
    omega = mpmath.mpf(1) / 3

    def angle(s, t):
        return s + omega * t

    def directors(i):
        return [lambda s, t: [mpmath.cos(angle(s, t)), mpmath.sin(angle(s, t)), 0],
                lambda s, t: [-mpmath.sin(angle(s, t)), mpmath.cos(angle(s, t)), 0],
                lambda s, t: [0, 0, 1]][i]

    force = directors(0) if force_along_d1 else directors(2)
    return dict(position=lambda s, t: [0, 0, s], directors=[directors(i) for i in range(3)],
                twist=lambda s, t: [0, 0, 1], force=force)


@pytest.mark.parametrize("wrong", [False, True])
def test_dynamic_residual_on_a_spinning_rod(wrong):
    """Positive control: residuals ~ 0 at 30 digits.  Negative control: g = d1 gives |g' - R_tt| = |d2| components
    of size 1 (max norm >= 1/sqrt(2)) and a moment residual d3 x d1 = d2."""
    with mpmath.workdps(30):
        motion = _spinning_twisted_rod(wrong)
        result = dynamic_residual(motion["position"], motion["directors"], motion["twist"], motion["force"],
                                  sp.Rational(1, 2), sp.Rational(3, 2), [(mpmath.mpf("0.3"), mpmath.mpf("0.7"))])
    assert result["frame"] < mpmath.mpf(10) ** -25 and result["tangent"] < mpmath.mpf(10) ** -25
    if wrong:
        assert result["force"] > 0.5 and result["moment"] > 0.5
    else:
        assert result["force"] < mpmath.mpf(10) ** -25 and result["moment"] < mpmath.mpf(10) ** -25


def test_the_stiffness_given_as_text_is_read_as_an_exact_number():
    from kovrod.models.dynamics import bending_stiffness, euler_check
    from kovrod.core.errors import InputError
    from kovrod.core.symbols import a

    assert bending_stiffness("1/4") == bending_stiffness(a).xreplace({a: sp.Rational(1, 4)})
    with pytest.raises(InputError, match="exact number"):
        euler_check("a")
