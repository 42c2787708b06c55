"""LaTeX rendering of reports: one standalone document, or one fragment per target.

Expressions are typeset by sympy's LaTeX printer with two changes a reader of
the paper expects: a rational coefficient is written in front,
``\\frac{1}{2} k_{2}^{2}`` rather than ``\\frac{k_{2}^{2}}{2}``, and
derivative symbols ``dk1`` print as ``k_{1}'``.  A long sum is broken across
lines.  Prose (titles, sentences, claims, details) is typeset by :func:`prose`:
the toolkit's ASCII mathematics (``k1``, ``c^2``, ``b~``, ``d3 x g``) becomes
inline mathematics, the rest escaped text.

A derived equation that corresponds to a printed one carries the paper's
number only when the audit says the two agree (the report's :class:`kovrod.report.model.Tag`);
otherwise it gets the number with a prime, e.g. (4.1e′), and the note
"printed as ... in the paper".  Labels are ``eq:<target>:<number>`` and unique
in a document: a number shown again refers back to its first place.  The
document uses Latin Modern (``lmodern``, T1): no bitmap fonts.  Output is
deterministic (no dates).

>>> import sympy as sp
>>> from kovrod.core.symbols import k2, g3, dk2
>>> tex(k2**2 / 2 + g3)
'g_{3} + \\\\frac{1}{2} k_{2}^{2}'
>>> tex(-dk2 / 3)
"- \\\\frac{1}{3} k_{2}'"
>>> tex(sp.Symbol("ddk") + sp.Symbol("dphi"))
"k'' + \\\\varphi'"
>>> prose("d_i' = k x d_i; |g|^2 and b~ for c^2 != 1")
"$d_{i}' = k \\\\times d_{i}$; $|g|^{2}$ and $\\\\tilde{b}$ for $c^{2} \\\\neq 1$"
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

import sympy as sp
from sympy.printing.latex import LatexPrinter

from kovrod.core.version import __version__
from kovrod.core.parse import expression
from kovrod.core.params import printable
from kovrod.core.checks import Check
from kovrod.report.model import Equation, Report, Table, paper_number, paper_tag, parameters_text, summary_line

# Sums whose LaTeX is longer than this are broken across lines.
LINE_LIMIT = 100
# The lengths of a line of a report's text wrapped for the terminal (a list item may be shorter or longer).
WRAPPED = (70, 110)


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


_GREEK = {"phi": r"\varphi", "tau": r"\tau", "lam": r"\lambda", "mu": r"\mu", "chi": r"\chi", "pi": r"\pi",
          "sigma": r"\sigma", "kappa": r"\kappa", "gamma": r"\gamma", "alpha": r"\alpha", "rho": r"\rho",
          "omega": r"\omega", "theta": r"\theta", "lambda": r"\lambda", "nu": r"\nu",
          "epsilon": r"\epsilon", "delta": r"\delta", "psi": r"\psi", "xi": r"\xi", "eta": r"\eta", "beta": r"\beta"}
# Symbols that stand for a function value in a polynomial comparison (the twist equation (4.2) is
# compared in sine = sin(phi), cosine = cos(phi)): typeset as the value they stand for.
_STANDINS = {"sine": r"\sin\varphi\,", "cosine": r"\cos\varphi\,"}  # a thin space: cos(phi) k, not cos(phi k)
_FUNCTIONS = {"sqrt", "sech", "cosh", "sinh", "tanh", "cos", "sin", "tan", "exp", "ln", "log", "cn", "dn", "sn",
              "Re", "Im", "det", "div", "mod"}
# Words of sympy's ASCII that name a symbol of their own: oo (infinity), int (an integral sign).
_CONSTANTS = {"oo": r"\infty", "int": r"\int"}
_UNICODE = {"φ": r"\varphi", "π": r"\pi", "λ": r"\lambda", "μ": r"\mu", "τ": r"\tau", "χ": r"\chi", "κ": r"\kappa",
            "γ": r"\gamma", "ρ": r"\rho", "σ": r"\sigma", "ω": r"\omega", "α": r"\alpha", "θ": r"\theta",
            "′": "'", "≤": r"\leq", "≥": r"\geq", "≠": r"\neq", "×": r"\times", "·": r"\cdot", "→": r"\to",
            "≈": r"\approx", "⟨": r"\langle", "⟩": r"\rangle", "√": r"\surd", "²": "^{2}", "³": "^{3}",
            "±": r"\pm", "∞": r"\infty", "∈": r"\in", "−": "-"}


def _derivative_name(name: str) -> str | None:
    """``dX`` -> ``X'`` and ``ddX`` -> ``X''``: the toolkit's naming of arc-length derivatives (not ``delta``)."""
    match = re.fullmatch(r"(d{1,2})([A-Za-z]+\d*)", name)
    if match is None or match.group(2) in ("", "d") or name in _GREEK or name in _FUNCTIONS:
        return None
    return _symbol_tex(match.group(2)) + "'" * len(match.group(1))


def _symbol_tex(name: str) -> str:
    """``k1`` -> ``k_{1}``, ``phi`` -> ``\\varphi``, ``v_k1`` -> ``v_{k1}``, ``sine`` -> ``\\sin\\varphi``,
    ``dk2`` -> ``k_{2}'``, ``A_inf`` -> ``A_{\\infty}``."""
    if name in _STANDINS:
        return _STANDINS[name]
    if (derivative := _derivative_name(name)) is not None:
        return derivative
    match = re.fullmatch(r"([A-Za-z]+?)(\d*)((?:_[A-Za-z0-9]+)*)", name)
    if match is None:
        return sp.latex(sp.Symbol(name))
    base, digits, subscripts = match.groups()
    base = _GREEK.get(base, base if len(base) == 1 else rf"\mathrm{{{base}}}")
    parts = [digits] if digits else []
    parts += [_SUBSCRIPTS.get(s, s) for s in subscripts.split("_") if s]
    return base + (f"_{{{','.join(parts)}}}" if parts else "")


# Subscripts written as words: A_inf is the far field's A_\infty.
_SUBSCRIPTS = {"inf": r"\infty"}


def tex(expr: Any, **settings: Any) -> str:
    """LaTeX of a sympy expression (see the module docstring for the conventions; ``settings`` go to sympy's printer)."""
    expr = expression(expr)
    names = {x: name for x in expr.free_symbols if (name := _derivative_name(x.name)) is not None}
    names.update({x: _symbol_tex(x.name) for x in expr.free_symbols if x not in names and (
        x.name in _GREEK or x.name in _STANDINS or set(x.name.split("_")[1:]) & set(_SUBSCRIPTS))})
    # A primed name (xi_k3'): the prime after the subscript, not inside it.
    names.update({x: _symbol_tex(x.name.rstrip("'")) + "'" * (len(x.name) - len(x.name.rstrip("'")))
                  for x in expr.free_symbols if x not in names and x.name.endswith("'")})
    return printable(expr, _Printer({"symbol_names": names, **settings}).doprint)


def escape(text: str) -> str:
    """Escape LaTeX's special characters in plain text (Greek letters and symbols become mathematics)."""
    replacements = {"\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
                    "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}",
                    "<": r"\textless{}", ">": r"\textgreater{}", "|": r"\textbar{}"}
    replacements.update({char: f"${code}$" for char, code in _UNICODE.items()})
    return "".join(replacements.get(char, char) for char in text)


def label(text: str) -> str:
    """An equation label or a number range as text: a prime as in mathematics, a range with an en dash.

    >>> label("3.2'"), label("2.8-a"), label("177-232")
    ("3.2$'$", '2.8-a', '177--232')
    """
    base = text.rstrip("'")
    primes = len(text) - len(base)
    base = re.sub(r"(?<=\d)-(?=\d)", "--", base)
    return escape(base) + (f"${chr(39) * primes}$" if primes else "")


# ---------------------------------------------------------------- prose

_TOKEN = re.compile(r"""
  (?P<ws>\s+)
 |(?P<ref>(?<![\w^*/.])(?:\d+\.\d+[a-z]'?|\d+\.\d+'|\d+\.\d+-[a-z]{1,4}'?|\d+-[a-z]{3,4}'?)(?![A-Za-z0-9']|-\d))
 |(?P<option>(?<![\w-])--[a-z][a-z-]*(?:\s\d+(?:/\d+)?(?![\w/.]))?)
 |(?P<bars>\|[A-Za-z][a-z]{3,}\|)
 |(?P<mean><[A-Za-z][A-Za-z0-9_]*>)
 |(?P<sup>[²³])
 |(?P<range>(?<![\w^*/.+\-])\d+-\d+(?![\w.]))
 |(?P<derivative>(?<![A-Za-z])d(?:[A-Za-z]\d*(?:\.[A-Za-z]\d*)?|\|[A-Za-z]\w*\|(?:\^\d+)?)?/d(?:[a-z]|chi|tau|phi)
    (?![A-Za-z0-9]))
 |(?P<quoted>(?:(?<=[\[(,])|(?<=[\[(,]\s))'[^'\n]*'(?=[,\])]))
 |(?P<word>[A-Za-zφπλμτχκγρσωαθ][A-Za-z0-9_]*(?:~\d*)?(?:'+(?![A-Za-z]))?(?:\.[A-Za-z][A-Za-z0-9_]*~?)*)
 |(?P<num>\d+(?:\.\d+)?(?:e-?\d+)?)
 |(?P<op>\*\*|<=|>=|!=|->|==|\+-|(?<![\w)\]}~])~(?=[\s\d])|(?<=\))\.(?=[A-Za-z])|[=+\-*/^<>|])
 |(?P<open>[(\[{])
 |(?P<close>[)\]}](?:_[A-Za-z0-9]+|'+(?![A-Za-z]))?)
 |(?P<comma>,)
 |(?P<other>.)
""", re.X | re.S)


def _word_kind(word: str) -> str:
    """``strong`` (surely mathematics), ``weak`` (a single letter: mathematics beside an operator) or ``text``."""
    pieces = word.split(".")
    if len(pieces) > 1:
        return "strong" if all(_word_kind(p) != "text" for p in pieces) and word not in ("e.g", "i.e") else "text"
    base = word.rstrip("'")
    if base != word and "~" not in base and _word_kind(base) == "strong":
        return "strong"  # xi_k3''
    if base != word or "~" in base:
        return "strong" if re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*~?\d*", base) and len(base.rstrip("~0123456789")) <= 3 \
            else "text"
    if base in _GREEK or base in _FUNCTIONS or base in _STANDINS or base in _CONSTANTS or base[0] in _UNICODE:
        return "strong"
    if (greek := re.fullmatch(r"([A-Za-z]+)(\d+|_[A-Za-z0-9]+)", base)) and greek.group(1) in _GREEK:
        return "strong"  # gamma2, kappa3, epsilon_ijl
    if re.fullmatch(r"[A-Za-z]{1,2}\d+(?:_[A-Za-z0-9]+)*|[A-Za-z]_[A-Za-z0-9_]+|[A-Za-z]+_[A-Za-z0-9]", base):
        return "strong"
    return "weak" if len(base) == 1 else "text"


def _word_tex(word: str) -> str:
    if "." in word:
        return r" \cdot ".join(_word_tex(p) for p in word.split("."))
    primes = len(word) - len(word.rstrip("'"))
    base = word.rstrip("'")
    tilde = "~" in base
    name, _, index = base.partition("~")
    if name in _STANDINS:
        body = _STANDINS[name]
    elif name in _CONSTANTS:
        body = _CONSTANTS[name]
    elif name in _FUNCTIONS:
        body = {"sqrt": r"\sqrt"}.get(name, rf"\operatorname{{{name}}}")
    elif name[0] in _UNICODE:
        body = _UNICODE[name[0]] + name[1:]
    else:
        body = _symbol_tex(name)
    if tilde:
        body = rf"\tilde{{{body}}}" + (f"_{{{index}}}" if index else "")
    return body + "'" * primes


_OPS = {"**": "^", "<=": r"\leq", ">=": r"\geq", "!=": r"\neq", "->": r"\to", "==": "=", "*": " ", "|": "|",
        "<": "<", ">": ">", "=": "=", "+": "+", "-": "-", "/": "/", "^": "^", "+-": r"\pm", ".": r"\cdot", "~": r"\sim"}


def _derivative_part(text: str) -> str:
    """``d`` -> ``d``, ``dchi`` -> ``d\\chi``, ``dF`` -> ``dF``, ``dC4`` -> ``dC_{4}``, ``dm.g`` -> ``d(m \\cdot g)``,
    ``d|Bk|^2`` -> ``d|\\mathrm{Bk}|^{2}``: one side of a written derivative ``dF/ds``."""
    name = text[1:]
    if name.startswith("|") or "." in name:  # a norm, or a product (bracketed)
        inner = _math([(m.lastgroup, m.group()) for m in _TOKEN.finditer(name)])
        return "d" + (inner if name.startswith("|") else f"({inner})")
    digits = name.lstrip("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz")
    if digits and digits != name:
        return f"d{name[:-len(digits)]}_{{{digits}}}"
    return "d" + _GREEK.get(name, name)


def _math(tokens: list[tuple[str, str]]) -> str:
    """The LaTeX of a run of tokens recognised as mathematics."""
    out: list[str] = []
    significant = [i for i, (kind, _) in enumerate(tokens) if kind != "ws"]
    for position, (kind, text) in enumerate(tokens):
        if kind == "ws":
            continue
        before = [i for i in significant if i < position]
        after = [i for i in significant if i > position]
        if kind == "word" and text == "x" and before and after \
                and tokens[before[-1]][0] in ("word", "num", "close") and tokens[after[0]][0] in ("word", "num", "open"):
            out.append(r"\times")
        elif kind == "word":
            out.append(_word_tex(text))
        elif kind == "op":
            symbol = _OPS[text]
            neighbours = (tokens[before[-1]][0], tokens[after[0]][0]) if before and after else ("", "")
            factor = neighbours == ("close", "open") and len(after) > 1 and tokens[after[1]][0] == "ref"
            if symbol == " " and (neighbours == ("num", "num") or factor):
                symbol = r"\cdot"
            out.append(symbol)
        elif kind in ("open", "close"):
            bracket, suffix = text[0], text[1:]
            suffix = f"_{{{suffix[1:]}}}" if suffix.startswith("_") else suffix
            out.append({"{": r"\{", "}": r"\}"}.get(bracket, bracket) + suffix)
        elif kind == "sup":
            out.append(_UNICODE[text])
        elif kind == "mean":
            out.append(rf"\langle {_word_tex(text[1:-1])} \rangle")
        elif kind == "derivative":
            top, variable = text.split("/")
            out.append(rf"\frac{{{_derivative_part(top)}}}{{{_derivative_part(variable)}}}")
        elif kind == "ref":
            out.append(r"\text{" + label(text) + "}")
        elif kind == "comma":
            out.append(",")
        elif kind == "num" and "e" in text:
            mantissa, _, exponent = text.partition("e")
            out.append(rf"{mantissa} \cdot 10^{{{int(exponent)}}}")
        else:
            out.append(text)
    # Exponents take the next atom (a number, a word, or a bracketed group) as one group.
    result = " ".join(out)
    result = re.sub(r"\^ (\((?:[^()]|\([^()]*\))*\)|[^ ]+)", lambda m: "^{" + m.group(1).strip("()") + "}"
                    if m.group(1).startswith("(") else "^{" + m.group(1) + "}", result)
    result = result.replace(" ^{", "^{")
    result = re.sub(r"\| ([^|]*?) \|", r"|\1|", result)
    result = re.sub(r" ?([,;]) ?", r"\1 ", result)
    result = result.replace("( ", "(").replace(" )", ")").replace("[ ", "[").replace(" ]", "]")
    return _root_arguments(re.sub(r" {2,}", " ", result).strip())


def _root_arguments(latex: str) -> str:
    """``\\sqrt (17)`` -> ``\\sqrt{17}``: the bracketed argument of a written root goes under the radical.

    >>> _root_arguments(r"1 + \\sqrt (9 (a + 1)) / 2")
    '1 + \\\\sqrt{9 (a + 1)} / 2'
    """
    out, start = [], 0
    for match in re.finditer(r"\\sqrt \(", latex):
        if match.start() < start:
            continue
        depth, end = 1, match.end()
        while end < len(latex) and depth:
            depth += {"(": 1, ")": -1}.get(latex[end], 0)
            end += 1
        if depth:
            break
        out.append(latex[start:match.start()] + r"\sqrt{" + _root_arguments(latex[match.end():end - 1]) + "}")
        start = end
    return "".join(out) + latex[start:]


def _is_math(tokens: list[tuple[str, str]]) -> bool:
    kinds = [(kind, _word_kind(text) if kind == "word" else "") for kind, text in tokens]
    if any(kind in ("derivative", "mean") or kind == "word" and strength == "strong" or kind == "num" and "e" in text
           for (kind, strength), (_, text) in zip(kinds, tokens)):
        return True
    has_atom = any(kind == "word" or kind == "num" for kind, _ in kinds)
    has_word = any(kind == "word" for kind, _ in kinds)
    has_op = any(kind == "op" and text != "-" for kind, text in tokens) or \
        any(kind == "op" for kind, _ in tokens) and has_atom and len(tokens) > 2
    grouped = tokens and tokens[0][0] == "open" and tokens[-1][0] == "close" and has_word
    significant = [(kind, text) for kind, text in tokens if kind != "ws"]
    if [kind for kind, _ in significant] == ["op", "num"] and significant[0][1] in "+-":
        return True  # the sign of a number (-1): not a hyphen
    return has_atom and (has_op or grouped)


def _balanced(tokens: list[tuple[str, str]]) -> bool:
    depth = 0
    for kind, _ in tokens:
        depth += kind == "open"
        depth -= kind == "close"
        if depth < 0:
            return False
    return depth == 0


def _unmatched(tokens: list[tuple[str, str]]) -> int:
    """The position of the first unmatched closing bracket, else of the outermost unmatched opening one.

    >>> _unmatched([("num", "1"), ("open", "("), ("num", "2"), ("close", ")"), ("open", "(")])
    4
    """
    opened: list[int] = []
    for i, (kind, _) in enumerate(tokens):
        if kind == "open":
            opened.append(i)
        elif kind == "close":
            if not opened:
                return i
            opened.pop()
    return opened[0]


def _after_product(run: list[tuple[str, str]]) -> bool:
    """Whether a run of mathematics ends in ``* (``: an equation number there is a factor, e.g. ``C2 = c * (3.3a)``."""
    return [t for t in run if t[0] != "ws"][-2:] == [("op", "*"), ("open", "(")]


def prose(text: str) -> str:
    """Typeset a sentence of the toolkit: its ASCII mathematics as inline mathematics, the rest as text."""
    tokens = [(m.lastgroup, m.group()) for m in _TOKEN.finditer(text)]
    out: list[str] = []
    run: list[tuple[str, str]] = []

    def flush() -> None:
        if [kind for kind, _ in run] == ["ws", "op", "ws"] and run[1][1] in ("-", "+"):
            out.append(f"{run[0][1]}${run[1][1]}${run[2][1]}")  # printed - derived: a minus, not a hyphen
            run.clear()
            return
        while run and run[-1][0] == "ws":
            tail = run.pop()
            flush()
            out.append(tail[1])
            return
        if not run:
            return
        lead = []
        while run and run[0][0] == "ws":
            lead.append(run.pop(0)[1])
        out.append("".join(lead))
        if _balanced(run) and _is_math(run):
            out.append("$" + _math(run) + "$")
        elif not _balanced(run) and len(run) > 1:
            # Split at an unmatched bracket (never inside a matched pair, whose mathematics would be cut
            # across two formulas) and try the pieces: the part before it is balanced.
            cut = _unmatched(run)
            first, middle, rest = run[:cut], run[cut], run[cut + 1:]
            run.clear()
            run.extend(first)
            flush()
            out.append(escape(middle[1]))
            run.extend(rest)
            flush()
        else:
            out.append(escape("".join(t for _, t in run)))
        run.clear()

    depth, previous = 0, ""
    for kind, piece in tokens:
        before, after_apostrophe, previous = previous, previous == "'", piece
        if after_apostrophe and kind == "word":  # the s of "paper's"
            flush()
            out.append(escape(piece))
            continue
        if kind in ("range", "quoted", "bars", "option") or kind == "ref" and not _after_product(run):
            flush()
            depth = 0
            out.append(prose(piece[1:-1]) if kind == "quoted" else escape(piece) if kind == "bars"
                       else r"\texttt{" + escape(piece).replace("--", "-{}-") + "}" if kind == "option" else label(piece))
            continue
        inside = kind in ("ws", "num", "op", "open", "close", "derivative", "ref", "sup", "mean") \
            or (kind == "word" and (_word_kind(piece) != "text" or before == "|" and len(piece) <= 3)) \
            or (kind == "comma" and depth > 0)  # |Bk|: a short word between bars is mathematics
        if inside:
            depth += (kind == "open") - (kind == "close")
            run.append((kind, piece))
            continue
        flush()
        depth = 0
        out.append(escape(piece))
    flush()
    return "".join(out)


def paragraphs(text: str) -> list[str]:
    """The paragraphs of a report's text.  Its lines are either wrapped for the terminal or items of a list;
    a line continues in the next one only where it was wrapped: it does not end a sentence (``.``, ``:``,
    ``?``, ``!``), it is as long as a wrapped line (:data:`WRAPPED` characters), and the next line goes on
    with a word (not with a formula such as ``b - 1 = 0: ...``).

    >>> wrapped = "The polynomial system in the parameters is solved exactly; the conditions on (a, b) are"
    >>> paragraphs(wrapped + "\\nfactored.\\non b - 2 = 0: a**2 - 2*a - 9 = 0\\non b - 2 = 0: a - 5 = 0")
    ['The polynomial system in the parameters is solved exactly; the conditions on (a, b) are factored.', \
'on b - 2 = 0: a**2 - 2*a - 9 = 0', 'on b - 2 = 0: a - 5 = 0']
    """
    out: list[str] = []
    previous = ""
    for line in text.split("\n"):
        if out and not re.search(r"[.:?!]$", previous.rstrip()) and WRAPPED[0] <= len(previous) <= WRAPPED[1] \
                and re.match(r"[a-z][\w'-]*(?:\s+[A-Za-z(]|[,.;:)]|$)", line.lstrip()):
            out[-1] = out[-1].rstrip() + " " + line.lstrip()
        else:
            out.append(line)
        previous = line
    return out


# ---------------------------------------------------------------- equations


def _name(lhs: Any) -> str:
    if not isinstance(lhs, str):
        return tex(lhs)
    base = lhs.rstrip("'")
    prime = "'" * (len(lhs) - len(base))
    if re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", base) and len(base) <= 5:
        return _symbol_tex(base) + prime
    return r"\text{" + prose(lhs) + "}"


def _breakable(latex: str) -> str:
    """Inline mathematics that may break inside brackets (``\\left( ... \\right)`` cannot)."""
    latex = re.sub(r"\\(left|right)(?=[()\[\].|])", "", latex).replace(r"\left\{", r"\{").replace(r"\right\}", r"\}")
    for breakable in (", ", r",\ ", r"\quad", r"\operatorname"):
        latex = latex.replace(breakable, r"\allowbreak" + (" " if breakable[0] == "," else "") + breakable.lstrip(", ")
                              if breakable[0] != "," else breakable + r"\allowbreak ")
    return latex


def _printed_cell(printed: str) -> str:
    """A printed claim in a table cell: its mathematics inline (breakable), its ``\\text`` parts as text."""
    if not _is_latex_math(printed):
        return prose(printed)
    parts = _TEXT.split(printed)
    return "".join(part if i % 2 else (f"${_breakable(part)}$" if part.strip() else part)
                   for i, part in enumerate(parts))


def _value(value: Any, **settings: Any) -> str:
    """LaTeX of a value: expressions, equations, vectors, mappings, matrices, prose (``settings`` go to the printer)."""
    if isinstance(value, sp.MatrixBase):
        rows = [" & ".join(tex(x, **settings) for x in value.row(i)) for i in range(value.rows)]
        return r"\begin{pmatrix}" + r" \\ ".join(rows) + r"\end{pmatrix}"
    if isinstance(value, dict):
        return r",\ ".join(rf"\text{{{prose(str(k))}}}: {_value(v, **settings)}" for k, v in value.items())
    if isinstance(value, (list, tuple)):
        return r"\left(" + ", ".join(_value(v, **settings) for v in value) + r"\right)"
    if isinstance(value, str):
        return r"\text{" + prose(value) + "}"
    if value is None:
        return r"\text{--}"
    if isinstance(value, sp.Eq):
        return f"{tex(value.lhs, **settings)} = {tex(value.rhs, **settings)}"
    return tex(value, **settings)


def _lines(rhs: Any, bracketed: bool = True, limit: int = LINE_LIMIT) -> list[str]:
    """The right-hand side as lines of at most about ``limit`` characters of LaTeX, breaking a long sum
    between its terms (a vector in brackets unless not ``bracketed``: a system of equations after its label)."""
    if isinstance(rhs, sp.Symbol) and not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", rhs.name):
        rhs = rhs.name  # a label written as a symbol (e.g. a list of factors): typeset as prose
    if isinstance(rhs, str) and len(rhs) > LINE_LIMIT // 2:
        chunks, current = [], ""
        for piece in re.split(r"(?<=,) ", rhs):
            if current and len(current) + len(piece) > LINE_LIMIT // 2:
                chunks.append(current)
                current = ""
            current = f"{current} {piece}" if current else piece
        return [r"\text{" + prose(chunk) + "}" for chunk in chunks + [current]]
    vector = isinstance(rhs, (list, tuple))
    whole = _value(rhs) if bracketed or not vector else r",\quad ".join(_value(v) for v in rhs)  # not "= 0,36 a"
    if len(whole) <= limit:
        return [whole]
    if vector and rhs and not any(isinstance(v, (list, tuple, dict)) for v in rhs):
        # A long vector: each component on lines of its own (a long component broken between its terms).
        parts = [[*_lines(v, limit=limit)[:-1], _lines(v, limit=limit)[-1] + ","] for v in rhs]
        parts[-1][-1] = parts[-1][-1][:-1] + (r"\bigr)" if bracketed else "")
        parts[0][0] = (r"\bigl(" if bracketed else "") + parts[0][0]
        return [line for part in parts for line in part]
    if isinstance(rhs, sp.Eq):
        left, right = _lines(rhs.lhs, limit=limit), _lines(rhs.rhs, limit=limit)
        return [*left[:-1], left[-1] + " = " + right[0], *right[1:]]
    if not isinstance(rhs, sp.Add):
        return [whole]
    lines, current = [], ""
    for term in rhs.as_ordered_terms():
        piece = tex(term)
        piece = piece if piece.startswith("-") else "+ " + piece
        if current and len(current) + len(piece) > limit:
            lines.append(current)
            current = ""
        current = f"{current} {piece}" if current else piece
    lines.append(current)
    if lines[0].startswith("+ "):
        lines[0] = lines[0][2:]
    return lines


class _Numbers:
    """The equation numbers of one document: tags from the audit, unique labels."""

    def __init__(self, reports: Sequence[Report] = ()) -> None:
        self.placed: dict[str, str] = {}
        self.reports = list(reports)

    def tag(self, target: str, number: str) -> tuple[str, str]:
        """The ``\\tag``/``\\label`` of an equation and the note that goes with it."""

        if not number:
            return r"\notag", ""
        shown, agrees = paper_number(number, self.reports)
        shown_tex = escape(number) + ("" if agrees else "$'$")
        if shown in self.placed:
            return rf"\tag*{{cf.~(\ref{{{self.placed[shown]}}})}}", ""
        label = f"eq:{target}:{number}" + ("" if agrees else "-derived")
        self.placed[shown] = label
        note = ""
        if not agrees and (tag := paper_tag(number, self.reports)) is not None and tag.claim:
            printed = tag.latex
            shown_printed = f"${printed}$" if _is_latex_math(printed) else prose(printed)
            note = f"({shown_tex}) differs from the paper: printed as {shown_printed} ({escape(number)}) in the paper."
        return rf"\tag{{{shown_tex}}}\label{{{label}}}", note


# ``\text{...}`` with one level of braces inside (e.g. ``\text{$\mathbf{d}_1$ ...}``).
_TEXT = re.compile(r"\\text\{((?:[^{}]|\{[^{}]*\})*)\}")


def _is_latex_math(printed: str) -> bool:
    """Whether a printed claim is LaTeX mathematics (else it is prose, e.g. a list of cases)."""
    outside_text = _TEXT.sub("", printed)
    return not re.search(r"(?<![\\{A-Za-z])[A-Za-z]{4,}", re.sub(r"\\[A-Za-z]+", "", outside_text))


def _glyphs(latex: str) -> int:
    """About how many characters a line of LaTeX shows (commands, braces and scripts' markup not counted).

    >>> _glyphs(r"\\left(a - 4\\right) \\frac{a}{b}")  # (a - 4) ab
    10
    """
    return len(re.sub(r"\s+", " ", re.sub(r"\\(?:left|right)|\\[A-Za-z]+|[{}^_]", "", latex)).strip())


def _align(target: str, equations: Sequence[Equation], numbers: _Numbers) -> list[str]:
    """The equations of one step in an ``align`` block, long sums broken after ``&=``; notes below."""
    rows, notes = [], []
    for index, equation in enumerate(equations):
        following = equations[index + 1].number if index + 1 < len(equations) else None
        # Consecutive components of one printed equation (e.g. the three of (2.2)) share one tag, on the last.
        tag, note = numbers.tag(target, equation.number) if equation.number != following else (r"\notag", "")
        if note:
            notes.append(note)
        system = isinstance(equation.rhs, (list, tuple)) and equation.rhs \
            and all(isinstance(e, sp.Eq) for e in equation.rhs)
        labelled = isinstance(equation.lhs, str) and (isinstance(equation.rhs, sp.Eq) or system)
        # A label and its equation (or system of equations): "balance 1: c_6 - 2 = 0, c_1 + c_5 = 0, ..."; a long
        # label leaves less of the line to them.
        head = r"\text{" + prose(equation.lhs) + r":} &\ " if labelled else f"{_name(equation.lhs)} &= "
        lines = _lines(equation.rhs, bracketed=not labelled, limit=LINE_LIMIT - labelled * _glyphs(head))
        # A short note goes beside the equation where the line leaves room for it, else below.
        remark = rf" \quad \text{{({prose(equation.note)})}}" if equation.note and len(equation.note) < 40 \
            and _glyphs(head) + _glyphs(lines[-1]) + len(equation.note) <= LINE_LIMIT else ""
        if equation.note and not remark:
            notes.append(f"{prose(equation.lhs) if isinstance(equation.lhs, str) else '$' + _name(equation.lhs) + '$'}: "
                         f"{prose(equation.note)}")
        rows.append(f"  {head}{lines[0]}" + (r" \notag" if len(lines) > 1 else f"{remark} {tag}"))
        rows.extend(f"  &\\quad {line}" + (f"{remark} {tag}" if i == len(lines) - 2 else r" \notag")
                    for i, line in enumerate(lines[1:]))
    block = [r"\begin{align}", " \\\\\n".join(rows), r"\end{align}"]
    # Notes and checks are set ragged right: a long formula may start a line without stretching the one before.
    return block + [f"{{\\raggedright\\noindent {note}\\par}}\n" for note in notes]


# ---------------------------------------------------------------- checks and tables


def _witness(witness: dict) -> str:
    parts = []
    for name, value in witness.items():
        if isinstance(value, str) and re.fullmatch(r"-?\d+(/\d+)?|-?\d*\.\d+(e-?\d+)?", value):
            parts.append(f"{_symbol_tex(name) if re.fullmatch(r'[A-Za-z][A-Za-z0-9_]*', name) else prose(name)} = {value}")
        else:
            parts.append(rf"\text{{{prose(str(name))}: {prose(str(value))}}}")
    return ", ".join(f"${part}$" for part in parts)  # one formula per coordinate: the line may break between them


def _check(check: Check) -> str:
    subjects = prose(", ".join(check.subjects))
    role = "" if check.role == "claim" else rf" (\emph{{{check.role}}})"
    text = rf"\item \textbf{{{check.status}}}{role} [{escape(check.kind)}; {subjects}] {prose(check.claim)}. "
    text += rf"\emph{{{escape(check.method)}}}: {prose(check.detail)}."
    if check.witness is not None:
        text += r" Witness: " + (_witness(dict(check.witness)) if check.witness else "every point") + "."
    if check.numeric is not None:
        n = check.numeric
        text += rf" mpmath at {n.dps} digits, {n.points} points: {prose(n.quantity)} {prose(n.max_abs)}"
        text += " (agrees)." if n.agrees else r" (\textbf{disagrees})."
    return text


def _columns(fractions: Sequence[float], unhyphenated: frozenset[int] = frozenset()) -> str:
    """Ragged-right paragraph columns; those in ``unhyphenated`` (narrow prose) never hyphenate a word."""
    return "".join(rf">{{\raggedright\arraybackslash\hspace{{0pt}}{_NO_HYPHENS if i in unhyphenated else ''}}}"
                   rf"p{{\dimexpr {f:.3f}\linewidth-2\tabcolsep\relax}}" for i, f in enumerate(fractions))


_NO_HYPHENS = r"\hyphenpenalty=10000"


def _longtable(header: Sequence[str], rows: Sequence[Sequence[str]], fractions: Sequence[float],
               unhyphenated: frozenset[int] = frozenset()) -> list[str]:
    head = " & ".join(rf"\textbf{{{h}}}" for h in header) + r" \\ \hline"
    return [r"{\small\setlength{\tabcolsep}{3pt}",
            rf"\begin{{longtable}}{{@{{}}{_columns(fractions, unhyphenated)}@{{}}}}",
            head, r"\endhead", *(" & ".join(row) + r" \\" for row in rows), r"\end{longtable}}"]


def _table(table: Table) -> list[str]:
    n = len(table.header)
    if n >= 5:
        # A wide table: columns as wide as the square root of their mean text, and never narrower than
        # their longest word (about 1 % of the line per character in the table's small type).
        weights = [max(sum(len(row[i]) for row in table.rows) / max(len(table.rows), 1), 1) ** 0.5
                   for i in range(n)]
        longest = [max((len(word) for row in (table.header, *table.rows) for word in re.split(r"[\s\-/]+", row[i])),
                       default=1) for i in range(n)]
        fractions = [max(w / sum(weights), 0.07, 0.011 * (chars + 2)) for w, chars in zip(weights, longest)]
        fractions = [round(f / sum(fractions), 3) for f in fractions]
        fractions[-1] = round(1 - sum(fractions[:-1]), 3)
    else:
        first = 0.16 if n > 2 else 0.3
        fractions = [first] + [(1 - first) / (n - 1)] * (n - 1)
    return _longtable([prose(h) for h in table.header], [[prose(c) for c in row] for row in table.rows], fractions)


def _is_cases(value: Any) -> bool:
    """Whether a derived value is a catalogue of cases: name -> (points (a, b), curves in a and b)."""
    return isinstance(value, dict) and bool(value) and all(
        isinstance(v, tuple) and len(v) == 2 and all(isinstance(part, (list, tuple)) for part in v) for v in value.values())


def _cases_cell(cases: dict) -> str:
    """A catalogue of cases readably: ``Goryachev--Chaplygin: points $(\\frac{1}{4}, 1)$; curves: none``.

    >>> import sympy as sp
    >>> a, b = sp.symbols("a b")
    >>> print(_cases_cell({"Corlis-Field": ([], []), "X": ([(sp.Rational(1, 2), 1)], [a - b])}))
    Corlis--Field: points: none; curves: none. X: points $(\\frac{1}{2}, \\allowbreak 1)$; curves $a - b = 0$.
    """
    def listed(kind: str, items: Sequence[str]) -> str:
        return f"{kind}: none" if not items else f"{kind} " + ", ".join(f"${item}$" for item in items)

    entries = []
    for name, (points, curves) in cases.items():
        shown_points = [_breakable(_value(tuple(point))) for point in points]
        shown_curves = [f"{_breakable(tex(curve))} = 0" for curve in curves]
        entries.append(f"{re.sub(r'(?<=[a-z])-(?=[A-Z])', '--', escape(name))}: "
                       f"{listed('points', shown_points)}; {listed('curves', shown_curves)}")
    return ". ".join(entries) + "."


def _audit_table(rows: Sequence[dict]) -> list[str]:
    """The audit with the printed and the derived forms as mathematics and the witness of every refutation."""
    cells = []
    for row in rows:
        printed = row["printed"]
        printed = _printed_cell(printed)
        derived = row["derived"]
        derived = "--" if derived is None else prose(derived) if isinstance(derived, str) else \
            _cases_cell(derived) if _is_cases(derived) else "$" + _breakable(_value(derived, long_frac_ratio=2)) + "$"
        note = prose(row["difference"]) if row["difference"] else "--"
        check = row.get("check")
        if check is not None and check.status == "refuted" and check.witness:
            note += r"; witness " + _witness(dict(check.witness))
        cells.append([label(row.get("label", row["number"])), escape(row["status"]), prose(row["what"]), printed, derived, note])
    return _longtable(["eq.", "status", "claim", "printed", "derived", "difference, witness"], cells,
                      [0.075, 0.115, 0.14, 0.205, 0.215, 0.25], unhyphenated=frozenset({2}))


def fragment(report: Report, numbers: _Numbers | None = None) -> str:
    """A LaTeX fragment for one target (for inclusion in a paper)."""

    numbers = numbers or _Numbers()
    title = escape(report.target) + (": " + prose(report.title) if report.title else "")
    lines = [rf"\section{{{title}}}", rf"\label{{sec:{report.target}}}"]
    if report.parameters:
        lines.append("Parameters: " + prose(parameters_text(report.parameters)) + ".")
    for index, step in enumerate(report.steps):
        lines.append(rf"\subsection*{{{prose(step.title)}}}")
        if step.text:
            lines.append("\n\n".join(prose(paragraph) for paragraph in paragraphs(step.text)))
        if step.equations:
            lines.extend(_align(report.target, step.equations, numbers))
        if step.table is not None:
            if report.target == "audit" and index == 0 and "rows" in report.data:
                lines.extend(_audit_table(report.data["rows"]))
            else:
                lines.extend(_table(step.table))
        if step.checks:
            lines.extend([r"\begin{itemize}\raggedright", *(_check(c) for c in step.checks), r"\end{itemize}"])
    return "\n".join(lines) + "\n"


def style() -> str:
    """``kovrod.sty``, the package a fragment needs (shipped in ``kovrod/tex``; ``--out`` writes it beside the fragments).

    >>> tuple(line for line in style().splitlines() if "longtable" in line)
    ('\\\\RequirePackage{amsmath,amssymb,longtable,array}',)
    """
    from importlib.resources import files

    return files("kovrod").joinpath("tex/kovrod.sty").read_text(encoding="utf-8")


def _preamble() -> list[str]:
    """The lines of :func:`style` for a document's own preamble (the same packages and settings)."""
    return [line.replace(r"\RequirePackage", r"\usepackage") for line in style().splitlines()
            if line and not line.startswith(("%", r"\NeedsTeXFormat", r"\ProvidesPackage"))]


def document(reports: Sequence[Report]) -> str:
    """One standalone LaTeX document with every target and a summary of the verdicts."""

    numbers = _Numbers(reports)
    verdicts = summary_line(check for report in reports for check in report.checks)
    head = [
        r"\documentclass[10pt]{article}",
        *_preamble(),
        r"\usepackage[margin=2cm]{geometry}",
        rf"\title{{kovrod {escape(__version__)}: derived results for Goriely \& Nizette,"
        r" \emph{Kovalevskaya rods and Kovalevskaya waves}}",
        r"\author{}",
        r"\date{}",
        r"\begin{document}",
        r"\maketitle",
        "Every equation below is derived by kovrod.  A number in the margin is the paper's only where the audit"
        " finds the derived equation equal to the printed one (possibly after a stated renaming); a derived"
        " equation that differs from the print carries the number with a prime, e.g.\\ (4.1e$'$), and the printed"
        " form beside it.  Verdicts: " + escape(verdicts.split(": ", 1)[1]) + ".",
    ]
    return "\n".join(head) + "\n" + "\n".join(fragment(r, numbers) for r in reports) + "\\end{document}\n"


__all__ = ["LINE_LIMIT", "document", "escape", "fragment", "paragraphs", "prose", "style", "tex"]
