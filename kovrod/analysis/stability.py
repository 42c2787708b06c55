"""Spectral stability of travelling waves and of static rods (issue 26): the linearised dynamic rod.

The dynamic equations (2.8) and their compatibility conditions (:func:`kovrod.models.dynamics.dynamic_equations`,
twelve rows in the body components ``y = (k, g, w, v)`` of twist, force, spin and velocity) are
linearised about a travelling wave ``y0(chi)``, ``chi = s - c t`` (:func:`kovrod.analysis.waves.ansatz`:
``w0 = -c k0``, ``v0 = -c e3``), for perturbations ``exp(lambda t) y(chi)``: every field ``X`` becomes
``X0 + eps X``, its s-rate ``X0' + eps X'`` and its t-rate ``X0_t + eps (lambda X - c X')`` (the
t-derivative at fixed ``s`` in the co-moving variable).  The part linear in ``eps`` is solved for ``y'``:

    y' = A(chi, lambda) y,    A = A0(k0, g0) + lambda A1(k0, g0),

where the wave's own ``chi``-derivatives are those of :func:`kovrod.analysis.waves.travelling_system`, so ``A``
is a rational function of the wave's ``(k0, g0)`` (its denominators are the effective stiffnesses
``1 - c^2``, ``a (1 - c^2)``, ``b - (1 + a) c^2``).  Nothing is typed in:
:func:`translation_check` proves that the wave's own ``chi``-derivative solves the system at
``lambda = 0``, for every travelling wave.

* **Essential spectrum** (:func:`dispersion`): the far field of a twistless sech wave is the straight
  rod ``k = (0, 0, tau)``, ``g = (0, 0, T)``; there ``A`` is constant and ``exp(i q chi)`` solves the
  system when ``det(i q - A_inf(lambda)) = 0``, a polynomial in ``(q, lambda)`` computed exactly.
* **Point spectrum** (:func:`spectrum`): Fourier collocation on the periodic interval ``[-L, L)``
  (the wave's coefficients reach their far-field values at both ends), the generalised eigenproblem
  ``(D - A0) y = lambda A1 y`` solved by ``scipy.linalg.eig``; an eigenvalue counts only if it
  persists when ``N`` and ``L`` are raised (:func:`stability`).
* **Witness** (:func:`evolve`): the linearised PDE integrated in time by the method of lines (finite
  differences in ``chi``, implicit Euler in ``t``) from a localized bump: its measured growth rate
  against the leading eigenvalue.

"Stable" here is spectral and linear, on the infinite line: no eigenvalue with positive real part
was found for perturbations that are bounded (the essential spectrum) or decay (the point spectrum).

>>> A = linear_system(StaticRod("1/2", "9/8"), "1/2")
>>> A.shape, A[0, :].free_symbols >= {LAMBDA}
((12, 12), True)
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from functools import cache
from typing import TYPE_CHECKING, Any

import mpmath
import sympy as sp

from kovrod.core.checks import Check, identity_check
from kovrod.models.dynamics import RATES, V, W, dynamic_equations, linear_solution
from kovrod.models.static import StaticRod, straight_only
from kovrod.core.params import Exact, Param, count, derived_once, exact, speed, stiffness
from kovrod.core.errors import InputError, InternalError
from kovrod.core.poly import expanded
from kovrod.core.symbols import DG, DK, G, K, a, b, c
from kovrod.core.system import canonical_form, gradient

if TYPE_CHECKING:
    import numpy as np


#: The spectral parameter: perturbations grow as ``exp(LAMBDA t)``.
LAMBDA = sp.Symbol("lambda")
#: The co-moving wavenumber variable of the dispersion relation (``exp(Q chi)``, ``Q = i q`` on the spectrum).
Q = sp.Symbol("Q")
#: The perturbation ``y = (k, g, w, v)`` (body components) and its ``chi``-derivative.
FIELDS = K + G + W + V
NAMES = tuple(x.name for x in FIELDS)
Y = sp.symbols("y1:13")
DY = sp.symbols("dy1:13")
BRANCH_NAMES = ("binormal", "normal")


def _variation(c_value: Param) -> dict[sp.Symbol, sp.Expr]:
    """The first variation of every symbol of (2.8): a field ``X`` -> ``y``, ``X_s -> y'``, ``X_t -> lambda y - c y'``."""
    delta: dict[sp.Symbol, sp.Expr] = {}
    for x, y, dy in zip(FIELDS, Y, DY):
        delta[x] = y
        delta[RATES["s"][x]] = dy
        if x in RATES["t"]:
            delta[RATES["t"][x]] = LAMBDA * y - c_value * dy
    return delta


def _parse(values: dict[str, Any]) -> None:
    """Parse the speed ``c_value`` in place (an exact rational with ``c^2 != 1``, or the symbol)."""
    values["c_value"] = speed(values["c_value"])


def _cached(function: Any) -> Any:
    """``function`` of ``(model, c_value, ...)``, the speed parsed once, cached on the model and the speed."""
    return derived_once(function, _parse)


@_cached
@straight_only
def linear_system(model: StaticRod, c_value: Param = c) -> sp.ImmutableMatrix:
    """The matrix ``A`` of ``y' = A y``: (2.8) linearised about a travelling wave of speed ``c``.

    Entries are rational in the wave's ``(k1, k2, k3, g1, g2, g3)``, in ``lambda`` (affine) and in the
    parameters.  The base state is the wave ansatz (:func:`kovrod.analysis.waves.ansatz`) with ``k0', g0'`` from
    :func:`kovrod.analysis.waves.travelling_system`; the variation of each row is its gradient (on flint) times
    :func:`_variation`.  Raises :class:`InputError` where an effective stiffness vanishes.

    >>> linear_system(StaticRod(1, 1), 0)[6:9, 0:3]   # at rest the spin perturbation is the frame's rate: w' = lambda k
    Matrix([
    [lambda,      0,      0],
    [     0, lambda,      0],
    [     0,      0, lambda]])
    """
    from kovrod.analysis.waves import ansatz, travelling_system

    wave = travelling_system(model, c_value)
    base = {**ansatz(c_value)}
    rates = dict(zip(DK + DG, wave.rhs))
    base = {x: expanded(e.xreplace(rates)) for x, e in base.items()}
    base.update(rates)
    delta = _variation(c_value)
    symbols = tuple(delta)
    rows = []
    for equation in dynamic_equations(model.a, model.b).values():
        for row in equation:
            present = tuple(x for x in symbols if x in row.free_symbols)
            rows.append(sp.Add(*(g * delta[x] for x, g in zip(present, gradient(expanded(row), present)))).xreplace(base))
    solution = linear_solution(rows, DY)
    return sp.ImmutableMatrix([[canonical_form(x) for x in gradient(expanded(s), Y)] for s in solution])


@_cached
@straight_only
def translation_residuals(model: StaticRod, c_value: Param = c) -> list[sp.Expr]:
    """``(y0')' - A(lambda = 0) y0'`` for the wave's own ``chi``-derivative ``y0' = (k0', g0', -c k0', 0)``.

    Both sides are rational in the wave's ``(k0, g0)``; the derivative of ``y0'`` along the wave is its
    gradient times the travelling field.  Zero for every travelling wave: translation is a neutral mode.
    """
    from kovrod.analysis.waves import ansatz, travelling_system

    wave = travelling_system(model, c_value)
    rates = dict(zip(K + G, wave.rhs))
    # The s-derivatives of (w, v) are the ansatz's own (its s-rates of the spin and velocity fields).
    drift, field = dict(zip(DK + DG, wave.rhs)), ansatz(c_value)
    mode = [rates[x] for x in K + G] + [sp.sympify(field[RATES["s"][x]]).xreplace(drift) for x in W + V]
    along = [sp.Add(*(g * rates[x] for x, g in zip(K + G, gradient(expanded(m), K + G)))) for m in mode]
    A0 = linear_system(model, c_value).xreplace({LAMBDA: 0})
    return [canonical_form(x - y) for x, y in zip(along, A0 * sp.Matrix(mode))]


@straight_only
def translation_check(model: StaticRod, c_value: Param = c) -> Check:
    """Prove that the wave's ``chi``-derivative solves the linearised system at ``lambda = 0``.

    >>> translation_check(StaticRod("1/2", "9/8"), "1/2").status
    'proved'
    """
    return identity_check("solution", ["stability", "(2.8)"], "the wave's derivative in chi, (k0', g0', -c k0', 0), solves "
                          "y' = A(chi, 0) y (the translation mode)", translation_residuals(model, c_value))


# ---------------------------------------------------------------- the wave and its far field

def _branch(branch: str) -> str:
    if branch not in BRANCH_NAMES:
        raise InputError(f"branch must be one of {', '.join(BRANCH_NAMES)}, got {branch!r}")
    return branch


def branch_b(a_ratio: Exact, c_value: Exact, branch: str) -> sp.Rational:
    """The ``b`` of the twistless wave of speed ``c`` on ``branch`` (:func:`kovrod.analysis.waves.conditions`).

    >>> branch_b("1/2", "1/2", "binormal"), branch_b("1/2", "1/2", "normal")
    (9/8, 15/8)
    """
    from kovrod.analysis.waves import conditions, solve_linear

    a_ratio, c_value = stiffness(a_ratio, None)[0], speed(c_value)
    if not (a_ratio.is_Rational and c_value.is_Rational):
        raise InputError(f"the stability of a wave needs numbers for a and c, got a = {a_ratio}, c = {c_value}")
    value = solve_linear(conditions(StaticRod())[_branch(branch)].xreplace({a: a_ratio, c: c_value}), b)
    if value <= 0:
        raise InputError(f"the {branch} branch at (a, c) = ({a_ratio}, {c_value}) has b = {value} <= 0; "
                         "choose a smaller speed c")
    return value


@dataclass(frozen=True)
class Wave:
    """A twistless sech wave (:func:`kovrod.analysis.waves.sech_wave`): exact parameters, branch and closed form."""

    model: StaticRod
    c: sp.Rational
    nu: sp.Rational
    tau: sp.Rational
    branch: str

    @classmethod
    def on_branch(cls, a_ratio: Exact, c_value: Exact, branch: str = "normal", nu: Exact = "1/2",
                  tau_value: Exact = "1/3", b: Exact | None = None) -> Wave:
        """The wave at ``(a, c)`` on ``branch``; a given ``b`` must be the branch's (:func:`branch_b`).

        >>> Wave.on_branch("1/2", "1/2", "binormal").model
        StaticRod(a=1/2, b=9/8)
        >>> Wave.on_branch("1/2", "1/2", "binormal", b=1)
        Traceback (most recent call last):
        ...
        kovrod.core.errors.InputError: b = 1 is not on the binormal branch at (a, c) = (1/2, 1/2); omit b or give b = 9/8
        """
        value = branch_b(a_ratio, c_value, branch)
        if b is not None and stiffness(None, b)[1] != value:
            raise InputError(f"b = {stiffness(None, b)[1]} is not on the {branch} branch at (a, c) = "
                             f"({exact(a_ratio)}, {exact(c_value)}); omit b or give b = {value}")
        nu_value = exact(nu)
        if nu_value <= 0:
            raise InputError(f"nu (the sech's decay rate) must be positive, got {nu_value}")
        return cls(StaticRod(exact(a_ratio), value), exact(c_value), nu_value, exact(tau_value), branch)

    @property
    def parameters(self) -> dict[str, sp.Rational | str]:
        return {"a": self.model.a, "b": self.model.b, "c": self.c, "nu": self.nu, "tau": self.tau, "branch": self.branch}

    def closed_form(self) -> dict[str, sp.Matrix]:
        """:func:`kovrod.analysis.waves.sech_wave` of this wave."""
        from kovrod.analysis.waves import sech_wave

        return sech_wave(self.model, self.c, self.nu, self.tau, self.branch)

    def far_field(self) -> tuple[sp.Rational, sp.Rational]:
        """``(tau, T)``: the straight rod ``k = (0, 0, tau)``, ``g = (0, 0, T)`` at both ends (``sech -> 0``).

        >>> Wave.on_branch("1/2", "1/2", "binormal").far_field()
        (1/3, 37/96)
        """
        form = self.closed_form()
        atoms = set().union(*(sp.sympify(x).atoms(sp.Function) for x in (*form["twist"], *form["force"])))
        ends = [[sp.sympify(x).xreplace({f: 0 if isinstance(f, sp.sech) else side for f in atoms})
                 for x in (*form["twist"], *form["force"])] for side in (1, -1)]
        if ends[0] != ends[1] or any(x != 0 for x in ends[0][:2] + ends[0][3:5]):
            raise InternalError(f"the wave does not reach one straight rod at both ends: {ends}")
        return ends[0][2], ends[0][5]


# ---------------------------------------------------------------- the essential spectrum

@cache
@straight_only
def dispersion(model: StaticRod, c_value: sp.Rational, twist: tuple[sp.Rational, ...],
               force: tuple[sp.Rational, ...]) -> sp.Poly:
    """``det(Q - A(lambda))`` about a constant state ``k = twist``, ``g = force`` in the co-moving frame.

    ``exp(Q chi + lambda t)`` solves the constant-coefficient system exactly when this polynomial in
    ``(Q, lambda)`` vanishes; the essential spectrum is its ``lambda`` at ``Q = i q``, ``q`` real.  The
    far field of a sech wave is the straight rod ``k = (0, 0, tau)``, ``g = (0, 0, T)``.  Exact (Berkowitz).
    The state is not checked to be an equilibrium here.

    >>> dispersion(StaticRod(1, 1), 0, (0, 0, 0), (0, 0, 0)).as_expr().factor()
    Q**2*(Q**2 - 2*lambda**2)*(Q**4 - Q**2*lambda**2 + lambda**2)**2
    """
    A = linear_system(model, c_value).xreplace(dict(zip(K + G, map(sp.Rational, twist + force))))
    return sp.Poly((Q * sp.eye(12) - A).det(method="berkowitz"), Q, LAMBDA)


def dispersion_curves(P: sp.Poly, wavenumbers: Sequence[float]) -> np.ndarray:
    """For each real ``q``, the roots in ``lambda`` of ``P(i q, lambda)``, sorted by imaginary part (NaN-padded
    where the degree drops): an array ``(len(wavenumbers), degree in lambda)``.

    >>> curves = dispersion_curves(sp.Poly(LAMBDA**2 - Q**2, Q, LAMBDA), [2.0])   # lambda = +- 2 i
    >>> curves.shape, bool(abs(curves - [[-2j, 2j]]).max() < 1e-12)
    ((1, 2), True)
    """
    import numpy as np

    degree = P.degree(LAMBDA)
    terms = [(int(i), int(j), complex(coefficient)) for (i, j), coefficient in P.terms()]
    rows = []
    for q in wavenumbers:
        coefficients = np.zeros(degree + 1, dtype=complex)
        for i, j, value in terms:
            coefficients[degree - j] += value * (1j * q) ** i
        roots = np.roots(np.trim_zeros(coefficients, "f"))
        roots = np.concatenate([roots, np.full(degree - len(roots), np.nan + 0j)])
        rows.append(roots[np.argsort(roots.imag)])
    return np.array(rows)


def essential_spectrum(wave: Wave, wavenumbers: Sequence[float]) -> np.ndarray:
    """The ``lambda(q)`` curves of the wave's far field: an array ``(len(wavenumbers), degree)`` of complex ``lambda``."""
    tau_value, tension = wave.far_field()
    return dispersion_curves(dispersion(wave.model, wave.c, (0, 0, tau_value), (0, 0, tension)), wavenumbers)


# ---------------------------------------------------------------- the point spectrum: Fourier collocation

def _grid(points: int, half_length: float) -> tuple[np.ndarray, np.ndarray]:
    """The periodic grid on ``[-L, L)`` and its Fourier differentiation matrix (``points`` even)."""
    import numpy as np

    if points < 8 or points % 2:
        raise InputError(f"the number of collocation points must be even and at least 8, got {points}")
    h = 2 * np.pi / points
    chi_grid = -half_length + half_length / np.pi * h * np.arange(points)
    offsets = np.arange(points)[:, None] - np.arange(points)[None, :]
    with np.errstate(divide="ignore"):
        D = np.where(offsets == 0, 0.0, 0.5 * (-1.0) ** offsets / np.tan(offsets * h / 2))
    return chi_grid, D * (np.pi / half_length)


@cache
def _coefficients(wave: Wave) -> tuple[Any, Any, Any]:
    """Numerical ``A0(chi)``, ``A1(chi)`` (lambdified on the wave's closed form) and the base state ``y0(chi)``."""
    import numpy as np

    A = linear_system(wave.model, wave.c)
    form = wave.closed_form()
    from kovrod.analysis.waves import chi

    base = list(form["twist"]) + list(form["force"])
    mode = sp.Matrix([gradient(expanded(x), (LAMBDA,))[0] for x in A])  # A1, row by row
    A1 = sp.Matrix(12, 12, list(mode))
    A0 = A.xreplace({LAMBDA: 0})
    f0, f1 = (sp.lambdify(K + G, M, "numpy") for M in (A0, A1))
    fy = sp.lambdify(chi, base, "numpy")

    def state(x: np.ndarray) -> np.ndarray:
        return np.array([np.broadcast_to(np.asarray(v, dtype=float), x.shape) for v in fy(x)])

    def matrices(x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        y0 = state(x)
        return (np.array([np.asarray(f0(*y), dtype=float) for y in y0.T]),
                np.array([np.asarray(f1(*y), dtype=float) for y in y0.T]))

    return matrices, state, A1


@dataclass(frozen=True)
class Spectrum:
    """The finite eigenvalues of one discretisation: ``points`` Fourier nodes on ``[-L, L)``."""

    points: int
    half_length: float
    grid: np.ndarray = field(repr=False)
    eigenvalues: np.ndarray = field(repr=False)
    seconds: float = 0.0

    def candidates(self, floor: float = 1e-3, neutral: float = 0.02, cap: float = 3.0) -> list[complex]:
        """Eigenvalues with ``Re > floor``, outside the neutral cluster ``|lambda| < neutral`` and within
        ``|lambda| <= cap`` (the resolved range), rightmost first; one of each conjugate pair (``Im >= 0``)."""
        import numpy as np

        values = self.eigenvalues
        keep = (values.real > floor) & (np.abs(values) >= neutral) & (np.abs(values) <= cap) & (values.imag >= -1e-9)
        return [complex(x) for x in sorted(values[keep], key=lambda x: -x.real)]


def _operators(wave: Wave, points: int, half_length: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The grid and the matrices ``D - A0`` and ``A1`` of the collocation eigenproblem (rows and columns by field)."""
    import numpy as np

    chi_grid, D = _grid(points, half_length)
    matrices, _, _ = _coefficients(wave)
    A0, A1 = matrices(chi_grid)
    n = points
    left = np.kron(np.eye(12), D)
    right = np.zeros((12 * n, 12 * n))
    diagonal = np.arange(n)
    for i in range(12):
        for j in range(12):
            left[i * n + diagonal, j * n + diagonal] -= A0[:, i, j]
            right[i * n + diagonal, j * n + diagonal] = A1[:, i, j]
    return chi_grid, left, right


def spectrum(wave: Wave, points: int = 64, half_length: float = 16.0) -> Spectrum:
    """The finite eigenvalues of ``(D - A0(chi)) y = lambda A1(chi) y`` on ``points`` Fourier nodes of ``[-L, L)``.

    ``scipy.linalg.eigvals`` (QZ), dense, of size ``12 points``; the infinite eigenvalues (``A1`` has
    rank 9) are dropped.  The periodic interval is exact for the far field (the wave's coefficients are
    the same straight rod at both ends, within ``sech(nu L)``).  Eigenvectors: :func:`refine`.
    """
    import numpy as np
    import scipy.linalg

    start = time.perf_counter()
    chi_grid, left, right = _operators(wave, points, half_length)
    alpha, beta = scipy.linalg.eigvals(left, right, homogeneous_eigvals=True)
    finite = np.abs(beta) > 1e-9 * np.abs(alpha)
    return Spectrum(points, half_length, chi_grid, alpha[finite] / beta[finite], time.perf_counter() - start)


@dataclass(frozen=True)
class Mode:
    """One eigenvalue found by inverse iteration near a shift, its eigenfunction ``(12, points)`` and grid."""

    eigenvalue: complex
    points: int
    half_length: float
    grid: np.ndarray = field(repr=False)
    function: np.ndarray = field(repr=False)
    residual: float = 0.0

    def peak(self) -> tuple[str, float]:
        """The component of largest modulus and the ``chi`` where it peaks."""
        import numpy as np

        row, column = np.unravel_index(np.argmax(np.abs(self.function)), self.function.shape)
        return NAMES[row], float(self.grid[column])


def refine(wave: Wave, shift: complex, points: int, half_length: float, iterations: int = 12) -> Mode:
    """The eigenvalue nearest ``shift`` on ``points`` nodes of ``[-L, L)``, by shifted inverse iteration.

    One LU factorisation of ``(D - A0) - shift A1``; the eigenvalue is the Rayleigh quotient
    ``<y, (D - A0) y> / <y, A1 y>`` of the iterate, its residual ``|(D - A0) y - lambda A1 y|`` is returned.
    """
    import numpy as np
    import scipy.linalg

    chi_grid, left, right = _operators(wave, points, half_length)
    factor = scipy.linalg.lu_factor(left - shift * right)
    rng = np.random.default_rng(26)
    vector = rng.standard_normal(12 * points) + 0j
    for _ in range(iterations):
        vector = scipy.linalg.lu_solve(factor, right @ vector)
        vector /= np.linalg.norm(vector)
    value = complex(np.vdot(right @ vector, left @ vector) / np.vdot(right @ vector, right @ vector))
    residual = float(np.linalg.norm(left @ vector - value * (right @ vector)))
    function = vector.reshape(12, points)
    function = function / function.flat[np.argmax(np.abs(function))]
    return Mode(value, points, half_length, chi_grid, function, residual)


# ---------------------------------------------------------------- the verdict

VERDICTS = ("unstable", "no unstable eigenvalue found", "undecided")


@dataclass(frozen=True)
class Stability:
    """The verdict on one wave: ``growth_rate`` (the largest real part found), the leading mode, the evidence."""

    wave: Wave
    verdict: str
    growth_rate: float | None
    essential_growth: float | None
    leading: Mode | None
    table: tuple[tuple[int, float, complex], ...]
    filtered: tuple[tuple[complex, complex], ...]
    spectra: tuple[Spectrum, ...] = field(repr=False)
    seconds: float = 0.0
    reason: str = ""

    def evidence(self) -> dict[str, Any]:
        """The JSON form of the evidence: convergence table, filtered candidates, essential spectrum."""
        out: dict[str, Any] = {
            "method": "Fourier collocation on [-L, L) (periodic), scipy.linalg.eigvals (QZ) of (D - A0) y = lambda A1 y; "
                      "candidates refined by shifted inverse iteration at finer N and longer L",
            "essential_spectrum_max_real": None if self.essential_growth is None else _rounded(self.essential_growth),
            "discretisations": [{"N": s.points, "L": s.half_length,
                                 "rightmost_real": _rounded(max(s.eigenvalues.real, default=0.0))} for s in self.spectra],
            "convergence": [{"N": n, "L": length, "eigenvalue": [_rounded(x.real), _rounded(x.imag)]}
                            for n, length, x in self.table],
            "filtered": [{"coarse": [_rounded(x.real), _rounded(x.imag)], "refined": [_rounded(y.real), _rounded(y.imag)]}
                         for x, y in self.filtered],
        }
        if self.leading is not None:
            component, where = self.leading.peak()
            out["eigenfunction"] = {"largest_component": component, "at_chi": round(where, 3) + 0.0}  # + 0.0: never -0.0
        if self.reason:
            out["reason"] = self.reason
        return out


def _rounded(x: float) -> float:
    """A float to 6 significant digits, zero below ``1e-9`` (rounding error): the last digits of QZ are not
    reproducible across machines, these are."""
    return float(f"{x:.6g}") if abs(x) > 1e-9 else 0.0


#: The largest sech(nu L) on the base domain for which the truncation is trusted; the largest nu h (the
#: pulse's decay rate times the grid's spacing) for which the grid is trusted to resolve it; the smallest real
#: part of an eigenvalue that counts as growing (the candidates' threshold).
LOCALIZED, RESOLVED, GROWING = 5e-2, 1.0, 1e-3
#: The largest a, b, |tau|, |T| (and inverse) whose spectrum is computed in double precision (a = 1e20 gave an
#: essential spectrum of rounding noise, tau = 1e58 NaNs).
SCALE = 1e6
#: Bounds on the collocation (the dense QZ is of order 12 N; refinement runs at 3N/2 points).
MIN_POINTS, MAX_POINTS, MAX_HALF_LENGTH = 16, 512, 400.0


def stability(wave: Wave, points: int = 64, half_length: float = 16.0, *, tolerance: float = 1e-2) -> Stability:
    """The spectral stability of ``wave``: essential spectrum, point spectrum, verdict with evidence.

    The far-field dispersion relation gives the essential spectrum (``q`` in ``[-8, 8]``).  QZ on ``(N, L)``
    and on ``(3N/4, 3L/4)`` lists the candidates (``Re lambda > 1e-3`` outside the neutral cluster
    ``|lambda| < 0.02`` of translation and of the family's parameters, ``|lambda| <= 3``).  A candidate
    counts as an eigenvalue when inverse iteration from it at ``(3N/2, L)`` and ``(3N/2, 3L/2)`` lands
    within ``tolerance`` (relative) of it; otherwise it is a truncation artefact and is filtered.
    Verdict: ``undecided`` without computing when the wave is not localized on the domain
    (``sech(nu L) >`` :data:`LOCALIZED`) or narrower than the grids resolve (``nu 2L/N >`` :data:`RESOLVED`);
    ``unstable`` with a persistent candidate whose real part stays above :data:`GROWING` (or an essential
    spectrum off the imaginary axis), ``no unstable eigenvalue found`` without candidates on both grids, ``undecided`` when the
    candidates do not persist on one grid but do appear on the other.
    """
    import numpy as np

    if not isinstance(wave, Wave):
        raise InputError(f"stability takes a Wave (Wave.on_branch(a, c, branch)), got {type(wave).__name__}")
    count(points, "points", MIN_POINTS, MAX_POINTS)
    if points % 8:  # the coarse grid (3N/4) and the refinement (3N/2) are even too
        raise InputError(f"points must be a multiple of 8, got {points}")
    if not isinstance(half_length, (int, float)) or not 0 < half_length <= MAX_HALF_LENGTH:
        raise InputError(f"half_length must be a number in (0, {MAX_HALF_LENGTH}], got {half_length!r}")
    if not isinstance(tolerance, (int, float)) or not 0 < tolerance < 1:
        raise InputError(f"tolerance must be a number in (0, 1), got {tolerance!r}")
    start = time.perf_counter()
    tail = float(mpmath.sech(wave.nu * sp.nsimplify(half_length)))
    spacing = 2 * half_length / points  # of both grids the coarse and the base one
    reason = ""
    if tail > LOCALIZED:  # the wave does not decay on the smaller domain: its periodic copies overlap
        reason = (f"the wave is not localized on the domain: sech(nu L) = {tail:.2g} > {LOCALIZED} at nu = "
                  f"{wave.nu}, L = {half_length:g}; pass a larger nu or a longer half_length")
    elif float(wave.nu) * spacing > RESOLVED:  # a pulse of width 1/nu narrower than the grid's spacing
        reason = (f"the wave is narrower than the grid resolves: nu h = {float(wave.nu) * spacing:.3g} > {RESOLVED} "
                  f"(nu = {wave.nu}, spacing h = {spacing:g}); pass a smaller nu or more points")
    elif (scale := max(abs(float(x)) ** sign for x in (*wave.model.stiffness, *wave.far_field()) if x != 0
                       for sign in (1, -1))) > SCALE:
        reason = (f"the wave's numbers span more than double precision resolves here: a, b, tau or T reaches "
                  f"{scale:.3g} (or its inverse), beyond {SCALE:g}")
    if reason:
        return Stability(wave, "undecided", None, None, None, (), (), (), time.perf_counter() - start, reason)
    essential = essential_spectrum(wave, np.linspace(-8, 8, 321))
    essential_growth = float(np.nanmax(essential.real))
    coarse = spectrum(wave, 3 * points // 4, 0.75 * half_length)
    base = spectrum(wave, points, half_length)
    table: list[tuple[int, float, complex]] = []
    filtered: list[tuple[complex, complex]] = []
    leading = None
    for candidate in base.candidates(GROWING):
        modes = [refine(wave, candidate, n, length) for n, length in
                 ((points, half_length), (3 * points // 2, half_length), (3 * points // 2, 1.5 * half_length))]
        if all(abs(m.eigenvalue - candidate) <= tolerance * abs(candidate) and m.eigenvalue.real > GROWING
               for m in modes):
            leading = modes[-1]
            table = [(3 * points // 4, 0.75 * half_length, _nearest(coarse.eigenvalues, candidate))]
            table += [(m.points, m.half_length, m.eigenvalue) for m in modes]
            break
        filtered.append((candidate, modes[-1].eigenvalue))
    if essential_growth > GROWING:
        verdict, growth = "unstable", essential_growth
    elif leading is not None:
        verdict, growth = "unstable", leading.eigenvalue.real
    elif not coarse.candidates(GROWING):
        verdict, growth = "no unstable eigenvalue found", 0.0
    else:
        verdict, growth = "undecided", max(x.real for x in coarse.candidates(GROWING))
    return Stability(wave, verdict, _rounded(growth), essential_growth, leading, tuple(table), tuple(filtered),
                     (coarse, base), time.perf_counter() - start)


def _nearest(values: np.ndarray, target: complex) -> complex:
    import numpy as np

    return complex(values[np.argmin(np.abs(values - target))])


# ---------------------------------------------------------------- the witness: the linearised PDE in time

@dataclass(frozen=True)
class Evolution:
    """A time integration of the linearised PDE: sample times, the norm of the perturbation, the fitted rate."""

    times: np.ndarray = field(repr=False)
    norms: np.ndarray = field(repr=False)
    growth_rate: float
    points: int
    half_length: float
    step: float


def evolve(wave: Wave, t_end: float = 30.0, step: float = 0.02, points: int = 384, half_length: float = 24.0) -> Evolution:
    """Integrate ``A1 y_t = y_chi - A0 y`` (the linearised (2.8) in the co-moving frame) from a localized bump.

    Independent of :func:`spectrum` in both directions: fourth-order periodic finite differences in
    ``chi`` (not Fourier), implicit Euler in ``t`` (not an eigensolver; it damps the algebraic part of
    this index-2 system, where Crank-Nicolson does not), one sparse LU.  The initial perturbation is
    ``sech(chi)`` in every field; the growth rate is the least-squares slope of ``log |(k, g, w)|`` over
    the second half of ``[0, t_end]``, corrected for the step's amplification ``1/(1 - lambda step)``.
    """
    import numpy as np
    import scipy.sparse
    import scipy.sparse.linalg

    chi_grid = -half_length + 2 * half_length / points * np.arange(points)
    h = 2 * half_length / points
    offsets, weights = (-2, -1, 1, 2), (1 / 12, -2 / 3, 2 / 3, -1 / 12)
    D = scipy.sparse.csr_matrix((points, points))
    for offset, weight in zip(offsets, weights):
        D = D + weight / h * scipy.sparse.diags(np.ones(points), 0, format="csr")[np.roll(np.arange(points), -offset)]
    matrices, _, _ = _coefficients(wave)
    A0, A1 = matrices(chi_grid)
    blocks0 = scipy.sparse.bmat([[scipy.sparse.diags(A0[:, i, j]) for j in range(12)] for i in range(12)])
    blocks1 = scipy.sparse.bmat([[scipy.sparse.diags(A1[:, i, j]) for j in range(12)] for i in range(12)])
    operator = scipy.sparse.kron(scipy.sparse.eye(12), D) - blocks0
    implicit = scipy.sparse.linalg.splu((blocks1 - step * operator).tocsc())
    explicit = blocks1.tocsr()
    y = np.tile(1 / np.cosh(chi_grid), 12)
    steps = int(round(t_end / step))
    times, norms = [0.0], [float(np.linalg.norm(y[:9 * points]))]
    for n in range(1, steps + 1):
        y = implicit.solve(explicit @ y)
        times.append(n * step)
        norms.append(float(np.linalg.norm(y[:9 * points])))
    times_array, norms_array = np.array(times), np.array(norms)
    late = times_array >= t_end / 2
    slope = float(np.polyfit(times_array[late], np.log(norms_array[late]), 1)[0])
    # Implicit Euler multiplies exp(lambda t) by 1/(1 - lambda step) per step: undo it.
    rate = float((1 - np.exp(-slope * step)) / step)
    return Evolution(times_array, norms_array, rate, points, half_length, step)


__all__ = ["BRANCH_NAMES", "DY", "Evolution", "FIELDS", "GROWING", "LAMBDA", "LOCALIZED", "Mode", "NAMES", "Q",
           "RESOLVED", "MAX_HALF_LENGTH", "MAX_POINTS", "MIN_POINTS", "SCALE", "Spectrum", "Stability", "VERDICTS",
           "Wave", "Y", "branch_b", "dispersion", "dispersion_curves", "essential_spectrum", "evolve", "linear_system",
           "refine", "spectrum", "stability", "translation_check", "translation_residuals"]
