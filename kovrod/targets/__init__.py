"""The command's targets: one module per target of ``python -m kovrod.derive``, each with ``report(query) -> Report``.

The registry (:data:`TARGETS`, :data:`DESCRIPTIONS`, :data:`OPTIONS`) is read by the command; a target's
module is imported only when the target runs.  :func:`tagged` gives a report the paper's tags of its
numbered equations (the paper layer decides them, the renderers only show them).

>>> TARGETS["static"]
('kovrod.targets.static', True)
"""

from __future__ import annotations

from dataclasses import replace
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # the command reads the registry before anything heavy is imported
    from kovrod.report.model import Report

# name -> (module, in the default run).  A module provides ``report(query) -> Report``.
TARGETS: dict[str, tuple[str, bool]] = {
    "static": ("kovrod.targets.static", True),
    "audit": ("kovrod.targets.audit", True),
    "integrals": ("kovrod.targets.integrals", True),
    "twistless": ("kovrod.targets.twistless", True),
    "waves": ("kovrod.targets.waves", True),
    "cases": ("kovrod.targets.cases", True),
    "search": ("kovrod.targets.search", False),
    "painleve": ("kovrod.targets.painleve", False),
    "chaos": ("kovrod.targets.chaos", False),
    "numeric": ("kovrod.targets.numeric", False),
    "classify": ("kovrod.targets.classify", False),
    "nonintegrability": ("kovrod.targets.nonintegrability", False),
    "stability": ("kovrod.targets.stability", False),
}

# name -> what it derives and checks, in one line (``--help`` lists them).
DESCRIPTIONS: dict[str, str] = {
    "static": "the static Kirchhoff rod from its vector form: system, Hamiltonian, Casimirs, swap symmetry",
    "audit": "every printed equation of the paper against its derivation",
    "integrals": "energy and Casimirs for every (a, b); where the quartic integral survives",
    "twistless": "the twistless branches, their conditions on (a, b), the Duffing equation and its solutions",
    "waves": "travelling waves of the dynamic equations as static rods; localization conditions in (a, b, c)",
    "cases": "the rigid-body integrable cases converted into conditions on (a, b)",
    "search": "weighted-homogeneous polynomial first integrals up to --weight, and where in (a, b) they appear",
    "painleve": "balances and Kovalevskaya exponents over the (a, b) plane (the Painlevé test)",
    "chaos": "the variational equations and MEGNO of orbits on one level of the integrals",
    "numeric": "integrals along orbits integrated in double precision and at 30 digits",
    "classify": "one verdict per rod (integrable, on a level, non-integrable) from the other analyses",
    "nonintegrability": "the Morales-Ramis test along the planar elastica: NVE, Kimura, Kovacic",
    "stability": "spectral stability of a twistless sech wave: linearised dynamic rod, far field, point spectrum",
}

SUFFIX = {"text": "txt", "json": "json", "latex": "tex"}

# The options each target reads from its query (every other given option is noted as unused).
OPTIONS: dict[str, tuple[str, ...]] = {
    "static": ("a", "b"), "audit": (), "integrals": ("a", "b"), "twistless": ("a", "b"), "waves": ("a", "b", "c"),
    "cases": (), "search": ("a", "b", "weight"), "painleve": ("a", "b"), "chaos": ("a", "b"), "numeric": ("a", "b"),
    "classify": ("a", "b", "weight", "budget"), "nonintegrability": ("a", "b"),
    "stability": ("a", "b", "c", "branch", "nu", "tau"),
}


def tagged(report: Report) -> Report:
    """``report`` with the tags (:class:`kovrod.report.model.Tag`) of every paper number its equations carry.

    >>> from kovrod.report.model import Equation, Report, Step
    >>> shown = tagged(Report("demo", {}, [Step("One", equations=[Equation("x", 0, number="4.1e")])]))
    >>> shown.tags["4.1e"].agrees
    False
    """
    from kovrod.paper.audit import tags

    numbers = [equation.number for step in report.steps for equation in step.equations if equation.number]
    return replace(report, tags=tags(numbers)) if numbers else report


__all__ = ["DESCRIPTIONS", "OPTIONS", "TARGETS", "tagged"]
