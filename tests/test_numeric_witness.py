"""The ``numeric`` CLI target: integrals witnessed along computed orbits, beside the symbolic verdicts."""

from __future__ import annotations

import json
import subprocess
import sys

from kovrod.checks import Check
from kovrod.numeric.witness import _drift_check, report
from kovrod.report import Query


def test_kovalevskaya_point_all_conserved():
    """At (1/2, 1) H, |g|^2, m.g and C4 are conserved (proved symbolically, kovrod.integrals): four double and
    four 30-digit drift checks, all proved, and the two orbits agree: nine proved checks."""
    result = report(Query(a="1/2", b=1))
    assert [c.status for c in result.checks] == ["proved"] * 9
    assert result.data["symbolic"]["C4"] == "proved"


def test_generic_point_negative_control():
    """At (1/3, 1) C4 is not conserved (refuted symbolically); its 30-digit drift is of order one, so the
    numeric check is refuted too, and C4 is not followed in double precision."""
    result = report(Query(a="1/3", b=1))
    c4 = [c for c in result.checks if c.subjects == ("C4",)]
    assert len(c4) == 1 and c4[0].status == "refuted" and float(c4[0].extra["drift"]) > 1e-3


def test_conflicting_evidence_is_undecided():
    """A small drift for an integral the symbolic check refuted (or a large one for a proved one) is a conflict:
    the check is undecided, so the CLI exits 1."""
    refuted = Check("conserved", ["F"], "dF/ds = 0", "refuted", "symbolic", "")
    proved = Check("conserved", ["F"], "dF/ds = 0", "proved", "symbolic", "")
    assert _drift_check("F", "double", 1e-14, refuted).status == "undecided"
    assert _drift_check("F", "30 digits", 1e-3, proved).status == "undecided"
    assert _drift_check("F", "double", 1e-14, proved).status == "proved"


def test_cli_json():
    """python -m kovrod.derive numeric --a 1/3 --b 1 --format json: exit 0 (all decided), the documented keys."""
    done = subprocess.run([sys.executable, "-m", "kovrod.derive", "numeric", "--a", "1/3", "--b", "1",
                           "--format", "json"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    payload = json.loads(done.stdout)["numeric"]
    assert {"start", "s_end", "symbolic", "double", "digits30", "agreement"} <= set(payload)
    assert set(payload["double"]) == {"final", "steps", "error_estimate", "drift"}
    assert payload["symbolic"]["C4"] == "refuted"
