"""Invariants (hypothesis): rigid motion of the whole mechanism, the dummy choice, scaling."""

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import gasing
from gasing import models
from gasing.mechanism import LEG, Distance, Joint, Leg, Mechanism, Rotate, Translate
from gasing.singularity import verify

small = st.fractions(min_value=-3, max_value=3, max_denominator=4).map(sp.Rational)
ANGLES = [sp.pi / 2, sp.pi / 3, -sp.pi / 4, sp.pi]


def _rotz(phi, v):
    c, s = sp.cos(phi), sp.sin(phi)
    return (c * v[0] - s * v[1], s * v[0] + c * v[1], v[2])


def moved_four_bar(phi, tx, ty, dummy_axis=(1, 0, 0)):
    """The four-bar with its whole base moved by Rz(phi) then (tx, ty)."""
    base = models.four_bar()
    D = base.legs[0].joints[0].point
    D2 = tuple(a + b for a, b in zip(_rotz(phi, D), (tx, ty, 0)))
    j = base.legs[0].joints
    leg2 = Leg("2", (Joint("R", "2S1", point=D2, axis=(0, 0, 1)), j[1], Joint("P", "2Sd", role="dummy", axis=dummy_axis)))
    return Mechanism(
        name="four_bar_moved",
        chain=(Translate((tx, ty, 0)), Rotate((0, 0, 1), phi)) + base.chain,
        chain_dummies=(Joint("P", "1Sd", role="dummy", axis=dummy_axis),),
        legs=(leg2,),
        parameters=base.parameters,
        subspace="planar",
        closures=(Distance("|C - D| = c", D2, j[1].point, gasing.symbol("c")),),
    )


def _ratio_is_constant(f, g, points):
    r = [f(*p) / g(*p) for p in points if abs(g(*p)) > 1e-6]
    return len(r) > 5 and np.allclose(r, r[0], rtol=1e-9)


@given(st.sampled_from(ANGLES), small, small)
@settings(max_examples=8, deadline=None)
def test_rigid_motion_of_the_four_bar_keeps_the_condition(phi, tx, ty):
    ref = gasing.analyze(models.four_bar(), numeric=True)
    moved = gasing.analyze(moved_four_bar(phi, tx, ty), numeric=True)
    pts = np.random.default_rng(0).uniform(-3, 3, size=(12, 2))
    assert _ratio_is_constant(moved.lambdify(), ref.lambdify(), pts)
    # the closure moves with the mechanism too
    closure_m, closure_r = moved.lambdify("closure"), ref.lambdify("closure")
    assert all(np.allclose(closure_m(*p), closure_r(*p)) for p in pts)


@given(st.sampled_from([(1, 0, 0), (0, 1, 0), (1, 2, 0), (3, -1, 0)]))
@settings(max_examples=4, deadline=None)
def test_dummy_choice_changes_only_the_scalar(axis):
    ref = gasing.analyze(models.four_bar(), numeric=True)
    other = gasing.analyze(moved_four_bar(0, 0, 0, dummy_axis=axis), numeric=True)
    assert sp.expand(other.reduced - ref.reduced) == 0
    for pt in verify.rational_points(other, 6, seed=3):
        s, r = verify.scalar_at(other, pt), verify.reduced_at(other, pt)
        assert sp.expand(verify.literal_condition(other, pt, "cofactor") - s * r) == 0


def moved_rrprr(phi, t):
    """The 5-dof manipulator with the whole base rotated by Rz(phi) and translated by t."""
    base = models.rrprr_3sps()
    legs = []
    for leg in base.legs:
        U, P, S = leg.joints
        b = tuple(x + y for x, y in zip(_rotz(phi, U.point), t))
        axes = tuple(_rotz(phi, a) for a in U.axes)
        legs.append(Leg(leg.name, (Joint("U", U.name, point=b, axes=axes), Joint("P", P.name, role="active", axis=LEG), S)))
    return Mechanism(
        name="rrprr_moved",
        chain=(Translate(t), Rotate((0, 0, 1), phi)) + base.chain,
        chain_dummies=base.chain_dummies,
        legs=tuple(legs),
        parameters=base.parameters,
    )


@given(st.sampled_from(ANGLES), st.tuples(small, small, small))
@settings(max_examples=4, deadline=None)
@pytest.mark.slow
def test_rigid_motion_of_the_5dof_keeps_the_condition(phi, t):
    ref = gasing.analyze(models.rrprr_3sps(), numeric=True)
    moved = gasing.analyze(moved_rrprr(phi, t), numeric=True)
    pts = np.random.default_rng(1).uniform(-1, 1, size=(12, 5)) + np.array([0, 0, 1.5, 0, 0])
    assert _ratio_is_constant(moved.lambdify(), ref.lambdify(), pts)


@given(st.fractions(min_value="1/3", max_value=4, max_denominator=5).map(sp.Rational))
@settings(max_examples=6, deadline=None)
@pytest.mark.slow
def test_scaling_all_lengths_scales_the_condition_homogeneously(k):
    an = gasing.analyze(models.rrprr_3sps())
    d3, r_b, r_p = (gasing.symbol(n) for n in ("d3", "r_b", "r_p"))
    cond = an.condition
    scaled = sp.expand(cond.subs({d3: k * d3, r_b: k * r_b, r_p: k * r_p}, simultaneous=True))
    ratio = sp.simplify(scaled / cond)
    assert ratio.is_number
    assert any(sp.simplify(ratio - k**m) == 0 for m in range(12))
    fb = gasing.analyze(models.four_bar())
    a, b, d = (gasing.symbol(n) for n in "abd")
    ratio = sp.simplify(fb.condition.subs({a: k * a, b: k * b, d: k * d}, simultaneous=True) / fb.condition)
    assert ratio == k
