"""Figures of the chaos map: MEGNO over the (a, b) plane with the curves of Fig. 6, and Poincaré sections.

The overlaid curves (:func:`fig6_curves`) come from :mod:`kovrod.cases` when
that catalogue is available; otherwise from the derived twistless branches
(:func:`kovrod.twistless.branch_conditions`: the Steklov–Bobylev lines) plus
the paper's Fig. 6 caption and section 4.1 list, labelled "as printed".
matplotlib is imported inside the functions only (extra ``plot``).

>>> curves = fig6_curves()
>>> [c.label for c in curves if c.provenance == "derived"]
['Steklov-Bobylev b = 2a (derived)', 'Steklov-Bobylev b = 2 (derived)']
"""

from __future__ import annotations

import importlib.util
import os
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from kovrod.symbols import a as A_SYMBOL
from kovrod.symbols import b as B_SYMBOL


@dataclass(frozen=True)
class Curve:
    """A set in the (a, b) plane: the common zeros of ``equations`` (one: a curve; two: points)."""

    label: str
    equations: tuple[sp.Expr, ...]
    provenance: str  # "derived", "printed" or "catalogue"


def _from_catalogue() -> list[Curve] | None:
    """The curves of :mod:`kovrod.cases`, if that module provides them as ``catalogue()`` entries."""
    if importlib.util.find_spec("kovrod.cases") is None:
        return None
    cases = importlib.import_module("kovrod.cases")
    entries = getattr(cases, "catalogue", None)
    if entries is None:
        return None
    curves = []
    for entry in entries():
        for equations in getattr(entry, "curves", ()):
            equations = tuple(equations) if isinstance(equations, (tuple, list)) else (equations,)
            curves.append(Curve(str(entry.name), tuple(sp.sympify(e) for e in equations), "catalogue"))
    return curves or None


def fig6_curves() -> list[Curve]:
    """The integrable curves and points of the paper's Fig. 6, each with where it comes from.

    From :mod:`kovrod.cases` when available; otherwise the derived twistless
    lines plus the printed claims ``fig6`` (Lagrange–Poisson a = 1, the
    Kovalevskaya point) and ``4.1-list`` of :mod:`kovrod.paper`.
    """
    catalogue = _from_catalogue()
    if catalogue is not None:
        return catalogue
    from kovrod.paper import CLAIMS
    from kovrod.twistless import branch_conditions

    names = {"binormal": "Steklov-Bobylev b = 2a (derived)", "normal": "Steklov-Bobylev b = 2 (derived)"}
    curves = [Curve(names.get(branch, f"{branch} (derived)"), (condition,), "derived")
              for branch, condition in branch_conditions().items()]
    for claim in ("fig6", "4.1-list"):
        for name, equations in CLAIMS[claim].expr.items():
            if all(not sp.sympify(e).free_symbols for e in equations):  # a point (a, b)
                equations = (A_SYMBOL - equations[0], B_SYMBOL - equations[1])
            curves.append(Curve(f"{name} (as printed)", tuple(sp.sympify(e) for e in equations), "printed"))
    return curves


def curve_branches(curve: Curve, a_range: Sequence[float], b_range: Sequence[float],
                   count: int = 400) -> list[np.ndarray]:
    """Polylines ``(m, 2)`` of ``(a, b)`` where the curve meets the window (points: arrays of one row).

    One equation: its numerator is solved exactly for ``b`` (or for ``a`` when
    ``b`` does not occur) and each real branch is sampled; two equations: the
    exact common solutions.

    >>> [p.tolist() for p in curve_branches(Curve("K", (A_SYMBOL - 1 / sp.Integer(2), B_SYMBOL - 1), ""), (0, 1), (0, 2))]
    [[[0.5, 1.0]]]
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


def chaos_map_figure(result: Any, *, quantity: str = "megno", curves: bool = True, ax: Any = None,
                     path: str | os.PathLike[str] | None = None, dpi: int = 110) -> Any:
    """The map of a :class:`kovrod.chaosmap.ChaosMap` (or its ``.npz`` file), with the Fig. 6 curves.

    ``quantity="megno"``: the median over the orbits of each rod of the mean
    MEGNO ``<Y>`` (log colour scale: about 2 is regular, large is chaotic);
    ``quantity="regular"``: the fraction of regular orbits (``<Y> < 3``).
    Returns the matplotlib figure (saved to ``path`` when given).
    """
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    from kovrod.chaosmap import ChaosMap

    if not isinstance(result, ChaosMap):
        result = ChaosMap.load(result)
    if quantity not in ("megno", "regular"):
        raise ValueError(f"quantity must be 'megno' or 'regular', got {quantity!r}")
    figure, ax = (plt.subplots(figsize=(7.5, 5.5)) if ax is None else (ax.figure, ax))
    if quantity == "megno":
        with np.errstate(all="ignore"):
            values = np.nanmedian(result.megno, axis=2)
        mesh = ax.pcolormesh(result.a, result.b, np.clip(values, 1.0, 100.0).T, shading="nearest",
                             cmap="magma_r", norm=LogNorm(1.0, 100.0))
        label = "median mean MEGNO <Y> (2: regular)"
    else:
        mesh = ax.pcolormesh(result.a, result.b, result.regular_fraction().T, shading="nearest",
                             cmap="viridis", vmin=0.0, vmax=1.0)
        label = "fraction of regular orbits"
    figure.colorbar(mesh, ax=ax, label=label)
    window = ((float(result.a[0]), float(result.a[-1])), (float(result.b[0]), float(result.b[-1])))
    if curves:
        _overlay(ax, fig6_curves(), *window)
    spec = result.spec
    ax.set_xlabel("a")
    ax.set_ylabel("b")
    ax.set_title(f"static rod, |g| = {spec['levels']['|g|']}, m.g = {spec['levels']['m.g']}, "
                 f"H = {spec['levels']['H']}; {spec['ics']} orbits per rod, s = {spec['s_end']}", fontsize=9)
    if path is not None:
        figure.savefig(path, dpi=dpi, bbox_inches="tight")
    return figure


def _overlay(ax: Any, curves: list[Curve], a_range: tuple[float, float], b_range: tuple[float, float]) -> None:
    styles = {"derived": "-", "catalogue": "-", "printed": "--"}
    seen: set[tuple[str, ...]] = set()
    colours = iter(["#0277bd", "#2e7d32", "#ef6c00", "#c62828", "#6a1b9a", "#00838f", "#9e9d24", "#ad1457",
                    "#4e342e", "#37474f"])
    for curve in curves:
        branches = curve_branches(curve, a_range, b_range)
        if not branches:
            continue
        key = tuple(str(sp.expand(sp.fraction(sp.together(e))[0])) for e in curve.equations)
        colour = next(colours, "#000000")
        for i, branch in enumerate(branches):
            label = (curve.label if key not in seen else curve.label + " (same curve)") if i == 0 else None
            if len(branch) == 1:
                ax.plot(branch[:, 0], branch[:, 1], marker="*", markersize=13, color=colour, markeredgecolor="k",
                        linestyle="none", label=label)
            else:
                style = ":" if key in seen else styles.get(curve.provenance, "-")
                ax.plot(branch[:, 0], branch[:, 1], linestyle=style, color=colour, lw=1.6, label=label)
        seen.add(key)
    ax.set_xlim(*a_range)
    ax.set_ylim(*b_range)
    ax.legend(fontsize=7, loc="upper center", bbox_to_anchor=(0.5, -0.1), ncol=3, frameon=False)


def section_figure(a: Any, b: Any, x0: Any, s_end: float, *, ax: Any = None,
                   path: str | os.PathLike[str] | None = None) -> Any:
    """Poincaré section ``g1 = 0`` (upwards) of the orbits ``x0`` at ``(a, b)``, in ``(alpha, k1)``.

    One colour per orbit; see :func:`kovrod.chaos.poincare_section`.
    """
    import matplotlib.pyplot as plt

    from kovrod.chaos import poincare_section, section_coordinates

    figure, ax = (plt.subplots(figsize=(5.5, 4.5)) if ax is None else (ax.figure, ax))
    for points in poincare_section(a, b, x0, s_end):
        alpha, k1 = section_coordinates(points)
        ax.plot(alpha, k1, ".", markersize=1.5)
    ax.set_xlabel("alpha = atan2(g3, g2)")
    ax.set_ylabel("k1")
    ax.set_title(f"(a, b) = ({a}, {b}): section g1 = 0, g1' > 0", fontsize=9)
    if path is not None:
        figure.savefig(path, dpi=110, bbox_inches="tight")
    return figure


__all__ = ["Curve", "chaos_map_figure", "curve_branches", "fig6_curves", "section_figure"]
