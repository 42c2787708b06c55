"""The ``stability`` target: spectral stability of a twistless sech wave."""

from __future__ import annotations

import sympy as sp
from typing import TYPE_CHECKING

from kovrod.analysis.stability import _rounded, dispersion, linear_system, stability, translation_check, Wave, Y
from kovrod.core.checks import Check

from kovrod.core.errors import InputError
from kovrod.report.model import Equation, Report, Step

if TYPE_CHECKING:
    from kovrod.report.model import Equation, Query, Report


def _dispersion_equations(P: sp.Poly) -> list[Equation]:
    """``0 = c f1 f2 ... P_inf`` with its longest factor named ``P_inf`` and written out as a sum on its own line
    (a product has no terms to break a long line between).

    >>> from sympy.abc import x
    >>> tuple(f"{e.lhs} = {e.rhs}" for e in _dispersion_equations(sp.Poly(2*x**2*(x**3 + x + 1), x)))
    ('0 = 2*P_inf*x**2', 'P_inf = x**3 + x + 1')
    """

    coefficient, factors = sp.factor_list(P.as_expr())
    longest = max(factors, key=lambda pair: len(sp.Add.make_args(pair[0])))[0]
    name = sp.Symbol("P_inf")
    product = coefficient * sp.Mul(*((name if f == longest else f) ** m for f, m in factors))
    return [Equation("0", product, note="dispersion relation"), Equation(str(name), longest)]


def report(query: Query) -> Report:
    """The ``stability`` target: the linearisation, its checks, the essential and point spectra, the verdict."""

    if query.a is None or query.c is None:
        raise InputError("the stability target needs numbers for --a and --c (b follows from --branch)")
    wave = Wave.on_branch(query.a, query.c, query.branch or "normal", "1/2" if query.nu is None else query.nu,
                          "1/3" if query.tau is None else query.tau, b=query.b)
    A = linear_system(wave.model, wave.c)
    tau_inf, tension = wave.far_field()
    P = dispersion(wave.model, wave.c, (0, 0, tau_inf), (0, 0, tension))
    result = stability(wave)
    linearisation = Step(
        "Linearisation of (2.8) about the travelling wave, chi = s - c t, perturbations exp(lambda t)",
        "Every field X -> X0 + epsilon X, X_s -> X0' + epsilon X', X_t -> X0_t + epsilon (lambda X - c X'); the part\n"
        "linear in epsilon "
        "of the twelve rows of (2.8) and its compatibility conditions, solved for y' (y = (k, g, w, v), body components):\n"
        "y' = (A0 + lambda A1) y, rational in the wave's (k0, g0).",
        equations=[Equation("k'", list(A[0:3, :] * sp.Matrix(Y)), note="y1..y12 = k1..k3, g1..g3, w1..w3, v1..v3")],
        checks=[translation_check(wave.model, wave.c)],
    )
    far = Step(
        "Essential spectrum: the straight rod k = (0, 0, tau), g = (0, 0, T) at both ends",
        f"tau = {tau_inf}, T = {tension}; exp(Q chi + lambda t) solves the far field iff det(Q - A_inf(lambda)) = 0; "
        + (f"on Q = i q the largest Re lambda found (q in [-8, 8]) is {_rounded(result.essential_growth)}."
         if result.essential_growth is not None else "not computed (see the point spectrum)."),
        equations=_dispersion_equations(P),
    )
    evidence = result.evidence()
    rows = "\n".join(f"  N = {row['N']:4d}, L = {row['L']:5.1f}: lambda = {row['eigenvalue'][0]} + {row['eigenvalue'][1]} i"
                     for row in evidence["convergence"])
    where = evidence.get("eigenfunction")
    rate = "not computed" if result.growth_rate is None else result.growth_rate
    text = (f"{evidence['method']}.\nverdict: {result.verdict}; growth rate {rate}"
            + (f"\nconvergence of the leading eigenvalue:\n{rows}" if rows else "")
            + (f"\neigenfunction: largest in {where['largest_component']} at chi = {where['at_chi']}" if where else "")
            + (f"\nfiltered as truncation artefacts: {len(evidence['filtered'])}" if evidence["filtered"] else "")
            + (f"\n{result.reason}" if result.reason else ""))
    # An undecided verdict is an undecided check (the summary counts it and the command exits 1).
    undecided = [Check("spectrum", ("stability",), "the discretised spectrum decides the wave's stability",
                       "undecided", "numeric", result.reason or "the candidates do not persist in N and L")
                 ] if result.verdict == "undecided" else []
    point = Step("Point spectrum: Fourier collocation, checked in N and L", text, checks=undecided)
    data = {
        "wave": {k: v for k, v in wave.parameters.items()},
        "far_field": {"tau": tau_inf, "T": tension},
        "dispersion": sp.factor(P.as_expr()),
        "growth_rate": result.growth_rate,
        "verdict": result.verdict,
        "evidence": evidence,
    }
    return Report("stability", {"a": wave.model.a, "b": wave.model.b, "c": wave.c, "nu": wave.nu, "tau": wave.tau},
                  [linearisation, far, point], data,
                  title=f"Spectral stability of the {wave.branch} sech wave")
