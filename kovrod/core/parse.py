"""The one parser of user expressions: text read safely onto sympy, sympy trees sized, names onto kovrod's symbols.

Strings are parsed by :func:`parse_expression`, which walks the Python syntax tree of the text (nothing
is evaluated) and accepts numbers, the given names, ``+ - * / ** ^``, parentheses and a few elementary
functions; a sympy tree from a user is held to the same bounds (:func:`bounded`).  :func:`expression`
reads a value of kovrod's general helpers (the names of :mod:`kovrod.core.symbols` are kovrod's symbols);
adoption onto a system's own symbols is :func:`kovrod.core.system.adopt`.

>>> parse_expression("k1^2 + 0.5", kovrod_names())
k1**2 + 1/2
>>> expression("1/(k1 - k1)")
Traceback (most recent call last):
...
kovrod.core.errors.InputError: cannot read the expression '1/(k1 - k1)': its value is not a finite number (a division by zero, log(0), tan(pi/2) ...); write e.g. 'k1**2 + a*k2/2' with numbers, variable names, + - * / ** and parentheses
"""

from __future__ import annotations

import ast
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import sympy as sp
from sympy.core.function import AppliedUndef

from kovrod.core import symbols
from kovrod.core.params import echo, exact, parse_number
from kovrod.core.errors import InputError
from kovrod.core.poly import is_zero

# Bounds that keep parsing well under a second: text length, digits of an integer literal, the size
# of an integer exponent (k1**10**9 would expand for ever).
MAX_TEXT = 20_000
MAX_LITERAL_DIGITS = 1000
MAX_EXPONENT = 100
# Bounds on what an expression may become, checked on every node before sympy builds it (text) or
# when it arrives (a sympy tree): the total degree and the number of terms of its expansion, the bit
# size of the numbers in it (exp(x) counts the size of its value, about 1.44 |x| bits) and the nesting
# depth (sums and products flattened).  Checks on anything within them end in seconds.
MAX_DEGREE = 60
MAX_TERMS = 2000
MAX_BITS = 4096
MAX_DEPTH = 40

# The elementary functions a kovrod expression may contain (as in its own JSON output).
FUNCTIONS: dict[str, Any] = {
    "sqrt": sp.sqrt, "exp": sp.exp, "log": sp.log, "sin": sp.sin, "cos": sp.cos, "tan": sp.tan,
    "sinh": sp.sinh, "cosh": sp.cosh, "tanh": sp.tanh, "sech": sp.sech, "atan": sp.atan,
}
CONSTANTS: dict[str, sp.Expr] = {"pi": sp.pi, "E": sp.E}
#: Names sympy gives to what is not a finite real number: refused in text, never read as plain symbols.
NOT_FINITE = frozenset({"nan", "zoo", "oo", "inf", "infinity", "I"})
# The function classes a sympy tree may contain (sqrt is a power); exp-like ones grow like exp.
_CLASSES = tuple(f for f in FUNCTIONS.values() if isinstance(f, type))
_GROWING = (sp.exp, sp.sinh, sp.cosh, sp.tanh, sp.sech)
_NOT_FINITE = (sp.S.NaN, sp.S.ComplexInfinity, sp.S.Infinity, sp.S.NegativeInfinity)


@dataclass(frozen=True)
class Size:
    """Upper bounds on an expression once expanded: total degree, terms, bits of a number, depth.

    >>> measure((sp.Symbol("x") + 1)**3 / 2)  # 4 terms; 17 bits bound 3 * (2 + 2) + 2 + 3 (coefficients 1, 3/2)
    Size(degree=3, terms=4, bits=17, depth=3)
    """

    degree: int
    terms: int
    bits: int
    depth: int

    def excess(self) -> str:
        """What exceeds the bounds, in words ("" when nothing does)."""
        over = [(self.degree, MAX_DEGREE, "total degree"), (self.terms, MAX_TERMS, "terms once expanded"),
                (self.bits, MAX_BITS, "bits in a number"), (self.depth, MAX_DEPTH, "levels of nesting")]
        return "; ".join(f"it would have {_said(v)} {what} (at most {m})" for v, m, what in over if v > m)


def _said(value: int) -> str:
    return str(value) if value < 10**12 else f"about 2^{value.bit_length()}"


_ATOM = Size(0, 1, 1, 0)


def _sum(sizes: Sequence[Size]) -> Size:
    return Size(max(s.degree for s in sizes), sum(s.terms for s in sizes),
                max(s.bits for s in sizes) + (len(sizes) - 1).bit_length(), 1 + max(s.depth for s in sizes))


def _product(sizes: Sequence[Size]) -> Size:
    terms = math.prod(min(s.terms, MAX_TERMS + 1) for s in sizes)
    return Size(sum(s.degree for s in sizes), terms, sum(s.bits for s in sizes) + terms.bit_length(),
                1 + max(s.depth for s in sizes))


def _power(base: Size, exponent: sp.Expr, size: Size, numeric_base: bool) -> Size:
    """The size of ``base**exponent``: an integer power is expanded (multinomial count); any other
    power of a number is as large as its value; a non-integer power of a variable stays one term."""
    depth = 1 + max(base.depth, size.depth)
    if exponent.is_Integer:
        n = abs(int(exponent))
        terms = math.comb(min(base.terms, MAX_TERMS + 1) + n - 1, n) if n else 1
        return Size(base.degree * n, terms, n * (base.bits + base.terms.bit_length()), depth)
    if exponent.is_Rational:
        scale = math.ceil(abs(exponent))
        return Size(base.degree * scale, base.terms, max(base.bits, 1) * scale + size.bits, depth)
    growth = 2 ** min(size.bits, 64)
    return Size(base.degree + size.degree, base.terms + size.terms,
                (max(base.bits, 1) * growth if numeric_base else base.bits + growth), depth)


def _function(kind: Any, argument: Size) -> Size:
    growth = 2 * 2 ** min(argument.bits, 64) if kind in _GROWING else 1
    return Size(1 if argument.degree else 0, 1, argument.bits + growth, 1 + argument.depth)


def _number(value: sp.Rational) -> Size:
    return Size(0, 1, max(int(value.p).bit_length(), int(value.q).bit_length()), 0)


def measure(expr: sp.Basic) -> Size:
    """Bounds on ``expr`` expanded (:class:`Size`), or :class:`~kovrod.core.errors.InputError` for what is not
    a finite expression of numbers, symbols, + * ** and :data:`FUNCTIONS` (``nan``, ``zoo``, sets,
    booleans, ``Lambda``, other functions) or is nested deeper than :data:`MAX_DEPTH`.

    >>> measure(sp.Symbol("x") / 0)
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: zoo is not a finite number (from a division by zero, log(0), tan(pi/2) ...): pass an expression that is defined
    """
    seen: dict[sp.Basic, Size] = {}

    def walk(node: sp.Basic, depth: int) -> Size:
        if node in seen:
            return seen[node]
        if depth > MAX_DEPTH:
            raise InputError(f"the expression is nested more than {MAX_DEPTH} levels deep: pass a flatter one")
        if node in _NOT_FINITE:
            raise InputError(f"{node} is not a finite number (from a division by zero, log(0), tan(pi/2) ...): "
                             "pass an expression that is defined")
        if node.is_Rational:
            size = _number(node)
        elif node.is_Symbol or node.is_NumberSymbol or node is sp.I:
            size = Size(1 if node.is_Symbol else 0, 1, 1 if node.is_Symbol else 2, 0)
        elif node.is_Float:
            size = Size(0, 1, node._prec, 0)
        elif node.is_Add or node.is_Mul:
            size = (_sum if node.is_Add else _product)([walk(x, depth + 1) for x in node.args])
        elif node.is_Pow:
            base, exponent = node.args
            size = _power(walk(base, depth + 1), exponent, walk(exponent, depth + 1), base.is_number)
        elif isinstance(node, _CLASSES) and len(node.args) == 1:
            size = _function(node.func, walk(node.args[0], depth + 1))
        elif isinstance(node, AppliedUndef) or isinstance(node, sp.Function):
            raise InputError(f"unknown function {node.func}: kovrod expressions may use "
                             f"{', '.join(FUNCTIONS)}")
        else:
            raise InputError(f"a {type(node).__name__} is not an expression kovrod can check: pass an expression "
                             f"of numbers, variables, + - * / ** and {', '.join(FUNCTIONS)}")
        seen[node] = size
        return size

    return walk(expr, 0)


def bounded(expr: sp.Basic) -> sp.Expr:
    """``expr`` itself once it is a finite expression within the bounds (:func:`measure`), else
    :class:`~kovrod.core.errors.InputError` saying which bound it exceeds.

    >>> bounded(sp.Symbol("x") ** 2)
    x**2
    >>> bounded((sp.Symbol("x") + 1) ** 90)
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: the expression is too large: it would have 90 total degree (at most 60); pass a smaller one
    """
    if not isinstance(expr, sp.Basic):
        raise InputError(f"expected a sympy expression, got {type(expr).__name__}")
    excess = measure(expr).excess()
    if excess:
        raise InputError(f"the expression is too large: {excess}; pass a smaller one")
    return expr


_BINARY = (ast.Add, ast.Sub, ast.Mult, ast.Div, ast.Pow)


def _source(text: str) -> str:
    """The text as Python source: ``^`` is a power, as in sympy's parser with ``convert_xor``."""
    return text.strip().replace("^", "**")


def _syntax_error(text: str, why: str) -> InputError:
    return InputError(f"cannot read the expression {echo(text)}: {why}; write e.g. 'k1**2 + a*k2/2' "
                      "with numbers, variable names, + - * / ** and parentheses")


def parse_expression(text: str, names: Mapping[str, sp.Expr], where: str = "") -> sp.Expr:
    """Parse ``text`` into a sympy expression over ``names``; nothing in it is executed.

    Decimals are exact (``0.25`` is 1/4), ``^`` means a power, and every name must be in
    ``names`` (or be one of :data:`FUNCTIONS`, ``pi``, ``E``); unknown names are refused together
    (``where`` describes the accepted names in the message).  Every node is sized (:class:`Size`)
    before sympy builds it: beyond :data:`MAX_DEGREE`, :data:`MAX_TERMS`, :data:`MAX_BITS` or
    :data:`MAX_DEPTH`, and for a value that is not a finite number (``1/0``), the text is refused.

    >>> x = sp.Symbol("x")
    >>> parse_expression("x^2/2 + 0.5*x", {"x": x})
    x**2/2 + x/2
    >>> parse_expression("__import__('os')", {"x": x})
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: cannot read the expression "__import__('os')": __import__ is not a known function; write e.g. 'k1**2 + a*k2/2' with numbers, variable names, + - * / ** and parentheses
    >>> parse_expression("2**(10**9/3)", {})
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: cannot read the expression '2**(10**9/3)': it would have 666666716 bits in a number (at most 4096); write e.g. 'k1**2 + a*k2/2' with numbers, variable names, + - * / ** and parentheses
    """
    if not isinstance(text, str):
        raise InputError(f"expected an expression as a string, got {type(text).__name__}")
    if len(text) > MAX_TEXT:
        raise _syntax_error(text, f"at most {MAX_TEXT} characters; this one has {len(text)}")
    if not text.isascii():
        raise _syntax_error(text, "only ASCII characters are accepted")
    try:
        tree = ast.parse(_source(text), mode="eval")
    except (SyntaxError, ValueError, RecursionError, MemoryError):
        raise _syntax_error(text, "not an expression") from None
    unknown: list[str] = []
    try:
        value, _ = _node(tree.body, text, names, unknown, 0)
    except RecursionError:
        raise _syntax_error(text, "nested too deeply") from None
    if unknown:
        raise InputError(unknown_message(sorted(set(unknown)), names, where))
    if value.has(*_NOT_FINITE):
        raise _syntax_error(text, "its value is not a finite number (a division by zero, log(0), tan(pi/2) ...)")
    if value.has(sp.I):
        raise _syntax_error(text, "its value is not real (a square root or log of a negative number)")
    return value


def _chain(node: ast.AST, operators: tuple[type, type]) -> list[tuple[ast.AST, bool]]:
    """The operands of a left-nested chain of ``+ -`` (or ``* /``), each with "inverted" (- or /)."""
    operands: list[tuple[ast.AST, bool]] = []
    while isinstance(node, ast.BinOp) and type(node.op) in operators:
        operands.append((node.right, isinstance(node.op, operators[1])))
        node = node.left
    operands.append((node, False))
    return operands[::-1]


def _node(node: ast.AST, text: str, names: Mapping[str, sp.Expr], unknown: list[str],
          depth: int) -> tuple[sp.Expr, Size]:
    """The value of ``node`` and its :class:`Size`, refused before sympy builds it beyond the bounds."""
    if depth > MAX_DEPTH:
        raise _syntax_error(text, f"nested more than {MAX_DEPTH} levels deep")

    def checked(size: Size) -> Size:
        excess = size.excess()
        if excess:
            raise _syntax_error(text, excess)
        return size

    if isinstance(node, ast.BinOp) and isinstance(node.op, (ast.Add, ast.Sub, ast.Mult, ast.Div)):
        adding = isinstance(node.op, (ast.Add, ast.Sub))
        parts = [(_node(n, text, names, unknown, depth + 1), inverted)
                 for n, inverted in _chain(node, (ast.Add, ast.Sub) if adding else (ast.Mult, ast.Div))]
        if adding:
            size = checked(_sum([s for (_, s), _ in parts]))
            return sp.Add(*(-v if inverted else v for (v, _), inverted in parts)), size
        size = checked(_product([s for (_, s), _ in parts]))
        return sp.Mul(*(1 / v if inverted else v for (v, _), inverted in parts)), size
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Pow):
        (left, base), (right, exponent) = (_node(n, text, names, unknown, depth + 1) for n in (node.left, node.right))
        if right.is_Integer and abs(right) > MAX_EXPONENT:
            raise _syntax_error(text, f"integer exponents are at most {MAX_EXPONENT} in size, got {right}")
        if not right.is_Integer and right.is_number and not right.is_Rational:
            raise _syntax_error(text, "an exponent must be exact")
        size = checked(_power(base, right, exponent, left.is_number))
        return left**right, size
    if isinstance(node, ast.UnaryOp) and isinstance(node.op, (ast.UAdd, ast.USub)):
        operand, size = _node(node.operand, text, names, unknown, depth + 1)
        return (operand if isinstance(node.op, ast.UAdd) else -operand), size
    if isinstance(node, ast.Constant) and type(node.value) in (int, float):
        literal = ast.get_source_segment(_source(text), node) or ""
        if type(node.value) is int:
            if not literal.isdigit():
                raise _syntax_error(text, f"write integers in decimal digits, not {literal[:40]}")
            digits = len(literal.lstrip("0")) or 1
            if digits > MAX_LITERAL_DIGITS:
                raise _syntax_error(text, f"an integer has at most {MAX_LITERAL_DIGITS} digits; this one has {digits}")
            value = sp.Integer(node.value)
        else:
            value = parse_number(literal)  # a decimal, exactly (its size bounded there)
        return value, _number(value)
    if isinstance(node, ast.Name):
        if node.id in NOT_FINITE:
            raise _syntax_error(text, f"{node.id} is not a finite real number; pass an expression that is defined")
        if node.id in names:
            value = names[node.id]
            return value, (measure(value) if isinstance(value, sp.Basic) else _ATOM)
        if node.id in CONSTANTS:
            return CONSTANTS[node.id], Size(0, 1, 2, 0)
        unknown.append(node.id)
        return sp.Integer(0), _ATOM
    if isinstance(node, ast.Call):
        name = node.func.id if isinstance(node.func, ast.Name) else ast.unparse(node.func)[:40]
        if name not in FUNCTIONS or node.keywords or len(node.args) != 1:
            raise _syntax_error(text, f"{name} is not a known function" if name not in FUNCTIONS
                                else f"{name} takes one argument")
        argument, size = _node(node.args[0], text, names, unknown, depth + 1)
        function = FUNCTIONS[name]
        size = (_power(size, sp.Rational(1, 2), _number(sp.Rational(1, 2)), argument.is_number)
                if name == "sqrt" else _function(function, size))
        checked(size)
        return function(argument), size
    raise _syntax_error(text, f"{type(node).__name__} is not allowed")


def unknown_message(unknown: list[str], names: Mapping[str, sp.Expr], where: str = "") -> str:
    """The refusal of ``unknown`` names: they are listed, then ``where`` (what is accepted) or else ``names``.

    >>> unknown_message(["y"], {"x": sp.Symbol("x")})
    'unknown symbol y: expected one of x'
    """
    plural = "s" if len(unknown) > 1 else ""
    return f"unknown symbol{plural} {', '.join(unknown)}" + (f": {where}" if where else
                                                            f": expected one of {', '.join(names)}")




def singular_arguments(expr: sp.Basic) -> list[sp.Expr]:
    """What must not vanish for ``expr`` to be defined: the bases of negative powers, the arguments of
    ``log`` and the cosines of the arguments of ``tan`` (each once, in the order first met).

    >>> x = sp.Symbol("x")
    >>> singular_arguments(sp.log(x) / (x + 1) + sp.tan(x))
    [x + 1, x, cos(x)]
    """
    found: dict[sp.Expr, None] = {}
    for node in sp.preorder_traversal(expr):
        if node.is_Pow and node.exp.is_negative:
            found[node.base] = None
        elif isinstance(node, sp.log):
            found[node.args[0]] = None
        elif isinstance(node, sp.tan):
            found[sp.cos(node.args[0])] = None
    return list(found)


def defined(expr: sp.Expr) -> sp.Expr:
    """``expr`` itself unless one of its :func:`singular_arguments` is a rational function that is
    identically zero (decided exactly, on flint): then the expression is defined nowhere and
    :class:`~kovrod.core.errors.InputError` says so.  (Sympy evaluates ``1/0`` to ``zoo`` itself; this
    finds the zero it does not see.)

    >>> x = sp.Symbol("x")
    >>> defined(1 / ((x + 1)**2 - x**2 - 2*x - 1))
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: the expression is not defined anywhere: -x**2 - 2*x + (x + 1)**2 - 1 is identically zero (a division by zero or a log(0)); pass one that is defined
    """
    for argument in singular_arguments(expr):
        if is_zero(argument):
            shown = str(argument)
            shown = shown if len(shown) <= 200 else f"a factor of {len(sp.Add.make_args(argument))} terms"
            raise InputError(f"the expression is not defined anywhere: {shown} is identically zero (a division "
                             "by zero or a log(0)); pass one that is defined")
    return expr


def renaming(symbols: Iterable[sp.Symbol], table: Mapping[str, sp.Symbol]) -> dict[sp.Symbol, sp.Symbol]:
    """Each symbol onto ``table``'s symbol of its name, when every assumption it carries holds for that one.

    A symbol with no assumptions (``sympy.Symbol("k1")``, or ``complex=True``, which kovrod's real ``k1``
    implies) is kovrod's; one declared ``positive`` or ``integer`` is refused: sympy may already
    have used what it declares (``sqrt(k1**2)`` became ``k1``), so renaming it would change the claim.

    >>> from kovrod.core.symbols import k1
    >>> renaming([sp.Symbol("k1")], {"k1": k1})
    {k1: k1}
    >>> renaming([sp.Symbol("k1", positive=True)], {"k1": k1})
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: the symbol k1 is declared positive, which kovrod's k1 (real) is not: pass sympy.Symbol('k1') without assumptions, or kovrod.core.symbols.k1
    """
    out = {}
    for x in symbols:
        own = table[x.name]
        stronger = sorted(k for k, v in x.assumptions0.items() if getattr(own, f"is_{k}") != v)
        if stronger:
            given = getattr(x, "_assumptions_orig", None) or {k: x.assumptions0[k] for k in stronger}
            declared = ", ".join(k if v else f"not {k}" for k, v in sorted(given.items()))
            held = ", ".join(k for k, v in own.assumptions0.items() if v and k in ("real", "positive", "integer"))
            raise InputError(f"the symbol {x.name} is declared {declared}, which kovrod's {x.name} ({held or 'no assumptions'})"
                             f" is not: pass sympy.Symbol({x.name!r}) without assumptions, or kovrod.core.symbols.{x.name}")
        out[x] = own
    return out




class _AnyName(dict):
    """The names of :mod:`kovrod.core.symbols` as kovrod's symbols; any other identifier as a plain symbol."""

    def __contains__(self, name: object) -> bool:  # pi and E are the constants (CONSTANTS)
        return isinstance(name, str) and name.isidentifier() and name not in CONSTANTS

    def __missing__(self, name: str) -> sp.Symbol:
        return sp.Symbol(name)


def expression(value: Any) -> sp.Basic:
    """A sympy object from a value of kovrod's general helpers, never by evaluating text.

    Sympy objects pass as they are; text is read by :func:`parse_expression` (the names of
    :mod:`kovrod.core.symbols` are kovrod's symbols, any other name a plain symbol); numbers are converted
    by ``sympy.sympify(..., strict=True)``.  Anything else raises :class:`~kovrod.core.errors.InputError`.

    >>> expression("k1**2 + y").free_symbols == {kovrod_names()["k1"], sp.Symbol("y")}
    True
    >>> expression("pi*y").has(sp.pi)
    True
    >>> expression("nan")
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: cannot read the expression 'nan': nan is not a finite real number; pass an expression that is defined; write e.g. 'k1**2 + a*k2/2' with numbers, variable names, + - * / ** and parentheses
    >>> expression("__import__('os').system('true')")
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: cannot read the expression "__import__('os').system('true')": __import__('os').system is not a known function; write e.g. 'k1**2 + a*k2/2' with numbers, variable names, + - * / ** and parentheses
    """
    if isinstance(value, sp.Basic):
        return value
    if isinstance(value, str):
        return defined(parse_expression(value, _AnyName(kovrod_names())))
    try:
        converted = sp.sympify(value, strict=True)
    except (sp.SympifyError, TypeError, ValueError):
        converted = None
    if not isinstance(converted, sp.Expr):
        raise InputError(f"expected a sympy expression, a number or a string such as 'k1**2 + k2', got "
                         f"{type(value).__name__}")
    return converted


def expressions(values: Any) -> list[sp.Basic]:
    """:func:`expression` of each of a list of values; one value alone (a string, an expression) is refused,
    since its characters or its terms are not the list meant.

    >>> expressions(["k1", 2])
    [k1, 2]
    >>> expressions("nan")
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: expected a list of expressions, e.g. ['k1**2 + k2'], got a single str
    """
    if isinstance(values, (str, sp.Basic)) or not isinstance(values, Iterable):
        raise InputError(f"expected a list of expressions, e.g. ['k1**2 + k2'], got a single {type(values).__name__}")
    return [expression(value) for value in values]


def kovrod_names() -> dict[str, sp.Symbol]:
    """Every shared symbol of :mod:`kovrod.core.symbols` by name (the table for text outside a system).

    >>> kovrod_names()["k1"].is_real
    True
    """
    return {x.name: x for x in vars(symbols).values() if isinstance(x, sp.Symbol)}


def adopt_residual(expr: Any) -> sp.Expr:
    """A residual for :func:`kovrod.core.checks.identity_check`: sympy expressions as given, text parsed safely.

    Text may use the names of :mod:`kovrod.core.symbols`; numbers must be exact.  A sympy tree is not held to
    the parser's size bounds: the residuals kovrod derives itself (the NVE's algebraisation, a level
    check) are larger than any input, and a tree already built costs no parsing.

    >>> adopt_residual("(k1 + 1)**2 - k1**2 - 2*k1 - 1").expand()
    0
    """
    if isinstance(expr, str):
        return parse_expression(expr, kovrod_names(), "a residual given as text may use the names of kovrod.core.symbols")
    if isinstance(expr, sp.Expr):
        return expr
    if isinstance(expr, sp.Basic):
        raise InputError(f"a {type(expr).__name__} is not an expression: a residual is a sympy expression or a "
                         "string such as 'k1**2 - k1*k1'")
    return exact(expr)




__all__ = ["CONSTANTS", "FUNCTIONS", "MAX_BITS", "MAX_DEGREE", "MAX_DEPTH", "MAX_EXPONENT", "MAX_LITERAL_DIGITS", "MAX_TERMS", "MAX_TEXT", "NOT_FINITE", "Size", "adopt_residual", "bounded", "defined", "expression", "expressions", "kovrod_names", "measure", "parse_expression", "renaming", "singular_arguments", "unknown_message"]
