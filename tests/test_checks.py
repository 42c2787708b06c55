"""Check records: proved / refuted / undecided, each with its witness."""

import pytest
import sympy as sp

from kovrod.core.checks import Check, identity_check, numeric_witness, rational_witness, summary

x, y = sp.symbols("x y")
r = sp.Symbol("r", positive=True)


def test_identity_proved_with_agreeing_numeric_witness():
    check = identity_check("equivalent", ["demo"], "(x+y)^3 expands", [(x + y) ** 3 - (x**3 + 3 * x**2 * y + 3 * x * y**2 + y**3)])
    assert check.status == "proved" and check.method == "symbolic"
    assert check.numeric.agrees and check.consistent


def test_identity_refuted_with_exact_witness_that_really_fails():
    residual = x**2 - x * y
    check = identity_check("equivalent", ["demo"], "x^2 = xy", [residual])
    assert check.status == "refuted"
    point = {sp.Symbol(k): sp.Rational(v) for k, v in check.witness.items()}
    assert residual.subs(point) != 0
    assert check.numeric.agrees


def test_positive_symbols_get_positive_witnesses():
    check = identity_check("equivalent", ["demo"], "r = 1", [r - 1])
    assert sp.Rational(check.witness["r"]) > 0


def test_non_rational_identity_is_undecided_not_guessed():
    """sin^2 + cos^2 - 1 is zero, but it is not a rational function: canonical forms cannot decide."""
    check = identity_check("equivalent", ["demo"], "trig", [sp.sin(x) ** 2 + sp.cos(x) ** 2 - 1])
    assert check.status == "undecided" and check.method == "numeric"


def test_non_rational_non_identity_is_refuted_numerically():
    check = identity_check("equivalent", ["demo"], "sin = cos", [sp.sin(x) - sp.cos(x)])
    assert check.status == "refuted" and check.method == "numeric"


def test_numeric_witness_is_reproducible_and_respects_sample():
    first = numeric_witness([x - y], True, seed="s")
    assert first == numeric_witness([x - y], True, seed="s")
    assert not first.agrees
    assert numeric_witness([x - y], True, seed="s", sample={y: 0}).agrees is False
    assert numeric_witness([x * 0], True).agrees


def test_rational_witness_avoids_poles_and_zeros():
    point = rational_witness((x - 1) / (x - 2), [x])
    assert point[x] not in (1, 2)


def test_check_validates_status_and_counts():
    with pytest.raises(ValueError, match="status must be one of"):
        Check("k", ("s",), "c", "maybe", "symbolic", "")
    checks = [identity_check("e", ["d"], "c", [x - x]), identity_check("e", ["d"], "c", [x])]
    assert summary(checks) == {"proved": 1, "refuted": 1, "undecided": 0}


def test_a_witness_of_one_string_is_refused_not_read_character_by_character():
    """numeric_witness('nan', True) evaluated the symbols n, a, n and answered 'max |residual| 1.34'."""
    from kovrod.core.checks import numeric_witness
    from kovrod.core.errors import InputError

    with pytest.raises(InputError, match="expected a list of expressions"):
        numeric_witness("nan", True)
    assert numeric_witness(["k1 - k1"], True).agrees
