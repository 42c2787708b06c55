"""The engine registry behind :func:`kovrod.numeric.integrate`: the built-in Taylor method, scipy's DOP853,
heyoka and mpmath's odefun, each an :class:`Engine` with its capabilities in :data:`ENGINES`.

heyoka in double precision runs a batch of trajectories in its batch mode (SIMD groups of
:func:`simd_size`, compiled once per system, tolerance and thread); :func:`engine` resolves the
engine choice of the chaos indicators and maps (:data:`BATCH_CHOICES`: ``auto`` or an engine
that integrates a batch at once).

Each optional dependency is imported lazily; a missing one raises ``ImportError`` naming the extra
to install.  The engines take the arrays the driver prepared and return a
:class:`~kovrod.numeric.solution.Solution` over the whole grid (the driver trims it to the
outputs and adds the drift).  None of the optional ones exposes its local-error estimates, so
``local_error`` is NaN for them (the drift of the integrals and the comparison with a reference
are the evidence).

>>> tuple(e.name for e in engines())[:2], ENGINES["heyoka"].precisions
(('taylor', 'dop853'), ('double', 'arbitrary'))

>>> from kovrod.models.kirchhoff import static_system
>>> from kovrod.numeric import integrate
>>> sol = integrate(static_system("1/2", 1), [0, 0, 0, 0, 0, 1], 1.0, method="dop853")
>>> sol.method, sol.final.tolist()
('dop853', [0.0, 0.0, 0.0, 0.0, 0.0, 1.0])
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from importlib import import_module
from importlib.util import find_spec
from operator import itemgetter
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from kovrod.core.errors import InputError, NumericalError
from kovrod.core.system import System
from kovrod.numeric.lambdify import rhs_function
from kovrod.numeric.solution import Solution
from kovrod.numeric.taylor import Budget, compile_system, integrate_float, integrate_mp

_EXTRAS = {"heyoka": "fast"}


def require(module: str) -> Any:
    """Import an optional dependency, or say which extra to install.

    >>> require("math").pi > 3
    True
    """
    try:
        return import_module(module)
    except ImportError as error:
        extra = _EXTRAS.get(module.split(".")[0], module)
        raise ImportError(f"this method needs {module}: install it with pip install 'kovrod[{extra}]'") from error


def _timer(budget: Budget, s_end: Any) -> Callable[[Any], None]:
    """A check to call inside a foreign integrator's loop: raises when the time budget is spent."""

    def check(reached: Any) -> None:
        budget.charge(0, reached, s_end)

    return check


# -- scipy DOP853 ------------------------------------------------------------------------------

def dop853(system: System, start: np.ndarray, grid: np.ndarray, tol: float, params: np.ndarray | None,
           budget: Budget) -> Solution:
    """scipy's ``solve_ivp(method="DOP853")`` with ``rtol = atol = tol``, one trajectory at a time.

    scipy reports evaluations, not steps: ``steps`` is estimated as ``(evaluations - 1) // 12``
    (DOP853 uses 12 evaluations per step), and ``max_steps`` bounds the evaluations accordingly.
    """
    from scipy import integrate
    f = rhs_function(system, "math")
    batch, n = start.shape
    out = np.empty((batch, len(grid), n))
    steps = np.zeros(batch, dtype=int)
    evaluations = np.zeros(batch, dtype=int)
    check = _timer(budget, grid[-1])
    for row in range(batch):
        p = () if params is None else tuple(params[row])
        calls = [0]

        def rate(s: float, x: np.ndarray) -> list[float]:
            calls[0] += 1
            if calls[0] % 1024 == 0:
                check(s)
                if calls[0] > 12 * budget.max_steps:
                    budget.charge(budget.max_steps + 1, s, grid[-1])
            return f(x, p)

        sol = integrate.solve_ivp(rate, (0.0, float(grid[-1])), start[row], method="DOP853", t_eval=grid,
                                  rtol=tol, atol=tol)
        if sol.status != 0:
            raise NumericalError(f"DOP853 failed on trajectory {row}: {sol.message}", float(sol.t[-1]))
        out[row] = sol.y.T
        evaluations[row] = sol.nfev
        steps[row] = max(1, (sol.nfev - 1) // 12)
    return Solution(grid, out, np.full(batch, np.nan), {}, steps, evaluations, "dop853", {"rtol": tol, "atol": tol})


# -- heyoka -------------------------------------------------------------------------------------

def _dyadic(value: sp.Rational) -> bool:
    q = int(value.q)
    return q & (q - 1) == 0


@cache
def _heyoka_system(system: System) -> tuple[list[Any], tuple[sp.Rational, ...]]:
    """The heyoka equations: parameters become ``par[i]``, and so do non-dyadic rationals.

    heyoka refuses to round a rational such as 1/3 (rightly); as a runtime parameter it is
    set at the integrator's own precision instead.
    """
    hy = require("heyoka")
    variables = hy.make_vars(*[v.name for v in system.variables])
    variables = variables if isinstance(variables, list) else [variables]
    rationals = sorted({r for f in system.rhs for r in f.atoms(sp.Rational) if not _dyadic(r)}, key=float)
    placeholders = sp.symbols(f"_r0:{len(rationals)}")
    mapping = dict(zip(system.variables, variables))
    count = len(system.parameters)
    mapping.update({p: hy.par[i] for i, p in enumerate(system.parameters)})
    mapping.update({ph: hy.par[count + j] for j, ph in enumerate(placeholders)})
    rhs = [hy.from_sympy(f.xreplace(dict(zip(rationals, placeholders))), mapping) for f in system.rhs]
    return list(zip(variables, rhs)), tuple(rationals)


@cache
def _heyoka_integrator(system: System, tol: str, precision: int | None) -> Any:
    hy = require("heyoka")
    equations, rationals = _heyoka_system(system)
    n, count = len(system.variables), len(system.parameters) + len(rationals)
    if precision is None:
        return hy.taylor_adaptive(equations, [0.0] * n, tol=float(tol), pars=[0.0] * count)
    zero = hy.real(0, precision)
    return hy.taylor_adaptive(equations, [zero] * n, tol=hy.real(tol, precision), pars=[zero] * count,
                              fp_type=hy.real, prec=precision)


def _heyoka_run(ta: Any, grid: Any, budget: Budget) -> tuple[Any, int]:
    hy = require("heyoka")
    kwargs: dict[str, Any] = {"max_steps": budget.max_steps}
    if budget.time_budget is not None:
        kwargs["callback"] = lambda integrator: time.perf_counter() - budget.start <= budget.time_budget
    outcome, _, _, steps, _, states = ta.propagate_grid(grid, **kwargs)
    if outcome != hy.taylor_outcome.time_limit:
        reason = {hy.taylor_outcome.step_limit: f"exceeded max_steps={budget.max_steps}",
                  hy.taylor_outcome.cb_stop: f"exceeded time_budget={budget.time_budget} s"}.get(
            outcome, f"stopped with {outcome} (a non-finite state: the solution blows up)")
        raise NumericalError(f"heyoka {reason} at s = {float(ta.time):.8g}; loosen tol, raise the budget "
                               "or shorten the interval", float(ta.time))
    return states, int(steps)


@cache
def simd_size() -> int:
    """heyoka's recommended batch size for double precision on this CPU (the SIMD width, at least 1; asked once)."""
    return max(1, int(require("heyoka").recommended_simd_size()))


_BATCH_INTEGRATORS: dict[tuple[Any, ...], Any] = {}


def heyoka_batch_integrator(system: System, tol: float, size: int) -> Any:
    """heyoka's batch integrator of ``system`` (``size`` trajectories in SIMD lanes), compiled once per thread.

    The JIT compilation happens on the first call in each process and thread (a Dask or
    pool worker compiles once, not once per chunk); later calls get the same integrator,
    whose state, time and parameters the caller overwrites.
    """
    import threading

    key = (system, repr(tol), size, threading.get_ident())
    if key not in _BATCH_INTEGRATORS:
        hy = require("heyoka")
        equations, rationals = _heyoka_system(system)
        n, count = len(system.variables), len(system.parameters) + len(rationals)
        _BATCH_INTEGRATORS[key] = hy.taylor_adaptive_batch(equations, np.zeros((n, size)), tol=tol,
                                                           pars=np.zeros((count, size)))
    return _BATCH_INTEGRATORS[key]


def heyoka_batch(system: System, start: np.ndarray, grid: np.ndarray, tol: float, params: np.ndarray | None,
                 budget: Budget) -> Solution:
    """heyoka's batch mode: the trajectories in groups of :func:`simd_size` (the last group padded).

    One ``propagate_grid`` per group (dense output at the grid), or ``propagate_until`` when the
    only output beyond ``s = 0`` is the end point (40% cheaper); steps and outcomes per trajectory.
    """
    hy = require("heyoka")
    batch, n = start.shape
    size = simd_size()
    ta = heyoka_batch_integrator(system, tol, size)
    _, rationals = _heyoka_system(system)
    groups = -(-batch // size)
    rows = np.minimum(np.arange(groups * size), batch - 1).reshape(groups, size)  # pad with the last row
    pars = np.empty((groups, len(system.parameters) + len(rationals), size))
    pars[:, :len(system.parameters)] = 0.0 if params is None else np.moveaxis(params[rows], 2, 1)
    pars[:, len(system.parameters):] = np.array([float(r) for r in rationals])[None, :, None]
    states = np.ascontiguousarray(np.moveaxis(start[rows], 2, 1))  # (groups, n, size)
    lanes = np.ascontiguousarray(np.broadcast_to(grid[:, None], (len(grid), size)))
    out = np.empty((groups, size, len(grid), n))  # the layout of the result: no copy at the end
    # max_steps positionally, the callback (time budget) only when there is one: keyword parsing costs
    # heyoka's bindings about a microsecond per call, a tenth of a short propagation.  Without a callback
    # propagate_until is called plainly, not with an empty *tail: measured, the two call paths differ in
    # speed by up to 15% either way from one process to the next (the plain one runs as fast as heyoka
    # called directly in the same process).
    stopped: list[bool] = []

    def within_budget(integrator: Any) -> bool:
        if time.perf_counter() - budget.start <= budget.time_budget:
            return True
        stopped.append(True)
        return False

    tail = () if budget.time_budget is None else (math.inf, within_budget)  # max_delta_t, callback
    zero = np.zeros(size)
    until = not np.any(grid[:-1])  # outputs at s = 0 and at the end only
    if until:
        out[:, :, :-1] = np.moveaxis(states, 2, 1)[:, :, None]
    end, max_steps, with_pars = float(grid[-1]), budget.max_steps, pars.shape[1] > 0
    final = out[:, :, -1]  # a view: the end states of all groups

    taken = itemgetter(3)  # the steps of a lane's (outcome, min h, max h, steps)

    def propagate(which: Any) -> list[int]:
        """Integrate the groups ``which`` (pairs of a group and its start); their lanes' steps, in a row."""
        reports: list[int] = []
        state = ta.state  # a view of the integrator's state, made once (about 0.2 us a time)
        for group, x0 in which:
            ta.set_time(zero)
            state[:] = x0
            if with_pars:
                ta.pars[:] = pars[group]
            if until and tail:
                ta.propagate_until(end, max_steps, *tail)
                final[group] = state.T
            elif until:  # the plain call, as heyoka is called directly (see above)
                ta.propagate_until(end, max_steps)
                final[group] = state.T
            else:
                out[group] = np.moveaxis(ta.propagate_grid(lanes, max_steps, *tail)[1], 2, 0)
            reports += map(taken, ta.propagate_res)  # the step counts (about 1 us a group), tuples not kept
            if stopped:  # the time budget: the callback stopped this group
                _batch_failure(hy, ta.propagate_res, rows[group], ta.time, budget)
        return reports

    steps = np.array(propagate(enumerate(states)), dtype=int).reshape(groups, size)
    # The other stops short of the end show without a test per group: a non-finite state leaves NaN or
    # infinity in the lane (heyoka fills the grid points it did not reach with NaN), the step limit leaves
    # max_steps steps.  A group so flagged is integrated again (deterministically) to read where it stopped.
    suspect = (~np.isfinite(out).all(axis=(2, 3))) | (steps >= max_steps)
    for group in np.flatnonzero(suspect.any(axis=1)):
        propagate([(group, states[group])])
        _batch_failure(hy, ta.propagate_res, rows[group], ta.time, budget)
    x = out.reshape(groups * size, len(grid), n)[:batch]
    steps = steps.reshape(-1)[:batch]
    return Solution(grid, x, np.full(batch, np.nan), {}, steps, steps * ta.order, "heyoka",
                    {"order": ta.order, "batch_size": size})


def _batch_failure(hy: Any, report: list[Any], rows: np.ndarray, times: np.ndarray, budget: Budget) -> None:
    """Raise :class:`NumericalError` for the first lane of a batch group that did not reach the end.

    Returns only when every lane did (its outcome is ``time_limit``).
    """
    for lane, (outcome, *_) in enumerate(report):
        if outcome != hy.taylor_outcome.time_limit:
            reason = {hy.taylor_outcome.step_limit: f"exceeded max_steps={budget.max_steps}",
                      hy.taylor_outcome.cb_stop: f"exceeded time_budget={budget.time_budget} s"}.get(
                outcome, f"stopped with {outcome} (a non-finite state: the solution blows up)")
            raise NumericalError(f"heyoka {reason} on trajectory {int(rows[lane])} at s = {float(times[lane]):.8g}; "
                                   "loosen tol, raise the budget or shorten the interval", float(times[lane]))


def heyoka_double(system: System, start: np.ndarray, grid: np.ndarray, tol: float, params: np.ndarray | None,
                  budget: Budget) -> Solution:
    """heyoka in double precision: one trajectory in scalar mode, a batch in batch mode (:func:`heyoka_batch`).

    Both integrators are compiled once per system and tolerance.
    """
    if start.shape[0] > 1:
        return heyoka_batch(system, start, grid, tol, params, budget)
    return heyoka_scalar(system, start, grid, tol, params, budget)


def heyoka_scalar(system: System, start: np.ndarray, grid: np.ndarray, tol: float, params: np.ndarray | None,
                  budget: Budget) -> Solution:
    """heyoka's scalar integrator, looped over the trajectories (compiled once per system and tolerance)."""
    ta = _heyoka_integrator(system, repr(tol), None)
    _, rationals = _heyoka_system(system)
    batch, n = start.shape
    out = np.empty((batch, len(grid), n))
    steps = np.zeros(batch, dtype=int)
    for row in range(batch):
        ta.time = 0.0
        ta.state[:] = start[row]
        ta.pars[:] = [*(() if params is None else params[row]), *map(float, rationals)]
        out[row], steps[row] = _heyoka_run(ta, grid, budget)
    return Solution(grid, out, np.full(batch, np.nan), {}, steps, steps * ta.order, "heyoka", {"order": ta.order})


def heyoka_real(system: System, start: list[Any], grid: list[Any], tol: Any, budget: Budget) -> Solution:
    """heyoka with its multiprecision ``real`` type at the working precision of mpmath."""
    hy = require("heyoka")
    precision = mpmath.mp.prec
    ta = _heyoka_integrator(system, mpmath.nstr(tol, 5), precision)
    _, rationals = _heyoka_system(system)

    def real(value: Any) -> Any:
        return hy.real(mpmath.nstr(value, mpmath.mp.dps + 5, strip_zeros=False), precision)

    ta.time = hy.real(0, precision)
    ta.state[:] = [real(v) for v in start]
    ta.pars[:] = [real(mpmath.mpf(r.p) / r.q) for r in rationals]
    states, steps = _heyoka_run(ta, [real(s) for s in grid], budget)
    x = [[mpmath.mpf(str(v)) for v in row] for row in states]
    return Solution(grid, x, mpmath.nan, {}, steps, steps * ta.order, "heyoka", {"order": ta.order, "bits": precision})


# -- mpmath odefun ------------------------------------------------------------------------------

def odefun(system: System, start: list[Any], grid: list[Any], tol: Any, budget: Budget) -> Solution:
    """``mpmath.odefun`` (its own Taylor method, coefficients from repeated evaluations of the field)."""
    if grid[-1] < 0:
        raise NumericalError("mpmath.odefun integrates forwards only; use method='taylor' for s_end < 0", 0)
    f = rhs_function(system, "mpmath")
    check = _timer(budget, grid[-1])
    calls = [0]

    def rate(s: Any, x: list[Any]) -> list[Any]:
        calls[0] += 1
        if calls[0] % 64 == 0:
            check(s)
        return f(x)

    solution = mpmath.odefun(rate, 0, start, tol=tol)
    x = [list(solution(s)) for s in grid]
    return Solution(grid, x, mpmath.nan, {}, None, calls[0], "odefun", {"degree": 3 + int(3 * mpmath.mp.dps / 2)})


# -- the built-in Taylor method ----------------------------------------------------------------

def taylor_double(system: System, start: np.ndarray, grid: np.ndarray, tol: float, params: np.ndarray | None,
                  budget: Budget) -> Solution:
    """The built-in Taylor method in float64 on the compiled system (:func:`kovrod.numeric.taylor.integrate_float`)."""
    return integrate_float(compile_system(system), start, grid, tol, params, budget)


def taylor_real(system: System, start: list[Any], grid: list[Any], tol: Any, budget: Budget) -> Solution:
    """The built-in Taylor method at mpmath's working precision (:func:`kovrod.numeric.taylor.integrate_mp`)."""
    return integrate_mp(compile_system(system), start, grid, tol, budget)


# -- the registry -------------------------------------------------------------------------------

@dataclass(frozen=True)
class Engine:
    """An integrator and what it can do.

    ``double`` integrates a batch ``start`` of shape ``(batch, n)`` in float64, ``real`` one
    trajectory at mpmath's working precision (``None``: not in that precision); ``batch`` says
    whether it integrates a batch at once (vectorised or in SIMD lanes) rather than one trajectory
    after another; ``requires`` names its optional dependency (``None``: kovrod's own).

    >>> ENGINES["dop853"].precisions, ENGINES["dop853"].batch, ENGINES["dop853"].requires
    (('double',), False, 'scipy')
    """

    name: str
    double: Callable[..., Solution] | None
    real: Callable[..., Solution] | None
    batch: bool
    requires: str | None = None

    @property
    def precisions(self) -> tuple[str, ...]:
        """``"double"`` and/or ``"arbitrary"``: the precisions it integrates in."""
        return tuple(name for name, run in (("double", self.double), ("arbitrary", self.real)) if run is not None)

    @property
    def installed(self) -> bool:
        """Whether its optional dependency can be imported (looked up, not imported)."""
        return self.requires is None or find_spec(self.requires) is not None

    def implementation(self, double: bool) -> Callable[..., Solution]:
        """The call in double precision (``double=True``) or in arbitrary precision; InputError if it has none.

        >>> ENGINES["taylor"].implementation(True).__name__
        'taylor_double'
        """
        run = self.double if double else self.real
        if run is None:
            raise InputError(f"method {self.name!r} has no double-precision version; pass dps for it" if double else
                             f"method {self.name!r} has no arbitrary-precision version; use dps=None for it")
        return run


ENGINES: dict[str, Engine] = {engine.name: engine for engine in (
    Engine("taylor", taylor_double, taylor_real, batch=True),
    Engine("dop853", dop853, None, batch=False, requires="scipy"),
    Engine("heyoka", heyoka_double, heyoka_real, batch=True, requires="heyoka"),
    Engine("odefun", None, odefun, batch=False),
)}
"""Every integrator of :func:`kovrod.numeric.integrate` (``method=``), by name."""

BATCH_CHOICES: tuple[str, ...] = ("auto", *(name for name, e in ENGINES.items() if e.batch))
"""The engine choices of the batch consumers (chaos indicators and maps): ``auto`` or a batch engine."""


def engines() -> tuple[Engine, ...]:
    """The engines that can run here (their optional dependency installed).

    >>> engines()[0].name
    'taylor'
    """
    return tuple(e for e in ENGINES.values() if e.installed)


def engine(choice: str) -> str:
    """The batch engine that ``choice`` names: ``"auto"`` is heyoka when it imports, else the built-in method.

    ``"heyoka"`` and ``"taylor"`` name themselves (``"heyoka"`` raises ``ImportError``, naming the extra
    ``kovrod[fast]``, when heyoka is missing).

    >>> engine("taylor")
    'taylor'
    """
    if choice not in BATCH_CHOICES:
        raise InputError(f"the integrator must be one of {BATCH_CHOICES}, got {choice!r}")
    if choice == "auto":
        try:
            require("heyoka")
        except ImportError:
            return "taylor"
        return "heyoka"
    if choice == "heyoka":
        require("heyoka")
    return choice


__all__ = ["BATCH_CHOICES", "ENGINES", "Engine", "dop853", "engine", "engines", "heyoka_batch", "heyoka_batch_integrator",
           "heyoka_double", "heyoka_real", "heyoka_scalar", "odefun", "require", "simd_size", "taylor_double",
           "taylor_real"]
