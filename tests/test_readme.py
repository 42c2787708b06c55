"""The README's Python examples run as written, and the values their comments state are the values they give."""

from __future__ import annotations

import ast
import re

import pytest

pytest.importorskip("matplotlib")  # the first example draws a rod (the plot extra, installed by the test extra)


def blocks(readme: str) -> list[tuple[int, str]]:
    """The README's ```python blocks, with the line each starts on."""
    return [(readme[:m.start()].count("\n") + 2, m.group(1)) for m in re.finditer(r"```python\n(.*?)```", readme, re.S)]


def stated(line: str) -> str | None:
    """The string a comment states an expression gives (``x.status   # 'proved'``), or None."""
    match = re.search(r"#\s*('[^']*')", line)
    return ast.literal_eval(match.group(1)) if match else None


@pytest.fixture(scope="module")
def readme(repo_root):
    return (repo_root / "README.md").read_text(encoding="utf-8")


def test_the_readme_has_python_examples(readme):
    assert len(blocks(readme)) >= 3


def test_stated_values_are_read_from_comments():
    assert stated("check.status   # 'proved'") == "proved"
    assert stated("x = 1   # a comment") is None


@pytest.mark.parametrize("index", range(3))
def test_readme_example_runs_and_gives_what_it_states(readme, index):
    import matplotlib

    matplotlib.use("Agg")
    start, source = blocks(readme)[index]
    namespace: dict = {}
    lines = source.splitlines()
    tree = ast.parse(source)
    for statement in tree.body:
        code = compile(ast.Module([statement], []), f"README.md:{start + statement.lineno - 1}", "exec")
        if isinstance(statement, ast.Expr):
            value = eval(compile(ast.Expression(statement.value), "README.md", "eval"), namespace)  # noqa: S307 - the README's own code
            want = stated(lines[statement.end_lineno - 1])
            if want is not None:
                assert value == want, f"README.md line {start + statement.lineno - 1}: {value!r}, the README says {want!r}"
        else:
            exec(code, namespace)  # noqa: S102 - the README's own code
