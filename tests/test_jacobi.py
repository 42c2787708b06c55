"""Tests of kovrod.algebra.jacobi: the differential ring of sn, cn, dn against hand identities."""

import sympy as sp

from kovrod.algebra.jacobi import CN, DN, SN, JacobiRing, m, omega


def test_second_derivatives_of_the_jacobi_functions():
    """By hand (u = omega s): sn'' = omega^2 (2m sn^3 - (1 + m) sn), dn'' = omega^2 ((2 - m) dn - 2 dn^3), in
    normal form in the function itself."""
    ring = JacobiRing.over([SN, DN], m)
    sn2 = ring.expr(ring.normal_form(ring.rate(ring.rate(ring.of(SN))), SN))
    dn2 = ring.expr(ring.normal_form(ring.rate(ring.rate(ring.of(DN))), DN))
    assert sp.expand(sn2 - omega**2 * (2 * m * SN**3 - (1 + m) * SN)) == 0
    assert sp.expand(dn2 - omega**2 * ((2 - m) * DN - 2 * DN**3)) == 0


def test_normal_form_is_zero_exactly_on_the_relations():
    """sn^2 + cn^2 - 1 and dn^2 + m sn^2 - 1 reduce to 0; sn^2 + cn^2 (a negative control) does not."""
    ring = JacobiRing.over([SN, CN, DN], m)
    for last in (SN, CN, DN):
        assert ring.expr(ring.normal_form(ring.of(SN**2 + CN**2 - 1), last)) == 0
        assert ring.expr(ring.normal_form(ring.of(DN**2 + m * SN**2 - 1), last)) == 0
        assert ring.expr(ring.normal_form(ring.of(SN**2 + CN**2), last)) == 1
