"""Numerical integration of the toolkit's polynomial systems, in double and arbitrary precision.

:func:`integrate` is the one call (the numerical-integration contract): every
engine of the one registry :data:`ENGINES` (the built-in Taylor method, a
Cauchy-product recurrence in float64 batches or mpmath at any precision, and the
optional ``dop853`` (scipy), ``heyoka`` and ``odefun`` (mpmath)) returns the same
:class:`Solution`, with the accumulated local error estimate, the drift of the
integrals and (``verify=True``) the measured global error, or raises
:class:`kovrod.core.errors.NumericalError`.  :func:`engines` lists those installed here.

>>> from kovrod.models.kirchhoff import static_system
>>> sol = integrate(static_system("1/2", 1), [0, 0, 0, 0, 0, 1], 1.0)  # a straight rod under tension
>>> sol.final.tolist()
[0.0, 0.0, 0.0, 0.0, 0.0, 1.0]
"""

from kovrod.numeric.backends import ENGINES, Engine, engines
from kovrod.numeric.driver import MAX_DPS, exact_mpf, integrate
from kovrod.numeric.lambdify import function_of, integral_functions, rhs_function
from kovrod.numeric.solution import Solution
from kovrod.numeric.taylor import compile_system, taylor_coefficients

__all__ = [
    "ENGINES",
    "MAX_DPS",
    "Engine",
    "Solution",
    "compile_system",
    "engines",
    "exact_mpf",
    "function_of",
    "integral_functions",
    "integrate",
    "rhs_function",
    "taylor_coefficients",
]
