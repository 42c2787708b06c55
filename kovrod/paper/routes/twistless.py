"""The paper's claims (2.2), (4.2)-(4.6') derived from the twistless branches (:mod:`kovrod.analysis.twistless`)."""

from __future__ import annotations

import sympy as sp

from kovrod.analysis.twistless import (_exponential_rates, _tension, _TRIG, curvature_equation, ddk, dk3, homoclinic, k,
                                       mu, reduction, RENAMING, T, tau, twist_equation, twist_vector)
from kovrod.core.symbols import a, b, G, k3
from kovrod.core.system import canonical_form

from kovrod.models.static import StaticRod


def _equation(lhs: sp.Expr, rhs: sp.Expr) -> sp.Eq:
    """An unevaluated equation (evaluating Eq would try to decide it, slowly)."""
    return sp.Eq(lhs, rhs, evaluate=False)


def _renamed(claim: sp.Eq, mapping: dict) -> sp.Eq:
    return _equation(claim.lhs.xreplace(mapping), claim.rhs.xreplace(mapping))


def audit_rows() -> list:
    """Rows for (2.2), (4.2), (4.3a-c), (4.4), (4.4'), (4.5), (4.6), (4.6')."""
    from kovrod.paper.audit import Row, compare
    from kovrod.paper.claims import C1, C2, CLAIMS

    rename = {C1: tau, C2: T / a}
    binormal, normal = reduction(0), reduction(1)
    on_k3 = {tau: k3}
    rows = [compare("2.2", CLAIMS["2.2"].expr, twist_vector())]

    printed = CLAIMS["4.2"].expr
    derived = _equation(twist_equation(StaticRod()), 0)
    residual = (printed.lhs - printed.rhs - derived.lhs).xreplace(_TRIG)
    # Compared in sine, cosine symbols; the difference is worded below (compare() describes none).
    row = compare("4.2", _renamed(printed, _TRIG), _renamed(derived, _TRIG), residuals=[residual], describe=False)
    ratio = canonical_form((printed.lhs - b * dk3).xreplace(_TRIG) / (derived.lhs - b * dk3).xreplace(_TRIG))
    rows.append(Row("4.2", row.status, derived, f"the k1 k2 term: printed = ({ratio}) * derived "
                    "(printed k cos(phi) sin(phi), derived k**2 cos(phi) sin(phi) = k1 k2)", row.check))

    for number, symbol, value in zip(("4.3a", "4.3b", "4.3c"), G, binormal.forces):
        printed = CLAIMS[number].expr.xreplace(rename)
        row = compare(number, printed, _equation(symbol, value.xreplace(on_k3)), renaming=RENAMING if number == "4.3c" else "")
        if row.status == "differs" and number == "4.3c":
            row = Row(number, "differs", row.derived, f"{row.difference} (after {RENAMING})", row.check)
        rows.append(row)

    rows.append(compare("4.4", CLAIMS["4.4"].expr, _equation(binormal.compatibility.xreplace(on_k3), 0)))
    rows.append(compare("4.4'", CLAIMS["4.4'"].expr, _equation(normal.condition, 0)))
    rows.append(compare("4.5", _renamed(CLAIMS["4.5"].expr, rename), _equation(ddk, curvature_equation(StaticRod(), "binormal")),
                        renaming=RENAMING))
    rows.append(compare("4.6'", _renamed(CLAIMS["4.6'"].expr, rename), _equation(ddk, curvature_equation(StaticRod(), "normal")),
                        renaming=RENAMING))

    # (4.6): the printed orbit, renamed, must solve the derived (4.5): substitution in z = exp(mu s).
    printed = _renamed(CLAIMS["4.6"].expr, rename)
    derived = _equation(k, homoclinic(StaticRod(), "binormal"))
    tension = _tension(StaticRod(b=2 * a), "binormal", mu**2)
    # The printed orbit at T = tension, each radicand in canonical form (here sqrt(mu^2) = mu, without
    # sympy's assumption queries on the raw radicand); k, k'' rational in z = exp(mu s).
    radicands = {e: sp.sqrt(canonical_form(e.base.xreplace({T: tension})))
                 for e in printed.rhs.atoms(sp.Pow) if e.exp == sp.S.Half}
    curve, _, second = _exponential_rates(printed.rhs.xreplace({T: tension, **radicands}), mu)
    residual = second - curvature_equation(StaticRod(), "binormal").xreplace({T: tension, k: curve})
    rows.append(compare("4.6", printed, derived, renaming=RENAMING + "; checked: the printed orbit solves the derived (4.5)",
                        residuals=[residual]))
    return rows
