"""Where a matrix of polynomials in two parameters ``(a, b)`` loses rank: the exact rank-drop locus.

A matrix is a list of rows of python-flint polynomials over Q in ``(a, b)``
(or in the one parameter of a curve).  Statements hold in ``a b != 0``; the
points and curves returned are those that meet ``a, b > 0``.

1. pivots that cannot vanish for ``a, b > 0`` (non-zero constants times
   monomials in ``a, b``) are eliminated fraction-free, which does not change
   the rank anywhere in ``a b != 0``;
2. on the small remainder ``S`` a fraction-free elimination with smallest
   pivots (rows divided by their content) has generic rank ``r``; the rank
   can drop only on the zero sets of the irreducible factors of its pivots
   and contents.  Each factor ``q`` is a candidate curve: restricted to
   ``q = 0`` (parametrised rationally) the rank is computed exactly over
   Q(t); if it is lower, the curve is a component, otherwise the points of
   the curve where it drops are among the roots of the pivot and content
   factors of the same elimination over Q[t]; each is first tested modulo
   primes (a full rank at a root modulo ``p`` refutes it, :mod:`kovrod.algebra.modular`)
   and what is left is decided by an exact rank at the point (over Q, or over
   the number field of an irrational root).  A factor that is not linear in
   ``a`` or ``b`` is met through the resultants with it of a few determinants
   ``det(U S V)`` of random integer projections (by Cauchy-Binet they vanish
   wherever the rank drops); its candidate points are settled the same way.
   Randomness and the primes affect only the running time, never a result;
   what cannot be settled is reported as unresolved with the reason, not guessed.

>>> A, B = ring((a, b)).gens()
>>> locus = rank_drop_locus([[A - 1, 0 * A], [0 * A, B - 2]])
>>> locus.rank, locus.curves
(2, (a - 1, b - 2))
"""

from __future__ import annotations

import random
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property
from typing import Any

import flint
import sympy as sp
from sympy.polys.matrices import DomainMatrix

from kovrod.algebra.linalg import bivariate_det, degree_bound
from kovrod.algebra.modular import common_roots_refuted, unrefuted
from kovrod.core.poly import Poly, context, divides, fmpq, rational, ring, to_sympy, univariate
from kovrod.core.errors import InternalError
from kovrod.core.symbols import a, b

_AB = (a, b)
_NAMES = {x.name: x for x in (a, b)}


def symbols_of(p: Poly) -> tuple[sp.Symbol, ...]:
    """The sympy symbols (``a``, ``b``) of the context of a flint polynomial.

    >>> symbols_of(ring((b,)).gens()[0])
    (b,)
    """
    return tuple(_NAMES[name] for name in p.context().names())


@dataclass(frozen=True)
class Place:
    """Where the parameters live: a point, a curve ``(a, b) = (A(t), B(t))``, or the whole plane.

    ``domain`` is the exact field (or ring) the matrices are evaluated in,
    ``values`` the images of ``a`` and ``b`` in it, and ``equations`` the
    defining conditions on ``(a, b)`` (expressions equal to zero).

    >>> Place(sp.QQ, (sp.QQ(1, 2), sp.QQ(1)), (a - sp.Rational(1, 2), b - 1)).ab
    (1/2, 1)
    """

    domain: Any
    values: tuple[Any, Any]
    equations: tuple[sp.Expr, ...]
    parameter: sp.Symbol | None = None

    def to_sympy(self, element: Any) -> sp.Expr:
        """An element of ``domain`` as a sympy expression in ``a, b`` (the curve parameter is ``a`` or ``b``)."""
        return self.domain.to_sympy(element)

    @cached_property
    def ab(self) -> tuple[sp.Expr, sp.Expr]:
        """``(a, b)`` on this place as sympy expressions (computed once per place)."""
        return tuple(self.domain.to_sympy(v) for v in self.values)

    @cached_property
    def fractions(self) -> tuple[tuple[Poly, Poly], tuple[Poly, Poly]]:
        """``(a, b)`` on a curve as flint ``(numerator, denominator)`` pairs in the parameter (once per place):
        the numerator and denominator of each value in the sympy field, read off directly."""
        return tuple(fraction_pairs(self.values, self))


def integer_pair(q: flint.fmpq) -> tuple[int, int]:
    """The numerator and denominator of a rational (flint's or sympy's) as Python integers.

    >>> integer_pair(flint.fmpq(-3, 4))
    (-3, 4)
    """
    return int(q.numerator), int(q.denominator)


def fraction_pairs(vector: Sequence[Any], place: Place) -> list[tuple[Poly, Poly]]:
    """Elements of ``place.domain`` (Q, or Q(t) on a curve) as flint ``(numerator, denominator)`` pairs.

    >>> field = sp.QQ.frac_field(a)
    >>> place = Place(field, (field.from_sympy(a), field.from_sympy(1 / a)), (a * b - 1,), a)
    >>> fraction_pairs(place.values, place)
    [(a, 1), (1, a)]
    """
    ctx = ring((place.parameter or a,))
    if place.parameter is None:
        return [(ctx.constant(flint.fmpq(*integer_pair(x))), ctx.constant(1)) for x in vector]

    def poly(element: Any) -> Poly:
        return ctx.from_dict({k: flint.fmpq(*integer_pair(c)) for k, c in element.to_dict().items()})

    return [(poly(x.numer), poly(x.denom)) for x in vector]


def _is_unit(p: Poly) -> bool:
    """A non-zero constant times a monomial in the (positive) parameters: never zero for a, b > 0."""
    return len(p) == 1


def _unit_content(row: list[Poly]) -> list[Poly]:
    """Divide a row by its unit content (rational content times the common monomial), keeping polynomials."""
    nonzero = [x for x in row if x]
    if not nonzero:
        return row
    ctx = nonzero[0].context()
    shifts = tuple(map(min, zip(*(x.term_content().monoms()[0] for x in nonzero))))  # the monomial gcd
    monomial = ctx.from_dict({shifts: nonzero[0].leading_coefficient()})
    return [x / monomial if x else x for x in row]


def _eliminate_units(rows: list[list[Poly]]) -> tuple[int, list[list[Poly]]]:
    """Fraction-free elimination with unit pivots only: ``(number of pivots, remainder)``.

    A unit pivot ``p`` is non-zero on ``a b != 0``, and the row operation
    ``row <- p row - e pivot_row`` keeps the rank at every such parameter value.
    """
    rows = [list(r) for r in rows if any(r)]
    if not rows:
        return 0, []
    free = list(range(len(rows[0])))
    active = list(range(len(rows)))
    progress = True
    while progress:
        progress = False
        for j in list(free):
            choices = [i for i in active if _is_unit(rows[i][j])]
            if not choices:
                continue
            i = min(choices, key=lambda r: sum(1 for x in rows[r] if x))
            pivot = rows[i][j]
            active.remove(i)
            free.remove(j)
            for k in active:
                e = rows[k][j]
                if e:  # a zero of the pivot row (every eliminated column is one) costs one product or none
                    rows[k] = _unit_content([pivot * x - e * y if y else pivot * x if x else x
                                             for x, y in zip(rows[k], rows[i])])
            progress = True
    return len(rows[0]) - len(free), [[rows[i][j] for j in free] for i in active if any(rows[i][j] for j in free)]


def _evaluate(rows: list[list[Poly]], values: Sequence[Any], field_: Any) -> list[list[Any]]:
    """The rows at ``values`` in a sympy number field, computed on flint: each value is a polynomial in
    the field's generator, each entry reduced modulo its minimal polynomial (powers computed once)."""
    def dense(element: Any) -> flint.fmpq_poly:
        return flint.fmpq_poly([flint.fmpq(*integer_pair(c)) for c in reversed(element.to_list())])

    modulus = dense(field_.mod)
    images = [dense(v) % modulus for v in values]
    powers: list[list[flint.fmpq_poly]] = [[flint.fmpq_poly([1])] for _ in values]

    def power(k: int, e: int) -> flint.fmpq_poly:
        while len(powers[k]) <= e:
            powers[k].append(powers[k][-1] * images[k] % modulus)
        return powers[k][e]

    def entry(p: Poly) -> Any:
        total = flint.fmpq_poly([])
        for exps, c in p.terms():
            term = flint.fmpq_poly([c])
            for k, e in enumerate(exps):
                if e:
                    term = term * power(k, int(e)) % modulus
            total += term
        return field_.new([sp.QQ(*integer_pair(c)) for c in reversed(total.coeffs())])

    return [[entry(x) for x in row] for row in rows]


def rational_matrix(rows: list[list[Poly]], values: Sequence[flint.fmpq]) -> flint.fmpq_mat:
    """The rows evaluated exactly at rational parameter values, as a flint matrix.

    >>> A, B = ring((a, b)).gens()
    >>> rational_matrix([[A - 1, A * B]], [flint.fmpq(1), flint.fmpq(2)])
    [0, 2]
    """
    return flint.fmpq_mat([[x(*values) if x else 0 for x in row] for row in rows])


def _rank_at(rows: list[list[Poly]], values: Sequence[Any], domain: Any = None) -> int:
    """The exact rank at rational ``values`` (flint), or at values in the sympy number field ``domain``."""
    if not rows:
        return 0
    if domain is None:
        return rational_matrix(rows, [fmpq(v) if isinstance(v, sp.Rational) else v for v in values]).rank()
    dense = _evaluate(rows, values, domain)
    return DomainMatrix(dense, (len(dense), len(dense[0])), domain).to_field().rank()


@dataclass(frozen=True)
class Locus:
    """Where a polynomial matrix of generic rank ``rank`` loses rank (in ``a b != 0``): what
    :func:`rank_drop_locus` returns.

    >>> Locus(1, points=((1, 1),)).curves
    ()
    """

    rank: int
    curves: tuple[sp.Expr, ...] = ()
    points: tuple[tuple[sp.Expr, ...], ...] = ()
    unresolved: tuple[str, ...] = ()
    algebraic: tuple[tuple[sp.Expr, ...], ...] = ()  # irrational points, as conditions (= 0), verified


def _factors(p: Poly) -> list[Poly]:
    """The irreducible non-unit factors of a polynomial (units cannot vanish for a, b > 0)."""
    if p.is_constant():
        return []
    return [q for q, _ in p.factor()[1] if not _is_unit(q)]


def _pivot_factors(rows: list[list[Poly]]) -> tuple[int, list[Poly]]:
    """Generic rank and the irreducible polynomials whose zeros may lower it.

    Fraction-free elimination with a smallest pivot ``p`` at each step: where
    ``p != 0`` the rank of the matrix is one plus the rank of the reduced one.
    Each new row is divided by its content ``c`` (changing the rank only on
    ``c = 0``).  So the rank can drop only on the zeros of the pivots and the
    contents, whose irreducible factors are returned.
    """
    rows = [list(r) for r in rows if any(r)]
    found: dict[str, Poly] = {}  # flint polynomials are not hashable: keyed by their (canonical) text
    factored: set[str] = set()  # the pivots and contents already factored (the same contents recur)

    def add_factors(p: Poly) -> None:
        key = str(p)
        if key not in factored:
            factored.add(key)
            found.update((str(q), q) for q in _factors(p))

    rank = 0
    while rows:
        entries = [(len(x), sum(x.degrees()), i, j) for i, r in enumerate(rows) for j, x in enumerate(r) if x]
        _, _, i, j = min(entries)
        pivot = rows[i][j]
        add_factors(pivot)
        rank += 1
        reduced = []
        for k, row in enumerate(rows):
            if k == i:
                continue
            e = row[j]
            new = [pivot * x - e * y if y else pivot * x if x else x for x, y in zip(row, rows[i])] if e else row
            new = [x for jj, x in enumerate(new) if jj != j]
            if not any(new):
                continue
            content = new[0] * 0
            for x in new:
                if x:
                    content = content.gcd(x)
            if not content.is_constant():
                add_factors(content)
            reduced.append([x / content for x in new])
        rows = reduced
    return rank, list(found.values())


def primitive_condition(q: sp.Expr) -> sp.Expr:
    """An irreducible condition with integer coprime coefficients and positive leading coefficient.

    >>> primitive_condition(1 - a / 2)
    a - 2
    """
    poly = sp.Poly(q, *sorted(q.free_symbols, key=str))
    poly = poly.clear_denoms()[1].primitive()[1]
    return -poly.as_expr() if poly.LC() < 0 else poly.as_expr()


def on_place(rows: list[list[Poly]], place: Place) -> list[list[Poly]]:
    """The rows evaluated on a curve, with denominators cleared: polynomials in the curve parameter.

    With ``(a, b) = (nA/dA, nB/dB)`` a row of degrees ``(I, J)`` in ``(a, b)`` is
    multiplied by ``D = dA^I dB^J`` and divided by the part of ``D`` its entries
    share: each row is multiplied by the lcm of the denominators of its values.
    Each entry ``x`` is made homogeneous of degrees ``(I, J)`` in ``(a, a')``
    and ``(b, b')`` (exponents only) and composed with ``(nA, dA, nB, dB)`` by
    flint: ``D x(nA/dA, nB/dB)`` in one call.

    >>> field = sp.QQ.frac_field(a)
    >>> place = Place(field, (field.from_sympy(a), field.from_sympy(1 / a)), (a * b - 1,), a)
    >>> A, B = ring((a, b)).gens()
    >>> on_place([[A * B - 1, B]], place)
    [[0, 1]]
    """
    (na, da), (nb, db) = place.fractions
    homogeneous = context(("a", "a_", "b", "b_"))
    out = []
    for row in rows:
        nonzero = [x for x in row if x]
        top_a = max((x.degrees()[0] for x in nonzero), default=0)
        top_b = max((x.degrees()[1] for x in nonzero), default=0)
        values = [homogeneous.from_dict({(i, top_a - i, j, top_b - j): c for (i, j), c in x.terms()})
                  .compose(na, da, nb, db) if x else na * 0 for x in row]
        common = da**top_a * db**top_b
        for v in values:
            if v:
                common = common.gcd(v)
        out.append([v / common if v else v for v in values])
    return out


def rank_drop_locus(rows: list[list[Poly]], seed: str = "") -> Locus:
    """The parameter values in ``a b != 0`` where the polynomial matrix ``rows`` loses rank.

    The entries are flint polynomials over Q in ``(a, b)`` or in one of them.
    Curves are irreducible polynomials equal to zero on which the rank is
    lower (proved by an exact rank computation over Q(t) on the curve); points
    are rational ``(a, b)`` with ``a, b > 0`` where the rank is lower (proved by
    an exact rank at the point).  Candidates that this cannot settle (irrational
    roots, curves that are not linear in ``a`` or ``b``) are listed in
    ``unresolved``.

    >>> from kovrod.core.poly import ring
    >>> A, B = ring((a, b)).gens()
    >>> rank_drop_locus([[A - 1, B - 1]]).points
    ((1, 1),)
    """
    units, rest = _eliminate_units(rows)
    if not rest:
        return Locus(units)
    gens = symbols_of(rest[0][0])
    rng = random.Random(f"kovrod.analysis.search|{seed}")
    rank, factors = _pivot_factors(rest)
    unresolved: list[str] = []
    if len(gens) == 1:
        algebraic: list[sp.Expr] = []
        found = _univariate_points(rest, rank, factors, algebraic)
        return Locus(units + rank, (), tuple(found), (), tuple((q,) for q in algebraic))
    curves: list[sp.Expr] = []
    points: list[tuple[sp.Expr, ...]] = []
    algebraic: list[tuple[sp.Expr, ...]] = []
    dets: list[Poly] = []
    for q in factors:
        expr = to_sympy(q, gens)
        place = _candidate_curve(q, expr) if 1 in q.degrees() else None  # no rational parametrisation here
        if place is None:
            if not dets:
                dets = [_random_det(rest, rank, rng) for _ in range(2)]
            if all(divides(q, d) for d in dets):
                unresolved.append(f"{sp.factor(expr)} = 0 (a possible curve, not linear in a or b)")
            else:
                points.extend(_points_on(q, dets, rest, rank, unresolved, algebraic))
            continue
        if place is False:
            continue
        sub = rank_drop_locus(on_place(rest, place), seed)
        if sub.rank < rank:
            curves.append(primitive_condition(expr))
            continue
        for (t0,) in sub.points:
            if all(d(fmpq(t0)) != 0 for _, d in place.fractions):  # (a, b) is defined at t0
                points.append(tuple(v.xreplace({place.parameter: t0}) for v in place.ab))
        unresolved.extend(f"on {sp.factor(expr)} = 0: {u}" for u in sub.unresolved)
        algebraic.extend((primitive_condition(expr), primitive_condition(q)) for (q,) in sub.algebraic
                         if has_positive_point(place, q))
    verified = []
    for pt in sorted(set(points)):
        if (all(v.is_positive for v in pt) and not any(c.xreplace(dict(zip(gens, pt))) == 0 for c in curves)
                and _rank_at(rest, pt) < rank):
            verified.append(pt)
    curves = sorted(set(curves), key=sp.default_sort_key)
    algebraic = [c for c in dict.fromkeys(algebraic) if c[0] not in curves]
    return Locus(units + rank, tuple(curves), tuple(verified), tuple(dict.fromkeys(unresolved)), tuple(algebraic))


_CANDIDATE_CURVES: dict[sp.Expr, Place | bool] = {}


def _candidate_curve(q: Poly, expr: sp.Expr) -> Place | bool:
    """The place of the candidate curve ``q = 0`` (``q`` irreducible, of degree 1 in ``b`` or ``a``), or
    False if it has no point with ``a, b > 0`` (cached by ``expr``, the sympy form of ``q``: the same
    factors come back in many blocks and weights).

    Solved for ``b`` if it can be (as :func:`kovrod.analysis.search.curve` does), straight from the flint coefficients:
    ``q = L b + R`` gives ``b = -R / L``, already in lowest terms (a common factor would divide ``q``).
    """
    hit = _CANDIDATE_CURVES.get(expr)
    if hit is None:
        index = 1 if q.degrees()[1] == 1 else 0  # the variable solved for
        parts: tuple[dict, dict] = ({}, {})
        for exps, c in q.terms():
            parts[int(exps[index])][tuple(0 if k == index else int(e) for k, e in enumerate(exps))] = c
        rest, lead = (to_sympy(q.context().from_dict(part), _AB) for part in parts)
        parameter = _AB[1 - index]
        domain = sp.QQ.frac_field(parameter)
        images = [parameter, parameter]
        images[index] = -rest / lead
        place = Place(domain, tuple(domain.from_sympy(v) for v in images), (expr,), parameter)
        hit = _CANDIDATE_CURVES[expr] = place if _meets_quadrant(place) else False
    return hit


def has_positive_point(place: Place, q: sp.Expr) -> bool:
    """Whether some real root ``t0`` of ``q`` gives ``a(t0) > 0`` and ``b(t0) > 0`` on the curve.

    The roots ``q`` shares with a numerator or denominator of ``a(t)``,
    ``b(t)`` give a zero or no value: they are removed (exact gcds).  Each
    remaining real root is isolated in a rational interval, refined until no
    numerator or denominator has a root in it (this ends: none vanishes at
    the root); the signs there are those at any rational point of the interval.

    >>> field = sp.QQ.frac_field(a)
    >>> place = Place(field, (field.from_sympy(a), field.from_sympy(1 - a)), (a + b - 1,), a)
    >>> has_positive_point(place, a**2 - sp.Rational(1, 2)), has_positive_point(place, a**2 - 2)
    (True, False)
    """
    t = place.parameter
    poly = sp.Poly(q, t).sqf_part()
    parts = [sp.Poly(part, t) for v in place.ab for part in sp.fraction(sp.together(v)) if part.has(t)]
    for part in parts:
        poly = poly.quo(poly.gcd(part))
    for (lo, hi), _ in poly.intervals():
        lo, hi = sp.Rational(lo), sp.Rational(hi)
        while lo != hi and any(part.count_roots(lo, hi) for part in parts):
            lo, hi = (sp.Rational(x) for x in poly.refine_root(lo, hi, steps=4))
        sample = (lo + hi) / 2
        if all(v.xreplace({t: sample}) > 0 for v in place.ab):
            return True
    return False


def _random_det(rows: list[list[Poly]], rank: int, rng: random.Random) -> Poly:
    """``det(U S V)`` for random small integer ``U`` (rank x rows) and ``V`` (columns x rank), non-zero.

    By Cauchy-Binet it is a combination of the ``rank``-minors of ``S``, so it
    vanishes wherever the rank of ``S`` drops, and its degrees are bounded by
    those of the minors (:func:`degree_bound` on ``S``).
    """
    bounds = (degree_bound(rows, 0, rank), degree_bound(rows, 1, rank))
    m, n = len(rows), len(rows[0])
    zero = rows[0][0] * 0
    for _ in range(20):
        left = [[rng.randint(-3, 3) for _ in range(m)] for _ in range(rank)]
        right = [[rng.randint(-3, 3) for _ in range(rank)] for _ in range(n)]
        sv = [[sum((rows[i][k] * right[k][j] for k in range(n) if rows[i][k] and right[k][j]), zero)
               for j in range(rank)] for i in range(m)]
        usv = [[sum((left[i][k] * sv[k][j] for k in range(m) if left[i][k] and sv[k][j]), zero)
                for j in range(rank)] for i in range(rank)]
        det = bivariate_det(usv, bounds)
        if det:
            return det
    raise InternalError("20 random projections of a matrix of full generic rank were all singular")


def _univariate_points(rows: list[list[Poly]], rank: int, factors: list[Poly],
                       algebraic: list[sp.Expr]) -> list[tuple[sp.Expr]]:
    """Rational ``t`` where a univariate polynomial matrix of generic rank ``rank`` loses rank.

    The rank can drop only at the roots of the irreducible ``factors`` of the
    pivots and contents of :func:`_pivot_factors`.  Each is first tested
    modulo primes (a full rank there refutes it: :func:`kovrod.algebra.modular.unrefuted`);
    each rational root left is verified by the exact rank at it, each
    irreducible factor of higher degree by the exact rank over the number
    field Q(t0) of one of its roots (the rank is the same at every conjugate
    root), and kept in ``algebraic`` (as ``factor = 0``) if it drops there.
    """
    (t,) = symbols_of(rows[0][0])
    out = []
    for q in unrefuted(rows, factors, rank):
        if q.degrees()[0] == 1:
            coefficients = q.to_dict()
            root = -rational(coefficients.get((0,), 0)) / rational(coefficients[(1,)])
            if _rank_at(rows, [root]) < rank:
                out.append((root,))
            continue
        poly = sp.Poly(to_sympy(q, (t,)), t)
        field_, root = _number_field(poly)
        if _rank_at(rows, [root], field_) < rank:
            algebraic.append(poly.as_expr())
    return out


def _number_field(poly: sp.Poly) -> tuple[Any, Any]:
    """``Q(t0)`` for the root ``t0 = CRootOf(poly, 0)`` of an irreducible univariate ``poly``, and ``t0`` in it.

    The field is built on ``poly`` itself, which is the minimal polynomial of ``t0`` (irreducible): sympy
    neither recomputes it nor searches for ``t0`` in the field (``t0`` is the generator, ``[1, 0]``).

    >>> field_, root = _number_field(sp.Poly(a**2 - 2, a))
    >>> root**2 == field_.convert(2)
    True
    """
    poly = poly.set_domain(sp.QQ)
    field_ = sp.QQ.algebraic_field((poly, sp.CRootOf(poly, 0)))
    return field_, field_([field_.dom.one, field_.dom.zero])


def _points_on(q: Poly, polys: list[Poly], rows: list[list[Poly]], rank: int, unresolved: list[str],
               algebraic: list[tuple[sp.Expr, ...]]) -> list[tuple[sp.Expr, sp.Expr]]:
    """Points with ``a, b > 0`` on ``q = 0`` where every polynomial of ``polys`` vanishes.

    Rational candidates are returned (the caller verifies them).  For an
    irrational root ``a0`` of the resultant the common factor in ``b`` is
    computed over Q(a0): if there is none the candidate is discarded (at every
    conjugate root alike); a rational-in-Q(a0) ``b0`` is verified by the exact
    rank over Q(a0) and kept in ``algebraic``; anything else is ``unresolved``.
    """
    resultant = q * 0
    for p in polys:
        resultant = resultant.gcd(q.resultant(p, "b"))
    if not resultant:
        unresolved.append(f"{sp.factor(to_sympy(q, _AB))} = 0 (a common factor with the minors)")
        return []
    out = []
    for phi, _ in resultant.factor()[1]:
        if phi.degrees()[0] == 1:
            coefficients = phi.to_dict()
            a0 = -rational(coefficients.get((0, 0), 0)) / rational(coefficients[(1, 0)])
            common = q.subs({"a": fmpq(a0)})
            for p in polys:
                common = common.gcd(p.subs({"a": fmpq(a0)}))
            out.extend(_points_over(a0, common, rows, rank, algebraic))
        elif (any(r.is_positive for r in sp.Poly(to_sympy(phi, _AB), a).real_roots())
              and not common_roots_refuted(phi, [q, *polys], rows, rank)):  # the full rank modulo a prime
            _algebraic_point(to_sympy(phi, _AB), q, polys, rows, rank, unresolved, algebraic)
    return out


def _algebraic_point(phi: sp.Expr, q: Poly, polys: list[Poly], rows: list[list[Any]], rank: int,
                     unresolved: list[str], algebraic: list[tuple[sp.Expr, ...]]) -> None:
    """Settle the candidates ``a = a0`` (the roots of the irreducible ``phi``) on ``q = 0`` exactly.

    The common factor in ``b`` is computed once in the abstract field Q[a]/(phi)
    (the same for every conjugate root) and factored there; each linear factor
    ``b - b0`` is settled by the exact rank over Q(a0) (refuted where it is
    full), and a point is kept only where ``a0 > 0`` and ``b0 > 0`` (the rank
    statements hold for ``a b != 0`` only).  Factors of higher degree are
    reported in ``unresolved``.
    """
    field_, alpha = _number_field(sp.Poly(phi, a))
    powers = [field_.one]

    def in_b(p: Poly) -> sp.Poly:
        """``p(alpha, b)`` as a polynomial in ``b`` over Q(alpha)."""
        coeffs: dict[int, Any] = {}
        for (i, j), c in p.terms():
            while len(powers) <= i:
                powers.append(powers[-1] * alpha)
            term = field_.convert(sp.QQ(*integer_pair(c)), sp.QQ) * powers[int(i)]
            coeffs[int(j)] = coeffs.get(int(j), field_.zero) + term
        top = max(coeffs, default=0)
        return sp.Poly.from_list([coeffs.get(k, field_.zero) for k in range(top, -1, -1)], b, domain=field_)

    common = in_b(q)
    for p in polys:  # gcd(common, p) = gcd(common, prem(p, common)): the large p is reduced without inversions
        remainder = in_b(p).prem(common) if common.degree() > 0 else in_b(p)
        common = common.gcd(remainder)
    if common.degree() <= 0:
        return
    condition = primitive_condition(to_sympy(q, _AB))
    for psi, _ in common.factor_list()[1]:
        if psi.degree() > 1:
            unresolved.append(f"{condition} = 0 and {phi} = 0: b a root of a factor of degree {psi.degree()} "
                              "over Q(a), not settled")
            continue
        beta = field_.convert(-psi.rep.to_list()[1] / psi.rep.to_list()[0])
        if beta == field_.zero or _rank_at(rows, [alpha, beta], field_) >= rank:
            continue  # refuted: full rank there (and at every conjugate point)
        # beta as a polynomial in a, evaluated at each real root of phi: keep it if some root gives a0, b0 > 0
        b_of_a = sp.Poly([sp.Rational(int(c.numerator), int(c.denominator)) for c in beta.to_list()] or [0], a)
        for r in sp.Poly(phi, a).real_roots():
            if r.is_positive and b_of_a.as_expr().xreplace({a: r}).is_positive is not False:
                second = primitive_condition(phi) if q.degrees()[1] else primitive_condition(b - b_of_a.as_expr())
                algebraic.append((condition, second))
                break


def _meets_quadrant(place: Place) -> bool:
    """Whether the parametrised curve has points with ``a > 0, b > 0``.

    The signs of ``a(t)``, ``b(t)`` are constant between the real roots of
    their numerators and denominators.  Flint isolates those roots in disjoint
    balls (certified, in ascending order); a rational point between two
    consecutive balls, and one beyond each end, is an exact sample of every
    sign region, where the signs are read exactly.
    """
    parts = [univariate(x) for pair in place.fractions for x in pair]
    critical = flint.fmpq_poly([1])
    for part in parts:
        critical *= part
    balls = sorted((root.real for root, _ in critical.numer().complex_roots() if root.imag == 0),
                   key=lambda x: _exact(x.lower()))
    ends = [(_exact(x.lower()), _exact(x.upper())) for x in balls]
    samples = [flint.fmpq(0)] if not ends else [ends[0][0] - 1, ends[-1][1] + 1]
    samples += [(high + low) / 2 for (_, high), (low, _) in zip(ends, ends[1:])]
    na, da, nb, db = parts
    return any(na(x) * da(x) > 0 and nb(x) * db(x) > 0 for x in samples)


def _exact(x: flint.arb) -> flint.fmpq:
    """An exact ``arb`` (a dyadic number, as its bounds are) as an ``fmpq``."""
    mantissa, exponent = x.man_exp()
    return flint.fmpq(mantissa) * flint.fmpq(2) ** int(exponent)


def _points_over(a0: sp.Rational, common: Poly, rows: list[list[Poly]], rank: int,
                 algebraic: list[tuple[sp.Expr, ...]]) -> list[tuple[sp.Expr, sp.Expr]]:
    """The candidates ``(a0, b0)``, ``b0`` a positive root of the univariate ``common(b)``, settled exactly.

    Rational roots are returned (the caller verifies the rank there).  For an
    irreducible factor ``phi`` of higher degree with a positive real root the
    rank is computed exactly over the number field Q(b0) (it is the same at
    every conjugate root); where it drops, ``(a - a0, phi)`` is kept in
    ``algebraic``, otherwise the candidate is refuted and dropped.
    """
    out: list[tuple[sp.Expr, sp.Expr]] = []
    if a0 <= 0 or common.is_constant():  # the statements hold for a, b > 0 only
        return out
    for phi, _ in common.factor()[1]:
        expr = to_sympy(phi, _AB)
        poly = sp.Poly(expr, b)
        if poly.degree() == 1:
            root = sp.Rational(-poly.nth(0), poly.nth(1))
            if root > 0:
                out.append((a0, root))
            continue
        if not any(r.is_positive for r in poly.real_roots()):
            continue
        field_, root = _number_field(poly)
        values = [field_.convert(sp.QQ(a0.p, a0.q), sp.QQ), root]
        if _rank_at(rows, values, field_) < rank:
            algebraic.append((a - a0, primitive_condition(expr)))
    return out
