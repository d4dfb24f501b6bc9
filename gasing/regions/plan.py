"""Singularity-free path planning inside a box: waypoints through certified-free boxes.

:func:`plan_path` certifies the box (:func:`~gasing.regions.certify.certify`, deeper until a
path is found or ``max_depth``), joins the free sub-boxes that share a face into a graph,
and searches it breadth first from the box holding the start to the box holding the goal.
The path runs from the start through the centres of the shared faces to the goal: each of
its segments lies inside one closed free box, so the whole path is free by construction,
and :func:`~gasing.regions.path.check_path` then proves it again, independently (its
rigorous enclosures along the segments). The answer is

* ``"found"`` — the waypoints and that proof;
* ``"impossible"`` — the condition has rigorously opposite signs at the start and the goal:
  every path between them, in the box or not, crosses a singularity (the intermediate value
  theorem): they lie in different aspects;
* ``"undecided"`` — no path through the free boxes found at ``max_depth``. This is no proof
  that none exists: a singular box still has regular points, and undecided boxes are unknown.

Mechanisms with loop closures are refused (a segment between two configurations leaves the
closures).
"""

from __future__ import annotations

import time
from collections import deque
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from .boxes import resolve, targets
from .intervals import RegionError

if TYPE_CHECKING:
    from ..singularity.results import Results
    from .path import PathCheck

__all__ = ["plan_path", "PlannedPath", "PLAN_DEPTHS"]

#: Certification depths tried in turn.
PLAN_DEPTHS = (10, 13, 16, 19)


@dataclass(frozen=True, eq=False)
class PlannedPath:
    """The result of :func:`plan_path` (frozen; ``check`` is the independent path proof)."""

    status: str
    waypoints: tuple[dict[str, float], ...]
    reason: str
    depth: int
    boxes: int  # free boxes of the certification searched
    seconds: float
    box: dict[str, tuple[float, float]] = field(default_factory=dict)
    check: PathCheck | None = field(default=None, repr=False)

    @property
    def free(self) -> bool:
        """A path was found and proved free."""
        return self.status == "found"

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready."""
        return {"status": self.status, "reason": self.reason, "depth": self.depth, "boxes": self.boxes,
                "seconds": self.seconds, "box": {k: list(v) for k, v in self.box.items()},
                "waypoints": list(self.waypoints),
                "check": None if self.check is None else self.check.status}

    def to_csv(self) -> str:
        """The waypoints as CSV (a header of variable names; ``gasing path --waypoints`` reads it)."""
        if not self.waypoints:
            return ""
        names = list(self.waypoints[0])
        return "\n".join([",".join(names)] + [",".join(repr(w[n]) for n in names) for w in self.waypoints]) + "\n"

    def __repr__(self) -> str:
        return f"<PlannedPath {self.status}: {len(self.waypoints)} waypoints, depth {self.depth} ({self.reason})>"

    def plot(self, x: str, y: str, ax: Any = None) -> Any:
        """The waypoints on the (x, y) plane (matplotlib)."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(5, 5))
        ax.plot([w[x] for w in self.waypoints], [w[y] for w in self.waypoints], "b.-", label="planned path")
        if self.waypoints:
            ax.plot([self.waypoints[0][x]], [self.waypoints[0][y]], "go", label="start")
            ax.plot([self.waypoints[-1][x]], [self.waypoints[-1][y]], "rs", label="goal")
        ax.set_xlabel(x)
        ax.set_ylabel(y)
        ax.legend(loc="best", fontsize="small")
        return ax


def _neighbours(lo: np.ndarray, hi: np.ndarray, i: int, faces: list[tuple[dict[float, list[int]], dict[float, list[int]]]] | None = None) -> np.ndarray:
    """The boxes sharing a face (of positive (D-1)-volume) with box i (``faces``: per
    dimension, the boxes by their lower and by their upper bound, to look only at those
    that can touch box i)."""
    if faces is not None:
        cand = sorted({j for d, (by_lo, by_hi) in enumerate(faces)
                       for j in by_lo.get(float(hi[i, d]), []) + by_hi.get(float(lo[i, d]), [])})
        rows = np.array(cand, dtype=int)
        if not len(rows):
            return rows
        ok = _touching(lo[rows], hi[rows], lo[i], hi[i]) & (rows != i)
        return rows[ok]
    ok = _touching(lo, hi, lo[i], hi[i])
    ok[i] = False
    return np.flatnonzero(ok)


def _touching(lo: np.ndarray, hi: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Which boxes share a face of positive (D-1)-volume with the box [a, b]."""
    touch = (b == lo) | (a == hi)  # (N, D): touching along a dimension
    overlap = (a < hi) & (lo < b)  # strictly overlapping
    live = b > a
    n_touch = (touch & live).sum(1)
    n_overlap = (overlap | ~live).sum(1)
    return (n_touch == 1) & (n_overlap == lo.shape[1] - 1)


def _faces(lo: np.ndarray, hi: np.ndarray) -> list[tuple[dict[float, list[int]], dict[float, list[int]]]]:
    out = []
    for d in range(lo.shape[1]):
        by_lo: dict[float, list[int]] = {}
        by_hi: dict[float, list[int]] = {}
        for j, (u, v) in enumerate(zip(lo[:, d].tolist(), hi[:, d].tolist())):
            by_lo.setdefault(u, []).append(j)
            by_hi.setdefault(v, []).append(j)
        out.append((by_lo, by_hi))
    return out


def _containing(lo: np.ndarray, hi: np.ndarray, x: np.ndarray) -> np.ndarray:
    return np.flatnonzero(np.all((lo <= x) & (x <= hi), axis=1))


def _route(lo: np.ndarray, hi: np.ndarray, a: np.ndarray, b: np.ndarray) -> list[int] | None:
    """Breadth-first search through face-sharing free boxes from one holding a to one holding b."""
    starts, goals = _containing(lo, hi, a), set(_containing(lo, hi, b).tolist())
    if not len(starts) or not goals:
        return None
    parent = {int(s): -1 for s in starts}
    queue = deque(int(s) for s in starts)
    faces = _faces(lo, hi)
    while queue:
        i = queue.popleft()
        if i in goals:
            out = [i]
            while parent[out[-1]] >= 0:
                out.append(parent[out[-1]])
            return out[::-1]
        for j in _neighbours(lo, hi, i, faces):
            j = int(j)
            if j not in parent:
                parent[j] = i
                queue.append(j)
    return None


def plan_path(analysis: Results, start: Mapping[str, float], goal: Mapping[str, float], box: Mapping[str, Any],
              kinds: str | Iterable[str] = ("essential", "leg"), depths: Iterable[int] = PLAN_DEPTHS,
              max_boxes: int = 400_000, shortcut: bool = True) -> PlannedPath:
    """Waypoints from ``start`` to ``goal`` whose whole piecewise-linear path inside ``box`` is
    certified free of singularities (see the module docs).

    Parameters
    ----------
    start, goal : dict
        Configurations (every variable), inside the box.
    box : dict
        ``{name: (lo, hi)}`` for every variable: the workspace the path must stay in.
    kinds : sequence of str
        Kinds of singularity the free boxes avoid (the path proof checks the essential one).
    depths : sequence of int
        Certification depths tried in turn, until a path is found.
    shortcut : bool
        Drop waypoints whose neighbours can be joined directly by a path proved free.
    """
    from .certify import certify
    from .path import check_path

    t0 = time.perf_counter()
    if analysis.closures:
        raise RegionError(f"plan_path: {analysis.name} has loop closures; planning between configurations on them "
                          "is not supported yet")
    space = resolve(analysis, dict(box), where="box")
    names = list(space.names)
    points = []
    for label, cfg in (("start", start), ("goal", goal)):
        missing = [n for n in names if n not in cfg]
        if missing:
            raise RegionError(f"plan_path: {label} has no value for {', '.join(missing)}")
        x = np.array([float(cfg[n]) for n in names])
        if not np.all((space.lo <= x) & (x <= space.hi)):
            raise RegionError(f"plan_path: {label} lies outside the box")
        points.append(x)
    a, b = points
    tgts, _ = targets(analysis, resolve(analysis, {n: (float(min(p, q)), float(max(p, q))) for n, p, q in zip(names, a, b)}),
                      ("essential",))
    poly = tgts[0].polynomials[0]
    sa, sb = poly.signs(np.stack([a, b]))
    bounds = space.box(space.lo, space.hi)
    if sa * sb < 0:
        return PlannedPath("impossible", (), "the condition has opposite signs at the start and the goal: every path "
                           "between them crosses a singularity", 0, 0, time.perf_counter() - t0, bounds)
    depth, count = 0, 0
    for depth in depths:
        cert = certify(analysis, dict(box), depth=depth, kinds=kinds, max_boxes=max_boxes, witnesses=False)
        lo, hi = cert.arrays("free")
        count = len(lo)
        route = _route(lo, hi, a, b)
        if route is None:
            if cert.truncated:
                break
            continue
        pts = [a]
        for i, j in zip(route, route[1:]):
            pts.append(0.5 * (np.maximum(lo[i], lo[j]) + np.minimum(hi[i], hi[j])))
        pts.append(b)
        waypoints = [space.point(p) for p in pts]
        if shortcut:
            waypoints = _shortcut(analysis, waypoints, check_path)
        check = check_path(analysis, waypoints)
        status = "found" if check.status == "free" else "undecided"
        reason = (f"through {len(route)} certified-free boxes; check_path proves the path free" if status == "found"
                  else f"check_path: {check.status}")
        return PlannedPath(status, tuple(waypoints), reason, depth, count, time.perf_counter() - t0, bounds, check)
    return PlannedPath("undecided", (), f"no chain of certified-free boxes joins them at depth {depth} (no proof that "
                       "no path exists)", depth, count, time.perf_counter() - t0, bounds)


def _shortcut(analysis: Results, waypoints: list[dict[str, float]], check_path: Any) -> list[dict[str, float]]:
    """Greedily join waypoint i to the farthest later one that a proved-free segment reaches."""
    out = [waypoints[0]]
    i = 0
    while i < len(waypoints) - 1:
        j = len(waypoints) - 1
        while j > i + 1:
            if check_path(analysis, [waypoints[i], waypoints[j]]).status == "free":
                break
            j = (i + 1 + j) // 2 if j - i > 8 else j - 1
        out.append(waypoints[j])
        i = j
    return out
