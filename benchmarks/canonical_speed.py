"""CPU time of :func:`kovrod.core.system.canonical` on the default run's own inputs, against the sympy route.

The inputs are recorded once from ``python -m kovrod.derive`` (every call of ``canonical_form``, in
order).  Three routes then reduce all of them, interleaved over ``--repeat`` rounds, each pass
after ``sympy.core.cache.clear_cache()`` (so no route reuses another's cached subexpressions):

* ``flint``: ``kovrod.core.system.canonical_form`` (rational functions of plain symbols on flint);
* ``previous``: the previous engine (polynomials in plain symbols expanded by flint, anything
  else through sympy: ``expand`` for polynomials, ``cancel(together(expr))`` otherwise);
* ``sympy``: sympy alone (``expand`` for polynomials, ``cancel(together(expr))`` otherwise).

The outputs of the three routes are compared tree for tree (``srepr``) before anything is
timed; the best and median pass of each route and the ratios are printed.

    python benchmarks/canonical_speed.py --repeat 5
"""

from __future__ import annotations

import argparse
import contextlib
import io
import statistics
import sys

import sympy as sp

from interleaved import interleaved  # benchmarks/interleaved.py: the script's folder is on sys.path


def record() -> list[sp.Expr]:
    """Every input ``canonical`` receives during the default run, in order."""
    import kovrod.derive
    import kovrod.core.system

    original = kovrod.core.system.canonical_form
    inputs: list[sp.Expr] = []

    def recording(expr):
        inputs.append(sp.sympify(expr))
        return original(expr)

    for module in list(sys.modules.values()):
        if getattr(module, "__name__", "").startswith("kovrod") and getattr(module, "canonical_form", None) is original:
            module.canonical_form = recording
    try:
        with contextlib.redirect_stdout(io.StringIO()):
            kovrod.derive.run([])
    finally:
        for module in list(sys.modules.values()):
            if getattr(module, "canonical_form", None) is recording:
                module.canonical_form = original
    return inputs


def sympy_route(expr: sp.Expr) -> sp.Expr:
    return sp.expand(expr) if expr.is_polynomial() else sp.cancel(sp.together(expr))


def previous_route(expr: sp.Expr) -> sp.Expr:
    from kovrod.core.poly import expand

    expanded = expand(expr)
    return expanded if expanded is not None else sympy_route(expr)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args()
    from kovrod.core.system import canonical_form

    inputs = record()
    routes = {"flint": canonical_form, "previous": previous_route, "sympy": sympy_route}
    outputs = {name: [sp.srepr(route(x)) for x in inputs] for name, route in routes.items()}
    same = all(outputs[name] == outputs["sympy"] for name in routes)
    print(f"{len(inputs)} inputs; identical outputs on every route: {same}")
    times = interleaved({name: lambda route=route: [route(x) for x in inputs] for name, route in routes.items()},
                        args.repeat, before=sp.core.cache.clear_cache)
    for name, values in times.items():
        print(f"{name:9s} best {min(values) * 1e3:8.1f} ms  median {statistics.median(values) * 1e3:8.1f} ms  "
              f"sympy / {name} (best) {min(times['sympy']) / min(values):6.1f}x")
    if not same:
        raise SystemExit("the routes disagree")


if __name__ == "__main__":
    main()
