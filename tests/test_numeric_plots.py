"""The work-precision figure: one row of panels per problem, one curve per method family."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")

from kovrod.plots.numerics import family, work_precision_figure  # noqa: E402


def rows():
    base = {"evaluations": 100, "drift": 1e-9, "note": "", "tol": ""}
    return [
        {**base, "problem": "p1", "method": "taylor", "precision": "double", "seconds": 0.1, "error": 1e-10},
        {**base, "problem": "p1", "method": "taylor", "precision": "double", "seconds": 0.2, "error": 1e-13},
        {**base, "problem": "p1", "method": "taylor", "precision": "30 digits", "seconds": 1.0, "error": 0.0},
        {**base, "problem": "p1", "method": "heyoka", "precision": "30 digits", "seconds": 0.5, "error": 1e-29},
        {**base, "problem": "p2", "method": "odefun", "precision": "20 digits", "seconds": 30.0, "error": "",
         "note": "exceeded time_budget"},
        {**base, "problem": "p2", "method": "dop853", "precision": "double", "seconds": 0.01, "error": 1e-8},
        {**base, "problem": "T1 p1", "method": "taylor", "precision": "30 digits", "seconds": 1.0, "error": 1e-30},
    ]


def test_families():
    """The curve of a row is its method and number type; heyoka's multiprecision type is 'real'."""
    assert [family(r) for r in rows()[:6]] == ["taylor double", "taylor double", "taylor mpmath", "heyoka real",
                                               "odefun mpmath", "dop853 double"]


def test_figure_layout_and_file(tmp_path):
    """Two problems (the target row is skipped) -> 2 x 2 panels; p1 has three curves (taylor double with
    two points, taylor mpmath, heyoka real), p2 one (the over-budget odefun row has no error to draw);
    the zero error is drawn at 1e-60."""
    path = tmp_path / "wp.png"
    figure = work_precision_figure(rows(), path)
    axes = figure.axes
    assert len(axes) == 4 and path.stat().st_size > 1000
    assert [line.get_label() for line in axes[0].get_lines()] == ["taylor double", "taylor mpmath", "heyoka real"]
    assert len(axes[0].get_lines()[0].get_xdata()) == 2
    assert list(axes[0].get_lines()[1].get_ydata()) == [1e-60]
    assert [line.get_label() for line in axes[2].get_lines()] == ["dop853 double"]
