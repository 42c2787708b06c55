"""The paper's claim (2.10) derived from the cross sections (:mod:`kovrod.models.sections`)."""

from __future__ import annotations

from kovrod.models.sections import ellipse_ratios
from kovrod.core.symbols import a


def audit_rows() -> list:
    """Row (2.10): the ellipse's (a, b) derived from its moments and Prandtl function, against the print."""
    from kovrod.paper.audit import compare
    from kovrod.paper.claims import CLAIMS

    printed_a, printed_b = CLAIMS["2.10"].expr
    derived_a, derived_b = ellipse_ratios()
    return [compare("2.10", [printed_a, printed_b.xreplace({a: printed_a})], [derived_a, derived_b])]
