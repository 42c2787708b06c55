"""kovrod's one error hierarchy: what the user passed, what a method does not cover, what a computation
could not reach, and what cannot happen.

Every error kovrod raises on purpose is a :class:`KovrodError`:

* :class:`InputError` — a value the user passed is not acceptable; the message says what to pass
  (the command line exits 2).  :class:`ZeroDenominator` is the one about an expression defined nowhere.
* :class:`NotApplicable` — a signal, not a failure: a method does not apply to this input and its caller
  answers otherwise (:class:`NotRational`: not a rational function of the given symbols;
  :class:`NotSplit`: Kovacic's poles are not all rational).
* :class:`NumericalError` — a numerical computation could not reach the requested accuracy; ``reached``
  says how far it got (the command line exits 3).
* :class:`InternalError` — a derivation step met what cannot happen, or a documented precondition of an
  internal helper does not hold: a bug, reported as such.

The built-in bases stay what callers have caught: an :class:`InputError` is a ``ValueError`` and a
``TypeError``, the signals are ``ValueError``\\ s, a :class:`NumericalError` and an
:class:`InternalError` are ``RuntimeError``\\ s.  Python's own meanings are kept where they are the
contract: ``ZeroDivisionError`` for a division by zero in kovrod's exact arithmetic, ``NotImplementedError``
for a case a method does not implement, ``TypeError`` from a JSON ``default`` hook.

>>> issubclass(InputError, ValueError), issubclass(NotRational, NotApplicable), issubclass(NumericalError, KovrodError)
(True, True, True)
>>> NumericalError("step size underflow; raise dps", reached=2.5).reached
2.5
"""

from __future__ import annotations

from typing import Any


class KovrodError(Exception):
    """The base of every error kovrod raises on purpose."""


class InputError(KovrodError, ValueError, TypeError):
    """A user-supplied value is not acceptable; the message says what was expected.

    A ``ValueError`` and a ``TypeError``: the wrong kind of value is refused like a wrong value.
    """


class ZeroDenominator(InputError, ZeroDivisionError):
    """A denominator that is identically zero: the expression is defined nowhere.  A ``ZeroDivisionError``
    for kovrod's own arithmetic, and an :class:`InputError` when it reaches the user."""


class NotApplicable(KovrodError):
    """A method does not apply to this input: a signal its callers catch and answer otherwise (never a
    verdict by itself)."""


class NotRational(NotApplicable, ValueError):
    """The expression is not a rational function (with rational coefficients) of the given symbols."""


class NotSplit(NotApplicable, ValueError):
    """The poles of Kovacic's ``r`` are not all rational: this implementation does not apply."""


class NumericalError(KovrodError, RuntimeError):
    """A numerical computation (an integrator, a torsion solution, a departure estimate) could not deliver
    the requested accuracy; the message says what to change.

    ``reached`` is the arc length where it stopped (``None`` when it never started or has no arc length).
    """

    def __init__(self, message: str, reached: Any = None) -> None:
        super().__init__(message)
        self.reached = reached


class InternalError(KovrodError, RuntimeError):
    """What cannot happen: a derivation step whose premise failed, or a documented precondition of an
    internal helper that does not hold.  A bug in kovrod (or a caller of its internals), not bad input."""


__all__ = ["InputError", "InternalError", "KovrodError", "NotApplicable", "NotRational", "NotSplit", "NumericalError",
           "ZeroDenominator"]
