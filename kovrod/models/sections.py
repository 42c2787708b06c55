"""Stiffness ratios (a, b) of real cross-sections (paper's Fig. 2), as functions of the Poisson ratio.

For a cross-section with principal second moments of area ``I_min <= I_max`` about
its centroid and torsion constant ``J`` (Prandtl: ``J = 2 * integral of phi`` with
``laplacian(phi) = -2`` inside, ``phi = 0`` on the boundary), and ``E / mu = 2 (1 + sigma)``:

    a = I_min / I_max,    b = mu J / (E I_max) = J / (2 (1 + sigma) I_max).

* ellipses: exact, derived symbolically (:func:`ellipse_ratios`; the paper's (2.10));
* rectangles: Saint-Venant's series for ``J``, summed to an error below 1e-12 (:func:`rectangle`);
* right triangles: a finite-difference Prandtl solution on a grid whose nodes lie on
  all three sides, with Richardson extrapolation over three grids and a stated error
  (:func:`triangle`; relative error of ``J`` below 1e-4 for leg ratios ``t >= 0.15``);
* limaçons ``r = 1 + eps cos(theta)``: the Prandtl problem pulled back to the unit disk by the
  conformal map ``z = zeta + (eps/2) zeta^2`` and solved numerically (Fourier in angle,
  finite differences in radius, Richardson extrapolation, :func:`limacon`); the exact
  polynomial solution (:func:`limacon_torsion_exact`) is the independent check.

Each numerical result carries its error estimate and raises :class:`~kovrod.core.errors.NumericalError`
when the estimate exceeds the requested tolerance.

>>> ellipse_ratios()
(A**2/B**2, 2*A**2/((A**2 + B**2)*(sigma + 1)))
>>> round(rectangle(1.0, 0.0).b, 6)
0.843462
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING, Any

import mpmath
import sympy as sp

from kovrod.core.params import echo, exact, parse_number
from kovrod.core.errors import InputError, NumericalError
from kovrod.core.poly import Fraction, factor, fmpq, fraction_in, generator_order, substitute

if TYPE_CHECKING:  # numpy is imported where the numerical solutions need it, not at import time
    import numpy as np

semi_A, semi_B = sp.symbols("A B", positive=True)
sigma = sp.Symbol("sigma", real=True)

SIGMA_RANGE = (0.0, 0.5)

#: The relative rounding error of the ellipse's ``b`` evaluated in floats: its formula
#: ``2 A^2 / ((A^2 + B^2)(1 + sigma))`` takes six correctly rounded operations (each ``<= 2^-53``), bounded by eight.
FLOAT_FORMULA_ERROR = 8 * 2.0**-53


@dataclass(frozen=True)
class Section:
    """One cross-section: its shape parameter, ``(a, b)`` at a Poisson ratio, and the error of ``b``.

    ``a``, ``b`` are floats; ``ratios`` holds them as exact rationals, ready for
    :func:`kovrod.models.kirchhoff.static_system` (``static_system(*section)`` unpacks them).  ``exact``
    says whether ``ratios`` are the exact values (the ellipse, from exact shape and Poisson ratio)
    or decimals rounded at the resolution of ``b_error`` (the numerical families, or float input).

    >>> section = ellipse("1/2", "3/10")
    >>> section.ratios, section.exact
    ((1/4, 4/13), True)
    """

    family: str
    shape: float
    sigma: float
    a: float
    b: float
    torsion: float
    b_error: float
    ratios: tuple[sp.Rational, sp.Rational] = ()
    exact: bool = False

    def __post_init__(self) -> None:
        for name in ("shape", "sigma", "a", "b", "torsion", "b_error"):
            object.__setattr__(self, name, float(getattr(self, name)))
        if not self.ratios:
            object.__setattr__(self, "ratios", (_rounded(self.a, 0.0), _rounded(self.b, self.b_error)))

    def __iter__(self):
        """``a, b`` as exact rationals: ``static_system(*section)``."""
        return iter(self.ratios)


def _rounded(value: float, error: float) -> sp.Rational:
    """``value`` as a decimal: its shortest round-trip form, or the digits its ``error`` warrants.

    >>> _rounded(0.1, 0.0), _rounded(0.123456789, 1e-4)
    (1/10, 6173/50000)
    """
    if error > 0:
        digits = max(1, math.ceil(-math.log10(error)) + 1)
        text = f"{value:.{digits}f}"
    else:
        text = repr(value)
    return parse_number(text)


def _number(value: Any, what: str) -> tuple[float, sp.Rational | None]:
    """A shape parameter or Poisson ratio as a float, and exactly when it was given exactly."""
    if isinstance(value, (float, sp.Float)) or type(value).__module__ == "numpy" and "float" in type(value).__name__:
        number = float(value)
        if not math.isfinite(number):
            raise InputError(f"{what} must be a finite number, got {value!r}")
        return number, None
    try:
        rational = exact(value)
    except InputError:
        raise InputError(f"{what} must be a number (a float, an int, a Fraction or a string such as '1/2'), "
                         f"got {type(value).__name__} {echo(str(value))}") from None
    return float(rational), rational


# ---------------------------------------------------------------- ellipse, exact


def _disk_weight(i: int, j: int) -> sp.Rational:
    """``integral X^i Y^j`` over the unit disk, divided by ``pi`` (exact):
    ``2 Gamma((i+1)/2) Gamma((j+1)/2) / ((i+j+2) Gamma((i+j+2)/2))`` for even ``i, j``, else 0.

    >>> _disk_weight(0, 0), _disk_weight(2, 0), _disk_weight(1, 2)
    (1, 1/4, 0)
    """
    if i % 2 or j % 2:
        return sp.Integer(0)
    return 2 * sp.gamma(sp.Rational(i + 1, 2)) * sp.gamma(sp.Rational(j + 1, 2)) / (
        (i + j + 2) * sp.gamma(sp.Rational(i + j + 2, 2))) / sp.pi


def _disk_integral(f: Fraction, X: int, Y: int) -> Fraction:
    """The integral over the unit disk, divided by ``pi``, of a fraction whose denominator is free of the
    context variables numbered ``X`` and ``Y``: its numerator monomial by monomial (:func:`_disk_weight`)."""
    ctx = f.num.context()
    total = {}
    for exps, coefficient in f.num.terms():
        weight = _disk_weight(int(exps[X]), int(exps[Y]))
        if weight:
            rest = tuple(0 if k in (X, Y) else int(e) for k, e in enumerate(exps))
            total[rest] = total.get(rest, 0) + coefficient * fmpq(weight)
    return Fraction(ctx.from_dict(total) if total else ctx.constant(0), f.den)


@cache
def ellipse_ratios() -> tuple[sp.Expr, sp.Expr]:
    """``(a, b)`` of the ellipse with semi-axes ``A < B`` (``A`` along x), derived exactly.

    Integrals over the ellipse become integrals over the unit disk with
    ``x = A X, y = B Y`` (Jacobian ``A B``); the stress function is
    ``phi = c (1 - x^2/A^2 - y^2/B^2)`` with ``c`` fixed by ``laplacian(phi) = -2``.  Rational functions
    on flint (:class:`kovrod.core.poly.Fraction`); every integral over the disk is ``pi`` times one
    (:func:`_disk_integral`), and the ratios are free of ``pi``.
    """
    x, y, c = sp.symbols("x y c", real=True)
    X, Y = sp.symbols("X Y", real=True)
    phi = c * (1 - x**2 / semi_A**2 - y**2 / semi_B**2)
    symbols = generator_order({x, y, c, X, Y, semi_A, semi_B, sigma})
    at = {v: symbols.index(v) for v in symbols}
    num, den = fraction_in(phi, symbols)  # the denominator is free of x, y
    laplacian = num.derivative(at[x]).derivative(at[x]) + num.derivative(at[y]).derivative(at[y]) + 2 * den
    c_value = Fraction(-laplacian.subs({laplacian.context().names()[at[c]]: 0}), laplacian.derivative(at[c]))
    one = num.context().constant(1)
    gens = {v: Fraction(g, one) for v, g in zip(symbols, num.context().gens())}
    images = {x: gens[semi_A] * gens[X], y: gens[semi_B] * gens[Y], c: c_value, semi_A: gens[semi_A],
              semi_B: gens[semi_B]}

    def integral(f: sp.Expr) -> Fraction:
        return gens[semi_A] * gens[semi_B] * _disk_integral(substitute(f, images, one), at[X], at[Y])

    I_x = integral(y**2)  # about the x-axis: the larger moment when A < B
    I_y = integral(x**2)
    J = 2 * integral(phi)
    return factor((I_y / I_x).expr(symbols)), factor((J / ((1 + gens[sigma]) * 2 * I_x)).expr(symbols))


def ellipse(aspect: Any, poisson: Any) -> Section:
    """The ellipse with semi-axis ratio ``aspect = A/B`` in (0, 1] (the exact formula (2.10)).

    Exact ``aspect`` and ``poisson`` (ints, fractions, strings such as ``"3/10"``) give exact ratios;
    floats give the formula evaluated in floats, with ``b_error`` bounding its rounding (a few correctly
    rounded operations: :data:`FLOAT_FORMULA_ERROR` times ``b``), never 0.

    >>> ellipse(0.5, 0.3).b_error > 0, ellipse("1/2", "3/10").b_error
    (True, 0.0)
    """
    (aspect, aspect_exact), (poisson, poisson_exact) = _number(aspect, "the semi-axis ratio A/B"), \
        _number(poisson, "the Poisson ratio")
    _check_shape(aspect, "the semi-axis ratio A/B")
    _check_sigma(poisson)
    torsion = float(math.pi * aspect**3 / (aspect**2 + 1))
    if aspect_exact is not None and poisson_exact is not None:
        ratios = tuple(r.xreplace({semi_A: aspect_exact, semi_B: 1, sigma: poisson_exact}) for r in ellipse_ratios())
        return Section("ellipse", aspect, poisson, *ratios, torsion, 0.0, ratios=ratios, exact=True)
    a_value, b_value = _ellipse_numeric()(aspect, 1.0, poisson)
    return Section("ellipse", aspect, poisson, a_value, b_value, torsion, FLOAT_FORMULA_ERROR * b_value)


@cache
def _ellipse_numeric():
    return sp.lambdify((semi_A, semi_B, sigma), ellipse_ratios(), "math")


# ---------------------------------------------------------------- rectangle, Saint-Venant series


@cache
def _zeta5_odd() -> float:
    return float((1 - mpmath.mpf(2) ** -5) * mpmath.zeta(5))


def rectangle_torsion(aspect: float, tol: float = 1e-13) -> tuple[float, float]:
    """``J / (w^3 h)`` of a ``w x h`` rectangle (``aspect = w/h <= 1``) and a bound on its error.

    Saint-Venant: ``J = w^3 h / 3 [1 - (192/pi^5)(w/h) sum_{n odd} tanh(n pi h / 2w) / n^5]``.
    With ``tanh x = 1 - 2/(e^{2x} + 1)`` the sum is ``(31/32) zeta(5)`` minus a series
    whose terms fall by ``exp(-2 pi / aspect)`` at least; it is summed until the
    tail bound is below ``tol``.
    """
    import numpy as np

    _check_shape(aspect, "the side ratio w/h")
    correction, n = 0.0, 1
    ratio = np.exp(-2 * np.pi / aspect)
    while True:
        decay = np.exp(-n * np.pi / aspect)
        term = 2.0 * decay / (n**5 * (1.0 + decay))
        correction += term
        tail = term * ratio / (1 - ratio)
        if tail < tol:
            break
        n += 2
    total = _zeta5_odd() - correction
    factor = 192 * aspect / np.pi**5
    return (1 - factor * total) / 3, factor * tail / 3 + 4e-16


def rectangle(aspect: Any, poisson: Any) -> Section:
    """The rectangle ``w x h`` with ``aspect = w/h`` in (0, 1]: ``a = aspect^2``, ``b`` from the series.

    An exact ``aspect`` gives ``a`` exactly; ``b`` is rounded at the resolution of its error.

    >>> rectangle("1/3", "3/10").ratios[0]
    1/9
    """
    (aspect, aspect_exact), poisson = _number(aspect, "the side ratio w/h"), _number(poisson, "the Poisson ratio")[0]
    _check_sigma(poisson)
    beta, error = rectangle_torsion(aspect)
    # I_max = w h^3 / 12, J = beta w^3 h  =>  J / I_max = 12 beta aspect^2
    scale = 12 * aspect**2 / (2 * (1 + poisson))
    ratios = () if aspect_exact is None else (aspect_exact**2, _rounded(scale * beta, scale * error))
    return Section("rectangle", aspect, poisson, aspect**2, scale * beta, beta, scale * error, ratios=ratios)


# ---------------------------------------------------------------- right triangle, finite differences


def _triangle_grid_solution(N: int, t: float) -> float:
    """``J`` of the right triangle with legs 1 (x) and ``t`` (y) on the grid ``h = 1/N``.

    In ``x = u, y = t v`` the triangle is ``u, v >= 0, u + v <= 1`` and the problem is
    ``phi_uu + phi_vv / t^2 = -2``; the grid nodes lie on all three sides.  The
    five-point scheme is solved directly; ``J = 2 t h^2 sum(phi)``.
    """
    import numpy as np

    h = 1.0 / N
    nodes = [(i, j) for i in range(1, N) for j in range(1, N - i)]
    index = {node: k for k, node in enumerate(nodes)}
    n = len(nodes)
    cx, cy = 1.0 / h**2, 1.0 / (t * t * h * h)
    matrix = np.zeros((n, n))
    matrix[np.arange(n), np.arange(n)] = 2 * cx + 2 * cy
    for (i, j), k in index.items():
        for (di, dj), weight in (((1, 0), cx), ((-1, 0), cx), ((0, 1), cy), ((0, -1), cy)):
            neighbour = index.get((i + di, j + dj))
            if neighbour is not None:
                matrix[k, neighbour] = -weight
    phi = np.linalg.solve(matrix, np.full(n, 2.0))
    return 2 * t * h * h * float(phi.sum())


@cache
def triangle_torsion(t: float, grids: tuple[int, int, int] = (16, 32, 64)) -> tuple[float, float]:
    """``J`` of the right triangle with legs 1 and ``t`` (0 < t <= 1) and an error estimate.

    The scheme's error expands in even powers of ``h``; two Richardson steps over
    the three grids remove the ``h^2`` and ``h^4`` terms.  The estimate is the
    change made by the second step (conservative: it bounds the ``h^4`` remainder).
    """
    _check_shape(t, "the leg ratio")
    values = [_triangle_grid_solution(N, t) for N in grids]
    first = [(4 * values[k + 1] - values[k]) / 3 for k in range(2)]
    second = (16 * first[1] - first[0]) / 15
    return second, abs(second - first[1])


def triangle_moments(t: float) -> tuple[float, float]:
    """Principal centroidal second moments ``(I_min, I_max)`` of the right triangle with legs 1 and ``t``."""
    import numpy as np

    Ixx, Iyy, Ixy = t**3 / 36, t / 36, -(t**2) / 72
    mean, radius = (Ixx + Iyy) / 2, np.hypot((Ixx - Iyy) / 2, Ixy)
    return mean - radius, mean + radius


def triangle(t: float, poisson: float, rtol: float = 1e-4) -> Section:
    """The right triangle with legs 1 and ``t`` in (0, 1]; raises NumericalError above ``rtol``.

    With the default grids the relative error estimate of ``J`` is 3e-6 at ``t = 1``,
    3e-5 at ``t = 0.2`` and 2e-4 at ``t = 0.1`` (thin triangles need ``h << t``), so the
    default ``rtol = 1e-4`` admits ``t >= 0.15``.
    """
    t, poisson = _number(t, "the leg ratio")[0], _number(poisson, "the Poisson ratio")[0]
    _check_sigma(poisson)
    J, error = triangle_torsion(t)
    if error > rtol * J:
        raise NumericalError(f"right triangle t = {t}: torsion error estimate {error / J:.1e} exceeds rtol = {rtol:.0e}; "
                            "use finer grids")
    I_min, I_max = triangle_moments(t)
    scale = 1 / (2 * (1 + poisson) * I_max)
    return Section("right triangle", t, poisson, I_min / I_max, scale * J, J, scale * error)


# ---------------------------------------------------------------- limaçon, conformal map to the disk


@cache
def limacon_torsion_exact() -> sp.Expr:
    """The exact ``J(eps)`` of the limaçon ``r = 1 + eps cos(theta)``, derived symbolically.

    ``z = zeta + m zeta^2`` (``m = eps/2``, up to a shift) maps the unit disk onto it.
    ``phi = psi - |z|^2/2`` with ``psi`` harmonic equal to ``|z|^2/2`` on ``|zeta| = 1``;
    there ``|z|^2 = 1 + m^2 + 2 m cos(t)``, so ``psi = (1 + m^2)/2 + m rho cos(t)``.

    >>> limacon_torsion_exact()
    pi*eps**4/16 + pi*eps**2/2 + pi/2
    """
    eps = sp.Symbol("eps", nonnegative=True)
    rho, t = sp.symbols("rho t", nonnegative=True)
    m = eps / 2
    zeta = rho * sp.exp(sp.I * t)
    z = zeta + m * zeta**2
    modulus2 = sp.expand(z * sp.conjugate(z))
    psi = (1 + m**2) / 2 + m * rho * sp.cos(t)
    phi = psi - modulus2 / 2
    weight = sp.expand((1 + 2 * m * zeta) * sp.conjugate(1 + 2 * m * zeta))  # |dz/dzeta|^2
    integrand = sp.expand(sp.expand_complex(2 * phi * weight * rho).rewrite(sp.cos))
    inner = sp.integrate(integrand, (t, 0, 2 * sp.pi))
    return sp.expand(sp.integrate(inner, (rho, 0, 1)))


def _thomas(lower: np.ndarray, diagonal: np.ndarray, upper: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Solve tridiagonal systems along axis 0 (one per column of ``rhs``) by elimination."""
    import numpy as np

    n = diagonal.shape[0]
    c, d = np.zeros_like(rhs), np.zeros_like(rhs)
    c[0], d[0] = upper[0] / diagonal[0], rhs[0] / diagonal[0]
    for i in range(1, n):
        denominator = diagonal[i] - lower[i] * c[i - 1]
        c[i] = upper[i] / denominator if i < n - 1 else 0
        d[i] = (rhs[i] - lower[i] * d[i - 1]) / denominator
    x = np.zeros_like(rhs)
    x[-1] = d[-1]
    for i in range(n - 2, -1, -1):
        x[i] = d[i] - c[i] * x[i + 1]
    return x


def _limacon_grid_solution(M: int, eps: float, modes: int = 8) -> float:
    """``J`` of the limaçon from the pulled-back problem on an ``M``-cell radial grid.

    ``laplacian_zeta(phi) = -2 |z'(zeta)|^2`` on the unit disk, ``phi = 0`` on ``|zeta| = 1``.
    The right side is sampled on ``2 modes`` angles and split into Fourier modes
    (exact for it: it has modes 0 and 1 only); each mode is a tridiagonal radial
    problem on the cell centres ``rho_i = (i - 1/2) h``, ``h = 1/M`` (no condition
    at the centre; ``phi = 0`` at ``rho = 1`` through the ghost value ``-phi_M``).
    ``J = 2 integral phi |z'|^2`` by the midpoint rule in ``rho``, exactly in angle.
    """
    import numpy as np

    m = eps / 2
    h = 1.0 / M
    rho = (np.arange(1, M + 1) - 0.5) * h
    theta = 2 * np.pi * np.arange(2 * modes) / (2 * modes)
    zeta = rho[:, None] * np.exp(1j * theta[None, :])
    weight = np.abs(1 + 2 * m * zeta) ** 2
    weight_hat = np.fft.rfft(weight, axis=1) / (2 * modes)
    n = np.arange(weight_hat.shape[1])[None, :]
    up, down = (rho + h / 2)[:, None], (rho - h / 2)[:, None]
    r = rho[:, None]
    lower = np.broadcast_to(down / (r * h * h), (M, n.size)).astype(complex)
    upper = np.broadcast_to(up / (r * h * h), (M, n.size)).astype(complex)
    diagonal = (-(up + down) / (r * h * h) - n**2 / r**2).astype(complex)
    diagonal[-1] -= upper[-1]  # ghost value phi_{M+1} = -phi_M puts phi = 0 on rho = 1
    phi_hat = _thomas(lower, diagonal, upper, -2 * weight_hat)
    # the angular integral of phi * weight is 2 pi sum_n phi_n conj(w_n) over n = 0, +-1, ...
    factors = np.where(n == 0, 1.0, 2.0)
    angular = 2 * np.pi * np.real(np.sum(factors * phi_hat * np.conj(weight_hat), axis=1))
    return 2 * float(np.sum(angular * rho) * h)


@cache
def limacon_torsion(eps: float, grids: tuple[int, int, int] = (32, 64, 128)) -> tuple[float, float]:
    """``J`` of the limaçon ``r = 1 + eps cos(theta)`` (0 <= eps <= 1), numerically, with an error estimate."""
    if not 0 <= eps <= 1:
        raise InputError(f"the limaçon parameter eps must lie in [0, 1], got {eps}")
    values = [_limacon_grid_solution(M, eps) for M in grids]
    first = [(4 * values[k + 1] - values[k]) / 3 for k in range(2)]
    second = (16 * first[1] - first[0]) / 15
    return second, abs(second - first[1])


@cache
def limacon_moments_exact() -> tuple[sp.Expr, sp.Expr]:
    """Centroidal second moments ``(about the symmetry axis, about the perpendicular axis)`` of the limaçon."""
    eps = sp.Symbol("eps", nonnegative=True)
    r, t = sp.symbols("r t", nonnegative=True)

    def integral(f: sp.Expr) -> sp.Expr:
        inner = sp.integrate(sp.expand(f * r), (r, 0, 1 + eps * sp.cos(t)))
        return sp.integrate(sp.expand(inner), (t, 0, 2 * sp.pi))

    area = integral(sp.Integer(1))
    x_bar = integral(r * sp.cos(t)) / area
    about_x = integral((r * sp.sin(t)) ** 2)
    about_y = integral((r * sp.cos(t)) ** 2) - area * x_bar**2
    return factor(sp.cancel(about_x)), factor(sp.cancel(about_y))  # canonical forms, not simplify


def limacon(eps: float, poisson: float, rtol: float = 1e-6) -> Section:
    """The limaçon ``r = 1 + eps cos(theta)``, ``0 <= eps <= 1`` (``eps = 0``: circle, ``1``: cardioid)."""
    eps, poisson = _number(eps, "the limaçon parameter eps")[0], _number(poisson, "the Poisson ratio")[0]
    _check_sigma(poisson)
    J, error = limacon_torsion(eps)
    if error > rtol * J:
        raise NumericalError(f"limaçon eps = {eps}: torsion error estimate {error / J:.1e} exceeds rtol = {rtol:.0e}")
    moments = _limacon_moments_numeric()(eps)
    I_min, I_max = min(moments), max(moments)
    scale = 1 / (2 * (1 + poisson) * I_max)
    return Section("limaçon", eps, poisson, I_min / I_max, scale * J, J, scale * error)


@cache
def _limacon_moments_numeric():
    return sp.lambdify(sp.Symbol("eps", nonnegative=True), limacon_moments_exact(), "math")


# ---------------------------------------------------------------- Fig. 2 domains


#: Family -> (its Section function, its default shape parameters: an evenly spaced ``(start, stop, count)`` or a list).
FAMILIES: dict[str, tuple[Callable[[float, float], Section], tuple[float, float, int] | list[float]]] = {
    "ellipse": (ellipse, (0.02, 1.0, 40)),
    "rectangle": (rectangle, (0.02, 1.0, 40)),
    "right triangle": (triangle, [0.15, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0]),
    "limaçon": (limacon, (0.0, 1.0, 11)),
}


def domain(family: str, shapes: np.ndarray | None = None) -> dict[str, np.ndarray]:
    """The region of Fig. 2 covered by ``family`` for ``0 <= sigma <= 1/2``.

    Returns the shape parameters, ``a``, and ``b`` at ``sigma = 0`` and ``sigma = 1/2``;
    ``b`` is proportional to ``1 / (1 + sigma)``, so the region is the band between them.
    """
    import numpy as np

    if family not in FAMILIES:
        raise InputError(f"unknown cross-section family {family!r}; expected one of {', '.join(FAMILIES)}")
    function, default = FAMILIES[family]
    if shapes is None:
        shapes = np.array(default) if isinstance(default, list) else np.linspace(*default)
    shapes = np.asarray(shapes, dtype=float)
    low = [function(float(x), SIGMA_RANGE[0]) for x in shapes]
    high = [function(float(x), SIGMA_RANGE[1]) for x in shapes]
    return {"shape": shapes, "a": np.array([s.a for s in low]),
            "b_sigma0": np.array([s.b for s in low]), "b_sigma_half": np.array([s.b for s in high]),
            "b_error": np.array([s.b_error for s in low])}


def band(family: str, a_values: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The interval of ``b`` covered by ``family`` at each ``a`` (linear interpolation; NaN outside its a-range).

    >>> import numpy as np
    >>> low, high = band("ellipse", np.array([1.0]))
    >>> round(float(low[0]), 6), round(float(high[0]), 6)
    (0.666667, 1.0)
    """
    import numpy as np

    region = domain(family)
    order = np.argsort(region["a"])
    a_sorted = region["a"][order]
    a_values = np.asarray(a_values, dtype=float)
    outside = (a_values < a_sorted[0] - 1e-12) | (a_values > a_sorted[-1] + 1e-12)
    low = np.interp(a_values, a_sorted, region["b_sigma_half"][order])
    high = np.interp(a_values, a_sorted, region["b_sigma0"][order])
    low[outside], high[outside] = np.nan, np.nan
    return low, high


def _check_shape(value: float, what: str) -> None:
    if not 0 < value <= 1:
        raise InputError(f"{what} must lie in (0, 1], got {value}")


def _check_sigma(value: float) -> None:
    if not -1 < value <= 0.5:
        raise InputError(f"the Poisson ratio must lie in (-1, 1/2], got {value}")


__all__ = ["FAMILIES", "FLOAT_FORMULA_ERROR", "SIGMA_RANGE", "Section", "band", "domain", "ellipse", "ellipse_ratios",
           "limacon", "limacon_moments_exact", "limacon_torsion", "limacon_torsion_exact", "rectangle",
           "rectangle_torsion", "semi_A", "semi_B", "sigma", "triangle", "triangle_moments", "triangle_torsion"]
