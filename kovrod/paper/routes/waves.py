"""The paper's claims (5.1a)-(5.3) and the localization conditions derived from the waves (:mod:`kovrod.analysis.waves`)."""

from __future__ import annotations

import sympy as sp
from functools import cache

from kovrod.analysis.waves import (_clear, _linear_coefficient, balance_residuals, conditions, modified_moment,
                                   shifted_force, solve_linear)
from kovrod.core.checks import Check, identity_check
from kovrod.core.symbols import b, c, K
from kovrod.core.system import canonical_form

from kovrod.models.static import StaticRod


def audit_rows() -> list:
    """The paper's (5.1a), (5.1b), (5.2), (5.3) and (5-loc) against the derivation (symbolic a, b, c)."""
    from kovrod.paper.audit import Row, compare
    from kovrod.paper.claims import CLAIMS

    via = "travelling-wave ansatz on the dynamic equations (2.8)"
    symbolic = StaticRod()
    force, moment = shifted_force(), modified_moment(symbolic)
    balance = [x for rows in balance_residuals(symbolic) for x in rows]
    reduced = identity_check("equivalent", ["5.2"], "(2.8) under the ansatz is d/dchi g~ = 0, d/dchi m~ + d3 x g~ = 0",
                             balance)
    printed_loc = CLAIMS["5-loc"].expr
    derived_b = solve_linear(conditions(symbolic)["binormal"], b)
    coefficient = _linear_coefficient(printed_loc.lhs - printed_loc.rhs, b)
    shown = sp.Eq(coefficient * b, sp.expand(coefficient * derived_b), evaluate=False)
    location = compare("5-loc", printed_loc, shown, via=via)
    at_rest = solve_linear((printed_loc.lhs - printed_loc.rhs).xreplace({c: 0}), b)
    difference = (f"{location.difference}; at c = 0 the printed curve is b = {at_rest}, the derived one "
                  f"b = {derived_b.xreplace({c: 0})} (the static condition (4.4)); the printed (5.3) with b~ = 2 a~ "
                  f"itself gives the derived b = {derived_b}")
    return [
        compare("5.1a", CLAIMS["5.1a"].expr, tuple(force), via=via),
        compare("5.1b", CLAIMS["5.1b"].expr, tuple(moment), via=via),
        Row("5.2", "agrees" if reduced.status == "proved" else "differs",
            "d/dchi g~ = 0, d/dchi m~ + d3 x g~ = 0", "", reduced, via),
        compare("5.3", CLAIMS["5.3"].expr, tuple(moment), via=via),
        Row("5-loc", location.status, shown, difference, location.check, via),
    ]


@cache
def _printed_localization():
    """The printed (5-loc) as a curve ``= 0``, and the curve the printed (5.3) gives with ``b~ = 2 a~``."""
    from kovrod.paper.claims import CLAIMS
    from kovrod.analysis.twistless import branch_conditions

    printed = CLAIMS["5-loc"].expr
    law = CLAIMS["5.3"].expr
    stiffnesses = [canonical_form(x / y) for x, y in zip(law, K)]
    from_law = branch_conditions(StaticRod(canonical_form(stiffnesses[1] / stiffnesses[0]),
                                           canonical_form(stiffnesses[2] / stiffnesses[0])))
    return printed, _clear(from_law["binormal"], c)


def localization_checks() -> list[Check]:
    """The printed (5.3) with ``b~ = 2 a~`` gives the derived binormal curve; the printed (5-loc) does not."""
    printed, from_law = _printed_localization()
    derived = conditions(StaticRod())["binormal"]
    return [
        identity_check("equivalent", ["5.3", "5-loc"], "the printed (5.3) with b~ = 2 a~ gives the derived binormal curve",
                       [from_law - derived], role="paper comparison"),
        identity_check("equivalent", ["5-loc"], "the printed curve 2b = a + 2c^2(a + 1) is the derived binormal curve "
                       "(same coefficient of b)", [(printed.lhs - printed.rhs) - 2 * derived], role="paper comparison"),
    ]
