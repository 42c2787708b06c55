"""Exact linear algebra over Q[t] and Q[a, b] (python-flint): null spaces over Q(t), determinants.

Null spaces are read off the reduced row echelon form (one vector per free
column, the free coordinate 1), over Q (``fmpq_mat``) or over Q(t) by
fraction-free elimination on dense ``fmpq_poly``; determinants of matrices
over Q[a, b] come from integer determinants at integer nodes and exact
interpolation, on degree bounds from Leibniz' formula.

>>> import flint
>>> rational_nullspace(flint.fmpq_mat([[1, 2, 3]]))
[[-2, 1, 0], [-3, 0, 1]]
>>> from kovrod.core.poly import context
>>> A, B = context(("a", "b")).gens()
>>> bivariate_det([[A, B], [B, A]], (2, 2))
a^2 - b^2
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cache

import flint

from kovrod.core.errors import InternalError
from kovrod.core.poly import Poly, nullspace, univariate


def rational_nullspace(matrix: flint.fmpq_mat) -> list[list[flint.fmpq]]:
    """The null space basis read off the reduced row echelon form: one vector per free column, in order."""
    reduced, rank = matrix.rref()
    n = matrix.ncols()
    pivots = []
    for i in range(rank):
        pivots.append(next(j for j in range(n) if reduced[i, j] != 0))
    basis = []
    for f in (j for j in range(n) if j not in pivots):
        vector = [flint.fmpq(0)] * n
        vector[f] = flint.fmpq(1)
        for i, p in enumerate(pivots):
            vector[p] = -reduced[i, f]
        basis.append(vector)
    return basis


def polynomial_nullspace(rows: list[list[Poly]], n: int, one: Poly) -> list[list[tuple[Poly, Poly]]]:
    """The null space over Q(t) of a matrix over Q[t], one vector per free column, in order.

    The vectors are those of :func:`rational_nullspace` over Q(t) (read off
    the reduced row echelon form), as ``(numerator, denominator)`` pairs; ``n``
    is the number of columns, ``one`` the unit of Q[t].  At ``t = 5/7`` the
    exact rank ``r`` bounds the rank over Q(t) from below and gives ``r``
    independent rows: if ``r = n`` the null space is zero; otherwise the null
    space of those rows (dimension ``n - r``) is computed and each other row is
    checked to vanish on it exactly, which proves it is the null space of the
    whole matrix (same null space, same row space, same echelon form).  If a
    check fails (``5/7`` is a point where the rank drops) the whole matrix is
    eliminated.
    """
    ctx = one.context()
    dense = [[univariate(x) for x in r] for r in rows if any(r)]
    basis = None
    if dense:
        at = flint.fmpq_mat([[x(flint.fmpq(5, 7)) for x in r] for r in dense])
        transposed, rank = at.transpose().rref()
        if rank == n:
            return []
        independent = [next(j for j in range(len(dense)) if transposed[i, j] != 0) for i in range(rank)]
        basis = echelon_nullspace([dense[i] for i in independent], n)
        others = [r for i, r in enumerate(dense) if i not in independent]
        if not all(_annihilates(r, cleared) for cleared in map(_cleared, basis) for r in others):
            basis = None
    if basis is None:
        basis = echelon_nullspace(dense, n)
    return [[(_sparse(x, ctx), _sparse(d, ctx)) for x, d in vector] for vector in basis]


def _cleared(vector: list[tuple[flint.fmpq_poly, flint.fmpq_poly]]) -> list[flint.fmpq_poly]:
    """The vector ``numerator_j / denominator_j`` times the lcm of its (few distinct) denominators."""
    distinct: list[flint.fmpq_poly] = []
    for _, d in vector:
        if d not in distinct:
            distinct.append(d)
    common = flint.fmpq_poly([1])
    for d in distinct:
        common = common * d // common.gcd(d)
    return [x * (common // d) if x else x for x, d in vector]


def _annihilates(row: list[flint.fmpq_poly], cleared: list[flint.fmpq_poly]) -> bool:
    """Whether the row vanishes on a vector (given with denominators cleared), exactly."""
    return not sum((x * y for x, y in zip(row, cleared) if x and y), flint.fmpq_poly([]))


def echelon_nullspace(rows: list[list[flint.fmpq_poly]], n: int) -> list[list[tuple[flint.fmpq_poly, flint.fmpq_poly]]]:
    """The null space of a matrix over Q[t] (dense rows) read off its reduced echelon form over Q(t):
    :func:`kovrod.core.poly.nullspace` on dense ``fmpq_poly``, as ``(numerator, denominator)`` pairs."""
    return [[(f.num, f.den) for f in vector] for vector in nullspace(rows, n, flint.fmpq_poly([1]))]


def _sparse(p: flint.fmpq_poly, ctx: flint.fmpq_mpoly_ctx) -> Poly:
    """A dense ``fmpq_poly`` back in the one-variable context ``ctx``."""
    return ctx.from_dict({(k,): c for k, c in enumerate(p.coeffs()) if c})


def degree_bound(matrix: list[list[Poly]], variable: int, size: int) -> int:
    """A bound on the degree in one variable of every ``size``-minor (Leibniz): the largest sum of the
    degrees of ``size`` non-zero entries in distinct rows and distinct columns, the degree of a term of
    some minor's expansion (0 if no minor has a non-zero term).

    It is a maximum-weight matching of ``size`` edges between rows and columns, solved exactly as an
    assignment problem (:func:`_assignment`) on the matrix bordered by ``rows - size`` free columns and
    ``columns - size`` free rows: each real row not in the matching takes a free column, each real
    column a free row.  It is never larger than the sum of the ``size`` largest row (or column) degrees.

    >>> from kovrod.core.poly import context
    >>> A, B = context(("a", "b")).gens()
    >>> degree_bound([[A**3, A], [A, A**0], [A**0, A**0]], 0, 2), degree_bound([[A**3, B]], 0, 1)
    (3, 3)
    """
    m = len(matrix)
    n = len(matrix[0]) if matrix else 0
    if not 0 <= size <= min(m, n):
        raise InternalError(f"no {size}-minors in a {m} x {n} matrix")
    degrees = [[int(x.degrees()[variable]) if x else None for x in row] for row in matrix]
    forbidden = 2 * (1 + sum(d for row in degrees for d in row if d is not None))  # dearer than any matching
    order = m + n - size
    cost = [[(forbidden if degrees[i][j] is None else -degrees[i][j]) if j < n else 0 for j in range(order)]
            if i < m else [0] * n + [forbidden] * (m - size) for i in range(order)]
    total = _assignment(cost)
    return 0 if total > forbidden // 2 else -total


def _assignment(cost: list[list[int]]) -> int:
    """The least total cost of a perfect matching of rows to columns of a square integer matrix
    (Kuhn-Munkres, the Hungarian method with potentials, O(n^3)).

    >>> _assignment([[4, 1, 3], [2, 0, 5], [3, 2, 2]])
    5
    """
    n = len(cost)
    infinity = float("inf")
    u, v = [0] * (n + 1), [0] * (n + 1)
    owner, way = [0] * (n + 1), [0] * (n + 1)  # owner[j]: the row matched to column j (1-based, 0 = none)
    for i in range(1, n + 1):
        owner[0], column = i, 0
        least, used = [infinity] * (n + 1), [False] * (n + 1)
        while owner[column]:
            used[column] = True
            row, delta, best = owner[column], infinity, 0
            for j in range(1, n + 1):
                if not used[j]:
                    reduced = cost[row - 1][j - 1] - u[row] - v[j]
                    if reduced < least[j]:
                        least[j], way[j] = reduced, column
                    if least[j] < delta:
                        delta, best = least[j], j
            for j in range(n + 1):
                if used[j]:
                    u[owner[j]] += delta
                    v[j] -= delta
                else:
                    least[j] -= delta
            column = best
        while column:
            previous = way[column]
            owner[column] = owner[previous]
            column = previous
    return sum(cost[owner[j] - 1][j - 1] for j in range(1, n + 1))


def bivariate_det(matrix: list[list[Poly]], bounds: tuple[int, int]) -> Poly:
    """The determinant of a square matrix over Q[a, b], by evaluation in ``a`` and interpolation.

    Each row is scaled to integer coefficients (the determinant is divided by
    the scales at the end) and the matrix written as ``sum C_ij a^i b^j`` with
    integer matrices ``C_ij``.  At ``a = 1, 2, ...`` (one node more than the
    degree bound in ``a``, ``bounds[0]``) and ``b = 1, 2, ...`` (one node more
    than ``bounds[1]``) the integer determinants (flint) are interpolated in
    ``b``, then each coefficient in ``b`` in ``a``.
    """
    n = len(matrix)
    coefficients: dict[tuple[int, int], list[list[int]]] = {}
    scale = flint.fmpq(1)
    for r, row in enumerate(matrix):
        common = flint.fmpz(1)
        for x in row:
            for c in x.coeffs():
                common = common.lcm(c.denominator)
        scale *= common
        for col, x in enumerate(row):
            for (i, j), c in x.terms():
                block = coefficients.setdefault((int(i), int(j)), [[0] * n for _ in range(n)])
                block[r][col] = int(c.numerator * (common // c.denominator))
    by_b: dict[int, list[tuple[int, flint.fmpz_mat]]] = {}
    for (i, j), block in sorted(coefficients.items()):
        by_b.setdefault(j, []).append((i, flint.fmpz_mat(block)))
    zero = flint.fmpz_mat(n, n)
    nodes, b_nodes = ([1 + k for k in range(bound + 1)] for bound in bounds)
    dets = []  # dets[l][k]: the determinant at (a, b) = (nodes[k], b_nodes[l])
    for node in nodes:
        in_b = {j: sum((c * node**i for i, c in blocks), zero) for j, blocks in by_b.items()}
        dets.append([sum((c * b0**j for j, c in in_b.items()), zero).det() for b0 in b_nodes])
    in_b_coefficients = interpolate(b_nodes, flint.fmpq_mat(dets).transpose())  # [j, k]: of b^j at a = nodes[k]
    coefficients = interpolate(nodes, in_b_coefficients.transpose())  # [i, j]: of a^i b^j
    terms = {(i, j): coefficients[i, j] / scale for i in range(coefficients.nrows())
             for j in range(coefficients.ncols()) if coefficients[i, j]}
    return matrix[0][0].context().from_dict(terms)


def interpolate(nodes: Sequence[int], values: flint.fmpq_mat) -> flint.fmpq_mat:
    """The coefficients of the polynomials of degree ``< len(nodes)`` through ``(nodes, column)``, one
    column of ``values`` (rows: the nodes) each, exactly: the inverse of the Vandermonde matrix times
    ``values`` on flint (row ``i`` of the result: the coefficients of ``x^i``).  The inverse depends on
    the nodes alone and is computed once for each set of nodes; a product by it costs several times less
    than a solve with the many large right-hand sides of :func:`bivariate_det`.

    >>> tuple(interpolate([1, 2, 3], flint.fmpq_mat([[2], [5], [10]])).entries())  # x^2 + 1
    (1, 0, 1)
    """
    return _inverse_vandermonde(tuple(nodes)) * values


@cache
def _inverse_vandermonde(nodes: tuple[int, ...]) -> flint.fmpq_mat:
    """The inverse of the Vandermonde matrix ``(x^j)`` of distinct integer ``nodes`` (cached)."""
    return flint.fmpq_mat([[flint.fmpq(x) ** i for i in range(len(nodes))] for x in nodes]).inv()
