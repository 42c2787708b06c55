"""The Euler–Poisson equations (1.1) and their integrals (1.2)-(1.6)."""

import pytest
import sympy as sp

from kovrod.analysis.integrals import conservation_check
from kovrod.core.errors import InputError
from kovrod.models.rigid import (I1, I2, I3, X1, X2, X3, euler_poisson, gamma1, gamma2, gamma3, integrals, kappa1,
                                 kappa2, kappa3, kinetic_integrals, kovalevskaya_integral, linear_integrals, moments)
from kovrod.paper.routes.rigid import audit_rows


def test_field_by_hand():
    """Components of I kappa' = I kappa x kappa + X x gamma and gamma' = gamma x kappa.

    By hand, (I kappa x kappa)_1 = (I2 - I3) kappa2 kappa3 and (X x gamma)_1 = X2 gamma3 - X3 gamma2,
    so I1 kappa1' = (I2 - I3) kappa2 kappa3 + X2 gamma3 - X3 gamma2; (gamma x kappa)_1 = gamma2 kappa3 - gamma3 kappa2.
    """
    field = euler_poisson().field
    assert sp.expand(field[kappa1] * I1 - ((I2 - I3) * kappa2 * kappa3 + X2 * gamma3 - X3 * gamma2)) == 0
    assert sp.expand(field[gamma1] - (gamma2 * kappa3 - gamma3 * kappa2)) == 0


@pytest.mark.parametrize("name", ["C1", "C2", "C3"])
def test_three_integrals_conserved(name):
    """|gamma|^2, the energy 1/2 I kappa.kappa - X.gamma and L.gamma are conserved for every I, X."""
    assert conservation_check(name, integrals()[name], euler_poisson()).status == "proved"


def test_printed_energy_is_not_conserved():
    """Negative control: with the printed + X.gamma, dC2/dt = 2 X.(gamma x kappa) (by hand), not zero."""
    I = sp.diag(I1, I2, I3)
    k, g, x = sp.Matrix([kappa1, kappa2, kappa3]), sp.Matrix([gamma1, gamma2, gamma3]), sp.Matrix([X1, X2, X3])
    printed = (I * k).dot(k) / 2 + x.dot(g)
    system = euler_poisson()
    assert sp.expand(system.lie(printed) - 2 * x.dot(g.cross(k))) == 0
    assert conservation_check("C2 printed", printed, system).status == "refuted"


def test_lagrange_linear_integral_and_negative_control():
    """I1 = I2, X on axis 3: I3 kappa3' = (I1 - I2) kappa1 kappa2 = 0, so kappa3; with I1 != I2, none."""
    assert linear_integrals((I1, I1, I3), (0, 0, X3)) == [kappa3]
    assert linear_integrals((1, 2, 3), (0, 0, 1)) == []


def test_spherical_top_linear_integral():
    """I1 = I2 = I3 = I: I kappa' = X x gamma, so (kappa.X)' = (X x gamma).X / I = 0 (1.3)."""
    (only,) = linear_integrals((I1, I1, I1), None)
    assert sp.expand(only - (X1 * kappa1 + X2 * kappa2 + X3 * kappa3)) == 0


def test_free_top_quadratics_contain_printed():
    """X = 0: both I kappa.kappa and |I kappa|^2 are conserved (Euler), so the space of conserved quadratics in
    kappa is 2-dimensional and contains the printed (1.4) |I kappa|^2 and the energy; kappa1^2 alone is not in it."""
    from kovrod.models.rigid import _in_span

    basis = kinetic_integrals()
    assert len(basis) == 2
    energy = I1 * kappa1**2 + I2 * kappa2**2 + I3 * kappa3**2
    casimir = I1**2 * kappa1**2 + I2**2 * kappa2**2 + I3**2 * kappa3**2
    assert _in_span(energy, basis) and _in_span(casimir, basis) and not _in_span(kappa1**2, basis)


def test_kovalevskaya_ansatz():
    """With I = (2 I3, 2 I3, I3), X = (X1, 0, 0), conservation of the ansatz forces u = v = X1/I3.

    At kappa = 0 the integral is (X1/I3)^2 (gamma1^2 + gamma2^2), which shows the coefficient.
    """
    k4 = kovalevskaya_integral()
    assert sp.expand(k4.xreplace({kappa1: 0, kappa2: 0}) - X1**2 * (gamma1**2 + gamma2**2) / I3**2) == 0
    system = euler_poisson((2 * I3, 2 * I3, I3), (X1, 0, 0))
    assert conservation_check("K", k4, system).status == "proved"
    off = euler_poisson((3 * I3, 2 * I3, I3), (X1, 0, 0))
    assert conservation_check("K off", k4, off).status == "refuted"


def test_rows():
    """Pinned: (1.1a) agrees with W = +gamma; (1.2b) differs by the sign of X.gamma (printed - derived = 2 X.gamma);
    (1.6) holds as printed only for I3 = 1 (the derived coefficient is X1/I3)."""
    rows = {r.number: r for r in audit_rows()}
    assert rows["1.1a"].status == "agrees" and rows["1.1b"].status == "agrees"
    assert rows["1.2a"].status == "agrees" and rows["1.2c"].status == "agrees"
    assert rows["1.2b"].status == "differs"
    assert "2*(X1*gamma1 + X2*gamma2 + X3*gamma3)" in rows["1.2b"].difference
    assert [rows[n].status for n in ("1.3", "1.4", "1.5")] == ["agrees"] * 3
    assert rows["1.6"].status == "equivalent-up-to"


def test_bad_input():
    with pytest.raises(InputError, match="must be positive"):
        moments((1, 0, 1))
    with pytest.raises(InputError, match="three principal moments"):
        moments((1, 2))
    with pytest.raises(TypeError, match="not exact"):
        euler_poisson((1.5, 1, 1), (0, 0, 1))


@pytest.mark.parametrize("I, X", [(None, None), ((I1, I1, I3), (0, 0, X3)), (("1/2", 3, 2), (1, "2/3", 0))])
def test_rates_solved_on_flint_are_linsolves(I, X):
    """The Euler-Poisson rates from the diagonal flint solve equal sympy's linsolve, in canonical form."""
    from kovrod.models.rigid import balance_equations
    from kovrod.core.system import diagonal_solution
    from kovrod.core.symbols import dgamma1, dgamma2, dgamma3, dkappa1, dkappa2, dkappa3
    from kovrod.core.system import canonical

    rates = (dkappa1, dkappa2, dkappa3, dgamma1, dgamma2, dgamma3)
    equations = balance_equations(I, X)
    (solution,) = sp.linsolve(list(equations), list(rates))
    assert [sp.srepr(e) for e in diagonal_solution(equations, rates)] == [sp.srepr(canonical(e)) for e in solution]
    assert diagonal_solution([dkappa1 + dkappa2, dkappa2], rates[:2]) is None  # not one rate per law


def _kovalevskaya_equations():
    from kovrod.models.rigid import _coefficient_equations

    u, v = sp.symbols("u v")
    ansatz = (kappa1**2 - kappa2**2 + u * gamma1) ** 2 + (2 * kappa1 * kappa2 + v * gamma2) ** 2
    return ansatz, _coefficient_equations(ansatz, euler_poisson((2 * I3, 2 * I3, I3), (X1, 0, 0))), [u, v]


def _on_flint(equations, unknowns):
    """The equations as flint polynomials and the context's symbols, as :func:`kovrod.models.rigid._determined` takes them."""
    from kovrod.core.poly import fraction, fraction_in

    symbols = fraction(sp.Add(*equations, *unknowns, evaluate=False))[2]
    return [fraction_in(e, symbols)[0] for e in equations], symbols


def test_kovalevskaya_ansatz_solved_as_sympy_solves_it():
    """The linear subsystem solved on flint gives sympy's ``solve`` solutions, the same trees, and the
    same integral."""
    from kovrod.models.rigid import _determined

    ansatz, equations, unknowns = _kovalevskaya_equations()
    expected = sp.solve(equations, unknowns, dict=True, check=False, simplify=False)
    assert sp.srepr(_determined(*_on_flint(equations, unknowns), unknowns)) == sp.srepr(expected)
    assert sp.srepr(kovalevskaya_integral()) == sp.srepr(sp.expand(ansatz.xreplace(expected[0])))


def test_determined_refuses_an_undetermined_or_inconsistent_system():
    """No unique linear solution: None (sympy decides); a linear solution that fails a quadratic: []."""
    from kovrod.models.rigid import _determined

    ansatz, equations, (u, v) = _kovalevskaya_equations()
    linear = [e for e in equations if sp.Poly(e, u, v).total_degree() <= 1]
    assert _determined(*_on_flint(linear[:1], [u, v]), [u, v]) is None
    assert _determined(*_on_flint(linear + [u**2 - v], [u, v]), [u, v]) == []
    assert sp.solve(linear + [u**2 - v], [u, v], dict=True) == []


@pytest.mark.parametrize("number", ["1.3", "1.4", "1.5"])
def test_in_span_on_flint_matches_linsolve(number):
    """The span test on flint agrees with sympy's linsolve on the printed integrals and on a function outside."""
    from kovrod.paper.claims import CLAIMS
    from kovrod.models.rigid import BODY_STATE, _in_span

    basis = {"1.3": linear_integrals((I1, I1, I1), None), "1.4": kinetic_integrals(),
             "1.5": linear_integrals((I1, I1, I3), (0, 0, X3))}[number]
    for expr in (sp.expand(CLAIMS[number].expr), kappa1 * gamma2 + X1):
        lambdas = sp.symbols(f"lam1:{len(basis) + 1}")
        residual = sp.expand(expr - sum(l * b for l, b in zip(lambdas, basis)))
        expected = residual == 0 or bool(sp.linsolve(sp.Poly(residual, *BODY_STATE).coeffs(), lambdas))
        assert _in_span(expr, basis) == expected


@pytest.mark.parametrize("family, I, X", [
    ("linear", (I1, I1, I1), None), ("linear", (I1, I1, I3), (0, 0, X3)), ("linear", None, None),
    ("linear", (2, 2, 1), (1, 0, 0)), ("linear", (I1, I1, I3), None), ("kinetic", None, (0, 0, 0)),
    ("kinetic", (I1, I1, I3), (0, 0, 0)), ("kinetic", (2, 3, 5), (0, 0, 0)), ("kinetic", (I1, I1, I1), (0, 0, 0)),
])
def test_primitive_basis_on_flint_is_linsolves(family, I, X):
    """The flint null space, cleared and signed, gives the very trees of linsolve's basis made primitive."""
    from kovrod.models.rigid import _kinetic_quadratic_family, _linear_family, _primitive, _primitive_basis, integral_basis

    template, unknowns = {"linear": _linear_family, "kinetic": _kinetic_quadratic_family}[family]()
    system = euler_poisson(I, X)
    expected = [_primitive(e) for e in integral_basis(template, unknowns, system)]
    assert sp.srepr(_primitive_basis(template, unknowns, system)) == sp.srepr(expected)


def test_irrational_moments_take_the_sympy_routes():
    """A moment sqrt(I1) is no rational function of plain symbols: the rates come from linsolve and the
    linear integrals from integral_basis (the flint routes decline).  Checked independently: the rates
    solve the balance laws, and the Lagrange top's kappa3 (equal moments sqrt(I1)) is its only linear
    integral, conserved along the flow."""
    from kovrod.models.rigid import balance_equations
    from kovrod.core.system import diagonal_solution
    from kovrod.core.symbols import dgamma1, dgamma2, dgamma3, dkappa1, dkappa2, dkappa3

    rates = (dkappa1, dkappa2, dkappa3, dgamma1, dgamma2, dgamma3)
    I, X = (sp.sqrt(I1), sp.sqrt(I1), 1), (0, 0, X3)
    assert diagonal_solution(balance_equations(I, X), rates) is None
    system = euler_poisson(I, X)
    assert system.lie_coefficient_polys(kappa3, []) is None
    values = dict(zip(rates, system.rhs))
    assert all(sp.simplify(e.xreplace(values)) == 0 for e in balance_equations(I, X))
    (integral,) = linear_integrals(I, X)
    assert sp.simplify(integral / kappa3).is_number
    assert conservation_check("kappa3", integral, system).status == "proved"


def test_real_expansion_on_flint_is_sympys():
    """The printed (1.6), a product of complex conjugates, expands on flint to sympy's expanded tree."""
    from kovrod.paper.claims import CLAIMS
    from kovrod.models.rigid import _expanded_real

    printed = CLAIMS["1.6"].expr
    assert sp.srepr(_expanded_real(printed)) == sp.srepr(sp.expand(printed))


def test_laurent_expansion_on_flint_is_sympys():
    """Kovalevskaya's integral (coefficients X1/I3) and other sums over monomial denominators expand on
    flint to sympy's expanded trees."""
    from kovrod.models.rigid import _expanded_laurent

    x, y = sp.symbols("x y")
    ratio = X1 / I3
    ansatz = (kappa1**2 - kappa2**2 + ratio * gamma1) ** 2 + (2 * kappa1 * kappa2 + ratio * gamma2) ** 2
    for expr in (ansatz, 3 * (x / 2 + y) ** 3 / (4 * x**2 * y), -(x - 1) ** 2 / (2 * x), 1 / (x + 1)):
        assert sp.srepr(_expanded_laurent(expr)) == sp.srepr(sp.expand(expr))
