"""The documentation site (notebooks/site): MkDocs Material, the notebooks with their outputs, the API reference."""

import contextlib
import functools
import http.server
import importlib.util
import os
import re
import shutil
import subprocess
import sys
import tempfile
import threading
from html.parser import HTMLParser
from pathlib import Path

import nbformat
import pytest
import yaml
from conftest import missing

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
    for page in ("your-own-rod.md", "reading-a-verdict.md", "work-precision.md", "architecture.md", "api.md"):
        assert page in pages
    assert (docs / "work_precision.png").resolve() == (repo_root / "benchmarks" / "work_precision.png").resolve()


@pytest.mark.slow
def test_mkdocs_build_strict_with_the_executed_notebooks(repo_root, executed_notebook, tmp_path):
    """``mkdocs build --strict`` with the notebooks as executed by the notebook test: their figures are on the pages."""
    docs = tmp_path / "docs"
    shutil.copytree(repo_root / SITE / "docs", docs)  # symlinks resolved: the copies are real files
    _, pages = _nav(repo_root)
    mathematics = {}  # page -> the expressions MathJax is to typeset there
    for page in pages:
        if page.endswith(".ipynb"):
            notebook = executed_notebook(page.split("/")[-1])
            nbformat.write(notebook, docs / page)
            mathematics[page.removesuffix(".ipynb") + "/"] = _mathematics(notebook)
    # Sympy's LaTeX outputs (03) and Markdown $ $ (07): the count is not empty where the pages have mathematics.
    assert mathematics["notebooks/03_kovalevskaya_waves/"] >= 3 and mathematics["notebooks/07_chaos_map/"] >= 3
    env = {**os.environ, "KOVROD_DOCS_DIR": str(docs), "KOVROD_DOCS_EXECUTE": "false",
           "KOVROD_SITE_DIR": str(tmp_path / "site"), "NO_MKDOCS_2_WARNING": "1"}
    result = subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-f", str(repo_root / SITE / "mkdocs.yml")],
                            cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    site = tmp_path / "site"
    rendered = (site / "notebooks" / "03_kovalevskaya_waves" / "index.html").read_text()
    assert "data:image/png;base64" in rendered  # outputs rendered, figures inline
    api = (site / "api" / "index.html").read_text()
    assert "identity_check" in api  # from the docstrings
    for module in ("kovrod.analysis.search", "kovrod.analysis.painleve", "kovrod.core.system"):
        assert f'id="{module}"' in api, module
    # Doctest examples are code blocks, Sphinx roles are gone: neither >>> nor :func: in the text a reader sees.
    assert api.count('<span class="gp">&gt;&gt;&gt; </span>') > 100
    assert ">>>" not in visible_text(api) and not re.search(r":(func|class|meth|mod|data|attr|exc):`", api)
    for page in ("your-own-rod", "reading-a-verdict", "work-precision"):
        assert (site / page / "index.html").is_file()
    assert (site / "work_precision.png").stat().st_size > 10_000
    assert (site / "assets" / "mathjax" / "tex-mml-chtml.js").is_file()  # served with the site, not from a CDN
    for page in ("notebooks/03_kovalevskaya_waves", "api"):
        assert "<!-- Load mathjax -->" not in (site / page / "index.html").read_text()  # nbconvert's MathJax 2 loader
    mathematics["api/"] = api.count('class="arithmatex"')  # the page's \( \), as arithmatex marks them
    _need_chromium("the site is built; its headless-browser half")
    _check_typeset(site, tmp_path, mathematics)


def _mathematics(notebook):
    """The expressions of a notebook that MathJax typesets: ``$...$`` and ``$$...$$`` in its Markdown cells, and
    its LaTeX outputs (sympy's, one expression each)."""
    inline = re.compile(r"\$\$.+?\$\$|(?<!\\)\$[^$\n]+?(?<!\\)\$", re.S)
    return sum(len(inline.findall(cell.source)) for cell in notebook.cells if cell.cell_type == "markdown") + sum(
        "text/latex" in output.get("data", {}) for cell in notebook.cells if cell.cell_type == "code"
        for output in cell.get("outputs", []))


def test_the_mathematics_count_sees_markdown_and_latex_outputs():
    notebook = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_markdown_cell("inline $x$ and $$y = 1$$, a price \\$5, and $a$."),
        nbformat.v4.new_code_cell("x", outputs=[nbformat.v4.new_output("execute_result", {"text/latex": "$x$"}),
                                                nbformat.v4.new_output("stream", text="$ printed $")])])
    assert _mathematics(notebook) == 4


def _need_chromium(what):
    """Skip (with the reason, listed by ``-ra``) where chromium is missing, but fail in CI (``CI`` set), which
    installs it (.ci/run): there a browser check never passes unnoticed as a skip."""
    if shutil.which("chromium") is None:
        message = f"{what} needs chromium (.ci/run installs it; Debian: apt-get install chromium)"
        missing(f"CI={os.environ.get('CI')}: {message}", message)


def test_a_missing_chromium_fails_in_ci_and_is_a_listed_skip_elsewhere(monkeypatch):
    monkeypatch.setattr(shutil, "which", lambda name: None)
    monkeypatch.setenv("CI", "true")
    with pytest.raises(pytest.fail.Exception, match="CI=true: the check needs chromium"):
        _need_chromium("the check")
    for value in ("", "false"):
        monkeypatch.setenv("CI", value)
        with pytest.raises(pytest.skip.Exception, match="needs chromium"):
            _need_chromium("the check")


class _VisibleText(HTMLParser):
    """The text a reader sees: outside scripts, styles, code, typeset mathematics and the copy buttons' text."""

    HIDDEN = {"script", "style", "pre", "code", "mjx-container", "noscript", "svg", "head"}
    HIDDEN_CLASSES = {"clipboard-copy-txt"}  # mkdocs-jupyter's hidden source of a code cell's copy button

    def __init__(self):
        super().__init__()
        self.open, self.text = [], []  # the open elements: (tag, hidden)

    def handle_starttag(self, tag, attrs):
        if tag not in VOID:
            classes = set((dict(attrs).get("class") or "").split())
            self.open.append((tag, tag in self.HIDDEN or bool(classes & self.HIDDEN_CLASSES)))

    def handle_endtag(self, tag):
        if any(name == tag for name, _ in self.open):
            while self.open.pop()[0] != tag:
                pass

    def handle_data(self, data):
        if not any(hidden for _, hidden in self.open):
            self.text.append(data)


VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta", "source", "track", "wbr"}


def visible_text(html):
    parser = _VisibleText()
    parser.feed(html)
    return " ".join(parser.text)


def _chromium(url, *options):
    command = ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
               "--disable-component-update", "--disable-sync", "--no-first-run", "--virtual-time-budget=20000",
               f"--user-data-dir={tempfile.mkdtemp()}", *options, url]
    result = subprocess.run(command, capture_output=True, text=True, timeout=180)
    assert result.returncode == 0, result.stderr[-2000:]
    return result.stdout


@contextlib.contextmanager
def _served(folder):
    """A local HTTP server on ``folder`` (quiet, in a thread) for the browser checks; yields its base URL."""
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(folder)))
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        yield f"http://127.0.0.1:{server.server_address[1]}"
    finally:
        server.shutdown()


def _check_typeset(site, tmp_path, mathematics):
    """Serve the built site locally, render each page of ``mathematics`` (page -> expressions to typeset) in
    headless chromium: every expression typeset by MathJax 3, and no raw TeX left in the text a reader sees."""
    with _served(site) as base:
        for page, expected in sorted(mathematics.items()):
            dom = _chromium(f"{base}/{page}", "--dump-dom")
            assert dom.count("<mjx-container") >= expected, (page, expected)
            if page.startswith("notebooks/"):  # the copy buttons' code of the notebook's cells, as written
                copied = re.findall(r'<div class="clipboard-copy-txt"[^>]*>(.*?)</div>', dom, re.S)
                assert copied and not any("<mjx-container" in code for code in copied), page
            text = visible_text(dom)
            assert "$" not in text and "\\left[" not in text and "\\(" not in text, (page, text[text.find("$") - 80:][:200])
        shot = tmp_path / "notebook.png"
        _chromium(f"{base}/notebooks/03_kovalevskaya_waves/", f"--screenshot={shot}", "--window-size=1200,1600")
        assert shot.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_visible_text_leaves_out_code_and_typeset_mathematics():
    html = ("<p>raw $x$ and <code>$y$</code></p><pre>\\left[</pre><mjx-container>z</mjx-container>"
            "<p>after<br>line</p><script>var a = '$';</script><div class=\"x clipboard-copy-txt\">$z$</div>")
    assert visible_text(html).split() == ["raw", "$x$", "and", "after", "line"]


def test_headless_chromium_typesets_a_page_with_the_sites_mathjax(tmp_path, repo_root):
    """The cheap half of the browser check: the site's MathJax configuration and copy, on one small page."""
    _need_chromium("the MathJax check")
    hooks = _module(repo_root / SITE / "hooks.py")
    site = tmp_path / "site"
    shutil.copytree(hooks.mathjax_folder(), site / "assets" / "mathjax")
    shutil.copy(repo_root / SITE / "docs" / "javascripts" / "mathjax.js", site / "mathjax.js")
    (site / "index.html").write_text(
        '<html><body><p>inline $x^2$, <span class="arithmatex">\\(\\mathbf m\\)</span></p><pre>$kept$</pre>'
        '<div class="jp-RenderedLatex">$\\displaystyle \\left[ a, \\  b\\right]$</div>'
        '<div class="clipboard-copy-txt" style="display: none">label=r"$copied$"</div>'
        '<script src="mathjax.js"></script><script src="assets/mathjax/tex-mml-chtml.js"></script></body></html>')
    with _served(site) as base:
        dom = _chromium(f"{base}/index.html", "--dump-dom")
    assert dom.count("<mjx-container") == 3
    assert visible_text(dom).split() == ["inline", ","]
    assert "$kept$" in dom and 'label=r"$copied$"' in dom  # code, and the copy button's text, stay as written


def _module(path):
    spec = importlib.util.spec_from_file_location(path.stem, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_site_loads_one_mathjax_of_its_own(repo_root):
    """No script from a CDN; the MathJax 3 configuration (no MathJax 2 keys); the hook removes exactly what
    nbconvert's template writes into a notebook page (its mathjax macro, rendered here)."""
    import jinja2
    import nbconvert

    config, _ = _nav(repo_root)
    assert config["hooks"] == ["hooks.py"]
    assert config["extra_javascript"] == ["javascripts/mathjax.js", "assets/mathjax/tex-mml-chtml.js"]
    script = (repo_root / SITE / "docs" / "javascripts" / "mathjax.js").read_text()
    assert "inlineMath" in script and "MathJax.Hub" not in script and "tex2jax" not in script
    hooks = _module(repo_root / SITE / "hooks.py")
    templates = Path(nbconvert.__file__).resolve().parents[0] / "templates"
    search = [str(p) for p in (templates, *(Path(d) / "nbconvert" / "templates" for d in jupyter_data_dirs()))]
    macro = jinja2.Environment(loader=jinja2.FileSystemLoader(search)).from_string(
        '{% from "base/mathjax.html.j2" import mathjax %}<p>before</p>{{ mathjax("https://cdn/mathjax.js") }}<p>after</p>')
    page = macro.render()
    assert "https://cdn/mathjax.js" in page and "MathJax.Hub.Config" in page
    assert hooks.on_post_page(page, None, None) == "<p>before</p><p>after</p>"


def jupyter_data_dirs():
    from jupyter_core.paths import jupyter_path

    return jupyter_path()


def test_docstrings_read_as_markdown(repo_root):
    """Every doctest example of the package's docstrings is fenced, every Sphinx role turned into code."""
    import ast

    docstrings = _module(repo_root / SITE / "docstrings.py")
    converted = docstrings.markdown("Text :func:`fig6` and :class:`~kovrod.rod.Rod`.\n\n    >>> 1 + 1\n    2\n    >>> x = 3\n\nEnd.")
    assert converted.splitlines() == ["Text `fig6` and `kovrod.rod.Rod`.", "", "    ```pycon", "    >>> 1 + 1",
                                      "    2", "    >>> x = 3", "    ```", "", "End."]
    examples = 0
    for path in sorted((repo_root / "kovrod").rglob("*.py")):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
                text = docstrings.markdown(ast.get_docstring(node, clean=True) or "")
                assert docstrings.ROLE.search(text) is None, path
                fenced = False
                for line in text.splitlines():
                    fenced = not fenced if line.strip() == "```pycon" or (fenced and line.strip() == "```") else fenced
                    if line.lstrip().startswith(">>>"):
                        assert fenced, (path, line)
                        examples += 1
    assert examples > 100


def test_no_notebook_needs_to_run_in_notebooks(repo_root):
    """The site runs the notebooks in notebooks/site/docs/notebooks: none reads or writes a path relative to the
    folder it runs in (figures/..., the parent folder) without finding the repository first."""
    relative = re.compile(r"""Path\.cwd\(\)\.parent\b|(?<!/ )["'](?:\.\./|figures\b)|\bos\.chdir\(""")
    assert relative.search('Path("figures/chaos_map.png")') and relative.search("plane_figure('figures')")
    assert not relative.search('ROOT / "notebooks" / "figures"')
    for path in sorted((repo_root / "notebooks").glob("*.ipynb")):
        for cell in nbformat.read(path, as_version=4).cells:
            if cell.cell_type == "code":
                assert relative.search(cell.source) is None, (path.name, cell.source[:300])


@pytest.mark.slow
def test_the_readme_docs_command_executes_a_notebook_from_the_site_folder(repo_root, tmp_path):
    """The README's build command, as written (from the repository, the kernel in the site's notebooks folder),
    executing notebook 05 (it once stopped there on ModuleNotFoundError); the site goes to a temporary folder."""
    readme = (repo_root / "README.md").read_text()
    command = "python -m mkdocs build --strict -f notebooks/site/mkdocs.yml"
    assert command in readme
    env = {**os.environ, "KOVROD_SITE_DIR": str(tmp_path / "site"), "KOVROD_DOCS_EXECUTE_ONLY": "05_speed_and_accuracy.ipynb",
           "NO_MKDOCS_2_WARNING": "1"}
    env.pop("KOVROD_DOCS_EXECUTE", None)
    result = subprocess.run([sys.executable, *command.split()[1:]], cwd=repo_root, env=env, capture_output=True,
                            text=True, timeout=600)
    assert result.returncode == 0, result.stderr[-3000:]
    assert "execute=True): " in result.stderr and "05_speed_and_accuracy.ipynb" in result.stderr
    page = (tmp_path / "site" / "notebooks" / "05_speed_and_accuracy" / "index.html").read_text()
    assert page.count("data:image/png;base64") >= 4 and "ModuleNotFoundError" not in page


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
               for path in (repo_root / "kovrod").rglob("*.py") if path.stem not in ("__init__", "__main__")}
    assert modules - listed == set()


def test_ci_installs_chromium_and_npm_only_when_missing_and_sets_ci(repo_root):
    """.ci/run: chromium and npm (the browser checks, the site's MathJax) each installed only where missing, in
    the script's one apt-get run, and CI set, so that a missing chromium fails the browser checks there."""
    script = (repo_root / ".ci" / "run").read_text()
    for tool in ("chromium", "npm"):
        assert f"command -v {tool} >/dev/null 2>&1 || missing+=({tool})" in script
    assert script.count("apt-get update") == 1 and 'if [ ${#missing[@]} -gt 0 ]; then' in script
    lines = script.splitlines()
    assert lines.index('export CI="${CI:-true}"') < len(lines) - 1  # before the test command, the last line
