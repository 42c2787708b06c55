"""The ``chaos`` target: the variational equations and MEGNO of orbits on one level of the integrals."""

from __future__ import annotations

from typing import Any, TYPE_CHECKING

from kovrod.analysis.chaos import (_chaotic_check, _variational_checks, Levels, REGULAR_BELOW, spread_angles,
                                   variational_system, sampled_orbits)
from kovrod.models.static import StaticRod
from kovrod.report.model import Equation, Report, Step

if TYPE_CHECKING:
    from kovrod.report.model import Query, Report


def report(query: Query) -> Report:
    """The ``chaos`` target: the variational equations, their exact checks, and MEGNO at ``(a, b)``.

    With numeric ``a`` and ``b``, eight orbits of the level ``|g| = 1``,
    ``m.g = 0``, ``H = 3/2`` are integrated to ``s = 200``.  MEGNO is a
    floating-point observation: the data hold ``regular_fraction``, each orbit's
    ``<Y>`` and ``observation`` (a sentence); the only numeric check is a
    refutation of "all orbits are regular", with a chaotic orbit's initial state
    as witness, made when some ``<Y>`` reaches :data:`REGULAR_BELOW`.  Without numeric
    ``a`` and ``b`` the report says which options to pass instead of computing MEGNO.
    """

    model = StaticRod(query.a, query.b)
    system = variational_system(model.system)
    tangent = system.variables[6:]
    steps = [Step(
        "Variational equations v' = J(x) v (polynomial, linear in v)",
        "Integrated with the orbit by kovrod.numeric.integrate; L(s) = ln |v(s)|/|v(0)| gives MEGNO and FLI.",
        equations=[Equation(f"{v}'", f) for v, f in zip(tangent, system.rhs[6:])],
        checks=_variational_checks(model),
    )]
    data: dict[str, Any] = {"variational": {v.name: str(f) for v, f in zip(tangent, system.rhs[6:])}}
    if model.a.is_number and model.b.is_number:
        levels, count, s_end = Levels(), 8, 200.0
        angles = spread_angles(count)
        x0, result = sampled_orbits(model, count, levels, s_end=s_end, samples=401)
        regular = int(result.regular.sum())
        observation = (f"{regular}/{count} sampled orbits have <Y> < {REGULAR_BELOW} (numeric observation in double "
                       f"precision with the {result.engine} engine, not a proof); "
                       f"largest <Y> = {result.megno.max():.2f}, "
                       f"largest integral drift {result.drift.max():.1e}")
        chaotic = _chaotic_check(x0, result)
        steps.append(Step(
            f"MEGNO on the level |g| = {levels.force}, m.g = {levels.mg}, H = {levels.energy}, s = {s_end:g}",
            "<Y> -> 2 on tori, -> 0 on stable periodic orbits, ~ lambda s / 2 on chaotic orbits.\n" + observation,
            equations=[Equation(f"<Y>(orbit {i})", f"{m:.3f}", note=f"FLI {f:.1f}")
                       for i, (m, f) in enumerate(zip(result.megno, result.fli))],
            checks=[] if chaotic is None else [chaotic],
        ))
        data.update({
            "levels": levels.as_dict(),
            "s_end": s_end,
            "orbits": [{"angles": [float(x) for x in row], "megno": float(m), "fli": float(f), "drift": float(d)}
                       for row, m, f, d in zip(angles, result.megno, result.fli, result.drift)],
            "regular_fraction": regular / count,
            "observation": observation,
            "engine": result.engine,
        })
    else:
        missing = " and ".join(f"--{name}" for name, value in (("a", model.a), ("b", model.b)) if not value.is_number)
        observation = (f"MEGNO not computed: it needs numeric stiffness ratios; pass {missing} "
                       "(for example --a 1/3 --b 1, a generic rod, or --a 1/2 --b 1, the Kovalevskaya rod)")
        steps.append(Step("MEGNO of sampled orbits", observation))
        data["observation"] = observation
    return Report("chaos", {"a": model.a, "b": model.b}, steps, data, title="chaos indicators (MEGNO) of the static rod")
