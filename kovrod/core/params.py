"""Exact parameters: strict parsing of user text, validation, and the fundamental domain.

Parameters enter the symbolic core as sympy ``Rational`` numbers or stay as the
symbols ``a``, ``b`` (``None`` means "keep symbolic").  Floats are refused: a
float such as ``0.1`` is not the number the user meant, and a converter that
would round must refuse instead.

>>> parse_number("0.25")
1/4
>>> stiffness("1/2", None)
(1/2, b)
>>> fold(2, 2)
(1/2, 1)
"""

from __future__ import annotations

import functools
import inspect
import numbers
import operator
import re
import sys
from collections.abc import Callable, MutableMapping
from fractions import Fraction
from typing import Any, Union

import sympy as sp

from kovrod.core.errors import InputError
from kovrod.core.symbols import a as A_SYMBOL
from kovrod.core.symbols import b as B_SYMBOL
from kovrod.core.symbols import c as C_SYMBOL
from kovrod.core.symbols import K0 as K0_SYMBOLS

Exact = Union[int, Fraction, sp.Rational, str]
Param = sp.Expr  # an exact Rational, or a symbolic expression such as a or 1/a

# A plain decimal or a ratio of integers: "2", "-3", "0.25", "1/2", "1e-3", ".5" (ASCII digits only).
_NUMBER = re.compile(r"([+-]?)([0-9]*)(?:\.([0-9]*))?(?:[eE]([+-]?[0-9]+))?(?:/([0-9]+))?", re.ASCII)

# The most digits an exact parameter may have, numerator and denominator together as written, decimal
# exponent included ("1e-3" is 1/1000: 1 + 4 digits; "25" has 2: no denominator is written).  Beyond it
# exact arithmetic slows without bound.
MAX_DIGITS = 60

MAX_WEIGHT = 8
"""The largest weight of the polynomial search over a line or the whole ``(a, b)`` plane (API and CLI)."""
MAX_WEIGHT_AT_A_POINT = 9
"""The largest weight of the polynomial search at an exact point (API and CLI)."""
_MAX_TEXT = 10_000
_ECHO = 40


def echo(text: str, limit: int = _ECHO) -> str:
    """``text`` quoted for an error message, cut to about ``limit`` characters.

    >>> echo("1/2")
    "'1/2'"
    >>> echo("9" * 100)
    "'9999999999999999999999999999999999999...' (100 characters)"
    """
    if len(text) <= limit:
        return repr(text)
    return f"{text[:limit - 3] + '...'!r} ({len(text)} characters)"


def printable(value: Any, render: Callable[[Any], str] = str) -> str:
    """``render(value)``, or :class:`InputError` when ``value`` holds an integer too long for Python to
    print (more than ``sys.get_int_max_str_digits()`` digits) instead of a ``ValueError`` from deep inside.

    >>> printable(sp.Rational(1, 3))
    '1/3'
    >>> printable(sp.Integer(10) ** 5000)
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: an Integer holds a number of more than 4300 digits, too large to print or check; pass a smaller one
    """
    try:
        return render(value)
    except ValueError as error:
        if "integer string conversion" not in str(error):
            raise
    article = "an" if type(value).__name__[:1] in "AEIOU" else "a"
    raise InputError(f"{article} {type(value).__name__} holds a number of more than {sys.get_int_max_str_digits()} "
                     "digits, too large to print or check; pass a smaller one")


def _expected(text: str) -> InputError:
    return InputError(f"expected an exact number such as 2, 1/2 or 0.25, got {echo(text)}")


def parse_number(text: str) -> sp.Rational:
    """Parse a decimal or a fraction exactly; nothing in ``text`` is ever executed.

    ``"0.25"`` means exactly 1/4.  Anything that is not a plain number in ASCII digits raises
    :class:`InputError` (a ``ValueError``) with a sentence that says what was expected; so does a
    number of more than :data:`MAX_DIGITS` digits (counted before any arithmetic is done).

    >>> parse_number("1/2"), parse_number("2"), parse_number("1e-1")
    (1/2, 2, 1/10)
    >>> parse_number("1e999")
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: an exact number has at most 60 digits (numerator and denominator together, decimal exponent included); this one has 1000: '1e999'
    """
    if not isinstance(text, str):
        raise InputError(f"expected an exact number as a string such as '1/2', got {type(text).__name__}")
    stripped = text.strip()
    match = _NUMBER.fullmatch(stripped) if len(stripped) <= _MAX_TEXT else None
    if match is None or not (match.group(2) or match.group(3)):
        raise _expected(text)
    sign, whole, fraction, exponent, denominator = match.groups()
    mantissa = ((whole or "") + (fraction or "")).lstrip("0")
    shift = int(exponent or "0") - len(fraction or "") if len(exponent or "") < 19 else None
    if shift is None:
        size = f"more than {10**18}"
    else:
        shift = shift if mantissa else 0
        # the denominator counts when written ("/7") or implied by a decimal point or exponent (1/1000)
        below = len((denominator or "1").lstrip("0") or "0") + max(-shift, 0) if denominator or shift < 0 else 0
        count = max(len(mantissa), 1) + max(shift, 0) + below
        size = str(count) if count > MAX_DIGITS else ""
    if size:
        raise InputError(f"an exact number has at most {MAX_DIGITS} digits (numerator and denominator together, "
                         f"decimal exponent included); this one has {size}: {echo(text)}")
    if denominator is not None and int(denominator) == 0:
        raise InputError(f"expected an exact number such as 2, 1/2 or 0.25, got {echo(text)} (a zero denominator)")
    value = sp.Rational(int(mantissa or "0") * 10 ** max(shift, 0),
                        int(denominator or "1") * 10 ** max(-shift, 0))
    return -value if sign == "-" else value


def exact(value: Exact | sp.Expr) -> sp.Rational:
    """Convert ``value`` to a sympy ``Rational`` without rounding.

    Accepts ``int`` (and exact integer types such as ``numpy.int64``), ``Fraction``, sympy
    rationals and strings (parsed by :func:`parse_number`); refuses floats with an
    :class:`InputError` that says what to pass.

    >>> import numpy as np
    >>> exact(Fraction(3, 4)), exact(np.int64(-3))
    (3/4, -3)
    >>> exact(0.5)
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: floats are not exact (0.5); pass an int, a Fraction, a sympy Rational or a string such as '1/2'
    """
    np = sys.modules.get("numpy")  # a numpy scalar implies numpy is imported: not imported here (90 ms)
    if isinstance(value, bool) or (np is not None and isinstance(value, np.bool_)):
        raise InputError("a parameter must be a number, not a bool")
    if isinstance(value, str):
        return parse_number(value)
    if isinstance(value, numbers.Integral):
        return sp.Integer(operator.index(value))
    if isinstance(value, Fraction):
        return sp.Rational(value.numerator, value.denominator)
    if isinstance(value, sp.Rational):
        return value
    if isinstance(value, (float, sp.Float)) or (np is not None and isinstance(value, np.floating)):
        raise InputError(
            f"floats are not exact ({value}); pass an int, a Fraction, a sympy "
            "Rational or a string such as '1/2'"
        )
    shown = echo(printable(value))
    raise InputError(f"expected an exact number (an int, a Fraction, a sympy Rational or a string such as '1/2'), "
                     f"got {type(value).__name__} {shown}")


def parameter(value: Exact | sp.Expr | None, name: str, symbol: sp.Symbol) -> Param:
    """``symbol`` when ``value`` is None, a symbolic expression unchanged, else an exact rational.

    >>> parameter(None, "c", A_SYMBOL), parameter("-1/2", "c", A_SYMBOL), parameter(1 / A_SYMBOL, "c", A_SYMBOL)
    (a, -1/2, 1/a)
    """
    if value is None:
        return symbol
    if isinstance(value, sp.Expr) and value.free_symbols:
        if value.has(sp.Float):
            raise InputError(f"{name} must be exact, got {echo(str(value))}")
        # a plain Symbol("a") is kovrod's a (positive), Symbol("k01") its k01: match the shared parameters by name
        own = {x.name: x for x in (A_SYMBOL, B_SYMBOL, C_SYMBOL, *K0_SYMBOLS)}
        return value.xreplace({x: own[x.name] for x in value.free_symbols if x.name in own and x != own[x.name]})
    return exact(value)


def positive(value: Exact | sp.Expr | None, name: str, symbol: sp.Symbol) -> Param:
    """Like :func:`parameter`, and a number must be positive.

    >>> positive("3", "a", A_SYMBOL), positive(None, "a", A_SYMBOL)
    (3, a)
    """
    number = parameter(value, name, symbol)
    if number.is_number and number <= 0:
        raise InputError(f"{name} must be positive, got {printable(number)}")
    return number


def speed(value: Exact | sp.Expr | None = None) -> Param:
    """The wave speed ``c``: the symbol when omitted, else an exact rational with ``c^2 != 1``.

    At ``c^2 = 1`` the effective bending stiffness ``1 - c^2`` of a travelling wave vanishes
    and the travelling-wave equations cannot be solved for ``k'``.

    >>> speed("1/2"), speed(None)
    (1/2, c)
    >>> speed(-1)
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: the wave speed must satisfy c^2 != 1 (the bending stiffness 1 - c^2 of the wave vanishes there), got c = -1
    """
    number = parameter(value, "the wave speed", C_SYMBOL)
    if number.is_number and number**2 == 1:
        raise InputError(f"the wave speed must satisfy c^2 != 1 (the bending stiffness 1 - c^2 of the wave "
                         f"vanishes there), got c = {number}")
    return number


def stiffness(a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None) -> tuple[Param, Param]:
    """The stiffness ratios ``(a, b)``: exact positive rationals, or symbols where omitted.

    >>> stiffness(1, "1/2")
    (1, 1/2)
    >>> stiffness(0, 1)
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: a must be positive, got 0
    """
    return positive(a, "a", A_SYMBOL), positive(b, "b", B_SYMBOL)


def fold(a: Exact, b: Exact) -> tuple[sp.Rational, sp.Rational]:
    """Fold ``(a, b)`` into the fundamental domain ``0 < a <= 1``.

    Swapping d1 and d2 maps the rod with ratios ``(a, b)`` onto the rod with
    ``(1/a, b/a)`` (proved by :func:`kovrod.models.kirchhoff.swap_check`).  A symbolic ``b`` stays the
    original one: the folded twisting ratio is the expression ``b/a`` in it.

    >>> fold(4, 1), fold(3, None)
    ((1/4, 1/4), (1/3, b/3))
    """
    a_value, b_value = stiffness(a, b)
    if a_value > 1:
        return 1 / a_value, b_value / a_value
    return a_value, b_value


# The annotations of the positions that take an exact number, also as text ("1/2").
_NUMBERS = ("Param", "Exact", "sp.Rational")


def _numbers(signature: inspect.Signature) -> tuple[str, ...]:
    return tuple(p.name for p in signature.parameters.values() if p.annotation in _NUMBERS)


def _read(arguments: MutableMapping[str, Any], names: tuple[str, ...]) -> None:
    for name in names:
        if isinstance(arguments.get(name), str):
            arguments[name] = exact(arguments[name])


def reads_numbers(function: Callable[..., Any]) -> Callable[..., Any]:
    """``function`` with each argument annotated ``Param``, ``Exact`` or ``sp.Rational`` that arrives as text
    read by :func:`exact` (the one parser of numbers) first: ``"1/2"`` is 1/2, ``"k1"`` one InputError saying
    what to pass, never a raw sympy error from deeper down.

    >>> @reads_numbers
    ... def double(a_value: Param) -> Param:
    ...     return 2 * a_value
    >>> double("1/4"), double(A_SYMBOL)
    (1/2, 2*a)
    >>> double("k1")
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: expected an exact number such as 2, 1/2 or 0.25, got 'k1'
    """
    signature = inspect.signature(function)
    names = _numbers(signature)

    @functools.wraps(function)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        bound = signature.bind(*args, **kwargs)
        _read(bound.arguments, names)
        return function(*bound.args, **bound.kwargs)

    return wrapper


def derived_once(function: Callable[..., Any], prepare: Callable[[MutableMapping[str, Any]], None] | None = None
                 ) -> Callable[..., Any]:
    """``function`` cached on its bound arguments with the defaults filled in (``prepare`` may first
    rewrite them in place, e.g. parse user values), so ``f()`` and ``f(a, b)`` are one derivation, not
    two (``functools.cache`` keys on the arguments as passed).  Dict results are returned as copies, so
    the cache cannot be mutated.  Numbers given as text are read first, as by :func:`reads_numbers`.

    >>> calls = []
    >>> @derived_once
    ... def square(x=3):
    ...     calls.append(x)
    ...     return x * x
    >>> square(), square(3), square(x=3), calls
    (9, 9, 9, [3])
    """
    signature = inspect.signature(function)
    names = _numbers(signature)
    body = functools.cache(function)

    @functools.wraps(function)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        bound = signature.bind(*args, **kwargs)
        bound.apply_defaults()
        _read(bound.arguments, names)
        if prepare is not None:
            prepare(bound.arguments)
        result = body(*bound.args, **bound.kwargs)
        return dict(result) if isinstance(result, dict) else result

    return wrapper


def count(value: object, name: str, least: int, most: int | None = None) -> int:
    """A whole number (an int or a numpy integer, not a bool) from ``least`` to ``most``.

    >>> count(3, "points", 1)
    3
    >>> count(True, "count", 1, 10)
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: count must be an integer from 1 to 10, got True
    """
    import numpy as np

    if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < least or (
            most is not None and value > most):
        bounds = f"of at least {least}" if most is None else f"from {least} to {most}"
        raise InputError(f"{name} must be an integer {bounds}, got {value!r}")
    return int(value)


def weight(value: object, at_point: bool, name: str = "the weight") -> int:
    """The weight of the polynomial search: an integer from 1 to :data:`MAX_WEIGHT_AT_A_POINT` at an exact
    point, to :data:`MAX_WEIGHT` over a line or the plane (the linear algebra grows fast with it); an int or
    an exact string such as ``"4"`` (ASCII digits).  The one bound for the API and the command line.

    >>> weight("4", True)
    4
    >>> weight(10, True)
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: the weight must be an integer from 1 to 9 at a point (a and b numbers), 1 to 8 over a line or the plane; got 10
    """
    if isinstance(value, str) and not (value.strip().isascii() and value.strip().isdigit()):
        raise InputError(f"{name} must be an integer written in the digits 0-9, got {value!r}")
    try:
        number = exact(value)
    except InputError as error:
        raise InputError(f"{name} must be an integer: {error}") from None
    if not number.is_integer or not 1 <= number <= (MAX_WEIGHT_AT_A_POINT if at_point else MAX_WEIGHT):
        raise InputError(f"{name} must be an integer from 1 to {MAX_WEIGHT_AT_A_POINT} at a point (a and b "
                         f"numbers), 1 to {MAX_WEIGHT} over a line or the plane; got {number}")
    return int(number)


def seconds(value: object, name: str = "the budget") -> float:
    """A budget in CPU seconds: a finite non-negative number (int, float, Fraction, Rational, or an exact
    string such as ``"5"``).

    >>> seconds("5"), seconds(0.5)
    (5.0, 0.5)
    >>> seconds(-1)
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: the budget must be a finite non-negative number of seconds, got -1
    """
    import math

    if isinstance(value, float) and not isinstance(value, bool):
        number = value
    else:
        try:
            number = float(exact(value))
        except InputError as error:
            raise InputError(f"{name} must be a number of seconds: {error}") from None
    if not (math.isfinite(number) and number >= 0):
        raise InputError(f"{name} must be a finite non-negative number of seconds, got {value}")
    return number


__all__ = ["MAX_DIGITS", "MAX_WEIGHT", "MAX_WEIGHT_AT_A_POINT", "count", "derived_once", "echo", "exact",
           "fold", "parameter", "parse_number", "positive", "printable", "reads_numbers", "seconds", "stiffness",
           "weight"]
