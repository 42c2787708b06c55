"""Figures: printed and derived curves are drawn in distinct styles (kovrod.plots.plane, kovrod.plots.search)."""

import matplotlib
import pytest

from kovrod.core.symbols import a, b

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
        assert handles["extra integral: $a - 1 = 0$"].get_linestyle() == "-"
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


# Labels written the ASCII way: an arrow, <= or >=, a spelled-out mu, m.g for the dot product, p^(...), "s in [".
ASCII = r"->|<=|>=|(?<!\\)\bmu\b|\bm\.g\b|\^\(|(?<!\\)\bin \["


def _figures():
    """One figure of each figure function that returns a figure (the slow plane_figure runs in notebook 09)."""
    import sympy as sp

    from kovrod.plots.numerics import work_precision_figure
    from kovrod.plots.plane import fig6_figure
    from kovrod.plots.rods import departure_chart
    from kovrod.plots.search import integrability_plane
    from kovrod.plots.waves import plot_condition_curves

    rows = [{"problem": "p1", "method": method, "precision": "double", "seconds": seconds, "evaluations": 100 * seconds,
             "error": error} for method, seconds, error in (("taylor", 0.1, 1e-10), ("taylor", 0.2, 1e-13),
                                                            ("dop853", 0.05, 1e-6), ("dop853", 0.3, 1e-12))]
    return {
        "fig6": fig6_figure(sections=("ellipse",)),
        "integrability plane": integrability_plane(curves=[a - 1], points={"K": (sp.Rational(1, 2), 1)},
                                                   paper_curves={"one": b - 2 * a}),
        "condition curves": plot_condition_curves((0, sp.Rational(1, 2))).figure,
        "departure chart": departure_chart({"double": [(16, 15.7)], "mpmath": [(20, 21.9), (30, 33.2)]}),
        "work-precision": work_precision_figure(rows),
    }


def test_every_figure_keeps_its_legends_outside_the_data_and_its_labels_in_mathtext():
    """Drawn under another rc (legend font 20 pt): each legend still has the style's 8 pt text, lies outside every
    axes (its box meets none), and no title, label or legend entry is written the ASCII way."""
    import re

    import matplotlib.pyplot as plt
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    with plt.rc_context({"legend.fontsize": 20, "legend.frameon": True}):
        figures = _figures()
    for name, figure in figures.items():
        canvas = FigureCanvasAgg(figure)  # the Figure objects of kovrod.plots.rods have no pyplot canvas
        canvas.draw()
        renderer = canvas.get_renderer()
        legends = [ax.get_legend() for ax in figure.axes if ax.get_legend() is not None]
        assert legends, name
        for legend in legends:
            assert {text.get_fontsize() for text in legend.get_texts()} == {8.0}, name
            assert not legend.get_frame_on(), name
            box = legend.get_window_extent(renderer)
            assert not any(box.overlaps(ax.get_window_extent(renderer)) for ax in figure.axes), name
        texts = [t.get_text() for ax in figure.axes for t in (ax.title, ax.xaxis.label, ax.yaxis.label, *ax.texts)]
        texts += [t.get_text() for legend in legends for t in legend.get_texts()]
        assert [t for t in texts if re.search(ASCII, t)] == [], name
        assert {"$a$", "$b$"} <= set(texts) or name in ("departure chart", "work-precision"), name
        plt.close(figure)


def test_the_ascii_label_pattern_sees_what_it_should():
    import re

    for label in ("a -> 0 (b = 1)", "1 <= n", "slope ln 10 / mu", "leaf m.g = 0", "p^(-1/2)", "s in [0, 30]"):
        assert re.search(ASCII, label), label
    for label in (r"$a \to 0$ ($b = 1$)", r"$\mu$", r"$s \in [0, 30]$", r"$\mathbf{m}\cdot\mathbf{g} = 0$", "Goryachev II", "normal, $c = 0$"):
        assert not re.search(ASCII, label), label


def test_every_figure_function_runs_under_the_style_file():
    """The figure functions of every module of kovrod.plots are wrapped by kovrod.plots.styled."""
    import importlib
    import inspect
    from pathlib import Path

    import kovrod.plots

    figure_functions = {"chaos": {"chaos_map_figure", "section_figure"}, "nonintegrability": {"plane_figure"},
                        "numerics": {"work_precision_figure"}, "plane": {"fig2", "fig6", "fig6_figure"},
                        "rods": {"departure_chart", "figure5", "plot3d"}, "search": {"integrability_plane"},
                        "stability": {"stability_chart"}, "waves": {"plot_condition_curves", "plot_wave"}}
    assert set(figure_functions) == {p.stem for p in Path(kovrod.plots.__file__).parent.glob("*.py")} - {"__init__"}
    for module, names in figure_functions.items():
        module = importlib.import_module(f"kovrod.plots.{module}")
        for name in module.__all__:
            function = getattr(module, name)
            if inspect.isfunction(function):
                assert hasattr(function, "__wrapped__") == (name in names), (module.__name__, name)
    assert kovrod.plots.STYLE.is_file()


def test_a_figure_function_keeps_the_interactive_switch_its_backend_turned_on():
    """A notebook's inline backend loads with the first figure, inside the style's context, and turns
    ``interactive`` on; the context must not turn it off again (the notebook's later figures would not show)."""
    import matplotlib

    from kovrod.plots import styled

    @styled
    def first_figure():
        matplotlib.interactive(True)  # what loading the inline backend does
        return matplotlib.rcParams["legend.fontsize"]

    before, size = matplotlib.is_interactive(), matplotlib.rcParams["legend.fontsize"]
    try:
        matplotlib.interactive(False)
        assert first_figure() == 8.0 and matplotlib.is_interactive()
        assert matplotlib.rcParams["legend.fontsize"] == size  # the style itself is undone
    finally:
        matplotlib.interactive(before)


def test_the_notebooks_label_their_own_figures_in_mathtext(repo_root):
    """The labels, titles and legend entries that the notebooks write themselves: none the ASCII way."""
    import re

    import nbformat

    literal = re.compile(r"""(?:label|title)\s*=\s*r?f?r?"([^"]*)"|set_[xyz]?(?:label|title)\(\s*r?f?r?"([^"]*)\"""")
    found = []
    for path in sorted((repo_root / "notebooks").glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            if cell.cell_type == "code":
                found += [f"{path.name}: {text}" for match in literal.finditer(cell.source)
                          for text in match.groups() if text and re.search(ASCII, text)]
    assert found == []
    assert literal.search('ax.set_xlabel("1 - c^2")') and literal.search('plot(x, label=r"$a \\to 0$")')


def test_the_stability_chart_draws_both_branches_on_one_colour_scale():
    """Two panels (binormal, normal) and one colour bar; the normal branch's unstable waves (growth rate > 0 at
    a = 1/2, c = 1/4: the README's table) colour the shared scale; labels in mathtext."""
    import re

    import matplotlib.pyplot as plt
    from matplotlib.collections import QuadMesh

    from kovrod.plots.stability import stability_chart

    figure = stability_chart(["1/2"], ["1/4"], points=24, half_length=8)
    panels = [ax for ax in figure.axes if ax.get_title()]
    assert [ax.get_title() for ax in panels] == ["binormal branch", "normal branch"] and len(figure.axes) == 3
    meshes = [next(c for c in ax.collections if isinstance(c, QuadMesh)) for ax in panels]
    assert meshes[0].get_clim() == meshes[1].get_clim() and meshes[1].get_array().max() > 0.1
    texts = [t.get_text() for ax in figure.axes for t in (ax.xaxis.label, ax.yaxis.label)]
    assert [t for t in texts if t and re.search(ASCII, t)] == [] and "$a$" in texts
    plt.close(figure)


def test_the_labels_of_a_flattened_rod_box_sit_by_their_axes():
    """Fig. 5's boxes are ~8 times longer along x than along y and z: the y and z labels and tick labels end within
    4% of the figure's width of their own axis line (mplot3d alone put them ~13% away, out past the box)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from kovrod.plots.rods import figure5

    figure = figure5()
    canvas = FigureCanvasAgg(figure)
    canvas.draw()
    renderer = canvas.get_renderer()
    width = figure.bbox.width
    for axes in figure.axes:
        for axis in (axes.yaxis, axes.zaxis):
            line = axis.line.get_window_extent(renderer)
            texts = [axis.label, *(tick.label1 for tick in axis.get_major_ticks() if tick.label1.get_text())]
            assert len(texts) >= 2
            for text in texts:
                box = text.get_window_extent(renderer)
                gap = max(box.x0 - line.x1, line.x0 - box.x1, 0.0)
                assert gap < 0.04 * width, (axis.label.get_text(), text.get_text(), gap / width)
