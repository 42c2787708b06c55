"""Figures of the numerics: work-precision diagrams (error against wall time and against work).

matplotlib is imported inside the functions only (extra ``plot``).

>>> family({"method": "heyoka", "precision": "30 digits"})
'heyoka real'
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from kovrod.plots import styled

_STYLE = {"taylor double": ("C0", "o", "-"), "taylor mpmath": ("C0", "s", "--"), "dop853 double": ("C2", "^", "-"),
          "heyoka double": ("C1", "o", "-"), "heyoka real": ("C1", "s", "--"), "odefun mpmath": ("C3", "D", "--"),
          "heyoka batch double": ("C4", "v", "-"), "heyoka batch (kovrod integrate) double": ("C4", "x", ":")}


def family(row: Mapping[str, Any]) -> str:
    """The curve a benchmark row belongs to: method and number type (``double``, ``mpmath``, ``real``)."""
    if row["precision"] == "double":
        return f"{row['method']} double"
    return f"{row['method']} {'real' if row['method'] == 'heyoka' else 'mpmath'}"


def _number(value: Any) -> float | None:
    try:
        number = float(value)
    except (TypeError, ValueError):
        return None
    return number if number > 0 else None


@styled
def work_precision_figure(rows: Sequence[Mapping[str, Any]], path: str | Path | None = None) -> Any:
    """Error against seconds (left) and against right-hand-side evaluations (right), one row per problem.

    ``rows`` are the benchmark's CSV rows (``problem``, ``method``, ``precision``, ``seconds``,
    ``evaluations``, ``error``); target and setup rows are skipped, as are runs without an error
    (over their time budget).  Points are joined in row order (the tolerance sweep).  A zero error
    (below the reference's own digits) is drawn at 1e-60.  Returns the matplotlib figure; saves it to ``path``.
    """
    import matplotlib.pyplot as plt
    from matplotlib.ticker import LogLocator, MaxNLocator, NullFormatter

    measured = [r for r in rows if not str(r["problem"]).startswith(("T1", "setup"))]
    problems = list(dict.fromkeys(r["problem"] for r in measured))
    figure, axes = plt.subplots(len(problems), 2, figsize=(11, 3.4 * len(problems)), squeeze=False,
                               layout="constrained")
    for line, problem in enumerate(problems):
        for column, key in enumerate(("seconds", "evaluations")):
            ax = axes[line][column]
            for name, (colour, marker, style) in _STYLE.items():
                points = [(_number(r[key]), _number(r["error"]) or 1e-60) for r in measured
                          if r["problem"] == problem and family(r) == name and _number(r[key])
                          and r["error"] not in ("", None)]
                if points:
                    xs, ys = zip(*points)
                    ax.loglog(xs, ys, color=colour, marker=marker, linestyle=style, label=name)
            ax.set_xlabel("wall time [s]" if key == "seconds" else "right-hand-side evaluations (Taylor: orders)")
            ax.set_ylabel("max error")
            ax.set_title(problem)
            # An axis within a decade or two gets every tick from 2 to 9 times a decade labelled by
            # matplotlib, and the labels overlap: labels at 1, 2, 3 and 5 times the decades only.
            # Within one decade LogLocator falls back to linear ticks, every one labelled: four at most there.
            low, high = ax.get_xlim()
            ax.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 3.0, 5.0)) if high > 10 * low
                                       else MaxNLocator(4))
            ax.xaxis.set_minor_formatter(NullFormatter())
        handles, labels = axes[line][0].get_legend_handles_labels()
        axes[line][1].legend(handles, labels, loc="upper left", bbox_to_anchor=(1.02, 1))  # outside the data
    if path is not None:
        figure.savefig(path, dpi=90)
    return figure


__all__ = ["family", "work_precision_figure"]
