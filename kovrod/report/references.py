"""What to cite: the references behind the methods each target uses, as data, and their BibTeX.

Every target rests on the paper it derives (Goriely & Nizette) and on the
software that decides its verdicts (SymPy, python-flint/FLINT, mpmath); the
methods a target adds bring their own references (:data:`METHODS`).  Only
what is certain is given: authors, title, journal or publisher, year (and a
volume where it is part of how the work is known); no page numbers or DOIs
from memory.

>>> tuple(reference.key for reference in cite("nonintegrability"))[:2]
('goriely2000kovalevskaya', 'moralesruiz1999differential')
>>> print(bibtex(["static"]).splitlines()[0])
@article{goriely2000kovalevskaya,
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

from kovrod.core.errors import InputError


@dataclass(frozen=True)
class Reference:
    """One work: its BibTeX key and entry type, and its fields in the order they are written."""

    key: str
    kind: str
    fields: tuple[tuple[str, str], ...]

    def bibtex(self) -> str:
        """The BibTeX entry (values in braces; LaTeX accents as BibTeX writes them)."""
        body = ",\n".join(f"  {name} = {{{value}}}" for name, value in self.fields)
        return f"@{self.kind}{{{self.key},\n{body}\n}}\n"


def _ref(key: str, kind: str, **fields: str) -> Reference:
    return Reference(key, kind, tuple(fields.items()))


REFERENCES: dict[str, Reference] = {r.key: r for r in (
    _ref("goriely2000kovalevskaya", "article", author="Goriely, Alain and Nizette, Michel",
         title="Kovalevskaya rods and {K}ovalevskaya waves", journal="Regular and Chaotic Dynamics", volume="5",
         year="2000"),
    _ref("moralesruiz1999differential", "book", author="Morales-Ruiz, Juan J.",
         title="Differential {G}alois Theory and Non-Integrability of {H}amiltonian Systems",
         series="Progress in Mathematics", volume="179", publisher="Birkh{\\\"a}user", address="Basel", year="1999"),
    _ref("kimura1969riemann", "article", author="Kimura, Tosihusa",
         title="On {R}iemann's equations which are solvable by quadratures", journal="Funkcialaj Ekvacioj",
         volume="12", year="1969"),
    _ref("kovacic1986algorithm", "article", author="Kovacic, Jerald J.",
         title="An algorithm for solving second order linear homogeneous differential equations",
         journal="Journal of Symbolic Computation", volume="2", year="1986"),
    _ref("maciejewski2005heavytop", "article", author="Maciejewski, Andrzej J. and Przybylska, Maria",
         title="Differential {G}alois approach to the non-integrability of the heavy top problem",
         journal="Annales de la Facult{\\'e} des Sciences de Toulouse. Math{\\'e}matiques", volume="14", year="2005"),
    _ref("ablowitz1980connection", "article", author="Ablowitz, Mark J. and Ramani, A. and Segur, Harvey",
         title="A connection between nonlinear evolution equations and ordinary differential equations of "
               "{P}-type. {I}", journal="Journal of Mathematical Physics", volume="21", year="1980"),
    _ref("yoshida1983necessary", "article", author="Yoshida, Haruo",
         title="Necessary condition for the existence of algebraic first integrals. {I}. {K}owalevski's exponents",
         journal="Celestial Mechanics", volume="31", year="1983"),
    _ref("kowalevski1889probleme", "article", author="Kowalevski, Sophie",
         title="Sur le probl{\\`e}me de la rotation d'un corps solide autour d'un point fixe",
         journal="Acta Mathematica", volume="12", year="1889"),
    _ref("leimanis1965general", "book", author="Leimanis, Eugene",
         title="The General Problem of the Motion of Coupled Rigid Bodies about a Fixed Point",
         publisher="Springer", year="1965"),
    _ref("cincotta2000megno", "article", author="Cincotta, Pablo M. and Sim{\\'o}, Carles",
         title="Simple tools to study global dynamics in non-axisymmetric galactic potentials -- {I}",
         journal="Astronomy and Astrophysics Supplement Series", volume="147", year="2000"),
    _ref("biscani2021heyoka", "article", author="Biscani, Francesco and Izzo, Dario",
         title="Revisiting high-order {T}aylor methods for astrodynamics and celestial mechanics",
         journal="Monthly Notices of the Royal Astronomical Society", volume="504", year="2021"),
    _ref("meurer2017sympy", "article", author="Meurer, Aaron and others", title="{SymPy}: symbolic computing in "
         "{P}ython", journal="PeerJ Computer Science", volume="3", year="2017"),
    _ref("flint", "misc", author="{The FLINT team}", title="{FLINT}: {F}ast {L}ibrary for {N}umber {T}heory",
         note="used through python-flint, https://github.com/flintlib/python-flint", url="https://flintlib.org"),
    _ref("mpmath", "misc", author="{The mpmath development team}",
         title="mpmath: a {P}ython library for arbitrary-precision floating-point arithmetic",
         url="https://mpmath.org"),
    _ref("trefethen2000spectral", "book", author="Trefethen, Lloyd N.", title="Spectral Methods in {MATLAB}",
         publisher="SIAM", address="Philadelphia", year="2000"),
    _ref("virtanen2020scipy", "article", author="Virtanen, Pauli and others",
         title="{SciPy} 1.0: fundamental algorithms for scientific computing in {P}ython", journal="Nature Methods",
         volume="17", year="2020"),
    _ref("harris2020numpy", "article", author="Harris, Charles R. and others", title="Array programming with {N}um{P}y",
         journal="Nature", volume="585", year="2020"),
)}

# Every target: the paper and the software that decides and witnesses its verdicts.
ALWAYS = ("goriely2000kovalevskaya", "meurer2017sympy", "flint", "mpmath")
_GALOIS = ("moralesruiz1999differential", "kimura1969riemann", "kovacic1986algorithm", "maciejewski2005heavytop")
_EXPONENTS = ("ablowitz1980connection", "kowalevski1889probleme", "yoshida1983necessary")
_MEGNO = ("cincotta2000megno", "biscani2021heyoka", "harris2020numpy")

# target -> the references its methods add to :data:`ALWAYS`.
METHODS: dict[str, tuple[str, ...]] = {
    "static": (), "audit": (), "integrals": ("kowalevski1889probleme",), "twistless": (), "waves": (),
    "cases": ("leimanis1965general", "kowalevski1889probleme"), "search": (), "painleve": _EXPONENTS,
    "chaos": _MEGNO, "numeric": ("harris2020numpy",), "classify": _EXPONENTS + _GALOIS + _MEGNO,
    "nonintegrability": _GALOIS,
    "stability": ("trefethen2000spectral", "virtanen2020scipy", "harris2020numpy"),
}


def cite(*targets: str) -> list[Reference]:
    """The references behind the targets' methods, each once: the paper first, then in the order of use.

    >>> [r.key for r in cite("painleve")]  # doctest: +NORMALIZE_WHITESPACE
    ['goriely2000kovalevskaya', 'ablowitz1980connection', 'kowalevski1889probleme', 'yoshida1983necessary',
     'meurer2017sympy', 'flint', 'mpmath']
    """
    unknown = [t for t in targets if t not in METHODS]
    if unknown:
        raise InputError(f"cannot cite unknown target {unknown[0]!r}; pass one of: {', '.join(METHODS)}")
    keys = [ALWAYS[0], *(key for target in targets for key in METHODS[target]), *ALWAYS[1:]]
    return [REFERENCES[key] for key in dict.fromkeys(keys)]


def bibtex(targets: Iterable[str]) -> str:
    """The BibTeX entries of :func:`cite` for ``targets``, separated by blank lines."""
    return "\n".join(reference.bibtex() for reference in cite(*targets))


__all__ = ["ALWAYS", "METHODS", "REFERENCES", "Reference", "bibtex", "cite"]
