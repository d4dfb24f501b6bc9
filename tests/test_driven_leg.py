"""A leg with no passive joints (issue #18's leftover: ``blades._content`` crashed on it).

rrprr_3sps with 1S2, 1S4 and 1S5 driven as well: the RRPRR leg has no passive joint, so its
blade of non-freedom ``(∧ passive) I^{-1}`` is the wedge of nothing, the scalar 1, dualised: the
pseudoscalar ``I^{-1}`` (every wrench), content 1. Without ``redundant_actuation`` the spec is
refused by the dual count, in one line; with it, the mechanism derives and its rank measure is
the independent numpy model's (where the RRPRR leg's wrench space is all of R^6).
"""

from __future__ import annotations

import io
from pathlib import Path

import numpy as np
import pytest
from independent import prismatic, rrprr_passive, rrprr_screws, scale_free_gap, sps_points

import gasing
from gasing import cli
from gasing.algebra import exterior
from gasing.mechanism.spec import read_spec
from gasing.singularity import blades

ROOT = Path(__file__).parent.parent


def _all_driven(tmp_path, redundant):
    text = (ROOT / "derivations" / "rrprr_3sps.toml").read_text(encoding="utf-8")
    for name in ("1S2", "1S4", "1S5"):
        assert f'name = "{name}"\n' in text
        text = text.replace(f'name = "{name}"\n', f'name = "{name}"\nrole = "active"\n')
    if redundant:
        text = text.replace('subspace = "spatial"\n', 'subspace = "spatial"\nredundant_actuation = true\n')
    path = tmp_path / f"all_driven_{redundant}.toml"
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("n", [3, 6])
def test_the_blade_of_no_screws_is_the_pseudoscalar(four_bar, n):
    ring = four_bar.derivation.ring
    blade, content = blades._split_complement(ring, [], n)
    assert content == ring.one
    assert blade == exterior.complement({(): ring.one}, n)
    (key, value), = blade.items()
    assert key == tuple(range(n))
    assert value == -ring.one  # 1 · I^-1 = -I: I² = -1 in 3 and in 6 Euclidean dimensions (docs/design.md §2)


@pytest.mark.slow
def test_without_redundant_actuation_the_extra_drives_are_one_line(tmp_path):
    spec = _all_driven(tmp_path, redundant=False)
    out, err = io.StringIO(), io.StringIO()
    assert cli.main(["derive", str(spec)], stdout=out, stderr=err) == cli.EXIT_FAILURE
    assert out.getvalue() == ""
    (line,) = err.getvalue().splitlines()
    assert "8 active and 1 dummy joints give 9 duals" in line and "redundant_actuation = true" in line, line
    assert "internal error" not in line


@pytest.mark.slow
def test_with_redundant_actuation_it_derives_and_agrees_with_the_independent_model(tmp_path):
    an = gasing.analyze(read_spec(_all_driven(tmp_path, redundant=True)).mechanism, numeric=True)
    _, blade = an.legs.blade_of_nonfreedom("1")
    assert blade == {(1, 2, 3, 4, 5, 6): -1}  # (∧ nothing) I6^-1 = I6^-1 = -e123456
    rng = np.random.default_rng(5)
    for _ in range(4):
        q = np.r_[rng.uniform(-1, 1, 2), rng.uniform(1, 2), rng.uniform(-1, 1, 2)]
        cfg = dict(zip(("theta1", "theta2", "d3", "theta4", "theta5"), q))
        passive = rrprr_passive(*q)
        passive[0] = np.zeros((0, 6))  # the RRPRR leg: no passive joint
        joints = [np.array(rrprr_screws(*q))]
        for (base, top), p in zip(sps_points(*q), passive[1:]):
            joints.append(np.vstack([p, prismatic((top - base) / np.linalg.norm(top - base))]))
        expected = scale_free_gap(joints, passive)
        ev = an.evaluate(cfg)
        assert abs(ev["normalized"] - expected) <= 1e-9 * expected, (cfg, ev["normalized"], expected)
        assert not ev["singular"] and not an.is_singular(cfg)
