"""Tests for kovrod.twistless: the twistless reduction of section 4, derived from the System.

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

from kovrod.params import InputError
from kovrod.symbols import a, b, c
from kovrod.system import canonical
from kovrod import twistless as tw


def test_branch_conditions_symbolic():
    """By the hand derivation above: b - 2a on the binormal branch, b - 2 on the normal one."""
    conditions = tw.branch_conditions()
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
    conditions = tw.branch_conditions(*point)
    assert {name for name, value in conditions.items() if value == 0} == on


def test_branch_conditions_effective_stiffness():
    """Travelling waves: a~ = a, b~ = (b - (a+1) c^2)/(1 - c^2); b~ - 2a~ = (b - 2a - c^2 + a c^2)/(1 - c^2)."""
    b_eff = (b - (a + 1) * c**2) / (1 - c**2)
    conditions = tw.branch_conditions(a, b_eff)
    assert canonical(conditions["binormal"] * (1 - c**2) - (b - 2 * a - c**2 + a * c**2)) == 0
    assert canonical(conditions["normal"] * (1 - c**2) - (b - (a + 1) * c**2 - 2 * (1 - c**2))) == 0


def test_branch_conditions_bad_input():
    with pytest.raises(InputError, match="a must be positive"):
        tw.branch_conditions(0, 1)
    with pytest.raises(TypeError, match="floats are not exact"):
        tw.branch_conditions(0.5, 1)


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
