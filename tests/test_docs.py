"""The documentation's generated reference pages come from the code (the site itself is
built in CI with warnings as errors: .ci/run, stage docs)."""

import importlib.util
import re
from pathlib import Path

import pytest

from gasing.mechanism import schema

pytest.importorskip("sphinx")

ROOT = Path(__file__).resolve().parent.parent


def docs_extension():
    """docs/_ext/gasing_docs.py, loaded as a module (it is not a package; test_catalogue_pages reads it too)."""
    spec = importlib.util.spec_from_file_location("gasing_docs", ROOT / "docs" / "_ext" / "gasing_docs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_spec_key_page_lists_every_key_the_reader_accepts():
    page = docs_extension().spec_keys_page()
    sections = re.split(r"^## ", page, flags=re.M)[1:]
    assert len(sections) == len(schema.key_tables())
    for section, ((table, variant), keys) in zip(sections, schema.key_tables().items()):
        listed = re.findall(r"^\| `([a-z_]+)` \|", section, flags=re.M)
        assert listed == list(keys), (table, variant)


def test_every_page_is_in_the_table_of_contents():
    docs = ROOT / "docs"
    index = (docs / "index.md").read_text(encoding="utf-8")
    for page in docs.glob("*.md"):
        if page.stem != "index":
            assert f"\n{page.stem}\n" in index, page.name


def test_docs_generated_is_not_committed_and_the_docs_say_where_it_comes_from():
    """docs/_generated (issue #18): ignored by git, never tracked, written by the Sphinx
    extension; every page the docs link into it is one the extension writes."""
    import subprocess

    git = ["git", "-C", str(ROOT)]
    if subprocess.run([*git, "rev-parse"], capture_output=True).returncode != 0:
        pytest.skip("not a git checkout")
    assert subprocess.run([*git, "check-ignore", "-q", "docs/_generated/spec-keys.md"]).returncode == 0
    assert subprocess.run([*git, "ls-files", "docs/_generated"], capture_output=True, text=True).stdout == ""
    source = (ROOT / "docs" / "_ext" / "gasing_docs.py").read_text(encoding="utf-8")
    written = set(re.findall(r'OUT / "([^"]+)"', source))
    assert {"spec-keys.md", "catalogue", "notebooks", "citation.md", "cli-commands.md"} <= written
    pages = {p.name: p.read_text(encoding="utf-8") for p in (ROOT / "docs").glob("*.md")}
    pages["conf.py"] = (ROOT / "docs" / "conf.py").read_text(encoding="utf-8")
    linked = {m for text in pages.values() for m in re.findall(r"_generated/([A-Za-z0-9_.-]+)", text)}
    assert linked, "no link into _generated found"
    for name in linked:
        assert name in written or f"{name}.md" in written, f"docs link _generated/{name}, which nothing writes"
    index = pages["index.md"]
    assert "docs/_generated/" in index and "not committed" in index and "gasing_docs.py" in index


# -- the built site, typeset in a browser ------------------------------------------------------
# The docs stage of .ci/run builds the site and runs these with GASING_DOCS_SITE=docs/_build/html;
# elsewhere they skip (they need the built site and Debian's chromium).

import os  # noqa: E402
import shutil  # noqa: E402
import subprocess  # noqa: E402
from html.parser import HTMLParser  # noqa: E402

SITE = os.environ.get("GASING_DOCS_SITE")
RAW_TEX = ("\\(", "\\[", "\\begin")


class _Text(HTMLParser):
    """The rendered text of a page outside code, scripts and typeset math, and MathJax's
    error marks."""

    SKIP = {"pre", "code", "script", "style", "mjx-container", "textarea"}

    def __init__(self):
        super().__init__()
        self.depth, self.text, self.errors = 0, [], []

    def handle_starttag(self, tag, attrs):
        if tag == "mjx-merror" or any(k == "data-mjx-error" for k, _ in attrs):
            self.errors.append(dict(attrs).get("data-mjx-error", tag))
        if tag in self.SKIP:
            self.depth += 1

    def handle_endtag(self, tag):
        if tag in self.SKIP and self.depth:
            self.depth -= 1

    def handle_data(self, data):
        if not self.depth:
            self.text.append(data)


def _browser():
    found = shutil.which("chromium") or shutil.which("chromium-browser")
    if found is None:
        if os.environ.get("CI") == "true":
            pytest.fail("chromium is not installed (APT_PACKAGES in .ci/run)")
        pytest.skip("chromium is not installed")
    return found


def typeset_dom(page: Path) -> str:
    """The page's DOM after MathJax ran, from headless chromium (no network: file://)."""
    out = subprocess.run(
        [_browser(), "--headless", "--no-sandbox", "--disable-gpu", "--virtual-time-budget=20000",
         "--dump-dom", page.resolve().as_uri()],
        capture_output=True, text=True, timeout=120, check=True)
    return out.stdout


def _pages():
    if not SITE:
        return []
    root = Path(SITE)
    return sorted(p for p in root.rglob("*.html") if "_static" not in p.parts and "_modules" not in p.parts
                  and p.name not in ("search.html", "genindex.html", "py-modindex.html"))


@pytest.mark.slow
@pytest.mark.skipif(not SITE, reason="GASING_DOCS_SITE (a built site) not given")
def test_every_page_of_the_built_site_typesets_its_math():
    pages = _pages()
    assert len(pages) > 20, pages
    failures = []
    for page in pages:
        dom = typeset_dom(page)
        html = page.read_text(encoding="utf-8")
        if 'class="math notranslate' in html and "<mjx-container" not in dom:
            failures.append(f"{page.relative_to(SITE)}: MathJax did not run")
        parser = _Text()
        parser.feed(dom)
        text = "".join(parser.text)
        raw = [t for t in RAW_TEX if t in text] + re.findall(r"\$[^$\s][^$]{0,80}\$", text)[:3]  # $x$ left as text
        if raw or parser.errors:
            failures.append(f"{page.relative_to(SITE)}: raw {raw}, MathJax errors {parser.errors[:3]}")
    assert not failures, "\n".join(failures)


@pytest.mark.slow
@pytest.mark.skipif(not SITE, reason="GASING_DOCS_SITE (a built site) not given")
def test_the_built_site_loads_mathjax_from_itself():
    for page in _pages():
        html = page.read_text(encoding="utf-8")
        assert "cdn.jsdelivr" not in html and "mathjax/tex-mml-chtml.js" in html, page
    assert (Path(SITE) / "_static" / "mathjax" / "tex-mml-chtml.js").is_file()
