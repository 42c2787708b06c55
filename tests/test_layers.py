"""The package's imports run one way: no circle, and no layer imports a layer above it.

The graph is built from the source (``ast``), module-level and function-level
imports alike, so an import hidden in a function body counts.  The layers and
what each may import are in ``docs/architecture.md`` of the docs site.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

import pytest

import kovrod

ROOT = Path(kovrod.__file__).parent

#: Bottom to top; a module may import its own layer and the layers below.
LAYERS = ("core", "algebra", "galois", "models", "numeric", "analysis", "report", "paper", "targets", "doors")
DOORS = {"kovrod", "kovrod.rod", "kovrod.cli", "kovrod.derive", "kovrod.chaosmap"}


def module_names() -> dict[str, Path]:
    out = {}
    for path in ROOT.rglob("*.py"):
        parts = path.relative_to(ROOT.parent).with_suffix("").parts
        out[".".join(parts).removesuffix(".__init__")] = path
    return out


MODULES = module_names()


def imports(name: str) -> set[str]:
    """The kovrod modules ``name`` imports, wherever in the file the import stands."""
    path = MODULES[name]
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")[: len(package.split(".")) - node.level + 1]
                module = ".".join(base + ([node.module] if node.module else []))
            else:
                module = node.module or ""
            submodules = [f"{module}.{alias.name}" for alias in node.names if f"{module}.{alias.name}" in MODULES]
            targets = submodules if len(submodules) == len(node.names) else [module, *submodules]
        elif isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        else:
            continue
        for target in targets:
            # ``import kovrod.core.system`` also runs ``kovrod`` and ``kovrod.core``: their __init__ files count
            while target and target not in MODULES:
                target = target.rpartition(".")[0]
            if target.startswith("kovrod") and target != name:
                found.add(target)
    return found


GRAPH = {name: imports(name) for name in MODULES}


def layer(name: str) -> str:
    """The layer of a module: its subpackage, ``doors`` for the entry points, ``plots`` for the leaf."""
    if name in DOORS:
        return "doors"
    top = name.split(".")[1]
    if top == "plots":
        return "plots"
    assert top in LAYERS, f"{name} is in no layer: put it in one of {LAYERS} (or add it to DOORS)"
    return top


def test_every_module_is_in_a_layer():
    assert {layer(name) for name in MODULES} <= {*LAYERS, "plots"}


def test_the_graph_sees_function_level_imports():
    assert "kovrod.cli" in GRAPH["kovrod.derive"]
    assert not any(target.startswith("kovrod") for target in GRAPH["kovrod.core.symbols"])


@pytest.mark.parametrize("name", sorted(MODULES))
def test_no_upward_import(name):
    if layer(name) == "plots":
        return  # the leaf may read every layer
    rank = LAYERS.index(layer(name))
    upward = sorted(target for target in GRAPH[name]
                    if layer(target) == "plots" and layer(name) != "doors"
                    or layer(target) != "plots" and LAYERS.index(layer(target)) > rank)
    assert not upward, f"{name} ({layer(name)}) imports {upward} from above"


def test_no_import_circle():
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    circles: list[list[str]] = []

    def visit(v: str) -> None:  # Tarjan's strongly connected components
        index[v] = low[v] = len(index)
        stack.append(v)
        for w in GRAPH[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in stack:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            component = []
            while True:
                w = stack.pop()
                component.append(w)
                if w == v:
                    break
            if len(component) > 1:
                circles.append(sorted(component))

    for name in sorted(GRAPH):
        if name not in index:
            visit(name)
    assert not circles, f"import circles: {circles}"


def test_a_planted_circle_is_found(monkeypatch):
    """The circle test can fail: two modules that import each other are reported."""
    planted = {"kovrod.core.x": {"kovrod.core.y"}, "kovrod.core.y": {"kovrod.core.x"}}
    monkeypatch.setattr(sys.modules[__name__], "GRAPH", {**GRAPH, **planted}, raising=True)
    with pytest.raises(AssertionError, match="kovrod.core.x"):
        test_no_import_circle()
