"""Certified two-sided clearance (gasing.regions.clearance) checked against the independent numpy model.

* inside r_in: no configuration where the independent model is singular — the model's own
  sign-consistent determinant keeps the centre's sign at every sample (a sign change inside
  the convex region would be a zero inside it), at thousands of samples, at least half of
  them in the shell [0.99 r_in, r_in];
* the r_out witness is singular by the model's SVD rank test (tests/independent_catalogue.py);
* the gap is at most tol, and the witness lies at distance r_out;
* the clearance is unchanged by a rigid motion of the mechanism and a change of the unit of
  length (hypothesis).
"""

import math
import pickle
from fractions import Fraction

import independent as ind
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from independent_catalogue import MODELS

import gasing
from gasing.errors import GasingError
from gasing.regions import RegionError
from gasing.regions.clearance import characteristic_length

RPR_CENTER = {"x": 1.0, "y": 1.0, "phi": 0.3}
RRPRR_CENTER = {"theta1": 0.0, "theta2": 0.05, "d3": 1.5, "theta4": 0.0, "theta5": 0.0}
RRPRR_NAMES = ["theta1", "theta2", "d3", "theta4", "theta5"]


@pytest.fixture(scope="module")
def rpr():
    return gasing.analyze(gasing.models.bundled("planar_3rpr"), numeric=True)


def rpr_det(points):
    """det of the three leg lines (f; r × f) of the independent planar model, rows (x, y, phi):
    zero exactly at the singularities (lines concurrent or parallel); its sign is consistent."""
    model = MODELS["planar_3rpr"]
    q = np.atleast_2d(np.asarray(points, float))
    x, y, phi = q[:, 0], q[:, 1], q[:, 2]
    c, s = np.cos(phi), np.sin(phi)
    rows = []
    for a, p in zip(model.A, model.C):
        cx, cy = x + c * p[0] - s * p[1], y + s * p[0] + c * p[1]  # the platform joint, as model.points
        f = np.stack([cx - a[0], cy - a[1]], axis=1)
        f /= np.linalg.norm(f, axis=1, keepdims=True)
        rows.append(np.stack([f[:, 0], f[:, 1], a[0] * f[:, 1] - a[1] * f[:, 0]], axis=1))
    return np.linalg.det(np.stack(rows, axis=1))


def test_the_vectorised_determinant_is_the_models(rpr):
    model = MODELS["planar_3rpr"]
    q = np.array([0.7, 1.9, -0.4])
    A, C = model.points(q)
    m = [[*(cc - a)[:2] / np.linalg.norm(cc - a), (a[0] * (cc - a)[1] - a[1] * (cc - a)[0]) / np.linalg.norm(cc - a)]
         for a, cc in zip(A, C)]
    assert rpr_det(q)[0] == pytest.approx(np.linalg.det(np.array(m)), rel=1e-12)


def shell_samples(result, n, rng, inner=0.99):
    """n points within distance r_in of the centre (the result's metric), half of them in the
    shell [inner·r_in, r_in] and the rest uniform in the region; rows over result.dimensions."""
    m = len(result.over)
    half = n // 2
    if result.shape == "box":
        u = rng.uniform(-1, 1, (n, m))
        face = rng.integers(0, m, half)
        u[np.arange(half), face] = np.sign(u[np.arange(half), face]) + (u[np.arange(half), face] == 0)
    else:
        g = rng.normal(size=(n, m))
        u = g / np.linalg.norm(g, axis=1, keepdims=True)
        u[half:] *= rng.uniform(0, 1, (n - half, 1)) ** (1 / m)
    radius = np.concatenate([rng.uniform(inner, 1.0, half), np.ones(n - half)]) * result.r_in
    radius = np.minimum(radius, result.r_in * (1 - 1e-12))
    pts = np.array([[result.center[d] for d in result.dimensions]] * n)
    for k, name in enumerate(result.over):
        pts[:, result.dimensions.index(name)] += u[:, k] * radius * result.scale[name]
    dist = np.array([result.distance(dict(zip(result.dimensions, p))) for p in pts])
    assert np.all(dist < result.r_in)  # count guards: all inside, at least half in the shell
    assert np.sum(dist >= inner * result.r_in) >= n // 2
    return pts


def assert_bounds(result):
    assert result.status == "bounded"
    assert 0 < result.r_in <= result.r_out
    assert result.gap <= result.tol + 1e-12
    assert result.r_out * (1 - result.tol) <= result.r_in + 1e-12
    assert math.isclose(result.distance(result.witness), result.r_out, rel_tol=1e-9, abs_tol=1e-12)


# -- the planar 3-RPR (free pose), fast ----------------------------------------------------------


@pytest.mark.parametrize("over, shape", [(None, "box"), (None, "ball"), (["phi"], "box"), (["x", "y"], "ball")])
def test_rpr_clearance_is_two_sided_against_the_independent_model(rpr, over, shape):
    c = rpr.clearance(RPR_CENTER, over=over, shape=shape)
    assert_bounds(c)
    model = MODELS["planar_3rpr"]
    # the witness is singular for the independent model
    w = np.array([c.witness[n] for n in model.names])
    assert model.gap(w) < 1e-6
    assert abs(rpr_det([w])[0]) < 1e-6
    # nothing singular inside r_in: the independent determinant keeps the centre's sign
    pts = shell_samples(c, 2000, np.random.default_rng(7))
    centre = rpr_det([[RPR_CENTER[n] for n in model.names]])[0]
    dets = rpr_det(pts)
    assert np.all(np.sign(dets) == np.sign(centre))
    gaps = np.array([model.gap(p) for p in pts[:50]])
    assert gaps.min() > 0
    # ... and the certificate checks again
    assert c.recheck(rpr)


def test_the_witness_is_near_the_shell_where_the_model_changes_sign(rpr):
    """The bound is tight: just beyond r_out along the ray to the witness the model's sign flips."""
    c = rpr.clearance(RPR_CENTER)
    names = MODELS["planar_3rpr"].names
    x0 = np.array([RPR_CENTER[n] for n in names])
    w = np.array([c.witness[n] for n in names])
    before, after = rpr_det([x0 + (1 - 1e-6) * (w - x0), x0 + (1 + 1e-3) * (w - x0)])
    assert np.sign(before) == np.sign(rpr_det([x0])[0]) != np.sign(after)


def test_default_scale_is_radians_and_the_span(rpr):
    c = rpr.clearance(RPR_CENTER, over=["x", "phi"])
    span = characteristic_length(rpr, RPR_CENTER)
    assert c.scale == {"x": span, "phi": 1.0}
    # the span: the largest distance between two revolute axes (all along z: pivot distances)
    model = MODELS["planar_3rpr"]
    A, C = model.points([RPR_CENTER[n] for n in model.names])
    pts = A + C
    assert span == pytest.approx(max(np.linalg.norm(p - q) for p in pts for q in pts))


def test_a_given_scale_changes_the_metric_consistently(rpr):
    a = rpr.clearance(RPR_CENTER, over=["x"], scale={"x": 1.0})
    b = rpr.clearance(RPR_CENTER, over=["x"], scale={"x": 2.0})
    # the same singular configuration along x, at half the distance in units of 2
    assert b.r_in <= a.r_out / 2 and a.r_in / 2 <= b.r_out


def test_the_result_is_frozen_and_pickles(rpr):
    c = rpr.clearance(RPR_CENTER, over=["phi"])
    with pytest.raises(AttributeError):
        c.r_in = 0.0  # type: ignore[misc]
    d = pickle.loads(pickle.dumps(c))
    assert (d.r_in, d.r_out, d.witness) == (c.r_in, c.r_out, c.witness)
    assert "r_in" in c._repr_html_() and c.as_dict()["gap"] == c.gap


def test_closest_singularity_returns_the_witness_and_certificate(rpr):
    c = rpr.closest_singularity(RPR_CENTER, over=["phi"])
    assert rpr.is_singular(c.witness)
    assert c.r_in >= (1 - c.tol) * c.r_out
    assert c.certificate["free"][0].shape[1] == 3


def test_a_singular_configuration_has_zero_clearance(rpr):
    c = rpr.clearance(RPR_CENTER, over=["phi"])
    at = rpr.clearance(c.witness)
    assert at.r_in == at.r_out == 0.0 and at.witness == c.witness


def test_nothing_within_a_small_max_radius_is_free(rpr):
    c = rpr.clearance(RPR_CENTER, over=["phi"], max_radius=0.1)
    assert c.status == "free" and c.r_in == 0.1 and c.witness is None and math.isinf(c.r_out)


def test_a_tampered_certificate_fails_the_recheck(rpr):
    c = rpr.clearance(RPR_CENTER, over=["phi"])
    bad = type(c)(**{**c.__dict__, "r_in": c.r_out * 1.5})
    assert not bad.recheck(rpr)


@pytest.mark.parametrize("kwargs, match", [
    ({"over": ["nope"]}, "over must name"),
    ({"shape": "sphere"}, "shape must be"),
    ({"tol": 0}, "tol must be"),
    ({"scale": {"x": -1.0}}, "positive number"),
    ({"scale": {"q": 1.0}}, "not among"),
    ({"max_radius": math.inf}, "max_radius"),
    ({"kinds": ["bogus"]}, "unknown kind"),
])
def test_bad_arguments_are_one_line_errors(rpr, kwargs, match):
    with pytest.raises(RegionError, match=match):
        rpr.clearance(RPR_CENTER, **kwargs)


def test_a_missing_variable_is_named(rpr):
    with pytest.raises(GasingError, match="phi"):
        rpr.clearance({"x": 1.0, "y": 1.0})


# -- loop closures: the four-bar -------------------------------------------------------------


def test_four_bar_clearance_stops_at_the_dead_position(four_bar_numeric):
    cfg = four_bar_numeric.assemble({"theta1": 1.0})[0]
    c = four_bar_numeric.clearance(cfg, over=["theta1", "theta2"])
    assert_bounds(c)
    model = MODELS["four_bar"]
    w = np.array([c.witness[n] for n in model.names])
    assert model.gap(w) < 1e-6
    # with theta1 alone measured the closures relate the variables: refused
    with pytest.raises(RegionError, match="loop closures"):
        four_bar_numeric.clearance(cfg, over=["theta1"])
    # on the closure, every configuration within r_in in theta1 keeps the model regular:
    # the closure's branch through cfg, sampled densely up to r_in
    t1 = cfg["theta1"] + np.linspace(-1, 1, 401) * c.r_in * 0.999
    for t in t1:
        branches = ind.four_bar_theta2(t)
        for t2 in branches:
            if abs(t2 - cfg["theta2"]) < c.r_in:
                assert model.gap(np.array([t, t2])) > 1e-8


# -- the 5-dof manipulator (slow) ---------------------------------------------------------------


@pytest.fixture(scope="module")
def rrprr_clearance(rrprr_numeric):
    return rrprr_numeric.clearance(RRPRR_CENTER)


def _rrprr_check(result, n, rng):
    assert_bounds(result)
    w = [result.witness[k] for k in RRPRR_NAMES]
    if result.witness_kind == "essential":
        assert ind.rrprr_gap(*w) < 1e-6
    pts = shell_samples(result, n, rng)
    dets = ind.rrprr_reciprocal_det(*(pts[:, k] for k in range(5)))
    centre = ind.rrprr_reciprocal_det(*(RRPRR_CENTER[k] for k in RRPRR_NAMES))
    assert np.all(np.sign(dets) == np.sign(centre))
    assert min(ind.rrprr_gap(*p) for p in pts[:100]) > 0


@pytest.mark.slow
def test_rrprr_clearance_against_the_independent_model(rrprr_clearance):
    _rrprr_check(rrprr_clearance, 2000, np.random.default_rng(3))


@pytest.mark.slow
def test_rrprr_clearance_at_ten_thousand_samples(rrprr_clearance):
    _rrprr_check(rrprr_clearance, 10_000, np.random.default_rng(11))


@pytest.mark.slow
def test_rpr_clearance_at_ten_thousand_samples(rpr):
    c = rpr.clearance(RPR_CENTER, shape="ball")
    pts = shell_samples(c, 10_000, np.random.default_rng(5))
    centre = rpr_det([[RPR_CENTER[n] for n in ("x", "y", "phi")]])[0]
    assert np.all(np.sign(rpr_det(pts)) == np.sign(centre))


# -- invariance (hypothesis) ------------------------------------------------------------------


def _moved_rpr_spec(m, tx, ty, k):
    """The planar 3-RPR with its base rotated by the rational angle (cos, sin) = ((1-m²), 2m)/(1+m²),
    translated by (tx, ty), and every length multiplied by k; returns the spec and the map of poses."""
    c, s = (1 - m * m) / (1 + m * m), 2 * m / (1 + m * m)

    def base(p):
        x, y = Fraction(p[0]), Fraction(p[1])
        return (k * (c * x - s * y + tx), k * (s * x + c * y + ty))

    A = [base(p) for p in ((0, 0), (5, 0), (1, 4))]
    C = [(k * Fraction(x), k * Fraction(y)) for x, y in ((0, 0), (2, 0), (Fraction(1, 2), Fraction(3, 2)))]

    def q(v):
        return f'"{v}"'

    legs = "".join(
        f"""
[[legs]]
name = "{j}"
joints = [
    {{ kind = "R", name = "{j}R1", point = [{q(a[0])}, {q(a[1])}, 0], axis = [0, 0, 1] }},
    {{ kind = "P", name = "{j}P", role = "active", axis = "LEG" }},
    {{ kind = "R", name = "{j}R2", frame = "platform", point = [{q(p[0])}, {q(p[1])}, 0], axis = [0, 0, 1] }},
]
""" for j, (a, p) in enumerate(zip(A, C), start=1))
    spec = """name = "moved_3rpr"
subspace = "planar"
[[chain]]
kind = "translate"
axis = [1, 0, 0]
variable = "x"
[[chain]]
kind = "translate"
axis = [0, 1, 0]
variable = "y"
[[chain]]
kind = "rotate"
axis = [0, 0, 1]
variable = "phi"
""" + legs
    angle = math.atan2(float(s), float(c))

    def pose(cfg):
        x, y = base((cfg["x"], cfg["y"]))
        return {"x": float(x), "y": float(y), "phi": cfg["phi"] + angle}

    return spec, pose


@given(m=st.fractions(min_value=-2, max_value=2, max_denominator=4),
       tx=st.fractions(min_value=-3, max_value=3, max_denominator=4),
       ty=st.fractions(min_value=-3, max_value=3, max_denominator=4),
       k=st.sampled_from([Fraction(1, 1000), Fraction(1, 10), Fraction(3, 2), Fraction(100)]))
@settings(max_examples=6, deadline=None)
@pytest.mark.slow
def test_clearance_is_invariant_under_rigid_motion_and_unit(rpr, m, tx, ty, k):
    from gasing.mechanism.spec import parse_spec

    spec, pose = _moved_rpr_spec(m, tx, ty, k)
    moved = gasing.analyze(parse_spec(spec).mechanism, numeric=True)
    ref = rpr.clearance(RPR_CENTER, shape="ball")
    new = moved.clearance(pose(RPR_CENTER), shape="ball")
    assert new.scale["x"] == pytest.approx(float(k) * ref.scale["x"])
    # the true clearance lies in both [r_in, r_out]: the two intervals overlap
    assert new.r_in <= ref.r_out * (1 + 1e-9) and ref.r_in <= new.r_out * (1 + 1e-9)
    assert new.gap <= new.tol + 1e-12


# -- clearance along a path ----------------------------------------------------------------------


PATH = [{"x": 1.0, "y": 1.0, "phi": 0.3}, {"x": 1.5, "y": 1.2, "phi": 0.3}, {"x": 1.5, "y": 1.5, "phi": 0.2}]


@pytest.mark.slow
def test_path_clearance_per_segment_and_overall(rpr):
    check = rpr.check_path(PATH, clearance=True)
    pc = check.clearance
    assert check.free and len(pc.segments) == 2
    assert pc.r_in == min(c.r_in for c in pc.segments) and pc.r_out == min(c.r_out for c in pc.segments)
    seg = pc.segments[pc.segment]
    assert seg.r_out == pc.r_out and pc.witness == seg.witness
    # the witness is model-singular and lies at r_out from the path (at the reported parameter)
    model = MODELS["planar_3rpr"]
    assert model.gap(np.array([pc.witness[n] for n in model.names])) < 1e-6
    k, tau = pc.segment, seg.attained_at
    names = model.names
    a, b = (np.array([PATH[j][n] for n in names]) for j in (k, k + 1))
    q = dict(zip(names, a + tau * (b - a)))
    point = type(seg)(**{**seg.__dict__, "center": q, "center_end": None})
    assert point.distance(pc.witness) == pytest.approx(pc.r_out, rel=1e-6)
    # no point of the path is nearer a singularity than r_in: each segment's points' own
    # clearance, and the model's sign in the tube around the path
    for j, c in enumerate(pc.segments):
        assert_bounds(c)
        a, b = (np.array([PATH[i][n] for n in names]) for i in (j, j + 1))
        rng = np.random.default_rng(j)
        base = a + rng.uniform(0, 1, (2000, 1)) * (b - a)
        u = rng.uniform(-1, 1, (2000, 3))
        u[:1000, 0] = np.sign(u[:1000, 0])  # half on the tube's surface
        offs = u * c.r_in * (1 - 1e-9) * np.array([c.scale[n] for n in names])
        dets = rpr_det(base + offs)
        assert np.all(np.sign(dets) == np.sign(rpr_det(a)[0]))
        assert c.recheck(rpr)
    assert "clearance" in check.as_dict()


@pytest.mark.slow
def test_a_segment_is_never_clearer_than_its_ends(rpr):
    pc = rpr.check_path(PATH[:2], clearance=True).clearance
    ends = [rpr.clearance(p) for p in PATH[:2]]
    assert pc.r_in <= min(e.r_out for e in ends)


def test_clearance_of_a_callable_path_is_refused(rpr):
    with pytest.raises(RegionError, match="piecewise-linear"):
        rpr.check_path(lambda t: [1.0, 1.0, 0.3 + t], derivative=lambda t: [0, 0, 1.0], clearance=True)


def test_path_clearance_in_the_orientation_alone(rpr):
    """Turning the platform at a fixed position: the clearance of the turn is the distance in φ
    from the turned interval to the nearest singular orientation (found by the model's sign)."""
    turn = [{"x": 1.0, "y": 1.0, "phi": 0.3}, {"x": 1.0, "y": 1.0, "phi": 0.5}]
    pc = rpr.check_path(turn, clearance={"over": ["phi"]}).clearance
    c = pc.segments[0]
    assert_bounds(c)
    phi = np.linspace(-1.5, 2.0, 350_001)
    dets = rpr_det(np.stack([np.ones_like(phi), np.ones_like(phi), phi], axis=1))
    flips = phi[np.flatnonzero(np.sign(dets[1:]) != np.sign(dets[:-1]))]
    true = min(min(abs(f - 0.3), abs(f - 0.5)) if not 0.3 <= f <= 0.5 else 0.0 for f in flips)
    assert c.r_in <= true + 1e-5 and true <= c.r_out + 1e-5
    assert c.attained_at in (0.0, 1.0) or 0 <= c.attained_at <= 1


# -- the octahedral Gough-Stewart platform: orientation at a fixed position (slow) ------------------

OCTA_CENTER = {"x": 0.0, "y": 0.0, "z": 1.5, "psi": 0.1, "theta": 0.1, "phi": 0.1}


@pytest.mark.slow
def test_octahedral_orientation_clearance_at_ten_thousand_samples():
    """Jiang and Gosselin's question: the orientations about a pose, the position held. The
    witness is singular for the independent model (its six leg lines dependent), and at 10^4
    orientations within r_in, half in the shell, the lines' determinant keeps the centre's sign."""
    an = gasing.analyze(gasing.models.bundled("octahedral_gough_stewart"), numeric=True)
    c = an.clearance(OCTA_CENTER, over=["psi", "theta", "phi"])
    assert_bounds(c)
    model = MODELS["octahedral_gough_stewart"]
    w = np.array([c.witness[n] for n in model.names])
    assert model.gap(w) < 1e-6
    assert w[:3] == pytest.approx([OCTA_CENTER[n] for n in ("x", "y", "z")], abs=0)  # the position held
    pts = shell_samples(c, 10_000, np.random.default_rng(13))
    assert np.all(pts[:, :3] == np.array([OCTA_CENTER[n] for n in ("x", "y", "z")]))
    dets = np.linalg.det(np.array([model.lines(p) for p in pts]))
    centre = np.linalg.det(model.lines(np.array([OCTA_CENTER[n] for n in model.names])))
    assert np.all(np.sign(dets) == np.sign(centre))
    assert min(model.gap(p) for p in pts[:100]) > 0
