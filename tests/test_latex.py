"""LaTeX export: conventions, line breaking, determinism, and a real pdflatex compile."""

import os
import shutil
import subprocess
import sys

import pytest
import sympy as sp

from kovrod.latex import LINE_LIMIT, _lines, escape, tex
from kovrod.symbols import dk1, g1, g2, g3, k1, k2, k3


def test_rational_coefficients_in_front_and_primes():
    assert tex(k2**2 / 2) == r"\frac{1}{2} k_{2}^{2}"
    assert tex(-3 * k1 * k3 / 4) == r"- \frac{3}{4} k_{1} k_{3}"
    assert tex(dk1) == "k_{1}'"
    assert tex(2 * g3) == "2 g_{3}"


def test_escape_special_characters():
    assert escape("a_b & 50% {x}") == r"a\_b \& 50\% \{x\}"


def test_long_sums_are_broken_between_terms():
    long_sum = sp.expand((k1 + k2 + k3 + g1 + g2 + g3) ** 3)
    lines = _lines(long_sum)
    assert len(lines) > 1
    assert all(len(line) <= LINE_LIMIT + 40 for line in lines)
    short = k1 + k2
    assert _lines(short) == [tex(short)]


def derive(*args):
    return subprocess.run([sys.executable, "-m", "kovrod.derive", *args], capture_output=True, text=True, timeout=300)


@pytest.fixture(scope="module")
def latex_out(tmp_path_factory):
    folder = tmp_path_factory.mktemp("tex")
    result = derive("static", "integrals", "audit", "--a", "1/2", "--b", "1", "--format", "latex", "--out", str(folder))
    assert result.returncode == 0, result.stderr
    return folder


def test_document_and_fragments_are_written_deterministically(latex_out):
    names = sorted(p.name for p in latex_out.iterdir())
    assert names == ["audit.tex", "integrals.tex", "kovrod.tex", "static.tex"]
    again = derive("static", "integrals", "audit", "--a", "1/2", "--b", "1", "--format", "latex")
    assert again.stdout == (latex_out / "kovrod.tex").read_text()
    document = (latex_out / "kovrod.tex").read_text()
    assert r"\tag{4.1e}\label{eq:static:4.1e}" in document
    assert document.rstrip().endswith(r"\end{document}")


def test_document_compiles_with_pdflatex(latex_out, tmp_path):
    """CI installs texlive-latex-base (see .ci/run), so there the compile is mandatory."""
    if shutil.which("pdflatex") is None:
        if os.environ.get("CI"):
            pytest.fail("pdflatex is missing in CI: .ci/run must install texlive-latex-base")
        pytest.skip("pdflatex is not installed on this machine (CI installs it)")
    shutil.copy(latex_out / "kovrod.tex", tmp_path / "kovrod.tex")
    result = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "kovrod.tex"],
                            cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stdout[-3000:]
    assert (tmp_path / "kovrod.pdf").stat().st_size > 10_000
