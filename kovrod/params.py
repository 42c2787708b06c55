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

import re
from fractions import Fraction
from typing import Union

import sympy as sp

from kovrod.symbols import a as A_SYMBOL
from kovrod.symbols import b as B_SYMBOL

Exact = Union[int, Fraction, sp.Rational, str]
Param = sp.Expr  # an exact Rational, or a symbolic expression such as a or 1/a

# A plain decimal or a ratio of integers: "2", "-3", "0.25", "1/2", "1e-3", ".5"; exponents of at
# most three digits (a number like 1e99999999 would take minutes to expand exactly).
_NUMBER = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d{1,3})?(/\d+)?")


class InputError(ValueError):
    """A user-supplied value is not acceptable; the message says what was expected."""


def parse_number(text: str) -> sp.Rational:
    """Parse a decimal or a fraction exactly; nothing in ``text`` is ever executed.

    ``"0.25"`` means exactly 1/4.  Anything that is not a plain number raises
    :class:`InputError` (a ``ValueError``) with a sentence that says what was expected.

    >>> parse_number("1/2"), parse_number("2"), parse_number("1e-1")
    (1/2, 2, 1/10)
    """
    stripped = text.strip()
    if len(stripped) > 64 or not _NUMBER.fullmatch(stripped):
        raise InputError(f"expected an exact number such as 2, 1/2 or 0.25, got {text!r}")
    try:
        value = Fraction(stripped)
    except (ValueError, ZeroDivisionError):
        raise InputError(f"expected an exact number such as 2, 1/2 or 0.25, got {text!r}") from None
    return sp.Rational(value.numerator, value.denominator)


def exact(value: Exact | sp.Expr) -> sp.Rational:
    """Convert ``value`` to a sympy ``Rational`` without rounding.

    Accepts ``int``, ``Fraction``, sympy rationals and strings (parsed by
    :func:`parse_number`); refuses floats.

    >>> exact(Fraction(3, 4))
    3/4
    >>> exact(0.5)
    Traceback (most recent call last):
    ...
    TypeError: floats are not exact (0.5); pass an int, a Fraction, a sympy Rational or a string such as '1/2'
    """
    if isinstance(value, bool):
        raise TypeError("a parameter must be a number, not a bool")
    if isinstance(value, str):
        return parse_number(value)
    if isinstance(value, (int, Fraction)):
        return sp.Rational(value.numerator, value.denominator)
    if isinstance(value, sp.Rational):
        return value
    if isinstance(value, (float, sp.Float)):
        raise TypeError(
            f"floats are not exact ({value}); pass an int, a Fraction, a sympy "
            "Rational or a string such as '1/2'"
        )
    raise TypeError(f"expected an exact number, got {type(value).__name__} {value!r}")


def parameter(value: Exact | sp.Expr | None, name: str, symbol: sp.Symbol) -> Param:
    """``symbol`` when ``value`` is None, a symbolic expression unchanged, else an exact rational.

    >>> parameter(None, "c", A_SYMBOL), parameter("-1/2", "c", A_SYMBOL), parameter(1 / A_SYMBOL, "c", A_SYMBOL)
    (a, -1/2, 1/a)
    """
    if value is None:
        return symbol
    if isinstance(value, sp.Expr) and value.free_symbols:
        if value.has(sp.Float):
            raise TypeError(f"{name} must be exact, got {value}")
        return value
    return exact(value)


def positive(value: Exact | sp.Expr | None, name: str, symbol: sp.Symbol) -> Param:
    """Like :func:`parameter`, and a number must be positive.

    >>> positive("3", "a", A_SYMBOL), positive(None, "a", A_SYMBOL)
    (3, a)
    """
    number = parameter(value, name, symbol)
    if number.is_number and number <= 0:
        raise InputError(f"{name} must be positive, got {number}")
    return number


def stiffness(a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None) -> tuple[Param, Param]:
    """The stiffness ratios ``(a, b)``: exact positive rationals, or symbols where omitted.

    >>> stiffness(1, "1/2")
    (1, 1/2)
    >>> stiffness(0, 1)
    Traceback (most recent call last):
    ...
    kovrod.params.InputError: a must be positive, got 0
    """
    return positive(a, "a", A_SYMBOL), positive(b, "b", B_SYMBOL)


def fold(a: Exact, b: Exact) -> tuple[sp.Rational, sp.Rational]:
    """Fold ``(a, b)`` into the fundamental domain ``0 < a <= 1``.

    Swapping d1 and d2 maps the rod with ratios ``(a, b)`` onto the rod with
    ``(1/a, b/a)`` (proved by :func:`kovrod.kirchhoff.swap_check`).

    >>> fold(4, 1)
    (1/4, 1/4)
    """
    a_value, b_value = stiffness(a, b)
    if a_value > 1:
        return 1 / a_value, b_value / a_value
    return a_value, b_value


__all__ = ["InputError", "exact", "parameter", "fold", "parse_number", "positive", "stiffness"]
