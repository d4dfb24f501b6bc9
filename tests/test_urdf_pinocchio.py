"""gasing's verdicts on imported URDF robots against pinocchio's constraint Jacobian.

pinocchio (a library nobody here wrote) reads the same robot.urdf, unsnapped. At
configurations on the loop closures (solved with pinocchio's own kinematics), the actuated
joints locked, the mechanism is singular where the closure constraint's Jacobian in the
passive joints loses rank below its generic rank. gasing must say the same: regular where
pinocchio has full rank, singular on gasing's singular set (found by solving gasing's
condition together with pinocchio's closures), where pinocchio must show the rank loss.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

import gasing
from gasing.importers.urdf import read_urdf

pin = pytest.importorskip("pinocchio")

ROBOTS = Path(__file__).parent / "data" / "example-parallel-robots" / "robots"
#: Rank loss relative to the largest singular value (pinocchio side).
RANK_TOL = 1e-6


def _parent_joint(frame) -> int:
    """A frame's joint: ``parentJoint`` since pinocchio 3, ``parent`` in 2.x (CI's oldest)."""
    return frame.parentJoint if hasattr(frame, "parentJoint") else frame.parent


def _parent_frame(frame) -> int:
    """A frame's parent frame: ``parentFrame`` since pinocchio 3, ``previousFrame`` in 2.x."""
    return frame.parentFrame if hasattr(frame, "parentFrame") else frame.previousFrame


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

    def advance(self, v: dict[str, float], free: list[str], step: np.ndarray) -> None:
        """Move the joints ``free`` of ``v`` by ``step`` (one entry per joint velocity)."""
        for j, d in zip(free, step):
            v[j] += d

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
            self.advance(v, free, step)
        r, _ = self.residual_jacobian(v)
        return v if np.linalg.norm(r) < 1e-10 and (extra is None or np.linalg.norm(extra(v, free)[0]) < 1e-10) else None


# -- the yaml's joint replacements, in pinocchio -------------------------------------------------
#: pinocchio's revolute joint about one axis of its own frame, by letter.
AXIS_JOINTS = {"X": pin.JointModelRX, "Y": pin.JointModelRY, "Z": pin.JointModelRZ}


def replaced_model(robot: str):
    """pinocchio's model of ``robot.urdf`` with ``robot.yaml``'s joint replacements applied, as
    the collection's own loader reads its ``joint_name`` / ``joint_type`` keys: the URDF joint
    named ``joint_name[i]`` becomes, in its own joint frame (the URDF axis no longer counts),
    ``SPHERICAL``: a pinocchio spherical joint; ``UJOINT_AB``: a revolute about the frame's A axis
    (named ``<joint>_A``) carrying one about the B axis of the frame it turns (``<joint>_B``, at
    the same origin), the child body and frames on the second; ``FIXED``: the joint locked at 0
    (``pin.buildReducedModel`` merges its bodies). Built from the two files alone, with
    pinocchio's URDF parser and model API: nothing of gasing's import goes in."""
    import yaml  # type: ignore[import-untyped]

    folder = ROBOTS / robot
    data = yaml.safe_load((folder / "robot.yaml").read_text())
    kinds = dict(zip(data.get("joint_name", []), data.get("joint_type", [])))
    urdf = pin.buildModelFromUrdf(str(folder / "robot.urdf"))
    assert set(kinds) <= set(urdf.names), sorted(set(kinds) - set(urdf.names))
    model = pin.Model()
    model.name = urdf.name
    carrier = {0: 0}  # URDF model's joint -> the new joint its children hang from
    lock = []
    for i in range(1, urdf.njoints):
        name, parent, place = urdf.names[i], carrier[urdf.parents[i]], urdf.jointPlacements[i]
        kind = str(kinds.get(name, "")).upper()
        if kind == "SPHERICAL":
            jid = model.addJoint(parent, pin.JointModelSpherical(), place, name)
        elif kind.startswith("UJOINT_"):
            a, b = kind[-2], kind[-1]
            first = model.addJoint(parent, AXIS_JOINTS[a](), place, f"{name}_{a}")
            jid = model.addJoint(first, AXIS_JOINTS[b](), pin.SE3.Identity(), f"{name}_{b}")
        else:
            assert kind in ("", "FIXED"), kind
            jid = model.addJoint(parent, urdf.joints[i], place, name)
            if kind == "FIXED":
                lock.append(jid)
        model.appendBodyToJoint(jid, urdf.inertias[i], pin.SE3.Identity())
        carrier[i] = jid
    frame_of = {0: 0}
    for k in range(1, urdf.nframes):
        f = urdf.frames[k]
        frame_of[k] = model.addFrame(
            pin.Frame(f.name, carrier[_parent_joint(f)], frame_of[_parent_frame(f)], f.placement, f.type), False
        )
    if lock:
        model = pin.buildReducedModel(model, lock, pin.neutral(model))
    return model


class ReplacedLoop(PinLoop):
    """A loop group in pinocchio's model with the yaml's replacements (:func:`replaced_model`).

    The group's joints are pinocchio's: those on the tree paths between the two frames of each
    closure (one support but not the other). A spherical joint enters as three coordinates
    ``<joint>[0..2]``, its rotation vector (the rotation is exp of it); its Jacobian columns are
    pinocchio's, its angular velocity in its own frame, and a step turns it by exp of the step."""

    def __init__(self, robot: str, imported, length: float = 1.0):
        import yaml  # type: ignore[import-untyped]

        self.length = length
        self.branch_rows = False
        self.model = replaced_model(robot)
        self.data = self.model.createData()
        self.imp = imported
        self.frames = [(self.model.getFrameId(a), self.model.getFrameId(b), kind) for a, b, kind in imported.closures]
        joints: set[int] = set()
        for fa, fb, _ in self.frames:
            sa = set(self.model.supports[_parent_joint(self.model.frames[fa])])
            sb = set(self.model.supports[_parent_joint(self.model.frames[fb])])
            joints |= sa ^ sb
        self.index: dict[str, tuple[int | None, int]] = {}
        self.spheres: dict[str, tuple[str, str, str]] = {}
        for jid in sorted(joints):
            jm, name = self.model.joints[jid], self.model.names[jid]
            if jm.nv == 1:
                assert jm.nq == 1, name
                self.index[name] = (jm.idx_q, jm.idx_v)
            else:
                assert jm.shortname() == "JointModelSpherical", (name, jm.shortname())
                dofs = tuple(f"{name}[{k}]" for k in range(3))
                for k, d in enumerate(dofs):
                    self.index[d] = (None, jm.idx_v + k)
                self.spheres[name] = dofs
        self.names = sorted(self.index)
        motors = yaml.safe_load((ROBOTS / robot / "robot.yaml").read_text())["name_mot"]
        self.active = [j for j in self.names if j in motors]
        self.passive = [j for j in self.names if j not in motors]

    def q_of(self, values: dict[str, float]) -> np.ndarray:
        q = pin.neutral(self.model)
        for j, (iq, _) in self.index.items():
            if iq is not None:
                q[iq] = values[j]
        for name, dofs in self.spheres.items():
            jm = self.model.joints[self.model.getJointId(name)]
            rot = pin.exp3(np.array([values[d] for d in dofs]))
            q[jm.idx_q : jm.idx_q + 4] = pin.Quaternion(rot).coeffs()  # x, y, z, w: pinocchio's order
        return q

    def advance(self, v: dict[str, float], free: list[str], step: np.ndarray) -> None:
        turn: dict[str, np.ndarray] = {}
        for j, d in zip(free, step):
            if self.index[j][0] is not None:
                v[j] += d
            else:
                name, k = j[:-3], int(j[-2])
                turn.setdefault(name, np.zeros(3))[k] = d
        for name, w in turn.items():
            dofs = self.spheres[name]
            rot = pin.exp3(np.array([v[d] for d in dofs])) @ pin.exp3(w)  # the velocity is in the joint's frame
            for d, x in zip(dofs, pin.log3(rot)):
                v[d] = float(x)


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
    _agree(robot, name, reaches_singular, PinLoop)


def _agree(robot, name, reaches_singular, make_loop, newton_tries=60, continuation_bases=None, wrap=False):
    """>= 40 closure configurations of one mechanism where gasing and pinocchio agree: regular
    ones (>= 30 tried) and, when ``reaches_singular``, >= 10 on gasing's singular set, found by
    continuation from the first ``continuation_bases`` regular ones (None: all, until 12 are
    found) and then by Newton from ``newton_tries`` perturbed ones. ``wrap``: singular
    configurations count as the same when their joint angles differ by multiples of 2 pi (to
    1e-3: Newton converges slowly on a rank-deficient set).
    Returns the counts (regular, singular)."""
    imp = read_urdf(ROBOTS / robot / "robot.urdf", ROBOTS / robot / "robot.yaml")
    (im,) = [m for m in imp.mechanisms if m.name == name]
    an = gasing.analyze(im.mechanism)
    loop = make_loop(robot, im)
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

    def gap(a, b):
        return abs(math.remainder(a - b, 2 * math.pi)) if wrap else abs(a - b)

    def accept(w):
        if any(max(gap(w[j], u[j]) for j in loop.names) < 1e-3 for u in singular):
            return
        ratio = loop.ratio(w, rank)
        assert ratio < RANK_TOL, (robot, w, ratio)  # pinocchio: rank loss on gasing's singular set
        assert an.evaluate(im.configuration(w))["singular"], (robot, w)
        singular.append(w)

    used = {j for terms in im.variables.values() for j, _ in terms}
    for base in regular[:continuation_bases]:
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
    while len(singular) < 12 and tries < (newton_tries if reaches_singular else min(newton_tries, 15)):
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
    return len(regular), len(singular)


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
    """Whether ``w`` differs from every configuration found by more than 1e-3 in some joint,
    angles compared modulo 2 pi (a slider's values differ by far less than pi)."""
    return all(max(abs(math.remainder(w[j] - u[j], 2 * math.pi)) for j in names) > 1e-3 for u in found)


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


# -- robots whose robot.yaml replaces URDF joints (SPHERICAL, UJOINT_AB, FIXED) ---------------------
#: Checked in pinocchio's model with the yaml's replacements (:func:`replaced_model`); every one
#: reaches its singular set (Newton on gasing's condition with pinocchio's closures finds it).
REPLACED = [
    ("battobot_6d", "battobot_6d_closedloop_ankle_right_1A"),
    ("battobot_6d", "battobot_6d_closedloop_ankle_left_1A"),
    *[("digit_like_2legs", f"digit_like_2legs_closedloop{k}_B") for k in (1, 2, 4, 6)],
    *[("digit_like_2legs_old", f"digit_like_2legs_old_closedloop{k}_B") for k in (1, 2, 4, 6)],
    *[("digit_like_2legs_6D", f"digit_like_2legs_6D_closedloop{k}_B") for k in (1, 2, 4, 6)],  # 1, 2, 6: also above, FIXED free
]


def test_replaced_model_follows_the_yaml():
    """The yaml's replacements in pinocchio's model: a SPHERICAL joint has 3 velocities, a
    UJOINT_AB is two revolutes about the joint frame's A and B axes at its origin, a FIXED joint
    is gone (its bodies merged); every other joint is the URDF's."""
    urdf = pin.buildModelFromUrdf(str(ROBOTS / "battobot_6d" / "robot.urdf"))
    model = replaced_model("battobot_6d")
    knee = model.getJointId("free_knee_left_Z")
    assert model.joints[knee].shortname() == "JointModelRZ" and model.jointPlacements[knee].isIdentity()
    first = model.parents[knee]
    assert model.names[first] == "free_knee_left_Y" and model.joints[first].shortname() == "JointModelRY"
    assert model.jointPlacements[first].isApprox(urdf.jointPlacements[urdf.getJointId("free_knee_left")])
    assert not model.existJointName("free_knee_left")
    sphere = model.joints[model.getJointId("transmission_knee_left")]
    assert sphere.shortname() == "JointModelSpherical" and sphere.nq == 4 and sphere.nv == 3
    assert model.nv == urdf.nv + 2 * 6 + 6  # 6 spheres (+2 velocities each), 6 universal joints (+1 each)
    fixed = replaced_model("digit_like_2legs_6D")
    urdf6 = pin.buildModelFromUrdf(str(ROBOTS / "digit_like_2legs_6D" / "robot.urdf"))
    assert fixed.nv == urdf6.nv - 6 and not fixed.existJointName("tarsus_toe_a_1/2_rev2")
    # the closures' frames stay where the URDF puts them (all joints at 0)
    d, d6 = fixed.createData(), urdf6.createData()
    pin.framesForwardKinematics(fixed, d, pin.neutral(fixed))
    pin.framesForwardKinematics(urdf6, d6, pin.neutral(urdf6))
    for k in range(1, 7):
        for end in "AB":
            f = f"closedloop{k}_{end}"
            assert d.oMf[fixed.getFrameId(f)].isApprox(d6.oMf[urdf6.getFrameId(f)])


@pytest.mark.slow
@pytest.mark.parametrize("robot, name", REPLACED)
def test_replaced_joints_verdicts_agree_with_pinocchio(robot, name):
    """As test_verdicts_agree_with_pinocchio, in pinocchio's model with the yaml's joint
    replacements; the singular configurations found by Newton alone (the continuation along one
    joint costs minutes in these 12- and 14-joint loops), counted distinct modulo 2 pi."""
    regular, singular = _agree(robot, name, True, ReplacedLoop, continuation_bases=0, wrap=True)
    assert regular >= 10 and singular >= 10 and regular + singular >= 40


@pytest.mark.slow
@pytest.mark.parametrize("side", ["left", "right"])
def test_battobot_knee_singular_points(side):
    """battobot_6d's knee is a one-dof loop (the knee motor drives it: R, U, S, R), so its
    singular set on the closure is a set of isolated points, not the >= 10 the others give:
    40 regular configurations agree with pinocchio, and Newton on gasing's condition with
    pinocchio's closures, from starts scattered over the whole joint torus, finds two ones
    distinct modulo 2 pi (by more than 0.01 rad: Newton converges slowly there), the U's second
    angle at +-pi/2 (cos of it is a factor of the condition), where pinocchio loses rank."""
    robot, name = "battobot_6d", f"battobot_6d_closedloop_knee_{side}_A"
    regular, _ = _agree(robot, name, False, ReplacedLoop, newton_tries=0, wrap=True)
    assert regular >= 40
    imp = read_urdf(ROBOTS / robot / "robot.urdf", ROBOTS / robot / "robot.yaml")
    (im,) = [m for m in imp.mechanisms if m.name == name]
    an = gasing.analyze(im.mechanism)
    loop = ReplacedLoop(robot, im)
    assert loop.active == [f"motor_knee_{side}"]
    zero = loop.solve({j: 0.0 for j in loop.names}, loop.names, iterations=400)
    assert zero is not None
    rank = loop.generic_rank(zero)
    cond = _condition(an, im)
    rng = np.random.default_rng(6)
    found: list[dict] = []
    for _ in range(80):
        if len(found) >= 2:
            break
        start = {j: rng.uniform(-math.pi, math.pi) for j in loop.names}
        w = loop.solve(start, loop.names, _normalised(cond), iterations=100)
        if w is None or any(max(abs(math.remainder(w[j] - u[j], 2 * math.pi)) for j in loop.names) < 1e-2 for u in found):
            continue
        assert loop.ratio(w, rank) < RANK_TOL, w  # pinocchio: rank loss on gasing's singular set
        assert an.evaluate(im.configuration(w))["singular"], w
        assert abs(math.cos(w[f"free_knee_{side}_Z"])) < 1e-6, w
        found.append(w)
    assert len(found) >= 2
