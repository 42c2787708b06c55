"""Reductions modulo word-size primes: fast tests that may only *reject* a candidate, never prove one.

Reducing an exact computation modulo a prime ``p`` can only lose information:
a rank can only drop, a gcd can only grow.  So a full rank (or a trivial gcd)
modulo ``p`` proves the full rank (the trivial gcd) in characteristic zero,
while a drop modulo ``p`` proves nothing; the callers then decide exactly.
At an algebraic value ``t0`` (a root of an irreducible ``phi`` over Q) the
reduction goes through a root ``r`` of ``phi`` modulo ``p``: the map
``t0 -> r`` extends to a ring homomorphism on the elements whose
denominators (and the leading coefficient of ``phi``) are prime to ``p``.

>>> from kovrod.core.poly import context
>>> A, B = context(("a", "b")).gens()
>>> common_roots_refuted(A**2 - 2, [B**2 - A, B - 1], [[B - 1]], 1)   # b = 1 is no square root of sqrt(2)
True
>>> common_roots_refuted(A**2 - 2, [B**2 - A, B**4 - 2], [[B**2 - A]], 1)   # a drop at b**2 = sqrt(2)
False
>>> common_roots_refuted(A**2 - 2, [B**2 - A, B**4 - 2], [[B**2 - A, A**0]], 1)
True
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from functools import cache

import flint

from kovrod.core.poly import Poly, univariate

_TRIES = 6
"""How many primes with a root of the minimal polynomial are tried before giving up (deciding exactly)."""


@cache
def primes(count: int = 16) -> tuple[int, ...]:
    """The ``count`` largest primes below ``2**61`` (a fixed, reproducible sequence).

    >>> primes(2)
    (2305843009213693951, 2305843009213693921)
    """
    out: list[int] = []
    n = 2**61 - 1
    while len(out) < count:
        if flint.fmpz(n).is_prime():
            out.append(n)
        n -= 2
    return tuple(out)


def residue(c: flint.fmpq, p: int) -> int | None:
    """The rational ``c`` modulo ``p``, or None if ``p`` divides its denominator."""
    d = int(c.denominator) % p
    return None if d == 0 else int(c.numerator) * pow(d, -1, p) % p


def _univariate(poly: Poly, p: int) -> flint.nmod_poly | None:
    """A polynomial in one variable (over Q, any context with one used variable) modulo ``p``."""
    coefficients: dict[int, int] = {}
    for exps, c in poly.terms():
        value = residue(c, p)
        if value is None:
            return None
        coefficients[int(sum(exps))] = value
    top = max(coefficients, default=-1)
    return flint.nmod_poly([coefficients.get(k, 0) for k in range(top + 1)], p)


def roots_mod(phi: Poly, p: int) -> list[int]:
    """The roots modulo ``p`` of a polynomial in one variable, if ``p`` is good for it (else none).

    Good: ``p`` divides neither a denominator nor the leading coefficient.
    """
    reduced = _univariate(phi, p)
    if reduced is None or reduced.degree() != max(phi.degrees()):
        return []
    return [int(r) for r, _ in reduced.roots()]


def specialise(poly: Poly, r: int, p: int) -> tuple[flint.nmod_poly, bool] | None:
    """``poly(r, b)`` modulo ``p`` for ``poly`` in ``(a, b)``, and whether its degree in ``b`` is kept.

    None if ``p`` divides a denominator.
    """
    coefficients: dict[int, int] = {}
    for (i, j), c in poly.terms():
        value = residue(c, p)
        if value is None:
            return None
        coefficients[int(j)] = (coefficients.get(int(j), 0) + value * pow(r, int(i), p)) % p
    top = max(coefficients, default=-1)
    reduced = flint.nmod_poly([coefficients.get(k, 0) for k in range(top + 1)], p)
    return reduced, reduced.degree() == (poly.degrees()[1] if poly else -1)


def _reductions(phi: Poly) -> Iterator[tuple[int, int]]:
    """Pairs ``(p, r)``: a good prime and a root of ``phi`` modulo it, at most ``_TRIES`` of them."""
    found = 0
    for p in primes():
        roots = roots_mod(phi, p)
        if roots:
            yield p, roots[0]
            found += 1
            if found == _TRIES:
                return


def _at(poly: Poly, r: int, s: int, p: int) -> int | None:
    """``poly(r, s)`` modulo ``p`` for ``poly`` in ``(a, b)``; None if ``p`` divides a denominator."""
    total = 0
    for (i, j), c in poly.terms():
        value = residue(c, p)
        if value is None:
            return None
        total += value * pow(r, int(i), p) * pow(s, int(j), p)
    return total % p


def _without_b_powers(poly: Poly) -> Poly:
    """``poly / b**k`` for the largest ``k`` (exact): the roots ``b != 0`` are kept."""
    if not poly:
        return poly
    k = min(int(j) for _, j in poly.monoms())
    return poly / poly.context().from_dict({(0, k): 1}) if k else poly


def common_roots_refuted(phi: Poly, polys: Sequence[Poly], rows: Sequence[Sequence[Poly]], rank: int) -> bool:
    """Proved: at a root ``a0`` of the irreducible ``phi(a)``, the matrix ``rows`` over Q[a, b] has rank
    ``>= rank`` at every common root ``b != 0`` of the ``polys(a0, b)`` (in particular if there is none).

    Modulo ``p`` at a root ``r`` of ``phi``, with one polynomial keeping its
    degree in ``b`` (its leading coefficient is a unit at the prime, so its
    roots are integral there): a common root over the algebraic closure
    reduces to a root ``s`` of the gcd ``G`` of the reductions.  If ``G`` is
    a non-zero constant there is no common root; if ``G`` splits into linear
    factors and the matrix has rank ``rank`` modulo ``p`` at every ``(r, s)``,
    the rank at every common root is at least that.  False means "not proved".
    """
    polys = [_without_b_powers(x) for x in polys]  # b = 0 is outside a b != 0
    for p, r in _reductions(phi):
        reduced = [specialise(x, r, p) for x in polys]
        if any(x is None for x in reduced) or not any(kept and x.degree() >= 0 for x, kept in reduced):
            continue
        common = flint.nmod_poly([], p)
        for x, _ in reduced:
            common = common.gcd(x)
        if common.degree() == 0:
            return True
        roots = common.roots()
        if sum(m for _, m in roots) != common.degree():
            continue  # the gcd does not split over F_p: try another prime
        for s, _ in roots:
            values = [[_at(x, r, int(s), p) if x else 0 for x in row] for row in rows]
            if any(v is None for row in values for v in row) or flint.nmod_mat(values, p).rank() < rank:
                break
        else:
            return True
    return False


def unrefuted(rows: Sequence[Sequence[Poly]], factors: Sequence[Poly], rank: int) -> list[Poly]:
    """The irreducible ``factors`` (in one variable ``t``) at whose roots a drop of the rank of ``rows``
    below ``rank`` is not refuted modulo a prime.

    At a root ``t0`` of a factor, the reduction ``t0 -> r`` modulo ``p`` of
    the matrix has a rank no larger than the rank over Q(t0) (every minor
    reduces to the minor of the reduction); reaching ``rank`` there proves
    the full rank at ``t0`` and at every conjugate root.  A factor that is
    kept is not proved to be a drop: the caller decides it exactly.

    >>> from kovrod.core.poly import context
    >>> (T,) = context(("t",)).gens()
    >>> unrefuted([[T**2 - 2, T], [T, T**0]], [T**2 - 2, T - 1], 2)   # det = -2 never vanishes: no drop
    []
    >>> unrefuted([[T**2 - 2]], [T**2 - 2, T - 1], 1)
    [t^2 - 2]
    """
    dense = [[_integral(x) for x in row] for row in rows]
    refuted: set[int] = set()
    tries = [0] * len(factors)  # primes tried with a root, per factor
    for p in primes():
        open_ = [i for i in range(len(factors)) if i not in refuted and tries[i] < _TRIES]
        if not open_:
            break
        roots = {i: found[0] for i in open_ if (found := roots_mod(factors[i], p))}
        if not roots or any(d % p == 0 for row in dense for _, d in row):
            continue
        reduced = [[flint.nmod_poly(n, p) * pow(int(d), -1, p) for n, d in row] for row in dense]
        for i, r in roots.items():
            tries[i] += 1
            if flint.nmod_mat([[int(x(r)) for x in line] for line in reduced], p).rank() >= rank:
                refuted.add(i)
    return [f for i, f in enumerate(factors) if i not in refuted]


def _integral(poly: Poly) -> tuple[flint.fmpz_poly, flint.fmpz]:
    """A polynomial in one variable as an integer polynomial and a denominator."""
    dense = univariate(poly)
    return dense.numer(), dense.denom()
