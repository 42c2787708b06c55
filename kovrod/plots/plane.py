"""Figures in the (a, b) plane: Fig. 2 (real cross-sections) and Fig. 6 (integrable cases), PNG and SVG.

matplotlib is imported inside the functions only (extra ``plot``).

>>> import tempfile
>>> paths = fig2(tempfile.mkdtemp(), families=("ellipse", "rectangle"))
>>> sorted(p.suffix for p in paths)
['.png', '.svg']
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import sympy as sp

from kovrod.plots import styled
from kovrod.core.symbols import a, b

STYLES = {"ellipse": "-", "rectangle": "--", "right triangle": ":", "limaçon": "-."}
COLOURS = {"ellipse": "0.55", "rectangle": "#9ecae1", "right triangle": "#fdae6b", "limaçon": "#a1d99b"}
B_MAX = 3.0


def _save(figure, folder: str | Path, name: str) -> list[Path]:
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    paths = [folder / f"{name}.png", folder / f"{name}.svg"]
    figure.savefig(paths[0], dpi=150, bbox_inches="tight")
    figure.savefig(paths[1], bbox_inches="tight", metadata={"Date": None})
    return paths


def _domains(axes, families: Sequence[str], *, fill: bool, outline: bool) -> None:
    from kovrod.models.sections import domain

    for family in families:
        region = domain(family)
        x = np.concatenate([region["a"], region["a"][::-1]])
        y = np.concatenate([region["b_sigma0"], region["b_sigma_half"][::-1]])
        if fill:
            axes.fill(x, y, color=COLOURS[family], alpha=0.45, lw=0, label=rf"{family}s, $0 \leq \sigma \leq 1/2$")
        if outline:
            axes.plot(np.append(x, x[0]), np.append(y, y[0]), STYLES[family], color="k", lw=1,
                      label=None if fill else f"{family}s")


@styled
def fig2(folder: str | Path, families: Sequence[str] = ("ellipse", "rectangle", "right triangle", "limaçon")) -> list[Path]:
    """Fig. 2: the domains of the (a, b) plane covered by cross-section shapes for 0 <= sigma <= 1/2."""
    import matplotlib.pyplot as plt

    figure, axes = plt.subplots(figsize=(5, 4))
    _domains(axes, families, fill=False, outline=True)
    axes.set(xlim=(0, 1.02), ylim=(0, 1.05), xlabel="$a$", ylabel="$b$",
             title=r"Fig. 2: cross-sections, $0 \leq \sigma \leq 1/2$")
    axes.legend(loc="upper left", bbox_to_anchor=(1.02, 1))
    paths = _save(figure, folder, "fig2_sections")
    plt.close(figure)
    return paths


def _explicit(curve: sp.Expr):
    poly = sp.Poly(curve, b)
    if poly.degree() != 1:
        return None
    c1, c0 = poly.all_coeffs()
    return sp.lambdify(a, -c0 / c1, "numpy")


# The paper's printed curves, distinct from every derived curve (solid or dashed, coloured, lw 1.6).
PRINTED_STYLE = {"color": "k", "ls": ":", "lw": 1.1}


def _curve(axes, curve: sp.Expr, grid_a: np.ndarray, **style) -> None:
    """Draw the curve ``curve = 0`` over ``0 < a <= 1``, explicitly in b where it is linear in b."""
    if b not in curve.free_symbols:
        for root in sp.Poly(curve, a).real_roots():
            axes.axvline(float(root), **style)
        return
    function = _explicit(curve)
    if function is not None:
        values = np.broadcast_to(np.asarray(function(grid_a), dtype=float), grid_a.shape).copy()
        values[(values <= 0) | (values > B_MAX)] = np.nan
        values[np.abs(np.diff(values, prepend=values[0])) > 0.5] = np.nan
        axes.plot(grid_a, values, **style)
        return
    A_, B_ = np.meshgrid(grid_a[::4], np.linspace(1e-3, B_MAX, 400))
    field = sp.lambdify((a, b), curve, "numpy")(A_, B_)
    axes.contour(A_, B_, field, levels=[0], colors=[style["color"]], linewidths=style["lw"],
                 linestyles=[{":": "dotted", "-": "solid", "--": "dashed"}[style["ls"]]])


@styled
def fig6(folder: str | Path, sections: Sequence[str] = ("ellipse", "rectangle", "right triangle", "limaçon")) -> list[Path]:
    """Fig. 6 improved: every catalogue curve and point, labelled, over the shaded Fig. 2 domains.

    Derived curves are solid (dashed for the second branch) and coloured by case; the paper's printed
    curves are drawn over them in :data:`PRINTED_STYLE` (thin, black, dotted), so that where the two
    coincide a dotted line runs on a coloured one, and a printed curve without derived partner stands alone.
    """
    import matplotlib.pyplot as plt

    figure = fig6_figure(sections)
    paths = _save(figure, folder, "fig6_cases")
    plt.close(figure)
    return paths


@styled
def fig6_figure(sections: Sequence[str] = ("ellipse", "rectangle", "right triangle", "limaçon")):
    """The matplotlib figure of :func:`fig6` (shown inline in a notebook)."""
    import matplotlib.pyplot as plt

    from kovrod.analysis.cases import CASES, convert, steklov_meeting_point
    from kovrod.paper.routes.cases import printed_conditions

    figure, axes = plt.subplots(figsize=(7.5, 7.5))
    _domains(axes, sections, fill=True, outline=False)
    grid_a = np.linspace(1e-3, 1, 1200)
    colours = plt.get_cmap("tab10")
    for index, (name, case) in enumerate(CASES.items()):
        conversion = convert(case)
        colour = colours(index % 10)
        for k, curve in enumerate(conversion.curves):
            label = name if k == 0 else None
            if curve == a - 1:
                axes.axvline(1, color=colour, lw=2, label=label)
                continue
            _curve(axes, curve, grid_a, color=colour, lw=1.6, ls="-" if k == 0 else "--")
            axes.plot([], [], color=colour, lw=1.6, label=label)
        for curve in printed_conditions(case)["curves"]:
            _curve(axes, curve, grid_a, **PRINTED_STYLE)
        for point in printed_conditions(case)["points"]:
            axes.plot(float(point[0]), float(point[1]), "+", color="k", ms=11, mew=1.2)
        for point in conversion.points:
            axes.plot(float(point[0]), float(point[1]), "o", color=colour, ms=7, label=name if not conversion.curves else None)
            # Clear of the curves through the point: below it on the left, to the right of it on the edge a = 1,
            # above it to the left in between (where b = 2a, through (1/2, 1), runs below and to the right).
            where = "left" if float(point[0]) < 0.4 else "edge" if float(point[0]) >= 0.95 else "middle"
            offset, align = {"left": ((0, -14), "center"), "edge": ((6, 6), "left"), "middle": ((-6, 6), "right")}[where]
            axes.annotate(f"{name} {tuple(point)}", (float(point[0]), float(point[1])), textcoords="offset points",
                          xytext=offset, ha=align, fontsize=7, color=colour)
    axes.plot([], [], color="0.3", ls="--", lw=1.2, label=r"dashed: the $\mathbf{d}_1$ = C-axis branch")
    axes.plot([], [], label="printed in the paper (dotted, +)", **PRINTED_STYLE)
    meeting = steklov_meeting_point()
    point = tuple(float(v) for v in meeting["point"])
    axes.plot(*point, "*", color="k", ms=12)
    axes.annotate("$b = 2a$ meets $b = 2$ at $(1, 2)$:\nLagrange top 2:1:1, not Kovalevskaya", point,
                  textcoords="offset points", xytext=(-190, 8), fontsize=7)
    axes.set(xlim=(0, 1.02), ylim=(0, B_MAX), xlabel="$a$", ylabel="$b$",
             title=r"Fig. 6: integrable heavy tops as rods (folded into $0 < a \leq 1$)")
    axes.legend(loc="upper center", bbox_to_anchor=(0.5, -0.08), ncol=2)
    return figure


__all__ = ["PRINTED_STYLE", "fig2", "fig6", "fig6_figure"]
