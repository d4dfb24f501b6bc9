"""The whole Gepetto collection (example-parallel-robots at 52e64b3), robot by robot: every
robot derives, or is refused with a one-line reason naming the feature gasing does not support;
the list is docs/import.md's table, and this test keeps the two the same."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

import gasing
from gasing.errors import SpecError
from gasing.importers.urdf import read_urdf

ROBOTS = Path(__file__).parent / "data" / "example-parallel-robots" / "robots"
DOCS = Path(__file__).parent.parent / "docs" / "import.md"

#: robot -> (mechanisms derived, [what each refused group's reason names]); None: not readable
#: (upstream lacks one of the two files).
RESULTS: dict[str, tuple[int, list[str]] | None] = {
    "5bar_linkage": (1, []),
    "5bar_linkage_iso3d": (1, []),
    "5bar_linkage_iso6d": (1, []),
    "battobot_6d": (4, []),
    "cassie_like": (2, []),
    "digit_like": (2, []),
    "digit_like_2legs": (4, []),
    "digit_like_2legs_6D": (4, []),
    "digit_like_2legs_old": (4, []),
    "disney_like": (0, ["coupled loops that are not planar"]),
    "disney_robot": (0, ["(SPHERICAL) in coupled loops", "(SPHERICAL) in coupled loops"]),
    "kangaroo_like": (0, ["(prismatic) in coupled loops", "has no supported cut", "no supported cut"]),
    "kangaroo_like_2leg": None,
    "kangaroo_like_2legs": (0, ["is 3d: a sphere in coupled planar loops", "has no supported cut", "no supported cut",
                                "is 3d: a sphere in coupled planar loops", "has no supported cut", "no supported cut"]),
    "robot_delta": (1, []),
    "talos_like": (1, []),
    "true_talos_2_legs": None,
    "wl16_like": (1, []),
}


def test_the_table_covers_the_collection():
    assert sorted(RESULTS) == sorted(p.name for p in ROBOTS.iterdir() if p.is_dir())
    table = DOCS.read_text()
    for robot in RESULTS:
        assert re.search(rf"^\| [^|]*\b{re.escape(robot)}\b", table, re.M), robot


@pytest.mark.slow
@pytest.mark.parametrize("robot", sorted(RESULTS))
def test_robot_derives_or_is_refused_naming_the_feature(robot):
    expected = RESULTS[robot]
    folder = ROBOTS / robot
    if expected is None:
        with pytest.raises(SpecError, match="cannot read"):
            read_urdf(folder / "robot.urdf", folder / "robot.yaml")
        return
    imp = read_urdf(folder / "robot.urdf", folder / "robot.yaml")
    derived, reasons = expected
    assert len(imp.mechanisms) == derived
    assert len(imp.refused) == len(reasons)
    for (group, reason), feature in zip(imp.refused, reasons):
        assert "\n" not in reason and feature in reason, (group, reason)
        assert "not supported" in reason or "no supported cut" in reason, (group, reason)
    for m in imp.mechanisms:  # every derived mechanism has a condition that is not identically zero
        an = gasing.analyze(m.mechanism)
        assert not an.architecture_singular and an.condition != 0, m.name

