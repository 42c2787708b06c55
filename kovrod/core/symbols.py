"""The symbols every module shares, so that expressions from different modules meet.

Names follow the paper: the twist vector ``k = (k1, k2, k3)`` and the force
``g = (g1, g2, g3)`` in the director frame, the stiffness ratios ``a`` and
``b``, the wave speed ``c`` and the arc length ``s``.  A pre-curved rod's intrinsic
curvature and twist ``k0 = (k01, k02, k03)`` (the issue's ``(kappa1, kappa2, tau0)``;
``kappa`` names the rigid body's angular velocity here) are components of ``k``
in the unstressed rod, so they have ``k``'s names with a 0.

>>> from kovrod.core.symbols import K, G, STATE
>>> STATE
(k1, k2, k3, g1, g2, g3)
"""

from __future__ import annotations

import sympy as sp

k1, k2, k3 = sp.symbols("k1 k2 k3", real=True)
g1, g2, g3 = sp.symbols("g1 g2 g3", real=True)
a, b = sp.symbols("a b", positive=True)
c = sp.Symbol("c", real=True)
k01, k02, k03 = sp.symbols("k01 k02 k03", real=True)
s = sp.Symbol("s", real=True)

# Derivatives with respect to arc length, as plain symbols (for balance equations).
dk1, dk2, dk3 = sp.symbols("dk1 dk2 dk3", real=True)
dg1, dg2, dg3 = sp.symbols("dg1 dg2 dg3", real=True)

# The heavy rigid body (Euler-Poisson): angular velocity, vertical, their rates, moments, centre of mass.
kappa1, kappa2, kappa3 = sp.symbols("kappa1 kappa2 kappa3", real=True)
gamma1, gamma2, gamma3 = sp.symbols("gamma1 gamma2 gamma3", real=True)
dkappa1, dkappa2, dkappa3 = sp.symbols("dkappa1 dkappa2 dkappa3", real=True)
dgamma1, dgamma2, dgamma3 = sp.symbols("dgamma1 dgamma2 dgamma3", real=True)
I1, I2, I3 = sp.symbols("I1 I2 I3", positive=True)
X1, X2, X3 = sp.symbols("X1 X2 X3", real=True)

K = (k1, k2, k3)
K0 = (k01, k02, k03)
G = (g1, g2, g3)
STATE = K + G
DK = (dk1, dk2, dk3)
DG = (dg1, dg2, dg3)
DSTATE = DK + DG
KAPPA = (kappa1, kappa2, kappa3)
GAMMA = (gamma1, gamma2, gamma3)
MOMENTS = (I1, I2, I3)
CENTRE = (X1, X2, X3)

__all__ = ["CENTRE", "DG", "DK", "DSTATE", "G", "GAMMA", "I1", "I2", "I3", "K", "K0", "KAPPA", "MOMENTS", "STATE",
           "X1", "X2", "X3", "dgamma1", "dgamma2", "dgamma3", "dkappa1", "dkappa2", "dkappa3",
           "gamma1", "gamma2", "gamma3", "kappa1", "kappa2", "kappa3", "dg1", "dg2", "dg3", "dk1", "dk2", "dk3", "a", "b", "c", "g1", "g2", "g3", "k01", "k02", "k03", "k1", "k2", "k3", "s"]
