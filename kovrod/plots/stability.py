"""The stability chart: the growth rate of the twistless sech waves over ``(a, c)``, one panel per branch.

Each grid point is a wave on the branch (``b`` from :func:`kovrod.analysis.stability.branch_b`); its growth rate is
:func:`kovrod.analysis.stability.stability` (a coarse discretisation by default: the chart is a map, the verdict at
a point is the ``stability`` target).  The branch curves are drawn as contours of the branch's ``b(a, c)``.
matplotlib is imported inside the function only (extra ``plot``).

>>> grid = growth_grid(["1/2"], ["1/2"], "binormal", points=32, half_length=8)
>>> grid.shape, float(grid[0, 0])
((1, 1), 0.0)
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from kovrod.core.params import Exact, exact
from kovrod.plots import styled
from kovrod.core.errors import InputError


def growth_grid(a_values: Sequence[Exact], c_values: Sequence[Exact], branch: str, *, points: int = 48,
                half_length: float = 12.0, nu: Exact = "1/2", tau: Exact = "1/3") -> np.ndarray:
    """Growth rates ``(len(c_values), len(a_values))`` of the ``branch`` waves (``nan`` where there is no
    wave: ``b <= 0`` or ``c^2 >= 1``; a bad ``nu`` or ``tau`` is refused)."""
    from kovrod.analysis.stability import Wave, stability

    rates = np.full((len(c_values), len(a_values)), np.nan)
    for i, c_value in enumerate(c_values):
        for j, a_value in enumerate(a_values):
            if np.isnan(_b_or_nan(a_value, c_value, branch)):
                continue
            wave = Wave.on_branch(a_value, c_value, branch, nu, tau)
            rate = stability(wave, points, half_length).growth_rate
            rates[i, j] = np.nan if rate is None else rate
    return rates


@styled
def stability_chart(a_values: Sequence[Exact], c_values: Sequence[Exact], **options: Any) -> Any:
    """Two panels (binormal, normal): the growth rate over ``(a, c)`` and the branch's curves ``b = const``."""
    import matplotlib.pyplot as plt

    from kovrod.analysis.stability import BRANCH_NAMES

    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True, constrained_layout=True)
    a_float, c_float = [float(x) for x in _exact(a_values)], [float(x) for x in _exact(c_values)]
    fine_a, fine_c = np.linspace(min(a_float), max(a_float), 41), np.linspace(min(c_float), max(c_float), 41)
    rates = {branch: growth_grid(a_values, c_values, branch, **options) for branch in BRANCH_NAMES}
    top = max([float(np.nanmax(r)) for r in rates.values() if np.isfinite(r).any()] + [1e-3])
    for ax, branch in zip(axes, BRANCH_NAMES):  # one colour scale for both panels
        mesh = ax.pcolormesh(a_float, c_float, rates[branch], shading="nearest", cmap="magma", vmin=0, vmax=top)
        b_values = np.array([[_b_or_nan(str(x), str(y), branch) for x in np.round(fine_a, 6)]
                             for y in np.round(fine_c, 6)])
        lines = ax.contour(fine_a, fine_c, b_values, colors="white", linewidths=0.8)
        ax.clabel(lines, fmt="$b = %.2g$", fontsize=7)
        ax.set(title=f"{branch} branch", xlabel="$a$")
    fig.colorbar(mesh, ax=list(axes), label=r"growth rate $\mathrm{Re}\,\lambda$")
    axes[0].set_ylabel("$c$")
    return fig


def _b_or_nan(a_value: Exact, c_value: Exact, branch: str) -> float:
    """The branch's ``b`` at ``(a, c)``, or ``nan`` where the branch has no wave (``b <= 0``, ``c^2 >= 1``)."""
    from kovrod.analysis.stability import branch_b

    try:
        return float(branch_b(a_value, c_value, branch))
    except InputError:
        return float("nan")


def _exact(values: Sequence[Exact]) -> list:

    return [exact(x) for x in values]


__all__ = ["growth_grid", "stability_chart"]
