"""The ``waves`` target: travelling waves of the dynamic equations as static rods."""

from __future__ import annotations

import sympy as sp
from typing import Any, TYPE_CHECKING

from kovrod.analysis.waves import (_symbolic_conditions, ansatz, decay_rates, domain_notes, effective_ratios,
                                   effective_stiffness, equivalence_checks, family, modified_moment, reduction_checks,
                                   shifted_force, solve_linear, static_limit_checks, witness_checks,
                                   witness_point)
from kovrod.core.checks import identity_check
from kovrod.core.params import Exact, reads_numbers, speed
from kovrod.core.symbols import a, b, c
from kovrod.core.system import canonical_form
from kovrod.models.dynamics import (V, W, bending_stiffness, euler_check, frame_compatibility, inertia_matrix,
                                    position_compatibility)
from kovrod.models.kirchhoff import stiffness_matrix
from kovrod.paper.routes.waves import _printed_localization, localization_checks
from kovrod.report.model import Equation, Report, Step

from kovrod.core.errors import InputError
from kovrod.models.static import StaticRod

if TYPE_CHECKING:
    from kovrod.report.model import Query


def _on_curve(values: dict[str, sp.Expr]) -> str | None:
    for name, value in values.items():
        if value == 0:
            return name
    return None


class WaveReport(Report):
    """The ``waves`` report; ``stability(nu, tau)`` asks for the sech wave of the branch its point lies on."""

    @reads_numbers
    def stability(self, nu: Exact = "1/2", tau: Exact = "1/3") -> Any:
        """:func:`kovrod.analysis.stability.stability` of the sech wave at this report's ``(a, b, c)``.

        Refused (:class:`InputError`) where ``(a, b, c)`` lies on no twistless curve.
        """
        from kovrod.analysis.stability import Wave, stability

        p, branch = self.parameters, self.data.get("on_curve")
        if branch is None:
            raise InputError(f"(a, b, c) = ({p['a']}, {p['b']}, {p['c']}) lies on no twistless curve; choose b on a "
                             "branch (kovrod.analysis.stability.branch_b)")
        return stability(Wave.on_branch(p["a"], p["c"], branch, nu, tau, b=p["b"]))


def report(query: Query) -> Report:
    """The ``waves`` target: the travelling-wave reduction, the effective stiffnesses and the conditions."""

    model = StaticRod(query.a, query.b)
    c_value = speed(query.c)
    numeric = all(x.is_number for x in (*model.stiffness, c_value))
    law = sp.Matrix(stiffness_matrix(model.a, model.b))
    dynamics = Step(
        "Dynamic equations (2.8), from the vector form",
        "d_i' = k x d_i, d_i_t = w x d_i; g' = R_tt; m' + d3 x g = a d1 x d1_tt + d2 x d2_tt; m = k1 d1 + a k2 d2 + b k3 d3.\n"
        "Assumed: centroidal principal axes of the section (second moments J11 = int x1^2, J22 = int x2^2), a rigid\n"
        "section (no warping), axial strain (k x p).d3 at p = x1 d1 + x2 d2, torsional stiffness b a free parameter;\n"
        "scaled by the d1 quantities E J22 and rho J22.  Then a = J11/J22 is both the (2.8c) ratio and the factor of\n"
        "d1 x d1_tt in (2.8b), as printed; in (2.3)'s names a = I2/I1 (the sentence after (2.8) says I1/I2, which\n"
        "contradicts (2.8c) and 0 < a <= 1).  The rotational inertia I gives the angular momentum density I w.\n"
        "Mixed derivatives give the compatibility rows: k_t - w' = w x k for the space vectors.",
        equations=[Equation("I", list(inertia_matrix(model.a).diagonal()), note="rotational inertia, scaled by rho J22"),
                   Equation("0", list(frame_compatibility()), note="(d_i')_t = (d_i_t)': k_t - w_s - k x w"),
                   Equation("0", list(position_compatibility()), note="(R')_t = (R_t)': v_s + k x v - w x d3")],
        checks=[euler_check(model.a),
                identity_check("equivalent", ["section", "(2.8c)"], "the section's bending law is the (2.8c) block diag(1, a)",
                               list(bending_stiffness(model.a) - law[:2, :2]))],
    )
    mapping = ansatz(c_value)
    checks = reduction_checks(model, c_value)
    wave_ansatz = Step(
        "Travelling-wave ansatz chi = s - c t on every field",
        "d_i(s, t) = D_i(chi) gives d_i_t = -c d_i', solved for w; R(s, t) = rho(chi) gives v = R_t = -c d3.",
        equations=[Equation("w", [mapping[x] for x in W]), Equation("v", [mapping[x] for x in V])],
        checks=checks[:1],
    )
    force, moment = shifted_force(c_value), modified_moment(model, c_value)
    shifted = Step(
        "Conserved shifted force and modified moment",
        "Time derivatives are -c chi-derivatives, so R_tt = d/dt v and the inertia torque d/dt (I w) join the\n"
        "chi-derivatives: g~ = g + c v, m~ = m + c I w.",
        equations=[Equation("g~", list(force), "5.1a"), Equation("m~", list(moment), "5.1b")],
        checks=checks[1:],
    )
    stiffnesses = effective_stiffness(model, c_value)
    ratios = effective_ratios(model, c_value)
    law_step = Step(
        "Effective constitutive law m~ = B~ k",
        "Normalised by the d1 stiffness 1 - c^2 (c^2 != 1): a~ = B~2/B~1, b~ = B~3/B~1.",
        equations=[Equation("B~", list(stiffnesses), "5.3"), Equation("(a~, b~)", list(ratios))],
    )
    notes = domain_notes(model, c_value)
    admissible = not (ratios[1].is_number and ratios[1] <= 0)
    static = Step(
        "Travelling waves are exactly the static rods (a~, b~)",
        "\n".join(notes),
        checks=equivalence_checks(model, c_value) if admissible else [],
    )
    symbolic = _symbolic_conditions()
    found = {name: canonical_form(expr.xreplace({a: model.a, b: model.b, c: c_value})) for name, expr in symbolic.items()}
    solved = {name: solve_linear(expr, b) for name, expr in symbolic.items()}
    rates = decay_rates()
    given = {a: model.a, c: c_value}
    entries = [{"name": name, "condition": found[name], "static": symbolic[name].xreplace({c: 0}),
                "b": canonical_form(solved[name].xreplace(given)), "lam": canonical_form(rates[name].xreplace(given))}
               for name in found]
    on = _on_curve(found) if numeric else None
    printed, _ = _printed_localization()
    text = ("Twistless waves need the static branch condition at (a~, b~) (twistless.branch_conditions), cleared\n"
            "of the factor 1 - c^2; localized (sech) members exist where the Duffing coefficient lam > 0.\n"
            f"The printed localization condition {printed.lhs} = {printed.rhs} differs from the derived binormal curve "
            f"b = {solved['binormal']} (see the audit).")
    if numeric:
        text += "\n" + (f"(a, b, c) lies on the {on} curve." if on else "(a, b, c) lies on no twistless curve.")
    localization = Step(
        "Conditions for twistless (localized) waves",
        text,
        equations=[Equation(f"{e['name']}: 0", e["condition"], "5-loc" if e["name"] == "binormal" else "") for e in entries]
        + [Equation(f"{e['name']}: b", e["b"]) for e in entries]
        + [Equation(f"{e['name']}: lam", e["lam"], note="k'' = lam k - k^3/2; T = g3 at the ends; sech needs lam > 0")
           for e in entries],
        checks=static_limit_checks() + localization_checks(),
    )
    point = ((model, c_value), on) if on else (witness_point(), "binormal")
    (wave_model, wc), branch = point
    wa, wb = wave_model.stiffness
    witness = Step(
        f"Numerical witness in (2.8): the closed-form {branch} sech wave at (a, b, c) = ({wa}, {wb}, {wc})",
        "R(s, t), d_i(s, t), g(s, t) from the closed form; (2.1a) and (2.8) evaluated with mpmath.diff at 40 digits.\n"
        "Negative control: the same construction off the curve (c + 1/10, or b + 1/10 where the condition is c-free).",
    )
    observation, witness.checks = witness_checks(wave_model, wc, branch)
    witness.text += (f"\nOn the curve: max residual {max(observation['on_curve'].values()):.3g} "
                     f"(bound 1e-25: {'within' if observation['on_within_bound'] else 'EXCEEDED'}); off the curve "
                     f"({observation['control']}): {max(observation['off_curve'].values()):.3g}.")
    family_data = family()
    data = {
        "ansatz": {"w": [mapping[x] for x in W], "v": [mapping[x] for x in V]},
        "shifted_force": list(force),
        "modified_moment": list(moment),
        "effective_stiffness": list(stiffnesses),
        "effective_ratios": {"a": ratios[0], "b": ratios[1]},
        "conditions": entries,
        "on_curve": on,
        "witness": observation,
        "domain": notes,
        "family": family_data,
    }
    return WaveReport("waves", {"a": model.a, "b": model.b, "c": c_value},
                      [dynamics, wave_ansatz, shifted, law_step, static, localization, witness], data,
                      title="Kovalevskaya waves: travelling waves of the dynamic rod")
