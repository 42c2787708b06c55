"""The model object: the static Kirchhoff rod with stiffness ratios ``(a, b)`` and intrinsic curvature and
twist ``k0``, parsed once.

Every analysis takes a :class:`StaticRod` instead of a pair of stiffness
values.  It carries what the analyses read off the model: the System derived
from the vector form (:mod:`kovrod.models.kirchhoff`), the Hamiltonian, the
Poisson matrix and the Casimirs (:mod:`kovrod.models.poisson`), the weights
of the quasi-homogeneous scaling and the invariant planes.  It is frozen and
hashable, so caches keyed on it hit; its stiffness values are exact positive
rationals, the symbols ``a``, ``b``, or expressions in them (a line such as
``b = 2 a``).  A pre-curved, pre-twisted rod carries ``k0 = (k01, k02, k03)``
(``m = B (k - k0)``, :func:`kovrod.models.kirchhoff.intrinsic_curvature`): exact
numbers of any sign or the symbols; the default is straight, ``k0 = 0``.  Such a rod
is not weighted-homogeneous (:attr:`StaticRod.weights` is None; its leading part is
:attr:`StaticRod.leading`), and it keeps only the invariant planes that persist for
its ``k0`` (:attr:`StaticRod.planes`, :func:`persistence`): the planar elastica
``k2 = k3 = g1 = 0`` exactly when ``k0`` lies along d1, its swap image exactly when
``k0`` lies along d2, none for a twist ``k03 != 0``.  A bending-isotropic rod (``a = 1``)
keeps, for every ``k0`` normal to d3, the elastica in the plane of ``k0``, a plane that is not
a coordinate plane (:func:`inclined_elastica`).

>>> rod = StaticRod("1/2", 1)
>>> rod, rod.system.divergence(), rod.exact_point
(StaticRod(a=1/2, b=1), 0, True)
>>> StaticRod(b=2 * A).parameters
(a,)
>>> tuple(plane.name for plane in rod.planes)
('elastica k2 = k3 = g1 = 0', 'swapped elastica k1 = k3 = g2 = 0')
>>> curved = StaticRod("1/2", 1, intrinsic=(1, 0, 0))
>>> curved, curved.weights, tuple(plane.name for plane in curved.planes)
(StaticRod(a=1/2, b=1, intrinsic=(1, 0, 0)), None, ('elastica k2 = k3 = g1 = 0',))
>>> StaticRod(1, 1, intrinsic=(0, 0, 0)) == StaticRod(1, 1)
True
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cache, wraps
from typing import TYPE_CHECKING, Any, TypeVar

import sympy as sp

from kovrod.core.checks import Check, identity_check
from kovrod.core.errors import InputError
from kovrod.core.params import Exact, Param, stiffness
from kovrod.core.poly import expanded
from kovrod.core.symbols import K0, STATE, g1, g2, g3, k1, k2, k3
from kovrod.core.symbols import a as A
from kovrod.core.symbols import b as B
from kovrod.models.kirchhoff import STRAIGHT, Intrinsic, intrinsic_curvature, static_system, swapped_intrinsic
from kovrod.models.poisson import casimirs, hamiltonian, poisson_matrix
from kovrod.core.system import adopt

if TYPE_CHECKING:
    from kovrod.core.system import System


@dataclass(frozen=True)
class Plane:
    """An invariant plane of the rod: which coordinates vanish, and the roles of the others."""

    name: str
    zero: tuple[sp.Symbol, sp.Symbol, sp.Symbol]   # vanish on the plane
    curvature: sp.Symbol                           # the in-plane bending component
    force: sp.Symbol                               # the in-plane transverse force component
    eliminated: sp.Symbol                          # normal variation removed by the linearised Casimir
    kept: sp.Symbol                                # normal variation obeying the second-order NVE
    height: sp.Symbol = g3                         # the force component along the plane's axis

    @property
    def inplane(self) -> tuple[sp.Symbol, sp.Symbol, sp.Symbol]:
        """The coordinates that live on the plane: curvature, force and height."""
        return (self.curvature, self.force, self.height)

    def residuals(self, system: System) -> list[sp.Expr]:
        """The rates of the zero coordinates on the plane: all vanish exactly when the plane is invariant.

        >>> PLANES[0].residuals(static_system(1, 1, (0, 1, 0)))
        [0, k1, 0]
        """
        on = {x: sp.Integer(0) for x in self.zero}
        return [system.field[x].xreplace(on) for x in self.zero]

    def invariance(self, system: System) -> Check:
        """Decide from ``system`` that the plane is invariant (proved) or not (refuted).

        >>> PLANES[0].invariance(static_system(intrinsic=(0, 0, 1))).status
        'refuted'
        """
        return identity_check("invariant", [self.name], f"{self.name} is invariant for the {system.name}",
                              self.residuals(system))


#: The planar elastica and its image under the swap d1 <-> d2 (invariant for every (a, b); proved by
#: :func:`kovrod.analysis.nonintegrability.invariance_check`).
PLANES: tuple[Plane, ...] = (
    Plane("elastica k2 = k3 = g1 = 0", (k2, k3, g1), k1, g2, g1, k3),
    Plane("swapped elastica k1 = k3 = g2 = 0", (k1, k3, g2), k2, g1, g2, k3),
)

#: Weights of ``(k1, k2, k3, g1, g2, g3)``: the straight rod's static System is quasi-homogeneous for them.
WEIGHTS: tuple[int, ...] = (1, 1, 1, 2, 2, 2)


def persistence(plane: Plane, a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None) -> tuple[sp.Expr, ...]:
    """The conditions on ``k0`` under which ``plane`` stays invariant: the plane is invariant for the rod
    ``(a, b, k0)`` exactly when every returned polynomial in ``k01, k02, k03`` vanishes.

    Derived from the System with symbolic ``k0``: the coefficients of :meth:`Plane.residuals` as
    polynomials in the state, stripped of factors free of ``k0`` (the stiffness, non-zero).

    >>> tuple(persistence(plane) for plane in PLANES)
    ((k02, k03), (k01, k03))
    """
    a_value, b_value = stiffness(a, b)
    conditions: set[sp.Expr] = set()
    for residual in plane.residuals(static_system(a_value, b_value, K0)):
        numerator = sp.fraction(sp.together(residual))[0]
        for coefficient in sp.Poly(expanded(numerator), *STATE).coeffs():
            _, factors = sp.factor_list(coefficient)
            conditions.update(f for f, _ in factors if f.free_symbols & set(K0))
    return tuple(sorted(conditions, key=sp.default_sort_key))


def linear_invariance_check(system: System, forms: Sequence[sp.Expr], name: str) -> Check:
    """Decide whether the linear subspace ``forms = 0`` (linear forms in the state) is invariant under ``system``:
    the rate ``grad(form) . f`` of every form vanishes at the general point of the subspace (a nullspace basis).

    >>> linear_invariance_check(static_system(), (k2, k3, g1), "elastica").status
    'proved'
    """

    forms = [adopt(form, system) for form in forms]  # text parsed, never evaluated; the system's own symbols
    rows = sp.Matrix([[sp.diff(form, x) for x in STATE] for form in forms])
    basis = rows.nullspace()
    coordinates = sp.symbols(f"t1:{len(basis) + 1}")
    point = sum((t * v for t, v in zip(coordinates, basis)), sp.zeros(len(STATE), 1))
    on = dict(zip(STATE, point))
    rates = [sum(rows[i, j] * system.rhs[j].xreplace(on) for j in range(len(STATE))) for i in range(len(forms))]
    return identity_check("invariant", [name], f"{name} is invariant for the {system.name}", rates)


def inclined_elastica(intrinsic: Sequence[Exact | sp.Expr | None] | None = None) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The linear forms whose zero set is the planar elastica bent in the plane of ``k0 = (k01, k02, 0)``:
    ``k`` along ``k0``, ``k3 = 0``, ``g`` normal to ``k0`` in the cross-section.  Along d1 it is the elastica
    ``k2 = k3 = g1 = 0``.  Invariant for ``a = 1`` at every such ``k0`` (the bending-isotropic rod is symmetric
    under rotations about d3), for ``a != 1`` only along d1 or d2 (:func:`linear_invariance_check`); not a
    coordinate plane, so not one of :data:`PLANES`.  The twist ``k03`` is not read (with ``k03 != 0`` the
    plane is not invariant).

    >>> inclined_elastica((1, 2, 0))
    (2*k1 - k2, k3, g1 + 2*g2)
    """
    k01_value, k02_value, _ = intrinsic_curvature(intrinsic)
    return (k02_value * k1 - k01_value * k2, k3, k01_value * g1 + k02_value * g2)


@cache
def _planes(system: System) -> tuple[Plane, ...]:
    return tuple(plane for plane in PLANES if plane.invariance(system).status == "proved")


@dataclass(frozen=True, init=False, eq=False)
class StaticRod:
    """The static Kirchhoff rod with bending stiffnesses ``1, a``, twisting stiffness ``b`` and intrinsic
    curvature and twist ``intrinsic = k0`` (``m = B (k - k0)``; straight where omitted).

    ``a`` and ``b`` go through :func:`kovrod.core.params.stiffness` once: exact
    positive rationals, the symbols where omitted, or expressions in ``a``; ``k0``
    through :func:`kovrod.models.kirchhoff.intrinsic_curvature` (three exact numbers of
    any sign, expressions in the symbols ``k01, k02, k03``, or None for a symbol).
    The straight rod (``k0 = 0``) compares, hashes and prints as before ``k0`` existed.

    >>> StaticRod(1, "0.5").hamiltonian
    g3 + k1**2/2 + k2**2/2 + k3**2/4
    >>> StaticRod(1, 1, intrinsic=(None, 0, "1/2")).parameters
    (k01,)
    """

    a: Param
    b: Param
    intrinsic: Intrinsic

    def __init__(self, a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None,
                 intrinsic: Sequence[Exact | sp.Expr | None] | None = None) -> None:
        a_parsed, b_parsed = stiffness(a, b)
        object.__setattr__(self, "a", a_parsed)
        object.__setattr__(self, "b", b_parsed)
        object.__setattr__(self, "intrinsic", intrinsic_curvature(intrinsic))

    def __eq__(self, other: object) -> bool:
        if other.__class__ is not self.__class__:
            return NotImplemented
        return (self.a, self.b, self.intrinsic) == (other.a, other.b, other.intrinsic)  # type: ignore[attr-defined]

    def __hash__(self) -> int:
        # the straight rod hashes as the pair (a, b), as before k0 existed
        return hash((self.a, self.b) if self.straight else (self.a, self.b, self.intrinsic))

    def __repr__(self) -> str:
        if self.straight:
            return f"StaticRod(a={self.a}, b={self.b})"
        return f"StaticRod(a={self.a}, b={self.b}, intrinsic=({', '.join(map(str, self.intrinsic))}))"

    @property
    def straight(self) -> bool:
        """True when ``k0 = 0``."""
        return self.intrinsic == STRAIGHT

    @property
    def leading(self) -> StaticRod:
        """The straight rod ``(a, b)``: its System is the part of this one's of top weight under :data:`WEIGHTS`
        (the ``k0`` terms have one weight less).

        >>> StaticRod(1, 2, intrinsic=(1, 0, 0)).leading
        StaticRod(a=1, b=2)
        """
        return self if self.straight else StaticRod(self.a, self.b)

    @property
    def stiffness(self) -> tuple[Param, Param]:
        """The pair ``(a, b)``."""
        return self.a, self.b

    @property
    def exact_point(self) -> bool:
        """True when both ratios and the three components of ``k0`` are numbers (not symbolic)."""
        return bool(self.a.is_Rational and self.b.is_Rational and all(x.is_Rational for x in self.intrinsic))

    @property
    def parameters(self) -> tuple[sp.Symbol, ...]:
        """The symbols the stiffness values and ``k0`` still contain (``a``, ``b``, ``k01``, ``k02``, ``k03``)."""
        free = set().union(*(sp.sympify(value).free_symbols for value in (*self.stiffness, *self.intrinsic)))
        return tuple(symbol for symbol in (A, B, *K0) if symbol in free)

    @property
    def weights(self) -> tuple[int, ...] | None:
        """:data:`WEIGHTS`, the weights of the state under the quasi-homogeneous scaling; None for a pre-curved
        rod, which has none (the ``k0`` terms have a lower weight: :attr:`leading` is the top-weight part)."""
        return WEIGHTS if self.straight else None

    @property
    def planes(self) -> tuple[Plane, ...]:
        """The invariant planes the Morales-Ramis test runs along: those of :data:`PLANES` proved invariant for
        this rod's System (:meth:`Plane.invariance`; all of them for the straight rod; for symbolic ``k0`` those
        invariant for every value, see :func:`persistence`)."""
        return _planes(self.system)

    @property
    def system(self) -> System:
        """The System derived from the vector form (:func:`kovrod.models.kirchhoff.static_system`)."""
        return static_system(self.a, self.b, self.intrinsic)

    @property
    def hamiltonian(self) -> sp.Expr:
        """``H = m.k - W + g3``, ``1/2 m.k + g3`` when straight (:func:`kovrod.models.poisson.hamiltonian`)."""
        return hamiltonian(self.a, self.b, self.intrinsic)

    @property
    def casimirs(self) -> dict[str, sp.Expr]:
        """The Casimirs ``|g|^2`` and ``m.g`` (``m = B (k - k0)``) of the Lie-Poisson structure."""
        return casimirs(self.a, self.b, self.intrinsic)

    @property
    def poisson_matrix(self) -> sp.Matrix:
        """The Lie-Poisson matrix on e(3)* in the coordinates ``(k, g)``."""
        return poisson_matrix(self.a, self.b, self.intrinsic)

    def folded(self) -> StaticRod:
        """The same rod in the fundamental domain ``0 < a <= 1`` (the swap d1 <-> d2 maps ``(a, b)`` to ``(1/a, b/a)``
        and ``k0`` to :func:`kovrod.models.kirchhoff.swapped_intrinsic`).

        >>> StaticRod(2, 2).folded(), StaticRod(2, 2, intrinsic=(1, 0, 0)).folded()
        (StaticRod(a=1/2, b=1), StaticRod(a=1/2, b=1, intrinsic=(0, -1, 0)))
        """
        if self.a.is_Rational and self.a > 1:
            return StaticRod(1 / self.a, self.b / self.a, swapped_intrinsic(self.intrinsic))
        return self


F = TypeVar("F", bound=Callable[..., Any])


def straight_only(function: F) -> F:
    """Refuse a pre-curved rod where ``function``'s derivation assumes a straight one (``k0 = 0``).

    The analyses of the straight rod take a :class:`StaticRod` first; until an analysis is derived for
    intrinsic curvature, a curved model gets one :class:`~kovrod.core.errors.InputError` instead of the
    straight rod's answer.

    >>> @straight_only
    ... def ratio(model):
    ...     return model.b / model.a
    >>> ratio(StaticRod(1, 2))
    2
    >>> ratio(StaticRod(1, 2, intrinsic=(1, 0, 0)))
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: ratio is derived for straight rods (intrinsic = (0, 0, 0)); this rod has k0 = (1, 0, 0): pre-curved rods are so far a model (system, Hamiltonian, Casimirs, planes), not yet an analysis
    """
    @wraps(function)
    def checked(*args: Any, **kwargs: Any) -> Any:
        model = args[0] if args else kwargs.get("model")
        if isinstance(model, StaticRod) and not model.straight:
            raise InputError(f"{function.__name__} is derived for straight rods (intrinsic = (0, 0, 0)); this rod has "
                             f"k0 = ({', '.join(map(str, model.intrinsic))}): pre-curved rods are so far a model "
                             "(system, Hamiltonian, Casimirs, planes), not yet an analysis")
        return function(*args, **kwargs)
    return checked  # type: ignore[return-value]


__all__ = ["PLANES", "Plane", "StaticRod", "WEIGHTS", "inclined_elastica", "linear_invariance_check", "persistence",
           "straight_only"]
