"""LaTeX export: conventions, line breaking, determinism, and a real pdflatex compile."""

import shutil
import subprocess
import sys

import pytest
import sympy as sp
from conftest import missing

import re

from kovrod.report.latex import LINE_LIMIT, _lines, escape, paragraphs, prose, style, tex
from kovrod.paper.audit import paper_status
from kovrod.core.symbols import dk1, g1, g2, g3, k1, k2, k3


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
    assert names == ["audit.tex", "integrals.tex", "kovrod.sty", "kovrod.tex", "static.tex"]
    again = derive("static", "integrals", "audit", "--a", "1/2", "--b", "1", "--format", "latex")
    assert again.stdout == (latex_out / "kovrod.tex").read_text()
    document = (latex_out / "kovrod.tex").read_text()
    assert r"\tag{4.1a}\label{eq:static:4.1a}" in document
    assert document.rstrip().endswith(r"\end{document}")


def test_paper_numbers_only_where_the_audit_agrees(latex_out):
    """(4.1e) is printed with the opposite sign: the derived equation gets (4.1e') and the printed form beside it."""
    document = (latex_out / "kovrod.tex").read_text()
    assert paper_status("4.1e") == "differs" and paper_status("4.1a") == "agrees"
    assert r"\tag{4.1e}" not in document
    assert r"\tag{4.1e$'$}\label{eq:static:4.1e-derived}" in document
    assert "printed as $g_1 = ak_2' + (b - 1)k_3k_1$ (4.1e) in the paper" in document
    for tag in re.findall(r"\\tag\{([^$}]*)\}", document):
        assert paper_status(tag) == "agrees", tag
    labels = re.findall(r"\\label\{([^}]*)\}", document)
    assert len(labels) == len(set(labels))
    tags = re.findall(r"\\tag\{([^}]*)\}", document)
    assert len(tags) == len(set(tags)), "a number is tagged twice"


def test_prose_is_typeset_not_ascii(latex_out):
    """Outside mathematics no sympy ASCII: no **, no caret, no tilde accent written as text, no 'x' for a cross."""
    document = (latex_out / "kovrod.tex").read_text()
    body = document.split(r"\begin{document}", 1)[1]
    text = re.sub(r"\$[^$]*\$", "", body)
    text = re.sub(r"\\begin\{align\}.*?\\end\{align\}", "", text, flags=re.S)
    for ascii_math in ("**", r"\textasciicircum", r"\textasciitilde", "!=", " x d", "k1", "g3"):
        assert ascii_math not in text, ascii_math
    assert prose("m' + d3 x g = 0") == "$m' + d_{3} \\times g = 0$"
    assert prose("the paper's C1") == "the paper's $C_{1}$"
    assert prose("a rigid section") == "a rigid section"


def test_refutations_show_their_witness(latex_out):
    document = (latex_out / "kovrod.tex").read_text()
    refuted = [line for line in document.splitlines() if line.startswith(r"\item \textbf{refuted}")]
    assert refuted and all("Witness: $" in line or "Witness: every point" in line for line in refuted)
    assert prose("d(1.2b) printed/ds = 0") == "d(1.2b) printed/ds $= 0$"


def _require(tool):
    """CI installs texlive-latex-base, lmodern and poppler-utils (see .ci/run): there the tools are mandatory."""
    if shutil.which(tool) is None:
        missing(f"{tool} is missing in CI: .ci/run must install it", f"{tool} is not installed on this machine (CI installs it)")


def _compile(folder, *args):
    """The targets as one document (and a fragment per target), compiled."""
    _require("pdflatex")
    result = derive(*args, "--format", "latex", "--out", str(folder))
    assert result.returncode in (0, 1), result.stderr
    return _pdflatex(folder)


def _pdflatex(folder, name="kovrod"):
    """``name.tex`` compiled once: its references are checked in the source (:func:`_assert_clean_log`), so the
    second pass that would settle them in the PDF is not needed."""
    _require("pdflatex")
    run = subprocess.run(["pdflatex", "-interaction=nonstopmode", "-halt-on-error", f"{name}.tex"],
                         cwd=folder, capture_output=True, text=True, timeout=300)
    assert run.returncode == 0, run.stdout[-3000:]
    return folder


# What a first pass says of every reference (the labels are read from the .aux file on the next pass).
_FIRST_PASS = re.compile(r"LaTeX Warning: (Reference `[^']*' on page \d+ undefined on input line\s*\d+\."
                         r"|There were undefined references\.|Label\(s\) may have changed\. Rerun to get "
                         r"cross-references right\.)")


def _assert_clean_log(folder, name="kovrod"):
    """Unique labels and every reference to one of them (in the source); in the log of the pass no overfull
    box, no missing character, no LaTeX warning but a first pass's on references."""
    source = (folder / f"{name}.tex").read_text()
    labels = re.findall(r"\\label\{([^}]*)\}", source)
    assert len(labels) == len(set(labels)), "a label is defined twice"
    assert set(re.findall(r"\\ref\{([^}]*)\}", source)) <= set(labels), "a reference to no label"
    assert (folder / f"{name}.pdf").stat().st_size > 10_000
    log = _FIRST_PASS.sub("", (folder / f"{name}.log").read_text(errors="replace"))
    for warning in ("multiply defined", "undefined", "Overfull", "LaTeX Warning", "Missing character"):
        assert warning not in log, [line for line in log.splitlines() if warning in line][:5]


@pytest.fixture(scope="module")
def compiled(tmp_path_factory):
    """Every default target as one document."""
    return _compile(tmp_path_factory.mktemp("pdf"))


def test_document_compiles_without_warnings(compiled):
    _assert_clean_log(compiled)


def test_log_check_catches_an_overfull_box(tmp_path):
    """Positive control: a line too wide for the page is reported in the log and fails the check."""
    _require("pdflatex")
    (tmp_path / "kovrod.tex").write_text("\\documentclass{article}\\begin{document}\\hbox to 2\\textwidth{x}"
                                         + "x" * 20000 + "\\end{document}\n")
    subprocess.run(["pdflatex", "-interaction=nonstopmode", "kovrod.tex"], cwd=tmp_path, capture_output=True, timeout=300)
    with pytest.raises(AssertionError):
        _assert_clean_log(tmp_path)


# The symbolic point and four generic rational points (classify once split a root across two formulas there).
POINTS = [(), ("--a", "1/3", "--b", "1"), ("--a", "2/3", "--b", "5/4"), ("--a", "3/10", "--b", "7/10"),
          ("--a", "3/7", "--b", "5/11")]


# The stability target analyses a wave (a, c and a branch, b following from it), not a point (a, b): it is
# compiled on its own, on both branches.
WAVES = [("--a", "1/2", "--c", "1/2", "--branch", "normal"), ("--a", "1/3", "--c", "1/4", "--branch", "binormal")]


def _at_a_point():
    from kovrod.targets import TARGETS

    return [name for name in TARGETS if name != "stability"]


@pytest.fixture(scope="module", params=POINTS, ids=lambda point: "symbolic" if not point else f"{point[1]},{point[3]}")
def everything(request, tmp_path_factory, derived):
    """Every target of a point (a, b), derived once (search at weight 4) in this process, sharing the session's
    caches with the other tests (the command in a fresh interpreter is tested above): the document, the
    fragments, kovrod.sty."""
    _require("pdflatex")
    folder = tmp_path_factory.mktemp("all")
    status, _, err = derived(*_at_a_point(), *request.param, "--weight", "4", "--format", "latex", "--out", str(folder))
    assert status in (0, 1), err
    return folder


@pytest.mark.slow
def test_every_target_compiles_without_warnings(everything):
    _assert_clean_log(_pdflatex(everything))


@pytest.mark.slow
@pytest.mark.parametrize("wave", WAVES, ids=lambda wave: wave[-1])
def test_stability_compiles_without_warnings(wave, tmp_path):
    _assert_clean_log(_compile(tmp_path, "stability", *wave))


@pytest.mark.slow
def test_every_fragment_compiles_with_the_package_alone(everything):
    """A paper's preamble needs \\usepackage{kovrod} and nothing else (kovrod.sty is written beside the fragments)."""
    assert (everything / "kovrod.sty").read_text() == style()
    (everything / "paper.tex").write_text("\\documentclass{article}\n\\usepackage{kovrod}\n\\begin{document}\n"
                                          + "".join(f"\\input{{{name}}}\n" for name in _at_a_point())
                                          + "\\end{document}\n")
    _pdflatex(everything, "paper")
    log = (everything / "paper.log").read_text(errors="replace")
    assert "Undefined control sequence" not in log and "Environment" not in log


@pytest.mark.slow
def test_no_ascii_mathematics_is_left(everything):
    """No sympy ASCII in the typeset text: oo, +-, xi_k3, int, a root outside its formula, a line of text cut into
    paragraphs mid-sentence."""
    document = (everything / "kovrod.tex").read_text()
    body = re.sub(r"\\begin\{align\}.*?\\end\{align\}", " ", document.split(r"\begin{document}", 1)[1], flags=re.S)
    text = re.sub(r"\$[^$]*\$", " ", body)
    for leftover in (r"\boo\b", r"\+ -", r"\+-", r"xi\\_k", r"\bint\b", r"(?<!\\)\bsqrt\b", r"\bd3\b", r"\bdm\.g",
                     r"\bprinted - derived", r"textasciitilde\{\} "):
        assert not re.search(leftover, text), (leftover, re.search(f".{{60}}{leftover}.{{20}}", text))
    for leftover in (r"\mathrm{d", "- - a", "< Y >", r"\text{balance 1} &=", "/$ds", "(Bk)"):  # dk is k', --a an option
        assert leftover not in document, leftover
    assert r"\sqrt$" not in document and r"\sqrt (" not in document
    # The waves target's assumptions are wrapped over three lines of text output: one paragraph here.
    assert re.search(r"J_\{22\} = \\int x_\{2\}\^\{2\}\$\), a rigid section \(no warping\), axial strain "
                     r"\$\(k \\times p\) \\cdot d_\{3\}\$", document)


def test_fonts_are_scalable(compiled):
    """Latin Modern in T1: pdffonts lists no Type 3 (bitmap) font."""
    _require("pdffonts")
    fonts = subprocess.run(["pdffonts", "kovrod.pdf"], cwd=compiled, capture_output=True, text=True, timeout=60).stdout
    rows = fonts.splitlines()[2:]
    assert rows and not [row for row in rows if "Type 3" in row]
    assert any("LMRoman" in row for row in rows)


def test_ci_installs_what_the_compile_needs_and_runs_the_readme_command(repo_root):
    """.ci/run installs pdflatex, Latin Modern and pdffonts, and its last command is the README's test command."""
    script = (repo_root / ".ci" / "run").read_text()
    for package in ("texlive-latex-base", "lmodern", "texlive-fonts-recommended", "poppler-utils"):
        assert package in script
    readme = (repo_root / "README.md").read_text()
    command = re.search(r"## Set up and test\n\n```bash\n(.*)\n```", readme).group(1)
    assert script.strip().splitlines()[-1] == command


def test_catalogue_and_audit_are_full_width_tables(latex_out):
    """The audit: printed and derived as mathematics, the witness of every refutation; the catalogue: a longtable."""
    from kovrod.targets.cases import report as cases_report
    from kovrod.report.latex import fragment
    from kovrod.report.model import Query

    document = (latex_out / "kovrod.tex").read_text()
    audit = document.split(r"\section{audit", 1)[1].split(r"\section{", 1)[0]
    assert r"\begin{longtable}{@{}" in audit and r"\textbf{difference, witness}" in audit
    widths = [float(w) for w in re.findall(r"p\{\\dimexpr ([0-9.]+)\\linewidth", audit.split(r"\endhead")[0])]
    assert abs(sum(widths) - 1) < 1e-9  # the full line width
    row = next(line for line in audit.splitlines() if line.startswith("4.1e &"))
    assert "$g_1 = ak_2' + (b - 1)k_3k_1$" in row and "; witness $" in row
    catalogue = fragment(cases_report(Query()))
    table = catalogue.split(r"\begin{longtable}", 1)[1].split(r"\end{longtable}", 1)[0]
    for name in ("Kovalevskaya", "Goryachev-Chaplygin", "Steklov-Bobylev", "Corlis-Field"):
        assert f"\n{name} &" in table
    assert "agrees: None" not in catalogue


def test_case_catalogues_are_sentences_not_python_containers(latex_out):
    """4.1-list and fig6 derive name -> (points, curves): each case reads 'points ...; curves ...' in mathematics."""
    from kovrod.report.latex import _cases_cell
    from kovrod.core.symbols import a

    cell = _cases_cell({"Goryachev-Chaplygin": ([(sp.Rational(1, 4), 1)], []), "Corlis-Field": ([], []),
                        "Lagrange-Poisson": ([], [a - 1])})
    assert cell == (r"Goryachev--Chaplygin: points $(\frac{1}{4}, \allowbreak 1)$; curves: none. "
                    r"Corlis--Field: points: none; curves: none. Lagrange--Poisson: points: none; curves $a - 1 = 0$.")
    audit = (latex_out / "audit.tex").read_text()
    for number in ("4.1-list", "fig6"):
        derived = next(line for line in audit.splitlines() if line.startswith(f"{number} &")).split(" & ")[4]
        assert "((" not in derived and "()" not in derived and "curves" in derived, derived
    assert "Corlis--Field: points: none; curves: none." in audit


def test_labels_ranges_and_primes_are_text():
    """(2.8-a) is a label, 1-3 and 177-232 are ranges (en dash), (3.2') carries a mathematical prime."""
    assert prose("(2.8-a) printed") == "(2.8-a) printed"
    assert prose("[equivalent; (4.1-list)]") == "[equivalent; (4.1-list)]"
    assert prose("force: rows 1-3, moment: rows 4-6") == "force: rows 1--3, moment: rows 4--6"
    assert prose("S. Kowalevski, Acta Math. 12 (1889) 177-232, as cited") == \
        "S. Kowalevski, Acta Math. 12 (1889) 177--232, as cited"
    assert prose("printed (3.2') = derived") == "printed (3.2$'$) = derived"
    # Mathematics that looks alike stays mathematics.
    assert prose("4 a = 9 (2 a - b)(2-b)") == "$4 a = 9 (2 a - b) (2 - b)$"


def test_written_derivatives_brackets_and_products_are_mathematics():
    assert prose("the force balance is d/dchi g~ = 0 (space vector)") == \
        r"the force balance is $\frac{d}{d\chi} \tilde{g} = 0$ (space vector)"
    assert prose("dF/ds = 0 on m.g = 0") == r"$\frac{dF}{ds} = 0$ on $m \cdot g = 0$"
    assert prose("dC4/ds = 0 along the rod") == r"$\frac{dC_{4}}{ds} = 0$ along the rod"  # an indexed quantity
    # the stand-ins of (4.2)'s comparison are typeset as the values they stand for
    assert prose("witness cosine = 20/29, sine = 21/29") == r"witness $\cos\varphi\, = 20 / 29$, $\sin\varphi\, = 21 / 29$"
    assert tex(sp.Symbol("cosine") * sp.Symbol("k")) == r"\cos\varphi\, k"
    assert prose("(d_i')_t = (d_i_t)': k_t - w_s") == "$(d_{i}')_{t} = (d_{i, t})'$: $k_{t} - w_{s}$"
    assert prose("[v]' = [v'] + k x [v]") == r"$[v]' = [v'] + k \times [v]$"
    assert prose("top's C2 = (I3*alpha**2) * (3.3a) under s = alpha t") == \
        r"top's $C_{2} = (I_{3} \alpha^{2}) \cdot (\text{3.3a})$ under $s = \alpha t$"


def test_quoted_list_items_are_mathematics():
    assert prose("symbolic: catalogue ['-2*a + b', 'b - 2'], twistless ['b - 2']") == \
        "symbolic: catalogue [$- 2 a + b$, $b - 2$], twistless [$b - 2$]"


def test_a_label_with_a_colon_is_followed_by_a_space(latex_out):
    audit = (latex_out / "audit.tex").read_text()
    rows = [line for line in audit.splitlines() if r"printed:}" in line]
    assert rows and all(r"printed:} &\ " in line for line in rows), rows[:2]


def test_the_audit_claim_column_is_ragged_right_and_never_hyphenates(latex_out, compiled):
    audit = (latex_out / "audit.tex").read_text()
    spec = re.search(r"\\begin\{longtable\}\{(.*)\}", audit).group(1)
    columns = re.findall(r">\{(.*?)\}p\{", spec)
    assert len(columns) == 6 and r"\raggedright" in columns[2] and r"\hyphenpenalty=10000" in columns[2]
    _require("pdftotext")
    text = subprocess.run(["pdftotext", "-raw", "kovrod.pdf", "-"], cwd=compiled, capture_output=True, text=True,
                          timeout=60).stdout
    assert "Kovalevskaya" in text and not re.search(r"^(.* )?Ko\W$", text, re.M)


def test_wrapped_lines_are_one_paragraph_and_signs_are_mathematics():
    wrapped = "Assumed: centroidal principal axes of the section (second moments J11 = int x1^2), a rigid"
    assert paragraphs(wrapped + "\nsection (no warping).\nMixed derivatives give\nrows.") == [
        wrapped + " section (no warping).", "Mixed derivatives give", "rows."]  # a short line is an item
    # Items of a list are not joined: a line longer than a wrapped one, or followed by a formula.
    verdict = "Morales-Ramis: the rod (1/3, 1) has no additional first integral meromorphic near the planar elastica (proved)"
    assert paragraphs(verdict + "\nNot asked (could not change the verdict): MEGNO (numerical)") == [
        verdict, "Not asked (could not change the verdict): MEGNO (numerical)"]
    line = "a - 1 = 0: B = C: the centre of mass on the symmetry axis (Lagrange): integrable on the whole line"
    assert paragraphs(line + "\nb - 1 = 0: A = B") == [line, "b - 1 = 0: A = B"]
    assert prose("printed - derived = a") == "printed $-$ derived $= a$"
    assert prose("Euler-Poisson, -1 (regular), oo (regular)") == r"Euler-Poisson, $- 1$ (regular), $\infty$ (regular)"
    assert prose("sqrt(X) +- sqrt(Y) = +- (2n + 1/2)") == r"$\sqrt{X} \pm \sqrt{Y} = \pm (2 n + 1 / 2)$"
    assert prose("xi_k3'' = P1 xi_k3'") == r"$\xi_{k3}'' = P_{1} \xi_{k3}'$"
    assert prose("axial strain (k x p).d3, J11 = int x1^2") == \
        r"axial strain $(k \times p) \cdot d_{3}$, $J_{11} = \int x_{1}^{2}$"


def test_derivatives_norms_options_means_and_small_numbers():
    """The last ASCII of the outputs: d|Bk|^2/ds, dm.g/ds, dk2 (k2'), |residual|, --a, <Y>, ~, 7.78e-62."""
    assert prose("d|Bk|^2/ds = 0 along the free rod g = 0") == \
        r"$\frac{d|\mathrm{Bk}|^{2}}{ds} = 0$ along the free rod $g = 0$"
    assert prose("dm.g/ds = 0") == r"$\frac{d(m \cdot g)}{ds} = 0$"
    assert prose("sign of the term a dk2: printed +(a dk2)") == "sign of the term $a k_{2}'$: printed $+ (a k_{2}')$"
    assert prose("max |residual| 7.78e-62 (agrees)") == r"max \textbar{}residual\textbar{} $7.78 \cdot 10^{-62}$ (agrees)"
    assert prose("pass --a and --b (for example --a 1/3 --b 1), or exact --a/--b") == \
        r"pass \texttt{-{}-a} and \texttt{-{}-b} (for example \texttt{-{}-a 1/3} \texttt{-{}-b 1}), or exact " \
        r"\texttt{-{}-a}/\texttt{-{}-b}"
    assert prose("<Y> -> 2 on tori, ~ lambda s / 2 on chaotic orbits; b~ = 1") == \
        r"$\langle Y \rangle \to 2$ on tori, $\sim \lambda s / 2$ on chaotic orbits; $\tilde{b} = 1$"
    assert prose("the delta and the dn") == r"the $\delta$ and the $\operatorname{dn}$"  # not elta' and n'
    from kovrod.report.latex import _witness

    assert _witness({"E": "1/5", "dk": "1/3", "delta": "1/2"}) == r"$E = 1/5$, $k' = 1/3$, $\delta = 1/2$"


def test_a_labelled_system_of_equations_is_not_a_vector():
    """balance 1: c_6 - 2 = 0, c_1 = 0 -- not 'balance 1 = (c_6 - 2 = 0, c_1 = 0)'."""
    from kovrod.report.latex import _align, _Numbers
    from kovrod.report.model import Equation

    c1, c6 = sp.symbols("c1 c6")
    block = "\n".join(_align("painleve", [Equation("balance 1", (sp.Eq(c6 - 2, 0), sp.Eq(c1, 0)))], _Numbers()))
    assert r"\text{balance 1:} &\ c_{6} - 2 = 0,\quad c_{1} = 0 \notag" in block
    long = tuple(sp.Eq(sp.expand((c1 + c6 + k1 + k2) ** 3) + n, 0) for n in range(2))
    lines = _lines(long, bracketed=False)
    assert len(lines) > 2 and not lines[0].startswith(r"\bigl(") and lines[-1].endswith("+ 1 = 0")
    assert sum(line.endswith("= 0,") for line in lines) == 1  # the first equation ends its line
    assert _lines(long)[0].startswith(r"\bigl(")
    # A long label leaves less of the line: the system that fits on one line after no label takes two after it.
    from kovrod.core.symbols import a, b

    n, m = sp.symbols("n m")
    system = (sp.Eq(9 * a - 9 * n**2 - 6 * n - 1, 0), sp.Eq(400 * a**2 - 200 * a * b - 100 * b * m**2 + 209 * b - 1, 0))
    assert len(_lines(system, bracketed=False)) == 1
    rows = _align("nonintegrability", [Equation("B14 (icosahedral), n, m integers", system)], _Numbers())[1]
    assert rows.count(r"\notag") == 2 and rows.split("\n")[0].endswith(r"= 0, \notag \\")
    # A short note beside a short equation; below a line that leaves no room for it.
    rho = sp.Symbol("rho")
    short, wide = Equation("chi", rho - 4, note="its roots"), Equation("chi", sp.Mul(*(k1 - n for n in range(1, 14))),
                                                                       note="its roots")
    assert r"\quad \text{(its roots)}" in _align("painleve", [short], _Numbers())[1]
    block = _align("painleve", [wide], _Numbers())
    assert r"\text{(its roots)}" not in block[1] and block[-1] == "{\\raggedright\\noindent $\\chi$: its roots\\par}\n"


def test_a_root_is_never_cut_across_two_formulas():
    """classify at (1/3, 1) wrote $1 / 2 + \\sqrt$(17)$/ 2$: a run is split only at an unmatched bracket."""
    text = prose("exponents 1/2 + sqrt(17)/2 (exact roots of det(rho - K(c)) on the balance)")
    assert text == r"exponents $1 / 2 + \sqrt{17} / 2$ (exact roots of $\operatorname{det} (\rho - K (c))$ on the balance)"
    assert prose("x (a + b)) and") == "$x (a + b)$) and"


def test_a_long_component_of_a_vector_is_broken_between_its_terms():
    from kovrod.core.symbols import a, b

    n = sp.Symbol("n")
    lines = _lines([sp.Eq(sp.expand((a + b + n + 1) ** 4), 0), sp.Eq(a * n - 1, 0)])
    assert len(lines) > 2 and all(len(line) <= LINE_LIMIT + 20 for line in lines)
    assert lines[0].startswith(r"\bigl(") and lines[-1] == r"a n - 1 = 0\bigr)" and lines[-2].endswith("= 0,")


def test_a_subscript_inf_is_infinity():
    """The far field's A_inf and P_inf (the stability target) are A_\\infty, P_\\infty, not an italic 'inf'."""
    assert tex(sp.Symbol("P_inf") * sp.Symbol("Q")) == r"P_{\infty} Q"
    assert r"A_{\infty}" in prose("det(Q - A_inf(lambda)) = 0")
