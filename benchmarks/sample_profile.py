"""Where a ``python -m kovrod.derive`` command spends its CPU time: a sampling profile (no tracing overhead).

A CPU-time interval timer (``ITIMER_PROF``) interrupts the command every 5 ms
and the Python stack is recorded: the share of samples in which a function is
on the stack (inclusive), the innermost function and line (self: time in that
line, including the flint or sympy calls it makes from C), and the share by
package (``sympy``, ``mpmath``; kovrod's own files, with the flint calls they
make, are counted under ``kovrod``).  cProfile's per-call overhead inflates the
many small Python calls of the search by 2-3x; sampling does not.

    python benchmarks/sample_profile.py search --weight 8 > /dev/null     # the table goes to stderr
"""

from __future__ import annotations

import collections
import runpy
import signal
import sys
from types import FrameType

INTERVAL = 0.005
inclusive: collections.Counter[str] = collections.Counter()
innermost: collections.Counter[str] = collections.Counter()
packages: collections.Counter[str] = collections.Counter()


def _package(filename: str) -> str:
    """The package a source file belongs to: ``kovrod``, a site-packages top-level name, or ``other``."""
    if "/kovrod/" in filename:
        return "kovrod"
    return filename.split("site-packages/")[-1].split("/")[0] if "site-packages/" in filename else "other"


def _sample(_signal: int, frame: FrameType | None) -> None:
    """Record one sample: every function on the stack once, the innermost line, its package."""
    if frame is None:
        return
    code = frame.f_code
    innermost[f"{code.co_filename.split('/')[-1]}:{code.co_name}:{frame.f_lineno}"] += 1
    packages[_package(code.co_filename)] += 1
    seen = set()
    while frame is not None:
        key = f"{frame.f_code.co_filename.split('/')[-1]}:{frame.f_code.co_name}"
        if key not in seen:
            inclusive[key] += 1
            seen.add(key)
        frame = frame.f_back


def main(argv: list[str]) -> None:
    """Run ``python -m kovrod.derive *argv`` under the sampling timer and print the shares to stderr."""
    signal.signal(signal.SIGPROF, _sample)
    signal.setitimer(signal.ITIMER_PROF, INTERVAL, INTERVAL)
    sys.argv = ["kovrod.derive", *argv]
    try:
        runpy.run_module("kovrod.derive", run_name="__main__")
    except SystemExit:
        pass
    finally:
        signal.setitimer(signal.ITIMER_PROF, 0, 0)
    total = max(1, sum(packages.values()))
    print(f"{total} samples of {INTERVAL * 1000:.0f} ms CPU", file=sys.stderr)
    for title, counter, rows in (("by package (self)", packages, 8), ("inclusive", inclusive, 50),
                                 ("self, by line", innermost, 30)):
        print(title, file=sys.stderr)
        for key, count in counter.most_common(rows):
            print(f"{100 * count / total:6.1f} %  {key}", file=sys.stderr)


if __name__ == "__main__":
    main(sys.argv[1:])
