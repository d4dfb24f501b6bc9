"""The cylindrical joint C, added through the joint kinds' table (gasing.mechanism.joints),
and the 3-CRR translational manipulator that uses it, checked against its independent numpy
model (tests/independent_catalogue.py: its own screws, SVD ranks)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import sympy as sp
from independent_catalogue import MODELS

import gasing
from gasing.errors import MechanismError, SpecError
from gasing.mechanism.joints import JOINT_KINDS
from gasing.mechanism.model import Joint, Leg
from gasing.mechanism.spec import parse_spec

NAME = "translational_3crr"
MODEL = MODELS[NAME]


@pytest.fixture(scope="module")
def an():
    return gasing.analyze(gasing.models.bundled(NAME))


def _config(q):
    return dict(zip(MODEL.names, (float(v) for v in q)))


def test_a_c_joint_is_a_rotation_and_a_translation_on_one_axis():
    kind = JOINT_KINDS["C"]
    assert [e.motion for e in kind.screws] == ["rotation", "translation"]
    assert kind.screw_roles("active") == ["passive", "active"] and kind.screw_roles("passive") == ["passive"] * 2
    with pytest.raises(MechanismError, match="needs an axis"):
        Joint("C", "c", point=(0, 0, 0))
    with pytest.raises(MechanismError, match="needs a point"):
        Joint("C", "c", axis=(0, 0, 1))
    with pytest.raises(MechanismError, match="a C joint can be active or passive, got 'dummy'"):
        Joint("C", "c", role="dummy", point=(0, 0, 0), axis=(0, 0, 1))


def test_spec_files_read_a_c_joint_and_refuse_one_without_an_axis():
    text = gasing.models.spec_path(NAME).read_text(encoding="utf-8")
    spec = parse_spec(text, "t.toml")
    joint = spec.mechanism.legs[0].joints[0]
    assert (joint.kind, joint.role, joint.axis) == ("C", "active", (1, 0, 0))
    broken = text.replace('{ kind = "C", name = "1C", role = "active", point = [0, "-a", "-a"], axis = [1, 0, 0] }',
                          '{ kind = "C", name = "1C", role = "active", point = [0, "-a", "-a"] }')
    assert broken != text
    with pytest.raises(SpecError, match=r"t\.toml: legs\[1\]\.joints\[1\]: missing key 'axis'"):
        parse_spec(broken, "t.toml")


def test_gasing_screws_are_the_independent_models(an):
    """At configurations on the closures, every leg's screws (C: rotation then translation)
    are the independent model's, joint by joint."""
    rng = np.random.default_rng(4)
    for _ in range(5):
        q = MODEL.sample(rng)
        screws = an.screws_at(_config(q))
        for (passive, active), leg in zip(MODEL.legs(q), ("1", "2", "3")):
            ours = screws[leg]
            np.testing.assert_allclose(ours[f"{leg}C.1"], passive[0], atol=1e-12)
            np.testing.assert_allclose(ours[f"{leg}R2"], passive[1], atol=1e-12)
            np.testing.assert_allclose(ours[f"{leg}R3"], passive[2], atol=1e-12)
            np.testing.assert_allclose(ours[f"{leg}C.2"], active[0], atol=1e-12)


@pytest.mark.slow
def test_no_parallel_singularity_and_the_legs_own_where_the_model_finds_them(an):
    """Isotropic: at random configurations neither gasing nor the SVD rank of the independent
    wrenches finds a singularity; where a leg is stretched (A, B, O collinear) the leg's content
    g_j vanishes, gasing's evaluate reports that leg, and the independent leg rank drops."""
    rng = np.random.default_rng(8)
    contents = an.derivation.contents
    symbols = [gasing.symbol(n) for n in MODEL.names]
    g = {j: sp.lambdify(symbols, an.derivation.ring.to_expr(contents[j]).subs(an.mechanism.parameters))
         for j in range(3)}
    for _ in range(8):
        q = MODEL.sample(rng)
        assert MODEL.gap(q) > 1e-3 and min(MODEL.leg_gaps(q)) > 1e-6
        state = an.evaluate(_config(q))
        assert not state["singular"] and not state["leg_singular"]
        assert all(abs(g[j](*q)) > 1e-9 for j in range(3))
    # leg 2 stretched: the origin's (z, x) plane point at distance l1 + l2 = 2 from (-1, -1)
    t = 0.3
    z, x = -1 + 2 * np.cos(t), -1 + 2 * np.sin(t)
    q = MODEL.chart(np.array([x, -0.8, z - 1e-13]), 1)  # just inside leg 2's reach
    assert q is not None and abs(q[4] - t) < 1e-5
    q[2], q[4] = z, t
    assert MODEL.leg_gaps(q)[1] < 1e-9 and min(MODEL.leg_gaps(q)[::2]) > 1e-3
    assert abs(g[1](*q)) < 1e-12 and abs(g[0](*q)) > 1e-3
    state = an.evaluate(_config(q))
    assert state["singular"] and [leg for leg, _ in state["leg_singular"]] == ["2"]


def test_a_c_joint_derives_as_a_revolute_and_a_slider_on_its_axis(an):
    """The same mechanism with each C written as an R and a P on the C's axis: the same legs'
    contents, the same constraint verdict (the table's screws are the R's and the P's)."""
    mech = an.mechanism

    def split(leg):
        c, *rest = leg.joints
        r = Joint("R", f"{c.name}r", point=c.point, axis=c.axis)
        p = Joint("P", f"{c.name}p", role=c.role, axis=c.axis)
        return Leg(leg.name, (r, p, *rest))

    twin = gasing.analyze(dataclasses.replace(mech, legs=tuple(split(leg) for leg in mech.legs)))
    ring, twin_ring = an.derivation.ring, twin.derivation.ring
    for j in range(3):
        ours, theirs = ring.to_expr(an.derivation.contents[j]), twin_ring.to_expr(twin.derivation.contents[j])
        assert (ours - theirs).expand() == 0 or (ours + theirs).expand() == 0
    assert an.constraint_free == twin.constraint_free


def test_isotropic_as_the_literature_says(an):
    """Kong & Gosselin: with orthogonal C axes the input-output map is linear and isotropic —
    each driven slider's rate is the platform's velocity along its axis (Eq. 14's rates)."""
    rng = np.random.default_rng(12)
    for _ in range(4):
        q = MODEL.sample(rng)
        v = rng.normal(size=3)
        rates = an.joint_rates(_config(q), [0.0, 0.0, 0.0, *v])
        np.testing.assert_allclose([rates[leg][f"{leg}C.2"] for leg in "123"], v, atol=1e-10)


def test_the_docs_joint_table_is_the_joint_kinds_table():
    """docs/spec-format.md lists every kind with its keys and roles as JOINT_KINDS has them."""
    import re
    from pathlib import Path

    text = (Path(__file__).resolve().parent.parent / "docs" / "spec-format.md").read_text(encoding="utf-8")
    rows = re.findall(r"^\| `(\w)` \| (\w+) \| ([\w, ]+) \| ([\w, ]+) \|", text, flags=re.M)
    assert [r[0] for r in rows] == list(JOINT_KINDS)
    for letter, name, keys, roles in rows:
        kind = JOINT_KINDS[letter]
        assert (name, tuple(keys.split(", ")), tuple(roles.split(", "))) == (kind.name, kind.geometry, kind.roles)
