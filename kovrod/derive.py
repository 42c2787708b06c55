"""The command line: ``python -m kovrod.derive [TARGET ...] [options]``.

Each target is a function ``report(query) -> Report`` in its own module of
:mod:`kovrod.targets`, imported only when the target runs.  With no target, every default target runs.

Exit status: 0 when every check is decided (proved or refuted) and its mpmath
witness agrees; 1 when a check is undecided or a witness disagrees; 2 for
bad input (a message on one line, nothing executed); 3 when valid input meets a
numerical failure (an integration that could not be finished: one line saying
what, where and what to change); 4 when the system refuses (``--out`` on a full
disk or without permission: no file replaced); 130 when interrupted (Ctrl-C or
SIGTERM: one line).  Options that no chosen target uses are noted
on standard error in one line.

>>> parse_args(["static", "--a", "1/2"]).a
'1/2'
"""

from __future__ import annotations

import argparse
import gc
import importlib
import os
import signal
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING

from kovrod.core.progress import progress
from kovrod.cli import (BAD_INPUT, DONE, INTERRUPTED, NUMERICAL_FAILURE, OS_ERROR, UNDECIDED, Parser, number,
                        numerical_failure, shadowed_package, write_all)
from kovrod.core.errors import InputError, NumericalError
from kovrod.targets import DESCRIPTIONS, OPTIONS, TARGETS, tagged
from kovrod.core.version import __version__
from kovrod.report.model import Query
from kovrod.core.params import positive, seconds, speed, weight
from kovrod.core.symbols import a, b
from kovrod.report.references import bibtex

if TYPE_CHECKING:
    from kovrod.report.model import Query, Report

SUFFIX = {"text": "txt", "json": "json", "latex": "tex"}

def _parser() -> argparse.ArgumentParser:

    width = max(map(len, TARGETS))
    listed = [f"  {name.ljust(width)}  {DESCRIPTIONS[name]}" + ("" if default else " (explicit)")
              for name, (_, default) in TARGETS.items()]
    parser = Parser(
        prog="python -m kovrod.derive",
        description="Derive and check the Kirchhoff rod systems of Goriely & Nizette.",
        epilog="targets (with none given, every target not marked explicit runs):\n" + "\n".join(listed),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("targets", nargs="*", metavar="TARGET", help="what to derive (default: all default targets)")
    parser.add_argument("--a", help="stiffness ratio a, an exact number such as 1/2 or 0.25 (default: symbolic)")
    parser.add_argument("--b", help="stiffness ratio b (default: symbolic)")
    parser.add_argument("--c", help="wave speed c for the waves target (default: symbolic)")
    parser.add_argument("--branch", choices=("binormal", "normal"), help="twistless branch for the stability target "
                        "(default: normal)")
    parser.add_argument("--nu", help="decay rate of the sech wave for the stability target (default 1/2)")
    parser.add_argument("--tau", help="twist of the sech wave for the stability target (default 1/3)")
    parser.add_argument("--weight", help="weighted degree for the search and classify targets, an integer from 1 "
                        "to 9 at a point, to 8 over a line or the plane")
    parser.add_argument("--budget", help="CPU seconds for the numerical part of classify, an exact number (default 5)")
    parser.add_argument("--format", choices=sorted(SUFFIX), default="text", help="output format (default: text)")
    parser.add_argument("--out", help="write the output into this folder instead of standard output")
    parser.add_argument("--cite", action="store_true",
                        help="print the BibTeX of the references behind the targets' methods instead of running them")
    parser.add_argument("--version", action="version", version=f"kovrod {__version__}")
    return parser


def parse_args(argv: Sequence[str]) -> argparse.Namespace:
    """Parse the command line (no parameter text is interpreted here)."""
    return _parser().parse_args(list(argv))


def _query(args: argparse.Namespace) -> "Query":

    rules = {"a": lambda v: positive(v, "a", a), "b": lambda v: positive(v, "b", b), "c": speed}
    values = {}
    for name, rule in rules.items():
        text = getattr(args, name)
        values[name] = None if text is None else number(f"--{name}", text)
        try:
            rule(values[name])
        except InputError as error:  # the option named, as for a number that does not parse
            raise InputError(f"--{name}: {error}") from None
    budget = None if args.budget is None else seconds(number("--budget", args.budget), "--budget")
    at_point = values["a"] is not None and values["b"] is not None
    degree = None if args.weight is None else weight(args.weight, at_point, "--weight")
    wave = {name: None if getattr(args, name) is None else number(f"--{name}", getattr(args, name))
            for name in ("nu", "tau")}
    return Query(weight=degree, budget=budget, branch=args.branch, **values, **wave)


def _note_unused(args: argparse.Namespace, names: list[str]) -> None:
    """One line on standard error naming the given options that none of ``names`` uses."""
    used = {option for name in names for option in OPTIONS.get(name, ())}
    every = dict.fromkeys(option for options in OPTIONS.values() for option in options)
    unused = [f"--{option}" for option in every if getattr(args, option) is not None and option not in used]
    if unused:
        users = [n for n in TARGETS if set(OPTIONS.get(n, ())) & {u[2:] for u in unused}]
        verb = "is" if len(unused) == 1 else "are"
        print(f"python -m kovrod.derive: note: {', '.join(unused)} {verb} not used by {', '.join(names)} and "
              f"ignored (used by: {', '.join(users) or 'no target'})", file=sys.stderr)


def _write(folder: Path, output: str, reports: list[Report], fmt: str) -> list[Path]:
    """``kovrod.<suffix>`` in ``folder``, and with LaTeX one fragment per target; returns the paths written."""
    files = {f"kovrod.{SUFFIX[fmt]}": output}
    if fmt == "latex":
        from kovrod.report.latex import fragment, style

        note = "% A kovrod fragment: \\usepackage{kovrod} in the preamble (kovrod.sty, written beside it).\n"
        files.update({f"{report.target}.tex": note + fragment(report) for report in reports})
        files["kovrod.sty"] = style()
    write_all({folder / name: (lambda stream, text=text: stream.write(text.encode("utf-8")))
               for name, text in files.items()})
    return [folder / name for name in files]


def _writable(folder: Path) -> None:
    """Create ``folder`` if needed and write and remove a temporary file in it (raises ``OSError`` if that fails)."""
    import tempfile

    folder.mkdir(parents=True, exist_ok=True)
    handle, name = tempfile.mkstemp(dir=folder, prefix=".kovrod-probe.", suffix=".tmp")
    os.close(handle)
    os.unlink(name)


def run(argv: Sequence[str]) -> int:
    """Run the command; return the exit status."""
    if (problem := shadowed_package()) is not None:
        print(f"python -m kovrod.derive: error: {problem}", file=sys.stderr)
        return BAD_INPUT
    args = parse_args(argv)
    names = args.targets or [n for n, (_, default) in TARGETS.items() if default]
    unknown = [n for n in names if n not in TARGETS]
    if unknown:
        print(f"python -m kovrod.derive: error: unknown target {unknown[0]!r}; expected one of: "
              + ", ".join(TARGETS), file=sys.stderr)
        return BAD_INPUT
    try:
        query = _query(args)
    except InputError as error:  # refused before anything heavy is imported
        print(f"python -m kovrod.derive: error: {error}", file=sys.stderr)
        return BAD_INPUT
    if args.cite:  # after the options are checked, as for a run

        sys.stdout.write(bibtex(dict.fromkeys(names)))
        return DONE
    if args.out is not None:  # before any computation: a folder that cannot be written is said at once
        if not args.out.strip():
            print("python -m kovrod.derive: error: --out needs a folder name", file=sys.stderr)
            return BAD_INPUT
        try:
            _writable(Path(args.out))
        except OSError as error:
            print(f"python -m kovrod.derive: error: cannot write into {args.out} (no file replaced): "
                  f"{error.strerror or error}", file=sys.stderr)
            return OS_ERROR
    _note_unused(args, list(dict.fromkeys(names)))
    try:
        reports = []
        for name in progress(list(dict.fromkeys(names)), "target"):
            reports.append(tagged(importlib.import_module(TARGETS[name][0]).report(query)))
    except InputError as error:
        print(f"python -m kovrod.derive: error: {error}", file=sys.stderr)
        return BAD_INPUT
    except NumericalError as error:
        print(numerical_failure("python -m kovrod.derive", f"target {name}", error), file=sys.stderr)
        return NUMERICAL_FAILURE
    from kovrod.report.formats import render

    output = render(reports, args.format)
    if args.out is not None:
        try:
            written = _write(Path(args.out), output, reports, args.format)
        except OSError as error:
            print(f"python -m kovrod.derive: error: cannot write into {args.out} (no file replaced): "
                  f"{error.strerror or error}", file=sys.stderr)
            return OS_ERROR
        sys.stdout.write("".join(f"wrote {path}\n" for path in written))
    else:
        sys.stdout.write(output)
    checks = [check for report in reports for check in report.checks]
    return DONE if all(c.status != "undecided" and c.consistent for c in checks) else UNDECIDED


def main() -> None:
    """Entry point of ``python -m kovrod.derive``."""
    # sympy trees hold almost no reference cycles: the cyclic collector's passes over the growing heap
    # cost a few % of the default run's CPU and free next to nothing (~5 MB more at peak when they are
    # rare).  They are made rare, not switched off, so that long runs (search, chaos) stay bounded.
    gc.set_threshold(100_000, 50, 1000)
    signal.signal(signal.SIGTERM, _terminated)   # a kill runs the same clean-up as Ctrl-C (no .tmp left)
    try:
        status = run(sys.argv[1:])
    except KeyboardInterrupt:
        print("python -m kovrod.derive: interrupted; no --out file was replaced in part", file=sys.stderr)
        status = INTERRUPTED
    raise SystemExit(status)


def _terminated(signum: int, frame: object) -> None:
    raise KeyboardInterrupt


if __name__ == "__main__":
    main()
