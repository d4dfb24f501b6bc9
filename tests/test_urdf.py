"""The URDF importer: conventions, snapping, the loop graph, refusals, the spec round trip."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import gasing
from gasing.errors import SpecError
from gasing.importers.urdf import read_urdf, to_toml
from gasing.mechanism.spec import parse_spec

ROBOTS = Path(__file__).parent / "data" / "example-parallel-robots" / "robots"


def _robot(name):
    return read_urdf(ROBOTS / name / "robot.urdf", ROBOTS / name / "robot.yaml")


def _write(tmp_path, joints, extra=""):
    links = {j[2] for j in joints} | {j[3] for j in joints}
    body = "".join(f'<link name="{n}"/>' for n in sorted(links))
    for name, kind, parent, child, xyz, rpy in joints:
        body += (f'<joint name="{name}" type="{kind}"><parent link="{parent}"/><child link="{child}"/>'
                 f'<origin xyz="{xyz}" rpy="{rpy}"/><axis xyz="0 0 1"/>{extra if name == "j2" else ""}</joint>')
    path = tmp_path / "robot.urdf"
    path.write_text(f'<robot name="t">{body}</robot>')
    return path


def four_bar(tmp_path, kind2="revolute", extra=""):
    """A planar four-bar: crank j1 (2 long), coupler j2 (2), rocker j3 from (3, 0); closed at the
    coupler's end, 6d, with noise and a pi/2 written as a float."""
    return _write(tmp_path, [
        ("j1", "revolute", "base", "a", "0 0 0", "0 0 1.5707963267948966"),
        ("j2", kind2, "a", "b", "2.0000000000000004 1e-17 0", "0 0 -1.5707963267948966"),
        ("j3", "revolute", "base", "c", "3 0 0", "0 0 0"),
        ("j4", "revolute", "c", "d", "0 2 0", "0 0 0"),
        ("tip", "fixed", "b", "b_end", "2 0 0", "0 0 0"),
        ("out", "revolute", "b", "hand", "1 0 0", "0 0 0"),
    ], extra)


CLOSE = {"closed_loop": [["b_end", "d"]], "type": ["6d"], "name_mot": ["j1"]}


def test_snaps_are_reported_and_exact(tmp_path):
    imp = read_urdf(four_bar(tmp_path), CLOSE)
    snapped = {s.where.split(": ", 1)[1]: s for s in imp.snaps}
    assert snapped["joint 'j1' origin rpy[3]"].exact == sp.pi / 2
    assert snapped["joint 'j2' origin xyz[1]"].exact == 2
    assert snapped["joint 'j2' origin xyz[2]"].exact == 0
    assert "joint 'j3' origin xyz[1]" not in snapped  # "3" is exact already: no snap
    assert imp.dropped == ("out",)  # outside every loop


@pytest.mark.slow
def test_tolerance_decides_what_snaps(tmp_path):
    path = four_bar(tmp_path)
    tight = read_urdf(path, CLOSE, tol=1e-18)
    assert all(s.kind == "rounded" or s.exact == 0 or s.exact.is_Rational is False for s in tight.snaps)
    assert not any(s.where.endswith("xyz[1]") and s.exact == 2 and s.kind == "snapped" for s in tight.snaps)
    loose = read_urdf(path, CLOSE)
    assert any(s.exact == 2 and s.kind == "snapped" for s in loose.snaps)


@pytest.mark.slow
def test_four_bar_condition_is_collinearity(tmp_path):
    """The imported four-bar is singular exactly where coupler and rocker are collinear."""
    imp = read_urdf(four_bar(tmp_path), CLOSE)
    im = imp.mechanisms[0]
    an = gasing.analyze(im.mechanism)
    rng = np.random.default_rng(3)
    ratios = []
    for _ in range(200):
        t1, t3 = rng.uniform(-math.pi, math.pi, 2)
        a, d = np.array([0.0, 0.0]), np.array([3.0, 0.0])
        b = a + 2 * np.array([math.cos(t1 + math.pi / 2), math.sin(t1 + math.pi / 2)])
        c = d + 2 * np.array([-math.sin(t3), math.cos(t3)])
        dist = np.linalg.norm(c - b)
        if not 0.2 < dist < 3.8:
            continue
        # the coupler's angle that closes the loop (one assembly mode)
        ang = math.atan2(*(c - b)[::-1]) - (t1 + math.pi / 2) + math.pi / 2
        joints = {"j1": t1, "j2": ang, "j3": t3}
        cfg = im.configuration(joints)
        cond = float(an.condition.subs({gasing.symbol(k): v for k, v in cfg.items()}))
        u, w = c - b, c - d
        cross = float(u[0] * w[1] - u[1] * w[0])
        ratios.append(cond / cross)
    ratios = np.array(ratios)
    assert len(ratios) > 50
    assert np.all(np.sign(ratios) == np.sign(ratios[0]))
    assert np.max(np.abs(ratios)) / np.min(np.abs(ratios)) < 1e3


@pytest.mark.parametrize("kind, word", [("floating", "floating"), ("planar", "planar")])
def test_refused_joint_types(tmp_path, kind, word):
    imp = read_urdf(four_bar(tmp_path, kind2=kind), CLOSE)
    assert not imp.mechanisms and word in imp.refused[0][1]


def test_mimic_refused(tmp_path):
    imp = read_urdf(four_bar(tmp_path, extra='<mimic joint="j1"/>'), CLOSE)
    assert "mimic" in imp.refused[0][1]


def test_xacro_and_entities_refused(tmp_path):
    x = tmp_path / "r.urdf.xacro"
    x.write_text("<robot/>")
    with pytest.raises(SpecError, match="xacro"):
        read_urdf(x, CLOSE)
    e = tmp_path / "e.urdf"
    e.write_text('<!DOCTYPE r [<!ENTITY a "b">]><robot name="r"/>')
    with pytest.raises(SpecError, match="ENTITY"):
        read_urdf(e, CLOSE)


def test_bad_closures(tmp_path):
    path = four_bar(tmp_path)
    with pytest.raises(SpecError, match="neither a link nor a joint"):
        read_urdf(path, {"closed_loop": [["nope", "d"]], "type": ["6d"], "name_mot": ["j1"]})
    with pytest.raises(SpecError, match="type"):
        read_urdf(path, {"closed_loop": [["b_end", "d"]], "type": ["9d"], "name_mot": ["j1"]})
    with pytest.raises(SpecError, match="name_mot"):
        read_urdf(path, {"closed_loop": [["b_end", "d"]], "type": ["6d"], "name_mot": ["zz"]})


def test_scale(tmp_path):
    imp = read_urdf(four_bar(tmp_path), CLOSE, scale=0.001)
    assert any(s.where.endswith("j3' origin xyz[1]") and s.exact == sp.Rational(3, 1000) for s in imp.snaps) or \
        imp.mechanisms[0].mechanism.legs[0].joints[0].point[0] == sp.Rational(3, 1000)


@pytest.mark.slow
def test_five_bar_is_planar_and_spec_round_trip():
    imp = _robot("5bar_linkage")
    (im,) = imp.mechanisms
    assert im.mechanism.subspace == "planar"
    assert any("coaxial" in n for n in im.notes)
    spec = parse_spec(to_toml(im.mechanism, imp.report()), "five.toml")
    a = gasing.analyze(im.mechanism).condition
    b = gasing.analyze(spec.mechanism).condition
    assert sp.expand(a - b) == 0


@pytest.mark.slow
def test_groups_named_and_coupled_loops_refused():
    imp = _robot("cassie_like")
    assert [m.name for m in imp.mechanisms] == ["cassie_like_closedloop1_B", "cassie_like_closedloop2_A"]
    assert set(imp.dropped) == {"motor_hip1", "motor_hip2", "motor_tigh"}
    disney = _robot("disney_like")
    assert not disney.mechanisms and "coupled loops" in disney.refused[0][1]
    assert "not planar" in disney.refused[0][1] and "\n" not in disney.refused[0][1]


@pytest.mark.slow
def test_pi_over_12_layout_is_exact(tmp_path):
    """A coupler turned by -pi/12 at its joint (written as a float): the snap is exact, the
    geometry carries the radicals of cos(pi/12) = (sqrt(6) + sqrt(2))/4, and the condition still
    vanishes exactly where coupler and rocker are collinear."""
    path = _write(tmp_path, [
        ("j1", "revolute", "base", "a", "0 0 0", "0 0 1.5707963267948966"),
        ("j2", "revolute", "a", "b", "2 0 0", f"0 0 {-math.pi / 12!r}"),
        ("j3", "revolute", "base", "c", "3 0 0", "0 0 0"),
        ("j4", "revolute", "c", "d", "0 2 0", "0 0 0"),
        ("tip", "fixed", "b", "b_end", "2 0 0", "0 0 0"),
    ])
    imp = read_urdf(path, CLOSE)
    assert any(s.exact == -sp.pi / 12 for s in imp.snaps)
    im = imp.mechanisms[0]
    radicals = set().union(*(sp.sympify(e).atoms(sp.Pow) for e in im.mechanism.expressions()))
    assert {sp.sqrt(2), sp.sqrt(6)} <= radicals
    an = gasing.analyze(im.mechanism)
    rng = np.random.default_rng(5)
    ratios = []
    for _ in range(200):
        t1, t3 = rng.uniform(-math.pi, math.pi, 2)
        b = 2 * np.array([math.cos(t1 + math.pi / 2), math.sin(t1 + math.pi / 2)])
        d = np.array([3.0, 0.0])
        c = d + 2 * np.array([-math.sin(t3), math.cos(t3)])
        if not 0.2 < np.linalg.norm(c - b) < 3.8:
            continue
        ang = math.atan2(*(c - b)[::-1]) - (t1 + math.pi / 2) + math.pi / 12
        cfg = im.configuration({"j1": t1, "j2": ang, "j3": t3})
        cond = float(an.condition.subs({gasing.symbol(k): v for k, v in cfg.items()}))
        u, w = c - b, c - d
        ratios.append(cond / float(u[0] * w[1] - u[1] * w[0]))
    ratios = np.array(ratios)
    assert len(ratios) > 50
    assert np.all(np.sign(ratios) == np.sign(ratios[0]))
    assert np.max(np.abs(ratios)) / np.min(np.abs(ratios)) < 1e3


def _cli(*argv):
    import io

    from gasing.cli import main

    out, err = io.StringIO(), io.StringIO()
    status = main(list(argv), out, err)
    return status, out.getvalue(), err.getvalue()


@pytest.mark.slow
def test_cli_needs_closures_and_refuses_in_one_line(tmp_path):
    five = str(ROBOTS / "5bar_linkage" / "robot.urdf")
    status, _, err = _cli("derive", five)
    assert status == 2 and "--closures" in err and len(err.strip().splitlines()) == 1
    disney = ROBOTS / "disney_like"
    status, out, err = _cli("derive", str(disney / "robot.urdf"), "--closures", str(disney / "robot.yaml"))
    assert status == 1 and not out and "coupled loops" in err
    status, _, err = _cli("derive", five, "--closures", str(ROBOTS / "5bar_linkage" / "robot.yaml"), "--exact", "maybe")
    assert status == 2


@pytest.mark.slow
def test_cli_import_reads_back_to_the_same_condition(tmp_path):
    robot = ROBOTS / "5bar_linkage"
    spec = tmp_path / "five.toml"
    status, out, err = _cli("import", str(robot / "robot.urdf"), "--closures", str(robot / "robot.yaml"), "-o", str(spec))
    assert status == 0 and "snapped" in err and spec.exists()
    from gasing.mechanism.spec import read_spec

    imported = gasing.analyze(read_spec(spec).mechanism).condition
    direct = gasing.analyze(_robot("5bar_linkage").mechanism).condition
    assert sp.expand(imported - direct) == 0
    status, out, _ = _cli("derive", str(robot / "robot.urdf"), "--closures", str(robot / "robot.yaml"), "--format", "json")
    assert status == 0 and '"terms"' in out


def test_exact_false_keeps_the_numbers(tmp_path):
    imp = read_urdf(four_bar(tmp_path), CLOSE, exact=False)
    assert not [s for s in imp.snaps if s.kind == "snapped"]
    # the crank's link, turned by an exact rotation: its length is the file's, unrounded
    links = [el.vector for el in imp.mechanisms[0].mechanism.chain if getattr(el, "vector", None)]
    squares = {sp.expand(sum(c**2 for c in v)) for v in links}
    assert sp.Rational("2.0000000000000004") ** 2 + sp.Rational("1e-17") ** 2 in squares


@pytest.mark.slow
def test_delta_free_pose_spec_round_trip():
    """robot_delta imports as a free pose (x, y of the effector's pin); its spec reads back to the
    same condition, and the flat parallelograms travel with the import, not the spec."""
    imp = _robot("robot_delta")
    (im,) = imp.mechanisms
    assert [v.name for v in im.mechanism.variables][:2] == ["x_effector", "y_effector"]
    assert len(im.internal) == 2 and all("flat" in label for label, _, _ in im.internal)
    spec = parse_spec(to_toml(im.mechanism, imp.report()), "delta.toml")
    a = gasing.analyze(im.mechanism).condition
    b = gasing.analyze(spec.mechanism).condition
    assert sp.expand(a - b) == 0


def _rpy_zyx(psi, theta, phi):
    """Rz(psi) Ry(theta) Rx(phi), written out here (the free pose's documented order)."""
    cz, sz, cy, sy, cx, sx = np.cos(psi), np.sin(psi), np.cos(theta), np.sin(theta), np.cos(phi), np.sin(phi)
    rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    return rz @ ry @ rx


@pytest.mark.slow
def test_wl16_is_a_gough_stewart_free_pose():
    """wl16_like's ankle: six S-P-S legs (spheres of three concurrent revolutes, the sliders
    driven) from the hip to the foot, closed by five welds: a free 6-dof pose, each leg U-P-S
    along the line of its centres. Its condition is the Gough-Stewart one: the essential factor
    is a constant times the determinant of the six leg lines' Plücker coordinates, computed
    here from the anchors with the pose written out independently; and the spec reads back."""
    imp = _robot("wl16_like")
    assert imp.refused == () and len(imp.mechanisms) == 1
    im = imp.mechanisms[0]
    m = im.mechanism
    names = [v.name for v in m.variables]
    assert names == [f"{c}_foot_part" for c in ("x", "y", "z", "psi", "theta", "phi")]
    assert sorted(im.actuated) == [f"motor_{k}" for k in range(1, 7)]
    assert len(m.legs) == 6 and all([j.kind for j in leg.joints] == ["U", "P", "S"] for leg in m.legs)
    assert all(leg.joints[1].role == "active" and leg.joints[2].frame == "platform" for leg in m.legs)
    an = gasing.analyze(m)
    assert not an.architecture_singular and an.generic_rank_loss == 0
    kinds = {f.kind for f in an.factors}
    assert "essential" in kinds and "parametrisation" in kinds  # cos(theta): the Euler angles' gimbal lock
    (essential,) = [f.expr for f in an.factors if f.kind == "essential"]
    f = sp.lambdify([gasing.symbol(n) for n in names], essential, "numpy")
    base = [np.array([float(c) for c in leg.base_anchor]) for leg in m.legs]
    plat = [np.array([float(c) for c in leg.platform_anchor]) for leg in m.legs]
    rng = np.random.default_rng(16)
    ratios = []
    for _ in range(12):
        x, y, z = rng.uniform(-0.1, 0.1), rng.uniform(-0.25, -0.05), rng.uniform(-1.2, -0.9)
        psi, theta, phi = rng.uniform(-0.4, 0.4, 3)
        r, t = _rpy_zyx(psi, theta, phi), np.array([x, y, z])
        lines = []
        for b, p in zip(base, plat):
            w = t + r @ p
            lines.append(np.concatenate([w - b, np.cross(b, w)]))
        ratios.append(f(x, y, z, psi, theta, phi) / np.linalg.det(np.array(lines)))
    assert np.allclose(ratios, ratios[0], rtol=1e-8) and abs(ratios[0]) > 0
    spec = parse_spec(to_toml(m, imp.report()), "wl16.toml")
    assert sp.expand(an.condition - gasing.analyze(spec.mechanism).condition) == 0


def test_pose_coordinates_recover_a_known_pose():
    """PoseCoordinate: the platform link's frame in the base link's, read back as x, y, z and
    Rz(psi) Ry(theta) Rx(phi) (the matrix written out independently above). The tree: a fixed
    joint places the base link; the platform is reached by three sliders and three revolutes
    about z, y, x (in that order: exactly the free pose's parametrisation)."""
    from gasing.importers.urdf import PoseCoordinate

    eye = tuple(float(v) for v in np.eye(3).ravel())
    zero = (0.0, 0.0, 0.0)
    lift = (0.5, -1.0, 2.0)
    base_path = (("mount", eye, lift, zero, "const"),)
    plat_path = base_path + tuple((f"t{k}", eye, zero, tuple(float(i == k) for i in range(3)), "P") for k in range(3)) + (
        ("rz", eye, zero, (0.0, 0.0, 1.0), "R"), ("ry", eye, zero, (0.0, 1.0, 0.0), "R"),
        ("rx", eye, zero, (1.0, 0.0, 0.0), "R"))
    rng = np.random.default_rng(5)
    for _ in range(20):
        x, y, z = rng.uniform(-1, 1, 3)
        psi, phi = rng.uniform(-3, 3, 2)
        theta = rng.uniform(-1.5, 1.5)
        joints = {"t0": x, "t1": y, "t2": z, "rz": psi, "ry": theta, "rx": phi}
        got = {c: PoseCoordinate(base_path, plat_path, c).value(joints) for c in ("x", "y", "z", "psi", "theta", "phi")}
        assert np.allclose([got["x"], got["y"], got["z"]], [x, y, z], atol=1e-12)
        assert np.allclose(_rpy_zyx(got["psi"], got["theta"], got["phi"]), _rpy_zyx(psi, theta, phi), atol=1e-12)
        assert abs(got["theta"] - theta) < 1e-12  # theta in (-pi/2, pi/2): the angles themselves


@pytest.mark.slow
def test_sps_free_pose_refusals(tmp_path):
    """An S-P-S leg whose slider is not driven, or not along the line of its two centres, is
    refused in one line naming the leg (wl16_like, its yaml or one weld offset changed)."""
    folder = ROBOTS / "wl16_like"
    yaml = __import__("yaml").safe_load((folder / "robot.yaml").read_text())
    yaml["name_mot"] = [m for m in yaml["name_mot"] if m != "motor_6"]
    imp = read_urdf(folder / "robot.urdf", yaml)
    assert not imp.mechanisms and len(imp.refused) == 1
    reason = imp.refused[0][1]
    assert "\n" not in reason and "motor_6" in reason and "not actuated" in reason and "not supported" in reason
    text = (folder / "robot.urdf").read_text()
    old = '<origin xyz="0 -5.5511151231257827021e-17 -0.098999000000000059174" rpy="3.141592653589793116 -0 0" />'
    assert text.count(old) == 1  # the weld of closedloop1 (leg motor_4) on the foot side
    (tmp_path / "robot.urdf").write_text(text.replace(old, old.replace('xyz="0 ', 'xyz="0.01 ')))
    imp = read_urdf(tmp_path / "robot.urdf", folder / "robot.yaml", name="wl16_like")
    assert not imp.mechanisms and len(imp.refused) == 1
    reason = imp.refused[0][1]
    assert "\n" not in reason and "motor_4" in reason and "not along the line of the two sphere centres" in reason
