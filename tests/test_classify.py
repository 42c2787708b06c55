"""kovrod.analysis.classify: the verdict rule, its evidence, and the classify target."""

import json
import sys

import pytest
import sympy as sp

from kovrod.core.checks import Check
from kovrod.core.errors import InternalError
from kovrod.analysis.classify import VERDICTS, Evidence, Provider, known_set, verdict
from kovrod.targets.classify import classify
from kovrod.models.static import StaticRod


def fake(status, kind="fake"):
    return Check(kind, ("fake",), "a fake claim", status, "symbolic", "for the test")


def obstruction(status):
    """A stand-in for kovrod.analysis.nonintegrability.obstruction (issue 17): same signature, a fixed verdict."""
    return Provider("Morales-Ramis (fake)", "obstruction", lambda model: fake(status, "Morales-Ramis"))


# ---------------------------------------------------------------- the catalogue's points


@pytest.mark.parametrize("a, b", [("1/2", 1), (2, 2), (1, "2/7"), (1, 3), (1, None)])
def test_integrable_at_kovalevskaya_and_on_the_lagrange_line(a, b):
    report = classify(StaticRod(a, b))
    assert report.data["verdict"] == "integrable"
    liouville = [c.kind for c in report.data["evidence"] if c.status == "proved"]
    assert {"conserved", "involution", "independent"} <= set(liouville)
    assert "MEGNO (numerical)" not in report.data["asked"]  # decided before the numerical question


@pytest.mark.parametrize("a, b", [("1/4", 1), (4, 4)])
def test_goryachev_chaplygin_is_integrable_on_a_level(a, b):
    report = classify(StaticRod(a, b))
    assert report.data["verdict"] == "integrable on a level"
    assert "m.g = 0" in report.data["reason"]
    kinds = {c.kind: c for c in report.data["evidence"]}
    assert kinds["conserved on a level"].status == "proved" and kinds["independent"].status == "proved"
    # Independence is tested at a point of the level itself: m.g = k1 g1 + a k2 g2 + b k3 g3 = 0 there.
    w = {name: sp.Rational(v) for name, v in kinds["independent"].witness.items()}
    rod = StaticRod(a, b)
    assert w["k1"] * w["g1"] + rod.a * w["k2"] * w["g2"] + rod.b * w["k3"] * w["g3"] == 0
    # The Painlevé test fails there, with rational exponents only (-1/2, 3/2): not counted against it.
    assert any("3/2" in c.detail for c in report.data["evidence"] if c.kind == "exponents" and c.status == "refuted")


def test_a_failed_painleve_test_is_a_finding_not_a_refuted_claim():
    """Goryachev–Chaplygin fails the Painlevé test: the summary counts a test finding and says which, no claim refuted."""
    from kovrod.report.export import summary_counts
    from kovrod.report.model import summary_line

    report = classify(StaticRod("1/4", 1))
    painleve = [c for c in report.checks if "Painlevé test" in c.claim]
    assert {c.role for c in painleve} == {"finding"} and "refuted" in {c.status for c in painleve}
    line = summary_line(report.checks)
    assert line.endswith("0 undecided, 1 test finding (no Painlevé property)") and "claim refuted" not in line
    counts = summary_counts(report.checks)
    assert (counts["test_finding"], counts["refuted_claim"], counts["refuted"]) == (1, 0, 1)


@pytest.mark.parametrize("a, b", [("3/10", "3/5"), ("3/5", "9/10"), ("1/3", "2/7")])
def test_generic_points_are_proved_non_integrable_by_morales_ramis(a, b):
    """The default providers ask kovrod.analysis.nonintegrability: at generic points the obstruction is proved."""
    report = classify(StaticRod(a, b))
    assert report.data["verdict"] == "non-integrable"
    [mr] = [c for c in report.data["evidence"] if c.kind == "nonintegrable"]
    assert mr.status == "proved" and mr.extra["verdict"] == "non-integrable"


@pytest.mark.parametrize("a, b", [("3/10", "3/5"), ("3/5", "9/10"), ("1/3", "2/7")])
def test_generic_points_have_evidence_against_integrability(a, b):
    report = classify(StaticRod(a, b), providers=[])
    assert report.data["verdict"] == "not integrable (evidence)"
    assert "irrational or complex" in report.data["reason"]
    searched = [c for c in report.data["evidence"] if c.kind == "search"]
    assert [c.status for c in searched] == ["proved", "proved"]  # nothing up to weight 4, whole space and level
    assert "MEGNO (numerical)" in report.data["skipped"]  # it could not change the verdict


# ---------------------------------------------------------------- the rule


def test_an_obstruction_record_makes_a_generic_rod_non_integrable():
    report = classify(StaticRod("3/10", "3/5"), providers=[obstruction("proved")])
    assert report.data["verdict"] == "non-integrable"
    assert "Morales-Ramis" in [c.kind for c in report.data["evidence"]]


def test_an_undecided_obstruction_changes_nothing():
    report = classify(StaticRod("3/10", "3/5"), providers=[obstruction("undecided")])
    assert report.data["verdict"] == "not integrable (evidence)"


def test_a_proved_integral_is_not_asked_about_obstructions_and_a_conflict_raises():
    report = classify(StaticRod("1/2", 1), providers=[obstruction("proved")])
    assert report.data["verdict"] == "integrable"
    assert "extra evidence providers" in report.data["skipped"]
    integral = Evidence("integral", "F", (fake("proved"),))
    with pytest.raises(InternalError, match="conflicting evidence"):
        verdict([integral, Evidence("obstruction", "O", (fake("proved"),))])


def test_precedence_of_the_rule():
    proved, refuted, undecided = fake("proved"), fake("refuted"), fake("undecided")
    assert verdict([Evidence("level integral", "L", (proved,)), Evidence("obstruction", "O", (proved,))])[0] \
        == "integrable on a level"
    assert verdict([Evidence("chaos", "MEGNO", (refuted,)), Evidence("obstruction", "O", (proved,))])[0] \
        == "non-integrable"
    assert verdict([Evidence("chaos", "MEGNO", (refuted,))])[0] == "not integrable (evidence)"
    # An integral with an undecided proof decides nothing; neither does a search that found nothing.
    assert verdict([Evidence("integral", "F", (proved, undecided)), Evidence("tried", "search", (proved,))]) \
        == ("undecided", "F; search")
    assert set(VERDICTS) == {"integrable", "integrable on a level", "non-integrable", "not integrable (evidence)",
                             "undecided"}


def test_megno_witness_at_a_chaotic_point_and_the_budget():
    from kovrod.analysis.classify import _chaos_evidence

    (evidence,) = _chaos_evidence(StaticRod("3/10", "3/5"), budget=5.0)
    assert evidence.bearing == "chaos" and evidence.refutes
    (check,) = evidence.checks
    assert check.method == "numeric" and set(check.witness) == {"k1", "k2", "k3", "g1", "g2", "g3"}
    (nothing,) = _chaos_evidence(StaticRod("3/10", "3/5"), budget=0.0)
    assert not nothing.checks and "budget exhausted" in nothing.statement
    assert verdict([nothing])[0] == "undecided"


def test_symbolic_plane_lists_the_known_integrable_set_with_sources():
    report = classify(StaticRod())
    assert report.data["verdict"] == "undecided"
    pieces = {p["case"]: p for p in report.data["known"]}
    assert set(pieces) == {"complete symmetry", "Lagrange-Poisson", "Kovalevskaya", "Goryachev-Chaplygin"}
    a, b = sp.symbols("a b", positive=True)
    assert pieces["Kovalevskaya"]["condition"].xreplace({a: sp.Rational(1, 2), b: 1}) == 0
    assert "Kowalevski" in pieces["Kovalevskaya"]["source"]
    assert pieces["Goryachev-Chaplygin"]["integrability"] == "on a level set"
    assert len(known_set()) == len(report.data["known"])


def test_bad_options_are_input_errors():
    from kovrod.core.errors import InputError

    with pytest.raises(InputError, match="weight"):
        classify(StaticRod(1, 1), weight=0)
    with pytest.raises(InputError, match="budget"):
        classify(StaticRod(1, 1), budget=-1)


# ---------------------------------------------------------------- the command


def test_cli_json_verdict_and_evidence(derived):
    status, out, err = derived("classify", "--a", "1/4", "--b", "1", "--format", "json")
    assert status == 0, err
    classify_ = json.loads(out)["classify"]
    assert classify_["verdict"] == "integrable on a level"
    # Each check is stored once, under "checks"; the evidence refers to it by its stable id.
    checks = {c["id"]: c for c in classify_["checks"]}
    assert classify_["evidence"] and set(classify_["evidence"]) <= set(checks)
    assert all({"kind", "claim", "status", "method", "detail"} <= set(checks[i]) for i in classify_["evidence"])
    assert classify_["parameters"] == {"a": "1/4", "b": "1"}


def test_cli_text_and_bad_budget(derived):
    status, out, err = derived("classify", "--a", "3/10", "--b", "3/5")
    assert status == 0, err
    assert "-- Verdict: non-integrable" in out
    status, out, err = derived("classify", "--a", "1/2", "--b", "1", "--budget", "-2")
    assert status == 2 and out == "" and "budget" in err


def test_a_line_lists_the_known_pieces_it_meets():
    report = classify(StaticRod(None, 1))
    assert report.data["verdict"] == "undecided"  # generic points of b = 1: nothing found, exponents depend on a
    where = {p["case"]: p["where"] for p in report.data["known"]}
    assert where == {"complete symmetry": "a = 1", "Lagrange-Poisson": "a = 1", "Kovalevskaya": "a = 1/2",
                     "Goryachev-Chaplygin": "a = 1/4"}
    assert {p["case"]: p["where"] for p in classify(StaticRod(1, None)).data["known"]}["Lagrange-Poisson"] == "the whole line"


def test_megno_is_asked_when_the_exact_questions_leave_the_verdict_open(monkeypatch):
    """With the exponent question silenced (no balances) and no obstruction asked, nothing exact decides at a
    generic point: MEGNO runs."""
    from kovrod.analysis import painleve

    monkeypatch.setattr(painleve, "balances", lambda *stiffness: [])
    report = classify(StaticRod("3/10", "3/5"), budget=5.0, providers=[])
    assert "MEGNO (numerical)" in report.data["asked"]
    assert report.data["verdict"] == "not integrable (evidence)" and "chaotic orbits found" in report.data["reason"]
    silent = classify(StaticRod("3/10", "3/5"), budget=0.0, providers=[])
    assert silent.data["verdict"] == "undecided" and "budget exhausted" in silent.data["reason"]


@pytest.mark.slow
def test_the_verdict_is_invariant_under_the_swap():
    """(a, b) and (1/a, b/a) are the same rod with d1 and d2 exchanged: same verdict (exact questions only)."""
    from hypothesis import given, settings
    from hypothesis import strategies as st

    ratios = st.fractions(min_value=sp.Rational(1, 9), max_value=3, max_denominator=9).filter(lambda x: x > 0)

    @settings(max_examples=4, deadline=None)
    @given(ratios, ratios)
    def check(a, b):
        rod = StaticRod(a, b)
        swapped = StaticRod(1 / rod.a, rod.b / rod.a)
        assert classify(rod, budget=0).data["verdict"] == classify(swapped, budget=0).data["verdict"]

    check()


def test_budget_as_exact_text_and_bad_budgets():
    from kovrod.core.errors import InputError

    report = classify(StaticRod(1, "2/7"), budget="5")
    assert report.data["verdict"] == "integrable"
    for bad in ("x", "-1", float("inf"), [5]):
        with pytest.raises(InputError, match="budget"):
            classify(StaticRod(1, 1), budget=bad)


def test_the_budget_covers_every_provider():
    """A provider that spends more CPU than the budget: the next one is not asked, so its obstruction does not
    decide, and the evidence names the budget (no timed assertion: the first provider spins until the budget is spent)."""
    import time as clock

    def slow(model):
        start = clock.process_time()
        while clock.process_time() - start <= 0.2:
            pass
        return Check("nonintegrable", (), "a slow provider decided nothing", "undecided", "symbolic", "spun")

    def decisive(model):
        return Check("nonintegrable", (), "a fake obstruction", "proved", "symbolic", "would decide")

    providers = [Provider("slow", "obstruction", slow), Provider("decisive", "obstruction", decisive)]
    report = classify(StaticRod("3/10", "3/5"), budget=0.1, providers=providers)
    assert report.data["verdict"] != "non-integrable"
    statements = [e["statement"] for e in report.data["statements"]]
    assert any(s.startswith("decisive: not asked, budget exhausted (0.1 CPU seconds") for s in statements)
    decided = classify(StaticRod("3/10", "3/5"), budget=5, providers=providers[1:])
    assert decided.data["verdict"] == "non-integrable"


def test_progress_bar_names_the_question_on_a_terminal(monkeypatch):
    import io

    class Terminal(io.StringIO):
        def isatty(self):
            return True

    terminal = Terminal()
    monkeypatch.setattr(sys, "stderr", terminal)
    classify(StaticRod(1, "2/7"))
    assert "Kovalevskaya exponents" in terminal.getvalue() and "question" in terminal.getvalue()
