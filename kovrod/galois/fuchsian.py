"""Fuchsian tools for a second-order linear equation ``V'' + p V' + q V = 0`` with rational coefficients.

The singular points (the poles of ``p``, ``q`` and infinity), whether each is
regular, its exponents (the roots of the indicial equation) and the squared
exponent difference; and the checks that the equation is a Riemann P
equation (Fuchsian with exactly three singular points, Fuchs' relation),
the input of Kimura's theorem (:mod:`kovrod.galois.kimura`).

>>> x = sp.Symbol("x")
>>> c = sp.Rational(1, 3)   # the Gauss equation x (1 - x) V'' + (c - 2 x) V' - V/4 = 0 (a = b = 1/2)
>>> tuple((s.where, s.difference_squared) for s in singular_points((c - 2 * x) / (x * (1 - x)), -1 / (4 * x * (1 - x)), x))
((0, 4/9), (1, 4/9), (oo, 0))
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy as sp

from kovrod.core.checks import Check, identity_check
from kovrod.core.errors import InternalError
from kovrod.core.system import canonical_form

z = sp.Symbol("z")
"""The default independent variable of :func:`singular_points`."""


@dataclass(frozen=True)
class SingularPoint:
    """A singular point of ``V'' + p V' + q V = 0``: where, its type, exponents and exponent difference squared."""

    where: sp.Expr           # a number, or sp.oo
    regular: bool
    exponents: tuple[sp.Expr, sp.Expr]
    difference_squared: sp.Expr


def singular_points(p: sp.Expr, q: sp.Expr, variable: sp.Symbol = z) -> list[SingularPoint]:
    """Singular points (poles of p, q, and infinity) with their indicial data.

    Finite point c: regular iff (z - c) p and (z - c)^2 q are finite at c; exponents solve
    rho (rho - 1) + p0 rho + q0 = 0.  Infinity: regular iff z p and z^2 q are finite; the exponents rho
    (V ~ z^-rho) solve rho (rho + 1) - p_inf rho + q_inf = 0.  Poles must be rational numbers.

    >>> tuple(s.where for s in singular_points(1 / z, -1 / (4 * z**2)))
    (0, oo)
    """
    rho = sp.Symbol("rho")
    p, q = canonical_form(p), canonical_form(q)
    poles: list[sp.Expr] = []
    for expr in (p, q):
        denominator = sp.fraction(sp.together(expr))[1]
        for factor, _ in sp.factor_list(denominator, variable)[1]:
            poly = sp.Poly(factor, variable)
            if poly.degree() == 0:
                continue
            if poly.degree() != 1:
                raise InternalError(f"singular points must be rational: {factor} = 0")
            root = canonical_form(-poly.nth(0) / poly.nth(1))
            if root not in poles:
                poles.append(root)
    out = []
    for c in sorted(poles, key=sp.default_sort_key):
        p0 = canonical_form((variable - c) * p)
        q0 = canonical_form((variable - c) ** 2 * q)
        regular = not sp.fraction(p0)[1].subs(variable, c) == 0 and not sp.fraction(q0)[1].subs(variable, c) == 0
        if regular:
            p0, q0 = canonical_form(p0.subs(variable, c)), canonical_form(q0.subs(variable, c))
            roots = tuple(sp.roots(sp.Poly(rho * (rho - 1) + p0 * rho + q0, rho), multiple=True))
            out.append(SingularPoint(c, True, roots, canonical_form((1 - p0) ** 2 - 4 * q0)))
        else:
            out.append(SingularPoint(c, False, (), sp.nan))
    t = sp.Dummy("t")
    pinf = canonical_form((variable * p).xreplace({variable: 1 / t}))
    qinf = canonical_form((variable**2 * q).xreplace({variable: 1 / t}))
    regular = sp.fraction(pinf)[1].subs(t, 0) != 0 and sp.fraction(qinf)[1].subs(t, 0) != 0
    if regular:
        pinf, qinf = canonical_form(pinf.subs(t, 0)), canonical_form(qinf.subs(t, 0))
        roots = tuple(sp.roots(sp.Poly(rho * (rho + 1) - pinf * rho + qinf, rho), multiple=True))
        out.append(SingularPoint(sp.oo, True, roots, canonical_form((pinf - 1) ** 2 - 4 * qinf)))
    else:
        out.append(SingularPoint(sp.oo, False, (), sp.nan))
    return out


def riemann_checks(points: Sequence[SingularPoint], where: str) -> list[Check]:
    """The z-equation is a Riemann P equation: three singular points, all regular, Fuchs' relation."""
    regular = all(pt.regular for pt in points)
    three = len(points) == 3
    claim = "the z-equation is Fuchsian with exactly three singular points (a Riemann P equation)"
    detail = "singular points " + ", ".join(f"{pt.where} ({'regular' if pt.regular else 'irregular'})" for pt in points)
    status = "proved" if regular and three else "refuted"
    out = [Check("riemann", [where], claim, status, "symbolic", detail,
                 witness=None if status == "proved" else {"singular points": str(len(points))})]
    if regular:
        total = sp.Add(*(e for pt in points for e in pt.exponents))
        out.append(identity_check("fuchs", [where], "Fuchs' relation: the exponents add up to (number of singular "
                                  "points) - 2", [total - (len(points) - 2)]))
    return out
