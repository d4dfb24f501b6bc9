"""gasing.export.plot: the data drawn is the mechanism's geometry and gasing's results.

Every assertion is on the numbers behind a picture (points, line ends, contour
vertices), never on pixels; points are checked against docs/design.md §4's formulas.
"""

import sys

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

import gasing  # noqa: E402
from gasing import paper  # noqa: E402
from gasing.errors import ConfigurationError  # noqa: E402
from gasing.export import plot  # noqa: E402

RNG = np.random.default_rng(20080625)


@pytest.fixture(scope="module")
def four_bar():
    return gasing.analyze(gasing.models.four_bar())


@pytest.fixture(scope="module")
def four_bar_numeric():
    return gasing.analyze(gasing.models.four_bar(), numeric=True)


@pytest.fixture(scope="module")
def five_dof():
    return gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


def by_gid(ax, gid):
    found = [a for a in ax.get_children() if a.get_gid() == gid]
    assert found, f"nothing drawn with gid {gid!r}"
    return found[0] if len(found) == 1 else found


from independent import rot  # noqa: E402  (the independent numpy model's rotation matrices)


def four_bar_design(t1, t2, a=2, b=2, d=3):
    """docs/design.md §4: A, B, C, D of the four-bar."""
    A = np.zeros(3)
    B = a * np.array([np.cos(t1), np.sin(t1), 0])
    C = B + b * np.array([np.cos(t1 + t2), np.sin(t1 + t2), 0])
    return {"A": A, "B": B, "C": C, "D": np.array([d, 0, 0])}


def five_dof_design(t1, t2, d3, t4, t5, r_b=2, r_p=1):
    """docs/design.md §4: pose Rz(θ1) Rx(θ2) Tz(d3) Rx(θ4) Ry(θ5); SPS anchors at 90°, 210°, 330°."""
    R12 = rot("z", t1) @ rot("x", t2)
    W = R12 @ np.array([0, 0, d3])
    R = R12 @ rot("x", t4) @ rot("y", t5)
    out = {"O": np.zeros(3), "W": W}
    for j, deg in gasing.models.SPS_ANGLES.items():
        u = np.array([np.cos(np.radians(deg)), np.sin(np.radians(deg)), 0])
        out[f"B{j}"] = r_b * u
        out[f"P{j}"] = W + R @ (r_p * u)
    return out


# -- points ---------------------------------------------------------------------------
def test_four_bar_points_follow_design(four_bar, four_bar_numeric):
    for _ in range(5):
        t1, t2 = RNG.uniform(-np.pi, np.pi, 2)
        want = four_bar_design(t1, t2)
        for an in (four_bar, four_bar_numeric):
            got = plot.paper_points(an, {"theta1": t1, "theta2": t2})
            for k in "ABCD":
                np.testing.assert_allclose(got[k], want[k], atol=1e-12)
        got = plot.paper_points(four_bar, {"theta1": t1, "theta2": t2, "a": 1.5, "b": 0.7, "d": 2.5})
        want = four_bar_design(t1, t2, a=1.5, b=0.7, d=2.5)
        for k in "ABCD":
            np.testing.assert_allclose(got[k], want[k], atol=1e-12)


def test_five_dof_points_follow_design(five_dof):
    for _ in range(5):
        t1, t2, t4, t5 = RNG.uniform(-np.pi, np.pi, 4)
        d3 = RNG.uniform(0.3, 3)
        cfg = dict(theta1=t1, theta2=t2, d3=d3, theta4=t4, theta5=t5)
        got = plot.paper_points(five_dof, cfg)
        want = five_dof_design(t1, t2, d3, t4, t5)
        assert set(got) == set(want)
        for k in want:
            np.testing.assert_allclose(got[k], want[k], atol=1e-12)


def test_joint_points_lie_on_their_screw_axes(four_bar, five_dof):
    """Each revolute's point p satisfies v_O = p × ω of its screw from screws_at."""
    for an, cfg in (
        (four_bar, four_bar.assemble({"theta1": 0.7})[0]),  # on the loop closure (screws_at checks it)
        (five_dof, dict(theta1=0.3, theta2=-0.8, d3=1.2, theta4=0.5, theta5=-0.4)),
    ):
        pts = plot.joint_points(an, cfg)
        screws = {n: s for leg in an.screws_at(cfg).values() for n, s in leg.items()}
        checked = 0
        for name, s in screws.items():
            joint = name.split(".")[0]
            if joint in pts and np.linalg.norm(s[:3]) > 0:
                np.testing.assert_allclose(s[3:], np.cross(pts[joint], s[:3]), atol=1e-12)
                checked += 1
        assert checked >= 4


def test_joint_axes_are_the_chain_screws(five_dof):
    cfg = dict(theta1=0.3, theta2=-0.8, d3=1.2, theta4=0.5, theta5=-0.4)
    axes = plot.joint_axes(five_dof, cfg)
    assert list(axes) == ["1S1", "1S2", "1S3", "1S4", "1S5"]
    R12 = rot("z", 0.3) @ rot("x", -0.8)
    np.testing.assert_allclose(axes["1S1"][1], [0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(axes["1S2"][1], R12 @ [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(axes["1S3"][1], R12 @ [0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(axes["1S4"][0], R12 @ [0, 0, 1.2], atol=1e-12)
    # J2 ∥ J4 ⟂ P (docs/design.md §4)
    assert abs(axes["1S2"][1] @ axes["1S4"][1]) == pytest.approx(1)
    assert abs(axes["1S3"][1] @ axes["1S4"][1]) < 1e-12


# -- wrenches and lines -----------------------------------------------------------------
def test_constraint_forces_run_along_the_four_bar_legs(four_bar):
    # the assembly mode near θ2 = -0.84, on the loop closure (screws_at checks it)
    cfg = min(four_bar.assemble({"theta1": 1.0}), key=lambda c: abs(c["theta2"] + 0.84))
    p = plot.paper_points(four_bar, cfg)
    w = plot.leg_wrenches(four_bar, cfg)
    assert [len(w["1"]), len(w["2"])] == [1, 1]
    for leg, (P, Q) in {"1": ("A", "B"), "2": ("D", "C")}.items():
        point, u, pitch = plot.force_line(w[leg][0])
        assert pitch == pytest.approx(0, abs=1e-12)
        assert plot.line_distance(point, u, p[P], p[Q] - p[P]) < 1e-12
        assert plot.line_distance(point, u, p[Q], p[P] - p[Q]) < 1e-12
        # reciprocal to the leg's real joints: f · v_O + m · ω = 0
        for name, s in four_bar.screws_at(cfg)[leg].items():
            if not name.endswith("d"):
                assert abs(w[leg][0][:3] @ s[3:] + w[leg][0][3:] @ s[:3]) < 1e-12


def same_line(w1, w2):
    """Two wrenches along the same line (equal up to a non-zero factor)."""
    w1, w2 = np.asarray(w1) / np.linalg.norm(w1), np.asarray(w2) / np.linalg.norm(w2)
    return min(np.linalg.norm(w1 - w2), np.linalg.norm(w1 + w2)) < 1e-9


def test_polar_wrenches_are_the_paper_duals_and_agree_with_the_numeric_ones(four_bar, five_dof):
    cfg = {"theta1": 1.0, "theta2": -0.84}
    polar = plot.polar_wrenches(four_bar, cfg)
    assert {leg: list(ws) for leg, ws in polar.items()} == {"1": ["1Sd"], "2": ["2Sd"]}
    numeric = plot.leg_wrenches(four_bar, cfg)
    for leg, joint in (("1", "1Sd"), ("2", "2Sd")):
        assert same_line(polar[leg][joint], numeric[leg][0])
    cfg = dict(theta1=0.3, theta2=-0.8, d3=1.2, theta4=0.5, theta5=-0.4)
    polar = plot.polar_wrenches(five_dof, cfg, roles=("active",))
    numeric = plot.leg_wrenches(five_dof, cfg, roles=("passive",))
    for j in "234":
        assert same_line(polar[j][f"{j}P"], numeric[j][0])


def test_sps_wrench_is_the_line_along_the_leg(five_dof):
    cfg = dict(theta1=0.3, theta2=-0.8, d3=1.2, theta4=0.5, theta5=-0.4)
    p = plot.paper_points(five_dof, cfg)
    w = plot.leg_wrenches(five_dof, cfg, roles=("passive",))
    assert len(w["1"]) == 3  # the blade of non-freedom of the RRPRR leg (Eq. 26)
    for j in "234":
        assert len(w[j]) == 1
        point, u, pitch = plot.force_line(w[j][0])
        assert pitch == pytest.approx(0, abs=1e-12)
        assert plot.line_distance(point, u, p[f"B{j}"], p[f"P{j}"] - p[f"B{j}"]) < 1e-12
        assert abs(abs(u @ (p[f"P{j}"] - p[f"B{j}"])) - np.linalg.norm(p[f"P{j}"] - p[f"B{j}"])) < 1e-12


def test_force_line_and_line_distance():
    f, r = np.array([0.0, 2.0, 0.0]), np.array([1.0, 0.0, 5.0])
    point, u, pitch = plot.force_line(np.concatenate([f, np.cross(r, f)]))
    np.testing.assert_allclose(u, [0, 1, 0])
    np.testing.assert_allclose(point, [1, 0, 5])
    assert pitch == 0
    assert plot.line_distance([0, 0, 0], [1, 0, 0], [0, 0, 3], [0, 1, 0]) == pytest.approx(3)
    assert plot.line_distance([0, 0, 0], [1, 0, 0], [0, 2, 0], [2, 0, 0]) == pytest.approx(2)
    with pytest.raises(ValueError):
        plot.force_line([0, 0, 0, 1, 0, 0])


def test_closure_configurations_close_the_loop(four_bar):
    sols = plot.closure_configurations(four_bar, "theta2", {"theta1": 1.0})
    assert len(sols) == 2  # two assembly modes
    for cfg in sols:
        p = plot.paper_points(four_bar, cfg)
        assert np.linalg.norm(p["C"] - p["D"]) == pytest.approx(2, abs=1e-12)
    # beyond the dead positions (cos θ1 = -1/4) the default linkage does not close
    assert plot.closure_configurations(four_bar, "theta2", {"theta1": 2.5}) == []
    with pytest.raises(ConfigurationError):
        plot.closure_configurations(four_bar, "theta2", {})


# -- planar drawing -----------------------------------------------------------------------
def cross2(u, v):
    return u[0] * v[1] - u[1] * v[0]


def drawn_pivots(ax):
    return {k: np.array(by_gid(ax, f"pivot {k}").get_xydata()[0]) for k in "ABCD"}


def test_draw_four_bar_fig1b(four_bar):
    cfg = paper.fig1b_configuration(four_bar)
    ax = plot.draw_planar(four_bar, cfg)
    piv = drawn_pivots(ax)
    # the drawn pivots close the loop and are collinear D, C, B (Fig. 1b)
    assert np.linalg.norm(piv["C"] - piv["D"]) == pytest.approx(2, abs=1e-9)
    assert np.linalg.norm(piv["B"] - piv["A"]) == pytest.approx(2, abs=1e-12)
    assert cross2(piv["C"] - piv["B"], piv["D"] - piv["B"]) == pytest.approx(0, abs=1e-9)
    link = by_gid(ax, "link AB").get_xydata()
    np.testing.assert_allclose(link, [piv["A"], piv["B"]])
    # the constraint forces are drawn along the legs
    for leg, (P, Q) in {"1": ("A", "B"), "2": ("D", "C")}.items():
        ends = by_gid(ax, f"force {leg}").get_xydata()
        for X in (piv[P], piv[Q]):
            assert abs(cross2(ends[1] - ends[0], X - ends[0])) < 1e-9 * np.linalg.norm(ends[1] - ends[0])
    # the instantaneous centre drawn is the uncontrollable twist's, here at B
    centre = by_gid(ax, "centre").get_xydata()[0]
    tw = four_bar.uncontrollable_twist(cfg)
    np.testing.assert_allclose(centre, tw.point[:2], atol=1e-12)
    np.testing.assert_allclose(centre, piv["B"], atol=1e-6)


def test_draw_four_bar_regular_has_no_centre(four_bar):
    cfg = plot.closure_configurations(four_bar, "theta2", {"theta1": 1.0})[0]
    ax = plot.draw_planar(four_bar, cfg)
    assert not any(a.get_gid() == "centre" for a in ax.get_children())
    piv = drawn_pivots(ax)
    assert np.linalg.norm(piv["C"] - piv["D"]) == pytest.approx(2, abs=1e-9)


def test_draw_four_bar_fig2_constraint_forces_coincide(four_bar):
    cfg = paper.fig2_configuration(four_bar)  # a + b = c + d: c = 1
    ax = plot.draw_planar(four_bar, cfg)
    piv = drawn_pivots(ax)
    assert max(abs(p[1]) for p in piv.values()) < 1e-12  # all four pivots on the x axis
    assert np.linalg.norm(piv["C"] - piv["D"]) == pytest.approx(cfg["c"])
    for leg in "12":
        ends = by_gid(ax, f"force {leg}").get_xydata()
        np.testing.assert_allclose(ends[:, 1], 0, atol=1e-12)  # both lines are the x axis


def test_driven_joint_is_marked(four_bar):
    cfg = paper.fig1b_configuration(four_bar)
    ax = plot.draw_planar(four_bar, cfg)
    assert [a.get_gid() for a in ax.get_children() if (a.get_gid() or "").startswith("driven")] == ["driven A"]
    driven2 = gasing.analyze(gasing.models.four_bar(driven="2S1"))
    ax = plot.draw_planar(driven2, cfg)
    ring = by_gid(ax, "driven D").get_xydata()[0]
    np.testing.assert_allclose(ring, [3, 0])
    # Fig. 1b is regular with 2S1 driven: no centre of an uncontrollable twist
    assert not any(a.get_gid() == "centre" for a in ax.get_children())


def test_draw_planar_refuses_an_open_loop(four_bar):
    with pytest.raises(ConfigurationError):
        plot.draw_planar(four_bar, {"theta1": 1.0, "theta2": 0.0})


# -- spatial drawing ----------------------------------------------------------------------
def drawn_line(ax, gid):
    xs, ys, zs = by_gid(ax, gid).get_data_3d()
    return np.column_stack([xs, ys, zs])


def test_draw_five_dof_fig4a_twist_axis(five_dof):
    cfg = paper.fig4_configurations(five_dof)["a"]
    ax = plot.draw_spatial(five_dof, cfg, extend_legs=True)
    tw = five_dof.uncontrollable_twist(cfg)
    assert tw.kind == "rotation"
    ends = drawn_line(ax, "twist axis")
    u = (ends[1] - ends[0]) / np.linalg.norm(ends[1] - ends[0])
    assert abs(u @ tw.direction) == pytest.approx(1, abs=1e-12)
    assert plot.line_distance(ends[0], u, tw.point, tw.direction) < 1e-9
    # the drawn axis is parallel to J2 and J4, perpendicular to P and meets all four legs
    axes = plot.joint_axes(five_dof, cfg)
    assert abs(u @ axes["1S2"][1]) == pytest.approx(1) and abs(u @ axes["1S4"][1]) == pytest.approx(1)
    assert abs(u @ axes["1S3"][1]) < 1e-12
    p = plot.paper_points(five_dof, cfg)
    assert plot.line_distance(ends[0], u, p["O"], p["W"] - p["O"]) < 1e-9
    for j in "234":
        leg = drawn_line(ax, f"leg {j}")
        np.testing.assert_allclose(leg, [p[f"B{j}"], p[f"P{j}"]], atol=1e-12)
        assert plot.line_distance(ends[0], u, leg[0], leg[1] - leg[0]) < 1e-9
    # the points where the drawn axis meets the leg lines: one per leg, all on the axis
    xs, ys, zs = by_gid(ax, "twist meets legs").get_data_3d()
    meets = np.column_stack([xs, ys, zs])
    assert len(meets) == 4
    for m in meets:
        assert plot.line_distance(m, u, ends[0], u) < 1e-9
    np.testing.assert_allclose(meets, [[0, 0, 2 * cfg["d3"]]] * 4, atol=1e-9)  # r_b / (r_b - r_p) = 2
    base = drawn_line(ax, "base")
    np.testing.assert_allclose(base[:3], [p["B2"], p["B3"], p["B4"]], atol=1e-12)
    np.testing.assert_allclose(drawn_line(ax, "leg 1")[[0, -1]], [p["O"], p["W"]], atol=1e-12)


def test_draw_five_dof_fig4b_general_screw(five_dof):
    cfg = paper.fig4_configurations(five_dof)["b"]
    ax = plot.draw_spatial(five_dof, cfg)
    tw = five_dof.uncontrollable_twist(cfg)
    assert tw.kind == "screw" and abs(tw.pitch) > 1e-3
    ends = drawn_line(ax, "twist axis")
    u = (ends[1] - ends[0]) / np.linalg.norm(ends[1] - ends[0])
    assert abs(u @ tw.direction) == pytest.approx(1, abs=1e-12)
    assert plot.line_distance(ends[0], u, tw.point, tw.direction) < 1e-9
    plat = drawn_line(ax, "platform")
    p = plot.paper_points(five_dof, cfg)
    np.testing.assert_allclose(plat[:3], [p["P2"], p["P3"], p["P4"]], atol=1e-12)


def test_draw_five_dof_regular_has_no_twist_axis(five_dof):
    cfg = dict(theta1=0.3, theta2=-0.8, d3=1.2, theta4=0.5, theta5=-0.4)
    assert not five_dof.is_singular(cfg)
    ax = plot.draw_spatial(five_dof, cfg)
    assert not any(a.get_gid() == "twist axis" for a in ax.get_children())


# -- singular sets ------------------------------------------------------------------------
def contour_vertices(cs):
    return np.vstack([p.vertices for p in cs.get_paths() if len(p.vertices)])


def test_singular_set_of_the_four_bar(four_bar):
    sols = four_bar.solve("theta1")
    ax = plot.plot_singular_set(four_bar, points=sols)
    cond = four_bar.lambdify("condition")
    closure = four_bar.lambdify("closure")
    v = contour_vertices(by_gid(ax, "singular set"))
    scale = np.abs(cond(*np.meshgrid(np.linspace(-3, 3, 50), np.linspace(-3, 3, 50)))).max()
    assert len(v) > 100
    assert np.abs(cond(v[:, 0], v[:, 1])).max() < 1e-3 * scale
    w = contour_vertices(by_gid(ax, "closure"))
    assert np.abs(closure(w[:, 0], w[:, 1])).max() < 1e-2
    marked = by_gid(ax, "points").get_xydata()
    np.testing.assert_allclose(marked, [[s["theta1"], s["theta2"]] for s in sols])
    # constraint singular: all four pivots collinear, θ1, θ2 ∈ {0, ±π}; the points where
    # C = D (leg 2 degenerate, not a constraint singularity) are not marked
    cs = by_gid(ax, "constraint singular").get_xydata()
    assert len(cs) >= 4
    np.testing.assert_allclose(np.sin(cs), 0, atol=1e-9)
    assert np.abs(four_bar.lambdify("constraint")(cs[:, 0], cs[:, 1])).max() < 1e-9


def test_constraint_singular_point_on_the_closure_when_a_plus_b_is_c_plus_d(four_bar):
    ax = plot.plot_singular_set(four_bar, fixed={"c": 1.0})
    cs = by_gid(ax, "constraint singular").get_xydata()
    closure = four_bar.lambdify("closure")
    on_curve = [p for p in cs if abs(closure(p[0], p[1], c=1.0)[0]) < 1e-9]
    np.testing.assert_allclose(on_curve, [[0.0, 0.0]], atol=1e-9)


def test_slice_of_the_five_dof_singular_set(five_dof):
    fixed = dict(theta1=0.3, theta4=0.2, theta5=0.4)
    ax = plot.plot_singular_set(five_dof, "theta2", "d3", fixed=fixed, n=201)
    v = contour_vertices(by_gid(ax, "singular set"))
    assert len(v) > 50
    cond = five_dof.lambdify("condition")
    vals = cond(fixed["theta1"], v[:, 0], v[:, 1], fixed["theta4"], fixed["theta5"])
    # at each vertex the exact root along d3 (Analysis.solve) is close by
    assert np.abs(vals).max() < 1e-2
    for t2, d3 in v[:: max(1, len(v) // 10)]:
        roots = [s["d3"] for s in five_dof.solve("d3", {**fixed, "theta2": t2})]
        assert min(abs(r - d3) for r in roots) < 5e-2


def test_plot_singular_set_names_what_is_missing(five_dof):
    with pytest.raises(ConfigurationError, match="theta5"):
        plot.plot_singular_set(five_dof, "theta2", "d3", fixed=dict(theta1=0.0, theta4=0.0))
    with pytest.raises(ConfigurationError):
        plot.plot_singular_set(five_dof, "theta2", "nope", fixed={})


def test_paper_points_only_for_bundled_models(four_bar):
    class Other:
        name = "something_else"

    with pytest.raises(ValueError, match="joint_points"):
        plot.paper_points(Other(), {})


def test_missing_matplotlib_is_one_clear_error(monkeypatch, four_bar):
    monkeypatch.setitem(sys.modules, "matplotlib.pyplot", None)
    with pytest.raises(ImportError, match=r"pip install 'gasing\[plot\]'"):
        plot.draw_planar(four_bar, paper.fig1b_configuration(four_bar))


# -- certified boxes: a slice, and the volume fractions readable from the figure ----------------


def _rgb(colour):
    from matplotlib.colors import to_rgb

    return np.array(to_rgb(colour))


@pytest.fixture(scope="module")
def certified_tsai():
    an = gasing.analyze(gasing.models.bundled("tsai_3upu"), numeric=True)
    return an.certify({"x": (-0.3, 0.3), "y": (-0.3, 0.3), "z": (-0.2, 0.6)}, depth=7)


def _rendered(cert, **kw):
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(5.5, 4.8), dpi=100)
    FigureCanvasAgg(fig)
    ax = cert.plot(ax=fig.add_subplot(1, 1, 1), witnesses=False, curve=False, **kw)
    fig.tight_layout()
    fig.canvas.draw()
    image = np.asarray(fig.canvas.buffer_rgba())[..., :3] / 255.0
    return fig, ax, image


def _pixels_of(image, bbox, colour):
    """The share of the pixels inside a display bbox that have this colour."""
    h = image.shape[0]
    x0, x1 = int(np.ceil(bbox.x0)) + 1, int(np.floor(bbox.x1)) - 1
    y0, y1 = h - int(np.floor(bbox.y1)) + 1, h - int(np.ceil(bbox.y0)) - 1
    region = image[y0:y1, x0:x1]
    return float(np.mean(np.all(np.abs(region - _rgb(colour)) < 0.02, axis=-1)))


@pytest.mark.slow
def test_the_figure_shows_the_certified_volume_fractions(certified_tsai):
    from gasing.regions.report import COLOURS

    cert = certified_tsai
    # something to read: mostly free, and another kind beside it (since the square-free condition,
    # every box of this one is decided: the singular ones carry witnesses, none is undecided)
    assert cert.fractions["free"] > 0.5 and cert.fractions["free"] < 1
    fig, ax, image = _rendered(cert)
    bar = next(a for a in fig.axes[0].child_axes)
    bbox = bar.get_window_extent()
    for which in ("free", "undecided", "singular"):
        shown = _pixels_of(image, bbox, COLOURS[which])
        assert abs(shown - cert.fractions[which]) < 0.03, (which, shown, cert.fractions[which])


@pytest.mark.slow
def test_the_slice_shows_what_the_boxes_through_its_point_are(certified_tsai):
    from gasing.regions.report import COLOURS

    cert = certified_tsai
    at = {"z": 0.05}  # near the essential factor z = 0: a slice with undecided boxes on it
    fig, ax, image = _rendered(cert, x="x", y="y", at=at)
    x, y = ax.get_xlabel(), ax.get_ylabel()
    (other,) = [n for n in cert.dimensions if n not in (x, y)]
    assert other == "z" and "slice at z = 0.05" in ax.get_title()
    rng = np.random.default_rng(3)
    h = image.shape[0]
    checked = 0
    for _ in range(60):
        p = {x: rng.uniform(*cert.box[x]), y: rng.uniform(*cert.box[y]), other: at[other]}
        kinds = [k for k in ("free", "undecided", "singular") if cert.contains(k, p)]
        if len(kinds) != 1:
            continue  # on a box boundary
        px, py = ax.transData.transform((p[x], p[y]))
        colour = image[h - int(round(py)), int(round(px))]
        near = [k for k in COLOURS if np.all(np.abs(colour - _rgb(COLOURS[k])) < 0.02)]
        if not near:
            continue  # a box edge (white) under the pixel
        assert near == kinds, (p, near, kinds)
        checked += 1
    assert checked > 30


@pytest.mark.slow
def test_certifications_paths_and_scans_show_a_picture_in_jupyter(certified_tsai, four_bar_numeric):
    """Issue #20: a certification, a path check and a scan each display with a picture, drawn
    in the colours every picture shares (free, undecided, singular)."""
    pytest.importorskip("matplotlib")
    from gasing.export.plot import STATE_COLOURS
    from gasing.regions.report import COLOURS

    assert STATE_COLOURS["free"] == COLOURS["free"] and STATE_COLOURS["singular"] == COLOURS["singular"]
    an = gasing.analyze(gasing.models.bundled("tsai_3upu"), numeric=True)
    path = an.check_path([{"x": -0.2, "y": 0.1, "z": 0.3}, {"x": 0.2, "y": 0.1, "z": 0.3}])
    scan = gasing.analyze(gasing.models.rrprr_3sps()).scan(
        {"r_b": [1.5, 2.0], "r_p": [0.5, 1.0]},
        {"theta1": (-0.1, 0.1), "theta2": (-0.1, 0.1), "d3": (1.4, 1.6), "theta4": (-0.1, 0.1), "theta5": (-0.1, 0.1)},
        samples=200)
    for result in (certified_tsai, path, scan):
        assert result._repr_html_().count("<img src='data:image/png;base64,") + result._repr_html_().count(
            '<img src="data:image/png;base64,') == 1, type(result).__name__
