"""Work-precision diagrams of the integrators, all methods side by side in one run.

Problems (all derived systems of :mod:`kovrod.models.kirchhoff`):

1. ``kovalevskaya``: a generic orbit of the Kovalevskaya rod (a, b) = (1/2, 1) from
   x0 = (1, 1/2, 1/5, 3/10, 1/10, 9/10) over s in [0, 100]; error = final-state error against
   a 60-digit reference (kovrod Taylor at dps = 60), and the drift of C1-C4;
2. ``homoclinic``: the twistless sech orbit at (1/2, 1), tau = 1/2, lambda = 1 over [0, 10]
   (start (0, 2, 1/2, 0, 1/2, -3/8)); error = max over 21 outputs against the exact
   k = 2 sech s, g1 = -a k', g2 = a tau k, g3 = a (tau^2 + 1) - a k^2 / 2;
3. ``generic``: the non-integrable point (1/3, 1), same x0, [0, 100]; drift of H, |g|^2, m.g and
   the final-state error against a 60-digit reference.

Methods: kovrod Taylor (double at several tol; mpmath at 20, 30, 50 digits), scipy DOP853
(tol 1e-6 ... 1e-13), heyoka (double; ``real`` at 20, 30, 50 digits) and ``mpmath.odefun``
(under a time budget; a run over budget is recorded as such).  Times are the best of
``--repeats`` runs for fast calls; heyoka's JIT compilation is done once beforehand and
reported separately.

Targets (printed as ratios against the named baseline measured in the same run):

* T1: kovrod's mpmath Taylor at 30 digits against ``mpmath.odefun`` at 30 digits on problem 1
  over [0, 10]: time ratio odefun / kovrod, with both errors against the reference;
* T2: 4096 Kovalevskaya trajectories over [0, 10] at tol 1e-6 ... 1e-13 (a panel of the chart): kovrod's
  batched double Taylor against heyoka called directly (no kovrod wrapper) in scalar mode (looped over
  the trajectories) and in batch mode (SIMD groups), and ``integrate(method="heyoka")``; at tol 1e-12 the
  per-trajectory cost ratios kovrod / heyoka scalar (target <= 3), kovrod / heyoka batch, and the
  wrapper's overhead integrate / heyoka batch direct (target <= 1.10).

Writes ``benchmarks/results/work_precision.csv`` and ``.png``; ``--publish`` also copies them
to ``benchmarks/work_precision.csv`` / ``.png`` (the README's copy).  ``--quick`` runs a reduced
version (about 20 s: [0, 10], odefun and target T1 at 20 digits, 256 trajectories), as the
notebook does when no CSV is present.

    python benchmarks/work_precision.py --publish
    python benchmarks/work_precision.py --targets                 # the two T2 ratios only (15 s)
    python benchmarks/work_precision.py --targets --processes 5   # the same in 5 processes, with medians
"""

from __future__ import annotations

import argparse
import csv
import math
import shutil
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import mpmath
import numpy as np
import sympy as sp

from interleaved import interleaved  # benchmarks/interleaved.py: the script's folder is on sys.path
from kovrod.paper.routes.integrals import kovalevskaya_candidates
from kovrod.models.kirchhoff import static_system
from kovrod.numeric import integrate
from kovrod.core.errors import NumericalError
from kovrod.models.poisson import casimirs, hamiltonian
from kovrod.core.system import System

HERE = Path(__file__).resolve().parent
FIELDS = ["problem", "method", "precision", "tol", "seconds", "evaluations", "steps", "error", "drift", "note"]
START = [1, sp.Rational(1, 2), sp.Rational(1, 5), sp.Rational(3, 10), sp.Rational(1, 10), sp.Rational(9, 10)]


@dataclass(frozen=True)
class Problem:
    """A system, an exact start, the output grid, the exact or reference states, and its integrals."""

    name: str
    system: System
    start: tuple[sp.Rational, ...]
    grid: tuple[sp.Rational, ...]
    integrals: dict[str, sp.Expr]
    exact: Callable[[Any], list[Any]] | None = None  # s -> state, in mpmath

    @property
    def s_end(self) -> sp.Rational:
        return self.grid[-1]


def kovalevskaya(s_end: int) -> Problem:
    return Problem(f"kovalevskaya [0, {s_end}]", static_system("1/2", 1), tuple(START),
                   (sp.Integer(0), sp.Integer(s_end)), kovalevskaya_candidates())


def homoclinic(s_end: int) -> Problem:
    half = sp.Rational(1, 2)

    def exact(s: Any) -> list[Any]:
        k = 2 * mpmath.sech(s)
        dk = -2 * mpmath.sech(s) * mpmath.tanh(s)
        return [mpmath.mpf(0), k, mpmath.mpf(1) / 2, -dk / 2, k / 4, mpmath.mpf(5) / 8 - k**2 / 4]

    grid = tuple(sp.Rational(s_end * i, 20) for i in range(21))
    return Problem(f"homoclinic [0, {s_end}]", static_system(half, 1),
                   (0, 2, half, 0, half, sp.Rational(-3, 8)), grid, {"H": hamiltonian(half, 1)}, exact)


def generic(s_end: int) -> Problem:
    third = sp.Rational(1, 3)
    return Problem(f"generic (1/3, 1) [0, {s_end}]", static_system(third, 1), tuple(START),
                   (sp.Integer(0), sp.Integer(s_end)), {"H": hamiltonian(third, 1), **casimirs(third, 1)})


def reference(problem: Problem, dps: int = 60) -> list[list[Any]]:
    """The states at the grid: exact where known, else kovrod's Taylor at ``dps`` digits."""
    with mpmath.workdps(dps):
        if problem.exact is not None:
            return [problem.exact(mpmath.mpf(s.p) / s.q) for s in problem.grid]
        return integrate(problem.system, list(problem.start), problem.s_end, s_eval=list(problem.grid), dps=dps,
                         max_steps=10**6).x


def _final(solution: Any) -> tuple[np.ndarray, int]:
    """The final states of a batch and its total right-hand-side evaluations (Taylor: orders per step)."""
    return solution.final, int(np.sum(solution.evaluations))


def _timed(call: Callable[[], Any], repeats: int) -> tuple[float, Any]:
    best, result = math.inf, None
    for attempt in range(repeats):
        start = time.perf_counter()
        result = call()
        best = min(best, time.perf_counter() - start)
        if best > 0.5:
            break
    return best, result


def measure(problem: Problem, ref: list[list[Any]], method: str, dps: int | None, tol: float | None,
            repeats: int, budget: float) -> dict[str, Any]:
    """One row: time, work, error against the reference and the drift of the integrals."""
    if dps is None:
        x0, grid, s_end = [float(v) for v in problem.start], [float(s) for s in problem.grid], float(problem.s_end)
    else:
        x0, grid, s_end = list(problem.start), list(problem.grid), problem.s_end
    row = {"problem": problem.name, "method": method, "precision": "double" if dps is None else f"{dps} digits",
           "tol": "" if tol is None else f"{tol:.0e}", "note": ""}
    try:
        seconds, sol = _timed(lambda: integrate(problem.system, x0, s_end, s_eval=grid, dps=dps, tol=tol,
                                                method=method, integrals=problem.integrals, max_steps=10**6,
                                                time_budget=budget), repeats)
    except NumericalError as error:
        return {**row, "seconds": budget, "evaluations": "", "steps": "", "error": "", "drift": "",
                "note": str(error).split(";")[0]}
    with mpmath.workdps(70):
        error = max(abs(mpmath.mpf(u) - v) for state, exact in zip(sol.x, ref) for u, v in zip(state, exact))
    drift = max(float(v) for v in sol.drift.values())
    return {**row, "seconds": seconds, "evaluations": sol.evaluations, "steps": sol.steps,
            "error": float(error), "drift": drift}


def warm_up() -> dict[str, float]:
    """Compile heyoka's integrators (double and real at each precision) once, import scipy; return the times."""
    times = {}
    start = time.perf_counter()
    integrate(static_system("1/2", 1), [0.0] * 5 + [1.0], 1e-3, method="dop853")
    times["scipy import"] = time.perf_counter() - start
    for dps in (None, 20, 30, 50):
        for system in (static_system("1/2", 1), static_system("1/3", 1)):
            start = time.perf_counter()
            x0 = [0.0] * 5 + [1.0] if dps is None else [0] * 5 + [1]
            integrate(system, x0, 1e-3 if dps is None else "1/1000", dps=dps, method="heyoka")
            times[f"heyoka compile ({'double' if dps is None else f'{dps} digits'}, {system.rhs[1]})"] = \
                time.perf_counter() - start
    return times


def contenders(quick: bool) -> list[tuple[str, int | None, float | None]]:
    double_tols = (1e-6, 1e-10, 1e-13) if quick else (1e-6, 1e-8, 1e-10, 1e-12, 1e-13)
    digits = (20, 30) if quick else (20, 30, 50)
    slow = (20,) if quick else digits
    rows: list[tuple[str, int | None, float | None]] = []
    rows += [("taylor", None, t) for t in double_tols]
    rows += [("taylor", d, None) for d in digits]
    rows += [("dop853", None, t) for t in double_tols]
    rows += [("heyoka", None, t) for t in double_tols]
    rows += [("heyoka", d, None) for d in digits]
    rows += [("odefun", d, None) for d in slow]
    return rows


def target_odefun(budget: float, digits: int = 30) -> list[dict[str, Any]]:
    """T1: problem 1 over [0, 10]: mpmath.odefun at 30 digits against kovrod's Taylor at 30 digits and at
    33 digits (odefun works internally with 40 extra bits and lands about one digit more accurate, so the
    33-digit run is the one of at least the same accuracy); errors against 60 digits."""
    problem = kovalevskaya(10)
    ref = reference(problem)
    rows = [measure(problem, ref, method, dps, None, 3, budget)
            for method, dps in (("taylor", digits), ("taylor", digits + 3), ("odefun", digits))]
    for row in rows:
        row["problem"] = "T1 " + row["problem"]
    return rows


def heyoka_direct(system: System, starts: np.ndarray, s_end: float, tol: float, batch: bool,
                  steps: bool = False) -> Any:
    """heyoka called directly (no kovrod wrapper) on kovrod's derived equations: final states (and with
    ``steps``, the pair of final states and steps per trajectory, as ``integrate`` reports them).

    Scalar mode loops ``taylor_adaptive`` over the trajectories; batch mode loops
    ``taylor_adaptive_batch`` (heyoka's recommended SIMD size) over groups of trajectories.
    Each trajectory is reset and propagated with ``propagate_until``; the integrator is compiled
    once per (system, tol, mode) and the compilation is not timed.  The equations go from the
    System's sympy right-hand sides to heyoka by ``heyoka.from_sympy`` here, not through kovrod's
    wrapper (whose parameter handling the Kovalevskaya system does not need: its rationals are dyadic).
    The step counts come from ``propagate_until``'s result (scalar) or ``propagate_res`` after each
    group (batch mode; about 2 us a group).
    """
    import heyoka as hy

    key = (system, tol, batch)
    if key not in _DIRECT:
        variables = hy.make_vars(*[v.name for v in system.variables])
        mapping = dict(zip(system.variables, variables))
        equations = [(v, hy.from_sympy(f, mapping)) for v, f in zip(variables, system.rhs)]
        if batch:
            _DIRECT[key] = hy.taylor_adaptive_batch(equations, np.zeros((6, hy.recommended_simd_size())), tol=tol)
        else:
            _DIRECT[key] = hy.taylor_adaptive(equations, [0.0] * 6, tol=tol)
    ta = _DIRECT[key]
    out = np.empty_like(starts)
    counts: list[Any] = []
    if not batch:
        for row, x0 in enumerate(starts):
            ta.time = 0.0
            ta.state[:] = x0
            outcome = ta.propagate_until(s_end)
            if steps:
                counts.append(outcome[3])
            out[row] = ta.state
        return (out, np.array(counts)) if steps else out
    size = ta.batch_size
    zero = np.zeros(size)
    lanes = starts.T.reshape(6, -1, size).transpose(1, 0, 2).copy()  # (groups, 6, size); count % size == 0
    for group, x0 in enumerate(lanes):
        ta.set_time(zero)
        ta.state[:] = x0
        ta.propagate_until(s_end)
        out[group * size:(group + 1) * size] = ta.state.T
        if steps:
            counts.append(ta.propagate_res)
    if steps:
        return out, np.array([taken for report in counts for *_, taken in report])
    return out


_DIRECT: dict[tuple[Any, ...], Any] = {}


def random_starts(count: int, seed: int = 7) -> np.ndarray:
    """Starts near the generic x0 (uniform perturbations of size 0.1): a family of Kovalevskaya orbits."""
    rng = np.random.default_rng(seed)
    return np.array([float(v) for v in START]) + 0.1 * rng.uniform(-1, 1, size=(count, 6))


BATCH_TOLS = (1e-6, 1e-8, 1e-10, 1e-12, 1e-13)
CHECKED = 16  # trajectories of the batch problem checked against the 40-digit reference


def batch_problem(count: int, repeats: int) -> list[dict[str, Any]]:
    """``count`` Kovalevskaya orbits over [0, 10]: kovrod batched, heyoka scalar and heyoka batch mode
    (both called directly), and ``integrate(method="heyoka")`` (the wrapper, batch mode), at each tolerance.

    The error is the largest final-state error over the first :data:`CHECKED` trajectories against
    kovrod's Taylor method at 40 digits.  Times are CPU seconds (``time.process_time``), the best of
    at least 5 repeats taken round robin over the contenders, so that all see the same machine load.
    """
    system = static_system("1/2", 1)
    starts = random_starts(count)
    with mpmath.workdps(40):
        ref = [integrate(system, [sp.Rational(v) for v in x0], 10, dps=40).final for x0 in starts[:CHECKED]]
    integrate(system, starts[:8], 1.0)  # compile the structure once
    name = f"T2 {count} trajectories [0, 10]"
    contenders = {  # each returns the final states and the right-hand-side evaluations (None: not reported)
        "taylor": lambda tol: _final(integrate(system, starts, 10.0, tol=tol)),
        "heyoka": lambda tol: (heyoka_direct(system, starts, 10.0, tol, batch=False), None),
        "heyoka batch": lambda tol: (heyoka_direct(system, starts, 10.0, tol, batch=True), None),
        "heyoka batch (kovrod integrate)": lambda tol: _final(integrate(system, starts, 10.0, tol=tol, method="heyoka")),
    }
    rows = []
    for tol in BATCH_TOLS:
        finals = {method: call(tol) for method, call in contenders.items()}  # compile (heyoka) outside the timing
        seconds = {method: math.inf for method in contenders}
        for _ in range(max(5, repeats)):  # round robin: every contender sees the same machine load
            for method, call in contenders.items():
                start = time.process_time()
                call(tol)
                seconds[method] = min(seconds[method], time.process_time() - start)
        for method, (final, evaluations) in finals.items():
            with mpmath.workdps(40):
                error = max(abs(mpmath.mpf(float(u)) - v) for state, exact in zip(final, ref)
                            for u, v in zip(state, exact))
            rows.append({"problem": name, "method": method, "precision": "double", "tol": f"{tol:.0e}",
                         "seconds": seconds[method], "evaluations": "" if evaluations is None else evaluations,
                         "steps": "", "error": float(error),
                         "drift": "", "note": f"{1e6 * seconds[method] / count:.1f} us CPU per trajectory"})
            print(_format(rows[-1]), flush=True)
    return rows


TARGET_REPEATS = 7


TARGET_RATIOS = (("built-in Taylor / heyoka scalar (direct)", "taylor", "heyoka scalar", 3.0),
                 ("built-in Taylor / heyoka batch (direct)", "taylor", "heyoka batch", None),
                 ("integrate(method='heyoka') / heyoka batch (direct)", "integrate heyoka", "heyoka batch", 1.10),
                 ("integrate(method='heyoka') / heyoka batch (direct, also reading the step counts)",
                  "integrate heyoka", "heyoka batch+steps", None))


def targets(count: int = 4096, tol: float = 1e-12, repeats: int = TARGET_REPEATS
            ) -> tuple[list[str], dict[str, tuple[float, float]]]:
    """The two per-trajectory targets of T2 alone, at ``count`` trajectories over [0, 10] and ``tol``.

    Five contenders, timed round robin in this one process (CPU time, ``time.process_time``), each
    ``repeats`` times: kovrod's batched float64 Taylor, heyoka's scalar integrator and its batch mode
    called directly (:func:`heyoka_direct`: heyoka's own API, the same equations, tolerance and end
    point, final states only; batch mode once more reading the step counts per group, which
    ``integrate`` reports), and ``integrate(method="heyoka")``.  Prints and returns the ratios
    built-in Taylor / heyoka scalar (target <= 3) and wrapper / heyoka batch direct (target <= 1.10,
    against the states-only call), of the best times and of the median times, and checks that the
    wrapper's final states and steps equal heyoka's batch mode called directly.  Returns the printed
    lines and ``ratio name -> (best, median)``.
    """
    system = static_system("1/2", 1)
    starts = random_starts(count)
    calls = {
        "taylor": lambda: integrate(system, starts, 10.0, tol=tol).final,
        "heyoka scalar": lambda: heyoka_direct(system, starts, 10.0, tol, batch=False),
        "heyoka batch": lambda: heyoka_direct(system, starts, 10.0, tol, batch=True),
        "heyoka batch+steps": lambda: heyoka_direct(system, starts, 10.0, tol, batch=True, steps=True)[0],
        "integrate heyoka": lambda: integrate(system, starts, 10.0, tol=tol, method="heyoka").final,
    }
    finals = {name: call() for name, call in calls.items()}  # compile outside the timing
    times = interleaved(calls, repeats)
    best = {name: min(values) for name, values in times.items()}
    median = {name: float(np.median(values)) for name, values in times.items()}
    import os

    lines = [f"{count} trajectories over [0, 10], tol {tol:.0e}, CPU time per trajectory, {repeats} interleaved "
             f"repeats (best / median); load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores:"]
    lines += [f"  {name:<18} {1e6 * best[name] / count:7.2f} / {1e6 * median[name] / count:7.2f} us"
              for name in calls]
    ratios = {what: (best[num] / best[den], median[num] / median[den]) for what, num, den, _ in TARGET_RATIOS}
    for what, _, _, target in TARGET_RATIOS:
        goal = "" if target is None else f" (target <= {target:.2f})"
        lines.append(f"  {what}: best {ratios[what][0]:.3f}, median {ratios[what][1]:.3f}{goal}")
    same = np.array_equal(finals["integrate heyoka"], finals["heyoka batch"])
    same_steps = np.array_equal(integrate(system, starts, 10.0, tol=tol, method="heyoka").steps,
                                heyoka_direct(system, starts, 10.0, tol, batch=True, steps=True)[1])
    gap = float(np.max(np.abs(finals["taylor"] - finals["heyoka scalar"])))
    lines.append(f"  wrapper final states and steps identical to heyoka batch direct: {same}, {same_steps}; "
                 f"max |taylor - heyoka scalar| = {gap:.1e}")
    return lines, ratios


def targets_in_processes(processes: int, count: int, repeats: int) -> None:
    """:func:`targets` in ``processes`` fresh interpreters, one after the other; each prints its lines,
    then the median over the processes of each ratio.

    The speed of heyoka's propagation shifts by up to 15% from one process to the next, with the
    memory layout and the call path (measured: byte-identical copies of one function differ in one
    process, and the faster of two call paths changes between processes), so one process's ratio
    can be off by as much; the median over several processes is the steadier figure.
    """
    import json
    import subprocess
    import sys

    runs = []
    for _ in range(processes):
        child = subprocess.run([sys.executable, __file__, "--targets", "--processes", "1", "--batch", str(count),
                                "--repeats", str(repeats)], capture_output=True, text=True, check=True)
        *shown, last = child.stdout.strip().splitlines()
        print("\n".join(shown), flush=True)
        runs.append(json.loads(last.removeprefix("ratios ")))
    print(f"median over {processes} processes (of the best / of the medians):")
    for what, _, _, target in TARGET_RATIOS:
        goal = "" if target is None else f" (target <= {target:.2f})"
        print(f"  {what}: {np.median([r[what][0] for r in runs]):.3f} / {np.median([r[what][1] for r in runs]):.3f}"
              f"{goal}")


def run(quick: bool = False, out: Path | None = None, repeats: int = 3, budget: float = 15.0,
        batch: int = 4096) -> list[dict[str, Any]]:
    """Run the benchmark; write the CSV (and PNG if matplotlib is there) to ``out``; return the rows."""
    s_long = 10 if quick else 100
    problems = [kovalevskaya(s_long), homoclinic(10), generic(s_long)]
    compile_times = warm_up()
    rows: list[dict[str, Any]] = []
    for problem in problems:
        ref = reference(problem)
        for method, dps, tol in contenders(quick):
            rows.append(measure(problem, ref, method, dps, tol, repeats, budget))
            print(_format(rows[-1]), flush=True)
    rows += target_odefun(budget, 20 if quick else 30)
    rows += batch_problem(256 if quick else batch, repeats)
    for name, seconds in compile_times.items():
        rows.append({"problem": "setup", "method": name, "precision": "", "tol": "", "seconds": seconds,
                     "evaluations": "", "steps": "", "error": "", "drift": "", "note": "excluded from the timings"})
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        with open(out / "work_precision.csv", "w", newline="") as handle:
            writer = csv.DictWriter(handle, FIELDS)
            writer.writeheader()
            writer.writerows(rows)
        try:
            from kovrod.plots.numerics import work_precision_figure
        except ImportError:  # matplotlib is optional
            pass
        else:
            work_precision_figure(rows, out / "work_precision.png")
    return rows


def _format(row: dict[str, Any]) -> str:
    error = f"{row['error']:.1e}" if isinstance(row["error"], float) else "-"
    drift = f"{row['drift']:.1e}" if isinstance(row["drift"], float) else "-"
    return (f"{row['problem']:<32} {row['method']:<22} {row['precision']:<10} {row['tol']:<6} "
            f"{row['seconds']:>9.4f} s  error {error:>8}  drift {drift:>8}  {row['note']}")


def ratios(rows: Sequence[dict[str, Any]]) -> list[str]:
    """The targets as ratios against their baselines, whichever way they fall."""
    lines = []
    t1 = {(r["method"], r["precision"]): r for r in rows if r["problem"].startswith("T1")}
    odefun = next((r for (method, _), r in t1.items() if method == "odefun"), None)
    for key in [k for k in t1 if k[0] == "taylor"]:
        if odefun is None:
            break
        taylor = t1[key]
        ratio = odefun["seconds"] / taylor["seconds"]
        over = " (odefun hit the time budget: a lower bound)" if odefun["note"] else ""
        lines.append(f"T1 time mpmath.odefun ({odefun['precision']}) / kovrod Taylor ({key[1]}), problem 1 on [0, 10]: "
                     f"{ratio:.1f}x{over}; errors {taylor['error']:.1e} (kovrod) vs "
                     f"{odefun['error'] or float('nan'):.1e} (odefun); target >= 10x")
    t2 = {r["method"]: r for r in rows if r["problem"].startswith("T2") and r["tol"] == "1e-12"}
    if len(t2) == 4:
        taylor, scalar, batch = t2["taylor"], t2["heyoka"], t2["heyoka batch"]
        wrapper = t2["heyoka batch (kovrod integrate)"]
        lines.append(f"T2 per-trajectory cost at tol 1e-12 ({taylor['problem'][3:]}), heyoka called directly: "
                     f"kovrod batched / heyoka scalar {taylor['seconds'] / scalar['seconds']:.2f} (target <= 3), "
                     f"kovrod batched / heyoka batch mode {taylor['seconds'] / batch['seconds']:.2f}; "
                     f"heyoka scalar / batch mode {scalar['seconds'] / batch['seconds']:.2f}; errors "
                     f"{taylor['error']:.1e} (kovrod), {scalar['error']:.1e} (scalar), {batch['error']:.1e} (batch)")
        lines.append(f"integrate(method='heyoka') / heyoka batch mode called directly: "
                     f"{wrapper['seconds'] / batch['seconds']:.3f} (wrapper overhead target <= 1.10)")
    return lines


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="a reduced run (seconds)")
    parser.add_argument("--publish", action="store_true", help="copy the CSV and PNG next to this script")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--budget", type=float, default=15.0, help="time budget per call, seconds")
    parser.add_argument("--batch", type=int, default=4096, help="trajectories of target T2")
    parser.add_argument("--out", type=Path, default=HERE / "results")
    parser.add_argument("--targets", action="store_true",
                        help="only the two T2 ratios at tol 1e-12 (--batch trajectories, 7 interleaved repeats)")
    parser.add_argument("--processes", type=int, default=1,
                        help="with --targets: repeat in this many fresh processes and print the medians")
    args = parser.parse_args(argv)
    start = time.perf_counter()
    if args.targets and args.processes > 1:
        targets_in_processes(args.processes, args.batch, args.repeats)
        return
    if args.targets:
        import json

        lines, measured = targets(args.batch, repeats=max(TARGET_REPEATS, args.repeats))
        print("\n".join(lines), flush=True)
        print("ratios " + json.dumps(measured))
        return
    rows = run(args.quick, args.out, args.repeats, args.budget, args.batch)
    for line in ratios(rows):
        print(line)
    print(f"total {time.perf_counter() - start:.0f} s; wrote {args.out / 'work_precision.csv'}")
    if args.publish:
        for suffix in (".csv", ".png"):
            source = args.out / f"work_precision{suffix}"
            if source.exists():
                shutil.copy(source, HERE / f"work_precision{suffix}")


if __name__ == "__main__":
    main()
