"""The paper's claims (3.1)-(3.3d) derived through the Kirchhoff analogy (:mod:`kovrod.models.analogy`)."""

from __future__ import annotations

import sympy as sp

from kovrod.core.checks import identity_check
from kovrod.core.poly import expanded, factor as flint_factor
from kovrod.models.analogy import (analogy_check, KOVALEVSKAYA_MAP, kovalevskaya_points_31, KOVALEVSKAYA_TOP, PAPER_31,
                                   pulled_integral, rescaling)
from kovrod.models.rigid import integrals, kovalevskaya_integral
from kovrod.core.symbols import a, b


def kovalevskaya_rows() -> list:
    """Rows (3.3a-d): the top's integrals (1.2), (1.6) mapped onto the rod at (1/2, 1) against the print."""
    from kovrod.paper.audit import Row
    from kovrod.paper.claims import CLAIMS

    I, Xj = KOVALEVSKAYA_TOP
    top = integrals(I, (Xj, 0, 0))
    sources = {"3.3a": ("C2", top["C2"]), "3.3b": ("C1", top["C1"]), "3.3c": ("C3", top["C3"]),
               "3.3d": ("(1.6)", kovalevskaya_integral())}
    rows = []
    for number, (name, F) in sources.items():
        pulled = pulled_integral(KOVALEVSKAYA_MAP, F, I, Xj)
        printed = expanded(CLAIMS[number].expr)
        factor = rescaling(pulled, printed)
        if factor is None:
            check = identity_check("equivalent", [number], f"mapped {name} is a multiple of ({number})",
                                   [pulled - printed])
            rows.append(Row(number, "differs", pulled, f"the mapped top integral {name} is not a multiple "
                                                       f"of the print", check))
            continue
        check = identity_check("equivalent", [number, name],
                               f"{name} of the top = ({factor}) * printed ({number}) under {KOVALEVSKAYA_MAP.label()}",
                               [pulled - factor * printed])
        rows.append(Row(number, "equivalent-up-to", pulled,
                        f"top's {name} = ({flint_factor(factor)}) * ({number}) under {KOVALEVSKAYA_MAP.label()}, "
                        "s = alpha t", check))
    return rows


def audit_rows() -> list:
    """Rows (3.1), (3.2), (3.2'), (3.3a-d): the analogy of section 3.3 derived and compared."""
    from kovrod.paper.audit import Row, compare
    from kovrod.paper.claims import CLAIMS

    printed = CLAIMS["3.1"].expr
    I = (a, b, sp.Integer(1))
    derived = PAPER_31.change(I, sp.Integer(1), sp.Integer(1))
    printed_change = tuple(printed["k"]) + tuple(printed["g"])
    check = analogy_check(PAPER_31, I, sp.Integer(1), sp.Integer(1))
    same = compare("3.1", list(printed_change), list(derived))
    if same.status == "agrees" and check.status == "proved" and tuple(printed["I"]) == I and tuple(printed["X"]) == (0, 1, 0):
        row_31 = Row("3.1", "agrees", derived, "the printed map is the derived map d3 = -e2, d1 = +e3, "
                     "d2 = -e1 (alpha = 1), proved to carry (1.1) with I = (a, b, 1), X = (0, 1, 0) onto the rod (a, b)",
                     check)
    else:
        row_31 = Row("3.1", "differs", derived, same.difference or check.detail, check)
    points = kovalevskaya_points_31()
    rows = [row_31,
            compare("3.2", CLAIMS["3.2"].expr, points[0]),
            compare("3.2'", CLAIMS["3.2'"].expr, points[1])]
    return rows + kovalevskaya_rows()
