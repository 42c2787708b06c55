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

All balances are found exactly.  The coordinates ``c6, c5, c4, c3`` are
solved from the equations linear in them with a coefficient in ``K*``
(``K = Q(a, b)``, ``Q(t)`` on a curve, ``Q`` at a point; :mod:`kovrod.algebra.elimination`),
which leaves two equations in ``(c2, c1)``; their lexicographic Gröbner basis
over ``K`` is split recursively by factoring its elements (flint), and each
piece is lifted back to the reduced lex basis in all six coordinates (the
solved ones are the highest in the order).  The characteristic polynomial of
``K(c)`` (a determinant on flint) is reduced modulo each component.  A
Gröbner basis over Q(a, b) holds for *generic* parameters: the denominators
met on the way are returned as the parameter curves where balances may merge,
disappear to infinity or appear; at an exact point the computation over Q is
exact and its solution count is compared with the generic one.

>>> tuple((b.dimension, b.count) for b in balances(StaticRod("1/2", 1)))
((0, 2), (1, 0))
"""

from __future__ import annotations

from collections.abc import Sequence
from itertools import combinations
from dataclasses import dataclass
from functools import cache

import sympy as sp
from sympy.polys.groebnertools import groebner as ring_groebner
from sympy.polys.rings import PolyElement, PolyRing

from kovrod.core.errors import InternalError
from kovrod.core.parse import expression
from kovrod.core.checks import Check, identity_check
from kovrod.algebra.elimination import Field, eliminate, factors, parametric, powers, primitive, reduce, substitute
from kovrod.models.kirchhoff import static_system
from kovrod.models.static import StaticRod, straight_only
from kovrod.core.poly import Poly, from_fraction, to_sympy
from kovrod.analysis.search import WEIGHTS, curve
from kovrod.core.symbols import STATE, a, b

C = sp.symbols("c1:7")
"""Balance coordinates: ``k = (c1, c2, c3)/s``, ``g = (c4, c5, c6)/s^2``."""
RHO = sp.Symbol("rho")
REFERENCE_POINTS = ((sp.Rational(1, 3), sp.Rational(2, 7)), (sp.Rational(3, 7), sp.Rational(5, 11)))
N = sp.Symbol("n", integer=True)


@straight_only
def leading_order_equations(model: StaticRod) -> list[sp.Expr]:
    """The balance equations ``f(c) + w c = 0`` of the rod ``model`` (numerators, polynomials in ``c``).

    >>> leading_order_equations(StaticRod(1, 1))[2]
    c3
    """
    system = model.system
    values = dict(zip(STATE, C))
    out = []
    for f, w, c in zip(system.rhs, WEIGHTS, C):
        out.append(sp.expand(sp.fraction(sp.together(f.xreplace(values) + w * c))[0]))
    return out


@straight_only
def kovalevskaya_matrix(model: StaticRod) -> sp.Matrix:
    """``K(c) = Df(c) + diag(w)`` of the rod ``model`` as a matrix in the balance coordinates ``c``.

    >>> kovalevskaya_matrix(StaticRod(1, 1))[2, 2]
    1
    """
    system = model.system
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
        """For each factor whose roots depend on the parameters: ``numer(factor(rho = n)) = 0``.

        The exponents are integers exactly when each such condition holds
        for an integer ``n`` (quadratic factors ``rho^2 - rho + p`` have the
        roots ``n, 1 - n``, so one integer root suffices).
        """
        return [_condition(factor) for factor, _ in self.factors if _integer_factor(factor) is None]


@cache
def _condition(factor: sp.Expr) -> sp.Expr:
    """``numer(factor(rho = n))``, factored (memoised: the same factors recur at many places)."""
    return sp.factor(sp.fraction(sp.cancel(factor.xreplace({RHO: N})))[0])


@cache
def _integer_factor(factor: sp.Expr) -> bool | None:
    poly = sp.Poly(factor, RHO)
    if any(c.free_symbols for c in poly.coeffs()):
        return None
    roots = sp.roots(poly)
    if sum(roots.values()) != poly.degree():
        return False
    return all(r.is_integer for r in roots)


def _field(model: StaticRod) -> Field:
    """The balance coordinates and ``rho`` over ``Q(a, b)``, ``Q(t)`` on a curve or ``Q`` at a point."""
    free = sorted((expression(model.a).free_symbols | expression(model.b).free_symbols), key=str)
    return Field(C + (RHO,), tuple(free))


RHO_INDEX = len(C)
TOP_DOWN = tuple(range(len(C) - 1, -1, -1))
"""The balance coordinates from the highest (``c6``) to the lowest in the lexicographic order of the bases."""


@cache
def _generic_fractions() -> tuple[tuple[Poly, Poly], ...]:
    """``f_i(c) + w_i c_i = N_i / d_i`` at symbolic ``(a, b)`` as flint ``(N_i, d_i)``; each ``d_i`` is free of ``c``
    (checked)."""
    field = _field(StaticRod())
    system = static_system(a, b)
    values = dict(zip(STATE, C))
    out = tuple(field.fraction(f.xreplace(values) + w * c) for f, w, c in zip(system.rhs, WEIGHTS, C))
    if not all(parametric(d, field.nvars) for _, d in out):
        raise InternalError("a denominator of the static system depends on the state")
    return out


def _fractions(model: StaticRod, field: Field) -> list[tuple[Poly, Poly]]:
    """The fractions ``N_i / d_i`` of the rod ``model``: the symbolic ones with ``a, b`` substituted."""
    return [field.specialise(f, _field(StaticRod()), {a: model.a, b: model.b}) for f in _generic_fractions()]


def _determinant(rows: list[list[Poly]], one: Poly) -> Poly:
    """Laplace expansion along the rows, the minors of the lower rows memoised by their columns."""
    n = len(rows)
    minors: dict[tuple[int, ...], Poly] = {(): one}
    for k in range(1, n + 1):
        row = rows[n - k]
        minors = {cols: sum((row[j] * minors[cols[:pos] + cols[pos + 1:]] * (-1 if pos % 2 else 1)
                             for pos, j in enumerate(cols) if row[j] != 0), one * 0)
                  for cols in combinations(range(n), k)}
    return minors[tuple(range(n))]


def _charpoly(fractions: list[tuple[Poly, Poly]], field: Field) -> tuple[Poly, Poly]:
    """``det(rho - K(c))`` as ``(numerator, denominator)``.

    ``K = diag(1/d) DN``, so ``d_1...d_6 chi = det(rho diag(d) - DN)``.
    """
    rho = field.ctx.gens()[RHO_INDEX]
    rows = [[(rho * d if i == j else 0) - numerator.derivative(j) for j in range(len(C))]
            for i, (numerator, d) in enumerate(fractions)]
    denominator = field.ctx.constant(1)
    for _, d in fractions:
        denominator *= d
    return _determinant(rows, field.ctx.constant(1)), denominator


def _components(polys: list[PolyElement], ring: PolyRing, field: Field,
                free: tuple[int, ...]) -> list[list[PolyElement]]:
    """Split the solution set, ``V(I) = V(I + f_1) u V(I + f_2) u ...``, wherever a basis element factors.

    Returns the reduced lex Gröbner bases of the pieces (none of whose elements factor), without repetitions.
    """
    basis = ring_groebner(polys, ring) if polys else []
    if basis == [ring.one]:
        return []
    for g in basis:
        found = factors(field.from_ring(g, free)[0], field.nvars)
        if len(found) > 1 or found[0][1] > 1:
            out: list[list[PolyElement]] = []
            for phi, _ in found:
                for piece in _components(basis + [field.to_ring(phi, ring, free)], ring, field, free):
                    if piece not in out:
                        out.append(piece)
            return out
    return [basis]


def _count(leads: Sequence[tuple[int, ...]]) -> tuple[int, int]:
    """``(dimension, number)`` of the solution set of a lex Gröbner basis with these leading monomials.

    Zero-dimensional: the number of standard monomials (solutions with
    multiplicity).  Otherwise the number of variables with no pure-power
    leading monomial bounds the dimension, and the number is 0 (a family).
    """
    bounds = []
    for i in range(len(C)):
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


def _denominators(basis: Sequence[PolyElement], field: Field) -> set[sp.Expr]:
    """The irreducible factors of the numerators and denominators of the coefficients (in ``K``) of ``basis``."""
    out = set()
    if not field.parameters:
        return out
    symbols = field.variables + field.parameters
    for g in basis:
        for coeff in g.coeffs():
            numer, denom = field.from_ring(g.ring({(0,) * g.ring.ngens: coeff}), ())
            common = numer.gcd(denom)
            for part in (numer / common, denom / common):
                out.update(to_sympy(primitive(f), symbols) for f, _ in part.factor()[1])
    return out


def _rho_factors(numerator: Poly, field: Field) -> list[tuple[sp.Expr, int]]:
    """The irreducible factors of positive degree in ``rho`` of ``numerator``, monic in ``rho``."""
    symbols = field.variables + field.parameters
    return [(sp.Poly(to_sympy(primitive(f), symbols), RHO).monic().as_expr(), m)
            for f, m in numerator.factor()[1] if f.degrees()[RHO_INDEX] > 0]


@dataclass(frozen=True)
class _Reduction:
    """The balance equations with ``c6, c5, ...`` solved (``c_i = images[i]``) and the system left in ``free``."""

    field: Field
    solved: tuple[int, ...]
    free: tuple[int, ...]
    ring: PolyRing
    images: dict[int, PolyElement]
    rest: list[PolyElement]
    charpoly: tuple[Poly, Poly]
    """``det(rho - K(c))`` with the solved coordinates substituted, as flint ``(numerator, denominator)``."""


@cache
def _reduction(model: StaticRod) -> _Reduction:
    """Solve ``c6, c5, ...`` from the equations linear in them (coefficients in ``K*``), as far as they go.

    The solved coordinates are the highest in the lex order, so the reduced basis of an ideal containing the
    equations is ``c_i - NF(h_i)`` for the solved ``c_i = h_i`` followed by its basis in the remaining
    (lowest) coordinates (:func:`_lift`).
    """
    field = _field(model)
    fractions = _fractions(model, field)
    solved, rest = eliminate([n for n, _ in fractions], field.nvars, TOP_DOWN)
    free = tuple(i for i in TOP_DOWN if i not in solved)
    if not free:
        raise NotImplementedError("every balance coordinate was solved linearly: no system is left to split")
    ring = field.ring(free)
    chi_numerator, chi_denominator = _charpoly(fractions, field)
    for i, (h, d) in solved.items():
        degree = chi_numerator.degrees()[i]
        chi_numerator = substitute(chi_numerator, i, h, d)
        chi_denominator *= d**degree
    return _Reduction(field, tuple(i for i in TOP_DOWN if i in solved), free, ring,
                      {i: field.to_ring(h, ring, free) * (1 / field.scalar(d)) for i, (h, d) in solved.items()},
                      [field.to_ring(p, ring, free) for p in rest],
                      (chi_numerator, chi_denominator))


def _lift(reduction: _Reduction, piece: list[PolyElement]) -> list[PolyElement]:
    """The reduced lex basis in all six coordinates of the ideal whose basis in the free coordinates is ``piece``."""
    ring6 = reduction.field.ring(TOP_DOWN)
    x6 = dict(zip(TOP_DOWN, ring6.gens))
    return ([x6[i] - reduction.images[i].rem(piece).set_ring(ring6) for i in reduction.solved]
            + [g.set_ring(ring6) for g in piece])


@cache
def _balances(model: StaticRod) -> tuple[tuple[Balance, ...], tuple[sp.Expr, ...]]:
    reduction = _reduction(model)
    field, free = reduction.field, reduction.free
    symbols = field.variables + field.parameters
    out = []
    special: set[sp.Expr] = set()
    for piece in _components(reduction.rest, reduction.ring, field, free):
        basis6 = _lift(reduction, piece)
        basis = [g.as_expr() for g in basis6]
        if set(basis) == set(C):
            continue  # the trivial solution c = 0 is not a balance
        special |= _denominators(basis6, field)
        numerator, multiplier = reduce(reduction.charpoly[0], [field.from_ring(g, free)[0] for g in piece], free)
        denominator = multiplier * reduction.charpoly[1]
        chi = sp.Add(*(sp.cancel(from_fraction(x, denominator, symbols)) * RHO**k
                       for k, x in enumerate(powers(numerator, RHO_INDEX))))
        factors_ = tuple(sorted(_rho_factors(numerator, field), key=lambda fm: sp.default_sort_key(fm[0])))
        force = [reduction.images[i] if i in reduction.images else reduction.ring.gens[free.index(i)]
                 for i in (3, 4, 5)]
        force_free = all(g.rem(piece) == 0 for g in force)
        out.append(Balance(tuple(basis), *_count([g.LM for g in basis6]), sp.expand(chi), factors_, force_free))
    out.sort(key=lambda bal: (bal.dimension, bal.count, sp.default_sort_key(bal.charpoly)))
    return tuple(out), tuple(sorted(special, key=sp.default_sort_key))


@straight_only
def balances(model: StaticRod) -> list[Balance]:
    """All balances (non-zero) of the rod ``model``, grouped in components, with their Kovalevskaya exponents.

    The model's ``a``, ``b``: exact numbers, the symbols, or expressions in one
    parameter (a curve, e.g. ``a=1``, ``b=2*a``).  Results are cached.

    >>> sorted(str(f) for f, _ in balances(StaticRod("1/2", 1))[1].factors)
    ['rho', 'rho + 1', 'rho - 1', 'rho - 2', 'rho - 3', 'rho - 4']
    """
    return list(_balances(model)[0])


@straight_only
def special_parameters(model: StaticRod) -> list[sp.Expr]:
    """Factors (``= 0``) of the denominators of the generic Gröbner bases of ``model``: where a branch may change.

    >>> special_parameters(StaticRod(None, 2))
    [a, a - 2, a - 1]
    """
    return list(_balances(model)[1])


@straight_only
def pairing_checks(model: StaticRod) -> list[Check]:
    """At every balance of ``model`` with ``g != 0``: ``chi = (rho-3)(rho-4) p(rho)`` with ``p(1 - rho) = p(rho)``.

    >>> tuple(c.status for c in pairing_checks(StaticRod("1/2", 1)))
    ('proved', 'proved')
    """
    out = []
    for i, balance in enumerate(balances(model)):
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


# ---------------------------------------------------------------- where the exponents are integers


def _passes(model: StaticRod) -> bool | None:
    """Exact verdict at a point or on a curve: all exponents of all balances integers."""
    verdicts = [bal.integer for bal in balances(model)]
    if all(v is True for v in verdicts):
        return True
    if any(v is False for v in verdicts):
        return False
    return None


def _line_candidates(condition: sp.Expr, max_n: int) -> tuple[list[tuple[sp.Expr, sp.Expr]], list[str]]:
    """Rational points with ``a, b > 0`` on the line ``condition = 0`` where one condition holds for ``|n| <= max_n``."""

    place = curve(condition)
    t = place.parameter
    av, bv = place.ab
    points, unresolved = [], []
    for balance in balances(StaticRod(av, bv)):
        for cond in balance.conditions():
            for n in range(-max_n, max_n + 1):
                expr = sp.expand(cond.xreplace({N: n}))
                if expr == 0 or not expr.has(t):
                    continue
                for factor, _ in sp.factor_list(expr, t)[1]:
                    poly = sp.Poly(factor, t)
                    if poly.degree() == 1:
                        t0 = sp.Rational(-poly.nth(0), poly.nth(1))
                        pt = (av.xreplace({t: t0}), bv.xreplace({t: t0}))
                        if all(v.is_finite and v.is_positive for v in pt) and pt not in points:
                            points.append(pt)
                    elif any(r.is_positive for r in poly.real_roots()):
                        unresolved.append(f"on {condition} = 0: {factor} = 0")
    return points, unresolved


@cache
def integer_places(max_n: int = 4) -> tuple[tuple[tuple[sp.Expr, ...], ...], tuple[tuple[sp.Expr, sp.Expr], ...], tuple[str, ...]]:
    """Where all Kovalevskaya exponents are integers: ``(lines, points, unresolved)``.

    Off the special lines the generic exponents apply: their integrality
    conditions are solved pairwise for ``1 <= n <= max_n``; on each special
    line the balances are recomputed on the line, which either passes as a
    whole or gives candidate points.  Every rational point is verified exactly
    at the point; irrational candidates are returned in ``unresolved``.
    """
    lines, points, unresolved = [], [], []
    specials = [q for q in special_parameters(StaticRod()) if q not in (a, b)]
    for q in specials:
        if _passes(_on(q)):
            lines.append((q,))
            continue
        candidates, more = _line_candidates(q, max_n)
        unresolved.extend(more)
        points.extend(p for p in candidates if p not in points)
    conditions = [c for bal in balances(StaticRod()) for c in bal.conditions()]
    for index, (first, second) in enumerate(zip(conditions, conditions[1:]), 1):
        for n1 in range(1, max_n + 1):
            for n2 in range(1, max_n + 1):
                system = [sp.expand(first.xreplace({N: n1})), sp.expand(second.xreplace({N: n2}))]
                resultant = sp.Poly(sp.resultant(*system, b), a)
                for factor, _ in resultant.factor_list()[1] if resultant.degree() > 0 else []:
                    if factor.degree() != 1:
                        if any(r.is_positive for r in factor.real_roots()):
                            unresolved.append(f"conditions {index} and {index + 1} with n = ({n1}, {n2}): "
                                              f"{factor.as_expr()} = 0")
                        continue
                    a0 = sp.Rational(-factor.nth(0), factor.nth(1))
                    common = sp.gcd(sp.Poly(system[0].xreplace({a: a0}), b), sp.Poly(system[1].xreplace({a: a0}), b))
                    for psi, _ in common.factor_list()[1] if common.degree() > 0 else []:
                        if psi.degree() == 1:
                            pt = (a0, sp.Rational(-psi.nth(0), psi.nth(1)))
                            if pt not in points:
                                points.append(pt)
    points = [p for p in points if all(v > 0 for v in p) and not any(
        q.xreplace({a: p[0], b: p[1]}) == 0 for (q,) in lines)]
    verified = tuple(sorted(p for p in points if _passes(StaticRod(*p))))
    return tuple(lines), verified, tuple(dict.fromkeys(unresolved))


def _on(condition: sp.Expr) -> StaticRod:
    """The rod on the curve ``condition = 0`` (:func:`kovrod.analysis.search.curve`)."""

    return StaticRod(*curve(condition).ab)


# ---------------------------------------------------------------- the CLI target


def _reference_count() -> int:
    """The number of balances at two unrelated rational points (they agree: the generic number, 12)."""
    counts = {sum(bal.count for bal in balances(StaticRod(*pt))) for pt in REFERENCE_POINTS}
    if len(counts) != 1:
        raise InternalError(f"the reference points disagree on the number of balances: {sorted(counts)}")
    return counts.pop()


def _structure_checks(bal: Balance, index: int) -> list[Check]:
    """rho = -1 always; rho = 2 from H (Yoshida: the gradient of H is c-dependent, checked via chi(2))."""
    chi = bal.charpoly
    return [identity_check("exponent", [f"balance {index}"], "rho = -1 is an exponent (shift of s)",
                           [chi.xreplace({RHO: -1})]),
            identity_check("exponent", [f"balance {index}"], "rho = 2 is an exponent (the energy H, weight 2)",
                           [chi.xreplace({RHO: 2})])]
