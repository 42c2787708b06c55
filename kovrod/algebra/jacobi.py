"""The differential ring of the Jacobi elliptic functions, on flint: rational functions of sn, cn, dn.

Rational functions are python-flint :class:`kovrod.core.poly.Fraction` s in a
context of numbered variables (:func:`fraction_variables`).  A derivation is
given by the rates of some variables (:func:`chain_rate`, the chain rule);
squares of variables are reduced by their images (:func:`replace_squares`).
:class:`JacobiRing` is the ring of ``sn``, ``cn``, ``dn`` of ``u = omega s``
with parameter ``m`` (symbols :data:`SN`, :data:`CN`, :data:`DN`): rates
``sn' = omega cn dn``, ``cn' = -omega sn dn``, ``dn' = -omega m sn cn`` and the
normal form modulo ``sn^2 + cn^2 = 1``, ``dn^2 + m sn^2 = 1``.

It is algebra (a differential ring and normal forms modulo an ideal), not
Galois theory: so it sits in :mod:`kovrod.algebra`, below the analyses that
use it (:mod:`kovrod.analysis.twistless`).

>>> ring = JacobiRing.over([CN], m)
>>> ring.expr(ring.normal_form(ring.rate(ring.rate(ring.of(CN))), CN))   # cn'' = omega^2 ((2m - 1) cn - 2m cn^3)
-2*CN**3*m*omega**2 + 2*CN*m*omega**2 - CN*omega**2
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from functools import cache, cached_property

import sympy as sp

from kovrod.core.errors import InternalError
from kovrod.core.poly import Fraction, Poly, affine_solution, context, fraction_in, substitute

#: Jacobi elliptic functions sn, cn, dn of u = omega s with parameter m, as ring variables.
SN, CN, DN = sp.symbols("SN CN DN", real=True)
#: The frequency ``omega`` (``u = omega s``) and the parameter ``m`` of the Jacobi functions.
omega, m = sp.symbols("omega m", positive=True)


def fraction_variables(symbols: Sequence[sp.Symbol]) -> dict[sp.Basic, Fraction]:
    """Each of ``symbols`` as a variable of the flint context named as :func:`kovrod.core.poly.fraction_in` names it.

    >>> x, y = sp.symbols("x y")
    >>> fraction_variables((x, y))[y].expr((x, y))
    y
    """
    one = context(tuple(f"x{i}" for i in range(len(symbols)))).constant(1)
    return {x: Fraction(g, one) for x, g in zip(symbols, one.context().gens())}


def chain_rate(f: Fraction, chain: dict[int, Fraction]) -> Fraction:
    """d/ds of a rational function on flint when the context variable numbered ``i`` has the rate ``chain[i]``
    (the others are constant): the chain rule on numerator and denominator, then the quotient rule.

    >>> x, y = sp.symbols("x y")
    >>> v = fraction_variables((x, y))
    >>> chain_rate(v[y] / v[x], {0: v[y], 1: v[x]}).expr((x, y))   # x' = y, y' = x: (y/x)' = 1 - y^2/x^2
    (x**2 - y**2)/x**2
    """
    one = f.den.context().constant(1)

    def derivative(p: Poly) -> Fraction:
        total = Fraction(p * 0, one)
        for i, rate in chain.items():
            slope = p.derivative(i)
            if slope:
                total = total + Fraction(slope, one) * rate
        return total

    top, bottom = derivative(f.num), derivative(f.den)
    if not bottom.num:
        return top / Fraction(f.den, one)
    return (top * Fraction(f.den, one) - Fraction(f.num, one) * bottom) / Fraction(f.den**2, one)


def replace_squares(f: Fraction, squares: dict[int, Fraction]) -> Fraction:
    """``f`` with the square of each context variable numbered in ``squares`` replaced by its image (free of
    those variables), so that they are left of degree <= 1: the numerator's terms are grouped by the halves
    of their exponents.  The denominator must be free of them (else InternalError).

    >>> x, y = sp.symbols("x y")
    >>> v = fraction_variables((x, y))
    >>> one = Fraction(v[x].den, v[x].den)
    >>> replace_squares(v[x] * v[x] * v[x] + v[y], {0: one - v[y]}).expr((x, y))   # x^2 = 1 - y
    -x*y + x + y
    """
    where = list(squares)
    if any(f.den.degrees()[i] for i in where):
        raise InternalError("a denominator involves a variable whose square is replaced")
    groups: dict[tuple[int, ...], dict[tuple[int, ...], object]] = {}
    for exps, coeff in f.num.terms():
        kept = [int(e) for e in exps]
        key = tuple(kept[i] // 2 for i in where)
        for i in where:
            kept[i] %= 2
        groups.setdefault(key, {})[tuple(kept)] = coeff
    images = [squares[i] for i in where]
    tops = [max((key[n] for key in groups), default=0) for n in range(len(where))]
    ctx = f.num.context()
    total, den = ctx.constant(0), f.den
    for key, terms in groups.items():
        term = ctx.from_dict(terms)
        for image, u, top in zip(images, key, tops):
            term *= image.num**u * image.den**(top - u)
        total += term
    for image, top in zip(images, tops):
        den *= image.den**top
    return Fraction(total, den)


@cache
def _squares(last: sp.Symbol, modulus: sp.Expr) -> tuple[tuple[sp.Symbol, sp.Expr], ...]:
    """The squares of the two Jacobi functions other than ``last``, in ``last**2``: solved (on flint) from the
    relations sn^2 + cn^2 = 1, dn^2 + m sn^2 = 1 (``m`` = ``modulus``), which are linear in the squares.

    >>> _squares(CN, m)
    ((SN, 1 - CN**2), (DN, CN**2*m - m + 1))
    """
    functions = (SN, CN, DN)
    squares = sp.symbols("sn2 cn2 dn2")
    named = dict(zip((x**2 for x in functions), squares))
    relations = [r.xreplace(named) for r in (SN**2 + CN**2 - 1, DN**2 + modulus * SN**2 - 1)]
    symbols = (*squares, *sorted(modulus.free_symbols, key=str))
    unknowns = [i for i, x in enumerate(functions) if x != last]
    solution = affine_solution([fraction_in(r, symbols)[0] for r in relations], unknowns)
    if solution is None:
        raise InternalError(f"the Jacobi relations do not fix the other squares in terms of {last}**2")
    back = {squares[functions.index(last)]: last**2}
    return tuple((functions[i], f.expr(symbols).xreplace(back)) for i, f in zip(unknowns, solution))


@dataclass(frozen=True)
class JacobiRing:
    """Rational functions of sn, cn, dn of ``u = omega s`` and parameters, on flint (:class:`kovrod.core.poly.Fraction`).

    ``symbols`` are the context's variables, ``sn, cn, dn, omega`` first; ``modulus`` is the parameter ``m``
    of the functions, an expression in the other variables.

    >>> ring = JacobiRing.over([SN], m)
    >>> ring.expr(ring.rate(ring.of(SN)))
    CN*DN*omega
    """

    symbols: tuple[sp.Symbol, ...]
    modulus: sp.Expr

    @classmethod
    def over(cls, exprs: Sequence[sp.Expr], modulus: sp.Expr, substituted: Iterable[sp.Symbol] = ()) -> JacobiRing:
        """The ring of the free symbols of ``exprs`` and ``modulus``, but those ``substituted`` away."""
        free = set().union(modulus.free_symbols, *(e.free_symbols for e in exprs)) - set(substituted)
        return cls((SN, CN, DN, omega, *sorted(free - {SN, CN, DN, omega}, key=str)), modulus)

    @cached_property
    def variables(self) -> dict[sp.Basic, Fraction]:
        """Each of ``symbols`` as its own variable."""
        return fraction_variables(self.symbols)

    @property
    def one(self) -> Poly:
        """The unit of the context."""
        return self.variables[SN].den

    def of(self, expr: sp.Expr, images: dict[sp.Basic, Fraction] | None = None) -> Fraction:
        """``expr`` with the symbols ``images`` maps replaced (the ring's own variables stand for themselves)."""
        return substitute(expr, {**self.variables, **(images or {})}, self.one)

    @cached_property
    def modulus_value(self) -> Fraction:
        """``modulus`` in the ring."""
        return self.of(self.modulus)

    @cached_property
    def chain(self) -> dict[int, Fraction]:
        """The rates of sn, cn, dn (variables 0, 1, 2): cn dn, -sn dn, -m sn cn, times omega."""
        sn, cn, dn, w = (self.variables[x] for x in (SN, CN, DN, omega))
        return {0: w * cn * dn, 1: -(w * sn * dn), 2: -(w * self.modulus_value * sn * cn)}

    def rate(self, f: Fraction) -> Fraction:
        """d/ds: sn' = cn dn, cn' = -sn dn, dn' = -m sn cn (times omega), by :func:`chain_rate`."""
        return chain_rate(f, self.chain)

    def normal_form(self, f: Fraction, last: sp.Symbol) -> Fraction:
        """``f`` modulo sn^2 + cn^2 = 1, dn^2 + m sn^2 = 1, the two functions other than ``last`` of degree <= 1.

        The squares of those two are replaced by their values in ``last`` (:func:`_squares`): the relations,
        solved so, are a lex Groebner basis over the parameters' fraction field (leading monomials the two
        coprime squares), so the normal form is zero exactly on the ideal (:func:`replace_squares`).
        """
        return replace_squares(f, {self.symbols.index(x): self.of(v) for x, v in _squares(last, self.modulus)})

    def expr(self, f: Fraction) -> sp.Expr:
        """The canonical sympy form of ``f``."""
        return f.expr(self.symbols)
