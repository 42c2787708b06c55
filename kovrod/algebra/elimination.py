"""Exact elimination in polynomial systems over a field of rational functions ``Q(p)``, on python-flint.

A system in the variables ``x_1, ..., x_n`` with coefficients in ``K = Q(p)``
(``p``: zero, one or two parameters) is held as :class:`flint.fmpq_mpoly`
numerators in one context whose first ``n`` variables are the ``x`` and the
rest the parameters.  An element of ``K[x]`` is kept up to a unit of ``K``
(a non-zero rational function of ``p``), which changes neither the ideal
nor the zero set.

* :func:`eliminate` solves the equations that are linear, with a coefficient
  in ``K*``, in a variable (``u x + r = 0``, ``u`` free of ``x``), and
  substitutes ``x = -r/u`` into the rest: ``K[x]/I`` is isomorphic to the
  quotient of the remaining variables, and nothing is lost (``u != 0`` is
  tested exactly, in ``K``).
* :func:`factors` gives the irreducible factors over ``K`` (Gauss: a
  factorisation of the numerator over ``Q[x, p]``, the pure-``p`` content
  dropped).
* :func:`reduce` is the normal form modulo a basis over ``K`` by
  pseudo-division (the multiplier, a product of leading coefficients in
  ``Q[p]``, is returned: the quotient is exact).
* :class:`Field` converts to and from sympy's sparse polynomials over ``K``
  (``sympy.polys.rings``), where the Gröbner bases of the small remaining
  systems are computed, and specialises the parameters
  (:meth:`Field.specialise`: ``p`` replaced by rational functions of fewer
  parameters, or numbers).

>>> import sympy as sp
>>> x, y, t = sp.symbols("x y t")
>>> field = Field((x, y), (t,))
>>> p = field.numerator(t * x - y**2)
>>> tuple(str(f) for f, _ in factors(p * field.numerator(y + 1), 2))
('y + 1', 'x*t - y^2')
>>> solved, rest = eliminate([p, field.numerator(x + y - 1)], 2, (0,))
>>> solved[0], rest
((y^2, t), [y^2 + y*t - t])
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field as dataclass_field
from typing import Any

import flint
import sympy as sp
from sympy.polys.rings import PolyElement, PolyRing

from kovrod.core.errors import InternalError
from kovrod.core.parse import expression
from kovrod.core.poly import Poly, content_primitive, context, fraction_to_flint


def powers(p: Poly, index: int) -> list[Poly]:
    """The coefficients of ``p`` as a polynomial in its variable ``index``: ``p = sum_k out[k] x^k``.

    >>> ctx = context(("x", "y"))
    >>> x, y = ctx.gens()
    >>> powers(x**2 * y + x + 3, 0)
    [3, 1, y]
    """
    ctx = p.context()
    buckets: dict[int, dict[tuple[int, ...], Any]] = {}
    for exps, coeff in p.terms():
        exps = list(exps)
        k, exps[index] = exps[index], 0
        buckets.setdefault(k, {})[tuple(exps)] = coeff
    degree = max(buckets, default=0)
    return [ctx.from_dict(buckets.get(k, {})) for k in range(degree + 1)]


def substitute(p: Poly, index: int, numerator: Poly, denominator: Poly) -> Poly:
    """``p(x_index = numerator / denominator) * denominator^d``, ``d`` the degree of ``p`` in ``x_index``.

    >>> ctx = context(("x", "y"))
    >>> x, y = ctx.gens()
    >>> substitute(x**2 + y, 0, y, ctx.constant(2))
    y^2 + 4*y
    """
    parts = powers(p, index)
    out = parts[-1]
    for k in range(len(parts) - 2, -1, -1):
        out = out * numerator + parts[k] * denominator ** (len(parts) - 1 - k)
    return out


def parametric(p: Poly, nvars: int) -> bool:
    """Whether ``p`` is free of the first ``nvars`` variables (an element of ``Q[p]``; flint gives 0 degree -1)."""
    return all(d <= 0 for d in p.degrees()[:nvars])


def eliminate(polys: Sequence[Poly], nvars: int,
              order: Sequence[int]) -> tuple[dict[int, tuple[Poly, Poly]], list[Poly]]:
    """Solve the variables of ``order``, one after the other, from equations ``u x + r = 0`` with ``u`` in ``Q[p]``.

    Stops at the first variable of ``order`` that no equation gives that
    way.  Returns ``{index: (H, D)}`` with ``x_index = H / D`` (``H`` in the
    variables not solved, ``D`` in ``Q[p]``, non-zero) and the remaining
    equations (numerators, zeros dropped), which generate the elimination
    ideal in the other variables.
    """
    equations = [p for p in polys if p != 0]
    solved: dict[int, tuple[Poly, Poly]] = {}
    for index in order:
        for i, e in enumerate(equations):
            parts = powers(e, index)
            if len(parts) == 2 and parametric(parts[1], nvars):
                break
        else:
            break
        u, r = parts[1], parts[0]
        del equations[i]
        numerator, denominator = -r, u
        solved = {j: (substitute(h, index, numerator, denominator), d * denominator ** h.degrees()[index])
                  for j, (h, d) in solved.items()}
        solved[index] = (numerator, denominator)
        equations = [q for q in (substitute(e, index, numerator, denominator) for e in equations) if q != 0]
    return solved, equations


def leading(p: Poly, indices: Sequence[int]) -> tuple[tuple[int, ...], Poly]:
    """The leading monomial of ``p`` in the variables ``indices`` (lex, the first the highest) and its coefficient.

    The coefficient is a polynomial in the other variables.

    >>> ctx = context(("x", "y", "t"))
    >>> x, y, t = ctx.gens()
    >>> leading(t * x * y + 2 * y**2 - t, (1, 0))
    ((2, 0), 2)
    """
    top: tuple[int, ...] | None = None
    terms: dict[tuple[int, ...], Any] = {}
    for exps, coeff in p.terms():
        monomial = tuple(exps[i] for i in indices)
        if top is None or monomial > top:
            top, terms = monomial, {}
        if monomial == top:
            exps = list(exps)
            for i in indices:
                exps[i] = 0
            terms[tuple(exps)] = coeff
    if top is None:
        raise ZeroDivisionError("the zero polynomial has no leading monomial")
    return top, p.context().from_dict(terms)


def reduce(p: Poly, basis: Sequence[Poly], indices: Sequence[int]) -> tuple[Poly, Poly]:
    """Pseudo-reduction of ``p`` modulo ``basis`` in the variables ``indices`` (lex): ``(r, m)`` with ``m p - r`` in
    the ideal of ``basis`` and no term of ``r`` divisible by a leading monomial of ``basis``.

    ``m`` is a product of factors of the leading coefficients of ``basis`` (each step multiplies by
    ``lc / gcd(lc, c)``, ``c`` the coefficient being cancelled); when these are units of ``K`` (polynomials in
    the parameters), ``r / m`` is the normal form of ``p`` over ``K``, exact.

    >>> ctx = context(("x", "y", "t"))
    >>> x, y, t = ctx.gens()
    >>> reduce(x**3 + y, [t * x**2 - 1], (0, 1))
    (x + y*t, t)
    """
    ctx = p.context()
    leads = [leading(g, indices) for g in basis]
    width = len(ctx.names())
    r, out, m = p, ctx.constant(0), ctx.constant(1)
    while r != 0:
        monomial, coeff = leading(r, indices)
        for g, (lm, lc) in zip(basis, leads):
            if all(e >= f for e, f in zip(monomial, lm)):
                exps = [0] * width
                for i, e, f in zip(indices, monomial, lm):
                    exps[i] = e - f
                common = lc.gcd(coeff)
                scale = lc / common
                r = r * scale - (coeff / common) * ctx.from_dict({tuple(exps): 1}) * g
                out, m = out * scale, m * scale
                break
        else:
            exps = [0] * width
            for i, e in zip(indices, monomial):
                exps[i] = e
            term = coeff * ctx.from_dict({tuple(exps): 1})
            out, r = out + term, r - term
    return out, m


def _rename(p: Poly, ctx: flint.fmpq_mpoly_ctx) -> Poly:
    """``p`` in the context ``ctx``, variables matched by name (a variable ``p`` has must be in ``ctx``)."""
    source = p.context().names()
    target = ctx.names()
    positions = [target.index(name) if name in target else None for name in source]
    out = {}
    for exps, coeff in p.terms():
        new = [0] * len(target)
        for position, e in zip(positions, exps):
            if e:
                if position is None:
                    raise InternalError(f"{p} involves a variable outside {target}")
                new[position] = e
        out[tuple(new)] = coeff
    return ctx.from_dict(out)


def factors(p: Poly, nvars: int) -> list[tuple[Poly, int]]:
    """The irreducible factors of ``p`` over ``Q(p)`` (positive degree in the first ``nvars`` variables).

    >>> ctx = context(("x", "t"))
    >>> x, t = ctx.gens()
    >>> factors(t * (x**2 - t**2)**2, 1)
    [(x - t, 2), (x + t, 2)]
    """
    return [(f, m) for f, m in p.factor()[1] if not parametric(f, nvars)]


def primitive(p: Poly) -> Poly:
    """``p`` times a rational: integer coefficients without common factor, the first (lex) one positive
    (:func:`kovrod.core.poly.content_primitive`'s primitive part; zero stays zero).

    >>> primitive(context(("x",)).gens()[0] * flint.fmpq(-2, 3) + 4)
    x - 6
    """
    return content_primitive(p)[1] if p else p


@dataclass(frozen=True)
class Field:
    """The variables ``x`` over ``K = Q(parameters)``: flint numerators and sympy polynomials over ``K``.

    ``ctx`` has the variables first, then the parameters.  :meth:`ring`
    builds sympy's sparse ring over ``K`` in a subset of the variables,
    in a given order (lex).
    """

    variables: tuple[sp.Symbol, ...]
    parameters: tuple[sp.Symbol, ...]
    ctx: flint.fmpq_mpoly_ctx = dataclass_field(init=False, compare=False)
    domain: Any = dataclass_field(init=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "ctx", context(tuple(s.name for s in self.variables + self.parameters)))
        object.__setattr__(self, "domain", sp.QQ.frac_field(*self.parameters) if self.parameters else sp.QQ)

    @property
    def nvars(self) -> int:
        return len(self.variables)

    def numerator(self, expr: sp.Expr) -> Poly:
        """The numerator of a rational function of the variables and parameters (``together``, not reduced)."""
        return fraction_to_flint(expr, self.variables + self.parameters)[0]

    def fraction(self, expr: sp.Expr) -> tuple[Poly, Poly]:
        """``(numerator, denominator)`` of a rational function of the variables and parameters (not reduced)."""
        return fraction_to_flint(expr, self.variables + self.parameters)

    def specialise(self, fraction: tuple[Poly, Poly], source: Field,
                   values: dict[sp.Symbol, sp.Expr]) -> tuple[Poly, Poly]:
        """``N / D`` over ``source`` with its parameters replaced by ``values`` (rational functions of this field's
        parameters), as ``(numerator, denominator)`` over this field; the same variables, a zero ``D`` refused.

        >>> x, a, t = sp.symbols("x a t")
        >>> generic, curve = Field((x,), (a,)), Field((x,), (t,))
        >>> curve.specialise(generic.fraction(x / a + a), generic, {a: 1 / t})
        (x*t^2 + 1, t)
        """
        if source.variables != self.variables:
            raise InternalError("a specialisation keeps the variables")
        symbols = list(source.variables + source.parameters) + [p for p in self.parameters
                                                                if p not in source.parameters]
        names = [symbol.name for symbol in symbols]
        combined = context(tuple(names))
        numerator, denominator = (_rename(q, combined) for q in fraction)
        for parameter, value in values.items():
            index = names.index(parameter.name)
            if expression(value) == parameter:
                continue
            top, bottom = fraction_to_flint(value, symbols)
            degrees = [max(q.degrees()[index], 0) for q in (numerator, denominator)]
            numerator, denominator = (substitute(q, index, top, bottom) * bottom ** (max(degrees) - d)
                                      for q, d in zip((numerator, denominator), degrees))
        if denominator == 0:
            raise ZeroDivisionError(f"{fraction[1]} vanishes at {values}")
        return _rename(numerator, self.ctx), _rename(denominator, self.ctx)

    def ring(self, indices: Sequence[int]) -> PolyRing:
        """sympy's polynomial ring over ``K`` in the variables ``indices`` (in that order, lex)."""
        return PolyRing([self.variables[i] for i in indices], self.domain, sp.lex)

    def scalar(self, p: Poly) -> Any:
        """An element of ``Q[p]`` (a flint polynomial free of the variables) as an element of ``K``."""
        n = self.nvars
        if not self.parameters:
            c = p.coefficient(0) if p.terms() else flint.fmpq(0)
            return sp.QQ(int(c.numerator), int(c.denominator))
        inner = self.domain.field.ring
        numer = inner.from_dict({tuple(int(e) for e in exps[n:]): sp.QQ(int(c.numerator), int(c.denominator))
                                 for exps, c in p.terms()})
        return self.domain.field.new(numer)

    def to_ring(self, p: Poly, ring: PolyRing, indices: Sequence[int]) -> PolyElement:
        """``p`` (in the variables ``indices`` and the parameters only) as an element of ``ring``."""
        n = self.nvars
        buckets: dict[tuple[int, ...], dict[tuple[int, ...], Any]] = {}
        for exps, c in p.terms():
            if any(exps[j] for j in range(n) if j not in indices):
                raise InternalError(f"{p} involves variables outside {[self.variables[i] for i in indices]}")
            buckets.setdefault(tuple(int(exps[i]) for i in indices), {})[exps[n:]] = c
        out = {}
        for monomial, coefficients in buckets.items():
            out[monomial] = self.scalar(self.ctx.from_dict({(0,) * n + k: c for k, c in coefficients.items()}))
        return ring.from_dict(out)

    def _from_scalar(self, value: Any) -> tuple[Poly, Poly]:
        if not self.parameters:
            return self.ctx.constant(flint.fmpq(int(value.numerator), int(value.denominator))), self.ctx.constant(1)
        n = self.nvars
        parts = []
        for poly in (value.numer, value.denom):
            parts.append(self.ctx.from_dict({(0,) * n + tuple(k): flint.fmpq(int(c.numerator), int(c.denominator))
                                             for k, c in poly.terms()}))
        return parts[0], parts[1]

    def from_ring(self, f: PolyElement, indices: Sequence[int]) -> tuple[Poly, Poly]:
        """An element of ``K[x_indices]`` as ``(numerator, denominator)``: flint numerator and ``Q[p]`` denominator."""
        terms = []
        for monomial, coeff in f.terms():
            numer, denom = self._from_scalar(coeff)
            exps = [0] * len(self.ctx.names())
            for i, e in zip(indices, monomial):
                exps[i] = e
            terms.append((self.ctx.from_dict({tuple(exps): 1}), numer, denom))
        common = self.ctx.constant(1)
        for _, _, denom in terms:
            common = common * denom / common.gcd(denom) if not denom.is_one() else common
        numerator = self.ctx.constant(0)
        for monomial, numer, denom in terms:
            numerator += monomial * numer * (common / denom)
        return numerator, common


__all__ = ["Field", "eliminate", "factors", "leading", "parametric", "powers", "primitive", "reduce", "substitute"]
