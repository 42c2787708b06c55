"""Rod shapes: the material frame and the centreline from the twist vector ``k(s)``.

The directors obey ``d_i' = k x d_i`` with ``k = k1 d1 + k2 d2 + k3 d3``; with the
rows of ``Q`` the directors in space, ``Q' = W(s) Q``, ``W_ij = eps_ijl k_l``,
a linear equation whose coefficient depends on ``s`` only.  It is integrated
with the fourth-order Magnus method (two Gauss points): each step multiplies
by the exact rotation ``exp(-[w]x)`` (Rodrigues' formula) with

    w = h/2 (k(a) + k(b)) + sqrt(3)/12 h^2 (k(a) x k(b)),

so the frame stays orthonormal to rounding whatever the step.  The
material frame never degenerates (the Frenet frame breaks where the
curvature vanishes).  The centreline ``R' = d3`` follows by Simpson's rule
with the frame at the midpoint from a half Magnus step.  The arithmetic is
float64, or mpmath at ``dps`` digits (arrays of ``mpf``): a shape is kept at
the precision of the twist it is built from, and says which (``RodShape.dps``).

A circle: ``k = (0, 1, 0)``, so ``d3' = d1`` and ``d1' = -d3``; from ``d1 = e1``,
``d3 = e3`` the centreline is ``R(s) = (1 - cos s, 0, sin s)``, and ``R(pi) = (2, 0, 0)``.

>>> import numpy as np
>>> rod = reconstruct(lambda s: np.tile([0.0, 1.0, 0.0], (len(s), 1)), np.linspace(0, np.pi, 65))
>>> bool(np.allclose(rod.centreline[-1], [2.0, 0.0, 0.0], atol=1e-8)), rod.orthonormality_error < 1e-14
(True, True)
"""

from __future__ import annotations

from collections.abc import Callable
from contextlib import nullcontext
from dataclasses import dataclass
from typing import Any

import mpmath
import numpy as np

from kovrod.core.params import Exact
from kovrod.core.errors import InputError
from kovrod.models.static import StaticRod, straight_only

Twist = Callable[[np.ndarray], np.ndarray]


@dataclass(frozen=True)
class RodShape:
    """A rod's shape: arc lengths ``s`` (n,), frames (n, 3, 3) with rows ``d1, d2, d3`` in space, centreline (n, 3).

    ``dps`` is the precision of the arrays: ``None`` for float64, else the digits of their ``mpmath.mpf``
    entries (object arrays).
    """

    s: np.ndarray
    frames: np.ndarray
    centreline: np.ndarray
    dps: int | None = None

    @property
    def orthonormality_error(self) -> float:
        """``max_s |Q Q^T - I|`` (entrywise): the drift of the frame from a rotation (computed at the shape's precision)."""
        with self._precision():
            gram = np.einsum("nij,nkj->nik", self.frames, self.frames)
            return float(np.max(np.abs(gram - np.eye(3))))

    def _precision(self) -> Any:
        """The context for arithmetic on the arrays: mpmath at ``dps`` digits (mpf operations round to the
        working precision, not to their operands'), nothing for float64."""
        return mpmath.workdps(self.dps) if self.dps else nullcontext()

    def director(self, i: int) -> np.ndarray:
        """``d_i`` (i = 1, 2, 3) along the rod, shape (n, 3)."""
        return self.frames[:, i - 1, :]

    def hung(self, force: Any, axis: Any) -> RodShape:
        """The shape turned about its start so that ``force`` (body components at ``s[0]``) points along ``axis``.

        ``axis`` is a unit vector; a zero force leaves the shape as it is.  At the shape's precision.

        >>> shape = reconstruct(lambda s: np.zeros((len(s), 3)), [0.0, 1.0])  # straight along e3
        >>> shape.hung([1.0, 0.0, 0.0], [0.0, 0.0, 1.0]).centreline[-1].round(12).tolist()  # d1 now along z
        [-1.0, 0.0, 0.0]
        """
        with self._precision():
            in_space = self.frames[0].T @ np.asarray(force, dtype=self.frames.dtype)
            size = _norm(in_space)
            turn = np.eye(3) if size == 0 else align(in_space / size, np.asarray(axis, dtype=float))
            return RodShape(self.s, self.frames @ turn.T, self.centreline @ turn.T, self.dps)

    def as_double(self) -> RodShape:
        """The same shape rounded to float64 (itself when it is float64 already), e.g. for drawing.

        >>> shape = reconstruct(lambda s: np.zeros((len(s), 3), dtype=object), [0, 1], dps=20)
        >>> shape.dps, shape.centreline[-1].tolist(), shape.as_double().centreline.dtype
        (20, [mpf('0.0'), mpf('0.0'), mpf('1.0')], dtype('float64'))
        """
        if self.dps is None:
            return self
        return RodShape(*(np.asarray(v, dtype=float) for v in (self.s, self.frames, self.centreline)))


# Elementwise mpmath functions on object arrays of mpf (at the working precision when called).
_MP_SQRT = np.frompyfunc(mpmath.sqrt, 1, 1)
_MP_SINC = np.frompyfunc(mpmath.sinc, 1, 1)


def _norm(vectors: np.ndarray) -> np.ndarray:
    """Euclidean norms along the last axis, in the arrays' own arithmetic (float64, or mpf objects)."""
    if vectors.dtype == object:
        return _MP_SQRT(np.sum(vectors * vectors, axis=-1))
    return np.linalg.norm(vectors, axis=-1)


def skew(vectors: np.ndarray) -> np.ndarray:
    """``[v]x`` for each row ``v``: the matrices with ``[v]x u = v x u``, shape (m, 3, 3)."""
    x, y, z = vectors[..., 0], vectors[..., 1], vectors[..., 2]
    zero = np.zeros_like(x)
    return np.stack([np.stack([zero, -z, y], -1), np.stack([z, zero, -x], -1), np.stack([-y, x, zero], -1)], -2)


def rotation(vectors: np.ndarray) -> np.ndarray:
    """``exp(-[w]x)`` for each row ``w`` by Rodrigues' formula (exact rotations), shape (m, 3, 3).

    >>> bool(np.allclose(rotation(np.array([[0.0, 0.0, np.pi / 2]]))[0] @ [1.0, 0.0, 0.0], [0.0, -1.0, 0.0]))
    True
    """
    angle = _norm(vectors)[..., None, None]
    if vectors.dtype == object:  # sin(t)/t and (1 - cos t)/t^2 = sinc(t/2)^2 / 2, free of cancellation
        first, second = _MP_SINC(angle), _MP_SINC(angle / 2) ** 2 / 2
    else:  # sin(t)/t and (1 - cos t)/t^2, with their series where t is tiny
        small = angle < 1e-8
        safe = np.where(small, 1.0, angle)
        first = np.where(small, 1.0 - angle**2 / 6.0, np.sin(safe) / safe)
        second = np.where(small, 0.5 - angle**2 / 24.0, (1.0 - np.cos(safe)) / safe**2)
    generator = skew(-vectors)
    return np.eye(3) + first * generator + second * (generator @ generator)


def magnus_step(twist: Twist, start: np.ndarray, step: np.ndarray) -> np.ndarray:
    """The rotations carrying ``Q(start)`` to ``Q(start + step)`` (fourth order), shape (m, 3, 3).

    In float64, or in mpmath when ``start`` and ``step`` hold ``mpf`` (the Gauss points then at that precision).
    """
    root3 = mpmath.sqrt(3) if step.dtype == object else np.sqrt(3.0)
    gauss = np.concatenate([start + (0.5 - root3 / 6) * step, start + (0.5 + root3 / 6) * step])
    left, right = np.split(twist(gauss), 2)  # one call for both Gauss points
    h = step[:, None]
    vector = h / 2 * (left + right) + root3 / 12 * h**2 * np.cross(left, right)
    return rotation(vector)


def reconstruct(twist: Twist, s: Any, frame0: np.ndarray | None = None,
                origin: np.ndarray | None = None, *, dps: int | None = None) -> RodShape:
    """The rod with twist vector ``twist(s)`` (body components, (m,) -> (m, 3)) sampled at ``s``.

    ``frame0`` (rows ``d1, d2, d3`` at ``s[0]``; default the identity) and
    ``origin`` (default 0) place it in space.  ``dps=None`` computes in float64; ``dps`` digits
    compute in mpmath: ``s`` is converted exactly (ints, fractions, strings such as ``"1/10"``, ``mpf``;
    :func:`kovrod.numeric.exact_mpf`), ``frame0`` and ``origin`` too (a float at its binary value), and
    ``twist`` receives and returns object arrays of ``mpf``.
    """
    if dps is not None and (isinstance(dps, bool) or not isinstance(dps, int) or dps < 1):
        raise InputError(f"dps must be a positive integer (or None for float64), got {dps!r}")
    with mpmath.workdps(dps) if dps else nullcontext():
        if dps is None:
            s = np.asarray(s, dtype=float)

            def number(values: Any) -> np.ndarray:
                return np.asarray(values, dtype=float)
        else:
            from kovrod.numeric import exact_mpf

            s = np.array([exact_mpf(v, "an arc length") for v in np.ravel(np.asarray(s, dtype=object))])

            def number(values: Any) -> np.ndarray:  # frame0, origin: exactly, floats at their binary value
                values = np.asarray(values, dtype=object)
                return np.array([exact_mpf(v, "frame0 and origin", allow_float=True) for v in values.ravel()],
                                dtype=object).reshape(values.shape)
        if s.ndim != 1 or len(s) < 2 or not np.all(np.diff(s) > 0):
            raise InputError("the arc lengths must be a strictly increasing 1-D array of at least two points")
        q0 = number(np.eye(3) if frame0 is None else frame0)
        if q0.shape != (3, 3) or np.max(np.abs(q0 @ q0.T - np.eye(3))) > 1e-12 or np.linalg.det(q0.astype(float)) < 0:
            raise InputError("frame0 must be a proper rotation matrix (rows d1, d2, d3)")
        start, steps = s[:-1], np.diff(s)
        # One call of twist for the full steps and the half steps (an orbit's twist integrates once per call).
        both = magnus_step(twist, np.concatenate([start, start]), np.concatenate([steps, steps / 2]))
        full, half = np.split(both, 2)
        frames = np.empty((len(s), 3, 3), dtype=s.dtype)
        frames[0] = q0
        for n, step in enumerate(full):
            frames[n + 1] = step @ frames[n]
        middle = np.einsum("nij,njk->nik", half, frames[:-1])[:, 2, :]  # d3 at the midpoints
        tangents = frames[:, 2, :]
        increments = steps[:, None] / 6 * (tangents[:-1] + 4 * middle + tangents[1:])
        centreline = np.tile(number(np.zeros(3) if origin is None else origin), (len(s), 1))
        centreline[1:] += np.cumsum(increments, axis=0)
    return RodShape(s, frames, centreline, dps)


def grid(start: float, stop: float, spacing: float) -> np.ndarray:
    """Uniform arc lengths from ``start`` to ``stop`` with at most ``spacing`` between points.

    >>> grid(0.0, 1.0, 0.3)
    array([0.  , 0.25, 0.5 , 0.75, 1.  ])
    """
    if not stop > start or not spacing > 0:
        raise InputError(f"expected start < stop and a positive spacing, got {start}, {stop}, {spacing}")
    return np.linspace(start, stop, int(np.ceil((stop - start) / spacing)) + 1)



@dataclass(frozen=True)
class Localized:
    """A homoclinic twistless rod sampled for plotting, with how its window and spacing were chosen."""

    rod: RodShape
    branch: str
    window: float
    spacing: float
    width: float
    force: np.ndarray


@straight_only
def homoclinic_rod(model: StaticRod = StaticRod("1/2"), branch: str = "binormal", lam: Exact = 1, torsion: Exact = 1, *,
                   eps: float = 1e-3, angle: float = 0.05, refine: int = 1) -> Localized:
    """The homoclinic rod of :func:`kovrod.analysis.twistless.homoclinic_orbit`, placed with its force along +x.

    Window: ``|s| <= acosh(1/eps)/mu``, where the curvature ``2 mu sech(mu s)`` has
    dropped to ``eps`` times its peak (outside, the rod is straight to that
    accuracy).  Spacing: the frame turns by at most ``angle/refine`` radians per
    sample (``angle / max |k|``, ``|k|^2 = k^2 + tau^2``, largest at the peak).
    The ribbon's half-width is 0.4 times the radius ``k/(k^2 + tau^2)`` of the central helix.
    A symbolic ``b`` puts the rod on the branch (:func:`kovrod.analysis.twistless.branch_point`).

    >>> round(homoclinic_rod(eps=1e-2).window, 6)  # acosh(100), mu = 1
    5.298292
    """
    import sympy as sp

    from kovrod.analysis.twistless import branch_point, homoclinic_orbit

    if not 0 < eps < 1 or not angle > 0 or int(refine) != refine or refine < 1:
        raise InputError(f"expected 0 < eps < 1, angle > 0 and a positive integer refine, got {eps}, {angle}, {refine}")
    if model.b.free_symbols:
        on_branch = branch_point(model, branch)
        if on_branch is None:
            raise InputError(f"no positive b puts a = {model.a} on the {branch} branch")
        model = on_branch
    orbit = homoclinic_orbit(model, branch, lam, torsion)
    rate = float(orbit.rate)
    window = float(np.arccosh(1 / eps)) / rate
    s_symbol = sp.Symbol("s", real=True)
    components = [sp.lambdify(s_symbol, x, modules="numpy") for x in orbit.closed_form]

    def state(arc: np.ndarray) -> np.ndarray:
        return np.stack([np.broadcast_to(np.asarray(f(arc), dtype=float), arc.shape) for f in components])

    peak = np.linalg.norm(np.array(orbit.initial[:3], dtype=float))
    coarse = grid(-window, window, angle / peak)
    arc = np.linspace(-window, window, (len(coarse) - 1) * int(refine) + 1)

    def twist(arc: np.ndarray) -> np.ndarray:
        return state(arc)[:3].T

    force_body = state(np.array([-window]))[3:, 0]
    placed = reconstruct(twist, arc).hung(force_body, [1.0, 0.0, 0.0])
    kappa, twist_rate = float(orbit.initial[0] + orbit.initial[1]), float(orbit.initial[2])
    width = 0.4 * abs(kappa) / (kappa**2 + twist_rate**2)
    return Localized(placed, branch, window, float(arc[1] - arc[0]), width, placed.frames[0].T @ force_body)


def align(direction: np.ndarray, target: np.ndarray) -> np.ndarray:
    """A rotation taking the unit vector ``direction`` to the unit vector ``target`` (float64, or mpf objects).

    >>> bool(np.allclose(align(np.array([0.0, 1.0, 0.0]), np.array([0.0, 0.0, 1.0])) @ [0, 1, 0], [0, 0, 1]))
    True
    """
    axis = np.cross(direction, target)
    sine, cosine = _norm(axis), np.dot(direction, target)
    if sine < 1e-15:
        if cosine > 0:
            return np.eye(3)
        other = np.eye(3)[int(np.argmin(np.abs(target)))]  # a half turn about an axis normal to target
        normal = np.cross(target, other)
        normal = normal / _norm(normal)
        return 2 * np.outer(normal, normal) - np.eye(3)
    angle = mpmath.atan2(sine, cosine) if axis.dtype == object else np.arctan2(sine, cosine)
    return rotation(-axis[None, :] / sine * angle)[0]


__all__ = ["Localized", "RodShape", "align", "grid", "homoclinic_rod", "magnus_step", "reconstruct", "rotation", "skew"]
