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
numbers (the denominator of ``r`` splits over Q); otherwise :class:`~kovrod.core.errors.NotSplit` is raised.

The work is bounded: a case whose polynomial would have degree above ``max_degree``
(:data:`MAX_DEGREE`), or that would try more than ``max_candidates`` (:data:`MAX_CANDIDATES`)
combinations of local exponents, is not searched, and the answer is *undecided*
(``case`` ``None``) with the bound named in ``detail`` -- never a guess, never an
unbounded search.  Cases 2 and 3 (rational data) solve their linear equations on
python-flint polynomials, one monomial at a time.

>>> x = sp.Symbol("x")
>>> kovacic(x).case            # Airy: no Liouvillian solution
4
>>> kovacic(x**2 + 1).case, kovacic(x**2 + 1).omega   # exp(x^2/2)
(1, x)
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field
from typing import Any

import flint
import sympy as sp

from kovrod.galois.kimura import integer_part
from kovrod.algebra.linalg import rational_nullspace
from kovrod.core.errors import InputError, NotSplit
from kovrod.core.poly import fmpq, rational
from kovrod.core.parse import parse_expression

X = sp.Symbol("x")

MAX_DEGREE = 60
"""The largest degree of the polynomial ``P`` searched for in any case (larger: undecided)."""

MAX_CANDIDATES = 20000
"""The most combinations of local exponents tried in one case (more: undecided)."""


@dataclass(frozen=True)
class Result:
    """Kovacic's verdict: the case (1-4, or ``None`` when a bound stopped the search), the group type, and the
    Riccati data found."""

    case: int | None
    group: str
    omega: sp.Expr | None = None       # case 1: a solution is exp(int omega)
    polynomial: sp.Expr | None = None  # the polynomial P found (cases 1-3)
    n: int | None = None               # case 3: degree of the minimal polynomial of omega
    detail: str = ""

    @property
    def liouvillian(self) -> bool | None:
        """True in cases 1-3, False in case 4, None when undecided."""
        return None if self.case is None else self.case != 4


@dataclass
class _Limits:
    """The bounds of one run and what they stopped (one sentence per stopped search)."""

    max_degree: int
    max_candidates: int
    stopped: list[str] = field(default_factory=list)

    def candidates(self, case: int, sets: list[list[int]], inf: list[int]):
        """The combinations ``(e_inf, choice)`` of case ``case``, at most ``max_candidates`` of them."""
        combos = itertools.product(inf, itertools.product(*sets))
        for count, combo in enumerate(combos):
            if count == self.max_candidates:
                self.stopped.append(f"case {case}: more than {self.max_candidates} combinations of local exponents "
                                    f"(max_candidates = {self.max_candidates})")
                return
            yield combo

    def allows(self, case: int, degree: int) -> bool:
        """Whether a polynomial of ``degree`` may be searched for; if not, say so."""
        if degree <= self.max_degree:
            return True
        self.stopped.append(f"case {case}: a polynomial of degree {degree} exceeds max_degree = {self.max_degree}")
        return False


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


def _univariate(expr: sp.Expr, x: sp.Symbol) -> flint.fmpq_poly | None:
    """A polynomial in ``x`` over Q as a flint polynomial, or None if it is not one."""
    poly = sp.Poly(expr, x)
    if not poly.domain.is_QQ and not poly.domain.is_ZZ:
        return None
    return flint.fmpq_poly([fmpq(c) for c in reversed(poly.all_coeffs())])


def _rational_operator(coefficients: list[sp.Expr], x: sp.Symbol):
    """``P -> sum_j coefficients[j] P^(j)`` times a common denominator, on flint polynomials; None off Q(x)."""
    fractions = [sp.fraction(sp.cancel(c)) for c in coefficients]
    common = sp.lcm([den for _, den in fractions]) if fractions else sp.Integer(1)
    cleared = [_univariate(sp.cancel(num * common / den), x) for num, den in fractions]
    if any(c is None for c in cleared):
        return None

    return lambda P: _apply(cleared, P)


def _apply(coefficients: list[flint.fmpq_poly], P: flint.fmpq_poly) -> flint.fmpq_poly:
    """``sum_j coefficients[j] P^(j)``."""
    total, derivative = flint.fmpq_poly([]), P
    for c in coefficients:
        total += c * derivative
        derivative = derivative.derivative()
    return total


def _flint_solution(apply, degree: int) -> flint.fmpq_poly | None:
    """A monic polynomial P of ``degree`` with ``apply(P) = 0`` (``apply`` linear on flint polynomials), or None.

    ``apply`` is evaluated on the monomials; a null vector of their images with last entry 1 is ``P``.
    """
    images = [apply(flint.fmpq_poly([0] * k + [1])) for k in range(degree + 1)]
    rows = max(image.degree() for image in images) + 1
    if rows == 0:
        return flint.fmpq_poly([0] * degree + [1])
    matrix = flint.fmpq_mat(rows, degree + 1, [images[k][i] for i in range(rows) for k in range(degree + 1)])
    for vector in rational_nullspace(matrix):
        if vector[degree] != 0:
            found = flint.fmpq_poly([c / vector[degree] for c in vector])
            return found if apply(found) == 0 else None
    return None


def _from_flint(P: flint.fmpq_poly, x: sp.Symbol) -> sp.Expr:
    return sum((rational(c) * x**k for k, c in enumerate(P.coeffs())), sp.Integer(0))


def _polynomial_solution(coefficients: list[sp.Expr], degree: int, x: sp.Symbol) -> sp.Expr | None:
    """A monic polynomial P of ``degree`` with ``sum_j coefficients[j] P^(j) = 0`` identically, or None.

    Over Q(x) the linear equations are solved on flint polynomials; otherwise (square roots in the
    coefficients, case 1) with sympy's ``linsolve``, the candidate checked with minimal polynomials.
    """
    operator = _rational_operator(coefficients, x)
    if operator is not None:
        found = _flint_solution(operator, degree)
        return None if found is None else _from_flint(found, x)

    def equation(P: sp.Expr) -> sp.Expr:
        return sum(c * sp.diff(P, x, j) for j, c in enumerate(coefficients))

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


def _case1(r: sp.Expr, poles: list[_Pole], infinity: _Pole, x: sp.Symbol, limits: _Limits) -> Result | None:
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
    for inf, choice in limits.candidates(1, options, list(dict.fromkeys(inf_options))):
        d = _is_nonnegative_integer(inf[1] - sum(alpha for _, alpha, _ in choice))
        if d is None or not limits.allows(1, d):
            continue
        omega = sum(head + alpha / t for head, alpha, t in choice) + inf[0]
        P = _polynomial_solution([sp.diff(omega, x) + omega**2 - r, 2 * omega, sp.Integer(1)], d, x)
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


def _pole_polynomials(poles: list[_Pole], x: sp.Symbol) -> tuple[flint.fmpq_poly, list[flint.fmpq_poly]]:
    """``S = prod (x - c)`` over the finite poles and its cofactors ``S / (x - c)``, on flint."""
    s_poly = _univariate(sp.expand(sp.Mul(*(x - pole.where for pole in poles))), x)
    return s_poly, [s_poly // flint.fmpq_poly([-fmpq(pole.where), 1]) for pole in poles]


def _case2(r: sp.Expr, poles: list[_Pole], infinity: _Pole, x: sp.Symbol, limits: _Limits) -> Result | None:
    sets, inf = _e_sets(poles, infinity, None)
    s_poly, cofactors = _pole_polynomials(poles, x)
    numer, denom = (_univariate(part, x) for part in sp.fraction(r))
    ds, dn, dd = s_poly.derivative(), numer.derivative(), denom.derivative()
    for e_inf, choice in limits.candidates(2, sets, inf):
        twice = e_inf - sum(choice)
        if twice < 0 or twice % 2 or not limits.allows(2, twice // 2):
            continue
        d = twice // 2
        # theta = T / S; the equation P^(3) + 3 theta P^(2) + (3 theta^2 + 3 theta^(1) - 4 r) P^(1)
        # + (theta^(2) + 3 theta theta^(1) + theta^3 - 4 r theta - 2 r^(1)) P = 0 times S^3 D^2 (r = N / D)
        T = sum((fmpq(sp.Rational(e, 2)) * c for e, c in zip(choice, cofactors)), flint.fmpq_poly([]))
        dT = T.derivative()
        w = dT * s_poly - T * ds                                       # theta' = w / S^2
        coefficients = [
            ((dT.derivative() * s_poly - T * ds.derivative()) * s_poly - 2 * ds * w + 3 * T * w + T**3) * denom**2
            - 4 * numer * T * s_poly**2 * denom - 2 * (dn * denom - numer * dd) * s_poly**3,
            (3 * T**2 + 3 * w) * s_poly * denom**2 - 4 * numer * s_poly**3 * denom,
            3 * T * s_poly**2 * denom**2,
            s_poly**3 * denom**2]
        P = _flint_solution(lambda P, coefficients=coefficients: _apply(coefficients, P), d)
        if P is not None:
            theta = sum(sp.Rational(e, 2) / (x - pole.where) for e, pole in zip(choice, poles))
            return Result(2, "imprimitive (dihedral)", None, _from_flint(P, x), detail=f"d = {d}, theta = {theta}")
    return None


def _case3(r: sp.Expr, poles: list[_Pole], infinity: _Pole, x: sp.Symbol, limits: _Limits) -> Result | None:
    # S theta and S^2 r are polynomials over Q (poles of order <= 2): the recursion runs on flint polynomials
    s_poly, cofactors = _pole_polynomials(poles, x)
    s2r = _univariate(sp.cancel(_from_flint(s_poly, x) ** 2 * r), x)
    ds = s_poly.derivative()
    for n, group in ((4, "tetrahedral"), (6, "octahedral"), (12, "icosahedral")):
        sets, inf = _e_sets(poles, infinity, n)
        for e_inf, choice in limits.candidates(3, sets, inf):
            d = sp.Rational(n, 12) * (e_inf - sum(choice))
            if not d.is_integer or d < 0 or not limits.allows(3, int(d)):
                continue
            s_theta = sum((fmpq(sp.Rational(n * e, 12)) * c for e, c in zip(choice, cofactors)), flint.fmpq_poly([]))

            def equation(P: flint.fmpq_poly, s_theta=s_theta, n=n) -> flint.fmpq_poly:
                current, previous = -P, flint.fmpq_poly([])
                for i in range(n, -1, -1):
                    previous, current = current, (-s_poly * current.derivative() + ((n - i) * ds - s_theta) * current
                                                  - (n - i) * (i + 1) * s2r * previous)
                return current

            P = _flint_solution(equation, int(d))
            if P is not None:
                return Result(3, f"finite primitive ({group})", None, _from_flint(P, x), n, detail=f"n = {n}, d = {d}")
    return None


def _adopt(r: Any, x: sp.Symbol) -> sp.Expr:
    """``r`` over the one variable ``x``: text parsed safely, a symbol named like ``x`` taken as ``x``.

    >>> _adopt("1/x - 3/(16*x^2)", X) == 1 / X - sp.Rational(3, 16) / X**2
    True
    """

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


def kovacic(r: sp.Expr | str, x: sp.Symbol = X, *, max_degree: int = MAX_DEGREE,
            max_candidates: int = MAX_CANDIDATES) -> Result:
    """Run Kovacic's algorithm on ``y'' = r y`` (``r`` rational over Q in ``x``, rational poles).

    A case that needs a polynomial of degree above ``max_degree`` or more than ``max_candidates`` combinations of
    local exponents stops the run: the result is undecided (``case`` ``None``), the bound in ``detail``.

    >>> kovacic(1 / X - sp.Rational(3, 16) / X**2).case    # y = x^(1/4) exp(+-2 sqrt(x)): dihedral
    2
    >>> kovacic(X**2 + 3).polynomial                      # y = x exp(x^2/2)
    x
    >>> kovacic(X**2 + 3, max_degree=0).detail
    'undecided: case 1: a polynomial of degree 1 exceeds max_degree = 0'
    """

    for name, value in (("max_degree", max_degree), ("max_candidates", max_candidates)):
        if not isinstance(value, int) or isinstance(value, bool) or value < 0:
            raise InputError(f"{name} must be a non-negative integer, got {value!r}")
    limits = _Limits(max_degree, max_candidates)
    r = sp.cancel(_adopt(r, x))
    poles, infinity = _local(r, x)
    orders = [p.order for p in poles]
    tried = []
    cases = ((1, _case1, all(o == 1 or o % 2 == 0 for o in orders) and (infinity.order % 2 == 0 or infinity.order > 2)),
             (2, _case2, any(o == 2 or (o % 2 == 1 and o > 2) for o in orders)),
             (3, _case3, all(o <= 2 for o in orders) and infinity.order >= 2))
    for number, run, applies in cases:
        if not applies:
            continue
        tried.append(number)
        if (found := run(r, poles, infinity, x, limits)) is not None:
            return found
        if limits.stopped:   # a later case found would not be the group: stop here
            return Result(None, "undecided", detail="undecided: " + "; ".join(dict.fromkeys(limits.stopped)))
    return Result(4, "SL(2, C)", detail=f"cases tried: {', '.join(map(str, tried)) or 'none (necessary conditions fail)'}")


def summary(result: Result) -> dict[str, Any]:
    """A JSON-ready account of a result."""
    return {"case": result.case, "group": result.group, "liouvillian": result.liouvillian,
            "omega": None if result.omega is None else str(result.omega),
            "polynomial": None if result.polynomial is None else str(result.polynomial), "detail": result.detail}


__all__ = ["MAX_CANDIDATES", "MAX_DEGREE", "Result", "X", "kovacic", "normal_form", "normal_form_residual", "summary"]
