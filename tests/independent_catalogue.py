"""Independent numeric models of the catalogue mechanisms: plain numpy, no GA, no gasing.

Each model builds its joint screws (ω; v_O) from its own geometry code — rotation matrices,
circle intersections, a small Newton solve for loop closures — at a configuration given
in gasing's variables (so that the two can be compared point by point). The singularity
test is the wrench rank: for each leg an orthonormal basis of the wrenches reciprocal to
its passive joints (SVD null space; the reciprocal product S∘W = ω·τ_O + v_O·f is the
Euclidean product with the polar, so the null space of the twists *is* the polar of the
wrenches), stacked over the legs; the mechanism is singular where the stack loses rank,
measured as σ_n/σ_1 with n the dimension of the motion subspace (3 planar or spherical,
6 spatial). Redundant legs simply add rows.

A model is a small object with

* ``names`` — gasing's configuration variables, in gasing's order;
* ``dim`` — the subspace dimension, and ``coords`` — the twist coordinates it keeps;
* ``chart(p, branch)`` — a configuration on the loop closures from ``dof`` chart
  coordinates ``p`` (None where it cannot be assembled); ``p_center``/``p_scale`` give a
  sampling box;
* ``legs(q)`` — per leg, ``(passive twists, active twists)`` in world coordinates.
"""

from __future__ import annotations

import independent as ind
import numpy as np
from independent import prismatic, revolute, rot, rot_axis

S3 = np.sqrt(3.0)


def unit(v):
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def null_rows(m, tol=1e-10):
    """Orthonormal rows spanning the Euclidean complement of the rows of ``m``."""
    m = np.atleast_2d(np.asarray(m, float))
    n = m.shape[1]
    if m.size == 0:
        return np.eye(n)
    _, s, vt = np.linalg.svd(m)
    rank = int(np.sum(s > tol * max(s[0], 1e-300)))
    return vt[rank:]


def relative_sigma(m, k):
    """σ_k / σ_1 of ``m`` (k counted from 1); 0 when ``m`` has fewer than k singular values."""
    m = np.atleast_2d(np.asarray(m, float))
    if m.shape[0] < k or m.size == 0:
        return 0.0
    s = np.linalg.svd(m, compute_uv=False)
    return float(s[k - 1] / s[0]) if s[0] > 0 else 0.0


def pose_rzyx(x, y, z, psi, theta, phi):
    """Platform rotation and origin of the free pose x, y, z, Rz(ψ) Ry(θ) Rx(φ)."""
    return rot("z", psi) @ rot("y", theta) @ rot("x", phi), np.array([x, y, z], float)


def circle_intersection(c1, r1, c2, r2, branch):
    """One of the two points at distance r1 from c1 and r2 from c2 (planar), or None."""
    c1, c2 = np.asarray(c1[:2], float), np.asarray(c2[:2], float)
    d = np.linalg.norm(c2 - c1)
    if d == 0:
        return None
    a = (r1 * r1 - r2 * r2 + d * d) / (2 * d)
    h2 = r1 * r1 - a * a
    if h2 < 0:
        return None
    e = (c2 - c1) / d
    n = np.array([-e[1], e[0]])
    p = c1 + a * e + branch * np.sqrt(h2) * n
    return np.array([p[0], p[1], 0.0])


def newton(f, x0, tol=1e-13, iters=40):
    """Solve f(x) = 0 (square system) by Newton with a forward-difference Jacobian."""
    x = np.array(x0, float)
    r = f(x)
    for _ in range(iters):
        if np.max(np.abs(r)) < tol:
            return x
        J = np.empty((len(r), len(x)))
        h = 1e-7
        for i in range(len(x)):
            dx = np.zeros_like(x)
            dx[i] = h
            J[:, i] = (f(x + dx) - r) / h
        try:
            step = np.linalg.solve(J, r)
        except np.linalg.LinAlgError:
            return None
        x = x - step
        r = f(x)
        if np.max(np.abs(step)) < 1e-15 or np.max(np.abs(step)) > 10:
            break
    return x if np.max(np.abs(r)) < 1e-10 else None


class Model:
    """Shared numerics; subclasses give the geometry."""

    name = ""
    names = ()
    dim = 6
    dof = 6
    coords = slice(0, 6)
    branches = (None,)
    center = np.zeros(3)

    # -- geometry hooks -----------------------------------------------------------
    def chart(self, p, branch=None, near=None):
        """``near``: a configuration close by (continuation for models that solve closures)."""
        return np.asarray(p, float)

    def legs(self, q):
        raise NotImplementedError

    def closure(self, q):
        return np.zeros(0)

    # -- the rank test --------------------------------------------------------------
    def project(self, twists):
        t = np.atleast_2d(np.asarray(twists, float))
        if self.dim == 3 and self.coords == "spherical":
            # shift the moment to the centre: v_c = v_O + ω × c ... for a line through c
            # v_O = c × ω, so v_c = 0; keep ω
            return t[:, :3]
        return t[:, self.coords]

    def leg_wrenches(self, q):
        """Per leg, the wrenches reciprocal to its passive joints (orthonormal rows)."""
        return [null_rows(self.project(p)) for p, _ in self.legs(q)]

    def constraint_wrenches(self, q):
        """Per leg, the wrenches reciprocal to all its joints (its constraint wrenches)."""
        out = []
        for p, a in self.legs(q):
            allj = np.vstack([x for x in (p, a) if len(x)])
            out.append(null_rows(self.project(allj)))
        return out

    def gap(self, q):
        """σ_n/σ_1 of the stacked reciprocal wrenches: 0 at a singularity."""
        return relative_sigma(np.vstack(self.leg_wrenches(q)), self.dim)

    def constraint_gap(self, q):
        """σ_k/σ_1 of the stacked constraint wrenches, k = the generic rank ``constraint_rank``."""
        w = [x for x in self.constraint_wrenches(q) if len(x)]
        if not w:
            return 1.0
        return relative_sigma(np.vstack(w), self.constraint_rank)

    constraint_rank = 0

    def leg_gaps(self, q):
        """Per leg, σ_min/σ_max of its own joint screws (0 where the leg is itself singular)."""
        out = []
        for p, a in self.legs(q):
            m = self.project(np.vstack([x for x in (p, a) if len(x)]))
            out.append(relative_sigma(m, min(m.shape)))
        return out

    def parametrisation_gap(self, q):
        """σ_min/σ_max of the free pose's Jacobian (1 for a mechanism without a free pose)."""
        return 1.0

    def sample(self, rng, tries=200):
        """A random configuration on the closures (chart coordinates in the sampling box)."""
        for _ in range(tries):
            p = self.p_center + self.p_scale * rng.uniform(-1, 1, self.dof)
            branch = self.branches[rng.integers(len(self.branches))]
            q = self.chart(p, branch)
            if q is not None:
                return q
        raise RuntimeError(f"{self.name}: no assemblable configuration found")


def pose_jacobian_gap(pose, q6):
    """σ_min/σ_max of d(pose)/d(q) as twists (ω; v_O): the parametrisation's rank."""
    R0, O0 = pose(*q6)
    cols = []
    h = 1e-6
    for i in range(len(q6)):
        dq = np.array(q6, float)
        dq[i] += h
        R1, O1 = pose(*dq)
        W = (R1 - R0) @ R0.T / h
        w = np.array([W[2, 1], W[0, 2], W[1, 0]])
        v = (O1 - O0) / h - np.cross(w, O0)
        cols.append(np.concatenate([w, v]))
    return relative_sigma(np.array(cols), len(q6))


# -- planar mechanisms -------------------------------------------------------------

Z = np.array([0.0, 0.0, 1.0])
PLANAR = [2, 3, 4]  # (ω_z, v_x, v_y)


def _planar_angle(v):
    return float(np.arctan2(v[1], v[0]))


class FiveBar(Model):
    """planar_five_bar: A1 = (-a, 0), A2 = (a, 0), links l1, l2; P = the platform origin."""

    name = "planar_five_bar"
    names = ("theta1", "theta2", "phi2")
    dim, dof, coords = 3, 2, PLANAR
    branches = (1, -1)
    a, l1, l2 = 1.0, 2.0, 2.0
    p_center = np.array([1.2, -1.0])
    p_scale = np.array([1.0, 1.0])

    def points(self, q):
        t1, t2, f2 = q
        A1, A2 = np.array([-self.a, 0, 0]), np.array([self.a, 0, 0])
        B1 = A1 + self.l1 * np.array([np.cos(t1), np.sin(t1), 0])
        P = B1 + self.l2 * np.array([np.cos(t1 + t2), np.sin(t1 + t2), 0])
        B2 = A2 + self.l1 * np.array([np.cos(f2), np.sin(f2), 0])
        return A1, B1, P, B2, A2

    def chart(self, p, branch=1, near=None):
        t1, t2 = p
        q = np.array([t1, t2, 0.0])
        _, _, P, _, A2 = self.points(q)
        B2 = circle_intersection(A2, self.l1, P, self.l2, branch)
        if B2 is None:
            return None
        q[2] = _planar_angle(B2 - A2)
        return q

    def closure(self, q):
        _, _, P, B2, _ = self.points(q)
        return np.array([np.linalg.norm(P - B2) - self.l2])

    def legs(self, q):
        A1, B1, P, B2, A2 = self.points(q)
        return [
            (np.array([revolute(Z, B1)]), np.array([revolute(Z, A1)])),
            (np.array([revolute(Z, B2), revolute(Z, P)]), np.array([revolute(Z, A2)])),
        ]


class RRRChain(Model):
    """Planar n-RRR with leg 1 as the pose chain and the other elbows solved (circles)."""

    dim, coords = 3, PLANAR
    dof = 3

    def pose(self, q):
        t1, t2, t3 = q[:3]
        A1 = self.A[0]
        B1 = A1 + self.l1 * np.array([np.cos(t1), np.sin(t1), 0])
        C1 = B1 + self.l2 * np.array([np.cos(t1 + t2), np.sin(t1 + t2), 0])
        R = rot("z", t1 + t2 + t3)
        O = C1 - R @ self.C[0]
        return R, O, B1

    def points(self, q):
        R, O, B1 = self.pose(q)
        Bs = [B1] + [self.A[j] + self.l1 * np.array([np.cos(q[2 + j]), np.sin(q[2 + j]), 0]) for j in range(1, len(self.A))]
        Cs = [O + R @ c for c in self.C]
        return list(self.A), Bs, Cs

    def chart(self, p, branch=None, near=None):
        branch = branch or (1,) * (len(self.A) - 1)
        q = np.concatenate([np.asarray(p, float), np.zeros(len(self.A) - 1)])
        R, O, _ = self.pose(q)
        for j in range(1, len(self.A)):
            Cj = O + R @ self.C[j]
            Bj = circle_intersection(self.A[j], self.l1, Cj, self.l2, branch[j - 1])
            if Bj is None:
                return None
            q[2 + j] = _planar_angle(Bj - self.A[j])
        return q

    def closure(self, q):
        _, Bs, Cs = self.points(q)
        return np.array([np.linalg.norm(Cs[j] - Bs[j]) - self.l2 for j in range(1, len(self.A))])

    def legs(self, q):
        A, Bs, Cs = self.points(q)
        return [
            (np.array([revolute(Z, B), revolute(Z, C)]), np.array([revolute(Z, a)]))
            for a, B, C in zip(A, Bs, Cs)
        ]

    def distal_lines(self, q):
        _, Bs, Cs = self.points(q)
        return Bs, Cs


class Planar3RRR(RRRChain):
    """planar_3rrr (derivations/planar_3rrr.toml): A_j on radius 2 at 90°, 210°, 330°."""

    name = "planar_3rrr"
    names = ("theta1", "theta2", "theta3", "phi2", "phi3")
    l1 = l2 = 1.2
    r = 0.5
    branches = ((1, 1), (1, -1), (-1, 1), (-1, -1))

    def __init__(self):
        al = np.radians([90.0, 210.0, 330.0])
        self.A = [2.0 * np.array([np.cos(a), np.sin(a), 0]) for a in al]
        # platform frame at the centre; leg 1's chain ends with translate (0, -r): C1 = (0, r)
        self.C = [self.r * np.array([np.cos(a), np.sin(a), 0]) for a in al]
        # a chart centred on a pose with the platform near the middle
        self.p_center = np.array([-np.pi / 2 - 0.6, 1.6, -1.0])
        self.p_scale = np.array([0.5, 0.5, 0.5])


class Planar4RRR(RRRChain):
    """planar_4rrr: A = (3,4), (-4,3), (-3,-4), (4,-3); C = (1,0), (0,1), (-1,0), (0,-1); l1 = 4, l2 = 2."""

    name = "planar_4rrr"
    names = ("theta1", "theta2", "theta3", "phi2", "phi3", "phi4")
    l1, l2 = 4.0, 2.0
    branches = tuple((a, b, c) for a in (1, -1) for b in (1, -1) for c in (1, -1))

    def __init__(self):
        self.A = [np.array(v, float) for v in ((3, 4, 0), (-4, 3, 0), (-3, -4, 0), (4, -3, 0))]
        self.C = [np.array(v, float) for v in ((1, 0, 0), (0, 1, 0), (-1, 0, 0), (0, -1, 0))]
        self.home = np.array([-np.pi / 2, -np.pi / 2, np.pi])
        self.p_center = self.home
        self.p_scale = np.array([0.3, 0.3, 0.3])

    def home_configuration(self):
        """Elbows at (3,0), (0,3), (-3,0), (0,-3): every distal line through the centre."""
        q = np.concatenate([self.home, [0.0, np.pi / 2, np.pi]])
        return q


class Planar3RPR(Model):
    """planar_3rpr: A = (0,0), (5,0), (1,4); C = (0,0), (2,0), (1/2,3/2); free pose x, y, φ."""

    name = "planar_3rpr"
    names = ("x", "y", "phi")
    dim, dof, coords = 3, 3, PLANAR
    A = [np.array(v, float) for v in ((0, 0, 0), (5, 0, 0), (1, 4, 0))]
    C = [np.array(v, float) for v in ((0, 0, 0), (2, 0, 0), (0.5, 1.5, 0))]
    p_center = np.array([2.0, 1.5, 0.0])
    p_scale = np.array([1.5, 1.2, 1.5])

    def points(self, q):
        x, y, phi = q
        R = rot("z", phi)
        return self.A, [np.array([x, y, 0]) + R @ c for c in self.C]

    def legs(self, q):
        A, C = self.points(q)
        return [
            (np.array([revolute(Z, a), revolute(Z, c)]), np.array([prismatic(unit(c - a))]))
            for a, c in zip(A, C)
        ]

    def parametrisation_gap(self, q):
        return pose_jacobian_gap(lambda x, y, phi: (rot("z", phi), np.array([x, y, 0.0])), q)


# -- spherical ---------------------------------------------------------------------


class AgileEye(Model):
    """agile_eye: u = x, y, z; v⁰ = z, x, y (platform frame); w_i = u_i × v_i; pose Rz Ry Rx."""

    name = "agile_eye"
    names = ("psi", "theta", "phi")
    dim, dof, coords = 3, 3, "spherical"
    U = np.eye(3)
    V0 = np.array([[0, 0, 1.0], [1.0, 0, 0], [0, 1.0, 0]])
    p_center = np.zeros(3)
    p_scale = np.array([np.pi, 1.2, np.pi])

    def rotation(self, q):
        psi, theta, phi = q
        return rot("z", psi) @ rot("y", theta) @ rot("x", phi)

    def axes(self, q):
        R = self.rotation(q)
        out = []
        for u, v0 in zip(self.U, self.V0):
            v = R @ v0
            out.append((u, np.cross(u, v), v))
        return out

    def legs(self, q):
        O = np.zeros(3)
        return [
            (np.array([revolute(w, O), revolute(v, O)]), np.array([revolute(u, O)]))
            for u, w, v in self.axes(q)
        ]

    def parametrisation_gap(self, q):
        return pose_jacobian_gap(
            lambda psi, theta, phi: (self.rotation((psi, theta, phi)), np.zeros(3)), q
        )


# -- spatial -----------------------------------------------------------------------


class Tsai3UPU(Model):
    """tsai_3upu: A_i = 2 (cos α, sin α, 0), B_i = (cos α, sin α, 0), s_i tangent, n_i = s_i × d_i."""

    name = "tsai_3upu"
    names = ("x", "y", "z")
    dof = 3
    constraint_rank = 3
    p_center = np.array([0.0, 0.0, 1.2])
    p_scale = np.array([1.0, 1.0, 0.9])

    def __init__(self, a=2.0, b=1.0):
        al = np.radians([90.0, 210.0, 330.0])
        self.A = [a * np.array([np.cos(t), np.sin(t), 0]) for t in al]
        self.B = [b * np.array([np.cos(t), np.sin(t), 0]) for t in al]
        self.s = [np.array([-np.sin(t), np.cos(t), 0]) for t in al]

    def geometry(self, q):
        O = np.asarray(q, float)
        out = []
        for A, B, s in zip(self.A, self.B, self.s):
            top = O + B
            d = top - A
            out.append((A, top, s, np.cross(s, d), d))
        return out

    def legs(self, q):
        return [
            (
                np.array([revolute(s, A), revolute(n, A), revolute(n, top), revolute(s, top)]),
                np.array([prismatic(unit(d))]),
            )
            for A, top, s, n, d in self.geometry(q)
        ]

    def leg_directions(self, q):
        return np.array([unit(d) for *_, d in self.geometry(q)])

    def couples(self, q):
        """Each leg's constraint couple, along s_i × n_i."""
        return np.array([unit(np.cross(s, n)) for _, _, s, n, _ in self.geometry(q)])

    def parametrisation_gap(self, q):
        return 1.0


class Wrist3UPU(Model):
    """three_upu_wrist: A_i = a e_i, B_i⁰ = b (e_(i+1) + 2 e_(i+2)) (platform frame), centre O;
    outer U axes along OA_i and OB_i, inner axes n_i ∥ OA_i × A_iB_i; pose Rz Ry Rx."""

    name = "three_upu_wrist"
    names = ("psi", "theta", "phi")
    dof = 3
    constraint_rank = 3
    p_center = np.zeros(3)
    p_scale = np.array([np.pi, 1.2, np.pi])

    def __init__(self, a=2.0, b=1.0):
        e = np.eye(3)
        self.A = [a * e[i] for i in range(3)]
        self.B0 = [b * (e[(i + 1) % 3] + 2 * e[(i + 2) % 3]) for i in range(3)]

    def rotation(self, q):
        psi, theta, phi = q
        return rot("z", psi) @ rot("y", theta) @ rot("x", phi)

    def geometry(self, q):
        """Per leg (A, B, d, m): the base and platform U centres, the leg A→B and its moment
        m = OA × AB (the inner axes' direction)."""
        R = self.rotation(q)
        out = []
        for A, B0 in zip(self.A, self.B0):
            B = R @ B0
            d = B - A
            out.append((A, B, d, np.cross(A, d)))
        return out

    def legs(self, q):
        out = []
        for A, B, d, m in self.geometry(q):
            n = m / np.linalg.norm(m) if np.linalg.norm(m) > 1e-300 else np.zeros(3)
            out.append((np.array([revolute(unit(A), A), revolute(n, A), revolute(n, B), revolute(unit(B), B)]),
                        np.array([prismatic(unit(d))])))
        return out

    def moments(self, q):
        """The rows m_i = OA_i × A_iB_i."""
        return np.array([m for *_, m in self.geometry(q)])

    def parametrisation_gap(self, q):
        return pose_jacobian_gap(lambda psi, theta, phi: (self.rotation((psi, theta, phi)), np.zeros(3)), q)


class Schoenflies(Model):
    """schoenflies_rrrp_3ups: RRRP leg (l1 = l2 = 1, P along z) and UPS legs r_b = 2, r_p = 1."""

    name = "schoenflies_rrrp_3ups"
    names = ("theta1", "theta2", "theta3", "d4")
    dof = 4
    l1 = l2 = 1.0
    p_center = np.array([0.0, 1.6, 0.0, 1.2])
    p_scale = np.array([np.pi, 0.9, np.pi, 0.9])

    def __init__(self):
        al = np.radians([90.0, 210.0, 330.0])
        self.Bs = [2.0 * np.array([np.cos(t), np.sin(t), 0]) for t in al]
        self.Ps = [1.0 * np.array([np.cos(t), np.sin(t), 0]) for t in al]

    def frames(self, q):
        t1, t2, t3, d4 = q
        K1 = self.l1 * np.array([np.cos(t1), np.sin(t1), 0])
        K2 = K1 + self.l2 * np.array([np.cos(t1 + t2), np.sin(t1 + t2), 0])
        R = rot("z", t1 + t2 + t3)
        O = K2 + np.array([0, 0, d4])
        return K1, K2, R, O

    def legs(self, q):
        K1, K2, R, O = self.frames(q)
        out = [(np.array([revolute(Z, K1), revolute(Z, K2), prismatic(Z)]), np.array([revolute(Z, np.zeros(3))]))]
        for b, p in zip(self.Bs, self.Ps):
            top = O + R @ p
            passive = [revolute(e, b) for e in np.eye(3)[:2]] + [revolute(e, top) for e in np.eye(3)]
            out.append((np.array(passive), np.array([prismatic(unit(top - b))])))
        return out


class GoughStewart(Model):
    """Six U-P-S legs (U axes x, y), free pose x, y, z, Rz(ψ) Ry(θ) Rx(φ)."""

    names = ("x", "y", "z", "psi", "theta", "phi")
    dof = 6
    p_center = np.array([0.0, 0.0, 1.5, 0.0, 0.0, 0.0])
    p_scale = np.array([0.6, 0.6, 0.8, 1.2, 0.5, 0.5])

    def tops(self, q):
        R, O = pose_rzyx(*q)
        return [O + R @ p for p in self.P]

    def legs(self, q):
        out = []
        for b, top in zip(self.B, self.tops(q)):
            passive = [revolute(e, b) for e in np.eye(3)[:2]] + [revolute(e, top) for e in np.eye(3)]
            out.append((np.array(passive), np.array([prismatic(unit(top - b))])))
        return out

    def lines(self, q):
        """Plücker rows (d; b × d) of the six legs."""
        return np.array([np.concatenate([t - b, np.cross(b, t - b)]) for b, t in zip(self.B, self.tops(q))])

    def parametrisation_gap(self, q):
        return pose_jacobian_gap(pose_rzyx, q)


class Octahedral(GoughStewart):
    """octahedral_gough_stewart: base radius 2 at 0°, 120°, 240°; platform radius 1 at 60°, 180°, 300°."""

    name = "octahedral_gough_stewart"

    def __init__(self, r_b=2.0, r_p=1.0):
        b = {d: r_b * np.array([np.cos(np.radians(d)), np.sin(np.radians(d)), 0]) for d in (0, 120, 240)}
        p = {d: r_p * np.array([np.cos(np.radians(d)), np.sin(np.radians(d)), 0]) for d in (60, 180, 300)}
        pairs = [(0, 60), (120, 60), (120, 180), (240, 180), (240, 300), (0, 300)]
        self.B = [b[i] for i, _ in pairs]
        self.P = [p[j] for _, j in pairs]


class General66(GoughStewart):
    """general_gough_stewart: the spec's rational base and platform points."""

    name = "general_gough_stewart"
    B = [np.array(v, float) for v in ((3, 1, 0), (0, 3, 0), (-2, 2, 0), (-3, -1, 0), (-1, -3, 0), (2, -2, 0))]
    P = [np.array(v, float) for v in ((1, 0.5, 0), (0.5, 1, 0), (-1, 0.75, 0), (-1, -0.5, 0), (-0.5, -1, 0), (0.75, -1, 0))]


class ThreePRS(Model):
    """three_prs: sliders along z at r_b = 2 (90°, 210°, 330°), R tangent, rod l = 2, spheres r_p = 1.

    Chart (d1, φ1, φ2): θ1 and φ3 (the parasitic motions) by Newton on the two plane
    closures, d2, d3 from the rods.
    """

    name = "three_prs"
    names = ("d1", "theta1", "phi1", "phi2", "phi3", "d2", "d3")
    dof = 3
    r_b, r_p, l = 2.0, 1.0, 2.0
    p_center = np.array([1.0, -0.5, 0.0])
    p_scale = np.array([1.5, 0.9, 1.1])
    branches = (1,)

    def __init__(self):
        al = np.radians([90.0, 210.0, 330.0])
        self.Bb = [self.r_b * np.array([np.cos(t), np.sin(t), 0]) for t in al]
        self.T0 = [self.r_p * np.array([np.cos(t), np.sin(t), 0]) for t in al]
        self.u = [np.array([-np.sin(t), np.cos(t), 0]) for t in al]

    def pose(self, q):
        d1, t1, f1, f2, f3 = q[:5]
        Ra = rot_axis(self.u[0], t1)
        F1 = self.Bb[0] + np.array([0, 0, d1])
        T1 = F1 + Ra @ np.array([0, 0, self.l])
        R = Ra @ rot("x", f1) @ rot("y", f2) @ rot("z", f3)
        O = T1 - R @ self.T0[0]
        return R, O, F1

    def spheres(self, q):
        R, O, _ = self.pose(q)
        return [O + R @ t for t in self.T0]

    def feet(self, q):
        _, _, F1 = self.pose(q)
        return [F1] + [self.Bb[j] + np.array([0, 0, q[4 + j]]) for j in (1, 2)]

    def chart(self, p, branch=1, near=None):
        d1, f1, f2 = p
        home = (-np.pi / 6, 0.0)
        guesses = [home] if near is None else [(near[1], near[4]), home]

        def planes(x):
            T = self.spheres(np.array([d1, x[0], f1, f2, x[1]]))
            return np.array([(T[j] - self.Bb[j]) @ self.u[j] for j in (1, 2)])

        for guess in guesses:
            x = newton(planes, guess)
            if x is not None and abs(x[0] - home[0]) < 1.2 and abs(x[1]) < 1.2:
                break
        else:
            return None
        q = np.array([d1, x[0], f1, f2, x[1], 0.0, 0.0])
        T = self.spheres(q)
        for j in (1, 2):
            rho2 = np.sum((T[j][:2] - self.Bb[j][:2]) ** 2)
            if rho2 > self.l**2:
                return None
            q[4 + j] = T[j][2] - np.sqrt(self.l**2 - rho2)
        return q

    def closure(self, q):
        T, F = self.spheres(q), self.feet(q)
        return np.array(
            [(T[j] - self.Bb[j]) @ self.u[j] for j in (1, 2)]
            + [np.linalg.norm(T[j] - F[j]) - self.l for j in (1, 2)]
        )

    def sphere_axes(self, q):
        """Leg 1's sphere as the chain models it: revolutes about x, y, z of the frames
        reached so far (a gimbal lock at cos φ2 = 0); the other spheres rotate freely."""
        Ra = rot_axis(self.u[0], q[1])
        R1 = Ra @ rot("x", q[2])
        R2 = R1 @ rot("y", q[3])
        return [Ra @ [1, 0, 0], R1 @ [0, 1, 0], R2 @ [0, 0, 1]]

    def legs(self, q):
        T, F = self.spheres(q), self.feet(q)
        out = []
        for j in range(3):
            axes = self.sphere_axes(q) if j == 0 else np.eye(3)
            passive = [revolute(self.u[j], F[j])] + [revolute(e, T[j]) for e in axes]
            out.append((np.array(passive), np.array([prismatic(Z)])))
        return out


# -- the paper's mechanisms and the 3-RPS, in the same form (geometry of tests/independent.py)


class FourBar(Model):
    """four_bar (docs/design.md §4): a = b = c = 2, d = 3. Chart: the rocker angle ψ of D→C, the
    elbow B from the two circles (the crank's dead points, D, C, B collinear, are interior)."""

    name = "four_bar"
    names = ("theta1", "theta2")
    dim, dof, coords = 3, 1, PLANAR
    branches = (1, -1)
    p_center = np.array([np.pi / 2])
    p_scale = np.array([1.5])

    def chart(self, p, branch=1, near=None):
        A, D = np.zeros(3), np.array([3.0, 0, 0])
        C = D + 2.0 * np.array([np.cos(p[0]), np.sin(p[0]), 0])
        B = circle_intersection(A, 2.0, C, 2.0, branch)
        if B is None:
            return None
        t1 = _planar_angle(B)
        return np.array([t1, _planar_angle(C - B) - t1])

    def closure(self, q):
        _, _, C, D = ind.four_bar_points(*q)
        return np.array([np.linalg.norm(C - D) - 2.0])

    def legs(self, q):
        A, B, C, D = ind.four_bar_points(*q)
        return [
            (np.array([revolute(Z, B)]), np.array([revolute(Z, A)])),
            (np.array([revolute(Z, D), revolute(Z, C)]), np.zeros((0, 6))),
        ]


class RRPRR(Model):
    """rrprr_3sps (docs/design.md §4): the RRPRR leg and three SPS legs modelled U-P-S, U axes x, y."""

    name = "rrprr_3sps"
    names = ("theta1", "theta2", "d3", "theta4", "theta5")
    dof = 5
    p_center = np.array([0.0, 0.0, 1.5, 0.0, 0.0])
    p_scale = np.array([1.0, 0.8, 0.8, 0.8, 0.8])

    def legs(self, q):
        s = ind.rrprr_screws(*q)
        out = [(np.array([s[1], s[3], s[4]]), np.array([s[0], s[2]]))]
        for base, top in ind.sps_points(*q):
            passive = [revolute(e, base) for e in np.eye(3)[:2]] + [revolute(e, top) for e in np.eye(3)]
            out.append((np.array(passive), np.array([prismatic(unit(top - base))])))
        return out


class ThreeRPS(Model):
    """three_rps (Lee & Shah): chart (d1, φ1, φ2), θ1 and φ3 by Newton on the plane closures."""

    name = "three_rps"
    names = ("theta1", "d1", "phi1", "phi2", "phi3")
    dof = 3
    p_center = np.array([2.0, -0.5, 0.0])
    p_scale = np.array([1.2, 0.9, 1.1])

    def __init__(self):
        al = ind.RPS_ALPHAS
        self.Bb = [2.0 * np.array([np.cos(a), np.sin(a), 0]) for a in al]
        self.T0 = [1.0 * np.array([np.cos(a), np.sin(a), 0]) for a in al]
        self.u = [np.array([-np.sin(a), np.cos(a), 0]) for a in al]

    def spheres(self, q):
        t1, d1, f1, f2, f3 = q
        Ra = rot_axis(self.u[0], t1)
        T1 = self.Bb[0] + Ra @ np.array([0, 0, d1])
        R = Ra @ rot("x", f1) @ rot("y", f2) @ rot("z", f3)
        O = T1 - R @ self.T0[0]
        return [O + R @ t for t in self.T0]

    def chart(self, p, branch=None, near=None):
        d1, f1, f2 = p
        home = (-np.pi / 6, 0.0)
        guesses = [home] if near is None else [(near[0], near[4]), home]

        def planes(x):
            T = self.spheres(np.array([x[0], d1, f1, f2, x[1]]))
            return np.array([(T[j] - self.Bb[j]) @ self.u[j] for j in (1, 2)])

        for guess in guesses:
            x = newton(planes, guess)
            if x is not None and abs(x[0] - home[0]) < 1.2 and abs(x[1]) < 1.2:
                break
        else:
            return None
        return np.array([x[0], d1, f1, f2, x[1]])

    def closure(self, q):
        T = self.spheres(q)
        return np.array([(T[j] - self.Bb[j]) @ self.u[j] for j in (1, 2)])

    def sphere_axes(self, q):
        """Leg 1's sphere as three revolutes of the chain (gimbal lock at cos φ2 = 0)."""
        Ra = rot_axis(self.u[0], q[0])
        R1 = Ra @ rot("x", q[2])
        R2 = R1 @ rot("y", q[3])
        return [Ra @ [1, 0, 0], R1 @ [0, 1, 0], R2 @ [0, 0, 1]]

    def legs(self, q):
        T = self.spheres(q)
        B = self.Bb
        out = []
        for j in range(3):
            axes = self.sphere_axes(q) if j == 0 else np.eye(3)
            passive = [revolute(self.u[j], B[j])] + [revolute(e, T[j]) for e in axes]
            out.append((np.array(passive), np.array([prismatic(unit(T[j] - B[j]))])))
        return out


class Translational3CRR(Model):
    """translational_3crr: leg i along e_i, its plane coordinates (e_{i+1}, e_{i+2}); the C axis
    through (-a, -a) of that plane, the elbow l1 from it, the platform origin l2 from the elbow.
    Chart: the pose (x, y, z); each elbow from the two circles (branch ±1, the same for all legs)."""

    name = "translational_3crr"
    names = ("x", "y", "z", "phi1", "phi2", "phi3")
    dof = 3
    branches = (1, -1)
    p_center = np.array([0.0, 0.0, 0.0])
    p_scale = np.array([0.45, 0.45, 0.45])

    def __init__(self, a=1.0, l1=1.0, l2=1.0):
        self.a, self.l1, self.l2 = a, l1, l2
        self.e = np.eye(3)

    def plane(self, i, v):
        """The plane coordinates (e_{i+1}, e_{i+2}) of a point, and back."""
        return np.array([v[(i + 1) % 3], v[(i + 2) % 3]])

    def point(self, i, along, uv):
        out = np.zeros(3)
        out[i], out[(i + 1) % 3], out[(i + 2) % 3] = along, uv[0], uv[1]
        return out

    def elbows(self, q):
        O, phis = np.asarray(q[:3], float), q[3:]
        return [self.point(i, O[i], np.array([-self.a, -self.a]) + self.l1 * np.array([np.cos(f), np.sin(f)]))
                for i, f in enumerate(phis)]

    def chart(self, p, branch=1, near=None):
        O = np.asarray(p, float)
        phis = []
        for i in range(3):
            A, P = np.array([-self.a, -self.a, 0.0]), np.append(self.plane(i, O), 0.0)
            B = circle_intersection(A, self.l1, P, self.l2, branch)
            if B is None:
                return None
            phis.append(np.arctan2(B[1] - A[1], B[0] - A[0]))
        return np.concatenate([O, phis])

    def closure(self, q):
        O = np.asarray(q[:3], float)
        return np.array([np.linalg.norm(O - B) - self.l2 for B in self.elbows(q)])

    def legs(self, q):
        O = np.asarray(q[:3], float)
        out = []
        for i, B in enumerate(self.elbows(q)):
            e = self.e[i]
            A = self.point(i, 0.0, np.array([-self.a, -self.a]))
            out.append((np.array([revolute(e, A), revolute(e, B), revolute(e, O)]), np.array([prismatic(e)])))
        return out


class Hexa6RUS(Model):
    """hexa_6rus: driven revolutes in pairs on the sides of a base triangle (α = 90°, 210°, 330°;
    A = 2n ± (3/2)s, axis s), arms of length 1 to the elbows B = A + cos θ_i n + sin θ_i e_z, rods
    of length 3 to the spheres C = n ± (1/2)s of the platform. Free pose x, y, z, Rz(ψ) Ry(θ) Rx(φ);
    chart: the pose, each arm angle from its rod's circle (branch −1: the arm outwards, θ_i = 0 at
    the home pose z = 2)."""

    name = "hexa_6rus"
    names = ("x", "y", "z", "psi", "theta", "phi", "theta1", "theta2", "theta3", "theta4", "theta5", "theta6")
    dof = 6
    branches = (-1,)
    p_center = np.array([0.0, 0.0, 2.0, 0.0, 0.0, 0.0])
    p_scale = np.array([0.4, 0.4, 0.4, 0.3, 0.3, 0.3])
    rod = 3.0

    def __init__(self):
        self.A, self.n, self.s, self.C = [], [], [], []
        for deg in (90.0, 210.0, 330.0):
            t = np.radians(deg)
            n, s = np.array([np.cos(t), np.sin(t), 0.0]), np.array([-np.sin(t), np.cos(t), 0.0])
            for sign in (1.0, -1.0):
                self.A.append(2.0 * n + sign * 1.5 * s)
                self.C.append(n + sign * 0.5 * s)
                self.n.append(n)
                self.s.append(s)

    def spheres(self, q):
        R, O = pose_rzyx(*q[:6])
        return [O + R @ c for c in self.C]

    def elbows(self, q):
        return [a + np.cos(t) * n + np.sin(t) * Z for a, n, t in zip(self.A, self.n, q[6:])]

    def chart(self, p, branch=-1, near=None):
        q = list(np.asarray(p, float))
        for a, n, c in zip(self.A, self.n, self.spheres(np.asarray(p, float))):
            w = c - a  # |w - cos θ n - sin θ e_z| = rod:  (w·n) cos θ + w_z sin θ = (|w|² + 1 - rod²)/2
            k = (w @ w + 1.0 - self.rod**2) / 2.0
            rho = np.hypot(w @ n, w[2])
            if rho == 0 or abs(k) > rho:
                return None
            q.append(np.arctan2(w[2], w @ n) + branch * np.arccos(k / rho))
        return np.array(q)

    def closure(self, q):
        return np.array([np.linalg.norm(c - b) - self.rod for b, c in zip(self.elbows(q), self.spheres(q))])

    def legs(self, q):
        out = []
        for a, s, b, c in zip(self.A, self.s, self.elbows(q), self.spheres(q)):
            passive = [revolute(s, b), revolute(np.cross(s, c - b), b)] + [revolute(e, c) for e in np.eye(3)]
            out.append((np.array(passive), np.array([revolute(s, a)])))
        return out

    def rods(self, q):
        """Plücker rows (d; b × d) of the six rods: the legs' wrenches."""
        return np.array([np.concatenate([c - b, np.cross(b, c - b)]) for b, c in zip(self.elbows(q), self.spheres(q))])

    def parametrisation_gap(self, q):
        return pose_jacobian_gap(pose_rzyx, q[:6])


MODELS = {
    m.name: m
    for m in (
        FourBar(),
        RRPRR(),
        ThreeRPS(),
        FiveBar(),
        Planar3RRR(),
        Planar4RRR(),
        Planar3RPR(),
        AgileEye(),
        Tsai3UPU(),
        Wrist3UPU(),
        Schoenflies(),
        Octahedral(),
        General66(),
        ThreePRS(),
        Translational3CRR(),
        Hexa6RUS(),
    )
}
