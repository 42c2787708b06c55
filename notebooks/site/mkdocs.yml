# The kovrod documentation site: python -m mkdocs build --strict -f notebooks/site/mkdocs.yml
site_name: kovrod
site_description: Symbolic integrability analysis of elastic rods, after Goriely and Nizette
docs_dir: !ENV [KOVROD_DOCS_DIR, docs]
site_dir: !ENV [KOVROD_SITE_DIR, ../../build/site]
theme:
  name: material
  features: [navigation.sections, content.code.copy]
markdown_extensions:
  - admonition
  - tables
  - toc:
      permalink: true
  - pymdownx.arithmatex:
      generic: true
  - pymdownx.superfences
# MathJax 3, served with the site (hooks.py copies it into assets/mathjax): pages render offline.
extra_javascript:
  - javascripts/mathjax.js
  - assets/mathjax/tex-mml-chtml.js
hooks:
  - hooks.py
plugins:
  - search
  - mkdocs-jupyter:
      # The notebooks are executed when the site is built, so their outputs (figures included) are rendered.
      execute: !ENV [KOVROD_DOCS_EXECUTE, true]
      allow_errors: false
      include_source: true
      cache: false  # its cache would be written into the folder the build runs in
  - mkdocstrings:
      handlers:
        python:
          paths: [../..]
          options:
            docstring_style: null
            extensions:
              - docstrings.py:Docstrings  # doctest examples as code blocks, Sphinx roles as code
            show_source: false
            members_order: source
nav:
  - Home: index.md
  - Your own rod: your-own-rod.md
  - How to read a verdict: reading-a-verdict.md
  - Work and precision: work-precision.md
  - Architecture: architecture.md
  - Notebooks:
      - 01 — Kirchhoff and Kovalevskaya: notebooks/01_kirchhoff_and_kovalevskaya.ipynb
      - 02 — Twistless rods: notebooks/02_twistless_rods.ipynb
      - 03 — Kovalevskaya waves: notebooks/03_kovalevskaya_waves.ipynb
      - 04 — Integrable cases: notebooks/04_integrable_cases.ipynb
      - 05 — Speed and accuracy: notebooks/05_speed_and_accuracy.ipynb
      - 06 — Integrability search: notebooks/06_integrability_search.ipynb
      - 07 — Chaos map: notebooks/07_chaos_map.ipynb
      - 08 — My rod: notebooks/08_my_rod.ipynb
      - 09 — Non-integrability: notebooks/09_nonintegrability.ipynb
      - 10 — Stability: notebooks/10_stability.ipynb
  - API reference: api.md
