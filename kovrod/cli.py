"""What the command lines share: one-line argument errors, strict numbers, atomic writes.

>>> number("--a", "1/2")
1/2
>>> number("--a", "x")
Traceback (most recent call last):
...
kovrod.params.InputError: --a: expected an exact number such as 2, 1/2 or 0.25, got 'x'
"""

from __future__ import annotations

import argparse
import os
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import IO, NoReturn

import sympy as sp

from kovrod.params import InputError, parse_number


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors are one line (``prog: error: ...``) and exit 2."""

    def error(self, message: str) -> NoReturn:
        self.exit(2, f"{self.prog}: error: {message}\n")


def number(option: str, text: str) -> sp.Rational:
    """Parse the value of ``option`` exactly (:func:`kovrod.params.parse_number`), naming the option on error."""
    try:
        return parse_number(text)
    except InputError as error:
        raise InputError(f"{option}: {error}") from None


def write_atomic(path: Path, write: Callable[[IO[bytes]], None]) -> None:
    """Write ``path`` through a temporary file and a rename: never a half-written file.

    The folder is created if needed; the file gets the permissions of a plain
    ``open`` (``0o666`` less the umask), not ``mkstemp``'s private ``0o600``.
    """
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "wb") as stream:
            write(stream)
        mask = os.umask(0)
        os.umask(mask)
        os.chmod(temporary, 0o666 & ~mask)
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


__all__ = ["Parser", "number", "write_atomic"]
