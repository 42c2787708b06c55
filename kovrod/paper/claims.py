"""The paper's printed equations, as claims (Goriely & Nizette, "Kovalevskaya rods and Kovalevskaya waves").

This is the only module where printed equations are typed in.  Each
:class:`Claim` holds the equation number, the LaTeX exactly as printed, a
sympy transcription of it, and the assumptions under which it is stated.
Nothing here is used to *derive* anything: the derivations live in their own
modules, and :mod:`kovrod.paper.audit` compares them with these claims.  A claim is
never edited to make a comparison agree.  :data:`CLAIMS` builds a claim's
transcription the first time the claim is asked for (a tag lookup builds one).

Notation of the transcriptions: ``dk1`` is ``k1'`` (derivative in arc length),
``k`` the Frenet curvature, ``dk``/``ddk`` its derivatives, ``phi`` the twist
angle, ``dphi`` its derivative, ``C1``... the paper's constants of the section.

>>> CLAIMS["4.1f"].expr
Eq(b*dk3 + k1*k2*(a - 1), 0)
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass
from typing import Any

import sympy as sp

from kovrod.core.symbols import (I1, I2, I3, X1, X2, X3, a, b, c, dg1, dg2, dg3, dgamma1, dgamma2, dgamma3, dk1, dk2,
                            dk3, dkappa1, dkappa2, dkappa3, g1, g2, g3, gamma1, gamma2, gamma3, k1, k2, k3, kappa1,
                            kappa2, kappa3, s)

# Symbols of the printed equations that are not state variables.
k, dk, ddk = sp.symbols("k dk ddk", real=True)
phi, dphi, tau, sigma = sp.symbols("phi dphi tau sigma", real=True)
C1, C2, C3, C4 = sp.symbols("C1 C2 C3 C4", real=True)
semi_A, semi_B = sp.symbols("A B", positive=True)
chi = sp.Symbol("chi", real=True)
# Body components of the travelling-wave quantities of section 5.
gt1, gt2, gt3, mt1, mt2, mt3 = sp.symbols("gt1 gt2 gt3 mt1 mt2 mt3", real=True)

KAPPA = sp.Matrix([kappa1, kappa2, kappa3])
GAMMA = sp.Matrix([gamma1, gamma2, gamma3])
INERTIA = sp.diag(I1, I2, I3)
CENTRE = sp.Matrix([X1, X2, X3])
_I = sp.I


@dataclass(frozen=True)
class Claim:
    """A printed equation: number, LaTeX as printed, transcription, assumptions."""

    number: str
    section: str
    printed: str
    expr: Any
    assumptions: str
    what: str


def _eq(lhs: Any, rhs: Any) -> sp.Eq:
    return sp.Eq(lhs, rhs, evaluate=False)


# A claim as typed in: its transcription is a function, called the first time the claim is asked for.
_Entry = tuple[str, str, str, Callable[[], Any], str, str]


def _claim(number: str, section: str, printed: str, build: Callable[[], Any], assumptions: str, what: str) -> _Entry:
    return (number, section, printed, build, assumptions, what)


class Claims(Mapping[str, Claim]):
    """The claims by number, in the paper's order; each is built (its transcription made) on first access.

    >>> claims = Claims([_claim("x", "1", "x = 1", lambda: sp.Integer(1), "none", "demo")])
    >>> "x" in claims, list(claims), claims["x"].expr
    (True, ['x'], 1)
    """

    def __init__(self, entries: Iterable[_Entry]) -> None:
        self._entries = {entry[0]: entry for entry in entries}
        self._built: dict[str, Claim] = {}

    def __getitem__(self, number: str) -> Claim:
        if number not in self._built:
            _, section, printed, build, assumptions, what = self._entries[number]
            self._built[number] = Claim(number, section, printed, build(), assumptions, what)
        return self._built[number]

    def __contains__(self, number: object) -> bool:
        return number in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(self._entries)

    def __len__(self) -> int:
        return len(self._entries)


_ROWS: list[_Entry] = [
    _claim("1.1a", "1.1", r"\mathbf{I}\dot{\boldsymbol{\kappa}} + \boldsymbol{\kappa} \times (\mathbf{I}\boldsymbol{\kappa}) = \mathbf{X} \times \boldsymbol{\gamma}",
          lambda: _eq(INERTIA * sp.Matrix([dkappa1, dkappa2, dkappa3]) + KAPPA.cross(INERTIA * KAPPA), CENTRE.cross(GAMMA)),
          "body frame of the rigid body; mg = 1", "Euler equations of the heavy top"),
    _claim("1.1b", "1.1", r"\dot{\boldsymbol{\gamma}} + \boldsymbol{\kappa} \times \boldsymbol{\gamma} = 0",
          lambda: _eq(sp.Matrix([dgamma1, dgamma2, dgamma3]) + KAPPA.cross(GAMMA), sp.zeros(3, 1)),
          "body frame of the rigid body", "Poisson equations"),
    _claim("1.2a", "1.1", r"C_1 = \boldsymbol{\gamma} \cdot \boldsymbol{\gamma} = 1",
          lambda: GAMMA.dot(GAMMA), "all I, X", "first integral of (1.1)"),
    _claim("1.2b", "1.1", r"C_2 = \frac{1}{2}(\mathbf{I}\boldsymbol{\kappa}) \cdot \boldsymbol{\kappa} + \mathbf{X} \cdot \boldsymbol{\gamma}",
          lambda: (INERTIA * KAPPA).dot(KAPPA) / 2 + CENTRE.dot(GAMMA), "all I, X", "first integral of (1.1)"),
    _claim("1.2c", "1.1", r"C_3 = (\mathbf{I}\boldsymbol{\kappa}) \cdot \boldsymbol{\gamma}",
          lambda: (INERTIA * KAPPA).dot(GAMMA), "all I, X", "first integral of (1.1)"),
    _claim("1.3", "1.1", r"C_4 = \boldsymbol{\kappa} \cdot \mathbf{X}",
          lambda: KAPPA.dot(CENTRE), "I1 = I2 = I3", "fourth integral, complete symmetric case"),
    _claim("1.4", "1.1", r"C_4 = (\mathbf{I}\boldsymbol{\kappa}) \cdot (\mathbf{I}\boldsymbol{\kappa})",
          lambda: (INERTIA * KAPPA).dot(INERTIA * KAPPA), "X = 0", "fourth integral, Euler-Poinsot"),
    _claim("1.5", "1.1", r"C_4 = \kappa_3", lambda: kappa3, "X1 = X2 = 0, I1 = I2", "fourth integral, Lagrange-Poisson"),
    _claim("1.6", "1.1",
          r"C_4 = \{(\kappa_1 + i\kappa_2)^2 + X_1(\gamma_1 + i\gamma_2)\} \{(\kappa_1 - i\kappa_2)^2 + X_1(\gamma_1 - i\gamma_2)\}",
          lambda: ((kappa1 + _I * kappa2) ** 2 + X1 * (gamma1 + _I * gamma2))
          * ((kappa1 - _I * kappa2) ** 2 + X1 * (gamma1 - _I * gamma2)),
          "I1 = I2 = 2 I3, X2 = X3 = 0", "Kovalevskaya's fourth integral"),
    _claim("2.2", "2.1", r"(k_1, k_2, k_3) = (k \sin \varphi, k \cos \varphi, \tau + \partial_s \varphi)",
          lambda: (k * sp.sin(phi), k * sp.cos(phi), tau + dphi),
          "phi: angle between d1 and the normal", "twist vector from curvature, torsion and twist angle"),
    _claim("2.10", "2.3", r"a = \frac{A^2}{B^2}, \quad b = \frac{1}{1 + \sigma} \frac{2a}{1 + a}",
          lambda: (semi_A**2 / semi_B**2, 2 * a / ((1 + sigma) * (1 + a))),
          "elliptic cross-section, semi-axes A < B, Poisson ratio sigma", "stiffness ratios of an ellipse"),
    _claim("3.1", "3.3",
          r"g = (\gamma_3, -\gamma_1, -\gamma_2),\ k = (\kappa_3, -\kappa_1, -\kappa_2),\ X = (0, 1, 0),\ I = (a, b, 1)",
          lambda: {"g": (gamma3, -gamma1, -gamma2), "k": (kappa3, -kappa1, -kappa2), "X": (0, 1, 0), "I": (a, b, 1)},
          "variation of the Kirchhoff analogy", "map from the rigid body to the rod"),
    _claim("3.2", "3.3", r"a = \frac{1}{2}, \quad b = 1", lambda: (sp.Rational(1, 2), sp.Integer(1)),
          "map (3.1)", "Kovalevskaya case for the rod"),
    _claim("3.2'", "3.3", r"a = b = 2", lambda: (sp.Integer(2), sp.Integer(2)),
          "map (3.1) with the roles of X1 and X2 swapped", "the other Kovalevskaya choice, outside 0 < a <= 1"),
    _claim("3.3a", "3.3", r"C_1 = k_1^2 + \frac{1}{2}k_2^2 + k_3^2 + 2g_3",
          lambda: k1**2 + k2**2 / 2 + k3**2 + 2 * g3, "a = 1/2, b = 1", "first integral"),
    _claim("3.3b", "3.3", r"C_2 = g_1^2 + g_2^2 + g_3^2", lambda: g1**2 + g2**2 + g3**2, "a = 1/2, b = 1", "first integral"),
    _claim("3.3c", "3.3", r"C_3 = k_1g_1 + \frac{1}{2}k_2g_2 + k_3g_3",
          lambda: k1 * g1 + k2 * g2 / 2 + k3 * g3, "a = 1/2, b = 1", "first integral"),
    _claim("3.3d", "3.3", r"C_4 = (k_3^2 - k_1^2 - 2g_3)^2 + (2k_1k_3 - 2g_1)^2",
          lambda: (k3**2 - k1**2 - 2 * g3) ** 2 + (2 * k1 * k3 - 2 * g1) ** 2, "a = 1/2, b = 1", "Kovalevskaya integral"),
    _claim("4.1a", "4", r"g_1' + k_2g_3 - k_3g_2 = 0", lambda: _eq(dg1 + k2 * g3 - k3 * g2, 0), "static", "force balance"),
    _claim("4.1b", "4", r"g_2' + k_3g_1 - k_1g_3 = 0", lambda: _eq(dg2 + k3 * g1 - k1 * g3, 0), "static", "force balance"),
    _claim("4.1c", "4", r"g_3' + k_1g_2 - k_2g_1 = 0", lambda: _eq(dg3 + k1 * g2 - k2 * g1, 0), "static", "force balance"),
    _claim("4.1d", "4", r"g_2 = k_1' + (b - a)k_3k_2", lambda: _eq(g2, dk1 + (b - a) * k3 * k2), "static", "moment balance"),
    _claim("4.1e", "4", r"g_1 = ak_2' + (b - 1)k_3k_1", lambda: _eq(g1, a * dk2 + (b - 1) * k3 * k1), "static", "moment balance"),
    _claim("4.1f", "4", r"bk_3' + (a - 1)k_1k_2 = 0", lambda: _eq(b * dk3 + (a - 1) * k1 * k2, 0), "static", "moment balance"),
    _claim("4.2", "4", r"bk_3' + (a - 1)k \cos(\varphi) \sin(\varphi) = 0",
          lambda: _eq(b * dk3 + (a - 1) * k * sp.cos(phi) * sp.sin(phi), 0), "k = (k sin phi, k cos phi, k3)", "twist equation"),
    _claim("4.3a", "4", r"g_1 = -ak'", lambda: _eq(g1, -a * dk), "phi = j pi, k3 = C1", "forces on the binormal branch"),
    _claim("4.3b", "4", r"g_2 = (b - a)kk_3", lambda: _eq(g2, (b - a) * k * k3), "phi = j pi, k3 = C1", "forces on the binormal branch"),
    _claim("4.3c", "4", r"g_3 = -\frac{k^2}{a} + aC_2", lambda: _eq(g3, -k**2 / a + a * C2),
          "phi = j pi, k3 = C1; C2 an integration constant", "forces on the binormal branch"),
    _claim("4.4", "4", r"(b - 2a)k_3k' = 0", lambda: _eq((b - 2 * a) * k3 * dk, 0), "phi = j pi", "compatibility condition"),
    _claim("4.5", "4", r"k'' = k(C_2 - C_1^2) - \frac{1}{2}k^3", lambda: _eq(ddk, k * (C2 - C1**2) - k**3 / 2),
          "phi = j pi, b = 2a, k3 = C1", "Duffing equation, binormal branch"),
    _claim("4.6", "4", r"k = 2\sqrt{C_2 - C_1^2} \operatorname{sech}\left(\sqrt{C_2 - C_1^2}s\right)",
          lambda: _eq(k, 2 * sp.sqrt(C2 - C1**2) * sp.sech(sp.sqrt(C2 - C1**2) * s)),
          "phi = j pi, b = 2a", "homoclinic orbit"),
    _claim("4.6'", "4", r"k'' = k(aC_2 - C_1^2) - \frac{1}{2}k^3", lambda: _eq(ddk, k * (a * C2 - C1**2) - k**3 / 2),
          "phi = pi/2 (mod pi), b = 2", "Duffing equation, normal branch"),
    _claim("4.4'", "4", r"b = 2", lambda: _eq(b, 2), "phi = pi/2 (mod pi)", "compatibility condition, normal branch"),
    _claim("4.1-list", "4.1",
          "1. Goryachev-Chaplygin a = 1/4, b = 1; 2. second case of Goryachev b = 16a(a-1)/(8a-9); "
          "3. N. Kowalewski b = 18a(a-1)/(9a-10); 4. second case of Chaplygin 4a = 9(2a-b)(2-b); "
          "5. Corlis and Field b = 16a(a-1)/(8a-9)",
          lambda: {
              "Goryachev-Chaplygin": (a - sp.Rational(1, 4), b - 1),
              "Goryachev II": (b - 16 * a * (a - 1) / (8 * a - 9),),
              "N. Kowalewski": (b - 18 * a * (a - 1) / (9 * a - 10),),
              "Chaplygin II": (4 * a - 9 * (2 * a - b) * (2 - b),),
              "Corlis-Field": (b - 16 * a * (a - 1) / (8 * a - 9),),
          },
          "Leimanis (1965) with the three choices of analogy", "integrable strips of section 4.1 (Fig. 6)"),
    _claim("5.1a", "5", r"\tilde{\mathbf{g}} = \mathbf{g} - c^2 \mathbf{d}_3", lambda: (g1, g2, g3 - c**2),
          "travelling wave chi = s - c t; body components", "shifted force"),
    _claim("5.1b", "5", r"\tilde{\mathbf{m}} = (1 - c^2) \mathbf{m} - (a + 1 - b) c^2 k_3 \mathbf{d}_3",
          lambda: ((1 - c**2) * k1, (1 - c**2) * a * k2, (1 - c**2) * b * k3 - (a + 1 - b) * c**2 * k3),
          "travelling wave; body components, m = (k1, a k2, b k3)", "modified moment"),
    _claim("5.2", "5", r"\partial_\chi \tilde{\mathbf{g}} = 0, \quad \partial_\chi \tilde{\mathbf{m}} + \mathbf{d}_3 \times \tilde{\mathbf{g}} = 0",
          lambda: "static Kirchhoff equations in chi for (g~, m~)", "travelling wave", "reduced equations"),
    _claim("5.3", "5", r"\tilde{\mathbf{m}} = (1 - c^2) [k_1 \mathbf{d}_1 + ak_2 \mathbf{d}_2] + [b - (a + 1)c^2] k_3 \mathbf{d}_3",
          lambda: ((1 - c**2) * k1, (1 - c**2) * a * k2, (b - (a + 1) * c**2) * k3),
          "travelling wave; body components", "effective constitutive law"),
    _claim("5-loc", "5", r"\tilde{b} = 2\tilde{a}, \text{ that is } 2b = a + 2c^2(a + 1)", lambda: _eq(2 * b, a + 2 * c**2 * (a + 1)),
          "travelling wave, binormal branch", "localization condition"),
    _claim("fig6", "4.1", "The equations are completely integrable only in the case of Kovalevskaya and Lagrange-Poisson",
          lambda: {"Kovalevskaya": (sp.Rational(1, 2), 1), "Lagrange-Poisson": (a - 1,)},
          "Fig. 6 caption", "complete integrability in the (a, b) plane"),
]

# Claims stated in the prose (definitions, conventions, units, remarks on special points).  Their
# numbers name the equation they accompany; the transcription is what the sentence asserts.
_M, _L, _T = sp.symbols("M L T", positive=True)
_ROWS += [
    _claim("2.6", "2.3", r"[L] = \sqrt{\frac{I_1}{\mathcal{A}}}, \quad [T] = \sqrt{\frac{\rho I_1}{E \mathcal{A}}}, \quad [m] = \rho \sqrt{\mathcal{A} I_1}",
          lambda: (_L, _T, _M), "I1 a second moment of area, A the area, rho a density, E a modulus",
          "length, time and mass scales"),
    _claim("2.7", "2.3", r"\partial_s \to \sqrt{\mathcal{A}/I_1}\, \partial_s,\ \mathbf{k} \to \sqrt{\mathcal{A}/I_1}\, \mathbf{k},\ \partial_t^2 \to \frac{E\mathcal{A}}{\rho I_1} \partial_t^2,\ \mathbf{g} \to E\mathcal{A}\mathbf{F},\ \mathbf{m} \to E\sqrt{\mathcal{A} I_1}\mathbf{m}",
          lambda: (1 / _L, 1 / _L, 1 / _T**2, _M * _L / _T**2, _M * _L**2 / _T**2), "units of the factors, in M, L, T",
          "the replacements make s, k, t, g, m dimensionless"),
    _claim("2.8-a", "2.3", r"a = \frac{I_1}{I_2} \text{ measures the asymmetry of the cross-section}", lambda: I1 / I2,
          "the sentence after (2.8); I1, I2 the principal moments of (2.4)", "definition of a"),
    _claim("2.9", "2.3", r"\text{$\mathbf{d}_1$, $\mathbf{d}_2$ oriented so that $I_1$, $I_2$ are the larger and smaller bending stiffnesses: } 0 < a \leq 1",
          lambda: sp.Le(a, 1, evaluate=False), "I1 >= I2 > 0", "which director carries which stiffness"),
    _claim("2.9-circle", "2.3", r"\text{the scaled radius of circular cross-sections is then equal to } 2", lambda: sp.Integer(2),
          "circular section (2.5), scales (2.6)", "scaled radius of a circle"),
    _claim("2.8-b", "2.3", r"b \leftrightarrow \mu J \text{ (scaled torsional stiffness, Table 1); (2.10) at } A = B\text{: } b = \frac{1}{1 + \sigma}",
          lambda: 1 / (1 + sigma), "circular section (2.5): J = 2 I1; mu = E/(2(1 + sigma))", "definition of b, circle"),
    _claim("3-table1", "3.3", r"\text{with the analogy of Table 1 the Kovalevskaya case corresponds to } (a = 1, b = 2)",
          lambda: (sp.Integer(1), sp.Integer(2)), "Table 1: EI1, EI2, mu J <-> I1, I2, I3; Kovalevskaya I1 = I2 = 2 I3",
          "Kovalevskaya under Kirchhoff's analogy"),
    _claim("4-meet", "4", r"\text{the two lines meet at the point } a = 1, b = 2 \text{ which is also a Kovalevskaya point}",
          lambda: (sp.Integer(1), sp.Integer(2)), "b = 2a and b = 2 (section 4; also section 6)", "a remark on a special point"),
]

CLAIMS: Claims = Claims(_ROWS)

__all__ = ["CLAIMS", "Claim", "Claims"]
