"""What the command lines share: one-line errors, exit statuses, strict numbers, atomic writes.

Exit statuses of every kovrod command: :data:`DONE` (0), :data:`UNDECIDED` (1: a check undecided or a
witness disagreeing; for ``chaosmap`` an interruption), :data:`BAD_INPUT` (2),
:data:`NUMERICAL_FAILURE` (3: valid input, but a computation could not be finished), :data:`OS_ERROR`
(4: the system refused, e.g. ``--out`` on a full disk or without permission) and :data:`INTERRUPTED`
(130: ``derive`` stopped by Ctrl-C or SIGTERM).

>>> number("--a", "1/2")
1/2
>>> number("--a", "x")
Traceback (most recent call last):
...
kovrod.core.errors.InputError: --a: expected an exact number such as 2, 1/2 or 0.25, got 'x'
"""

from __future__ import annotations

import argparse
import glob
import os
import re
import stat
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import IO, NoReturn

import sympy as sp

from kovrod.core.params import parse_number
from kovrod.core.errors import InputError


DONE, UNDECIDED, BAD_INPUT, NUMERICAL_FAILURE, OS_ERROR, INTERRUPTED = 0, 1, 2, 3, 4, 130

def one_line(text: str) -> str:
    r"""``text`` with its whitespace (newlines included) collapsed: a message on one line.

    >>> one_line("at s = 1.5\n  tighten tol")
    'at s = 1.5 tighten tol'
    """
    return " ".join(str(text).split())


def numerical_failure(prog: str, where: str, error: BaseException) -> str:
    """The one line for a computation that could not be finished: what, where (``s`` reached), what to change.

    >>> from kovrod.core.errors import NumericalError
    >>> numerical_failure("derive", "target chaos", NumericalError("step size underflow; raise dps", reached=2.5))
    'derive: numerical failure in target chaos (stopped at s = 2.5): step size underflow; raise dps'
    """
    reached = getattr(error, "reached", None)
    message = one_line(str(error))
    at = f" (stopped at s = {reached})" if reached is not None and "s =" not in message else ""
    return f"{prog}: numerical failure in {where}{at}: {message}"


def shadowed_package() -> str | None:
    """Why ``kovrod`` is not the installed package, or ``None`` when it is.

    Run from a folder that holds a clone named ``kovrod``, Python finds that folder (it has no
    ``__init__.py``) before the installed package and imports it as an empty namespace package: an
    editable install (``pip install -e``) puts its import hook after the search of the current folder.
    """
    import kovrod

    if getattr(kovrod, "__file__", None) is not None:
        return None
    folders = ", ".join(list(getattr(kovrod, "__path__", [])))
    return (f"the folder {folders} (a clone of kovrod?) hides the installed kovrod package: run from another "
            "folder or from inside the clone, or install with "
            "'pip install -e <clone> --config-settings editable_mode=compat'")


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line (``prog: error: ...``) and exit 2.

    A value that starts with a minus sign and a digit (``--a -1/3``, ``--b -.5``) is read as the
    option's value, not as an unknown option, so that it meets the option's own rule ("a must be
    positive"); argparse's own pattern knows only ``-2`` and ``-0.5``.  No kovrod option name
    starts with a digit.

    >>> parser = Parser(prog="demo")
    >>> _ = parser.add_argument("--a")
    >>> parser.parse_args(["--a", "-1/3"]).a
    '-1/3'
    """

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self._negative_number_matcher = re.compile(r"^-\.?\d")

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message}\n")


def number(option: str, text: str) -> sp.Rational:
    """Parse the value of ``option`` exactly (:func:`kovrod.core.params.parse_number`), naming the option on error."""
    try:
        return parse_number(text)
    except InputError as error:
        raise InputError(f"{option}: {error}") from None


def write_atomic(path: Path, write: Callable[[IO[bytes]], None]) -> None:
    """Write ``path`` through a temporary file and a rename: never a half-written file (:func:`write_all`)."""
    write_all({path: write})


def write_all(files: dict[Path, Callable[[IO[bytes]], None]]) -> None:
    """Write every file to a temporary next to it first, then rename them all: a failure (a full disk, a
    signal turned into an exception) before the renames replaces none of them, and no temporary is left.

    The folders are created if needed.  A file that exists keeps its permissions; a new one gets those of a
    plain ``open`` (``0o666`` less the umask), not ``mkstemp``'s private ``0o600``.  Temporaries that a
    killed run left behind (``.<name>.*.tmp``, for the names written) are removed first.
    """
    mask = os.umask(0)
    os.umask(mask)
    temporaries: dict[Path, str] = {}
    try:
        for path, write in files.items():
            path.parent.mkdir(parents=True, exist_ok=True)
            for stale in path.parent.glob(f".{glob.escape(path.name)}.*.tmp"):
                stale.unlink(missing_ok=True)
            handle, temporaries[path] = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
            with os.fdopen(handle, "wb") as stream:
                write(stream)
            try:
                mode = stat.S_IMODE(path.stat().st_mode)
            except FileNotFoundError:
                mode = 0o666 & ~mask
            os.chmod(temporaries[path], mode)
        for path in files:
            os.replace(temporaries.pop(path), path)
    finally:
        for temporary in temporaries.values():
            Path(temporary).unlink(missing_ok=True)


__all__ = ["BAD_INPUT", "DONE", "INTERRUPTED", "NUMERICAL_FAILURE", "OS_ERROR", "UNDECIDED", "Parser", "number",
           "numerical_failure", "one_line", "shadowed_package", "write_all", "write_atomic"]
