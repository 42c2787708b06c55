"""Figures: printed and derived curves are drawn in distinct styles (kovrod.plots.plane, kovrod.plots.search)."""

import matplotlib
import pytest

from kovrod.symbols import a, b

pytest.importorskip("matplotlib")


def _handles(axes):
    handles, labels = axes.get_legend_handles_labels()
    return dict(zip(labels, handles))


def test_fig6_printed_curves_are_dotted_black_and_no_derived_curve_is():
    import matplotlib.pyplot as plt

    from kovrod.plots.plane import PRINTED_STYLE, fig6_figure

    figure = fig6_figure(sections=("ellipse",))
    try:
        axes = figure.axes[0]
        printed = [line for line in axes.lines if line.get_linestyle() == PRINTED_STYLE["ls"]
                   and matplotlib.colors.to_hex(line.get_color()) == "#000000" and len(line.get_xdata())]
        # Goryachev II, N. Kowalewski, Chaplygin II, Corlis-Field and the Steklov-Bobylev lines are printed curves.
        assert len(printed) >= 5
        derived = [line for line in axes.lines if line not in printed and len(line.get_xdata()) > 2
                   and line.get_marker() in ("None", "", None)]
        assert derived and all(line.get_linestyle() != PRINTED_STYLE["ls"] for line in derived)
        assert "printed in the paper (dotted, +)" in _handles(axes)
    finally:
        plt.close(figure)


def test_integrability_plane_gives_each_printed_curve_its_own_dashes():
    import matplotlib.pyplot as plt

    from kovrod.plots.search import integrability_plane

    paper = {"one": b - 2 * a, "two": b - 2, "three": 4 * a - 9 * (2 * a - b) * (2 - b)}
    figure = integrability_plane(curves=[a - 1], paper_curves=paper)
    try:
        handles = _handles(figure.axes[0])
        dashes = [tuple(handles[f"paper: {name}"].get_dashes() if hasattr(handles[f"paper: {name}"], "get_dashes")
                        else handles[f"paper: {name}"]._dash_pattern[1]) for name in paper]
        assert len(set(dashes)) == len(paper)
        assert handles["extra integral: a - 1 = 0"].get_linestyle() == "-"
        assert all(handles[f"paper: {name}"].get_linestyle() != "-" for name in paper)
    finally:
        plt.close(figure)


def test_plots_leave_the_backend_alone():
    """A figure function must not switch the backend (a notebook would lose its inline figures)."""
    from pathlib import Path

    import kovrod.plots

    modules = sorted(Path(kovrod.plots.__file__).parent.glob("*.py"))
    assert len(modules) > 5
    for path in modules:  # every figure module, present and future
        assert "matplotlib.use(" not in path.read_text(), path.name
