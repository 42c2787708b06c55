"""kovrod: symbolic integrability analysis of elastic rods (Kirchhoff model, Kovalevskaya rods).

The symbolic core derives the static Kirchhoff system from its vector form
(:mod:`kovrod.models.kirchhoff`), its Lie–Poisson structure (:mod:`kovrod.models.poisson`)
and decides first integrals (:mod:`kovrod.analysis.integrals`); every verdict is a
:class:`~kovrod.core.checks.Check` backed by an mpmath witness.

>>> from kovrod import static_system
>>> static_system("1/2", 1).divergence()
0
"""

from kovrod.core.version import __version__
from kovrod.core.checks import Check, identity_check
from kovrod.models.kirchhoff import static_system
from kovrod.core.params import exact, fold, parse_number, stiffness
from kovrod.core.errors import InputError
from kovrod.report.references import cite
from kovrod.rod import Rod
from kovrod.core.system import System, canonical

__all__ = [
    "Check",
    "InputError",
    "Rod",
    "System",
    "__version__",
    "canonical",
    "cite",
    "exact",
    "fold",
    "identity_check",
    "parse_number",
    "static_system",
    "stiffness",
]
