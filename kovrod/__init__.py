"""kovrod: symbolic integrability analysis of elastic rods (Kirchhoff model, Kovalevskaya rods).

The symbolic core derives the static Kirchhoff system from its vector form
(:mod:`kovrod.kirchhoff`), its Lie–Poisson structure (:mod:`kovrod.poisson`)
and decides first integrals (:mod:`kovrod.integrals`); every verdict is a
:class:`~kovrod.checks.Check` backed by an mpmath witness.

>>> from kovrod import static_system
>>> static_system("1/2", 1).divergence()
0
"""

__version__ = "0.1.0"

from kovrod.checks import Check, identity_check
from kovrod.kirchhoff import static_system
from kovrod.params import InputError, exact, fold, parse_number, stiffness
from kovrod.references import cite
from kovrod.rod import Rod
from kovrod.system import System, canonical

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
