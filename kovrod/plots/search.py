"""The (a, b) plane of the integrability search, beside the paper's Fig. 6 (matplotlib, optional).

Everything plotted is passed in as exact results (conditions equal to zero,
points); floating point enters only to draw them.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence
from typing import Any

import sympy as sp

from kovrod.core.parse import expression
from kovrod.plots import styled
from kovrod.core.symbols import a, b


# One dash pattern per printed curve, none of them solid.
PRINTED_DASHES = ((6, 3), (2, 2), (8, 2, 2, 2), (1, 3), (4, 2, 1, 2, 1, 2))


def _implicit(ax: Any, expr: sp.Expr, grid: tuple[Any, Any], **style: Any) -> None:
    import numpy as np

    f = sp.lambdify((a, b), sp.fraction(sp.together(expression(expr)))[0], modules="numpy")
    values = np.asarray(f(*grid), dtype=float) * np.ones_like(grid[0])
    ax.contour(grid[0], grid[1], values, levels=[0.0], **style)


@styled
def integrability_plane(
    curves: Sequence[sp.Expr] = (),
    points: Mapping[str, tuple[sp.Expr, sp.Expr]] | None = None,
    exponent_conditions: Mapping[str, Sequence[sp.Expr]] | None = None,
    paper_curves: Mapping[str, sp.Expr] | None = None,
    max_n: int = 4,
    a_max: float = 1.2,
    b_max: float = 2.5,
) -> Any:
    """A figure of the (a, b) plane: search results, integer-exponent curves, and the paper's curves.

    ``curves``: conditions (= 0) where the search found extra integrals;
    ``points``: named exact points; ``exponent_conditions``: a balance's name
    (``"balance 4"``, as the printout numbers it) to its expressions in ``a, b, n``
    (from :meth:`kovrod.analysis.painleve.Balance.conditions`), drawn for ``n = 1 .. max_n``
    as thin lines, one colour per balance; ``paper_curves``: the paper's curves
    (= 0), dashed.  Returns the matplotlib figure.
    """
    import matplotlib.pyplot as plt
    import numpy as np

    from kovrod.analysis.painleve import N

    grid = np.meshgrid(np.linspace(1e-3, a_max, 400), np.linspace(1e-3, b_max, 400))
    fig, ax = plt.subplots(figsize=(9.0, 5.2), layout="constrained")
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for i, (name, conditions) in enumerate((exponent_conditions or {}).items()):
        for cond in conditions:
            for n in range(1, max_n + 1):
                _implicit(ax, cond.xreplace({N: n}), grid, colors=colours[i % len(colours)], linewidths=0.6, alpha=0.5)
        ax.plot([], [], color=colours[i % len(colours)], lw=0.6, alpha=0.5,
                label=f"integer exponents ($n \\leq {max_n}$), {name}")
    for (name, expr), dashes in zip((paper_curves or {}).items(), itertools.cycle(PRINTED_DASHES)):
        # Printed curves: black, each with its own dash pattern (derived curves are solid and coloured).
        _implicit(ax, expr, grid, colors="k", linestyles=[(0, dashes)], linewidths=1.2)
        ax.plot([], [], color="k", ls=(0, dashes), lw=1.2, label=f"paper: {name}")
    for expr in curves:
        _implicit(ax, expr, grid, colors="tab:red", linewidths=2.5)
        ax.plot([], [], color="tab:red", lw=2.5, label=f"extra integral: ${sp.latex(expr)} = 0$")
    for name, (x, y) in (points or {}).items():
        ax.plot(float(x), float(y), "o", ms=8, label=f"{name} ({x}, {y})")
    ax.set_xlim(0, a_max)
    ax.set_ylim(0, b_max)
    ax.set_xlabel("$a$")
    ax.set_ylabel("$b$")
    ax.set_title("Integrability search in the $(a, b)$ plane")
    ax.legend(loc="center left", bbox_to_anchor=(1.02, 0.5))
    return fig


__all__ = ["PRINTED_DASHES", "integrability_plane"]
