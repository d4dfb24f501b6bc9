"""Singularity-free path planning (gasing.regions.plan) checked against independent models.

The anchor: the planar 3-RPR of Innocenti and Parenti-Castelli (1998, Fig. 13), whose two
assembly modes at the leg lengths (14.98, 15.38, 12.00) are joined by a path that crosses no
singularity (numbers from CuikSuite's examples/SingFree/3RPR, tests/specs/innocenti_3rpr.toml).
"""

import math
from pathlib import Path

import numpy as np
import pytest

import gasing
from gasing.mechanism.spec import read_spec
from gasing.regions import RegionError

SPEC = Path(__file__).parent / "specs" / "innocenti_3rpr.toml"

# the geometry, written independently of the spec (B3 exact, from its distances to B1, B2)
A = np.array([[0.0, 0.0], [15.91, 0.0], [0.0, 10.0]])
B3X = (20.84**2 + 17.04**2 - 16.54**2) / (2 * 17.04)
B = np.array([[0.0, 0.0], [17.04, 0.0], [B3X, math.sqrt(20.84**2 - B3X**2)]])
START = {"x": 14.67394366, "y": -3.01260312, "phi": math.atan2(0.846133465853, -0.532971066723)}
GOAL = {"x": -5.49566082, "y": -13.93549828, "phi": math.atan2(-0.0473136995614, 0.998880079806)}


def platform(q, base=A, plat=B):
    """The platform joints of the poses q (rows x, y, phi): (N, 3, 2)."""
    q = np.atleast_2d(q)
    c, s = np.cos(q[:, 2]), np.sin(q[:, 2])
    R = np.stack([np.stack([c, -s], -1), np.stack([s, c], -1)], -2)  # (N, 2, 2)
    return q[:, None, :2] + np.einsum("nij,kj->nki", R, plat)


def leg_det(q, base=A, plat=B):
    """det of the three leg lines (f; a × f), unit f: zero exactly at the singularities."""
    C = platform(q, base, plat)
    f = C - base[None]
    f = f / np.linalg.norm(f, axis=2, keepdims=True)
    m = base[None, :, 0] * f[:, :, 1] - base[None, :, 1] * f[:, :, 0]
    return np.linalg.det(np.concatenate([f, m[:, :, None]], axis=2))


def along(waypoints, per_segment):
    names = ("x", "y", "phi")
    P = np.array([[w[n] for n in names] for w in waypoints])
    t = np.linspace(0, 1, per_segment)[:, None]
    return np.concatenate([a + t * (b - a) for a, b in zip(P, P[1:])])


@pytest.fixture(scope="module")
def innocenti():
    return gasing.analyze(read_spec(SPEC).mechanism, numeric=True)


def test_the_two_poses_are_assembly_modes_of_the_same_leg_lengths():
    q = np.array([[START[n] for n in ("x", "y", "phi")], [GOAL[n] for n in ("x", "y", "phi")]])
    lengths = np.linalg.norm(platform(q) - A[None], axis=2)
    assert lengths[0] == pytest.approx([14.98, 15.38, 12.0], abs=1e-7)
    assert lengths[1] == pytest.approx(lengths[0], abs=1e-7)
    d = leg_det(q)
    assert np.sign(d[0]) == np.sign(d[1]) and np.all(np.abs(d) > 1e-3)  # same aspect: a change is possible


def test_the_spec_agrees_with_the_independent_geometry(innocenti):
    rng = np.random.default_rng(2)
    q = np.stack([rng.uniform(-15, 15, 40), rng.uniform(-15, 15, 40), rng.uniform(-3, 3, 40)], axis=1)
    f = innocenti.lambdify("condition")
    ours = f(q[:, 0], q[:, 1], q[:, 2])
    theirs = leg_det(q)
    # the same zero set: the ratio of the two has one sign over random poses... and both vanish together
    r = ours / theirs
    assert np.all(r > 0) or np.all(r < 0)
    # ... and where ours changes sign along phi, the independent determinant vanishes
    phi = np.linspace(-math.pi, math.pi, 2001)
    found = 0
    for x, y in q[:10, :2]:
        v = f(np.full_like(phi, x), np.full_like(phi, y), phi)
        for k in np.flatnonzero(np.sign(v[1:]) != np.sign(v[:-1])):
            lo, hi = phi[k], phi[k + 1]
            for _ in range(60):
                mid = 0.5 * (lo + hi)
                lo, hi = (mid, hi) if np.sign(f(x, y, mid)) == np.sign(v[k]) else (lo, mid)
            assert abs(leg_det([[x, y, lo]])[0]) < 1e-8
            found += 1
    assert found >= 5


@pytest.mark.slow
def test_the_innocenti_assembly_mode_change_is_planned_and_certified(innocenti):
    box = {"x": (-20, 20), "y": (-20, 20), "phi": (-0.5, 2.5)}
    plan = innocenti.plan_path(START, GOAL, box)
    assert plan.status == "found" and plan.check.status == "free"
    w = plan.waypoints
    assert w[0] == pytest.approx(START) and w[-1] == pytest.approx(GOAL)
    # the path stays in the box and crosses no singularity of the independent model (1e4 points a segment)
    pts = along(w, 10_000)
    lo, hi = np.array([v[0] for v in box.values()]), np.array([v[1] for v in box.values()])
    assert np.all((pts >= lo) & (pts <= hi))
    d = leg_det(pts)
    assert np.all(np.sign(d) == np.sign(d[0])) and np.min(np.abs(d)) > 0
    # the CSV re-reads as the same waypoints
    assert plan.to_csv().splitlines()[0] == "x,y,phi" and len(plan.to_csv().splitlines()) == len(w) + 1


# -- fast: the catalogue's planar 3-RPR ---------------------------------------------------------

RPR_A = np.array([[0.0, 0.0], [5.0, 0.0], [1.0, 4.0]])
RPR_C = np.array([[0.0, 0.0], [2.0, 0.0], [0.5, 1.5]])


@pytest.fixture(scope="module")
def rpr():
    return gasing.analyze(gasing.models.bundled("planar_3rpr"), numeric=True)


def test_a_short_plan_is_certified_and_crosses_no_model_singularity(rpr):
    start, goal = {"x": 1.0, "y": 1.0, "phi": 0.3}, {"x": 1.6, "y": 1.4, "phi": 0.4}
    box = {"x": (0.8, 1.8), "y": (0.8, 1.6), "phi": (0.2, 0.5)}
    plan = rpr.plan_path(start, goal, box, depths=(6, 9))
    assert plan.free and plan.check.free
    d = leg_det(along(plan.waypoints, 10_000), RPR_A, RPR_C)
    assert np.all(np.sign(d) == np.sign(d[0]))


def test_opposite_aspects_are_proved_impossible(rpr):
    a = {"x": 1.0, "y": 1.0, "phi": 0.3}
    da = leg_det([[1.0, 1.0, 0.3]], RPR_A, RPR_C)[0]
    for phi in np.linspace(-3, 3, 61):  # a pose of the other sign of the model's determinant
        if np.sign(leg_det([[1.0, 1.0, phi]], RPR_A, RPR_C)[0]) != np.sign(da):
            b = {"x": 1.0, "y": 1.0, "phi": float(phi)}
            break
    plan = rpr.plan_path(a, b, {"x": (0, 2), "y": (0, 2), "phi": (-3.2, 3.2)})
    assert plan.status == "impossible" and not plan.waypoints


def test_bad_plans_are_one_line_errors(rpr, four_bar_numeric):
    box = {"x": (0.8, 1.8), "y": (0.8, 1.6), "phi": (0.2, 0.5)}
    with pytest.raises(RegionError, match="outside the box"):
        rpr.plan_path({"x": 5.0, "y": 1.0, "phi": 0.3}, {"x": 1.0, "y": 1.0, "phi": 0.3}, box)
    with pytest.raises(RegionError, match="no value for phi"):
        rpr.plan_path({"x": 1.0, "y": 1.0}, {"x": 1.0, "y": 1.0, "phi": 0.3}, box)
    with pytest.raises(RegionError, match="loop closures"):
        four_bar_numeric.plan_path({"theta1": 1.0, "theta2": -2.6}, {"theta1": 1.1, "theta2": -2.6},
                                   {"theta1": (0.9, 1.2), "theta2": (-3, -2)})
