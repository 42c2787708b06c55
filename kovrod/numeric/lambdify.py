"""Numerical functions from sympy expressions: common subexpressions first, then lambdify.

Three arithmetics (sympy's lambdify ``modules``; not integrators, those are the engines of
:data:`kovrod.numeric.ENGINES`): ``math`` (fastest for one state of Python floats), ``numpy``
(arrays: one value per trajectory) and ``mpmath`` (the current working
precision; rationals become ``mpf(p)/mpf(q)``, exact at that precision).

>>> import sympy as sp
>>> from kovrod.core.system import System
>>> x, y = sp.symbols("x y")
>>> f = rhs_function(System((x, y), (-y, x / 3)), "math")
>>> f([1.0, 2.0])
[-2.0, 0.3333333333333333]
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from functools import cache
from typing import Any, Literal

import numpy as np
import sympy as sp

from kovrod.core.parse import expression
from kovrod.core.errors import InputError
from kovrod.core.system import System

Arithmetic = Literal["math", "numpy", "mpmath"]
ARITHMETICS: tuple[str, ...] = ("math", "numpy", "mpmath")


@cache
def _compiled(expressions: tuple[sp.Expr, ...], arguments: tuple[sp.Symbol, ...], arithmetic: str) -> Callable[..., Any]:
    if arithmetic not in ARITHMETICS:
        raise InputError(f"arithmetic must be one of {ARITHMETICS}, got {arithmetic!r}")
    return sp.lambdify(arguments, list(expressions), modules=arithmetic, cse=True)


def function_of(expressions: Sequence[sp.Expr], variables: Sequence[sp.Symbol],
                parameters: Sequence[sp.Symbol] = (), arithmetic: Arithmetic = "math") -> Callable[..., list[Any]]:
    """``f(x, p=()) -> [e(x, p) for e in expressions]``, compiled once (cached) after ``cse``.

    With the ``numpy`` arithmetic ``x[i]`` may be an array (one value per trajectory);
    constant expressions are broadcast to the common shape.

    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> function_of([x**2, sp.Integer(1)], [x], arithmetic="numpy")([np.array([1.0, 2.0])])
    [array([1., 4.]), array([1., 1.])]
    """
    expressions = tuple(expression(e) for e in expressions)
    arguments = tuple(variables) + tuple(parameters)
    if not all(isinstance(x, sp.Symbol) for x in arguments):  # lambdify writes text arguments into its source
        raise InputError("variables and parameters are sympy symbols (e.g. sympy.symbols('x y')), got "
                         + ", ".join(sorted({type(x).__name__ for x in arguments if not isinstance(x, sp.Symbol)})))
    compiled = _compiled(expressions, arguments, arithmetic)
    free = set().union(*(e.free_symbols for e in expressions)) - set(arguments)
    if free:
        raise InputError(f"the expressions contain symbols that are neither variables nor parameters: "
                         f"{sorted(map(str, free))}")

    if arithmetic != "numpy":
        return lambda x, p=(): list(compiled(*x, *p))

    def vectorised(x: Sequence[Any], p: Sequence[Any] = ()) -> list[np.ndarray]:
        values = compiled(*x, *p)
        shape = np.broadcast_shapes(*(np.shape(v) for v in (*x, *p, *values)))
        return [np.broadcast_to(np.asarray(v, dtype=float), shape) for v in values]

    return vectorised


def rhs_function(system: System, arithmetic: Arithmetic = "math") -> Callable[..., list[Any]]:
    """The right-hand sides of ``system`` as ``f(x, p=())``, with ``p`` in the order of ``system.parameters``.

    >>> from kovrod.models.kirchhoff import static_system
    >>> import mpmath
    >>> f = rhs_function(static_system("1/2", 1), "mpmath")
    >>> with mpmath.workdps(30):
    ...     f([1, 1, 1, 0, 0, 0])[2]
    mpf('0.5')
    """
    return function_of(system.rhs, system.variables, system.parameters, arithmetic)


def integral_functions(integrals: Mapping[str, sp.Expr], system: System,
                       arithmetic: Arithmetic = "math") -> Callable[..., list[Any]]:
    """The functions ``integrals`` of the state (and of ``system.parameters``) as one ``f(x, p=())``."""
    return function_of(list(integrals.values()), system.variables, system.parameters, arithmetic)


__all__ = ["ARITHMETICS", "Arithmetic", "function_of", "integral_functions", "rhs_function"]
