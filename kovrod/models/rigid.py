"""The heavy rigid body about a fixed point: the Euler–Poisson equations (paper's (1.1)), derived.

Vector model, in the body frame of principal axes (moments ``I = (I1, I2, I3)``,
centre of mass at ``X``), with the weight ``mg = 1``:

* the angular momentum ``L = I kappa`` obeys ``dL/dt = X x W`` in space, where
  ``W`` is the weight; in body components (transport theorem,
  :func:`kovrod.core.frame.transport`): ``I kappa' + kappa x I kappa = X x W``;
* ``gamma`` is a unit vector fixed in space: ``gamma' + kappa x gamma = 0``.

The paper does not say which way the axis ``z1`` (whose body components are
``gamma``) points.  Here ``W = +gamma``: ``z1`` points along gravity.  That is
the only orientation under which the printed (1.1a) is the balance of angular
momentum, and with it (3.1) and (1.6) hold as printed; but then the energy is
``1/2 I kappa.kappa - X.gamma`` (the height of the centre of mass is
``-X.gamma``), not the printed (1.2b).  With ``z1`` pointing up the signs of
(1.1a), (1.6) and (3.1) flip instead.  No orientation makes all four printed
equations consistent: :func:`audit_rows` reports it.

>>> sys = euler_poisson((2, 2, 1), (1, 0, 0))
>>> sys.field[kappa3]
gamma2
>>> sys.lie(integrals((2, 2, 1), (1, 0, 0))["C2"])
0
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from functools import cache

import flint
import sympy as sp

from kovrod.core.frame import transport, vec
from kovrod.core.params import parameter
from kovrod.core.errors import InputError, InternalError
from kovrod.core.symbols import (CENTRE, GAMMA, KAPPA, MOMENTS, I1, I2, I3, X1, X2, X3, dgamma1, dgamma2,  # noqa: F401
                            dgamma3, dkappa1, dkappa2, dkappa3, gamma1, gamma2, gamma3, kappa1, kappa2, kappa3)
from kovrod.core.poly import (Fraction, Poly, affine_consistent, affine_solution, context, fraction, fraction_in,
                         expanded, grouped, nullspace, rational, reduced, to_sympy)
from kovrod.core.system import System, canonical_form, diagonal_solution

BODY_STATE = KAPPA + GAMMA

Spec = Sequence[object] | None


def components(value: Spec, symbols: tuple[sp.Symbol, sp.Symbol, sp.Symbol], what: str,
               positive: bool = False) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """Three body components, each read by :func:`kovrod.core.params.parameter` (``None`` for its symbol).

    ``what`` names them in the errors; ``positive`` refuses a number that is not positive.

    >>> components((2, "1/2", None), MOMENTS, "principal moments of inertia", positive=True)
    (2, 1/2, I3)
    """
    values = (None, None, None) if value is None else tuple(value)
    if len(values) != 3:
        raise InputError(f"expected three {what}, got {len(values)}")
    out = tuple(parameter(v, s.name, s) for v, s in zip(values, symbols))  # type: ignore[arg-type]
    for symbol, number in zip(symbols, out):
        if positive and number.is_number and number <= 0:
            raise InputError(f"the moment of inertia {symbol.name} must be positive, got {number}")
    return out  # type: ignore[return-value]


def moments(I: Spec = None) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The principal moments ``(I1, I2, I3)``: exact positive numbers, expressions, or symbols (None).

    >>> moments((2, "1/2", None))
    (2, 1/2, I3)
    """
    return components(I, MOMENTS, "principal moments of inertia", positive=True)


def centre(X: Spec = None) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The centre of mass ``(X1, X2, X3)`` in the body frame (exact numbers, expressions or symbols).

    >>> centre((0, 1, 0))
    (0, 1, 0)
    """
    return components(X, CENTRE, "coordinates of the centre of mass")


def balance_equations(I: Spec = None, X: Spec = None) -> tuple[sp.Expr, ...]:
    """The projected balance laws as residuals in ``kappa, gamma`` and their rates ``dkappa, dgamma``.

    Rows 1-3: ``I dkappa + kappa x I kappa - X x gamma`` (the weight is ``+gamma``);
    rows 4-6: ``dgamma + kappa x gamma``.
    """
    return _balance_equations(moments(I), centre(X))


def _principal(I: Sequence[sp.Expr], components: Sequence[sp.Expr]) -> sp.Matrix:
    """``diag(I) v`` for the body components ``v`` (principal axes: the inertia is diagonal).

    >>> _principal((1, 2, 3), KAPPA).T
    Matrix([[kappa1, 2*kappa2, 3*kappa3]])
    """
    return vec([i * v for i, v in zip(I, components)])


@cache
def _balance_equations(I: tuple[sp.Expr, ...], X: tuple[sp.Expr, ...]) -> tuple[sp.Expr, ...]:
    k, g, x = vec(KAPPA), vec(GAMMA), vec(X)
    momentum = transport(_principal(I, KAPPA), _principal(I, (dkappa1, dkappa2, dkappa3)), k) - x.cross(g)
    fixed = transport(g, vec((dgamma1, dgamma2, dgamma3)), k)
    return tuple(expanded(e) for e in list(momentum) + list(fixed))


@cache
def _euler_poisson(I: tuple[sp.Expr, ...], X: tuple[sp.Expr, ...]) -> System:
    equations = balance_equations(I, X)
    rates = (dkappa1, dkappa2, dkappa3, dgamma1, dgamma2, dgamma3)
    rhs = diagonal_solution(equations, rates)
    if rhs is None:
        (solution,) = sp.linsolve(list(equations), list(rates))
        rhs = tuple(canonical_form(x) for x in solution)
    free = set().union(*(e.free_symbols for e in I + X))
    parameters = tuple(p for p in MOMENTS + CENTRE if p in free)
    parameters += tuple(sorted(free - set(parameters), key=str))
    return System(BODY_STATE, rhs, parameters, name="Euler-Poisson heavy top", independent=sp.Symbol("t", real=True))


def euler_poisson(I: Spec = None, X: Spec = None) -> System:
    """The Euler–Poisson System in ``(kappa, gamma)`` (paper's (1.1)), derived from the balance laws.

    ``I`` and ``X`` are triples (exact numbers or sympy expressions); ``None``
    keeps all three symbolic.  The independent variable is the time ``t``.

    >>> euler_poisson((1, 1, 1), (0, 0, 1)).field[kappa1]
    -gamma2
    """
    return _euler_poisson(moments(I), centre(X))


def integrals(I: Spec = None, X: Spec = None) -> dict[str, sp.Expr]:
    """The three integrals of every heavy top, built from their physical meaning.

    ``C1 = |gamma|^2`` (a vector fixed in space has constant length);
    ``C2`` the energy: kinetic ``1/2 kappa.I kappa`` plus potential, the height
    of the centre of mass, ``-X.gamma`` (``gamma`` points down);
    ``C3 = L.gamma``, the vertical component of the angular momentum.

    >>> integrals((1, 1, 1), (0, 0, 1))["C2"]
    -gamma3 + kappa1**2/2 + kappa2**2/2 + kappa3**2/2
    """
    momentum = _principal(moments(I), KAPPA)
    k, g, x = vec(KAPPA), vec(GAMMA), vec(centre(X))
    return {
        "C1": expanded(g.dot(g)),
        "C2": expanded(momentum.dot(k) / 2 - x.dot(g)),
        "C3": expanded(momentum.dot(g)),
    }


def integral_basis(template: sp.Expr, unknowns: Sequence[sp.Symbol], system: System) -> list[sp.Expr]:
    """A basis of the conserved members of a linear family ``template`` (linear in ``unknowns``).

    Every coefficient of the Lie derivative must vanish; the linear system in
    the unknowns is solved exactly and each free unknown gives one basis element.

    >>> basis = integral_basis(sum(c * k for c, k in zip(sp.symbols("c1:4"), KAPPA)), sp.symbols("c1:4"),
    ...                        euler_poisson((I1, I1, I3), (0, 0, X3)))
    >>> basis
    [kappa3]
    """
    unknowns = list(unknowns)
    equations = _coefficient_equations(template, system)
    solutions = sp.linsolve(equations, unknowns) if equations else sp.FiniteSet(tuple(unknowns))
    if not solutions:
        return []
    (solution,) = solutions
    general = sp.expand(template.xreplace(dict(zip(unknowns, solution))))
    free = [u for u in unknowns if general.has(u)]
    return [general.coeff(u) for u in free]  # linear in the unknowns: the coefficient of u is d general / du


def _coefficient_equations(function: sp.Expr, system: System) -> list[sp.Expr]:
    """The coefficients of ``d function / dt`` as a polynomial in the state (all must vanish).

    The derivative is formed on flint (:meth:`kovrod.core.system.System.lie_coefficients`); its
    denominator (monomials in the moments, which are positive) is cleared, so each equation is a
    polynomial in the parameters and the unknowns of ``function``.
    """
    unknowns = function.free_symbols - set(system.variables) - set(system.parameters)
    return system.lie_coefficients(function, sorted(unknowns, key=str))


def _linear_family() -> tuple[sp.Expr, tuple[sp.Symbol, ...]]:
    cs = sp.symbols("c1:7")
    return sum(c * x for c, x in zip(cs, BODY_STATE)), cs


def _kinetic_quadratic_family() -> tuple[sp.Expr, tuple[sp.Symbol, ...]]:
    monomials = [KAPPA[i] * KAPPA[j] for i in range(3) for j in range(i, 3)]
    cs = sp.symbols(f"c1:{len(monomials) + 1}")
    return sum(c * m for c, m in zip(cs, monomials)), cs


def linear_integrals(I: Spec = None, X: Spec = None) -> list[sp.Expr]:
    """The conserved linear functions of ``(kappa, gamma)`` (a basis).

    >>> linear_integrals((1, 1, 1), None)
    [X1*kappa1 + X2*kappa2 + X3*kappa3]
    """
    return _primitive_basis(*_linear_family(), euler_poisson(I, X))


def kinetic_integrals(I: Spec = None) -> list[sp.Expr]:
    """The conserved homogeneous quadratics in ``kappa`` of the free top ``X = 0`` (a basis)."""
    return _primitive_basis(*_kinetic_quadratic_family(), euler_poisson(I, (0, 0, 0)))


def _primitive_basis(template: sp.Expr, unknowns: Sequence[sp.Symbol], system: System) -> list[sp.Expr]:
    """``[_primitive(e) for e in integral_basis(template, unknowns, system)]``, the same expressions,
    computed on flint when the field and the template are rational in plain symbols.

    The null space of the coefficient equations (that of ``linsolve``: one vector per free unknown) is
    cleared of denominators and of its content in the parameters; the sign is the one ``_primitive``
    keeps: the free unknown's monomial has a coefficient with a positive leading coefficient (the
    denominators of ``linsolve``'s fractions and the content of ``Poly.primitive`` have one).
    """
    unknowns = list(unknowns)
    found = system.lie_coefficient_polys(template, sorted(unknowns, key=str))
    if found is None:
        return [_primitive(e) for e in integral_basis(template, unknowns, system)]
    polys, symbols = found
    ctx, where = context(tuple(f"x{i}" for i in range(len(symbols)))), [symbols.index(u) for u in unknowns]
    state = [symbols.index(x) for x in system.variables]
    monomials = [fraction_in(template, symbols)[0].derivative(i) for i in where]
    basis = []
    for vector in nullspace([[p.derivative(i) for i in where] for p in polys], len(where), ctx.constant(1)):
        common = ctx.constant(1)
        for entry in vector:
            common = common * (entry.den / common.gcd(entry.den))
        integral = sum(((entry.num * (common / entry.den)) * m for entry, m in zip(vector, monomials)), ctx.constant(0))
        content = ctx.constant(0)
        for part in grouped(integral, state):
            content = content.gcd(part)
        integral = integral / content
        integral = integral * _integral_scale(integral)
        free = monomials[next(j for j, entry in enumerate(vector) if entry.num.is_one() and entry.den.is_one())]
        key = tuple(int(free.degrees()[i]) for i in state)
        sign = next(c for exps, c in integral.terms() if tuple(int(exps[i]) for i in state) == key)
        basis.append(to_sympy(-integral if sign < 0 else integral, symbols))
    return basis


def _integral_scale(p: Poly) -> flint.fmpq:
    """The positive rational making ``p``'s coefficients coprime integers."""
    coeffs = p.coeffs()
    return flint.fmpq(math.lcm(*(int(c.denominator) for c in coeffs)), math.gcd(*(int(c.numerator) for c in coeffs)))


def _primitive(expr: sp.Expr) -> sp.Expr:
    """Clear the denominators and the numeric content of a polynomial in the state."""
    numerator, _ = sp.fraction(sp.together(expr))
    _, primitive = sp.Poly(numerator, *BODY_STATE).primitive()
    return sp.expand(primitive.as_expr())


@cache
def kovalevskaya_integral() -> sp.Expr:
    """Kovalevskaya's quartic integral, found by solving for ``u, v`` in an ansatz.

    Ansatz: ``(kappa1^2 - kappa2^2 + u gamma1)^2 + (2 kappa1 kappa2 + v gamma2)^2``
    along the top ``I = (2 I3, 2 I3, I3)``, ``X = (X1, 0, 0)``; conservation
    forces ``u = v = X1/I3``.

    >>> sp.factor(kovalevskaya_integral().subs(kappa1, 0).subs(kappa2, 0))
    X1**2*(gamma1**2 + gamma2**2)/I3**2
    """
    u, v = sp.symbols("u v")
    ansatz = (kappa1**2 - kappa2**2 + u * gamma1) ** 2 + (2 * kappa1 * kappa2 + v * gamma2) ** 2
    system = euler_poisson((2 * I3, 2 * I3, I3), (X1, 0, 0))
    polys, symbols = system.lie_coefficient_polys(ansatz, [u, v])  # the fixed ansatz: rational in plain symbols
    solutions = [s for s in _determined(polys, symbols, [u, v]) or [] if s.get(u, 0) != 0]  # and determined
    if len(solutions) != 1:
        raise InternalError(f"expected one non-trivial Kovalevskaya ansatz solution, got {solutions}")
    return _expanded_laurent(ansatz.xreplace(solutions[0]))


def _expanded_laurent(expr: sp.Expr) -> sp.Expr:
    """``sympy.expand(expr)`` for a rational function of plain symbols whose denominator in lowest terms is
    a monomial (a polynomial with coefficients such as ``X1/I3``), on flint: the sum of the numerator's
    terms, each divided by the monomial; anything else by ``sympy.expand``.

    >>> x, y = sp.symbols("x y")
    >>> _expanded_laurent((x + y / x) ** 2), _expanded_laurent(1 / (x + 1))
    (x**2 + 2*y + y**2/x**2, 1/(x + 1))
    """
    found = fraction(expr)
    if found is None:
        return sp.expand(expr)
    numerator, denominator, symbols = found
    numerator, denominator = reduced(numerator, denominator)
    terms = list(denominator.terms())
    if len(terms) != 1:
        return sp.expand(expr)
    ((shift, scale),) = terms
    return sp.Add(*(sp.Mul(rational(coeff / scale), *(x ** (int(e) - int(d)) for x, e, d in zip(symbols, exps, shift)))
                    for exps, coeff in numerator.terms()))


def _determined(polys: Sequence[Poly], symbols: Sequence[sp.Symbol], unknowns: Sequence[sp.Symbol]) -> list[dict] | None:
    """All solutions of polynomial equations when those affine in ``unknowns`` fix them: the unique
    solution of that linear subsystem (on flint, for generic parameters) if it solves every equation
    (then ``[solution]``, in canonical form), else ``[]``; ``None`` when the linear subsystem does not
    fix the unknowns.  The equations are ``polys`` in a context whose variables are ``symbols`` (in sympy's
    generator order; they include ``unknowns``).

    >>> x, y, p = sp.symbols("x y p")
    >>> X, Y, P = context(("x0", "x1", "x2")).gens()
    >>> _determined([P * X - 1, X * Y - Y**2, X - Y], (x, y, p), [x, y]), _determined([P * X - 1, X * Y - Y, X - Y], (x, y, p), [x, y])
    ([{x: 1/p, y: 1/p}], [])
    """
    where = [symbols.index(x) for x in unknowns]
    linear = [p for p in polys if all(sum(int(exps[i]) for i in where) <= 1 for exps in p.monoms())]
    solution = affine_solution(linear, where)
    if solution is None:
        return None
    for p in polys:  # every equation at the solution: its terms as fractions in the other symbols
        value = Fraction(p * 0, p.context().constant(1))
        for exps, coeff in p.terms():
            term = Fraction(p.context().from_dict({tuple(0 if i in where else e for i, e in enumerate(exps)): coeff}),
                            p.context().constant(1))
            for i, s in zip(where, solution):
                for _ in range(int(exps[i])):
                    term = term * s
            value = value + term
        if value.num:
            return []
    return [{x: s.expr(symbols) for x, s in zip(unknowns, solution)}]


def state_coefficients(expr: sp.Expr, unknowns: Sequence[sp.Symbol]) -> tuple[list[Poly], tuple[sp.Symbol, ...]] | None:
    """The coefficients of the numerator of ``expr`` as a polynomial in the state ``(kappa, gamma)``, on
    flint, with the context's symbols (they include ``unknowns``); ``None`` unless ``expr`` is rational in
    plain symbols with a denominator free of the state and the unknowns.  ``expr`` vanishes exactly when
    every coefficient does.

    >>> c = sp.Symbol("c")
    >>> state_coefficients(c * kappa1 - kappa1 + gamma2 / X1, (c,))
    ([c*X1 - X1, 1], (c, X1, gamma1, gamma2, gamma3, kappa1, kappa2, kappa3))
    """
    found = fraction(sp.Add(expr, *BODY_STATE, *unknowns, evaluate=False))
    if found is None:
        return None
    symbols = found[2]
    numerator, denominator = fraction_in(expr, symbols)
    fixed = [symbols.index(x) for x in (*BODY_STATE, *unknowns)]
    if any(denominator.degrees()[i] for i in fixed):
        return None
    ctx = context(tuple(str(x) for x in symbols))
    return [ctx.from_dict(p.to_dict()) for p in grouped(numerator, fixed[:len(BODY_STATE)])], symbols


def _in_span(expr: sp.Expr, basis: Sequence[sp.Expr]) -> bool:
    """Whether ``expr`` is a combination of the ``basis`` with coefficients free of the state (generic
    parameters), on flint: the printed integrals and bases of :func:`audit_rows` are polynomials, and the
    residual ``expr - sum lam_i basis_i`` is affine in the ``lam_i``."""
    lambdas = sp.symbols(f"lam1:{len(basis) + 1}")
    polys, symbols = state_coefficients(expr - sum(l * b for l, b in zip(lambdas, basis)), lambdas)
    return affine_consistent(polys, [symbols.index(x) for x in lambdas])


def _expanded_real(expr: sp.Expr) -> sp.Expr:
    """``sympy.expand(expr)`` for a polynomial with Gaussian rational coefficients whose expansion is real
    (the print's (1.6), a product of conjugates), on flint: ``I`` as a variable reduced by ``I^2 = -1``;
    anything else by ``poly.expanded``.

    >>> x, y = sp.symbols("x y")
    >>> _expanded_real((x + sp.I * y) * (x - sp.I * y)), _expanded_real(sp.I * x)
    (x**2 + y**2, I*x)
    """
    unit = sp.Dummy("I")
    found = fraction(expr.xreplace({sp.I: unit}))
    if found is None or unit not in found[2] or not found[1].is_constant():
        return expanded(expr)
    numerator, denominator, symbols = found
    i = symbols.index(unit)
    square = numerator.context().gens()[i] ** 2 + 1
    real = divmod(numerator, square)[1] / denominator  # the remainder: linear in I
    if real.degrees()[i]:
        return expanded(expr)
    return to_sympy(real, symbols)


__all__ = ["BODY_STATE", "CENTRE", "GAMMA", "KAPPA", "MOMENTS", "I1", "I2", "I3", "X1", "X2", "X3", "balance_equations", "components",
           "centre", "euler_poisson", "integral_basis", "integrals", "kinetic_integrals", "kovalevskaya_integral",
           "linear_integrals", "moments", "gamma1", "gamma2", "gamma3", "kappa1", "kappa2", "kappa3"]
