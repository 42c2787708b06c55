"""The ``numeric`` CLI target: exact verdicts on the integrals, with the drift along computed orbits as evidence."""

from __future__ import annotations

import json

import pytest

import kovrod.analysis.witness as witness
from kovrod.core.errors import NumericalError
from kovrod.analysis.witness import _drift_check
from kovrod.targets.numeric import report
from kovrod.report.model import Query


def test_kovalevskaya_point_all_conserved():
    """At (1/2, 1) H, |g|^2, m.g and C4 are conserved (kovrod.analysis.integrals proves it exactly): four proved symbolic
    checks and no numeric check, since every drift stays within its bound (data, not a proof) and the double and
    30-digit end states agree to 1e-9."""
    result = report(Query(a="1/2", b=1))
    assert [(c.status, c.method) for c in result.checks] == [("proved", "symbolic")] * 4
    assert result.data["symbolic"]["C4"] == "proved"
    drift = result.data["drift"]
    assert set(drift["double"]) == set(drift["digits30"]) == {"H", "|g|^2", "m.g", "C4"}
    assert all(row["within_bound"] for rows in drift.values() for row in rows.values())
    assert float(result.data["agreement"]) <= result.data["agreement_bound"]


def test_generic_point_negative_control():
    """At (1/3, 1) C4 is not conserved (refuted exactly); its 30-digit drift is of order one, so a numeric
    refutation appears, with the state of the largest drift as witness, and C4 is not followed in double
    precision.  H, |g|^2, m.g stay exactly conserved and within their bounds (no numeric check)."""
    result = report(Query(a="1/3", b=1))
    c4 = [c for c in result.checks if c.subjects == ("C4",)]
    assert [(c.status, c.method) for c in c4] == [("refuted", "symbolic"), ("refuted", "numeric")]
    assert float(c4[1].extra["drift"]) > 1e-3
    assert set(c4[1].witness) == {"s", "k1", "k2", "k3", "g1", "g2", "g3"}
    assert "C4" not in result.data["drift"]["double"]
    assert not result.data["drift"]["digits30"]["C4"]["within_bound"]
    assert all(c.method == "symbolic" for c in result.checks if c.subjects != ("C4",))


def test_drift_check_is_only_a_witnessed_refutation():
    """A drift within the bound gives no check (positive control: 1e-14 <= 1e-9); beyond it, a refutation whose
    witness is the arc length and state of the largest change (negative control: 1e-3 at s = 2, state (3,))."""
    assert _drift_check("F", "double", [0, 1], [0, 1e-14], [[1.0], [1.0]]) is None
    check = _drift_check("F", "double", [0, 1, 2], [0, 1e-4, 1e-3], [[1.0], [2.0], [3.0]])
    assert check.status == "refuted" and check.method == "numeric"
    assert check.witness == {"s": "2.0", "k1": "3.0"}


def test_lost_accuracy_is_refused(monkeypatch):
    """An exactly conserved integral drifting beyond its bound means the integration lost accuracy: with a bound
    of 1e-40 in double precision (below roundoff, so H must drift beyond it) the report raises NumericalError
    (a numerical failure, not bad input)."""
    monkeypatch.setitem(witness.BOUNDS, "double", 1e-40)
    with pytest.raises(NumericalError, match="could not be integrated in double precision.*drifted"):
        report(Query(a="1/2", b=1))


def test_integration_failure_is_one_sentence(monkeypatch):
    """An NumericalError (here injected) is raised again naming the rod, which the CLI prints on one line."""

    def failing(*args, **kwargs):
        raise NumericalError("exceeded time_budget=5.0 s at s = 0.6 of 10.0", reached=0.6)

    monkeypatch.setattr(witness, "integrate", failing)
    with pytest.raises(NumericalError, match=r"\(a, b\) = \(1000, 1/1000\) could not be integrated") as error:
        report(Query(a=1000, b="1/1000"))
    assert error.value.reached == 0.6


def test_cli_json(derived):
    """python -m kovrod.derive numeric --a 1/3 --b 1 --format json: exit 0 (all decided), the documented keys."""
    status, out, err = derived("numeric", "--a", "1/3", "--b", "1", "--format", "json")
    assert status == 0, err
    payload = json.loads(out)["numeric"]
    assert {"start", "s_end", "symbolic", "double", "digits30", "drift", "agreement", "agreement_bound"} <= set(payload)
    assert set(payload["double"]) == {"final", "steps", "local_error"}
    assert payload["symbolic"]["C4"] == "refuted"
    _end_states_keep_their_precision(payload)


def _end_states_keep_their_precision(payload):
    """The double end state is JSON numbers; the 30-digit one 30-digit decimals, which agree with a 40-digit run
    to better than 1e-24, while rounded to doubles (what the JSON held before) they would be off by more than 1e-18."""
    import mpmath
    import sympy as sp

    from kovrod.models.kirchhoff import static_system
    from kovrod.numeric import integrate
    from kovrod.core.params import parse_number

    assert all(isinstance(v, float) for v in payload["double"]["final"])
    final = payload["digits30"]["final"]
    assert all(set(v) == {"value", "dps"} and v["dps"] == 30 and len(v["value"].lstrip("-0.")) >= 28 for v in final)
    a_value, b_value = (sp.Rational(payload["parameters"][k]) for k in ("a", "b"))
    start = [parse_number(v) for v in payload["start"]]
    reference = integrate(static_system(a_value, b_value), start, payload["s_end"], dps=40).final
    with mpmath.workdps(40):
        values = [sp.Rational(v["value"]) for v in final]  # the decimal, exactly
        gaps = [abs(mpmath.mpf(v.p) / v.q - r) for v, r in zip(values, reference)]
        rounded = [abs(mpmath.mpf(float(v)) - r) for v, r in zip(values, reference)]
    assert max(gaps) < 1e-24 and max(rounded) > 1e-18


@pytest.mark.slow
def test_cli_refuses_a_stiff_rod(derived):
    """(a, b) = (1000, 1/1000) is too stiff for the orbit within the time budget (or the step limit): one line
    on stderr, exit 3 (a numerical failure: the input is valid), no traceback."""
    status, _, err = derived("numeric", "--a", "1000", "--b", "1/1000")
    assert status == 3 and "numerical failure in target numeric" in err
    assert "could not be integrated" in err and len(err.strip().splitlines()) == 1
