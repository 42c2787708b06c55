"""The catalogue of integrable (and partially integrable) heavy tops, converted into (a, b) curves for rods.

Each :class:`Case` states its rigid-body condition as homogeneous relations
(``= 0``) between the moments ``A`` (about the axis that carries the centre of
mass, which becomes the rod's tangent d3) and ``B``, ``C`` (the other two).
The rod's ratios are normalised by the d1 moment (:mod:`kovrod.models.analogy`):

* ordering 1 (d1 = B-axis): ``a = C/B``, ``b = A/B``;
* ordering 2 (d1 = C-axis): ``a = B/C``, ``b = A/C``.

By homogeneity the ordering-2 curve is the ordering-1 curve folded by
``(a, b) -> (1/a, b/a)`` (:func:`kovrod.core.params.fold`), so the picture in the
fundamental domain ``0 < a <= 1`` is the union of both, each restricted to it.
:func:`convert` gives points and irreducible curves as exact expressions,
:func:`compare_with_print` sets them beside the paper's section 4.1 / Fig. 6.

>>> tuple(str(c) for c in convert(CASES["Steklov-Bobylev"]).curves)
('-2*a + b', 'b - 2')
>>> convert(CASES["Kovalevskaya"]).points
[(1/2, 1)]
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cache
from typing import Literal

import flint
import sympy as sp

from kovrod.core.parse import expression
from kovrod.core.checks import Check, identity_check
from kovrod.core.params import fold, reads_numbers
from kovrod.core.poly import (affine_solution, expanded, factor, factor_list, primitive_numerator, rational, rational_points,
                         real_roots_between, to_flint, to_sympy, univariate)
from kovrod.core.errors import NotRational
from kovrod.core.symbols import G, a, b, g1, g2, k1, k2, k3
from kovrod.models.static import StaticRod, straight_only
from kovrod.core.system import System, diagonal_solution, gradient
from kovrod.models.kirchhoff import static_system


A, B, C = sp.symbols("A B C", positive=True)

Integrability = Literal["complete", "on a level set", "particular solutions", "none for rods"]

ORDERINGS: dict[int, dict[sp.Symbol, sp.Expr]] = {
    1: {B: sp.Integer(1), C: a, A: b},
    2: {C: sp.Integer(1), B: a, A: b},
}

PERELOMOV = ("A. M. Perelomov, Kovalevskaya top - an elementary approach, Theor. Math. Phys. "
             "(arXiv math-ph/0111025): J1 = J2 = 2 J3, centre of mass in the equatorial plane")


@dataclass(frozen=True)
class Case:
    """A heavy-top case: the condition on A : B : C, where the centre of mass is, restriction, source."""

    name: str
    rigid_body: str
    relations: tuple[sp.Expr, ...]
    centre: str
    restriction: str
    integrability: Integrability
    source: str
    printed: str | None = None
    evidence: str = ""
    from_print: bool = False  # the relation was inferred from the printed curve: agreement proves nothing


CASES: dict[str, Case] = {case.name: case for case in (
    Case("Euler-Poinsot", "A, B, C arbitrary", (), "at the fixed point (X = 0)",
         "none (integrable); but X = 0 makes the force scale lam = -s3 X_j/(alpha^2 I_p) of every map vanish: "
         "the rod counterpart is only the invariant set g = 0 (a free rod, integrable for every (a, b))",
         "none for rods", "paper (1.4); standard", None,
         "|B k|^2 is conserved on g = 0 for symbolic (a, b): free_rod_check()"),
    Case("complete symmetry", "A = B = C", (A - B, B - C), "anywhere (on a principal axis for rods)",
         "none (integrable)", "complete", "paper (1.3)", None,
         "kappa.X conserved: kovrod.paper.routes.rigid audit row (1.3)"),
    Case("Lagrange-Poisson", "B = C (symmetric about the centre-of-mass axis)", (B - C,),
         "on the symmetry axis", "none (integrable)", "complete", "paper (1.5); standard",
         "fig6:Lagrange-Poisson", "kappa3 conserved: kovrod.paper.routes.rigid audit row (1.5)"),
    Case("Kovalevskaya", "two equal moments, each twice the third: A = B = 2 C",
         (A - B, B - 2 * C), "in the plane of the equal moments (here on one of those axes)",
         "none (integrable)", "complete",
         "S. Kowalevski, Acta Math. 12 (1889) 177-232, as cited by the paper; " + PERELOMOV,
         "3.2", "(1.6) maps onto (3.3d): kovrod.paper.routes.analogy audit row (3.3d)"),
    Case("Goryachev-Chaplygin", "two equal moments, each four times the third: A = B = 4 C",
         (A - B, B - 4 * C), "in the plane of the equal moments",
         "integrable only on the level C3 = I kappa.gamma = 0 of the area integral (rod: the Casimir m.g = 0)",
         "on a level set", "Goryachev (1900), Chaplygin (1901), as cited by the paper",
         "4.1-list:Goryachev-Chaplygin",
         "the cubic integral F = kappa3 (kappa1^2 + kappa2^2) + kappa1 gamma3 (dF/dt = kappa2 C3 / 4), found by "
         "ansatz, maps to the rod (1/4, 1) and is conserved there on m.g = 0 only: goryachev_chaplygin_checks()"),
    Case("Steklov-Bobylev", "A = 2 C, B arbitrary", (A - 2 * C,), "on the A-axis",
         "particular solutions: a three-parameter family on an invariant manifold (angular velocity about the "
         "B-axis zero, about the A-axis constant)", "particular solutions",
         "V. A. Steklov, D. Bobylev (1896), as cited by the paper ([17, Sect. 8.4])",
         "4.4+4.4'", "invariant manifold k_j = 0, k_j' = 0 of the rod on each line: invariant_manifold_check()"),
    Case("Goryachev II", "A (8 C - 9 B) = 16 C (C - B)", (A * (8 * C - 9 * B) - 16 * C * (C - B),),
         "on the A-axis", "particular solutions only: invariant relations q^2 = Q(p), r^2 = R(p), gamma polynomial",
         "particular solutions",
         "relation inverted from the paper's curve (no primary source consulted)",
         "4.1-list:Goryachev II",
         "polynomial particular solutions q^2 = Q(p) (degree 2), r^2 = R(p) (degree 4) exist on the relation and "
         "not off it; solving for A too at B = 1, C = 1/3 gives only A = 32/57, on the relation (tests); "
         "with C symbolic the same search returns exactly A = 16 C (C - 1)/(8 C - 9), the relation (one-off run, "
         "about 75 s, not in the test suite): particular_solutions((A, 1, C), (2, 4), solve_for=[A])"),
    Case("N. Kowalewski", "A (9 C - 10 B) = 18 C (C - B)", (A * (9 * C - 10 * B) - 18 * C * (C - B),),
         "on the A-axis", "particular solutions only: invariant relations q^2 = Q(p), r^2 = R(p), gamma polynomial",
         "particular solutions",
         "N. Kowalewski, Math. Ann. 65 (1908), as cited by the paper; relation inverted from the paper's curve",
         "4.1-list:N. Kowalewski",
         "polynomial particular solutions q^2 = Q(p) (degree 2), r^2 = R(p) (degree 3) exist on the relation and "
         "not off it; solving for A too at B = 1, C = 1/3 gives only A = 4/7, on the relation (tests); "
         "with C symbolic the same search returns exactly A = 18 C (C - 1)/(9 C - 10), the relation (one-off run, "
         "about 6 min, not in the test suite): particular_solutions((A, 1, C), (2, 3), solve_for=[A])"),
    Case("Chaplygin II", "9 (2 B - A)(2 C - A) = 4 B C", (9 * (2 * B - A) * (2 * C - A) - 4 * B * C,),
         "on the A-axis", "particular solutions (per the paper; none verified here)",
         "particular solutions",
         "relation inverted from the paper's curve (no primary source consulted); no particular solution verified",
         "4.1-list:Chaplygin II", "none: the agreement with the print is by construction; at (A, B, C) = (1, 1, 9/14), "
         "on the relation, the ansatz q^2 = Q(p), r^2 = R(p) has no solution for any degrees (1..4, 1..4) tried",
         from_print=True),
    Case("Corlis-Field", "unknown (no rigid-body condition available)", (), "unknown", "particular solutions (per the paper)",
         "particular solutions", "the paper cites Leimanis (1965); no rigid-body condition available",
         "4.1-list:Corlis-Field", "none"),
)}


@dataclass(frozen=True)
class Conversion:
    """The (a, b) conditions of a case in the fundamental domain 0 < a <= 1."""

    case: str
    points: list[tuple[sp.Expr, sp.Expr]]
    curves: list[sp.Expr]
    branches: list[dict] = field(default_factory=list)


def _primitive(expr: sp.Expr) -> sp.Expr:
    """The numerator of ``expr`` as a primitive integer polynomial in (a, b) with positive leading term."""
    expr = expression(expr)
    if (found := primitive_numerator(expr, (b, a))) is not None:  # on flint
        return found
    numerator = sp.expand(expr) if expr.is_polynomial(a, b) else sp.fraction(sp.cancel(expr))[0]
    poly = sp.Poly(numerator, b, a)
    _, primitive = poly.primitive()
    if primitive.LC() < 0:
        primitive = -primitive
    return sp.expand(primitive.as_expr())


def rod_relations(relations: Sequence[sp.Expr], ordering: int) -> list[sp.Expr]:
    """The rigid-body relations in rod ratios for ``ordering`` 1 or 2 (primitive numerators).

    >>> rod_relations([A - 2*C], 2)
    [b - 2]
    """
    return [_primitive(r.xreplace(ORDERINGS[ordering])) for r in relations]


def fold_curve(curve: sp.Expr) -> sp.Expr:
    """The curve folded by ``(a, b) -> (1/a, b/a)`` (primitive numerator).

    >>> fold_curve(b - 2*a)
    b - 2
    """
    return _primitive(expression(curve).xreplace({a: 1 / a, b: b / a}))


def _in_domain(curve: sp.Expr) -> bool:
    """Whether the curve meets 0 < a <= 1, b > 0 (tested on a grid of exact points).

    The real roots are counted exactly (Sturm sequences on flint, :func:`kovrod.core.poly.real_roots_between`).
    """
    p = to_flint(curve, (b, a))
    zero, one = flint.fmpq(0), flint.fmpq(1)
    if not curve.has(b):
        line = univariate(p)
        return line(one) == 0 or real_roots_between(line, zero, one) > 0
    for k in range(1, 21):
        section = univariate(p.subs({p.context().names()[1]: flint.fmpq(k, 20)}))
        if section != 0 and real_roots_between(section, zero, None) > 0:
            return True
    return False


@cache
def convert(case: Case) -> Conversion:
    """Points and curves in the fundamental domain, over both orderings of d1 and d2."""
    points: list[tuple[sp.Expr, sp.Expr]] = []
    curves: list[sp.Expr] = []
    branches = []
    for ordering in ORDERINGS:
        relations = rod_relations(case.relations, ordering)
        if not relations:
            continue
        if len(relations) >= 2:
            for solution in _points(relations):
                raw = (solution[a], solution[b])
                point = fold(*raw)
                branches.append({"ordering": ordering, "relations": relations, "point": raw, "folded": point})
                if point not in points:
                    points.append(point)
            continue
        # In sympy's factor_list order; the relations are primitive integer polynomials in (a, b) (rod_relations)
        for part, _ in factor_list(relations[0], (b, a)):
            curve = _primitive(part)
            branches.append({"ordering": ordering, "relations": relations, "curve": curve,
                             "b": _solved(curve), "in_domain": _in_domain(curve)})
            if _in_domain(curve) and curve not in curves:
                curves.append(curve)
    return Conversion(case.name, points, curves, branches)


def same_curve(p: sp.Expr, q: sp.Expr) -> bool:
    """Whether two curves have proportional primitive numerators (the same zero set).

    >>> same_curve(b - 16*a*(a - 1)/(8*a - 9), 16*a**2 - 16*a - 8*a*b + 9*b)
    True
    """
    return _primitive(p) == _primitive(q)


def _points(relations: Sequence[sp.Expr]) -> list[dict[sp.Symbol, sp.Expr]]:
    """The solutions ``{a: ..., b: ...}`` of polynomial relations in ``(a, b)``, as ``sympy.solve`` gives them.

    Found on flint by elimination (:func:`kovrod.core.poly.rational_points`) when there is at most one and
    it is rational; otherwise (several, irrational, a curve, other symbols) by ``sympy.solve``.

    >>> _points([b - 1, 2*a - b]), _points([b - 1, a - 2, a - b])
    ([{a: 1/2, b: 1}], [])
    """
    try:
        found = rational_points([to_flint(expanded(r), (a, b)) for r in relations])
    except NotRational:
        found = None
    if found is not None and len(found) <= 1:
        return [{a: rational(p[0]), b: rational(p[1])} for p in found]
    return sp.solve(list(relations), [a, b], dict=True, simplify=False)


def _solved(curve: sp.Expr) -> sp.Expr | str:
    """``b`` as a function of ``a`` when the curve is linear in ``b``, else ``"implicit"``."""
    try:
        p = to_flint(curve, (a, b))
    except NotRational:
        p = None
    if p is not None:  # the coefficients on flint; factor's result depends on the value of -c0/c1 only
        if p.degrees()[1] != 1:
            return "implicit"
        return factor(-to_sympy(p.subs({"b": 0}), (a, b)) / to_sympy(p.derivative(1), (a, b)))
    poly = sp.Poly(curve, b)
    if poly.degree() != 1:
        return "implicit"
    c1, c0 = poly.all_coeffs()
    return factor(-c0 / c1)


# ---------------------------------------------------------------- verification of the restrictions


def _linear_solution(equations: list[sp.Expr], unknowns: list[sp.Symbol]) -> tuple[sp.Expr, ...]:
    """The unique solution of linear ``equations``, equation ``i`` solved for unknown ``i`` alone: on flint
    (:func:`kovrod.core.system.diagonal_solution`, canonical forms), else by sympy's ``linsolve``."""

    found = diagonal_solution(equations, unknowns)
    if found is None:
        (found,) = sp.linsolve(equations, unknowns)
    return tuple(found)


@straight_only
def invariant_manifold_check(model: StaticRod, branch: int) -> Check:
    """Decide that ``{k_j = 0, k_j' = 0}`` (``j = branch``: 1 or 2) is invariant for the rod ``model``.

    ``k_j' = 0`` is solved for the force component it contains; the residual
    is the derivative of that constraint restricted to the manifold.  On
    ``k1 = 0`` it vanishes exactly on ``b = 2a``, on ``k2 = 0`` on ``b = 2``.

    >>> invariant_manifold_check(StaticRod(b=2 * a), 1).status, invariant_manifold_check(StaticRod(b=3), 2).status
    ('proved', 'refuted')
    """

    system = model.system
    kj, force = {1: (k1, g2), 2: (k2, g1)}[branch]
    (force_value,) = _linear_solution([system.field[kj]], [force])
    on = {kj: sp.Integer(0), force: force_value}
    residual = (sp.diff(force - force_value, kj) * system.field[kj] +
                sum(sp.diff(force - force_value, v) * f for v, f in system.field.items() if v != kj))
    return identity_check("invariant", [f"k{branch} = 0"],
                          f"{{k{branch} = 0, {force} = {force_value}}} is invariant for (a, b) = ({model.a}, {model.b})",
                          [residual.xreplace(on)])


def free_rod_check():
    """Decide that ``|B k|^2`` is conserved by every rod on the invariant set ``g = 0``."""
    from kovrod.analysis.integrals import conservation_check

    system = static_system()
    free = System(system.variables[:3], tuple(f.xreplace({g: 0 for g in G}) for f in system.rhs[:3]),
                  system.parameters, "free rod g = 0")
    return conservation_check("|Bk|^2", k1**2 + a**2 * k2**2 + b**2 * k3**2, free)


@cache
def goryachev_chaplygin_integral() -> tuple[sp.Expr, sp.Expr]:
    """The cubic integral of the top ``I = (4, 4, 1)``, ``X = (1, 0, 0)`` on the level ``C3 = 0``, by ansatz.

    Ansatz ``F = kappa3 (kappa1^2 + kappa2^2) + u kappa1 gamma3 + v kappa3 gamma1 + w kappa2 gamma3`` and
    ``dF/dt = (linear form) * C3``; the coefficients are solved exactly.  Returns ``(F, linear form)``.
    """
    from kovrod.models.rigid import (BODY_STATE, euler_poisson, gamma1, gamma3, integrals, kappa1, kappa2, kappa3,
                              state_coefficients)

    system = euler_poisson((4, 4, 1), (1, 0, 0))
    area = integrals((4, 4, 1), (1, 0, 0))["C3"]
    u, v, w = sp.symbols("u v w")
    cs = sp.symbols("c1:7")
    ansatz = kappa3 * (kappa1**2 + kappa2**2) + u * kappa1 * gamma3 + v * kappa3 * gamma1 + w * kappa2 * gamma3
    multiplier = sum(c * x for c, x in zip(cs, BODY_STATE))
    residual = system.lie(ansatz, (u, v, w)) - multiplier * area
    unknowns = [u, v, w, *cs]
    polys, symbols = state_coefficients(residual, unknowns)  # the fixed ansatz: rational, one solution
    values = affine_solution(polys, [symbols.index(x) for x in unknowns])
    solution = {x: value.expr(symbols) for x, value in zip(unknowns, values)}
    return expanded(ansatz.xreplace(solution)), expanded(multiplier.xreplace(solution))


def goryachev_chaplygin_checks() -> list:
    """On the rod (1/4, 1): the mapped integral is conserved on ``m.g = 0`` and not off it."""
    from kovrod.models.analogy import Analogy, pulled_integral

    F, _ = goryachev_chaplygin_integral()
    analogy = Analogy(centre=0, d1=1)
    F_rod = pulled_integral(analogy, F, (4, 4, 1), sp.Integer(1), sp.Integer(1))
    rod = StaticRod(*analogy.stiffness((4, 4, 1)))
    system = rod.system
    raw = sp.Add(*(d * f for d, f in zip(gradient(F_rod, system.variables), system.rhs)))
    (on_level,) = _linear_solution([rod.casimirs["m.g"]], [g1])
    on = identity_check("conserved", ["Goryachev-Chaplygin"],
                        f"dF/ds = 0 on m.g = 0 for the rod ({rod.a}, {rod.b}), F = {F_rod}",
                        [raw.xreplace({g1: on_level})])
    off = identity_check("conserved", ["Goryachev-Chaplygin"],
                         f"dF/ds = 0 for the rod ({rod.a}, {rod.b}) without the restriction", [raw],
                         role="negative control")
    return [on, off]


@reads_numbers
def body_moments(case: Case, a_value: sp.Rational) -> tuple[sp.Rational, sp.Rational, sp.Rational]:
    """Moments ``(A, B, C)`` of a body on the case's relation with ``B = 1``, ``C = a_value`` (solved for A)."""
    (relation,) = case.relations
    (A_value,) = sp.solve(relation.xreplace({B: 1, C: a_value}), A)
    return A_value, sp.Integer(1), expression(a_value)


def particular_solution(moments: tuple, degrees: tuple[int, int], leading: int = 1) -> dict | None:
    """The first of :func:`particular_solutions`, or None when there is none."""
    solutions = particular_solutions(moments, degrees, leading=leading)
    return solutions[0] if solutions else None


def particular_solutions(moments: tuple, degrees: tuple[int, int], solve_for: Sequence[sp.Symbol] = (),
                         leading: int = 1) -> list[dict]:
    """Polynomial particular solutions of the top with the centre of mass at ``(1, 0, 0)``.

    Ansatz (``p, q, r = kappa1, kappa2, kappa3``): ``q^2 = Q(p)``, ``r^2 = R(p)``
    with ``deg Q, deg R = degrees`` and the leading coefficient of ``R`` set to ``leading``
    (its sign decides whether real motions exist: ``q^2, r^2 >= 0`` somewhere).
    The Euler equations for ``q, r`` give ``gamma3 = r G3(p)``, ``gamma2 = q G2(p)``,
    the Poisson equation for ``gamma2`` gives ``gamma1 = G1(p)``; the remaining
    Poisson equations must hold identically in ``p``: their coefficients are
    solved exactly.  The result (``Q, R, G1, G2, G3``) is an invariant set;
    :func:`particular_solution_check` proves it on the derived System.  Symbols in
    ``moments`` listed in ``solve_for`` are solved for too (a search for the relation).
    """
    from kovrod.models.rigid import euler_poisson, gamma1, gamma2, gamma3, kappa1 as p, kappa2 as q, kappa3 as r

    system = euler_poisson(moments, (1, 0, 0))
    f = system.field
    qc = sp.symbols(f"q0:{degrees[0] + 1}")
    rc = sp.symbols(f"r0:{degrees[1]}")
    Q = sum(c * p**i for i, c in enumerate(qc))
    R = sum(c * p**i for i, c in enumerate(rc)) + leading * p ** degrees[1]
    dp = f[p]
    # q' = Q'(p) p' / (2q), r' = R'(p) p' / (2r); p' is proportional to q r.
    dq = sp.cancel(sp.diff(Q, p) * dp / (2 * q))
    dr = sp.cancel(sp.diff(R, p) * dp / (2 * r))
    (g3,) = sp.solve(f[q] - dq, gamma3)
    (g2,) = sp.solve(f[r] - dr, gamma2)
    G3, G2 = sp.cancel(g3 / r), sp.cancel(g2 / q)
    reduce = _reducer(Q, R)
    dg2 = reduce(sp.diff(q * G2, p) * dp + G2 * dq)
    (g1,) = sp.solve(reduce(f[gamma2].xreplace({gamma2: q * G2, gamma3: r * G3})) - dg2, gamma1)
    G1 = sp.expand(g1)
    if G1.has(q) or G1.has(r):
        return []
    on = {gamma1: G1, gamma2: q * G2, gamma3: r * G3}
    conditions = [reduce(f[gamma1].xreplace(on) - sp.diff(G1, p) * dp),
                  reduce(f[gamma3].xreplace(on) - (sp.diff(r * G3, p) * dp + G3 * dr))]
    equations = []
    for expr in conditions:
        equations.extend(sp.Poly(sp.expand(expr), p, q, r).coeffs())
    unknowns = list(qc) + list(rc) + list(solve_for)
    found = []
    for solution in sp.solve(equations, unknowns, dict=True):
        free = set(unknowns) - set(solution)
        values = {k: expression(v).xreplace({u: 1 for u in free}) for k, v in solution.items()}
        values.update({u: sp.Integer(1) for u in free})  # any value of a free coefficient gives a solution
        found.append({"Q": sp.expand(Q.xreplace(values)), "R": sp.expand(R.xreplace(values)),
                      "G1": sp.expand(G1.xreplace(values)), "G2": sp.expand(G2.xreplace(values)),
                      "G3": sp.expand(G3.xreplace(values)),
                      "moments": tuple(expression(m).xreplace(values) for m in moments)})
    return found


def _reducer(Q: sp.Expr, R: sp.Expr):
    from kovrod.models.rigid import kappa2 as q, kappa3 as r

    def reduce(expr: sp.Expr) -> sp.Expr:
        poly = sp.Poly(sp.expand(expr), q, r)
        return sp.expand(sum(coeff * Q ** (i // 2) * q ** (i % 2) * R ** (j // 2) * r ** (j % 2)
                             for (i, j), coeff in poly.terms()))
    return reduce


def particular_solution_check(solution: dict):
    """Prove on the derived Euler–Poisson System that the solution's relations define an invariant set.

    The generators ``gamma1 - G1, gamma2 - q G2, gamma3 - r G3, q^2 - Q, r^2 - R`` have
    pairwise coprime leading monomials in lex order, so they are a Groebner basis; the
    Lie derivative of each must reduce to zero modulo them.
    """
    from kovrod.models.rigid import euler_poisson, gamma1, gamma2, gamma3, kappa1 as p, kappa2 as q, kappa3 as r

    system = euler_poisson(solution["moments"], (1, 0, 0))
    generators = [gamma1 - solution["G1"], gamma2 - q * solution["G2"], gamma3 - r * solution["G3"],
                  q**2 - solution["Q"], r**2 - solution["R"]]
    residuals = []
    for generator in generators:
        _, remainder = sp.reduced(system.lie(generator), generators, gamma1, gamma2, gamma3, q, r, p, order="lex")
        residuals.append(remainder)
    return identity_check("invariant", ["particular solution"],
                          f"q^2 = {solution['Q']}, r^2 = {solution['R']}, gamma = (G1, q G2, r G3) is invariant "
                          f"for (A, B, C) = {solution['moments']}", residuals)


# ---------------------------------------------------------------- physical realisability


def realisable(case: Case, families: Sequence[str] = ("ellipse", "rectangle", "right triangle", "limaçon"),
               samples: int = 200) -> dict[str, list[tuple[float, float]]]:
    """Where the case's curves and points enter the Fig. 2 domains (0 <= sigma <= 1/2).

    For each family, the ranges ``(a_min, a_max)`` of sampled ``a`` at which some branch
    ``b(a)`` of a curve lies inside the family's band (points: a zero-width range).
    A curve ``a = const`` is realisable where that ``a`` is in the family's a-range.
    """
    import numpy as np

    from kovrod.models.sections import band

    grid = np.linspace(1.0 / samples, 1.0, samples)
    conversion = convert(case)
    out: dict[str, list[tuple[float, float]]] = {}
    for family in families:
        low, high = band(family, grid)
        ranges = []
        for curve in conversion.curves:
            if not curve.has(b):
                roots = [float(r) for r in sp.Poly(curve, a).real_roots() if 0 < r <= 1]
                for root in roots:
                    lo, hi = band(family, np.array([root]))
                    if not np.isnan(lo[0]):
                        ranges.append((root, root))
                continue
            coefficients = [sp.lambdify(a, c, "numpy") for c in sp.Poly(curve, b).all_coeffs()]
            hits = []
            for x, lo, hi in zip(grid, low, high):
                if np.isnan(lo):
                    continue
                roots = np.roots([float(np.broadcast_to(f(x), ())) for f in coefficients])
                if any(abs(r.imag) < 1e-12 and lo <= r.real <= hi for r in roots):
                    hits.append(float(x))
            if hits:
                ranges.append((min(hits), max(hits)))
        for point in conversion.points:
            lo, hi = band(family, np.array([float(point[0])]))
            if not np.isnan(lo[0]) and lo[0] <= float(point[1]) <= hi[0]:
                ranges.append((float(point[0]), float(point[0])))
        out[family] = ranges
    return out


# ---------------------------------------------------------------- audit and CLI


def steklov_check() -> Check:
    """Compare the catalogue's Steklov–Bobylev lines with :func:`kovrod.analysis.twistless.branch_conditions`.

    Both sides are primitive polynomials in ``a, b`` in expanded form, so set
    equality is an exact verdict; a refutation names a line found on one side only.
    """
    from kovrod.analysis.twistless import branch_conditions

    derived = {expanded(c) for c in convert(CASES["Steklov-Bobylev"]).curves}
    lines = {expanded(_primitive(c)) for c in branch_conditions(StaticRod()).values()}
    claim = "the catalogue's lines (A = 2C, both orderings) = the twistless branch conditions"
    detail = f"catalogue {sorted(map(str, derived))}, twistless {sorted(map(str, lines))}"
    if derived == lines:
        return Check("equivalent", ["Steklov-Bobylev", "twistless"], claim, "proved", "symbolic", detail)
    alone = sorted(map(str, derived ^ lines))[0]
    return Check("equivalent", ["Steklov-Bobylev", "twistless"], claim, "refuted", "symbolic",
                 f"{detail}; {alone} = 0 is on one side only", witness={"line": alone})


def steklov_meeting_point() -> dict:
    """Where b = 2a and b = 2 meet, and what the catalogue says the point is."""
    (solution,) = _points(convert(CASES["Steklov-Bobylev"]).curves)
    point = (solution[a], solution[b])
    on = [case.name for case in CASES.values() if case.relations
          and any(c.xreplace({a: point[0], b: point[1]}) == 0 for c in convert(case).curves)]
    at = [case.name for case in CASES.values() if point in convert(case).points]
    if "Lagrange-Poisson" in on and "Kovalevskaya" not in at:
        reading = ("I_A : I_B : I_C = 2 : 1 : 1 with the centre of mass on the symmetry axis: a Lagrange top "
                   "(a = 1). It is not Kovalevskaya's 2 : 2 : 1 (centre of mass in the equatorial plane), which "
                   "gives (1/2, 1) or, unfolded, (2, 2); the paper calls (1, 2) a Kovalevskaya point.")
    else:
        reading = f"on the curves of {on}, at the points of {at}"
    return {"point": point, "on_curves_of": on, "at_points_of": at, "reading": reading}


__all__ = ["A", "B", "C", "CASES", "Case", "Conversion", "ORDERINGS", "body_moments", "convert", "fold_curve",
           "free_rod_check", "goryachev_chaplygin_checks", "goryachev_chaplygin_integral", "invariant_manifold_check",
           "particular_solution", "particular_solution_check", "particular_solutions", "realisable", "rod_relations",
           "same_curve", "steklov_check", "steklov_meeting_point"]
