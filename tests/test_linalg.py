"""Tests of kovrod.algebra.linalg: null spaces over Q(t) and determinants over Q[a, b]."""

import itertools
import random

import flint

from kovrod.algebra.linalg import bivariate_det, degree_bound, polynomial_nullspace, rational_nullspace
from kovrod.core.poly import ring
from kovrod.core.symbols import a, b


def test_null_space_over_q_of_t_specialises_to_the_rational_one():
    """The fraction-free null space over Q(t) evaluated at t = 7/3 equals the null space read off flint's rref
    at t = 7/3 (random matrices, some with dependent rows; 7/3 is not a root of any pivot here)."""
    T = ring((b,))
    (t,) = T.gens()
    rng = random.Random(3)
    for trial in range(30):
        height, width = rng.randint(1, 6), rng.randint(1, 7)
        rows = [[sum(rng.randint(-2, 2) * t**k for k in range(3)) if rng.random() < 0.7 else 0 * t
                 for _ in range(width)] for _ in range(height)]
        if trial % 3 == 0 and height > 1:
            rows[1] = [2 * x + t * y for x, y in zip(rows[0], rows[-1])]
        at = flint.fmpq(7, 3)
        expected = rational_nullspace(flint.fmpq_mat([[x(at) for x in row] for row in rows]))
        found = [[n(at) / d(at) for n, d in v] for v in polynomial_nullspace(rows, width, T.constant(1))]
        assert found == expected


def test_null_space_over_q_of_t_where_the_sample_point_is_a_rank_drop():
    """By hand: [[7t - 5, 0], [0, 1]] has rank 2 over Q(t) (null space 0) but rank 1 at the sample t = 5/7,
    so the rows independent there do not give the null space (e1 is refuted by the first row); and
    [[7t - 5, 7t - 5], [1, 1]] has the null space (1, -1) although its first row vanishes at 5/7."""
    T = ring((b,))
    (t,) = T.gens()
    one = T.constant(1)
    assert polynomial_nullspace([[7 * t - 5, 0 * t], [0 * t, one]], 2, one) == []
    ((first, d1), (second, d2)), = polynomial_nullspace([[7 * t - 5, 7 * t - 5], [one, one]], 2, one)
    assert (first / d1, second / d2) == (-one, one)


def test_determinant_by_interpolation_matches_the_expansion():
    """det [[a + b, a b, 1], [b^2, a, b], [1, a^2, 2]] expanded by hand (Sarrus) against the interpolated
    determinant on the Leibniz degree bounds; a matrix with dependent rows has determinant 0."""
    A, B = ring((a, b)).gens()
    m = [[A + B, A * B, A**0], [B**2, A, B], [A**0, A**2, 2 * A**0]]
    by_hand = ((A + B) * A * 2 + A * B * B * 1 + 1 * B**2 * A**2
               - 1 * A * 1 - (A + B) * B * A**2 - A * B * B**2 * 2)
    bounds = (degree_bound(m, 0, 3), degree_bound(m, 1, 3))
    assert bivariate_det(m, bounds) == by_hand
    assert not bivariate_det([[A, B], [2 * A, 2 * B]], (2, 2))


def test_degree_bound_is_the_largest_degree_of_a_leibniz_term():
    """On random sparse matrices (up to 4 x 5) the bound equals the largest degree in a of a non-zero term
    of the expansion of some size-minor, enumerated directly over row and column subsets and permutations
    (0 where there is none), and never exceeds the row-degree bound it replaced."""
    A, B = ring((a, b)).gens()
    rng = random.Random(11)
    for _ in range(60):
        m, n = rng.randint(1, 4), rng.randint(1, 5)
        rows = [[A ** rng.randint(0, 6) * B ** rng.randint(0, 2) if rng.random() < 0.6 else 0 * A
                 for _ in range(n)] for _ in range(m)]
        for size in range(min(m, n) + 1):
            terms = [sum(rows[i][j].degrees()[0] for i, j in zip(chosen, perm))
                     for chosen in itertools.combinations(range(m), size)
                     for perm in itertools.permutations(range(n), size)
                     if all(rows[i][j] for i, j in zip(chosen, perm))]
            found = degree_bound(rows, 0, size)
            assert found == max(terms, default=0)
            assert found <= sum(sorted((max((x.degrees()[0] for x in r if x), default=0) for r in rows),
                                       reverse=True)[:size])
