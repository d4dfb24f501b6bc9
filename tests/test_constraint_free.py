"""Constraint singularities that provably never happen, and ones Eq. (22) cannot decide.

``no_common_zero`` is checked on systems whose answer is known by hand or by construction
(a common zero planted at a rational point of the unit circle), then on the catalogue: the
planar five-bar's Eq. (22) conditions include cos θ1 and sin θ1, which cannot vanish
together, while Tsai's 3-UPU has the constraint singularities of the literature.
"""

from __future__ import annotations

import io
import json
from dataclasses import replace

import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import gasing
from gasing import cli, models
from gasing.algebra.ring import TrigRing
from gasing.singularity.conditions import IDEAL_TEST_TERMS, no_common_zero

th, ph = sp.symbols("theta phi")
d, a = sp.symbols("d a")
R = TrigRing([th, ph], [d], [a], [3])
c, s = R.cos[th], R.sin[th]
c2, s2 = R.cos[ph], R.sin[ph]
x, r3 = R.gen[d], R.radical[3]


def test_known_systems():
    assert no_common_zero(R, [c, s])  # cos θ = sin θ = 0 is off the circle
    assert no_common_zero(R, [c - s, c + s])  # the same, written otherwise
    assert no_common_zero(R, [c * x - 1, x])  # x = 0 makes the first -1
    assert no_common_zero(R, [r3 * x - 3, x - r3 + 1])  # √3 x = 3 means x = √3, not √3 - 1
    assert not no_common_zero(R, [c])  # θ = π/2
    assert not no_common_zero(R, [c - 1, s])  # θ = 0
    assert not no_common_zero(R, [c * c2 - s * s2])  # θ + φ = π/2
    assert not no_common_zero(R, [r3 * x - 3, x * x - 3])  # x = √3
    assert not no_common_zero(R, [])
    assert no_common_zero(R, [R.one * 2, c])  # a non-zero constant never vanishes


def test_cos_and_sin_of_a_sum_cannot_vanish_together():
    # cos(θ+φ) and sin(θ+φ): their squares sum to 1 on the circles — no common zero
    assert no_common_zero(R, [c * c2 - s * s2, s * c2 + c * s2])


def test_large_systems_are_left_undecided():
    big = [sum((x ** k * c for k in range(IDEAL_TEST_TERMS)), R.zero), c, s]
    assert not no_common_zero(R, big)  # would be True: too large to try, so not shown


def _circle_point(t):
    t = sp.Rational(t)
    return (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2)


small = st.integers(-3, 3)


@settings(max_examples=40, deadline=None, derandomize=True, database=None)
@given(st.fractions(-3, 3, max_denominator=4), st.fractions(-2, 2, max_denominator=3),
       st.lists(st.tuples(small, small, small), min_size=1, max_size=3))
def test_a_planted_common_zero_is_never_called_impossible(t, x0, coefficients):
    c0, s0 = _circle_point(t)
    polys = []
    for i, (p1, p2, p3) in enumerate(coefficients):
        # p1 (c - c0) + p2 x^i (s - s0) + p3 c (x - x0): zero at (c0, s0, x0) on the circle
        polys.append(R.ground(p1) * (c - R.ground(c0)) + R.ground(p2) * x ** i * (s - R.ground(s0))
                     + R.ground(p3) * c * (x - R.ground(sp.Rational(x0))))
    polys = [p for p in polys if p]
    assert not no_common_zero(R, polys)


def test_the_five_bar_has_no_constraint_singularity():
    an = gasing.analyze(models.bundled("planar_five_bar"))
    assert an.constraint  # Eq. (22) has conditions...
    assert an.constraint_free  # ...that never vanish together
    assert an.constraint_summary.startswith("none: ")
    # and their common zeros would have to satisfy cos θ1 = sin θ1 = 0: at 50 configurations
    # some condition is far from zero (an independent look at the same statement)
    f = sp.lambdify(sp.symbols("theta1 theta2 phi2 a l1 l2"), an.constraint)
    import numpy as np

    rng = np.random.default_rng(5)
    for q in rng.uniform(-np.pi, np.pi, size=(50, 3)):
        assert max(abs(v) for v in f(*q, 1, 2, 2)) > 0.5


def test_tsai_3upu_keeps_its_constraint_singularities():
    # Zlatanov, Bonev & Gosselin (2002): the 3-UPU has constraint singularities
    an = gasing.analyze(models.bundled("tsai_3upu"))
    assert an.constraint and not an.constraint_free


def test_redundant_constraints_lose_rank_where_the_planar_eq_22_vanishes():
    # the four-bar described as spatial: its legs' constraint wrenches are redundant (fz, mx, my
    # twice over), so the wedge of the dummy duals vanishes everywhere; where their span loses
    # rank is computed from the rank minors instead — and it is the planar four-bar's Eq. (22),
    # lines AB and DC coinciding, derived there by the wedge itself
    spatial = gasing.analyze(replace(models.four_bar(), subspace="spatial"))
    planar = gasing.analyze(models.four_bar())
    assert spatial.redundancy == "constraint" and planar.redundancy == "none"
    assert spatial.derivation.constraint_complete
    assert set(spatial.constraint) == set(planar.constraint) and len(planar.constraint) == 3
    assert not spatial.constraint_free
    assert spatial.constraint_summary == "where all 3 conditions of Eq. (22) vanish together"


def _derive(*argv):
    out, err = io.StringIO(), io.StringIO()
    status = cli.main(["derive", *argv], stdout=out, stderr=err)
    return status, out.getvalue()


def test_derive_text_says_why_and_json_has_the_verdict():
    status, text = _derive("planar_five_bar")
    assert status == 0 and "constraint singularity: none: the 3 conditions" in text
    status, out = _derive("planar_five_bar", "--format", "json")
    data = json.loads(out)
    assert data["constraint_free"] is True and len(data["constraint"]) == 3
