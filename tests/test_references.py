"""What to cite: every target's references, BibTeX that parses, CITATION.cff, --cite and --help."""

import re
import subprocess
import sys

import pytest
import yaml

from kovrod import InputError, cite
from kovrod.targets import DESCRIPTIONS, TARGETS
from kovrod.report.references import METHODS, REFERENCES, bibtex


def entries(text):
    """BibTeX entries parsed by hand: (type, key, {field: value}); fails on unbalanced braces."""
    found = []
    for match in re.finditer(r"@(\w+)\{([^,\s]+),", text):
        depth, end = 1, match.end()
        while depth:
            assert end < len(text), f"unbalanced braces in {match.group(2)}"
            depth += {"{": 1, "}": -1}.get(text[end], 0) if text[end - 1] != "\\" else 0
            end += 1
        body = text[match.end():end - 1]
        fields = dict(re.findall(r"^\s*(\w+) = \{(.*)\},?$", body, re.M))
        assert len(fields) == body.count(" = {"), body
        for value in fields.values():
            assert value.count("{") - value.count("\\{") == value.count("}") - value.count("\\}"), value
        found.append((match.group(1), match.group(2), fields))
    return found


def test_every_target_cites_the_paper_first_and_the_software_that_decides():
    assert set(METHODS) == set(TARGETS)
    for target in TARGETS:
        keys = [r.key for r in cite(target)]
        assert keys[0] == "goriely2000kovalevskaya"
        assert {"meurer2017sympy", "flint", "mpmath"} <= set(keys) and len(keys) == len(set(keys))


def test_the_methods_bring_their_references():
    morales = {r.key for r in cite("nonintegrability")}
    assert {"moralesruiz1999differential", "kimura1969riemann", "kovacic1986algorithm",
            "maciejewski2005heavytop"} <= morales
    assert "ablowitz1980connection" in {r.key for r in cite("painleve")}
    assert "biscani2021heyoka" in {r.key for r in cite("chaos")}
    assert "biscani2021heyoka" not in {r.key for r in cite("static", "audit")}
    with pytest.raises(InputError, match="unknown target 'nope'"):
        cite("nope")


def test_bibtex_parses_with_unique_keys_and_the_fields_a_citation_needs():
    text = bibtex(TARGETS)
    parsed = entries(text)
    keys = [key for _, key, _ in parsed]
    assert len(keys) == len(set(keys)) == len(REFERENCES)
    for kind, key, fields in parsed:
        assert {"author", "title"} <= set(fields), key
        assert kind == "misc" or ("year" in fields and ("journal" in fields or "publisher" in fields)), key
    with pytest.raises(AssertionError):
        entries("@article{x,\n  title = {a {b}\n")  # positive control: an unbalanced entry is caught


def test_citation_cff_prefers_the_paper(repo_root):
    cff = yaml.safe_load((repo_root / "CITATION.cff").read_text())
    assert cff["cff-version"] == "1.2.0" and cff["type"] == "software" and cff["title"].startswith("kovrod")
    paper = dict(REFERENCES["goriely2000kovalevskaya"].fields)
    preferred = cff["preferred-citation"]
    assert preferred["title"] == paper["title"].replace("{", "").replace("}", "")
    assert [a["family-names"] for a in preferred["authors"]] == ["Goriely", "Nizette"]
    assert str(preferred["year"]) == paper["year"] and preferred["journal"] == paper["journal"]


def derive(*args):
    return subprocess.run([sys.executable, "-m", "kovrod.derive", *args], capture_output=True, text=True, timeout=300)


def test_cite_on_the_command_line_prints_bibtex_without_running():
    result = derive("nonintegrability", "painleve", "--cite")
    assert result.returncode == 0 and result.stderr == ""
    assert result.stdout == bibtex(["nonintegrability", "painleve"])
    assert derive("nope", "--cite").returncode == 2


def test_help_describes_every_target_in_one_line():
    assert set(DESCRIPTIONS) == set(TARGETS)
    text = derive("--help").stdout
    listing = text.split("targets (with none given", 1)[1]  # the epilog (an option's help may start with a name)
    for name, description in DESCRIPTIONS.items():
        line = next(line for line in listing.splitlines() if line.split()[:1] == [name])
        assert description in line
    assert "--cite" in text and "--budget" in text and "--version" in text


def test_cite_checks_the_options_as_a_run_does():
    """--cite once printed the BibTeX for any --a; the values of the options are still checked."""
    result = derive("static", "--cite", "--a", "not a number")
    assert result.returncode == 2 and result.stdout == "" and "--a" in result.stderr
