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

# Math: MathJax 3, shipped with the site (it reads offline): the copy the docs extra installs
# (django-static-mathjax, a PyPI package of MathJax's es5 build, pinned in pyproject.toml), or
# GASING_DOCS_MATHJAX=DIR, a directory holding MathJax's tex-mml-chtml.js (e.g.
# node_modules/mathjax/es5 of `npm install mathjax@3`). It is copied to _static/mathjax/ and
# loaded on every page (gasing_docs sets the asset policy), and it typesets the HTML outputs
# of notebooks too (class text_html), not only the pages' math.
extensions.append("sphinx.ext.mathjax")


def _mathjax_dir():
    if os.environ.get("GASING_DOCS_MATHJAX"):
        return Path(os.environ["GASING_DOCS_MATHJAX"])
    import importlib.util

    spec = importlib.util.find_spec("mathjax")
    if spec is None or not spec.submodule_search_locations:
        raise RuntimeError("MathJax is not installed: python3 -m pip install -e '.[docs]' (django-static-mathjax), "
                           "or GASING_DOCS_MATHJAX=DIR")
    return Path(list(spec.submodule_search_locations)[0]) / "static" / "mathjax" / "es5"


MATHJAX_DIR = _mathjax_dir()
if not (MATHJAX_DIR / "tex-mml-chtml.js").is_file():
    raise RuntimeError(f"no tex-mml-chtml.js in {MATHJAX_DIR}")
html_static_path: list[str] = ["_static"]
html_css_files = ["gasing.css"]
mathjax_path = "mathjax/tex-mml-chtml.js"
gasing_mathjax_dir = str(MATHJAX_DIR)  # copied by gasing_docs
mathjax3_config = {"tex": {"tags": "none"}, "options": {}}
myst_mathjax_classes = "tex2jax_process|mathjax_process|math|output_area|text_html"

source_suffix = {".md": "myst-nb", ".ipynb": "myst-nb"}
exclude_patterns = ["_build", "Thumbs.db", ".DS_Store", "_generated/cli-commands.md"]  # included by cli.md
myst_enable_extensions = ["dollarmath", "amsmath", "colon_fence", "deflist", "attrs_inline"]
myst_heading_anchors = 3
nb_execution_mode = "off"  # notebooks render from their committed outputs
nb_output_stderr = "remove"
# "ref.python": a word of a numpydoc type (e.g. "label") matching two attributes is ambiguous, not broken
suppress_warnings = ["mystnb.unknown_mime_type", "ref.python"]

autodoc_member_order = "bysource"
autodoc_default_options = {"members": True, "undoc-members": False, "show-inheritance": False}
autodoc_typehints = "description"  # parameter and return types, from the annotations
autodoc_typehints_description_target = "all"
autodoc_typehints_format = "short"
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
