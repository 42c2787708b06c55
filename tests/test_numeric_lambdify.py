"""Lambdified right-hand sides (cse first): each arithmetic on its own, against hand-evaluated values."""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
import sympy as sp

from kovrod.models.kirchhoff import static_system
from kovrod.numeric import function_of, integral_functions, rhs_function
from kovrod.models.poisson import hamiltonian

# The static rod (a, b) = (1/3, 1) at k = (1, 2, 3), g = (1/2, 1/3, 2).  By hand from the derived field
# k1' = (a - b) k2 k3 + g2 = (-2/3)(6) + 1/3 = -11/3,   k2' = ((b - 1) k1 k3 - g1)/a = -(1/2)(3) = -3/2,
# k3' = (1 - a) k1 k2 / b = (2/3)(2) = 4/3,             g1' = k3 g2 - k2 g3 = 1 - 4 = -3,
# g2' = k1 g3 - k3 g1 = 2 - 3/2 = 1/2,                  g3' = k2 g1 - k1 g2 = 1 - 1/3 = 2/3.
STATE = (1, 2, 3, sp.Rational(1, 2), sp.Rational(1, 3), 2)
EXPECTED = (sp.Rational(-11, 3), sp.Rational(-3, 2), sp.Rational(4, 3), -3, sp.Rational(1, 2), sp.Rational(2, 3))


def test_math_arithmetic():
    """Python floats in, Python floats out, within rounding of the hand values."""
    f = rhs_function(static_system("1/3", 1), "math")
    values = f([float(v) for v in STATE])
    assert all(isinstance(v, float) for v in values)
    assert all(math.isclose(v, float(e), rel_tol=1e-14) for v, e in zip(values, EXPECTED))


def test_numpy_arithmetic_is_vectorised_with_parameters():
    """With the symbolic system and per-trajectory (a, b), one call evaluates a batch; at (1/3, 1) it gives
    the hand values, and at (1/2, 1) k1' = -(1/2)(6) + 1/3 = -8/3 (the other entries by the same rule)."""
    f = rhs_function(static_system(), "numpy")
    x = [np.full(2, float(v)) for v in STATE]
    values = f(x, [np.array([1 / 3, 0.5]), np.array([1.0, 1.0])])
    assert all(v.shape == (2,) for v in values)
    np.testing.assert_allclose([v[0] for v in values], [float(e) for e in EXPECTED], rtol=1e-14)
    assert math.isclose(values[0][1], -8 / 3, rel_tol=1e-14)


def test_mpmath_arithmetic_keeps_rationals_exact_at_the_working_precision():
    """At 50 digits k1' = -11/3 to 50 digits: the coefficient 1/3 is not rounded to a double."""
    f = rhs_function(static_system("1/3", 1), "mpmath")
    with mpmath.workdps(50):
        values = f([mpmath.mpf(v.p) / v.q if isinstance(v, sp.Rational) else mpmath.mpf(v) for v in map(sp.Rational, STATE)])
        assert abs(values[0] - mpmath.mpf(-11) / 3) < mpmath.mpf(10) ** -48
        assert abs(values[2] - mpmath.mpf(4) / 3) < mpmath.mpf(10) ** -48


def test_constants_broadcast_and_integrals():
    """A constant entry is broadcast to the batch; H = (k1^2 + a k2^2 + b k3^2)/2 + g3 at the state above
    with (a, b) = (1/3, 1) is (1 + 4/3 + 9)/2 + 2 = 23/3."""
    x = sp.Symbol("x")
    f = function_of([x, sp.Integer(2)], [x], arithmetic="numpy")
    assert f([np.zeros(3)])[1].tolist() == [2.0, 2.0, 2.0]
    h = integral_functions({"H": hamiltonian("1/3", 1)}, static_system("1/3", 1), "math")
    assert math.isclose(h([float(v) for v in STATE])[0], 23 / 3, rel_tol=1e-14)


def test_refusals():
    """An unknown arithmetic and stray symbols are refused with a sentence."""
    x, y = sp.symbols("x y")
    with pytest.raises(ValueError, match="arithmetic must be one of"):
        function_of([x], [x], arithmetic="fortran")
    with pytest.raises(ValueError, match="neither variables nor parameters: \\['y'\\]"):
        function_of([x * y], [x])
