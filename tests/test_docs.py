"""The documentation's generated reference pages come from the code (the site itself is
built in CI with warnings as errors: .ci/run, stage docs)."""

import importlib.util
import re
from pathlib import Path

import pytest

from gasing.mechanism import schema

pytest.importorskip("sphinx")

ROOT = Path(__file__).resolve().parent.parent


def _extension():
    spec = importlib.util.spec_from_file_location("gasing_docs", ROOT / "docs" / "_ext" / "gasing_docs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_spec_key_page_lists_every_key_the_reader_accepts():
    page = _extension().spec_keys_page()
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
