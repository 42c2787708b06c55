"""First integrals: conservation, involution, independence, and where an integral survives.

All verdicts are decided on canonical polynomial forms (:func:`kovrod.core.system.canonical`)
and carry an mpmath witness (:mod:`kovrod.core.checks`).

>>> from kovrod.models.kirchhoff import static_system
>>> from kovrod.models.poisson import hamiltonian
>>> conservation_check("H", hamiltonian(), static_system()).status
'proved'
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from functools import cache

import mpmath
import sympy as sp

from kovrod.core.checks import Check, Numeric, derived_identity_check
from kovrod.core.errors import InputError, NotRational
from kovrod.models.poisson import raw_bracket
from kovrod.models.static import StaticRod, straight_only
from kovrod.core.symbols import STATE
from kovrod.core.system import System, adopt, adopt_point
from kovrod.models.kirchhoff import static_system
from kovrod.core.poly import fmpq, fraction_in, plain_symbols, rational, rational_points, to_flint


def conservation_check(name: str, function: sp.Expr, system: System) -> Check:
    """Decide whether ``function`` is conserved along ``system`` (its Lie derivative vanishes).

    A refutation carries an exact state (and parameter values, if symbolic)
    where the derivative is non-zero.  The claim differentiates in the System's own independent
    variable (``s`` for a rod, ``t`` for the heavy top).
    """

    function = adopt(function, system)  # refuses what is not a System, unknown symbols, what is too large
    rate = f"d{name}/d{system.independent}" if " " not in name else f"d/d{system.independent} ({name})"
    return derived_identity_check("conserved", [name], f"{rate} = 0 along the {system.name or 'flow'}",
                           [system.rate(function)], functions=[function])


@straight_only
def involution_check(model: StaticRod, names: tuple[str, str], f: sp.Expr, h: sp.Expr) -> Check:
    """Decide whether ``{f, h} = 0`` for the Lie–Poisson bracket of the rod ``model``.

    >>> involution_check(StaticRod(1, 1), ("k3", "H"), "k3", "(k1**2 + k2**2 + k3**2)/2 + g3").status
    'proved'
    """

    system = model.system
    f, h = adopt(f, system), adopt(h, system)
    return derived_identity_check("involution", list(names), f"{{{names[0]}, {names[1]}}} = 0",
                           [raw_bracket(f, h, model.a, model.b)], functions=[f, h])


def independence_check(functions: Mapping[str, sp.Expr], point: Mapping[sp.Symbol, sp.Rational]) -> Check:
    """Prove functional independence: the gradients have full rank at an exact rational ``point``.

    Full rank at one point proves independence on an open dense set (the
    functions are polynomials); a lower rank there leaves the claim
    ``undecided``.  The numeric witness is the smallest singular value of the
    same Jacobian, computed with mpmath at 50 digits.
    """

    names = list(functions)
    adopted = [adopt(f, static_system()) for f in functions.values()]
    point = adopt_point(point, static_system())
    at_point = jacobian_at(adopted, point)
    if at_point is None:
        at_point = sp.Matrix([[sp.diff(f, x) for x in STATE] for f in adopted]).xreplace(point)
    if at_point.free_symbols:
        raise InputError(f"the point must fix every variable and parameter; free: {sorted(map(str, at_point.free_symbols))}")
    if not all(x.is_Rational for x in at_point):
        raise InputError("independence is decided for rational functions defined at the point: pass polynomials "
                         "(or quotients of them) in k1, k2, k3, g1, g2, g3 and a point where no denominator vanishes")
    found = rank(at_point)
    full = found == len(names)
    with mpmath.workdps(50):
        matrix = mpmath.matrix([[mpmath.mpf(sp.Rational(x).p) / sp.Rational(x).q for x in row]
                                for row in at_point.tolist()])
        smallest = min(mpmath.svd_r(matrix, compute_uv=False))
        numeric = Numeric(50, 1, mpmath.nstr(smallest, 5), agrees=(smallest > mpmath.mpf(10) ** -25) == full,
                          quantity="smallest singular value")
    witness = {str(x): str(v) for x, v in sorted(point.items(), key=lambda kv: kv[0].name)}
    # Full rank at one point proves independence; a rank drop at one point refutes nothing.
    status = "proved" if full else "undecided"
    detail = f"the gradients have rank {found} of {len(names)} at the point"
    if not full:
        detail += " (a rank drop at one point does not decide dependence)"
    return Check("independent", names, f"{', '.join(names)} are functionally independent",
                 status, "symbolic", detail, witness=witness, numeric=numeric)


def rank(matrix: sp.Matrix) -> int:
    """The rank of a matrix of rationals, on flint (``fmpq_mat``); of anything else, by sympy.

    >>> rank(sp.Matrix([[1, 2], [2, 4]])), rank(sp.Matrix([[1, sp.sqrt(2)], [sp.sqrt(2), 2]]))
    (1, 1)
    """
    import flint

    if not all(isinstance(x, sp.Rational) for x in matrix):
        return matrix.rank()
    return flint.fmpq_mat(matrix.rows, matrix.cols, [fmpq(x) for x in matrix]).rank()


def jacobian_at(functions: Sequence[sp.Expr], point: Mapping[sp.Symbol, sp.Rational],
                variables: Sequence[sp.Symbol] = STATE) -> sp.Matrix | None:
    """The Jacobian of rational ``functions`` with respect to ``variables`` (the state by default), at an
    exact ``point`` fixing all their symbols: values and derivatives on flint (the quotient rule at the
    point); ``None`` otherwise (sympy then differentiates).

    >>> from kovrod.core.symbols import k1, k2
    >>> jacobian_at([k1**2 * k2], {k1: sp.Integer(2), k2: sp.Integer(3)})
    Matrix([[12, 4, 0, 0, 0, 0]])
    >>> jacobian_at([k1 / k2], {k1: sp.Integer(2), k2: sp.Integer(4)}, (k1, k2))
    Matrix([[1/4, -1/8]])
    """

    found = [plain_symbols(f) for f in functions]
    if (any(s is None or not s <= set(point) for s in found) or len({x.name for x in point}) != len(point)
            or not all(isinstance(v, sp.Rational) for v in point.values())):
        return None
    symbols = tuple(point)
    at = [fmpq(point[x]) for x in symbols]
    try:
        fractions = [fraction_in(f, symbols) for f in functions]
    except (NotRational, ZeroDivisionError):
        return None
    rows = []
    for num, den in fractions:
        value, scale = num(*at), den(*at)
        if scale == 0:
            return None
        rows.append([rational((num.derivative(symbols.index(x))(*at) * scale - value * den.derivative(symbols.index(x))(*at))
                              / scale**2) if x in point else sp.Integer(0) for x in variables])
    return sp.Matrix(rows)


def conservation_conditions(
    candidate: sp.Expr, unknowns: Sequence[sp.Symbol], system: System
) -> list[dict[sp.Symbol, sp.Expr]]:
    """All values of ``unknowns`` (coefficients and/or parameters) for which ``candidate`` is conserved.

    The Lie derivative's numerator is a polynomial in the state; each of its
    coefficients must vanish.  The resulting polynomial system in the unknowns
    is solved exactly: by elimination on flint when its solutions are finitely many and rational
    (:func:`kovrod.core.poly.rational_points`), else from a lex Groebner basis
    (:func:`sympy.solve_poly_system`); unknowns declared positive (such as ``a``, ``b``) keep only
    positive values.

    >>> from kovrod.models.kirchhoff import static_system
    >>> from kovrod.core.symbols import a, b, k1, k3, g1, g3
    >>> c4 = (k3**2 - k1**2 - 2*g3)**2 + (2*k1*k3 - 2*g1)**2
    >>> conservation_conditions(c4, [a, b], static_system())
    [{a: 1/2, b: 1}]
    """

    unknowns = tuple(unknowns)
    if not all(isinstance(u, sp.Symbol) for u in unknowns):
        raise InputError("unknowns must be sympy symbols, e.g. [a, b] from kovrod.core.symbols or sympy.symbols('x0:3')")
    candidate = adopt(candidate, system, unknowns)
    own = tuple(adopt(u, system, unknowns) for u in unknowns)  # a user's plain a is the system's a
    return [dict(solution) for solution in _conditions(candidate, own, system)]


@cache
def _conditions(candidate: sp.Expr, unknowns: tuple[sp.Symbol, ...], system: System) -> tuple:
    equations = system.lie_coefficients(candidate, unknowns)
    if not equations:
        return ({},)
    unknowns = tuple(unknowns)
    positive = [x for x in unknowns if x.is_positive]
    points = _rational_conditions(equations, unknowns, positive)
    return _groebner_conditions(equations, unknowns, positive) if points is None else _ordered(points)


def _rational_conditions(equations: list[sp.Expr], unknowns: tuple[sp.Symbol, ...],
                         positive: list[sp.Symbol]) -> list[dict] | None:
    """The solutions with the ``positive`` unknowns positive, found on flint by elimination
    (:func:`kovrod.core.poly.rational_points`) when they are finitely many and rational; else ``None``."""

    try:
        polys = [to_flint(e, unknowns) for e in equations]
    except NotRational:
        return None
    points = rational_points(polys, [unknowns.index(x) for x in positive])
    if points is None:
        return None
    solutions = [dict(zip(unknowns, map(rational, point))) for point in points]
    return [values for values in solutions if all(values[x] > 0 for x in positive)]


def _groebner_conditions(equations: list[sp.Expr], unknowns: tuple[sp.Symbol, ...],
                         positive: list[sp.Symbol]) -> tuple:
    """The solutions with the ``positive`` unknowns positive, from a lex Groebner basis (sympy)."""
    # Rabinowitsch: t * (product of the positive unknowns) = 1 removes the components where one
    # of them vanishes, which positivity excludes anyway, and keeps the system zero-dimensional.
    saturate = sp.Dummy("t")
    extra = [saturate * sp.Mul(*positive) - 1] if positive else []
    try:
        points = sp.solve_poly_system(equations + extra, *unknowns, *([saturate] if positive else []))
    except NotImplementedError:  # a positive-dimensional family: let sympy describe it
        return _ordered(sp.solve(equations, list(unknowns), dict=True))
    solutions = []
    for point in points or []:
        values = dict(zip(unknowns, point))
        if all(v.is_real for v in values.values()) and all(values[x] > 0 for x in positive):
            solutions.append(values)
    return _ordered(solutions)


def _ordered(solutions: list[dict]) -> tuple[dict, ...]:
    return tuple(sorted(solutions, key=lambda sol: sorted((str(k), str(v)) for k, v in sol.items())))


# An exact state where the gradients of C1-C4 are checked for full rank.
_GENERIC_STATE = dict(zip(STATE, (sp.Integer(1), sp.Integer(2), sp.Integer(3),
                                  sp.Rational(1, 2), sp.Rational(1, 3), sp.Integer(2))))


__all__ = ["conservation_check", "conservation_conditions", "independence_check", "involution_check", "jacobian_at",
           "rank"]
