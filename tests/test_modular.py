"""Tests of kovrod.algebra.modular: reductions modulo primes only ever refute a candidate, never prove one."""

import sympy as sp

from kovrod.algebra.modular import common_roots_refuted, primes, residue, unrefuted
from kovrod.core.poly import context


def test_primes_are_primes_below_two_to_the_61():
    """Checked with sympy's primality test, independent of flint's."""
    found = primes()
    assert len(found) == 16 and all(sp.isprime(p) and p < 2**61 for p in found)
    assert list(found) == sorted(found, reverse=True)


def test_residue_of_a_rational():
    """By hand: 3 * (1/3 mod 7) = 1 mod 7, so 1/3 = 5 mod 7; a denominator divisible by p has no residue."""
    import flint

    assert residue(flint.fmpq(1, 3), 7) == 5
    assert residue(flint.fmpq(-2, 3), 7) == 4
    assert residue(flint.fmpq(1, 14), 7) is None


def test_only_true_drops_survive_in_one_variable():
    """diag(t^2 - 2, t - 3) has rank 2 except at t = sqrt 2 and t = 3: those factors are kept; at t = 5 and
    at t = i (roots of t^2 + 1, reached modulo primes p = 1 mod 4) the rank is 2 and they are refuted."""
    (t,) = context(("t",)).gens()
    rows = [[t**2 - 2, 0 * t], [0 * t, t - 3]]
    kept = unrefuted(rows, [t**2 - 2, t - 3, t - 5, t**2 + 1], 2)
    assert [str(f) for f in kept] == ["t^2 - 2", "t - 3"]


def test_common_roots_in_a_number_field():
    """On a = sqrt 2 the polynomials b - a and b^2 - 2 share the root b = sqrt 2 (by hand): the 1 x 1 matrix
    [b - a] vanishes there (not refuted), [b + a] = 2 sqrt 2 does not (refuted); b - 1 and b^2 - a share no
    root (refuted whatever the matrix)."""
    A, B = context(("a", "b")).gens()
    assert not common_roots_refuted(A**2 - 2, [B - A, B**2 - 2], [[B - A]], 1)
    assert common_roots_refuted(A**2 - 2, [B - A, B**2 - 2], [[B + A]], 1)
    assert common_roots_refuted(A**2 - 2, [B - 1, B**2 - A], [[B - 1]], 1)
