"""Matplotlib figures (optional extra ``plot``); one module per topic, one style for all.

matplotlib is imported inside the plotting functions only, so the symbolic
core never needs it.  Every figure function runs under the style file
:data:`STYLE` (:func:`styled`): the same text sizes, legends without frames
placed outside the data, reproducible SVG ids.

>>> STYLE.name
'kovrod.mplstyle'
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

#: The matplotlib style file of every kovrod figure.
STYLE = Path(__file__).with_name("kovrod.mplstyle")

F = TypeVar("F", bound=Callable[..., Any])


def styled(function: F) -> F:
    """Decorate a figure function: it runs under :data:`STYLE` (``matplotlib.style.context``).

    >>> @styled
    ... def size():
    ...     import matplotlib
    ...     return matplotlib.rcParams["legend.fontsize"]
    >>> size()
    8.0
    """
    @functools.wraps(function)
    def run(*args: Any, **kwargs: Any) -> Any:
        import matplotlib
        import matplotlib.style

        with matplotlib.style.context(STYLE):
            result = function(*args, **kwargs)
            # A notebook's inline backend, loaded with the first figure (here, inside the context), turns
            # ``interactive`` on; leaving the context would turn it off, and the later figures would not show.
            interactive = matplotlib.is_interactive()
        matplotlib.interactive(interactive)
        return result
    return run  # type: ignore[return-value]


__all__ = ["STYLE", "styled"]
