"""Figures of rods in 3-D (tubes, ribbons), the paper's Fig. 5 (two localized ribbons) and the departure chart.

matplotlib is imported inside the functions (optional extra ``plot``); the
figures are built on :class:`matplotlib.figure.Figure` objects, without pyplot state.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
import sympy as sp

from kovrod.core.errors import InputError
from kovrod.plots import styled
from kovrod.analysis.shape import Localized, RodShape, homoclinic_rod
from kovrod.analysis.twistless import branch_point, departure_prediction
from kovrod.models.static import StaticRod

#: The two panels of Fig. 5: branch and the rod on it, b from the derived branch condition at a = 1/2
#: (lam = 1/4, tau = 1 on both by default).
FIGURE5 = tuple((branch, branch_point(StaticRod(sp.Rational(1, 2)), branch)) for branch in ("binormal", "normal"))


def strip(rod: RodShape, width: float, director: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A ribbon: the centreline plus and minus ``width`` along ``d_director``, coordinate arrays of shape (2, n).

    >>> from kovrod.analysis.shape import reconstruct
    >>> rod = reconstruct(lambda s: np.zeros((len(s), 3)), np.linspace(0, 1, 3))  # straight along e3
    >>> x, y, z = strip(rod, 0.5)
    >>> x.tolist()
    [[-0.5, -0.5, -0.5], [0.5, 0.5, 0.5]]
    """
    if director not in (1, 2):
        raise InputError(f"the ribbon's width lies along d1 or d2, got director={director!r}")
    offset = width * rod.director(director)
    edges = np.stack([rod.centreline - offset, rod.centreline + offset])
    return edges[..., 0], edges[..., 1], edges[..., 2]


def tube(rod: RodShape, radius: float, sides: int = 16) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A tube of ``radius`` around the centreline, its circles spanned by ``d1, d2``: arrays (sides + 1, n).

    Each circle is ``R + radius (cos t d1 + sin t d2)``, so the tube's seams follow the material frame
    (the twist of the rod shows as twisted seams).

    >>> from kovrod.analysis.shape import reconstruct
    >>> rod = reconstruct(lambda s: np.zeros((len(s), 3)), np.linspace(0, 1, 3))  # straight along e3
    >>> x, y, z = tube(rod, 0.5, sides=4)
    >>> x[:, 0].round(12).tolist(), z[0].tolist()
    ([0.5, 0.0, -0.5, -0.0, 0.5], [0.0, 0.5, 1.0])
    """
    if not radius > 0 or sides < 3:
        raise InputError(f"expected a positive radius and at least 3 sides, got {radius}, {sides}")
    angle = np.linspace(0.0, 2 * np.pi, sides + 1)[:, None, None]
    points = rod.centreline + radius * (np.cos(angle) * rod.director(1) + np.sin(angle) * rod.director(2))
    return points[..., 0], points[..., 1], points[..., 2]


def ribbon(localized: Localized, director: int = 1) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The strip of a localized rod at its half-width, along ``d_director`` (arrays (2, n)).

    ``director=1`` follows the issue (the width along ``d1`` shows the orientation);
    a physical strip with ``a < 1`` has its long cross-section axis along ``d2``
    (the soft bending axis), which ``director=2`` draws.
    """
    return strip(localized.rod, localized.width, director)


def draw(axes, rod: RodShape, style: str = "tube", width: float | None = None, director: int = 1,
         zoom: float = 1.0) -> None:
    """Draw ``rod`` on 3-D ``axes`` as a ``tube`` or a ``ribbon``, coloured by arc length, with equal scales.

    ``width`` is the tube's radius or the ribbon's half-width (default: 2% of the rod's extent).
    The axes keep their ticks and labels: one unit of length is the same on x, y and z (a range shorter
    than an eighth of the longest is widened to it, so that a straight rod stays visible).  An axis shorter
    than a third of the longest is foreshortened into a corner it shares with another: it gets one tick
    (its centre, rounded to the decade of its half-length), so that no two axes' tick labels collide there.
    """
    from matplotlib.ticker import FixedLocator, MaxNLocator

    extent = float(np.max(np.ptp(rod.centreline, axis=0))) or 1.0
    width = 0.02 * extent if width is None else width
    if style == "tube":
        x, y, z = tube(rod, width)
    elif style == "ribbon":
        x, y, z = strip(rod, width, director)
    else:
        raise InputError(f"style must be 'tube' or 'ribbon', got {style!r}")
    shade = np.broadcast_to(rod.s, x.shape)
    span = np.ptp(rod.s) or 1.0
    colours = _colormap()((shade - rod.s.min()) / span)
    axes.plot_surface(x, y, z, facecolors=colours, shade=style == "tube", rstride=1, cstride=1, linewidth=0)
    axes.plot(*rod.centreline.T, color="k", linewidth=0.4)
    low = np.array([x.min(), y.min(), z.min()])
    high = np.array([x.max(), y.max(), z.max()])
    # Equal units on the three axes: each range at least an eighth of the largest, boxes in proportion.
    centre, half = (low + high) / 2, np.maximum((high - low) / 2, max(np.max(high - low) / 2, 1e-9) / 8)
    axes.set_xlim(centre[0] - half[0], centre[0] + half[0])
    axes.set_ylim(centre[1] - half[1], centre[1] + half[1])
    axes.set_zlim(centre[2] - half[2], centre[2] + half[2])
    axes.set_box_aspect(tuple(half), zoom=zoom)
    for index, (axis, name, length, middle) in enumerate(zip((axes.xaxis, axes.yaxis, axes.zaxis), "xyz", half, centre)):
        axis.set_label_text(f"${name}$")
        # mplot3d moves an axis' label and tick labels off the box along the OTHER axes, by (pad + its default
        # offset: 21 points for the label, 8 for a tick) times those axes' ranges: by a long axis' range, the labels of
        # a short one float far from a flattened box.  Scale both pads by (own range / longest other range), within
        # [1/3, 1] (below a third, the tick labels would touch the axis line and the label).
        shrink = min(1.0, max(1 / 3, length / max(np.delete(half, index))))
        axis.labelpad = (6 + _LABEL_OFFSET) * shrink - _LABEL_OFFSET  # 6 points clear of the tick labels on a cube
        axes.tick_params(axis=name, pad=(_TICK_PAD + _TICK_OFFSET) * shrink - _TICK_OFFSET)
        # About six ticks on the box's longest side, in proportion on the others; a short axis one tick.
        middle = float(np.round(middle, int(np.ceil(-np.log10(length)))))  # within the axis' range
        axis.set_major_locator(FixedLocator([middle]) if 3 * length < half.max()
                               else MaxNLocator(max(2, int(round(6 * length / half.max())))))


@styled
def plot3d(rod: RodShape, style: str = "tube", width: float | None = None, director: int = 1, *, title: str = ""):
    """A figure of one rod in 3-D (tube or ribbon; see :func:`draw`), drawn in double precision
    (:meth:`~kovrod.analysis.shape.RodShape.as_double`); needs the extra ``plot`` (matplotlib)."""
    try:
        from matplotlib.cm import ScalarMappable
        from matplotlib.colors import Normalize
        from matplotlib.figure import Figure
    except ModuleNotFoundError:
        raise ModuleNotFoundError("plot3d draws with matplotlib: pip install -e '.[plot]' (or kovrod[plot])") from None

    rod = rod.as_double()
    figure = Figure(figsize=(5, 5), layout="constrained")
    axes = figure.add_subplot(projection="3d")
    draw(axes, rod, style, width, director)
    key = ScalarMappable(Normalize(float(rod.s[0]), float(rod.s[-1])), _colormap())
    figure.colorbar(key, ax=axes, shrink=0.6, pad=0.08, label="arc length $s$")
    axes.set_title(title or f"{len(rod.s)} samples, $s \\in [{rod.s[0]:g}, {rod.s[-1]:g}]$")
    return figure


@styled
def figure5(rods: Sequence[Localized] | None = None, *, lam="1/4", torsion=1, eps: float = 1e-2, refine: int = 1,
            director: int = 1):
    """Fig. 5: the binormal (``b = 2a``, top) and normal (``b = 2``, bottom) homoclinic rods as 3-D ribbons.

    The two centrelines coincide up to a rotation (same ``k(s)`` and ``tau``);
    the ribbons differ by their orientation: ``d1`` along the normal
    (binormal branch, ``phi = 0``) or along the binormal (normal branch, ``phi = pi/2``).
    Axes in units of length, equal on x, y, z (the force along x).
    """
    from matplotlib.figure import Figure

    if rods is None:
        rods = [homoclinic_rod(model, branch, lam, torsion, eps=eps, refine=refine) for branch, model in FIGURE5]
    figure = Figure(figsize=(8, 2.8 * len(rods)), layout="constrained")
    for row, localized in enumerate(rods):
        axes = figure.add_subplot(len(rods), 1, row + 1, projection="3d")
        draw(axes, localized.rod, "ribbon", localized.width, director, zoom=1.35)
        axes.set_title(f"{localized.branch} homoclinic rod: force along $x$, $|s| \\leq {localized.window:.2f}$, "
                       f"{len(localized.rod.s)} samples, strip width along $\\mathbf{{d}}_{director}$")
        axes.view_init(elev=30, azim=-70)
    return figure


#: mplot3d's own offsets (points) of an axis label and of tick labels beyond their pads (axis3d, matplotlib >= 3.9),
#: and the style's tick pad.
_LABEL_OFFSET, _TICK_OFFSET, _TICK_PAD = 21.0, 8.0, 3.5


def _colormap():
    from matplotlib import colormaps

    return colormaps["viridis"]


@styled
def departure_chart(measured: Mapping[str, Sequence[tuple[float, float]]], rate: float = 1.0, threshold: float = 1e-3):
    """Departure arc length against digits: measured points per method and the predicted line.

    ``measured`` maps a label (e.g. ``"mpmath"``) to ``(digits, s*)`` pairs.
    """
    from matplotlib.figure import Figure

    figure = Figure(figsize=(5.5, 3.8), layout="constrained")
    axes = figure.add_subplot()
    mantissa, exponent = f"{threshold:.1e}".split("e")
    power = f"10^{{{int(exponent)}}}" if mantissa == "1.0" else rf"{mantissa} \times 10^{{{int(exponent)}}}"
    digits = np.linspace(10, max(d for points in measured.values() for d, _ in points) + 5, 50)
    axes.plot(digits, [departure_prediction(d, rate, threshold) for d in digits], "k--",
              label=rf"$(D \ln 10 + \ln(4\mu\,{power}))/(2\mu)$")
    for (label, points), marker in zip(measured.items(), "osd^"):
        axes.plot(*np.array(points).T, marker, label=label)
    axes.set_xlabel("digits $D$ (working precision)")
    axes.set_ylabel(f"arc length $s^*$ where the\nrelative error exceeds ${power}$")
    axes.legend(loc="upper left", bbox_to_anchor=(1.02, 1))
    return figure


__all__ = ["FIGURE5", "departure_chart", "draw", "figure5", "plot3d", "ribbon", "strip", "tube"]
