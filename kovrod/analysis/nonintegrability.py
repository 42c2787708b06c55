"""Non-integrability proofs: the Morales–Ramis test along the planar elastica.

Morales–Ramis: if a Hamiltonian system has a complete set of first integrals
meromorphic near a particular solution Γ, the identity component of the
differential Galois group of the normal variational equation (NVE) along Γ is
abelian.  kovrod derives everything from the System:

1. the invariant planes ``k2 = k3 = g1 = 0`` (the planar elastica) and its swap
   image ``k1 = k3 = g2 = 0``; on each the rod is a pendulum;
2. the variational equations along a plane, their normal block, the linearised
   Casimir ``m.g`` (a first integral of the normal block), and on the leaf
   ``m.g = 0`` the second-order NVE;
3. the algebraisation ``z = g3`` on the level ``|g|^2 = 1``, ``H = h``: the NVE
   becomes an equation with coefficients rational in ``z`` (a Heun equation);
4. at the separatrix level ``h = 1`` (the homoclinic pendulum orbit) it is a
   Riemann P equation: Fuchsian with three singular points; Kimura's theorem
   (:mod:`kovrod.galois.kimura`) decides its Galois group from the exponent
   differences, Kovacic's algorithm (:mod:`kovrod.galois.kovacic`) cross-checks;
5. where h = 1 gives no obstruction along either plane, Kovacic's algorithm on the Heun form at the
   generic level h = 3 (:data:`FALLBACK_LEVEL`).

What a proof here means: on the symplectic leaf ``|g|^2 = 1, m.g = 0`` the rod
has no first integral meromorphic in a neighbourhood of the homoclinic orbit
and independent of ``H``.  The chain of theorems is stated in :data:`THEOREMS`.

>>> obstruction(StaticRod("1/3", 1)).status
'proved'
>>> obstruction(StaticRod("1/2", 1)).status   # Kovalevskaya
'undecided'
"""

from __future__ import annotations

from dataclasses import dataclass, field
from functools import cache
from typing import Any

import sympy as sp

from kovrod.core.errors import InputError, InternalError
from kovrod.core.checks import Check, identity_check
from kovrod.galois.fuchsian import SingularPoint, singular_points, z
from kovrod.galois.kimura import SCHWARZ, Solvability, integer_part_ok, kimura
from kovrod.models.static import Plane, StaticRod, straight_only
from kovrod.core.params import reads_numbers
from kovrod.core.symbols import a, b
from kovrod.core.system import System, canonical_form
from kovrod.models.poisson import raw_bracket


h = sp.Symbol("h")
w = sp.Symbol("w", positive=True)
sigma = sp.Symbol("sigma", positive=True)  # sqrt of the in-plane stiffness, for the time parametrisation
n = sp.Symbol("n", integer=True, nonnegative=True)
V0, V1, V2 = sp.symbols("V0 V1 V2")

THEOREMS = (
    "Morales-Ruiz & Ramis (1999/2001), Morales-Ruiz's book (1999) Thm 4.1: a Hamiltonian system with n first "
    "integrals in involution, independent and meromorphic in a neighbourhood of a particular solution Gamma, has "
    "an NVE along Gamma whose Galois group (over the meromorphic functions on Gamma) has an abelian identity "
    "component; Gamma need not be algebraic.",
    "Along the homoclinic orbit Gamma = C* \\ {+-i} (w = e^(s/sqrt(I))) the NVE is Fuchsian and Gamma misses "
    "exactly its singular points, so the monodromy along loops in Gamma is the whole monodromy; by Schlesinger's "
    "theorem its Zariski closure is the Galois group over C(w), which therefore equals the group over the "
    "meromorphic functions on Gamma.",
    "At a generic level h (here h = 3, a rotating pendulum) Gamma is an elliptic curve minus the points over "
    "z = oo; the leaf NVE's poles on Gamma (k = 0) are apparent (the normal block is polynomial), so the same "
    "argument applies to the Heun form, decided there by Kovacic's algorithm.",
    "z = g3 maps Gamma to the z-sphere with finite degree, so C(w) is a finite extension of C(z): the identity "
    "components of the Galois groups over C(w) and C(z) coincide (Morales-Ruiz's book, Thm 2.5).",
    "Kimura (1969): for a Riemann P equation, the identity component is solvable iff (A) or (B) holds; otherwise "
    "it is SL(2, C) (not abelian).",
    "The plane meets the leaf |g|^2 = 1, m.g = 0 in a symplectic surface (the Poisson tensor has no plane-normal "
    "block on the plane, checked), so the Morales-Ramis NVE of the leaf is the normal block restricted to the "
    "linearised Casimir m.g = 0, as used here.",
)

SCOPE = ("The obstruction proves the absence of an additional first integral meromorphic in a neighbourhood of the "
         "particular solution (the homoclinic pendulum orbit), on the symplectic leaf |g|^2 = 1, m.g = 0; it says "
         "nothing about other leaves (m.g != 0) and nothing where it vanishes.")


def _xi(symbol: sp.Symbol) -> sp.Symbol:
    return sp.Symbol(f"xi_{symbol.name}")


def _on(plane: Plane) -> dict[sp.Symbol, sp.Expr]:
    return {x: sp.Integer(0) for x in plane.zero}


# ---------------------------------------------------------------- the particular solutions


@straight_only
def invariance_check(model: StaticRod, plane: Plane) -> Check:
    """Prove from the System that the plane is invariant: the rates of its zero coordinates vanish on it.

    >>> rod = StaticRod()
    >>> invariance_check(rod, rod.planes[0]).status
    'proved'
    """
    system = model.system
    on = _on(plane)
    return identity_check("invariant", [plane.name], f"{plane.name} is invariant for the rod ({model.a}, {model.b})",
                          [system.field[x].xreplace(on) for x in plane.zero])


@straight_only
def pendulum(model: StaticRod, plane: Plane) -> System:
    """The System restricted to the invariant plane (a pendulum in the curvature and the force angle).

    >>> rod = StaticRod(1, 1)
    >>> pendulum(rod, rod.planes[0]).field[rod.planes[0].height]
    -g2*k1
    """
    system = model.system
    on = _on(plane)
    return System(plane.inplane, tuple(canonical_form(system.field[x].xreplace(on)) for x in plane.inplane),
                  model.parameters, name=f"pendulum on {plane.name}")


@straight_only
def inplane_stiffness(model: StaticRod, plane: Plane) -> sp.Expr:
    """``I`` with ``H = I kappa^2 / 2 + g3`` on the plane (read off the derived Hamiltonian).

    >>> rod = StaticRod()
    >>> inplane_stiffness(rod, rod.planes[1])
    a
    """
    energy = model.hamiltonian.xreplace(_on(plane))
    return sp.expand(2 * energy.coeff(plane.curvature, 2))


@straight_only
def level_ideal(model: StaticRod, plane: Plane, level: sp.Expr = h) -> tuple[sp.Expr, sp.Expr]:
    """The pendulum's level ``H = level``, ``|g|^2 = 1`` as ``kappa^2 - 2 (level - z)/I``, ``f^2 - (1 - z^2)``.

    The leading monomials ``kappa^2``, ``f^2`` are coprime, so the pair is a Gröbner basis (lex, kappa > f > z).
    """
    stiff = inplane_stiffness(model, plane)
    return (sp.expand(plane.curvature**2 - 2 * (level - z) / stiff), sp.expand(plane.force**2 - (1 - z**2)))


@straight_only
def separatrix(model: StaticRod, plane: Plane) -> dict[sp.Symbol, sp.Expr]:
    """The separatrix orbit (``h = 1``) as rational functions of ``w = exp(s / sqrt(I))``.

    The ansatz ``kappa = (2/sqrt(I)) sech(s/sqrt(I))``, ``g3 = 1 - 2 sech^2``, with the force fixed by the sign
    of ``g3'``, is proved by :func:`separatrix_check` (``sqrt(I)`` is the symbol ``sigma``).
    """
    sech = 2 * w / (1 + w**2)
    tanh = (w**2 - 1) / (w**2 + 1)
    flow = pendulum(model, plane).field
    sign = sp.sign(sp.expand(flow[plane.height]).coeff(plane.curvature * plane.force))  # g3' = sign * kappa * f
    # g3' = 4 sech^2 tanh / sigma must equal sign * kappa * f, kappa = 2 sech / sigma
    return {plane.curvature: 2 * sech / sigma, plane.force: sign * 2 * sech * tanh, plane.height: 1 - 2 * sech**2}


@straight_only
def separatrix_check(model: StaticRod, plane: Plane) -> Check:
    """Prove that :func:`separatrix` solves the pendulum (``d/ds = (w/sigma) d/dw``, ``sigma^2 = I``) on ``H = 1``.

    >>> rod = StaticRod()
    >>> separatrix_check(rod, rod.planes[1]).status
    'proved'
    """
    stiff = inplane_stiffness(model, plane)
    orbit = separatrix(model, plane)
    flow = pendulum(model, plane)
    root = _sigma_substitution(stiff)
    residuals = [(w / sigma * sp.diff(orbit[x], w) - f.xreplace(orbit)).xreplace(root) for x, f in flow.field.items()]
    energy = model.hamiltonian.xreplace(_on(plane)).xreplace(orbit).xreplace(root)
    residuals += [energy - 1, (orbit[plane.force]**2 + orbit[plane.height]**2 - 1)]
    return identity_check("solution", [plane.name, "homoclinic"],
                          "the separatrix orbit in w = exp(s/sqrt(I)) solves the pendulum, with H = 1, |g| = 1",
                          residuals)


def _sigma_substitution(stiff: sp.Expr) -> dict[sp.Symbol, sp.Expr]:
    """Express the in-plane stiffness through ``sigma = sqrt(I)``: ``{a: sigma^2}``, or nothing if ``I`` is a number."""
    if stiff.is_number:
        return {sigma: sp.sqrt(stiff)}
    if stiff == a:
        return {a: sigma**2}
    raise InternalError(f"unexpected in-plane stiffness {stiff}")


# ---------------------------------------------------------------- the normal variational equation


@dataclass(frozen=True)
class NVE:
    """The normal variational equation along a plane, from the variational equations to the z-form."""

    model: StaticRod
    plane: Plane
    normal: sp.Matrix                 # 3 x 3 normal block of the Jacobian on the plane
    casimir: sp.Expr                  # linearised m.g, a linear form in the normal variations
    leaf: sp.Matrix                   # 2 x 2 system on m.g = 0, for (xi_other, xi_kept)
    s_form: tuple[sp.Expr, sp.Expr]   # (P1, P0): v'' = P1 v' + P0 v in arc length
    z_form: tuple[sp.Expr, sp.Expr]   # (p, q): V'' + p V' + q V = 0 in z = g3 (level h)
    triangular: bool                  # the leaf system decouples (kept variation is constant)
    checks: tuple[Check, ...] = field(default_factory=tuple)

    def separatrix(self) -> tuple[sp.Expr, sp.Expr]:
        """``(p, q)`` at the separatrix level ``h = 1`` (canonical)."""
        return tuple(sp.factor(canonical_form(c.xreplace({h: 1}))) for c in self.z_form)


def _lie(flow: System, expr: sp.Expr) -> sp.Expr:
    """The rate of ``expr`` along ``flow``; its other symbols (variations, the level) are constants of the flow."""
    known = set(flow.variables) | set(flow.parameters) | {flow.independent}
    return flow.rate(expr, constants=expr.free_symbols - known)


@straight_only
def poisson_block_check(model: StaticRod, plane: Plane) -> Check:
    """Brackets between in-plane and normal coordinates vanish on the plane (the plane is symplectically split)."""

    on = _on(plane)
    residuals = [raw_bracket(x, y, model.a, model.b).xreplace(on) for x in plane.inplane for y in plane.zero]
    return identity_check("poisson", [plane.name], "{x, y} = 0 on the plane for x in the plane, y normal to it",
                          residuals)


@cache
@straight_only
def nve(model: StaticRod, plane: Plane) -> NVE:
    """Derive the NVE along ``plane`` for the rod ``model`` (symbolic or exact), every step checked.

    >>> rod = StaticRod(1, 1)
    >>> nve(rod, rod.planes[0]).triangular
    True
    """
    system = model.system
    flow = pendulum(model, plane)
    on = _on(plane)
    checks = [invariance_check(model, plane), separatrix_check(model, plane), poisson_block_check(model, plane)]
    jac = system.jacobian().xreplace(on)
    index = {x: i for i, x in enumerate(system.variables)}
    zi = [index[x] for x in plane.zero]
    pi = [index[x] for x in plane.inplane]
    checks.append(identity_check("variational", [plane.name],
                                 "the normal variations decouple: d(rates of the zero coordinates)/d(in-plane) = 0 on "
                                 "the plane", [jac[i, j] for i in zi for j in pi]))
    normal = sp.Matrix(3, 3, lambda r, c: canonical_form(jac[zi[r], zi[c]]))
    xis = [_xi(x) for x in plane.zero]
    xi_vec = sp.Matrix(xis)
    mg = model.casimirs["m.g"]
    casimir = sp.expand(sum(sp.diff(mg, x).xreplace(on) * xi for x, xi in zip(plane.zero, xis)))
    tangent = [sp.diff(mg, x).xreplace(on) for x in plane.inplane]
    rate = _lie(flow, casimir) + sum(sp.diff(casimir, xi) * r for xi, r in zip(xis, normal * xi_vec))
    checks.append(identity_check("integral", [plane.name, "m.g"],
                                 f"the linearised Casimir {casimir} is a first integral of the normal block and "
                                 "d(m.g) vanishes on the plane's tangent directions", [rate, *tangent]))
    eliminated = _xi(plane.eliminated)
    (value,) = sp.solve(casimir, eliminated)
    others = [xi for xi in xis if xi != eliminated]
    kept = _xi(plane.kept)
    order = [x for x in others if x != kept] + [kept]
    rows = {xi: (normal * xi_vec)[i] for i, xi in enumerate(xis)}
    leaf = sp.Matrix(2, 2, lambda r, c: canonical_form(sp.diff(rows[order[r]].xreplace({eliminated: value}), order[c])))
    m11, m12, m21, m22 = leaf
    triangular = canonical_form(m21) == 0
    if triangular:
        s_form = (m22, sp.Integer(0))
        z_form = (sp.nan, sp.nan)
        return NVE(model, plane, normal, casimir, leaf, s_form, z_form, True, tuple(checks))
    ratio = _lie(flow, m21) / m21
    P1 = canonical_form(ratio + m11 + m22)
    P0 = canonical_form(-(ratio + m11) * m22 + m21 * m12 + _lie(flow, m22))
    x1, x2 = order
    derivation = {x1: m11 * x1 + m12 * x2, x2: m21 * x1 + m22 * x2}

    def D(expr: sp.Expr) -> sp.Expr:
        return _lie(flow, expr) + sum(sp.diff(expr, x) * r for x, r in derivation.items())

    checks.append(identity_check("reduction", [plane.name],
                                 f"{kept}'' = P1 {kept}' + P0 {kept} for every solution of the leaf system",
                                 [D(D(x2)) - P1 * D(x2) - P0 * x2]))
    zdot = _lie(flow, plane.height)
    p_raw = (_lie(flow, zdot) - P1 * zdot) / zdot**2
    q_raw = -P0 / zdot**2
    ideal = level_ideal(model, plane)
    p_z, q_z = (_even_reduce(c.xreplace({plane.height: z}), plane, ideal) for c in (p_raw, q_raw))
    residual = (zdot**2 * V2 + _lie(flow, zdot) * V1 - P1 * zdot * V1 - P0 * V0
                - zdot**2 * (V2 + p_z * V1 + q_z * V0).xreplace({z: plane.height}))
    checks.append(_ideal_check(residual, plane, ideal, "algebraisation",
                               "v(s) = V(g3(s)) turns the arc-length NVE into V'' + p(z) V' + q(z) V = 0 on the level "
                               "H = h, |g|^2 = 1 (numerator reduced modulo the level ideal)"))
    orbit = separatrix(model, plane)
    root = _sigma_substitution(inplane_stiffness(model, plane))
    at_separatrix = residual.xreplace({h: 1})  # only p_z, q_z depend on the level
    checks.append(identity_check("algebraisation", [plane.name, "homoclinic"],
                                 "on the homoclinic orbit (rational in w) the z-form at h = 1 is the arc-length NVE",
                                 [at_separatrix.xreplace(orbit).xreplace(root)]))
    return NVE(model, plane, normal, casimir, leaf, (P1, P0), (p_z, q_z), False, tuple(checks))


def _even_reduce(expr: sp.Expr, plane: Plane, ideal: tuple[sp.Expr, sp.Expr]) -> sp.Expr:
    """Rewrite a rational function of (kappa, f, z) on the level as a rational function of z alone.

    Even powers are replaced by ``kappa^2 = 2 (h - z)/I``, ``f^2 = 1 - z^2``; the odd parts of numerator and
    denominator must agree (they cancel), otherwise z alone does not algebraise the equation.
    """
    kappa, force = plane.curvature, plane.force
    kk, ff = sp.expand(kappa**2 - ideal[0]), sp.expand(force**2 - ideal[1])
    parts = []
    for piece in sp.fraction(sp.cancel(sp.together(expr))):
        poly = sp.Poly(sp.expand(piece), kappa, force)
        classes: dict[tuple[int, int], sp.Expr] = {}
        for (i, j), coeff in poly.terms():
            key = (i % 2, j % 2)
            classes[key] = classes.get(key, 0) + coeff * kk ** (i // 2) * ff ** (j // 2)
        if len(classes) != 1:
            raise InternalError(f"z = g3 does not algebraise {plane.name}: mixed parities {sorted(classes)}")
        ((key, value),) = classes.items()
        parts.append((key, value))
    if parts[0][0] != parts[1][0]:
        raise InternalError(f"z = g3 does not algebraise {plane.name}: odd parts differ")
    return sp.factor(canonical_form(parts[0][1] / parts[1][1]))


def _ideal_check(residual: sp.Expr, plane: Plane, ideal: tuple[sp.Expr, sp.Expr], kind: str, claim: str) -> Check:
    numerator = sp.expand(sp.fraction(sp.together(residual))[0]).xreplace({z: plane.height})
    ideal_height = [g.xreplace({z: plane.height}) for g in ideal]
    gens = [plane.curvature, plane.force, plane.height, V0, V1, V2, h]
    _, remainder = sp.reduced(numerator, ideal_height, *gens, order="lex")
    return identity_check(kind, [plane.name], claim, [remainder])


# ---------------------------------------------------------------- verdicts


@dataclass(frozen=True)
class PendulumVerdict:
    """What one plane says at one rod."""

    plane: Plane
    obstructed: bool
    differences: tuple[sp.Expr, ...]
    kimura: Solvability | None
    reason: str


def _differences(equation: NVE) -> tuple[list[SingularPoint], tuple[sp.Expr, ...]]:
    return _riemann_data(equation.model, equation.plane)


@cache
def _riemann_data(model: StaticRod, plane: Plane) -> tuple[list[SingularPoint], tuple[sp.Expr, ...]]:
    p, q = nve(model, plane).separatrix()
    points = singular_points(p, q)
    return points, tuple(pt.difference_squared for pt in points)


@straight_only
def pendulum_verdict(model: StaticRod, plane: Plane) -> PendulumVerdict:
    """Kimura at the separatrix level along ``plane`` for an exact rod.

    >>> rod = StaticRod("1/3", 1)
    >>> pendulum_verdict(rod, rod.planes[0]).obstructed
    True
    """
    equation = nve(model, plane)
    if equation.triangular:
        return PendulumVerdict(plane, False, (), None,
                               f"the leaf NVE is triangular ({_xi(plane.kept)}' = 0): solvable, no obstruction")
    points, squares = _differences(equation)
    if len(points) != 3 or not all(pt.regular for pt in points):
        return PendulumVerdict(plane, False, squares, None, "not a Riemann P equation at h = 1: Kimura does not apply")
    differences = tuple(sp.sqrt(s) for s in squares)
    verdict = kimura(*differences)
    return PendulumVerdict(plane, not verdict.solvable, differences, verdict, f"Kimura: {verdict.detail}")


FALLBACK_LEVEL = sp.Integer(3)
"""A generic energy level (a rotating pendulum, an elliptic curve Gamma) tried with Kovacic's algorithm on the
Heun form when neither plane obstructs at h = 1."""


@reads_numbers
@straight_only
def level_verdict(model: StaticRod, plane: Plane, level: sp.Rational) -> PendulumVerdict:
    """Kovacic on the normal form of the z-equation at a generic level ``h = level`` (a Heun equation).

    Case 4 (SL(2, C)) is an obstruction; cases 1-3 (solvable identity component) are not claimed as one.
    """
    from kovrod.galois.kovacic import X, kovacic, normal_form

    equation = nve(model, plane)
    if equation.triangular:
        return PendulumVerdict(plane, False, (), None, "triangular leaf NVE")
    p, q = (canonical_form(c.xreplace({h: level})) for c in equation.z_form)
    result = kovacic(normal_form(p, q, z).xreplace({z: X}))
    reason = f"Kovacic at h = {level}: case {result.case}, {result.group} ({result.detail})"
    return PendulumVerdict(plane, result.liouvillian is False, (), None, reason)


@straight_only
def obstruction(model: StaticRod) -> Check:
    """The Morales–Ramis obstruction at an exact rod ``model``: Kimura at h = 1 along its planes, then (only if
    none obstructs) Kovacic at the generic level :data:`FALLBACK_LEVEL`.

    ``proved``: no additional first integral meromorphic near the elastica (on the leaf ``m.g = 0``) -- the rod is
    non-integrable there, with the NVE, its reduction and Kimura's verdict in ``detail``/``extra``;
    ``undecided``: no obstruction along these solutions.

    >>> obstruction(StaticRod(1, 1)).status
    'undecided'
    """

    if not model.exact_point:
        raise InputError("obstruction needs exact numbers a and b")
    verdicts = [pendulum_verdict(model, plane) for plane in model.planes]
    equations = [nve(model, plane) for plane in model.planes]
    fallback: list[PendulumVerdict] = []
    if not any(v.obstructed for v in verdicts):
        for plane in model.planes:
            fallback.append(level_verdict(model, plane, FALLBACK_LEVEL))
            if fallback[-1].obstructed:
                break
    chain = [c for e in equations for c in e.checks]
    derivation_ok = all(c.status == "proved" and c.consistent for c in chain)
    obstructed = [v for v in verdicts + fallback if v.obstructed]
    claim = (f"the rod ({model.a}, {model.b}) has no additional first integral meromorphic near the planar elastica "
             "(homoclinic orbit, leaf |g|^2 = 1, m.g = 0)")
    lines = []
    for v, e in zip(verdicts, equations):
        if e.triangular:
            lines.append(f"{v.plane.name}: {v.reason}")
            continue
        p1, q1 = e.separatrix()
        lines.append(f"{v.plane.name}: NVE at h = 1: V'' + ({p1}) V' + ({q1}) V = 0; exponent differences "
                     f"{', '.join(map(str, v.differences))}; {v.reason}")
    lines += [f"{v.plane.name}: {v.reason}" for v in fallback]
    extra = {"verdict": "non-integrable" if obstructed and derivation_ok else "no obstruction",
             "levels": [{"plane": v.plane.name, "level": str(FALLBACK_LEVEL), "obstructed": v.obstructed,
                         "reason": v.reason} for v in fallback],
             "planes": [{"plane": v.plane.name, "obstructed": v.obstructed,
                         "differences": [str(d) for d in v.differences], "reason": v.reason} for v in verdicts],
             "scope": SCOPE}
    if obstructed and derivation_ok:
        return Check("nonintegrable", ["planar elastica"], claim, "proved", "symbolic",
                     "non-integrable (proved): " + "; ".join(lines), extra=extra)
    why = "" if derivation_ok else " (a derivation step was not proved)"
    return Check("nonintegrable", ["planar elastica"], claim, "undecided", "symbolic",
                 "no obstruction along this solution" + why + ": " + "; ".join(lines), extra=extra)


__all__ = ["Exceptional", "Family", "NVE", "SYMMETRIC_LINES", "FALLBACK_LEVEL", "catalogue_check", "exceptional_set",
           "kovacic_check", "level_verdict", "families", "integrable_places", "line_points", "PendulumVerdict", "SCOPE",
           "THEOREMS", "separatrix", "separatrix_check", "invariance_check", "level_ideal", "nve", "obstruction",
           "pendulum", "pendulum_verdict", "poisson_block_check"]


@straight_only
def kovacic_check(model: StaticRod, plane: Plane) -> Check:
    """Kovacic's algorithm on the normal form ``w'' = r(z) w`` of the h = 1 NVE agrees with Kimura's verdict.

    The normal form is proved first (:func:`kovrod.galois.kovacic.normal_form_residual`); the check is refuted if the
    two algorithms disagree on whether the identity component is solvable (Liouvillian solutions), undecided if
    Kovacic's search reached one of its bounds (:data:`kovrod.galois.kovacic.MAX_DEGREE`, ``MAX_CANDIDATES``).
    """
    from kovrod.galois.kovacic import X, kovacic, normal_form, normal_form_residual, summary

    p, q = nve(model, plane).separatrix()
    form = identity_check("normal form", [plane.name], "w'' = r w with r = p^2/4 + p'/2 - q",
                          [normal_form_residual(p, q, z)])
    r = normal_form(p, q, z)
    result = kovacic(r.xreplace({z: X}))
    kimura_verdict = pendulum_verdict(model, plane)
    agree = result.liouvillian == (not kimura_verdict.obstructed) and form.status == "proved"
    claim = f"Kovacic on w'' = ({r}) w agrees with Kimura along {plane.name}"
    detail = (f"Kovacic: case {result.case}, {result.group} ({result.detail}); Kimura: "
              f"{'solvable' if not kimura_verdict.obstructed else 'not solvable'}; normal form {form.status}")
    status = "undecided" if result.liouvillian is None else "proved" if agree else "refuted"
    return Check("cross-check", [plane.name, "Kovacic", "Kimura"], claim, status,
                 "symbolic", detail, witness=None if status != "refuted" else {"a": str(model.a), "b": str(model.b)},
                 extra={"plane": plane.name, "r": str(r), "kovacic": summary(result)})


# ---------------------------------------------------------------- the exceptional set (symbolic a, b)

m = sp.Symbol("m", integer=True)


@dataclass(frozen=True)
class Family:
    """A family of places where Kimura's criterion holds along one plane (so the plane gives no obstruction).

    ``equations`` (``= 0``, numerators in ``a, b`` and the integers ``n``, ``m``) cut out a curve (one
    equation) or points (two); ``integers`` says over which integers they run.
    """

    plane: str
    kind: str
    equations: tuple[sp.Expr, ...]
    integers: str
    meaning: str

    @property
    def is_curve(self) -> bool:
        return len(self.equations) == 1

    def members(self, bound: int) -> list[tuple[sp.Expr, ...]]:
        """The equations for every choice of the integers with ``|n|, |m| <= bound`` (``n >= 0`` for curves)."""
        import itertools

        free = sorted(set().union(*(e.free_symbols for e in self.equations)) & {n, m}, key=str)
        ranges = [range(0, bound + 1) if self.is_curve else range(-bound, bound + 1) for _ in free]
        return [tuple(sp.expand(e.xreplace(dict(zip(free, choice)))) for e in self.equations)
                for choice in itertools.product(*ranges)]


def _numerator(expr: sp.Expr) -> sp.Expr:
    """The primitive integer numerator of ``expr`` (a polynomial in a, b, n, m), positive leading coefficient."""
    numer = sp.fraction(sp.cancel(sp.together(expr)))[0]
    gens = [x for x in (a, b, n, m) if numer.has(x)]
    _, primitive = sp.Poly(numer, *gens).primitive()
    if primitive.LC() < 0:
        primitive = -primitive
    return primitive.as_expr()


@cache
@straight_only
def families(model: StaticRod, plane: Plane) -> tuple[Family, ...]:
    """Kimura's conditions along ``plane`` at ``h = 1`` for the rod ``model`` with symbolic ``(a, b)``, as exact families.

    One exponent difference is a rational constant ``delta`` (1/2 at z = -1, derived); with ``X, Y`` the
    squares of the other two, (A) reads ``F_c = c^4 - 2 c^2 (X + Y) + (X - Y)^2 = 0`` (the product of the four
    ``c +- sqrt X +- sqrt Y``) for ``c`` in ``(+-delta + odd)``, ``c >= 0``; (B) asks ``sqrt X``, ``sqrt Y`` to lie
    in ``+-slot + Z`` for the two Schwarz slots left beside ``delta``: ``X = (slot + n)^2`` with ``n`` any integer
    (family 1: one such condition, the other difference arbitrary, a curve; the others: two, points).

    >>> rod = StaticRod()
    >>> len(families(rod, rod.planes[0])) > 0
    True
    """

    _, squares = _differences(nve(model, plane))
    constants = [s for s in squares if not s.free_symbols]
    if len(constants) != 1 or not constants[0].is_Rational:
        raise InternalError(f"expected exactly one constant exponent difference along {plane.name}, got {squares}")
    delta = sp.sqrt(constants[0])
    X, Y = [s for s in squares if s.free_symbols]
    out = []
    # c runs over (+-delta + odd) intersected with [0, oo): the residues r in [0, 2), then c = r + 2n
    for offset in sorted({(delta + 1) % 2, (1 - delta) % 2}):
        c = offset + 2 * n
        F = c**4 - 2 * c**2 * (X + Y) + (X - Y) ** 2
        out.append(Family(plane.name, "A (reducible)", (_numerator(F),), "n >= 0",
                          f"sqrt(X) +- sqrt(Y) = +-({c}) with X = {X}, Y = {Y}"))
    for number, slots, _, group in SCHWARZ:
        matching = [v for v in slots if v is not None and integer_part_ok(delta, v)]
        if not matching:
            continue
        rest = list(slots)
        rest.remove(matching[0])
        if None in rest:  # dihedral: one more difference in 1/2 + Z, the other arbitrary
            (v,) = [x for x in rest if x is not None]
            for square, name in ((X, "X"), (Y, "Y")):
                out.append(Family(plane.name, f"B{number} ({group})", (_numerator(square - (v + n) ** 2),),
                                  "n >= 0", f"{name} = {square} = ({v} + n)^2"))
            continue
        v1, v2 = rest
        for first, second in dict.fromkeys(((v1, v2), (v2, v1))):
            out.append(Family(plane.name, f"B{number} ({group})",
                              (_numerator(X - (first + n) ** 2), _numerator(Y - (second + m) ** 2)),
                              "n, m integers", f"X = ({first} + n)^2, Y = ({second} + m)^2"))
    return tuple(out)


@dataclass(frozen=True)
class Exceptional:
    """Where neither plane obstructs (symbolic a, b), within integer parameters ``|n|, |m| <= bound``.

    The exceptional set is exactly the intersection of the union of the families of the two planes (all
    integers); ``common_curves`` are curves in both, ``points`` the rational points in both (decided exactly
    at the point), ``algebraic_points`` the irrational intersections of two family curves (exact as the common
    zeros of the two named polynomials; coordinates shown to 12 digits).  Only ``0 < a <= 1`` is listed: the
    swap ``(a, b) -> (1/a, b/a)`` exchanges the planes, so the set is symmetric.
    """

    model: StaticRod
    bound: int
    families: dict[str, tuple[Family, ...]]
    common_curves: list[sp.Expr]
    points: list[tuple[sp.Rational, sp.Rational]]
    algebraic_points: list[dict[str, Any]]


def _curve_factors(model: StaticRod, plane: Plane, bound: int) -> list[sp.Expr]:
    out: list[sp.Expr] = []
    for family in families(model, plane):
        if not family.is_curve:
            continue
        for (poly,) in family.members(bound):
            for factor, _ in sp.factor_list(poly, a, b)[1]:
                f = _numerator(factor)
                if f.free_symbols and f not in (a, b) and f not in out:
                    out.append(f)
    return out


def _family_points(model: StaticRod, plane: Plane, bound: int) -> list[tuple[sp.Rational, sp.Rational]]:
    out = []
    for family in families(model, plane):
        if family.is_curve:
            continue
        for equations in family.members(bound):
            for solution in sp.solve(list(equations), [a, b], dict=True):
                point = (solution.get(a), solution.get(b))
                if all(v is not None and v.is_Rational and v > 0 for v in point) and point not in out:
                    out.append(point)
    return out


def _positive_real_roots(poly: sp.Poly) -> list[sp.Expr]:
    return [r for r in poly.real_roots() if r > 0] if poly.degree() > 0 else []


@cache
@straight_only
def exceptional_set(model: StaticRod, bound: int = 3) -> Exceptional:
    """The exceptional set of the (a, b) plane of the rod ``model`` (symbolic ``a``, ``b``) for its planes at h = 1,
    integers up to ``bound``: the first plane's family curves intersected with each other plane's."""
    planes = model.planes
    curves = {plane.name: _curve_factors(model, plane, bound) for plane in planes}
    common = [f for f in curves[planes[0].name] if all(f in curves[plane.name] for plane in planes[1:])]
    candidates: list[tuple[sp.Rational, sp.Rational]] = []
    algebraic: list[dict[str, Any]] = []
    for f1, f2 in ((f1, f2) for other in planes[1:] for f1 in curves[planes[0].name] for f2 in curves[other.name]):
        if f1 in common or f2 in common:
            continue
        resultant = sp.Poly(sp.resultant(f1, f2, b), a) if f1.has(b) or f2.has(b) else None
        if resultant is None or resultant.is_zero:
            continue
        for root in _positive_real_roots(resultant):
            if root > 1:
                continue
            g = sp.gcd(sp.Poly(f1.xreplace({a: root}), b), sp.Poly(f2.xreplace({a: root}), b)) if root.is_Rational else None
            if g is not None:
                for b_root in _positive_real_roots(g):
                    if b_root.is_Rational:
                        candidates.append((root, b_root))
                    else:
                        algebraic.append(_algebraic_point(f1, f2, root, b_root))
                continue
            a_num = sp.Float(root.evalf(30), 30)
            for b_root in sp.Poly(f1.xreplace({a: a_num}), b).nroots(n=30) if f1.has(b) else []:
                if abs(sp.im(b_root)) < 1e-20 and sp.re(b_root) > 0 and (not f2.has(b) or abs(
                        f2.xreplace({a: a_num, b: sp.re(b_root)})) < 1e-15):
                    algebraic.append(_algebraic_point(f1, f2, root, sp.re(b_root)))
    for point in (p for plane in planes for p in _family_points(model, plane, bound)):
        if point[0] <= 1:
            candidates.append(point)
    for f in common:  # a curve of every plane: its points need no listing
        candidates = [p for p in candidates if f.xreplace({a: p[0], b: p[1]}) != 0]
    points = sorted({p for p in candidates if all(_solvable_at(model, plane, p) for plane in planes)})
    unique = {(round(float(p["a"]), 12), round(float(p["b"]), 12)): p for p in algebraic}
    return Exceptional(model, bound, {plane.name: families(model, plane) for plane in planes}, common, points,
                       [unique[k] for k in sorted(unique)])


def _solvable_at(model: StaticRod, plane: Plane, point: tuple[sp.Rational, sp.Rational]) -> bool:
    """Kimura at a rational point ``(a, b)`` off a = 1, from the symbolic exponent differences of ``model`` (exact)."""
    _, squares = _differences(nve(model, plane))
    return kimura(*(sp.sqrt(canonical_form(x.xreplace(dict(zip((a, b), point))))) for x in squares)).solvable


def _algebraic_point(f1: sp.Expr, f2: sp.Expr, a_root: sp.Expr, b_root: sp.Expr) -> dict[str, Any]:
    return {"a": sp.Float(a_root.evalf(12), 12), "b": sp.Float(sp.N(b_root, 12), 12), "on": [f1, f2]}


# ---------------------------------------------------------------- the catalogue and the literature

SYMMETRIC_LINES: tuple[tuple[sp.Expr, str], ...] = (
    (a - 1, "B = C: the centre of mass on the symmetry axis (Lagrange): integrable on the whole line"),
    (b - 1, "A = B: centre of mass on an axis of the two equal moments (Maciejewski-Przybylska 2005): integrable "
              "only at a = 1/2 (Kovalevskaya) and a = 1 (A = B = C); Goryachev-Chaplygin a = 1/4 on m.g = 0 only"),
    (b - a, "A = C, the swap image of b = 1: integrable only at a = 2 (Kovalevskaya) and a = 1; "
              "Goryachev-Chaplygin a = 4 on m.g = 0 only"),
)
"""The lines of two equal stiffnesses and what the symmetric heavy top gives there (rod (1, a, b) = top
(B, C, A) with the centre of mass on the A axis, :mod:`kovrod.analysis.cases` ordering 1)."""


def integrable_places() -> tuple[list[tuple[sp.Expr, sp.Expr]], list[sp.Expr]]:
    """Points and curves of :data:`kovrod.analysis.cases.CASES` that are integrable on the leaf m.g = 0 (complete or on
    the level set), unfolded over both orderings (so (2, 2) and (4, 4) appear beside (1/2, 1) and (1/4, 1))."""
    from kovrod.analysis.cases import CASES, convert

    points: list[tuple[sp.Expr, sp.Expr]] = []
    curves: list[sp.Expr] = []
    for case in CASES.values():
        if case.integrability not in ("complete", "on a level set"):
            continue
        conversion = convert(case)
        for point in conversion.points:
            for p in (point, (1 / point[0], point[1] / point[0])):
                if p not in points:
                    points.append(p)
        curves.extend(c for c in conversion.curves if c not in curves)
    return points, curves


def catalogue_check(exceptional: Exceptional) -> Check:
    """Every integrable place of the catalogue is in the exceptional set (the test never contradicts them)."""
    points, curves = integrable_places()
    missing = [str(c) for c in curves if c not in exceptional.common_curves]
    missing += [str(p) for p in points if not all(_solvable_at(exceptional.model, plane, p)
                                                  for plane in exceptional.model.planes)
                and not any(c.xreplace({a: p[0], b: p[1]}) == 0 for c in exceptional.common_curves)]
    claim = "every integrable case of the catalogue (on m.g = 0) lies in the exceptional set"
    detail = f"points {points}, curves {curves}"
    if missing:
        return Check("catalogue", ["nonintegrability", "cases"], claim, "refuted", "symbolic",
                     f"{detail}; obstructed at {missing}", witness={"case": missing[0]})
    return Check("catalogue", ["nonintegrability", "cases"], claim, "proved", "symbolic", detail)


@straight_only
def line_points(model: StaticRod, line: sp.Expr, bound: int = 3) -> list[sp.Expr]:
    """Values of ``a`` on a line ``b = b(a)`` (``b - 1``, ``b - a``) where no plane of ``model`` (symbolic ``a``,
    ``b``) obstructs, for families with integers up to ``bound`` (exact: roots of the restricted family
    polynomials common to all planes; a rational root is confirmed by Kimura at the point)."""
    (b_of_a,) = sp.solve(line, b) if line.has(b) else (None,)
    per_plane = []
    for plane in model.planes:
        factors = set()
        for family in families(model, plane):
            for equations in family.members(bound):
                restricted = [sp.expand(e.xreplace({b: b_of_a})) for e in equations] if b_of_a is not None else None
                if restricted is None:
                    continue
                common = sp.Integer(0)
                for e in restricted:
                    common = sp.gcd(common, e)
                if common.has(a):
                    factors.update(_numerator(f) for f, _ in sp.factor_list(common, a)[1] if f.has(a))
        per_plane.append(factors)
    both = set.intersection(*per_plane)
    roots = sorted({r for f in both for r in sp.Poly(f, a).real_roots() if r > 0}, key=float)
    return [r for r in roots if not r.is_Rational
            or all(_solvable_at(model, p, (r, b_of_a.xreplace({a: r}))) for p in model.planes)
            or r == 1]
