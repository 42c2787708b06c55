"""The Lie–Poisson structure: bracket, Casimirs, Hamiltonian vector field."""

import pytest
import sympy as sp

from kovrod.core.checks import identity_check
from kovrod.models.kirchhoff import static_system
from kovrod.models.poisson import (bracket, casimir_checks, casimirs, hamiltonian, hamiltonian_check,
                            hamiltonian_system, jacobi_check, raw_bracket)
from kovrod.core.symbols import STATE, a, b, g1, g2, g3, k1, k2, k3
from kovrod.core.system import canonical


def test_structure_constants_of_e3():
    """With B = I: {m1, m2} = -m3, {m1, g2} = -g3, {g1, g2} = 0 (the sign convention of this module)."""
    assert bracket(k1, k2, 1, 1) == -k3
    assert bracket(k1, g2, 1, 1) == -g3
    assert bracket(g1, g2, 1, 1) == 0
    # With stiffnesses, k2 = m2 / a: {k1, k2} = -m3 / a = -b k3 / a.
    assert canonical(bracket(k1, k2) + b * k3 / a) == 0


def test_bracket_is_antisymmetric_on_polynomials():
    f, h = k1**2 * g2 + k3, g1 * g3 - k2 * k3
    assert sp.expand(bracket(f, h) + bracket(h, f)) == 0


def test_hamiltonian_field_equals_the_derived_system():
    assert hamiltonian_check().status == "proved"
    assert hamiltonian_system().parameters == (a, b)
    assert hamiltonian_check("1/2", 1).status == "proved"


def test_a_wrong_hamiltonian_is_refuted():
    """Negative control: adding g1 to H adds {x, g1} to the field, which the derived System lacks."""
    energy = hamiltonian() + g1
    derived = static_system()
    residuals = [raw_bracket(x, energy, a, b) - f for x, f in zip(STATE, derived.rhs)]
    assert identity_check("equivalent", ["H+g1"], "wrong H", residuals).status == "refuted"


def test_casimirs_and_jacobi():
    assert set(casimirs()) == {"|g|^2", "m.g"}
    assert casimirs()["m.g"] == g1 * k1 + a * g2 * k2 + b * g3 * k3
    assert all(c.status == "proved" for c in casimir_checks())
    assert jacobi_check().status == "proved"
    # H is not a Casimir: {H, k1} != 0.
    assert bracket(hamiltonian(), k1) != 0


def test_poisson_tensor_on_flint_is_the_sympy_tensor():
    """Entry for entry the tree sympy's matrix arithmetic gives, in canonical form (symbolic and at points;
    sqrt(a) takes poisson_matrix's sympy route)."""
    from kovrod.core.frame import vec
    from kovrod.models.kirchhoff import stiffness_matrix
    from kovrod.core.params import stiffness
    from kovrod.models.poisson import poisson_matrix

    for a_value, b_value in (stiffness(None, None), stiffness("1/2", 1), (a, 2 * a), (sp.sqrt(a), sp.Integer(2))):
        m, g = stiffness_matrix(a_value, b_value) * vec(STATE[:3]), vec(STATE[3:])
        inverse = sp.diag(1, 1 / a_value, 1 / b_value)
        zero, units = sp.zeros(3, 1), [sp.eye(3)[:, i] for i in range(3)]
        gradients = [(inverse * e, zero) for e in units] + [(zero, e) for e in units]

        def entry(i, j):
            (f_m, f_g), (h_m, h_g) = gradients[i], gradients[j]
            return canonical(-m.dot(f_m.cross(h_m)) - g.dot(f_m.cross(h_g) - h_m.cross(f_g)))

        tensor = poisson_matrix(a_value, b_value)
        assert all(sp.srepr(tensor[i, j]) == sp.srepr(entry(i, j)) for i in range(6) for j in range(6))


@pytest.mark.parametrize("a_value, b_value", [(None, None), ("1/2", 1), ("1/3", 2)])
def test_jacobi_residuals_use_sympys_derivative_trees(a_value, b_value):
    """The Jacobi check differentiates the tensor through system.gradient: sympy's diff trees exactly,
    so its witness evaluates what sympy's diff would have built."""
    from kovrod.core.params import stiffness
    from kovrod.models.poisson import poisson_matrix
    from kovrod.core.system import gradient

    tensor = poisson_matrix(*stiffness(a_value, b_value))
    for i in range(6):
        for j in range(6):
            assert [sp.srepr(d) for d in gradient(tensor[i, j], STATE)] == \
                [sp.srepr(sp.diff(tensor[i, j], x)) for x in STATE]
