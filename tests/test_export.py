"""Text and JSON renderings of reports."""

import json

import pytest
import sympy as sp

from kovrod.core.checks import identity_check
from kovrod.report.export import jsonable, to_json
from kovrod.report.model import to_text
from kovrod.report.formats import render
from kovrod.report.model import Equation, Report, Step, Table
from kovrod.targets import tagged

x = sp.Symbol("x")


def sample():
    checks = [identity_check("equivalent", ["demo"], "x - x = 0", [x - x]),
              identity_check("equivalent", ["demo"], "x = 0", [x])]
    step = Step("A step", "Some text.", [Equation("y", x**2, "9.9"), Equation("z", sp.Eq(x, 1)), Equation("u", x, "4.1a"),
                              Equation("v", x, "4.1e")], checks,
                Table(("col", "last"), (("a", "long text"),)))
    return tagged(Report("demo", {"a": sp.Rational(1, 2)}, [step], {"value": x + 1, "nested": {"list": (x, 2)}}))


def test_renderers_read_tags_not_the_paper():
    """A report the paper layer has not tagged shows its numbers primed, as not audited: the renderers
    never consult the audit themselves."""
    untagged = Report("demo", {}, [Step("A step", equations=[Equation("u", x, "4.1a")])])
    assert "u = x   [(4.1a′): not audited in this report]" in to_text([untagged])
    assert "u = x   [paper (4.1a)]" in to_text([tagged(untagged)])


def test_jsonable_converts_sympy_and_refuses_unknown_objects():
    assert jsonable({"e": x**2, "t": (1, sp.Rational(1, 3))}) == {"e": "x**2", "t": [1, "1/3"]}
    assert jsonable(sp.Eq(x, 2)) == {"lhs": "x", "rhs": "2"}
    with pytest.raises(TypeError, match="cannot put a object into JSON"):
        jsonable(object())


def test_json_document_layout():
    document = json.loads(to_json([sample()]))
    assert list(document) == ["kovrod", "demo", "summary"]
    assert document["demo"]["parameters"] == {"a": "1/2"}
    assert document["demo"]["value"] == "x + 1"
    assert [c["status"] for c in document["demo"]["checks"]] == ["proved", "refuted"]
    assert [c["id"] for c in document["demo"]["checks"]] == ["demo:1", "demo:2"]
    assert document["summary"]["checks"] == 2
    assert (document["summary"]["proved"], document["summary"]["refuted"], document["summary"]["undecided"]) == (1, 1, 0)


def test_text_reads_as_a_derivation_with_summary():
    text = to_text([sample()])
    assert "== demo (a = 1/2) ==" in text
    assert "y = x**2   [(9.9′): the paper has no audited equation (9.9)]" in text
    assert "u = x   [paper (4.1a)]" in text  # the audit says (4.1a) agrees
    assert "v = x   [(4.1e′): the paper prints (4.1e) as g1 = a*dk2 + k1*k3*(b - 1)]" in text  # (4.1e) differs
    assert "z: x = 1" in text
    assert "[refuted] equivalent (demo): x = 0" in text
    assert text.splitlines()[-1] == ("2 checks: 1 proved, 0 paper claims that differ, "
                                     "0 negative controls refuted as designed, 0 undecided, 1 claim refuted")


def test_render_dispatch_and_unknown_format():
    assert json.loads(render([sample()], "json"))["demo"]["value"] == "x + 1"
    assert render([sample()], "latex").startswith(r"\documentclass")
    with pytest.raises(ValueError, match="unknown format 'pdf'"):
        render([sample()], "pdf")


# ---------------------------------------------------------------- every target's JSON against the shipped schema

import re

import jsonschema

from kovrod.targets import TARGETS
from kovrod.report.export import schema

DEFAULT = [name for name, (_, default) in TARGETS.items() if default]
EXPLICIT = [name for name, (_, default) in TARGETS.items() if not default]
# Explicit targets whose numerics need a point (stability: a wave, b from its branch).
AT_A_POINT = {"chaos": ["--a", "1/2", "--b", "1"], "numeric": ["--a", "1/2", "--b", "1"],
              "stability": ["--a", "1/2", "--c", "1/2"]}
# Strings that are measured decimals (the number rule says: JSON numbers).  Equation numbers such as "2.10" are
# names, under the key "number".
DECIMAL = re.compile(r"-?\d+\.\d+(e[-+]?\d+)?|-?\d+e[-+]?\d+")


def derive_json(derived, *targets):
    status, out, err = derived(*targets, "--format", "json")
    assert status in (0, 1), err
    return json.loads(out)


@pytest.fixture(scope="module")
def default_run(derived):
    return derive_json(derived)


def _validate(document):
    jsonschema.Draft202012Validator.check_schema(schema())
    jsonschema.validate(document, schema(), cls=jsonschema.Draft202012Validator)
    targets = {k: v for k, v in document.items() if k not in ("kovrod", "summary")}
    ids = {check["id"] for target in targets.values() for check in target["checks"]}

    def walk(value, key=""):
        if isinstance(value, dict) and set(value) == {"value", "dps"}:  # a decimal: its digits as a string, by design
            return
        if isinstance(value, dict):
            for k, v in value.items():
                yield from walk(v, k)
        elif isinstance(value, list):
            for v in value:
                yield from walk(v, key)
        else:
            yield key, value

    for key, value in walk(targets):
        if isinstance(value, str) and key not in ("number", "label", "claim", "detail", "id", "subjects"):  # names
            assert not DECIMAL.fullmatch(value), (key, value)
        if isinstance(value, str) and re.fullmatch(r"[a-z]+:[1-9]\d*", value):
            assert value in ids, f"{key} refers to a check that is not listed: {value}"
    checks = [c for target in targets.values() for c in target["checks"]]
    assert len(ids) == len(checks), "check ids are not unique"
    summary = document["summary"]
    assert summary["checks"] == len(checks)
    for status in ("proved", "refuted", "undecided"):
        assert summary[status] == sum(c["status"] == status for c in checks)
    assert summary["negative_control_refuted_as_designed"] == sum(
        c["status"] == "refuted" and c["role"] == "negative control" for c in checks)


def test_default_targets_validate_and_each_check_is_stored_once(default_run):
    assert set(DEFAULT) <= set(default_run)
    _validate(default_run)
    # The audit's rows refer to their checks by id instead of repeating them.
    rows = default_run["audit"]["rows"]
    assert any(isinstance(row.get("check"), str) for row in rows)
    assert all(not isinstance(row.get("check"), dict) for row in rows)


def test_the_schema_rejects_what_the_rules_exclude(default_run):
    """Positive controls of the validation: a check repeated in the data, a measured number as a string."""
    import copy

    broken = copy.deepcopy(default_run)
    broken["audit"]["rows"][0]["check"] = dict(broken["audit"]["checks"][0])
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(broken, schema(), cls=jsonschema.Draft202012Validator)
    broken = copy.deepcopy(default_run)
    broken["static"]["checks"][0]["numeric"]["max_abs"] = "1e-61"
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(broken, schema(), cls=jsonschema.Draft202012Validator)
    for decimal in ({"value": "1/3", "dps": 30}, {"value": "0.5", "dps": "30"}, {"value": "0.5", "dps": 30, "x": 1}):
        broken = copy.deepcopy(default_run)
        broken["static"]["extra"] = decimal  # a decimal that is not one: not a fraction, digits as a count, no extras
        with pytest.raises(jsonschema.ValidationError):
            jsonschema.validate(broken, schema(), cls=jsonschema.Draft202012Validator)
    broken["static"]["extra"] = {"value": "-0.333333333333333333333333333333", "dps": 30}
    jsonschema.validate(broken, schema(), cls=jsonschema.Draft202012Validator)


@pytest.mark.slow
@pytest.mark.parametrize("target", EXPLICIT)
def test_explicit_targets_validate(target, derived):
    _validate(derive_json(derived, target, *AT_A_POINT.get(target, [])))


# ---------------------------------------------------------------- the text a reader gets

REPR = re.compile(r"\bNone\b|\bTrue\b|\bFalse\b|Matrix\(|Eq\(|\{'|\[\[|object at 0x|\(a = a, b = b\)")
WORKING_NOTES = re.compile(r"not read|search tool|the notes|\(notes\)")


def derive_text(derived, *args):
    status, out, err = derived(*args)
    assert status in (0, 1), err
    return out


def _readable(text):
    assert not REPR.search(text), REPR.search(text).group()
    assert not WORKING_NOTES.search(text), WORKING_NOTES.search(text).group()


def test_default_text_has_no_reprs_no_working_notes_and_a_summary_by_role(derived):
    text = derive_text(derived)
    _readable(text)
    assert "== static: the static Kirchhoff rod (a, b symbolic) ==" in text
    last = text.strip().splitlines()[-1]
    assert re.fullmatch(r"\d+ checks: \d+ proved, [1-9]\d* paper claims that differ, "
                        r"[1-9]\d* negative controls refuted as designed, 0 undecided", last), last
    assert "[refuted] [negative control]" in text and "[refuted] [paper comparison]" in text
    assert "[paper (4.1e)]" not in text and "[(4.1e′): the paper prints (4.1e) as" in text


def test_the_readability_checks_catch_reprs():
    """Positive controls of the patterns (what the issue found in the output)."""
    for bad in ("agrees: None", "K(c) = Matrix([[1, 0]])", "(Eq(c6 - 2, 0),)", "bounds {'double': 1e-09}",
                "== static (a = a, b = b) ==", "(cited, not read)"):
        with pytest.raises(AssertionError):
            _readable(bad)


def test_witnesses_lie_in_the_physical_domain(derived):
    """(4.2) is refuted at a point of the unit circle; the (5-loc) comparison at a wave speed with c^2 < 1."""
    document = derive_json(derived, "audit", "waves")
    checks = {c["claim"]: c for c in document["audit"]["checks"] + document["waves"]["checks"]}
    twist = checks["printed (4.2) = derived"]["witness"]
    assert sp.Rational(twist["sine"]) ** 2 + sp.Rational(twist["cosine"]) ** 2 == 1
    for claim, check in checks.items():
        if check["status"] == "refuted" and "c" in check.get("witness", {}):
            assert sp.Rational(check["witness"]["c"]) ** 2 < 1, claim


@pytest.mark.slow
@pytest.mark.parametrize("target", EXPLICIT)
def test_explicit_targets_read_without_reprs(target, derived):
    # nonintegrability at a point: its symbolic run (the exceptional set, ~30 s) is validated as JSON above.
    point = {**AT_A_POINT, "nonintegrability": ["--a", "1/3", "--b", "1"]}
    _readable(derive_text(derived, target, *point.get(target, [])))


def test_a_report_prints_as_the_command_does():
    """``print(report)`` is the command's text for that target (not the dataclass repr)."""
    from kovrod.report.model import to_text
    from kovrod.targets.static import report
    from kovrod.report.model import Query

    result = report(Query(a=sp.Rational(1, 2), b=sp.Integer(1)))
    assert str(result) == to_text([result]) and str(result).startswith("== static")
    assert str(result).splitlines()[-1].endswith("0 undecided")
