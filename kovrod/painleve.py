"""Kovalevskaya exponents of the static rod: balances, Kovalevskaya matrix, integrality (Painlevé test).

With the weights ``w = (1, 1, 1, 2, 2, 2)`` of ``(k, g)`` the System is
quasi-homogeneous, so it has *balances* (Darboux points) ``x = c s^-w``: the
algebraic equations ``f(c) + w c = 0``.  Linearising around a balance,
``x = s^-w (c + v s^rho)``, gives ``rho v = K(c) v`` with the Kovalevskaya
matrix ``K(c) = Df(c) + diag(w)``; its eigenvalues are the Kovalevskaya
exponents.  ``rho = -1`` always occurs (``K(c) c = -c``, the shift of ``s``),
and a weighted-homogeneous integral of weight ``d`` whose gradient does not
vanish at ``c`` gives ``rho = d`` (Yoshida).  All exponents integers is a
necessary condition for the Painlevé property (single-valued solutions).

Pairing (self-check from the Poisson structure): the bracket lowers the
weight by one (``{x_i, x_j}`` has weight ``w_i + w_j - 1``) and ``H`` has
weight 2, so on a symplectic leaf (``g != 0``: rank 4) the exponents come in
pairs with ``rho + rho' = 2 - 1 = 1``; the two Casimirs add ``3`` and ``4``.
So at every balance with ``g != 0`` the characteristic polynomial is
``(rho - 3)(rho - 4) p(rho)`` with ``p(1 - rho) = p(rho)``.  This is checked,
not assumed.

All balances are found exactly: a lexicographic Gröbner basis over Q(a, b)
(or Q, or Q(t) on a curve) is split recursively by factoring its univariate
elements, and the characteristic polynomial of ``K(c)`` is reduced modulo each
component.  A Gröbner basis over Q(a, b) holds for *generic* parameters: the
denominators met on the way are returned as the parameter curves where
balances may merge, disappear to infinity or appear; at an exact point the
computation over Q is exact and its solution count is compared with the
generic one.

>>> [(b.dimension, b.count) for b in balances("1/2", 1)]
[(0, 2), (1, 0)]
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from typing import Any

import sympy as sp
from sympy.polys.matrices import DomainMatrix

from kovrod.checks import Check, identity_check
from kovrod.kirchhoff import static_system
from kovrod.params import Exact, stiffness
from kovrod.search import WEIGHTS
from kovrod.symbols import STATE, a, b

C = sp.symbols("c1:7")
"""Balance coordinates: ``k = (c1, c2, c3)/s``, ``g = (c4, c5, c6)/s^2``."""
RHO = sp.Symbol("rho")
N = sp.Symbol("n", integer=True)


def _domain(a_value: sp.Expr, b_value: sp.Expr) -> Any:
    free = sorted((sp.sympify(a_value).free_symbols | sp.sympify(b_value).free_symbols), key=str)
    return sp.QQ.frac_field(*free) if free else sp.QQ


def balance_equations(a_value: Exact | sp.Expr | None = None, b_value: Exact | sp.Expr | None = None) -> list[sp.Expr]:
    """The balance equations ``f(c) + w c = 0`` (numerators, polynomials in ``c``).

    >>> balance_equations(1, 1)[2]
    c3
    """
    av, bv = stiffness(a_value, b_value)
    system = static_system(av, bv)
    values = dict(zip(STATE, C))
    out = []
    for f, w, c in zip(system.rhs, WEIGHTS, C):
        out.append(sp.expand(sp.fraction(sp.together(f.xreplace(values) + w * c))[0]))
    return out


def kovalevskaya_matrix(a_value: Exact | sp.Expr | None = None, b_value: Exact | sp.Expr | None = None) -> sp.Matrix:
    """``K(c) = Df(c) + diag(w)`` as a matrix in the balance coordinates ``c``.

    >>> kovalevskaya_matrix(1, 1)[2, 2]
    1
    """
    av, bv = stiffness(a_value, b_value)
    system = static_system(av, bv)
    return system.jacobian().xreplace(dict(zip(STATE, C))) + sp.diag(*WEIGHTS)


@dataclass(frozen=True)
class Balance:
    """One component of the balances: its Gröbner basis, solution count and exponents."""

    basis: tuple[sp.Expr, ...]
    dimension: int
    count: int
    charpoly: sp.Expr
    factors: tuple[tuple[sp.Expr, int], ...]
    force_free: bool

    @property
    def integer(self) -> bool | None:
        """All exponents integers (True/False); None if that depends on the parameters."""
        verdicts = [_integer_factor(f) for f, _ in self.factors]
        if all(v is True for v in verdicts):
            return True
        if any(v is False for v in verdicts):
            return False
        return None

    def exponents(self) -> list[sp.Expr]:
        """The exponents with multiplicity (explicit roots of the factors in rho)."""
        out = []
        for factor, multiplicity in self.factors:
            out.extend(sp.roots(sp.Poly(factor, RHO), multiple=True) * multiplicity)
        return out

    def conditions(self) -> list[sp.Expr]:
        """For each non-linear factor ``rho^2 - rho + p``: ``numer(p + n(n - 1)) = 0`` (integer roots ``n, 1 - n``)."""
        out = []
        for factor, _ in self.factors:
            poly = sp.Poly(factor, RHO)
            if poly.degree() == 2 and _integer_factor(factor) is None:
                monic = poly.monic()
                p = monic.nth(0)
                if sp.cancel(monic.nth(1) + 1) == 0:
                    out.append(sp.factor(sp.fraction(sp.cancel(p + N * (N - 1)))[0]))
                else:
                    out.append(sp.factor(sp.fraction(sp.cancel(monic.nth(1)**2 - 4 * p))[0]))
        return out


def _integer_factor(factor: sp.Expr) -> bool | None:
    poly = sp.Poly(factor, RHO)
    if any(c.free_symbols for c in poly.coeffs()):
        return None
    roots = sp.roots(poly)
    if sum(roots.values()) != poly.degree():
        return False
    return all(r.is_integer for r in roots)


def _groebner(polys: Sequence[sp.Expr], domain: Any) -> list[sp.Expr]:
    return list(sp.groebner(list(polys), *reversed(C), order="lex", domain=domain).exprs)


def _count(basis: Sequence[sp.Expr]) -> tuple[int, int]:
    """``(dimension, number)`` of the solution set of a lex Gröbner basis.

    Zero-dimensional: the number of standard monomials (solutions with
    multiplicity).  Otherwise the number of variables with no pure-power
    leading monomial bounds the dimension, and the number is 0 (a family).
    """
    leads = [sp.Poly(g, *reversed(C)).monoms(order="lex")[0] for g in basis]
    bounds = []
    for i in range(6):
        pure = [m[i] for m in leads if all(e == 0 for j, e in enumerate(m) if j != i)]
        bounds.append(min(pure) if pure else None)
    if None in bounds:
        return sum(1 for x in bounds if x is None), 0
    count = 0
    for exps in _box(bounds):
        if not any(all(e >= l for e, l in zip(exps, lead)) for lead in leads):
            count += 1
    return 0, count


def _box(bounds: Sequence[int]) -> list[tuple[int, ...]]:
    out: list[tuple[int, ...]] = [()]
    for bound in bounds:
        out = [p + (e,) for p in out for e in range(bound)]
    return out


def _components(polys: list[sp.Expr], domain: Any) -> list[list[sp.Expr]]:
    """Split the solution set, ``V(I) = V(I + f_1) u V(I + f_2) u ...``, wherever a basis element factors.

    Returns the lex Gröbner bases of the pieces (none of whose elements factor), without repetitions.
    """
    basis = _groebner(polys, domain)
    if basis == [1]:
        return []
    for g in basis:
        _, factors = sp.factor_list(g, *C, domain=domain)
        factors = [f for f, _ in factors if f.free_symbols & set(C)]
        if len(factors) > 1 or sp.factor_list(g, *C, domain=domain)[1][0][1] > 1:
            out: list[list[sp.Expr]] = []
            for phi in factors:
                for piece in _components(basis + [phi], domain):
                    if piece not in out:
                        out.append(piece)
            return out
    return [basis]


def _denominators(basis: Sequence[sp.Expr]) -> set[sp.Expr]:
    out = set()
    for g in basis:
        for coeff in sp.Poly(g, *C).coeffs():
            for part in sp.fraction(sp.cancel(coeff)):
                if part.free_symbols:
                    out.update(f for f, _ in sp.factor_list(part)[1] if f.free_symbols)
    return out


@cache
def _balances(a_value: sp.Expr, b_value: sp.Expr) -> tuple[tuple[Balance, ...], tuple[sp.Expr, ...]]:
    domain = _domain(a_value, b_value)
    equations = balance_equations(a_value, b_value)
    matrix = kovalevskaya_matrix(a_value, b_value)
    ring = domain[C] if domain != sp.QQ else sp.QQ[C]
    charpoly = DomainMatrix([[ring.from_sympy(sp.expand(x)) for x in row] for row in matrix.tolist()], (6, 6),
                            ring).charpoly()
    out = []
    special: set[sp.Expr] = set()
    for basis in _components(equations, domain):
        if set(basis) == set(C):
            continue  # the trivial solution c = 0 is not a balance
        special |= _denominators(basis)
        gb = sp.groebner(basis, *reversed(C), order="lex", domain=domain)
        coefficients = [gb.reduce(ring.to_sympy(x))[1] for x in charpoly]
        chi = sp.Add(*(sp.cancel(x) * RHO ** (6 - i) for i, x in enumerate(coefficients)))
        _, factors = sp.factor_list(sp.together(chi), RHO)
        factors = tuple(sorted(((sp.Poly(f, RHO).monic().as_expr(), m) for f, m in factors
                                if sp.Poly(f, RHO).degree() > 0), key=lambda fm: sp.default_sort_key(fm[0])))
        force_free = all(gb.reduce(c)[1] == 0 for c in C[3:])
        out.append(Balance(tuple(basis), *_count(basis), sp.expand(chi), factors, force_free))
    out.sort(key=lambda bal: (bal.dimension, bal.count, sp.default_sort_key(bal.charpoly)))
    return tuple(out), tuple(sorted(special, key=sp.default_sort_key))


def balances(a_value: Exact | sp.Expr | None = None, b_value: Exact | sp.Expr | None = None) -> list[Balance]:
    """All balances (non-zero), grouped in components, with their Kovalevskaya exponents.

    ``a``, ``b``: exact numbers, ``None`` (symbolic) or expressions in one
    parameter (a curve, e.g. ``a=1``, ``b=2*a``).  Results are cached.

    >>> sorted(str(f) for f, _ in balances("1/2", 1)[1].factors)
    ['rho', 'rho + 1', 'rho - 1', 'rho - 2', 'rho - 3', 'rho - 4']
    """
    av, bv = stiffness(a_value, b_value)
    return list(_balances(av, bv)[0])


def special_parameters(a_value: Exact | sp.Expr | None = None, b_value: Exact | sp.Expr | None = None) -> list[sp.Expr]:
    """Factors (``= 0``) of the denominators of the generic Gröbner bases: where a branch may change.

    >>> special_parameters(None, 2)
    [a, a - 2, a - 1]
    """
    av, bv = stiffness(a_value, b_value)
    return list(_balances(av, bv)[1])


def pairing_checks(a_value: Exact | sp.Expr | None = None, b_value: Exact | sp.Expr | None = None) -> list[Check]:
    """At every balance with ``g != 0``: ``chi = (rho-3)(rho-4) p(rho)`` with ``p(1 - rho) = p(rho)``.

    >>> [c.status for c in pairing_checks("1/2", 1)]
    ['proved', 'proved']
    """
    out = []
    for i, balance in enumerate(balances(a_value, b_value)):
        if balance.force_free:
            continue
        chi = sp.Poly(balance.charpoly, RHO)
        quotient, remainder = sp.div(chi, sp.Poly((RHO - 3) * (RHO - 4), RHO))
        p = quotient.as_expr()
        out.append(identity_check(
            "pairing", [f"balance {i + 1}"],
            "chi(rho) = (rho - 3)(rho - 4) p(rho) with p(1 - rho) = p(rho)",
            [remainder.as_expr(), p - p.xreplace({RHO: 1 - RHO})]))
    return out
