"""Chaos indicators for the static rod: variational equations, MEGNO, FLI, Poincaré sections.

The static Kirchhoff rod at stiffness ratios ``(a, b)`` is a Hamiltonian system
on e(3)* with energy ``H = 1/2 m.k + g3`` and Casimirs ``|g|^2`` and ``m.g``
(:mod:`kovrod.models.poisson`).  Orbits live on the three-dimensional level sets
``{|g| = r, m.g = mu, H = h}``; a fourth integral (a = 1, the Kovalevskaya
point, Goryachev–Chaplygin on ``m.g = 0``) makes every orbit regular, and the
generic rod is chaotic on part of each level.

Chaos is measured from the *variational equations* ``x' = f(x)``,
``v' = J(x) v`` (:func:`variational_system`, derived here): still a polynomial
System, so :func:`kovrod.numeric.integrate` serves, with one of two engines
(``engine=``): ``"taylor"``, the built-in batched Taylor method (numpy, no
compiler), or ``"heyoka"``, the same derived equations JIT-compiled once per
process and thread into heyoka's batch integrator (SIMD batch size as heyoka
recommends); ``"auto"`` takes heyoka when it imports.  Both engines sample the
state on the same arc-length grid (heyoka from its dense output, in
``propagate_grid``), and the indicators below are computed from those samples
by the same code, so the engines differ only by the integration error.  From the
growth ``L(s) = ln |v(s)| / |v(0)|`` sampled on ``[0, T]``:

* the fast Lyapunov indicator ``FLI(T) = max_{s <= T} L(s)``;
* MEGNO (Cincotta & Simó): ``Y(t) = (2/t) int_0^t s L'(s) ds`` and its mean
  ``<Y>(t) = (1/t) int_0^t Y``.  Integrating by parts,
  ``Y(t) = 2 (L(t) - (1/t) int_0^t L)``, so ``Y`` needs only samples of ``L``
  (trapezoidal quadrature, exact for linear and quadratic growth laws).
  ``<Y> -> 2`` on quasi-periodic orbits (``|v|`` grows linearly), ``-> 0`` on
  stable periodic ones, and ``<Y> ~ lambda t / 2`` on chaotic orbits with
  Lyapunov exponent ``lambda``.

The tangent vector is renormalised every ``renormalize`` units of arc length
(the variational equations are linear in ``v``, so this is exact), which keeps
``|v|`` within range however chaotic the orbit.

>>> Y, mean = megno([0.0, 1.0, 2.0], [0.0, 0.5, 1.0])  # L = s/2: exponential growth
>>> float(mean[-1])  # lambda t / 2 with lambda = 1/2, t = 2
0.5
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from kovrod.numeric import function_of, integrate, rhs_function
from kovrod.core.params import Exact, exact
from kovrod.core.errors import InputError
from kovrod.core.symbols import STATE
from kovrod.core.symbols import a as A_SYMBOL
from kovrod.core.symbols import b as B_SYMBOL
from kovrod.core.system import System, canonical_form
from kovrod.models.kirchhoff import static_system
from kovrod.models.poisson import casimirs, hamiltonian
from kovrod.numeric.backends import engine as resolve
from kovrod.core.checks import Check, identity_check
from kovrod.models.static import StaticRod, straight_only

# Mean MEGNO below this counts as regular: quasi-periodic orbits give 2, chaotic
# ones lambda * T / 2, which exceeds 3 once lambda > 6 / T (0.03 at T = 200).
REGULAR_BELOW = 3.0

# The initial tangent vector (normalised): generic, fixed, recorded in every map.
TANGENT0 = np.ones(6) / np.sqrt(6.0)


@cache
def variational_system(system: System) -> System:
    """The system with its variational equations: ``x' = f(x)``, ``v' = J(x) v``.

    The tangent variables are named ``v_<variable>``; the right-hand sides stay
    polynomial in the state when ``f`` is (they are linear in ``v``).

    >>> import sympy as sp
    >>> x = sp.Symbol("x")
    >>> variational_system(System((x,), (x**2,))).rhs
    (x**2, 2*v_x*x)
    """
    tangent = tuple(sp.Symbol(f"v_{x.name}", real=True) for x in system.variables)
    jacobian = system.jacobian()
    linear = tuple(
        canonical_form(sp.Add(*(jacobian[i, j] * tangent[j] for j in range(len(tangent)))))
        for i in range(len(tangent))
    )
    return System(system.variables + tangent, system.rhs + linear, system.parameters,
                  name=f"variational equations of {system.name}".strip(), independent=system.independent)


def rod_variational_system() -> System:
    """The variational equations of the static rod, with ``a`` and ``b`` left as parameters.

    >>> rod_variational_system().parameters
    (a, b)
    """

    return variational_system(static_system())


@dataclass(frozen=True)
class Levels:
    """The common level of the integrals every orbit of a map starts on.

    ``force`` is ``|g|`` (the scaling ``k -> c k``, ``g -> c^2 g``, ``s -> s / c``
    maps every level to ``|g| = 1``), ``mg`` the Casimir ``m.g`` (0 is the level
    where Goryachev–Chaplygin is integrable) and ``energy`` the Hamiltonian ``H``.
    ``energy > force + mg^2 / (2 min(1, a, b) force^2)`` makes the level meet every
    direction of ``g`` (for ``mg = 0``: ``energy > force``).

    >>> Levels().as_dict()
    {'|g|': '1', 'm.g': '0', 'H': '3/2'}
    """

    force: sp.Rational = sp.Integer(1)
    mg: sp.Rational = sp.Integer(0)
    energy: sp.Rational = sp.Rational(3, 2)

    def __post_init__(self) -> None:
        for name in ("force", "mg", "energy"):
            object.__setattr__(self, name, exact(getattr(self, name)))
        if self.force <= 0:
            raise InputError(f"the force level |g| must be positive, got {self.force}")

    def as_dict(self) -> dict[str, str]:
        """The levels as exact strings, keyed by the integral's name."""
        return {"|g|": str(self.force), "m.g": str(self.mg), "H": str(self.energy)}


def level_states(a: Any, b: Any, angles: Any, levels: Levels = Levels()) -> np.ndarray:
    """Initial states ``(k, g)`` on the level ``|g| = r, m.g = mu, H = h``, one per row of ``angles``.

    ``angles[:, 0:2] = (theta, phi)`` give the direction of ``g``
    (``g = r (sin theta cos phi, sin theta sin phi, cos theta)``); on the plane
    ``m.g = mu`` the energy condition cuts an ellipse in ``k``, and
    ``angles[:, 2] = psi`` is the position on it.  With ``w = B^(1/2) k`` and
    ``n = B^(1/2) g`` (``B = diag(1, a, b)``) the ellipse is the circle
    ``w = (mu / |n|^2) n + rho (cos psi e1 + sin psi e2)``,
    ``rho^2 = 2 (h - g3) - mu^2 / |n|^2``, with ``e1`` the unit part of the
    coordinate axis least aligned with ``g`` orthogonal to ``n`` and
    ``e2 = n/|n| x e1``: the same angles give nearby states at nearby ``(a, b)``.
    ``a``, ``b`` broadcast against the rows of ``angles``.

    >>> x = level_states(0.5, 1.0, [[1.0, 2.0, 3.0]])
    >>> k, g = x[0, :3], x[0, 3:]
    >>> round(float(g @ g), 12), round(float(k[0]*g[0] + 0.5*k[1]*g[1] + k[2]*g[2]), 12)
    (1.0, 0.0)
    >>> round(float((k[0]**2 + 0.5*k[1]**2 + k[2]**2) / 2 + g[2]), 12)
    1.5
    """
    angles = np.atleast_2d(np.asarray(angles, dtype=float))
    theta, phi, psi = angles[:, 0], angles[:, 1], angles[:, 2]
    a = np.broadcast_to(np.asarray(a, dtype=float), theta.shape)
    b = np.broadcast_to(np.asarray(b, dtype=float), theta.shape)
    if np.any(a <= 0) or np.any(b <= 0):
        raise InputError("the stiffness ratios a and b must be positive")
    radius, mu, energy = float(levels.force), float(levels.mg), float(levels.energy)
    direction = np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], axis=1)
    g = radius * direction
    root = np.sqrt(np.stack([np.ones_like(a), a, b], axis=1))
    n = root * g
    nn = np.einsum("ij,ij->i", n, n)
    rho2 = 2.0 * (energy - g[:, 2]) - mu**2 / nn
    if np.any(rho2 < 0):
        worst = int(np.argmin(rho2))
        raise InputError(
            f"the level H = {levels.energy}, m.g = {levels.mg}, |g| = {levels.force} is empty for the "
            f"direction of g given by angles {angles[worst].tolist()} at (a, b) = ({a[worst]}, {b[worst]}); "
            "raise the energy"
        )
    reference = np.eye(3)[np.argmin(np.abs(direction), axis=1)]
    unit_n = n / np.sqrt(nn)[:, None]
    e1 = reference - np.einsum("ij,ij->i", reference, unit_n)[:, None] * unit_n
    e1 /= np.linalg.norm(e1, axis=1)[:, None]
    e2 = np.cross(unit_n, e1)
    w = (mu / nn)[:, None] * n + np.sqrt(rho2)[:, None] * (np.cos(psi)[:, None] * e1 + np.sin(psi)[:, None] * e2)
    return np.concatenate([w / root, g], axis=1)


def spread_angles(count: int) -> np.ndarray:
    """``count`` fixed angle triples ``(theta, phi, psi)`` spread over the level set.

    The directions of ``g`` follow a Fibonacci lattice on the sphere (uniform
    in ``cos theta``); ``psi`` advances by the golden angle.  Deterministic, so
    every grid point of a map and every rerun starts from the same angles.

    >>> spread_angles(2).shape
    (2, 3)
    """
    if count < 1:
        raise InputError(f"the number of initial conditions must be at least 1, got {count}")
    j = np.arange(count) + 0.5
    golden = (np.sqrt(5.0) - 1.0) / 2.0
    theta = np.arccos(1.0 - 2.0 * j / count)
    phi = 2.0 * np.pi * ((j * golden) % 1.0)
    psi = 2.0 * np.pi * ((j * golden**2 + 0.25) % 1.0)
    return np.stack([theta, phi, psi], axis=1)


@cache
def _integrals() -> tuple[sp.Expr, ...]:

    return (hamiltonian(), *casimirs().values())


def integral_values(a: Any, b: Any, states: np.ndarray) -> np.ndarray:
    """``H``, ``|g|^2`` and ``m.g`` (:mod:`kovrod.models.poisson`) at ``states`` (last axis ``k1..g3``).

    The values are stacked on a new last axis; ``a``, ``b`` broadcast against
    the leading axes of ``states``.

    >>> integral_values(0.5, 1.0, np.array([1.0, 0, 0, 0, 0, 1.0])).tolist()
    [1.5, 1.0, 0.0]
    """
    function = function_of(_integrals(), STATE, (A_SYMBOL, B_SYMBOL), "numpy")
    states = np.asarray(states, dtype=float)
    values = function(list(np.moveaxis(states[..., :6], -1, 0)), [np.asarray(a, float), np.asarray(b, float)])
    return np.stack(values, axis=-1)


def megno(s: Sequence[float] | np.ndarray, log_growth: Any) -> tuple[np.ndarray, np.ndarray]:
    """MEGNO ``Y(s)`` and its running mean ``<Y>(s)`` from samples of ``L = ln |v(s)| / |v(0)|``.

    ``Y(t) = 2 (L(t) - (1/t) int_0^t L)`` and ``<Y>(t) = (1/t) int_0^t Y``, by the
    trapezoidal rule on the samples (last axis of ``log_growth``; ``s[0]`` must be 0).
    Both are 0 at ``s = 0`` (their limits).

    >>> s = np.linspace(0.0, 100.0, 1001)
    >>> Y, mean = megno(s, np.log1p(s))  # linear growth: a regular orbit
    >>> round(float(Y[-1]), 3), round(float(mean[-1]), 3)  # 2 (1 - ln(101)/100), 2 + 2 Li2(-100)/100
    (1.908, 1.755)
    """
    s = np.asarray(s, dtype=float)
    growth = np.asarray(log_growth, dtype=float)
    if s.ndim != 1 or s.shape[0] != growth.shape[-1] or s[0] != 0.0:
        raise InputError("megno needs arc lengths s starting at 0, one per sample of log_growth")
    steps = np.diff(s)
    if np.any(steps <= 0):
        raise InputError("the arc lengths must increase")
    t = s[1:]

    def running_mean(values: np.ndarray) -> np.ndarray:
        area = np.cumsum(steps * (values[..., 1:] + values[..., :-1]) / 2.0, axis=-1)
        out = np.zeros_like(values)
        out[..., 1:] = area / t
        return out

    Y = 2.0 * (growth - running_mean(growth))
    Y[..., 0] = 0.0
    return Y, running_mean(Y)


@dataclass(frozen=True)
class Indicators:
    """Chaos indicators of a batch of orbits, one entry per orbit.

    * ``megno``: the mean MEGNO ``<Y>(s_end)`` (2: quasi-periodic, 0: stable
      periodic, large: chaotic; see :data:`REGULAR_BELOW`);
    * ``fli``: the fast Lyapunov indicator ``max_s ln |v(s)| / |v(0)|``;
    * ``drift``: the largest change of ``H``, ``|g|^2`` or ``m.g`` over the samples
      (the accuracy witness: it should stay near the tolerance);
    * ``s``, ``log_growth``: the samples the indicators were computed from;
    * ``engine``: the integrator that made them (``"taylor"`` or ``"heyoka"``).
    """

    megno: np.ndarray
    fli: np.ndarray
    drift: np.ndarray
    s: np.ndarray
    log_growth: np.ndarray
    engine: str = "taylor"

    @property
    def regular(self) -> np.ndarray:
        """True where ``<Y>`` is below :data:`REGULAR_BELOW`."""
        return self.megno < REGULAR_BELOW


def _parameter_columns(system: System, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    values = {A_SYMBOL: a, B_SYMBOL: b}
    return np.stack([values[p] for p in system.parameters], axis=1)


def chaos_indicators(
    a: Any,
    b: Any,
    x0: Any,
    *,
    s_end: float = 200.0,
    samples: int = 401,
    renormalize: float = 50.0,
    tol: float | None = None,
    engine: str = "auto",
) -> Indicators:
    """MEGNO and FLI of the static rod from states ``x0`` (rows ``k1..g3``) at ``(a, b)``.

    All orbits are integrated as one batch by :func:`kovrod.numeric.integrate`
    (double precision, per-orbit ``params``, ``method=engine``: ``"auto"``,
    ``"heyoka"`` or ``"taylor"``, see :func:`kovrod.numeric.backends.engine`), with the tangent vector
    :data:`TANGENT0` renormalised every ``renormalize`` units of arc length;
    ``samples`` equally spaced samples of ``ln |v|`` on ``[0, s_end]`` feed
    :func:`megno`.  ``a`` and ``b`` broadcast against the rows of ``x0``.
    Raises :class:`kovrod.core.errors.NumericalError` when an orbit cannot be
    integrated to the tolerance.

    >>> from kovrod.analysis.chaos import level_states, spread_angles
    >>> x0 = level_states(1.0, 0.7, spread_angles(1))  # a = 1: Lagrange, integrable
    >>> bool(chaos_indicators(1.0, 0.7, x0, s_end=50.0, samples=101).regular[0])
    True
    """
    try:
        x0 = np.atleast_2d(np.asarray(x0, dtype=float))
        batch = x0.shape[0]
        a = np.broadcast_to(np.asarray(a, dtype=float), (batch,)).copy()
        b = np.broadcast_to(np.asarray(b, dtype=float), (batch,)).copy()
    except (TypeError, ValueError):
        raise InputError("a, b and the states x0 must be numbers (x0 rows k1..g3; a, b one per row or shared)") from None
    for name, values in (("a", a), ("b", b)):
        if not (np.isfinite(values).all() and (values > 0).all()):
            raise InputError(f"the stiffness ratio {name} must be a positive finite number, got "
                             f"{float(values[~(np.isfinite(values) & (values > 0))][0])}")
    if samples < 3:
        raise InputError(f"need at least 3 samples of the tangent growth, got {samples}")
    if not s_end > 0 or not renormalize > 0:
        raise InputError("the arc length s_end and the renormalisation length must be positive")

    method = resolve(engine)
    system = rod_variational_system()
    params = _parameter_columns(system, a, b)
    s = np.linspace(0.0, float(s_end), samples)
    # Segment ends on the sample grid, about `renormalize` apart.
    per_segment = max(1, int(round((samples - 1) * min(1.0, renormalize / s_end))))
    ends = list(range(per_segment, samples - 1, per_segment)) + [samples - 1]
    state = np.concatenate([x0, np.broadcast_to(TANGENT0, (batch, 6))], axis=1)
    growth = np.zeros((batch, samples))
    drift = np.zeros(batch)
    start, offset = 0, np.zeros(batch)
    initial = integral_values(a, b, x0)
    for end in ends:
        local = s[start:end + 1] - s[start]
        solution = integrate(system, state, float(local[-1]), s_eval=local, tol=tol, params=params, method=method)
        path = np.asarray(solution.x)
        norms = np.linalg.norm(path[:, :, 6:], axis=2)
        growth[:, start:end + 1] = offset[:, None] + np.log(norms)
        values = integral_values(a[:, None], b[:, None], path[:, :, :6])
        drift = np.maximum(drift, np.max(np.abs(values - initial[:, None, :]), axis=(1, 2)))
        final = path[:, -1, :].copy()
        offset = growth[:, end]
        final[:, 6:] /= norms[:, -1:]
        state, start = final, end
    mean = megno(s, growth)[1][:, -1]
    return Indicators(megno=mean, fli=growth.max(axis=1), drift=drift, s=s, log_growth=growth, engine=method)


@straight_only
def sampled_orbits(model: StaticRod, count: int = 8, levels: Levels = Levels(),
                   **options: Any) -> tuple[np.ndarray, Indicators]:
    """The states of ``count`` orbits spread over one level (:func:`spread_angles`, :func:`level_states`) of the
    rod ``model`` (numeric ``a``, ``b``) and their :func:`chaos_indicators` (``options`` passed on).

    >>> from kovrod.models.static import StaticRod
    >>> x0, result = sampled_orbits(StaticRod(1, "7/10"), 1, s_end=50.0, samples=101)
    >>> x0.shape, bool(result.regular[0])
    ((1, 6), True)
    """
    if not model.exact_point:
        raise InputError("a numerical integration needs numbers for a and b")
    a_float, b_float = float(model.a), float(model.b)
    x0 = level_states(a_float, b_float, spread_angles(count), levels)
    return x0, chaos_indicators(a_float, b_float, x0, **options)


def section_crossings(s: np.ndarray, path: np.ndarray, rates: np.ndarray) -> np.ndarray:
    """States where ``g1`` crosses 0 upwards along sampled paths, by cubic Hermite interpolation.

    ``path`` and ``rates`` (``x`` and ``x'`` at the samples ``s``) have shape
    ``(len(s), 6)``.  The crossing is located on the cubic Hermite interpolant
    of ``g1`` (error of order ``h^4`` in the sample spacing ``h``) by bisection,
    and every component is interpolated the same way there.

    >>> s = np.linspace(0, 2 * np.pi, 64)
    >>> path = np.zeros((64, 6)); path[:, 3] = np.sin(s - 1.0); path[:, 0] = s
    >>> rates = np.zeros((64, 6)); rates[:, 3] = np.cos(s - 1.0); rates[:, 0] = 1.0
    >>> round(float(section_crossings(s, path, rates)[0, 0]), 9)  # g1 = sin(s - 1) = 0 upwards at s = 1
    1.0
    """
    g = path[:, 3]
    hits = np.nonzero((g[:-1] < 0) & (g[1:] >= 0))[0]
    points = []
    for i in hits:
        h = s[i + 1] - s[i]

        def hermite(u: float) -> np.ndarray:
            h00, h10 = 2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u
            h01, h11 = -2 * u**3 + 3 * u**2, u**3 - u**2
            return h00 * path[i] + h10 * h * rates[i] + h01 * path[i + 1] + h11 * h * rates[i + 1]

        low, high = 0.0, 1.0
        for _ in range(50):
            middle = (low + high) / 2
            if hermite(middle)[3] < 0:
                low = middle
            else:
                high = middle
        points.append(hermite((low + high) / 2))
    return np.array(points).reshape(-1, 6)


def poincare_section(
    a: Exact,
    b: Exact,
    x0: Any,
    s_end: float,
    *,
    spacing: float = 0.02,
    tol: float | None = None,
) -> list[np.ndarray]:
    """Poincaré section ``g1 = 0``, ``g1' > 0`` of orbits of the rod at ``(a, b)``, one array per orbit.

    The orbits (rows of ``x0``) are integrated as one batch with dense output
    every ``spacing`` units of arc length; each crossing is located by
    :func:`section_crossings`.  On the section, ``alpha = atan2(g3, g2)`` and
    ``k1`` are coordinates (:func:`section_coordinates`): with ``|g|``, ``m.g``,
    ``H`` and the orientation fixed they determine the state.

    >>> x0 = level_states(1.0, 0.7, spread_angles(1))
    >>> points = poincare_section(1, "7/10", x0, 30.0)[0]
    >>> bool(np.allclose(points[:, 2], x0[0, 2]))  # a = 1: k3 is an integral
    True
    """

    system = static_system(a, b)
    x0 = np.atleast_2d(np.asarray(x0, dtype=float))
    count = max(2, int(np.ceil(s_end / spacing)) + 1)
    s = np.linspace(0.0, float(s_end), count)
    solution = integrate(system, x0, float(s_end), s_eval=s, tol=tol)
    paths = np.asarray(solution.x).reshape(x0.shape[0], count, 6)
    field = rhs_function(system, "numpy")
    sections = []
    for path in paths:
        rates = np.stack(field(list(path.T)), axis=1)
        sections.append(section_crossings(s, path, rates))
    return sections


def section_coordinates(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Coordinates ``(alpha, k1)`` of section points, with ``alpha = atan2(g3, g2)``.

    >>> section_coordinates(np.array([[0.5, 0, 0, 0, 0.0, 1.0]]))
    (array([1.57079633]), array([0.5]))
    """
    points = np.atleast_2d(points)
    return np.arctan2(points[:, 5], points[:, 4]), points[:, 0]


def _variational_checks(model: StaticRod) -> list:
    """Exact checks of the rod's variational equations (raw residuals: the witnesses stay independent).

    The linearisations ``dF(x).v`` of ``H``, ``|g|^2`` and ``m.g`` are integrals of
    the variational equations, and ``v = f(x)`` (the flow direction) solves them.
    """

    base = model.system
    system = variational_system(base)
    tangent = system.variables[6:]
    checks = []
    for name, function in {"H": model.hamiltonian, **model.casimirs}.items():
        linear = sp.Add(*(sp.diff(function, x) * v for x, v in zip(STATE, tangent)))
        lie = sp.Add(*(sp.diff(linear, x) * f for x, f in zip(system.variables, system.rhs)))
        checks.append(identity_check("integral", [f"d({name}).v"],
                                     f"the linearised {name}, d({name})(x).v, is conserved", [lie]))
    at_flow = dict(zip(tangent, base.rhs))
    residuals = [f.xreplace(at_flow) - sp.Add(*(sp.diff(g, x) * h for x, h in zip(base.variables, base.rhs)))
                 for f, g in zip(system.rhs[6:], base.rhs)]
    checks.append(identity_check("equivalent", ["v = f(x)"], "the flow direction v = f(x) solves v' = J(x) v",
                                 residuals))
    return checks


def _chaotic_check(x0: np.ndarray, result: Indicators) -> Any:
    """A numeric refutation of "every sampled orbit is regular", or ``None`` when none refutes it.

    The witness is the initial state (``k1..g3``, float64 ``repr``) of the orbit with
    the largest ``<Y>``; ``<Y>`` of a double-precision orbit is evidence, never a proof,
    so the regular case is stated as data by :func:`report`, not as a ``proved`` check.
    """

    count, regular = len(result.megno), int(result.regular.sum())
    if regular == count:
        return None
    worst = int(np.argmax(result.megno))
    return Check("regular", ("MEGNO",), f"all {count} sampled orbits of the level are regular (<Y> < {REGULAR_BELOW})",
                 "refuted", "numeric",
                 f"{count - regular}/{count} orbits have <Y> >= {REGULAR_BELOW}; the witness is the initial state of "
                 f"orbit {worst}, <Y> = {result.megno[worst]:.2f}, integral drift {result.drift[worst]:.1e}",
                 witness={x.name: repr(float(v)) for x, v in zip(STATE, x0[worst])},
                 extra={"megno": [float(v) for v in result.megno], "finding": "chaotic orbits (MEGNO)"},
                 role="finding")


__all__ = ["Indicators", "Levels", "REGULAR_BELOW", "TANGENT0", "chaos_indicators", "integral_values", "level_states",
           "megno", "poincare_section", "rod_variational_system", "sampled_orbits", "section_coordinates",
           "section_crossings", "spread_angles", "variational_system"]
