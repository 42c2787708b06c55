"""Check records: every verdict the toolkit gives is one of these.

A check decides a claim of the form "these residuals vanish identically".
The symbolic verdict comes from canonical rational forms (never ``simplify``):

* ``proved``: every residual is zero in canonical form;
* ``refuted``: a residual is a non-zero rational function, and an exact
  rational witness point where it does not vanish is attached;
* ``undecided``: the residuals are not rational functions and the canonical
  form could not decide (the numeric witness is then the only evidence).

Each symbolic verdict is backed by an independent mpmath evaluation at random
high-precision points (:class:`Numeric`); ``Numeric.agrees`` says whether
that evaluation supports the verdict.

>>> import sympy as sp
>>> x = sp.Symbol("x")
>>> identity_check("equivalent", ["demo"], "(x+1)^2 = x^2+2x+1", [(x + 1)**2 - x**2 - 2*x - 1]).status
'proved'
>>> identity_check("equivalent", ["demo"], "x^2 = x", [x**2 - x]).witness
{'x': '2'}
"""

from __future__ import annotations

import itertools
import random
import zlib
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import mpmath
import sympy as sp

from kovrod.core.errors import InputError
from kovrod.core.parse import adopt_residual, expression, expressions, singular_arguments
from kovrod.core.poly import factor, fmpq, fraction, is_zero, reduced
from kovrod.core.system import canonical_form, numerator

Status = Literal["proved", "refuted", "undecided"]
STATUSES: tuple[Status, ...] = ("proved", "refuted", "undecided")
# What a check is for: a claim of the toolkit, a negative control (built to be refuted: a
# refutation is the expected outcome), a comparison with the paper's print (a refutation
# says the print differs from the derivation), or a test the rod is put to (Painlevé, Yoshida,
# MEGNO: a refutation is what the test found about the rod, e.g. no Painlevé property, said in
# ``extra["finding"]``; it is no error of the toolkit and no refuted claim).
Role = Literal["claim", "negative control", "paper comparison", "finding"]
ROLES: tuple[Role, ...] = ("claim", "negative control", "paper comparison", "finding")

# Candidate coordinates for exact witness points: small rationals, positive first.
_CANDIDATES = tuple(
    sp.Rational(p, q) for p, q in ((1, 1), (2, 1), (1, 2), (3, 1), (1, 3), (3, 2), (5, 3), (-1, 1), (-2, 1), (-1, 2))
)


@dataclass(frozen=True)
class Numeric:
    """An mpmath evaluation of the residuals at random points, as a witness."""

    dps: int
    points: int
    max_abs: str
    agrees: bool
    quantity: str = "max |residual|"

    def as_dict(self) -> dict[str, Any]:
        return {"dps": self.dps, "points": self.points, "quantity": self.quantity,
                "max_abs": float(self.max_abs), "agrees": self.agrees}


@dataclass(frozen=True)
class Check:
    """One verdict: what was claimed, how it was decided, and the evidence."""

    kind: str
    subjects: tuple[str, ...]
    claim: str
    status: Status
    method: Literal["symbolic", "numeric"]
    detail: str
    witness: Mapping[str, str] | None = None
    numeric: Numeric | None = None
    extra: Mapping[str, Any] = field(default_factory=dict)
    role: Role = "claim"

    def __post_init__(self) -> None:
        if self.status not in STATUSES:
            raise InputError(f"status must be one of {STATUSES}, got {self.status!r}")
        if self.role not in ROLES:
            raise InputError(f"role must be one of {ROLES}, got {self.role!r}")
        object.__setattr__(self, "subjects", tuple(self.subjects))

    @property
    def consistent(self) -> bool:
        """True unless the numeric witness contradicts the symbolic verdict."""
        return self.numeric is None or self.numeric.agrees

    def as_dict(self) -> dict[str, Any]:
        """The JSON form: ``kind``, ``subjects``, ``claim``, ``status``, ``method``, ``detail``, ..."""
        out: dict[str, Any] = {
            "kind": self.kind,
            "subjects": list(self.subjects),
            "claim": self.claim,
            "status": self.status,
            "method": self.method,
            "detail": self.detail,
            "role": self.role,
        }
        if self.witness is not None:
            out["witness"] = dict(self.witness)
        if self.numeric is not None:
            out["numeric"] = self.numeric.as_dict()
        out.update(self.extra)
        return out


def _free(residuals: Iterable[sp.Expr]) -> list[sp.Symbol]:
    symbols: set[sp.Symbol] = set()
    for r in residuals:
        symbols |= r.free_symbols
    return sorted(symbols, key=lambda x: x.name)


# Physical domains of named symbols, so that a witness is a point the model allows: ``sine`` and
# ``cosine`` (of the twist angle) on the unit circle, a wave speed ``c`` with c^2 < 1 (c^2 = 1 is
# refused by the command).  Candidate values first, then a random draw inside the domain.
_CIRCLE = tuple(sp.Rational(p, 5) for p in (3, 4, -3, -4)) + (sp.Integer(0), sp.Integer(1), sp.Integer(-1))
_DOMAIN_CANDIDATES: dict[str, tuple[sp.Rational, ...]] = {
    "sine": _CIRCLE, "cosine": _CIRCLE,
    "c": tuple(sp.Rational(p, q) for p, q in ((1, 2), (1, 3), (2, 3), (-1, 2), (1, 4))),
}


def _inside(values: Mapping[sp.Symbol, sp.Rational]) -> bool:
    """Whether a point lies in the physical domain of its named symbols."""
    named = {x.name: v for x, v in values.items()}
    if "sine" in named and "cosine" in named and named["sine"] ** 2 + named["cosine"] ** 2 != 1:
        return False
    if any(abs(named[n]) > 1 for n in ("sine", "cosine") if n in named):
        return False
    return "c" not in named or named["c"] ** 2 < 1


def _draw(symbol: sp.Symbol, rng: random.Random, turn: sp.Rational) -> sp.Rational:
    """A random small rational for ``symbol``, inside its physical domain (``turn`` parametrises the circle)."""
    if symbol.name == "sine":
        return 2 * turn / (1 + turn**2)
    if symbol.name == "cosine":
        return (1 - turn**2) / (1 + turn**2)
    if symbol.name == "c":
        return sp.Rational(rng.randint(-6, 6), 7)
    return sp.Rational(rng.randint(1 if symbol.is_positive else -9, 9) or 1, rng.randint(1, 7))


def rational_witness(expr: sp.Expr, symbols: Sequence[sp.Symbol], tries: int = 400) -> dict[sp.Symbol, sp.Rational] | None:
    """An exact rational point where the non-zero rational function ``expr`` is non-zero.

    Small points are tried first (readable witnesses), then points drawn from
    a fixed-seed generator over rationals p/q with |p| <= 9, q <= 7 (positive
    for positive symbols): a non-zero polynomial vanishes on a thin set, so a
    handful of such points finds a non-root (Schwartz–Zippel).  Points inside
    the physical domain of the named symbols (``sine``, ``cosine`` on the unit
    circle, a wave speed ``c`` with c^2 < 1) are tried first.  The search is
    deterministic; ``None`` means none of the ``tries`` points worked.

    >>> import sympy as sp
    >>> x, y = sp.symbols("x y")
    >>> rational_witness(x - 1, [x])
    {x: 2}
    >>> rational_witness((x - 1) * (y - 1) * (x + y - 3), [x, y]) is not None
    True
    >>> sine, cosine = sp.symbols("sine cosine")
    >>> rational_witness(sine * cosine - 1, [cosine, sine])
    {cosine: 3/5, sine: 4/5}
    """
    nonzero = _nonzero_at(expr, symbols)

    def works(point: Sequence[sp.Rational]) -> dict[sp.Symbol, sp.Rational] | None:
        values = dict(zip(symbols, point))
        return values if nonzero(values) else None

    def pool(x: sp.Symbol, physical: bool) -> list[sp.Rational]:
        if physical and x.name in _DOMAIN_CANDIDATES:
            return list(_DOMAIN_CANDIDATES[x.name])
        return [q for q in _CANDIDATES if q > 0] if x.is_positive else list(_CANDIDATES)

    for physical in (True, False):
        pools = [pool(x, physical) for x in symbols]
        points = itertools.islice(itertools.product(*pools), tries // 4)
        for point in points:
            if (not physical or _inside(dict(zip(symbols, point)))) and (found := works(point)) is not None:
                return found
        rng = random.Random(0)
        for _ in range((tries - tries // 4) // 2):
            turn = sp.Rational(rng.randint(-9, 9), rng.randint(1, 7))
            point = [_draw(x, rng, turn) if physical else _draw(sp.Dummy(positive=x.is_positive), rng, turn)
                     for x in symbols]
            if (found := works(point)) is not None:
                return found
    return None


def _nonzero_at(expr: sp.Expr, symbols: Sequence[sp.Symbol]) -> Callable[[Mapping[sp.Symbol, sp.Rational]], bool]:
    """A test of "numerator and denominator of ``expr`` are non-zero at this point of ``symbols``".

    The fraction in lowest terms on flint for a rational function of plain symbols, all among
    ``symbols`` (what ``together`` gives for a canonical form), else sympy's ``together``.
    """
    found = fraction(expression(expr))
    if found is None or not set(found[2]) <= set(symbols):
        numerator, denominator = sp.fraction(sp.together(expr))
        return lambda values: denominator.xreplace(values) != 0 and numerator.xreplace(values) != 0
    numerator, denominator = reduced(*found[:2])
    order = found[2]
    return lambda values: all(p(*(fmpq(values[x]) for x in order)) for p in (denominator, numerator))


def _random_point(symbols: Sequence[sp.Symbol], rng: random.Random, dps: int) -> dict[sp.Symbol, mpmath.mpf]:
    scale = 10**dps
    point = {}
    for symbol in symbols:
        if symbol.is_positive:
            value = mpmath.mpf(rng.randrange(scale // 10, 2 * scale)) / scale
        else:
            value = mpmath.mpf(rng.randrange(-2 * scale, 2 * scale)) / scale
        point[symbol] = value
    return point


def numeric_witness(
    residuals: Sequence[sp.Expr],
    expect_zero: bool,
    *,
    dps: int = 50,
    points: int = 3,
    seed: str = "",
    sample: Mapping[sp.Symbol, Any] | None = None,
) -> Numeric:
    """Evaluate ``residuals`` with mpmath at ``points`` random points with ``dps`` digits.

    Zero is declared below ``10**(-dps/2)`` times the size of the terms.  The
    random points are seeded from ``seed``, so reruns give identical output.
    ``sample`` fixes some symbols (e.g. the parameters) instead of drawing them.
    A value that is not finite (an infinity, NaN, a division by zero) at a point supports no verdict:
    ``agrees`` is then False and ``max_abs`` says "not finite".

    >>> x = sp.Symbol("x")
    >>> numeric_witness([sp.log(x**2 - x**2 + x - x, evaluate=False)], True).max_abs
    'not finite'
    """
    return _measure(residuals, expect_zero, dps, points, seed, sample)[0]


NOT_FINITE = "not finite"


def _measure(residuals: Sequence[sp.Expr], expect_zero: bool, dps: int, points: int, seed: str,
             sample: Mapping[sp.Symbol, Any] | None) -> tuple[Numeric, dict[str, str]]:
    """:func:`numeric_witness`, and the random point with the largest relative residual (``{}`` when a
    value is not finite: then ``max_abs`` is :data:`NOT_FINITE` and nothing agrees)."""
    rng = random.Random(zlib.crc32(seed.encode()))
    fixed = dict(sample or {})
    worst = mpmath.mpf(0)
    worst_point: dict[sp.Symbol, Any] = {}
    residuals = expressions(residuals)
    terms = [list(r.args) if isinstance(r, sp.Add) else [r] for r in residuals]
    with mpmath.workdps(dps + 10):
        # Every top-level term is evaluated: the residual is their sum and the sum of their
        # absolute values is the scale of the cancellation.
        symbols, evaluate = mpmath_evaluator(terms)
        drawn = [x for x in symbols if x not in fixed]
        tolerance = mpmath.mpf(10) ** (-(dps // 2))
        relative_worst = mpmath.mpf(-1)
        for _ in range(points):
            point = _random_point(drawn, rng, dps)
            point.update({x: mpmath.mpmathify(sp.Rational(v)) if isinstance(v, (int, sp.Rational)) else v
                          for x, v in fixed.items()})
            try:
                rows = [[mpmath.mpmathify(v) for v in row] for row in evaluate([point[x] for x in symbols])]
            except (ZeroDivisionError, OverflowError, ValueError):
                rows = [[mpmath.nan]]
            for values in rows:
                if not all(mpmath.isfinite(v) for v in values):
                    return Numeric(dps=dps, points=points, max_abs=NOT_FINITE, agrees=False), {}
                value = abs(mpmath.fsum(values))
                magnitude = max(mpmath.fsum(abs(v) for v in values), mpmath.mpf(1))
                worst = max(worst, value)
                if value / magnitude > relative_worst:
                    relative_worst = value / magnitude
                    worst_point = point
        small = relative_worst < tolerance
        text = mpmath.nstr(worst, 3)
        said = {x.name: mpmath.nstr(worst_point[x], 25) for x in symbols} if worst_point else {}
    return Numeric(dps=dps, points=points, max_abs=text, agrees=small if expect_zero else not small), said


_MPMATH_FUNCTIONS = {
    sp.sin: mpmath.sin, sp.cos: mpmath.cos, sp.tan: mpmath.tan, sp.exp: mpmath.exp, sp.log: mpmath.log,
    sp.sinh: mpmath.sinh, sp.cosh: mpmath.cosh, sp.tanh: mpmath.tanh, sp.sech: mpmath.sech,
    sp.csch: mpmath.csch, sp.asinh: mpmath.asinh, sp.acosh: mpmath.acosh, sp.atan: mpmath.atan,
    sp.Abs: abs,
}
_MPMATH_CONSTANTS = {sp.pi: lambda: mpmath.pi, sp.E: lambda: mpmath.e, sp.I: lambda: mpmath.mpc(0, 1)}


_SYMBOL, _CONSTANT, _ADD, _MUL, _POWER, _FUNCTION = range(6)


def _compile(terms: list[list[sp.Expr]]) -> tuple[list[tuple], list[list[int]]] | None:
    """The expression trees as one straight-line program over their distinct subtrees (shared ones
    once): ``(operation, operand)`` steps in evaluation order and, for each term, the step holding
    its value.  ``None`` when a node has no direct mpmath evaluation.  Rationals and constants are
    evaluated here, at the current precision."""
    index: dict[sp.Basic, int] = {}
    program: list[tuple] = []

    def visit(node: sp.Basic) -> int:
        hit = index.get(node)
        if hit is not None:
            return hit
        if node.is_Symbol:
            step = (_SYMBOL, node)
        elif node.is_Rational:
            step = (_CONSTANT, mpmath.mpf(node.p) / node.q)
        elif node.is_Add or node.is_Mul:
            step = (_ADD if node.is_Add else _MUL, [visit(arg) for arg in node.args])
        elif node.is_Pow:
            base, exponent = node.args
            step = (_POWER, (visit(base), int(exponent) if exponent.is_Integer else visit(exponent), exponent.is_Integer))
        elif node in _MPMATH_CONSTANTS:
            step = (_CONSTANT, _MPMATH_CONSTANTS[node]())
        elif type(node) in _MPMATH_FUNCTIONS:
            step = (_FUNCTION, (_MPMATH_FUNCTIONS[type(node)], [visit(arg) for arg in node.args]))
        else:
            raise TypeError(type(node).__name__)
        program.append(step)
        index[node] = len(program) - 1
        return index[node]

    try:
        return program, [[visit(term) for term in row] for row in terms]
    except TypeError:
        return None


def _run(program: list[tuple], env: Mapping[sp.Symbol, Any]) -> list[Any]:
    """The value of every step of a :func:`_compile` program at the symbol values ``env``."""
    values: list[Any] = []
    for operation, operand in program:
        if operation == _SYMBOL:
            values.append(env[operand])
        elif operation == _CONSTANT:
            values.append(operand)
        elif operation == _ADD:
            values.append(mpmath.fsum([values[i] for i in operand]))
        elif operation == _MUL:  # mpmath.fprod's product (from one, at the working precision), inline
            product = mpmath.mp.one
            for i in operand:
                product = product * values[i]
            values.append(product)
        elif operation == _POWER:
            base, exponent, integer = operand
            values.append(values[base] ** (exponent if integer else values[exponent]))
        else:
            function, arguments = operand
            values.append(function(*(values[i] for i in arguments)))
    return values


def mpmath_evaluator(terms: list[list[sp.Expr]], symbols: Sequence[sp.Symbol] | None = None
                     ) -> tuple[list[sp.Symbol], Callable[[Sequence[Any]], list[list[Any]]]]:
    """The symbols and a function of their values returning the nested list of evaluated ``terms``.

    ``symbols`` are the arguments in order; without them, the free symbols of the terms by name (as
    :func:`_free` orders them), read off the compiled program.  Runs the expression trees as a
    straight-line program (:func:`_compile`; much cheaper than compiling with lambdify for one-off
    evaluations); falls back to ``lambdify(modules="mpmath")`` for functions it does not know.

    >>> x, y = sp.symbols("x y")
    >>> names, evaluate = mpmath_evaluator([[x * y, 2 * x], [y]])
    >>> tuple(names), tuple(float(v) for v in evaluate([3, 5])[0])
    ((x, y), (15.0, 6.0))
    """
    compiled = _compile(terms)
    if compiled is not None:
        program, rows = compiled
        if symbols is None:
            symbols = sorted({operand for operation, operand in program if operation == _SYMBOL}, key=lambda x: x.name)
            if len({x.name for x in symbols}) != len(symbols):  # two symbols of one name: _free's order
                symbols = _free(t for row in terms for t in row)
        names = list(symbols)

        def direct(values: Sequence[Any]) -> list[list[Any]]:
            steps = _run(program, dict(zip(names, values)))
            return [[steps[i] for i in row] for row in rows]
        return names, direct
    names = _free(t for row in terms for t in row) if symbols is None else list(symbols)
    function = sp.lambdify(names, terms, modules="mpmath", docstring_limit=0)
    return names, lambda values: function(*values)


def _vanishes(residual: sp.Expr) -> bool:
    """The exact zero test: the numerator over a common denominator, in flint for rational functions of
    plain symbols (:func:`kovrod.core.poly.is_zero`), else in sympy (:func:`kovrod.core.system.numerator`)."""
    verdict = is_zero(residual)
    return numerator(residual) == 0 if verdict is None else verdict


# A non-zero residual of more terms than this is described by its size, not printed.
_SHOWN_TERMS = 200


def _render(symbols: Mapping[sp.Symbol, sp.Expr]) -> dict[str, str]:
    return {str(k): str(v) for k, v in sorted(symbols.items(), key=lambda kv: kv[0].name)}


def identity_check(
    kind: str,
    subjects: Sequence[str],
    claim: str,
    residuals: Sequence[sp.Expr],
    *,
    dps: int = 50,
    points: int = 3,
    sample: Mapping[sp.Symbol, Any] | None = None,
    role: Role = "claim",
) -> Check:
    """Decide that every residual vanishes identically; attach witnesses.

    ``residuals`` may contain the state variables and symbolic parameters; a
    claim is proved only if it holds identically in all of them.  Text is parsed
    safely over the names of :mod:`kovrod.core.symbols` (:func:`kovrod.core.parse.adopt_residual`).  ``role``
    marks a negative control or a comparison with the paper's print.
    """
    if isinstance(residuals, (str, sp.Basic)):
        raise InputError("residuals must be a list of expressions, e.g. [x**2 - x]")
    residuals = [adopt_residual(r) for r in residuals]
    return replace(derived_identity_check(kind, subjects, claim, residuals, dps, points, sample), role=role)


def _undefined(functions: Sequence[sp.Expr], dps: int, points: int, seed: str) -> str:
    """Why the claim about ``functions`` means nothing at the sample points ("" when it does): one of
    their :func:`~kovrod.core.parse.singular_arguments` that is not a rational function (those are decided
    exactly by :func:`~kovrod.core.parse.defined`) vanishes numerically at every point, e.g.
    ``log(sin(k1)**2 + cos(k1)**2 - 1)``, which sympy takes for a function."""
    for function in functions:
        for argument in singular_arguments(function):
            if is_zero(argument) is None and _measure([argument], True, dps, points, seed, None)[0].agrees:
                shown = str(argument) if len(str(argument)) <= 200 else "one of its denominators"
                return (f"not decided: {shown} vanishes numerically at every sample point, so the function is "
                        "not defined there (a division by zero or a log(0) that sympy does not see)")
    return ""


def derived_identity_check(kind: str, subjects: Sequence[str], claim: str, residuals: Sequence[sp.Expr], dps: int = 50,
                           points: int = 3, sample: Mapping[sp.Symbol, Any] | None = None,
                           functions: Sequence[sp.Expr] = ()) -> Check:
    """:func:`identity_check` of residuals kovrod derived itself from adopted expressions (not adopted again,
    and not held to the parser's bounds: kovrod's own residuals are larger than any input).

    ``functions`` are the adopted functions the claim is about: where one is not defined at the sample
    points (:func:`_undefined`) nothing is proved or refuted.

    >>> x = sp.Symbol("x")
    >>> derived_identity_check("identity", ["x"], "(x + 1)**2 = x**2 + 2*x + 1", [(x + 1)**2 - x**2 - 2*x - 1]).status
    'proved'
    """
    seed = f"{kind}|{'|'.join(subjects)}|{claim}"
    if why := _undefined(functions, dps, points, seed):
        return Check(kind, tuple(subjects), claim, "undecided", "numeric", why)
    nonzero = [r for r in residuals if not _vanishes(r)]
    if not nonzero:
        numeric = numeric_witness(residuals, True, dps=dps, points=points, seed=seed, sample=sample)
        return Check(kind, tuple(subjects), claim, "proved", "symbolic",
                     "every residual is zero in canonical rational form", numeric=numeric)
    first = canonical_form(nonzero[0])
    if all(fraction(f) is not None or f.is_rational_function(*_free([f])) for f in nonzero):
        witness = rational_witness(first, _free([first]))
        numeric = numeric_witness(residuals, False, dps=dps, points=points, seed=seed, sample=sample)
        # printing thousands of terms costs more than the check
        top, bottom = sp.fraction(first)
        count = len(sp.Add.make_args(top)) + (len(sp.Add.make_args(bottom)) if bottom != 1 else 0)
        text = str(first) if count <= _SHOWN_TERMS else ""
        shown = (f"of {count} terms" if not text else str(factor(first)) if len(text) < 400 else text[:400] + " ...")
        if witness is None:
            return Check(kind, tuple(subjects), claim, "undecided", "symbolic",
                         f"non-zero residual {shown}, but no rational witness point was found", numeric=numeric)
        value = first.xreplace(witness)
        said = f"it equals {value} at the witness" if witness else "a non-zero constant, so every point is a witness"
        return Check(kind, tuple(subjects), claim, "refuted", "symbolic",
                     f"non-zero residual {shown}; {said}",
                     witness=_render(witness), numeric=numeric)
    numeric, point = _measure(residuals, True, dps, points, seed, sample)
    if numeric.max_abs == NOT_FINITE:
        return Check(kind, tuple(subjects), claim, "undecided", "numeric",
                     "not a rational identity, and a residual is not finite at a sample point: no verdict",
                     numeric=numeric)
    if numeric.agrees:
        return Check(kind, tuple(subjects), claim, "undecided", "numeric",
                     f"not a rational identity; residuals vanish numerically (max {numeric.max_abs})",
                     numeric=numeric)
    # Not a rational identity, and a residual far above the evaluation error at a concrete point:
    # that point (given to 25 digits, evaluated with dps + 10 digits) is the witness.
    return Check(kind, tuple(subjects), claim, "refuted", "numeric",
                 f"residual of size {numeric.max_abs} at the witness point ({numeric.dps} + 10 digits)",
                 witness=point, numeric=Numeric(numeric.dps, numeric.points, numeric.max_abs, True))


def outcome(check: Check) -> str:
    """What a verdict means, given the check's role: one of :data:`OUTCOMES`.

    >>> outcome(Check("demo", ["x"], "x = 0", "refuted", "symbolic", "x is 1", role="negative control"))
    'negative control refuted as designed'
    >>> outcome(Check("exponents", ["balance 1"], "integer exponents", "refuted", "symbolic", "1/2", role="finding"))
    'test finding'
    """
    if check.status == "undecided":
        return "undecided"
    if check.role == "negative control":
        return "negative control refuted as designed" if check.status == "refuted" else "negative control not refuted"
    if check.status == "proved":
        return "proved"
    return {"paper comparison": "paper claim that differs", "finding": "test finding"}.get(check.role, "refuted claim")


# The closing summary's categories, in the order they are said (the first four always, the others when they occur).
OUTCOMES = ("proved", "paper claim that differs", "negative control refuted as designed", "undecided",
            "test finding", "refuted claim", "negative control not refuted")


def summary(checks: Iterable[Check]) -> dict[str, int]:
    """Count checks by status, e.g. ``{'proved': 12, 'refuted': 1, 'undecided': 0}``."""
    counts = {status: 0 for status in STATUSES}
    for check in checks:
        counts[check.status] += 1
    return counts


__all__ = ["OUTCOMES", "ROLES", "Check", "Numeric", "Role", "Status", "derived_identity_check", "identity_check", "mpmath_evaluator", "outcome", "numeric_witness", "rational_witness", "summary"]
