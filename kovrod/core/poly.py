"""The exact polynomial layer: python-flint multivariate polynomials over Q.

Every polynomial computation that decides a verdict (Lie derivatives, zero
tests, coefficient matrices, gcds, factorisations and resultants of the
conditions on ``(a, b)``) runs on :class:`flint.fmpq_mpoly` in a context
named after the sympy symbols; symbolic parameters are ordinary variables of
the context.  sympy expressions are converted once on the way in
(:func:`to_flint`, a direct walk of the expression tree) and only what is
displayed is built back (:func:`to_sympy`, a direct builder: no ``sp.Poly``).

>>> import sympy as sp
>>> x, y = sp.symbols("x y")
>>> p = to_flint((x + y)**2 - x**2, (x, y))
>>> p
2*x*y + y^2
>>> to_sympy(p, (x, y))
2*x*y + y**2
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from functools import cache
from typing import Any

import flint
import sympy as sp
from sympy.core.basic import _args_sortkey
from sympy.core.mul import _keep_coeff
from sympy.polys.polyutils import _sort_gens

from kovrod.core.params import echo, printable
from kovrod.core.errors import NotRational, ZeroDenominator

Poly = flint.fmpq_mpoly


def _tree(value: Any) -> sp.Basic:
    """A sympy tree from one of kovrod's own values (a tree or an exact number): text is read above this module,
    by :func:`kovrod.core.parse.expression`."""
    return sp.sympify(value, strict=True)


@cache
def context(names: tuple[str, ...]) -> flint.fmpq_mpoly_ctx:
    """The (cached) context of polynomials over Q in the variables ``names`` (lexicographic order).

    >>> context(("a", "b")).names()
    ('a', 'b')
    """
    return flint.fmpq_mpoly_ctx.get(names, "lex")


def ring(symbols: Sequence[sp.Symbol]) -> flint.fmpq_mpoly_ctx:
    """The context whose variables are ``symbols`` (by name)."""
    return context(tuple(x.name for x in symbols))


def rational(value: object) -> sp.Rational:
    """A flint, Python or sympy-domain rational as a sympy ``Rational`` (any ground types).

    >>> rational(flint.fmpq(-3, 4))
    -3/4
    """
    return sp.Rational(int(value.numerator), int(value.denominator))


def fmpq(value: sp.Rational | int) -> flint.fmpq:
    """A sympy rational as a flint ``fmpq``."""
    value = sp.Rational(value)
    return flint.fmpq(int(value.p), int(value.q))


def _walk(expr: sp.Basic, gens: dict[sp.Basic, Poly | tuple[Poly, Poly]], one: Poly,
          fractions: bool) -> tuple[Poly, Poly]:
    """``expr`` as ``(numerator, denominator)`` in the variables ``gens`` (no gcd is taken).

    ``gens`` maps each symbol to a polynomial, or to a ``(numerator, denominator)`` pair (a
    substitution, with ``fractions``).  Sums, products and integer powers only (negative ones with
    ``fractions``); anything else raises :class:`NotRational`.
    """
    memo: dict[sp.Basic, tuple[Poly, Poly]] = {}

    def walk(node: sp.Basic) -> tuple[Poly, Poly]:
        hit = memo.get(node)
        if hit is not None:
            return hit
        if node.is_Rational:
            value = (one * flint.fmpq(int(node.p), int(node.q)), one)
        elif node in gens:
            image = gens[node]
            value = image if isinstance(image, tuple) else (image, one)
        elif node.is_Add:
            num, den = one * 0, one
            for arg in node.args:
                n, d = walk(arg)  # a shared denominator (the terms of a derivative's quotient rule) is kept once
                num, den = ((num + n, den) if d == den else (num + n * den, den) if d == one
                            else (num * d + n, d) if den == one else (num * d + n * den, den * d))
            value = (num, den)
        elif node.is_Mul:
            num, den = one, one
            for arg in node.args:
                n, d = walk(arg)
                num, den = num * n, den * d
            value = (num, den)
        elif node.is_Pow and node.exp.is_Integer and (fractions or node.exp >= 0):
            n, d = walk(node.base)
            e = int(node.exp)
            value = (n**e, d**e) if e >= 0 else (d**-e, n**-e)
            if not value[1]:
                raise ZeroDenominator(f"the expression is not defined anywhere: a denominator of "
                                      f"{echo(printable(expr), 200)} is identically zero; pass one that is defined")
        else:
            raise NotRational(f"not a {'rational function' if fractions else 'polynomial'} in "
                              f"{tuple(gens)}: {expr}")
        memo[node] = value
        return value

    return walk(_tree(expr))


def to_flint(expr: sp.Expr, symbols: Sequence[sp.Symbol]) -> Poly:
    """``expr``, a polynomial in ``symbols`` with rational coefficients, as an ``fmpq_mpoly``.

    Walks the tree once (sums, products, non-negative integer powers);
    anything else (a symbol outside ``symbols``, a function, a negative or
    fractional power) raises ``ValueError``.

    >>> x = sp.Symbol("x")
    >>> to_flint(x**2 / 2 - 1, (x,))
    1/2*x^2 - 1
    >>> to_flint(1 / x, (x,))
    Traceback (most recent call last):
    ...
    kovrod.core.errors.NotRational: not a polynomial in (x,): 1/x
    """
    ctx = ring(symbols)
    return _walk(expr, dict(zip(symbols, ctx.gens())), ctx.constant(1), False)[0]


def _anonymous(expr: sp.Expr) -> tuple[tuple[sp.Symbol, ...], flint.fmpq_mpoly_ctx] | None:
    """The free symbols of ``expr`` and a context with one variable each, if ``expr`` has no other atoms."""
    found = plain_symbols(expr)
    if found is None:
        return None
    symbols = tuple(sorted(found, key=sp.default_sort_key))
    return symbols, context(tuple(f"x{i}" for i in range(len(symbols))))


def expand(expr: sp.Expr) -> sp.Expr | None:
    """The expanded form of a polynomial in plain symbols with rational coefficients, through flint.

    ``None`` when ``expr`` is not such a polynomial (functions, floats, negative powers...).

    >>> x, y = sp.symbols("x y")
    >>> expand((x + y) * (x - y) + y**2)
    x**2
    >>> expand(sp.sin(x)) is None
    True
    """
    found = _anonymous(expr)
    if found is None:
        return None
    symbols, ctx = found
    try:
        value = _walk(expr, dict(zip(symbols, ctx.gens())), ctx.constant(1), False)[0]
    except NotRational:
        return None
    return to_sympy(value, symbols)


def expanded(expr: sp.Expr) -> sp.Expr:
    """``sympy.expand(expr)``, the same tree, through flint when ``expr`` is a polynomial in plain symbols
    with rational coefficients (:func:`expand`), else by sympy.

    >>> x = sp.Symbol("x")
    >>> expanded((x + 1)**2 / 2), expanded(1 / (x + 1) + x)
    (x**2/2 + x + 1/2, x + 1/(x + 1))
    """
    found = expand(expr)
    return sp.expand(expr) if found is None else found


def is_zero(expr: sp.Expr) -> bool | None:
    """Whether a rational function of plain symbols (rational coefficients) is identically zero.

    The numerator over the common denominator is computed in flint; ``None``
    when ``expr`` is not such a rational function.

    >>> x = sp.Symbol("x")
    >>> is_zero(1 / x + 1 / (1 - x) - 1 / (x * (1 - x))), is_zero(x / (x + 1)), is_zero(sp.exp(x))
    (True, False, None)
    """
    found = _anonymous(expr)
    if found is None:
        return None
    symbols, ctx = found
    return not _walk(expr, dict(zip(symbols, ctx.gens())), ctx.constant(1), True)[0]


def plain_symbols(expr: sp.Basic) -> set[sp.Symbol] | None:
    """The symbols of ``expr`` if it is built of symbols, rationals, sums, products and integer powers
    only, else ``None`` (one visit per distinct subtree).

    >>> x, y = sp.symbols("x y")
    >>> sorted(plain_symbols(x / (y + 1) ** 2), key=str), plain_symbols(sp.sqrt(x))
    ([x, y], None)
    """
    symbols: set[sp.Symbol] = set()
    seen: set[sp.Basic] = set()
    stack = [expr]
    while stack:
        node = stack.pop()
        if node in seen:
            continue
        seen.add(node)
        if node.is_Symbol:
            symbols.add(node)
        elif node.is_Add or node.is_Mul or (node.is_Pow and node.exp.is_Integer):
            stack.extend(node.args)
        elif not node.is_Rational:
            return None
    return symbols


def generator_order(symbols: Iterable[sp.Symbol]) -> tuple[sp.Symbol, ...] | None:
    """``symbols`` in sympy's generator order (that of ``Poly`` and ``cancel``), or ``None`` when two
    share a name (a flint context names its variables).

    >>> generator_order(sp.symbols("k1 b a x"))
    (x, a, b, k1)
    """
    return _generator_order(frozenset(symbols))


@cache
def _generator_order(symbols: frozenset[sp.Symbol]) -> tuple[sp.Symbol, ...] | None:
    ordered = tuple(_sort_gens(symbols))
    return ordered if len({x.name for x in ordered}) == len(ordered) else None


def _plain(expr: sp.Expr) -> tuple[sp.Symbol, ...] | None:
    """The free symbols of ``expr`` in sympy's generator order, if it is built of symbols, rationals,
    sums, products and integer powers only (and no two symbols share a name); else ``None``."""
    found = plain_symbols(expr)
    return None if found is None else generator_order(found)


def reduced(numerator: Poly, denominator: Poly) -> tuple[Poly, Poly]:
    """The fraction in lowest terms, normalised as sympy's ``cancel`` normalises it.

    The gcd is divided out; both sides are then scaled to integer coefficients
    with coprime contents, and the denominator's leading coefficient (in the
    context's lexicographic order) is made positive.

    >>> x, y = context(("x", "y")).gens()
    >>> reduced((2*x + 2) * y, 4 * y**2 * (x + 1) / 3)
    (3, 2*y)
    """
    if not denominator:
        raise ZeroDivisionError("zero denominator")
    if not numerator:
        return numerator, denominator.context().constant(1)
    common = numerator.gcd(denominator)
    if not common.is_one():
        numerator, denominator = numerator / common, denominator / common
    coeffs = numerator.coeffs() + denominator.coeffs()
    scale = flint.fmpq(math.lcm(*(int(c.denominator) for c in coeffs)),
                       math.gcd(*(int(c.numerator) for c in coeffs)))
    if denominator.leading_coefficient() < 0:
        scale = -scale
    return numerator * scale, denominator * scale


def from_fraction(numerator: Poly, denominator: Poly, symbols: Sequence[sp.Symbol]) -> sp.Expr:
    """``numerator / denominator`` as sympy builds the result of ``cancel``: the reduced quotient of
    the two expanded sides (:func:`reduced` first; ``symbols`` in the context's order)."""
    if denominator.is_constant():  # a polynomial: its expanded form
        return to_sympy(numerator / denominator, symbols)
    numerator, denominator = reduced(numerator, denominator)
    if denominator.is_one():
        return to_sympy(numerator, symbols)
    return to_sympy(numerator, symbols) / to_sympy(denominator, symbols)


def fraction(expr: sp.Expr) -> tuple[Poly, Poly, tuple[sp.Symbol, ...]] | None:
    """A rational function of plain symbols as ``(numerator, denominator, symbols)`` over a common
    denominator (no gcd taken), in a context whose variables are ``symbols`` in sympy's generator
    order; ``None`` for anything else (functions, floats, fractional powers...)."""
    symbols = _plain(expr)
    if symbols is None:
        return None
    ctx = context(tuple(f"x{i}" for i in range(len(symbols))))
    return (*_walk(expr, dict(zip(symbols, ctx.gens())), ctx.constant(1), True), symbols)


def fraction_in(expr: sp.Expr, symbols: Sequence[sp.Symbol]) -> tuple[Poly, Poly]:
    """``expr`` as ``(numerator, denominator)`` in the context of :func:`fraction` for ``symbols`` (which
    must hold its free symbols; no gcd taken)."""
    ctx = context(tuple(f"x{i}" for i in range(len(symbols))))
    return _walk(expr, dict(zip(symbols, ctx.gens())), ctx.constant(1), True)


def coefficients(p: Poly, symbols: Sequence[sp.Symbol], variables: Sequence[sp.Symbol]) -> dict[tuple[int, ...], sp.Expr]:
    """The coefficients of ``p`` (in ``symbols``) as a polynomial in ``variables``: exponents to sympy
    expressions in the other symbols, in ``sp.Poly(p, *variables).terms()``'s order (lex, descending).

    >>> x, y, c = sp.symbols("x y c")
    >>> X, Y, C = context(("x0", "x1", "x2")).gens()
    >>> coefficients(C * X * Y + 2 * X * Y - Y, (x, y, c), (y, x))
    {(1, 1): c + 2, (1, 0): -1}
    """
    where = [list(symbols).index(v) for v in variables]
    rest = [i for i in range(len(symbols)) if i not in where]
    groups: dict[tuple[int, ...], list] = {}
    for exps, coeff in p.terms():
        groups.setdefault(tuple(int(exps[i]) for i in where), []).append(
            sp.Mul(rational(coeff), *(symbols[i] ** int(exps[i]) for i in rest if exps[i])))
    return {key: sp.Add(*groups[key]) for key in sorted(groups, reverse=True)}


def content_primitive(p: Poly) -> tuple[flint.fmpq, Poly]:
    """``(content, primitive)`` with ``p = content * primitive``, ``primitive`` integral, of content 1 and with a
    positive leading coefficient.

    >>> x, = context(("x",)).gens()
    >>> content_primitive(-x / 2 - 3)
    (-1/2, x + 6)
    """
    coeffs = p.coeffs()
    content = flint.fmpq(math.gcd(*(int(c.numerator) for c in coeffs)),
                         math.lcm(*(int(c.denominator) for c in coeffs)))
    if p.leading_coefficient() < 0:
        content = -content
    return content, p / content


def factor(expr: sp.Expr) -> sp.Expr:
    """``sympy.factor(expr)``, factored in flint for a rational function of plain symbols.

    The same expression sympy returns: the rational content times the irreducible factors over
    Q, each integral, primitive, with a positive leading coefficient in sympy's generator order,
    raised to their multiplicities (negative for the denominator).  Anything else is left to
    ``sympy.factor``.

    >>> x, y = sp.symbols("x y")
    >>> factor((2*x**2 - 2) / (3*y - 3*x*y))
    -2*(x + 1)/(3*y)
    >>> factor(1 - x), factor(sp.sin(x)**2 - 1)
    (1 - x, (sin(x) - 1)*(sin(x) + 1))
    """
    found = fraction(_tree(expr))
    if found is None:
        return sp.factor(expr)
    numerator, denominator, symbols = found
    if not numerator:
        return sp.Integer(0)
    coeff, powers = flint.fmpq(1), []
    for side, sign in ((numerator, 1), (denominator, -1)):
        content, factors = side.factor()
        coeff = coeff * content if sign > 0 else coeff / content
        for f, k in factors:
            scale, f = content_primitive(f)
            coeff = coeff * scale**k if sign > 0 else coeff / scale**k
            powers.append(to_sympy(f, symbols) ** (sign * int(k)))
    return _keep_coeff(rational(coeff), sp.Mul(*powers))


def primitive_numerator(expr: sp.Expr, symbols: Sequence[sp.Symbol]) -> sp.Expr | None:
    """The numerator of ``expr`` in lowest terms, integral and primitive, with a positive leading
    coefficient in the lexicographic order of ``symbols``, expanded; ``None`` unless ``expr`` is a
    rational function of ``symbols`` alone.

    >>> a, b = sp.symbols("a b")
    >>> primitive_numerator((2*a - 4*b**2) / (6*a + 6), (b, a))
    -a + 2*b**2
    """
    ctx = ring(symbols)
    try:
        numerator, denominator = _walk(expr, dict(zip(symbols, ctx.gens())), ctx.constant(1), True)
    except NotRational:
        return None
    common = numerator.gcd(denominator)
    if numerator and not common.is_one():
        numerator = numerator / common
    return to_sympy(content_primitive(numerator)[1], symbols) if numerator else sp.Integer(0)


class Fraction:
    """A rational function ``num / den`` on flint, for arithmetic written once for sympy and flint
    elements alike (``+``, ``-``, ``*``, ``/``); no gcd is taken until :meth:`expr` builds the
    canonical sympy form (:func:`from_fraction`).

    >>> x = sp.Symbol("x")
    >>> f = Fraction.of(1 / x, (x,))
    >>> (f * f - f / 2).expr((x,))
    (2 - x)/(2*x**2)
    """

    __slots__ = ("num", "den")

    def __init__(self, num: Poly, den: Poly) -> None:
        self.num, self.den = num, den

    @classmethod
    def of(cls, expr: sp.Expr, symbols: Sequence[sp.Symbol]) -> "Fraction":
        """``expr``, a rational function of plain ``symbols``, in the context of :func:`fraction_in`."""
        return cls(*fraction_in(_tree(expr), symbols))

    def _lift(self, other: "Fraction | int") -> "Fraction":
        return other if isinstance(other, Fraction) else Fraction(self.den.context().constant(other), self.den.context().constant(1))

    def __add__(self, other: "Fraction | int") -> "Fraction":
        other = self._lift(other)
        if self.den == other.den:
            return Fraction(self.num + other.num, self.den)
        return Fraction(self.num * other.den + other.num * self.den, self.den * other.den)

    __radd__ = __add__

    def __neg__(self) -> "Fraction":
        return Fraction(-self.num, self.den)

    def __sub__(self, other: "Fraction | int") -> "Fraction":
        return self + -self._lift(other)

    def __rsub__(self, other: "Fraction | int") -> "Fraction":
        return self._lift(other) - self

    def __mul__(self, other: "Fraction | int") -> "Fraction":
        other = self._lift(other)
        return Fraction(self.num * other.num, self.den * other.den)

    __rmul__ = __mul__

    def __truediv__(self, other: "Fraction | int") -> "Fraction":
        other = self._lift(other)
        if not other.num:
            raise ZeroDivisionError("division by a zero rational function")
        return Fraction(self.num * other.den, self.den * other.num)

    def expr(self, symbols: Sequence[sp.Symbol]) -> sp.Expr:
        """The canonical sympy form (that of :func:`kovrod.core.system.canonical`)."""
        return from_fraction(self.num, self.den, symbols)


def substitute(expr: sp.Expr, images: Mapping[sp.Basic, Fraction], one: Poly) -> Fraction:
    """``expr``, a rational function of the keys of ``images``, with each key replaced by its image: one
    walk of the tree in :class:`Fraction` arithmetic (no gcd taken); ``one`` is the unit of the images'
    context.

    >>> x, y = sp.symbols("x y")
    >>> f = Fraction.of(y / (y + 1), (y,))
    >>> substitute(x**2 - 1 / x, {x: f}, f.den.context().constant(1)).expr((y,))
    (-3*y**2 - 3*y - 1)/(y**3 + 2*y**2 + y)
    """
    return Fraction(*_walk(_tree(expr), {x: (f.num, f.den) for x, f in images.items()}, one, True))


def leading_coefficient(p: Poly, variables: Sequence[int]) -> Poly:
    """The leading coefficient of ``p`` as a polynomial in the context variables numbered ``variables``
    (lexicographic, in that order): a polynomial in the other variables, as ``sp.Poly(...).LC()``.

    >>> x, y, c = context(("x0", "x1", "x2")).gens()
    >>> leading_coefficient(c * x * y + 2 * x * y - y**3, (0, 1))
    x2 + 2
    """
    terms = list(p.terms())
    if not terms:
        return p
    key = lambda exps: tuple(int(exps[i]) for i in variables)  # noqa: E731
    top = max(key(exps) for exps, _ in terms)
    ctx = p.context()
    return ctx.from_dict({tuple(0 if i in variables else int(e) for i, e in enumerate(exps)): coeff
                          for exps, coeff in terms if key(exps) == top})


def _dense(terms: list[tuple[tuple[int, ...], int]], position: int, count: int) -> list:
    """sympy's dense recursive representation (``Poly.rep.to_list()``) of integer ``terms``."""
    if not terms:
        return []
    if position == count - 1:
        degree = max(e[position] for e, _ in terms)
        row = [0] * (degree + 1)
        for e, c in terms:
            row[degree - e[position]] = c
        return row
    degree = max(e[position] for e, _ in terms)
    return [_dense([(e, c) for e, c in terms if e[position] == d], position + 1, count) for d in range(degree, -1, -1)]


def factor_list(expr: sp.Expr, symbols: Sequence[sp.Symbol]) -> list[tuple[sp.Expr, int]] | None:
    """The irreducible factors over Q of a polynomial in ``symbols`` with their multiplicities, each
    integral, primitive and with a positive leading coefficient (lexicographic in ``symbols``), in
    the order of ``sympy.factor_list(expr, *symbols)``; ``None`` unless ``expr`` is such a polynomial.

    >>> a, b = sp.symbols("a b")
    >>> factor_list(4 * b * (a - 2 * b)**2 * (1 - a), (b, a))
    [(a - 1, 1), (b, 1), (-a + 2*b, 2)]
    """
    ctx = ring(symbols)
    try:
        p = _walk(expr, dict(zip(symbols, ctx.gens())), ctx.constant(1), False)[0]
    except NotRational:
        return None
    if p.is_constant():
        return []
    found = []
    for f, k in p.factor()[1]:
        f = content_primitive(f)[1]
        terms = [(tuple(int(e) for e in exps), int(c.numerator)) for exps, c in f.terms()]
        found.append(((len(_dense(terms, 0, len(symbols))), len(symbols), int(k), "ZZ", _dense(terms, 0, len(symbols))),
                      to_sympy(f, symbols), int(k)))
    return [(f, k) for _, f, k in sorted(found, key=lambda item: item[0])]


def real_roots_between(p: flint.fmpq_poly, low: flint.fmpq, high: flint.fmpq | None) -> int:
    """The number of distinct real roots of a non-zero ``p`` in the open interval ``(low, high)``
    (``high = None``: no upper end), counted exactly with the Sturm sequence of its squarefree part.

    >>> real_roots_between(flint.fmpq_poly([-2, 0, 1]) ** 2, flint.fmpq(0), None)  # (x^2 - 2)^2
    1
    >>> real_roots_between(flint.fmpq_poly([0, -1, 1]), flint.fmpq(0), flint.fmpq(1))  # x^2 - x
    0
    """
    p = divmod(p, p.gcd(p.derivative()))[0] if p.degree() > 0 else p
    chain = [p, p.derivative()]
    while chain[-1] != 0:
        chain.append(-(divmod(chain[-2], chain[-1])[1]))
    chain.pop()

    def changes(values: list[flint.fmpq]) -> int:
        signs = [value > 0 for value in values if value != 0]
        return sum(x != y for x, y in zip(signs, signs[1:]))

    # V(low) - V(high) counts the roots in (low, high]: a root at low is not counted, one at high is.
    above = changes([q.leading_coefficient() for q in chain]) if high is None else changes([q(high) for q in chain])
    return changes([q(low) for q in chain]) - above - (high is not None and p(high) == 0)


def _is_expanded(expr: sp.Expr) -> bool:
    """Whether ``expr`` is a sum of monomials: rationals times positive integer powers of symbols."""
    return all(factor.is_Rational or factor.is_Symbol
               or (factor.is_Pow and factor.base.is_Symbol and factor.exp.is_Integer and factor.exp > 0)
               for term in sp.Add.make_args(expr) for factor in sp.Mul.make_args(term))


def derivatives(expr: sp.Expr, variables: Sequence[sp.Symbol]) -> tuple[sp.Expr, ...] | None:
    """``sp.diff(expr, x)`` for ``x`` in ``variables``, the same trees, from flint, when ``expr`` is an
    expanded polynomial (a sum of monomials; its derivatives are sums of monomials too); else ``None``.

    >>> x, y = sp.symbols("x y")
    >>> derivatives(3 * x**2 * y - y / 2, (x, y))
    (6*x*y, 3*x**2 - 1/2)
    >>> derivatives((x + y) ** 2, (x,)) is None
    True
    """
    expr = _tree(expr)
    if not _is_expanded(expr):
        return None
    symbols = generator_order(plain_symbols(expr) | set(variables))
    if symbols is None:
        return None
    p = fraction_in(expr, symbols)[0]
    return tuple(to_sympy(p.derivative(symbols.index(x)), symbols) for x in variables)


def cancel(expr: sp.Expr) -> sp.Expr | None:
    """``sympy.cancel(sympy.together(expr))`` for a rational function of plain symbols, through flint.

    The same expression sympy returns (the reduced quotient, normalised as :func:`reduced` says);
    ``None`` when ``expr`` is not such a rational function.

    >>> x, y = sp.symbols("x y")
    >>> cancel((x**2 - y**2) / (2*x - 2*y) + 1 / (x + y))
    (x**2 + 2*x*y + y**2 + 2)/(2*x + 2*y)
    >>> cancel(sp.sqrt(x)) is None
    True
    """
    found = fraction(_tree(expr))
    if found is None:
        return None
    numerator, denominator, symbols = found
    return from_fraction(numerator, denominator, symbols)


def to_sympy(p: Poly, symbols: Sequence[sp.Symbol]) -> sp.Expr:
    """The polynomial ``p`` as a sympy expression in ``symbols`` (a direct sum of monomials).

    The monomials are distinct products of powers of distinct symbols, so sympy's canonical ``Mul``
    and ``Add`` are their factors and terms in sympy's argument order (``_args_sortkey``, the number
    first): built as such (``_from_args``), without the flattening that ``sp.Mul(*factors)`` and
    ``sp.Add(*terms)`` would do to reach the same trees (about 5x the time).  The trees are equal,
    argument by argument, to the flattened ones (tests/test_poly.py compares them).

    >>> x, y = sp.symbols("x y")
    >>> to_sympy(to_flint(3 * x * y**2 - y / 2, (x, y)), (x, y))
    3*x*y**2 - y/2
    """
    terms = []
    for exps, coeff in p.terms():
        factors = sorted((x if e == 1 else sp.Pow(x, int(e)) for x, e in zip(symbols, exps) if e), key=_args_sortkey)
        number = rational(coeff)
        if number != 1 or not factors:
            factors.insert(0, number)
        terms.append(factors[0] if len(factors) == 1 else sp.Mul._from_args(factors))
    if len(terms) < 2:
        return terms[0] if terms else sp.S.Zero
    terms.sort(key=_args_sortkey)
    return sp.Add._from_args([t for t in terms if t.is_Number] + [t for t in terms if not t.is_Number])


def univariate(p: Poly) -> flint.fmpq_poly:
    """``p``, a polynomial in (at most) one of its context's variables, as a dense ``fmpq_poly``.

    >>> x, y = context(("x", "y")).gens()
    >>> univariate(y**2 / 3 - 1)
    1/3*x^2 + (-1)
    """
    coefficients = {int(sum(exps)): c for exps, c in p.terms()}
    return flint.fmpq_poly([coefficients.get(k, 0) for k in range(max(coefficients, default=-1) + 1)])


def fraction_to_flint(expr: sp.Expr, symbols: Sequence[sp.Symbol]) -> tuple[Poly, Poly]:
    """A rational function of ``symbols`` as ``(numerator, denominator)`` polynomials (not reduced)."""
    numerator, denominator = sp.fraction(sp.together(_tree(expr)))
    return to_flint(sp.expand(numerator), symbols), to_flint(sp.expand(denominator), symbols)


def divides(q: Poly, p: Poly) -> bool:
    """Whether ``q`` divides ``p`` exactly.

    >>> x = sp.Symbol("x")
    >>> divides(to_flint(x - 1, (x,)), to_flint(x**2 - 1, (x,)))
    True
    """
    return divmod(p, q)[1] == 0


def grouped(p: Poly, variables: Sequence[int]) -> list[Poly]:
    """The coefficients of ``p`` as a polynomial in the context variables numbered ``variables``: one
    polynomial in the other variables per monomial, in the monomials' lexicographic order (descending).

    >>> x, y, c = context(("x0", "x1", "x2")).gens()
    >>> grouped(c * x * y + 2 * x * y - y, (0, 1))
    [x2 + 2, -1]
    """
    ctx, groups = p.context(), {}
    for exps, coeff in p.terms():
        key = tuple(int(exps[i]) for i in variables)
        rest = tuple(0 if i in variables else int(e) for i, e in enumerate(exps))
        groups.setdefault(key, {})[rest] = coeff
    return [ctx.from_dict(groups[key]) for key in sorted(groups, reverse=True)]


def _affine_rows(equations: Sequence[Poly], unknowns: Sequence[int]) -> list[list[Poly]] | None:
    """Each equation ``sum_j c_j x_j + c_0`` as the row ``[c_1, ..., c_n, c_0]`` (the ``c`` free of the
    unknowns); ``None`` when an equation is not affine in the unknowns."""
    rows = []
    for p in equations:
        degrees = p.degrees()
        if any(sum(int(exps[i]) for i in unknowns) > 1 for exps in p.monoms()):
            return None
        constant = p.subs({p.context().names()[i]: 0 for i in unknowns if degrees[i]})
        rows.append([p.derivative(i) if degrees[i] else p * 0 for i in unknowns] + [constant])
    return rows


def echelon(rows: Sequence[Sequence[Any]], width: int, one: Any) -> tuple[list[int], list[list[Any]]]:
    """The pivot columns and rows of the reduced row echelon form of ``rows`` over the fraction field
    of the entries' ring (fraction-free Gauss-Jordan elimination with Bareiss' exact division: every
    entry stays a minor, so degrees grow linearly).  The entries are flint polynomials whose ``/`` is
    exact division (``fmpq_mpoly``, ``fmpq_poly``); ``one`` is the ring's unit.  Zero rows are dropped.

    >>> import flint
    >>> t = flint.fmpq_poly([0, 1])
    >>> pivots, rows = echelon([[t, t**2], [t + 1, t]], 2, t**0)
    >>> tuple(pivots)
    (0, 1)
    """
    m = [list(r) for r in rows if any(r)]
    pivots: list[int] = []
    previous = one
    for j in range(width):
        done = len(pivots)
        if done == len(m):
            break
        i = next((i for i in range(done, len(m)) if m[i][j]), None)
        if i is None:
            continue
        m[done], m[i] = m[i], m[done]
        top = m[done]
        p = top[j]
        for k, row in enumerate(m):
            if k != done:
                e = row[j]
                m[k] = [(p * x - e * y) / previous if e and y else (p * x) / previous if x else x  # zeros stay
                        for x, y in zip(row, top)]
        previous = p
        pivots.append(j)
    return pivots, m


def affine_solution(equations: Sequence[Poly], unknowns: Sequence[int]) -> list[Fraction] | None:
    """The unique solution for the context variables numbered ``unknowns`` of equations affine in them,
    over the field of fractions of the other variables (generic values, as ``sympy.linsolve``), as
    :class:`Fraction` s; ``None`` when an equation is not affine, or the solution is not unique, or
    there is none.

    >>> x, y, p = context(("x0", "x1", "x2")).gens()
    >>> tuple((s.num, s.den) for s in affine_solution([p * x - y, x + y - 1], (0, 1)))
    ((1, x2 + 1), (x2, x2 + 1))
    """
    rows = _affine_rows(equations, unknowns)
    if rows is None or not equations:
        return None
    n = len(unknowns)
    pivots, m = echelon(rows, n + 1, equations[0].context().constant(1))
    if pivots != list(range(n)):
        return None
    return [Fraction(-row[n], row[i]) for i, row in enumerate(m[:n])]


def nullspace(rows: Sequence[Sequence[Poly]], n: int, one: Poly) -> list[list[Fraction]]:
    """The null space of a matrix with ``n`` columns over the fraction field of its entries' ring: one
    vector per non-pivot column of the reduced row echelon form, that column's entry 1 and the others
    of the free columns 0 (the parametrisation of ``sympy.linsolve``); ``one`` is the ring's unit.

    >>> x, p = context(("x0", "x1")).gens()
    >>> tuple(tuple((f.num, f.den) for f in v) for v in nullspace([[p, -1, 0 * p]], 3, p**0))
    (((1, x1), (1, 1), (0, 1)), ((0, x1), (0, 1), (1, 1)))
    """
    pivots, m = echelon([list(r) for r in rows], n, one)
    basis = []
    for f in (j for j in range(n) if j not in pivots):
        vector = [Fraction(one * 0, one)] * n
        vector[f] = Fraction(one, one)
        for i, pc in enumerate(pivots):
            vector[pc] = Fraction(-m[i][f], m[i][pc])
        basis.append(vector)
    return basis


def affine_consistent(equations: Sequence[Poly], unknowns: Sequence[int]) -> bool | None:
    """Whether equations affine in the variables numbered ``unknowns`` have a solution for generic values
    of the other variables; ``None`` when an equation is not affine.

    >>> x, y, p = context(("x0", "x1", "x2")).gens()
    >>> affine_consistent([x + y - p, 2 * x + 2 * y], (0, 1)), affine_consistent([p * x - y], (0, 1))
    (False, True)
    """
    rows = _affine_rows(equations, unknowns)
    if rows is None:
        return None
    if not rows:
        return True
    n = len(unknowns)
    return n not in echelon(rows, n + 1, equations[0].context().constant(1))[0]


def rational_points(equations: Sequence[Poly], positive: Sequence[int] = ()) -> list[tuple[flint.fmpq, ...]] | None:
    """Every common zero of polynomials in all their context's variables, when the set of zeros with
    the variables numbered ``positive`` non-zero is finite and rational and a Groebner basis is not
    needed to find it; else ``None``.  Zeros where a ``positive`` variable vanishes may be dropped.

    An equation ``c x + r`` (``c`` a non-zero number, ``r`` free of ``x``) is solved for ``x`` and
    substituted into the others; the monomial content in the ``positive`` variables is divided out
    (they are non-zero); once every equation is in one variable, the rational roots of their gcd are
    tried in turn.  A gcd with an irreducible factor of degree above one, or a variable left free, gives
    ``None``.

    >>> x, y = context(("x0", "x1")).gens()
    >>> rational_points([x + y - 2, y**2 - 1])
    [(1, 1), (3, -1)]
    >>> rational_points([x * (x + y)], (0,)) is None
    True
    """
    if not equations:
        return None
    ctx = equations[0].context()
    names, gens = ctx.names(), ctx.gens()
    found: list[tuple[flint.fmpq, ...]] = []

    def value(q: Poly) -> flint.fmpq:
        return q.leading_coefficient() if q else flint.fmpq(0)

    def settle(eqs: list[Poly], order: list[tuple[int, Poly]]) -> bool:
        """Collect the zeros of ``eqs`` (in the variables not in ``order``); ``order`` lists the variables
        solved so far, each as a polynomial in those solved after it.  ``False``: not decidable here."""
        left = []
        for p in eqs:
            if not p:
                continue
            shift = tuple(int(e) if i in positive else 0 for i, e in enumerate(p.term_content().degrees()))
            if any(shift):
                p = p / ctx.from_dict({shift: 1})
            if p.is_constant():
                return True  # a non-zero constant: no zero here
            left.append(p)
        free = [i for i in range(len(names)) if i not in dict(order)]
        if not left:
            if free:
                return False  # a variable left free: not a finite set
            point: dict[str, flint.fmpq] = {}
            for i, q in reversed(order):  # back-substitution
                point[names[i]] = value(q.subs(point) if point else q)
            found.append(tuple(point[name] for name in names))
            return True
        for p in left:
            for i in free:
                coefficient = p.derivative(i)
                rest = p - coefficient * gens[i]
                if coefficient.is_constant() and coefficient and not rest.degrees()[i]:
                    solved = -rest / coefficient
                    images = [solved if j == i else g for j, g in enumerate(gens)]
                    return settle([q.compose(*images) for q in left if q is not p], [*order, (i, solved)])
        used = {i for p in left for i, d in enumerate(p.degrees()) if d}
        if len(used) != 1:
            return False
        (i,) = used
        common = left[0]
        for p in left[1:]:
            common = common.gcd(p)
        roots = []
        for f, _ in common.factor()[1]:
            if f.degrees()[i] > 1:
                return False
            roots.append(value(-f.subs({names[i]: 0}) / f.derivative(i)))
        return all(settle([q.subs({names[i]: r}) for q in left], [*order, (i, ctx.constant(r))]) for r in roots)

    if not settle(list(equations), []):
        return None
    return sorted(set(found))


__all__ = ["Fraction", "Poly", "affine_consistent", "affine_solution", "cancel", "coefficients", "content_primitive", "context", "derivatives", "divides", "expand", "expanded", "factor", "factor_list", "fmpq", "fraction", "fraction_in", "fraction_to_flint",
           "from_fraction", "generator_order", "grouped", "is_zero", "leading_coefficient", "nullspace", "plain_symbols", "primitive_numerator", "rational", "rational_points", "real_roots_between", "reduced", "ring", "substitute", "to_flint", "to_sympy", "univariate"]
