"""The ``twistless`` target: the twistless branches, their conditions, the Duffing equation and its solutions."""

from __future__ import annotations

import sympy as sp
from dataclasses import replace
from typing import TYPE_CHECKING

from kovrod.analysis.twistless import (_PHI_TEXT, branch_conditions, branch_point, BRANCHES, CONSTANTS, constants_check,
                                       curvature_equation, duffing_coefficients, duffing_system, eigenvalue, energy,
                                       FAMILIES, homoclinic, homoclinic_check, integral_values, lift, lift_check, periodic_check, periodic_family, reduction, s, twist_equation,
                                       twist_vector)
from kovrod.core.checks import identity_check
from kovrod.core.params import stiffness
from kovrod.core.symbols import G, K, k3

from kovrod.algebra.jacobi import m, omega
from kovrod.models.static import StaticRod
from kovrod.report.model import Equation, Report, Step

if TYPE_CHECKING:
    from kovrod.report.model import Query, Report


def _branch_block(model: StaticRod, name: str):
    """One branch: the derivation, and the solutions if (a, b) lies on it."""
    from kovrod.analysis.integrals import conservation_check

    r = reduction(BRANCHES[name])
    ansatz = dict(zip(K, r.ansatz))
    first = identity_check("conserved", [name, "k3"], "k3' = f_k3 vanishes on the ansatz: k3 = tau is a first integral",
                           [model.system.field[k3].xreplace(ansatz)])
    condition_here = branch_conditions(model)[name]
    block = {"phi": _PHI_TEXT[name], "j": r.j, "condition": r.condition, "condition_here": condition_here,
             "ansatz": dict(zip(("k1", "k2", "k3"), r.ansatz)),
             "forces": dict(zip(("g1", "g2", "g3"), r.forces)),
             "compatibility": r.compatibility, "compatibility_factors": list(r.factors)}
    derivation = Step(
        f"{name} branch: phi = {_PHI_TEXT[name]}",
        "Moment balance solved for g1, g2; g3' integrated once (T = g3 where k = 0); the force equation\n"
        "without k'' is the compatibility condition; its factors tau and k' are dropped (non-planar,\n"
        "non-constant solutions) and the rest is the condition on (a, b).",
        equations=[Equation(str(x), v) for x, v in ansatz.items()]
        + [Equation(str(x), v, n) for x, v, n in zip(G, r.forces, ("4.3a", "4.3b", "4.3c") if r.j == 0 else ("", "", ""))]
        + [Equation("0", r.compatibility, "4.4" if r.j == 0 else "4.4'"),
           Equation("condition", r.condition,
                    note="" if condition_here == r.condition else f"here: {condition_here}")],
        checks=[first],
    )
    point = branch_point(model, name)
    block["applies"] = point is not None
    if point is None:
        control = replace(lift_check(model, name), role="negative control")  # off the branch it must fail
        derivation.text += f"\n(a, b) = ({model.a}, {model.b}) is not on this branch: the condition is {condition_here} != 0."
        derivation.checks.append(control)
        block["checks"] = [first, control]
        return block, [derivation]
    block["parameters"] = {"a": point.a, "b": point.b}
    lam = eigenvalue(point, name)
    curvature = curvature_equation(point, name)
    duffing = duffing_system(point, name)
    beta = duffing_coefficients(point, name)[1]
    families = {kind: periodic_family(kind, beta) for kind in FAMILIES}
    block.update({
        "duffing": curvature, "lam": lam, "energy": energy(point, name), "homoclinic": homoclinic(point, name),
        "periodic": {kind: {"k": f["A"] * sp.Function(kind)(omega * s, m), "lam": f["lam"], "E": f["E"]}
                     for kind, f in families.items()},
        "lift": {str(x): v for x, v in lift(point, name).items()},
        "integrals": integral_values(point, name),
        "constants": {**CONSTANTS, "lam": f"lam = {lam}"},
        "free_constants": 3,
    })
    checks = [first, lift_check(point, name), conservation_check("E", block["energy"], duffing),
              homoclinic_check(point, name), *(periodic_check(point, name, kind) for kind in FAMILIES),
              constants_check(point, name)]
    block["checks"] = checks
    derivation.checks.append(checks[1])
    solutions = Step(
        f"{name} branch at (a, b) = ({point.a}, {point.b}): curvature equation, energy, solutions",
        "cn/dn: k = A X(omega s | m), A and lam from the ansatz modulo the Jacobi relations; the homoclinic is\n"
        "the m -> 1 limit, proved by substitution (sech via exp, canonical rational form in z = exp(mu s)).\n"
        "Free constants: tau, T, E (and the shift s0); H, |g|^2, m.g are functions of them.",
        equations=[Equation("k''", curvature, "4.5" if r.j == 0 else "4.6'"), Equation("lam", lam),
                   Equation("E", block["energy"]), Equation("k (homoclinic)", block["homoclinic"], "4.6" if r.j == 0 else "")]
        + [Equation(f"k ({kind})", v["k"], note=f"lam = {v['lam']}, E = {v['E']}") for kind, v in block["periodic"].items()]
        + [Equation(n, v) for n, v in block["integrals"].items()],
        checks=checks[2:],
    )
    return block, [derivation, solutions]


def report(query: Query) -> Report:
    """The ``twistless`` target: the two branches, their conditions and solutions (section 4)."""

    a_, b_ = stiffness(query.a, query.b)
    vector = twist_vector()
    steps = [
        Step("Twist vector from the Frenet frame (2.2)",
             "d1 = cos(phi) N + sin(phi) B, d2 = d3 x d1, d3 = t; D' = W D with W_ij = epsilon_ijl k_l.",
             equations=[Equation(str(x), v, "2.2") for x, v in zip(K, vector)]),
        Step("The k3 equation in the twist angle (4.2)",
             "k1 k2 = k^2 sin(phi) cos(phi) vanishes for phi = j pi/2: then k3 = tau is constant.",
             equations=[Equation("0", twist_equation(StaticRod(a_, b_)), "4.2")]),
    ]
    data: dict = {}
    for name in BRANCHES:
        block, more = _branch_block(StaticRod(a_, b_), name)
        data[name] = block
        steps.extend(more)
    data["on_branch"] = [name for name in BRANCHES if data[name]["applies"]]
    if not data["on_branch"]:
        steps.append(Step("No twistless branch",
                          f"(a, b) = ({a_}, {b_}) lies on no twistless branch: "
                          + ", ".join(f"{n} condition = {data[n]['condition_here']}" for n in BRANCHES) + "."))
    return Report("twistless", {"a": a_, "b": b_}, steps, data, title="twistless rods (section 4)")
