"""Kovalevskaya waves (paper's section 5): travelling waves ``chi = s - c t`` of the dynamic rod.

The ansatz puts every field on ``chi``: the directors ``d_i(s, t) = D_i(s - c t)``,
the centreline ``R(s, t) = rho(s - c t)`` and every body component.  From the
dynamic equations of :mod:`kovrod.models.dynamics` it follows, in code:

* the frame turns in time with ``w = -c k`` and the centreline moves with
  ``v = R_t = -c d3`` (both solved from the ansatz); the compatibility
  conditions then hold identically;
* every time derivative becomes ``-c`` times a ``chi``-derivative, so the
  inertia terms of (2.8) (``R_tt = d/dt v`` and ``d/dt`` of the angular
  momentum ``I w``) join the ``chi``-derivatives: the force
  ``g~ = g + c v = g - c^2 d3`` is conserved (5.1a) and the moment
  ``m~ = m + c I w = m - c^2 I k`` satisfies the static moment balance (5.2);
* ``m~`` is linear and diagonal in ``k``: the effective stiffnesses
  ``(1 - c^2, a (1 - c^2), b - (1 + a) c^2)`` (5.3).  Divided by the d1
  stiffness ``1 - c^2``, the travelling waves are exactly the static rods with
  ratios ``(a, b~)``, ``b~ = (b - (1 + a) c^2)/(1 - c^2)``
  (:func:`equivalence_checks`: both directions of the change of variables).

The conditions for twistless (hence localized, sech-type) waves are the static
branch conditions of :func:`kovrod.analysis.twistless.branch_conditions` at ``(a, b~)``.

>>> effective_stiffness(StaticRod())
(1 - c**2, -a*c**2 + a, -a*c**2 + b - c**2)
>>> conditions(StaticRod())["binormal"]
a*c**2 - 2*a + b - c**2
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from functools import cache
from itertools import accumulate
from typing import Any

import flint
import mpmath
import sympy as sp

from kovrod.core.parse import expression
from kovrod.core.checks import Check, identity_check
from kovrod.models.dynamics import (RATES, V, W, chain_rule, derivative, dynamic_equations, dynamic_residual,
                                    inertia_matrix, linear_solution)
from kovrod.core.frame import E1, E2, E3, cross, vec
from kovrod.models.kirchhoff import static_system, stiffness_matrix
from kovrod.models.static import StaticRod, straight_only
from kovrod.core.params import Exact, Param, derived_once, reads_numbers, speed
from kovrod.core.errors import InputError, InternalError
from kovrod.core.poly import (Fraction, expanded, fraction, fraction_in, generator_order, plain_symbols, to_flint,
                              to_sympy)
from kovrod.core.symbols import DG, DK, G, K, STATE, a, b, c
from kovrod.core.system import System, canonical_form, gradient, pushforward_residual


chi = sp.Symbol("chi", real=True)


@derived_once
def ansatz(c_value: Param = c) -> dict[sp.Symbol, sp.Expr]:
    """The travelling-wave substitution for the symbols of :mod:`kovrod.models.dynamics`.

    ``d_i(s, t) = D_i(s - c t)`` gives ``d_i_t = -c d_i'``: three vector
    equations ``w x e_i = -c k x e_i``, solved for ``w``.  ``R(s, t) = rho(s - c t)``
    gives ``v = R_t = -c R' = -c d3`` (up to a uniform translation, which
    changes no equation).  A body component ``f(chi)`` has ``f_t = -c f'``.
    Every entry is a polynomial in ``c``: a given speed is substituted into the
    symbolic solution (the same expanded polynomials as solving at that speed).

    >>> ansatz()[W[0]], ansatz()[V[2]]
    (-c*k1, -c)
    """
    if c_value != c:
        return {symbol: expanded(expr.xreplace({c: c_value})) for symbol, expr in ansatz().items()}
    rows = [x for e in (E1, E2, E3) for x in derivative(e, "t") + c_value * derivative(e, "s")]
    spin = linear_solution(rows, W)
    fields = {**dict(zip(W, spin)), **dict(zip(V, -c_value * E3))}
    mapping: dict[sp.Symbol, sp.Expr] = {}
    for symbol, expr in fields.items():
        along_s = expanded(chain_rule(expr, "s"))
        mapping[RATES["s"][symbol]] = along_s
        mapping[RATES["t"][symbol]] = expanded(-c_value * along_s)
    for x in K:
        mapping[RATES["t"][x]] = -c_value * RATES["s"][x]
    mapping.update(fields)
    return mapping


@derived_once
@straight_only
def travelling_equations(model: StaticRod, c_value: Param = c) -> dict[str, sp.ImmutableMatrix]:
    """The dynamic equations (2.8) and the compatibility conditions under the ansatz (rows ``= 0``).

    Only ``k, g`` and their ``chi``-derivatives ``dk, dg`` remain.  Cached: the
    rows are immutable and the dict must not be modified.
    """
    mapping = ansatz(c_value)
    return {name: sp.ImmutableMatrix(rows.xreplace(mapping).applyfunc(expanded))
            for name, rows in dynamic_equations(model.a, model.b).items()}


@derived_once
def shifted_force(c_value: Param = c) -> sp.ImmutableMatrix:
    """Body components of ``g~ = g + c v`` (``v`` the velocity), i.e. ``g - c^2 d3`` (paper's (5.1a)).

    >>> shifted_force().T
    Matrix([[g1, g2, -c**2 + g3]])
    """
    return sp.ImmutableMatrix((vec(G) + c_value * vec(V)).xreplace(ansatz(c_value)))


@derived_once
@straight_only
def modified_moment(model: StaticRod, c_value: Param = c) -> sp.ImmutableMatrix:
    """Body components of ``m~ = m + c I w`` (``I w`` the angular momentum density) (paper's (5.1b)).

    >>> modified_moment(StaticRod()).T
    Matrix([[-c**2*k1 + k1, -a*c**2*k2 + a*k2, -a*c**2*k3 + b*k3 - c**2*k3]])
    """
    moment = stiffness_matrix(model.a, model.b) * vec(K) + c_value * inertia_matrix(model.a) * vec(W)
    return sp.ImmutableMatrix(moment.xreplace(ansatz(c_value)).applyfunc(expanded))


@derived_once
@straight_only
def effective_stiffness(model: StaticRod, c_value: Param = c) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The diagonal of the effective constitutive law ``m~ = B~ k`` (paper's (5.3)).

    Raises ``InternalError`` if ``m~`` were not linear and diagonal in ``k``
    (it is, for every ``a, b, c``).  The stiffnesses are polynomials in
    ``a, b, c``: given values are substituted into the symbolic law.
    """
    if (model.a, model.b, c_value) != (a, b, c):
        values = {a: model.a, b: model.b, c: c_value}
        return tuple(canonical_form(x.xreplace(values)) for x in effective_stiffness(StaticRod()))
    moment = modified_moment(model, c_value)
    law = sp.Matrix([gradient(x, K) for x in moment])  # the jacobian, on flint
    off_diagonal = [law[i, j] for i in range(3) for j in range(3) if i != j]
    if any(canonical_form(x) != 0 for x in moment - law * vec(K)) or any(x != 0 for x in off_diagonal):
        raise InternalError(f"the modified moment {list(moment)} is not diagonal-linear in k")
    return tuple(canonical_form(law[i, i]) for i in range(3))


@derived_once
@straight_only
def effective_ratios(model: StaticRod, c_value: Param = c) -> tuple[sp.Expr, sp.Expr]:
    """The stiffness ratios ``(a~, b~)`` of the wave, normalised by its d1 stiffness ``1 - c^2``.

    >>> effective_ratios(StaticRod())
    (a, (a*c**2 - b + c**2)/(c**2 - 1))
    >>> effective_ratios(StaticRod("1/2", "9/8"), "1/2")
    (1/2, 1)
    """
    c_value = speed(c_value)
    first, second, third = effective_stiffness(model, c_value)
    return canonical_form(second / first), canonical_form(third / first)


@straight_only
def admissible_ratios(model: StaticRod, c_value: Exact | sp.Expr | None = None) -> tuple[sp.Expr, sp.Expr]:
    """:func:`effective_ratios`, refused where the static rod is not defined (a number ``b~ <= 0``).

    >>> admissible_ratios(StaticRod("1/2", "1/10"), "1/2")
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: the wave's torsional ratio b~ = -11/30 at (a, b, c) = (1/2, 1/10, 1/2) is not positive; expected b~ > 0, the domain of the static rod
    """
    c_value = speed(c_value)
    ratios = effective_ratios(model, c_value)
    if ratios[1].is_number and ratios[1] <= 0:
        raise InputError(f"the wave's torsional ratio b~ = {ratios[1]} at (a, b, c) = ({model.a}, {model.b}, {c_value}) "
                         "is not positive; expected b~ > 0, the domain of the static rod")
    return ratios


def _parameters(*values: Param) -> tuple[sp.Symbol, ...]:
    return tuple(p for p in (a, b, c) if any(expression(v).has(p) for v in values))


@derived_once
@straight_only
def travelling_system(model: StaticRod, c_value: Param = c) -> System:
    """The travelling-wave equations solved for the ``chi``-derivatives: a System in ``(k, g)``.

    Raises :class:`InputError` where it cannot be solved (a vanishing effective stiffness).
    """
    stiffnesses = effective_stiffness(model, c_value)
    for name, value in zip(("d1", "d2", "d3"), stiffnesses):
        if value == 0:
            raise InputError(f"the effective {name} stiffness of the wave vanishes at (a, b, c) = "
                             f"({model.a}, {model.b}, {c_value}); expected a non-zero stiffness")
    equations = travelling_equations(model, c_value)
    rows = list(equations["force"]) + list(equations["moment"])
    return System(STATE, linear_solution(rows, DK + DG), _parameters(*model.stiffness, c_value),
                  name="travelling-wave Kirchhoff rod", independent=chi)


@derived_once
@straight_only
def balance_residuals(model: StaticRod, c_value: Param = c) -> tuple[tuple[sp.Expr, ...], tuple[sp.Expr, ...]]:
    """The rows of (2.8a) minus ``d/dchi g~`` and of (2.8b) minus ``d/dchi m~ + d3 x g~``, under the ansatz.

    Zero when (5.2) is (2.8) under the ansatz; derived once for the proof and the audit.
    """
    equations = travelling_equations(model, c_value)
    force, moment = shifted_force(c_value), modified_moment(model, c_value)
    return (tuple(equations["force"] - derivative(force, "s")),
            tuple(equations["moment"] - derivative(moment, "s") - cross(E3, force)))


@reads_numbers
@straight_only
def reduction_checks(model: StaticRod, c_value: Param = c) -> list[Check]:
    """Prove the reduction: the compatibility conditions hold and (5.2) is (2.8) under the ansatz."""
    equations = travelling_equations(model, c_value)
    force_rows, moment_rows = balance_residuals(model, c_value)
    return [
        identity_check("equivalent", ["ansatz"], "w = -c k and v = -c d3 satisfy both compatibility conditions",
                       list(equations["frame"]) + list(equations["position"])),
        identity_check("equivalent", ["5.2a"], "the force balance (2.8a) is d/dchi g~ = 0 (space vector)",
                       list(force_rows)),
        identity_check("equivalent", ["5.2b"], "the moment balance (2.8b) is d/dchi m~ + d3 x g~ = 0",
                       list(moment_rows)),
    ]


@derived_once
@straight_only
def static_change(model: StaticRod, c_value: Param = c) -> tuple[tuple[sp.Expr, ...], tuple[sp.Expr, ...]]:
    """The change of variables wave -> static rod, ``(k, g~ / B~1)``, and its inverse (static -> wave).

    >>> forward, inverse = static_change(StaticRod())
    >>> inverse[3:]
    (-c**2*g1 + g1, -c**2*g2 + g2, -c**2*g3 + c**2 + g3)

    Rational functions of ``c`` whose denominators are powers of ``1 - c^2``: given values are
    substituted into the symbolic change.
    """
    if (model.a, model.b, c_value) != (a, b, c):
        values = {a: model.a, b: model.b, c: c_value}
        return tuple(tuple(canonical_form(x.xreplace(values)) for x in side) for side in static_change(StaticRod()))
    first = effective_stiffness(model, c_value)[0]
    forward = tuple(vec(K)) + tuple(shifted_force(c_value) / first)
    image = sp.symbols("y1:7")
    inverse = linear_solution([f - y for f, y in zip(forward, image)], STATE)
    back = dict(zip(image, STATE))
    return tuple(canonical_form(f) for f in forward), tuple(canonical_form(x.xreplace(back)) for x in inverse)


@reads_numbers
@straight_only
def equivalence_checks(model: StaticRod, c_value: Param = c) -> list[Check]:
    """Prove that travelling waves are exactly the static rods with ratios ``(a~, b~)`` (refused for ``b~ <= 0``).

    The change ``(k, g) -> (k, (g - c^2 e3)/(1 - c^2))`` carries the wave's
    System onto :func:`kovrod.models.kirchhoff.static_system` at ``(a~, b~)``, and its
    inverse carries the static System back: the flows are conjugate.
    """
    ratios = admissible_ratios(model, c_value)
    wave = travelling_system(model, c_value)
    static = static_system(*ratios)
    forward, inverse = static_change(model, c_value)
    subject = f"(a, b~) = ({ratios[0]}, {ratios[1]})"
    return [
        identity_check("pushforward", ["waves", "static"], f"(k, g~/(1 - c^2)) maps travelling waves onto static rods {subject}",
                       pushforward_residual(wave, static, forward)),
        identity_check("pushforward", ["static", "waves"], f"the inverse change maps static rods {subject} onto travelling waves",
                       pushforward_residual(static, wave, inverse)),
    ]


def _clear(expr: sp.Expr, c_value: Param) -> sp.Expr:
    """Multiply a condition by the least power of ``1 - c^2`` that makes it a polynomial."""
    for power in range(4):
        cleared = canonical_form(expr * (1 - c_value**2) ** power)
        found = fraction(cleared)
        if found is not None and found[1].is_constant():
            return cleared
    raise InternalError(f"the condition {expr} has a denominator other than a power of 1 - c^2")


def _at_zero(expr: sp.Expr, symbol: sp.Symbol) -> tuple[Fraction, Fraction, int, tuple[sp.Symbol, ...]]:
    """``expr``, a polynomial in ``symbol`` over the rational functions of its other symbols, on flint:
    its value and its slope at ``symbol = 0`` (fractions in the other symbols), its degree in ``symbol``
    and the context's symbols.  Raises ``InternalError`` for anything else.
    """
    found = plain_symbols(expr)
    symbols = None if found is None else generator_order(found | {symbol})
    if symbols is None:
        raise InternalError(f"expected a rational function of plain symbols, got {expr}")
    numerator, denominator = fraction_in(expr, symbols)
    i = symbols.index(symbol)
    if denominator.degrees()[i]:
        raise InternalError(f"expected a polynomial in {symbol}, got {expr}")
    at_zero = {numerator.context().names()[i]: 0}
    return (Fraction(numerator.subs(at_zero), denominator), Fraction(numerator.derivative(i).subs(at_zero), denominator),
            int(numerator.degrees()[i]), symbols)


def solve_linear(expr: sp.Expr, symbol: sp.Symbol) -> sp.Expr:
    """The root of ``expr = 0``, which must be a polynomial of degree one in ``symbol`` (in canonical form).

    >>> solve_linear(b - 2 * a - c**2 * (1 - a), b)
    -a*c**2 + 2*a + c**2
    """
    value, slope, degree, symbols = _at_zero(expr, symbol)
    if degree != 1:
        raise InternalError(f"expected an expression linear in {symbol}, got {expr}")
    return (-value / slope).expr(symbols)


def _linear_coefficient(expr: sp.Expr, symbol: sp.Symbol) -> sp.Expr:
    """The coefficient of ``symbol`` (to the first power) in ``expr``, a polynomial in it (canonical form).

    >>> _linear_coefficient(a * b**3 - b * c / 2 + 1, b)
    -c/2
    """
    _, slope, _, symbols = _at_zero(expr, symbol)
    return slope.expr(symbols)


@cache
def _symbolic_conditions() -> dict[str, sp.Expr]:
    from kovrod.analysis.twistless import branch_conditions

    return {name: _clear(expr, c) for name, expr in branch_conditions(StaticRod(*effective_ratios(StaticRod()))).items()}


@straight_only
def conditions(model: StaticRod, c_value: Exact | sp.Expr | None = None) -> dict[str, sp.Expr]:
    """Branch name -> the condition in ``(a, b, c)`` (``= 0``) for twistless waves on that branch.

    The static conditions of :func:`kovrod.analysis.twistless.branch_conditions` at the
    effective ratios (symbolic ``a, b, c``), times the power of ``1 - c^2``
    that clears the denominator (so at ``c = 0`` they are the static
    conditions themselves); given values are substituted afterwards.  Refused
    where the effective torsional ratio ``b~`` is not positive.

    >>> conditions(StaticRod())["normal"]
    -a*c**2 + b + c**2 - 2
    >>> conditions(StaticRod("1/2", "9/8"), "1/2")
    {'binormal': 0, 'normal': -3/4}
    """
    c_value = speed(c_value)
    admissible_ratios(model, c_value)
    values = {a: model.a, b: model.b, c: c_value}
    return {name: canonical_form(expr.xreplace(values)) for name, expr in _symbolic_conditions().items()}


@cache
def decay_rates() -> dict[str, sp.Expr]:
    """Branch name -> ``lam`` of the curvature equation ``k'' = lam k - k^3/2`` on the branch's curve.

    The twistless curvature equation (:func:`kovrod.analysis.twistless.reduction`) at
    ``(a, b~)``, with ``b`` on the curve and the static end force ``T`` written
    through the wave's own axial force ``T`` at the straight ends (where
    ``k = 0``): the inverse change gives ``T_static = (T - c^2)/(1 - c^2)``.
    Sech (localized) waves need ``lam > 0``; their curvature is
    ``2 sqrt(lam) sech(sqrt(lam) chi)``.

    >>> decay_rates()["normal"]
    (-T - c**2*tau**2 + c**2 + tau**2)/(c**2 - 1)
    """
    from kovrod.analysis.twistless import BRANCHES, T, k, reduction

    first = effective_stiffness(StaticRod())[0]
    rates = {}
    for name, j in BRANCHES.items():
        lam = _linear_coefficient(reduction(j).curvature, k)
        on_curve = {b: solve_linear(_symbolic_conditions()[name], b)}
        ratios = [canonical_form(x.xreplace(on_curve)) for x in effective_ratios(StaticRod())]
        rates[name] = canonical_form(lam.xreplace({a: ratios[0], b: ratios[1], T: (T - c**2) / first}))
    return rates


def static_limit_checks() -> list[Check]:
    """Prove that at ``c = 0`` every wave condition is the static branch condition at ``(a, b)``."""
    from kovrod.analysis.twistless import branch_conditions

    static = branch_conditions(StaticRod())
    return [identity_check("equivalent", [name, "c = 0"], f"the {name} wave condition at c = 0 is the static one",
                           [expr.xreplace({c: 0}) - static[name]])
            for name, expr in conditions(StaticRod()).items()]


@straight_only
def domain_notes(model: StaticRod, c_value: Param) -> list[str]:
    """Where the reduction leaves the static rod's admissible domain, said explicitly."""
    notes = []
    ratio = effective_ratios(model, c_value)[1]
    if c_value.is_number and c_value**2 > 1:
        notes.append(f"c^2 = {c_value**2} > 1: the wave is faster than bending waves (speed 1 in these units); "
                     "the effective bending stiffness 1 - c^2 is negative, so the static rod (a, b~) carries the force "
                     "g~/(1 - c^2), reversed in direction.")
    if not c_value.is_number:
        notes.append("c^2 = 1 is excluded (refused); for c^2 > 1 the effective bending stiffness 1 - c^2 is negative "
                     "and the static force is g~/(1 - c^2), reversed in direction.")
    if ratio.is_number and ratio <= 0:
        notes.append(f"b~ = {ratio} <= 0 leaves the admissible domain b > 0 of the static rod: the reduction to a "
                     "static rod is not claimed here.")
    elif not ratio.is_number:
        notes.append(f"the static rod needs b~ = {ratio} > 0; the conditions below hold only where it is.")
    if model.a.is_number and model.a > 1:
        notes.append(f"a = {model.a} > 1 lies outside the paper's domain 0 < a <= 1 (a~ = a: the reduction keeps a).")
    return notes


# ---------------------------------------------------------------- closed-form waves and the witness

#: The witness's wave speed, ratio ``a`` and sech constants; ``b`` is put on the binormal curve by
#: :func:`witness_point`.
WITNESS = {"a": sp.Rational(1, 2), "c": sp.Rational(1, 2), "nu": sp.Rational(1, 2), "tau": sp.Rational(1, 3)}


@cache
def witness_point() -> tuple[StaticRod, sp.Rational]:
    """The rod and speed ``c`` of the witness: ``b`` solved from the derived binormal condition at the witness ``a, c``.

    >>> witness_point()
    (StaticRod(a=1/2, b=9/8), 1/2)
    """
    at = {a: WITNESS["a"], c: WITNESS["c"]}
    return StaticRod(WITNESS["a"], solve_linear(conditions(StaticRod())["binormal"].xreplace(at), b)), WITNESS["c"]


class _ChiPolynomials:
    """Expressions that are polynomials in ``chi`` and in functions of ``chi``, held on flint.

    The functions (``tanh``, ``sech``, ``cos``, ``sin`` of multiples of ``chi``: every function
    application in the expressions) become variables of a flint context after ``chi``.  Raises
    :class:`kovrod.core.errors.NotRational` for an expression that is no such polynomial.
    """

    def __init__(self, entries: Sequence[sp.Expr]) -> None:
        self.functions = tuple(sorted(set().union(*(expression(e).atoms(sp.Function) for e in entries)),
                                      key=sp.default_sort_key))
        if any(len(f.args) != 1 for f in self.functions):
            raise InternalError(f"expected functions of one argument, got {self.functions}")
        self.names = sp.symbols(f"f0:{len(self.functions)}")
        self.gens = (chi, *self.names)
        self.rename = dict(zip(self.functions, self.names))
        self.polys = [to_flint(expression(e).xreplace(self.rename), self.gens) for e in entries]

    def derivatives(self, count: int) -> list[list[sp.Expr]]:
        """The first ``count`` ``chi``-derivatives of the expressions, expanded (sums of monomials).

        Each function is differentiated once by sympy (``fdiff``, the derivative in its argument); that
        derivative must be a polynomial in the same functions (it is for tanh, sech, cos, sin), and the
        chain rule then runs on flint.
        """
        rates = [to_flint(f.fdiff().xreplace(self.rename), self.gens) * to_flint(f.args[0], self.gens).derivative(0)
                 for f in self.functions]
        found, polys = [], self.polys
        for _ in range(count):
            polys = [p.derivative(0) + sum((p.derivative(i + 1) * r for i, r in enumerate(rates)), p * 0)
                     for p in polys]
            found.append([to_sympy(p, (chi, *self.functions)) for p in polys])  # monomials in the functions
        return found

    def evaluator(self) -> Callable[[mpmath.mpf], list[mpmath.mpf]]:
        """The expressions as a function of a number ``chi``, evaluated by mpmath at the working precision.

        A function application is evaluated by mpmath's function of the same name (``mpmath.tanh``,
        ``mpmath.sech``, ...) at its argument, itself a polynomial in ``chi``.
        """
        inner = [(getattr(mpmath, type(f).__name__), _MpPolynomials([to_flint(f.args[0], (chi,))]))
                 for f in self.functions]
        outer = _MpPolynomials(self.polys)

        def evaluate(x: mpmath.mpf) -> list[mpmath.mpf]:
            return outer([x] + [function(argument([x])[0]) for function, argument in inner])

        return evaluate


class _MpPolynomials:
    """Flint polynomials evaluated by mpmath at the working precision: every monomial once, each
    polynomial as the dot product of its coefficients (converted once per precision) with them."""

    def __init__(self, polys: Sequence[flint.fmpq_mpoly]) -> None:
        self.monomials = sorted({tuple(map(int, exps)) for p in polys for exps in p.monoms()})
        index = {m: i for i, m in enumerate(self.monomials)}
        self.rows = [[(index[tuple(map(int, exps))], int(q.numerator), int(q.denominator)) for exps, q in p.terms()]
                     for p in polys]
        self.coefficients: dict[int, list[list[mpmath.mpf]]] = {}

    def __call__(self, point: Sequence[mpmath.mpf]) -> list[mpmath.mpf]:
        coefficients = self.coefficients.get(mpmath.mp.prec)
        if coefficients is None:
            coefficients = [[mpmath.mpf(n) / d for _, n, d in row] for row in self.rows]
            self.coefficients[mpmath.mp.prec] = coefficients
        monomials = []
        for exps in self.monomials:
            value = mpmath.mpf(1)
            for x, e in zip(point, exps):
                if e:
                    value *= x if e == 1 else x**e
            monomials.append(value)
        return [mpmath.fdot(cs, [monomials[i] for i, _, _ in row]) for cs, row in zip(coefficients, self.rows)]


@cache
def _filament(nu: sp.Rational, tau_value: sp.Rational) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix, sp.Expr, sp.Expr]:
    """Hasimoto's soliton filament of :func:`sech_wave`, its first two ``chi``-derivatives, its curvature
    ``2 nu sech(nu chi)`` and the curvature's ``chi``-derivative.

    It does not depend on ``(a, b, c)``: derived once for the wave on a branch's curve and its control.
    The matrices are immutable (the cache cannot be altered); :func:`sech_wave` returns mutable copies.
    """
    amplitude = 2 * nu / (nu**2 + tau_value**2)
    position = [chi - amplitude * sp.tanh(nu * chi), amplitude * sp.sech(nu * chi) * sp.cos(tau_value * chi),
                amplitude * sp.sech(nu * chi) * sp.sin(tau_value * chi)]
    curvature = 2 * nu * sp.sech(nu * chi)
    (*tangent, slope), (*bend, _) = _ChiPolynomials([*position, curvature]).derivatives(2)
    return sp.ImmutableMatrix(position), sp.ImmutableMatrix(tangent), sp.ImmutableMatrix(bend), curvature, slope


@reads_numbers
@straight_only
def sech_wave(model: StaticRod, c_value: sp.Rational, nu: sp.Rational, tau_value: sp.Rational, branch: str = "binormal") -> dict[str, sp.Matrix]:
    """The localized twistless wave in closed form, as functions of ``chi``.

    Centreline ``position``: the curve of curvature ``2 nu sech(nu chi)`` and
    torsion ``tau`` (Hasimoto's soliton filament),
    ``(chi - A tanh(nu chi), A sech(nu chi) cos(tau chi), A sech(nu chi) sin(tau chi))``
    with ``A = 2 nu / (nu^2 + tau^2)``; ``tangent`` is ``d3`` and ``bend`` its
    derivative ``curvature * N``.  The directors are ``d1 = N``, ``d2 = B``
    (binormal branch) or ``d1 = B``, ``d2 = -N`` (normal branch), with
    ``B = d3 x N``.  ``twist`` and ``force`` are body components: the
    twistless branch of :func:`kovrod.analysis.twistless.reduction` at ``(a, b~)``, with
    ``T`` chosen so that the curvature equation is ``k'' = nu^2 k - k^3/2``
    (solved by the sech), the force mapped back by the inverse change
    ``g = (1 - c^2) g^ + c^2 e3``.  Nothing here is checked:
    :func:`dynamic_witness` checks it in (2.8).

    >>> sech_wave(*witness_point(), WITNESS["nu"], WITNESS["tau"])["twist"].T
    Matrix([[0, sech(chi/2), 1/3]])
    """
    from kovrod.analysis.twistless import BRANCHES, T, reduction
    from kovrod.analysis.twistless import dk as dk_symbol
    from kovrod.analysis.twistless import k as k_symbol
    from kovrod.analysis.twistless import tau as tau_symbol

    rod = reduction(BRANCHES[branch])
    ratios = effective_ratios(model, c_value)
    *filament, curvature, slope = _filament(nu, tau_value)
    position, tangent, bend = (sp.Matrix(x) for x in filament)
    values = {a: ratios[0], b: ratios[1], tau_symbol: tau_value}
    linear = _linear_coefficient(rod.curvature.xreplace(values), k_symbol)
    values[T] = solve_linear(linear - nu**2, T)
    local = {k_symbol: curvature, dk_symbol: slope}
    static_force = [f.xreplace(values).xreplace(local) for f in rod.forces]
    _, inverse = static_change(StaticRod())  # the symbolic inverse: c is substituted together with the static force
    return {
        "position": position,
        "tangent": tangent,
        "bend": bend,
        "curvature": sp.Matrix([curvature]),
        "twist": vec([x.xreplace(values).xreplace(local) for x in rod.ansatz]),
        "force": vec(inverse[3:]).xreplace({c: c_value, **dict(zip(G, static_force))}),
    }


@reads_numbers
@straight_only
def dynamic_witness(model: StaticRod, c_value: sp.Rational, nu: sp.Rational, tau_value: sp.Rational, *, branch: str = "binormal",
                    points: Sequence[tuple[str, str]] = (("1/3", "1/5"), ("-7/10", "3/4")), dps: int = 40) -> dict:
    """Residuals of (2.1a) and (2.8) for the closed-form wave, by mpmath differentiation in ``(s, t)``.

    The wave of :func:`sech_wave` is moved with ``R(s, t) = R(s - c t)``; for
    ``(a, b, c)`` off the branch's curve it fails (negative control).  Returns
    the largest residual of each equation (``frame``, ``tangent``, ``force``,
    ``moment``) as ``mpmath.mpf``.
    """

    wave = sech_wave(model, c_value, nu, tau_value, branch)
    names = list(wave)
    closed = _ChiPolynomials([x for name in names for x in wave[name]]).evaluator()
    ends = dict(zip(names, accumulate(len(wave[name]) for name in names)))

    @cache  # mpmath.diff samples the same (s, t) for every component and field; the key includes the precision
    def evaluate(s, t, precision):
        values = closed(s - mpmath.mpf(c_value.p) / c_value.q * t)
        parts = {name: values[end - len(wave[name]):end] for name, end in ends.items()}
        tangent = parts["tangent"]
        normal = [x / parts["curvature"][0] for x in parts["bend"]]
        binormal = [tangent[1] * normal[2] - tangent[2] * normal[1], tangent[2] * normal[0] - tangent[0] * normal[2],
                    tangent[0] * normal[1] - tangent[1] * normal[0]]
        d1, d2 = (normal, binormal) if branch == "binormal" else (binormal, [-x for x in normal])
        directors = (d1, d2, tangent)
        force = [sum(parts["force"][j] * directors[j][i] for j in range(3)) for i in range(3)]
        return {"position": parts["position"], "d1": d1, "d2": d2, "d3": tangent, "twist": parts["twist"], "force": force}

    def field(name):
        return lambda s, t: evaluate(s, t, mpmath.mp.prec)[name]

    with mpmath.workdps(dps):
        sample = [tuple(mpmath.mpf(sp.Rational(x).p) / sp.Rational(x).q for x in point) for point in points]
        return dynamic_residual(field("position"), [field(n) for n in ("d1", "d2", "d3")], field("twist"),
                                field("force"), model.a, model.b, sample)


def witness_checks(model: StaticRod | None = None, c_value: sp.Rational | None = None, branch: str = "binormal", *,
                   points: Sequence[tuple[str, str]] = (("1/3", "1/5"), ("-7/10", "3/4")),
                   dps: int = 40) -> tuple[dict[str, Any], list[Check]]:
    """The closed-form wave in (2.8) on a branch's curve, and off it (at ``c + 1/10``).

    A residual is a numerical observation, not a proof (the proof is the exact
    equivalence with the static rod): the residuals are returned as data, and a
    check is made only of what a residual can decide with its sample points as
    witness, namely a refutation.  Off the curve the wave must be refuted (the
    negative control); on the curve a residual above ``1e-25`` refutes the closed
    form.  An off-curve residual that does not separate leaves the control
    ``undecided``.  Where the branch condition does not involve ``c`` (``a = 1``),
    the control moves ``b`` by ``1/10`` instead.  Without ``model`` the point is
    :func:`witness_point`.
    """
    if model is None:
        model, c_value = witness_point()
    nu, tau_value = WITNESS["nu"], WITNESS["tau"]
    on = dynamic_witness(model, c_value, nu, tau_value, branch=branch, points=points, dps=dps)
    step = sp.Rational(1, 10)
    moved = {a: model.a, b: model.b, c: c_value + step}
    # The conditions are c-free at a = 1: there the control leaves the curve through b instead.
    off_point, control = ((model, c_value + step), "c + 1/10") if conditions(StaticRod())[branch].xreplace(moved) != 0 \
        else ((StaticRod(model.a, model.b + step), c_value), "b + 1/10")
    off = dynamic_witness(*off_point, nu, tau_value, branch=branch, points=points, dps=dps)
    small, large = mpmath.mpf(10) ** -25, mpmath.mpf(10) ** -8
    on_max, off_max = max(on.values()), max(off["force"], off["moment"])
    how = f"mpmath.diff in (s, t) at {len(points)} point(s), {dps} digits; "
    sample = "; ".join(f"(s, t) = ({s_}, {t_})" for s_, t_ in points)
    observation = {
        "point": {"a": model.a, "b": model.b, "c": c_value, "nu": nu, "tau": tau_value},
        "on_curve": {k: float(v) for k, v in on.items()},
        "on_bound": 1e-25, "on_within_bound": bool(on_max < small),
        "control": control,
        "off_curve": {k: float(v) for k, v in off.items()},
        "off_bound": 1e-8, "off_beyond_bound": bool(off_max > large),
    }
    checks = []
    if on_max >= small:
        checks.append(Check("solution", ["waves", "(2.8)"], f"the closed-form {branch} sech wave solves (2.8) at {on}",
                            "refuted", "numeric", how + f"max residual {mpmath.nstr(on_max, 3)} >= 1e-25",
                            witness={"a": str(model.a), "b": str(model.b), "c": str(c_value), "points": sample}))
    where = dict(zip("abc", map(str, (*off_point[0].stiffness, off_point[1]))))
    if off_max > large:
        checks.append(Check("solution", ["waves", "(2.8)", "negative control"],
                            f"the {branch} wave built at {control}, off the curve, solves (2.8)", "refuted", "numeric",
                            how + f"force/moment residual {mpmath.nstr(off_max, 3)} > 1e-8 at the witness",
                            witness={**where, "points": sample}, role="negative control"))
    else:
        checks.append(Check("solution", ["waves", "(2.8)", "negative control"],
                            f"the {branch} wave built at {control}, off the curve, violates (2.8)", "undecided",
                            "numeric", how + f"the residual {mpmath.nstr(off_max, 3)} does not separate from zero",
                            role="negative control"))
    return observation, checks


def family() -> dict:
    """The constants of the twistless wave family, counted from :data:`kovrod.analysis.twistless.CONSTANTS` plus ``c``."""
    from kovrod.analysis.twistless import CONSTANTS

    static = {name: meaning for name, meaning in CONSTANTS.items() if name != "s0"}
    constants = {**static, "c": "wave speed, free along the condition surface (for a fixed a it fixes b, and conversely)"}
    return {
        "constants": constants,
        "count": len(constants),
        "localized": "the sech (homoclinic) members have E = 0: tau, T (with k'' = lam k - k^3/2, lam > 0) and c remain",
        "note": "static twistless rods: 3 constants (tau, T, E); waves add c: 4, the paper's count; "
                "the shifts of s and t and rigid motions are not counted",
    }


__all__ = ["WITNESS", "admissible_ratios", "ansatz", "balance_residuals", "chi", "conditions", "decay_rates",
           "domain_notes", "dynamic_witness", "effective_ratios", "effective_stiffness", "equivalence_checks", "family",
           "modified_moment", "reduction_checks", "sech_wave", "shifted_force", "solve_linear", 
           "static_change", "static_limit_checks", "travelling_equations", "travelling_system", "witness_checks",
           "witness_point"]
