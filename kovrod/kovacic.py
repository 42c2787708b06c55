"""Kovacic's algorithm: Liouvillian solutions of ``y'' = r y`` with ``r`` in Q(x).

J. Kovacic, "An algorithm for solving second order linear homogeneous differential
equations", J. Symbolic Comput. 2 (1986) 3-43.  The differential Galois group ``G``
of ``y'' = r y`` is an algebraic subgroup of SL(2, C), and exactly one of:

1. ``G`` is reducible (triangular): a solution ``exp(int omega)``, ``omega`` rational (case 1);
2. ``G`` is imprimitive (conjugate to a subgroup of the infinite dihedral group):
   ``omega`` algebraic of degree 2 (case 2);
3. ``G`` is finite primitive (tetrahedral, octahedral, icosahedral): ``omega`` algebraic
   of degree 4, 6 or 12 (case 3);
4. ``G = SL(2, C)``: no Liouvillian solution (case 4).

In cases 1-3 the identity component of ``G`` is solvable; in case 4 it is not.  Each
case is tried in turn, after its necessary conditions on the pole orders; a case succeeds
when a polynomial ``P`` of the computed degree solves the case's linear equation exactly
(its coefficients are found by exact linear algebra; algebraic numbers appear as square
roots of rationals and are decided with minimal polynomials).  Poles must be rational
numbers (the denominator of ``r`` splits over Q); otherwise :class:`NotSplit` is raised.

>>> x = sp.Symbol("x")
>>> kovacic(x).case            # Airy: no Liouvillian solution
4
>>> kovacic(x**2 + 1).case, kovacic(x**2 + 1).omega   # exp(x^2/2)
(1, x)
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from typing import Any

import sympy as sp

from kovrod.kimura import integer_part

X = sp.Symbol("x")


class NotSplit(ValueError):
    """The poles of ``r`` are not all rational: this implementation does not apply."""


@dataclass(frozen=True)
class Result:
    """Kovacic's verdict: the case (1-4), the group type, and the Riccati data found."""

    case: int
    group: str
    omega: sp.Expr | None = None       # case 1: a solution is exp(int omega)
    polynomial: sp.Expr | None = None  # the polynomial P found (cases 1-3)
    n: int | None = None               # case 3: degree of the minimal polynomial of omega
    detail: str = ""

    @property
    def liouvillian(self) -> bool:
        return self.case != 4


def normal_form(p: sp.Expr, q: sp.Expr, x: sp.Symbol = X) -> sp.Expr:
    """``r`` with ``y'' + p y' + q y = 0`` equivalent to ``w'' = r w`` (``y = w exp(-1/2 int p)``).

    >>> normal_form(1 / X, 1 - sp.Rational(1, 4) / X**2)   # Bessel of order 1/2
    -1
    """
    return sp.cancel(p**2 / 4 + sp.diff(p, x) / 2 - q)


def normal_form_residual(p: sp.Expr, q: sp.Expr, x: sp.Symbol = X) -> sp.Expr:
    """The residual proving :func:`normal_form`: with ``y = w E``, ``E'/E = -p/2`` and ``w'' = r w``,
    ``y'' + p y' + q y`` divided by ``E`` (``w, w'`` as symbols) must vanish identically."""
    w0, w1 = sp.symbols("w0 w1")
    r = normal_form(p, q, x)
    e1 = -p / 2                                     # E'/E
    e2 = sp.diff(e1, x) + e1**2                     # E''/E
    y0, y1, y2 = w0, w1 + e1 * w0, r * w0 + 2 * e1 * w1 + e2 * w0
    return y2 + p * y1 + q * y0


# ---------------------------------------------------------------- local data


def _series(numer: sp.Poly, denom: sp.Poly, terms: int) -> list[sp.Expr]:
    """The first ``terms`` coefficients of the power series numer/denom (denom(0) != 0)."""
    n_coeffs = [numer.nth(i) for i in range(terms)]
    d_coeffs = [denom.nth(i) for i in range(terms)]
    out: list[sp.Expr] = []
    for k in range(terms):
        value = n_coeffs[k] - sum(d_coeffs[j] * out[k - j] for j in range(1, k + 1))
        out.append(value / d_coeffs[0])
    return out


def _sqrt_series(u: list[sp.Expr], terms: int) -> list[sp.Expr]:
    v = [sp.sqrt(u[0])]
    for k in range(1, terms):
        v.append(sp.expand((u[k] - sum(v[i] * v[k - i] for i in range(1, k))) / (2 * v[0])))
    return v


@dataclass(frozen=True)
class _Pole:
    where: sp.Expr          # a rational, or sp.oo
    order: int
    coefficients: tuple      # series of r (x - c)^order at c, or of r x^order... (see _local)


def _local(r: sp.Expr, x: sp.Symbol) -> tuple[list[_Pole], _Pole]:
    numer, denom = sp.fraction(sp.cancel(r))
    num, den = sp.Poly(numer, x, domain="QQ"), sp.Poly(denom, x, domain="QQ")
    lc = den.LC()
    num, den = num.quo_ground(lc), den.quo_ground(lc)
    poles = []
    for factor, multiplicity in den.factor_list()[1]:
        if factor.degree() != 1:
            raise NotSplit(f"the pole polynomial {factor.as_expr()} has no rational root")
        c = -factor.nth(0) / factor.nth(1)
        t = sp.Symbol("t")
        shifted_num = sp.Poly(num.as_expr().subs(x, c + t), t)
        rest = sp.Poly(sp.cancel(den.as_expr().subs(x, c + t) / t**multiplicity), t)
        poles.append(_Pole(c, multiplicity, tuple(_series(shifted_num, rest, multiplicity + 4))))
    order = den.degree() - num.degree()
    t = sp.Symbol("t")
    rev_num = sp.Poly(sp.expand(num.as_expr().subs(x, 1 / t) * t**num.degree()), t)
    rev_den = sp.Poly(sp.expand(den.as_expr().subs(x, 1 / t) * t**den.degree()), t)
    # r(1/t) = t^order * rev_num / rev_den
    infinity = _Pole(sp.oo, order, tuple(_series(rev_num, rev_den, max(-order, 0) + 6)))
    return sorted(poles, key=lambda p: p.where), infinity


def _b(pole: _Pole) -> sp.Expr:
    """The coefficient of 1/(x - c)^2 (order-2 pole) or of 1/x^2 at infinity (0 if the order there is > 2)."""
    if pole.where is sp.oo:
        return pole.coefficients[0] if pole.order == 2 else sp.Integer(0)
    return pole.coefficients[0]


def _is_nonnegative_integer(value: sp.Expr) -> int | None:
    found = integer_part(value, 0)
    return found if found is not None and found >= 0 else None


def _polynomial_solution(equation, degree: int, x: sp.Symbol) -> sp.Expr | None:
    """A monic polynomial P of ``degree`` with ``equation(P) = 0`` identically, or None."""
    cs = sp.symbols(f"c0:{degree}") if degree else ()
    P = x**degree + sum(c * x**i for i, c in enumerate(cs))
    numer = _numerator(equation(P))
    if numer == 0:
        return P
    poly = sp.Poly(numer, x)
    eqs = [sp.expand(c) for c in poly.coeffs()]
    if not cs:
        return P if all(_zero(e) for e in eqs) else None
    solutions = sp.linsolve(eqs, list(cs))
    if not solutions:
        return None
    (values,) = solutions
    if any(v.free_symbols & set(cs) for v in values):
        values = tuple(v.xreplace({c: 0 for c in cs}) for v in values)
    candidate = P.xreplace(dict(zip(cs, values)))
    return candidate if _zero(_numerator(equation(candidate))) else None


def _numerator(expr: sp.Expr) -> sp.Expr:
    """The expanded numerator of a rational expression (``cancel`` over a common denominator, no ``expand`` of
    the rational whole, which is slow)."""
    return sp.expand(sp.fraction(sp.cancel(sp.together(expr)))[0])


def _zero(expr: sp.Expr) -> bool:
    expr = sp.expand(expr)
    if expr == 0:
        return True
    if expr.free_symbols:
        return all(_zero(c) for c in sp.Poly(expr, *expr.free_symbols).coeffs())
    return sp.minimal_polynomial(expr, sp.Dummy("t")).as_poly().degree() == 1 and integer_part(expr, 0) == 0


# ---------------------------------------------------------------- the three cases


def _case1(r: sp.Expr, poles: list[_Pole], infinity: _Pole, x: sp.Symbol) -> Result | None:
    options = []
    for pole in poles:
        t = x - pole.where
        if pole.order == 1:
            options.append([(sp.Integer(0), sp.Integer(1), t)])
        elif pole.order == 2:
            s = sp.sqrt(1 + 4 * _b(pole))
            options.append([(sp.Integer(0), sp.Rational(1, 2) + sign * s / 2, t) for sign in (1, -1)])
        else:
            nu = pole.order // 2
            v = _sqrt_series(list(pole.coefficients), nu + 1)
            head = sum(v[k] * t ** (k - nu) for k in range(nu - 1))
            b = pole.coefficients[nu - 1] - sum(v[i] * v[nu - 1 - i] for i in range(nu) if nu - 1 - i <= nu - 2 and i <= nu - 2)
            options.append([(sign * head, sp.Rational(1, 2) * (sign * b / v[0] + nu), t) for sign in (1, -1)])
    if infinity.order > 2:
        inf_options = [(sp.Integer(0), sp.Integer(0)), (sp.Integer(0), sp.Integer(1))]
    elif infinity.order == 2:
        s = sp.sqrt(1 + 4 * _b(infinity))
        inf_options = [(sp.Integer(0), sp.Rational(1, 2) + sign * s / 2) for sign in (1, -1)]
    else:
        nu = -infinity.order // 2
        v = _sqrt_series(list(infinity.coefficients), nu + 2)
        head = sum(v[k] * x ** (nu - k) for k in range(nu + 1))
        b = infinity.coefficients[nu + 1] - sum(v[i] * v[nu + 1 - i] for i in range(1, nu + 1))
        inf_options = [(sign * head, sp.Rational(1, 2) * (sign * b / v[0] - nu)) for sign in (1, -1)]
    for inf in dict.fromkeys(inf_options):
        for choice in itertools.product(*options):
            d = _is_nonnegative_integer(inf[1] - sum(alpha for _, alpha, _ in choice))
            if d is None:
                continue
            omega = sum(head + alpha / t for head, alpha, t in choice) + inf[0]
            P = _polynomial_solution(
                lambda P, omega=omega: sp.diff(P, x, 2) + 2 * omega * sp.diff(P, x)
                + (sp.diff(omega, x) + omega**2 - r) * P, d, x)
            if P is not None:
                full = sp.cancel(omega + sp.diff(P, x) / P)
                return Result(1, "reducible (triangular)", full, P, detail=f"d = {d}")
    return None


def _e_sets(poles: list[_Pole], infinity: _Pole, n: int | None) -> tuple[list[list[int]], list[int]]:
    """E_c and E_oo for case 2 (``n is None``) or case 3 with ``n``; only integers are kept."""
    def order2(pole: _Pole) -> list[int]:
        s = sp.sqrt(1 + 4 * _b(pole))
        if n is None:
            values = [sp.Integer(2), 2 + 2 * s, 2 - 2 * s]
        else:
            values = [6 + sp.Rational(12 * k, n) * s for k in range(-n // 2, n // 2 + 1)]
        return sorted({v for v in (integer_part(x, 0) for x in values) if v is not None})

    sets = []
    for pole in poles:
        if pole.order == 1:
            sets.append([4] if n is None else [12])
        elif pole.order == 2:
            sets.append(order2(pole))
        else:
            sets.append([pole.order])
    if n is None:
        if infinity.order > 2:
            inf = [0, 2, 4]
        elif infinity.order == 2:
            inf = order2(infinity)
        else:
            inf = [infinity.order]
    else:
        inf = order2(infinity)
    return sets, inf


def _case2(r: sp.Expr, poles: list[_Pole], infinity: _Pole, x: sp.Symbol) -> Result | None:
    sets, inf = _e_sets(poles, infinity, None)
    for e_inf in inf:
        for choice in itertools.product(*sets):
            twice = e_inf - sum(choice)
            if twice < 0 or twice % 2:
                continue
            d = twice // 2
            theta = sum(sp.Rational(e, 2) / (x - pole.where) for e, pole in zip(choice, poles))

            def equation(P, theta=theta):
                return (sp.diff(P, x, 3) + 3 * theta * sp.diff(P, x, 2)
                        + (3 * theta**2 + 3 * sp.diff(theta, x) - 4 * r) * sp.diff(P, x)
                        + (sp.diff(theta, x, 2) + 3 * theta * sp.diff(theta, x) + theta**3 - 4 * r * theta
                           - 2 * sp.diff(r, x)) * P)

            P = _polynomial_solution(equation, d, x)
            if P is not None:
                return Result(2, "imprimitive (dihedral)", None, P, detail=f"d = {d}, theta = {theta}")
    return None


def _case3(r: sp.Expr, poles: list[_Pole], infinity: _Pole, x: sp.Symbol) -> Result | None:
    S = sp.Mul(*(x - pole.where for pole in poles))
    for n, group in ((4, "tetrahedral"), (6, "octahedral"), (12, "icosahedral")):
        sets, inf = _e_sets(poles, infinity, n)
        for e_inf in inf:
            for choice in itertools.product(*sets):
                d = sp.Rational(n, 12) * (e_inf - sum(choice))
                if not d.is_integer or d < 0:
                    continue
                theta = sum(sp.Rational(n * e, 12) / (x - pole.where) for e, pole in zip(choice, poles))
                # S theta and S^2 r are polynomials (poles of order <= 2): the recursion stays polynomial
                s_theta, s2r, ds = sp.expand(sp.cancel(S * theta)), sp.expand(sp.cancel(S**2 * r)), sp.diff(S, x)

                def equation(P, s_theta=s_theta, s2r=s2r, ds=ds, n=n):
                    current, previous = -P, sp.Integer(0)
                    for i in range(n, -1, -1):
                        nxt = (-S * sp.diff(current, x) + ((n - i) * ds - s_theta) * current
                               - (n - i) * (i + 1) * s2r * previous)
                        previous, current = current, sp.expand(nxt)
                    return current

                P = _polynomial_solution(equation, int(d), x)
                if P is not None:
                    return Result(3, f"finite primitive ({group})", None, P, n, detail=f"n = {n}, d = {d}")
    return None


def _adopt(r: Any, x: sp.Symbol) -> sp.Expr:
    """``r`` over the one variable ``x``: text parsed safely, a symbol named like ``x`` taken as ``x``.

    >>> _adopt("1/x - 3/(16*x^2)", X) == 1 / X - sp.Rational(3, 16) / X**2
    True
    """
    from kovrod.adopt import parse_expression
    from kovrod.params import InputError

    if isinstance(r, str):
        return parse_expression(r, {x.name: x}, where=f"r is a rational function of {x}")
    try:
        r = sp.sympify(r, strict=True)
    except sp.SympifyError:
        raise InputError(f"r must be a rational function of {x} over Q, got {type(r).__name__}") from None
    r = r.xreplace({y: x for y in r.free_symbols if y.name == x.name})
    if r.free_symbols - {x}:
        raise InputError(f"r must be rational in {x} over Q, got symbols {sorted(map(str, r.free_symbols - {x}))}")
    return r


def kovacic(r: sp.Expr | str, x: sp.Symbol = X) -> Result:
    """Run Kovacic's algorithm on ``y'' = r y`` (``r`` rational over Q in ``x``, rational poles).

    >>> kovacic(1 / X - sp.Rational(3, 16) / X**2).case    # y = x^(1/4) exp(+-2 sqrt(x)): dihedral
    2
    """
    r = sp.cancel(_adopt(r, x))
    poles, infinity = _local(r, x)
    orders = [p.order for p in poles]
    tried = []
    if all(o == 1 or o % 2 == 0 for o in orders) and (infinity.order % 2 == 0 or infinity.order > 2):
        tried.append(1)
        if (found := _case1(r, poles, infinity, x)) is not None:
            return found
    if any(o == 2 or (o % 2 == 1 and o > 2) for o in orders):
        tried.append(2)
        if (found := _case2(r, poles, infinity, x)) is not None:
            return found
    if all(o <= 2 for o in orders) and infinity.order >= 2:
        tried.append(3)
        if (found := _case3(r, poles, infinity, x)) is not None:
            return found
    return Result(4, "SL(2, C)", detail=f"cases tried: {', '.join(map(str, tried)) or 'none (necessary conditions fail)'}")


def summary(result: Result) -> dict[str, Any]:
    """A JSON-ready account of a result."""
    return {"case": result.case, "group": result.group, "liouvillian": result.liouvillian,
            "omega": None if result.omega is None else str(result.omega),
            "polynomial": None if result.polynomial is None else str(result.polynomial), "detail": result.detail}


__all__ = ["NotSplit", "Result", "X", "kovacic", "normal_form", "normal_form_residual", "summary"]
