"""Every leg treated alike (issue #8, problem 1): leg order, the generating leg, and the
octahedral Gough–Stewart platform against an independent numpy determinant of its lines."""

from dataclasses import replace

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import gasing
from gasing import models
from gasing.mechanism import LEG, Distance, Joint, Leg, Mechanism, Prismatic, Revolute, Rotate, Translate, symbol


def factor_set(an):
    """Factors up to constants and leg names: a multiset of (kind, expr, multiplicity)."""
    return sorted((f.kind, sp.srepr(f.expr), f.multiplicity) for f in an.factors if f.kind != "constant")


def ratio_constant(f, g, points, rtol=1e-8):
    r = np.array([f(*p) / g(*p) for p in points if abs(g(*p)) > 1e-9])
    return len(r) >= 5 and np.ptp(r) <= rtol * np.abs(r).mean()


# -- permuting the legs --------------------------------------------------------------------
PERMUTABLE = {  # name -> (mechanism, numeric, random configuration)
    "rrprr_3sps": (models.rrprr_3sps, True, lambda rng: rng.uniform(-1, 1, 5) + [0, 0, 1.5, 0, 0]),
    "three_rps": (models.three_rps, True, lambda rng: rng.uniform(-1, 1, 5) + [0, 1.8, 0, 0, 0]),
}


@pytest.fixture(scope="module")
def reference():
    return {name: gasing.analyze(m(), numeric=num) for name, (m, num, _) in PERMUTABLE.items()}


@given(st.sampled_from(sorted(PERMUTABLE)), st.randoms(use_true_random=False))
@settings(max_examples=6, deadline=None)
@pytest.mark.slow
def test_permuting_the_legs_keeps_factors_and_zero_set(reference, name, rnd):
    make, numeric, sample = PERMUTABLE[name]
    base = make()
    legs = list(base.legs)
    rnd.shuffle(legs)
    other = gasing.analyze(replace(base, legs=tuple(legs)), numeric=numeric)
    ref = reference[name]
    assert factor_set(other) == factor_set(ref)
    assert sorted(f.meaning for f in other.leg_factors) == sorted(f.meaning for f in ref.leg_factors)
    rng = np.random.default_rng(1)
    pts = [sample(rng) for _ in range(12)]
    assert ratio_constant(other.lambdify(), ref.lambdify(), pts)


def test_every_leg_has_its_leg_factors(reference):
    """The 5-dof: d3 for the RRPRR leg, and each UPS leg its own U-coplanarity factor."""
    an = reference["rrprr_3sps"]
    legs = sorted(f.meaning.split()[1] for f in an.leg_factors)
    assert legs == ["1", "2", "3", "4"]


# -- another generating leg ------------------------------------------------------------------
def four_bar_from_the_rocker():
    """The four-bar of docs/design.md §4 with the rocker D-C as the pose chain and the crank A-B anchored.

    Chain: R(φ1) at D, link c, R(φ2) at C, then a half turn: the platform frame sits at C with
    its x axis along C -> B, so that B = (b, 0, 0) in it. ¹S1 at A is still the driven joint.
    """
    f1, f2 = symbol("phi1"), symbol("phi2")
    a, b, c, d = (symbol(n) for n in "abcd")
    z = (0, 0, 1)
    chain = (
        Translate((d, 0, 0)),
        Revolute(f1, z, name="2S1"),
        Translate((c, 0, 0)),
        Revolute(f2, z, name="2S2"),
        Rotate(z, sp.pi),
    )
    crank = Leg(
        "1",
        (
            Joint("R", "1S1", role="active", point=(0, 0, 0), axis=z),
            Joint("R", "1S2", point=(b, 0, 0), axis=z, frame="platform"),
            Joint("P", "1Sd", role="dummy", axis=(1, 0, 0)),
        ),
    )
    return Mechanism(
        name="four_bar_rocker_chain",
        chain=chain,
        chain_dummies=(Joint("P", "2Sd", role="dummy", axis=(1, 0, 0)),),
        chain_leg="2",
        legs=(crank,),
        parameters={a: 2, b: 2, c: 2, d: 3},
        subspace="planar",
        closures=(Distance("|B - A| = a", (0, 0, 0), (b, 0, 0), a),),
    )


def _crank_config(t1, branch):
    """θ1, θ2 of the paper's four-bar (a = b = c = 2, d = 3) and the points B, C, by plane geometry."""
    D = np.array([3.0, 0.0])  # A is the origin
    B = 2 * np.array([np.cos(t1), np.sin(t1)])
    # C on both circles |C - B| = 2, |C - D| = 2
    m = (B + D) / 2
    h2 = 4 - np.sum((D - B) ** 2) / 4
    if h2 < 0:
        return None
    n = np.array([-(D - B)[1], (D - B)[0]]) / np.linalg.norm(D - B)
    C = m + branch * np.sqrt(h2) * n
    t2 = np.arctan2(*(C - B)[::-1]) - t1
    f1 = np.arctan2(*(C - D)[::-1])
    f2 = np.arctan2(*(B - C)[::-1]) - np.pi - f1
    return (t1, t2), (f1, f2)


def test_another_generating_leg_gives_the_same_singular_set():
    paper = gasing.analyze(models.four_bar(), numeric=True)
    rocker = gasing.analyze(four_bar_from_the_rocker(), numeric=True)
    f, g = paper.lambdify(), rocker.lambdify()
    # the dead positions of the crank: D, C, B collinear, |B - D| = b + c = 4, cos θ1 = -1/4
    t_dead = np.arccos(-0.25)
    scale_f = max(abs(f(*q)) for q in np.random.default_rng(0).uniform(-3, 3, (20, 2)))
    scale_g = max(abs(g(*q)) for q in np.random.default_rng(0).uniform(-3, 3, (20, 2)))
    for t1 in (t_dead, -t_dead):
        for branch in (1, -1):
            q = _crank_config(t1, branch)
            assert q is not None
            assert abs(f(*q[0])) < 1e-9 * scale_f
            assert abs(g(*q[1])) < 1e-9 * scale_g
    # elsewhere on the closure both are non-zero, with the same sign pattern of zeros
    for t1 in np.linspace(-1.7, 1.7, 9):
        for branch in (1, -1):
            q = _crank_config(t1, branch)
            if q is None:
                continue
            assert np.max(np.abs(rocker.lambdify("closure")(*q[1]))) < 1e-9
            assert abs(f(*q[0])) > 1e-3 * scale_f
            assert abs(g(*q[1])) > 1e-3 * scale_g


# -- the octahedral Gough–Stewart platform ---------------------------------------------------
R_BASE, R_PLATFORM = 2, 1


def _layout():
    base, top = [], []
    for k in range(3):
        a = sp.pi / 2 + 2 * sp.pi * k / 3
        for da in (sp.pi / 3, -sp.pi / 3):
            base.append((R_BASE * sp.cos(a), R_BASE * sp.sin(a), 0))
            top.append((R_PLATFORM * sp.cos(a + da), R_PLATFORM * sp.sin(a + da), 0))
    return base, top


def octahedral_gough_stewart(order=range(6)):
    """3-3 octahedral Gough–Stewart platform: six U-P-S legs, P driven; the pose as a chain
    of six passive elements P(x) P(y) P(z) Rz(ψ) Ry(θ) Rx(φ) (issue #8's description)."""
    x, y, z, psi, th, ph = (symbol(n) for n in ("x", "y", "z", "psi", "theta", "phi"))
    chain = (
        Prismatic(x, (1, 0, 0), name="Px"),
        Prismatic(y, (0, 1, 0), name="Py"),
        Prismatic(z, (0, 0, 1), name="Pz"),
        Revolute(psi, (0, 0, 1), name="Rz"),
        Revolute(th, (0, 1, 0), name="Ry"),
        Revolute(ph, (1, 0, 0), name="Rx"),
    )
    base, top = _layout()
    legs = []
    for i in order:
        name = str(i + 2)
        legs.append(
            Leg(name, (
                Joint("U", f"{name}U", point=base[i], axes=((1, 0, 0), (0, 1, 0))),
                Joint("P", f"{name}P", role="active", axis=LEG),
                Joint("S", f"{name}S", point=top[i], frame="platform"),
            ))
        )
    return Mechanism(name="gough_stewart_3_3", chain=chain, legs=tuple(legs))


def _rot(axis, t):
    c, s = np.cos(t), np.sin(t)
    return {
        "x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]),
        "y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
        "z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]]),
    }[axis]


def numpy_line_det(x, y, z, psi, th, ph):
    """det of the six leg lines (u; b × u), u = p - b, p = t + Rz Ry Rx p_local: numpy only."""
    base, top = _layout()
    R = _rot("z", psi) @ _rot("y", th) @ _rot("x", ph)
    t = np.array([x, y, z])
    rows = []
    for b, p in zip(base, top):
        b = np.array([float(v) for v in b])
        p = t + R @ np.array([float(v) for v in p])
        u = p - b
        rows.append(np.concatenate([u, np.cross(b, u)]))
    return np.linalg.det(np.array(rows))


def numpy_gap(q):
    base, top = _layout()
    R = _rot("z", q[3]) @ _rot("y", q[4]) @ _rot("x", q[5])
    rows = []
    for b, p in zip(base, top):
        b = np.array([float(v) for v in b])
        p = np.array(q[:3]) + R @ np.array([float(v) for v in p])
        u = (p - b) / np.linalg.norm(p - b)
        rows.append(np.concatenate([u, np.cross(b, u)]))
    s = np.linalg.svd(np.array(rows), compute_uv=False)
    return s[-1] / s[0]


ISSUE_CONFIG = (-0.118958, 0.502205, 0.655143, 0.038127, -0.610369, -0.397911)


@pytest.fixture(scope="module")
def gough_stewart():
    return gasing.analyze(octahedral_gough_stewart())


def test_gough_stewart_reduced_condition_is_the_line_determinant(gough_stewart):
    """The reduced condition over its leg and parametrisation factors (where a U joint's axes
    turn coplanar with its leg, and the pose chain's gimbal lock: the lines' determinant sees
    neither) is the six lines' determinant."""
    an = gough_stewart
    legs = sp.Mul(*[f.expr**f.multiplicity for f in an.factors if f.kind in ("leg", "parametrisation")])
    legs = legs.xreplace(an.parameters)
    legs_at = sp.lambdify(an.variables, legs, "numpy")
    reduced_at = an.lambdify("reduced")

    def f(*q):
        return reduced_at(*q) / legs_at(*q)

    rng = np.random.default_rng(4)
    pts = [np.r_[rng.uniform(-0.5, 0.5, 2), rng.uniform(0.4, 1.5), rng.uniform(-1, 1, 3)] for _ in range(15)]
    pts.append(np.array(ISSUE_CONFIG))
    pts = [p for p in pts if abs(legs_at(*p)) > 1e-6]  # the issue's configuration is on a leg factor
    assert ratio_constant(f, numpy_line_det, pts, rtol=1e-7)


def test_gough_stewart_condition_at_the_issue_configuration(gough_stewart):
    """Regular there (relative smallest singular value ≈ 0.028): the condition is not ~0."""
    assert numpy_gap(ISSUE_CONFIG) > 0.02
    f = gough_stewart.lambdify()
    rng = np.random.default_rng(2)
    near = [np.array(ISSUE_CONFIG) + rng.uniform(-0.2, 0.2, 6) for _ in range(20)]
    scale = max(abs(f(*q)) for q in near)
    assert abs(f(*ISSUE_CONFIG)) > 1e-2 * scale
    # the essential condition alone is the line determinant up to a constant
    assert ratio_constant(f, numpy_line_det, near, rtol=1e-7)


def test_gough_stewart_leg_factors_and_order(gough_stewart):
    kinds = [f.kind for f in gough_stewart.factors]
    assert kinds.count("leg") == 6  # every U-P-S leg: its U axes coplanar with the leg
    assert [f.expr for f in gough_stewart.factors if f.kind == "parametrisation"] == [sp.cos(symbol("theta"))]
    reverse = gasing.analyze(octahedral_gough_stewart(order=range(5, -1, -1)))
    assert factor_set(reverse) == factor_set(gough_stewart)
    f, g = reverse.lambdify(), gough_stewart.lambdify()
    assert np.isclose(abs(f(*ISSUE_CONFIG) / g(*ISSUE_CONFIG)), 1.0, rtol=1e-9)


def test_gough_stewart_rotation_about_z_is_z_cubed_cos_psi(gough_stewart):
    """θ = φ = 0: the literature's z³ cos ψ (up to a constant)."""
    th, ph, z, psi = (symbol(n) for n in ("theta", "phi", "z", "psi"))
    e = sp.factor(gough_stewart.condition.subs({th: 0, ph: 0}))
    ratio = sp.simplify(e / (z**3 * sp.cos(psi)))
    assert ratio.is_number and ratio != 0
