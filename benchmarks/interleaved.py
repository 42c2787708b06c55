"""CPU times of several calls taken in turn, round after round (the machines are shared and noisy: a ratio of
calls timed side by side in one run is what these benchmarks report).

>>> times = interleaved({"sum": lambda: sum(range(1000)), "len": lambda: len("abc")}, repeats=3)
>>> sorted(times), [len(values) for values in times.values()]
(['len', 'sum'], [3, 3])
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any


def interleaved(calls: dict[str, Callable[[], Any]], repeats: int,
                before: Callable[[], Any] | None = None) -> dict[str, list[float]]:
    """``name -> [CPU seconds of each round]``: every call once per round, in order, ``before()`` (untimed, e.g.
    clearing a cache) ahead of each."""
    times: dict[str, list[float]] = {name: [] for name in calls}
    for _ in range(repeats):
        for name, call in calls.items():
            if before is not None:
                before()
            start = time.process_time()
            call()
            times[name].append(time.process_time() - start)
    return times
