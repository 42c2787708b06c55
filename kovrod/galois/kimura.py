"""Kimura's theorem: when the Riemann P (Gauss hypergeometric) equation is solvable by quadratures.

A Fuchsian second-order equation with exactly three singular points on the
Riemann sphere is a Riemann P equation; its differential Galois group depends
only on the three exponent differences ``lam, mu, nu``.  Kimura (Funkcial.
Ekvac. 12 (1969); also Morales-Ruiz, *Differential Galois theory and
non-integrability of Hamiltonian systems*, 1999, Thm 2.8) proved: the identity
component of the Galois group is solvable if and only if

* (A) one of ``lam + mu + nu``, ``-lam + mu + nu``, ``lam - mu + nu``,
  ``lam + mu - nu`` is an odd integer (the equation is reducible), or
* (B) ``+-lam, +-mu, +-nu`` belong, in some order, to one of the fifteen
  families of Schwarz's list (the group is then finite, or for family 1
  dihedral, finite or infinite: in every case the identity component is abelian).

Otherwise the identity component is ``SL(2, C)``: not solvable, hence not abelian.

Decisions are exact: an exponent difference is an algebraic number (a sympy
expression such as ``sqrt(2)/2``) and "x is an integer" is decided from the
minimal polynomial of ``x`` over Q (degree one and an integer root), never
from a float.

>>> kimura(sp.Rational(1, 2), sp.Rational(1, 3), sp.Rational(1, 4)).solvable   # octahedral
True
>>> kimura(sp.Rational(1, 2), sp.Rational(1, 3), sp.Rational(1, 7)).solvable   # hyperbolic triangle
False
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass
from functools import lru_cache

import sympy as sp

from kovrod.core.parse import expression, parse_expression
from kovrod.core.params import reads_numbers
from kovrod.core.errors import InputError

_T = sp.Dummy("t")
R = sp.Rational

# Schwarz's list as Kimura states it: (number, slot values, parity condition, group).  A slot ``None`` is
# "an arbitrary complex number"; the integer shifts l, m, q of the three slots must have an even sum
# when ``parity`` is True.  (For a family with a 1/2 slot the parity is redundant: -(1/2 + l) = 1/2 + (-l-1)
# flips the parity of l; :func:`parity_is_redundant` checks it.)
SCHWARZ: tuple[tuple[int, tuple[sp.Rational | None, ...], bool, str], ...] = (
    (1, (R(1, 2), R(1, 2), None), False, "dihedral"),
    (2, (R(1, 2), R(1, 3), R(1, 3)), False, "tetrahedral"),
    (3, (R(2, 3), R(1, 3), R(1, 3)), True, "tetrahedral"),
    (4, (R(1, 2), R(1, 3), R(1, 4)), False, "octahedral"),
    (5, (R(2, 3), R(1, 4), R(1, 4)), True, "octahedral"),
    (6, (R(1, 2), R(1, 3), R(1, 5)), False, "icosahedral"),
    (7, (R(2, 5), R(1, 3), R(1, 3)), True, "icosahedral"),
    (8, (R(2, 3), R(1, 5), R(1, 5)), True, "icosahedral"),
    (9, (R(1, 2), R(2, 5), R(1, 5)), False, "icosahedral"),
    (10, (R(3, 5), R(1, 3), R(1, 5)), True, "icosahedral"),
    (11, (R(2, 5), R(2, 5), R(2, 5)), True, "icosahedral"),
    (12, (R(2, 3), R(1, 3), R(1, 5)), True, "icosahedral"),
    (13, (R(4, 5), R(1, 5), R(1, 5)), True, "icosahedral"),
    (14, (R(1, 2), R(2, 5), R(1, 3)), False, "icosahedral"),
    (15, (R(3, 5), R(2, 5), R(1, 3)), True, "icosahedral"),
)


@lru_cache(maxsize=4096)
def rational_value(x: sp.Expr) -> sp.Rational | None:
    """``x`` as an exact rational if the algebraic number ``x`` is rational, else ``None``.

    >>> rational_value(sp.sqrt(8) / sp.sqrt(2)), rational_value(sp.sqrt(2) + 1)
    (2, None)
    """
    x = expression(x)
    if x.is_Rational:
        return x
    poly = sp.Poly(sp.minimal_polynomial(x, _T), _T)
    if poly.degree() != 1:
        return None
    return sp.Rational(-poly.nth(0), poly.nth(1))


@reads_numbers
def integer_part(x: sp.Expr, offset: sp.Rational) -> int | None:
    """The integer ``l`` with ``x = offset + l`` exactly, or ``None``.

    >>> integer_part(sp.Rational(7, 3), sp.Rational(1, 3)), integer_part(sp.sqrt(2), 0)
    (2, None)
    """
    shifted = expression(x) - offset
    approx = complex(shifted.evalf(30))  # sympy's evalf bounds its error: far from an integer is decided here
    if abs(approx.imag) > 1e-12 or abs(approx.real - round(approx.real)) > 1e-12:
        return None
    value = rational_value(shifted)
    if value is None or not value.is_integer:
        return None
    return int(value)


def integer_part_ok(value: sp.Expr, slot: sp.Rational) -> bool:
    """Whether ``+-value`` lies in ``slot + Z``.

    >>> integer_part_ok(sp.Rational(-5, 3), sp.Rational(2, 3)), integer_part_ok(sp.Rational(1, 2), sp.Rational(1, 3))
    (True, False)
    """
    return integer_part(value, slot) is not None or integer_part(-value, slot) is not None


@dataclass(frozen=True)
class Solvability:
    """Kimura's verdict on exponent differences: solvable or not, and which condition says so."""

    differences: tuple[sp.Expr, sp.Expr, sp.Expr]
    solvable: bool
    case: str  # "A", "B", or "" (not solvable)
    detail: str
    family: int | None = None
    group: str = ""


def _condition_a(differences: tuple[sp.Expr, ...]) -> str | None:
    lam, mu, nu = differences
    for signs in ((1, 1, 1), (-1, 1, 1), (1, -1, 1), (1, 1, -1)):
        total = sp.Add(*(s * d for s, d in zip(signs, differences)))
        value = integer_part(total, 0)
        if value is not None and value % 2 == 1:
            text = " ".join(f"{'+' if s > 0 else '-'} ({d})" for s, d in zip(signs, differences))
            return f"{text} = {value}, an odd integer"
    return None


def _schwarz_match(differences: tuple[sp.Expr, ...], slots: tuple, parity: bool) -> str | None:
    for order in set(itertools.permutations(range(3))):
        for signs in itertools.product((1, -1), repeat=3):
            shifts = []
            for slot, index, sign in zip(slots, order, signs):
                if slot is None:
                    shifts.append(0)
                    continue
                shift = integer_part(sign * differences[index], slot)
                if shift is None:
                    break
                shifts.append(shift)
            else:
                if parity and sum(shifts) % 2:
                    continue
                parts = [f"{'+' if s > 0 else '-'}({differences[i]}) = " + ("arbitrary" if v is None else f"{v} + {l}")
                         for v, i, s, l in zip(slots, order, signs, shifts)]
                return "; ".join(parts)
    return None


def _exact(value: object) -> sp.Expr:
    """An exponent difference as an exact number: text parsed safely (``"sqrt(2)/2"``), no symbols, no floats.

    >>> _exact("sqrt(2)/2")
    sqrt(2)/2
    """

    try:
        number = (parse_expression(value, {}, where="an exponent difference is a number such as 1/2 or sqrt(2)")
                  if isinstance(value, str) else sp.sympify(value, strict=True))
    except sp.SympifyError:
        raise InputError(f"an exponent difference must be an exact number, got {type(value).__name__}") from None
    if number.free_symbols or number.has(sp.Float):
        raise InputError(f"an exponent difference must be an exact number (no symbols, no floats), got {number}")
    return number


def kimura(lam: sp.Expr | str, mu: sp.Expr | str, nu: sp.Expr | str) -> Solvability:
    """Kimura's criterion for the exponent differences ``lam, mu, nu`` (exact algebraic numbers).

    >>> v = kimura(sp.Rational(1, 2), sp.sqrt(2), sp.Rational(3, 2))
    >>> v.solvable, v.case, v.group
    (True, 'B', 'dihedral')
    """
    differences = tuple(_exact(d) for d in (lam, mu, nu))
    reducible = _condition_a(differences)
    if reducible is not None:
        return Solvability(differences, True, "A", f"condition (A): {reducible}", group="reducible")
    for number, slots, parity, group in SCHWARZ:
        match = _schwarz_match(differences, slots, parity)
        if match is not None:
            return Solvability(differences, True, "B", f"condition (B): Schwarz family {number} ({group}): {match}",
                           family=number, group=group)
    return Solvability(differences, False, "",
                   "neither (A) (no signed sum is an odd integer) nor (B) (no Schwarz family matches): "
                   "the identity component of the Galois group is SL(2, C)")


def parity_is_redundant(number: int) -> bool:
    """For a Schwarz family with a 1/2 slot, whether dropping the parity condition changes nothing.

    Checked on the family's own values shifted by every (l, m, q) in {-1, 0, 1}^3.
    """
    (slots,) = [s for n, s, _, _ in SCHWARZ if n == number]
    for shifts in itertools.product((-1, 0, 1), repeat=3):
        values = tuple((v if v is not None else R(1, 7)) + l for v, l in zip(slots, shifts))
        if (_schwarz_match(values, slots, True) is None) != (_schwarz_match(values, slots, False) is None):
            return False
    return True


__all__ = ["SCHWARZ", "Solvability", "integer_part", "kimura", "parity_is_redundant", "rational_value"]
