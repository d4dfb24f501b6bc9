"""gasing's verdicts on imported URDF robots against pinocchio's constraint Jacobian.

pinocchio (a library nobody here wrote) reads the same robot.urdf, unsnapped. At
configurations on the loop closures (solved with pinocchio's own kinematics), the actuated
joints locked, the mechanism is singular where the closure constraint's Jacobian in the
passive joints loses rank below its generic rank. gasing must say the same: regular where
pinocchio has full rank, singular on gasing's singular set (found by solving gasing's
condition together with pinocchio's closures), where pinocchio must show the rank loss.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

import gasing
from gasing.importers.urdf import read_urdf

pin = pytest.importorskip("pinocchio")

ROBOTS = Path(__file__).parent / "data" / "example-parallel-robots" / "robots"
#: Rank loss relative to the largest singular value (pinocchio side).
RANK_TOL = 1e-6


class PinLoop:
    """One imported loop group in pinocchio: closure residual, its Jacobian, solving."""

    def __init__(self, robot: str, imported, length: float = 1.0):
        self.length = length  # translation rows divided by it: a unit-free rank test
        self.branch_rows = False  # with the import's branch as equations (solving only)
        self.model = pin.buildModelFromUrdf(str(ROBOTS / robot / "robot.urdf"))
        self.data = self.model.createData()
        self.imp = imported
        movable = [j for j in imported.joints if self.model.existJointName(j)]
        self.index = {}
        for j in movable:
            jid = self.model.getJointId(j)
            assert self.model.joints[jid].nq == 1, j
            self.index[j] = (self.model.joints[jid].idx_q, self.model.joints[jid].idx_v)
        self.names = sorted(self.index)
        self.active = [j for j in self.names if j in imported.actuated]
        self.passive = [j for j in self.names if j not in imported.actuated]
        self.frames = [(self.model.getFrameId(a), self.model.getFrameId(b), kind) for a, b, kind in imported.closures]

    def q_of(self, values: dict[str, float]) -> np.ndarray:
        q = pin.neutral(self.model)
        for j, v in values.items():
            q[self.index[j][0]] = v
        return q

    def residual_jacobian(self, values: dict[str, float]) -> tuple[np.ndarray, np.ndarray]:
        """Closure residual and its Jacobian in the group's joints (columns in ``self.names`` order)."""
        q = self.q_of(values)
        pin.forwardKinematics(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)
        pin.computeJointJacobians(self.model, self.data, q)
        res, jac = [], []
        cols = [self.index[j][1] for j in self.names]
        for fa, fb, kind in self.frames:
            ma, mb = self.data.oMf[fa], self.data.oMf[fb]
            # origins' difference and the relative rotation, in world axes; the Jacobian is the
            # difference of the two frames' velocities (at their origins, world axes)
            ja = pin.getFrameJacobian(self.model, self.data, fa, pin.LOCAL_WORLD_ALIGNED)
            jb = pin.getFrameJacobian(self.model, self.data, fb, pin.LOCAL_WORLD_ALIGNED)
            rows = 6 if kind == "6d" else 3
            r = mb.translation - ma.translation
            if kind == "6d":
                r = np.concatenate([r, ma.rotation @ pin.log3(ma.rotation.T @ mb.rotation)])
            scale = np.array([1 / self.length] * 3 + [1.0] * (rows - 3))
            res.append(r * scale)
            jac.append((jb - ja)[:rows, cols] * scale[:, None])
        if self.branch_rows:  # the links' relative orientations the import assumes (a parallelogram branch)
            for (la, lb), ref in zip(self.branch_frames, self.branch_ref):
                ma, mb = self.data.oMf[la], self.data.oMf[lb]
                ja = pin.getFrameJacobian(self.model, self.data, la, pin.LOCAL_WORLD_ALIGNED)
                jb = pin.getFrameJacobian(self.model, self.data, lb, pin.LOCAL_WORLD_ALIGNED)
                res.append(mb.rotation @ pin.log3(ref.T @ ma.rotation.T @ mb.rotation))  # world axes
                jac.append((jb - ja)[3:, cols])
        return np.concatenate(res), np.vstack(jac)

    def keep_branch(self, values: dict[str, float]) -> None:
        """From now on, solve on the branch of ``values`` (the import's ``branch`` pairs of links)."""
        self.branch_frames = [(self.model.getFrameId(a), self.model.getFrameId(b)) for a, b in self.imp.branch]
        self.branch_ref = [self.relative(values, a, b) for a, b in self.imp.branch]
        self.branch_rows = True

    def relative(self, values: dict[str, float], a: str, b: str) -> np.ndarray:
        q = self.q_of(values)
        pin.forwardKinematics(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)
        return self.data.oMf[self.model.getFrameId(a)].rotation.T @ self.data.oMf[self.model.getFrameId(b)].rotation

    def closure_jacobian(self, values: dict[str, float]) -> np.ndarray:
        keep, self.branch_rows = self.branch_rows, False
        try:
            return self.residual_jacobian(values)[1]
        finally:
            self.branch_rows = keep

    def ratio(self, values: dict[str, float], rank: int) -> float:
        """sigma_rank / sigma_1 of the Jacobian in the passive joints (actuated locked)."""
        jac = self.closure_jacobian(values)
        cols = [self.names.index(j) for j in self.passive]
        s = np.linalg.svd(jac[:, cols], compute_uv=False)
        return float(s[rank - 1] / s[0])

    def generic_rank(self, values: dict[str, float]) -> int:
        jac = self.closure_jacobian(values)
        cols = [self.names.index(j) for j in self.passive]
        s = np.linalg.svd(jac[:, cols], compute_uv=False)
        return int(np.sum(s > 1e-8 * s[0]))

    def solve(self, values: dict[str, float], free: list[str], extra=None, iterations: int = 60):
        """Gauss-Newton on the joints ``free`` (others fixed): closures, and ``extra`` equations."""
        v = dict(values)
        cols = [self.names.index(j) for j in free]
        for _ in range(iterations):
            r, jac = self.residual_jacobian(v)
            jac = jac[:, cols]
            if extra is not None:
                er, ej = extra(v, free)
                r, jac = np.concatenate([r, er]), np.vstack([jac, ej])
            if np.linalg.norm(r) < 1e-13:
                return v
            step = np.linalg.lstsq(jac, -r, rcond=1e-10)[0]  # drop the rows a planar loop leaves at zero
            if np.linalg.norm(step) > 0.3:
                step *= 0.3 / np.linalg.norm(step)
            for j, d in zip(free, step):
                v[j] += d
        r, _ = self.residual_jacobian(v)
        return v if np.linalg.norm(r) < 1e-10 and (extra is None or np.linalg.norm(extra(v, free)[0]) < 1e-10) else None


def _condition(analysis, imported):
    f = analysis.lambdify()
    order = [v.name for v in imported.mechanism.variables]

    def value(joint_values: dict[str, float]) -> float:
        cfg = imported.configuration(joint_values)
        return float(f(*[cfg[n] for n in order]))

    return value


def _sign_changes(loop, base, param, free, cond, step=0.05, count=70):
    """Points of the closures where ``cond`` changes sign along ``param`` (continuation from
    ``base`` both ways, bisection to 1e-13)."""
    out = []
    for direction in (1, -1):
        prev, fprev = base, cond(base)
        for i in range(1, count):
            v = dict(prev)
            v[param] = base[param] + direction * i * step
            w = loop.solve(v, free)
            if w is None:
                break
            fw = cond(w)
            if fw * fprev < 0:
                lo, hi, flo = prev, w, fprev
                for _ in range(60):
                    mid = dict(lo)
                    mid[param] = (lo[param] + hi[param]) / 2
                    m = loop.solve(mid, free)
                    if m is None:
                        break
                    fm = cond(m)
                    if fm * flo < 0:
                        hi = m
                    else:
                        lo, flo = m, fm
                    if abs(hi[param] - lo[param]) < 1e-13:
                        # bracketed to 1e-13 along one branch (no jump between assembly modes):
                        # a point of the singular set
                        if max(abs(hi[j] - lo[j]) for j in lo) < 1e-6:
                            out.append(lo)
                        break
            prev, fprev = w, fw
    return out


def _normalised(cond):
    """The condition divided by its gradient's norm (a distance to its zero set, to first
    order) and its gradient, by central differences: one more equation for the solver."""

    def extra(v, free):
        h = 1e-6
        base = cond(v)
        grad = []
        for j in free:
            plus, minus = dict(v), dict(v)
            plus[j] += h
            minus[j] -= h
            grad.append((cond(plus) - cond(minus)) / (2 * h))
        g = np.array(grad)
        scale = max(float(np.linalg.norm(g)), 1e-300)
        return np.array([base / scale]), (g / scale)[None, :]

    return extra


#: (robot, mechanism, whether the search must find >= 10 singular configurations).
#: cassie_like's knee has no singular configuration at all: certified below
#: (test_cassie_knee_has_no_singular_configuration); there >= 40 regular ones must agree.
CASES = [
    ("5bar_linkage", "r_5bar_linkage", True),
    ("5bar_linkage_iso3d", "r_5bar_linkage_iso3d", True),
    ("cassie_like", "cassie_like_closedloop1_B", True),
    ("talos_like", "talos_like", True),
    ("digit_like", "digit_like_closedloop1_B", True),
    ("digit_like", "digit_like_closedloop2_B", True),
    ("digit_like_2legs_6D", "digit_like_2legs_6D_closedloop6_B", True),
    ("digit_like_2legs_6D", "digit_like_2legs_6D_closedloop2_B", True),
    ("cassie_like", "cassie_like_closedloop2_A", False),
    ("digit_like_2legs_6D", "digit_like_2legs_6D_closedloop1_B", True),
    ("5bar_linkage_iso6d", "r_5bar_linkage_iso6d", True),
]


@pytest.mark.slow
def test_cassie_knee_has_no_singular_configuration():
    """The knee four-bar of cassie_like, driven at its crank, never reaches a dead point: over
    the whole torus of its two joint angles, interval enclosures prove every box free (the
    condition's factors, essential and leg, exclude 0 there, or the loop closure does), so no
    configuration on the closure is singular -- which is why the pinocchio search finds none."""
    import math

    imp = read_urdf(ROBOTS / "cassie_like" / "robot.urdf", ROBOTS / "cassie_like" / "robot.yaml")
    (im,) = [m for m in imp.mechanisms if m.name == "cassie_like_closedloop2_A"]
    an = gasing.analyze(im.mechanism)
    box = {v.name: (-math.pi, math.pi) for v in im.mechanism.variables}
    cert = an.certify(box, depth=30, kinds=("essential", "leg"))
    assert cert.status == "free" and not cert.singular and not cert.undecided
    assert cert.fractions["free"] == 1.0


@pytest.mark.slow
@pytest.mark.parametrize("robot, name, reaches_singular", CASES)
def test_verdicts_agree_with_pinocchio(robot, name, reaches_singular):
    imp = read_urdf(ROBOTS / robot / "robot.urdf", ROBOTS / robot / "robot.yaml")
    (im,) = [m for m in imp.mechanisms if m.name == name]
    an = gasing.analyze(im.mechanism)
    loop = PinLoop(robot, im)
    rng = np.random.default_rng(17)
    zero = loop.solve({j: 0.0 for j in loop.names}, loop.names, iterations=400)  # the nearest assembled pose
    assert zero is not None
    rank = loop.generic_rank(zero)
    cond = _condition(an, im)

    # regular: actuated joints moved at random, the passive ones solved by pinocchio
    regular, starts = [], []
    target = 30 if reaches_singular else 40
    while len(regular) < target and len(starts) < 400:
        v = dict(zero)
        for j in loop.active:
            v[j] += rng.uniform(-0.5, 0.5)
        v = loop.solve(v, loop.passive)
        starts.append(v)
        if v is None:
            continue
        ratio = loop.ratio(v, rank)
        if ratio < 1e-4:  # near a singularity: kept for the singular search below
            continue
        verdict = an.evaluate(im.configuration(v))["singular"]
        assert not verdict, (robot, v, ratio)
        regular.append(v)
    assert len(regular) >= 10 if reaches_singular else len(regular) >= 40

    # singular: gasing's condition solved together with pinocchio's closures. Along the curve
    # where one passive joint moves (the other actuated joints fixed, the remaining one free),
    # every sign change of the condition is bisected to a point of the singular set.
    fixed = loop.active[:-1]
    singular: list[dict] = []

    def accept(w):
        if any(max(abs(w[j] - u[j]) for j in loop.names) < 1e-6 for u in singular):
            return
        ratio = loop.ratio(w, rank)
        assert ratio < RANK_TOL, (robot, w, ratio)  # pinocchio: rank loss on gasing's singular set
        assert an.evaluate(im.configuration(w))["singular"], (robot, w)
        singular.append(w)

    used = {j for terms in im.variables.values() for j, _ in terms}
    for base in regular:
        if len(singular) >= 12:
            break
        for param in sorted(loop.passive, key=lambda j: (j not in used, j)):
            free = [j for j in loop.names if j not in fixed and j != param]
            found = _sign_changes(loop, base, param, free, cond)
            for w in found:
                accept(w)
            if found:
                break
    # and Newton on the closures with the condition as one more equation, every joint free (the
    # drives too: a dead point can need both motors moved), from perturbed regular configurations
    free = list(loop.names)
    tries = 0
    while len(singular) < 12 and tries < (60 if reaches_singular else 15):
        start = dict(regular[tries % len(regular)])
        tries += 1
        for j in loop.names:
            start[j] += rng.normal(0, 0.3)
        w = loop.solve(start, free, _normalised(cond), iterations=200)
        if w is not None:
            accept(w)
    if reaches_singular:
        assert len(singular) >= 10, (robot, len(singular))
    assert len(regular) + len(singular) >= 40


# -- the Delta: two parallelograms coupling a five-bar ------------------------------------------
#: The Delta's rods are 4 to 6 cm long: pinocchio's translation rows in units of 5 cm.
DELTA_LENGTH = 0.05


@pytest.fixture(scope="module")
def delta():
    imp = read_urdf(ROBOTS / "robot_delta" / "robot.urdf", ROBOTS / "robot_delta" / "robot.yaml")
    (im,) = imp.mechanisms
    an = gasing.analyze(im.mechanism)
    loop = PinLoop("robot_delta", im, length=DELTA_LENGTH)
    zero = loop.solve({j: 0.0 for j in loop.names}, loop.names, iterations=400)
    assert zero is not None
    # pinocchio's assembled pose is on the parallelograms' branch the import models: the links
    # it names keep their relative orientation while the motors turn (checked below)
    loop.keep_branch(zero)
    return im, an, loop, zero, loop.generic_rank(zero), _condition(an, im)


def _equation(im, expr):
    """A gasing expression (a flat parallelogram's) as a function of URDF joint values."""
    import sympy as sp

    order = [v.name for v in im.mechanism.variables]
    f = sp.lambdify([gasing.symbol(n) for n in order], expr, "numpy")

    def value(joint_values):
        cfg = im.configuration(joint_values)
        return float(f(*[cfg[n] for n in order]))

    return value


def _distinct(found, w, names):
    return all(max(abs(w[j] - u[j]) for j in names) > 1e-6 for u in found)


@pytest.mark.slow
def test_delta_verdicts_agree_with_pinocchio(delta):
    """robot_delta: regular where pinocchio has full rank; on gasing's singular set (the
    five-bar's distal rods parallel: the two elbows meet) pinocchio loses rank; and where a
    parallelogram is flat (the import's internal singular sets) pinocchio loses rank too."""
    im, an, loop, zero, rank, cond = delta
    assert rank == 9  # three planar closures: 9 independent rows in the 12 passive joints
    rng = np.random.default_rng(7)
    regular: list[dict] = []
    while len(regular) < 30:
        v = dict(zero)
        for j in loop.active:
            v[j] += rng.uniform(-0.6, 0.6)
        v = loop.solve(v, loop.passive)
        if v is None or loop.ratio(v, rank) < 1e-4:  # near a singularity: the searches below find those
            continue
        cfg = im.configuration(v)
        assert not an.evaluate(cfg)["singular"] and not im.internal_singular(cfg), v
        regular.append(v)
    # gasing's condition solved with pinocchio's closures (every joint free) from scattered starts
    singular: list[dict] = []
    tries = 0
    while len(singular) < 12 and tries < 40:
        tries += 1
        start = {j: x + rng.normal(0, 0.3) for j, x in zero.items()}
        w = loop.solve(start, loop.names, _normalised(cond), iterations=150)
        if w is None or not _distinct(singular, w, loop.names):
            continue
        assert loop.ratio(w, rank) < RANK_TOL, w  # pinocchio: rank loss on gasing's singular set
        assert an.evaluate(im.configuration(w))["singular"], w
        singular.append(w)
    assert len(singular) >= 10 and len(regular) + len(singular) >= 40
    # the flat parallelograms: singular for pinocchio, and said so by the import
    assert len(im.internal) == 2
    flat = 0
    for label, expr, _ in im.internal:
        for _ in range(2):
            start = {j: x + rng.normal(0, 0.3) for j, x in zero.items()}
            free = [j for j in loop.names if j != "mot1_rod1"]
            w = loop.solve(start, free, _normalised(_equation(im, expr)), iterations=150)
            if w is None:
                continue
            assert loop.ratio(w, rank) < RANK_TOL, (label, w)
            assert label in im.internal_singular(im.configuration(w)), (label, w)
            flat += 1
    assert flat >= 2


# -- wl16_like: a Gough-Stewart ankle, six S-P-S legs, the foot's pose free ------------------------
#: wl16's legs are about a metre long: pinocchio's translation rows in units of 30 cm.
WL16_LENGTH = 0.3


@pytest.mark.slow
def test_wl16_verdicts_agree_with_pinocchio():
    """wl16_like imports as a free pose (the foot's x, y, z and Euler angles), computed from
    the URDF joints. With the six sliders locked, pinocchio's five welds leave the passive
    joints only the six rods' idle spins (generic rank 30 of 36); the foot gains a motion where
    the rank drops. Regular configurations: the sliders moved at random, pinocchio solving the
    rest; there gasing says regular, and gasing's slider screws lie along pinocchio's slider
    axes (the pose and its convention checked directly). Singular ones: gasing's condition
    solved together with pinocchio's closures (every joint free), where pinocchio must lose rank."""
    imp = read_urdf(ROBOTS / "wl16_like" / "robot.urdf", ROBOTS / "wl16_like" / "robot.yaml")
    (im,) = imp.mechanisms
    an = gasing.analyze(im.mechanism)
    loop = PinLoop("wl16_like", im, length=WL16_LENGTH)
    assert len(loop.active) == 6 and len(loop.passive) == 36
    zero = loop.solve({j: 0.0 for j in loop.names}, loop.names, iterations=400)
    assert zero is not None
    rank = loop.generic_rank(zero)
    assert rank == 30
    cond = _condition(an, im)
    rng = np.random.default_rng(16)
    regular: list[dict] = []
    tries = 0
    while len(regular) < 30 and tries < 100:
        tries += 1
        v = dict(zero)
        for j in loop.active:
            v[j] += rng.uniform(-0.04, 0.04)
        v = loop.solve(v, loop.passive)
        if v is None or loop.ratio(v, rank) < 1e-4:
            continue
        cfg = im.configuration(v)
        assert not an.evaluate(cfg)["singular"], v
        screws = an.screws_at(cfg)
        q = loop.q_of(v)
        pin.forwardKinematics(loop.model, loop.data, q)
        for leg in im.mechanism.legs:
            slider = leg.joints[1].name
            axis = loop.data.oMi[loop.model.getJointId(slider)].rotation @ np.array([0.0, 0.0, 1.0])
            s = screws[leg.name][slider]
            assert np.allclose(s[:3], 0) and np.linalg.norm(np.cross(s[3:] / np.linalg.norm(s[3:]), axis)) < 1e-9
        regular.append(v)
    assert len(regular) >= 25
    singular: list[dict] = []
    tries = 0
    while len(singular) < 12 and tries < 30:
        start = {j: x + rng.normal(0, 0.05 if j in loop.active else 0.3) for j, x in regular[tries % len(regular)].items()}
        tries += 1
        w = loop.solve(start, loop.names, _normalised(cond), iterations=150)
        if w is None or not _distinct(singular, w, loop.names):
            continue
        assert loop.ratio(w, rank) < RANK_TOL, w  # pinocchio: rank loss on gasing's singular set
        assert an.evaluate(im.configuration(w))["singular"], w
        singular.append(w)
    assert len(singular) >= 10 and len(regular) + len(singular) >= 40
