"""Tests of kovrod.analysis.painleve: balances, Kovalevskaya exponents, integrality, pairing."""

import json
import os
import subprocess
import sys

import pytest
import sympy as sp

from kovrod.analysis.painleve import (C, RHO, leading_order_equations, balances, integer_places, kovalevskaya_matrix,
                                      pairing_checks, special_parameters)
from kovrod.targets.painleve import report
from kovrod.report.model import Query
from kovrod.models.static import StaticRod
from kovrod.core.symbols import a, b

HALF, QUARTER = sp.Rational(1, 2), sp.Rational(1, 4)


def _exponents(a_value, b_value):
    return sorted(sorted(bal.exponents(), key=sp.default_sort_key) for bal in balances(StaticRod(a_value, b_value)))


def test_balance_equations_by_hand():
    """k = c/s, g = c'/s^2: -c3 = (1 - a) c1 c2 / b, so at a = 1 the third equation is c3 = 0; the balance
    (2i, 0, 0, 0, -2i, 2) solves all six: -c1 = c5, 0 = 0, 0 = 0, -2 c4 = 0, -2 c5 = c6 c1 = 2 c1 (so c5 = -c1),
    -2 c6 = -c5 c1 = c1^2 = -4."""
    assert leading_order_equations(StaticRod(1, 1))[2] == C[2]
    values = dict(zip(C, (2 * sp.I, 0, 0, 0, -2 * sp.I, 2)))
    assert all(sp.expand(e.xreplace(values)) == 0 for e in leading_order_equations(StaticRod(sp.Rational(1, 3), sp.Rational(2, 7))))


def test_kovalevskaya_matrix_at_zero():
    """K(0) = Df(0) + diag(w): the only linear terms of the field are g2 in k1' and -g1/a in k2'."""
    expected = sp.diag(1, 1, 1, 2, 2, 2)
    expected[0, 4], expected[1, 3] = 1, -1 / a
    assert kovalevskaya_matrix(StaticRod()).xreplace(dict.fromkeys(C, 0)) == expected


@pytest.mark.slow
def test_generic_balances_and_the_hand_derived_exponents():
    """Generic (a, b): 12 balances in 4 components (2 + 2 + 4 + 4).  For the balance k = (0, 2i, 0)/s,
    g = (2i a, 0, 2a)/s^2 the Kovalevskaya matrix splits into the blocks (k2, g1, g3) and (k1, k3, g2); by
    hand (cofactor expansion):
      det(block 1 - rho) = -(rho - 4)(rho - 2)(rho + 1),
      det(block 2 - rho) = (4(1 - a)/b)((a - b)(2 - rho) + a) + (1 - rho)((1 - rho)(2 - rho) - 2a),
    which vanishes at rho = 3 (4(1 - a) - 4(1 - a) = 0); the remaining quadratic is the factor found."""
    found = balances(StaticRod())
    assert [bal.count for bal in found] == [2, 2, 4, 4]
    block2 = 4 * (1 - a) / b * ((a - b) * (2 - RHO) + a) + (1 - RHO) * ((1 - RHO) * (2 - RHO) - 2 * a)
    quadratic = sp.cancel(-block2 / (RHO - 3))
    factors = [f for bal in found for f, _ in bal.factors if sp.Poly(f, RHO).degree() == 2]
    assert any(sp.cancel(f - quadratic) == 0 for f in factors)
    force_free = [bal for bal in found if bal.force_free]
    assert len(force_free) == 1 and force_free[0].integer is True
    assert set(special_parameters(StaticRod())) >= {a - 1, b - 1}


def test_kovalevskaya_point_exponents_are_integers():
    """(1/2, 1): Kovalevskaya's own result for her top, -1, 0, 1, 2, 3, 4 on the principal (here
    one-parameter) family of balances; the block formula above at (1/2, 1) gives (1 - rho) rho (rho - 3)."""
    found = balances(StaticRod(HALF, 1))
    family = [bal for bal in found if bal.dimension == 1]
    assert len(family) == 1
    assert sorted(family[0].exponents()) == [-1, 0, 1, 2, 3, 4]
    assert all(bal.integer for bal in found)


def test_goryachev_chaplygin_point_has_half_integer_exponents():
    """(1/4, 1): the block formula gives -(rho - 3)(rho + 1/2)(rho - 3/2) (expanded by hand: both sides are
    -(rho^3 - 4 rho^2 + 9 rho/4 + 9/4)), so the exponents -1/2, 3/2 are not integers: the test fails, as it
    must for a case that is integrable only on a level set."""
    exponents = [e for row in _exponents(QUARTER, 1) for e in row]
    assert HALF * -1 in exponents and sp.Rational(3, 2) in exponents
    assert any(bal.integer is False for bal in balances(StaticRod(QUARTER, 1)))


def test_lagrange_line_passes_and_generic_point_fails():
    """a = 1 (b symbolic): every balance has integer exponents; negative control (1/3, 2/7): not all."""
    assert all(bal.integer for bal in balances(StaticRod(1)))
    assert any(bal.integer is False for bal in balances(StaticRod(sp.Rational(1, 3), sp.Rational(2, 7))))


@pytest.mark.parametrize("point_", [(HALF, 1), (sp.Rational(1, 3), sp.Rational(2, 7)), (QUARTER, 1)])
def test_pairing_holds_at_every_balance_with_force(point_):
    """rho + rho' = weight(H) - 1 = 1 on symplectic leaves, plus the Casimir weights 3 and 4."""
    checks = pairing_checks(StaticRod(*point_))
    assert checks and all(c.status == "proved" for c in checks)


@pytest.mark.slow
def test_exponent_conditions_are_expressions_in_n():
    """Three generic conditions, polynomials in n.  One derived by hand from the block determinant of
    test_generic_balances_and_the_hand_derived_exponents (balance k = (0, 2i, 0)/s), with r = rho:
      b det(block 2 - r) = 4(1 - a)((a - b)(2 - r) + a) + b (1 - r)((1 - r)(2 - r) - 2a);
      (a - b)(2 - r) + a = 3a - 2b - (a - b) r;  (1 - r)(r^2 - 3r + 2 - 2a) = -r^3 + 4r^2 + (2a - 5) r + 2 - 2a;
      so P(r) = -b r^3 + 4b r^2 + [(2a - 5) b - 4(1 - a)(a - b)] r + (2 - 2a) b + 4(1 - a)(3a - 2b)
             = -b r^3 + 4b r^2 + (4a^2 - 2ab - 4a - b) r + (-12a^2 + 6ab + 12a - 6b).
      Dividing by (r - 3): P = (r - 3)(-b r^2 + q1 r + q0) with q1 + 3b = 4b (q1 = b) and -3 q0 = -12a^2 + 6ab
      + 12a - 6b (q0 = 4a^2 - 2ab - 4a + 2b); the r-coefficient checks: q0 - 3 q1 = 4a^2 - 2ab - 4a - b.
    So at r = n the condition is, up to a non-zero constant, b n^2 - b n - 4a^2 + 2ab + 4a - 2b; at (1/2, 1)
    it is n^2 - n (roots n = 0, 1: integer exponents).
    For all three conditions, properties that could fail: each has an integer root n at the Kovalevskaya
    point (1/2, 1), none at the generic point (1/3, 2/7), and n = 3 solves none at (1/2, 1)."""
    from kovrod.analysis.painleve import N

    conditions = [c for bal in balances(StaticRod()) for c in bal.conditions()]
    assert len(conditions) == 3 and all(c.has(N) for c in conditions)
    by_hand = b * N**2 - b * N - 4 * a**2 + 2 * a * b + 4 * a - 2 * b
    ratios = [sp.cancel(c / by_hand) for c in conditions]
    assert sum(1 for r in ratios if r.is_Rational and r != 0) == 1

    def integer_roots(condition, point):
        values = condition.xreplace({a: point[0], b: point[1]})
        return [r for r in sp.roots(sp.Poly(values, N), multiple=True) if r.is_integer]

    assert all(integer_roots(c, (HALF, 1)) for c in conditions)
    assert not any(integer_roots(c, (sp.Rational(1, 3), sp.Rational(2, 7))) for c in conditions)
    assert all(sp.expand(c.xreplace({a: HALF, b: 1, N: 3})) != 0 for c in conditions)


@pytest.mark.slow
def test_integer_places_and_the_paper_list():
    """Over the plane (|n| <= 4): the line a = 1 and the points (1/2, 1), (2, 2) (its swap image) pass;
    of the paper's list only Kovalevskaya and Lagrange pass, Goryachev-Chaplygin and the curves fail."""
    lines, points, _ = integer_places()
    assert lines == ((a - 1,),)
    assert points == ((HALF, 1), (2, 2))
    data = report(Query()).data
    verdicts = {row["case"]: row["passes"] for row in data["paper"]}
    assert verdicts["Kovalevskaya"] is True and verdicts["Lagrange-Poisson"] is True
    assert verdicts["Goryachev-Chaplygin"] is False and verdicts["Goryachev II"] is False


def test_cli_painleve_json_at_the_kovalevskaya_point(derived):
    status, out, err = derived("painleve", "--a", "1/2", "--b", "1", "--format", "json")
    assert status == 0, err
    data = json.loads(out)["painleve"]
    assert data["all_integer"] is True
    assert "differ from those at generic points" in data["warning"]
    assert all(c["status"] == "proved" for c in data["checks"])


@pytest.mark.parametrize("point_", [(sp.Rational(1, 3), sp.Rational(2, 7)), (HALF, 1), (2, 2), (1, b)])
def test_elimination_then_lift_is_sympys_six_variable_basis(point_):
    """Solving c6, c5, c4, c3 and lifting the basis in (c2, c1) gives the reduced lex basis that sympy computes
    from the six balance equations directly (one oracle: sympy's Buchberger in all six coordinates)."""
    from sympy.polys.groebnertools import groebner

    from kovrod.analysis.painleve import _lift, _reduction
    from kovrod.core.params import stiffness

    av, bv = stiffness(*point_) if point_[1] != b else (sp.Integer(1), b)
    reduction = _reduction(StaticRod(av, bv))
    assert reduction.solved == (5, 4, 3, 2)
    ours = [g.as_expr() for g in _lift(reduction, groebner(reduction.rest, reduction.ring))]
    domain = sp.QQ.frac_field(b) if bv == b else sp.QQ
    theirs = sp.groebner(leading_order_equations(StaticRod(av, bv)), *reversed(C), order="lex", domain=domain).exprs
    assert ours == list(theirs)


def test_characteristic_polynomial_is_sympys_determinant():
    """det(rho - K(c)) on flint, with c6, c5, c4, c3 substituted, against sympy's charpoly of kovalevskaya_matrix
    at symbolic (a, b) with the same substitution."""
    from kovrod.analysis.painleve import _reduction
    from kovrod.core.poly import to_sympy

    reduction = _reduction(StaticRod())
    symbols = reduction.field.variables + reduction.field.parameters
    ours = to_sympy(reduction.charpoly[0], symbols) / to_sympy(reduction.charpoly[1], symbols)
    values = {C[i]: reduction.images[i].as_expr() for i in reduction.solved}
    theirs = kovalevskaya_matrix(StaticRod()).xreplace(values).charpoly(RHO).as_expr()
    assert sp.cancel(ours - theirs) == 0


@pytest.mark.slow
@pytest.mark.parametrize("ground_types", ["flint", "python"])
@pytest.mark.parametrize(("reference", "args"), [("reference_painleve.json", []),
                                                 ("reference_painleve_half.json", ["--a", "1/2", "--b", "1"])])
def test_output_equals_the_groebner_engine(reference, args, ground_types):
    """The JSON of ``painleve`` (the plane, and the Kovalevskaya point) against the files written by the previous
    engine (six-variable lex Gröbner bases over Q(a, b), Q(t) or Q and sympy's factor_list; main at 99fbbc1),
    under both of sympy's ground types: every balance, exponent, special curve, integer place and check.
    One deliberate change since: the irrational candidates name the pair of conditions they come from
    ("conditions 1 and 2 with n = (1, 3): ..."); the plane's file was rewritten for that field only; both files then gained ``summary.test_finding`` (0)."""
    from pathlib import Path

    expected = (Path(__file__).parent / "data" / reference).read_text()
    env = dict(os.environ, SYMPY_GROUND_TYPES=ground_types)
    result = subprocess.run([sys.executable, "-m", "kovrod.derive", "painleve", *args, "--format", "json"],
                            capture_output=True, text=True, timeout=600, env=env)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout) == json.loads(expected)
    assert result.stdout == expected  # byte for byte
