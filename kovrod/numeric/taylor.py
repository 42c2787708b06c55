"""Taylor-series integration of polynomial vector fields by Cauchy products.

A polynomial field ``x' = c + L x + W u`` is written with *product nodes*
``u_k = v_i * v_j`` (operands are state variables or earlier nodes, so any
degree is a chain of products; the Kirchhoff fields are quadratic).  The Taylor
coefficients of ``x(s0 + t) = sum_m x[m] t^m`` then follow order by order:

    x[m+1] = (c [m = 0] + L x[m] + W u[m]) / (m + 1),   u_k[m] = sum_r v_i[r] v_j[m - r].

The recurrence runs on numpy float64 arrays of shape ``(terms, batch)`` (many trajectories, or
per-trajectory parameters, at once: :func:`taylor_coefficients`) and, for arbitrary precision, on
fixed-point numbers: Python integers ``v * 2**bits`` in plain lists, one series per term, a product
shifted back once after each Cauchy sum (:func:`fixed_coefficients`), which is far cheaper than
``mpf`` arithmetic (and than numpy object arrays, whose einsum costs about 0.6 us a product).
The order follows from the tolerance and the step from
the last two coefficients (Jorba & Zou 2005): ``p = ceil(-ln(tol)/2) + 1``,
``h = rho exp(-0.7/(p-1)) / e^2`` with ``rho = min_m (max(1, |x|) / |x[m]|)^(1/m)`` over
``m = p-1, p``; the local error estimate is ``max(|x[p-1]| h^(p-1), |x[p]| h^p)``.

>>> import sympy as sp
>>> from kovrod.core.system import System
>>> x, y = sp.symbols("x y")
>>> compile_system(System((x, y), (-y, x * y + 1))).nodes
((0, 1),)
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from operator import itemgetter, mul
from functools import cache
from typing import Any

import mpmath
import numpy as np
import sympy as sp
from mpmath.libmp import from_man_exp, to_fixed

from kovrod.core.parse import expression
from kovrod.core.errors import InputError, InternalError, NumericalError
from kovrod.numeric.solution import Solution
from kovrod.core.system import System

try:  # einsum's C entry point: np.einsum adds about 1 us of Python dispatch a call, 7% of a 4096-trajectory run
    from numpy._core.multiarray import c_einsum as _einsum  # numpy >= 2
except ImportError:  # pragma: no cover - numpy 1.x, or a numpy that moved it
    try:
        from numpy.core.multiarray import c_einsum as _einsum
    except ImportError:
        _einsum = np.einsum


@dataclass(frozen=True)
class Program:
    """The polynomial structure of a System: ``x' = constant + linear x + weights u``.

    ``nodes[k] = (i, j)`` means ``u_k = v_i v_j`` where ``v`` is the state followed by
    the nodes; ``stages`` groups node indices so that each group only uses earlier
    groups.  Coefficients are sympy expressions in ``parameters``.
    """

    n: int
    parameters: tuple[sp.Symbol, ...]
    constant: tuple[sp.Expr, ...]
    linear: tuple[tuple[sp.Expr, ...], ...]
    nodes: tuple[tuple[int, int], ...]
    stages: tuple[tuple[int, ...], ...]
    weights: tuple[tuple[sp.Expr, ...], ...]

    @property
    def terms(self) -> int:
        """Length of the extended vector: state variables and product nodes."""
        return self.n + len(self.nodes)


@cache
def compile_system(system: System) -> Program:
    """Precompile the polynomial structure of ``system`` (cached, keyed by the system).

    Raises ``ValueError`` when a right-hand side is not a polynomial in the state.
    """
    variables = system.variables
    n = len(variables)
    nodes: dict[tuple[int, ...], int] = {}  # sorted factor tuple -> position in the extended vector
    pairs: list[tuple[int, int]] = []
    depth: list[int] = []

    def node(factors: tuple[int, ...]) -> int:
        if len(factors) == 1:
            return factors[0]
        if factors not in nodes:
            left, right = node(factors[:-1]), factors[-1]
            pairs.append((left, right))
            depth.append(1 + (depth[left - n] if left >= n else 0))
            nodes[factors] = n + len(pairs) - 1
        return nodes[factors]

    constant: list[sp.Expr] = [sp.Integer(0)] * n
    linear = [[sp.Integer(0)] * n for _ in range(n)]
    weighted: list[dict[int, sp.Expr]] = [{} for _ in range(n)]
    for row, rhs in enumerate(system.rhs):
        try:
            poly = sp.Poly(sp.expand(rhs), *variables)
        except sp.PolynomialError:
            poly = None
        if poly is None or any(sp.Poly(coef, *variables).total_degree() > 0
                               for coef in poly.coeffs() if coef.free_symbols & set(variables)):
            raise InputError(f"the Taylor method needs polynomial right-hand sides; {variables[row]}' = {rhs} "
                             "is not one (use method='dop853')")
        for powers, coef in poly.terms():
            factors = tuple(i for i, power in enumerate(powers) for _ in range(power))
            if not factors:
                constant[row] += coef
            elif len(factors) == 1:
                linear[row][factors[0]] += coef
            else:
                position = node(factors)
                weighted[row][position] = weighted[row].get(position, 0) + coef
    count = len(pairs)
    weights = tuple(tuple(weighted[row].get(n + k, sp.Integer(0)) for k in range(count)) for row in range(n))
    stages = tuple(tuple(k for k in range(count) if depth[k] == d) for d in sorted(set(depth)))
    return Program(n, tuple(system.parameters), tuple(constant), tuple(map(tuple, linear)),
                   tuple(pairs), stages, weights)


@dataclass(frozen=True)
class Numbers:
    """The coefficients of a :class:`Program` as arrays of one number type.

    ``constant`` has shape ``(n, 1)`` (or ``(n, batch)``); ``matrix = [linear | weights]``
    acts on the extended vector, shape ``(n, terms)`` (or ``(batch, n, terms)`` for
    per-trajectory parameters); ``gathers`` lists per stage the node rows and their operands.
    """

    constant: np.ndarray
    matrix: np.ndarray
    gathers: tuple[tuple[Any, np.ndarray], ...]
    n: int

    def take(self, rows: np.ndarray) -> "Numbers":
        """The coefficients of a subset of the batch (a no-op for shared parameters)."""
        if self.matrix.ndim == 2:
            return self
        return Numbers(self.constant[:, rows], self.matrix[rows], self.gathers, self.n)


def _gathers(program: Program) -> tuple[tuple[Any, np.ndarray], ...]:
    """Per stage: the rows of its nodes (a slice when contiguous) and its operands, left ones first."""
    n, out = program.n, []
    for stage in program.stages:
        rows = [n + k for k in stage]
        contiguous = rows == list(range(rows[0], rows[-1] + 1))
        operands = [program.nodes[k][0] for k in stage] + [program.nodes[k][1] for k in stage]
        out.append((slice(rows[0], rows[-1] + 1) if contiguous else np.array(rows), np.array(operands)))
    return tuple(out)


def _rows(program: Program) -> list[sp.Expr]:
    return [e for linear, weights in zip(program.linear, program.weights) for e in linear + weights]


def float_numbers(program: Program, params: np.ndarray | None = None) -> Numbers:
    """Float64 coefficients; ``params`` of shape ``(batch, len(program.parameters))`` per trajectory."""
    n, terms = program.n, program.terms
    if params is None:
        if program.parameters:
            raise InternalError("internal: parameters without values")
        constant = np.array([float(e) for e in program.constant]).reshape(n, 1)
        matrix = np.array([float(e) for e in _rows(program)]).reshape(n, terms)
        return Numbers(constant, matrix, _gathers(program), n)
    batch = params.shape[0]
    values = sp.lambdify(program.parameters, list(program.constant) + _rows(program), modules="numpy")(*params.T)
    flat = np.stack([np.broadcast_to(np.asarray(v, dtype=float), (batch,)) for v in values], axis=-1)
    return Numbers(flat[:, :n].T.copy(), flat[:, n:].reshape(batch, n, terms), _gathers(program), n)


def mp_number(value: sp.Expr) -> mpmath.mpf:
    """An exact sympy number as an ``mpf`` at the current working precision."""
    value = expression(value)
    if value.is_Rational:
        return mpmath.mpf(int(value.p)) / int(value.q)
    return mpmath.mpf(sp.N(value, mpmath.mp.dps + 10))


@dataclass(frozen=True)
class FixedNumbers:
    """The coefficients of a :class:`Program` in fixed point (integers ``round(coef * 2**bits)``), sparse.

    ``rows[i]`` lists the ``(term, coefficient)`` pairs of ``x_i'`` that are not zero (terms index the
    extended vector: state, then product nodes); ``nodes`` are the program's products, each after its
    operands.
    """

    constant: tuple[int, ...]
    rows: tuple[tuple[tuple[int, int], ...], ...]
    nodes: tuple[tuple[int, int], ...]

    def scaled(self, factor: int, bits: int) -> "FixedNumbers":
        """Every coefficient times the fixed-point number ``factor`` (shifted back by ``bits``)."""
        return FixedNumbers(tuple((c * factor) >> bits for c in self.constant),
                            tuple(tuple((j, (c * factor) >> bits) for j, c in row) for row in self.rows), self.nodes)


def fixed_numbers(program: Program, bits: int) -> FixedNumbers:
    """Fixed-point coefficients ``floor(coef * 2**bits)`` of ``program`` (parameters fixed).

    >>> x, y = sp.symbols("x y")
    >>> fixed_numbers(compile_system(System((x, y), (-y, x * y + 1))), 4).rows
    (((1, -16),), ((2, 16),))
    """
    rows = [[(j, fixed_point(c, bits)) for j, c in enumerate(linear + weights)]
            for linear, weights in zip(program.linear, program.weights)]
    return FixedNumbers(tuple(fixed_point(c, bits) for c in program.constant),
                        tuple(tuple((j, c) for j, c in row if c) for row in rows), program.nodes)


def fixed_coefficients(numbers: FixedNumbers, state: Sequence[int], order: int, bits: int,
                       tick: Callable[[], None] | None = None) -> list[list[int]]:
    """Taylor series in fixed point, one list per term (state, then nodes) of its coefficients ``m = 0..order``
    at the state (integers ``v * 2**bits``).

    The same recurrence as :func:`taylor_coefficients`, on Python integers in lists: a product of two
    numbers is shifted back once, after the sums (exact integer sums, so the order of summation does
    not matter), and the division by ``m`` is a floor division.  The product nodes stop at order
    ``order - 1`` (the last order's products enter no coefficient).  ``tick`` (if given) is called once per
    order: a budget check inside a long step.

    >>> x = sp.Symbol("x")  # x' = x^2, x(0) = 1: x = 1/(1 - t), x^2 = 1/(1 - t)^2 = sum (m + 1) t^m
    >>> tuple(map(tuple, fixed_coefficients(fixed_numbers(compile_system(System((x,), (x**2,))), 8), [256], 3, 8)))
    ((256, 256, 256, 256), (256, 512, 768))
    """
    n = len(numbers.rows)
    series = [[v] for v in state] + [[] for _ in numbers.nodes]
    states = series[:n]
    products = [(series[n + k], series[i], series[j]) for k, (i, j) in enumerate(numbers.nodes)]
    # x_i[m] from the entries m - 1 of the terms it reads
    rows = [(states[i], numbers.constant[i], tuple(c for _, c in row), [series[j] for j, _ in row])
            for i, row in enumerate(numbers.rows)]
    for m in range(order + 1):
        if tick is not None:
            tick()
        if m:
            previous = itemgetter(m - 1)
            for target, constant, coefficients, terms in rows:
                rate = sum(map(mul, coefficients, map(previous, terms))) >> bits
                target.append((rate + constant if m == 1 else rate) // m)
        if m == order:
            break
        for target, left, right in products:  # each node after its operands: both hold orders 0..m
            target.append(sum(map(mul, left, reversed(right))) >> bits)
    return series


def fixed_point(value: sp.Expr, bits: int) -> int:
    """An exact sympy number as the integer ``floor(value * 2**bits)``.

    >>> fixed_point(sp.Rational(-1, 3), 4)
    -6
    """
    value = expression(value)
    if value.is_Rational:
        return (int(value.p) << bits) // int(value.q)
    with mpmath.workprec(bits + 32):
        return to_fixed(mp_number(value)._mpf_, bits)


def _apply(matrix: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    if matrix.ndim == 2:
        return matrix @ vectors
    return np.einsum("bij,jb->ib", matrix, vectors)


def _buffer(workspace: dict[str, np.ndarray] | None, name: str, shape: tuple[int, ...], dtype: Any) -> np.ndarray:
    """An array of ``shape`` (last axis: the batch), reused from ``workspace`` while the batch fits."""
    if workspace is None:
        return np.empty(shape, dtype=dtype)
    held = workspace.get(name)
    if held is None or held.shape[:-1] != shape[:-1] or held.shape[-1] < shape[-1] or held.dtype != np.dtype(dtype):
        held = workspace[name] = np.empty(shape, dtype=dtype)
    return held[..., : shape[-1]]


# From this many trajectories on, the Cauchy sums on views (one call per node or pair of nodes) beat
# gathering the operands of a level and summing them in one call (numpy's per-call cost no longer
# dominates).  Measured, CPU time over [0, 10], with pairs and einsum's C entry point: the rod (8 nodes)
# at 128 / 512 / 1024 trajectories 16 / 30 / 46 ms on views against 19 / 41 / 74 gathered; its
# variational equations (27 nodes, parameters per trajectory) at 128 / 384 / 512: 85 / 178 / 243 on
# views against 72 / 217 / 253 gathered.
VIEW_BATCH = 512


def taylor_coefficients(numbers: Numbers, state: np.ndarray, order: int,
                        workspace: dict[str, np.ndarray] | None = None) -> np.ndarray:
    """Taylor coefficients ``C[m, term, trajectory]`` for ``m = 0..order`` at ``state`` of shape ``(n, batch)``.

    Float64 (:func:`fixed_coefficients` is the same recurrence in fixed point).  With a ``workspace``
    dict the arrays are reused between calls (the result is then a view that the next call
    overwrites).  The product nodes at the last order, ``C[order, n:]``, enter no coefficient and
    are not computed (NaN): the largest Cauchy sums of all, an eighth of the work at order 15, saved.

    >>> import sympy as sp
    >>> from kovrod.core.system import System
    >>> x = sp.Symbol("x")
    >>> numbers = float_numbers(compile_system(System((x,), (x**2,))))
    >>> taylor_coefficients(numbers, np.array([[1.0]]), 4)[:, 0, 0]  # 1/(1-t) = 1 + t + t^2 + ...
    array([1., 1., 1., 1., 1.])
    """
    n = numbers.n
    terms = numbers.matrix.shape[-1]
    batch = state.shape[1]
    coefficients = _buffer(workspace, "coefficients", (order + 1, terms, batch), float)
    coefficients[0, :n] = state
    coefficients[order, n:] = math.nan
    if batch >= VIEW_BATCH:
        return _float_coefficients(numbers, coefficients, order, workspace)
    # The operands of each level, gathered once per order: the Cauchy sums then read plain views.
    operands = [_buffer(workspace, f"operands{i}", (order + 1, len(both), batch), float)
                for i, (_, both) in enumerate(numbers.gathers)]
    for m in range(order + 1):
        if m:
            rate = _apply(numbers.matrix, coefficients[m - 1])
            if m == 1:
                rate = rate + numbers.constant
            coefficients[m, :n] = rate / m
        if m == order:
            break
        for (rows, both), gathered in zip(numbers.gathers, operands):
            gathered[m] = coefficients[m, both]
            half = len(both) // 2
            coefficients[m, rows] = np.einsum("rkb,rkb->kb", gathered[: m + 1, :half], gathered[m::-1, half:])
    return coefficients


def _float_coefficients(numbers: Numbers, coefficients: np.ndarray, order: int,
                        workspace: dict[str, Any] | None) -> np.ndarray:
    """The float64 recurrence, one Cauchy sum per product node, or per pair of nodes sharing an operand
    (:func:`_paired`), read straight from ``coefficients``.

    The operands ``C[:m+1, i]`` and ``C[m::-1, j]`` are views, so no operand is gathered or copied,
    and each sum is written in place.  With shared coefficients the division by ``m`` is folded into
    the matrix (``(M/m) x`` instead of ``(M x)/m``: the same value up to one rounding), and the product
    reads only the span of columns that are not all zero.  The views and the scaled matrices are made
    once per buffer and kept in ``workspace`` (the buffer is reused from step to step while the batch
    keeps its size).
    """
    key = (coefficients.__array_interface__["data"][0], coefficients.shape, coefficients.strides, numbers.gathers,
           id(numbers.matrix))
    held = None if workspace is None else workspace.get("plan")
    if held is None or held[0] != key:
        held = (key, _float_plan(numbers, coefficients, order), numbers.matrix)  # the matrix kept: its id stays
        if workspace is not None:
            workspace["plan"] = held
    matrix, constant = numbers.matrix, numbers.constant
    for m, (scaled, previous, state, sums) in enumerate(held[1]):
        if scaled is not None:  # x[m] = (M / m) x[m - 1] (+ c at m = 1), straight into place
            np.matmul(scaled, previous, out=state)
            if m == 1:
                state += constant
        elif m:
            rate = _apply(matrix, previous)
            if m == 1:
                rate += constant
            np.divide(rate, m, out=state)
        for subscripts, left, right, out in sums:
            _einsum(subscripts, left, right, out=out)
    return coefficients


def _float_plan(numbers: Numbers, coefficients: np.ndarray, order: int) -> list[tuple[Any, Any, Any, list]]:
    """Per order ``m``: the matrix ``M / m`` on its columns that are not all zero (shared coefficients;
    else ``None``), the views ``C[m-1]`` (those columns), ``C[m, :n]`` and the Cauchy sums (stage by
    stage, so every operand is computed before it is used, and none at the last order): per node, or
    per pair of nodes of a stage that share an operand, the subscripts, the operands ``C[:m+1, s]`` and
    ``C[m::-1, j]`` (both of a pair's other operands in one strided view) and the output ``C[m, rows]``."""
    n, matrix = numbers.n, numbers.matrix
    sums: list[tuple[str, int, slice | int, slice | int]] = []
    for where, both in numbers.gathers:
        targets = range(where.start, where.stop) if isinstance(where, slice) else where
        half = len(both) // 2
        sums += _paired(tuple(zip(map(int, targets), map(int, both[:half]), map(int, both[half:]))))
    shared = matrix.ndim == 2
    used = np.flatnonzero(matrix.any(axis=0)) if shared else np.arange(matrix.shape[-1])
    columns = slice(int(used[0]), int(used[-1]) + 1) if used.size else slice(0, 0)
    return [(matrix[:, columns] / m if m and shared else None, coefficients[m - 1, columns if shared else slice(None)]
             if m else None, coefficients[m, :n],
             [(subscripts, coefficients[: m + 1, s], coefficients[m::-1, others], coefficients[m, rows])
              for subscripts, s, others, rows in sums] if m < order else [])
            for m in range(order + 1)]


@cache
def _paired(nodes: tuple[tuple[int, int, int], ...]) -> tuple[tuple[str, int, slice | int, slice | int], ...]:
    """The Cauchy sums of one stage's nodes ``(row, i, j)``: nodes that share an operand ``s`` paired
    into one sum ``sum_r C[r, s] C[m-r, (p, q)]`` (two rows are always a strided slice), the rest one
    by one.  The node with the fewest partners is paired first, with its partner of fewest partners
    (the rod's eight products make four pairs).  A pair is one einsum call instead of two and reads
    ``C[:, s]`` once: 5-15% less time on 4096 trajectories."""
    def pair(first: int, second: int) -> slice:
        step = second - first
        return slice(first, second + step if second + step >= 0 else None, step)

    def partners(node: tuple[int, int, int], pool: list[tuple[int, int, int]]) -> list[tuple[int, int, int]]:
        return [other for other in pool if other is not node and {node[1], node[2]} & {other[1], other[2]}]

    out, left = [], list(nodes)
    while left:
        row, i, j = node = min(left, key=lambda candidate: len(partners(candidate, left)))
        left.remove(node)
        options = partners(node, left)
        if not options:
            out.append(("rb,rb->b", i, j, row))
            continue
        other = min(options, key=lambda candidate: len(partners(candidate, left)))
        left.remove(other)
        other_row, a, b = other
        s = i if i in (a, b) else j
        p, q = (j if s == i else i), (b if s == a else a)
        out.append(("rb,rkb->kb", s, pair(p, q), pair(row, other_row)))
    return tuple(out)


def horner(coefficients: np.ndarray, n: int, t: Any) -> np.ndarray:
    """The state ``sum_m C[m, :n] t^m`` (float64; ``t`` a scalar or one value per trajectory)."""
    total = coefficients[-1, :n].copy()
    for m in range(coefficients.shape[0] - 2, -1, -1):
        total *= t
        total += coefficients[m, :n]
    return total


def fixed_horner(series: Sequence[list[int]], t: int, bits: int) -> list[int]:
    """The sums ``sum_m s[m] t^m`` of the given series in fixed point (each product shifted back once).

    >>> fixed_horner([[16, 8, 4]], 8, 4)  # 1 + t/2 + t^2/4 at t = 1/2, with 4 bits
    [21]
    """
    out = []
    for values in series:
        total = values[-1]
        for value in values[-2::-1]:
            total = ((total * t) >> bits) + value
        out.append(total)
    return out


def order_for(tol: Any) -> int:
    """The Jorba-Zou order for a tolerance (float or ``mpf``): ``ceil(-ln(tol)/2) + 1``, at least 2.

    >>> order_for(1e-12), order_for(1e-30)
    (15, 36)
    """
    return max(2, int(mpmath.ceil(-mpmath.log(tol) / 2)) + 1)


_SAFETY = math.exp(-2.0)


def _float_steps(coefficients: np.ndarray, n: int, order: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Step sizes per trajectory and the norms of the last two coefficients (float64)."""
    scale = np.maximum(np.abs(coefficients[0, :n]).max(axis=0), 1.0)
    last = np.abs(coefficients[order - 1, :n]).max(axis=0)
    final = np.abs(coefficients[order, :n]).max(axis=0)
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):
        rho = np.minimum((scale / last) ** (1.0 / (order - 1)), (scale / final) ** (1.0 / order))
    return rho * _SAFETY * math.exp(-0.7 / (order - 1)), last, final


def _local_error(last: Any, final: Any, h: Any, order: int) -> Any:
    """The local-error estimate ``max(|x[p-1]| h^(p-1), |x[p]| h^p)``."""
    return np.maximum(last * h ** (order - 1), final * h**order)


class Budget:
    """Step and wall-time limits of one call; :meth:`charge` raises :class:`NumericalError`."""

    def __init__(self, max_steps: int, time_budget: float | None) -> None:
        self.max_steps, self.time_budget = max_steps, time_budget
        self.start = time.perf_counter()

    def charge(self, steps: int, reached: Any, s_end: Any) -> None:
        if steps > self.max_steps:
            raise NumericalError(f"exceeded max_steps={self.max_steps} {_where(reached, s_end)}; increase "
                                   "max_steps, loosen tol or shorten the interval", reached)
        self.clock(reached, s_end)

    def clock(self, reached: Any, s_end: Any) -> None:
        """Raise once the wall time exceeds ``time_budget`` (also called inside a long high-precision step)."""
        if self.time_budget is not None and time.perf_counter() - self.start > self.time_budget:
            raise NumericalError(f"exceeded time_budget={self.time_budget} s {_where(reached, s_end)}; increase "
                                   "time_budget, loosen tol or shorten the interval", reached)


def _where(reached: Any, s_end: Any) -> str:
    return f"at s = {mpmath.nstr(mpmath.mpf(reached), 8)} of {mpmath.nstr(mpmath.mpf(s_end), 8)}"


def _underflow(reached: Any, h: Any) -> NumericalError:
    return NumericalError(
        f"step size underflow (h = {mpmath.nstr(mpmath.mpf(h), 3)}) at s = {mpmath.nstr(mpmath.mpf(reached), 10)}: "
        "the solution is near a singularity (it blows up) or tol is too strict for the precision", reached)


def integrate_float(program: Program, x0: np.ndarray, s_eval: np.ndarray, tol: float,
                    params: np.ndarray | None, budget: Budget) -> Solution:
    """Integrate a batch ``x0`` of shape ``(batch, n)`` in float64; outputs at the sorted ``s_eval``.

    ``s_eval[0]`` must be 0 or beyond it in the direction of ``s_eval[-1]`` (the end point).
    Returns the :class:`~kovrod.numeric.solution.Solution` at every point of ``s_eval`` (without drift).
    """
    batch, n = x0.shape
    order = order_for(tol)
    numbers = float_numbers(program, params)
    s_end = float(s_eval[-1])
    sign = 1.0 if s_end >= 0 else -1.0
    tau_eval = sign * s_eval  # increasing
    out = np.empty((batch, len(s_eval), n))
    pointer = np.zeros(batch, dtype=int)
    state = x0.T.copy()  # (n, batch)
    tau = np.zeros(batch)
    error = np.zeros(batch)
    steps = np.zeros(batch, dtype=int)
    at_start = tau_eval <= 0.0
    out[:, at_start] = x0[:, None, :]
    pointer[:] = int(at_start.sum())
    active = np.flatnonzero(tau < sign * s_end)
    workspace: dict[str, np.ndarray] = {}
    while active.size:
        every = active.size == batch  # all trajectories still running: plain views instead of gathers
        coefficients = taylor_coefficients(numbers if every else numbers.take(active),
                                           state if every else state[:, active], order, workspace=workspace)
        h, last_norm, final_norm = _float_steps(coefficients, n, order)
        remaining = sign * s_end - tau[active]
        last = h >= remaining
        h = np.where(last, remaining, h)
        # Non-finite coefficients show in the norms of the last two orders or, failing that, in the new
        # state (the sum of all orders): both are cheap to test, unlike the whole array.
        _refuse_non_finite(~(np.isfinite(last_norm) & np.isfinite(final_norm)), active, sign * tau)
        tiny = h <= 8 * np.finfo(float).eps * np.maximum(np.abs(tau[active]), 1.0)
        if (tiny & ~last).any():
            where = active[np.flatnonzero(tiny & ~last)[0]]
            raise _underflow(float(sign * tau[where]), float(h[np.flatnonzero(tiny & ~last)[0]]))
        new_tau = np.where(last, sign * s_end, tau[active] + h)
        while True:
            pending = np.flatnonzero(pointer[active] < len(s_eval))
            if not pending.size:
                break
            due = pending[tau_eval[pointer[active[pending]]] <= new_tau[pending]]
            if not due.size:
                break
            rows = active[due]
            dt = sign * (tau_eval[pointer[rows]] - tau[rows])
            out[rows, pointer[rows]] = horner(coefficients[:, :n, due], n, dt).T
            pointer[rows] += 1
        moved = horner(coefficients, n, sign * h)
        _refuse_non_finite(~np.isfinite(moved).all(axis=0), active, sign * tau)
        if every:
            state[...] = moved
        else:
            state[:, active] = moved
        tau[active] = new_tau
        error[active] += _local_error(last_norm, final_norm, h, order)
        steps[active] += 1
        budget.charge(int(steps.max()), sign * float(tau[active].min()), s_end)
        active = active[~last]
    return Solution(s_eval, out, error, {}, steps, steps * order, "taylor", {"order": order})


def _refuse_non_finite(bad: np.ndarray, active: np.ndarray, s: np.ndarray) -> None:
    """Raise :class:`NumericalError` for the first trajectory flagged in ``bad`` (indexed like ``active``)."""
    if bad.any():
        where = active[np.flatnonzero(bad)[0]]
        raise NumericalError(f"the state of trajectory {where} became non-finite near s = {s[where]:.8g}: "
                               "the solution blows up", s[where])


_GROWTH = 1.5  # the largest step, relative to the scale of the time variable, taken without rescaling


def _log_norm(values: Sequence[int]) -> float:
    """``ln max |v|`` of fixed-point integers (``-inf`` when all vanish)."""
    largest = max(map(abs, values))
    return math.log(largest) if largest else -math.inf


def integrate_mp(program: Program, x0: Sequence[Any], s_eval: Sequence[Any], tol: Any,
                 budget: Budget) -> Solution:
    """Integrate one trajectory at the current mpmath precision; ``x0``, ``s_eval`` hold ``mpf``.

    The recurrence runs in fixed point (Python integers, ``2**-bits`` absolute resolution) on the
    rescaled arc length ``t = (s - s_k) / H``, with ``H`` the predicted step: the Taylor
    coefficients in ``t`` are then of the size of the state or smaller, and the
    ``order * log2(1.5)`` guard bits cover a step of up to ``1.5 H``.  Outputs are ``mpf``.
    """
    n = program.n
    order = order_for(tol)
    bits = mpmath.mp.prec + 24 + math.ceil(order * math.log2(_GROWTH))
    base = fixed_numbers(program, bits)
    unit = math.log(2) * bits
    prec = mpmath.mp.prec

    def fixed(value: Any) -> int:
        return to_fixed(mpmath.mpf(value)._mpf_, bits)

    def mpf(value: int) -> Any:
        return mpmath.mpf(from_man_exp(int(value), -bits, prec, "n"))

    s_end = s_eval[-1]
    sign = 1 if s_end >= 0 else -1
    state = [fixed(v) for v in x0]
    s = mpmath.mpf(0)
    out = [list(x0) for v in s_eval if sign * v <= 0]
    pointer = len(out)
    error = mpmath.mpf(0)
    steps = evaluations = 0
    scale_h = 1.0 / max(1.0, float(max(abs(v) for v in x0)))
    safety = _SAFETY * math.exp(-0.7 / (order - 1))
    while sign * s < sign * s_end:
        factor = fixed(sign * scale_h)
        series = fixed_coefficients(base.scaled(factor, bits), state, order, bits,
                                    tick=lambda: budget.clock(s, s_end))[:n]  # a step can take long
        evaluations += order
        logs = [_log_norm([values[m] for values in series]) for m in (0, order - 1, order)]
        log_scale = max(logs[0], unit)
        radii = [(log_scale - value) / m for m, value in ((order - 1, logs[1]), (order, logs[2])) if value > -math.inf]
        t = math.exp(min(radii)) * safety if radii else math.inf
        remaining = abs(s_end - s) / scale_h
        last = t >= remaining
        if min(t, remaining) > _GROWTH:
            scale_h *= min(t, 1e6)
            continue
        if last:
            t_fixed = fixed(remaining)
            new_s = s_end
        else:
            if scale_h * t <= 8 * mpmath.eps * max(abs(s), 1):
                raise _underflow(s, scale_h * t)
            t_fixed = int(t * (1 << 53)) << (bits - 53)
            new_s = s + sign * mpmath.mpf(scale_h) * mpf(t_fixed)
        while pointer < len(s_eval) and sign * s_eval[pointer] <= sign * new_s:
            at = fixed(abs(s_eval[pointer] - s) / scale_h)
            out.append([mpf(v) for v in fixed_horner(series, at, bits)])
            pointer += 1
        state = fixed_horner(series, t_fixed, bits)
        log_t = math.log(max(t_fixed, 1)) - unit
        local = max(logs[1] + (order - 1) * log_t, logs[2] + order * log_t) - unit
        error += mpmath.exp(local)
        s = new_s
        scale_h *= t if not last else 1.0
        steps += 1
        budget.charge(steps, s, s_end)
    return Solution(s_eval, out, error, {}, steps, evaluations, "taylor", {"order": order, "bits": bits})


__all__ = ["Budget", "FixedNumbers", "Numbers", "Program", "compile_system", "fixed_coefficients", "fixed_horner",
           "fixed_numbers", "fixed_point", "float_numbers", "horner", "integrate_float", "integrate_mp", "mp_number",
           "order_for", "taylor_coefficients"]
