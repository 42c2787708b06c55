"""LaTeX rendering of reports: one standalone document, or one fragment per target.

Expressions are typeset by sympy's LaTeX printer with two changes a reader of
the paper expects: a rational coefficient is written in front,
``\\frac{1}{2} k_{2}^{2}`` rather than ``\\frac{k_{2}^{2}}{2}``, and
derivative symbols ``dk1`` print as ``k_{1}'``.  A long sum is broken across
lines (``multline``).  Equations that correspond to a printed equation carry
its number as a tag and a label ``eq:<target>:<number>``.  Output is
deterministic (no dates).

>>> import sympy as sp
>>> from kovrod.symbols import k2, g3, dk2
>>> tex(k2**2 / 2 + g3)
'g_{3} + \\\\frac{1}{2} k_{2}^{2}'
>>> tex(-dk2 / 3)
"- \\\\frac{1}{3} k_{2}'"
>>> tex(sp.Symbol("ddk") + sp.Symbol("dphi"))
"k'' + \\\\phi'"
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

import sympy as sp
from sympy.printing.latex import LatexPrinter

from kovrod import __version__
from kovrod.checks import Check, summary
from kovrod.report import Report, Table

# Sums whose LaTeX is longer than this are broken across lines.
LINE_LIMIT = 110


class _Printer(LatexPrinter):
    """sympy's LaTeX printer with rational coefficients written in front, as the paper does."""

    def _print_Mul(self, expr: sp.Mul) -> str:
        coefficient, rest = expr.as_coeff_Mul()
        if isinstance(coefficient, sp.Rational) and coefficient.q != 1 and rest != 1:
            sign = "- " if coefficient < 0 else ""
            fraction = rf"\frac{{{abs(coefficient.p)}}}{{{coefficient.q}}}"
            body = self._print(rest)
            if isinstance(rest, sp.Add):
                body = rf"\left({body}\right)"
            return f"{sign}{fraction} {body}"
        return super()._print_Mul(expr)


def _derivative_name(symbol: sp.Symbol) -> str | None:
    """``dX`` -> ``X'`` and ``ddX`` -> ``X''``: the toolkit's naming of arc-length derivatives."""
    match = re.fullmatch(r"(d{1,2})([A-Za-z]+\d*)", symbol.name)
    if match is None or match.group(2) in ("", "d"):
        return None
    return sp.latex(sp.Symbol(match.group(2))) + "'" * len(match.group(1))


def tex(expr: Any) -> str:
    """LaTeX of a sympy expression (see the module docstring for the conventions)."""
    expr = sp.sympify(expr)
    names = {x: name for x in expr.free_symbols if (name := _derivative_name(x)) is not None}
    return _Printer({"symbol_names": names}).doprint(expr)


def escape(text: str) -> str:
    """Escape LaTeX's special characters in plain text."""
    replacements = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
                    "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}"}
    return "".join(replacements.get(char, char) for char in text)


def _name(lhs: Any) -> str:
    if not isinstance(lhs, str):
        return tex(lhs)
    base = lhs.rstrip("'")
    prime = "'" * (len(lhs) - len(base))
    if base.isidentifier():
        return sp.latex(sp.Symbol(base)) + prime
    return r"\text{" + escape(base) + "}" + prime


def _value(value: Any) -> str:
    if isinstance(value, (list, tuple)):
        return r"\left(" + ", ".join(_value(v) for v in value) + r"\right)"
    if isinstance(value, str):
        return r"\text{" + escape(value) + "}"
    if isinstance(value, sp.Eq):
        return f"{tex(value.lhs)} = {tex(value.rhs)}"
    return tex(value)


def _lines(rhs: Any) -> list[str]:
    """The right-hand side as one or more lines, breaking a long sum between its terms."""
    whole = _value(rhs)
    if len(whole) <= LINE_LIMIT or not isinstance(rhs, sp.Add):
        return [whole]
    lines, current = [], ""
    for term in rhs.as_ordered_terms():
        piece = tex(term)
        piece = piece if piece.startswith("-") else "+ " + piece
        if current and len(current) + len(piece) > LINE_LIMIT:
            lines.append(current)
            current = ""
        current = f"{current} {piece}" if current else piece
    lines.append(current)
    if lines[0].startswith("+ "):
        lines[0] = lines[0][2:]
    return lines


def _align(target: str, equations: Sequence[Any]) -> list[str]:
    """The equations of one step in an ``align`` block, long sums broken after ``&=``."""
    rows = []
    for equation in equations:
        number = equation.number
        tag = rf"\tag{{{escape(number)}}}\label{{eq:{target}:{number}}}" if number else r"\notag"
        if isinstance(equation.rhs, sp.Eq):
            label = r"\text{" + escape(str(equation.lhs)) + ":}"
            rows.append(f"  {label} & {tex(equation.rhs.lhs)} = {tex(equation.rhs.rhs)} {tag}")
            continue
        lines = _lines(equation.rhs)
        rows.append(f"  {_name(equation.lhs)} &= {lines[0]}" + (r" \notag" if len(lines) > 1 else f" {tag}"))
        rows.extend(f"  &\\quad {line}" + (f" {tag}" if i == len(lines) - 2 else r" \notag")
                    for i, line in enumerate(lines[1:]))
    return [r"\begin{align}", " \\\\\n".join(rows), r"\end{align}"]


def _check(check: Check) -> str:
    subjects = escape(", ".join(check.subjects))
    text = rf"\item \textbf{{{check.status}}} [{escape(check.kind)}; {subjects}] {escape(check.claim)}. "
    text += rf"\emph{{{escape(check.method)}}}: {escape(check.detail)}."
    if check.numeric is not None:
        n = check.numeric
        text += rf" mpmath at {n.dps} digits, {n.points} points: {escape(n.quantity)} {escape(n.max_abs)}"
        text += " (agrees)." if n.agrees else r" (\textbf{disagrees})."
    return text


def _table(table: Table) -> list[str]:
    widths = [r"p{0.08\linewidth}", r"p{0.13\linewidth}"] + [r"p{0.3\linewidth}"] * (len(table.header) - 2)
    spec = "".join(widths[: len(table.header)])
    head = " & ".join(rf"\textbf{{{escape(h)}}}" for h in table.header) + r" \\ \hline"
    rows = [" & ".join(escape(c) for c in row) + r" \\" for row in table.rows]
    return [rf"\begin{{longtable}}{{{spec}}}", head, r"\endhead", *rows, r"\end{longtable}"]


def fragment(report: Report) -> str:
    """A LaTeX fragment for one target (for inclusion in a paper)."""
    title = escape(report.target) + (": " + escape(report.title) if report.title else "")
    lines = [rf"\section{{{title}}}", rf"\label{{sec:{report.target}}}"]
    if report.parameters:
        shown = [f"{k} = {_value(v)}" if v != sp.Symbol(k) else f"{k}" for k, v in report.parameters.items()]
        lines.append("Parameters: $" + ",\\ ".join(shown) + "$ (symbols stand for symbolic parameters).")
    for step in report.steps:
        lines.append(rf"\subsection*{{{escape(step.title)}}}")
        if step.text:
            lines.append(escape(step.text).replace("\n", " "))
        if step.equations:
            lines.extend(_align(report.target, step.equations))
        if step.table is not None:
            lines.extend(_table(step.table))
        if step.checks:
            lines.extend([r"\begin{itemize}", *(_check(c) for c in step.checks), r"\end{itemize}"])
    return "\n".join(lines) + "\n"


def document(reports: Sequence[Report]) -> str:
    """One standalone LaTeX document with every target and a summary of the verdicts."""
    counts = summary(check for report in reports for check in report.checks)
    head = [
        r"\documentclass[10pt]{article}",
        r"\usepackage[T1]{fontenc}",
        r"\usepackage{amsmath,amssymb,longtable}",
        r"\usepackage[margin=2cm]{geometry}",
        r"\allowdisplaybreaks",
        rf"\title{{kovrod {escape(__version__)}: derived results for Goriely \& Nizette,"
        r" \emph{Kovalevskaya rods and Kovalevskaya waves}}",
        r"\date{}",
        r"\begin{document}",
        r"\maketitle",
        "Every equation below is derived by kovrod; numbers in the margin are those of the paper where the"
        " derived equation corresponds to a printed one (see the audit for agreement). Verdicts: "
        + ", ".join(f"{n} {s}" for s, n in counts.items()) + ".",
    ]
    return "\n".join(head) + "\n" + "\n".join(fragment(r) for r in reports) + "\\end{document}\n"


__all__ = ["LINE_LIMIT", "document", "escape", "fragment", "tex"]
