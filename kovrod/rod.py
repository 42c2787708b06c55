"""A rod you can ask questions: ``Rod(a, b)``, validated once, exact, immutable and hashable.

``Rod`` is the user's door into the toolkit: it parses its stiffness ratios
once (exact rationals, or the symbols ``a``, ``b`` where omitted) into its model
(:class:`kovrod.models.static.StaticRod`, ``Rod.model``) and hands that model to
the analyses, so caches keyed on the model hit.

>>> rod = Rod("1/2", 1)
>>> rod, rod.system.divergence()
(Rod(a=1/2, b=1), 0)
>>> Rod(2, 2).folded() == rod
True
>>> sorted(rod.casimirs)
['m.g', '|g|^2']
>>> len({Rod("0.5", 1), rod})
1
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import sympy as sp

from kovrod.core.params import Exact, Param, fold
from kovrod.core.errors import InputError
from kovrod.core.params import count as whole_number, exact, weight as checked_weight
from kovrod.core.symbols import a as A_SYMBOL
from kovrod.core.symbols import b as B_SYMBOL
from kovrod.models.static import StaticRod
from kovrod.report.model import Query

if TYPE_CHECKING:
    import numpy as np

    from kovrod.analysis.proved import Integral
    from kovrod.numeric import Solution
    from kovrod.report.model import Report
    from kovrod.analysis.shape import RodShape
    from kovrod.core.system import System

#: The most orbits :meth:`Rod.chaos` integrates in one call (the benchmarks' batch of 4096 trajectories).
MAX_ORBITS = 4096


@dataclass(frozen=True, init=False)
class Rod:
    """The static Kirchhoff rod with stiffness ratios ``(a, b)`` (bending ``1, a``, twisting ``b``).

    ``origin`` says where the numbers came from (e.g. a cross-section); it
    does not enter equality or the hash.  ``model`` is the parsed
    :class:`~kovrod.models.static.StaticRod` every question is asked of; a ``Rod``
    holds exact numbers or the symbols themselves (no expressions such as ``2 a``).

    >>> Rod("0.25").model
    StaticRod(a=1/4, b=b)
    """

    a: Param
    b: Param
    origin: str = field(default="", compare=False)
    model: StaticRod = field(default=None, compare=False, repr=False)  # type: ignore[assignment]

    def __init__(self, a: Exact | sp.Expr | None = None, b: Exact | sp.Expr | None = None, *, origin: str = "") -> None:
        model = StaticRod(a, b)
        for name, value, symbol in (("a", model.a, A_SYMBOL), ("b", model.b, B_SYMBOL)):
            if not (value.is_Rational or value == symbol):
                raise InputError(f"{name} must be an exact number or omitted (symbolic), got {value}")
        object.__setattr__(self, "a", model.a)
        object.__setattr__(self, "b", model.b)
        object.__setattr__(self, "origin", origin)
        object.__setattr__(self, "model", model)

    def __repr__(self) -> str:
        return f"Rod(a={self.a}, b={self.b})"

    # ------------------------------------------------------------ what the rod is

    @property
    def exact_point(self) -> bool:
        """True when both ratios are numbers (not symbolic)."""
        return self.model.exact_point

    @property
    def system(self) -> System:
        """The derived static system in ``(k1, k2, k3, g1, g2, g3)`` (:func:`kovrod.models.kirchhoff.static_system`)."""
        return self.model.system

    @property
    def hamiltonian(self) -> sp.Expr:
        """``H = m.k / 2 + g3`` on e(3)* (:func:`kovrod.models.poisson.hamiltonian`)."""
        return self.model.hamiltonian

    @property
    def casimirs(self) -> dict[str, sp.Expr]:
        """The Casimirs ``|g|^2`` and ``m.g`` of the Lie–Poisson bracket."""
        return self.model.casimirs

    def folded(self) -> Rod:
        """The same rod in the fundamental domain ``0 < a <= 1`` (swap d1 and d2: ``(a, b) -> (1/a, b/a)``).

        With ``b`` symbolic and ``a > 1`` the folded twisting ratio is ``b/a`` in this rod's ``b``, which a
        ``Rod`` cannot hold (its ``b`` is a free symbol, and reusing the name would rename silently):
        that case is refused, and :func:`kovrod.core.params.fold` gives the folded ratios as expressions.

        >>> Rod(4, 1).folded()
        Rod(a=1/4, b=1/4)
        >>> Rod("1/2").folded()
        Rod(a=1/2, b=b)
        """
        if not self.a.is_Rational:
            raise InputError("folding into 0 < a <= 1 needs a numeric a")
        if self.b.is_Rational or self.a <= 1:
            return Rod(*fold(self.a, self.b), origin=self.origin)
        folded_a, folded_b = fold(self.a, self.b)
        raise InputError(f"{self!r} folds to a = {folded_a}, b = {folded_b} (this rod's b divided by {self.a}), "
                         "which is no Rod with a free b: give b a value, or take the expressions from "
                         f"kovrod.core.params.fold({self.a}, None)")

    # ------------------------------------------------------------ questions

    def integrals(self, weight: int = 4) -> list[Integral]:
        """The known integrals (H and the Casimirs) and those the exact search finds up to ``weight``, each proved.

        At a point or on a line; with both ratios symbolic only the known ones.

        >>> {f.name: str(f.expression) for f in Rod(1, "1/3").integrals(1)}["F1"]
        'k3'
        """
        from kovrod.analysis.proved import known

        weight = checked_weight(weight, self.exact_point)
        out = known(self.model)
        if not (self.a.is_Rational or self.b.is_Rational):
            return out  # over the whole plane the extra integrals are conditions: see search.search or classify
        return out + self.search(weight)

    def search(self, weight: int = 4) -> list[Integral]:
        """Integrals up to ``weight`` beyond the products of the known ones (whole space, then on ``m.g = 0``).

        Needs a numeric point or a line (one ratio symbolic).

        >>> {f.name: f.level for f in Rod("1/4", 1).search(3)}
        {'L1': 'm.g = 0'}
        """
        from kovrod.analysis.proved import found

        return found(self.model, weight)

    def place(self) -> Any:
        """The exact place of :mod:`kovrod.analysis.search` for this rod: a point, or a line when one ratio is symbolic."""
        from kovrod.analysis.proved import place

        return place(self.model)

    def exponents(self) -> list[Any]:
        """The balances and their Kovalevskaya exponents (:func:`kovrod.analysis.painleve.balances`)."""
        from kovrod.analysis.painleve import balances

        return balances(self.model)

    def twistless(self) -> Report:
        """The twistless branches of this rod, their Duffing reduction and solutions (target ``twistless``)."""
        from kovrod.targets import tagged
        from kovrod.targets.twistless import report

        return tagged(report(self.query()))

    def wave(self, c: Exact | None = None) -> Report:
        """Travelling waves of speed ``c`` (symbolic when omitted) on this rod (target ``waves``).

        The report's ``stability(nu, tau)`` asks for the spectral stability of the sech wave of the
        branch ``(a, b, c)`` lies on (:func:`kovrod.analysis.stability.stability`).
        """
        from kovrod.targets import tagged
        from kovrod.targets.waves import report

        return tagged(report(Query(self.query().a, self.query().b, c)))

    def classify(self, **options: Any) -> Report:
        """One verdict with its evidence (:func:`kovrod.targets.classify.classify`)."""
        from kovrod.targets import tagged
        from kovrod.targets.classify import classify

        return tagged(classify(self.model, **options))

    def query(self) -> Any:
        """The :class:`kovrod.report.model.Query` of this rod (``None`` where symbolic)."""

        return Query(self.a if self.a.is_Rational else None, self.b if self.b.is_Rational else None)

    def _numbers(self) -> tuple[float, float]:
        if not self.exact_point:
            raise InputError("a numerical integration needs numbers for a and b")
        return float(self.a), float(self.b)

    def chaos(self, count: int = 8, *, levels: Any = None, **options: Any) -> Any:
        """MEGNO and FLI of ``count`` orbits on one level of the integrals (:func:`kovrod.analysis.chaos.chaos_indicators`)."""
        from kovrod.analysis.chaos import Levels, sampled_orbits

        whole_number(count, "count (the number of orbits)", 1, MAX_ORBITS)
        return sampled_orbits(self.model, count, levels or Levels(), **options)[1]

    def orbit(self, x0: Any, s_end: Any, dps: int | None = None, samples: int = 201, **options: Any) -> Orbit:
        """Integrate from ``x0`` (``k1..g3``) over ``[0, s_end]``; ``samples`` equally spaced outputs.

        The integrals ``H``, ``|g|^2``, ``m.g`` are monitored (``Solution.drift``); ``options`` go to
        :func:`kovrod.numeric.integrate` (``tol``, ``method``, ``time_budget``, ...).

        >>> orbit = Rod("1/2", 1).orbit([1, 0, 0, 0, 0, 1], 2.0)
        >>> bool(orbit.solution.drift["H"] < 1e-12)
        True
        """
        import numpy as np

        from kovrod.numeric import integrate

        self._numbers()
        try:
            s_end = exact(s_end) if isinstance(s_end, str) else s_end
            float(s_end)
        except (TypeError, ValueError) as error:
            raise InputError(f"s_end must be a number of arc length such as 10.0 or '10' ({error})") from None
        if dps is None:
            s_eval = np.linspace(0.0, float(s_end), samples)
        else:
            end = exact(s_end)
            s_eval = [end * i / (samples - 1) for i in range(samples)]
        x0 = tuple(x0)
        start = _doubles(x0) if dps is None else list(x0)
        integrals = {"H": self.hamiltonian, **self.casimirs}
        solution = integrate(self.system, start, s_end, s_eval=s_eval, dps=dps, integrals=integrals, **options)
        return Orbit(self, x0, s_end, dps, solution, dict(options))

    @classmethod
    def from_section(cls, section: tuple[str, Exact], poisson_ratio: Exact) -> Rod:
        """The rod of a cross-section ``(family, shape)`` of :mod:`kovrod.models.sections` at a Poisson ratio.

        The shape and the Poisson ratio are exact numbers (floats are refused, as ``Rod`` refuses them;
        ``"0.3"`` is exactly 3/10).  The ratios are the section's own exact rationals
        (:attr:`kovrod.models.sections.Section.ratios`): exact for the ellipse (the derived (2.10)) and for the
        rectangle's ``a = aspect^2``; a numerical ratio is the decimal its stated error warrants, and
        ``origin`` says so.

        >>> Rod.from_section(("ellipse", "1/2"), "1/4")
        Rod(a=1/4, b=8/25)
        """
        from kovrod.models.sections import FAMILIES

        if not (isinstance(section, (tuple, list)) and len(section) == 2):
            raise InputError(f"section must be a pair (family, shape) such as ('ellipse', '1/2'), got {section!r}; "
                             "the Poisson ratio is the second argument")
        family, shape = section
        if family not in FAMILIES:
            raise InputError(f"unknown cross-section {family!r}; expected one of: " + ", ".join(FAMILIES))
        computed = FAMILIES[family][0](exact(shape), exact(poisson_ratio))
        how = ("exact" if computed.exact else
               f"b = {computed.b!r} (error <= {computed.b_error:.1e}), as the decimal that error warrants")
        return cls(*computed.ratios, origin=f"{family} {shape}, Poisson ratio {poisson_ratio}: {how}")

    # ------------------------------------------------------------ display

    def known(self) -> list[str]:
        """The catalogue's cases (:mod:`kovrod.analysis.cases`) through this rod (on its line; in the plane), with sources.

        >>> Rod("1/2", 1).known()[0].startswith("Kovalevskaya")
        True
        """
        from kovrod.analysis.classify import _on_line, known_set

        if not self.exact_point:
            pieces = known_set() if not (self.a.is_Rational or self.b.is_Rational) else _on_line(self.model)
            return [f"{p['case']} at {p.get('where', str(p['condition']) + ' = 0')} ({p['integrability']}; "
                    f"{p['source']})" for p in pieces]
        here = self.folded()
        return [f"{piece['case']} ({piece['integrability']}; {piece['source']})" for piece in known_set()
                if piece["condition"].xreplace({A_SYMBOL: here.a, B_SYMBOL: here.b}) == 0]

    def _repr_latex_(self) -> str:
        """Jupyter display: the parameters, the derived system, H, and the catalogue's cases through the point."""
        from kovrod.report.latex import escape, tex

        rows = " \\\\ ".join(f"{tex(x)}' &= {tex(f)}" for x, f in zip(self.system.variables, self.system.rhs))
        known = escape("; ".join(self.known()) or "no case of the catalogue")
        return (f"$\\text{{Rod}}(a = {tex(self.a)},\\ b = {tex(self.b)})$: "
                f"$\\begin{{aligned}}{rows}\\end{{aligned}}$, $H = {tex(self.hamiltonian)}$; known: {known}")


def _doubles(values: Sequence[Any]) -> list[float]:
    """Start values for double precision: exact text (``"1/5"``) converted exactly, then rounded once."""

    return [float(exact(v)) if isinstance(v, str) else float(v) for v in values]


@dataclass(frozen=True)
class Orbit:
    """A numerical orbit of a :class:`Rod`: the :class:`~kovrod.numeric.Solution` and how it was made."""

    rod: Rod
    x0: tuple[Any, ...]
    s_end: Any
    dps: int | None
    solution: Solution
    options: dict[str, Any] = field(default_factory=dict, compare=False)

    def __repr__(self) -> str:
        precision = "double precision" if self.dps is None else f"{self.dps} digits"
        return f"<Orbit of {self.rod!r} over s in [0, {self.s_end}], {precision}, {self.solution.steps} steps>"

    def twist(self, s: Any) -> np.ndarray:
        """``k(s)`` in body components at any arc lengths, from the integrator's own solution (dense output).

        At the orbit's precision: float64 for a double orbit; for a ``dps``-digit orbit the arc lengths are
        taken exactly (``mpf``, ints, strings such as ``"1/10"``) and ``k`` is an object array of ``mpf``.
        """
        import mpmath
        import numpy as np

        from kovrod.numeric import exact_mpf, integrate

        options = {k: v for k, v in self.options.items() if k in ("tol", "method", "max_steps", "time_budget")}
        if self.dps is None:
            s, start = np.asarray(s, dtype=float), _doubles(self.x0)
        else:
            with mpmath.workdps(self.dps):
                s = np.array([exact_mpf(v, "an arc length") for v in np.ravel(np.asarray(s, dtype=object))],
                             dtype=object)
            start = list(self.x0)
        order = np.argsort(s)
        solution = integrate(self.rod.system, start, s[order][-1], s_eval=list(s[order]), dps=self.dps, **options)
        out = np.empty((len(s), 3), dtype=s.dtype)
        out[order] = np.asarray(solution.x, dtype=s.dtype)[:, :3]
        return out

    def shape(self, spacing: float | None = None) -> RodShape:
        """Centreline and material frame, placed with the (constant) force along ``+z``, at the orbit's precision.

        The frame is integrated by fourth-order Magnus steps whose Gauss-point
        twists come from the orbit's integrator (not an interpolation between
        samples), so the shape converges at the Magnus order 4 in ``spacing``
        (default: the orbit's output spacing).  A ``dps``-digit orbit gives a
        ``dps``-digit shape (mpmath Magnus steps; ``RodShape.dps`` says so), a
        double orbit a float64 one.
        """
        import mpmath
        import numpy as np

        from kovrod.numeric import exact_mpf
        from kovrod.analysis.shape import grid, reconstruct

        end = float(self.s_end) if self.dps is None else exact(self.s_end)  # a dps orbit's end is exact ("1/2")
        arcs = grid(0.0, float(end), spacing or float(end) / 200)
        if self.dps is None:
            force = _doubles(self.x0)[3:]
        else:
            arcs = [end * i / (len(arcs) - 1) for i in range(len(arcs))]
            with mpmath.workdps(self.dps):
                force = np.array([exact_mpf(v, "x0") for v in self.x0[3:]], dtype=object)
        return reconstruct(self.twist, arcs, dps=self.dps).hung(force, [0.0, 0.0, 1.0])

__all__ = ["MAX_ORBITS", "Orbit", "Rod"]
