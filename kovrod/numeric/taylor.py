"""Taylor-series integration of polynomial vector fields by Cauchy products.

A polynomial field ``x' = c + L x + W u`` is written with *product nodes*
``u_k = v_i * v_j`` (operands are state variables or earlier nodes, so any
degree is a chain of products; the Kirchhoff fields are quadratic).  The Taylor
coefficients of ``x(s0 + t) = sum_m x[m] t^m`` then follow order by order:

    x[m+1] = (c [m = 0] + L x[m] + W u[m]) / (m + 1),   u_k[m] = sum_r v_i[r] v_j[m - r].

One recurrence (:func:`taylor_coefficients`) serves numpy float64 arrays of shape
``(terms, batch)`` and numpy object arrays of ``mpmath.mpf`` (any precision).  The
order follows from the tolerance and the step from the last two coefficients
(Jorba & Zou 2005): ``p = ceil(-ln(tol)/2) + 1``, ``h = rho exp(-0.7/(p-1)) / e^2``
with ``rho = min_m (max(1, |x|) / |x[m]|)^(1/m)`` over ``m = p-1, p``; the local
error estimate is ``max(|x[p-1]| h^(p-1), |x[p]| h^p)``.

>>> import sympy as sp
>>> from kovrod.system import System
>>> x, y = sp.symbols("x y")
>>> compile_system(System((x, y), (-y, x * y + 1))).nodes
((0, 1),)
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from kovrod.numeric.solution import IntegrationError
from kovrod.system import System


@dataclass(frozen=True)
class Program:
    """The polynomial structure of a System: ``x' = constant + linear x + weights u``.

    ``nodes[k] = (i, j)`` means ``u_k = v_i v_j`` where ``v`` is the state followed by
    the nodes; ``levels`` groups node indices so that each group only uses earlier
    groups.  Coefficients are sympy expressions in ``parameters``.
    """

    n: int
    parameters: tuple[sp.Symbol, ...]
    constant: tuple[sp.Expr, ...]
    linear: tuple[tuple[sp.Expr, ...], ...]
    nodes: tuple[tuple[int, int], ...]
    levels: tuple[tuple[int, ...], ...]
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
            raise ValueError(f"the Taylor method needs polynomial right-hand sides; {variables[row]}' = {rhs} "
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
    levels = tuple(tuple(k for k in range(count) if depth[k] == d) for d in sorted(set(depth)))
    return Program(n, tuple(system.parameters), tuple(constant), tuple(map(tuple, linear)),
                   tuple(pairs), levels, weights)


@dataclass(frozen=True)
class Numbers:
    """The coefficients of a :class:`Program` as arrays of one number type.

    ``constant`` has shape ``(n, 1)`` or ``(n, batch)``; ``linear`` and ``weights``
    ``(n, n)``/``(n, N)``, or ``(batch, n, n)``/``(batch, n, N)`` for per-trajectory parameters.
    """

    constant: np.ndarray
    linear: np.ndarray
    weights: np.ndarray
    gathers: tuple[tuple[np.ndarray, np.ndarray, np.ndarray], ...]
    n: int

    def take(self, rows: np.ndarray) -> "Numbers":
        """The coefficients of a subset of the batch (a no-op for shared parameters)."""
        if self.linear.ndim == 2:
            return self
        return Numbers(self.constant[:, rows], self.linear[rows], self.weights[rows], self.gathers, self.n)


def _gathers(program: Program) -> tuple[tuple[np.ndarray, np.ndarray, np.ndarray], ...]:
    n = program.n
    return tuple(
        (np.array([n + k for k in level]), np.array([program.nodes[k][0] for k in level]),
         np.array([program.nodes[k][1] for k in level]))
        for level in program.levels
    )


def float_numbers(program: Program, params: np.ndarray | None = None) -> Numbers:
    """Float64 coefficients; ``params`` of shape ``(batch, len(program.parameters))`` per trajectory."""
    blocks = (program.constant, sum(program.linear, ()), sum(program.weights, ()))
    n, count = program.n, len(program.nodes)
    if params is None:
        if program.parameters:
            raise ValueError("internal: parameters without values")
        c, lin, w = (np.array([float(e) for e in block], dtype=float) for block in blocks)
        return Numbers(c.reshape(n, 1), lin.reshape(n, n), w.reshape(n, count), _gathers(program), n)
    batch = params.shape[0]
    functions = [sp.lambdify(program.parameters, list(block) or [0], modules="numpy") for block in blocks]
    c, lin, w = (np.stack([np.broadcast_to(np.asarray(v, dtype=float), (batch,)) for v in f(*params.T)], axis=-1)
                 for f in functions)
    return Numbers(c.T.reshape(n, batch), lin.reshape(batch, n, n), w[:, : n * count].reshape(batch, n, count),
                   _gathers(program), n)


def mp_number(value: sp.Expr) -> mpmath.mpf:
    """An exact sympy number as an ``mpf`` at the current working precision."""
    value = sp.sympify(value)
    if value.is_Rational:
        return mpmath.mpf(int(value.p)) / int(value.q)
    return mpmath.mpf(sp.N(value, mpmath.mp.dps + 10))


def mp_numbers(program: Program) -> Numbers:
    """Object arrays of ``mpmath.mpf`` at the current working precision (parameters fixed)."""
    n, count = program.n, len(program.nodes)

    def block(rows: Sequence[Sequence[sp.Expr]], shape: tuple[int, int]) -> np.ndarray:
        out = np.empty(shape, dtype=object)
        out.ravel()[:] = [mp_number(e) for row in rows for e in row]
        return out

    return Numbers(block([program.constant], (n, 1)), block(program.linear, (n, n)),
                   block(program.weights, (n, count)), _gathers(program), n)


def _apply(matrix: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    if matrix.ndim == 2:
        return matrix @ vectors
    return np.einsum("bij,jb->ib", matrix, vectors)


def taylor_coefficients(numbers: Numbers, state: np.ndarray, order: int, dtype: Any = float) -> np.ndarray:
    """Taylor coefficients ``C[m, term, trajectory]`` for ``m = 0..order`` at ``state`` of shape ``(n, batch)``.

    The same code runs on float64 and on object arrays of ``mpmath.mpf``.

    >>> import sympy as sp
    >>> from kovrod.system import System
    >>> x = sp.Symbol("x")
    >>> numbers = float_numbers(compile_system(System((x,), (x**2,))))
    >>> taylor_coefficients(numbers, np.array([[1.0]]), 4)[:, 0, 0]  # 1/(1-t) = 1 + t + t^2 + ...
    array([1., 1., 1., 1., 1.])
    """
    n = numbers.n
    terms = n + numbers.weights.shape[-1]
    coefficients = np.empty((order + 1, terms, state.shape[1]), dtype=dtype)
    coefficients[0, :n] = state
    for m in range(order + 1):
        if m:
            rate = _apply(numbers.linear, coefficients[m - 1, :n]) + _apply(numbers.weights, coefficients[m - 1, n:])
            if m == 1:
                rate = rate + numbers.constant
            coefficients[m, :n] = rate / m
        for rows, left, right in numbers.gathers:
            coefficients[m, rows] = np.einsum("rkb,rkb->kb", coefficients[: m + 1, left], coefficients[m::-1, right])
    return coefficients


def horner(coefficients: np.ndarray, n: int, t: Any) -> np.ndarray:
    """The state ``sum_m C[m, :n] t^m`` (``t`` a scalar or one value per trajectory)."""
    total = coefficients[-1, :n]
    for m in range(coefficients.shape[0] - 2, -1, -1):
        total = total * t + coefficients[m, :n]
    return total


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


def _mp_step(coefficients: np.ndarray, n: int, order: int) -> tuple[Any, Any, Any]:
    """Step size (``inf`` for a polynomial solution) and the last two coefficient norms (mpmath)."""
    scale = max(max(abs(v) for v in coefficients[0, :n, 0]), mpmath.mpf(1))
    last = max(abs(v) for v in coefficients[order - 1, :n, 0])
    final = max(abs(v) for v in coefficients[order, :n, 0])
    radii = [(scale / value) ** (mpmath.mpf(1) / m) for m, value in ((order - 1, last), (order, final)) if value]
    if not radii:
        return mpmath.inf, last, final
    return min(radii) * mpmath.exp(mpmath.mpf(-0.7) / (order - 1) - 2), last, final


class Budget:
    """Step and wall-time limits of one call; :meth:`charge` raises :class:`IntegrationError`."""

    def __init__(self, max_steps: int, time_budget: float | None) -> None:
        self.max_steps, self.time_budget = max_steps, time_budget
        self.start = time.perf_counter()

    def charge(self, steps: int, reached: Any, s_end: Any) -> None:
        if steps > self.max_steps:
            raise IntegrationError(
                f"exceeded max_steps={self.max_steps} at s = {mpmath.nstr(reached, 8)} of {mpmath.nstr(s_end, 8)}; "
                "increase max_steps, loosen tol or shorten the interval", reached)
        if self.time_budget is not None and time.perf_counter() - self.start > self.time_budget:
            raise IntegrationError(
                f"exceeded time_budget={self.time_budget} s at s = {mpmath.nstr(reached, 8)} of "
                f"{mpmath.nstr(s_end, 8)}; increase time_budget, loosen tol or shorten the interval", reached)


def _underflow(reached: Any, h: Any) -> IntegrationError:
    return IntegrationError(
        f"step size underflow (h = {mpmath.nstr(h, 3)}) at s = {mpmath.nstr(reached, 10)}: the solution is "
        "near a singularity (it blows up) or tol is too strict for the precision", reached)


def integrate_float(program: Program, x0: np.ndarray, s_eval: np.ndarray, tol: float,
                    params: np.ndarray | None, budget: Budget) -> dict[str, Any]:
    """Integrate a batch ``x0`` of shape ``(batch, n)`` in float64; outputs at the sorted ``s_eval``.

    ``s_eval[0]`` must be 0 or beyond it in the direction of ``s_eval[-1]`` (the end point).
    Returns the arrays of :class:`~kovrod.numeric.solution.Solution` (without drift).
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
    while active.size:
        coefficients = taylor_coefficients(numbers.take(active), state[:, active], order)
        h, last_norm, final_norm = _float_steps(coefficients, n, order)
        remaining = sign * s_end - tau[active]
        last = h >= remaining
        h = np.where(last, remaining, h)
        bad = ~np.isfinite(coefficients[:, :n]).all(axis=(0, 1))
        if bad.any():
            where = active[np.flatnonzero(bad)[0]]
            raise IntegrationError(f"the state of trajectory {where} became non-finite near s = {sign * tau[where]:.8g}: "
                                   "the solution blows up", sign * tau[where])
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
            out[rows, pointer[rows]] = horner(coefficients[:, :, due], n, dt).T
            pointer[rows] += 1
        state[:, active] = horner(coefficients, n, sign * h)
        tau[active] = new_tau
        error[active] += _local_error(last_norm, final_norm, h, order)
        steps[active] += 1
        budget.charge(int(steps.max()), sign * float(tau[active].min()), s_end)
        active = active[~last]
    return {"x": out, "error_estimate": error, "steps": steps, "evaluations": steps * order,
            "info": {"order": order}}


def integrate_mp(program: Program, x0: Sequence[Any], s_eval: Sequence[Any], tol: Any,
                 budget: Budget) -> dict[str, Any]:
    """Integrate one trajectory with mpmath at the current working precision.

    ``x0`` and ``s_eval`` hold ``mpf`` numbers; the outputs are lists of ``mpf``.
    """
    n = program.n
    order = order_for(tol)
    numbers = mp_numbers(program)
    s_end = s_eval[-1]
    sign = 1 if s_end >= 0 else -1
    state = np.empty((n, 1), dtype=object)
    state[:, 0] = list(x0)
    s = mpmath.mpf(0)
    out: list[list[Any]] = []
    pointer = 0
    while pointer < len(s_eval) and sign * s_eval[pointer] <= 0:
        out.append(list(x0))
        pointer += 1
    error = mpmath.mpf(0)
    steps = 0
    eps = mpmath.eps * 8
    while sign * s < sign * s_end:
        coefficients = taylor_coefficients(numbers, state, order, dtype=object)
        h, last_norm, final_norm = _mp_step(coefficients, n, order)
        remaining = abs(s_end - s)
        last = h >= remaining
        if last:
            h = remaining
        elif h <= eps * max(abs(s), 1):
            raise _underflow(s, h)
        new_s = s_end if last else s + sign * h
        while pointer < len(s_eval) and sign * s_eval[pointer] <= sign * new_s:
            out.append(list(horner(coefficients, n, s_eval[pointer] - s)[:, 0]))
            pointer += 1
        state = horner(coefficients, n, sign * h)
        s = new_s
        error += max(last_norm * h ** (order - 1), final_norm * h**order)
        steps += 1
        budget.charge(steps, s, s_end)
    return {"x": out, "error_estimate": error, "steps": steps, "evaluations": steps * order,
            "info": {"order": order}}


__all__ = ["Budget", "Numbers", "Program", "compile_system", "float_numbers", "horner", "integrate_float",
           "integrate_mp", "mp_number", "mp_numbers", "order_for", "taylor_coefficients"]
