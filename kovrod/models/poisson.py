"""The Lie–Poisson structure of the static rod on e(3)*.

In the variables ``(m, g)`` with ``m = B (k - k0)`` (``B = diag(1, a, b)``, ``k0`` the
intrinsic curvature and twist, :func:`kovrod.models.kirchhoff.intrinsic_curvature`; ``k0 = 0``
for the straight rod) the bracket is

    {F, G} = -m . (F_m x G_m) - g . (F_m x G_g - G_m x F_g),

with Casimirs ``g.g`` and ``m.g``.  Functions of ``(k, g)`` are bracketed through the
chain rule ``F_m = B^-1 F_k``: the affine change ``m = B (k - k0)`` puts ``k0`` into the
Poisson matrix in ``(k, g)``.  The Hamiltonian is the Legendre transform of the elastic
energy ``W = 1/2 (k - k0).B (k - k0)`` plus the potential of the force,
``H = m.k - W + g3``; in ``m`` it is ``1/2 m.B^-1 m + k0.m + g3``, the straight rod's
``1/2 m.k + g3`` shifted by the term ``k0.m``, linear in ``m`` (so ``H_m = k``); in
``(k, g)``, ``H = 1/2 k.B k - 1/2 k0.B k0 + g3``.

The Hamiltonian vector field ``x' = {x, H}`` is built here from the bracket
alone; :func:`hamiltonian_check` proves that it equals the System derived
from the balance laws in :mod:`kovrod.models.kirchhoff` -- two independent routes.

>>> from kovrod.core.symbols import k1, k2, g3
>>> bracket(k1, k2, 1, 1)
-k3
"""

from __future__ import annotations

import itertools
from functools import cache

import sympy as sp

from kovrod.core.parse import expression
from kovrod.core.checks import Check, identity_check
from kovrod.core.frame import vec
from collections.abc import Sequence

from kovrod.models.kirchhoff import Intrinsic, intrinsic_curvature, static_system, stiffness_matrix
from kovrod.core.params import Exact, Param, reads_numbers, stiffness
from kovrod.core.poly import Fraction, expanded, fraction
from kovrod.core.symbols import G, K, K0, STATE, g3  # noqa: F401  (K0: the doctests)
from kovrod.core.system import System, adopt, canonical_form, gradient


def _cross(u: list, v: list) -> list:
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def _dot(u: list, v: list):
    return u[0] * v[0] + u[1] * v[1] + u[2] * v[2]


def _defining_bracket(f_m: list, f_g: list, h_m: list, h_g: list, m: list, g: list):
    """``-m.(F_m x G_m) - g.(F_m x G_g - G_m x F_g)`` for given gradients (components of any ring:
    sympy expressions or flint fractions)."""
    return -_dot(m, _cross(f_m, h_m)) - _dot(g, [x - y for x, y in zip(_cross(f_m, h_g), _cross(h_m, f_g))])


KZero = Sequence[Exact | sp.Expr | None] | None  # the intrinsic curvature as given (None: straight)


@reads_numbers
def poisson_matrix(a: Param, b: Param, intrinsic: KZero = None) -> sp.Matrix:
    """The Poisson tensor ``J_ij = {x_i, x_j}`` in the coordinates ``(k, g)``.

    Built from the defining bracket with ``F_m = B^-1 F_k`` (``B = diag(1, a, b)``) and
    ``m = B (k - k0)``, on flint fractions when ``a``, ``b``, ``k0`` are rational in plain
    symbols (else in sympy), each entry in canonical form; every bracket of functions is
    then ``{F, G} = grad F . J . grad G``.

    >>> poisson_matrix(1, 1)[0, 1]
    -k3
    >>> poisson_matrix(1, 1, (0, 0, "1/2"))[0, 1]
    1/2 - k3
    """
    return _poisson_matrix(a, b, intrinsic_curvature(intrinsic))


@cache
def _poisson_matrix(a: Param, b: Param, intrinsic: Intrinsic) -> sp.Matrix:
    found = fraction(sp.Add(*STATE, a, b, *intrinsic, evaluate=False))
    if found is None:
        element, finish = expression, canonical_form
    else:
        symbols = found[2]
        element, finish = (lambda e: Fraction.of(e, symbols)), (lambda f: f.expr(symbols))
    stiffness = [element(x) for x in stiffness_matrix(a, b).diagonal()]
    m = [B * (element(x) - element(x0)) for B, x, x0 in zip(stiffness, K, intrinsic)]
    g = [element(x) for x in G]
    zero, one = element(0), element(1)
    units = [[one if i == j else zero for j in range(3)] for i in range(3)]
    gradients = ([([x / B for x in e], [zero] * 3) for e, B in zip(units, stiffness)]
                 + [([zero] * 3, e) for e in units])
    return sp.Matrix([[finish(_defining_bracket(*gradients[i], *gradients[j], m, g)) for j in range(6)]
                      for i in range(6)])


def raw_bracket(f: sp.Expr, h: sp.Expr, a: Param, b: Param, intrinsic: KZero = None) -> sp.Expr:
    """The bracket ``grad f . J . grad h`` as an unexpanded expression (``a``, ``b`` already validated;
    ``intrinsic`` read by :func:`kovrod.models.kirchhoff.intrinsic_curvature`).

    Kept unexpanded so that a numeric witness evaluates it independently of
    the canonical form used for the symbolic verdict.
    """

    rod = static_system(a, b, intrinsic)
    f, h = adopt(f, rod), adopt(h, rod)
    tensor = poisson_matrix(a, b, intrinsic)
    df, dh = gradient(f, STATE), gradient(h, STATE)
    return sp.Add(*(df[i] * tensor[i, j] * dh[j] for i in range(6) for j in range(6)
                    if df[i] != 0 and dh[j] != 0 and tensor[i, j] != 0))


def bracket(f: sp.Expr, h: sp.Expr, a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None,
            intrinsic: KZero = None) -> sp.Expr:
    """The Lie–Poisson bracket ``{f, h}`` of two functions of ``(k, g)``, in canonical form.

    >>> from kovrod.core.symbols import g1, g2, k1, k2
    >>> bracket(g1, g2), bracket(k1, k2, 1, 1, (1, 0, 0))
    (0, -k3)
    """
    a_value, b_value = stiffness(a, b)
    return canonical_form(raw_bracket(f, h, a_value, b_value, intrinsic))


def hamiltonian(a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None,
                intrinsic: KZero = None) -> sp.Expr:
    """``H = m.k - W + g3``: the Legendre transform of the elastic energy ``W = 1/2 (k - k0).m`` plus the
    potential of the force (``m = B (k - k0)``); ``1/2 m.k + g3`` for the straight rod.

    >>> hamiltonian(1, 1)
    g3 + k1**2/2 + k2**2/2 + k3**2/2
    >>> hamiltonian(1, 1, (0, 0, 2))
    g3 + k1**2/2 + k2**2/2 + k3**2/2 - 2
    """
    return _hamiltonian(*stiffness(a, b), intrinsic_curvature(intrinsic))


def _moment(a: Param, b: Param, intrinsic: Intrinsic) -> sp.Matrix:
    """``m = B (k - k0)``."""
    return stiffness_matrix(a, b) * (vec(K) - vec(intrinsic))


@cache
def _hamiltonian(a: Param, b: Param, intrinsic: Intrinsic) -> sp.Expr:
    k, m = vec(K), _moment(a, b, intrinsic)
    elastic = (k - vec(intrinsic)).dot(m) / 2
    return expanded(m.dot(k) - elastic + g3)


def casimirs(a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None,
             intrinsic: KZero = None) -> dict[str, sp.Expr]:
    """The Casimirs of e(3)*: ``|g|^2`` and ``m.g`` with ``m = B (k - k0)`` (as functions of ``k, g``).

    >>> casimirs("1/2", 1)["m.g"]
    g1*k1 + g2*k2/2 + g3*k3
    >>> casimirs(1, 1, (1, 0, 0))["m.g"]
    g1*k1 - g1 + g2*k2 + g3*k3
    """
    return dict(_casimirs(*stiffness(a, b), intrinsic_curvature(intrinsic)))  # a fresh dict: the caller may change it


@cache
def _casimirs(a: Param, b: Param, intrinsic: Intrinsic) -> tuple[tuple[str, sp.Expr], ...]:
    g = vec(G)
    m = _moment(a, b, intrinsic)
    return (("|g|^2", expanded(g.dot(g))), ("m.g", expanded(m.dot(g))))


@cache
def _hamiltonian_system(a: Param, b: Param, intrinsic: Intrinsic) -> System:
    energy = hamiltonian(a, b, intrinsic)
    rhs = tuple(canonical_form(raw_bracket(x, energy, a, b, intrinsic)) for x in STATE)
    parameters = tuple(p for p in (a, b, *intrinsic) if isinstance(p, sp.Symbol))
    return System(STATE, rhs, parameters, name="Hamiltonian vector field of H")


def hamiltonian_system(a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None,
                       intrinsic: KZero = None) -> System:
    """The vector field ``x' = {x, H}`` built from the bracket alone.

    >>> hamiltonian_system(1, 1, (0, 0, 1)).field[K[0]]
    g2 + k2
    """
    return _hamiltonian_system(*stiffness(a, b), intrinsic_curvature(intrinsic))


def hamiltonian_check(a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None,
                      intrinsic: KZero = None, energy: sp.Expr | None = None) -> Check:
    """Prove that the Hamiltonian vector field of ``H`` (or of ``energy`` where given: a candidate
    Hamiltonian, e.g. a negative control) is the derived static System.

    >>> hamiltonian_check().status, hamiltonian_check(intrinsic=K0).status
    ('proved', 'proved')
    """
    a_value, b_value = stiffness(a, b)
    k0 = intrinsic_curvature(intrinsic)
    derived = static_system(a_value, b_value, k0)
    energy = hamiltonian(a_value, b_value, k0) if energy is None else energy
    residuals = [raw_bracket(x, energy, a_value, b_value, k0) - f for x, f in zip(STATE, derived.rhs)]
    return identity_check("equivalent", ["static", "H"],
                          "x' = {x, H} reproduces the System derived from the balance laws", residuals)


def casimir_checks(a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None,
                   intrinsic: KZero = None) -> list[Check]:
    """Prove that each Casimir Poisson-commutes with every coordinate function.

    >>> tuple(check.status for check in casimir_checks(intrinsic=K0))
    ('proved', 'proved')
    """
    a_value, b_value = stiffness(a, b)
    k0 = intrinsic_curvature(intrinsic)
    return [
        identity_check("casimir", [name], f"{{{name}, x}} = 0 for every coordinate x",
                       [raw_bracket(function, x, a_value, b_value, k0) for x in STATE])
        for name, function in casimirs(a_value, b_value, k0).items()
    ]


def jacobi_check(a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None,
                 intrinsic: KZero = None) -> Check:
    """Prove the Jacobi identity: ``{x_i,{x_j,x_k}} + cyclic = 0`` for all coordinate triples.

    >>> jacobi_check("1/2", 1).status, jacobi_check(intrinsic=K0).status
    ('proved', 'proved')
    """
    tensor = poisson_matrix(*stiffness(a, b), intrinsic)
    d = {(i, j): gradient(tensor[i, j], STATE) for i in range(6) for j in range(6)}  # sp.diff's trees
    entries = tensor.tolist()
    residuals = []
    for i, j, k in itertools.combinations(range(6), 3):
        # One flat sum of the non-zero products: the tree of the sum over l of the three terms (Add drops zeros).
        residuals.append(sp.Add(*(entries[l][p] * d[q, r][l] for l in range(6) for p, q, r in ((i, j, k), (j, k, i), (k, i, j))
                                  if entries[l][p] != 0 and d[q, r][l] != 0)))
    return identity_check("jacobi", ["bracket"], "{x,{y,z}} + {y,{z,x}} + {z,{x,y}} = 0", residuals)


__all__ = [
    "bracket",
    "poisson_matrix",
    "raw_bracket",
    "casimir_checks",
    "casimirs",
    "hamiltonian",
    "hamiltonian_check",
    "hamiltonian_system",
    "jacobi_check",
]
