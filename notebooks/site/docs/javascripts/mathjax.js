// MathJax 3 (served with the site, assets/mathjax): arithmatex's \( \) and \[ \] on the Markdown pages and in the
// docstrings, $ $ and $$ $$ in the notebooks' Markdown cells and LaTeX outputs (sympy's); code, pre and the
// copy buttons' text stay as written.
window.MathJax = {
  tex: {
    inlineMath: [["\\(", "\\)"], ["$", "$"]],
    displayMath: [["\\[", "\\]"], ["$$", "$$"]],
    processEscapes: true,
    processEnvironments: true
  },
  options: {
    // mkdocs-jupyter keeps each code cell's source in a hidden div for its copy button: typeset there, the
    // copied code would lose its "$...$" labels.
    ignoreHtmlClass: "clipboard-copy-txt"
  }
};
