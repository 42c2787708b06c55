"""A griffe extension of the kovrod site: docstrings written for Sphinx and doctest, read as Markdown.

The API reference renders docstrings as Markdown, where a doctest example runs into one paragraph and a
Sphinx role (``:func:`name```) shows literally.  Each run of ``>>>`` lines with its output becomes a
``pycon`` code block, and each role its name in code.
"""

from __future__ import annotations

import re

import griffe

ROLE = re.compile(r":(?:func|class|meth|data|mod|attr|exc|obj):`~?([^`]+)`")


def markdown(text: str) -> str:
    """``text`` with its doctest examples fenced and its roles turned into code.

    >>> text = markdown("See :func:`kovrod.analysis.cases.catalogue`.\\n\\n" + ">" * 3 + " 1 + 1\\n2\\n\\nAfter.")
    >>> tuple(text.splitlines())[:3], tuple(text.splitlines())[5:]
    (('See `kovrod.analysis.cases.catalogue`.', '', '```pycon'), ('```', '', 'After.'))
    """
    out: list[str] = []
    lines = ROLE.sub(r"`\1`", text).splitlines()
    index = 0
    while index < len(lines):
        line = lines[index]
        if not line.lstrip().startswith(">>>"):
            out.append(line)
            index += 1
            continue
        indent = line[: len(line) - len(line.lstrip())]
        block = []
        while index < len(lines) and lines[index].strip():  # an example runs to the next blank line
            block.append(lines[index][len(indent):] if lines[index].startswith(indent) else lines[index].lstrip())
            index += 1
        out += [f"{indent}```pycon", *(f"{indent}{b}" for b in block), f"{indent}```"]
    return "\n".join(out)


class Docstrings(griffe.Extension):
    """Rewrite every docstring with :func:`markdown` once the object tree is loaded."""

    def on_object(self, *, obj: griffe.Object, **kwargs) -> None:
        if obj.docstring is not None:
            obj.docstring.value = markdown(obj.docstring.value)
