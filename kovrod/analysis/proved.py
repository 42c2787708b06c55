"""The first integrals of a rod, each with its proof: the known ones (H and the Casimirs) and the exact search's.

What :class:`kovrod.Rod` answers for ``integrals()`` and ``search()``, and what
:func:`kovrod.targets.classify.classify` weighs as evidence, computed from the
model (:class:`kovrod.models.static.StaticRod`), not from the door.

>>> from kovrod.models.static import StaticRod
>>> {f.name: f.level for f in found(StaticRod("1/4", 1), 3)}
{'L1': 'm.g = 0'}
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import sympy as sp

from kovrod.core.checks import Check
from kovrod.core.errors import InputError
from kovrod.core.params import weight as checked_weight
from kovrod.models.static import StaticRod, straight_only


@dataclass(frozen=True)
class Integral:
    """A first integral of the rod with its proof: ``level`` is ``None`` or the level it is conserved on."""

    name: str
    expression: sp.Expr
    weight: int
    proof: Check
    level: str | None = None

    def __repr__(self) -> str:
        where = f"conserved on {self.level}" if self.level else "conserved"
        return f"<Integral {self.name} = {self.expression}, weight {self.weight}, {where}: {self.proof.status}>"


@straight_only
def place(model: StaticRod) -> Any:
    """The exact place of :mod:`kovrod.analysis.search` for ``model``: a point, or a line when one ratio is symbolic.

    >>> from kovrod.models.static import StaticRod
    >>> place(StaticRod()) # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: this question needs a numeric point or a line: give a or b
    """
    from kovrod.analysis.search import line, point

    if model.exact_point:
        return point(model)
    if model.a.is_Rational or model.b.is_Rational:
        return line(model)
    raise InputError("this question needs a numeric point or a line: give a or b")


@straight_only
def known(model: StaticRod) -> list[Integral]:
    """The known integrals (H and the Casimirs), each proved conserved by the model's System.

    >>> from kovrod.models.static import StaticRod
    >>> ", ".join(f.name for f in known(StaticRod()))
    'H, |g|^2, m.g'
    """
    from kovrod.analysis.integrals import conservation_check
    from kovrod.analysis.search import known_integrals, weighted_degree

    return [Integral(name, f, weighted_degree(f), conservation_check(name, f, model.system))
            for name, f in known_integrals(model).items()]


@straight_only
def found(model: StaticRod, weight: int = 4) -> list[Integral]:
    """Integrals up to ``weight`` beyond the products of the known ones (whole space, then on ``m.g = 0``).

    Needs a numeric point or a line (one ratio symbolic); each integral carries its conservation proof.
    """
    from kovrod.analysis.integrals import conservation_check
    from kovrod.analysis.search import LEVEL, generators, level_check

    where = place(model)
    weight = checked_weight(weight, model.exact_point)
    whole = generators(where, weight)
    level = generators(where, weight, level=True)
    fresh = [Integral(f"F{i + 1}", f, w, conservation_check(f"F{i + 1}", f, model.system))
             for i, (f, w) in enumerate(whole[3:])]
    fresh += [Integral(f"L{i + 1}", f, w, level_check(model, f"L{i + 1}", f), LEVEL)
              for i, (f, w) in enumerate(level[len(whole) - 1:])]
    return fresh


__all__ = ["Integral", "found", "known", "place"]
