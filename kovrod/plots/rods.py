"""Figures of twistless rods: the paper's Fig. 5 (two localized ribbons) and the departure chart.

matplotlib is imported inside the functions (optional extra ``plot``); the
figures are built on :class:`matplotlib.figure.Figure` objects, without pyplot state.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import sympy as sp

from kovrod.shape import Localized, homoclinic_rod
from kovrod.twistless import branch_point

#: The two panels of Fig. 5: branch and (a, b) on it, b from the derived branch condition at a = 1/2
#: (lam = 1/4, tau = 1 on both by default).
FIGURE5 = tuple((branch, sp.Rational(1, 2), branch_point(branch, sp.Rational(1, 2))[1]) for branch in ("binormal", "normal"))


def ribbon(localized: Localized, director: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The strip's surface: the centreline plus and minus the half-width along ``d_director``, arrays (2, n).

    ``director=1`` follows the issue (the width along ``d1`` shows the orientation);
    a physical strip with ``a < 1`` has its long cross-section axis along ``d2``
    (the soft bending axis), which ``director=2`` draws.
    """
    if director not in (1, 2):
        raise ValueError(f"the ribbon's width lies along d1 or d2, got director={director!r}")
    rod = localized.rod
    offset = localized.width * rod.director(director)
    edges = np.stack([rod.centreline - offset, rod.centreline + offset])
    return edges[..., 0], edges[..., 1], edges[..., 2]


def figure5(rods: Sequence[Localized] | None = None, *, lam="1/4", torsion=1, eps: float = 1e-2, refine: int = 1,
            director: int = 1):
    """Fig. 5: the binormal (``b = 2a``, top) and normal (``b = 2``, bottom) homoclinic rods as ribbons.

    The two centrelines coincide up to a rotation (same ``k(s)`` and ``tau``);
    the ribbons differ by their orientation: ``d1`` along the normal
    (binormal branch, ``phi = 0``) or along the binormal (normal branch, ``phi = pi/2``).
    """
    from matplotlib.figure import Figure

    if rods is None:
        rods = [homoclinic_rod(branch, a, b, lam, torsion, eps=eps, refine=refine) for branch, a, b in FIGURE5]
    figure = Figure(figsize=(6, 5))
    figure.subplots_adjust(left=0, right=1, bottom=0, top=0.95, hspace=0.05)
    for row, localized in enumerate(rods):
        axes = figure.add_subplot(len(rods), 1, row + 1, projection="3d")
        x, y, z = ribbon(localized, director)
        shade = np.tile(localized.rod.s, (2, 1))
        colours = _colormap()((shade - shade.min()) / np.ptp(shade))
        axes.plot_surface(x, y, z, facecolors=colours, shade=False, rstride=1, cstride=1, linewidth=0)
        axes.plot(*localized.rod.centreline.T, color="k", linewidth=0.4)
        spans = np.ptp(np.concatenate([x, y, z]).reshape(3, -1), axis=1)
        axes.set_box_aspect(np.maximum(spans, 0.05 * spans.max()), zoom=1.5)
        axes.set_axis_off()
        axes.set_title(f"{localized.branch} homoclinic rod (force along x; |s| <= {localized.window:.2f}, "
                       f"{len(localized.rod.s)} samples; strip width along d{director})", fontsize=9)
        axes.view_init(elev=30, azim=-70)
    return figure


def _colormap():
    from matplotlib import colormaps

    return colormaps["viridis"]


def departure_chart(measured: Mapping[str, Sequence[tuple[float, float]]], rate: float = 1.0, threshold: float = 1e-3):
    """Departure arc length against digits: measured points per method and the predicted line.

    ``measured`` maps a label (e.g. ``"mpmath"``) to ``(digits, s*)`` pairs.
    """
    from matplotlib.figure import Figure

    from kovrod.twistless import departure_prediction

    figure = Figure(figsize=(5.5, 3.8), layout="constrained")
    axes = figure.add_subplot()
    digits = np.linspace(10, max(d for points in measured.values() for d, _ in points) + 5, 50)
    axes.plot(digits, [departure_prediction(d, rate, threshold) for d in digits], "k--",
              label=r"$(D \ln 10 + \ln(4\mu\,10^{-3}))/(2\mu)$")
    for (label, points), marker in zip(measured.items(), "osd^"):
        axes.plot(*np.array(points).T, marker, label=label)
    axes.set_xlabel("digits D (working precision)")
    axes.set_ylabel("arc length s* where the relative error exceeds 1e-3")
    axes.legend(fontsize=8)
    axes.grid(alpha=0.3)
    return figure


__all__ = ["FIGURE5", "departure_chart", "figure5", "ribbon"]
