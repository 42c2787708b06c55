"""CPU time of the built-in Taylor engine at high precision against heyoka's ``real`` type called directly.

Problem: the generic Kovalevskaya orbit of ``benchmarks/work_precision.py`` (problem 1: (a, b) = (1/2, 1),
x0 = (1, 1/2, 1/5, 3/10, 1/10, 9/10)) over [0, ``--s-end``], at each of ``--digits`` with kovrod's default
tolerance ``10**-(digits - 2)`` for both.  Contenders, timed round robin in one process (CPU time,
``time.process_time``), ``--repeats`` rounds:

* ``taylor``: ``kovrod.numeric.integrate(system, x0, s_end, dps=digits)`` (the built-in engine, as a user
  calls it);
* ``heyoka real``: heyoka's ``taylor_adaptive`` with ``fp_type=heyoka.real`` at ``mpmath.mp.prec`` bits,
  built here from the System's right-hand sides by ``heyoka.from_sympy`` (not through kovrod's wrapper),
  compiled once outside the timing, then reset and propagated with ``propagate_until``.

Prints per precision the steps of both, the largest final-state difference, the best and median CPU times
and the ratio taylor / heyoka real (target <= 2.5, issue 28), with the load average and the machine.

    python benchmarks/high_precision.py --repeats 7
    python benchmarks/high_precision.py --digits 30 --s-end 100 --repeats 3
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
from collections.abc import Callable, Sequence
from typing import Any

import mpmath
import sympy as sp

from interleaved import interleaved  # benchmarks/interleaved.py: the script's folder is on sys.path
from kovrod.models.kirchhoff import static_system
from kovrod.numeric import integrate

START = (1, sp.Rational(1, 2), sp.Rational(1, 5), sp.Rational(3, 10), sp.Rational(1, 10), sp.Rational(9, 10))
TARGET = 2.5


def heyoka_real(digits: int, s_end: int) -> Callable[[], tuple[list[Any], int]]:
    """heyoka's ``real`` integrator on the derived system, compiled now; the returned call integrates the
    orbit from the start and returns the final state (as ``mpf``) and the steps taken."""
    import heyoka as hy

    system = static_system("1/2", 1)
    precision = mpmath.mp.prec
    variables = hy.make_vars(*[v.name for v in system.variables])
    mapping = dict(zip(system.variables, variables))
    equations = [(v, hy.from_sympy(f, mapping)) for v, f in zip(variables, system.rhs)]
    start = [hy.real(str(sp.Float(v, digits + 5)), precision) for v in START]
    ta = hy.taylor_adaptive(equations, start, tol=hy.real(f"1e-{digits - 2}", precision), fp_type=hy.real,
                            prec=precision)
    zero, end = hy.real(0, precision), hy.real(s_end, precision)

    def call() -> tuple[list[Any], int]:
        ta.time = zero
        ta.state[:] = start
        outcome = ta.propagate_until(end)
        return [mpmath.mpf(str(v)) for v in ta.state], int(outcome[3])

    return call


def measure(digits: int, s_end: int, repeats: int) -> list[str]:
    """The lines of one precision: steps, agreement, best / median CPU seconds and the ratio."""
    system = static_system("1/2", 1)
    with mpmath.workdps(digits):
        calls: dict[str, Callable[[], tuple[list[Any], int]]] = {
            "taylor": lambda: (lambda sol: (sol.final, int(sol.steps)))(integrate(system, list(START), s_end,
                                                                                     dps=digits)),
            "heyoka real": heyoka_real(digits, s_end),
        }
        results = {name: call() for name, call in calls.items()}  # compile and warm outside the timing
        times = interleaved(calls, repeats)
    gap = max(abs(u - v) for u, v in zip(results["taylor"][0], results["heyoka real"][0]))
    best = {name: min(values) for name, values in times.items()}
    median = {name: statistics.median(values) for name, values in times.items()}
    lines = [f"{digits} digits, tol 1e-{digits - 2}, [0, {s_end}]: steps taylor {results['taylor'][1]}, heyoka "
             f"{results['heyoka real'][1]}; max |final difference| {mpmath.nstr(gap, 3)}"]
    lines += [f"  {name:<12} best {1e3 * best[name]:8.2f} ms, median {1e3 * median[name]:8.2f} ms CPU"
              for name in calls]
    lines.append(f"  taylor / heyoka real: best {best['taylor'] / best['heyoka real']:.2f}, median "
                 f"{median['taylor'] / median['heyoka real']:.2f} (target <= {TARGET})")
    return lines


def main(argv: Sequence[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--digits", type=int, nargs="+", default=[30, 60])
    parser.add_argument("--s-end", type=int, default=10)
    parser.add_argument("--repeats", type=int, default=7)
    args = parser.parse_args(argv)
    print(f"{args.repeats} interleaved repeats; load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores, "
          f"{platform.processor() or platform.machine()}, Python {platform.python_version()}", flush=True)
    for digits in args.digits:
        print("\n".join(measure(digits, args.s_end, args.repeats)), flush=True)


if __name__ == "__main__":
    main()
