"""Certified regions (gasing.regions.certify) checked against the independent numpy model.

Every verdict is tested where it can fail: a free box must keep one sign of the independent
determinant everywhere we look; singular configurations found another way must never lie in
a free box; witnesses must be singular by the independent SVD test; the four-bar's free
intervals on the closure must stop exactly at the dead positions cos θ1 = -1/4.
"""

import itertools

import independent as ind
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st
from test_invariants import moved_rrprr

import gasing
from gasing.regions import RegionError
from gasing.regions.intervals import Polynomial, cos_sin_range

FIG4A_BOX = {"theta1": (-0.05, 0.05), "theta2": (-0.05, 0.05), "d3": (1.4, 1.6), "theta4": (-0.05, 0.05),
             "theta5": (-0.05, 0.05)}
NAMES = ["theta1", "theta2", "d3", "theta4", "theta5"]


@pytest.fixture(scope="module")
def fig4a(rrprr_numeric):
    return rrprr_numeric.certify(FIG4A_BOX, depth=11)


def _points_in(lo, hi, rng, n=10_000, edge_points=5):
    """Random points, every corner, and points along every edge of a box."""
    pts = [lo + rng.random((n, len(lo))) * (hi - lo)]
    live = [i for i in range(len(lo)) if hi[i] > lo[i]]
    corners = []
    for bits in itertools.product([0, 1], repeat=len(live)):
        x = lo.copy()
        for b, i in zip(bits, live):
            x[i] = hi[i] if b else lo[i]
        corners.append(x)
    corners = np.array(corners)
    pts.append(corners)
    ts = np.linspace(0, 1, edge_points + 2)[1:-1]
    for c in corners:
        for i in live:
            if c[i] == lo[i]:
                e = np.repeat(c[None], len(ts), 0)
                e[:, i] = lo[i] + ts * (hi[i] - lo[i])
                pts.append(e)
    return np.concatenate(pts)


def test_cos_sin_ranges_contain_the_values():
    rng = np.random.default_rng(5)
    lo = rng.uniform(-10, 10, 3000)
    hi = lo + rng.exponential(1.0, 3000)
    (cl, ch), (sl, sh) = cos_sin_range(lo, hi)
    for _ in range(20):
        t = lo + rng.random(3000) * (hi - lo)
        assert np.all((cl <= np.cos(t)) & (np.cos(t) <= ch) & (sl <= np.sin(t)) & (np.sin(t) <= sh))
    # the extrema are reached when the interval holds them
    (cl, ch), _ = cos_sin_range(np.array([-0.1]), np.array([0.1]))
    assert ch[0] == 1.0 and cl[0] < np.cos(0.1)


def test_enclosures_contain_the_independent_values(rrprr_numeric):
    p = Polynomial.from_expr(rrprr_numeric.condition, NAMES, ["angle", "angle", "length", "angle", "angle"])
    rng = np.random.default_rng(1)
    for width in (1.0, 0.1, 1e-3):
        lo = rng.uniform(-1.5, 1.5, (500, 5))
        lo[:, 2] += 1.5
        hi = lo + width * rng.random((500, 5))
        a, b = p.enclose(lo, hi)
        for _ in range(40):
            x = lo + rng.random(lo.shape) * (hi - lo)
            # the independent determinant is (3√3/2) d3 F exactly (checked below)
            v = ind.rrprr_reciprocal_det(*x.T) / (1.5 * np.sqrt(3) * x[:, 2])
            assert np.all((a - 1e-12 * np.abs(v) <= v) & (v <= b + 1e-12 * np.abs(v)))


def test_the_independent_determinant_is_the_condition_times_d3(rrprr_numeric):
    q = np.random.default_rng(0).uniform(-1, 1, (500, 5)) + np.array([0, 0, 1.5, 0, 0])
    ratio = ind.rrprr_reciprocal_det(*q.T) / (rrprr_numeric.lambdify()(*q.T) * q[:, 2])
    assert np.allclose(ratio, 1.5 * np.sqrt(3), rtol=1e-9)


@pytest.mark.slow
def test_every_free_box_keeps_one_sign_of_the_independent_determinant(fig4a):
    lo, hi = fig4a.arrays("free")
    assert len(lo) > 50
    rng = np.random.default_rng(2)
    for a, b in zip(lo, hi):
        x = _points_in(a, b, rng)
        det = ind.rrprr_reciprocal_det(*x.T)
        clear = np.abs(det) > 1e-12
        assert clear.mean() > 0.999
        assert np.all(det[clear] > 0) or np.all(det[clear] < 0), f"sign change in a free box {a}..{b}"


@pytest.mark.slow
def test_seeded_singular_configurations_are_never_in_a_free_box(rrprr_numeric, fig4a):
    rng = np.random.default_rng(3)
    (root,), _ = rrprr_numeric.solve_exact("d3")  # the closed-form singular set d3 = -B/A
    d3 = sp.lambdify([gasing.symbol(n) for n in ("theta1", "theta2", "theta4", "theta5")], root, "numpy")
    seeded = []
    for _ in range(20_000):
        a = rng.uniform(-0.05, 0.05, 4)
        v = float(d3(*a))
        if 1.4 <= v <= 1.6:
            seeded.append(dict(zip(("theta1", "theta2", "theta4", "theta5"), a), d3=v))
    inside = lambda c: all(FIG4A_BOX[n][0] <= c[n] <= FIG4A_BOX[n][1] for n in NAMES)  # noqa: E731
    for k in range(200):  # and from solve(): roots along one angle, the others fixed
        along = ("theta1", "theta2", "theta4", "theta5")[k % 4]
        fixed = {n: rng.uniform(*FIG4A_BOX[n]) for n in NAMES if n != along}
        seeded += [c for c in rrprr_numeric.solve(along, fixed) if inside(c)]
    assert len(seeded) > 40
    for c in seeded:
        assert ind.rrprr_gap(*(c[n] for n in NAMES)) < 1e-6
        assert not fig4a.contains("free", c), c


def test_witnesses_are_singular_by_the_independent_model(fig4a):
    assert len(fig4a.witnesses) == len(fig4a.singular) > 20
    for w, box in zip(fig4a.witnesses, fig4a.singular):
        assert ind.rrprr_gap(*(w[n] for n in NAMES)) < 1e-7
        assert all(box[n][0] <= w[n] <= box[n][1] for n in NAMES)


@pytest.mark.slow
def test_the_fig4a_family_is_never_free(rrprr_numeric):
    for depth in (0, 4, 9):
        cert = rrprr_numeric.certify(FIG4A_BOX, depth=depth)
        assert cert.status == "singular" or depth == 0
        for d3 in np.linspace(1.4, 1.6, 21):
            assert not cert.contains("free", {"theta1": 0, "theta2": 0, "d3": d3, "theta4": 0, "theta5": 0})


@pytest.mark.slow
def test_fractions_add_up_and_undecided_shrinks_with_depth(rrprr_numeric):
    shallow = rrprr_numeric.certify(FIG4A_BOX, depth=6)
    deep = rrprr_numeric.certify(FIG4A_BOX, depth=12)
    for c in (shallow, deep):
        assert sum(c.fractions.values()) == pytest.approx(1.0, abs=1e-12)
    assert deep.fractions["undecided"] < shallow.fractions["undecided"]
    assert deep.fractions["free"] > shallow.fractions["free"]


def test_a_regular_box_is_certified_free(rrprr_numeric):
    box = {"theta1": (0.3, 0.4), "theta2": (0.5, 0.6), "d3": (1.4, 1.6), "theta4": (0.2, 0.3), "theta5": (0.1, 0.2)}
    cert = rrprr_numeric.certify(box, depth=6)
    assert cert.status == "free" and cert.fractions["free"] == 1.0
    x = _points_in(np.array([v[0] for v in box.values()]), np.array([v[1] for v in box.values()]),
                   np.random.default_rng(4))
    det = ind.rrprr_reciprocal_det(x[:, 0], x[:, 1], x[:, 2], x[:, 3], x[:, 4])
    assert np.all(det > 0) or np.all(det < 0)


def test_four_bar_free_intervals_on_the_closure_end_at_the_dead_positions(four_bar_numeric):
    cert = four_bar_numeric.certify({"theta1": (-np.pi, np.pi), "theta2": (-np.pi, np.pi)}, depth=14)
    dead = np.arccos(-0.25)  # |BD| = b + c: D, C, B collinear (Fig. 1b)
    assert cert.witnesses and all(abs(np.cos(w["theta1"]) + 0.25) < 1e-9 for w in cert.witnesses)
    assert {round(abs(w["theta1"]), 9) for w in cert.witnesses} == {round(dead, 9)}
    lo_s, hi_s = cert.arrays("singular")
    lo_u, hi_u = cert.arrays("undecided")
    reach = max(np.max(hi_s[:, 0] - lo_s[:, 0]), np.max(hi_u[:, 0] - lo_u[:, 0], initial=0))
    for t1 in np.linspace(-np.pi, np.pi, 2001):
        for t2 in ind.four_bar_theta2(t1):
            t2 = float(np.angle(np.exp(1j * t2)))
            if abs(abs(t1) - dead) > reach:
                assert cert.contains("free", {"theta1": t1, "theta2": t2}), (t1, t2)
    for s in (dead, -dead):  # the dead positions themselves are never free
        for t2 in ind.four_bar_theta2(s):
            assert not cert.contains("free", {"theta1": s, "theta2": float(np.angle(np.exp(1j * t2)))})
    # off the closure a box is free because the closure's enclosure excludes 0 — here the
    # condition itself vanishes at θ1 = θ2 = 0, so only the closure can prove it
    off = four_bar_numeric.certify({"theta1": (0.0, 0.1), "theta2": (0.0, 0.1)}, depth=0)
    assert off.status == "free"
    assert all(abs(np.angle(np.exp(1j * t))) > 0.2 for t in ind.four_bar_theta2(0.05))  # no closure point there


def test_leg_and_constraint_kinds(rrprr_numeric, four_bar):
    box = {"theta1": (0.3, 0.4), "theta2": (0.5, 0.6), "d3": (-0.05, 0.05), "theta4": (0.2, 0.3), "theta5": (0.1, 0.2)}
    cert = rrprr_numeric.certify(box, depth=4, kinds=("leg",))
    assert cert.status == "singular" and set(cert.witness_kinds) == {"leg"}
    assert all(abs(w["d3"]) < 1e-9 for w in cert.witnesses)  # the leg factor d3
    away = rrprr_numeric.certify({**box, "d3": (1.4, 1.6)}, depth=2, kinds=("essential", "leg"))
    assert away.status == "free"
    # the four-bar with c = 1 (a + b = c + d) is constraint-singular at θ1 = θ2 = 0 (Fig. 2)
    fig2 = four_bar.certify({"theta1": (-0.1, 0.1), "theta2": (-0.1, 0.1), "c": (0.9, 1.1)}, depth=4,
                            kinds=("constraint",))
    assert not fig2.contains("free", {"theta1": 0.0, "theta2": 0.0, "c": 1.0})
    fine = four_bar.certify({"theta1": (-0.1, 0.1), "theta2": (-0.1, 0.1), "c": (1.5, 1.6)}, depth=2,
                            kinds=("constraint",))
    assert fine.status == "free"


def test_limits_cut_the_box_and_bad_boxes_are_one_line_errors(rrprr_numeric, rrprr):
    cert = rrprr_numeric.certify(FIG4A_BOX, depth=0, limits={"d3": (1.5, 2.0)})
    assert cert.box["d3"] == (1.5, 1.6)
    for box, message in (
        ({**FIG4A_BOX, "d3": (2, 1)}, "lower bound"),
        ({k: v for k, v in FIG4A_BOX.items() if k != "d3"}, "no range for d3"),
        ({**FIG4A_BOX, "r_b": (1, 2)}, "numeric=True"),
        ({**FIG4A_BOX, "zz": (1, 2)}, "unknown name 'zz'"),
        ({**FIG4A_BOX, "d3": (1, float("inf"))}, "finite"),
    ):
        with pytest.raises(RegionError, match=message):
            rrprr_numeric.certify(box)
    with pytest.raises(RegionError, match="leaves nothing"):
        rrprr_numeric.certify(FIG4A_BOX, limits={"d3": (2, 3)})
    # design parameters as box dimensions (symbolic analysis)
    cert = rrprr.certify({**FIG4A_BOX, "theta1": (0.3, 0.4), "theta2": (0.5, 0.6), "theta4": (0.2, 0.3),
                          "theta5": (0.1, 0.2), "r_b": (1.9, 2.1)}, depth=3)
    assert cert.status == "free" and "r_b" in cert.box


def test_reports(fig4a):
    assert "singular" in fig4a._repr_html_() and "%" in fig4a._repr_latex_()
    data = fig4a.as_dict()
    assert data["counts"]["singular"] == len(fig4a.singular) and data["status"] == "singular"
    import matplotlib

    matplotlib.use("Agg")
    ax = fig4a.plot("theta1", "theta2")
    from gasing.regions.plot import boxes_in_slice, slice_point

    cut = boxes_in_slice(fig4a, "theta1", "theta2", slice_point(fig4a))  # the boxes the slice through the centre cuts
    assert ax.get_xlabel() == "theta1" and len(ax.patches) == sum(len(lo) for lo, _ in cut.values()) > 0


@pytest.mark.slow
def test_redundant_conditions_a_box_is_free_when_one_of_them_has_no_zero(rrprr_numeric):
    """``conditions`` of a redundant mechanism vanish together at its singularities."""
    import copy

    d3 = gasing.symbol("d3")
    red = copy.copy(rrprr_numeric)
    red.conditions = [rrprr_numeric.condition, d3 - 10]  # the second has no zero in the box
    assert red.certify(FIG4A_BOX, depth=0).status == "free"
    red.conditions = [rrprr_numeric.condition, rrprr_numeric.condition * (d3 + 1)]
    cert = red.certify(FIG4A_BOX, depth=6)
    single = rrprr_numeric.certify(FIG4A_BOX, depth=6)
    assert cert.fractions["free"] == pytest.approx(single.fractions["free"])
    assert not cert.contains("free", {"theta1": 0, "theta2": 0, "d3": 1.5, "theta4": 0, "theta5": 0})
    assert all(ind.rrprr_gap(*(w[n] for n in NAMES)) < 1e-7 for w in cert.witnesses)


@given(st.integers(0, 10_000), st.floats(0.05, 0.95), st.floats(0.05, 0.95))
@settings(max_examples=10, deadline=None)
def test_certification_is_monotone(fig4a, rrprr_numeric, pick, u, v):
    """A sub-box of a free box is free."""
    lo, hi = fig4a.arrays("free")
    a, b = lo[pick % len(lo)], hi[pick % len(lo)]
    s, t = sorted((u, v))
    sub = {n: (a[i] + s * (b[i] - a[i]), a[i] + max(t, s + 0.01) * (b[i] - a[i])) for i, n in enumerate(NAMES)}
    assert rrprr_numeric.certify(sub, depth=2).status == "free"


@given(st.sampled_from([sp.pi / 2, sp.pi / 3, -sp.pi / 4]), st.tuples(*[st.integers(-2, 2)] * 3))
@settings(max_examples=3, deadline=None)
@pytest.mark.slow
def test_certification_is_consistent_under_a_rigid_motion(rrprr_numeric, phi, t):
    moved = gasing.analyze(moved_rrprr(phi, t), numeric=True)
    box = {**FIG4A_BOX, "theta1": (-0.3, 0.3)}
    a, b = rrprr_numeric.certify(box, depth=8), moved.certify(box, depth=8)
    for one, other in ((a, b), (b, a)):
        assert not any(one.contains("free", w) for w in other.witnesses)
    assert abs(a.fractions["free"] - b.fractions["free"]) < 0.2


@pytest.mark.slow
def test_a_redundantly_actuated_mechanism_is_certified_with_all_its_conditions():
    """planar_4rrr: four maximal minors vanish together; a box is free when one has no zero."""
    spec = gasing.read_spec(str(__import__("pathlib").Path(gasing.__file__).parent / "specs" / "planar_4rrr.toml"))
    an = gasing.analyze(spec.mechanism, numeric=True)
    if len(getattr(an, "conditions", [None])) < 2:
        pytest.skip("the engine gives this mechanism a single condition")
    box = {v.name: (0.1, 0.3) for v in an.variables}
    cert = an.certify(box, depth=2)
    assert cert.status in ("free", "singular", "undecided") and sum(cert.fractions.values()) == pytest.approx(1.0)
    for w in cert.witnesses:
        assert an.evaluate(w)["normalized"] <= 1e-7
    with pytest.raises(RegionError, match="redundantly actuated"):
        an.check_path([[0.1] * 6, [0.2] * 6])
