"""The ``nonintegrability`` target: the Morales-Ramis test along the planar elastica."""

from __future__ import annotations

import sympy as sp
from typing import Any, TYPE_CHECKING

from kovrod.analysis.nonintegrability import (_differences, _xi, catalogue_check, exceptional_set, integrable_places,
                                              kovacic_check, line_points, nve, obstruction, pendulum, SCOPE, SYMMETRIC_LINES, THEOREMS, separatrix)
from kovrod.models.static import StaticRod

from kovrod.galois.fuchsian import riemann_checks
from kovrod.report.model import Equation, Report, Step

if TYPE_CHECKING:
    from kovrod.report.model import Query, Report


def report(query: Query) -> Report:
    """The ``nonintegrability`` target: the NVE along both planes, Kimura at h = 1, verdicts or the exceptional set."""

    model = StaticRod(query.a, query.b)
    steps: list[Step] = []
    data: dict[str, Any] = {"theorems": list(THEOREMS), "scope": SCOPE, "planes": []}
    point = model.exact_point
    for plane in model.planes:
        equation = nve(model, plane)
        flow = pendulum(model, plane)
        orbit = separatrix(model, plane)
        xis = [_xi(x) for x in plane.zero]
        steps.append(Step(
            f"Particular solution: {plane.name}",
            "The plane is invariant (from the System); on it the rod is a pendulum. The separatrix level H = 1, "
            "|g| = 1 is the homoclinic orbit, rational in w = exp(s/sigma), sigma^2 = I (in-plane stiffness).",
            [Equation(f"{v}'", f) for v, f in flow.field.items()]
            + [Equation(v, e, note="homoclinic, w = exp(s/sigma)") for v, e in orbit.items()],
            list(equation.checks[:3])))
        nve_equations = [Equation(f"{xi}'", (equation.normal * sp.Matrix(xis))[i]) for i, xi in enumerate(xis)]
        nve_equations.append(Equation("linearised m.g", equation.casimir, note="= 0 on the leaf m.g = 0"))
        if equation.triangular:
            text = (f"On m.g = 0 the leaf NVE is triangular: {_xi(plane.kept)}' = 0 (a = 1: the Lagrange integral "
                    "k3); it is solvable, no obstruction.")
            steps.append(Step(f"Normal variational equation along {plane.name}", text, nve_equations,
                              list(equation.checks[3:])))
            data["planes"].append({"plane": plane.name, "triangular": True})
            continue
        P1, P0 = equation.s_form
        p_z, q_z = equation.z_form
        kept = _xi(plane.kept)
        nve_equations += [Equation(f"{kept}''", P1 * sp.Symbol(f"{kept}'") + P0 * kept, note="arc length"),
                          Equation("p(z)", p_z, note="V'' + p V' + q V = 0, z = g3, level H = h (Heun)"),
                          Equation("q(z)", q_z)]
        p1, q1 = equation.separatrix()
        points, squares = _differences(equation)
        nve_equations += [Equation("p(z) at h = 1", p1), Equation("q(z) at h = 1", q1)]
        nve_equations += [Equation(f"exponent difference^2 at z = {pt.where}", pt.difference_squared,
                                   note=f"exponents {', '.join(map(str, pt.exponents))}") for pt in points]
        steps.append(Step(
            f"Normal variational equation along {plane.name}",
            "The normal block of the variational equations, the linearised Casimir m.g (a first integral of it) "
            "eliminating the force variation on the leaf m.g = 0, the second-order NVE, its algebraisation by "
            "z = g3 (rational coefficients: a Heun equation with singular points z = +-1, h, oo), and at h = 1 "
            "a Riemann P equation.",
            nve_equations, list(equation.checks[3:]) + riemann_checks(points, plane.name)))
        data["planes"].append({"plane": plane.name, "triangular": False, "nve_s": [P1, P0], "nve_z": [p_z, q_z],
                               "separatrix": [p1, q1], "difference_squares": list(squares),
                               "singular_points": [str(pt.where) for pt in points]})
    if point:
        verdict = obstruction(model)
        cross = [kovacic_check(model, plane) for plane in model.planes if not nve(model, plane).triangular]
        steps.append(Step("Galois group (Kimura at h = 1, Kovacic as cross-check) and verdict", SCOPE,
                          checks=[*cross, verdict]))
        data["kovacic"] = [c.extra for c in cross]
        data["verdict"] = verdict.extra["verdict"]
        data["per_plane"] = verdict.extra["planes"]
    else:
        symbolic = StaticRod()
        exceptional = exceptional_set(symbolic)
        fam_equations = [Equation(f"{f.kind}, {f.integers}", tuple(sp.Eq(e, 0) for e in f.equations),
                                  note=f"{f.plane}: {f.meaning}") for fs in exceptional.families.values() for f in fs]
        steps.append(Step("Where Kimura's criterion holds (no obstruction) along each plane, symbolic (a, b)",
                          "Exact families with integers n (and m): (A) reducible, (B1) dihedral, (B_k) finite "
                          "Schwarz groups.", fam_equations))
        lines = {str(line): line_points(symbolic, line) for line, _ in SYMMETRIC_LINES[1:]}
        catalogue = catalogue_check(exceptional)
        places, place_curves = integrable_places()
        steps.append(Step(
            f"The exceptional set (neither plane obstructs), integers up to {exceptional.bound}, 0 < a <= 1",
            "Common curves, rational points (decided exactly), irrational intersections of family curves "
            "(exact as common zeros; shown to 12 digits). The whole exceptional set is the intersection of the two "
            "planes' families over all integers; outside it the rod is non-integrable (proved) on m.g = 0. " + SCOPE,
            [Equation("common curve", c, note="= 0") for c in exceptional.common_curves]
            + [Equation("(a, b)", p, note="rational exceptional point") for p in exceptional.points]
            + [Equation("(a, b)", (p["a"], p["b"]), note=f"on {p['on'][0]} = 0 and {p['on'][1]} = 0")
               for p in exceptional.algebraic_points],
            [catalogue]))
        steps.append(Step(
            "The symmetric lines against Maciejewski & Przybylska (2005)",
            "\n".join(f"{line} = 0: {text}" for line, text in SYMMETRIC_LINES)
            + "\nExceptional a on these lines (integers up to 3): "
            + "; ".join(f"{k} = 0: {[str(r) for r in v]}" for k, v in lines.items())))
        data["exceptional"] = {
            "bound": exceptional.bound,
            "families": {k: [{"kind": f.kind, "equations": list(f.equations), "integers": f.integers,
                              "meaning": f.meaning} for f in v] for k, v in exceptional.families.items()},
            "common_curves": exceptional.common_curves,
            "points": [list(p) for p in exceptional.points],
            "algebraic_points": [{"a": float(p["a"]), "b": float(p["b"]), "on": p["on"]}
                                 for p in exceptional.algebraic_points],
            "symmetric_lines": {k: [str(r) for r in v] for k, v in lines.items()},
            "catalogue": {"points": [list(p) for p in places], "curves": place_curves,
                          "status": catalogue.status},
        }
    return Report("nonintegrability", {"a": model.a, "b": model.b}, steps, data,
                  title="non-integrability along the planar elastica (Morales-Ramis)")
