"""How far from a singularity? Certified two-sided clearance and the closest singular configuration.

Around a configuration c, the distance to the nearest singularity is measured in the
variables ``over`` (default: all), each divided by its ``scale`` (default: angles in
radians, lengths in units of the mechanism's :func:`characteristic_length`), as the largest
scaled coordinate difference (``shape="box"``, a box of half-widths r·scale_i) or the
Euclidean norm of the scaled differences (``shape="ball"``). Variables not in ``over`` are
held at their values in c. :func:`clearance` gives two bounds:

* ``r_in`` — *proved*: no singular configuration (of the kinds asked, on the loop closures)
  lies at a distance below ``r_in``. Every configuration that close lies in a sub-box whose
  rigorous interval enclosure (:mod:`~gasing.regions.intervals`) excludes 0 for every kind
  asked, or for a loop closure (no configuration of the mechanism is there);
* ``r_out`` — *witnessed*: a singular configuration at that distance, found as a sign change
  of the condition (on the segment from c, the intermediate value theorem, refined by
  bisection on rigorous signs) or by Gauss–Newton onto the closures and the condition, and
  confirmed by the independent SVD rank test of :meth:`~gasing.Analysis.evaluate`;

with ``(r_out - r_in) / r_out <= tol``. The search is branch and bound on the distance: the
sub-boxes of the box of radius ``max_radius`` are worked on nearest first; a box is dropped
when proved free, a witness at distance U drops every box whose nearest point lies beyond
``(1 - tol) U``, and the rest are bisected along the dimension where the mean-value form is
widest. The boxes proved free, the boxes left aside and their distances form the
:attr:`Clearance.certificate`, which :meth:`Clearance.recheck` verifies again.

>>> import gasing
>>> an = gasing.analyze(gasing.models.bundled("planar_3rpr"), numeric=True)
>>> c = an.clearance({"x": 1.0, "y": 1.0, "phi": 0.3}, over=["phi"])
>>> c.r_in <= c.r_out <= c.r_in / (1 - 0.01) and an.is_singular(c.witness)
True
"""

from __future__ import annotations

import math
import time
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ConfigurationError, GasingError
from ..tolerances import SINGULAR_TOL, TINY
from .boxes import Space, Target, resolve, targets, witness_verified
from .intervals import Polynomial, RegionError

if TYPE_CHECKING:
    from ..singularity.results import Results

__all__ = ["clearance", "closest_singularity", "segment_clearance", "path_clearance", "Clearance", "PathClearance",
           "project_to_closures", "gauss_newton", "characteristic_length", "default_scale",
           "distances", "SHAPES", "CLEARANCE_TOL", "CLEARANCE_KINDS", "MAX_RADIUS"]

SHAPES = ("box", "ball")
#: Default relative gap (r_out - r_in) / r_out.
CLEARANCE_TOL = 0.01
#: Default kinds: the singularity proper and every leg's own singularities (a designer wants both).
CLEARANCE_KINDS = ("essential", "leg")
#: Default largest radius searched (scaled units: half a turn of every angle).
MAX_RADIUS = math.pi

BATCH = 4096  # boxes worked on per step (nearest first)
RAYS = 384  # rays of the first search for a witness
RAY_STEPS = 64  # points per ray
NEWTON_PER_STEP = 6  # boxes per step that get a Gauss–Newton witness attempt
NEWTON_ITERATIONS = 15  # its iterations (it converges in a few from a nearby start, or not at all)
MIN_WIDTH = 1e-13  # relative scaled width below which a box is not bisected


@dataclass(frozen=True, eq=False)
class Clearance:
    """Two-sided clearance of a configuration (see :func:`clearance`); frozen and pickle-safe.

    Attributes
    ----------
    r_in : float
        Proved: no singular configuration at a scaled distance below it.
    r_out : float
        The distance of :attr:`witness` (``inf`` when none was found within ``max_radius``).
    witness : dict or None
        A singular configuration at distance ``r_out``, confirmed by the SVD test.
    witness_kind : str or None
        ``"essential"``, ``"leg"`` or ``"constraint"``.
    gap : float
        ``(r_out - r_in) / r_out`` (0 when both are 0, 1 when no witness).
    status : str
        ``"bounded"`` (gap <= tol), ``"free"`` (no singularity within ``max_radius``: r_in =
        max_radius), or ``"undecided"`` (stopped at ``max_boxes`` or the width floor first).
    """

    mechanism: str
    center: dict[str, float]
    over: tuple[str, ...]
    scale: dict[str, float]
    shape: str
    kinds: tuple[str, ...]
    tol: float
    max_radius: float
    r_in: float
    r_out: float
    witness: dict[str, float] | None
    witness_kind: str | None
    witness_distance: float | None  # the SVD test's relative smallest singular value at the witness
    status: str
    boxes: int
    seconds: float
    fixed: dict[str, float] = field(default_factory=dict)
    #: ``{"free": (lo, hi), "aside": (lo, hi), "outside": (lo, hi)}`` arrays (N, D) over
    #: :attr:`dimensions`: a partition of the searched box of radius ``max_radius``.
    certificate: dict[str, tuple[np.ndarray, np.ndarray]] = field(default_factory=dict, repr=False)
    dimensions: tuple[str, ...] = ()
    #: For the clearance of a path segment: its end (``center`` is its start), else None.
    center_end: dict[str, float] | None = None
    #: For a path segment: the parameter τ in [0, 1] of its point nearest the witness.
    attained_at: float | None = None

    def _centre(self) -> _Centre:
        a = np.array([self.center[n] for n in self.dimensions])
        b = None if self.center_end is None else np.array([self.center_end[n] for n in self.dimensions])
        idx = np.array([self.dimensions.index(n) for n in self.over], dtype=int)
        return _Centre(a, b, np.array([self.scale[n] for n in self.over]), idx, self.shape)

    @property
    def gap(self) -> float:
        """``(r_out - r_in) / r_out``."""
        if not math.isfinite(self.r_out):
            return 1.0
        return 0.0 if self.r_out <= 0 else (self.r_out - self.r_in) / self.r_out

    def box_in(self) -> dict[str, tuple[float, float]]:
        """The box of configurations certified free (for ``shape="box"``; for a ball, its bounding box)."""
        return {n: (self.center[n] - self.r_in * self.scale[n], self.center[n] + self.r_in * self.scale[n])
                for n in self.over}

    def distance(self, config: Mapping[str, float]) -> float:
        """The scaled distance of a configuration from :attr:`center` (or from the segment
        to :attr:`center_end`) in this clearance's metric."""
        x = np.array([[float(config.get(n, self.center[n])) for n in self.dimensions]])
        return float(self._centre().distance(x)[0])

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready (``r_out`` null when infinite)."""
        return {
            "mechanism": self.mechanism, "status": self.status, "center": self.center, "over": list(self.over),
            "scale": self.scale, "shape": self.shape, "kinds": list(self.kinds), "tol": self.tol,
            "max_radius": self.max_radius, "r_in": self.r_in,
            "r_out": self.r_out if math.isfinite(self.r_out) else None, "gap": self.gap,
            "witness": self.witness, "witness_kind": self.witness_kind, "witness_distance": self.witness_distance,
            "box_in": {k: list(v) for k, v in self.box_in().items()}, "boxes": self.boxes, "seconds": self.seconds,
        }

    def summary(self) -> str:
        """One line: the bounds, the gap and the status."""
        out = "no witness" if not math.isfinite(self.r_out) else f"r_out = {self.r_out:.6g}"
        return (f"{self.status}: r_in = {self.r_in:.6g}, {out}, gap {self.gap:.2%} ({self.shape} over "
                f"{', '.join(self.over)}; {self.boxes} boxes, {self.seconds:.2f} s)")

    def __repr__(self) -> str:
        return f"<Clearance of {self.mechanism}: {self.summary()}>"

    def _repr_html_(self) -> str:
        import html

        w = "" if self.witness is None else ", ".join(f"{html.escape(k)}={v:.6g}" for k, v in self.witness.items())
        return (f"<p><b>Clearance</b> of {html.escape(self.mechanism)} ({self.shape} over "
                f"{html.escape(', '.join(self.over))}): <b>{self.status}</b><br>r_in = {self.r_in:.6g} (proved), "
                f"r_out = {self.r_out:.6g} (witness{': ' + w if w else ' none'}), gap {self.gap:.2%}</p>")

    def recheck(self, analysis: Results) -> bool:
        """Verify the certificate again: every free box's enclosure excludes 0 for each kind (or
        a closure), every other box lies at distance >= ``r_in``, the boxes' volumes add up
        to the searched box's, and the witness passes the SVD test."""
        lo0, hi0 = self.certificate["searched"]
        free_here = {p.name for p in analysis.free_parameters}  # a numeric analysis of the design has none
        space = resolve(analysis, {n: (float(a), float(b)) for n, a, b in zip(self.dimensions, lo0[0], hi0[0])},
                        parameters={k: v for k, v in self.fixed.items() if k in free_here})
        tgts, closures = targets(analysis, space, self.kinds)
        lo, hi = self.certificate["free"]
        if len(lo) and not _free(tgts, closures, lo, hi)[0].all():
            return False
        centre = self._centre()
        for key in ("aside", "outside"):
            a, b = self.certificate[key]
            if len(a) and np.min(centre.box_distance(a, b)[0]) < self.r_in:
                return False
        lo0, hi0 = self.certificate["searched"]
        idx = centre.idx
        total = float(np.prod((hi0 - lo0)[0, idx]))
        vol = sum(float(np.prod((b - a)[:, idx], axis=1).sum()) for k, (a, b) in self.certificate.items()
                  if k != "searched")
        if abs(vol - total) > 1e-9 * total:
            return False
        if self.witness is not None:
            return witness_verified(analysis, space, np.array([self.witness[n] for n in space.names]),
                             self.witness_kind or "essential", SINGULAR_TOL)
        return True

    def plot(self, x: str | None = None, y: str | None = None, ax: Any = None) -> Any:
        """The certified region (free boxes, projected), the r_in box or ball and the witness on
        the (x, y) plane of two ``over`` variables (matplotlib)."""
        import matplotlib.pyplot as plt
        from matplotlib.patches import Circle, Ellipse, Rectangle

        names = list(self.over)
        x = x or names[0]
        y = y or (names[1] if len(names) > 1 else names[0])
        i, j = self.dimensions.index(x), self.dimensions.index(y)
        if ax is None:
            _, ax = plt.subplots(figsize=(5, 5))
        lo, hi = self.certificate.get("free", (np.zeros((0, 1)), np.zeros((0, 1))))
        for a, b in zip(lo[:4000], hi[:4000]):
            ax.add_patch(Rectangle((a[i], a[j]), b[i] - a[i], b[j] - a[j], facecolor="#4daf4a", alpha=0.15,
                                   edgecolor="none"))
        cx, cy, sx, sy = self.center[x], self.center[y], self.scale[x], self.scale[y]
        if self.shape == "box":
            ax.add_patch(Rectangle((cx - self.r_in * sx, cy - self.r_in * sy), 2 * self.r_in * sx,
                                   2 * self.r_in * sy, fill=False, edgecolor="k", label="r_in"))
        elif sx == sy:
            ax.add_patch(Circle((cx, cy), self.r_in * sx, fill=False, edgecolor="k", label="r_in"))
        else:
            ax.add_patch(Ellipse((cx, cy), 2 * self.r_in * sx, 2 * self.r_in * sy, fill=False, edgecolor="k",
                                 label="r_in"))
        ax.plot([cx], [cy], "ko")
        if self.witness is not None:
            ax.plot([self.witness[x]], [self.witness[y]], "rx", label=f"witness (r_out = {self.r_out:.4g})")
        ax.set_xlabel(x)
        ax.set_ylabel(y)
        ax.legend(loc="best", fontsize="small")
        ax.autoscale_view()
        return ax


# -- the metric ----------------------------------------------------------------------------------


def characteristic_length(analysis: Results, config: Mapping[str, Any]) -> float:
    """The mechanism's span at a configuration: the largest distance between two of its
    zero-pitch joint axes (revolute and spherical joints), 1.0 when there is none. It is
    unchanged by a rigid motion of the mechanism and scales with the unit of length."""
    screws = [s for leg in analysis.screws_at(config).values() for s in leg.values()]
    lines = []
    for s in screws:
        w, v = np.asarray(s[:3], float), np.asarray(s[3:], float)
        n = float(np.linalg.norm(w))
        if n <= 1e-12 or abs(float(w @ v)) > 1e-9 * n * (n + float(np.linalg.norm(v))):
            continue  # a prismatic joint, or a screw of non-zero pitch
        u = w / n
        lines.append((u, np.cross(u, v / n)))
    best = 0.0
    for k, (u1, p1) in enumerate(lines):
        for u2, p2 in lines[k + 1:]:
            cr = np.cross(u1, u2)
            nc = float(np.linalg.norm(cr))
            d = abs(float((p2 - p1) @ cr)) / nc if nc > 1e-9 else float(np.linalg.norm(np.cross(p2 - p1, u1)))
            best = max(best, d)
    return best if best > 1e-12 else 1.0


def default_scale(analysis: Results, config: Mapping[str, Any], names: Iterable[str]) -> dict[str, float]:
    """Angles in radians (scale 1), lengths in units of :func:`characteristic_length`."""
    kinds = {v.name: v.kind for v in analysis.mechanism.variables}
    names = list(names)
    length = characteristic_length(analysis, config) if any(kinds.get(n) != "angle" for n in names) else 1.0
    return {n: 1.0 if kinds.get(n) == "angle" else length for n in names}


def _metric(space: Space, center: Mapping[str, float], over: Sequence[str],
            scale: Mapping[str, float]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The centre (D,), the scales of the ``over`` dimensions, and their indices in the space."""
    idx = np.array([space.names.index(n) for n in over], dtype=int)
    c = np.array([float(center[n]) for n in space.names])
    return c, np.array([float(scale[n]) for n in over]), idx


def distances(points: np.ndarray, c: np.ndarray, s: np.ndarray, idx: np.ndarray, shape: str) -> np.ndarray:
    """Scaled distances of points (N, D) from c: the largest |Δ_i| / s_i (box) or the norm (ball)."""
    z = (np.atleast_2d(points)[:, idx] - c[idx]) / s
    return np.abs(z).max(1) if shape == "box" else np.sqrt(np.sum(z * z, axis=1))


GOLDEN = (math.sqrt(5) - 1) / 2
GOLDEN_STEPS = 60  # the bracket of the minimiser shrinks to 0.618^60 ≈ 3e-13 of the segment


class _Centre:
    """What the distance is measured from: a point ``a`` (``b`` None) or the segment a -> b.

    For a segment, the distance to a point or a box is a convex function of the segment's
    parameter τ (a norm of an affine map, or the distance to a convex set), minimised by
    golden-section search; a box's distance is then lowered by L·(final bracket), L the
    segment's length in the metric (the Lipschitz constant in τ), so it is a lower bound."""

    def __init__(self, a: np.ndarray, b: np.ndarray | None, s: np.ndarray, idx: np.ndarray, shape: str) -> None:
        self.a, self.b, self.s, self.idx, self.shape = a, b, s, idx, shape
        self.d = None if b is None else b - a
        self.length = 0.0 if self.d is None else float(self._norm((self.d[idx] / s)[None])[0])

    def _norm(self, z: np.ndarray) -> np.ndarray:
        return np.abs(z).max(1) if self.shape == "box" else np.sqrt(np.sum(z * z, axis=1))

    def at(self, tau: np.ndarray) -> np.ndarray:
        """Points of the centre at parameters τ (rows)."""
        if self.d is None:
            return np.repeat(self.a[None], len(tau), 0)
        return self.a + tau[:, None] * self.d

    def _minimise(self, f: Any, n: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Golden-section minimisation of convex f(τ) (rows): the value at the best τ, τ, bracket width."""
        lo, hi = np.zeros(n), np.ones(n)
        x1, x2 = hi - GOLDEN * (hi - lo), lo + GOLDEN * (hi - lo)
        f1, f2 = f(x1), f(x2)
        for _ in range(GOLDEN_STEPS):
            left = f1 <= f2
            hi = np.where(left, x2, hi)
            lo = np.where(left, lo, x1)
            nx1, nx2 = hi - GOLDEN * (hi - lo), lo + GOLDEN * (hi - lo)
            x1, x2 = nx1, nx2
            f1, f2 = f(x1), f(x2)
        ends = [np.zeros(n), np.ones(n), x1, x2]
        vals = [f(ends[0]), f(ends[1]), f1, f2]
        k = np.argmin(np.stack(vals), axis=0)
        rows = np.arange(n)
        best_t = np.stack(ends)[k, rows]
        best = np.stack(vals)[k, rows]
        return best, best_t, hi - lo

    def distance(self, x: np.ndarray) -> np.ndarray:
        """Distances of points (N, D) from the centre."""
        return self.nearest(x)[0]

    def nearest(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Distances of points from the centre, and the parameters τ of the centre's nearest points."""
        x = np.atleast_2d(x)
        if self.d is None:
            return self._norm((x[:, self.idx] - self.a[self.idx]) / self.s), np.zeros(len(x))
        best, tau, _ = self._minimise(lambda t: self._norm((self.at(t)[:, self.idx] - x[:, self.idx]) / self.s), len(x))
        return best, tau

    def box_distance(self, lo: np.ndarray, hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """A lower bound on the distance from the centre to each box, and the τ nearest it."""
        i = self.idx

        def gap(q: np.ndarray) -> np.ndarray:
            return self._norm(np.maximum(np.maximum(lo[:, i] - q[:, i], q[:, i] - hi[:, i]), 0.0) / self.s)

        if self.d is None:
            return gap(self.at(np.zeros(len(lo)))), np.zeros(len(lo))
        best, tau, width = self._minimise(lambda t: gap(self.at(t)), len(lo))
        return np.maximum(best - self.length * width * (1 + 1e-9) - 1e-15, 0.0), tau


# -- proofs and witnesses --------------------------------------------------------------------------


def _free(tgts: Sequence[Target], closures: Sequence[Polynomial], lo: np.ndarray,
          hi: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Boxes proved free (every kind excluded by one of its polynomials, or a closure
    excluded), and a splitting score (N, D): the relative smear of the first kind not
    excluded. Each kind is enclosed only over the boxes every earlier kind left free."""
    n = lo.shape[0]
    free = np.zeros(n, bool)
    for p in closures:
        a, b = p.enclose(lo, hi)
        free |= (a > 0) | (b < 0)
    smear = np.zeros(lo.shape)
    scored = free.copy()
    live = np.flatnonzero(~free)  # rows every kind so far excluded (and no closure did)
    for t in tgts:
        if not len(live):
            break
        excluded = np.zeros(len(live), bool)
        first = None
        for k, p in enumerate(t.polynomials):
            (a, b), sm = p.enclose(lo[live], hi[live], smear=True)
            if k == 0:
                first = sm / (sm.max(1, keepdims=True) + TINY)
            excluded |= (a > 0) | (b < 0)
        failed = live[~excluded]
        if first is not None:
            smear[failed] = first[~excluded]
        scored[failed] = True
        live = live[excluded]
    free[live] = True
    return free, smear


def _segment_roots(poly: Polynomial, c: np.ndarray, x: np.ndarray, sc: int, iterations: int = 60) -> np.ndarray:
    """Parameters t in (0, 1] of a sign change on each segment c -> x (rows of x: the
    condition has sign sc at c and -sc at x), bisected on the condition's values; the point
    returned is on the far side (sign -sc or 0), and the SVD test decides whether it is singular."""
    d = x - c
    t0, t1 = np.zeros(len(x)), np.ones(len(x))
    for _ in range(iterations):
        m = 0.5 * (t0 + t1)
        same = np.sign(poly.values(c + m[:, None] * d)) == sc
        t0 = np.where(same, m, t0)
        t1 = np.where(same, t1, m)
    return t1


def _newton(polys: Sequence[Polynomial], x: np.ndarray, live: np.ndarray, iterations: int = 40) -> tuple[np.ndarray, np.ndarray]:
    """Gauss–Newton with minimum-norm steps onto the common zeros of ``polys`` (rows of x),
    moving only the dimensions ``live``; each equation divided by its size at the start.
    Rows stop once converged (every residual below 1e-15)."""
    size = np.array([max(1.0, float(np.abs(p.float_coefficients).sum())) for p in polys])
    x = np.array(x, float)
    active = np.arange(len(x))
    for _ in range(iterations):
        xa = x[active]
        both = [p.value_and_gradient(xa) for p in polys]
        r = np.stack([v for v, _ in both], axis=1) / size
        going = np.any(np.abs(r) >= 1e-15, axis=1)
        active, xa, r = active[going], xa[going], r[going]
        if not len(active):
            break
        J = np.stack([g[going][:, live] for _, g in both], axis=1) / size[None, :, None]
        step = np.einsum("pdk,pk->pd", np.linalg.pinv(J), r)
        step = np.clip(step, -0.5, 0.5)
        xa[:, live] -= step
        x[active] = xa
    r = np.stack([p.values(x) for p in polys], axis=1) / size
    return x, np.abs(r).max(1)


def gauss_newton(polys: Sequence[Polynomial], x: np.ndarray, live: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Gauss–Newton with minimum-norm steps onto the common zeros of ``polys`` from the rows of
    x, moving only the dimensions ``live``: the points reached and their largest relative residuals."""
    return _newton(polys, np.asarray(x, float), np.asarray(live, int))


def project_to_closures(closures: Sequence[Polynomial], points: np.ndarray) -> np.ndarray:
    """Points (rows) moved onto the loop closures by Gauss–Newton with minimum-norm steps;
    rows that do not reach them (residual above 1e-10 relative) are dropped."""
    if not closures:
        return np.asarray(points, float)
    x, res = _newton(list(closures), np.asarray(points, float).copy(), np.arange(points.shape[1]))
    return x[res < 1e-10]


class _Search:
    """The state of one clearance search: the witness found so far and how to find more."""

    def __init__(self, analysis: Results, space: Space, tgts: Sequence[Target], closures: Sequence[Polynomial],
                 centre: _Centre, tol: float, rng: np.random.Generator):
        self.analysis, self.space, self.tgts, self.closures = analysis, space, tgts, closures
        self.centre, self.tol, self.rng = centre, tol, rng
        self.U = math.inf
        self.witness: np.ndarray | None = None
        self.kind: str | None = None
        # single-polynomial kinds without closures: a sign change between the centre and a
        # point proves a zero on the segment between them
        self.segment: list[Target] = [] if closures else [t for t in tgts if len(t.polynomials) == 1]

    def offer(self, x: np.ndarray, kind: str) -> None:
        """Take singular-configuration candidates (rows), nearest first, until one is verified and nearer."""
        if not len(x):
            return
        d = self.centre.distance(x)
        for k in np.argsort(d)[:8]:
            if d[k] >= self.U:
                break
            if witness_verified(self.analysis, self.space, x[k], kind, SINGULAR_TOL):
                self.U, self.witness, self.kind = float(d[k]), x[k].copy(), kind
                break

    def by_sign(self, points: np.ndarray) -> None:
        """Points nearer than the witness where the condition's rigorous sign is opposite to
        its sign at the centre's nearest point: the sign change between them, refined and offered."""
        d, tau = self.centre.nearest(points)
        near = d < self.U
        points, tau = points[near], tau[near]
        anchors = self.centre.at(tau)
        for t in self.segment:
            p = t.polynomials[0]
            if not len(points):
                return
            va, vx = np.sign(p.values(anchors)), np.sign(p.values(points))
            rows = np.flatnonzero(va * vx < 0)
            if not len(rows):
                continue
            rows = rows[np.argsort(self.centre.distance(points[rows]))[:16]]
            sa, sx = p.signs(anchors[rows]), p.signs(points[rows])
            ok = sa * sx < 0
            rows, sa = rows[ok], sa[ok]
            if len(rows):
                tt = _segment_roots(p, anchors[rows], points[rows], sa)
                self.offer(anchors[rows] + tt[:, None] * (points[rows] - anchors[rows]), t.kind)

    def by_newton(self, points: np.ndarray) -> None:
        """Gauss–Newton from the points onto each kind's zeros (and the closures), offered."""
        for t in self.tgts:
            if any(t is u for u in self.segment):
                continue
            x, res = _newton(list(self.closures) + list(t.polynomials), points.copy(), self.centre.idx, NEWTON_ITERATIONS)
            self.offer(x[res < 1e-10], t.kind)

    def rays(self, radius: float) -> None:
        """The first witness: sign changes along rays from the centre (and Newton from ray points)."""
        idx, s = self.centre.idx, self.centre.s
        m = len(idx)
        origins = self.centre.at(np.linspace(0, 1, 5) if self.centre.d is not None else np.zeros(1))
        per = max(RAYS // len(origins), 2 * m)
        pts_all = []
        for o in origins:
            dirs = np.concatenate([self.rng.normal(size=(per, m)), np.eye(m), -np.eye(m)])
            norm = np.abs(dirs).max(1) if self.centre.shape == "box" else np.linalg.norm(dirs, axis=1)
            dirs = dirs / norm[:, None] * s
            steps = radius * np.arange(1, RAY_STEPS + 1) / RAY_STEPS
            pts = np.repeat(o[None], len(dirs) * RAY_STEPS, 0)
            pts[:, idx] += (dirs[:, None, :] * steps[None, :, None]).reshape(-1, m)
            pts_all.append(pts.reshape(len(dirs), RAY_STEPS, -1))
        rays = np.concatenate(pts_all)
        for t in self.segment:
            p = t.polynomials[0]
            v = np.sign(p.values(rays.reshape(-1, rays.shape[-1]))).reshape(rays.shape[:2])
            v0 = np.sign(p.values(rays[:, 0]))
            flip = v == -v0[:, None]
            first = np.where(flip.any(1), flip.argmax(1), -1)
            rows = np.flatnonzero(first >= 0)
            self.by_sign(rays[rows, first[rows]])
        if len(self.segment) < len(self.tgts):
            near = rays[:, RAY_STEPS // 8]
            self.by_newton(near[self.rng.permutation(len(near))[:64]])


def _branch_and_bound(analysis: Results, space: Space, tgts: Sequence[Target], closures: Sequence[Polynomial],
                      search: _Search, tol: float, max_radius: float,
                      max_boxes: int) -> tuple[float, str, int, dict[str, tuple[np.ndarray, np.ndarray]]]:
    """Boxes nearest the centre first: proved free, set aside beyond (1 - tol)·U, or bisected.
    Returns r_in, the status, the boxes worked on and the certificate."""
    centre = search.centre
    idx, shape = centre.idx, centre.shape
    lo0, hi0 = space.lo, space.hi
    empty = (np.zeros((0, len(lo0))), np.zeros((0, len(lo0))))
    lo, hi = lo0[None].copy(), hi0[None].copy()
    kept: dict[str, list[tuple[np.ndarray, np.ndarray]]] = {"free": [], "aside": [], "outside": []}
    width0 = hi0 - lo0
    boxes = 0
    status = "bounded"
    while len(lo):
        d, tau = centre.box_distance(lo, hi)
        limit = min(max_radius, search.U * (1 - tol)) if math.isfinite(search.U) else max_radius
        out = d >= max_radius if shape == "ball" else np.zeros(len(d), bool)
        aside = (d >= limit) & ~out
        kept["outside"].append((lo[out], hi[out]))
        kept["aside"].append((lo[aside], hi[aside]))
        work = ~(out | aside)
        lo, hi, d, tau = lo[work], hi[work], d[work], tau[work]
        if not len(lo):
            break
        if boxes >= max_boxes:
            status = "undecided"
            kept["aside"].append((lo, hi))
            break
        order = np.argsort(d, kind="stable")
        now, later = order[:BATCH], order[BATCH:]
        blo, bhi, btau = lo[now], hi[now], tau[now]
        boxes += len(now)
        free, smear = _free(tgts, closures, blo, bhi)
        kept["free"].append((blo[free], bhi[free]))
        blo, bhi, smear, btau = blo[~free], bhi[~free], smear[~free], btau[~free]
        if len(blo):
            q = centre.at(btau)
            nearest = np.clip(q, blo, bhi)
            farthest = np.where(np.abs(blo - q) > np.abs(bhi - q), blo, bhi)
            search.by_sign(np.concatenate([nearest, 0.5 * (blo + bhi), farthest]))
            if len(search.segment) < len(tgts):
                search.by_newton(nearest[:NEWTON_PER_STEP])
            tiny = np.all((bhi - blo)[:, idx] <= MIN_WIDTH * np.maximum(width0[idx], 1.0), axis=1)
            if tiny.any():  # cannot be split further: left aside (their distance bounds r_in)
                kept["aside"].append((blo[tiny], bhi[tiny]))
                blo, bhi, smear = blo[~tiny], bhi[~tiny], smear[~tiny]
            blo, bhi = _split(blo, bhi, smear, idx, centre.s)
        lo, hi = np.concatenate([lo[later], blo]), np.concatenate([hi[later], bhi])
    cert = {k: (np.concatenate([a for a, _ in v] or [empty[0]]), np.concatenate([b for _, b in v] or [empty[1]]))
            for k, v in kept.items()}
    cert["searched"] = (lo0[None].copy(), hi0[None].copy())
    rest = np.concatenate([cert["aside"][0], cert["outside"][0]]), np.concatenate([cert["aside"][1], cert["outside"][1]])
    r_in = float(np.min(centre.box_distance(*rest)[0])) if len(rest[0]) else max_radius
    r_in = min(r_in, max_radius, search.U)
    if status == "bounded" and not math.isfinite(search.U):
        status = "free" if r_in >= max_radius else "undecided"
    elif status == "bounded" and (search.U - r_in) > tol * search.U:
        status = "undecided"
    return r_in, status, boxes, cert


def _resolve(analysis: Results, config: Mapping[str, Any], over: Iterable[str] | None, scale: Mapping[str, Any] | None,
             shape: str, tol: float, max_radius: float, parameters: Mapping[str, Any] | None,
             ) -> tuple[Space, dict[str, float], tuple[str, ...], dict[str, float]]:
    """Check the arguments: the space at the configuration, the centre, ``over`` and the scales."""
    if shape not in SHAPES:
        raise RegionError(f"clearance: shape must be 'box' or 'ball', got {shape!r}")
    if not (isinstance(tol, (int, float)) and 0 < tol < 1):
        raise RegionError(f"clearance: tol must be a number in (0, 1), got {tol!r}")
    if not (isinstance(max_radius, (int, float)) and math.isfinite(max_radius) and max_radius > 0):
        raise RegionError(f"clearance: max_radius must be a positive number, got {max_radius!r}")
    if not isinstance(config, Mapping):
        raise RegionError("clearance: the configuration must be a dict {variable: value}")
    variables = [v.name for v in analysis.variables]
    for k, v in config.items():
        if isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer)):
            raise RegionError(f"clearance: configuration {k}: expected a number, got {v!r}")
    space = resolve(analysis, {str(k): float(v) for k, v in config.items()}, parameters=parameters,
                    where="configuration")
    center = {n: float(config[n]) for n in space.names}
    if over is None:
        names = tuple(variables)
    else:
        names = (over,) if isinstance(over, str) else tuple(str(n) for n in over)
        bad = [n for n in names if n not in variables]
        if bad or not names or len(set(names)) != len(names):
            raise RegionError(f"clearance: over must name distinct variables ({', '.join(variables)}), got "
                              f"{', '.join(names) or 'none'}")
        if analysis.closures and set(names) != set(variables):
            raise RegionError(f"clearance: {analysis.name} has loop closures: over must name every variable "
                              f"({', '.join(variables)}), the closures relate them")
        names = tuple(n for n in variables if n in names)
    given = dict(scale or {})
    for k, v in given.items():
        if k not in names:
            raise RegionError(f"clearance: scale {k!r} is not among the variables measured ({', '.join(names)})")
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (math.isfinite(v) and v > 0):
            raise RegionError(f"clearance: scale {k}: expected a positive number, got {v!r}")
    missing = [n for n in names if n not in given]
    defaults = default_scale(analysis, space.analysis_config(space.lo), missing) if missing else {}
    scales = {n: float(given[n]) if n in given else defaults[n] for n in names}
    return space, center, names, scales


def clearance(analysis: Results, config: Mapping[str, Any], over: Iterable[str] | None = None,
              scale: Mapping[str, Any] | None = None, shape: str = "box", tol: float = CLEARANCE_TOL,
              kinds: str | Iterable[str] = CLEARANCE_KINDS, max_radius: float = MAX_RADIUS,
              parameters: Mapping[str, Any] | None = None, max_boxes: int = 2_000_000, seed: int = 0) -> Clearance:
    """Certified two-sided clearance of a configuration (see the module docs).

    Parameters
    ----------
    config : dict
        Every configuration variable's value (on the loop closures).
    over : sequence of str
        The variables the distance is measured in (default all); the others are held at
        their values. A free-pose mechanism's pose coordinates: ``over=["x", "y", "z"]`` is
        the position at a fixed orientation, the angles the orientation at a fixed position.
        With loop closures, every variable.
    scale : dict
        Per variable, the unit of distance (default: 1 for an angle, radians, and the
        :func:`characteristic_length` for a length).
    shape : str
        ``"box"`` (the largest scaled difference) or ``"ball"`` (the scaled Euclidean norm).
    tol : float
        Largest relative gap ``(r_out - r_in) / r_out``.
    kinds : sequence of str
        Kinds of singularity (default essential and leg; "constraint" too if asked).
    max_radius : float
        Radius of the box searched (scaled units): beyond it nothing is claimed.
    parameters : dict
        Values of free design parameters (default: the mechanism's).
    max_boxes : int
        Stop (status "undecided") after working on this many boxes.

    Returns
    -------
    Clearance
    """
    start = time.perf_counter()
    space, center, names, scales = _resolve(analysis, config, over, scale, shape, tol, max_radius, parameters)
    kinds = (kinds,) if isinstance(kinds, str) else tuple(kinds)
    c = np.array([center[n] for n in space.names])
    _, s, idx = _metric(space, center, names, scales)
    centre = _Centre(c, None, s, idx, shape)
    return _run(analysis, space, centre, center, None, names, scales, kinds, tol, max_radius, max_boxes, seed, start)


def _run(analysis: Results, space: Space, centre: _Centre, center: dict[str, float], end: dict[str, float] | None,
         names: tuple[str, ...], scales: dict[str, float], kinds: tuple[str, ...], tol: float, max_radius: float,
         max_boxes: int, seed: int, start: float) -> Clearance:
    """The search about a point or a segment: the box of radius ``max_radius`` about it, the
    witness rays, the branch and bound, the result."""
    a, b = centre.a, centre.a if centre.b is None else centre.b
    lo0, hi0 = np.minimum(a, b), np.maximum(a, b)
    lo0[centre.idx] -= max_radius * centre.s
    hi0[centre.idx] += max_radius * centre.s
    space = Space(space.names, space.kinds, space.variables, space.fixed, lo0, hi0)
    tgts, closures = targets(analysis, space, kinds)
    for x in (a, b):
        try:
            analysis.evaluate(space.analysis_config(x))  # on the closures, and evaluable
        except GasingError as e:
            raise ConfigurationError(f"clearance: {e}") from None
    search = _Search(analysis, space, tgts, closures, centre, tol, np.random.default_rng(seed))

    def result(r_in: float, status: str, boxes: int, cert: dict[str, tuple[np.ndarray, np.ndarray]]) -> Clearance:
        x, w, wd, at = search.witness, None, None, None
        if x is not None:
            w = space.point(x)
            wd = float(analysis.evaluate(space.analysis_config(x))["normalized"])
            at = float(centre.nearest(x[None])[1][0]) if centre.b is not None else None
        return Clearance(mechanism=analysis.name, center=center, over=names, scale=scales, shape=centre.shape,
                         kinds=kinds, tol=float(tol), max_radius=float(max_radius), r_in=float(r_in),
                         r_out=float(search.U), witness=w, witness_kind=search.kind, witness_distance=wd,
                         status=status, boxes=boxes, seconds=time.perf_counter() - start, fixed=dict(space.fixed),
                         certificate=cert, dimensions=space.names, center_end=end, attained_at=at)

    for x in (a, b) if centre.b is not None else (a,):
        kind = next((t.kind for t in tgts if witness_verified(analysis, space, x, t.kind, SINGULAR_TOL)), None)
        if kind is not None:  # singular at the centre itself
            search.U, search.witness, search.kind = 0.0, x.copy(), kind
            empty = (np.zeros((0, len(a))), np.zeros((0, len(a))))
            return result(0.0, "bounded", 0, {"free": empty, "aside": (lo0[None], hi0[None]), "outside": empty,
                                              "searched": (lo0[None].copy(), hi0[None].copy())})
    search.rays(max_radius)
    r_in, status, boxes, cert = _branch_and_bound(analysis, space, tgts, closures, search, tol, max_radius, max_boxes)
    return result(r_in, status, boxes, cert)


def _split(lo: np.ndarray, hi: np.ndarray, smear: np.ndarray, idx: np.ndarray, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Bisect each box along the ``over`` dimensions of the two largest smears (none: the
    widest scaled): four children (two with one dimension), fewer levels of enclosures."""
    rows = np.arange(len(lo))
    width = (hi - lo)[:, idx] / s
    score = np.where(width > 0, smear[:, idx] + 1e-3 * width / (width.max(1, keepdims=True) + TINY), -1.0)
    order = np.argsort(-score, axis=1)
    for k in range(min(2, len(idx))):
        dim = idx[order[:, k]]
        ok = score[rows, order[:, k]] > 0
        mid = np.where(ok, 0.5 * (lo[rows, dim] + hi[rows, dim]), hi[rows, dim])
        hi1, lo2 = hi.copy(), lo.copy()
        hi1[rows, dim] = mid
        lo2[rows, dim] = mid
        keep2 = ok  # a dimension of no width is not split: no empty child
        lo, hi = np.concatenate([lo, lo2[keep2]]), np.concatenate([hi1, hi[keep2]])
        order, score = np.concatenate([order, order[keep2]]), np.concatenate([score, score[keep2]])
        rows = np.arange(len(lo))
    return lo, hi


def segment_clearance(analysis: Results, start_config: Mapping[str, Any], end_config: Mapping[str, Any],
                      over: Iterable[str] | None = None, scale: Mapping[str, Any] | None = None, shape: str = "box",
                      tol: float = CLEARANCE_TOL, kinds: str | Iterable[str] = CLEARANCE_KINDS,
                      max_radius: float = MAX_RADIUS, parameters: Mapping[str, Any] | None = None,
                      max_boxes: int = 2_000_000, seed: int = 0) -> Clearance:
    """The clearance of the straight segment between two configurations: ``r_in`` proved (no
    singular configuration nearer than it to any point of the segment), ``r_out`` a verified
    singular configuration at that distance from the segment, attained near the segment's
    point τ = :attr:`Clearance.attained_at`. The scales default to those at ``start_config``."""
    t0 = time.perf_counter()
    space, center, names, scales = _resolve(analysis, start_config, over, scale, shape, tol, max_radius, parameters)
    other, end, _, _ = _resolve(analysis, end_config, names, scales, shape, tol, max_radius, parameters)
    kinds = (kinds,) if isinstance(kinds, str) else tuple(kinds)
    a = np.array([center[n] for n in space.names])
    b = np.array([end[n] for n in space.names])
    _, s, idx = _metric(space, center, names, scales)
    fixed = [k for k, n in enumerate(space.names) if n not in names]
    if np.any(a[fixed] != b[fixed]):
        raise RegionError("segment_clearance: the variables not measured (not in over) must agree at both ends")
    centre = _Centre(a, b, s, idx, shape)
    return _run(analysis, space, centre, center, end, names, scales, kinds, tol, max_radius, max_boxes, seed, t0)


@dataclass(frozen=True, eq=False)
class PathClearance:
    """The certified clearance of a piecewise-linear path: one :class:`Clearance` per segment."""

    segments: tuple[Clearance, ...]

    @property
    def r_in(self) -> float:
        """Proved: no singular configuration nearer than this to any point of the path."""
        return min(c.r_in for c in self.segments)

    @property
    def r_out(self) -> float:
        """The distance from the path of the nearest verified singular configuration."""
        return min(c.r_out for c in self.segments)

    @property
    def segment(self) -> int:
        """The segment where the smallest clearance is attained (that of :attr:`r_out`)."""
        return int(np.argmin([c.r_out if math.isfinite(c.r_out) else c.r_in for c in self.segments]))

    @property
    def witness(self) -> dict[str, float] | None:
        """The verified singular configuration nearest the path."""
        return self.segments[self.segment].witness

    @property
    def attained_at(self) -> float | None:
        """The path parameter t in [0, 1] (segment k of M − 1 covering [k/(M−1), (k+1)/(M−1)])
        of the path's point nearest :attr:`witness`."""
        c = self.segments[self.segment]
        return None if c.attained_at is None else (self.segment + c.attained_at) / len(self.segments)

    @property
    def status(self) -> str:
        """``"bounded"`` when every segment's gap reached its tol (or it is free), else ``"undecided"``."""
        return "undecided" if any(c.status == "undecided" for c in self.segments) else "bounded"

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready: the overall bounds, where attained, and each segment's bounds."""
        return {"status": self.status, "r_in": self.r_in, "r_out": self.r_out if math.isfinite(self.r_out) else None,
                "segment": self.segment, "attained_at": self.attained_at, "witness": self.witness,
                "segments": [{"r_in": c.r_in, "r_out": c.r_out if math.isfinite(c.r_out) else None, "gap": c.gap,
                              "attained_at": c.attained_at, "witness": c.witness} for c in self.segments]}

    def __repr__(self) -> str:
        return (f"<PathClearance over {len(self.segments)} segments: r_in = {self.r_in:.6g}, r_out = {self.r_out:.6g}"
                f" (segment {self.segment}), {self.status}>")


def path_clearance(analysis: Results, waypoints: Sequence[Mapping[str, Any]] | np.ndarray, **options: Any) -> PathClearance:
    """The certified clearance of every segment of a piecewise-linear path (waypoints as dicts
    or rows in the order of the variables); the scales are those at the first waypoint."""
    names = [v.name for v in analysis.variables]
    rows = [dict(zip(names, map(float, w))) if not isinstance(w, Mapping) else dict(w) for w in waypoints]
    if len(rows) < 2:
        raise RegionError("path_clearance: a path needs at least two waypoints")
    if options.get("scale") is None or set(options["scale"]) != set(options.get("over") or names):
        _, _, over, scales = _resolve(analysis, rows[0], options.get("over"), options.get("scale"),
                                      options.get("shape", "box"), options.get("tol", CLEARANCE_TOL),
                                      options.get("max_radius", MAX_RADIUS), options.get("parameters"))
        options = {**options, "scale": scales, "over": over}
    return PathClearance(tuple(segment_clearance(analysis, a, b, **options) for a, b in zip(rows, rows[1:])))


def closest_singularity(analysis: Results, config: Mapping[str, Any], **options: Any) -> Clearance:
    """The closest singular configuration (:attr:`Clearance.witness`, at ``r_out``) with the
    certificate that none lies nearer than ``r_in >= (1 - tol) r_out``; raises
    :class:`~gasing.regions.RegionError` when no singularity lies within ``max_radius`` or
    the gap could not be closed (the :class:`Clearance` of :func:`clearance` says how far it got)."""
    result = clearance(analysis, config, **options)
    if result.witness is None:
        raise RegionError(f"closest_singularity: no singular configuration within radius {result.max_radius:g} "
                          f"(certified free up to {result.r_in:.6g})")
    if result.status != "bounded":
        raise RegionError(f"closest_singularity: undecided ({result.summary()})")
    return result
