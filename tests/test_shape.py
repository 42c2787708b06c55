"""Tests for kovrod.analysis.shape (material frame and centreline) and the Fig. 5 ribbons (kovrod.plots.rods)."""

import numpy as np
import pytest

from kovrod.analysis import shape
from kovrod.core.errors import InputError
from kovrod.models.static import StaticRod


def _constant(vector):
    return lambda s: np.tile(np.asarray(vector, float), (len(s), 1))


def test_rotation_is_rodrigues():
    """exp(-[w]x) for w = (0, 0, t) is the rotation by -t about e3: e1 -> (cos t, -sin t, 0); tiny w uses the series."""
    t = 0.7
    matrix = shape.rotation(np.array([[0.0, 0.0, t], [1e-10, 0.0, 0.0]]))
    assert np.allclose(matrix[0] @ [1.0, 0.0, 0.0], [np.cos(t), -np.sin(t), 0.0], atol=1e-15)
    assert np.allclose(matrix[1], np.eye(3), atol=1e-9)


def test_constant_twist_is_a_helix():
    """Constant k = (0, kappa, tau): a helix of radius kappa/(kappa^2 + tau^2) about the fixed Darboux vector
    w = k1 d1 + k2 d2 + k3 d3 (in space), advancing tau/|k| per unit arc length along it.  The Magnus step is exact
    for constant k, so the frame is exp(-s [k]x) Q0 to rounding."""
    kappa, tau = 0.8, 0.6
    s = np.linspace(0.0, 20.0, 401)
    rod = shape.reconstruct(_constant([0.0, kappa, tau]), s)
    exact = shape.rotation(np.outer(s, [0.0, kappa, tau]))
    assert np.max(np.abs(rod.frames - exact)) < 1e-12
    axis = np.array([0.0, kappa, tau]) / np.hypot(kappa, tau)  # Darboux vector in space (Q0 = I)
    radius = kappa / (kappa**2 + tau**2)
    # The axis passes at distance radius along the principal normal N(0) = d1(0) = e1 (d3' = k2 d1 - k1 d2).
    relative = rod.centreline - radius * np.array([1.0, 0.0, 0.0])
    along = relative @ axis
    radial = relative - np.outer(along, axis)
    assert np.allclose(np.linalg.norm(radial, axis=1), radius, atol=1e-9)
    assert np.allclose(along, s * tau / np.hypot(kappa, tau), atol=1e-9)


def test_constant_twist_frame_at_30_digits():
    """The same exactness in mpmath: at dps = 30 the frame of a constant twist is exp(-s [k]x) (mpmath's expm,
    independent of the code's Rodrigues formula) to 30 digits; the float64 frame only to about 16."""
    import mpmath

    with mpmath.workdps(30):
        k = [mpmath.mpf(0), mpmath.mpf(4) / 5, mpmath.mpf(3) / 5]

        def twist(s):
            return np.array([k] * len(s), dtype=object)

        rod = shape.reconstruct(twist, [mpmath.mpf(i) / 2 for i in range(41)], dps=30)
        generator = mpmath.matrix([[0, -k[2], k[1]], [k[2], 0, -k[0]], [-k[1], k[0], 0]])
        exact = mpmath.expm(-20 * generator)
        gap = max(abs(rod.frames[-1][i, j] - exact[i, j]) for i in range(3) for j in range(3))
        double = shape.reconstruct(_constant([0.0, 0.8, 0.6]), np.linspace(0.0, 20.0, 41))
        gap_double = max(abs(mpmath.mpf(double.frames[-1][i, j]) - exact[i, j]) for i in range(3) for j in range(3))
    assert rod.dps == 30 and rod.frames.dtype == object and double.dps is None
    with mpmath.workdps(30):  # placed in space by frame0 and origin, still at 30 digits
        turned = shape.reconstruct(twist, [0, 20], frame0=np.diag([1, -1, -1]), origin=["1/3", 0, 0], dps=30)
        gap_placed = max(abs(turned.frames[-1][i, j] - (exact * mpmath.diag([1, -1, -1]))[i, j])
                         for i in range(3) for j in range(3))
        assert gap_placed < 1e-28 and abs(turned.centreline[0][0] - mpmath.mpf(1) / 3) < 1e-29
    assert gap < 1e-28 < 1e-17 < gap_double
    assert rod.orthonormality_error < 1e-28 and rod.as_double().frames.dtype == np.float64


def test_fourth_order_convergence():
    """Magnus (Gauss, order 4) with Simpson: halving the step divides the centreline error by about 16."""
    twist = lambda s: np.stack([np.sin(s), 1 + 0.5 * np.cos(2 * s), 0.3 + 0 * s], axis=1)  # noqa: E731
    reference = shape.reconstruct(twist, np.linspace(0, 6, 3201)).centreline[-1]
    errors = [np.linalg.norm(shape.reconstruct(twist, np.linspace(0, 6, n + 1)).centreline[-1] - reference)
              for n in (50, 100)]
    assert 12 < errors[0] / errors[1] < 20


def test_bad_input():
    with pytest.raises(InputError, match="strictly increasing"):
        shape.reconstruct(_constant([0, 1, 0]), np.array([0.0, 1.0, 1.0]))
    with pytest.raises(InputError, match="proper rotation"):
        shape.reconstruct(_constant([0, 1, 0]), np.linspace(0, 1, 5), frame0=np.diag([1.0, 1.0, -1.0]))
    with pytest.raises(InputError):
        shape.homoclinic_rod(eps=2.0)
    with pytest.raises(InputError, match="must be exact in arbitrary precision"):  # no float into a 30-digit shape
        shape.reconstruct(_constant([0, 1, 0]), [0, 0.1], dps=30)
    with pytest.raises(InputError, match="dps must be a positive integer"):
        shape.reconstruct(_constant([0, 1, 0]), [0, 1], dps=30.0)


@pytest.mark.parametrize("branch, a, b", [("binormal", "1/2", 1), ("normal", "1/2", 2)])
def test_homoclinic_rod(branch, a, b):
    """Window: sech(mu S) = eps, so S = acosh(1/eps)/mu (lam = 1/4: mu = 1/2, eps = 1e-2: S = 2 acosh(100) = 10.597).
    Spacing: angle/|k(0)|, |k(0)|^2 = 4 lam + tau^2 = 2.  The frame stays orthonormal below 1e-12; the ends are
    straight and along the force g = T d3 (k -> 0 there, g1 = -a k' -> 0, g2 -> 0)."""
    rod = shape.homoclinic_rod(StaticRod(a, b), branch, "1/4", 1, eps=1e-2)
    assert rod.window == pytest.approx(2 * np.arccosh(100.0), rel=1e-12)
    assert 0.05 / np.sqrt(2.0) * 0.99 < rod.spacing <= 0.05 / np.sqrt(2.0)
    assert rod.rod.orthonormality_error < 1e-12
    for end in (0, -1):
        assert np.allclose(rod.rod.director(3)[end], [1.0, 0.0, 0.0], atol=2e-2)
    assert np.allclose(rod.force / np.linalg.norm(rod.force), [1.0, 0.0, 0.0], atol=1e-12)


def test_fig5_sampling_tolerance():
    """Halving the spacing moves no point of the picture by more than 1e-3 of its extent: compare the ribbon edges
    at the common samples and the coarse polyline's chord midpoints with the fine samples between them
    (chord sagitta ~ h^2 |k| / 8 with h |k| <= 0.05: below 3e-4 / |k| here)."""
    from kovrod.plots.rods import FIGURE5, ribbon

    for branch, model in FIGURE5:
        coarse, fine = (shape.homoclinic_rod(model, branch, "1/4", 1, eps=1e-2, refine=r) for r in (1, 2))
        edges_c, edges_f = np.array(ribbon(coarse)), np.array(ribbon(fine))
        extent = np.ptp(edges_f.reshape(3, -1), axis=1).max()
        assert np.max(np.abs(edges_f[:, :, ::2] - edges_c)) < 1e-3 * extent
        chords = (edges_c[:, :, 1:] + edges_c[:, :, :-1]) / 2
        assert np.max(np.abs(edges_f[:, :, 1::2] - chords)) < 1e-3 * extent
        # control: with 20 times the angle per sample (1 rad), the chords miss the curve by more than the tolerance
        rough, rough_fine = (shape.homoclinic_rod(model, branch, "1/4", 1, eps=1e-2, angle=1.0, refine=r) for r in (1, 2))
        edges_r, edges_rf = np.array(ribbon(rough)), np.array(ribbon(rough_fine))
        chords = (edges_r[:, :, 1:] + edges_r[:, :, :-1]) / 2
        assert np.max(np.abs(edges_rf[:, :, 1::2] - chords)) > 1e-3 * extent


def test_figures_render():
    """Fig. 5 has two 3-D panels; the departure chart has the predicted line and one series per method."""
    from kovrod.plots.rods import departure_chart, figure5

    figure = figure5()
    assert len(figure.axes) == 2 and all(ax.name == "3d" for ax in figure.axes)
    chart = departure_chart({"double": [(16, 15.7)], "mpmath": [(20, 21.9), (30, 33.2)]})
    assert len(chart.axes[0].lines) == 3


def test_ribbon_director():
    """The strip's edges are R +- w d_i: for d1 and d2 the edge offsets are orthogonal (d1 . d2 = 0) and of length w."""
    from kovrod.plots.rods import ribbon

    rod = shape.homoclinic_rod(StaticRod("1/2", 1), "binormal", "1/4", 1, eps=1e-2)
    offsets = [(np.array(ribbon(rod, i))[:, 1] - np.array(ribbon(rod, i))[:, 0]).T / 2 for i in (1, 2)]
    assert np.allclose(np.linalg.norm(offsets[0], axis=1), rod.width)
    assert np.max(np.abs(np.sum(offsets[0] * offsets[1], axis=1))) < 1e-12
    with pytest.raises(ValueError, match="d1 or d2"):
        ribbon(rod, 3)


def test_tube_and_strip_geometry():
    """Tube circles lie at the radius from the centreline, normal to d3; the strip's edges at the half-width."""
    from kovrod.plots.rods import strip, tube

    rod = shape.homoclinic_rod(StaticRod("1/2", 1), "binormal", "1/4", 1, eps=1e-2).rod
    points = np.stack(tube(rod, 0.1, sides=8), axis=-1)  # (sides + 1, n, 3)
    offsets = points - rod.centreline
    assert np.allclose(np.linalg.norm(offsets, axis=-1), 0.1)
    assert np.max(np.abs(np.einsum("knj,nj->kn", offsets, rod.director(3)))) < 1e-12
    edges = np.stack(strip(rod, 0.2, 2), axis=-1)
    assert np.allclose(edges[1] - edges[0], 0.4 * rod.director(2))
    with pytest.raises(ValueError, match="radius"):
        tube(rod, 0.0)


def test_plot3d_draws_with_equal_scales():
    import matplotlib

    from kovrod.plots.rods import plot3d

    matplotlib.use("Agg")
    rod = shape.homoclinic_rod(StaticRod("1/2", 2), "normal", "1/4", 1, eps=1e-2).rod
    for style in ("tube", "ribbon"):
        axes, key = plot3d(rod, style, title="a rod").axes
        assert key.get_ylabel() == "arc length $s$" and axes.get_title() == "a rod"
        spans = [np.ptp(limits) for limits in (axes.get_xlim(), axes.get_ylim(), axes.get_zlim())]
        box = axes.get_box_aspect()
        assert np.allclose(np.array(spans) / spans[0], box / box[0]) and axes.get_xlabel() == "$x$"  # equal units
    with pytest.raises(ValueError, match="style"):
        plot3d(rod, "wire")


def test_plot3d_gives_the_short_axes_of_a_slender_rod_one_tick_inside_their_range():
    """A rod 16 times longer than wide: y and z are foreshortened into one corner, where two axes' tick labels
    collided; each now has one tick, inside its range, and x keeps several."""
    import matplotlib

    from kovrod.plots.rods import plot3d

    matplotlib.use("Agg")
    rod = shape.homoclinic_rod(StaticRod("1/2", 1), "binormal", "1/4", 1, eps=1e-2).rod
    axes = plot3d(rod, "ribbon").axes[0]
    counts = []
    for axis, (low, high) in zip((axes.xaxis, axes.yaxis, axes.zaxis), (axes.get_xlim(), axes.get_ylim(), axes.get_zlim())):
        counts.append(sum(low <= tick <= high for tick in axis.get_majorticklocs()))
    assert counts[0] >= 4 and counts[1:] == [1, 1], counts
