"""The moving director frame: vectors in body components and the transport theorem.

A vector ``v = v1 d1 + v2 d2 + v3 d3`` with ``d_i' = k x d_i`` has the
derivative ``v' = (v1' d1 + v2' d2 + v3' d3) + k x v``: in body components,
``[v]' = [v'] + k x [v]``.

>>> import sympy as sp
>>> from kovrod.core.symbols import K
>>> transport(sp.Matrix([0, 0, 1]), sp.zeros(3, 1), sp.Matrix(K)).T
Matrix([[k2, -k1, 0]])
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

from kovrod.core.errors import InternalError

E1, E2, E3 = (sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1]))


def vec(components: Sequence[sp.Expr]) -> sp.Matrix:
    """A column vector of three components."""
    if len(components) != 3:
        raise InternalError(f"a frame vector has 3 components, got {len(components)}")
    return sp.Matrix(list(components))


def cross(u: sp.Matrix, v: sp.Matrix) -> sp.Matrix:
    """The cross product of two column 3-vectors (components in a right-handed frame)."""
    return u.cross(v)


def transport(v: sp.Matrix, v_dot: sp.Matrix, omega: sp.Matrix) -> sp.Matrix:
    """Body components of the derivative of ``v`` in a frame turning with ``omega``.

    ``v_dot`` holds the derivatives of the components of ``v``.
    """
    return v_dot + cross(omega, v)


__all__ = ["E1", "E2", "E3", "cross", "transport", "vec"]
