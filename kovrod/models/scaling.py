"""Section 2.3: the scales (2.6), the replacements (2.7), and what they make of the constitutive law (2.4).

The paper states in prose what ``a`` and ``b`` are, which director carries
which stiffness and what a circular section becomes after scaling.  These
statements are claims like the numbered equations (kept in :mod:`kovrod.paper.claims`);
here they are derived from the equations the paper prints:

* dimensions are exponent vectors in mass M, length L and time T (positive
  symbols, so powers and roots combine exactly);
* the scaled constitutive law is (2.4) with (2.7) substituted: with
  ``k -> sqrt(A/I1) k`` and ``m -> E sqrt(A I1) m`` it reads
  ``m = k1 d1 + (I2/I1) k2 d2 + (mu J/(E I1)) k3 d3``, so (2.8c) has
  ``a = I2/I1`` and ``b = mu J/(E I1)``;
* the inertia term of (2.3b), ``rho (I2 d1 x d1_tt + I1 d2 x d2_tt)``, under
  (2.7) becomes ``(I2/I1) d1 x d1_tt + d2 x d2_tt``: the same ``a``, as (2.8b) prints it.

>>> scaled_law()
(1, I2/I1, J*mu/(E*I1))
>>> circle_scaled_radius()
2
"""

from __future__ import annotations

import sympy as sp

from kovrod.core.parse import expression
from kovrod.core.system import canonical_form

# Dimensions: mass, length, time.
M, L, T = sp.symbols("M L T", positive=True)
# The section's quantities of (2.3)-(2.7): moments of inertia, area, torsion constant, density, moduli.
I1, I2, J, area, rho, E, mu, R, sigma = sp.symbols("I1 I2 J A rho E mu R sigma", positive=True)
DIMENSIONS = {I1: L**4, I2: L**4, J: L**4, area: L**2, rho: M / L**3, E: M / (L * T**2), mu: M / (L * T**2)}
FORCE, MOMENT = M * L / T**2, M * L**2 / T**2

# The scales (2.6) and the factors of the replacements (2.7), as printed.
SCALES = {"[L]": sp.sqrt(I1 / area), "[T]": sp.sqrt(rho * I1 / (E * area)), "[m]": rho * sp.sqrt(area * I1)}
FACTORS = {"d/ds": sp.sqrt(area / I1), "k": sp.sqrt(area / I1), "d2/dt2": E * area / (rho * I1),
           "g": E * area, "m": E * sp.sqrt(area * I1)}


def dimension(expr: sp.Expr) -> sp.Expr:
    """The dimension of ``expr`` as a monomial in M, L, T.

    >>> dimension(SCALES["[T]"])
    T
    """
    return sp.powsimp(expression(expr).xreplace(DIMENSIONS), force=True)


def scaled_law() -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """The coefficients of k1 d1, k2 d2, k3 d3 in the scaled (2.4): ``(1, a, b)`` of (2.8c)."""
    stiffnesses = (E * I1, E * I2, mu * J)  # (2.4)
    return tuple(canonical_form(s * FACTORS["k"] / FACTORS["m"]) for s in stiffnesses)


def scaled_inertia() -> tuple[sp.Expr, sp.Expr]:
    """The coefficients of d1 x d1_tt and d2 x d2_tt in the scaled (2.3b) (divided by the scale of m')."""
    moment_rate = FACTORS["m"] * FACTORS["d/ds"]  # m' -> E A m'
    return tuple(canonical_form(rho * i * FACTORS["d2/dt2"] / moment_rate) for i in (I2, I1))


def circle_scaled_radius() -> sp.Expr:
    """R / [L] for the circular section (2.5): I1 = pi R^4 / 4, A = pi R^2."""
    return canonical_form(R / SCALES["[L]"].xreplace({I1: sp.pi * R**4 / 4, area: sp.pi * R**2}))


__all__ = ["DIMENSIONS", "FACTORS", "SCALES", "circle_scaled_radius", "dimension", "scaled_inertia", "scaled_law"]
