"""Motion spaces, free poses and constant angles (issue #8, points 3, 5, 6), each checked
against an independent numpy computation (cross products and determinants, no gasing)."""

import numpy as np
import pytest
import sympy as sp

import gasing
from gasing import models
from gasing.mechanism import LEG, Distance, Joint, Leg, Mechanism, Revolute, Rotate, Translate, Variable, symbol
from gasing.mechanism.spec import parse_spec
from gasing.singularity import verify

Z = (0, 0, 1)


def ratio_constant(f, g, points, rtol=1e-8):
    r = np.array([f(*p) / g(*p) for p in points if abs(g(*p)) > 1e-9])
    return len(r) >= 5 and np.ptp(r) <= rtol * np.abs(r).mean()


# -- planar 3-RPR, sliders along their legs in anchored legs, a free planar pose -------------
A = [(0, 0), (4, 0), (1, 3)]
C = [(0, 0), (1, 0), (0, 1)]

RPR_SPEC = """
name = "planar_3rpr"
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
""" + "".join(
    f"""
[[legs]]
name = "{i + 1}"
joints = [
  {{ kind = "R", name = "{i + 1}R1", point = [{a[0]}, {a[1]}, 0], axis = [0, 0, 1] }},
  {{ kind = "P", name = "{i + 1}P", role = "active", axis = "LEG" }},
  {{ kind = "R", name = "{i + 1}R2", point = [{c[0]}, {c[1]}, 0], axis = [0, 0, 1], frame = "platform" }},
]
"""
    for i, (a, c) in enumerate(zip(A, C))
)


def rpr_duals_det(x, y, phi):
    """Each leg's dual: the cross product of its two passive planar twists (ω_z; v_x, v_y)."""
    R = np.array([[np.cos(phi), -np.sin(phi)], [np.sin(phi), np.cos(phi)]])
    rows = []
    for a, c in zip(A, C):
        a = np.array(a, float)
        c = np.array([x, y]) + R @ np.array(c, float)
        twist = lambda p: np.array([1.0, p[1], -p[0]])  # noqa: E731 - revolute about z at p
        rows.append(np.cross(twist(a), twist(c)))
    return np.linalg.det(np.array(rows))


def test_planar_3rpr_with_sliders_along_the_legs():
    an = gasing.analyze(parse_spec(RPR_SPEC, "planar_3rpr.toml").mechanism)
    assert an.dimension == 3 and not an.leg_factors
    pts = np.random.default_rng(3).uniform(-2, 2, (15, 3))
    assert ratio_constant(an.lambdify("reduced"), rpr_duals_det, pts)


# -- a spherical 3-RRR (Agile Eye geometry: every link angle 90°) ----------------------------
t1, t2, t3, p2, p3 = (symbol(n) for n in ("theta1", "theta2", "theta3", "phi2", "phi3"))
HOME = {2: ((0, 1, 0), (0, 0, 1), (1, 0, 0)), 3: ((0, 0, 1), (1, 0, 0), (0, 1, 0))}  # u, v0, w per leg


def _rot_sym(axis, t):
    c, s = sp.cos(t), sp.sin(t)
    n = sp.Matrix(axis)
    K = sp.Matrix([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return sp.eye(3) + s * K + (1 - c) * K * K


def agile_eye(center=(0, 0, 0)):
    """Leg 1 is the pose chain R(θ1) about x, R(θ2) about y, R(θ3) about z, all through the
    centre; legs 2, 3: motor axis u_j, elbow axis v_j = Rot(u_j, φ_j) v0_j, platform axis w_j,
    with the closures v_j · (R w_j) = 0 (90° distal links)."""
    c = sp.Matrix(center)
    R = _rot_sym((1, 0, 0), t1) * _rot_sym((0, 1, 0), t2) * _rot_sym((0, 0, 1), t3)
    chain = (
        Translate(tuple(c)),
        Revolute(t1, (1, 0, 0), role="active", name="1R1"),
        Revolute(t2, (0, 1, 0), name="1R2"),
        Revolute(t3, (0, 0, 1), name="1R3"),
    )
    legs, closures = [], []
    for j, phi in ((2, p2), (3, p3)):
        u, v0, w = HOME[j]
        v = _rot_sym(u, phi) * sp.Matrix(v0)
        legs.append(
            Leg(str(j), (
                Joint("R", f"{j}R1", role="active", point=tuple(c), axis=u),
                Joint("R", f"{j}R2", point=tuple(c), axis=tuple(v)),
                Joint("R", f"{j}R3", point=(0, 0, 0), axis=w, frame="platform"),
            ))
        )
        closures.append((f"leg {j}: distal link at 90°", sp.expand((v.T * R * sp.Matrix(w))[0])))
    return Mechanism(
        name="agile_eye", chain=chain, legs=tuple(legs), subspace="spherical", center=tuple(center),
        closures=tuple(closures), extra_variables=(Variable(p2, "angle"), Variable(p3, "angle")),
    )


def _rot(axis, t):
    axis = np.asarray(axis, float)
    K = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


def agile_eye_numpy(q1, q2, q3):
    """(φ2, φ3) on the closures and det[n1, n2, n3], n_j = (elbow axis) × (platform axis)."""
    R = _rot((1, 0, 0), q1) @ _rot((0, 1, 0), q2) @ _rot((0, 0, 1), q3)
    normals = [np.cross(_rot((1, 0, 0), q1) @ [0, 1, 0], R @ [0, 0, 1])]
    phis = []
    for j in (2, 3):
        u, v0, w = (np.array(a, float) for a in HOME[j])
        Rw = R @ w
        phi = np.arctan2(-(v0 @ Rw), np.cross(u, v0) @ Rw)
        v = _rot(u, phi) @ v0
        assert abs(v @ Rw) < 1e-12
        phis.append(phi)
        normals.append(np.cross(v, Rw))
    return phis, np.linalg.det(np.array(normals))


@pytest.mark.parametrize("center", [(0, 0, 0), (1, -2, 3)])
def test_spherical_3rrr_against_numpy(center):
    an = gasing.analyze(agile_eye(center))
    assert an.dimension == 3 and an.redundancy == "none"
    f, closure = an.lambdify("reduced"), an.lambdify("closure")
    vals, dets = [], []
    for q in np.random.default_rng(7).uniform(-1.2, 1.2, (12, 3)):
        (f2, f3), det = agile_eye_numpy(*q)
        cfg = (q[0], q[1], q[2], f2, f3)
        assert np.max(np.abs(closure(*cfg))) < 1e-10
        vals.append(f(*cfg))
        dets.append(det)
    r = np.array(vals) / np.array(dets)
    assert np.ptp(r) <= 1e-8 * np.abs(r).mean()


def test_spherical_revolute_missing_the_centre_is_refused():
    m = agile_eye()
    leg = m.legs[0]
    bad = Joint("R", "2R2", point=(0, 0, 1), axis=(1, 0, 0))
    legs = (Leg("2", (leg.joints[0], bad, leg.joints[2])),) + m.legs[1:]
    from dataclasses import replace

    with pytest.raises(gasing.MechanismError, match=r"leg '2' joint '2R2'.*centre") as err:
        gasing.analyze(replace(m, legs=legs))
    assert "_P" not in str(err.value)


def test_counts_in_errors_follow_the_subspace():
    """A spherical leg contributes one dual per driven joint: too few actuators is counted in 3-D."""
    from dataclasses import replace

    m = agile_eye()
    legs = tuple(Leg(l.name, (replace(l.joints[0], role="passive"),) + l.joints[1:]) for l in m.legs)
    with pytest.raises(gasing.MechanismError, match=r"give 1 duals, but Eq. \(15\) needs 3 .*spherical.*needs 3 active"):
        gasing.analyze(replace(m, legs=legs))


# -- a free 6-dof pose: the Gough–Stewart platform with Euler angles --------------------------
def free_gough_stewart():
    from test_engine_legs import _layout

    x, y, z, psi, th, ph = (symbol(n) for n in ("x", "y", "z", "psi", "theta", "phi"))
    chain = (
        Translate(axis=(1, 0, 0), variable=x), Translate(axis=(0, 1, 0), variable=y),
        Translate(axis=(0, 0, 1), variable=z), Rotate((0, 0, 1), variable=psi),
        Rotate((0, 1, 0), variable=th), Rotate((1, 0, 0), variable=ph),
    )
    base, top = _layout()
    legs = tuple(
        Leg(str(i + 1), (
            Joint("U", f"{i + 1}U", point=base[i], axes=((1, 0, 0), (0, 1, 0))),
            Joint("P", f"{i + 1}P", role="active", axis=LEG),
            Joint("S", f"{i + 1}S", point=top[i], frame="platform"),
        ))
        for i in range(6)
    )
    return Mechanism(name="gough_stewart_free", chain=chain, legs=legs)


def test_free_pose_gimbal_lock_is_a_parametrisation_factor():
    from test_engine_legs import numpy_line_det

    an = gasing.analyze(free_gough_stewart())
    par = [f for f in an.factors if f.kind == "parametrisation"]
    assert [f.expr for f in par] == [sp.cos(symbol("theta"))]
    assert all("leg" not in f.meaning.split()[:2] for f in par)
    assert len(an.leg_factors) == 6  # every leg its own, and no leg for the pose
    assert [leg.name for leg in an.derivation.legs] == ["1", "2", "3", "4", "5", "6"]
    rng = np.random.default_rng(5)
    pts = [np.r_[rng.uniform(-0.5, 0.5, 2), rng.uniform(0.4, 1.5), rng.uniform(-1, 1, 3)] for _ in range(12)]
    # the reduced condition holds the legs' factors (where a U's axes turn coplanar with its
    # leg), which the lines' determinant does not see, and not the gimbal lock
    legs_at = sp.lambdify(an.variables, sp.Mul(*[f.expr**f.multiplicity for f in an.leg_factors]), "numpy")
    reduced_at = an.lambdify("reduced")
    pts = [p for p in pts if abs(legs_at(*p)) > 1e-6]
    assert ratio_constant(lambda *q: reduced_at(*q) / legs_at(*q), numpy_line_det, pts, rtol=1e-7)


def test_free_pose_in_a_spec_file():
    spec = parse_spec(RPR_SPEC, "planar_3rpr.toml")
    chain = spec.mechanism.chain
    assert [type(el).__name__ for el in chain] == ["Translate", "Translate", "Rotate"]
    assert [v.name for v in spec.mechanism.variables] == ["x", "y", "phi"]
    assert not spec.mechanism.has_generating_leg


# -- constant angles ----------------------------------------------------------------------------
def rotated_four_bar(angle):
    """The four-bar with its whole base turned by a constant angle about z."""
    base = models.four_bar()
    c, s = sp.cos(angle), sp.sin(angle)
    d = symbol("d")
    D2 = (c * d, s * d, 0)
    j = base.legs[0].joints
    leg2 = Leg("2", (Joint("R", "2S1", point=D2, axis=Z), j[1], j[2]))
    return Mechanism(
        name="four_bar_turned", chain=(Rotate(Z, angle),) + base.chain, chain_dummies=base.chain_dummies,
        legs=(leg2,), parameters=base.parameters, subspace="planar",
        closures=(Distance("|C - D| = c", D2, j[1].point, symbol("c")),),
    )


def test_constant_angle_is_exact():
    angle = sp.Rational(3, 5)
    an = gasing.analyze(rotated_four_bar(angle), numeric=True)
    ref = gasing.analyze(models.four_bar(), numeric=True)
    assert an.derivation.ring.constants == (angle,)
    # the screws carry cos(3/5), sin(3/5) as they are; the condition, invariant, loses them
    duals = an.duals("2")
    assert any(sp.sympify(x).has(sp.cos(angle)) for d in duals.values() for x in d)
    pts = np.random.default_rng(0).uniform(-3, 3, (12, 2))
    assert ratio_constant(an.lambdify(), ref.lambdify(), pts)
    # Eq. (15) = scalar × reduced exactly, with cos(3/5), sin(3/5) any point of the circle
    for pt in verify.rational_points(an, 6):
        s, r = verify.scalar_at(an, pt), verify.reduced_at(an, pt)
        assert sp.expand(verify.literal_condition(an, pt, "cofactor") - s * r) == 0


def test_a_turned_base_changes_no_numeric_answer():
    # turning the whole base by a constant angle moves nothing relative to the linkage: the
    # assembly modes, the verdicts, the wrench-rank gap and the singular configurations are
    # the four-bar's (these numeric paths used to fail on the ring's constant generators)
    an = gasing.analyze(rotated_four_bar(sp.Rational(3, 5)), numeric=True)
    ref = gasing.analyze(models.four_bar(), numeric=True)
    for theta1 in (0.5, -1.2, 1.0):  # (at 2.0 the four-bar does not assemble)
        modes, ref_modes = an.assemble({"theta1": theta1}), ref.assemble({"theta1": theta1})
        assert len(modes) == len(ref_modes) == 2
        for m, r in zip(sorted(modes, key=lambda c: c["theta2"]), sorted(ref_modes, key=lambda c: c["theta2"])):
            assert np.isclose(m["theta2"], r["theta2"])
            e, f = an.evaluate(m), ref.evaluate(r)
            assert e["singular"] == f["singular"] and np.isclose(e["normalized"], f["normalized"])
            assert an.is_singular(m) == ref.is_singular(r)
            assert set(an.screws_at(m)) == set(ref.screws_at(r))
    roots, ref_roots = an.solve("theta1"), ref.solve("theta1")
    assert len(roots) == len(ref_roots) >= 2
    for c, r in zip(roots, ref_roots):
        assert np.isclose(c["theta1"], r["theta1"]) and np.isclose(c["theta2"], r["theta2"])
        assert an.is_singular(c)


def test_constant_angle_in_a_spec_file():
    text = """
name = "turned_slider"
subspace = "planar"
[[chain]]
kind = "rotate"
axis = [0, 0, 1]
angle = "3/5"
[[chain]]
kind = "R"
name = "1R"
variable = "theta"
role = "active"
[[chain]]
kind = "translate"
vector = [1, 0, 0]
[[chain]]
kind = "P"
name = "1P"
variable = "d"
axis = [1, 0, 0]
[[legs]]
name = "2"
joints = [
  { kind = "P", name = "2P", axis = [1, 0, 0] },
  { kind = "R", name = "2R", point = [0, 0, 0], axis = [0, 0, 1], frame = "platform" },
  { kind = "P", name = "2Sd", role = "dummy", axis = [0, 1, 0] },
]
"""
    an = gasing.analyze(parse_spec(text, "turned.toml").mechanism)
    assert an.derivation.ring.constants == (sp.Rational(3, 5),)
    assert an.condition.has(sp.cos(sp.Rational(3, 5)))


# -- redundancy ---------------------------------------------------------------------------------
def test_four_bar_described_as_spatial_has_the_planar_condition():
    from dataclasses import replace

    spatial = gasing.analyze(replace(models.four_bar(), subspace="spatial"))
    planar = gasing.analyze(models.four_bar())
    assert spatial.redundancy == "constraint" and planar.redundancy == "none"
    assert sp.simplify(spatial.condition / planar.condition).is_number
    assert spatial.conditions == [spatial.condition]
    assert planar.conditions == [planar.condition]


A4 = [(0, 0), (4, 0), (4, 3), (0, 3)]
C4 = [(0, 0), (1, 0), (1, 1), (0, 1)]


def planar_4rpr(redundant=True):
    x, y, ph = symbol("x"), symbol("y"), symbol("phi")
    legs = tuple(
        Leg(str(i + 1), (
            Joint("R", f"{i + 1}R1", point=(a[0], a[1], 0), axis=Z),
            Joint("P", f"{i + 1}P", role="active", axis=LEG),
            Joint("R", f"{i + 1}R2", point=(c[0], c[1], 0), axis=Z, frame="platform"),
        ))
        for i, (a, c) in enumerate(zip(A4, C4))
    )
    chain = (Translate(axis=(1, 0, 0), variable=x), Translate(axis=(0, 1, 0), variable=y), Rotate(Z, variable=ph))
    return Mechanism(name="planar_4rpr", chain=chain, legs=legs, subspace="planar", redundant_actuation=redundant)


def rpr4_duals(x, y, phi):
    R = np.array([[np.cos(phi), -np.sin(phi)], [np.sin(phi), np.cos(phi)]])
    twist = lambda p: np.array([1.0, p[1], -p[0]])  # noqa: E731
    return np.array([np.cross(twist(np.array(a, float)), twist(np.array([x, y]) + R @ np.array(c, float)))
                     for a, c in zip(A4, C4)])


def test_redundant_actuation_gives_the_minors_that_vanish_together():
    an = gasing.analyze(planar_4rpr())
    assert an.redundancy == "actuation"
    with pytest.raises(gasing.errors.NoSingleConditionError, match="conditions"):
        an.condition  # noqa: B018
    assert len(an.conditions) == 4
    f = an.lambdify("conditions")
    pts = np.random.default_rng(2).uniform(-2, 2, (10, 3))
    vals = np.array([f(*p) for p in pts])  # (10, 4)
    minors = np.array([[np.linalg.det(np.delete(rpr4_duals(*p), k, axis=0)) for k in range(4)] for p in pts])
    for col in vals.T:  # each condition is one of the numpy minors up to a constant
        assert any(np.ptp(col / m) <= 1e-8 * np.abs(col / m).mean() for m in minors.T)


def test_extra_drives_without_the_declaration_are_an_error():
    with pytest.raises(gasing.MechanismError, match="needs 3 active joints .*redundant_actuation"):
        gasing.analyze(planar_4rpr(redundant=False))


def test_generated_code_has_conditions_for_redundant_actuation():
    from gasing.export import codegen

    an = gasing.analyze(planar_4rpr())
    namespace = {}
    exec(compile(codegen.python_source(an), "planar_4rpr.py", "exec"), namespace)  # noqa: S102 - our own output
    assert "condition" not in namespace and "conditions" in namespace
    q = np.random.default_rng(8).uniform(-2, 2, (3, 5))
    out = namespace["conditions"](*q)
    assert out.shape == (4, 5)
    assert np.allclose(out, an.lambdify("conditions")(*q), rtol=1e-10, atol=1e-12)
    assert "planar_4rpr_conditions(" in codegen.c_source(an)


def test_counts_stay_positive_when_dummies_outnumber_the_space():
    """The 4-RPR described as spatial: 12 dummies in a 6-D space; the message counts the dof."""
    from dataclasses import replace

    with pytest.raises(gasing.MechanismError, match=r"leave 3 degrees of freedom, so the mechanism needs 3 active") as err:
        gasing.analyze(replace(planar_4rpr(redundant=False), subspace="spatial"))
    assert "-" not in str(err.value).split("needs")[-1]
