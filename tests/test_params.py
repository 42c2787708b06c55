"""Strict parsing and validation of parameters."""

from fractions import Fraction

import numpy as np
import pytest
import sympy as sp

from kovrod.core.params import MAX_DIGITS, exact, fold, parse_number, stiffness
from kovrod.core.errors import InputError
from kovrod.core.symbols import a, b


@pytest.mark.parametrize(
    "text, value",
    [("2", sp.Integer(2)), ("1/2", sp.Rational(1, 2)), ("0.25", sp.Rational(1, 4)), ("-3", sp.Integer(-3)),
     (" 1e-1 ", sp.Rational(1, 10)), (".5", sp.Rational(1, 2)), ("10/4", sp.Rational(5, 2))],
)
def test_parse_number_is_exact(text, value):
    assert parse_number(text) == value
    assert isinstance(parse_number(text), sp.Rational)


@pytest.mark.parametrize(
    "text",
    ["abc", "", "1/0", "nan", "inf", "1/2/3", "2**3", "__import__('os').system('true')", "1_000", "0x10",
     "sqrt(2)", "1/ 2", "\u0663", "\uff11/\uff12", "\u0661.5", "1\u00b2"],
)
def test_parse_number_refuses_everything_else(text):
    with pytest.raises(InputError, match="expected an exact number"):
        parse_number(text)


@pytest.mark.parametrize("text, digits", [("1e999", 1000), ("1e-999", 1001), ("1" * 70, 70), ("9" * 61, 61),
                                          ("1" * 32 + "/" + "1" * 32, 64), ("1e99999999999999999999", "more than")])
def test_parse_number_bounds_digits_and_names_the_limit(text, digits):
    with pytest.raises(InputError, match=rf"at most {MAX_DIGITS} digits .*; this one has {digits}") as error:
        parse_number(text)  # counted from the text: no 1000-digit integer is ever built (benchmarks/refusals.py)
    assert len(str(error.value)) < 200  # the text is echoed cut to about 40 characters


def test_parse_number_accepts_up_to_the_limit():
    assert parse_number("1e-58") == sp.Rational(1, 10**58)  # 1 + 59 digits
    # as the README states it: digits as written, no implicit denominator for an integer
    assert parse_number("9" * 60) == 10**60 - 1 and parse_number("1e59") == 10**59   # 60 digits each
    assert parse_number("1/" + "9" * 58) == sp.Rational(1, 10**58 - 1)                 # 1 + 58 digits
    assert parse_number("0.000") == 0 and parse_number("0e999") == 0


def test_exact_numpy_integers_are_exact_and_numpy_floats_refused():
    assert exact(np.int64(-7)) == -7 and isinstance(exact(np.uint8(3)), sp.Integer)
    assert stiffness(np.int64(2), np.int32(1)) == (2, 1)
    with pytest.raises(InputError, match="floats are not exact"):
        exact(np.float64(0.5))
    with pytest.raises(InputError, match="bool"):
        exact(np.bool_(True))
    with pytest.raises(InputError, match="expected an exact number .an int, a Fraction"):
        exact([1, 2])


def test_exact_refuses_floats_and_accepts_exact_types():
    with pytest.raises(TypeError, match="floats are not exact"):
        exact(0.1)
    with pytest.raises(TypeError, match="floats are not exact"):
        exact(sp.Float(0.5))
    with pytest.raises(TypeError, match="bool"):
        exact(True)
    assert exact(Fraction(3, 4)) == sp.Rational(3, 4)
    assert exact(7) == 7
    assert exact("3/9") == sp.Rational(1, 3)


@pytest.mark.parametrize("a_value, message", [(0, "a must be positive, got 0"), ("-1", "a must be positive, got -1")])
def test_stiffness_must_be_positive(a_value, message):
    with pytest.raises(InputError, match=message):
        stiffness(a_value, 1)
    with pytest.raises(InputError, match=message.replace("a must", "b must")):
        stiffness(1, a_value)


def test_stiffness_keeps_omitted_parameters_symbolic():
    assert stiffness() == (a, b)
    assert stiffness(None, "2") == (a, 2)
    assert stiffness(1 / a, b / a) == (1 / a, b / a)
    with pytest.raises(TypeError, match="exact"):
        stiffness(a * sp.Float(0.5), 1)


def test_fold_maps_into_the_fundamental_domain():
    """(a, b) -> (1/a, b/a) when a > 1: (2, 2) -> (1/2, 1), the paper's second Kovalevskaya choice."""
    assert fold(2, 2) == (sp.Rational(1, 2), 1)
    assert fold("1/3", 5) == (sp.Rational(1, 3), 5)
    assert fold(1, 7) == (1, 7)


def test_plain_parameter_symbols_are_kovrods():
    """sp.Symbol("a") has no assumptions; as a stiffness it is kovrod's positive a (matched by name)."""
    plain_a, plain_b = sp.symbols("a b")
    assert stiffness(plain_a, 1 / plain_b) == (a, 1 / b)
    assert stiffness(plain_a)[0].is_positive


@pytest.mark.parametrize("text", ["6/2", "1e0", "3.0", "\uff16", " 4x"])
def test_a_weight_as_text_is_written_in_ascii_digits(text):
    """'6/2' is 3 and '1e0' is 1 as numbers, but the README's rule for --weight is an integer in ASCII digits."""
    from kovrod.core.params import weight

    with pytest.raises(InputError, match="written in the digits 0-9"):
        weight(text, True)
    assert weight(" 4 ", True) == 4
