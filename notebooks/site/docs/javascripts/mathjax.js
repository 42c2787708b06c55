// MathJax 3 (served with the site, assets/mathjax): arithmatex's \( \) and \[ \] on the Markdown pages and in the
// docstrings, $ $ and $$ $$ in the notebooks' Markdown cells and LaTeX outputs (sympy's); code and pre stay as written.
window.MathJax = {
  tex: {
    inlineMath: [["\\(", "\\)"], ["$", "$"]],
    displayMath: [["\\[", "\\]"], ["$$", "$$"]],
    processEscapes: true,
    processEnvironments: true
  }
};
