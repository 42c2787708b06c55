"""The heavy gyrostat and the Kirchhoff analogy of the pre-curved rod.

A gyrostat is a heavy rigid body (:mod:`kovrod.models.rigid`) carrying a rotor
spun at a constant rate about an axis fixed in the body: its angular momentum
is ``L = I kappa + l`` with a constant rotor (gyrostatic) momentum ``l`` in body
components.  Vector model, weight ``+gamma`` as in :mod:`kovrod.models.rigid`:

* ``dL/dt = X x gamma`` in space; in body components (transport theorem,
  :func:`kovrod.core.frame.transport`): ``I kappa' + kappa x (I kappa + l) = X x gamma``;
* ``gamma' + kappa x gamma = 0``.

The rod with intrinsic curvature and twist ``k0`` has ``m = B (k - k0)``: the term
``k x B k0`` of its moment balance is a constant momentum carried along, like the
rotor's.  :func:`rotor_momentum` derives which ``l`` an :class:`~kovrod.models.analogy.Analogy`
needs (it solves the pushforward equations for ``l``): ``l = -alpha I R^T k0``, the body's
inertia times the intrinsic twist read as an angular velocity, with a minus sign;
:func:`gyrostat_check` proves that the map then carries the gyrostat onto
:func:`kovrod.models.kirchhoff.static_system` ``(a, b, k0)``.

>>> from kovrod.models.analogy import PAPER_31
>>> rotor_momentum(PAPER_31, (1, 2, 3), (1, 0, 0), 1)
(0, 0, -3)
>>> gyrostat_check(PAPER_31).status
'proved'
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import cache

import sympy as sp

from kovrod.core.checks import Check, identity_check
from kovrod.core.frame import transport, vec
from kovrod.core.errors import InternalError
from kovrod.core.params import Exact
from kovrod.core.poly import expanded
from kovrod.core.symbols import CENTRE, GAMMA, KAPPA, K0, MOMENTS, dgamma1, dgamma2, dgamma3, dkappa1, dkappa2, dkappa3
from kovrod.core.system import System, diagonal_solution, pushforward_residual
from kovrod.models.analogy import Analogy, alpha
from kovrod.models.kirchhoff import intrinsic_curvature, static_system
from kovrod.models.rigid import BODY_STATE, Spec, centre, components, moments

#: The rotor momentum ``l = (l1, l2, l3)`` in body components.
l1, l2, l3 = sp.symbols("l1 l2 l3", real=True)
ROTOR = (l1, l2, l3)


def rotor(value: Spec = None) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The rotor momentum ``(l1, l2, l3)``: exact numbers of any sign, expressions, or symbols (None).

    >>> rotor((0, "1/2", None))
    (0, 1/2, l3)
    """
    return components(value, ROTOR, "components of the rotor momentum")


@cache
def _gyrostat(I: tuple[sp.Expr, ...], X: tuple[sp.Expr, ...], ell: tuple[sp.Expr, ...]) -> System:
    k, g, x = vec(KAPPA), vec(GAMMA), vec(X)
    momentum = vec([i * v for i, v in zip(I, KAPPA)]) + vec(ell)
    rate = vec([i * v for i, v in zip(I, (dkappa1, dkappa2, dkappa3))])  # I and l are constant in the body
    equations = [expanded(e) for e in list(transport(momentum, rate, k) - x.cross(g))
                 + list(transport(g, vec((dgamma1, dgamma2, dgamma3)), k))]
    rhs = diagonal_solution(equations, (dkappa1, dkappa2, dkappa3, dgamma1, dgamma2, dgamma3))
    free = set().union(*(e.free_symbols for e in I + X + ell))
    parameters = tuple(p for p in MOMENTS + CENTRE + ROTOR if p in free)
    parameters += tuple(sorted(free - set(parameters), key=str))
    return System(BODY_STATE, rhs, parameters, name="heavy gyrostat", independent=sp.Symbol("t", real=True))


def gyrostat(I: Spec = None, X: Spec = None, ell: Spec = None) -> System:
    """The heavy gyrostat in ``(kappa, gamma)``, derived from its balance laws (moments ``I``, centre of mass
    ``X``, rotor momentum ``ell``; None keeps a triple symbolic).  ``ell = 0`` is Euler-Poisson.

    >>> gyrostat((1, 1, 1), (0, 0, 1), (0, 0, 1)).field[KAPPA[0]]
    -gamma2 - kappa2
    """
    return _gyrostat(moments(I), centre(X), rotor(ell))


def rotor_momentum(analogy: Analogy, I: Spec = None, intrinsic: Sequence[Exact | sp.Expr | None] | None = K0,
                   time_scale: sp.Expr = alpha) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The rotor momentum ``l`` under which ``analogy`` carries the gyrostat onto the rod with intrinsic
    curvature and twist ``k0`` (symbolic by default): solved from the pushforward equations, which are linear
    in ``l`` (every coefficient in the body state must vanish).

    >>> from kovrod.models.analogy import PAPER_31
    >>> rotor_momentum(PAPER_31, (1, 1, 1), intrinsic=(0, 0, 1))
    (0, alpha, 0)
    """
    values = moments(I)
    k0 = intrinsic_curvature(intrinsic)
    Xj = CENTRE[analogy.centre]
    a_value, b_value = analogy.stiffness(values)
    residuals = pushforward_residual(gyrostat(values, analogy.centre_of_mass(Xj), ROTOR),
                                     static_system(a_value, b_value, k0),
                                     analogy.change(values, Xj, time_scale), scale=time_scale)
    equations = []
    for residual in residuals:
        numerator = sp.fraction(sp.together(residual))[0]
        equations.extend(sp.Poly(sp.expand(numerator), *BODY_STATE).coeffs())
    solutions = sp.linsolve(equations, list(ROTOR))
    if not solutions:
        raise InternalError(f"no rotor momentum maps the gyrostat onto the rod with k0 = {k0} under {analogy.label()}")
    (solution,) = solutions
    return tuple(sp.factor(x) for x in solution)  # type: ignore[return-value]


def gyrostat_check(analogy: Analogy, I: Spec = None, intrinsic: Sequence[Exact | sp.Expr | None] | None = K0,
                   time_scale: sp.Expr = alpha) -> Check:
    """Prove that ``analogy`` with the rotor momentum :func:`rotor_momentum` carries the heavy gyrostat onto
    the rod ``(a, b, k0)`` with arc length ``s = alpha t`` (symbolic moments, centre of mass and ``k0`` by default).

    >>> from kovrod.models.analogy import PAPER_31
    >>> gyrostat_check(PAPER_31, (1, 2, 3), (1, 0, 0), 1).status
    'proved'
    """
    values = moments(I)
    k0 = intrinsic_curvature(intrinsic)
    Xj = CENTRE[analogy.centre]
    a_value, b_value = analogy.stiffness(values)
    ell = rotor_momentum(analogy, values, k0, time_scale)
    residuals = pushforward_residual(gyrostat(values, analogy.centre_of_mass(Xj), ell),
                                     static_system(a_value, b_value, k0),
                                     analogy.change(values, Xj, time_scale), scale=time_scale)
    return identity_check("analogy", ["gyrostat", "static"],
                          f"{analogy.label()}, s = {time_scale} t maps the gyrostat I = ({', '.join(map(str, values))}), "
                          f"l = ({', '.join(map(str, ell))}) onto the rod (a, b) = ({a_value}, {b_value}), "
                          f"k0 = ({', '.join(map(str, k0))})", residuals)


__all__ = ["ROTOR", "gyrostat", "gyrostat_check", "l1", "l2", "l3", "rotor", "rotor_momentum"]
