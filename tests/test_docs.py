"""The documentation site (notebooks/site): MkDocs Material, the notebooks with their outputs, the API reference."""

import os
import re
import shutil
import subprocess
import sys

import nbformat
import pytest
import yaml

SITE = "notebooks/site"


def _nav(repo_root):
    class Loader(yaml.SafeLoader):
        pass

    Loader.add_constructor("!ENV", lambda loader, node: loader.construct_sequence(node)[-1])
    config = yaml.load((repo_root / SITE / "mkdocs.yml").read_text(), Loader=Loader)

    def pages(entry):
        if isinstance(entry, str):
            yield entry
        elif isinstance(entry, dict):
            for value in entry.values():
                yield from pages(value)
        else:
            for value in entry:
                yield from pages(value)
    return config, list(pages(config["nav"]))


def test_every_notebook_and_page_is_in_the_site(repo_root):
    config, pages = _nav(repo_root)
    assert config["theme"]["name"] == "material"
    plugins = [next(iter(p)) if isinstance(p, dict) else p for p in config["plugins"]]
    assert {"mkdocs-jupyter", "mkdocstrings"} <= set(plugins)
    docs = repo_root / SITE / "docs"
    for notebook in sorted((repo_root / "notebooks").glob("*.ipynb")):
        assert f"notebooks/{notebook.name}" in pages, notebook.name
    for page in pages:
        assert (docs / page).resolve().is_file(), page  # symlinks to the notebooks and the chart resolve
    for page in ("your-own-rod.md", "reading-a-verdict.md", "work-precision.md", "api.md"):
        assert page in pages
    assert (docs / "work_precision.png").resolve() == (repo_root / "benchmarks" / "work_precision.png").resolve()


@pytest.mark.slow
def test_mkdocs_build_strict_with_the_executed_notebooks(repo_root, executed_notebook, tmp_path):
    """``mkdocs build --strict`` with the notebooks as executed by the notebook test: their figures are on the pages."""
    docs = tmp_path / "docs"
    shutil.copytree(repo_root / SITE / "docs", docs)  # symlinks resolved: the copies are real files
    _, pages = _nav(repo_root)
    for page in pages:
        if page.endswith(".ipynb"):
            nbformat.write(executed_notebook(page.split("/")[-1]), docs / page)
    env = {**os.environ, "KOVROD_DOCS_DIR": str(docs), "KOVROD_DOCS_EXECUTE": "false",
           "KOVROD_SITE_DIR": str(tmp_path / "site"), "NO_MKDOCS_2_WARNING": "1"}
    result = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-f", str(repo_root / SITE / "mkdocs.yml")],
                            cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    site = tmp_path / "site"
    rendered = (site / "notebooks" / "03_kovalevskaya_waves" / "index.html").read_text()
    assert "data:image/png;base64" in rendered  # outputs rendered, figures inline
    assert "identity_check" in (site / "api" / "index.html").read_text()  # from the docstrings
    for page in ("your-own-rod", "reading-a-verdict", "work-precision"):
        assert (site / page / "index.html").is_file()
    assert (site / "work_precision.png").stat().st_size > 10_000


def _reference_like(docstring):
    """Lines of a docstring that Markdown reads as a reference link ``[text][label]``: ``][`` on a line, or a
    line ending in ``]`` followed by one starting with ``[`` (Markdown joins them); mkdocs-autorefs then
    fails the strict build on the unknown label.  Doctest outputs written as tuples avoid both."""
    lines = [line.strip() for line in docstring.splitlines()]
    return [line for line in lines if "][" in line] + [
        f"{first} / {second}" for first, second in zip(lines, lines[1:])
        if first.endswith("]") and second.startswith("[")]


def test_no_docstring_reads_as_a_reference_link(repo_root):
    """The cheap half of the strict build: every docstring of the package, without building the site."""
    import ast

    found = []
    for path in sorted((repo_root / "kovrod").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
                docstring = ast.get_docstring(node, clean=False)
                found += [f"{path.relative_to(repo_root)}: {line}" for line in _reference_like(docstring or "")]
    assert found == []


def test_the_reference_link_detector_sees_both_forms():
    assert _reference_like(">>> [x for x in y][:2]\n('a',)") == [">>> [x for x in y][:2]"]
    assert _reference_like(">>> [f(x) for x in y]\n[('a', 1)]") == [">>> [f(x) for x in y] / [('a', 1)]"]
    assert _reference_like(">>> tuple(f(x) for x in y)\n(('a', 1),)") == []


def test_every_module_is_in_the_api_reference(repo_root):
    listed = set(re.findall(r"^::: (\S+)$", (repo_root / SITE / "docs" / "api.md").read_text(), re.M))
    modules = {"kovrod." + ".".join(path.relative_to(repo_root / "kovrod").with_suffix("").parts)
               for path in (repo_root / "kovrod").glob("*.py") if path.stem not in ("__init__", "__main__")}
    assert modules - listed == set()
