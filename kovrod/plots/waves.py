"""Figures of the Kovalevskaya waves: the condition curves in the (a, b) plane and a wave at a few times.

The curves are the derived conditions of :func:`kovrod.analysis.waves.conditions`
solved for ``b``; the printed (5-loc) curve can be drawn beside them for
comparison (labelled "as printed").  matplotlib is imported inside the
functions only (extra ``plot``).

>>> a_values, curves = condition_curves([0, sp.Rational(1, 2)], count=3)
>>> tuple(round(float(x), 3) for x in curves[("binormal", sp.Rational(1, 2))])
(0.25, 1.125, 2.0)
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np
import sympy as sp

from kovrod.plots import styled
from kovrod.core.symbols import a, b, c
from kovrod.models.static import StaticRod
from kovrod.core.params import exact


def condition_curves(speeds: Sequence[sp.Rational], count: int = 200,
                     a_range: tuple[float, float] = (0.0, 1.0)) -> tuple[np.ndarray, dict[tuple[str, sp.Rational], np.ndarray]]:
    """``b`` on each branch's curve as a function of ``a``, for each speed (``(branch, c) -> b(a)`` samples).

    ``b`` is solved exactly from the condition (it is linear in ``b``) and then sampled.
    """
    from kovrod.analysis.waves import conditions, solve_linear
    from kovrod.core.params import speed

    a_values = np.linspace(*a_range, count)
    curves = {}
    for name, condition in conditions(StaticRod()).items():
        solved = solve_linear(condition, b)
        for value in speeds:
            function = sp.lambdify(a, solved.xreplace({c: speed(value)}), modules="numpy")
            curves[(name, value)] = np.asarray(function(a_values), dtype=float) * np.ones_like(a_values)
    return a_values, curves


@styled
def plot_condition_curves(speeds: Sequence[sp.Rational] = (0, sp.Rational(1, 2), sp.Rational(3, 4)),
                          ax: Any = None, printed: bool = True) -> Any:
    """The binormal (solid) and normal (dashed) wave curves for each speed; the printed (5-loc) dotted."""
    import matplotlib.pyplot as plt

    from kovrod.paper.claims import CLAIMS
    from kovrod.analysis.waves import solve_linear

    if ax is None:
        _, ax = plt.subplots(figsize=(8, 4.5), layout="constrained")
    a_values, curves = condition_curves(speeds)
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for index, value in enumerate(speeds):
        colour = colours[index % len(colours)]
        ax.plot(a_values, curves[("binormal", value)], "-", color=colour, label=f"binormal, $c = {value}$")
        ax.plot(a_values, curves[("normal", value)], "--", color=colour, label=f"normal, $c = {value}$")
        if printed:
            claim = CLAIMS["5-loc"].expr
            solved = solve_linear((claim.lhs - claim.rhs).xreplace({c: value}), b)
            ax.plot(a_values, sp.lambdify(a, solved, modules="numpy")(a_values) * np.ones_like(a_values), ":",
                    color=colour, label=f"(5-loc) as printed, $c = {value}$")
    ax.set_xlabel("$a$")
    ax.set_ylabel("$b$")
    ax.set_xlim(0, 1)
    ax.set_title("twistless travelling waves: derived curves")
    ax.legend(loc="upper left", bbox_to_anchor=(1.02, 1))
    return ax


def wave_positions(a_value: sp.Rational, b_value: sp.Rational, c_value: sp.Rational, times: Sequence[float],
                   nu: sp.Rational = sp.Rational(1, 2), tau_value: sp.Rational = sp.Rational(1, 3),
                   branch: str = "binormal", s_range: tuple[float, float] = (-30.0, 30.0),
                   count: int = 600) -> np.ndarray:
    """Centreline points ``(len(times), count, 3)`` of material points ``s`` at the given times.

    ``R(s, t) = rho(s - c t) + c t e1``: the closed form of
    :func:`kovrod.analysis.waves.sech_wave` plus the uniform translation that keeps the
    straight ends at rest (it changes no equation), so the localized kink
    runs along the rod at speed ``c``.
    """
    from kovrod.analysis.waves import chi, sech_wave

    position = sech_wave(StaticRod(a_value, b_value), c_value, nu, tau_value, branch)["position"]  # reads text numbers
    function = sp.lambdify(chi, list(position), modules="numpy")
    s_values = np.linspace(*s_range, count)
    speed = float(exact(c_value))  # not decorated by reads_numbers: __wrapped__ marks the styled figures
    out = np.empty((len(times), count, 3))
    for i, t in enumerate(times):
        points = np.array([np.asarray(x, dtype=float) * np.ones_like(s_values) for x in function(s_values - speed * t)]).T
        points[:, 0] += speed * t
        out[i] = points
    return out


@styled
def plot_wave(a_value: sp.Rational = sp.Rational(1, 2), b_value: sp.Rational = sp.Rational(9, 8),
              c_value: sp.Rational = sp.Rational(1, 2), times: Sequence[float] = (0.0, 20.0, 40.0),
              ax: Any = None, **options: Any) -> Any:
    """The wave's centreline at a few times, in 3D (the kink moves along the rod, the ends stay put)."""
    import matplotlib.pyplot as plt

    if ax is None:
        figure = plt.figure(figsize=(7, 3.5), layout="constrained")
        ax = figure.add_subplot(projection="3d")
    for t, points in zip(times, wave_positions(a_value, b_value, c_value, times, **options)):
        ax.plot(points[:, 0], points[:, 1], points[:, 2], label=f"$t = {t:g}$")
    ax.set_xlabel("$x$")
    ax.set_ylabel("$y$")
    ax.set_zlabel("$z$")
    ax.set_title(f"travelling wave, $(a, b, c) = ({a_value}, {b_value}, {c_value})$")
    ax.legend(loc="upper left", bbox_to_anchor=(1.05, 1))
    return ax


__all__ = ["condition_curves", "plot_condition_curves", "plot_wave", "wave_positions"]
