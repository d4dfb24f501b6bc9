"""Comparison of gasing's singularity verdict with parroblib's Maple inverse Jacobians.

Shared by tests/test_parroblib_jinv.py (a seeded sample) and benchmarks/parroblib_maple.py (every
``*_Jinv.m`` robot that can be built). What is compared, at assembled configurations of gasing's
mechanism of the robot (:func:`gasing.batch.assembled`):

* **gasing's verdict at the configuration**, from gasing's own screws (numeric Eq. 15: the rank of
  the legs' stacked passive duals, :mod:`gasing.singularity.architecture`): ``loss`` = the
  platform twists every leg makes with its drives locked (0: regular); ``intended`` = the part of
  them inside the class's intended motion (an actuation singularity the inverse Jacobian sees);
  ``loss > intended`` is a constraint singularity (the platform gains a motion outside its
  class), which Maple's Jinv — an inverse Jacobian *within* the intended motion — does not see.
* **Maple's Jinv** evaluated with :func:`gasing.importers.parroblib_jinv.inputs`: singular when
  its Hadamard ratio ``|det J| / Π ‖row‖`` is below 1e-6.
* **The matrix itself**: Jinv also equals, entry by entry, the actuated joint rates gasing's
  leg screws need for the unit platform velocities (:func:`gasing_jinv`), which checks the input
  mapping far more sharply than a rank (``mismatch`` = max relative difference).

A configuration is *singular* for gasing when ``intended >= 1`` (then Jinv must be singular),
*regular* when ``loss == 0`` (then Jinv must be regular), *constraint-only* when
``loss >= 1 and intended == 0`` (counted apart: Jinv regular there is no disagreement, and is
reported). Singular configurations are found by solving the closures together with
``det(gasing_jinv) / Π ‖row‖ = 0`` from random starts (the search only proposes the point: the
verdict at it is the rank computation above); regular ones are random assemblies.
"""

from __future__ import annotations

import math
import random
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from gasing.batch import assemble_random, screws_at
from gasing.errors import GasingError
from gasing.importers import maple, parroblib, parroblib_jinv
from gasing.singularity.architecture import ASSEMBLY_TOL, _losses, _Model

#: Hadamard ratio below which a Maple inverse Jacobian counts as singular.
HADAMARD_TOL = 1e-6
DEBUG = False


def hadamard(J: np.ndarray) -> float:
    """|det J| over the product of its rows' norms: 0 singular, 1 orthogonal rows."""
    norms = np.linalg.norm(J, axis=1)
    if not np.all(norms > 0):
        return 0.0
    return abs(float(np.linalg.det(J))) / float(np.prod(norms))


def platform_twists(built: parroblib.Built, config: dict, planar: bool) -> list[np.ndarray]:
    """The unit platform velocities of the class in G6 (ω; v_O) coordinates: translations
    (0; e_k), rotations about the base axes through the platform origin p, (e_k; p × e_k);
    for a planar mechanism in gasing's planar coordinates (ω_z; v_Ox, v_Oy)."""
    by_name = {str(k): float(v) for k, v in config.items()}
    p = np.array([by_name.get(c, 0.0) for c in ("x", "y", "z")])
    out = []
    for s in built.pose:
        name = str(s)
        t = np.zeros(6)
        if name in ("x", "y", "z"):
            t[3 + "xyz".index(name)] = 1.0
        else:
            e = np.zeros(3)
            e["xyz".index(name[-1])] = 1.0
            t[:3] = e
            t[3:] = np.cross(p, e)
        out.append(t[[2, 3, 4]] if planar else t)
    return out


def gasing_jinv(model: _Model, v: np.ndarray, built: parroblib.Built, config: dict) -> tuple[np.ndarray, float]:
    """The actuated joint rates of every leg (rows) for each unit platform velocity (columns),
    from gasing's leg screws at the configuration (least squares per leg), and the largest
    relative residual of those solves (0 when every leg makes every intended velocity)."""
    legs, _ = screws_at(model, v)
    planar = len(legs[0][1][0][1]) == 3
    twists = platform_twists(built, config, planar)
    rows, worst = [], 0.0
    for (_, screws), act in zip(legs, built.robot.actuation):
        S = np.array([s for role, s in screws if role != "dummy"]).T  # columns: joints in order
        T = np.array(twists).T
        qd, *_ = np.linalg.lstsq(S, T, rcond=None)
        worst = max(worst, float(np.linalg.norm(S @ qd - T) / max(np.linalg.norm(T), 1.0)))
        rows.append(qd[act[0] - 1])
    return np.array(rows), worst


@dataclass
class Result:
    """One robot's comparison."""

    name: str
    dof_class: str
    singular: int = 0  # gasing intended-singular configurations, Jinv singular there
    regular: int = 0  # gasing-regular configurations, Jinv regular there
    constraint_only: int = 0  # gasing constraint-singular outside the intended motion
    constraint_jinv_singular: int = 0  # ... of which Jinv was singular too
    disagreements: list[str] = field(default_factory=list)
    skipped: str = ""
    mismatch: float = 0.0  # max relative difference Maple Jinv vs gasing's rates
    seconds: float = 0.0
    seed: str = ""
    leg_singular: int = 0
    derived_checked: int = 0  # configurations where gasing's derived condition was evaluated too
    mobility_wrong: int = 0  # configurations where gasing's legs cannot make an intended platform motion
    notes: list[str] = field(default_factory=list)  # constraint-only configurations where Jinv is singular


def jinv_path(data: Path, name: str) -> Path | None:
    """The robot's shipped ``*_Jinv.m`` in a data directory, if any."""
    hits = sorted((Path(data) / "robsynth-parroblib").glob(f"sym_*/*/hd_*/{name}_Jinv.m"))
    return hits[0] if hits else None


def _built(name: str, data: Path, budget: float = 180.0) -> tuple[Any, str, str, Any, Any]:
    """The robot built and assembled at the first draw that assembles (the seeds of
    gasing.batch: the name, then NAME#1..#4, odd ones with short links)."""
    robot = parroblib.read_robot(name, data)
    t0 = time.monotonic()
    for k in range(5):
        if time.monotonic() - t0 > budget:
            return None, "", f"no assembly found at {k} parameter draws within {budget:.0f} s", None, None
        seed = name if k == 0 else f"{name}#{k}"
        b = parroblib.build(robot, seed=seed, short_links=bool(k % 2))
        model = _Model(b.mechanism)
        v = assemble_random(model, random.Random(f"jinv-probe:{seed}"), tries=6)
        if v is not None:
            return b, seed, "", model, v
    return None, "", "no assembly found at 5 parameter draws", None, None


def _fd_jacobian(f, v: np.ndarray, r0: np.ndarray, h: float = 1e-7) -> np.ndarray:
    cols = []
    for i in range(len(v)):
        w = v.copy()
        w[i] += h
        cols.append((f(w) - r0) / h)
    return np.array(cols).T


def _project(model: _Model, v: np.ndarray, iterations: int = 25) -> np.ndarray | None:
    """The nearest point on the loop closures (Gauss-Newton, minimal-norm steps) or None."""
    w = v.copy()
    for _ in range(iterations):
        r = model.residual(w)
        if not np.all(np.isfinite(r)):
            return None
        if float(np.linalg.norm(r)) < ASSEMBLY_TOL:
            return w
        J = _fd_jacobian(model.residual, w, r)
        w = w - np.linalg.lstsq(J, r, rcond=None)[0]
    r = model.residual(w)
    return w if float(np.linalg.norm(r)) < ASSEMBLY_TOL else None


def _tangent(model: _Model, v: np.ndarray, rng: np.random.Generator) -> np.ndarray | None:
    """A random unit direction tangent to the closures at v."""
    r = model.residual(v)
    J = _fd_jacobian(model.residual, v, r)
    _, sv, vt = np.linalg.svd(J)
    k = int(np.sum(sv > 1e-7 * sv[0])) if sv.size and sv[0] > 0 else 0
    null = vt[k:]
    if null.shape[0] == 0:
        return None
    d = rng.standard_normal(null.shape[0]) @ null
    return d / np.linalg.norm(d)


def compare(name: str, data: Path, want: int = 10, budget: float = 240.0, starts: int = 4, steps: int = 30,
            step: float = 0.3, derive: bool = False) -> Result:
    """Compare at ``want`` singular and ``want`` regular (or constraint-only) configurations.

    From ``starts`` random assemblies (:func:`gasing.batch.assembled`), walks of ``steps``
    steps along random tangent directions of the closures (each point projected back onto them):
    every point is a configuration to compare; where the signed ratio
    ``det(gasing_jinv) / Π ‖row‖`` changes sign between two points, the root between them
    (regula falsi, each trial projected onto the closures) is a candidate singular
    configuration. At every configuration the verdict is gasing's (module docstring)."""
    t0 = time.monotonic()
    path = jinv_path(data, name)
    res = Result(name, "")
    if path is None:
        res.skipped = "no *_Jinv.m"
        return res
    try:
        robot = parroblib.read_robot(name, data)
        res.dof_class = robot.dof_class
        built, res.seed, why, model, first = _built(name, data)
        if built is None:
            res.skipped = why
            res.seconds = time.monotonic() - t0
            return res
        jinv = maple.read_function(path)
    except GasingError as err:
        res.skipped = str(err).splitlines()[0][:200]
        res.seconds = time.monotonic() - t0
        return res
    symbols = model.variables
    analysis = None
    if derive:
        import gasing

        analysis = gasing.analyze(built.mechanism, numeric=True)
    arng = random.Random(f"jinv:{res.seed}")
    rng = np.random.default_rng([ord(c) for c in res.seed])

    def cfg_of(v: np.ndarray) -> dict:
        return {s: float(x) for s, x in zip(symbols, v)}

    def f(v: np.ndarray) -> float:
        J, _ = gasing_jinv(model, v, built, cfg_of(v))
        norms = np.linalg.norm(J, axis=1)
        if not (np.all(np.isfinite(J)) and np.all(norms > 0)):
            return math.nan
        return float(np.linalg.det(J)) / float(np.prod(norms))

    def judge(v: np.ndarray, tag: str) -> None:
        cfg = cfg_of(v)
        legs, _ = screws_at(model, v)
        for _, sc in legs:
            S = np.array([s for r, s in sc if r != "dummy"])
            if np.linalg.svd(S, compute_uv=False)[-1] < 1e-9 * np.linalg.norm(S):
                res.leg_singular += 1
                return
        J = np.asarray(jinv.evaluate(**parroblib_jinv.inputs(built, path, cfg)), dtype=float)
        if not np.all(np.isfinite(J)):
            res.leg_singular += 1
            return
        loss, intended, mobility = _losses(model, v)
        G, resid = gasing_jinv(model, v, built, cfg)
        scale = max(float(np.max(np.abs(G))), 1e-12)
        res.mismatch = max(res.mismatch, float(np.max(np.abs(J - G))) / scale)
        h = hadamard(J)
        where = f"{name} ({res.seed}) {tag}"
        if analysis is not None:
            ev = analysis.evaluate({str(s): x for s, x in cfg.items()})
            res.derived_checked += 1
            if bool(ev["singular"]) != bool(loss) or (bool(loss) and not intended and not ev["constraint_singular"]):
                res.disagreements.append(f"{where}: derived condition says singular={ev['singular']}, constraint "
                                         f"singular={ev['constraint_singular']}; numeric rank loss {loss}, intended {intended}")
        if not mobility or resid > 1e-8:
            # gasing's mechanism cannot make the class's motion: no inverse Jacobian to compare
            res.mobility_wrong += 1
            if res.mobility_wrong == 1:
                res.disagreements.append(f"{where}: gasing's legs cannot make an intended platform motion "
                                         f"(least-squares residual {resid:.1e}; mobility {'ok' if mobility else 'wrong'})")
        elif intended and intended >= 1:
            if h < HADAMARD_TOL:
                res.singular += 1
            else:
                res.disagreements.append(f"{where}: gasing intended rank loss {intended}, Maple Hadamard {h:.2e}")
        elif loss == 0:
            if h > HADAMARD_TOL:
                res.regular += 1
            else:
                res.disagreements.append(f"{where}: gasing regular, Maple Hadamard {h:.2e}")
        else:
            res.constraint_only += 1
            if h < HADAMARD_TOL:
                res.constraint_jinv_singular += 1
                res.notes.append(f"{where}: rank loss {loss}, intended {intended}; Maple Hadamard {h:.1e}, "
                                 f"gasing's actuated rates Hadamard {hadamard(G):.1e}")

    def root(va: np.ndarray, fa: float, vb: np.ndarray, fb: float) -> np.ndarray | None:
        """A point on the closures and on f = 0 near the bracket (from the chord's
        linear-interpolation point, see :func:`newton`)."""
        s = fa / (fa - fb)
        w = _project(model, va + s * (vb - va))
        return None if w is None else newton(w)

    def newton(w: np.ndarray) -> np.ndarray | None:
        """Damped Gauss-Newton (Levenberg-Marquardt) on (closures, f) = 0 from w."""

        def F(x: np.ndarray) -> np.ndarray:
            return np.concatenate([model.residual(x), [f(x)]])

        r = F(w)
        lam = 1e-3
        for _ in range(25):
            if not np.all(np.isfinite(r)):
                return None
            norm = float(np.linalg.norm(r))
            if norm < ASSEMBLY_TOL:
                return w
            J = _fd_jacobian(F, w, r)
            JtJ, g = J.T @ J, J.T @ r
            while lam < 1e8:
                x = w - np.linalg.solve(JtJ + lam * np.eye(len(w)), g)
                rx = F(x)
                if np.all(np.isfinite(rx)) and float(np.linalg.norm(rx)) < norm:
                    w, r, lam = x, rx, max(lam / 10, 1e-12)
                    break
                lam *= 10
            else:
                break
        if DEBUG:
            print("root failed", float(np.linalg.norm(r)))
        return None

    def done() -> bool:
        return (res.singular >= want and res.regular + res.constraint_only >= want) or res.mobility_wrong >= 3

    for k in range(starts * 3):
        if done() or time.monotonic() - t0 > budget:
            break
        v = first if k == 0 else assemble_random(model, arng, tries=4)
        if v is None:
            continue
        fv = f(v)
        judge(v, f"start {k}")
        d = _tangent(model, v, rng)
        best = (abs(fv), v) if math.isfinite(fv) else (math.inf, v)
        for j in range(steps):
            if done() or time.monotonic() - t0 > budget or d is None:
                break
            w = _project(model, v + step * d)
            if w is None:
                d = _tangent(model, v, rng)
                continue
            fw = f(w)
            if res.regular + res.constraint_only < want:
                judge(w, f"walk {k}.{j}")
            if res.singular < want and math.isfinite(fv) and math.isfinite(fw) and (fv > 0) != (fw > 0):
                r = root(v, fv, w, fw)
                if r is not None:
                    judge(r, f"root {k}.{j}")
            elif res.singular < want and j % 3 == 2 and k >= 1 and math.isfinite(fw) and abs(fw) < 0.1:
                # no sign change met on this walk: Gauss-Newton to f = 0 from the walk's point
                r = newton(w)
                if r is not None:
                    judge(r, f"newton {k}.{j}")
            nd = _tangent(model, w, rng)
            if nd is not None and d is not None:  # keep walking forward, with a random turn
                nd = nd if float(nd @ d) >= 0 else -nd
                d = (nd + d) / np.linalg.norm(nd + d)
            v, fv = w, fw
            if math.isfinite(fw) and abs(fw) < best[0]:
                best = (abs(fw), w)
        if res.singular < want and not done() and time.monotonic() - t0 <= budget:
            # the walk met too few sign changes: Gauss-Newton to f = 0 from its most nearly singular point
            r = newton(best[1])
            if r is not None:
                judge(r, f"newton {k}")
    if res.mobility_wrong >= 3:
        res.skipped = "gasing's mechanism cannot make the intended motion (mobility wrong)"
    elif not done() and not res.skipped:
        res.skipped = "fewer configurations than wanted" + (f" within {budget:.0f} s"
                                                            if time.monotonic() - t0 > budget else "")
    res.seconds = time.monotonic() - t0
    return res


def short(x: float) -> str:
    return f"{x:.1e}" if x and (x < 1e-3 or x > 1e3) else f"{x:.3g}"


__all__ = ["HADAMARD_TOL", "hadamard", "gasing_jinv", "platform_twists", "Result", "compare", "jinv_path",
           "short"]
