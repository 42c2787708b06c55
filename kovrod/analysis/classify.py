"""One verdict per rod, from the other analyses' Check records: the rule, written in one place.

``classify`` adds no mathematics of its own.  It asks questions of the other
modules (each answer is an :class:`Evidence`: a bearing and the :class:`Check`
records behind it) and :func:`verdict` turns the evidence into one verdict:

==========================  =============================================================
verdict                     when (first that applies, in this order of precedence)
==========================  =============================================================
integrable                  an extra integral proved conserved, in involution with H and
                            independent of H and the Casimirs (Liouville on the leaves)
integrable on a level       an integral proved conserved on a level (``m.g = 0``) and
                            independent there
non-integrable              an obstruction proved (e.g. Morales–Ramis along a solution)
not integrable (evidence)   an irrational or complex Kovalevskaya exponent (the Painlevé
                            test fails beyond its weak form) or a chaotic orbit found
                            (MEGNO, a numerical observation)
undecided                   none of these; the evidence says what was tried
==========================  =============================================================

A proved integral together with a proved obstruction is a contradiction and
raises.  A search that finds nothing up to weight ``W`` is exact evidence but
decides nothing by itself (integrals may have higher weight).

Questions are asked cheapest first (exponents, the low-weight search on the
whole space and on the level, extra providers, then MEGNO within ``budget``
seconds), and a question is skipped when no answer it can give would change the
verdict under the precedence above: e.g. once an integral is proved nothing
else runs, and a failed Painlevé test is not followed by MEGNO.

Extra evidence enters through :data:`PROVIDERS`, a tuple of :class:`Provider`:
the Morales–Ramis obstruction along the planar elastica
(:func:`kovrod.analysis.nonintegrability.obstruction`).

>>> verdict([Evidence("obstruction", "a fake obstruction", (Check("x", (), "c", "proved", "symbolic", "d"),))])[0]
'non-integrable'
"""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from functools import cache
from typing import TYPE_CHECKING, Any, Literal

import sympy as sp

from kovrod.core.errors import InternalError
from kovrod.core.checks import Check
from kovrod.core.symbols import STATE, a, b, g1

if TYPE_CHECKING:
    from kovrod.analysis.chaos import Levels
    from kovrod.models.static import StaticRod

Verdict = Literal["integrable", "integrable on a level", "non-integrable", "not integrable (evidence)", "undecided"]
VERDICTS: tuple[Verdict, ...] = ("integrable", "integrable on a level", "non-integrable",
                                 "not integrable (evidence)", "undecided")
Bearing = Literal["integral", "level integral", "obstruction", "exponents", "chaos", "tried"]
"""How the rule reads an Evidence; ``tried`` is evidence that decides nothing by itself."""


@dataclass(frozen=True)
class Evidence:
    """One answer: its bearing on the rule (:data:`Bearing`), a sentence, and the Check records behind it."""

    bearing: Bearing
    statement: str
    checks: tuple[Check, ...]

    @property
    def proved(self) -> bool:
        """Every check proved, and no numeric witness disagrees."""
        return bool(self.checks) and all(c.status == "proved" and c.consistent for c in self.checks)

    @property
    def refutes(self) -> bool:
        """Some check refuted (consistently): the claim tested fails (an exponent, regularity)."""
        return any(c.status == "refuted" and c.consistent for c in self.checks)


def verdict(evidence: Sequence[Evidence]) -> tuple[Verdict, str]:
    """The rule: one verdict and the sentence behind it, from the evidence (see the module's table).

    >>> fail = Check("exponents", ("balance 1",), "all integers", "refuted", "symbolic", "1/2")
    >>> verdict([Evidence("exponents", "Painlevé test fails", (fail,))])
    ('not integrable (evidence)', 'Painlevé test fails')
    >>> verdict([])
    ('undecided', 'nothing was tried')
    """
    integrals = [e for e in evidence if e.bearing == "integral" and e.proved]
    levels = [e for e in evidence if e.bearing == "level integral" and e.proved]
    obstructions = [e for e in evidence if e.bearing == "obstruction" and e.proved]
    against = [e for e in evidence if e.bearing in ("exponents", "chaos") and e.refutes]
    if integrals and obstructions:
        raise InternalError(f"conflicting evidence: {integrals[0].statement}; {obstructions[0].statement}")
    if integrals:
        return "integrable", "; ".join(e.statement for e in integrals)
    if levels:
        return "integrable on a level", "; ".join(e.statement for e in levels)
    if obstructions:
        return "non-integrable", "; ".join(e.statement for e in obstructions)
    if against:
        return "not integrable (evidence)", "; ".join(e.statement for e in against)
    tried = "; ".join(e.statement for e in evidence) or "nothing was tried"
    return "undecided", tried


# What each bearing can make of the verdict: a question is asked only if it could improve it.
_YIELDS: dict[Bearing, Verdict] = {"integral": "integrable", "level integral": "integrable on a level",
                                "obstruction": "non-integrable", "exponents": "not integrable (evidence)",
                                "chaos": "not integrable (evidence)", "tried": "undecided"}


_LABELS: dict[Bearing, str] = {"integral": "integral", "level integral": "integral on a level",
                            "obstruction": "obstruction", "exponents": "against", "chaos": "numerical", "tried": "tried"}


@dataclass(frozen=True)
class Provider:
    """A source of extra evidence: ``ask(model) -> Check`` at an exact rod, with its bearing on the rule."""

    name: str
    bearing: Bearing
    ask: Callable[[StaticRod], Check]


def _morales_ramis(model: StaticRod) -> Check:
    """:func:`kovrod.analysis.nonintegrability.obstruction`, imported when the question is asked."""
    from kovrod.analysis.nonintegrability import obstruction

    return obstruction(model)


PROVIDERS: tuple[Provider, ...] = (Provider("Morales-Ramis", "obstruction", _morales_ramis),)


# ---------------------------------------------------------------- the questions


def _exponent_evidence(model: StaticRod) -> list[Evidence]:
    """Painlevé test, one check per balance: all exponents integers; and whether they are at least rational.

    A rational non-integer exponent (Goryachev–Chaplygin: -1/2, 3/2) fails the
    Painlevé test but is compatible with algebraic integrals (the weak Painlevé
    property), so only an irrational or complex exponent counts against
    integrability (Yoshida 1983, cited, not read: a complete set of algebraic
    integrals forces rational exponents).
    """
    from kovrod.analysis.painleve import balances

    integer, rational, shown = [], [], []
    for i, balance in enumerate(balances(model), 1):
        exponents = balance.exponents()
        text = ", ".join(str(rho) for rho in exponents)
        shown.append(f"balance {i}: {text}")
        detail = f"exponents {text} (exact roots of det(rho - K(c)) on the balance)"
        status = {True: "proved", False: "refuted", None: "undecided"}[balance.integer]
        integer.append(Check("exponents", (f"balance {i}",), f"all Kovalevskaya exponents of balance {i} are "
                             "integers (Painlevé test)", status, "symbolic", detail, role="finding",
                             extra={"finding": "no Painlevé property"} if status == "refuted" else {}))
        if status == "refuted":
            algebraic = [rho.is_rational for rho in exponents]
            verdict_ = "proved" if all(algebraic) else "refuted" if False in algebraic else "undecided"
            rational.append(Check("exponents", (f"balance {i}",), f"all Kovalevskaya exponents of balance {i} are "
                                  "rational (Yoshida's condition)", verdict_, "symbolic", detail, role="finding",
                                  extra={"finding": "irrational or complex Kovalevskaya exponents"}
                                  if verdict_ == "refuted" else {}))
    if all(c.status == "proved" for c in integer):
        return [Evidence("tried", "Painlevé test passes: every exponent of every balance is an integer",
                         tuple(integer))]
    failing = "; ".join(s for s, c in zip(shown, integer) if c.status == "refuted")
    statement = "Painlevé test fails: " + failing if failing else "Painlevé test: integrality depends on the parameter"
    out = [Evidence("tried", statement, tuple(integer))]
    irrational = [c for c in rational if c.status == "refuted"]
    if irrational:
        out.append(Evidence("exponents", "irrational or complex Kovalevskaya exponents ("
                            + "; ".join(c.subjects[0] for c in irrational) + ")", tuple(irrational)))
    elif rational:
        out.append(Evidence("tried", "every non-integer exponent is rational (weak Painlevé; compatible with "
                            "algebraic integrals)", tuple(rational)))
    return out


def _independence(model: StaticRod, functions: dict[str, sp.Expr], level: bool) -> Check:
    """Independence at the first exact test point where the gradients have full rank (else the last one tried).

    For an integral on the level ``m.g = 0`` the point lies on the level (``g1`` solved from ``m.g = 0``):
    there, full rank of ``(H, |g|^2, m.g, L)`` makes ``H, |g|^2, L`` independent on the level.
    """
    from kovrod.analysis.integrals import independence_check

    fixed = {} if model.b.is_Rational else {model.b: sp.Rational(3, 7)}
    fixed.update({} if model.a.is_Rational else {model.a: sp.Rational(5, 9)})
    check = None
    for values in (("1", "2", "1/2", "3", "1/3", "3/2"), ("2", "-1", "3", "1/2", "2", "-2/3"), ("1", "1", "2", "3", "5", "8")):
        point = {**dict(zip(STATE, map(sp.Rational, values))), **fixed}
        if level:
            mg = model.casimirs["m.g"]
            point[g1] = sp.solve(mg.xreplace({x: v for x, v in point.items() if x != g1}), g1)[0]
        check = independence_check(functions, point)
        if check.status == "proved":
            break
    return check


def _integral_evidence(model: StaticRod, weight: int, level: bool) -> list[Evidence]:
    """The exact search at weight <= ``weight``: each new integral with its Liouville (or level) checks."""
    from kovrod.analysis.integrals import involution_check
    from kovrod.analysis.proved import found as found_integrals
    from kovrod.analysis.search import LEVEL

    known = {"H": model.hamiltonian, **model.casimirs}
    found = [f for f in found_integrals(model, weight) if (f.level is not None) == level]
    label = (f" on {LEVEL}" if level else "") + ("" if model.exact_point else " at a generic point of the line")
    if not found:
        generated = "H, |g|^2 and the integrals of the whole space" if level else "H, m.g, |g|^2"
        claim = f"no polynomial integral{label} of weight <= {weight} beyond products of {generated}"
        check = Check("search", ("polynomial integrals",), claim, "proved", "symbolic",
                      "exact null spaces of the Lie-derivative matrices (kovrod.analysis.search)")
        return [Evidence("tried", f"no further polynomial integral{label} up to weight {weight}", (check,))]
    out = []
    for f in found:
        independence = _independence(model, {**known, f.name: f.expression}, level)
        if level:
            checks = (f.proof, independence)
            bearing: Bearing = "level integral"
            statement = f"{f.name} = {f.expression} (weight {f.weight}) conserved on {LEVEL} and independent"
        else:
            involution = involution_check(model, (f.name, "H"), f.expression, model.hamiltonian)
            checks = (f.proof, involution, independence)
            bearing = "integral"
            statement = (f"{f.name} = {f.expression} (weight {f.weight}) conserved, in involution with H, "
                         "independent of H, |g|^2, m.g")
        out.append(Evidence(bearing, statement, checks))
    return out


def _provider_evidence(model: StaticRod, providers: Sequence[Provider], budget: float) -> list[Evidence]:
    """Each provider's check, asked while less than ``budget`` CPU seconds have been spent on them."""
    start = time.process_time()
    out = []
    for provider in providers:
        if time.process_time() - start >= budget:
            out.append(Evidence("tried", f"{provider.name}: not asked, budget exhausted ({budget} CPU seconds "
                                "spent on the providers before it)", ()))
            continue
        check = provider.ask(model)
        bearing = provider.bearing if check.status == "proved" else "tried"
        out.append(Evidence(bearing, f"{provider.name}: {check.claim} ({check.status})", (check,)))
    return out


def _level_text(levels: Levels) -> str:
    """``|g|^2 = 1, m.g = 0, H = 3/2``: a level of the integrals as a reader writes it."""
    return ", ".join(f"{name} = {value}" for name, value in levels.as_dict().items())


def _chaos_evidence(model: StaticRod, budget: float) -> list[Evidence]:
    """MEGNO of 8 orbits per level (|g| = 1, H = 3/2; m.g = 0, then 1/2), batch by batch within ``budget`` seconds."""
    import numpy as np

    from kovrod.analysis.chaos import REGULAR_BELOW, Levels, sampled_orbits

    start = time.process_time()
    tried = []
    for levels in (Levels(), Levels(mg=sp.Rational(1, 2))):
        if time.process_time() - start >= budget:
            break
        states, result = sampled_orbits(model, 8, levels, s_end=200.0, samples=401)
        tried.append(levels)
        worst = int(np.argmax(result.megno))
        if result.megno[worst] >= REGULAR_BELOW:
            x0 = states[worst]
            check = Check("regular", ("MEGNO",), f"all 8 sampled orbits of the level {_level_text(levels)} are regular "
                          f"(<Y> < {REGULAR_BELOW})", "refuted", "numeric",
                          f"orbit {worst}: <Y> = {result.megno[worst]:.2f} at s = 200 (double precision, a numerical "
                          f"observation); integral drift {result.drift[worst]:.1e}",
                          witness={x.name: repr(float(v)) for x, v in zip(STATE, x0)}, role="finding",
                          extra={"finding": "chaotic orbits (MEGNO)"})
            return [Evidence("chaos", f"chaotic orbits found: <Y> = {result.megno[worst]:.2f} at s = 200 from the "
                             "state in the witness", (check,))]
    done = "; ".join(_level_text(levels) for levels in tried) or "none (budget exhausted)"
    return [Evidence("chaos", f"MEGNO: every sampled orbit regular on the levels tried: {done}", ())]


# ---------------------------------------------------------------- the known integrable set (symbolic input)


@cache
def known_set() -> tuple[dict[str, Any], ...]:
    """The known integrable set of the ``(a, b)`` plane (``0 < a <= 1``) from :mod:`kovrod.analysis.cases`, with sources.

    >>> {p["case"]: str(p["condition"]) for p in known_set()}["Lagrange-Poisson"]
    'a - 1'
    """
    from kovrod.analysis.cases import CASES, convert

    out = []
    for case in CASES.values():
        if case.integrability not in ("complete", "on a level set"):
            continue
        conversion = convert(case)
        pieces = [(a - p[0]) ** 2 + (b - p[1]) ** 2 for p in conversion.points] + list(conversion.curves)
        for condition in pieces:
            out.append({"case": case.name, "condition": condition, "integrability": case.integrability,
                        "restriction": case.restriction, "source": case.source})
    return tuple(out)


# ---------------------------------------------------------------- classify and the CLI target


def _on_line(model: StaticRod) -> list[dict[str, Any]]:
    """The pieces of :func:`known_set` met by the line of ``model`` (one ratio symbolic): the whole line or points."""

    fixed, free = ({a: model.a}, b) if model.a.is_Rational else ({b: model.b}, a)
    out = []
    for piece in known_set():
        condition = sp.expand(piece["condition"].xreplace(fixed))
        if condition == 0:
            where = "the whole line"
        else:
            roots = [r for r in sp.Poly(condition, free).real_roots() if r > 0] if condition.is_polynomial(free) else []
            roots = [r for r in roots if sp.Poly(condition, free).eval(r) == 0]
            if not roots:
                continue
            where = ", ".join(f"{free} = {r}" for r in dict.fromkeys(roots))
        out.append({**piece, "where": where})
    return out


__all__ = ["Bearing", "Evidence", "PROVIDERS", "Provider", "VERDICTS", "Verdict", "known_set", "verdict"]
