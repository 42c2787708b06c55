"""The paper audit: rows of the core modules pinned by hand derivations; the audit's own mechanics."""

import json

import pytest
import sympy as sp

from kovrod.paper.audit import Row, audit, compare, describe_difference
from kovrod.paper.claims import CLAIMS

x, y = sp.symbols("x y")


@pytest.fixture(scope="module")
def rows():
    found = {}
    for row in audit():
        found.setdefault(row.number, []).append(row)
    return found


def test_every_claim_has_a_decided_row(rows):
    """Every printed claim is derived somewhere, so no row may be left not-checked."""
    assert set(rows) == set(CLAIMS)
    statuses = [r.status for rs in rows.values() for r in rs]
    assert set(statuses) <= {"agrees", "differs", "equivalent-up-to"}
    assert all(r.difference for rs in rows.values() for r in rs if r.status in {"differs", "equivalent-up-to"})


def test_force_and_moment_balance_rows(rows):
    """Hand projection (see tests/test_kirchhoff.py): g' + k x g = 0 gives (4.1 a-c) exactly as printed.
    The moment balance gives k1' + (b - a) k2 k3 - g2 = 0 (4.1 d as printed), b k3' + (a - 1) k1 k2 = 0
    (4.1 f as printed), and a k2' + (1 - b) k1 k3 + g1 = 0, i.e. g1 = -a k2' + (b - 1) k1 k3: the print's
    (4.1 e) has +a k2'. The print's own (4.3 a), g1 = -a k' on the branch k2 = k, confirms the minus sign."""
    for number in ("4.1a", "4.1b", "4.1c", "4.1d", "4.1f"):
        assert [r.status for r in rows[number] if r.via == "projected balance laws"] == ["agrees"]
    (row,) = [r for r in rows["4.1e"] if r.via == "projected balance laws"]
    assert row.status == "differs"
    assert "sign of the term a*dk2" in row.difference
    assert row.check.status == "refuted"


def test_kovalevskaya_integral_rows(rows):
    """At (1/2, 1): 2H = k1^2 + k2^2/2 + k3^2 + 2 g3 = (3.3 a); |g|^2 = (3.3 b); m.g = k1 g1 + k2 g2/2 + k3 g3
    = (3.3 c). The printed C4 is conserved only at (1/2, 1) (tests/test_integrals.py), which is (3.2)."""
    for number in ("3.3a", "3.3b", "3.3c", "3.3d", "3.2"):
        assert "agrees" in [r.status for r in rows[number]]


def test_describe_difference_finds_sign_factor_and_term():
    assert describe_difference(-x, x) == "sign: printed = -(derived)"
    assert describe_difference(3 * x * y, x * y) == "factor: printed = 3 * (derived)"
    assert describe_difference(x + y, x - y) == "sign of the term y: printed +(y), derived -(y)"
    assert describe_difference(x**2, x) == "printed - derived = x*(x - 1)"
    assert describe_difference((x, y), (x,)) == "printed has 2 components, derived has 1"
    # A factor between expressions whose canonical forms name different symbols is no number: x + y vs y.
    assert describe_difference(x + y, y) == "printed - derived = x"
    assert describe_difference(-2 * x + y / x, x - y / (2 * x)) == "factor: printed = -2 * (derived)"


def test_compare_statuses():
    assert compare("n", x + y, y + x).status == "agrees"
    assert compare("n", x, x, renaming="C2 -> lam + tau^2").status == "equivalent-up-to"
    row = compare("n", x, y)
    assert isinstance(row, Row) and row.status == "differs" and row.check.status == "refuted"
    assert row.difference == "printed - derived = x - y"
    quiet = compare("n", x, y, describe=False)  # the caller words the difference itself
    assert quiet.status == "differs" and quiet.difference == "" and quiet.check.status == "refuted"


def test_audit_target_json(derived):
    status, out, err = derived("audit", "--format", "json")
    assert status == 0, err
    table = json.loads(out)["audit"]["rows"]
    assert {r["number"] for r in table} == set(CLAIMS)
    (e,) = [r for r in table if r["number"] == "4.1e" and r["via"] == "projected balance laws"]
    assert e["status"] == "differs" and e["printed"] == CLAIMS["4.1e"].printed


def test_sources_list_exactly_the_claims_each_module_derives(rows):
    """SOURCES says which claims each module's audit_rows() covers, so that a tag lookup derives only those
    modules: the declared claims must be exactly the ones the rows give, in their order."""
    from kovrod.paper.audit import SOURCES, source_rows

    for name, numbers in SOURCES.items():
        assert tuple(dict.fromkeys(row.number for row in source_rows(name))) == numbers, name
    assert source_rows("kovrod.paper.routes.kirchhoff") is source_rows("kovrod.paper.routes.kirchhoff")  # derived once per process


def test_a_tag_lookup_derives_only_the_modules_that_cover_its_claim(fresh_python):
    """paper_status("4.1e") derives the kirchhoff rows only, and builds only the claims
    those rows read (a fresh interpreter, so no other test has filled the caches)."""
    program = ("from kovrod.paper.audit import paper_status, source_rows; "
               "from kovrod.paper.claims import CLAIMS; "
               "print(paper_status('4.1e'), paper_status('4.1a'), paper_status('9.9'), source_rows.cache_info().currsize, "
               "sorted(CLAIMS._built))")
    assert fresh_python(program).split(" ", 4) == ["differs", "agrees", "not-checked", "1",
                                           "['4.1a', '4.1b', '4.1c', '4.1d', '4.1e', '4.1f']\n"]


def test_claims_are_built_on_first_access():
    from kovrod.paper.claims import Claims

    built = []

    def expr(value):
        built.append(value)
        return sp.Integer(value)

    claims = Claims([("p", "1", "p = 1", lambda: expr(1), "none", "first"),
                     ("q", "2", "q = 2", lambda: expr(2), "none", "second")])
    assert list(claims) == ["p", "q"] and len(claims) == 2 and "q" in claims and "r" not in claims
    assert built == []
    assert claims["q"].expr == 2 and claims["q"] is claims["q"] and built == [2]
    with pytest.raises(KeyError):
        claims["r"]


def test_an_equation_differs_by_printed_minus_derived_right_hand_sides():
    """``g3 = P`` printed against ``g3 = D`` derived: the difference is ``P - D`` (not the residuals' ``D - P``)."""
    y, x = sp.symbols("y x")
    assert describe_difference(sp.Eq(y, x + 1), sp.Eq(y, x)) == "printed - derived = 1"
    # compared as rhs - lhs: x + y printed, x - y derived
    assert describe_difference(sp.Eq(y, x + 2 * y), sp.Eq(y, x)) == "sign of the term y: printed +(y), derived -(y)"
