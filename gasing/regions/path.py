"""Does a trajectory cross or touch a singularity? Rigorous enclosures along the path.

The path is piecewise linear between waypoints, q(τ) = a + τ (b − a) on each segment, or a
callable. On a sub-interval T of a segment the condition F(q(T)) is enclosed by the box
enclosure over the segment piece's bounding box, intersected with the mean-value form in τ,
``F(q(m)) + (∇F(box) · (b − a)) (T − m)``, and — when that directional derivative provably
keeps one sign — by the hull of the rigorous values at the ends (F is monotone there).
Sub-intervals whose enclosure contains 0 are bisected down to ``resolution``; what is left
is grouped into clusters: a cluster whose ends have rigorously opposite signs holds a
**crossing** (the intermediate value theorem), refined by bisection on rigorous signs;
one whose ends agree is a **touch** (the enclosure cannot exclude 0 there: a tangency, a
double crossing, or a near miss within the resolution; its ``verified`` flag says whether
the SVD test finds it singular).
"""

from __future__ import annotations

import numpy as np

from ..errors import ConfigurationError, GasingError
from .boxes import resolve, targets
from .intervals import U, RegionError

__all__ = ["check_path", "PathCheck", "Crossing"]

SINGULAR_TOL = 1e-7


class Crossing(tuple):
    """``(t, configuration)`` — with ``.kind`` ("crossing" or "touch"), ``.twist`` (the
    uncontrollable twist there, or None), ``.distance`` (relative smallest singular value),
    ``.verified`` (the SVD test finds it singular), ``.segment``."""

    def __new__(cls, t, configuration, kind, twist, distance, verified, segment):
        self = super().__new__(cls, (t, configuration))
        self.t, self.configuration, self.kind = t, configuration, kind
        self.twist, self.distance, self.verified, self.segment = twist, distance, verified, segment
        return self

    def __repr__(self):
        return f"Crossing(t={self.t:.12g}, kind={self.kind!r}, distance={self.distance:.3g})"


class PathCheck:
    """The result of :func:`check_path`.

    ``free`` is True when no crossing or touch was found (rigorous for piecewise-linear
    paths and for callables with a ``speed`` bound); ``crossings`` lists every crossing and
    touch as ``(t, configuration)`` with t in [0, 1] along the whole path (segment k of
    M − 1 covers [k/(M−1), (k+1)/(M−1)]); ``min_distance`` is the smallest relative
    smallest singular value (as ``gasing check`` reports it) over the sampled waypoints and
    the crossings, at ``min_distance_at``.
    """

    def __init__(self, crossings, min_distance, min_distance_at, certified, segments, waypoints=None, analysis=None):
        self.waypoints = waypoints
        self._analysis = analysis
        self.crossings = crossings
        self.min_distance = min_distance
        self.min_distance_at = min_distance_at
        self.certified = certified
        self.segments = segments

    @property
    def free(self):
        return not self.crossings

    @property
    def status(self):
        if any(c.kind == "crossing" or c.verified for c in self.crossings):
            return "singular"
        return "undecided" if self.crossings or not self.certified else "free"

    def as_dict(self):
        return {
            "status": self.status,
            "free": self.free,
            "certified": self.certified,
            "min_distance": self.min_distance,
            "min_distance_at": self.min_distance_at,
            "crossings": [
                {"t": c.t, "kind": c.kind, "configuration": c.configuration, "distance": c.distance,
                 "verified": c.verified, "twist": None if c.twist is None else {
                     "kind": c.twist.kind, "pitch": None if np.isinf(c.twist.pitch) else c.twist.pitch,
                     "direction": list(c.twist.direction), "point": None if c.twist.point is None else list(c.twist.point)}}
                for c in self.crossings
            ],
        }

    def __repr__(self):
        n = sum(c.kind == "crossing" for c in self.crossings)
        return (f"<PathCheck over {self.segments} segments: {self.status}, {n} crossing(s), "
                f"{len(self.crossings) - n} touch(es), min distance {self.min_distance:.3g}>")

    def plot(self, ax=None, samples=2001):
        """The condition along the path (piecewise linear through the waypoints), crossings marked."""
        from .plot import plot_path

        return plot_path(self, ax=ax, samples=samples)

    def _repr_html_(self):
        rows = "".join(f"<tr><td>{c.t:.9g}</td><td>{c.kind}</td><td>{c.distance:.2e}</td><td>"
                       f"{'' if c.twist is None else c.twist.kind}</td></tr>" for c in self.crossings)
        return (f"<p><b>Path</b> ({self.segments} segments): <b>{self.status}</b>, minimum distance "
                f"{self.min_distance:.3g}</p>" + (f"<table><tr><th>t</th><th>kind</th><th>distance</th>"
                                                 f"<th>twist</th></tr>{rows}</table>" if rows else ""))


def _waypoints(analysis, waypoints, names):
    if isinstance(waypoints, dict):
        cols = []
        for n in names:
            if n not in waypoints:
                raise RegionError(f"waypoints: no column for {n}")
            cols.append(np.asarray(waypoints[n], float))
        extra = set(waypoints) - set(names)
        if extra:
            raise RegionError(f"waypoints: unknown column(s) {', '.join(sorted(extra))}")
        return np.stack(cols, axis=1)
    rows = list(waypoints)
    if rows and isinstance(rows[0], dict):
        out = []
        for k, r in enumerate(rows):
            missing = [n for n in names if n not in r]
            if missing:
                raise RegionError(f"waypoint {k}: no value for {', '.join(missing)}")
            out.append([float(r[n]) for n in names])
        return np.array(out)
    arr = np.asarray(rows, float)
    if arr.ndim != 2 or arr.shape[1] != len(names):
        raise RegionError(f"waypoints: expected rows of {len(names)} values ({', '.join(names)})")
    return arr


def _check_closures(space, closures, labels, P, tol):
    if not closures:
        return
    mids = 0.5 * (P[1:] + P[:-1])
    for c, label in zip(closures, labels):
        scale = max(1.0, sum(abs(float(v)) for v in c.terms.values()))
        for pts, what in ((P, "waypoint"), (mids, "between waypoints")):
            r = np.abs(c.values(pts))
            bad = np.flatnonzero(r > tol * scale)
            if len(bad):
                k = int(bad[0])
                where = f"waypoint {k}" if what == "waypoint" else f"the path between waypoints {k} and {k + 1}"
                cfg = ", ".join(f"{n}={v:.6g}" for n, v in zip(space.names, pts[k]))
                raise ConfigurationError(f"{where} ({cfg}) leaves the closure {label!r} (residual {r[k]:.3g})")


def _excluded(poly, qa, d, t0, t1):
    """Sub-intervals [t0, t1] (local τ) of segments with start qa and direction d: excluded?
    And: monotone there with rigorously opposite end signs (exactly one crossing)."""
    x0, x1 = qa + t0[:, None] * d, qa + t1[:, None] * d
    slack = 4 * U * (np.abs(qa) + np.abs(d)) + 1e-300  # |computed q(t) - exact q(t)| per coordinate
    lo, hi = np.minimum(x0, x1) - slack, np.maximum(x0, x1) + slack
    (a, b), grads = poly.natural_and_gradient(lo, hi)  # the τ mean-value form below is tighter than the box's
    m = 0.5 * (t0 + t1)
    fm = poly.natural(qa + m[:, None] * d, qa + m[:, None] * d)
    dl, dh, mag = np.zeros(len(t0)), np.zeros(len(t0)), np.zeros(len(t0))
    off = np.zeros(len(t0))  # |∇F| · slack: moving a computed point onto the exact path
    for i, g in grads.items():
        p = (g[0] * d[:, i], g[1] * d[:, i])
        dl, dh = dl + np.minimum(*p), dh + np.maximum(*p)
        mag = mag + np.maximum(np.abs(p[0]), np.abs(p[1]))
        off = off + np.maximum(np.abs(g[0]), np.abs(g[1])) * slack[:, i]
    err = 2 * (len(grads) + 2) * U * mag + 1e-300
    dl, dh = dl - err, dh + err
    off = off * (1 + 8 * U) + 1e-300
    h = 0.5 * (t1 - t0) * (1 + 4 * U)
    p = np.maximum(np.abs(dl), np.abs(dh)) * h
    lo_mv, hi_mv = fm[0] - p * (1 + 4 * U) - off, fm[1] + p * (1 + 4 * U) + off
    a, b = np.maximum(a, lo_mv), np.minimum(b, hi_mv)
    mono = (dl > 0) | (dh < 0)
    single = np.zeros(len(t0), bool)
    if mono.any():
        e0, e1 = poly.natural(x0[mono], x0[mono]), poly.natural(x1[mono], x1[mono])
        o = off[mono]
        e0, e1 = (e0[0] - o, e0[1] + o), (e1[0] - o, e1[1] + o)
        a[mono] = np.maximum(a[mono], np.minimum(e0[0], e1[0]))
        b[mono] = np.minimum(b[mono], np.maximum(e0[1], e1[1]))
        # monotone with rigorously opposite end signs: exactly one simple crossing inside
        single[mono] = ((e0[0] > 0) & (e1[1] < 0)) | ((e0[1] < 0) & (e1[0] > 0))
    return (a > 0) | (b < 0), single


def _roots(poly, qa, d, t0, t1, s0):
    """Bisect rigorous sign changes on [t0, t1] (sign s0 at t0), all rows at once."""
    done = np.zeros(len(t0), bool)
    for _ in range(80):
        m = 0.5 * (t0 + t1)
        done |= (m <= t0) | (m >= t1)
        if done.all():
            break
        s = poly.signs(qa + m[:, None] * d)
        zero = (s == 0) & ~done
        t0 = np.where(zero, m, np.where(~done & (s == s0), m, t0))
        t1 = np.where(zero, m, np.where(~done & (s != s0), m, t1))
        done |= zero
    return 0.5 * (t0 + t1)


def check_path(analysis, waypoints, parameters=None, resolution=1e-10, tol=SINGULAR_TOL,
               closure_tol=1e-6, distance_points=256, derivative=None, speed=None, max_intervals=10_000):
    """Every crossing and touch of the singularity along a piecewise-linear path.

    Parameters
    ----------
    waypoints : array (M, n), list of dicts, dict of columns, or callable
        Configurations in the order of ``analysis.variables``; M >= 2. A callable
        ``q(t)``, t in [0, 1], returning the n values needs ``derivative`` (``q'(t)``).
    derivative, speed : callable, float or array
        For a callable path: its derivative, and a bound on |q_i'(t)| over [0, 1] (per
        variable or one for all). With ``speed`` the check is rigorous; without it the
        bound is estimated from ``derivative`` on each piece (and ``certified`` is False).
    parameters : dict
        Values of free parameters (default: the mechanism's).
    resolution : float
        Sub-intervals (in each segment's local parameter) shorter than this are not bisected.
    closure_tol : float
        Waypoints (and segment midpoints) off a loop closure by more than this (relative to
        the closure's coefficients) are an error naming the waypoint.
    distance_points : int
        How many waypoints (evenly spaced) get the SVD distance for ``min_distance``.
    max_intervals : int
        When more sub-intervals than this are still open (the path runs *along* the
        singular set), they are reported as touches without further bisection.
    """
    names = [v.name for v in analysis.variables]
    if callable(waypoints):
        return _check_callable(analysis, waypoints, derivative, speed, parameters, resolution, tol,
                               closure_tol, distance_points)
    P = _waypoints(analysis, waypoints, names)
    if len(P) < 2:
        raise RegionError("waypoints: a path needs at least two waypoints")
    if not np.all(np.isfinite(P)):
        k = int(np.flatnonzero(~np.all(np.isfinite(P), axis=1))[0])
        raise RegionError(f"waypoint {k}: values must be finite")
    space = resolve(analysis, {n: (float(P[:, i].min()), float(P[:, i].max())) for i, n in enumerate(names)},
                    parameters=parameters, where="waypoints")
    tgts, closures = targets(analysis, space, ("essential",))
    _single(tgts)
    _check_closures(space, closures, [label for label, _ in analysis.closures], P, closure_tol)
    poly = tgts[0].polynomials[0]
    qa, d = P[:-1], P[1:] - P[:-1]
    nseg = len(qa)
    seg = np.arange(nseg)
    t0, t1 = np.zeros(nseg), np.ones(nseg)
    left = []
    while len(seg):
        excluded, single = _excluded(poly, qa[seg], d[seg], t0, t1)
        keep = ~excluded
        seg, t0, t1, single = seg[keep], t0[keep], t1[keep], single[keep]
        small = ((t1 - t0) <= resolution) | single
        left += list(zip(seg[small], t0[small], t1[small]))
        seg, t0, t1 = seg[~small], t0[~small], t1[~small]
        if 2 * len(seg) > max_intervals:
            left += list(zip(seg, t0, t1))
            break
        m = 0.5 * (t0 + t1)
        seg, t0, t1 = np.concatenate([seg, seg]), np.concatenate([t0, m]), np.concatenate([m, t1])
    crossings = []
    for pieces in _clusters(sorted(left)):
        # rigorous signs at every boundary of the cluster's pieces (segments meet at waypoints)
        points = [(k, a) for k, a, _ in pieces] + [(pieces[-1][0], pieces[-1][2])]
        signs = [poly.signs((qa[k] + t * d[k])[None])[0] for k, t in points]
        kind = "crossing" if signs[0] * signs[-1] < 0 else "touch"
        where = None
        for i, (k, a, b) in enumerate(pieces):
            if signs[i] * signs[i + 1] < 0:
                where = (k, float(_roots(poly, qa[k][None], d[k][None], np.array([a]), np.array([b]),
                                         np.array([signs[i]]))[0]))
                break
        if where is None:
            zeros = [p for p, sg in zip(points, signs) if sg == 0]
            k, a, b = pieces[len(pieces) // 2]
            where = zeros[len(zeros) // 2] if zeros else (k, 0.5 * (a + b))
        k, tau = where
        crossings.append(_event(analysis, space, qa[k] + tau * d[k], (k + tau) / nseg, kind, tol, int(k)))
    crossings.sort(key=lambda c: c.t)
    idx = np.unique(np.linspace(0, len(P) - 1, min(len(P), distance_points)).round().astype(int))
    best, at = np.inf, None
    for i in idx:
        g = _distance(analysis, space, P[i])
        if g < best:
            best, at = g, space.point(P[i])
    for c in crossings:
        if c.distance < best:
            best, at = c.distance, c.configuration
    return PathCheck(crossings, float(best), at, True, nseg, P, analysis)


def _clusters(left):
    """Group contiguous sub-intervals ``(segment, t0, t1)`` — across segments too, where one
    ends at τ = 1 and the next starts at τ = 0 — into lists of pieces, one per segment."""
    out = []
    for k, a, b in left:
        k, a, b = int(k), float(a), float(b)
        if out:
            pk, pa, pb = out[-1][-1]
            if pk == k and a <= pb:
                out[-1][-1] = (k, pa, max(pb, b))
                continue
            if pk == k - 1 and pb == 1.0 and a == 0.0:
                out[-1].append((k, a, b))
                continue
        out.append([(k, a, b)])
    return out


def _distance(analysis, space, x):
    try:
        return float(analysis.evaluate(space.analysis_config(x))["normalized"])
    except GasingError:
        return 0.0


def _event(analysis, space, x, t, kind, tol, segment):
    cfg = space.point(x)
    g = _distance(analysis, space, x)
    twist = None
    if g <= tol:
        try:
            twist = analysis.uncontrollable_twist(space.analysis_config(x), tol=tol)
        except GasingError:
            twist = None
    return Crossing(float(t), cfg, kind, twist, g, g <= tol, segment)


def _single(tgts):
    if len(tgts[0].polynomials) > 1:
        raise RegionError("check_path: a redundantly actuated mechanism (several conditions that vanish together) "
                          "is not supported yet; certify boxes along the path instead")


def _along(fn, t, n, what):
    """Evaluate a path callable at the parameter values t: array (len(t), n)."""
    out = []
    for x in np.atleast_1d(t):
        v = np.asarray(fn(float(x)), float).reshape(-1)
        if v.shape != (n,) or not np.all(np.isfinite(v)):
            raise RegionError(f"{what}({x:g}) must return {n} finite values")
        out.append(v)
    return np.array(out)


def _check_callable(analysis, fn, derivative, speed, parameters, resolution, tol, closure_tol, distance_points,
                    pieces=256):
    """A callable path: box enclosures q(m) ± L h of each piece, bisected like the segments."""
    if derivative is None or not callable(derivative):
        raise RegionError("check_path: a callable path needs its derivative (derivative=callable)")
    names = [v.name for v in analysis.variables]
    n = len(names)
    grid = np.linspace(0.0, 1.0, pieces + 1)
    P = _along(fn, grid, n, "path")
    V = _along(derivative, grid, n, "derivative")
    bound = None if speed is None else np.broadcast_to(np.asarray(speed, float), (n,))
    del V  # the derivative is checked to be callable and well-formed here
    space = resolve(analysis, {m: (float(a), float(b)) for m, a, b in zip(names, P.min(0), P.max(0))},
                    parameters=parameters, where="path")
    tgts, closures = targets(analysis, space, ("essential",))
    _single(tgts)
    _check_closures(space, closures, [label for label, _ in analysis.closures], P, closure_tol)
    poly = tgts[0].polynomials[0]
    t0, t1 = grid[:-1].copy(), grid[1:].copy()
    left = []
    while len(t0):
        m = 0.5 * (t0 + t1)
        qm = _along(fn, m, n, "path")
        if bound is None:
            L = np.maximum(np.abs(_along(derivative, m, n, "derivative")),
                           np.maximum(np.abs(_along(derivative, t0, n, "derivative")),
                                      np.abs(_along(derivative, t1, n, "derivative")))) * 1.5
        else:
            L = np.broadcast_to(bound, qm.shape)
        h = (0.5 * (t1 - t0))[:, None] * L * (1 + 8 * U) + 1e-300
        a, b = poly.enclose(qm - h, qm + h)
        keep = ~((a > 0) | (b < 0))
        t0, t1 = t0[keep], t1[keep]
        small = (t1 - t0) <= resolution
        left += [(0, x, y) for x, y in zip(t0[small], t1[small])]
        t0, t1 = t0[~small], t1[~small]
        m = 0.5 * (t0 + t1)
        t0, t1 = np.concatenate([t0, m]), np.concatenate([m, t1])
    crossings = []
    for cluster in _clusters(sorted(left)):
        a, b = cluster[0][1], cluster[-1][2]
        s0, s1 = (poly.signs(_along(fn, [x], n, "path"))[0] for x in (a, b))
        kind = "crossing" if s0 * s1 < 0 else "touch"
        if kind == "crossing":
            for _ in range(80):
                m = 0.5 * (a + b)
                if m <= a or m >= b:
                    break
                sm = poly.signs(_along(fn, [m], n, "path"))[0]
                if sm == 0:
                    a = b = m
                    break
                a, b = (m, b) if sm == s0 else (a, m)
        t = 0.5 * (a + b)
        crossings.append(_event(analysis, space, _along(fn, [t], n, "path")[0], t, kind, tol, 0))
    idx = np.unique(np.linspace(0, pieces, min(pieces + 1, distance_points)).round().astype(int))
    best, at = np.inf, None
    for i in idx:
        g = _distance(analysis, space, P[i])
        if g < best:
            best, at = g, space.point(P[i])
    for c in crossings:
        if c.distance < best:
            best, at = c.distance, c.configuration
    return PathCheck(crossings, float(best), at, bound is not None, pieces, P, analysis)
