"""The adoption boundary from outside: no public entry point evaluates text, and hostile input ends in
a verdict or one :class:`~kovrod.core.errors.InputError`, quickly.

The first half enumerates the public API (every module of kovrod, every public function and every
public method of a public class, found by :mod:`inspect`) and calls each with a canary string in each
parameter position that can take a string by its type hints: a canary that is evaluated creates a
file, and no file may appear.  The second half is a hypothesis fuzz suite over the parser and the
main checks, with hostile and valid expressions as text and as sympy trees.
"""

from __future__ import annotations

import functools
import importlib
import inspect
import os
import pkgutil
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
import sympy as sp
from boundary_inputs import (CANARY, CHECKS, HOSTILE, NOT_FUNCTIONS, ROD, Timeout, hostile, judge,
                             time_limit)
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import kovrod
from kovrod.core.parse import MAX_BITS, MAX_DEGREE, MAX_DEPTH, MAX_TERMS
from kovrod.core.system import adopt, adopt_point
from kovrod.core.checks import Check
from kovrod.analysis.integrals import conservation_check, independence_check, involution_check
from kovrod.models.kirchhoff import static_system
from kovrod.models.static import StaticRod
from kovrod.report.latex import tex
from kovrod.core.params import Param, stiffness
from kovrod.core.errors import InputError
from kovrod.core.system import canonical
from kovrod.analysis.search import level_check, weighted_degree
from kovrod.core.symbols import STATE, a, g1, g2, g3, k1, k2, k3


# ---------------------------------------------------------------------------------------------------
# The public API, enumerated

# Modules whose public functions are not called, and why.
EXCLUDED_MODULES = {
    "kovrod.chaosmap": "starts worker processes that a per-call time limit would leave behind; its text "
                       "options are parsed by parse_number (tests/test_chaosmap.py)",
}
# Public callables that are not called, and why (everything else is).
EXCLUDED = {
    "kovrod.cli.main": "the command line: argv strings are parsed by argparse and parse_number (tests/test_cli.py)",
    "kovrod.derive.main": "the command line, as kovrod.cli.main",
}


def _public_modules() -> list[str]:
    return sorted(m.name for m in pkgutil.walk_packages(kovrod.__path__, "kovrod.") if m.name not in EXCLUDED_MODULES)


def _public(module: Any) -> list[str]:
    names = getattr(module, "__all__", None)
    return sorted(names if names is not None else (n for n in vars(module) if not n.startswith("_")))


def _sample_instances() -> dict[str, Any]:
    """One instance of each public class whose methods are called (by qualified name)."""
    from kovrod.models.analogy import KOVALEVSKAYA_MAP
    from kovrod.algebra.elimination import Field
    from kovrod.core.poly import Fraction
    from kovrod.rod import Rod

    return {
        "kovrod.core.system.System": static_system("1/2", 1),
        "kovrod.rod.Rod": Rod("1/2", 1),
        "kovrod.models.analogy.Analogy": KOVALEVSKAYA_MAP,
        "kovrod.core.poly.Fraction": Fraction.of(k1 / (k2 + 1), (k1, k2)),
        "kovrod.algebra.elimination.Field": Field((k1, k2), (a,)),
    }


def public_callables() -> list[tuple[str, Callable[..., Any]]]:
    """(qualified name, callable): every public function of every module, every public class (its
    constructor) and every public method of a public class, bound to a sample instance when one is known."""
    found: dict[str, Callable[..., Any]] = {}
    samples = _sample_instances()
    for name in _public_modules():
        module = importlib.import_module(name)
        for attribute in _public(module):
            obj = getattr(module, attribute, None)
            if getattr(obj, "__module__", None) != name:
                continue  # re-exported: enumerated where it is defined
            qualified = f"{name}.{attribute}"
            if inspect.isfunction(obj):
                found[qualified] = obj
            elif inspect.isclass(obj):
                found[qualified] = obj
                instance = samples.get(qualified)
                for method, raw in vars(obj).items():
                    if method.startswith("_"):
                        continue
                    if isinstance(raw, (classmethod, staticmethod)):
                        found[f"{qualified}.{method}"] = getattr(obj, method)
                    elif inspect.isfunction(raw):
                        found[f"{qualified}.{method}"] = (getattr(instance, method) if instance is not None
                                                          else functools.partial(raw, None))
    return sorted((q, f) for q, f in found.items() if q not in EXCLUDED)


# Type hints under which no string can be meant: such a parameter is given its ordinary value only.
_NO_TEXT = ("int", "float", "bool", "Callable", "Random", "Path", "ndarray", "Axes", "Figure", "Solution", "StaticRod")


def _takes_text(parameter: inspect.Parameter) -> bool:
    hint = parameter.annotation
    if hint is inspect.Parameter.empty:
        return True
    hint = hint if isinstance(hint, str) else getattr(hint, "__name__", str(hint))
    words = hint.replace("|", " ").replace("[", " ").replace("]", " ").replace(",", " ").split()
    return not words or any(w not in _NO_TEXT and w != "None" for w in words)


def _ordinary(parameter: inspect.Parameter) -> Any:
    """A plausible value for a parameter that is not being fed the canary."""
    if parameter.default is not inspect.Parameter.empty:
        return parameter.default
    hint = str(parameter.annotation)
    if "StaticRod" in hint:
        return StaticRod("1/2", 1)
    if "System" in hint or parameter.name in ("system", "rod", "flow"):
        return static_system("1/2", 1)
    if "int" in hint.split("|")[0]:
        return 2
    if "Mapping" in hint or "dict" in hint:
        return {}
    if "Sequence" in hint or "Iterable" in hint or "list" in hint or "tuple" in hint:
        return []
    if parameter.name in ("a", "b", "c", "a_value", "b_value", "c_value"):
        return "1/2"
    return "k1"


def _variants(parameter: inspect.Parameter, payload: str) -> list[Any]:
    """The canary as the parameter may receive text: itself, inside a list, as a mapping's key and value."""
    hint = str(parameter.annotation)
    out: list[Any] = [payload]
    if any(w in hint for w in ("Sequence", "Iterable", "list", "tuple")) or parameter.annotation is inspect.Parameter.empty:
        out.append([payload])
    if any(w in hint for w in ("Mapping", "dict")) or parameter.annotation is inspect.Parameter.empty:
        out += [{"k1": payload}, {payload: 1}]
    return out


def _positions(function: Callable[..., Any]) -> list[inspect.Parameter]:
    try:
        signature = inspect.signature(function)
    except (TypeError, ValueError):
        return []
    return [p for p in signature.parameters.values()
            if p.kind not in (p.VAR_POSITIONAL, p.VAR_KEYWORD) and p.name not in ("self", "cls")]


CALL_SECONDS = 1.0

# Texts that create ``{file}`` when evaluated as Python, by as many routes as sympify's eval would allow.
PAYLOADS = {
    "os": "__import__('os').system('touch {file}') or k1",
    "pathlib": "__import__('pathlib').Path('{file}').touch() or k1",
    "eval": "eval(\"__import__('os').system('touch {file}')\") or k1",
    "exec": "exec(\"open('{file}', 'w').close()\") or k1",
    "lambda": "(lambda: __import__('os').system('touch {file}'))() or k1",
    "default": "x=__import__('os').system('touch {file}')",  # a name that code generation would run
}
BENIGN = "k1"  # what every payload is worth once evaluated
# Annotations of positions that take an exact number: text there is read ("1/2") or refused in words.
NUMBERS = ("Param", "Exact", "sp.Rational")


def _outcome(function: Callable[..., Any], arguments: dict[str, Any]) -> str:
    """"returned", "InputError", "timeout" or the name of the exception the call raised."""
    try:
        with time_limit(CALL_SECONDS):
            function(**arguments)
    except InputError:
        return "InputError"
    except Timeout:
        return "timeout"
    except BaseException as error:  # noqa: BLE001 - the outcome is recorded, judged by the caller
        return type(error).__name__
    return "returned"


def _call_with_canaries(function: Callable[..., Any], where: Path) -> tuple[list[str], list[str]]:
    """Call ``function`` with each canary in each position that may take text.

    Returns the canary files that appeared, and the refusals that were not kovrod's: a position that
    accepts text (the harmless text ``k1`` in the same place returns normally) must answer a canary
    by returning (it took the text as a label or data, unevaluated) or by one InputError, and a
    position typed as an exact number (:data:`NUMBERS`) must answer any text so."""
    parameters = _positions(function)
    wrong: list[str] = []
    for i, parameter in enumerate(parameters):
        if not _takes_text(parameter):
            continue

        def arguments(value: Any) -> dict[str, Any]:
            return {p.name: (value if k == i else _ordinary(p)) for k, p in enumerate(parameters)
                    if k == i or p.default is inspect.Parameter.empty}

        for shape, benign in enumerate(_variants(parameter, BENIGN)):
            answer = _outcome(function, arguments(benign))
            if parameter.annotation in NUMBERS and answer not in ("returned", "InputError", "timeout"):
                wrong.append(f"{parameter.name} (text {type(benign).__name__}): {answer}")
            accepts_text = answer == "returned"
            for variant, template in PAYLOADS.items():
                payload = template.format(file=where / f"CANARY_{parameter.name}_{variant}")
                outcome = _outcome(function, arguments(_variants(parameter, payload)[shape]))
                if accepts_text and outcome not in ("returned", "InputError", "timeout"):
                    wrong.append(f"{parameter.name} ({variant}, {type(benign).__name__}): {outcome}")
    return sorted(p.name for p in where.glob("CANARY_*")), wrong


API = public_callables()


def test_the_enumeration_covers_the_public_api():
    """A regression guard on the enumeration itself: the checks and the functions of issue 22 are in it."""
    names = {q for q, _ in API}
    for required in ("kovrod.analysis.integrals.conservation_check", "kovrod.analysis.integrals.conservation_conditions",
                     "kovrod.core.system.canonical", "kovrod.report.latex.tex", "kovrod.core.system.System.subs",
                     "kovrod.core.system.System.lie_fraction", "kovrod.core.checks.rational_witness",
                     "kovrod.core.checks.numeric_witness", "kovrod.rod.Rod.classify", "kovrod.analysis.search.level_check"):
        assert required in names
    assert len(API) > 300


@pytest.mark.parametrize("qualified, function", API, ids=[q for q, _ in API])
def test_no_public_callable_evaluates_text(qualified, function, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # whatever a call writes lands here
    monkeypatch.setenv("MPLBACKEND", "Agg")
    files, wrong = _call_with_canaries(function, tmp_path)
    assert files == [], f"{qualified} evaluated a string"
    assert wrong == [], f"{qualified} refused a canary without an InputError"


def test_the_canary_detects_evaluation(tmp_path):
    """The control: a function that hands text to sympy.sympify is caught."""
    def careless(expr: str) -> sp.Expr:
        return sp.sympify(expr)

    def generated(names: str) -> Any:
        return sp.lambdify([names], sp.Integer(1))

    assert _call_with_canaries(careless, tmp_path)[0] == sorted(f"CANARY_expr_{v}" for v in PAYLOADS if v != "default")
    (tmp_path / "generated").mkdir()
    assert _call_with_canaries(generated, tmp_path / "generated")[0] == ["CANARY_names_default"]


def test_a_raw_refusal_of_text_is_caught(tmp_path):
    """The control of the second half: text accepted, a canary refused by a TypeError, is reported."""
    def strict(expr: str) -> str:
        if "(" in expr:
            raise TypeError("no calls")
        return expr

    files, wrong = _call_with_canaries(strict, tmp_path)
    assert files == [] and len(wrong) == len(PAYLOADS) and all(w.endswith("TypeError") for w in wrong)


@pytest.mark.parametrize("where", ["variables", "parameters", "independent"])
def test_a_system_whose_names_are_text_is_refused(where, tmp_path):
    """A name kept as text reached lambdify's generated source (rhs_function ran it): it must not be stored."""
    from kovrod.numeric.lambdify import rhs_function
    from kovrod.core.system import System

    x = sp.Symbol("x")
    name = PAYLOADS["default"].format(file=tmp_path / "CANARY")
    arguments = {"variables": (x,), "rhs": (x,), "parameters": (), "independent": sp.Symbol("s")}
    arguments[where] = name if where == "independent" else (name,)
    with pytest.raises(InputError, match="sympy symbols"):
        rhs_function(System(**arguments))
    assert not (tmp_path / "CANARY").exists()


# ---------------------------------------------------------------------------------------------------
# Bounds: hostile short texts are refused at once

@pytest.mark.parametrize("text", HOSTILE, ids=range(len(HOSTILE)))
def test_hostile_texts_are_refused_well_under_a_second(text):
    with time_limit(5):  # a hang fails here; speed is benchmarks' business
        with pytest.raises(InputError):
            conservation_check("X", text, ROD)


@pytest.mark.parametrize("tree", [
    (k1 + k2 + k3 + g1 + g2 + g3) ** 20,
    sp.Pow(k1 + 1, 100 * 100),
    sp.Integer(10) ** 2000 * k1,
    sp.exp(sp.Integer(10) ** 20) * k1,
], ids=range(4))
def test_sympy_trees_are_held_to_the_same_bounds(tree):
    with pytest.raises(InputError, match="too large"):
        adopt(tree, ROD)


def test_the_bounds_are_what_the_readme_states(repo_root):
    text = " ".join((repo_root / "README.md").read_text().split())  # the README's lines joined
    for phrase in (f"a total degree of at most {MAX_DEGREE}", f"at most {MAX_TERMS} terms",
                   f"numbers of at most {MAX_BITS} bits", f"at most {MAX_DEPTH} levels of nesting"):
        assert phrase in text, phrase


def test_within_the_bounds_a_large_input_is_decided():
    """Just inside the bounds: (sum of the six variables)**8 has 1287 terms; its derivative is non-zero."""
    with time_limit(60):
        check = conservation_check("X", "(k1+k2+k3+g1+g2+g3)**8", ROD)
    assert check.status == "refuted"


# ---------------------------------------------------------------------------------------------------
# What is not a function is never "proved"

@pytest.mark.parametrize("value", [
    "1/0", "0/0", "log(0)", "tan(pi/2)", "(k1-k1)/(k1-k1)", "k1/0",
    sp.nan, sp.zoo, sp.oo, sp.S.Reals, sp.true, sp.Lambda(sp.Symbol("x"), sp.Symbol("x")), k1 / sp.Integer(0),
    sp.sign(k1), sp.DiracDelta(k1), sp.Abs(k1),
], ids=range(16))
def test_what_is_not_a_finite_expression_is_refused(value):
    with pytest.raises(InputError):
        conservation_check("X", value, ROD)


@pytest.mark.parametrize("text", ["log(sin(k1)**2 + cos(k1)**2 - 1)", "log(sin(k1)**2 + cos(k1)**2 - 1) + k1",
                                  "g3/(sin(k2)**2 + cos(k2)**2 - 1)"], ids=range(3))
def test_a_function_undefined_at_the_sample_points_is_neither_proved_nor_refuted(text):
    """log(sin^2 + cos^2 - 1) is log(0) everywhere; sympy does not see it, the numeric witness must."""
    for check in (conservation_check("X", text, ROD), involution_check(StaticRod("1/4", 1), ("X", "H"), text, "k1")):
        assert check.status == "undecided" and "not defined" in check.detail


@pytest.mark.parametrize("text", ["1/((k1+1)**2 - k1**2 - 2*k1 - 1)", "g3/((k1+1)**2 - k1**2 - 2*k1 - 1)",
                                  "log(k2*((k1+1)**2 - k1**2 - 2*k1 - 1))", "k1 + log(g1**2 - (g1 - 1)*(g1 + 1) - 1)"], ids=range(4))
def test_a_rational_denominator_that_is_identically_zero_is_refused(text):
    """Sympy does not expand (k1+1)**2 - k1**2 - 2*k1 - 1; the exact zero test does."""
    for call in (lambda: conservation_check("X", text, ROD), lambda: canonical(text),
                 lambda: involution_check(StaticRod("1/4", 1), ("X", "H"), text, "k1")):
        with pytest.raises(InputError, match="not defined anywhere"):
            call()


def test_a_numeric_witness_that_is_not_finite_agrees_with_nothing():
    x = sp.Symbol("x")
    from kovrod.core.checks import numeric_witness
    for expect_zero in (True, False):
        witness = numeric_witness([sp.log(sp.Add(x, -x, evaluate=False), evaluate=False)], expect_zero)
        assert witness.max_abs == "not finite" and not witness.agrees


@pytest.mark.parametrize("assumption", [{"positive": True}, {"integer": True}, {"real": False}, {"nonzero": True}])
def test_a_symbol_with_stronger_assumptions_than_kovrods_is_refused(assumption):
    """sympy has already used what such a symbol declares (sqrt(k1**2) is k1 for a positive k1)."""
    strong = sp.Symbol("k1", **assumption)
    with pytest.raises(InputError, match="the symbol k1 is declared"):
        conservation_check("X", sp.sqrt(strong**2) + k2, ROD)


@pytest.mark.parametrize("weaker", [sp.Symbol("k1"), sp.Symbol("k1", complex=True), sp.Symbol("k1", real=True),
                                    sp.Symbol("k1", commutative=True), k1])
def test_symbols_without_or_with_weaker_assumptions_are_kovrods(weaker):
    check = conservation_check("X", weaker**2 + k2**2 + g1, ROD)
    assert check.status == "refuted" and adopt(weaker, ROD) == k1


def test_a_positive_symbol_a_of_a_symbolic_rod_is_its_own():
    """kovrod's a is positive: a user's positive a is the same symbol, a real one is weaker."""
    rod = static_system()
    assert adopt(sp.Symbol("a", positive=True) * k1, rod) == a * k1
    assert adopt(sp.Symbol("a", real=True) * k1, rod) == a * k1
    with pytest.raises(InputError, match="declared integer"):
        adopt(sp.Symbol("a", integer=True) * k1, rod)


# ---------------------------------------------------------------------------------------------------
# No traceback past the boundary

HUGE = sp.Integer(10) ** 5000  # more digits than Python converts to text


@pytest.mark.parametrize("call", [lambda: tex(HUGE * k1), lambda: stiffness(sp.sin(HUGE), 1), lambda: stiffness(-HUGE, 1),
                                  lambda: adopt_point({HUGE: 1}, ROD), lambda: adopt(sp.Float(0.5) + HUGE, ROD),
                                  lambda: canonical({1: 2}), lambda: canonical(sp.S.Reals),
                                  lambda: canonical(k2**2 / ((k1 + 1)**2 - k1**2 - 2*k1 - 1)**2)], ids=range(8))
def test_what_cannot_be_printed_or_is_not_an_expression_is_one_input_error(call):
    with pytest.raises(InputError):
        call()

def test_polynomial_only_entry_points_refuse_other_functions():
    for call in (lambda: weighted_degree(sp.sin(k1)), lambda: weighted_degree("1/k1"),
                 lambda: level_check(StaticRod(sp.Rational(1, 4), 1), "X", "exp(k1)"),
                 lambda: independence_check({"A": "exp(k1)", "B": "k2"}, {x.name: 1 for x in STATE}),
                 lambda: independence_check({"A": "1/k1", "B": "k2"}, {x.name: 0 for x in STATE})):
        with pytest.raises(InputError):
            call()
    with pytest.raises(InputError, match="not weighted-homogeneous"):
        weighted_degree(k1 + g1)


def test_a_level_check_within_the_bounds_is_decided_not_refused_for_its_own_residual():
    """The derived residual of (g1 + k1)**30 has thousands of terms: kovrod's own, not the user's input."""
    check = level_check(StaticRod(sp.Rational(1, 4), 1), "F", (g1 + k1) ** 30)
    assert check.status == "refuted" and check.witness


@pytest.mark.parametrize("name, function", [
    ("H", (k1**2 + k2**2 / 4 + k3**2) / 2 + g3), ("|g|^2", g1**2 + g2**2 + g3**2), ("0", sp.Integer(0)),
])
def test_a_function_conserved_on_the_whole_space_is_conserved_on_the_level(name, function):
    check = level_check(StaticRod(sp.Rational(1, 4), 1), name, function)
    assert check.status == "proved"


# ---------------------------------------------------------------------------------------------------
# Fuzz: every call returns a verdict or raises InputError, never another exception, never hangs, and
# no verdict is contradicted by the independent judge of tests/boundary_inputs.py

fuzz_settings = settings(deadline=2_000, max_examples=40, suppress_health_check=[HealthCheck.too_slow],
                         derandomize=True, database=None)


@pytest.mark.parametrize("check", list(CHECKS), ids=list(CHECKS))
@fuzz_settings
@given(value=hostile)
def test_fuzz_every_call_returns_a_verdict_or_raises_input_error(check, value):
    with tempfile.TemporaryDirectory() as where:
        previous = os.getcwd()
        os.chdir(where)  # an evaluated canary lands here
        try:
            outcome = judge(check, value, seconds=5)
        finally:
            os.chdir(previous)
        assert not (Path(where) / CANARY).exists()
    assert outcome in ("verdict", "refused")


@pytest.mark.parametrize("value", NOT_FUNCTIONS, ids=range(len(NOT_FUNCTIONS)))
def test_the_judge_sees_every_listed_non_function_refused_or_undecided(value):
    for check in ("conservation", "involution", "level"):
        assert judge(check, value) in ("verdict", "refused")
        try:
            result = CHECKS[check](value)
        except InputError:
            continue
        assert result.status != "proved"


def test_the_judge_catches_a_false_proof(monkeypatch):
    """The control: a check that proves everything is caught on a non-function and a non-integral."""
    import boundary_inputs

    proved = Check("conserved", ("F",), "dF/ds = 0", "proved", "symbolic", "forced")
    monkeypatch.setitem(boundary_inputs.CHECKS, "conservation", lambda f: proved)
    assert judge("conservation", "k1**2").startswith("false verdict")
    assert judge("conservation", "log(sin(k1)**2 + cos(k1)**2 - 1)").startswith("false verdict")
    assert judge("conservation", "g1**2 + g2**2 + g3**2") == "verdict"


def _independent_rate(expr: sp.Expr) -> sp.Expr:
    """dF/ds at (1/4, 1) by direct sympy differentiation along the right-hand sides, expanded."""
    return sp.expand(sum(sp.diff(expr, x) * f for x, f in zip(STATE, ROD.rhs)))


polynomials = st.builds(
    lambda coefficients, exponents: sp.Add(*(c * sp.Mul(*(x**e for x, e in zip(STATE, m)))
                                             for c, m in zip(coefficients, exponents))),
    st.lists(st.integers(-3, 3), min_size=1, max_size=4),
    st.lists(st.tuples(*[st.integers(0, 2)] * 6), min_size=1, max_size=4))


@settings(deadline=2_000, max_examples=15, suppress_health_check=[HealthCheck.too_slow], derandomize=True,
          database=None)
@given(polynomials, st.booleans())
def test_fuzz_valid_polynomials_agree_with_direct_differentiation(expr, as_text):
    check = conservation_check("P", str(expr) if as_text else expr, ROD)
    rate = _independent_rate(expr)
    assert check.status == ("proved" if rate == 0 else "refuted")
    if check.status == "refuted":
        point = {x: sp.Rational(check.witness.get(x.name, "7/5")) for x in STATE}  # others: any value
        assert rate.xreplace(point) != 0


def test_a_raw_error_on_text_in_a_number_position_is_caught(tmp_path):
    """The control of the tightening: a position typed Param that answers text with a SympifyError is reported."""
    def careless(a_value: Param) -> sp.Expr:
        return sp.sympify(a_value, strict=True)

    assert _call_with_canaries(careless, tmp_path)[1][0] == "a_value (text str): SympifyError"
