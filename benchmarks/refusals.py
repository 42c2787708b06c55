"""How fast bad input is refused: in process (CPU time) and on the command line (wall time), paired in one run.

In process, each refusal is timed against the anchor ``parse_number("1/2")`` called directly, interleaved;
on the command line, each refused command against ``python -c "import sympy"`` in fresh interpreters.
Medians and ratios are printed.  Before the digit bound, ``twistless --a 1e999`` ran for more than 5 minutes.

    python benchmarks/refusals.py --repeat 5
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time

from kovrod.core.system import adopt
from kovrod.models.kirchhoff import static_system
from kovrod.core.params import parse_number
from kovrod.core.errors import InputError

ROD = static_system("1/2", 1)
IN_PROCESS = {
    "parse_number('1e999')": lambda: parse_number("1e999"),
    "parse_number('1e99999999999')": lambda: parse_number("1e99999999999"),
    "parse_number(65-digit fraction)": lambda: parse_number("1" * 33 + "/" + "1" * 32),
    "adopt('k1**10**9')": lambda: adopt("k1**10**9", ROD),
    "adopt('9' * 1001)": lambda: adopt("9" * 1001, ROD),
}
COMMANDS = {
    "twistless --a 1e999": ["twistless", "--a", "1e999"],
    "static --a 1e-999": ["static", "--a", "1e-999"],
    "static --b \\u0663 (Arabic-Indic 3)": ["static", "--b", "\u0663"],
}


def cpu(call, times: int = 200) -> float:
    start = time.process_time()
    for _ in range(times):
        try:
            call()
        except InputError:
            pass
    return (time.process_time() - start) / times


def wall(command: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(command, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    anchor, cases = [], {name: [] for name in IN_PROCESS}
    for _ in range(args.repeat):
        anchor.append(cpu(lambda: parse_number("1/2")))
        for name, call in IN_PROCESS.items():
            cases[name].append(cpu(call))
    base = statistics.median(anchor)
    print(f"{'anchor parse_number(1/2)':36} {base * 1e6:9.1f} us")
    for name, values in cases.items():
        median = statistics.median(values)
        print(f"{name:36} {median * 1e6:9.1f} us   ratio {median / base:7.1f}")
    baseline, runs = [], {name: [] for name in COMMANDS}
    for _ in range(args.repeat):
        baseline.append(wall([sys.executable, "-c", "import sympy"]))
        for name, argv in COMMANDS.items():
            runs[name].append(wall([sys.executable, "-m", "kovrod.derive", *argv]))
    base = statistics.median(baseline)
    print(f"{'baseline python -c import sympy':36} {base:9.3f} s")
    for name, values in runs.items():
        median = statistics.median(values)
        print(f"{name:36} {median:9.3f} s    ratio {median / base:7.2f}")


if __name__ == "__main__":
    main()
