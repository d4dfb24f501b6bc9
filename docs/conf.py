"""Sphinx configuration of gasing's documentation (build: see docs/index.md)."""

import os
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE / "_ext"))

import gasing  # noqa: E402

project = "gasing"
author = "the gasing developers"
copyright = "2026, the gasing developers"
release = version = gasing.__version__

extensions = [
    "sphinx.ext.autodoc",
    "sphinx.ext.napoleon",
    "sphinx.ext.doctest",
    "sphinx.ext.viewcode",
    "myst_nb",
    "gasing_docs",
]

# Math: MathJax, from its CDN by default. GASING_DOCS_MATHJAX=DIR (a directory holding
# MathJax's tex-mml-chtml.js, e.g. node_modules/mathjax/es5 of `npm install mathjax@3`)
# ships that copy with the site instead, for reading it offline.
extensions.append("sphinx.ext.mathjax")
_local_mathjax = os.environ.get("GASING_DOCS_MATHJAX")
html_static_path = []
if _local_mathjax:
    html_static_path.append(_local_mathjax)
    mathjax_path = "tex-mml-chtml.js"

source_suffix = {".md": "myst-nb", ".ipynb": "myst-nb"}
exclude_patterns = ["_build", "Thumbs.db", ".DS_Store", "_generated/cli-commands.md"]  # included by cli.md
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist"]
myst_heading_anchors = 3
nb_execution_mode = "off"  # notebooks render from their committed outputs
nb_output_stderr = "remove"
# "ref.python": a word of a numpydoc type (e.g. "label") matching two attributes is ambiguous, not broken
suppress_warnings = ["mystnb.unknown_mime_type", "ref.python"]

autodoc_member_order = "bysource"
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": False}
autodoc_typehints = "none"
napoleon_numpy_docstring = True
napoleon_google_docstring = False
napoleon_use_rtype = False
napoleon_use_ivar = True

doctest_global_setup = f"import gasing\nfrom pathlib import Path\nREPO = Path({str(HERE.parent)!r})  # the repository"
# the docstrings' examples (plain >>> blocks) run in the test suite (--doctest-modules), each in
# its module's namespace; this builder runs the pages' {doctest} blocks
doctest_test_doctest_blocks = ""

html_theme = "furo"
html_title = f"gasing {release}"
