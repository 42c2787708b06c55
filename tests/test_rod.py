"""kovrod.rod: the Rod object, its questions, orbits and shapes."""

import dataclasses

import numpy as np
import pytest
import sympy as sp

from kovrod.models.kirchhoff import static_system
from kovrod.core.errors import InputError
from kovrod.models.poisson import hamiltonian
from kovrod.rod import Rod
from kovrod.core.symbols import a, b, g3, k1, k2, k3


def test_validated_once_exact_immutable_hashable():
    rod = Rod("0.5", 1)
    assert (rod.a, rod.b) == (sp.Rational(1, 2), 1)
    assert rod == Rod(sp.Rational(1, 2), "1") and hash(rod) == hash(Rod("1/2", 1))
    assert Rod(None, "2/3").a == a and Rod().b == b
    with pytest.raises(dataclasses.FrozenInstanceError):
        rod.a = 2
    with pytest.raises(InputError, match="a must be positive"):
        Rod(0, 1)
    with pytest.raises(InputError, match="exact number"):
        Rod("1/2 + x", 1)
    with pytest.raises(TypeError, match="floats are not exact"):
        Rod(0.5, 1)
    with pytest.raises(InputError, match="exact number or omitted"):
        Rod(2 * a, 1)
    assert Rod(1, 1, origin="here") == Rod(1, 1)  # the origin is a note, not part of the rod


def test_system_hamiltonian_casimirs_are_the_derived_ones():
    rod = Rod("1/3", "2/7")
    assert rod.system is static_system(sp.Rational(1, 3), sp.Rational(2, 7))
    assert sp.expand(rod.hamiltonian - hamiltonian("1/3", "2/7")) == 0
    assert all(rod.system.lie(f) == 0 for f in rod.casimirs.values())


def test_folded_is_the_swap_image_and_idempotent():
    assert Rod(4, 1).folded() == Rod("1/4", "1/4")
    assert Rod("1/2", 1).folded() == Rod("1/2", 1)
    # The swap k1 <-> k2, g1 <-> g2 (with k3, g3 reversed) maps one system onto the other up to the rescaling
    # of s by a; the energy of the folded rod is H / a along the swap: compared on the quadratic part.
    original, folded = Rod(4, 1), Rod(4, 1).folded()
    swap = {k1: k2, k2: k1, k3: -k3}
    quadratic = (original.hamiltonian - g3).xreplace(swap)
    assert sp.expand(quadratic / 4 - (folded.hamiltonian - g3)) == 0
    with pytest.raises(InputError, match="numeric a"):
        Rod().folded()


def test_folding_a_symbolic_b_never_renames_it():
    """Rod(3) (b free): the folded ratios are (1/3, b/3) in the original b -- not a Rod whose b is that b/3
    under the old name.  The expressions are the swap image: H(3, b) swapped, over 3, is H(1/3, b/3)."""
    from kovrod.core.params import fold

    with pytest.raises(InputError, match=r"folds to a = 1/3, b = b/3 .*kovrod\.core\.params\.fold\(3, None\)"):
        Rod(3).folded()
    folded_a, folded_b = fold(3, None)
    assert (folded_a, folded_b) == (sp.Rational(1, 3), b / 3)
    swap = {k1: k2, k2: k1, k3: -k3}
    quadratic = (Rod(3).hamiltonian - g3).xreplace(swap)
    assert sp.expand(quadratic / 3 - (hamiltonian(folded_a, folded_b) - g3)) == 0
    assert Rod("1/3").folded() == Rod("1/3")  # already in the domain: nothing to rename


def test_integrals_known_and_found_each_with_its_proof():
    found = Rod("1/2", 1).integrals()
    assert [f.name for f in found] == ["H", "|g|^2", "m.g", "F1"]
    assert all(f.proof.status == "proved" for f in found)
    assert found[-1].weight == 4 and found[-1].level is None
    # Lagrange along the whole line a = 1 (b symbolic): k3, proved for every b.
    line = Rod(1, None).search(2)
    assert [str(f.expression) for f in line] == ["k3"] and line[0].proof.status == "proved"
    assert Rod("3/10", "3/5").search(4) == []


def test_search_finds_the_goryachev_chaplygin_integral_on_the_level_only():
    found = Rod("1/4", 1).search(3)
    assert [(f.name, f.level, f.weight) for f in found] == [("L1", "m.g = 0", 3)]
    assert found[0].proof.status == "proved"
    # Not conserved on the whole space: the Lie derivative is a non-zero multiple of m.g.
    assert Rod("1/4", 1).system.lie(found[0].expression) != 0


def test_exponents_and_reports():
    balances = Rod("1/2", 1).exponents()
    assert all(bal.integer for bal in balances)
    assert Rod("1/2", 1).twistless().target == "twistless"
    wave = Rod("1/2", 1).wave("1/3")
    assert wave.target == "waves" and wave.parameters["c"] == sp.Rational(1, 3)


def test_from_section_exact_for_the_ellipse():
    """a = (A/B)^2, b = 2 A^2 / ((A^2 + B^2)(1 + sigma)); A/B = 1/2, sigma = 1/4: (1/4, (1/2)/(25/16)) = (1/4, 8/25)."""
    rod = Rod.from_section(("ellipse", "1/2"), "1/4")
    assert rod == Rod("1/4", "8/25") and "exact" in rod.origin
    # The circle: a = 1, b = 1/(1 + sigma).
    assert Rod.from_section(("ellipse", 1), "1/3") == Rod(1, "3/4")
    # "0.3" is exactly 3/10, so the exact path stays exact: b = 2a/((1 + sigma)(1 + a)) = (1/2)/((13/10)(5/4)).
    rod = Rod.from_section(("ellipse", "1/2"), "0.3")
    assert rod == Rod("1/4", "4/13") and rod.origin.endswith(": exact")


@pytest.mark.parametrize("section, poisson_ratio", [(("ellipse", "1/2"), 0.3), (("ellipse", 0.5), "3/10"),
                                                    (("rectangle", "1/2"), 0.3)])
def test_from_section_refuses_floats_as_rod_does(section, poisson_ratio):
    """A float is not the number meant (0.3 is 0.299999999999999988898...): refused with the sentence Rod uses,
    instead of an exact ellipse turned into a 16-digit decimal labelled "error <= 0"."""
    with pytest.raises(InputError, match=r"floats are not exact \(0\.[35]\); pass an int, a Fraction"):
        Rod.from_section(section, poisson_ratio)


def test_from_section_numeric_within_the_stated_error():
    from kovrod.models.sections import rectangle

    rod = Rod.from_section(("rectangle", "1/3"), "3/10")
    exact_b = rectangle(1 / 3, 0.3)
    assert rod.a == sp.Rational(1, 9)
    assert abs(rod.b - sp.Rational(exact_b.b)) <= sp.Rational(exact_b.b_error) and "error" in rod.origin
    assert "error <= 0.0e+00" not in rod.origin and exact_b.b_error > 0
    with pytest.raises(InputError, match="unknown cross-section"):
        Rod.from_section(("hexagon", 1), 0)
    with pytest.raises(InputError, match="Poisson ratio"):
        Rod.from_section(("ellipse", 1), "3/5")


def test_latex_display_names_the_catalogue_case():
    text = Rod("1/4", 1)._repr_latex_()
    assert "Goryachev-Chaplygin" in text and r"\begin{aligned}" in text
    assert "no case of the catalogue" in Rod("3/10", "3/5")._repr_latex_()
    assert "Kovalevskaya" in Rod(2, 2)._repr_latex_()  # folded onto (1/2, 1)


def test_chaos_on_the_lagrange_line_is_regular():
    indicators = Rod(1, "7/10").chaos(2, s_end=50.0, samples=101)
    assert indicators.regular.all()


# ---------------------------------------------------------------- orbits and shapes

X0 = [1, "1/2", "1/5", "3/10", "1/10", "9/10"]


def test_orbit_conserves_the_integrals_and_refuses_symbolic_rods():
    orbit = Rod("1/2", 1).orbit(X0, 5.0)
    assert max(orbit.solution.drift.values()) < 1e-11
    with pytest.raises(InputError, match="needs numbers"):
        Rod().orbit(X0, 1.0)


def test_shape_hangs_along_the_force_which_is_constant_in_space():
    orbit = Rod("1/2", 1).orbit(X0, 5.0)
    shape = orbit.shape(0.05)
    force_end = np.asarray(orbit.solution.final, dtype=float)[3:]
    for frame, force in ((shape.frames[0], np.array([0.3, 0.1, 0.9])), (shape.frames[-1], force_end)):
        in_space = frame.T @ force  # rows of the frame are the directors in space
        assert np.allclose(in_space / np.linalg.norm(in_space), [0, 0, 1], atol=1e-6)  # O(h^4), h = 0.05
    assert shape.orthonormality_error < 1e-13
    assert np.allclose(shape.centreline[0], 0)


def test_dense_output_shape_converges_at_the_magnus_order():
    """Halving the spacing divides the error by 2^4 = 16 (fourth order), against a fine reference."""
    orbit = Rod("1/2", 1).orbit(X0, 4.0)
    reference = orbit.shape(4.0 / 256).centreline[-1]
    errors = [np.linalg.norm(orbit.shape(4.0 / n).centreline[-1] - reference) for n in (8, 16, 32)]
    ratios = [errors[0] / errors[1], errors[1] / errors[2]]
    assert all(12 < r < 20 for r in ratios), (errors, ratios)


def test_linear_interpolation_would_lose_the_order():
    """Control: the same Magnus steps fed a linear interpolation of the samples converge at order 2 only."""
    from kovrod.analysis.shape import reconstruct

    orbit = Rod("1/2", 1).orbit(X0, 4.0, samples=9)
    s, x = orbit.solution.s, np.asarray(orbit.solution.x)

    def linear(arc):
        return np.stack([np.interp(arc, s, x[:, i]) for i in range(3)], axis=1)

    reference = orbit.shape(4.0 / 256).centreline[-1]
    errors = [np.linalg.norm(reconstruct(linear, np.linspace(0, 4.0, n + 1)).centreline[-1] - reference)
              for n in (8, 64)]
    assert errors[1] > 1e-4  # the interpolation error of the samples remains: no convergence to the rod
    assert np.linalg.norm(orbit.shape(4.0 / 8).centreline[-1] - reference) < errors[1]



def test_shape_of_a_30_digit_orbit_keeps_its_digits():
    """(3/10, 7/10) over [0, 60]: the double-precision shape is off by about 2e-5 at s = 60 (the orbit's
    rounding, amplified); the shape of the 30-digit orbit, made in mpmath at 30 digits on the same grid,
    agrees with the 40-digit one to better than 1e-20 (measured 8e-22: the 30-digit orbit's own error)."""
    import mpmath

    rod = Rod("3/10", "7/10")
    shapes = {dps: rod.orbit(X0, 60 if dps else 60.0, dps=dps).shape(0.5) for dps in (None, 30, 40)}
    assert (shapes[30].dps, shapes[40].dps, shapes[None].dps) == (30, 40, None)
    with mpmath.workdps(40):
        def gap(dps):
            ends = zip(list(shapes[dps].centreline[-1]) + list(shapes[dps].frames[-1].ravel()),
                       list(shapes[40].centreline[-1]) + list(shapes[40].frames[-1].ravel()))
            return max(abs(mpmath.mpf(u) - v) for u, v in ends)

        assert gap(30) < 1e-20
        assert gap(None) > 1e-8
    assert shapes[30].orthonormality_error < 1e-28
    with pytest.raises(InputError, match="exact"):  # a 30-digit twist is asked at exact arc lengths
        Rod("3/10", "7/10").orbit(X0, 1, dps=30, samples=2).twist([0.5])


def test_orbit_in_arbitrary_precision_and_symbolic_integrals():
    orbit = Rod("1/2", 1).orbit(X0, "1/2", dps=30, samples=3)
    assert len(orbit.solution.s) == 3 and max(orbit.solution.drift.values()) < 1e-25
    assert orbit.shape(0.25).s[-1] == sp.Rational(1, 2)  # an exact end, read exactly (not by float("1/2"))
    assert [f.name for f in Rod().integrals()] == ["H", "|g|^2", "m.g"]
    assert any("Lagrange-Poisson at the whole line" in text for text in Rod(1, None).known())


def test_misused_doors_say_what_to_pass():
    """Issue 22 item 6: each raised a raw TypeError/ValueError or returned [] silently."""
    rod = Rod("1/2", 1)
    with pytest.raises(InputError, match=r"section must be a pair \(family, shape\)"):
        Rod.from_section("ellipse", "1/4")
    with pytest.raises(InputError, match="s_end must be a number"):
        rod.orbit([1, 0, 0, 0, 0, 1], "abc")
    assert rod.orbit([0, 0, 0, 0, 0, 1], "1").solution.s[-1] == 1.0
    for weight in (0, -1, 10, 1.5, "x", True):
        with pytest.raises(InputError, match="weight must be an integer"):
            rod.search(weight)
    with pytest.raises(InputError, match="from 1 to 9 at a point"):
        rod.integrals(100)
    with pytest.raises(InputError, match="1 to 8 over a line or the plane; got 9"):
        Rod("1/2", None).search(9)
    assert [f.name for f in rod.search("4")] == [f.name for f in rod.search(4)]


@pytest.mark.parametrize("count", ["<text>", 0, 4097, True, 2.0])
def test_chaos_takes_a_bounded_number_of_orbits(count):
    """Rod.chaos("...") raised a TypeError from inside numpy; a million orbits would run for hours."""
    with pytest.raises(InputError, match="count .* must be an integer from 1 to 4096"):
        Rod("1/2", 1).chaos(count)


def test_the_rod_hands_its_model_to_the_analyses():
    """Rod.model is the parsed StaticRod; equal rods hold equal models, so the analyses' caches keyed on it hit."""
    from kovrod.analysis.nonintegrability import nve
    from kovrod.models.static import StaticRod

    rod = Rod("1/3", 1)
    assert rod.model == StaticRod("1/3", 1) and rod.model.stiffness == (rod.a, rod.b)
    assert nve(rod.model, rod.model.planes[0]) is nve(Rod(sp.Rational(1, 3), 1).model, rod.model.planes[0])
    with pytest.raises(InputError, match="exact number or omitted"):
        Rod(2 * a)
