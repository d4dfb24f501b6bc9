"""The design notes the code cites are in the repository (docs/design.md), and every
"docs/design.md §n" names a section that is there."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DESIGN = ROOT / "docs" / "design.md"


def test_every_design_reference_names_a_section_of_docs_design():
    sections = set(re.findall(r"^## (\d+)\. ", DESIGN.read_text(encoding="utf-8"), flags=re.M))
    assert sections == {str(i) for i in range(1, 9)}
    cited = {}
    for path in [*ROOT.glob("gasing/**/*.py"), *ROOT.glob("tests/*.py"), ROOT / "README.md"]:
        text = path.read_text(encoding="utf-8")
        for n in re.findall(r"docs/design\.md\s+§(\d+)", text):
            cited.setdefault(n, []).append(path.name)
        assert "../shared/" + "DESIGN" not in text, path
    assert cited and set(cited) <= sections, cited
