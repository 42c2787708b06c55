"""The Kirchhoff analogy: maps from the heavy rigid body (:mod:`kovrod.models.rigid`) onto the static rod.

A map is fixed by three choices:

* the body axis ``j`` that carries the centre of mass ``X = X_j e_j`` becomes the
  rod's tangent, ``d3 = s3 e_j`` (``s3 = +1``: d3 points to the centre of mass,
  as in the paper's Table 1; ``s3 = -1``: away from it, as in (3.1));
* one of the two other axes ``p`` becomes ``d1 = s1 e_p``; then ``d2 = d3 x d1``
  (so the frame stays right-handed) lies along the third axis ``q``;
* a time scale ``alpha``: ``s = alpha t``.

Body components turn with the frame, ``v_rod = R v_body`` (rows of ``R``: d1, d2, d3),
the twist is the angular velocity per unit arc length, ``k = R kappa / alpha``, and
the force is ``g = lam R gamma`` with ``lam = -s3 X_j / (alpha^2 I_p)``.  The rod's
stiffness ratios are the moments normalised by the d1 moment,
``a = I_q / I_p``, ``b = I_j / I_p``.  :func:`analogy_check` proves, for symbolic
moments, centre of mass and ``alpha``, that the map carries the Euler–Poisson
field onto :func:`kovrod.models.kirchhoff.static_system` ``(a, b)`` with arc length
``s = alpha t`` (``pushforward_residual`` with ``scale = alpha``).

>>> from kovrod.core.symbols import I1, I2
>>> paper = PAPER_31
>>> paper.stiffness((I1, I2, I3))
(I1/I3, I2/I3)
>>> analogy_check(paper).status
'proved'
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache

import sympy as sp

from kovrod.core.parse import expression
from kovrod.core.checks import Check, identity_check
from kovrod.models.kirchhoff import static_system
from kovrod.core.errors import InputError
from kovrod.models.rigid import CENTRE, GAMMA, KAPPA, I3, X1, euler_poisson, moments
from kovrod.core.symbols import G, K, a, b
from kovrod.core.poly import expanded, fraction, fraction_in, from_fraction, leading_coefficient
from kovrod.core.system import canonical_form, pushforward_residual

alpha = sp.Symbol("alpha", positive=True)

AXES = ("1", "2", "3")


@dataclass(frozen=True)
class Analogy:
    """One rigid body -> rod map: centre-of-mass axis -> d3, axis ``d1`` -> d1, orientation signs."""

    centre: int
    d1: int
    d3_sign: int = -1
    d1_sign: int = 1

    def __post_init__(self) -> None:
        if self.centre not in (0, 1, 2) or self.d1 not in (0, 1, 2) or self.d1 == self.centre:
            raise InputError(f"expected two different body axes 0, 1, 2, got centre={self.centre}, d1={self.d1}")
        if self.d3_sign not in (1, -1) or self.d1_sign not in (1, -1):
            raise InputError(f"orientation signs must be +1 or -1, got {self.d3_sign}, {self.d1_sign}")

    @property
    def d2(self) -> int:
        """The body axis that becomes d2."""
        return 3 - self.centre - self.d1

    def frame(self) -> sp.Matrix:
        """The rotation ``R``: its rows are d1, d2, d3 in body components (``det R = +1``)."""
        d3 = sp.zeros(3, 1)
        d3[self.centre] = self.d3_sign
        d1 = sp.zeros(3, 1)
        d1[self.d1] = self.d1_sign
        d2 = d3.cross(d1)
        return sp.Matrix.hstack(d1, d2, d3).T

    def stiffness(self, I: Sequence[sp.Expr]) -> tuple[sp.Expr, sp.Expr]:
        """The rod's ``(a, b) = (I_q / I_p, I_j / I_p)``: moments normalised by the d1 moment."""
        values = moments(I)
        return values[self.d2] / values[self.d1], values[self.centre] / values[self.d1]

    def force_scale(self, I: Sequence[sp.Expr], Xj: sp.Expr, time_scale: sp.Expr = alpha) -> sp.Expr:
        """``lam`` in ``g = lam R gamma``: ``-s3 X_j / (alpha^2 I_p)``."""
        return -self.d3_sign * Xj / (time_scale**2 * moments(I)[self.d1])

    def axes(self) -> tuple[tuple[int, int], ...]:
        """The rows of :meth:`frame` as ``(body axis, sign)``: ``d_i = sign e_axis`` (a signed permutation).

        >>> PAPER_31.axes()
        ((2, 1), (0, -1), (1, -1))
        """
        return _axes(self)

    def change(self, I: Sequence[sp.Expr], Xj: sp.Expr, time_scale: sp.Expr = alpha) -> tuple[sp.Expr, ...]:
        """The rod state ``(k, g)`` as expressions in the body state ``(kappa, gamma)``: ``k = R kappa / alpha``,
        ``g = lam R gamma`` (``R`` a signed permutation: one term per component)."""
        scale = self.force_scale(I, Xj, time_scale)
        return (tuple(sign * KAPPA[axis] * (sp.S.One / time_scale) for axis, sign in self.axes())
                + tuple(scale * sign * GAMMA[axis] for axis, sign in self.axes()))

    def inverse(self, I: Sequence[sp.Expr], Xj: sp.Expr, time_scale: sp.Expr = alpha) -> dict[sp.Symbol, sp.Expr]:
        """The body state in terms of the rod state (a substitution for ``xreplace``): ``kappa = alpha R^T k``,
        ``gamma = R^T g / lam``."""
        scale = self.force_scale(I, Xj, time_scale)
        rows = {axis: (i, sign) for i, (axis, sign) in enumerate(self.axes())}
        kappa = [time_scale * rows[j][1] * K[rows[j][0]] for j in range(3)]
        gamma = [rows[j][1] * G[rows[j][0]] * (sp.S.One / scale) for j in range(3)]
        return dict(zip(KAPPA + tuple(GAMMA), kappa + gamma))

    def centre_of_mass(self, Xj: sp.Expr) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
        """``X`` with only the ``centre`` coordinate non-zero."""
        return tuple(Xj if i == self.centre else sp.Integer(0) for i in range(3))  # type: ignore[return-value]

    def label(self) -> str:
        """E.g. ``d3 = -e2, d1 = +e3, d2 = -e1``."""
        parts = [f"{name} = {'+' if sign > 0 else '-'}e{axis + 1}"
                 for name, (axis, sign) in zip(("d1", "d2", "d3"), self.axes())]
        return ", ".join(parts[2:] + parts[:2])


@cache
def _axes(analogy: Analogy) -> tuple[tuple[int, int], ...]:
    """:meth:`Analogy.axes`, read off the frame once per map."""
    R = analogy.frame()
    found = []
    for i in range(3):
        (axis,) = [j for j in range(3) if R[i, j] != 0]
        found.append((axis, int(R[i, axis])))
    return tuple(found)


# The paper's (3.1): X = (0, 1, 0), d1 = e3, d2 = -e1, d3 = -e2.
PAPER_31 = Analogy(centre=1, d1=2, d3_sign=-1, d1_sign=1)


def analogies() -> list[Analogy]:
    """All 24 maps: 3 centre-of-mass axes x 2 choices of d1 x 2 x 2 orientation signs."""
    return [Analogy(c, p, s3, s1) for c in range(3) for p in range(3) if p != c for s3 in (-1, 1) for s1 in (1, -1)]


@cache
def analogy_check(analogy: Analogy, I: tuple | None = None, Xj: sp.Expr | None = None,
                  time_scale: sp.Expr = alpha) -> Check:
    """Prove that ``analogy`` carries the Euler–Poisson field onto the rod ``(a, b)``, ``s = alpha t``.

    Symbolic moments and centre-of-mass coordinate by default.
    """
    values = moments(I)
    Xj = CENTRE[analogy.centre] if Xj is None else expression(Xj)
    a_value, b_value = analogy.stiffness(values)
    source = euler_poisson(values, analogy.centre_of_mass(Xj))
    residuals = pushforward_residual(source, static_system(a_value, b_value),
                                     analogy.change(values, Xj, time_scale), scale=time_scale)
    scale = "s = t" if time_scale == 1 else f"s = {time_scale} t"
    return identity_check("analogy", ["Euler-Poisson", "static"],
                          f"{analogy.label()}, {scale} maps the top I = ({', '.join(map(str, values))}) onto the rod "
                          f"(a, b) = ({a_value}, {b_value})", residuals)


def pulled_integral(analogy: Analogy, F: sp.Expr, I: Sequence[sp.Expr], Xj: sp.Expr,
                    time_scale: sp.Expr = alpha) -> sp.Expr:
    """A rigid-body function written in the rod's variables through ``analogy``."""
    return expanded(expression(F).xreplace(analogy.inverse(I, Xj, time_scale)))


def rescaling(pulled: sp.Expr, printed: sp.Expr) -> sp.Expr | None:
    """The constant ``c`` with ``pulled = c * printed`` (state-free), or None when there is none.

    Both are polynomials in the rod state: they are proportional exactly when
    ``pulled * LC(printed) - printed * LC(pulled)`` vanishes (exact Poly arithmetic).
    """
    pulled, printed = expression(pulled), expression(printed)
    found = fraction(sp.Add(pulled, printed, *K, *G, evaluate=False))
    if found is None:
        p, q = (sp.Poly(x, *K, *G) for x in (pulled, printed))
        if not (p * q.LC() - q * p.LC()).is_zero:
            return None
        return canonical_form(p.LC() / q.LC())
    symbols = found[2]
    state = [symbols.index(x) for x in (*K, *G)]
    p, q = (fraction_in(x, symbols) for x in (pulled, printed))
    p_lead, q_lead = (leading_coefficient(x[0], state) for x in (p, q))
    if p[0] * q_lead != q[0] * p_lead:  # p LC(q) - q LC(p), over the denominators (free of the state)
        return None
    return from_fraction(p_lead * q[1], q_lead * p[1], symbols)


# The top of (1.6): I = (2 I3, 2 I3, I3), X = (X1, 0, 0); d3 = -e1, d1 = +e2 gives (a, b) = (1/2, 1).
KOVALEVSKAYA_TOP = ((2 * I3, 2 * I3, I3), X1)
KOVALEVSKAYA_MAP = Analogy(centre=0, d1=1, d3_sign=-1, d1_sign=1)


def kovalevskaya_points_31() -> list[tuple[sp.Expr, sp.Expr]]:
    """Kovalevskaya's condition under the map (3.1) (``I = (a, b, 1)``, centre of mass on axis 2).

    Two equal moments, twice the third, with the centre of mass on one of the
    equal axes: the partner of axis 2 is axis 3 or axis 1.

    >>> kovalevskaya_points_31()
    [(1/2, 1), (2, 2)]
    """

    values = (a, b, sp.Integer(1))
    centre = PAPER_31.centre
    points = []
    for partner in (2, 0):
        third = 3 - centre - partner
        equations = [values[centre] - values[partner], values[partner] - 2 * values[third]]
        points.extend(tuple(point) for point in sp.linsolve(equations, [a, b]))
    return points


__all__ = ["AXES", "Analogy", "KOVALEVSKAYA_MAP", "KOVALEVSKAYA_TOP", "PAPER_31", "alpha", "analogies", "analogy_check",
           "kovalevskaya_points_31", "pulled_integral", "rescaling"]
