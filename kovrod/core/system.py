"""Polynomial vector fields: the one type every symbolic result flows through.

>>> import sympy as sp
>>> x, y = sp.symbols("x y")
>>> rot = System((x, y), (-y, x), name="rotation")
>>> rot.lie(x**2 + y**2)
0
>>> rot.divergence()
0
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import sympy as sp
from sympy.core.function import AppliedUndef

from kovrod.core.params import echo, exact, printable
from kovrod.core.errors import InputError
from kovrod.core.parse import bounded, defined, expression, parse_expression, renaming, unknown_message
from kovrod.core.poly import (Poly, coefficients, context, derivatives, fraction, fraction_in, from_fraction, generator_order, grouped,
                         plain_symbols, reduced, to_sympy)


def canonical(expr: sp.Expr | str) -> sp.Expr:
    """Canonical form of a rational expression: expanded numerator over expanded denominator.

    Zero exactly when ``expr`` is identically zero as a rational function.  A
    rational function of plain symbols is reduced in flint (:func:`kovrod.core.poly.cancel`,
    the very expression ``cancel(together(expr))`` gives); anything else goes
    through sympy (``expand`` for polynomials, else ``cancel(together(expr))``).
    ``expr`` comes from a user: a sympy tree is held to the parser's size bounds
    (:func:`kovrod.core.parse.bounded`) as text is, so that no input runs for ever.

    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> canonical((x**2 - 1) / (x - 1) - x - 1)
    0
    >>> canonical((x + 1)**61)
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: the expression is too large: it would have 61 total degree (at most 60); pass a smaller one
    """
    expr = expression(expr)
    if not isinstance(expr, sp.Expr):
        raise InputError(f"a {type(expr).__name__} is not an expression: pass a sympy expression or a string such "
                         "as 'k1**2 + k2'")
    expr = bounded(expr)
    if expr.has(sp.Float):
        raise InputError(f"canonical forms are exact: {expr} holds a float; pass exact numbers ('1/2', "
                         "sympy.Rational(1, 2))")
    return canonical_form(expr)


def canonical_form(expr: sp.Expr) -> sp.Expr:
    """:func:`canonical` of a tree kovrod built itself (a residual, a Lie derivative, a field after a
    substitution): no size bound and no refusal, since kovrod's own trees are larger than any input
    (the bounds belong to :func:`canonical`, the entry of a user's expression).

    >>> x = sp.Symbol("x")
    >>> canonical_form((x + 1)**61 - (x + 1)**61)
    0
    """
    found = fraction(expr)
    if found is not None:
        return from_fraction(*found)
    if expr.is_polynomial():
        return sp.expand(expr)
    return sp.cancel(sp.together(expr))


def numerator(expr: sp.Expr) -> sp.Expr:
    """The expanded numerator of ``expr`` over a common denominator (no gcd is taken).

    It is zero exactly when ``expr`` is identically zero as a rational function
    of its atoms: the cheap zero test of :mod:`kovrod.core.checks`.  For a rational
    function of plain symbols the common denominator is the product of the
    denominators met (flint); otherwise sympy's ``together``.

    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> numerator(1 / x + 1 / (1 - x) - 1 / (x * (1 - x)))
    0
    """
    expr = expression(expr)
    if not isinstance(expr, sp.Expr):
        raise InputError(f"a {type(expr).__name__} is not an expression: pass a sympy expression or a string such "
                         "as 'k1**2 + k2'")
    found = fraction(expr)
    if found is not None:
        return to_sympy(found[0], found[2])
    if expr.is_polynomial():
        return sp.expand(expr)
    return sp.expand(sp.fraction(sp.together(expr))[0])


def diff(expr: sp.Expr, x: sp.Symbol) -> sp.Expr:
    """``sp.diff(expr, x)``, the same tree, by sympy's own rules for sums, products and powers.

    sympy's power rule is ``b**e * (de * log(b) + db * e / b)``: it builds ``log(b)`` (and asks its
    assumptions about ``b``) even for a constant exponent, where ``de = 0`` makes the term vanish.  Here
    that zero term is skipped, and every other node is left to ``sp.diff``; sums and products are
    formed as sympy forms them, so the result is the very tree ``sp.diff`` returns
    (tests/test_system.py compares them by ``srepr``), about 6x faster on the unexpanded C4.

    >>> x, y = sp.symbols("x y")
    >>> diff((x * y - 1)**2 + sp.sin(x), x)
    2*y*(x*y - 1) + cos(x)
    """
    if x not in expr.free_symbols:
        return sp.S.Zero
    if expr == x:
        return sp.S.One
    if expr.is_Add:
        return sp.Add(*(diff(term, x) for term in expr.args))
    if expr.is_Mul:  # sympy's Leibniz rule (Mul._eval_derivative_n_times): one product per factor
        args = list(expr.args)
        return sp.Add(*(sp.Mul(*args[:i], rate, *args[i + 1:]) for i, rate in enumerate(diff(arg, x) for arg in args)
                        if rate))
    if expr.is_Pow and x not in expr.exp.free_symbols:
        return expr * (diff(expr.base, x) * expr.exp / expr.base)
    return sp.diff(expr, x)


@lru_cache(maxsize=512)
def gradient(function: sp.Expr, variables: tuple[sp.Symbol, ...]) -> tuple[sp.Expr, ...]:
    """The partial derivatives ``sp.diff(function, x)`` for ``x`` in ``variables``, remembered: the
    same function is differentiated by several checks (conservation, brackets) along several flows.
    An expanded polynomial is differentiated on flint (:func:`kovrod.core.poly.derivatives`).

    >>> import sympy as sp
    >>> x, y = sp.symbols("x y")
    >>> gradient(x**2 * y, (x, y))
    (2*x*y, x**2)
    """
    found = derivatives(function, variables)  # an expanded polynomial: the same trees from flint
    return found if found is not None else tuple(diff(function, x) for x in variables)


@dataclass(frozen=True)
class System:
    """A first-order system ``x' = f(x)`` with explicit variables and parameters.

    ``rhs[i]`` is the derivative of ``variables[i]``; ``parameters`` are the
    symbols the right-hand sides may still contain.
    """

    variables: tuple[sp.Symbol, ...]
    rhs: tuple[sp.Expr, ...]
    parameters: tuple[sp.Symbol, ...] = ()
    name: str = ""
    independent: sp.Symbol = field(default_factory=lambda: sp.Symbol("s", real=True))

    def __post_init__(self) -> None:
        named = (*self.variables, *self.parameters, self.independent)
        if not all(isinstance(x, sp.Symbol) for x in named):  # a name as text would reach lambdify's source
            raise InputError("the variables, parameters and independent variable of a System are sympy symbols "
                             "(e.g. sympy.symbols('x y')), got "
                             + ", ".join(sorted({type(x).__name__ for x in named if not isinstance(x, sp.Symbol)})))
        if len(self.variables) != len(self.rhs):
            raise InputError(
                f"a System needs one right-hand side per variable: {len(self.variables)} "
                f"variables, {len(self.rhs)} right-hand sides"
            )
        object.__setattr__(self, "variables", tuple(self.variables))
        if any(isinstance(f, str) for f in self.rhs):
            names = {x.name: x for x in (*self.variables, *self.parameters) if isinstance(x, sp.Symbol)}
            object.__setattr__(self, "rhs", tuple(parse_expression(f, names) if isinstance(f, str) else f
                                                  for f in self.rhs))
        object.__setattr__(self, "rhs", tuple(expression(f) for f in self.rhs))
        object.__setattr__(self, "parameters", tuple(self.parameters))

    @property
    def field(self) -> dict[sp.Symbol, sp.Expr]:
        """The vector field as a mapping ``variable -> derivative``."""
        return dict(zip(self.variables, self.rhs))

    def rate(self, function: sp.Expr | str, constants: Iterable[sp.Symbol] = ()) -> sp.Expr:
        """The derivative of ``function`` along the flow, unexpanded: ``sum_i df/dx_i * f_i``.

        ``function`` is adopted first (:func:`kovrod.core.system.adopt`): its symbols are matched to
        the variables and symbolic parameters by name, strings are parsed safely, and any other
        symbol is refused unless declared in ``constants``.  An explicit dependence on the
        independent variable adds ``df/ds``.  Left as built, so that a numeric witness evaluates
        it independently of the canonical form (:meth:`lie`) a symbolic verdict uses.

        >>> import sympy as sp
        >>> x = sp.Symbol("x", real=True)
        >>> System((x,), (x,)).rate(sp.Symbol("x") ** 2)
        2*x**2
        """
        function = adopt(function, self, tuple(constants) + (self.independent,))
        explicit, *partials = gradient(function, (self.independent, *self.variables))
        return sp.Add(explicit, *(d * f for d, f in zip(partials, self.rhs) if d != 0))  # zero terms: the same sum

    def lie(self, function: sp.Expr | str, constants: Iterable[sp.Symbol] = ()) -> sp.Expr:
        """Lie derivative of ``function`` along the flow, in canonical form (see :meth:`rate`).

        Computed on flint (the field converted once, derivatives of ``fmpq_mpoly``) when the
        function and the field are rational in plain symbols: the same expression as
        ``canonical(self.rate(function))``, whose sympy route serves the rest.

        >>> import sympy as sp
        >>> x = sp.Symbol("x")
        >>> System((x,), (x**2,)).lie(x**3)
        3*x**4
        >>> System((x,), (x**2,)).lie("x**3 + y")
        Traceback (most recent call last):
        ...
        kovrod.core.errors.InputError: unknown symbol y: the system has the variables x and no symbolic parameters; also allowed: s
        """
        constants = tuple(constants)
        found = self.lie_fraction(adopt(function, self, constants + (self.independent,)))
        return canonical_form(self.rate(function, constants)) if found is None else from_fraction(*found)

    def lie_fraction(self, function: sp.Expr) -> tuple[Poly, Poly, tuple[sp.Symbol, ...]] | None:
        """The Lie derivative of an adopted ``function`` as a flint fraction ``(numerator, denominator,
        symbols)`` over a common denominator (no gcd taken), the context's variables being ``symbols``
        in sympy's generator order; ``None`` unless the function and the field are rational functions
        of plain symbols.  The field is converted once per context.

        >>> import sympy as sp
        >>> x, p = sp.symbols("x p")
        >>> System((x,), (x / p,), (p,)).lie_fraction(x**2)
        (2*x0^2, x1, (x, p, s))
        """
        function = expression(function)
        own, found = _field_symbols(self), plain_symbols(function)
        symbols = None if own is None or found is None else generator_order(own | found)
        if symbols is None:
            return None
        ctx = context(tuple(f"x{i}" for i in range(len(symbols))))
        f_num, f_den = fraction_in(function, symbols)
        rates = [(symbols.index(v), n, d) for v, (n, d) in zip(self.variables, _field_in(self, symbols))]
        rates.append((symbols.index(self.independent), ctx.constant(1), ctx.constant(1)))
        numerator, denominator = ctx.constant(0), ctx.constant(1)
        for index, n, d in rates:
            derivative = f_num.derivative(index)
            if f_den.is_constant():
                top, bottom = derivative * n, f_den * d
            else:
                top, bottom = (derivative * f_den - f_num * f_den.derivative(index)) * n, f_den * f_den * d
            if not top:
                continue
            if bottom == denominator:
                numerator += top
            else:
                numerator, denominator = numerator * bottom + top * denominator, denominator * bottom
        return numerator, denominator, symbols

    def lie_coefficients(self, function: sp.Expr, constants: Iterable[sp.Symbol] = ()) -> list[sp.Expr]:
        """The non-zero coefficients, as a polynomial in the state, of the numerator of the Lie derivative
        in canonical form (:meth:`lie`), in ``sp.Poly``'s order: every one vanishes exactly when
        ``function`` is conserved.

        >>> import sympy as sp
        >>> x, y, c = sp.symbols("x y c")
        >>> System((x, y), (-y, x)).lie_coefficients(x**2 + c * y**2, (c,))
        [2*c - 2]
        """
        constants = tuple(constants)
        function, found = self._reduced_lie(function, constants)
        if found is None:
            numerator = sp.fraction(sp.together(canonical_form(self.rate(function, constants))))[0]
            return [e for e in monomials_of(numerator, self.variables).values() if e != 0]
        return list(coefficients(*found, self.variables).values())

    def lie_coefficient_polys(self, function: sp.Expr, constants: Iterable[sp.Symbol] = ()
                              ) -> tuple[list[Poly], tuple[sp.Symbol, ...]] | None:
        """The coefficients of :meth:`lie_coefficients`, left on flint: ``(polynomials, symbols)``, the
        context's variables being ``symbols`` (those of the field and of ``function``); ``None`` unless the
        function and the field are rational in plain symbols.

        >>> import sympy as sp
        >>> x, y, c = sp.symbols("x y c")
        >>> System((x, y), (-y, x)).lie_coefficient_polys(x**2 + c * y**2, (c,))
        ([2*x3 - 2], (x, y, s, c))
        """
        _, found = self._reduced_lie(function, tuple(constants))
        if found is None:
            return None
        top, symbols = found
        return grouped(top, [symbols.index(v) for v in self.variables]), symbols

    def _reduced_lie(self, function: sp.Expr, constants: tuple[sp.Symbol, ...]
                     ) -> tuple[sp.Expr, tuple[Poly, tuple[sp.Symbol, ...]] | None]:
        """The adopted ``function`` and the numerator in lowest terms of its Lie derivative on flint with the
        context's symbols (:meth:`lie_fraction`, :func:`kovrod.core.poly.reduced`), or ``None`` in its place."""
        function = adopt(function, self, constants + (self.independent,))
        found = self.lie_fraction(function)
        return function, None if found is None else (reduced(*found[:2])[0], found[2])

    def divergence(self) -> sp.Expr:
        """The trace of the Jacobian, in canonical form."""
        return canonical_form(sp.Add(*(sp.diff(f, v) for v, f in zip(self.variables, self.rhs))))

    def jacobian(self) -> sp.Matrix:
        """The Jacobian matrix ``df_i/dx_j``."""
        return sp.Matrix(self.rhs).jacobian(sp.Matrix(self.variables))

    def subs(self, values: Mapping[sp.Symbol | str, sp.Expr | str | int]) -> "System":
        """Substitute parameter values (exactly, with ``xreplace``); fixed parameters are dropped.

        Keys are parameters of the system (symbols or their names); values exact numbers, text such as
        ``'1/2'``, or expressions in the parameters.  Anything else, and values that leave the system
        undefined (a zero denominator), raise :class:`~kovrod.core.errors.InputError`.

        >>> import sympy as sp
        >>> x, p = sp.symbols("x p")
        >>> System((x,), (p * x,), (p,)).subs({"p": "1/2"}).rhs
        (x/2,)
        >>> System((x,), (x / p,), (p,)).subs({p: 0})
        Traceback (most recent call last):
        ...
        kovrod.core.errors.InputError: with p = 0 the system is not defined (a denominator vanishes); pass other values
        """
        if not isinstance(values, Mapping):
            raise InputError(f"subs takes a mapping of parameters to exact values, e.g. {{'a': '1/2'}}; got "
                             f"{type(values).__name__}")
        by_name = {p.name: p for p in self.parameters}
        mapping = {}
        for key, value in values.items():
            name = key if isinstance(key, str) else getattr(key, "name", None)
            if name not in by_name:
                raise InputError(f"{key!r} is not a parameter of this system; its parameters are "
                                 f"{', '.join(by_name) or 'none'}")
            adopted = expression(value)
            if adopted.has(sp.Float):
                raise InputError(f"the value of {name} must be exact (e.g. '1/2' or sympy.Rational(1, 2)), got "
                                 f"{value!r}")
            if adopted.free_symbols & set(self.variables):
                raise InputError(f"the value of {name} must not depend on the variables "
                                 f"{', '.join(map(str, self.variables))}; got {adopted}")
            mapping[by_name[name]] = adopted
        rhs = tuple(canonical_form(f.xreplace(mapping)) for f in self.rhs)
        if any(f.has(sp.zoo, sp.nan, sp.oo, -sp.oo) for f in rhs):
            given = ", ".join(f"{p} = {v}" for p, v in mapping.items())
            raise InputError(f"with {given} the system is not defined (a denominator vanishes); pass other values")
        free = set().union(*(f.free_symbols for f in rhs)) - set(self.variables)
        remaining = tuple(p for p in self.parameters if p in free)
        remaining += tuple(sorted(free - set(remaining), key=str))
        return System(self.variables, rhs, remaining, self.name, self.independent)

    def evaluate(self, values: Mapping[sp.Symbol, sp.Expr]) -> tuple[sp.Expr, ...]:
        """The right-hand sides at a state (and, optionally, parameter values)."""
        return tuple(f.xreplace(dict(values)) for f in self.rhs)

    def equations(self) -> list[sp.Eq]:
        """The system as a list of ``Eq(variable', rhs)``."""
        prime = [sp.Symbol(f"{v.name}'") for v in self.variables]
        return [sp.Eq(p, f) for p, f in zip(prime, self.rhs)]

    def latex(self) -> str:
        """LaTeX of the system as an aligned block of equations."""
        rows = [
            rf"{sp.latex(v)}' &= {sp.latex(f)}" for v, f in zip(self.variables, self.rhs)
        ]
        return "\\begin{aligned}\n" + " \\\\\n".join(rows) + "\n\\end{aligned}"

    def as_strings(self) -> dict[str, str]:
        """The vector field as ``{variable name: str(rhs)}`` (sympy ``str`` form)."""
        return {v.name: str(f) for v, f in zip(self.variables, self.rhs)}


@lru_cache(maxsize=256)
def _names(system: System, constants: Iterable[sp.Symbol]) -> dict[str, sp.Symbol]:
    table = {v.name: v for v in system.variables}
    table.update({p.name: p for p in system.parameters if isinstance(p, sp.Symbol)})
    table.update({c.name: c for c in constants})
    return table


def _describe(system: System, constants: Iterable[sp.Symbol]) -> str:
    variables = ", ".join(v.name for v in system.variables)
    parameters = [p.name for p in system.parameters if isinstance(p, sp.Symbol)]
    tail = f"the parameters {', '.join(parameters)}" if parameters else "no symbolic parameters"
    extra = [c.name for c in constants if c not in system.variables and c not in system.parameters]
    return (f"the {system.name or 'system'} has the variables {variables} and {tail}"
            + (f"; also allowed: {', '.join(extra)}" if extra else ""))


def adopt(expr: Any, system: System, constants: Iterable[sp.Symbol] = ()) -> sp.Expr:
    """``expr`` in ``system``'s own symbols: the single entry of user expressions into kovrod.

    kovrod's state symbols carry assumptions (``k1`` is ``real=True``, ``a`` is ``positive=True``), so a
    plain ``sympy.Symbol("k1")`` or the ``k1`` of ``sympy.parse_expr`` is a *different* symbol: its
    derivative along the flow would be zero and a check would "prove" anything.  Every symbol is mapped
    onto the system's own symbol of the same name, whatever its assumptions; the symbols that are neither
    a variable nor a parameter of the system are refused, named.

    ``expr`` may be a sympy expression (its symbols are matched to the system's variables and
    symbolic parameters by name, whatever their assumptions), a string (parsed by
    :func:`parse_expression`, never evaluated) or an exact number.  ``constants`` declares extra
    symbols that may stay (unknown coefficients of an ansatz).  Any other symbol, an undefined
    function or a float raises :class:`~kovrod.core.errors.InputError` naming it.

    >>> from kovrod.models.kirchhoff import static_system
    >>> adopt("a*k2**2", static_system())
    a*k2**2
    >>> rod = static_system("1/2", 1)
    >>> adopt(sp.Symbol("k1")**2, rod).free_symbols == {rod.variables[0]}
    True
    >>> adopt("k1 + x", rod)
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: unknown symbol x: the static Kirchhoff rod has the variables k1, k2, k3, g1, g2, g3 and no symbolic parameters
    """
    if not isinstance(system, System):
        raise InputError(f"expected a kovrod System (e.g. kovrod.static_system('1/2', 1)), got "
                         f"{type(system).__name__}")
    constants = tuple(constants)
    table = _names(system, constants)
    if isinstance(expr, str):
        return defined(parse_expression(expr, table, _describe(system, constants)))
    if not isinstance(expr, sp.Basic):
        return exact(expr)
    if expr.has(sp.Float):
        raise InputError(f"floats are not exact ({echo(printable(expr))}): write numbers as integers or fractions "
                         "such as 1/2, or pass a string such as '0.5'")
    undefined = sorted({str(f.func) for f in expr.atoms(AppliedUndef)})
    if undefined:
        raise InputError(f"unknown function{'s' if len(undefined) > 1 else ''} {', '.join(undefined)}: "
                         f"{_describe(system, constants)}")
    own = set(table.values())
    free = expr.free_symbols if isinstance(expr, sp.Expr) else set()
    strangers = sorted({x.name for x in free - own if x.name not in table})
    if strangers:
        raise InputError(unknown_message(strangers, table, _describe(system, constants)))
    mapping = renaming(free - own, table)  # before the size: a positive k1 turned sqrt(k1**2) into Abs(k1)
    return defined(bounded(expr).xreplace(mapping) if mapping else bounded(expr))




def adopt_polynomial(expr: Any, system: System) -> sp.Expr:
    """:func:`adopt`, and refused unless a polynomial in ``system``'s variables (parameters may appear in
    the coefficients).

    >>> from kovrod.models.kirchhoff import static_system
    >>> adopt_polynomial("k1*g1 + a", static_system())
    a + g1*k1
    >>> adopt_polynomial("exp(k1)", static_system())
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: expected a polynomial in k1, k2, k3, g1, g2, g3, got 'exp(k1)'
    """
    adopted = adopt(expr, system)
    if not adopted.is_polynomial(*system.variables):
        raise InputError(f"expected a polynomial in {', '.join(x.name for x in system.variables)}, "
                         f"got {echo(str(adopted))}")
    return adopted




def adopt_point(point: Mapping[Any, Any], system: System) -> dict[sp.Symbol, sp.Rational]:
    """A point ``{name or symbol: exact value}`` keyed by ``system``'s own symbols.

    >>> from kovrod.models.kirchhoff import static_system
    >>> adopt_point({"k1": "1/2", sp.Symbol("g3"): 2}, static_system("1/2", 1))
    {k1: 1/2, g3: 2}
    """
    table = _names(system, ())
    out = {}
    for key, value in point.items():
        name = key if isinstance(key, str) else getattr(key, "name", None)
        if name not in table:
            raise InputError(unknown_message([printable(key)], table, _describe(system, ())))
        out[table[name]] = exact(value)
    return out


def _field_symbols(system: System) -> frozenset[sp.Symbol] | None:
    """The symbols of the field, its variables and the independent variable, if the field is rational
    in plain symbols (else ``None``)."""
    found = plain_symbols(sp.Add(*system.rhs, evaluate=False))
    return None if found is None else frozenset(found | set(system.variables) | {system.independent})


@lru_cache(maxsize=256)
def _field_in(system: System, symbols: tuple[sp.Symbol, ...]) -> tuple[tuple[Poly, Poly], ...]:
    """The right-hand sides as flint fractions in the context of ``symbols`` (converted once per context)."""
    return tuple(fraction_in(f, symbols) for f in system.rhs)


def diagonal_solution(equations: Sequence[sp.Expr], rates: Sequence[sp.Symbol]) -> tuple[sp.Expr, ...] | None:
    """The rates solving linear balance laws, in canonical form (that of ``canonical`` applied to
    ``sympy.linsolve``'s solution), solved on flint.

    Equation ``i`` holds rate ``i`` alone, with a non-zero coefficient free of the rates (a diagonal
    inertia or stiffness, or 1).  ``None`` when that is not so, or when the equations are not
    rational in plain symbols (the caller's ``linsolve`` then solves).

    >>> import sympy as sp
    >>> x, y, dx, dy, p = sp.symbols("x y dx dy p")
    >>> diagonal_solution([p * dx - x * y, dy + x], (dx, dy))
    (x*y/p, -x)
    >>> diagonal_solution([dx + dy, dy], (dx, dy)) is None
    True
    """
    found = fraction(sp.Add(*equations, *rates, evaluate=False))
    if found is None:
        return None
    symbols = found[2]
    gens = found[0].context().gens()
    solution = []
    for equation, rate in zip(equations, rates):
        numerator, _ = fraction_in(equation, symbols)
        index = symbols.index(rate)
        coefficient = numerator.derivative(index)
        rest = numerator - coefficient * gens[index]
        if not coefficient or any(p.derivative(symbols.index(x)) for p in (coefficient, rest) for x in rates):
            return None  # not one rate per law with a coefficient free of the rates: linsolve decides
        solution.append(from_fraction(-rest, coefficient, symbols))
    return tuple(solution)


def pushforward_residual(
    source: System,
    target: System,
    change: Sequence[sp.Expr],
    scale: sp.Expr = sp.Integer(1),
) -> tuple[sp.Expr, ...]:
    """Residuals of the claim that ``y = change(x)`` carries ``source`` onto ``target``.

    The claim is ``d/ds change_i(x) = scale * target.rhs_i(change(x))`` along the
    source flow; every residual is zero in canonical form (:func:`canonical`)
    exactly when it holds.  The residuals are returned unexpanded.
    ``scale`` accounts for a rescaling of the independent variable.

    >>> import sympy as sp
    >>> x, y = sp.symbols("x y")
    >>> s1 = System((x,), (x,))
    >>> s2 = System((y,), (2 * y,))
    >>> pushforward_residual(s1, s2, (x**2,))
    (0,)
    >>> tuple(canonical(r) for r in pushforward_residual(s1, s2, (x**3,)))
    (x**3,)
    """
    if len(change) != len(target.variables):
        raise InputError(
            f"the change of variables must give one expression per target variable "
            f"({len(target.variables)}), got {len(change)}"
        )
    image = dict(zip(target.variables, change))
    # Symbols of the change that are not source variables (by name) are its constants, e.g. a time scale.
    names = {v.name for v in source.variables}
    constants = {x for y in change for x in expression(y).free_symbols if x.name not in names}
    return tuple(source.rate(y_of_x, constants) - scale * f.xreplace(image) for y_of_x, f in zip(change, target.rhs))


def monomials_of(expr: sp.Expr, variables: Iterable[sp.Symbol]) -> dict[tuple[int, ...], sp.Expr]:
    """Coefficients of ``expr`` as a polynomial in ``variables`` (coefficients may hold parameters)."""
    variables = tuple(variables)
    return dict(sp.Poly(sp.expand(expression(expr)), *variables).terms())


__all__ = ["System", "adopt", "adopt_point", "adopt_polynomial", "canonical", "canonical_form", "diagonal_solution", "diff", "gradient",
           "monomials_of", "numerator", "pushforward_residual"]
