"""MkDocs hooks of the kovrod site: MathJax 3 served with the site, the notebooks' own MathJax 2 loader removed.

The site typesets with one MathJax, 3.2.2, configured in ``docs/javascripts/mathjax.js`` and copied into the
built site (``assets/mathjax``), so that pages render offline.  Its files come from ``KOVROD_MATHJAX`` (a
MathJax 3 ``es5`` folder, e.g. from ``npm pack mathjax@3.2.2``) or from a cache that ``npm pack`` fills once
(``$XDG_CACHE_HOME/kovrod``, default ``~/.cache/kovrod``).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import tarfile
import tempfile
from pathlib import Path

from mkdocs.exceptions import PluginError

MATHJAX = "3.2.2"
# nbconvert's template puts a MathJax 2 configuration and a CDN loader into every notebook page.
NOTEBOOK_MATHJAX = re.compile(r"<!-- Load mathjax -->.*?<!-- End of mathjax configuration -->", re.S)


def mathjax_folder() -> Path:
    """The ``es5`` folder of MathJax :data:`MATHJAX`: ``KOVROD_MATHJAX``, or the cache (filled by npm)."""
    given = os.environ.get("KOVROD_MATHJAX")
    if given:
        if not (Path(given) / "tex-mml-chtml.js").is_file():
            raise PluginError(f"KOVROD_MATHJAX={given} has no tex-mml-chtml.js: pass the es5 folder of MathJax 3.")
        return Path(given)
    cache = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "kovrod" / f"mathjax-{MATHJAX}"
    folder = cache / "package" / "es5"
    if (folder / "tex-mml-chtml.js").is_file():
        return folder
    npm = shutil.which("npm")
    if npm is None:
        raise PluginError(f"the site serves MathJax {MATHJAX}: install npm (Debian: apt-get install npm) "
                          "or set KOVROD_MATHJAX to the es5 folder of a MathJax 3 copy.")
    with tempfile.TemporaryDirectory() as scratch:
        subprocess.run([npm, "pack", f"mathjax@{MATHJAX}", "--pack-destination", scratch], check=True,
                       capture_output=True, timeout=300)
        with tarfile.open(Path(scratch) / f"mathjax-{MATHJAX}.tgz") as archive:
            archive.extractall(cache, filter="data")
    return folder


def on_config(config):
    """Find (or fetch) MathJax before anything is built, so a missing copy fails the build at once.

    ``KOVROD_DOCS_EXECUTE_ONLY=NAME.ipynb`` executes that notebook only (the others render as committed,
    without outputs): a quick build that still runs a notebook where the full build runs them.
    """
    mathjax_folder()
    only = os.environ.get("KOVROD_DOCS_EXECUTE_ONLY")
    if only:
        folder = Path(config["docs_dir"]) / "notebooks"
        if not (folder / only).is_file():
            raise PluginError(f"KOVROD_DOCS_EXECUTE_ONLY={only}: pass the file name of a notebook in {folder}.")
        config.plugins["mkdocs-jupyter"].config["execute_ignore"] = [
            f"notebooks/{path.name}" for path in sorted(folder.glob("*.ipynb")) if path.name != only]
    return config


def on_post_page(output: str, page, config) -> str:
    """Drop the MathJax 2 configuration and CDN loader that nbconvert writes into each notebook page."""
    return NOTEBOOK_MATHJAX.sub("", output)


def on_post_build(config) -> None:
    """Copy MathJax into the built site, where ``extra_javascript`` loads it from."""
    shutil.copytree(mathjax_folder(), Path(config["site_dir"]) / "assets" / "mathjax", dirs_exist_ok=True)
