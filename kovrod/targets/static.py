"""The ``static`` target: the static Kirchhoff rod from its vector form."""

from __future__ import annotations

import sympy as sp

from kovrod.core.checks import identity_check
from kovrod.models.kirchhoff import balance_equations, swap_check
from kovrod.models.static import StaticRod
from kovrod.report.model import Equation, Query, Report, Step
from kovrod.models.poisson import casimir_checks, hamiltonian_check, jacobi_check


def report(query: Query) -> Report:
    """The ``static`` target: the derivation of the System and its structural checks."""

    model = StaticRod(query.a, query.b)
    a_value, b_value = model.stiffness
    system = model.system
    numbers = ("4.1a", "4.1b", "4.1c", "4.1d", "4.1e", "4.1f")
    vector_model = Step(
        "Vector model (paper's (2.1), (2.8), static)",
        "d_i' = k x d_i;  g' = 0;  m' + d3 x g = 0;  m = k1 d1 + a k2 d2 + b k3 d3.\n"
        "Body components by the transport theorem: [v]' = [v'] + k x [v].",
    )
    projected = Step(
        "Projected balance laws (force: rows 1-3, moment: rows 4-6; dX is X')",
        equations=[Equation(sp.Integer(0), row, number) for row, number in zip(balance_equations(*model.stiffness), numbers)],
    )
    solved = Step("Solved for the derivatives",
                  equations=[Equation(f"{v}'", f) for v, f in zip(system.variables, system.rhs)])
    raw_divergence = sp.Add(*(sp.diff(f, v) for v, f in zip(system.variables, system.rhs)))
    structure = Step(
        "Structure: volume, symmetry, Hamiltonian form",
        equations=[Equation("H", model.hamiltonian)]
        + [Equation(name, expr) for name, expr in model.casimirs.items()],
        checks=[
            identity_check("divergence", ["static"], "div f = 0: the unit density is invariant", [raw_divergence]),
            swap_check(*model.stiffness),
            hamiltonian_check(*model.stiffness),
            *casimir_checks(*model.stiffness),
            jacobi_check(*model.stiffness),
        ],
    )
    text = ""
    if a_value.is_number and a_value > 1:
        folded = (1 / a_value, b_value / a_value)
        text = f"a > 1 lies outside the paper's domain 0 < a <= 1; the swap of d1 and d2 maps it to (a, b) = {folded}."
    if text:
        vector_model.text += "\n" + text
    data = {
        "variables": [v.name for v in system.variables],
        "rhs": system.as_strings(),
        "divergence": system.divergence(),
        "hamiltonian": model.hamiltonian,
        "casimirs": model.casimirs,
    }
    return Report("static", {"a": a_value, "b": b_value}, [vector_model, projected, solved, structure], data,
                  title="the static Kirchhoff rod")
