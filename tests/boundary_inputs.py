"""Hostile and valid inputs for the adoption boundary, and an independent judge of what kovrod answers.

Shared by the hypothesis suite (``tests/test_boundary.py``) and the long fuzz run
(``benchmarks/fuzz_boundary.py``).  The inputs cover issue 22 items 2 to 4: texts and sympy trees
that are too large, not functions (``1/0``, ``log(0)``, a denominator that is zero but not seen as
such by sympy), not expressions (sets, booleans, ``Lambda``), symbols with other assumptions, names
that are not kovrod's, functions kovrod does not know, and canaries that create a file when
evaluated.  :func:`judge` calls one entry point and classifies the outcome without trusting kovrod:
a "proved" conservation is checked against sympy's own derivative at random points, a refutation
against its witness, and a "proved" for something that is not a finite function is a false verdict.
"""

from __future__ import annotations

import random
import signal
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import Any

import sympy as sp
from hypothesis import strategies as st

from kovrod.core.system import adopt
from kovrod.core.checks import Check
from kovrod.analysis.integrals import conservation_check, independence_check, involution_check
from kovrod.models.kirchhoff import static_system
from kovrod.models.static import StaticRod
from kovrod.report.latex import tex
from kovrod.core.params import parse_number, stiffness
from kovrod.core.errors import InputError
from kovrod.models.poisson import bracket
from kovrod.analysis.search import level_check, weighted_degree
from kovrod.core.symbols import STATE, g1, g2, g3, k1, k2, k3
from kovrod.core.system import canonical

CANARY = "CANARY_FUZZ"  # created in the working directory by an evaluated canary


class Timeout(BaseException):
    """Raised by the alarm: a BaseException, so that no ``except Exception`` in the code swallows it."""


@contextmanager
def time_limit(seconds: float) -> Iterator[None]:
    def alarm(signum: int, frame: Any) -> None:
        raise Timeout

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


ROD = static_system("1/4", 1)
H = (k1**2 + k2**2 / 4 + k3**2) / 2 + g3  # the rod's energy at (1/4, 1), written here, not taken from kovrod

HOSTILE = [
    "2**(10**9/3)", "2**(10**10/3)", "(((10**100)**100)**100)**100", "(10**100)**100*k1",
    "sin(" * 150 + "k1" + ")" * 150, "exp(10**20)*k1", "(k1+k2+k3+g1+g2+g3)**20", "((k1+1)**100)**100",
    "exp(exp(exp(exp(10))))", "10**(10**10)", "k1**(10**1000)", "(k1+1)**(2**60)", "sqrt(2)**(10**8)",
    "1/(k1+k2+k3+g1+g2+g3+1)**30", "(" * 300 + "k1" + ")" * 300, "-" * 5000 + "k1",
]
NOT_FUNCTIONS = [
    "1/0", "0/0", "log(0)", "tan(pi/2)", "(k1-k1)/(k1-k1)", "k1/0", "nan", "zoo", "oo", "S.Reals", "true",
    "Lambda(x, x)", "sign(k1)", "DiracDelta(k1)", "1/((k1+1)**2 - k1**2 - 2*k1 - 1)",
    "log(sin(k1)**2 + cos(k1)**2 - 1)", "g3/(sin(k2)**2 + cos(k2)**2 - 1)",
    sp.nan, sp.zoo, sp.oo, sp.S.Reals, sp.true, sp.Lambda(sp.Symbol("x"), sp.Symbol("x")), k1 / sp.Integer(0),
    sp.sqrt(sp.Symbol("k1", positive=True) ** 2) - k1, sp.Symbol("k1", integer=True) * g1,
]
NOT_EXPRESSIONS = [{1: 2}, [k1], None, 1.5, sp.Integer(10) ** 5000, sp.sin(sp.Integer(10) ** 5000),
                   sp.Float(0.5) + sp.Integer(10) ** 5000]  # 10**5000: more digits than Python prints

NAMES = ["k1", "k2", "k3", "g1", "g2", "g3"]
ATOMS = NAMES + ["1", "2", "0", "1/2", "0.25", "pi", "E", "10**100", "a", "x", "1e999", "-3",
                 "((k1+1)**2 - k1**2 - 2*k1 - 1)", "(sin(k1)**2 + cos(k1)**2 - 1)", "9" * 1001,
                 f"__import__('os').system('touch {CANARY}')", f"eval(\"open('{CANARY}', 'w')\")"]
FUNCTIONS = ["sin", "cos", "exp", "log", "sqrt", "tan", "sech", "atan", "sign", "__import__", "eval", "Abs",
             "DiracDelta", "Lambda"]
OPERATORS = ["+", "-", "*", "/", "**", "^", "//", "%", "@", "&", " if 1 else "]
EXPONENTS = ["2", "3", "-1", "1/2", "100", "10**9/3", "k1", "(10**100)", "-30"]


def _text_tree(draw: Any, depth: int) -> str:
    if depth <= 0 or draw(st.integers(0, 3)) == 0:
        return draw(st.sampled_from(ATOMS))
    kind = draw(st.integers(0, 4))
    if kind == 0:
        return f"{draw(st.sampled_from(FUNCTIONS))}({_text_tree(draw, depth - 1)})"
    if kind == 1:
        return f"({_text_tree(draw, depth - 1)})**{draw(st.sampled_from(EXPONENTS))}"
    return f"({_text_tree(draw, depth - 1)} {draw(st.sampled_from(OPERATORS))} {_text_tree(draw, depth - 1)})"


@st.composite
def texts(draw: Any) -> str:
    """Expression-like text, often hostile: unknown names and functions, huge numbers, canaries, noise."""
    text = _text_tree(draw, draw(st.integers(0, 4)))
    noise = draw(st.sampled_from(["", "", "", " +", ")", "(", "\u0661", "'", ";", "\n"]))
    return text + noise


TREE_ATOMS = [k1, k2, k3, g1, g2, g3, sp.Integer(0), sp.Integer(2), sp.Rational(1, 3), sp.pi, sp.Symbol("k1"),
              sp.Symbol("k2", positive=True), sp.Symbol("g1", integer=True), sp.Symbol("y"), sp.nan, sp.zoo,
              sp.Float(0.5), sp.Integer(10) ** 200, sp.S.Reals, sp.true, (k1 + 1) ** 2 - k1**2 - 2 * k1 - 1,
              sp.sin(k2) ** 2 + sp.cos(k2) ** 2 - 1]
TREE_FUNCTIONS = [sp.sin, sp.exp, sp.log, sp.sqrt, sp.sign, sp.Abs, sp.tan, sp.Function("f"), sp.DiracDelta]


def _sympy_tree(draw: Any, depth: int) -> Any:
    if depth <= 0 or draw(st.integers(0, 3)) == 0:
        return draw(st.sampled_from(TREE_ATOMS))
    kind = draw(st.integers(0, 3))
    left = _sympy_tree(draw, depth - 1)
    try:
        if kind == 0:
            return draw(st.sampled_from(TREE_FUNCTIONS))(left)
        if kind == 1:
            return left ** draw(st.sampled_from([2, 3, -1, sp.Rational(1, 2), 50, k1]))
        right = _sympy_tree(draw, depth - 1)
        return left + right if kind == 2 else left * right
    except (TypeError, ValueError, AttributeError):  # sympy itself refuses e.g. sin(S.Reals): keep the atom
        return left


@st.composite
def trees(draw: Any) -> Any:
    """Sympy objects, often not expressions or not functions, with strangers' symbols."""
    return _sympy_tree(draw, draw(st.integers(0, 4)))


hostile = st.one_of(texts(), trees(), st.sampled_from(HOSTILE + NOT_FUNCTIONS + NOT_EXPRESSIONS))

CHECKS: dict[str, Callable[[Any], Any]] = {
    "conservation": lambda f: conservation_check("F", f, ROD),
    "involution": lambda f: involution_check(StaticRod("1/4", 1), ("F", "H"), f, "k1**2/2 + k2**2/8 + k3**2/2 + g3"),
    "bracket": lambda f: bracket(f, "g1", "1/4", 1),
    "independence": lambda f: independence_check({"F": f, "C2": "g1**2+g2**2+g3**2"},
                                                 dict(zip(NAMES, (1, 2, 3, "1/2", "1/3", 2)))),
    "level": lambda f: level_check(StaticRod(sp.Rational(1, 4), 1), "F", f),
    "weighted degree": weighted_degree,
    "canonical": canonical,
    "tex": tex,
    "adopt": lambda f: adopt(f, ROD),
    "params": lambda f: stiffness(f, 1) if not isinstance(f, str) else parse_number(f),
}


def _singular(expr: sp.Expr) -> list[sp.Expr]:
    """Denominators, log arguments and tan's cosines (the judge's own walk, not kovrod's)."""
    out = []
    for node in sp.preorder_traversal(expr):
        if node.is_Pow and node.exp.is_negative:
            out.append(node.base)
        elif isinstance(node, sp.log):
            out.append(node.args[0])
        elif isinstance(node, sp.tan):
            out.append(sp.cos(node.args[0]))
    return out


def _points(expr: sp.Expr, count: int, seed: int) -> list[dict[sp.Symbol, sp.Rational]]:
    rng = random.Random(seed)
    return [{x: sp.Rational(rng.choice((-1, 1)) * rng.randint(1, 97), rng.randint(1, 89))  # never 0: 1/sin(g1) at g1 = 0
             for x in sorted(expr.free_symbols, key=str)} for _ in range(count)]


def _tiny(value: sp.Expr) -> bool | None:
    """Whether a number is zero: exactly for a rational, else to 30 digits (None: not a finite number)."""
    if value.is_Rational:
        return bool(value == 0)
    try:
        number = sp.N(value, 30)
    except (ValueError, TypeError, ZeroDivisionError, OverflowError, RecursionError):
        return None
    if not number.is_number or number.has(sp.nan, sp.zoo, sp.oo, -sp.oo) or not number.is_finite:
        return None
    return bool(abs(number) < sp.Float("1e-25"))


def is_function(expr: sp.Expr) -> bool:
    """Whether ``expr`` is a finite function at one of two random rational points, by sympy's evalf alone
    (undefined at both: not a function; undefined at one only is a singular point of a function)."""
    return any(_tiny(expr.xreplace(point)) is not None and all(_tiny(u.xreplace(point)) is False for u in _singular(expr))
               for point in _points(expr, 2, 1))


def _rate(expr: sp.Expr) -> sp.Expr:
    """dF/ds along the rod by sympy's own ``diff`` on its right-hand sides (not kovrod's flint route)."""
    return sp.Add(*(sp.diff(expr, x) * f for x, f in zip(STATE, ROD.rhs)))


def judge(name: str, value: Any, seconds: float = 10.0) -> str:
    """Call ``CHECKS[name]`` on ``value``: "verdict", "refused" (one InputError), "hang", "traceback: ...",
    or "false verdict: ..." when a check's answer is contradicted by the judge's own computation."""
    try:
        with time_limit(seconds):
            result = CHECKS[name](value)
    except InputError:
        return "refused"
    except Timeout:
        return "hang"
    except BaseException as error:  # noqa: BLE001 - everything else is what is counted
        return f"traceback: {type(error).__name__}: {str(error)[:120]}"
    if isinstance(result, Check):
        if result.status not in ("proved", "refuted", "undecided"):
            return f"false verdict: status {result.status!r}"
        if result.status == "proved" and name in ("conservation", "involution", "level"):
            try:
                adopted = adopt(value, ROD)
            except InputError:
                return "false verdict: proved for what adopt refuses"
            if not is_function(adopted):
                return "false verdict: proved for what is not a function"
        if name == "conservation" and result.status != "undecided":
            return _judge_conservation(adopt(value, ROD), result)
    return "verdict"


def _judge_conservation(expr: sp.Expr, check: Check) -> str:
    rate = _rate(expr)
    if check.status == "proved":
        for point in _points(rate, 2, 2):
            if _tiny(rate.xreplace(point)) is False:
                return "false verdict: proved conserved, but dF/ds is not zero at a random point"
        return "verdict"
    if check.witness is not None and check.method == "symbolic":
        # the witness names the variables of the residual; the others may take any value (here 7/5)
        point = {x: sp.Rational(check.witness.get(x.name, "7/5")) for x in STATE}
        if _tiny(rate.xreplace(point)) is not False:
            return "false verdict: the refutation's witness does not refute"
    return "verdict"
