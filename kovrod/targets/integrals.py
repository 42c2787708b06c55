"""The ``integrals`` target: energy and Casimirs for every (a, b), and where the quartic integral survives."""

from __future__ import annotations

import sympy as sp

from kovrod.analysis.integrals import (_GENERIC_STATE, conservation_check, conservation_conditions, independence_check,
                                       involution_check)
from kovrod.core.checks import identity_check
from kovrod.core.symbols import STATE
from kovrod.paper.routes.integrals import kovalevskaya_candidates
from kovrod.report.model import Equation, Query, Report, Step

from kovrod.models.static import StaticRod


def _kovalevskaya_steps(model: StaticRod) -> list:

    system = model.system
    candidates = kovalevskaya_candidates()
    derived = {"C1": 2 * model.hamiltonian, "C2": model.casimirs["|g|^2"], "C3": model.casimirs["m.g"]}
    printed = Step(
        f"The paper's integrals (3.3) at (a, b) = ({model.a}, {model.b})",
        "C1, C2, C3 are compared with 2H and the Casimirs; C4 is the Kovalevskaya integral.",
        equations=[Equation(name, expr, f"3.3{letter}") for (name, expr), letter in zip(candidates.items(), "abcd")],
        checks=[identity_check("equivalent", [name, source], f"{name} (printed) = {source} (derived)",
                               [candidates[name] - derived[name]])
                for name, source in (("C1", "2H"), ("C2", "|g|^2"), ("C3", "m.g"))],
    )
    names = list(candidates)
    conserved = Step("Conservation along the flow",
                     checks=[conservation_check(name, expr, system) for name, expr in candidates.items()])
    involution = Step(
        "Involution: all six Lie-Poisson brackets",
        checks=[involution_check(model, (p, q), candidates[p], candidates[q])
                for i, p in enumerate(names) for q in names[i + 1:]],
    )
    independence = Step("Functional independence",
                        checks=[independence_check(candidates, _GENERIC_STATE)])
    return [printed, conserved, involution, independence]


def report(query: Query) -> Report:
    """The ``integrals`` target: energy, Casimirs, and the Kovalevskaya integrals C1-C4."""

    model = StaticRod(query.a, query.b)
    a_value, b_value = model.stiffness
    system = model.system
    always = {"H": model.hamiltonian, **model.casimirs}
    steps = [Step("Integrals of every rod: the energy and the Casimirs",
                  equations=[Equation(n, e) for n, e in always.items()],
                  checks=[conservation_check(n, e, system) for n, e in always.items()])]
    c4 = kovalevskaya_candidates()["C4"]
    unknowns = [p for p in (a_value, b_value) if isinstance(p, sp.Symbol)]
    data: dict = {"always": always}
    if unknowns:
        u, v = sp.symbols("u v")
        family = (STATE[2] ** 2 - STATE[0] ** 2 + u * STATE[5]) ** 2 + (2 * STATE[0] * STATE[2] + v * STATE[3]) ** 2
        at_c4 = conservation_conditions(c4, unknowns, system)
        at_family = conservation_conditions(family, unknowns + [u, v], system)
        steps.append(Step(
            "Where the quartic integral survives",
            "Every coefficient of dC4/ds (a polynomial in k, g) must vanish; the polynomial system in the\n"
            "parameters is solved exactly.  The same for the family with unknown coefficients u, v.",
            equations=[Equation("C4", c4, "3.3d"), Equation("F(u, v)", family)]
            + [Equation(sp.Tuple(*sol), sp.Tuple(*sol.values()), note=f"{name} is conserved here")
               for name, found in (("C4", at_c4), ("F(u, v)", at_family)) for sol in found],
        ))
        data["conditions"] = {"C4": [dict(s) for s in at_c4], "F(u,v)": [dict(s) for s in at_family],
                              "F": family}
        points = [sol for sol in at_c4 if all(sol.get(p) is not None for p in unknowns)]
        for sol in points:
            steps.extend(_kovalevskaya_steps(StaticRod(sol.get(a_value, a_value), sol.get(b_value, b_value))))
    else:
        check = conservation_check("C4", c4, system)
        steps.append(Step("The Kovalevskaya integral C4 (3.3 d) at this point", checks=[check]))
        if check.status == "proved":
            kovalevskaya = _kovalevskaya_steps(model)
            steps.extend([kovalevskaya[0], *kovalevskaya[2:]])
    return Report("integrals", {"a": a_value, "b": b_value}, steps, data, title="first integrals")
