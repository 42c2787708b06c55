"""The (a, b) plane of the Morales–Ramis test: proved non-integrable, integrable, undecided.

matplotlib is imported inside the function only (extra ``plot``).  Exact verdicts at grid points
(Kimura along both planes at h = 1), the curves where one plane gives no obstruction, the exceptional
points where neither does, and the catalogue's integrable cases.
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import sympy as sp

from kovrod.plots import styled
from kovrod.core.symbols import a, b
from kovrod.models.static import StaticRod


@styled
def plane_figure(folder: str | Path, *, bound: int = 2, grid: int = 12, b_max: float = 2.5) -> list[Path]:
    """Draw the figure into ``folder`` (PNG and SVG); returns the paths."""
    import matplotlib.pyplot as plt

    from kovrod.analysis.nonintegrability import _solvable_at, exceptional_set, families, integrable_places
    from kovrod.plots.plane import _save

    rod = StaticRod()
    figure, axes = plt.subplots(figsize=(6.5, 5.5))
    av, bv = np.meshgrid(np.linspace(0.01, 1.0, 400), np.linspace(0.01, b_max, 400))
    colours = {plane.name: colour for plane, colour in zip(rod.planes, ("#9ecae1", "#fdae6b", "#c7e9c0"))}
    for plane in rod.planes:
        for family in families(rod, plane):
            if not family.is_curve:
                continue
            for (poly,) in family.members(bound):
                f = sp.lambdify((a, b), poly, "numpy")
                values = np.broadcast_to(f(av, bv), av.shape)
                axes.contour(av, bv, values, levels=[0], colors=colours[plane.name], linewidths=0.6)
    for plane in rod.planes:
        name, _, zeros = plane.name.partition(" k")
        zeros = re.sub(r"([kg])(\d)", r"\1_\2", "k" + zeros)
        axes.plot([], [], color=colours[plane.name], lw=1, label=f"no obstruction along the {name} (${zeros}$)")
    proved, undecided = [], []
    for i in range(1, grid + 1):
        for j in range(1, grid + 1):
            point = (sp.Rational(i, grid), sp.Rational(j, grid) * sp.Rational(b_max).limit_denominator(100))
            if point[0] == 1:
                continue
            free = all(_solvable_at(rod, plane, point) for plane in rod.planes)
            (undecided if free else proved).append(point)
    if proved:
        axes.scatter(*np.array(proved, dtype=float).T, marker="x", s=12, color="#d62728", lw=0.8,
                     label="non-integrable (proved), grid")
    if undecided:
        axes.scatter(*np.array(undecided, dtype=float).T, marker="o", s=18, color="k", label="undecided, grid")
    exceptional = exceptional_set(rod, bound)
    found = [tuple(map(float, p)) for p in exceptional.points] + [(float(p["a"]), float(p["b"]))
                                                                   for p in exceptional.algebraic_points]
    found = [p for p in found if p[1] <= b_max]
    axes.scatter(*np.array(found).T, marker=".", s=14, color="k", label=rf"exceptional points (integers $\leq {bound}$)")
    points, _ = integrable_places()
    axes.axvline(1.0, color="#2ca02c", lw=3, label="integrable: Lagrange $a = 1$")
    inside = [p for p in points if p[0] <= 1]
    axes.scatter(*np.array(inside, dtype=float).T, marker="*", s=160, color="#2ca02c", edgecolor="k",
                 label="integrable points of the catalogue: " + ", ".join(f"({p[0]}, {p[1]})" for p in inside),
                 zorder=5)
    axes.set_xlim(0, 1.02)
    axes.set_ylim(0, b_max)
    axes.set_xlabel("$a$")
    axes.set_ylabel("$b$")
    axes.set_title(r"Morales–Ramis along the planar elastica (leaf $\mathbf{m}\cdot\mathbf{g} = 0$, $h = 1$)")
    axes.legend(loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=2)
    paths = _save(figure, folder, "nonintegrability_plane")  # the style's svg.hashsalt: reproducible SVG ids
    plt.close(figure)
    return paths


__all__ = ["plane_figure"]
