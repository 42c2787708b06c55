"""Pre-curved and pre-twisted rods (issue 24): the model, against derivations written here in plain sympy."""

import itertools

import pytest
import sympy as sp

from kovrod.core.errors import InputError
from kovrod.core.symbols import G, K, K0, STATE, a, b, g1, g2, g3, k01, k02, k03, k1, k2, k3
from kovrod.models.analogy import PAPER_31, alpha, analogies
from kovrod.models.gyrostat import ROTOR, gyrostat, gyrostat_check, rotor_momentum
from kovrod.models.kirchhoff import STRAIGHT, intrinsic_curvature, static_system, swap_check, swapped_intrinsic
from kovrod.models.poisson import (casimir_checks, casimirs, hamiltonian, hamiltonian_check, jacobi_check,
                                   poisson_matrix)
from kovrod.models.rigid import CENTRE, GAMMA, KAPPA, MOMENTS, euler_poisson
from kovrod.models.static import PLANES, WEIGHTS, StaticRod, persistence

ELASTICA, SWAPPED = PLANES
POINT = (sp.Rational(1, 3), sp.Integer(2))
K0_POINT = (sp.Rational(1, 2), sp.Integer(-3), sp.Integer(2))


def independent_field(a_value, b_value, k0):
    """The body-frame balance laws written out here: K k' = -k x m - e3 x g, g' = -k x g, m = K (k - k0)."""
    k, g = sp.Matrix(K), sp.Matrix(G)
    stiffness = sp.diag(1, a_value, b_value)
    m = stiffness * (k - sp.Matrix(k0))
    dk = stiffness.inv() * (-k.cross(m) - sp.Matrix([0, 0, 1]).cross(g))
    dg = -k.cross(g)
    return list(dk) + list(dg)


def same(x, y):
    return sp.cancel(sp.together(x - y)) == 0


@pytest.mark.parametrize("stiffness, k0", [((a, b), K0), (POINT, K0_POINT), (POINT, K0), ((a, b), (1, 0, 0)),
                                           ((sp.Rational(1, 2), 1), (0, 0, sp.Rational(-1, 4)))])
def test_system_against_an_independent_derivation(stiffness, k0):
    system = static_system(*stiffness, intrinsic=k0)
    assert system.variables == STATE
    assert all(same(f, e) for f, e in zip(system.rhs, independent_field(*stiffness, k0)))


def test_a_wrong_intrinsic_term_is_seen():
    # the same comparison fails when k0 enters with the wrong sign: the test above can fail
    system = static_system(a, b, K0)
    assert not all(same(f, e) for f, e in zip(system.rhs, independent_field(a, b, [-x for x in K0])))


def test_straight_is_todays_rod():
    for stiffness in ((a, b), POINT, (1, 1)):
        assert static_system(*stiffness, intrinsic=(0, 0, 0)) is static_system(*stiffness)
        assert static_system(*stiffness).name == "static Kirchhoff rod"
        assert hamiltonian(*stiffness, (0, 0, 0)) == hamiltonian(*stiffness)
        assert casimirs(*stiffness, STRAIGHT) == casimirs(*stiffness)
        assert poisson_matrix(*stiffness, (0, 0, 0)) is poisson_matrix(*stiffness)
    rod, zero = StaticRod("1/2", 1), StaticRod("1/2", 1, intrinsic=("0", 0, sp.Integer(0)))
    assert rod == zero and hash(rod) == hash(zero) == hash((rod.a, rod.b)) and repr(zero) == "StaticRod(a=1/2, b=1)"
    assert zero.straight and zero.weights == WEIGHTS and zero.planes == PLANES and zero.leading is zero
    assert zero.system is rod.system and zero.parameters == () and zero.exact_point
    assert StaticRod() .parameters == (a, b) and StaticRod(1, 1, K0) != StaticRod(1, 1)


def test_hamiltonian_is_the_straight_one_shifted_by_k0_dot_m():
    # H(m, g) = 1/2 m.B^-1 m + k0.m + g3 with m = B (k - k0); in (k, g): 1/2 k.B k - 1/2 k0.B k0 + g3
    stiffness = sp.diag(1, a, b)
    m = stiffness * (sp.Matrix(K) - sp.Matrix(K0))
    shifted = (m.T * stiffness.inv() * m)[0] / 2 + sp.Matrix(K0).dot(m) + g3
    assert sp.expand(hamiltonian(a, b, K0) - shifted) == 0
    assert sp.expand(hamiltonian(a, b, K0) - (sp.Matrix(K).T * stiffness * sp.Matrix(K))[0] / 2
                     + (sp.Matrix(K0).T * stiffness * sp.Matrix(K0))[0] / 2 - g3) == 0
    assert casimirs(a, b, K0)["m.g"] == sp.expand(m.dot(sp.Matrix(G)))


def test_poisson_matrix_against_the_e3_brackets():
    # {m_i, m_j} = -eps_ijl m_l, {m_i, g_j} = -eps_ijl g_l, {g_i, g_j} = 0, and k = B^-1 m + k0
    diagonal = (1, a, b)
    m = [B * (x - x0) for B, x, x0 in zip(diagonal, K, K0)]
    expected = sp.zeros(6, 6)
    for i, j in itertools.product(range(3), repeat=2):
        expected[i, j] = -sum(sp.LeviCivita(i, j, l) * m[l] for l in range(3)) / (diagonal[i] * diagonal[j])
        expected[i, 3 + j] = -sum(sp.LeviCivita(i, j, l) * G[l] for l in range(3)) / diagonal[i]
        expected[3 + j, i] = -expected[i, 3 + j]
    assert (poisson_matrix(a, b, K0) - expected).applyfunc(sp.cancel) == sp.zeros(6, 6)


@pytest.mark.parametrize("stiffness, k0", [((None, None), K0), (POINT, K0_POINT), (("1/2", 1), (1, 0, 0))])
def test_structure_checks_are_proved(stiffness, k0):
    checks = [hamiltonian_check(*stiffness, k0), *casimir_checks(*stiffness, k0), jacobi_check(*stiffness, k0),
              swap_check(*stiffness, k0)]
    assert [c.status for c in checks] == ["proved"] * 5
    assert all(c.numeric is not None and c.numeric.agrees for c in checks)  # the mpmath witness
    system = static_system(*stiffness, k0)
    rod = StaticRod(*stiffness, intrinsic=k0)
    assert system.lie(rod.hamiltonian) == 0 and all(system.lie(c) == 0 for c in rod.casimirs.values())


def test_wrong_hamiltonian_is_refuted():
    # negative control: the elastic energy plus the potential, W + g3, is not the Hamiltonian
    stiffness = sp.diag(1, a, b)
    strain = sp.Matrix(K) - sp.Matrix(K0)
    wrong = sp.expand((strain.T * stiffness * strain)[0] / 2 + g3)
    assert hamiltonian_check(None, None, K0, energy=wrong).status == "refuted"
    assert hamiltonian_check("1/3", 2, K0_POINT, energy=wrong.xreplace({a: POINT[0], b: POINT[1]}
                                                                        | dict(zip(K0, K0_POINT)))).status == "refuted"


@pytest.mark.parametrize("k0, kept", [((1, 0, 0), (ELASTICA,)), ((0, "2/3", 0), (SWAPPED,)), ((0, 0, 1), ()),
                                      ((1, 1, 0), ()), ((k01, 0, 0), (ELASTICA,)), ((0, k02, 0), (SWAPPED,)),
                                      ((0, 0, k03), ()), (K0, ())])
def test_planes_that_persist(k0, kept):
    for stiffness in (("1/3", "1/4"), (None, None)):
        rod = StaticRod(*stiffness, intrinsic=k0)
        assert rod.planes == kept
        assert [p.invariance(rod.system).status for p in PLANES] == ["proved" if p in kept else "refuted" for p in PLANES]


def test_persistence_conditions():
    assert persistence(ELASTICA) == (k02, k03) and persistence(SWAPPED) == (k01, k03)
    # along d1 the elastica's in-plane flow is the straight rod's (the pendulum); its normal variations see k01
    curved, straight = static_system(a, b, (k01, 0, 0)), static_system(a, b)
    on = {k2: 0, k3: 0, g1: 0}
    assert all(curved.field[x].xreplace(on) == straight.field[x].xreplace(on) for x in (k1, g2, g3))
    assert curved.jacobian().xreplace(on) != straight.jacobian().xreplace(on)


def test_pre_curved_rod_is_not_weighted_homogeneous():
    rod = StaticRod("1/2", 1, intrinsic=(1, 0, "1/3"))
    assert rod.weights is None and rod.leading == StaticRod("1/2", 1)
    lam = sp.Symbol("lam", positive=True)
    scaled = {x: lam**w * x for x, w in zip(STATE, WEIGHTS)}
    for x, w, f, top in zip(STATE, WEIGHTS, rod.system.rhs, rod.leading.system.rhs):
        expanded = sp.expand(f.xreplace(scaled))
        assert sp.expand(expanded.coeff(lam, w + 1)) == top  # the top-weight part is the straight rod
        assert sp.expand(expanded - lam**(w + 1) * top - lam**w * (f - top)) == 0  # two weights, nothing else
        assert (f == top) == (x in (g1, g2, g3))  # the k0 terms, one weight lower, sit in every rate of k


def test_model_follows_k0():
    rod = StaticRod(a, b, intrinsic=K0)
    assert rod.parameters == (a, b, k01, k02, k03) and not rod.exact_point
    assert StaticRod(1, 1, (1, 0, 0)).exact_point and StaticRod(1, 1, (k01, 0, 0)).parameters == (k01,)
    assert rod.system is static_system(a, b, K0) and rod.hamiltonian == hamiltonian(a, b, K0)
    assert rod.poisson_matrix == poisson_matrix(a, b, K0) and rod.casimirs == casimirs(a, b, K0)
    assert repr(StaticRod("1/2", 1, (1, 0, "-1/3"))) == "StaticRod(a=1/2, b=1, intrinsic=(1, 0, -1/3))"
    assert StaticRod(1, 1, (sp.Symbol("k01"), 0, 0)).intrinsic[0] is k01  # plain symbols by name
    assert hash(StaticRod(1, 1, (1, 0, 0))) == hash(StaticRod("1", "1", ("1", 0, 0)))
    folded = StaticRod(2, 3, (1, 2, 3)).folded()
    assert folded == StaticRod("1/2", "3/2", swapped_intrinsic((1, 2, 3))) == StaticRod("1/2", "3/2", (2, -1, 3))


@pytest.mark.parametrize("a_value, b_value, k0", [
    (1, 1, ("x", 0, 0)), (1, 1, ("1/2", "k1", 0)), (1, 1, (1, 0)), (1, 1, (1, 0, 0, 0)), (1, 1, "1,0,0"),
    (1, 1, (0.5, 0, 0)), (1, 1, (k1, 0, 0)), (1, 1, 3), (0, 1, (1, 0, 0)), (-1, 1, None), (1, "-2", (0, 0, 1)),
    (1, 1, ("1/0", 0, 0)),
])
def test_invalid_input_is_one_input_error(a_value, b_value, k0):
    with pytest.raises(InputError):
        StaticRod(a_value, b_value, intrinsic=k0)
    with pytest.raises(InputError):
        static_system(a_value, b_value, k0)


def test_intrinsic_curvature_parses_once():
    assert intrinsic_curvature(None) == STRAIGHT
    assert intrinsic_curvature(["1/2", "-0.25", 3]) == (sp.Rational(1, 2), sp.Rational(-1, 4), 3)
    assert intrinsic_curvature((None, None, None)) == K0


def test_gyrostat_rotor_is_minus_inertia_times_intrinsic_twist():
    # l = -alpha I R^T k0 for every one of the 24 maps (R: rows d1, d2, d3 in body components)
    for analogy in analogies():
        R = analogy.frame()
        expected = -alpha * sp.diag(*MOMENTS) * R.T * sp.Matrix(K0)
        assert sp.Matrix(rotor_momentum(analogy)) == expected.applyfunc(sp.factor)
    assert gyrostat_check(PAPER_31).status == "proved"
    assert gyrostat_check(PAPER_31, (1, 2, 3), K0_POINT, 1).status == "proved"


def test_gyrostat_is_derived():
    free, top = gyrostat(None, None, (0, 0, 0)), euler_poisson()
    assert (free.variables, free.rhs, free.parameters) == (top.variables, top.rhs, top.parameters)
    ell = sp.Matrix(ROTOR)
    kappa, gamma, inertia = sp.Matrix(KAPPA), sp.Matrix(GAMMA), sp.diag(*MOMENTS)
    dkappa = inertia.inv() * (-kappa.cross(inertia * kappa + ell) + sp.Matrix(CENTRE).cross(gamma))
    expected = list(dkappa) + list(-kappa.cross(gamma))
    assert all(same(f, e) for f, e in zip(gyrostat().rhs, expected))


def test_gyrostat_with_the_wrong_rotor_is_refuted():
    from kovrod.core.checks import identity_check
    from kovrod.core.system import pushforward_residual

    I = (1, 2, 3)
    Xj = CENTRE[PAPER_31.centre]
    wrong = tuple(-x for x in rotor_momentum(PAPER_31, I, K0_POINT, 1))
    residuals = pushforward_residual(gyrostat(I, PAPER_31.centre_of_mass(Xj), wrong),
                                     static_system(*PAPER_31.stiffness(I), K0_POINT),
                                     PAPER_31.change(I, Xj, 1), scale=1)
    assert identity_check("analogy", ["gyrostat"], "wrong rotor", residuals, role="negative control").status == "refuted"


def test_inclined_elastica_persists_for_the_isotropic_rod():
    from kovrod.models.static import inclined_elastica, linear_invariance_check

    for k0, isotropic, other in [((1, 2, 0), "proved", "refuted"), ((k01, k02, 0), "proved", "refuted"),
                                 ((1, 0, 0), "proved", "proved"), ((0, 1, 0), "proved", "proved"),
                                 ((1, 1, 1), "refuted", "refuted"), ((1, 0, "1/2"), "refuted", "refuted")]:
        forms = inclined_elastica(k0)  # k03 is not read: the plane of (k01, k02, 0)
        assert linear_invariance_check(static_system(1, b, k0), forms, "inclined").status == isotropic
        assert linear_invariance_check(static_system("1/2", b, k0), forms, "inclined").status == other
    assert linear_invariance_check(static_system(), (k2, k3, g1), "elastica").status == "proved"
    assert linear_invariance_check(static_system(), (k1, k2, g1), "wrong").status == "refuted"


@pytest.mark.parametrize("call", [
    lambda rod: __import__("kovrod.analysis.twistless", fromlist=["x"]).branch_conditions(rod),
    lambda rod: __import__("kovrod.analysis.twistless", fromlist=["x"]).duffing_coefficients(rod, "binormal"),
    lambda rod: __import__("kovrod.analysis.nonintegrability", fromlist=["x"]).obstruction(rod),
    lambda rod: __import__("kovrod.analysis.search", fromlist=["x"]).point(rod),
    lambda rod: __import__("kovrod.analysis.painleve", fromlist=["x"]).balances(rod),
    lambda rod: __import__("kovrod.analysis.waves", fromlist=["x"]).effective_ratios(rod),
])
def test_the_analyses_of_the_straight_rod_refuse_a_curved_one(call):
    """An analysis derived for k0 = 0 gives one InputError for a pre-curved rod, never the straight rod's answer."""
    with pytest.raises(InputError, match="derived for straight rods"):
        call(StaticRod("1/2", 1, intrinsic=(1, 0, 0)))
    call(StaticRod("1/2", 1))  # the straight rod is answered


def test_intrinsic_components_are_held_to_the_parser_bounds():
    for component in (sp.Pow(K0[0], 10**6), sp.exp(K0[0])):
        with pytest.raises(InputError):
            StaticRod("1/2", 1, intrinsic=(component, 0, 0))
