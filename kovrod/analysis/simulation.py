"""The independent witness of :mod:`kovrod.analysis.stability`: the full nonlinear rod in PyElastica (``kovrod[sim]``).

A Cosserat rod of PyElastica (``pyelastica``, not kovrod's code: its own discretisation, its own
time stepper) is set up with the toolkit's units -- mass per length 1, rotational inertia
``diag(1, a, 1 + a)``, bending and twisting stiffness ``diag(1, a, b)`` -- and nearly inextensible and
unshearable (stiffness ``stiff`` for stretch and both shears).  Its initial data are the sech wave's
closed form (:func:`kovrod.analysis.waves.sech_wave`) at ``t = 0``: centreline on the nodes, directors on the
elements (``d3`` the chord, ``d1`` the closed form's projected off it), velocity ``v = -c d3``, spin
``w = -c k`` (:func:`kovrod.analysis.waves.ansatz`).  The far field's tension ``T`` and twisting moment ``b tau``
are applied at both ends, so the straight rod there is an equilibrium of the simulator as well.

The departure from the travelling wave is ``|k(s, t) - k0(s - c t)|`` (max over the central part of the
rod, ``k`` PyElastica's curvature on its Voronoi points).  Besides the discretisation's own error
(``O(ds^2)``, a few ``1e-3`` after the first transients), a small spin ``kick sech(s -+ 1)`` about ``d1`` and
``d2``, off the pulse's centre, breaks the wave's symmetry: the static rods' unstable mode is not excited by a
symmetric error.  The growth rate is the least-squares slope of ``log`` of the departure over the last
``span`` time units before it leaves the linear regime (``> window``) or the run ends.

Example (a few seconds): ``simulate(Wave.on_branch("1/2", "1/2", "normal")).growth_rate`` is about 0.3.
"""

from __future__ import annotations

import contextlib
import io
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from kovrod.core.errors import InputError

if TYPE_CHECKING:
    import numpy as np

    from kovrod.analysis.stability import Wave

INSTALL = "the simulation needs PyElastica: pip install 'kovrod[sim]' (or pip install pyelastica)"


def available() -> bool:
    """Whether PyElastica can be imported.

    >>> isinstance(available(), bool)
    True
    """
    try:
        import elastica  # noqa: F401
    except ImportError:
        return False
    return True


@dataclass(frozen=True)
class Simulation:
    """A PyElastica run from the wave's initial data: sample times, the departure from the wave, the fitted
    rate, the time window it was fitted on, the discretisation and the CPU seconds."""

    times: np.ndarray = field(repr=False)
    departure: np.ndarray = field(repr=False)
    growth_rate: float
    fitted: tuple[float, float]
    elements: int
    length: float
    step: float
    seconds: float


def _closed_form(wave: Wave) -> Callable[[np.ndarray], dict[str, np.ndarray]]:
    """Numerical position, directors ``(d1, d2, d3)`` and twist ``k`` of the wave, as functions of ``chi``
    (directors as in :func:`kovrod.analysis.waves.sech_wave`: ``d1 = N`` on the binormal branch, ``d1 = B`` on the normal)."""
    import numpy as np
    import sympy as sp

    from kovrod.analysis.waves import chi

    form = wave.closed_form()
    exprs = [*form["position"], *form["tangent"], *form["bend"], form["curvature"][0], *form["twist"]]
    f = sp.lambdify(chi, exprs, "numpy")

    def evaluate(x: np.ndarray) -> dict[str, np.ndarray]:
        values = np.array([np.broadcast_to(np.asarray(v, dtype=float), x.shape) for v in f(x)])
        position, tangent, bend, curvature, twist = values[0:3], values[3:6], values[6:9], values[9], values[10:13]
        normal = bend / curvature
        binormal = np.cross(tangent, normal, axis=0)
        d1, d2 = (normal, binormal) if wave.branch == "binormal" else (binormal, -normal)
        return {"position": position, "d1": d1, "d2": d2, "d3": tangent, "twist": twist}
    return evaluate


def simulate(wave: Wave, t_end: float = 24.0, *, length: float = 60.0, elements: int = 600, stiff: float = 1e3,
             step: float | None = None, kick: float = 1e-4, span: float = 6.0, window: float = 0.2,
             samples: int = 96) -> Simulation:
    """Run PyElastica from the wave's initial data on ``[-length/2, length/2]`` up to ``t_end``; fit the growth.

    ``step`` defaults to a third of the axial CFL limit ``ds / sqrt(stiff)`` (PositionVerlet).  Raises
    :class:`InputError` without PyElastica (:data:`INSTALL`) or for a rod too short for the pulse's travel.

    >>> from kovrod.analysis.stability import Wave
    >>> simulate(Wave.on_branch("1/2", "1/2", "binormal"), t_end=30, length=20)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    kovrod.core.errors.InputError: the pulse travels c t_end = 15.0 ...
    """
    import numpy as np

    travel = float(wave.c) * t_end
    if travel + 12.0 > length / 2:
        raise InputError(f"the pulse travels c t_end = {travel} along the rod: give length > {2 * (travel + 12.0)} "
                         f"(got {length}) so that it stays away from the ends")
    if not available():
        raise InputError(INSTALL)
    import elastica as ea

    start = time.process_time()
    a_float, b_float, c_float = (float(x) for x in (*wave.model.stiffness, wave.c))
    tau_inf, tension = (float(x) for x in wave.far_field())
    ds = length / elements
    nodes = -length / 2 + ds * np.arange(elements + 1)
    centres = 0.5 * (nodes[1:] + nodes[:-1])
    closed = _closed_form(wave)
    position = closed(nodes)["position"]
    chord = np.diff(position, axis=1)
    d3 = chord / np.linalg.norm(chord, axis=0)
    at_centres = closed(centres)
    d1 = at_centres["d1"] - np.sum(at_centres["d1"] * d3, axis=0) * d3
    d1 /= np.linalg.norm(d1, axis=0)
    d2 = np.cross(d3, d1, axis=0)
    directors = np.stack([d1, d2, d3])  # rows d1, d2, d3 of each element: PyElastica's Q

    radius = 0.1  # only through the area: density 1/A makes the mass per length 1
    rod = ea.CosseratRod.straight_rod(elements, position[:, 0], d3[:, 0], d1[:, 0], length, radius,
                                      1 / (np.pi * radius**2), youngs_modulus=1.0, shear_modulus=1.0,
                                      position=position, directors=directors)
    lengths = rod.rest_lengths
    for i, value in enumerate((1.0, a_float, 1 + a_float)):
        rod.mass_second_moment_of_inertia[i, i, :] = value * lengths
        rod.inv_mass_second_moment_of_inertia[i, i, :] = 1 / (value * lengths)
    for i, value in enumerate((1.0, a_float, b_float)):
        rod.bend_matrix[i, i, :] = value
    for i in range(3):
        rod.shear_matrix[i, i, :] = stiff
    rod.velocity_collection[:] = -c_float * closed(nodes)["d3"]
    rod.omega_collection[:] = -c_float * at_centres["twist"]
    rod.omega_collection[0] += kick / np.cosh(centres + 1)
    rod.omega_collection[1] += kick / np.cosh(centres - 1)

    class Ends(ea.NoForces):
        """The far field's tension ``T d3`` and twisting moment ``b tau d3`` at both ends."""

        def apply_forces(self, system, time=0.0):
            system.external_forces[:, 0] -= tension * system.director_collection[2, :, 0]
            system.external_forces[:, -1] += tension * system.director_collection[2, :, -1]

        def apply_torques(self, system, time=0.0):
            system.external_torques[2, 0] -= b_float * tau_inf
            system.external_torques[2, -1] += b_float * tau_inf

    class Rod(ea.BaseSystemCollection, ea.Forcing):
        pass

    simulator = Rod()
    simulator.append(rod)
    simulator.add_forcing_to(rod).using(Ends)
    simulator.finalize()
    stepper = ea.PositionVerlet()
    dt = step if step is not None else ds / np.sqrt(stiff) / 3
    voronoi = nodes[1:-1]
    central = np.abs(voronoi) < length / 2 - 12.0
    times = np.linspace(0, t_end, samples + 1)
    departure = []
    now = 0.0
    for target in times:
        if target > now:
            with contextlib.redirect_stdout(io.StringIO()):  # integrate prints its final time
                now = ea.integrate(stepper, simulator, target - now, max(1, int(round((target - now) / dt))),
                                   restart_time=now, progress_bar=False)
        expected = closed(voronoi - c_float * target)["twist"]
        departure.append(float(np.max(np.abs(rod.kappa - expected)[:, central])))
    departure_array = np.array(departure)
    linear = np.cumsum(departure_array >= window) == 0
    stop = times[linear][-1] if linear.any() else times[0]
    fit = linear & (times >= stop - span)
    if fit.sum() < 3:
        raise InputError(f"the departure left the linear regime (> {window}) at t = {stop}, too early for a fit: "
                         "lower the kick")
    slope = float(np.polyfit(times[fit], np.log(departure_array[fit]), 1)[0])
    window_times = (float(times[fit].min()), float(times[fit].max()))
    return Simulation(times, departure_array, slope, window_times, elements, length, dt,
                      time.process_time() - start)


__all__ = ["INSTALL", "Simulation", "available", "simulate"]
