"""CPU time of ``python -m kovrod.derive`` against ``python -c "import sympy"``, paired in one run.

Each command runs ``--repeat`` times, interleaved with the baseline, in fresh
interpreters; its CPU time (user + system of the child, from ``getrusage``)
is recorded.  The medians and their ratio to the baseline are printed and
written to ``benchmarks/results/derive_speed.csv``.  On a shared machine CPU
time is steadier than wall time, and the ratio is the figure of merit.

    python benchmarks/derive_speed.py --repeat 5                      # the default targets
    python benchmarks/derive_speed.py --repeat 5 --default-only       # only the default run (symbolic)
    python benchmarks/derive_speed.py --repeat 3 --search             # also search --weight 7, 8 and painleve
    python benchmarks/derive_speed.py --repeat 3 --search-only        # only search --weight 7 and 8
    python benchmarks/derive_speed.py --repeat 3 --nonintegrability   # the Morales-Ramis target
    python benchmarks/derive_speed.py --repeat 5 --painleve           # painleve alone (with the baseline)
    python benchmarks/derive_speed.py --repeat 3 --search-only --compare /tmp/old   # also each case on the
                                                                      # kovrod tree in /tmp/old, interleaved

The load average and the machine are printed with the figures (quote them with the ratios).

Targets (issue 13): the default run <= 3x the baseline; ``search --weight 7``
<= 15 s and ``--weight 8`` <= 60 s over the whole plane; ``painleve`` <= 5 s.
Targets (issue 28): ``search --a 1/2 --b 1 --weight 9`` <= 2x the baseline; ``--weight 8`` over the plane
<= 15 s CPU.
Targets (issue 17): ``nonintegrability`` at a rational point <= 10 s, the symbolic
exceptional set <= 120 s; the anchor ``obstruction(model)`` (what ``classify``
calls) is timed directly in its own interpreter.
"""

from __future__ import annotations

import argparse
import csv
import os
import platform
import resource
import statistics
import subprocess
import sys
from pathlib import Path

BASELINE = ("import sympy", [sys.executable, "-c", "import sympy"])


def derive(*argv: str) -> list[str]:
    return [sys.executable, "-m", "kovrod.derive", *argv]


DEFAULT = "default targets (symbolic)"
CASES = {
    "static integrals (1/2, 1)": derive("static", "integrals", "--a", "1/2", "--b", "1"),
    DEFAULT: derive(),
    "default targets (1/2, 1)": derive("--a", "1/2", "--b", "1"),
    "classify (3/10, 3/5)": derive("classify", "--a", "3/10", "--b", "3/5"),
    "classify (1/4, 1)": derive("classify", "--a", "1/4", "--b", "1"),
    "classify (1/2, 1)": derive("classify", "--a", "1/2", "--b", "1"),
}
HEAVY = {
    "search --weight 7 (plane)": derive("search", "--weight", "7"),
    "search --weight 8 (plane)": derive("search", "--weight", "8"),
    "search --weight 9 (1/2, 1)": derive("search", "--a", "1/2", "--b", "1", "--weight", "9"),
    "painleve (plane)": derive("painleve"),
}
PAINLEVE = "painleve (plane)"
NONINTEGRABILITY = {
    "obstruction(1/3, 1) (anchor)": [sys.executable, "-c",
                                     "from kovrod.analysis.nonintegrability import obstruction; from kovrod.models.static import StaticRod; "
                                     "obstruction(StaticRod('1/3', 1))"],
    "nonintegrability (1/3, 1), text": derive("nonintegrability", "--a", "1/3", "--b", "1"),
    "nonintegrability (1/2, 1), json": derive("nonintegrability", "--a", "1/2", "--b", "1", "--format", "json"),
    "nonintegrability (3/7, 5/11), latex": derive("nonintegrability", "--a", "3/7", "--b", "5/11", "--format", "latex"),
    "nonintegrability exceptional set, json": derive("nonintegrability", "--format", "json"),
}


# The children run as an installed package does: with Python's bytecode cache (a session may switch it off
# with PYTHONDONTWRITEBYTECODE, which makes every run compile kovrod's source again, ~0.05 s).  One untimed
# warm-up run of each command writes the cache, so neither kovrod nor the baseline pays for compiling.
ENV = {name: value for name, value in os.environ.items() if name != "PYTHONDONTWRITEBYTECODE"}


def cpu(command: list[str], tree: str | None = None) -> float:
    """CPU seconds (user + system) of one run of ``command`` in a child process (kovrod from ``tree`` if given).

    A tree's children also run in it: ``python -m`` puts the working directory first on the path, so a
    child started in a kovrod checkout would import that checkout's kovrod whatever ``PYTHONPATH`` says.
    """
    env = ENV if tree is None else {**ENV, "PYTHONPATH": tree}
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run(command, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env, cwd=tree)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    return (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--search", action="store_true", help="also time search --weight 7, 8 and painleve")
    parser.add_argument("--painleve", action="store_true", help="time only painleve over the plane (and the baseline)")
    parser.add_argument("--nonintegrability", action="store_true", help="also time the nonintegrability target")
    parser.add_argument("--search-only", action="store_true", help="time only search --weight 7 and 8 (plane)")
    parser.add_argument("--default-only", action="store_true", help="time only the default run (and the baseline)")
    parser.add_argument("--compare", metavar="DIR", help="also run each case with kovrod from the tree DIR")
    parser.add_argument("--out", default=str(Path(__file__).parent / "results" / "derive_speed.csv"))
    args = parser.parse_args()
    commands = {BASELINE[0]: BASELINE[1], **CASES, **(HEAVY if args.search else {}),
                **(NONINTEGRABILITY if args.nonintegrability else {})}
    if args.painleve or args.search_only:  # only the chosen heavy cases, with the baseline
        commands = {BASELINE[0]: BASELINE[1], **{name: command for name, command in HEAVY.items()
                                                 if (args.painleve and name == PAINLEVE)
                                                 or (args.search_only and name.startswith("search"))}}
    if args.default_only:
        commands = {BASELINE[0]: BASELINE[1], DEFAULT: CASES[DEFAULT]}
    runs = {name: (command, None) for name, command in commands.items()}
    if args.compare:
        runs.update({f"{name} [{args.compare}]": (command, args.compare) for name, command in commands.items()
                     if name != BASELINE[0]})
    print(f"{platform.machine()} {platform.processor() or platform.platform()}, {os.cpu_count()} cores, "
          f"load average {os.getloadavg()[0]:.2f} at the start", flush=True)
    times: dict[str, list[float]] = {name: [] for name in runs}
    for command, tree in runs.values():  # the warm-up: bytecode written, not timed
        cpu(command, tree)
    for _ in range(args.repeat):
        for name, (command, tree) in runs.items():
            if name != BASELINE[0]:  # the baseline is measured beside every case, not once per round
                times[BASELINE[0]].append(cpu(BASELINE[1]))
            times[name].append(cpu(command, tree))
    base = statistics.median(times[BASELINE[0]])
    rows = []
    for name, values in times.items():
        median = statistics.median(values)
        rows.append({"case": name, "cpu_median_s": f"{median:.3f}", "cpu_min_s": f"{min(values):.3f}",
                     "ratio_to_import_sympy": f"{median / base:.2f}"})
        print(f"{name:40} CPU median {median:7.3f} s   min {min(values):7.3f} s   ratio {median / base:6.2f}")
    print(f"load average {os.getloadavg()[0]:.2f} at the end")
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.open("w", newline="") as stream:
        writer = csv.DictWriter(stream, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


if __name__ == "__main__":
    main()
