"""A long fuzz run over the adoption boundary and the checks (issue 22), outside the test suite.

Draws ``--inputs`` hostile and valid inputs (texts, sympy trees, the listed hostile texts and
non-functions) from the strategies of ``tests/boundary_inputs.py`` and passes each to every entry
point there (conservation, involution, bracket, independence, level, weighted degree, canonical, tex,
adopt, params), in a scratch working directory.  Each call is classified by that file's independent
judge; the figures printed are: inputs tried, calls, verdicts, refusals (one InputError), hangs (over
``--seconds``), tracebacks (any other exception), false verdicts (a "proved" for what is not a finite
function, a proof contradicted by sympy's own derivative at random points, a refutation whose witness
does not refute) and code executions (a canary file created).  The draw is derandomised and the hash
seed fixed (the script restarts itself with ``PYTHONHASHSEED=0``): reruns print the same figures.

    python benchmarks/fuzz_boundary.py --inputs 3000
"""

from __future__ import annotations

import argparse
import collections
import os
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tests"))

from boundary_inputs import CANARY, CHECKS, hostile, judge  # noqa: E402
from hypothesis import HealthCheck, Phase, given, settings  # noqa: E402


def _key(value: object) -> str:
    try:
        return repr(value)
    except ValueError:  # an integer too long to print
        return f"<a {type(value).__name__} too large to print>"


def _shown(value: object) -> str:
    return repr(_key(value)[:100])


def main() -> None:
    if os.environ.get("PYTHONHASHSEED") != "0":  # set iteration order is part of what is drawn: fix it
        os.execve(sys.executable, [sys.executable, *sys.argv], {**os.environ, "PYTHONHASHSEED": "0"})
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--inputs", type=int, default=3000, help="inputs to draw (each goes to every entry point)")
    parser.add_argument("--seconds", type=float, default=10.0, help="a call longer than this is a hang")
    parser.add_argument("--show", type=int, default=20, help="failures to print")
    options = parser.parse_args()

    counts: collections.Counter[str] = collections.Counter()
    failures: list[str] = []
    seen: set[str] = set()
    start = time.process_time()

    with tempfile.TemporaryDirectory() as where:
        os.chdir(where)

        @settings(max_examples=options.inputs, deadline=None, derandomize=True, database=None,
                  phases=[Phase.generate], suppress_health_check=list(HealthCheck))
        @given(value=hostile)
        def run(value: object) -> None:
            counts["inputs"] += 1
            seen.add(_key(value))
            for name in CHECKS:
                outcome = judge(name, value, options.seconds)
                counts["calls"] += 1
                kind = outcome.split(":")[0]
                counts[kind] += 1
                if Path(CANARY).exists():
                    counts["code executions"] += 1
                    failures.append(f"code execution: {name}({_shown(value)})")
                    Path(CANARY).unlink()
                if kind not in ("verdict", "refused"):
                    failures.append(f"{outcome}: {name}({_shown(value)})")

        run()

    print(f"inputs tried: {counts['inputs']} ({len(seen)} distinct), calls: {counts['calls']}")
    for kind in ("verdict", "refused", "hang", "traceback", "false verdict", "code executions"):
        print(f"{kind}: {counts[kind]}")
    for line in failures[: options.show]:
        print("  " + line)
    print(f"cpu seconds: {time.process_time() - start:.0f}", file=sys.stderr)


if __name__ == "__main__":
    main()
