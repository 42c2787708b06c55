"""The ``painleve`` target: balances and Kovalevskaya exponents over the (a, b) plane."""

from __future__ import annotations

import sympy as sp
from typing import Any

from kovrod.analysis.painleve import (_on, _passes, _reference_count, _structure_checks, Balance, balances,
                                      integer_places, kovalevskaya_matrix, pairing_checks, special_parameters,
                                      leading_order_equations)
from kovrod.core.params import stiffness
from kovrod.core.symbols import a, b
from kovrod.report.model import Equation, Query, Report, Step

from kovrod.core.parse import expression
from kovrod.models.static import StaticRod


def _balance_equations(bal: Balance, index: int) -> list[Equation]:
    # the characteristic polynomial as the product of its factors over the parameters' field (unevaluated)
    exponents = sp.Mul(*(sp.Pow(sp.factor(f), m, evaluate=False) if m > 1 else sp.factor(f) for f, m in bal.factors),
                       evaluate=False)
    size = f"{bal.count} points" if bal.dimension == 0 else f"a family of dimension {bal.dimension}"
    return [Equation(f"balance {index}", tuple(sp.Eq(g, 0) for g in bal.basis), note=size),
            Equation(f"chi_{index}(rho)", exponents, note="Kovalevskaya exponents: its roots")]


def _verdict(where: str, passes: bool | None) -> str:
    curve_ = not where.startswith("(a, b)")
    if passes is True:
        return "passes" + (" along the whole curve" if curve_ else "")
    if passes is False:
        return "fails" + (" at the generic point of the curve" if curve_ else "")
    return "depends on the point"


def _paper_rows() -> list[tuple[str, str, bool | None]]:
    """The cases of the paper's Fig. 6 and section 4.1: does each pass the exponent test?"""
    from kovrod.paper.claims import CLAIMS

    rows = []
    cases = dict(CLAIMS["fig6"].expr)
    cases.update(CLAIMS["4.1-list"].expr)
    for name, spec in cases.items():
        if isinstance(spec, tuple) and len(spec) == 2 and all(expression(x).is_number for x in spec):
            verdict = _passes(StaticRod(*spec))
            rows.append((name, f"(a, b) = ({spec[0]}, {spec[1]})", verdict))
        elif len(spec) == 2:
            values = {}
            for e in spec:
                symbol = e.free_symbols.pop()
                values[symbol] = sp.solve(e, symbol)[0]
            rows.append((name, f"(a, b) = ({values[a]}, {values[b]})", _passes(StaticRod(values[a], values[b]))))
        else:
            condition = sp.fraction(sp.together(spec[0]))[0]
            verdict = _passes(_on(condition))
            rows.append((name, f"{sp.factor(condition)} = 0", verdict))
    return rows


def report(query: Query) -> Report:
    """The ``painleve`` target: balances, Kovalevskaya exponents, integrality, comparison with the paper."""
    av, bv = stiffness(query.a, query.b)
    matrix = kovalevskaya_matrix(StaticRod(av, bv))
    steps = [Step(
        "Balances x = c s^-w (weights 1 for k, 2 for g)",
        "The balance equations f(c) + w c = 0 (numerators); the Kovalevskaya matrix is K(c) = Df(c) + diag(w).\n"
        "All solutions: a lexicographic Gröbner basis, split where an element factors.",
        [Equation(sp.Integer(0), e) for e in leading_order_equations(StaticRod(av, bv))]
        + [Equation("K(c)", matrix)],
    )]
    found = balances(StaticRod(av, bv))
    data: dict[str, Any] = {"balances": [], "special": special_parameters(StaticRod(av, bv))}
    for i, bal in enumerate(found, 1):
        data["balances"].append({"basis": list(bal.basis), "dimension": bal.dimension, "count": bal.count,
                                 "charpoly": bal.charpoly, "factors": [[f, m] for f, m in bal.factors],
                                 "force_free": bal.force_free, "all_integer": bal.integer,
                                 "conditions": bal.conditions()})
    steps.append(Step(
        "Balances and Kovalevskaya exponents",
        "Each balance: its Gröbner basis (= 0), the factors of det(rho - K(c)) reduced on it.",
        [e for i, bal in enumerate(found, 1) for e in _balance_equations(bal, i)],
        [c for i, bal in enumerate(found, 1) for c in _structure_checks(bal, i)],
    ))
    steps.append(Step(
        "Pairing from the Poisson structure (self-check)",
        "Balances with g != 0 lie on symplectic leaves: chi = (rho - 3)(rho - 4) p(rho), p(1 - rho) = p(rho).\n"
        "Force-free balances (g = 0) lie where the Lie-Poisson tensor has rank 2; the pairing does not apply.",
        checks=pairing_checks(StaticRod(av, bv))))
    conditions = [c for bal in found for c in bal.conditions()]
    special = special_parameters(StaticRod(av, bv))
    if conditions:
        steps.append(Step("Integrality conditions (n an integer)", "All exponents are integers iff every "
                          "condition holds for some integer n.",
                          [Equation(c, 0) for c in conditions]))
    warning = ""
    if special:
        warning = ("These parameter values make a denominator of the generic Gröbner bases vanish: balances may "
                   "merge, go to infinity or appear there, so a branch could be missed by the generic result; "
                   "rerun with exact --a/--b on them.")
    else:
        generic = _reference_count() if not (av.free_symbols or bv.free_symbols) else None
        if generic is not None and (sum(bal.count for bal in found) != generic or any(bal.dimension for bal in found)):
            warning = (f"At this point the balances differ from those at generic points ({generic} isolated "
                       "points): the generic exponents do not apply here; the list above is exact for this point.")
    if warning:
        steps.append(Step("Warning: special parameter values", warning, [Equation(q, 0) for q in special]))
    data["warning"] = warning
    if not (av.is_Rational and bv.is_Rational) and not (av.is_Rational or bv.is_Rational):
        lines, points, unresolved = integer_places()
        rows = _paper_rows()
        steps.append(Step(
            "Where all exponents are integers (necessary condition for the Painlevé property)",
            "Irrational candidates first (listed, not claimed; conditions counted in the order listed above), then\n"
            "the special lines that pass as a whole and the exact points found with |n| <= 4 (each verified at the\n"
            "point).\n" + "\n".join(unresolved),
            [Equation(q[0], 0, note="line: all exponents integers") for q in lines]
            + [Equation("(a, b)", p, note="point: all exponents integers") for p in points]))
        steps.append(Step(
            "The paper's Fig. 6 and list of section 4.1 against the exponent test",
            "passes = all exponents of all balances are integers there (along the whole curve for curves).\n"
            "Note: the print gives the same formula for the second case of Goryachev and for Corlis and Field.",
            [Equation(name, where, note=_verdict(where, v)) for name, where, v in rows]))
        data.update({"integer_lines": [q[0] for q in lines], "integer_points": [list(p) for p in points],
                     "unresolved": list(unresolved),
                     "paper": [{"case": n, "where": w, "passes": v} for n, w, v in rows]})
    elif av.is_Rational and bv.is_Rational:
        data["all_integer"] = _passes(StaticRod(av, bv))
    return Report("painleve", {"a": av, "b": bv}, steps, data, title="Kovalevskaya exponents")
