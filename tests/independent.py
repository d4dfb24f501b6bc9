"""An independent numeric model of the reference mechanisms: plain numpy, no GA, no gasing.

Joint screws are built from docs/design.md §4's geometry with rotation matrices; the singularity
test is the rank of the wrench matrix — for each leg, an orthonormal basis of the
wrenches reciprocal to its passive joints (SVD), stacked — by SVD.
"""

from __future__ import annotations

import numpy as np


def rot(axis, t):
    c, s = np.cos(t), np.sin(t)
    if axis == "x":
        return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])
    if axis == "y":
        return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def revolute(u, p):
    u, p = np.asarray(u, float), np.asarray(p, float)
    return np.concatenate([u, np.cross(p, u)])


def prismatic(u):
    return np.concatenate([np.zeros(3), np.asarray(u, float)])


def polar(s):
    return np.concatenate([s[3:], s[:3]])


def reciprocal_basis(twists):
    """Wrenches (f; τ_O) reciprocal to the given twists (ω; v): (polar of) their Euclidean complement."""
    m = np.atleast_2d(np.asarray(twists, float))
    if not m.size:  # no twists (a leg whose joints are all driven): every wrench
        return np.eye(6)
    _, s, vt = np.linalg.svd(m)
    rank = int(np.sum(s > 1e-12 * s[0]))
    return np.array([polar(v) for v in vt[rank:]])


def wrench_gap(passive_per_leg):
    """σ_min/σ_max of the stacked reciprocal wrenches (0 at a singularity)."""
    w = np.vstack([reciprocal_basis(p) for p in passive_per_leg])
    s = np.linalg.svd(w, compute_uv=False)
    return s[-1] / s[0]


def scale_free_gap(joints_per_leg, passive_per_leg):
    """:func:`wrench_gap` in unit-free coordinates: the moments divided by L, the largest
    |v_O|/|ω| of the rotational joint screws (1 if none), every screw then a unit row. The
    same in metres and in millimetres (gasing's ``evaluate()["normalized"]``)."""
    rows = np.vstack([np.atleast_2d(j) for j in joints_per_leg])
    w, v = np.linalg.norm(rows[:, :3], axis=1), np.linalg.norm(rows[:, 3:], axis=1)
    rot_rows = w > 1e-12 * np.maximum(v, 1e-300)
    length = max((v[rot_rows] / w[rot_rows]).max(initial=0.0), 0.0)
    scale = np.array([1, 1, 1] + [1 / length if length > 1e-12 else 1.0] * 3)

    def unit(m):
        m = np.atleast_2d(np.asarray(m, float)) * scale
        return m / np.linalg.norm(m, axis=1, keepdims=True)

    return wrench_gap([unit(p) for p in passive_per_leg])


# -- four-bar (docs/design.md §4) ---------------------------------------------------------------


def four_bar_points(t1, t2, a=2.0, b=2.0, d=3.0):
    A = np.zeros(3)
    B = np.array([a * np.cos(t1), a * np.sin(t1), 0.0])
    C = B + b * np.array([np.cos(t1 + t2), np.sin(t1 + t2), 0.0])
    D = np.array([d, 0.0, 0.0])
    return A, B, C, D


def four_bar_theta2(t1, a=2.0, b=2.0, c=2.0, d=3.0):
    """The two closure solutions θ2 for a crank angle θ1 (or none)."""
    B = np.array([a * np.cos(t1), a * np.sin(t1)])
    D = np.array([d, 0.0])
    e = D - B
    L = np.linalg.norm(e)
    cos_beta = (b * b + L * L - c * c) / (2 * b * L)
    if abs(cos_beta) > 1:
        return []
    beta = np.arccos(cos_beta)
    phi = np.arctan2(e[1], e[0])
    return [phi + beta - t1, phi - beta - t1]


def four_bar_passive(t1, t2, a=2.0, b=2.0, d=3.0):
    """Passive twists of leg 1 (¹S2) and leg 2 (²S1, ²S2), in the plane (ω_z; v_x, v_y)."""
    A, B, C, D = four_bar_points(t1, t2, a, b, d)
    z = np.array([0, 0, 1.0])
    planar = lambda s: s[[2, 3, 4]]  # noqa: E731
    return [
        np.array([planar(revolute(z, B))]),
        np.array([planar(revolute(z, D)), planar(revolute(z, C))]),
    ]


def four_bar_passive_driven_2s1(t1, t2, a=2.0, b=2.0, d=3.0):
    """With ²S1 driven: leg 1 passive ¹S1, ¹S2; leg 2 passive ²S2."""
    A, B, C, D = four_bar_points(t1, t2, a, b, d)
    z = np.array([0, 0, 1.0])
    planar = lambda s: s[[2, 3, 4]]  # noqa: E731
    return [
        np.array([planar(revolute(z, A)), planar(revolute(z, B))]),
        np.array([planar(revolute(z, C))]),
    ]


# -- the 5-dof RRPRR + 3 SPS manipulator (docs/design.md §4) -------------------------------------

ALPHAS = np.radians([90.0, 210.0, 330.0])


def rrprr_frames(t1, t2, d3, t4, t5):
    R1 = rot("z", t1)
    R12 = R1 @ rot("x", t2)
    W = R12 @ np.array([0, 0, d3])
    R4 = R12 @ rot("x", t4)
    Rp = R4 @ rot("y", t5)
    return R1, R12, R4, Rp, W


def rrprr_screws(t1, t2, d3, t4, t5):
    """The five RRPRR joint screws (ω; v_O)."""
    R1, R12, R4, Rp, W = rrprr_frames(t1, t2, d3, t4, t5)
    O = np.zeros(3)
    return [
        revolute([0, 0, 1], O),
        revolute(R1 @ [1, 0, 0], O),
        prismatic(R12 @ [0, 0, 1]),
        revolute(R12 @ [1, 0, 0], W),
        revolute(R4 @ [0, 1, 0], W),
    ]


def sps_points(t1, t2, d3, t4, t5, r_b=2.0, r_p=1.0):
    _, _, _, Rp, W = rrprr_frames(t1, t2, d3, t4, t5)
    out = []
    for a in ALPHAS:
        u = np.array([np.cos(a), np.sin(a), 0.0])
        out.append((r_b * u, W + Rp @ (r_p * u)))
    return out


def rrprr_passive(t1, t2, d3, t4, t5, r_b=2.0, r_p=1.0):
    """Passive twists per leg: RRPRR (¹S2, ¹S4, ¹S5); each SPS leg: the rotations about both ends."""
    s = rrprr_screws(t1, t2, d3, t4, t5)
    legs = [np.array([s[1], s[3], s[4]])]
    eye = np.eye(3)
    for base, top in sps_points(t1, t2, d3, t4, t5, r_b, r_p):
        twists = [revolute(e, base) for e in eye] + [revolute(e, top) for e in eye]
        # rank 5: the twist about the leg's own axis appears at both ends
        legs.append(np.array(twists))
    return legs


def rrprr_gap(t1, t2, d3, t4, t5, r_b=2.0, r_p=1.0):
    return wrench_gap(rrprr_passive(t1, t2, d3, t4, t5, r_b, r_p))


def rrprr_scaled_gap(t1, t2, d3, t4, t5, r_b=2.0, r_p=1.0):
    """:func:`scale_free_gap` of the 5-dof manipulator (each SPS leg: its six rotations and the
    slider along it)."""
    passive = rrprr_passive(t1, t2, d3, t4, t5, r_b, r_p)
    joints = [np.array(rrprr_screws(t1, t2, d3, t4, t5))]
    for (base, top), p in zip(sps_points(t1, t2, d3, t4, t5, r_b, r_p), passive[1:]):
        joints.append(np.vstack([p, prismatic((top - base) / np.linalg.norm(top - base))]))
    return scale_free_gap(joints, passive)


def rrprr_wrench_det(t1, t2, d3, t4, t5, r_b=2.0, r_p=1.0):
    """det of the 6x6 matrix [RRPRR reciprocal wrenches (3, SVD) ; the three SPS lines (f; r × f)].

    Used only for its zero set (the SVD basis of the RRPRR leg fixes no sign)."""
    legs = rrprr_passive(t1, t2, d3, t4, t5, r_b, r_p)
    w1 = reciprocal_basis(legs[0])
    lines = []
    for base, top in sps_points(t1, t2, d3, t4, t5, r_b, r_p):
        f = top - base
        lines.append(np.concatenate([f, np.cross(base, f)]))
    return np.linalg.det(np.vstack([w1, lines]))


# -- 3-RPS (gasing.models.three_rps) -----------------------------------------------------

RPS_ALPHAS = np.radians([90.0, 210.0, 330.0])


def rot_axis(n, t):
    n = np.asarray(n, float) / np.linalg.norm(n)
    K = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return np.eye(3) + np.sin(t) * K + (1 - np.cos(t)) * K @ K


def three_rps_passive(t1, d1, f1, f2, f3, r_b=2.0, r_p=1.0):
    """Passive twists per leg: the R joint and all rotations about the sphere centre."""
    B = [r_b * np.array([np.cos(a), np.sin(a), 0.0]) for a in RPS_ALPHAS]
    P = [r_p * np.array([np.cos(a), np.sin(a), 0.0]) for a in RPS_ALPHAS]
    A = [np.array([-np.sin(a), np.cos(a), 0.0]) for a in RPS_ALPHAS]
    Ra = rot_axis(A[0], t1)
    centre1 = B[0] + Ra @ np.array([0, 0, d1])
    Rp = Ra @ rot("x", f1) @ rot("y", f2) @ rot("z", f3)
    origin = centre1 - Rp @ P[0]
    eye = np.eye(3)
    legs = []
    for j in range(3):
        centre = origin + Rp @ P[j]
        legs.append(np.array([revolute(A[j], B[j])] + [revolute(e, centre) for e in eye]))
    return legs


# -- batched: many configurations at once (regions tests) -------------------------------


def _rot_batch(axis, t):
    """(N, 3, 3) rotation matrices about a coordinate axis."""
    t = np.asarray(t, float)
    c, s = np.cos(t), np.sin(t)
    o, z = np.ones_like(t), np.zeros_like(t)
    if axis == "x":
        m = [[o, z, z], [z, c, -s], [z, s, c]]
    elif axis == "y":
        m = [[c, z, s], [z, o, z], [-s, z, c]]
    else:
        m = [[c, -s, z], [s, c, z], [z, z, o]]
    return np.moveaxis(np.array(m), (0, 1), (-2, -1))


def rrprr_reciprocal_det(t1, t2, d3, t4, t5, r_b=2.0, r_p=1.0):
    """det[S_i ∘ C_j] for many configurations: S_i the RRPRR leg's passive twists (ω; v_O)
    (¹S2, ¹S4, ¹S5), C_j the lines (f; r × f) along the SPS legs, S ∘ C = ω·m + v_O·f.

    Zero exactly where a platform twist is both producible by the RRPRR leg's passive joints
    and reciprocal to the three SPS lines: the singularity (for independent ¹S2, ¹S4, ¹S5).
    Its sign is consistent between configurations (fixed ordering), unlike the SVD basis.
    """
    t1, t2, d3, t4, t5 = np.broadcast_arrays(*(np.asarray(v, float) for v in (t1, t2, d3, t4, t5)))
    r_b, r_p = np.broadcast_to(np.asarray(r_b, float), t1.shape), np.broadcast_to(np.asarray(r_p, float), t1.shape)
    R1 = _rot_batch("z", t1)
    R12 = R1 @ _rot_batch("x", t2)
    R4 = R12 @ _rot_batch("x", t4)
    Rp = R4 @ _rot_batch("y", t5)
    ex, ey, ez = np.eye(3)
    W = (R12 @ ez) * d3[..., None]
    u2, u4, u5 = R1 @ ex, R12 @ ex, R4 @ ey
    twists = [(u2, np.zeros_like(u2)), (u4, np.cross(W, u4)), (u5, np.cross(W, u5))]
    M = np.zeros(t1.shape + (3, 3))
    for j, a in enumerate(ALPHAS):
        u = np.array([np.cos(a), np.sin(a), 0.0])
        base = r_b[..., None] * u
        top = W + (Rp @ u) * r_p[..., None]
        f = top - base
        m = np.cross(base, f)
        for i, (w, v) in enumerate(twists):
            M[..., i, j] = np.sum(w * m, axis=-1) + np.sum(v * f, axis=-1)
    return np.linalg.det(M)
