"""One MotionSpace (gasing.algebra.space) for every motion space: its coordinates against
independent constructions (numpy cross products, the planar twist written out), and the
Agile Eye's blade of non-freedom in the coordinates its duals use (issue #18)."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from independent_catalogue import MODELS

import gasing
from gasing.algebra.space import MotionSpace

finite = st.floats(-10, 10, allow_nan=False)
vec3 = st.tuples(finite, finite, finite)


def test_coordinates_of_each_space():
    assert MotionSpace("spatial").coordinates == (0, 1, 2, 3, 4, 5)
    # planar (ω_z; v_x, v_y): a rotation about z through (p_x, p_y) has v_O = p × ω = (p_y ω, -p_x ω, 0)
    p, w = np.array([0.7, -1.3, 0.0]), np.array([0.0, 0.0, 2.0])
    screw = np.concatenate([w, np.cross(p, w)])
    inside, outside = MotionSpace("planar").restrict(screw.tolist())
    assert inside == (2.0, screw[3], screw[4]) and outside == (0.0, 0.0, 0.0)
    assert MotionSpace("planar").embed(inside) == tuple(screw.tolist())
    with pytest.raises(ValueError, match="motion space must be one of"):
        MotionSpace("conical")


@given(vec3, vec3)
@settings(max_examples=60, deadline=None)
def test_spherical_twists_are_rotations_about_the_centre(c, w):
    """embed_twist gives the rotation about c (v_O = c × ω, numpy's cross product: the line's
    moment), and restrict inverts it with nothing outside the space."""
    space = MotionSpace("spherical", c)
    screw = np.array(space.embed_twist(w, 0.0))
    np.testing.assert_allclose(screw[3:], np.cross(np.array(c), np.array(w)), atol=1e-9)
    inside, outside = space.restrict(screw.tolist())
    np.testing.assert_allclose(inside, w, atol=1e-9)
    np.testing.assert_allclose(outside, 0.0, atol=1e-9)


@given(vec3, vec3, vec3)
@settings(max_examples=60, deadline=None)
def test_a_screw_off_the_centre_leaves_the_spherical_space(c, w, p):
    """A revolute through p has its moment about c zero iff the axis passes through c."""
    space = MotionSpace("spherical", c)
    screw = np.concatenate([w, np.cross(p, w)])
    _, outside = space.restrict(screw.tolist())
    offset = np.cross(np.array(p) - np.array(c), np.array(w))
    np.testing.assert_allclose(outside, offset, atol=1e-8)


def test_exact_and_float_restrictions_agree():
    c = (sp.Rational(1, 2), sp.Integer(-2), sp.Integer(3))
    screw = (sp.Integer(1), sp.Integer(2), sp.Integer(-1), sp.Integer(4), sp.Integer(0), sp.Rational(1, 3))
    exact = MotionSpace("spherical", c).restrict(screw)
    floats = MotionSpace("spherical", tuple(float(x) for x in c)).restrict([float(x) for x in screw])
    np.testing.assert_allclose([float(x) for x in exact[0] + exact[1]], floats[0] + floats[1], atol=1e-15)


@pytest.fixture(scope="module")
def agile_eye():
    return gasing.analyze(gasing.models.bundled("agile_eye"))


def test_agile_eye_blade_of_nonfreedom_uses_the_duals_coordinates(agile_eye):
    """For each leg (one active joint, so the blade of non-freedom is the dual itself up to
    Jacobi's scalar, Eq. 18): the same G6 keys as duals() (e1-e3, the rotations about the
    centre), the same vector, and — independently — orthogonal to the leg's two passive axes as
    the numpy model builds them (their cross product)."""
    an, model = agile_eye, MODELS["agile_eye"]
    rng = np.random.default_rng(5)
    qs = [model.sample(rng) for _ in range(3)]
    for j, leg in enumerate(("1", "2", "3")):
        scalar, blade = an.blade_of_nonfreedom(leg)
        (dual,) = an.duals(leg).values()
        assert set(blade) <= {(1,), (2,), (3,)}, blade
        assert {(i + 1,) for i, x in enumerate(dual) if x != 0} == set(blade)
        as_g6 = [blade.get((i + 1,), 0) for i in range(6)]
        for q in qs:
            subs = dict(zip([gasing.symbol(n) for n in model.names], q))
            b = np.array([float(sp.sympify(x).subs(subs)) for x in as_g6])
            d = np.array([float(sp.sympify(x).subs(subs)) for x in dual])
            np.testing.assert_allclose(float(sp.sympify(scalar).subs(subs)) * b, d, atol=1e-9)
            passive, _ = model.legs(q)[j]
            normal = np.cross(passive[0][:3], passive[1][:3])
            assert abs(abs(b[:3] @ normal) - np.linalg.norm(b[:3]) * np.linalg.norm(normal)) < 1e-9
            assert np.linalg.norm(b[:3]) > 1e-6
