"""Figures of the chaos map: MEGNO over the (a, b) plane with the curves of Fig. 6, and Poincaré sections.

The overlaid curves (:func:`fig6_curves`) come from the catalogue
:mod:`kovrod.analysis.cases` (derived from the rigid-body cases); without it, from the
derived twistless branches (:func:`kovrod.analysis.twistless.branch_conditions`: the
Steklov–Bobylev lines) plus the paper's Fig. 6 caption and section 4.1 list,
labelled "as printed".  Completely integrable sets are drawn solid, partial
cases dashed, printed-only ones dotted.
matplotlib is imported inside the functions only (extra ``plot``).

>>> sorted({c.integrability for c in fig6_curves("catalogue")})
['complete', 'on a level set', 'particular solutions']
"""

from __future__ import annotations

import importlib.util
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from kovrod.core.errors import InputError
from kovrod.core.parse import expression
from kovrod.plots import styled
from kovrod.core.symbols import a as A_SYMBOL
from kovrod.core.symbols import b as B_SYMBOL
from kovrod.models.static import StaticRod


@dataclass(frozen=True)
class Curve:
    """A set in the (a, b) plane: the common zeros of ``equations`` (one: a curve; two: a point).

    ``provenance`` is ``"catalogue"`` (:mod:`kovrod.analysis.cases`), ``"derived"`` (the
    twistless branches) or ``"printed"`` (the paper's claim, not derived here);
    ``integrability`` as in the catalogue (``"complete"``, ``"on a level set"``,
    ``"particular solutions"``) or ``""`` when not known.
    """

    label: str
    equations: tuple[sp.Expr, ...]
    provenance: str
    integrability: str = ""


def _point(value: Sequence[Any]) -> tuple[sp.Expr, sp.Expr]:
    return (A_SYMBOL - expression(value[0]), B_SYMBOL - expression(value[1]))


def _catalogue_curves() -> list[Curve]:
    """Derived curves and points of :func:`kovrod.paper.routes.cases.catalogue`, plus printed ones it does not derive."""
    from kovrod.analysis.cases import same_curve
    from kovrod.paper.routes.cases import catalogue

    curves = []
    for entry in catalogue():
        name, kind = entry["name"], entry["integrability"]
        if kind == "none for rods":
            continue
        label = f"{name} ({kind})"
        curves += [Curve(label, (curve,), "catalogue", kind) for curve in entry["curves"]]
        curves += [Curve(label, _point(point), "catalogue", kind) for point in entry["points"]]
        printed = entry["printed"]
        curves += [Curve(f"{name} (as printed, not derived)", (curve,), "printed", kind) for curve in printed["curves"]
                   if not any(same_curve(curve, derived) for derived in entry["curves"])]
        curves += [Curve(f"{name} (as printed, not derived)", _point(point), "printed", kind)
                   for point in printed["points"] if tuple(point) not in [tuple(p) for p in entry["points"]]]
    return curves


def _paper_curves() -> list[Curve]:
    """The derived twistless lines plus the printed claims ``fig6`` and ``4.1-list``."""
    from kovrod.paper.claims import CLAIMS
    from kovrod.analysis.twistless import branch_conditions

    names = {"binormal": "Steklov-Bobylev b = 2a (derived)", "normal": "Steklov-Bobylev b = 2 (derived)"}
    curves = [Curve(names.get(branch, f"{branch} (derived)"), (condition,), "derived", "particular solutions")
              for branch, condition in branch_conditions(StaticRod()).items()]
    for claim in ("fig6", "4.1-list"):
        for name, equations in CLAIMS[claim].expr.items():
            if all(not expression(e).free_symbols for e in equations):
                equations = _point(equations)
            curves.append(Curve(f"{name} (as printed)", tuple(expression(e) for e in equations), "printed"))
    return curves


def fig6_curves(source: str = "auto") -> list[Curve]:
    """The integrable curves and points of the paper's Fig. 6, each with where it comes from.

    ``source="catalogue"``: :func:`kovrod.paper.routes.cases.catalogue` (derived from the
    rigid-body cases, plus any printed curve it does not derive, marked so);
    ``"paper"``: the derived twistless lines plus the printed claims ``fig6``
    and ``4.1-list`` of :mod:`kovrod.paper.claims`; ``"auto"``: the catalogue when
    :mod:`kovrod.analysis.cases` is installed.

    >>> tuple(c.label for c in fig6_curves("paper") if c.provenance == "derived")
    ('Steklov-Bobylev b = 2a (derived)', 'Steklov-Bobylev b = 2 (derived)')
    """
    if source == "auto":
        source = "catalogue" if importlib.util.find_spec("kovrod.analysis.cases") is not None else "paper"
    if source == "catalogue":
        return _catalogue_curves()
    if source == "paper":
        return _paper_curves()
    raise InputError(f"source must be 'auto', 'catalogue' or 'paper', got {source!r}")


def curve_branches(curve: Curve, a_range: Sequence[float], b_range: Sequence[float],
                   count: int = 400) -> list[np.ndarray]:
    """Polylines ``(m, 2)`` of ``(a, b)`` where the curve meets the window (points: arrays of one row).

    One equation: its numerator is solved exactly for ``b`` (or for ``a`` when
    ``b`` does not occur) and each real branch is sampled; two equations: the
    exact common solutions.

    >>> tuple(p.tolist() for p in curve_branches(Curve("K", (A_SYMBOL - 1 / sp.Integer(2), B_SYMBOL - 1), ""), (0, 1), (0, 2)))
    ([[0.5, 1.0]],)
    """
    (a0, a1), (b0, b1) = a_range, b_range

    def inside(points: np.ndarray) -> np.ndarray:
        return (points[:, 0] >= a0) & (points[:, 0] <= a1) & (points[:, 1] >= b0) & (points[:, 1] <= b1)

    numerators = [sp.fraction(sp.together(e))[0] for e in curve.equations]
    if len(numerators) > 1:
        solutions = sp.solve(numerators, [A_SYMBOL, B_SYMBOL], dict=True)
        points = [np.array([[float(s[A_SYMBOL]), float(s[B_SYMBOL])]]) for s in solutions
                  if s.get(A_SYMBOL, A_SYMBOL).is_real and s.get(B_SYMBOL, B_SYMBOL).is_real]
        return [p for p in points if inside(p).all()]
    (numerator,) = numerators
    if not numerator.has(B_SYMBOL):
        roots = [r for r in sp.solve(numerator, A_SYMBOL) if r.is_real]
        return [np.array([[float(r), b0], [float(r), b1]]) for r in roots if a0 <= float(r) <= a1]
    a_values = np.linspace(a0, a1, count)
    branches = []
    for solution in sp.solve(numerator, B_SYMBOL):
        function = sp.lambdify(A_SYMBOL, solution, modules="numpy")
        with np.errstate(all="ignore"):
            values = np.asarray(function(a_values.astype(complex)), dtype=complex) * np.ones_like(a_values)
        real = np.abs(values.imag) < 1e-12
        points = np.column_stack([a_values, values.real])
        keep = real & inside(points)
        # Split into runs of consecutive kept samples.
        edges = np.flatnonzero(np.diff(np.concatenate([[0], keep.astype(int), [0]])))
        for start, stop in zip(edges[::2], edges[1::2]):
            if stop - start >= 2:
                branches.append(points[start:stop])
    return branches


def megno_colours() -> tuple[Any, Any]:
    """The colour scale of the MEGNO map: a colormap and a log norm on ``[1, 100]`` split at :data:`REGULAR_BELOW`.

    Below the threshold (regular: ``<Y>`` near 2 on tori) the colours are blues, light at 1 and dark at 3;
    above it (chaotic, ``<Y> ~ lambda s / 2``) yellow to dark red: the two verdicts never share a hue.

    >>> cmap, norm = megno_colours()
    >>> [bool(cmap(norm(2.0))[2] > cmap(norm(2.0))[0]), bool(cmap(norm(10.0))[0] > cmap(norm(10.0))[2])]  # blue, red
    [True, True]
    """
    import matplotlib.pyplot as plt
    from matplotlib.colors import ListedColormap, LogNorm

    from kovrod.analysis.chaos import REGULAR_BELOW

    low, high = 1.0, 100.0
    split = int(round(256 * np.log(REGULAR_BELOW / low) / np.log(high / low)))
    regular = plt.get_cmap("Blues")(np.linspace(0.25, 0.9, split))
    chaotic = plt.get_cmap("YlOrRd")(np.linspace(0.2, 1.0, 256 - split))
    return ListedColormap(np.vstack([regular, chaotic]), name="megno"), LogNorm(low, high)


@styled
def chaos_map_figure(result: Any, *, quantity: str = "megno", curves: bool = True, ax: Any = None,
                     path: str | os.PathLike[str] | None = None, dpi: int = 110) -> Any:
    """The map of a :class:`kovrod.chaosmap.ChaosMap` (or its ``.npz`` file), with the Fig. 6 curves.

    ``quantity="megno"``: the median over the orbits of each rod of the mean
    MEGNO ``<Y>`` on :func:`megno_colours` (blues: regular, ``<Y>`` about 2;
    yellow to red: chaotic, split at :data:`kovrod.analysis.chaos.REGULAR_BELOW`);
    ``quantity="regular"``: the fraction of regular orbits (``<Y> < 3``).
    The catalogue's curves and points (:func:`fig6_curves`) are overlaid, with
    their legend below the axes.  Text is 11 pt on a 7-inch-wide figure, so it
    stays readable when the figure is printed at column width (larger than :data:`kovrod.plots.STYLE`'s 9 pt).
    Returns the matplotlib figure (saved to ``path`` when given).
    """
    import matplotlib.pyplot as plt

    from kovrod.analysis.chaos import REGULAR_BELOW
    from kovrod.chaosmap import ChaosMap

    if not isinstance(result, ChaosMap):
        result = ChaosMap.load(result)
    if quantity not in ("megno", "regular"):
        raise InputError(f"quantity must be 'megno' or 'regular', got {quantity!r}")
    with plt.rc_context({"font.size": 11, "axes.titlesize": 11, "axes.labelsize": 12, "legend.fontsize": 9,
                         "xtick.labelsize": 10, "ytick.labelsize": 10}):
        figure, ax = (plt.subplots(figsize=(7.0, 7.6)) if ax is None else (ax.figure, ax))
        if quantity == "megno":
            with np.errstate(all="ignore"):
                values = np.nanmedian(result.megno, axis=2)
            cmap, norm = megno_colours()
            mesh = ax.pcolormesh(result.a, result.b, np.clip(values, 1.0, 100.0).T, shading="nearest",
                                 cmap=cmap, norm=norm)
            bar = figure.colorbar(mesh, ax=ax, ticks=[1, 2, REGULAR_BELOW, 10, 30, 100], fraction=0.05, pad=0.03)
            bar.ax.set_yticklabels(["1", "2", f"{REGULAR_BELOW:g}", "10", "30", "100"])
            bar.ax.axhline(REGULAR_BELOW, color="k", lw=1.5)
            bar.set_label(rf"median $\langle Y\rangle$: regular (tori $\approx 2$) below {REGULAR_BELOW:g}, chaotic above")
        else:
            mesh = ax.pcolormesh(result.a, result.b, result.regular_fraction().T, shading="nearest",
                                 cmap="viridis", vmin=0.0, vmax=1.0)
            figure.colorbar(mesh, ax=ax, label="fraction of regular orbits", fraction=0.05, pad=0.03)
        window = tuple(_cell_edges(values) for values in (result.a, result.b))  # the cells of the end rows too
        if curves:
            _overlay(ax, fig6_curves(), *window)
        spec = result.spec
        ax.set_xlabel(r"$a$")
        ax.set_ylabel(r"$b$")
        ax.grid(False)  # a map: no grid over the cells
        orbits = f"{spec['ics']} orbit{'s' if spec['ics'] != 1 else ''} per rod"
        ax.set_title(f"$|\\mathbf{{g}}|$ = {spec['levels']['|g|']}, $\\mathbf{{m}}\\cdot\\mathbf{{g}}$ = "
                     f"{spec['levels']['m.g']}, $H$ = {spec['levels']['H']}; {orbits}, $s$ = {spec['s_end']} "
                     f"({spec.get('engine', 'taylor')})")
        if path is not None:
            figure.savefig(path, dpi=dpi, bbox_inches="tight")
    return figure


def _cell_edges(values: np.ndarray) -> tuple[float, float]:
    """The outer edges of the cells centred on the grid ``values`` (a single value: +-0.01)."""
    half = (float(values[-1]) - float(values[0])) / (2 * (len(values) - 1)) if len(values) > 1 else 0.01
    return float(values[0]) - half, float(values[-1]) + half


def _zero_set_key(curve: Curve) -> tuple[str, ...]:
    """The curve's numerators made monic: equal keys mean the same zero set (up to scalar factors)."""
    numerators = (sp.fraction(sp.together(e))[0] for e in curve.equations)
    return tuple(str(sp.Poly(n, A_SYMBOL, B_SYMBOL, domain="QQ").monic().as_expr()) for n in numerators)


def _same_curve(label: str) -> str:
    """``label`` saying that its curve was drawn already, inside its closing parenthesis when it has one.

    >>> _same_curve("Corlis-Field (as printed, not derived)"), _same_curve("b = 2")
    ('Corlis-Field (as printed, not derived; same curve as above)', 'b = 2 (same curve as above)')
    """
    return label[:-1] + "; same curve as above)" if label.endswith(")") else label + " (same curve as above)"


def _overlay(ax: Any, curves: list[Curve], a_range: tuple[float, float], b_range: tuple[float, float]) -> None:
    # Colours that stand out on both halves of the MEGNO scale (blues and yellow-to-red).
    palette = iter(["#000000", "#00c853", "#ffffff", "#d500f9", "#4a148c", "#00e5ff", "#616161", "#76ff03",
                    "#f50057", "#1a237e", "#bdbdbd", "#004d40"])
    colours: dict[str, str] = {}
    drawn: set[tuple[str, ...]] = set()
    for curve in curves:
        branches = curve_branches(curve, a_range, b_range)
        if not branches:
            continue
        key = _zero_set_key(curve)
        new_label = curve.label not in colours
        colour = colours.setdefault(curve.label, next(palette, "#000000"))
        label = (_same_curve(curve.label) if key in drawn else curve.label) if new_label else None
        for branch in branches:
            if len(branch) == 1:
                ax.plot(branch[:, 0], branch[:, 1], marker="*", markersize=15, color=colour, markeredgecolor="k",
                        linestyle="none", label=label, clip_on=False, zorder=5)
            else:
                style = ":" if key in drawn or curve.provenance == "printed" else \
                    "-" if curve.integrability == "complete" else "--"
                ax.plot(branch[:, 0], branch[:, 1], linestyle=style, color=colour,
                        lw=2.4 if curve.integrability == "complete" else 1.6, label=label)
            label = None
        drawn.add(key)
    ax.set_xlim(*a_range)
    ax.set_ylim(*b_range)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.09), ncol=2, frameon=False)


@styled
def section_figure(a: Any, b: Any, x0: Any, s_end: float, *, ax: Any = None,
                   path: str | os.PathLike[str] | None = None) -> Any:
    """Poincaré section ``g1 = 0`` (upwards) of the orbits ``x0`` at ``(a, b)``, in ``(alpha, k1)``.

    One colour per orbit; see :func:`kovrod.analysis.chaos.poincare_section`.
    """
    import matplotlib.pyplot as plt

    from kovrod.analysis.chaos import poincare_section, section_coordinates

    figure, ax = (plt.subplots(figsize=(5.5, 4.5)) if ax is None else (ax.figure, ax))
    for points in poincare_section(a, b, x0, s_end):
        alpha, k1 = section_coordinates(points)
        ax.plot(alpha, k1, ".", markersize=1.5)
    ax.set_xlabel(r"$\alpha = \mathrm{atan2}(g_3, g_2)$")
    ax.set_ylabel(r"$k_1$")
    ax.set_title(f"$(a, b)$ = ({a}, {b}): section $g_1 = 0$, $g_1' > 0$")
    if path is not None:
        figure.savefig(path, dpi=110, bbox_inches="tight")
    return figure


__all__ = ["Curve", "chaos_map_figure", "curve_branches", "fig6_curves", "megno_colours", "section_figure"]
