"""The rigid body -> rod maps of the Kirchhoff analogy, proved."""

import pytest
import sympy as sp

from kovrod.models.analogy import (KOVALEVSKAYA_MAP, PAPER_31, Analogy, alpha, analogies, analogy_check,
                                   kovalevskaya_points_31)
from kovrod.paper.routes.analogy import audit_rows
from kovrod.core.checks import identity_check
from kovrod.models.kirchhoff import static_system
from kovrod.core.errors import InputError
from kovrod.models.rigid import CENTRE, I3, euler_poisson, moments
from kovrod.core.symbols import a, b
from kovrod.core.system import pushforward_residual


@pytest.mark.slow
def test_all_24_maps_proved():
    """3 centre axes x 2 choices of d1 x 2 x 2 signs: each carries the top onto the rod (I_q/I_p, I_j/I_p)."""
    maps = analogies()
    assert len(set(maps)) == 24
    assert all(analogy_check(m).status == "proved" for m in maps)


def test_frames_right_handed():
    """det R = +1 for every map (d2 = d3 x d1)."""
    assert all(m.frame().det() == 1 for m in analogies())


def test_paper_31_by_hand():
    """(3.1): d1 = e3, d2 = -e1, d3 = -e2; with I = (a, b, 1): a = I1/I3, b = I2/I3; lam = X2/(alpha^2 I3)."""
    assert PAPER_31.frame() == sp.Matrix([[0, 0, 1], [-1, 0, 0], [0, -1, 0]])
    assert PAPER_31.stiffness((a, b, 1)) == (a, b)


def test_wrong_force_sign_is_refuted():
    """Negative control: flipping the force, g = -lam R gamma, leaves a residual (the torque changes sign)."""
    I = moments(None)
    Xj = CENTRE[1]
    change = list(PAPER_31.change(I, Xj))
    change[3:] = [-x for x in change[3:]]
    residuals = pushforward_residual(euler_poisson(I, PAPER_31.centre_of_mass(Xj)),
                                     static_system(*PAPER_31.stiffness(I)), change, scale=alpha)
    assert identity_check("analogy", ["flip"], "flipped force", residuals).status == "refuted"


def test_wrong_time_scale_is_refuted():
    """Negative control: k = R kappa / alpha needs s = alpha t; scale 1 leaves residuals (alpha != 1)."""
    I = moments(None)
    residuals = pushforward_residual(euler_poisson(I, PAPER_31.centre_of_mass(CENTRE[1])),
                                     static_system(*PAPER_31.stiffness(I)), PAPER_31.change(I, CENTRE[1]))
    assert identity_check("analogy", ["time"], "unit scale", residuals).status == "refuted"


def test_kovalevskaya_points_under_31():
    """I = (a, b, 1), centre on axis 2: I2 = I3 = 2 I1 gives (1/2, 1); I2 = I1 = 2 I3 gives (2, 2)."""
    assert kovalevskaya_points_31() == [(sp.Rational(1, 2), 1), (2, 2)]


def test_kovalevskaya_map_stiffness():
    """(1.6)'s top I = (2 I3, 2 I3, I3), X on axis 1, d1 = axis 2: a = I3/(2 I3) = 1/2, b = 2 I3/(2 I3) = 1."""
    assert KOVALEVSKAYA_MAP.stiffness((2 * I3, 2 * I3, I3)) == (sp.Rational(1, 2), 1)


def test_rows():
    """Pinned.  (3.3d): kappa1 = -alpha k3, kappa2 = alpha k1, X1 gamma1 = -2 alpha^2 I3 g3, X1 gamma2 = 2 alpha^2 I3 g1,
    so (kappa1^2 - kappa2^2 + X1 gamma1 / I3)^2 + ... = alpha^4 [(k3^2 - k1^2 - 2 g3)^2 + (2 k1 k3 - 2 g1)^2].
    (3.3a): 1/2 I kappa.kappa - X1 gamma1 = alpha^2 (2 I3) (H) = I3 alpha^2 (k1^2 + k2^2/2 + k3^2 + 2 g3)."""
    rows = {r.number: r for r in audit_rows()}
    assert [rows[n].status for n in ("3.1", "3.2", "3.2'")] == ["agrees"] * 3
    assert all(rows[f"3.3{x}"].status == "equivalent-up-to" for x in "abcd")
    assert "(alpha**4)" in rows["3.3d"].difference
    assert "(I3*alpha**2)" in rows["3.3a"].difference


def test_bad_axes():
    with pytest.raises(InputError, match="two different body axes"):
        Analogy(1, 1)
    with pytest.raises(InputError, match="orientation signs"):
        Analogy(0, 1, d3_sign=2)


@pytest.mark.parametrize("irrational", [False, True])  # the flint route, and sympy's Poly route (sqrt(2))
def test_rescaling_is_the_ratio_of_proportional_polynomials(irrational):
    """``rescaling(p, q)`` is the constant r with p = r q (independent of the state), and None when p and q
    are not proportional, on both routes."""
    from kovrod.models.analogy import rescaling
    from kovrod.core.symbols import g1, k1, k2

    x = sp.Symbol("x")
    r = sp.sqrt(2) if irrational else 3 / x
    q = k1**2 + x * g1 - 2 * k2
    found = rescaling(sp.expand(r * q), q)
    assert sp.simplify(found - r) == 0 and not found.has(k1, k2, g1)
    assert rescaling(sp.expand(r * q + k2), q) is None


def test_change_and_inverse_are_the_frame_products():
    """The signed-permutation form of the maps gives the trees of the products with the frame R."""
    from kovrod.models.analogy import GAMMA, KAPPA, alpha, analogies
    from kovrod.core.symbols import G, I1, I2, I3, K, X2

    for analogy in analogies():
        R = analogy.frame()
        scale = analogy.force_scale((I1, I2, I3), X2, alpha)
        change = tuple(R * sp.Matrix(KAPPA) / alpha) + tuple(scale * R * sp.Matrix(GAMMA))
        inverse = list(alpha * R.T * sp.Matrix(K)) + list(R.T * sp.Matrix(G) / scale)
        assert [sp.srepr(e) for e in analogy.change((I1, I2, I3), X2, alpha)] == [sp.srepr(e) for e in change]
        assert [sp.srepr(e) for e in analogy.inverse((I1, I2, I3), X2, alpha).values()] == [sp.srepr(e) for e in inverse]
