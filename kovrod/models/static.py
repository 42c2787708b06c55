"""The model object: the static Kirchhoff rod with stiffness ratios ``(a, b)``, parsed once.

Every analysis takes a :class:`StaticRod` instead of a pair of stiffness
values.  It carries what the analyses read off the model: the System derived
from the vector form (:mod:`kovrod.models.kirchhoff`), the Hamiltonian, the
Poisson matrix and the Casimirs (:mod:`kovrod.models.poisson`), the weights
of the quasi-homogeneous scaling and the invariant planes.  It is frozen and
hashable, so caches keyed on it hit; its stiffness values are exact positive
rationals, the symbols ``a``, ``b``, or expressions in them (a line such as
``b = 2 a``).

>>> rod = StaticRod("1/2", 1)
>>> rod, rod.system.divergence(), rod.exact_point
(StaticRod(a=1/2, b=1), 0, True)
>>> StaticRod(b=2 * A).parameters
(a,)
>>> tuple(plane.name for plane in rod.planes)
('elastica k2 = k3 = g1 = 0', 'swapped elastica k1 = k3 = g2 = 0')
>>> StaticRod.of(rod) is rod
True
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import sympy as sp

from kovrod.core.params import Exact, Param, stiffness
from kovrod.core.symbols import STATE, g1, g2, g3, k1, k2, k3
from kovrod.core.symbols import a as A
from kovrod.core.symbols import b as B
from kovrod.models.kirchhoff import static_system
from kovrod.models.poisson import casimirs, hamiltonian, poisson_matrix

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


#: The planar elastica and its image under the swap d1 <-> d2 (invariant for every (a, b); proved by
#: :func:`kovrod.analysis.nonintegrability.invariance_check`).
PLANES: tuple[Plane, ...] = (
    Plane("elastica k2 = k3 = g1 = 0", (k2, k3, g1), k1, g2, g1, k3),
    Plane("swapped elastica k1 = k3 = g2 = 0", (k1, k3, g2), k2, g1, g2, k3),
)

#: Weights of ``(k1, k2, k3, g1, g2, g3)``: the static System is quasi-homogeneous for them.
WEIGHTS: tuple[int, ...] = (1, 1, 1, 2, 2, 2)


@dataclass(frozen=True, init=False)
class StaticRod:
    """The static Kirchhoff rod with bending stiffnesses ``1, a`` and twisting stiffness ``b``.

    ``a`` and ``b`` go through :func:`kovrod.core.params.stiffness` once: exact
    positive rationals, the symbols where omitted, or expressions in ``a``.

    >>> StaticRod(1, "0.5").hamiltonian
    g3 + k1**2/2 + k2**2/2 + k3**2/4
    """

    a: Param
    b: Param

    def __init__(self, a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None) -> None:
        a_parsed, b_parsed = stiffness(a, b)
        object.__setattr__(self, "a", a_parsed)
        object.__setattr__(self, "b", b_parsed)

    @classmethod
    def of(cls, model: StaticRod | None = None) -> StaticRod:
        """``model`` itself, or the symbolic rod where it is ``None``.

        >>> StaticRod.of()
        StaticRod(a=a, b=b)
        """
        return cls() if model is None else model

    def __repr__(self) -> str:
        return f"StaticRod(a={self.a}, b={self.b})"

    @property
    def stiffness(self) -> tuple[Param, Param]:
        """The pair ``(a, b)``."""
        return self.a, self.b

    @property
    def exact_point(self) -> bool:
        """True when both ratios are numbers (not symbolic)."""
        return bool(self.a.is_Rational and self.b.is_Rational)

    @property
    def parameters(self) -> tuple[sp.Symbol, ...]:
        """The symbols the stiffness values still contain (``a`` before ``b``)."""
        free = set().union(*(sp.sympify(value).free_symbols for value in self.stiffness))
        return tuple(symbol for symbol in (A, B) if symbol in free)

    @property
    def state(self) -> tuple[sp.Symbol, ...]:
        """The state ``(k1, k2, k3, g1, g2, g3)``."""
        return STATE

    @property
    def weights(self) -> tuple[int, ...]:
        """:data:`WEIGHTS`, the weights of the state under the quasi-homogeneous scaling."""
        return WEIGHTS

    @property
    def planes(self) -> tuple[Plane, ...]:
        """:data:`PLANES`, the invariant planes the Morales-Ramis test runs along."""
        return PLANES

    @property
    def system(self) -> System:
        """The System derived from the vector form (:func:`kovrod.models.kirchhoff.static_system`)."""
        return static_system(self.a, self.b)

    @property
    def hamiltonian(self) -> sp.Expr:
        """``H = 1/2 m.k + g3`` (:func:`kovrod.models.poisson.hamiltonian`)."""
        return hamiltonian(self.a, self.b)

    @property
    def casimirs(self) -> dict[str, sp.Expr]:
        """The Casimirs ``|g|^2`` and ``m.g`` of the Lie-Poisson structure."""
        return casimirs(self.a, self.b)

    @property
    def poisson_matrix(self) -> sp.Matrix:
        """The Lie-Poisson matrix on e(3)* in the coordinates ``(k, g)``."""
        return poisson_matrix(self.a, self.b)

    def folded(self) -> StaticRod:
        """The same rod in the fundamental domain ``0 < a <= 1`` (the swap d1 <-> d2 maps ``(a, b)`` to ``(1/a, b/a)``).

        >>> StaticRod(2, 2).folded()
        StaticRod(a=1/2, b=1)
        """
        if self.a.is_Rational and self.a > 1:
            return StaticRod(1 / self.a, self.b / self.a)
        return self


__all__ = ["PLANES", "Plane", "StaticRod", "WEIGHTS"]
