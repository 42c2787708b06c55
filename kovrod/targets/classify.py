"""The ``classify`` target: one verdict per rod from the other analyses."""

from __future__ import annotations

import time
from collections.abc import Callable, Sequence
from typing import Any, TYPE_CHECKING

from kovrod.analysis.classify import (_chaos_evidence, _exponent_evidence, _integral_evidence, _LABELS, _on_line,
                                      _provider_evidence, _YIELDS, Evidence, known_set, Provider, PROVIDERS, verdict,
                                      VERDICTS, Bearing)
from kovrod.report.model import Equation, Query, Report, Step
from kovrod.core.params import seconds, weight as checked_weight
from kovrod.models.static import StaticRod

if TYPE_CHECKING:
    from kovrod.models.static import StaticRod


def _plane_report(parameters: dict[str, Any]) -> Report:
    pieces = known_set()
    step = Step("The known integrable set of the (a, b) plane (0 < a <= 1, from kovrod.analysis.cases)",
                "The verdict depends on (a, b); each piece with its integrability and source (points as sums of "
                "squares = 0).",
                [Equation(p["condition"], 0, note=f"{p['case']}: {p['integrability']}; {p['source']}") for p in pieces])
    data = {"verdict": "undecided", "reason": "symbolic (a, b): the verdict depends on the point",
            "known": [{k: v for k, v in p.items()} for p in pieces], "evidence": []}
    return Report("classify", parameters, [step], data, title="classification")


def classify(model: StaticRod, *, weight: int = 4, budget: float = 5.0,
             providers: Sequence[Provider] | None = None) -> Report:
    """The verdict on the rod ``model`` with its evidence, as the ``classify`` report.

    ``weight`` bounds the exact search; ``budget`` (CPU seconds) bounds what follows it: the providers
    (checked before each) and MEGNO (checked between batches, with what the providers left); a question
    the budget did not reach is reported as not asked, and the verdict stays undecided unless the
    evidence gathered decides it.  ``providers`` default to :data:`PROVIDERS`.  With standard error a
    terminal, a progress bar names the question being asked (:func:`kovrod.core.progress.progress`).

    >>> from kovrod.models.static import StaticRod
    >>> classify(StaticRod(1, "2/7")).data["verdict"]
    'integrable'
    """
    from kovrod.core.progress import progress

    weight = checked_weight(weight, model.exact_point)
    budget = seconds(budget)
    providers = PROVIDERS if providers is None else tuple(providers)
    parameters = {"a": model.a, "b": model.b}
    if not (model.a.is_Rational or model.b.is_Rational):
        return _plane_report(parameters)
    numeric = model.exact_point
    questions: list[tuple[str, Bearing, Callable[[], list[Evidence]]]] = [
        ("Kovalevskaya exponents (Painlevé test)", "exponents", lambda: _exponent_evidence(model)),
        (f"polynomial integrals up to weight {weight}", "integral", lambda: _integral_evidence(model, weight, False)),
        (f"polynomial integrals on m.g = 0 up to weight {weight}", "level integral",
         lambda: _integral_evidence(model, weight, True)),
    ]
    spent = [0.0]   # CPU seconds of the budget used by the providers

    def providers_asked() -> list[Evidence]:
        start = time.process_time()
        try:
            return _provider_evidence(model, providers, budget)
        finally:
            spent[0] = time.process_time() - start

    if numeric:
        questions.append(("extra evidence providers", "obstruction", providers_asked))
        questions.append(("MEGNO (numerical)", "chaos", lambda: _chaos_evidence(model, max(budget - spent[0], 0.0))))
    evidence: list[Evidence] = []
    asked, skipped = [], []
    for title, bearing, ask in progress(questions, "question", lambda question: question[0]):
        current = verdict(evidence)[0]
        if VERDICTS.index(_YIELDS[bearing]) >= VERDICTS.index(current) or (bearing == "obstruction" and not providers):
            skipped.append(title)
            continue
        asked.append(title)
        evidence.extend(ask())
    decided, reason = verdict(evidence)
    known = [] if numeric else _on_line(model)
    steps = [Step(f"{_LABELS[e.bearing]}: {e.statement}", checks=list(e.checks)) for e in evidence]
    steps.append(Step(f"Verdict: {decided}", reason + ("\nNot asked (could not change the verdict): "
                                                       + "; ".join(skipped) if skipped else "")))
    data = {"verdict": decided, "reason": reason, "asked": asked, "skipped": skipped,
            "evidence": [check for e in evidence for check in e.checks],
            "statements": [{"role": e.bearing, "statement": e.statement} for e in evidence]}
    if known:
        steps.append(Step("The known integrable set on this line (0 < a <= 1, from kovrod.analysis.cases)",
                          "\n".join(f"{p['where']}: {p['case']} ({p['integrability']}; {p['source']})" for p in known)))
        data["known"] = known
    return Report("classify", parameters, steps, data, title="classification")


def report(query: Query) -> Report:
    """The ``classify`` target: one verdict with its evidence (``--weight``, ``--budget``)."""

    return classify(StaticRod(query.a, query.b), weight=4 if query.weight is None else query.weight,
                    budget=5.0 if query.budget is None else query.budget)
