"""The outputs of the flint engine against the previous (sympy) engine, field by field.

``tests/data/reference_default.json`` and ``tests/data/reference_search5.json`` were first written by
``python -m kovrod.derive --format json`` and ``... search --weight 5 --format json`` on main at
commit 21ad735, before the polynomial layer existed (sympy's own arithmetic decided every verdict), and
the flint engine reproduced them field by field (branch issue-13, commit c333ece).  The output format
then changed on purpose (each check stored once with an id, measured numbers as JSON numbers, roles,
``local_error``; issues 12 and 16), so the files were rewritten once from the merged code; from then on
they pin the outputs against any change of engine or ground types.  They were rewritten a second time
after four deliberate changes of wording (an equation's difference as printed minus derived right-hand
sides, check subjects without parentheses, the analogy's claim naming the top, a linear combination
written as sympy writes it); the changes of the random witness points that follow from the new subjects
(the points are seeded by the check's text) were the only other differences, each listed and inspected.
A third rewrite followed deliberate changes: the heavy top's conservation checks differentiate in its
own time t (they said d/ds) and name the printed equation without doubled parentheses (``eq. 1.3``, was
``(1.3)``); their subjects, claims and the witness numbers that the new seeds give changed, nothing else.
In the same rewrite, three witnesses were made cheaper on purpose and only their noise digits moved
(each field listed and inspected; every verdict and ``agrees`` flag is unchanged): the periodic
twistless solutions (k, k', k'' by central differences of three ``ellipfun`` values, not three
``mpmath.diff`` calls), the homoclinic checks and row (4.6) (the orbit differentiated in z = exp(mu s)
on flint, guarded by a test against sympy's diff), and the travelling wave's ``on_curve`` and
``off_curve`` residuals (the closed form evaluated without lambdify).  One wording changed with them:
the twistless count check's "a three-parameter family" (it said "3-parameter", which the LaTeX export
set as mathematics).
A fourth rewrite added two fields and changed nothing else: ``summary.test_finding`` (the count of failed
tests a rod is put to, role ``finding``; 0 in both runs) and each audit row's ``label`` (its number, with
the deriving route where a claim has several rows: ``3.2 (integrals)``, ``3.2 (analogy)``).
A fifth rewrite followed the layer move (issue 23): three evidence strings of the catalogue name the module
that holds the audit row by its new path (``kovrod.paper.routes.rigid audit row (1.3)``, was
``kovrod.rigid``); nothing else changed.
Both runs are repeated here with sympy's integers on flint (the default when python-flint is
installed) and on plain Python integers, so neither the engine nor the ground types may change a
single field.
"""

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

DATA = Path(__file__).parent / "data"


def differences(left, right, path="$"):
    """Every path where two JSON documents differ (keys, lengths, values), in document order."""
    if isinstance(left, dict) and isinstance(right, dict):
        out = [f"{path}.{k}: only in the reference" for k in left if k not in right]
        out += [f"{path}.{k}: only in the new output" for k in right if k not in left]
        for k in left:
            if k in right:
                out += differences(left[k], right[k], f"{path}.{k}")
        if not out and list(left) != list(right):
            out.append(f"{path}: keys in another order")
        return out
    if isinstance(left, list) and isinstance(right, list):
        out = [] if len(left) == len(right) else [f"{path}: length {len(left)} != {len(right)}"]
        for i, (x, y) in enumerate(zip(left, right)):
            out += differences(x, y, f"{path}[{i}]")
        return out
    return [] if left == right else [f"{path}: {left!r} != {right!r}"]


def test_differences_names_each_changed_field():
    reference = {"a": [1, {"b": "x"}], "c": 2}
    assert differences(reference, reference) == []
    assert differences(reference, {"a": [1, {"b": "y"}], "d": 2}) == [
        "$.c: only in the reference", "$.d: only in the new output", "$.a[1].b: 'x' != 'y'"]


def run(args, ground_types):
    env = dict(os.environ, SYMPY_GROUND_TYPES=ground_types)
    result = subprocess.run([sys.executable, "-m", "kovrod.derive", *args, "--format", "json"],
                            capture_output=True, text=True, timeout=600, env=env)
    assert result.returncode == 0, result.stderr
    return result.stdout


@pytest.mark.slow
@pytest.mark.parametrize("ground_types", ["flint", "python"])
@pytest.mark.parametrize(("reference", "args"), [("reference_default.json", []),
                                                 ("reference_search5.json", ["search", "--weight", "5"])])
def test_output_equals_the_previous_engine(reference, args, ground_types):
    expected_text = (DATA / reference).read_text()
    text = run(args, ground_types)
    assert differences(json.loads(expected_text), json.loads(text)) == []
    assert text == expected_text  # byte for byte, including the order of keys and the number formats
