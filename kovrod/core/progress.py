"""A progress bar for long loops, on standard error when it is a terminal (tqdm), silent otherwise."""

from __future__ import annotations

import sys
from collections.abc import Callable, Iterator, Sequence
from typing import TypeVar

T = TypeVar("T")


def progress(items: Sequence[T], unit: str, label: Callable[[T], str] = str) -> Sequence[T] | Iterator[T]:
    """``items``, with a progress bar on standard error naming each (``label``) when it is a terminal (tqdm);
    the items themselves, silently, otherwise (logs and pipes get no carriage returns).

    >>> progress(["static"], "target")     # standard error is not a terminal under doctest
    ['static']
    """
    if not sys.stderr.isatty():
        return items
    import shutil

    from tqdm import tqdm

    # get_terminal_size falls back to 80 columns where the terminal reports none (tqdm would draw nothing).
    bar = tqdm(items, file=sys.stderr, unit=unit, leave=False, ncols=shutil.get_terminal_size().columns)

    def each() -> Iterator[T]:
        for item in bar:
            bar.set_description(label(item))
            yield item
    return each()


__all__ = ["progress"]
