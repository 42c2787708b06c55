"""The one integration call: validate, convert exactly, dispatch to a method, measure drift.

>>> from kovrod.models.kirchhoff import static_system
>>> from kovrod.models.poisson import casimirs
>>> sol = integrate(static_system("1/2", 1), [1, 0.5, 0.2, 0.3, 0.1, 0.9], 5.0,
...                 integrals={"|g|^2": casimirs("1/2", 1)["|g|^2"]})
>>> sol.x.shape, bool(sol.drift["|g|^2"] < 1e-12)
((2, 6), True)
>>> sol = integrate(static_system("1/2", 1), [1, "1/2", "1/5", "3/10", "1/10", "9/10"], 5, dps=30)
>>> mpmath.nstr(sol.final[0], 25)
'-0.7088954482953688196718519'
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Mapping
from fractions import Fraction
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from kovrod.numeric.backends import ENGINES, engine
from kovrod.numeric.lambdify import integral_functions
from kovrod.numeric.solution import Solution
from kovrod.numeric.taylor import Budget, compile_system, integrate_mp, mp_number
from kovrod.core.params import parse_number
from kovrod.core.errors import InputError, NumericalError
from kovrod.core.system import System

# Below double precision arbitrary precision buys nothing (and the fixed-point Taylor recurrence needs 53 bits).
MIN_DPS = 16
# Above it one Taylor step takes tens of seconds (the order grows like the digits, each product like their
# square): a bound on what a short input can ask for (the verifying rerun works at twice the digits).
MAX_DPS = 1000


def exact_mpf(value: Any, what: str, allow_float: bool = False) -> mpmath.mpf:
    """``value`` as an ``mpf`` at the working precision, converted without a detour through floats.

    Accepts ``int``, ``Fraction``, ``str`` (:func:`kovrod.core.params.parse_number`), exact sympy
    numbers and ``mpf``; floats only when ``allow_float`` (taken as their exact binary value).

    >>> with mpmath.workdps(20):
    ...     mpmath.nstr(exact_mpf("1/3", "x0"), 20)
    '0.33333333333333333333'
    """
    if isinstance(value, bool):
        raise InputError(f"{what} must be a number, not a bool")
    if isinstance(value, mpmath.mpf):
        return +value
    if isinstance(value, (int, np.integer)):
        return mpmath.mpf(int(value))
    if isinstance(value, Fraction):
        return mpmath.mpf(value.numerator) / value.denominator
    if isinstance(value, str):
        return mp_number(parse_number(value))
    if isinstance(value, (float, np.floating)):
        if allow_float:
            return mpmath.mpf(float(value))
        raise InputError(f"{what} must be exact in arbitrary precision (an int, Fraction, string such as '1/10' "
                         f"or sympy Rational), got the float {value!r}")
    if isinstance(value, sp.Expr) and value.is_number and not value.has(sp.Float) and value.is_real:
        return mp_number(value)
    raise InputError(f"{what} must be an exact real number, got {type(value).__name__} {value!r}")


def _check_system(system: System, params: Any, dps: int | None) -> np.ndarray | None:
    if not isinstance(system, System):
        raise InputError(f"expected a kovrod.core.system.System (e.g. kovrod.static_system('1/2', 1)), got "
                         f"{type(system).__name__}")
    names = ", ".join(map(str, system.parameters))
    if params is None:
        if system.parameters:
            raise InputError(f"the system still has the parameters ({names}): fix them exactly with "
                             "system.subs({...}) or, in double precision, pass params")
        return None
    if dps is not None:
        raise InputError("params (per-trajectory parameters) are for double precision only; "
                         "fix the parameters exactly with system.subs({...}) for dps")
    try:
        values = np.asarray(params, dtype=float)
    except (TypeError, ValueError):
        values = np.empty((0,))
    values = values.reshape(1, -1) if values.ndim == 1 else values
    if values.ndim != 2 or values.shape[1] != len(system.parameters) or not np.isfinite(values).all():
        raise InputError(f"params must be finite numbers of shape (batch, {len(system.parameters)}) in the order "
                         f"({names}), got {np.shape(params)}")
    for column, symbol in zip(values.T, system.parameters):
        if symbol.is_positive and not (column > 0).all():   # a stiffness ratio: a, b > 0
            raise InputError(f"params: {symbol} is positive (a stiffness ratio), got {float(column[column <= 0][0])}")
    return values


def _arc_lengths(s_end: Any, s_eval: Any, convert: Any) -> tuple[list[Any], int]:
    """The integration grid (ending at ``s_end``) and how many of its points are outputs."""
    end = convert(s_end)
    points = [convert(0), end] if s_eval is None else [convert(v) for v in np.ravel(np.asarray(s_eval, dtype=object))]
    if not points:
        raise InputError("s_eval must hold at least one arc length")
    sign = 1 if end >= 0 else -1
    if any(sign * (q - p) < 0 for p, q in zip(points, points[1:])) or sign * points[0] < 0 \
            or sign * (points[-1] - end) > 0:
        raise InputError(f"s_eval must be sorted from 0 towards s_end = {s_end} and lie between them")
    return points + ([end] if points[-1] != end else []), len(points)


def _finite_float(value: Any) -> float:
    try:
        number = float(value)
    except (TypeError, ValueError):
        number = math.nan
    if not math.isfinite(number) or isinstance(value, (bool, str)):
        raise InputError(f"an arc length must be a finite number, got {value!r}")
    return number


def _float_drift(integrals: Mapping[str, sp.Expr], system: System, x0: np.ndarray, x: np.ndarray,
                 params: np.ndarray | None) -> dict[str, np.ndarray]:
    f = integral_functions(integrals, system, "numpy")
    p = () if params is None else [params[:, j, None] for j in range(params.shape[1])]
    p0 = () if params is None else list(params.T)
    start = f(list(x0.T), p0)
    values = f([x[..., i] for i in range(x.shape[-1])], p)
    return {name: np.abs(v - s0[:, None]).max(axis=1) for name, v, s0 in zip(integrals, values, start)}


def _mp_drift(integrals: Mapping[str, sp.Expr], system: System, x0: list[Any], x: list[list[Any]]) -> dict[str, Any]:
    f = integral_functions(integrals, system, "mpmath")
    start = f(x0)
    values = [f(state) for state in x]
    return {name: max(abs(row[i] - start[i]) for row in values) for i, name in enumerate(integrals)}


def integrate(system: System, x0: Any, s_end: Any, *, s_eval: Any = None, dps: int | None = None,
              tol: Any = None, params: Any = None, integrals: Mapping[str, sp.Expr] | None = None,
              max_steps: int = 100_000, time_budget: float | None = None, method: str = "taylor",
              drift_tol: float | None = None, verify: bool | float = False) -> Solution:
    """Integrate ``system`` from ``x0`` at ``s = 0`` to ``s_end``; see the numerical-integration contract.

    Parameters
    ----------
    system : a :class:`~kovrod.core.system.System` with polynomial right-hand sides.
    x0 : the initial state, shape ``(n,)`` or ``(batch, n)`` (double precision only).
    s_end, s_eval : the end point and the sorted output arc lengths (default ``[0, s_end]``).
    dps : ``None`` for float64 (numpy), else the digits of mpmath arithmetic.
    tol : local error tolerance per step (default ``1e-12``, or ``10**-(dps-2)``); a number or a
        string such as ``"1e-8"``.
    params : per-trajectory parameter values, shape ``(batch, len(system.parameters))``.
    integrals : ``name -> expression``; the solution reports their drift.
    max_steps, time_budget : limits per call; exceeding them raises :class:`NumericalError`.
    method : an engine of :data:`kovrod.numeric.ENGINES`: ``"taylor"`` (built in), ``"dop853"`` (scipy),
        ``"heyoka"`` (a batch in heyoka's batch mode), ``"odefun"`` (mpmath); or ``"auto"`` (heyoka when
        it imports, else ``"taylor"``).
    drift_tol : if given, a drift of any integral beyond it raises :class:`NumericalError`.
    verify : ``True`` reruns with the built-in Taylor method at 32 digits (a double run) or twice
        ``dps`` digits, with the tolerance ``10**-(digits - 2)``, and stores the largest difference over
        the outputs as ``Solution.global_error`` (per trajectory for a batch; ``info["verify"]`` says
        how and where it is largest); a number also raises :class:`NumericalError` when the global
        error exceeds it.  ``Solution.local_error`` is only the accumulated *local* error estimate: on
        a chaotic orbit it can be 1e-12 while the state is wrong by O(1).

    Examples
    --------
    >>> import sympy as sp
    >>> x, y = sp.symbols("x y")
    >>> rotation = System((x, y), (-y, x))
    >>> sol = integrate(rotation, [[1.0, 0.0], [0.0, 2.0]], 3.141592653589793)
    >>> bool(np.allclose(sol.final, [[-1.0, 0.0], [0.0, -2.0]], atol=1e-12))
    True
    """
    if method == "auto":  # heyoka when it imports, else the built-in Taylor method
        method = engine(method)
    if not isinstance(method, str) or method not in ENGINES:
        raise InputError(f"method must be one of {tuple(ENGINES)} or 'auto', got {method!r}")
    if dps is not None and (isinstance(dps, (bool, np.bool_)) or not isinstance(dps, (int, np.integer))
                            or not MIN_DPS <= dps <= MAX_DPS):
        raise InputError(f"dps must be an integer from {MIN_DPS} to {MAX_DPS} digits (or None for double "
                         f"precision), got {dps!r}")
    if isinstance(max_steps, (bool, np.bool_)) or not isinstance(max_steps, (int, np.integer)) or max_steps < 1:
        raise InputError(f"max_steps must be a positive integer, got {max_steps!r}")
    if time_budget is not None and not (_is_real(time_budget) and time_budget > 0):
        raise InputError(f"time_budget must be a positive number of seconds (or None), got {time_budget!r}")
    if drift_tol is not None and not (_is_real(drift_tol) and drift_tol > 0):
        raise InputError(f"drift_tol must be a positive number such as 1e-10 (or None), got {drift_tol!r}")
    if not (isinstance(verify, (bool, np.bool_)) or (_is_real(verify) and verify > 0)):
        raise InputError(f"verify must be True, False or a positive bound on the global error, got {verify!r}")
    dps, max_steps = None if dps is None else int(dps), int(max_steps)
    parameters = _check_system(system, params, dps)
    budget = Budget(max_steps, time_budget)
    integrals = dict(integrals or {})
    n = len(system.variables)
    if dps is None:
        solution = _integrate_double(system, x0, s_end, s_eval, tol, parameters, integrals, budget, method,
                                     drift_tol, n)
    else:
        with mpmath.workdps(dps):
            solution = _integrate_multi(system, x0, s_end, s_eval, dps, tol, integrals, budget, method, drift_tol, n)
    if not verify:
        return solution
    return _verified(system, x0, solution, dps, parameters, max_steps, time_budget,
                     None if verify is True else verify)


def _is_real(value: Any) -> bool:
    return isinstance(value, (int, float, Fraction, np.integer, np.floating, mpmath.mpf)) \
        and not isinstance(value, (bool, np.bool_)) and math.isfinite(float(value))


def _reference_digits(dps: int | None) -> int:
    """The precision of the verifying rerun: 32 digits for a double run, else twice the digits."""
    return 32 if dps is None else 2 * dps


def _verified(system: System, x0: Any, solution: Solution, dps: int | None, params: np.ndarray | None,
              max_steps: int, time_budget: float | None, bound: Any) -> Solution:
    """``solution`` with its measured global error: the largest difference over the outputs from a rerun
    with the built-in Taylor method at :func:`_reference_digits` and the tolerance ``10**-(digits - 2)``."""
    digits = _reference_digits(dps)
    batch = isinstance(solution.x, np.ndarray) and solution.x.ndim == 3
    errors, worst_s = [], []
    with mpmath.workdps(digits):
        if dps is None:  # the double start, exactly
            starts = np.asarray(x0, dtype=float).reshape(-1, len(system.variables))
            count = max(len(starts), 0 if params is None else len(params))
            starts = [[mpmath.mpf(float(v)) for v in row] for row in np.broadcast_to(starts, (count, starts.shape[1]))]
        else:  # the exact start, at the reference precision
            starts = [[exact_mpf(v, "x0") for v in x0]]
        rows = [None] * len(starts) if params is None else np.broadcast_to(params, (len(starts), params.shape[1]))
        grid = [mpmath.mpf(v) for v in solution.s]
        for start, row in zip(starts, rows):
            exact_system = system if row is None else system.subs(
                {p: sp.Rational(float(v)) for p, v in zip(system.parameters, row)})
            try:
                reference = integrate_mp(compile_system(exact_system), start, grid,
                                         mpmath.mpf(10) ** (-(digits - 2)), Budget(max_steps * 4, time_budget)).x
            except NumericalError as error:
                raise NumericalError(f"the verifying rerun at {digits} digits could not be finished ({error}); "
                                       "pass verify=False to skip it", reached=error.reached) from None
            states = solution.x[len(errors)] if batch else solution.x
            gaps = [max(abs(mpmath.mpf(u) - w) for u, w in zip(state, ref)) for state, ref in zip(states, reference)]
            where = max(range(len(gaps)), key=lambda i: gaps[i])
            errors.append(gaps[where])
            worst_s.append(float(solution.s[where]) if dps is None else solution.s[where])
    if dps is None:
        errors = np.array([float(e) for e in errors]) if batch else float(errors[0])
    else:
        errors = +errors[0]
    info = {**solution.info, "verify": {"method": "taylor", "dps": digits, "tol": f"1e-{digits - 2}",
                                        "s_of_largest_difference": worst_s if batch else worst_s[0]}}
    verified = dataclasses.replace(solution, global_error=errors, info=info)
    worst = float(np.max(errors)) if batch else float(errors)
    if bound is not None and worst > bound:
        at = worst_s[int(np.argmax(errors))] if batch else worst_s[0]
        raise NumericalError(
            f"the global error is {worst:.2g} > verify = {bound} (largest at s = {float(at):.6g}, against a "
            f"{digits}-digit rerun; the local error estimate was {float(np.max(solution.local_error)):.2g}): "
            "tighten tol, raise dps or shorten the interval", reached=at)
    return verified


def _tolerance(tol: Any, default: Any, floor: Any, what: str) -> Any:
    if tol is not None and not isinstance(tol, str) and not _is_real(tol) and not isinstance(tol, sp.Rational):
        raise InputError(f"tol must be a positive number such as 1e-12 or a string such as '1e-12', got {tol!r}")
    value = default if tol is None else tol
    if not value > 0:
        raise InputError(f"tol must be positive, got {tol!r}")
    if value < floor:
        raise InputError(f"tol = {mpmath.nstr(value, 3)} cannot be met in {what}: the smallest tolerance is "
                         f"{mpmath.nstr(floor, 3)} (four units of roundoff); raise dps or loosen tol")
    return value


def _integrate_double(system, x0, s_end, s_eval, tol, params, integrals, budget, method, drift_tol, n) -> Solution:
    given = np.asarray(x0) if isinstance(x0, np.ndarray) else np.asarray(x0, dtype=object)
    if given.dtype.kind in "US" or (given.dtype == object and any(isinstance(v, str) for v in given.ravel())):
        raise InputError("in double precision (dps=None) x0 must hold ints or floats, not strings; pass floats, "
                         "or an exact start such as '1/2' with dps=... for arbitrary precision")
    try:
        start = np.asarray(x0, dtype=float)
    except (TypeError, ValueError):
        raise InputError(f"x0 must be numbers of shape (n,) or (batch, n) with n = {n}") from None
    batched = start.ndim == 2
    if start.shape[-1:] != (n,) or start.ndim not in (1, 2):
        raise InputError(f"x0 must have shape ({n},) or (batch, {n}), got {start.shape}")
    start = start.reshape(-1, n)
    if params is not None:
        batched = batched or params.shape[0] > 1
        if start.shape[0] == 1:
            start = np.repeat(start, params.shape[0], axis=0)
        if params.shape[0] == 1:
            params = np.repeat(params, start.shape[0], axis=0)
        if params.shape[0] != start.shape[0]:
            raise InputError(f"x0 has {start.shape[0]} trajectories but params has {params.shape[0]} rows")
    if not np.isfinite(start).all():
        raise InputError("x0 must be finite")
    tolerance = float(_tolerance(tol if not isinstance(tol, str) else float(parse_number(tol)), 1e-12,
                                 4 * np.finfo(float).eps, "double precision"))
    points, outputs = _arc_lengths(s_end, s_eval, _finite_float)
    grid = np.array(points, dtype=float)
    result = ENGINES[method].implementation(double=True)(system, start, grid, tolerance, params, budget)
    x, grid = result.x[:, :outputs], grid[:outputs]
    drift = _float_drift(integrals, system, start, x, params) if integrals else {}
    _check_drift(drift, drift_tol)
    work = (result.local_error, result.steps, result.evaluations)
    if not batched:
        x = x[0]
        drift = {k: float(v[0]) for k, v in drift.items()}
        work = tuple(v[0].item() if isinstance(v, np.ndarray) else v for v in work)
    local_error, steps, evaluations = work
    return dataclasses.replace(result, s=grid, x=x, local_error=local_error, drift=drift, steps=steps,
                               evaluations=evaluations)


def _integrate_multi(system, x0, s_end, s_eval, dps, tol, integrals, budget, method, drift_tol, n) -> Solution:
    values = list(x0) if isinstance(x0, (list, tuple, np.ndarray)) else None
    if values is None or len(values) != n:
        raise InputError(f"x0 must be a sequence of {n} exact numbers in arbitrary precision (one trajectory)")
    start = [exact_mpf(v, "x0") for v in values]
    default = mpmath.mpf(10) ** (-(dps - 2))
    tolerance = _tolerance(None if tol is None else exact_mpf(tol, "tol", allow_float=True), default,
                           mpmath.eps * 4, f"{dps} digits")
    grid, outputs = _arc_lengths(s_end, s_eval, lambda v: exact_mpf(v, "an arc length", allow_float=True))
    result = ENGINES[method].implementation(double=False)(system, start, grid, tolerance, budget)
    x, grid = result.x[:outputs], grid[:outputs]
    drift = _mp_drift(integrals, system, start, x) if integrals else {}
    _check_drift(drift, drift_tol)
    return dataclasses.replace(result, s=grid, x=x, drift=drift)


def _check_drift(drift: Mapping[str, Any], bound: float | None) -> None:
    if bound is None:
        return
    for name, value in drift.items():
        worst = float(np.max(value)) if isinstance(value, np.ndarray) else value
        if worst > bound:
            raise NumericalError(f"the integral {name} drifted by {mpmath.nstr(worst, 3)} > drift_tol = {bound}: "
                                   "tighten tol, raise the precision or shorten the interval")


__all__ = ["MAX_DPS", "MIN_DPS", "exact_mpf", "integrate"]
