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

import numbers
from collections.abc import Callable, Iterable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import ArgumentTypeError, ConfigurationError, GasingError
from ..text import describe, shorten
from ..tolerances import CLOSURE, SINGULAR_TOL, TINY
from ..values import VALUE_LIMIT, as_float, tolerance
from .boxes import Space, Target, integer, real, resolve, targets
from .intervals import Polynomial, RegionError, U
from .report import figure_png, img_tag

if TYPE_CHECKING:
    from ..singularity.results import Results

__all__ = ["check_path", "PathCheck", "Crossing"]


class Crossing(tuple):
    """``(t, configuration)`` — with ``.kind`` ("crossing" or "touch"), ``.twist`` (the
    uncontrollable twist there, or None), ``.distance`` (relative smallest singular value),
    ``.verified`` (the SVD test finds it singular), ``.segment``."""

    t: float
    configuration: dict[str, float]
    kind: str
    twist: Any
    distance: float
    verified: bool
    segment: int

    def __new__(cls, t: float, configuration: dict[str, float], kind: str, twist: Any, distance: float,
                verified: bool, segment: int) -> Crossing:
        self = super().__new__(cls, (t, configuration))
        self.t, self.configuration, self.kind = t, configuration, kind
        self.twist, self.distance, self.verified, self.segment = twist, distance, verified, segment
        return self

    def __repr__(self) -> str:
        return f"Crossing(t={self.t:.12g}, kind={self.kind!r}, distance={self.distance:.3g})"

    def __reduce__(self) -> tuple[Any, ...]:  # copy, deepcopy and pickle: rebuilt from its fields
        return (Crossing, (self.t, self.configuration, self.kind, self.twist, self.distance, self.verified, self.segment))


class PathCheck:
    """The result of :func:`check_path`.

    ``free`` is True when no crossing or touch was found (rigorous for piecewise-linear
    paths and for callables with a ``speed`` bound); ``crossings`` lists every crossing and
    touch as ``(t, configuration)`` with t in [0, 1] along the whole path (segment k of
    M − 1 covers [k/(M−1), (k+1)/(M−1)]); ``min_distance`` is the smallest relative
    smallest singular value (as ``gasing check`` reports it) over the sampled waypoints and
    the crossings, at ``min_distance_at``.
    """

    def __init__(self, crossings: list[Crossing], min_distance: float, min_distance_at: dict[str, float] | None,
                 certified: bool, segments: int, waypoints: np.ndarray | None = None, analysis: Results | None = None) -> None:
        self.waypoints = waypoints
        self.analysis = analysis
        self.crossings = crossings
        self.min_distance = min_distance
        self.min_distance_at = min_distance_at
        self.certified = certified
        self.segments = segments
        #: With ``check_path(..., clearance=True)``: the certified clearance of every segment
        #: (:class:`~gasing.regions.clearance.PathClearance`), else None.
        self.clearance: Any = None

    @property
    def free(self) -> bool:
        """No crossing and no touch found."""
        return not self.crossings

    @property
    def status(self) -> str:
        """``"singular"`` (a crossing, or a verified touch), ``"undecided"`` or ``"free"``."""
        if any(c.kind == "crossing" or c.verified for c in self.crossings):
            return "singular"
        return "undecided" if self.crossings or not self.certified else "free"

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready: status, the distance and every crossing with its twist (and the clearance, if asked)."""
        out = {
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
        if self.clearance is not None:
            out["clearance"] = self.clearance.as_dict()
        return out

    def __repr__(self) -> str:
        n = sum(c.kind == "crossing" for c in self.crossings)
        return (f"<PathCheck over {self.segments} segments: {self.status}, {n} crossing(s), "
                f"{len(self.crossings) - n} touch(es), min distance {self.min_distance:.3g}>")

    def plot(self, ax: Any = None, samples: int = 2001) -> Any:
        """The condition along the path (piecewise linear through the waypoints), crossings marked."""
        from .plot import plot_path

        return plot_path(self, ax=ax, samples=samples)

    def _repr_html_(self) -> str:
        rows = "".join(f"<tr><td>{c.t:.9g}</td><td>{c.kind}</td><td>{c.distance:.2e}</td><td>"
                       f"{'' if c.twist is None else c.twist.kind}</td></tr>" for c in self.crossings)
        picture = img_tag(figure_png(lambda ax: self.plot(ax=ax), size=(6, 3.2))) if self.analysis is not None else ""
        return (f"<p><b>Path</b> ({self.segments} segments): <b>{self.status}</b>, minimum distance "
                f"{self.min_distance:.3g}</p>" + (f"<table><tr><th>t</th><th>kind</th><th>distance</th>"
                                                 f"<th>twist</th></tr>{rows}</table>" if rows else "") + picture)


def _waypoints(analysis: Results, waypoints: Any, names: list[str]) -> np.ndarray:
    """Waypoints given as an array, a list of dicts or a dict of columns, as an array (M, n)."""
    if isinstance(waypoints, dict):
        cols = []
        for n in names:
            if n not in waypoints:
                raise RegionError(f"waypoints: no column for {n}")
            col = _floats(waypoints[n], f"waypoints: column {n}")
            if col.ndim != 1:
                raise RegionError(f"waypoints: column {n}: expected a sequence of values, got an array of shape "
                                  f"{col.shape}")
            cols.append(col)
        extra = set(waypoints) - set(names)
        if extra:
            raise RegionError(f"waypoints: unknown column(s) {shorten(', '.join(sorted(map(str, extra))))}")
        if len({c.shape[0] for c in cols}) > 1:
            raise RegionError("waypoints: the columns have different lengths (" +
                              ", ".join(f"{n}: {c.shape[0]}" for n, c in zip(names, cols)) + ")")
        return np.stack(cols, axis=1)
    if isinstance(waypoints, (str, bytes)) or not isinstance(waypoints, Iterable):
        raise ArgumentTypeError(f"check_path: waypoints must be an array (M, {len(names)}), a list of dicts, a dict of "
                                f"columns or a callable, got {describe(waypoints)}")
    rows = list(waypoints)
    if rows and isinstance(rows[0], dict):
        out = []
        for k, r in enumerate(rows):
            if not isinstance(r, dict):
                raise ArgumentTypeError(f"waypoint {k}: expected a dict like waypoint 0, got {describe(r)}")
            missing = [n for n in names if n not in r]
            if missing:
                raise RegionError(f"waypoint {k}: no value for {', '.join(missing)}")
            out.append([_float(r[n], f"waypoint {k}: {n}") for n in names])
        return np.array(out)
    arr = _floats(rows, "waypoints")
    if arr.ndim != 2 or arr.shape[1] != len(names):
        raise RegionError(f"waypoints: expected rows of {len(names)} values ({', '.join(names)})")
    return arr


def _float(value: Any, what: str) -> float:
    """One waypoint value: a real number (a bool or a string is no number here)."""
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        value = value[()]
    if isinstance(value, (bool, np.bool_, str, bytes)) or not isinstance(value, numbers.Real):
        raise ArgumentTypeError(f"{what}: expected a number, got {describe(value)}")
    return as_float(value)


def _floats(value: Any, what: str) -> np.ndarray:
    """An array of real numbers (not strings, not objects)."""
    try:
        arr = np.asarray(value)
    except (TypeError, ValueError):
        raise ArgumentTypeError(f"{what}: expected numbers, got {describe(value)}") from None
    if arr.dtype.kind not in "iuf":
        raise ArgumentTypeError(f"{what}: expected numbers, got an array of {arr.dtype}")
    return arr.astype(float)


def _check_closures(space: Space, closures: Sequence[Polynomial], labels: Sequence[str], P: np.ndarray,
                    tol: float) -> None:
    """Every waypoint and segment midpoint on every loop closure (else an error naming it)."""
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


def _excluded(poly: Polynomial, qa: np.ndarray, d: np.ndarray, t0: np.ndarray,
              t1: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Sub-intervals [t0, t1] (local τ) of segments with start qa and direction d: excluded?
    And: monotone there with rigorously opposite end signs (exactly one crossing)."""
    x0, x1 = qa + t0[:, None] * d, qa + t1[:, None] * d
    slack = 4 * U * (np.abs(qa) + np.abs(d)) + TINY  # |computed q(t) - exact q(t)| per coordinate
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
    err = 2 * (len(grads) + 2) * U * mag + TINY
    dl, dh = dl - err, dh + err
    off = off * (1 + 8 * U) + TINY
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


def _roots(poly: Polynomial, qa: np.ndarray, d: np.ndarray, t0: np.ndarray, t1: np.ndarray,
           s0: np.ndarray) -> np.ndarray:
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


def _path_points(analysis: Results, waypoints: Any, names: list[str]) -> np.ndarray:
    """The waypoints as an array (M, n), at least two, all finite."""
    P = _waypoints(analysis, waypoints, names)
    if len(P) < 2:
        raise RegionError("waypoints: a path needs at least two waypoints")
    if not np.all(np.isfinite(P)):
        k = int(np.flatnonzero(~np.all(np.isfinite(P), axis=1))[0])
        raise RegionError(f"waypoint {k}: values must be finite")
    big = np.abs(P) > VALUE_LIMIT
    if big.any():
        k, i = (int(x[0]) for x in np.nonzero(big))
        raise RegionError(f"waypoint {k}: {names[i]} = {P[k, i]:g} is out of range; values are finite with magnitude "
                          f"at most {VALUE_LIMIT:g}")
    return P


def _condition_along(analysis: Results, P: np.ndarray, parameters: dict[str, Any] | None, closure_tol: float,
                     where: str) -> tuple[Space, Polynomial]:
    """The space of the path's bounding box and the essential condition over it, after
    checking that the points ``P`` lie on the loop closures."""
    names = [v.name for v in analysis.variables]
    space = resolve(analysis, {n: (float(a), float(b)) for n, a, b in zip(names, P.min(0), P.max(0))},
                    parameters=parameters, where=where)
    tgts, closures = targets(analysis, space, ("essential",))
    _single(tgts)
    _check_closures(space, closures, [label for label, _ in analysis.closures], P, closure_tol)
    return space, tgts[0].polynomials[0]


def _open_pieces(poly: Polynomial, qa: np.ndarray, d: np.ndarray, resolution: float,
                 max_intervals: int) -> list[tuple[int, float, float]]:
    """Bisect every segment until each piece is excluded, holds exactly one simple crossing,
    or is shorter than ``resolution``: the pieces left ``(segment, t0, t1)``."""
    nseg = len(qa)
    seg = np.arange(nseg)
    t0, t1 = np.zeros(nseg), np.ones(nseg)
    left: list[tuple[int, float, float]] = []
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
    return left


def _segment_event(poly: Polynomial, qa: np.ndarray, d: np.ndarray,
                   pieces: list[tuple[int, float, float]]) -> tuple[str, int, float]:
    """``(kind, segment, τ)`` of one cluster of pieces: a crossing (rigorously opposite signs
    at its ends) refined by bisection, else a touch at a zero or the middle piece."""
    # rigorous signs at every boundary of the cluster's pieces (segments meet at waypoints)
    points = [(k, a) for k, a, _ in pieces] + [(pieces[-1][0], pieces[-1][2])]
    signs = [poly.signs((qa[k] + t * d[k])[None])[0] for k, t in points]
    kind = "crossing" if signs[0] * signs[-1] < 0 else "touch"
    for i, (k, a, b) in enumerate(pieces):
        if signs[i] * signs[i + 1] < 0:
            tau = _roots(poly, qa[k][None], d[k][None], np.array([a]), np.array([b]), np.array([signs[i]]))[0]
            return kind, k, float(tau)
    zeros = [p for p, sg in zip(points, signs) if sg == 0]
    k, a, b = pieces[len(pieces) // 2]
    k, tau = zeros[len(zeros) // 2] if zeros else (k, 0.5 * (a + b))
    return kind, k, tau


def _closest(analysis: Results, space: Space, points: np.ndarray, count: int,
             crossings: list[Crossing]) -> tuple[float, dict[str, float] | None]:
    """The smallest SVD distance over ``count`` evenly spaced points and the crossings, and where."""
    idx = np.unique(np.linspace(0, len(points) - 1, min(len(points), count)).round().astype(int))
    best, at = np.inf, None
    for i in idx:
        g = _distance(analysis, space, points[i])
        if g < best:
            best, at = g, space.point(points[i])
    for c in crossings:
        if c.distance < best:
            best, at = c.distance, c.configuration
    return float(best), at


def check_path(analysis: Results, waypoints: Any, parameters: dict[str, Any] | None = None, resolution: float = 1e-10,
               tol: float = SINGULAR_TOL, closure_tol: float = CLOSURE, distance_points: int = 256,
               derivative: Callable[[float], Any] | None = None, speed: Any = None,
               max_intervals: int = 10_000, clearance: bool | dict[str, Any] = False) -> PathCheck:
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
    clearance : bool or dict
        Also the certified clearance of every segment (``.clearance``, a
        :class:`~gasing.regions.clearance.PathClearance`: the minimum overall and where it is
        attained); a dict passes options to :func:`~gasing.regions.clearance.path_clearance`
        (``over``, ``scale``, ``shape``, ``tol``, ``kinds``). Piecewise-linear paths only.
    """
    if callable(waypoints) and clearance:
        raise RegionError("check_path: clearance=True needs waypoints (a piecewise-linear path), not a callable")
    resolution, tol, closure_tol, distance_points, max_intervals = _arguments(
        resolution, tol, closure_tol, distance_points, max_intervals)
    if callable(waypoints):
        return _check_callable(analysis, waypoints, derivative, speed, parameters, resolution, tol,
                               closure_tol, distance_points)
    P = _path_points(analysis, waypoints, [v.name for v in analysis.variables])
    space, poly = _condition_along(analysis, P, parameters, closure_tol, "waypoints")
    qa, d = P[:-1], P[1:] - P[:-1]
    nseg = len(qa)
    crossings = []
    for pieces in _clusters(sorted(_open_pieces(poly, qa, d, resolution, max_intervals))):
        kind, k, tau = _segment_event(poly, qa, d, pieces)
        crossings.append(_event(analysis, space, qa[k] + tau * d[k], (k + tau) / nseg, kind, tol, int(k)))
    crossings.sort(key=lambda c: c.t)
    best, at = _closest(analysis, space, P, distance_points, crossings)
    result = PathCheck(crossings, best, at, True, nseg, P, analysis)
    if clearance:
        from .clearance import path_clearance

        result.clearance = path_clearance(analysis, P, parameters=parameters,
                                          **(clearance if isinstance(clearance, dict) else {}))
    return result


def _arguments(resolution: Any, tol: Any, closure_tol: Any, distance_points: Any,
               max_intervals: Any) -> tuple[float, float, float, int, int]:
    """check_path's options, checked: resolution in (0, 1) (a piece of a segment; 0 would
    bisect forever), tol a tolerance, closure_tol positive, the counts bounded integers."""
    return (real(resolution, "check_path: resolution", 0.0, 1.0, open_hi=True), tolerance(tol, "check_path: tol"),
            real(closure_tol, "check_path: closure_tol", 0.0, 1.0),
            integer(distance_points, "check_path: distance_points", 0, 10**7),
            integer(max_intervals, "check_path: max_intervals", 1, 10**8))


def _clusters(left: Sequence[tuple[Any, Any, Any]]) -> list[list[tuple[int, float, float]]]:
    """Group contiguous sub-intervals ``(segment, t0, t1)`` — across segments too, where one
    ends at τ = 1 and the next starts at τ = 0 — into lists of pieces, one per segment."""
    out: list[list[tuple[int, float, float]]] = []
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


def _distance(analysis: Results, space: Space, x: np.ndarray) -> float:
    """The relative smallest singular value at a point (0 where it cannot be evaluated)."""
    try:
        return float(analysis.evaluate(space.analysis_config(x))["normalized"])
    except GasingError:
        return 0.0


def _event(analysis: Results, space: Space, x: np.ndarray, t: float, kind: str, tol: float, segment: int) -> Crossing:
    """The crossing or touch at a point: its distance, and the uncontrollable twist if singular."""
    cfg = space.point(x)
    g = _distance(analysis, space, x)
    twist = None
    if g <= tol:
        try:
            twist = analysis.uncontrollable_twist(space.analysis_config(x), tol=tol)
        except GasingError:
            twist = None
    return Crossing(float(t), cfg, kind, twist, g, g <= tol, segment)


def _single(tgts: list[Target]) -> None:
    """Refuse several conditions vanishing together (a redundantly actuated mechanism)."""
    if len(tgts[0].polynomials) > 1:
        raise RegionError("check_path: a redundantly actuated mechanism (several conditions that vanish together) "
                          "is not supported yet; certify boxes along the path instead")


def _along(fn: Callable[[float], Any], t: Any, n: int, what: str) -> np.ndarray:
    """Evaluate a path callable at the parameter values t: array (len(t), n)."""
    out = []
    for x in np.atleast_1d(t):
        v = np.asarray(fn(float(x)), float).reshape(-1)
        if v.shape != (n,) or not np.all(np.isfinite(v)):
            raise RegionError(f"{what}({x:g}) must return {n} finite values")
        out.append(v)
    return np.array(out)


def _piece_speed(derivative: Callable[[float], Any], bound: np.ndarray | None, t0: np.ndarray, t1: np.ndarray,
                 m: np.ndarray, n: int) -> np.ndarray:
    """A bound on |q'| on each piece: ``speed`` as given, else 1.5 × the largest |q'| at its ends and middle."""
    if bound is not None:
        return np.broadcast_to(bound, (len(m), n))
    return np.maximum(np.abs(_along(derivative, m, n, "derivative")),
                      np.maximum(np.abs(_along(derivative, t0, n, "derivative")),
                                 np.abs(_along(derivative, t1, n, "derivative")))) * 1.5


def _open_callable_pieces(poly: Polynomial, fn: Callable[[float], Any], derivative: Callable[[float], Any],
                          bound: np.ndarray | None, grid: np.ndarray, resolution: float,
                          n: int) -> list[tuple[int, float, float]]:
    """Bisect the pieces of a callable path (box enclosures q(m) ± L h) until each is excluded
    or shorter than ``resolution``: the pieces left ``(0, t0, t1)``."""
    t0, t1 = grid[:-1].copy(), grid[1:].copy()
    left: list[tuple[int, float, float]] = []
    while len(t0):
        m = 0.5 * (t0 + t1)
        qm = _along(fn, m, n, "path")
        L = _piece_speed(derivative, bound, t0, t1, m, n)
        h = (0.5 * (t1 - t0))[:, None] * L * (1 + 8 * U) + TINY
        a, b = poly.enclose(qm - h, qm + h)
        keep = ~((a > 0) | (b < 0))
        t0, t1 = t0[keep], t1[keep]
        small = (t1 - t0) <= resolution
        left += [(0, x, y) for x, y in zip(t0[small], t1[small])]
        t0, t1 = t0[~small], t1[~small]
        m = 0.5 * (t0 + t1)
        t0, t1 = np.concatenate([t0, m]), np.concatenate([m, t1])
    return left


def _callable_event(poly: Polynomial, fn: Callable[[float], Any], a: float, b: float, n: int) -> tuple[str, float]:
    """``(kind, t)`` of a cluster [a, b] of a callable path: a crossing refined by bisection on
    rigorous signs, else a touch at its middle."""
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
    return kind, 0.5 * (a + b)


def _check_callable(analysis: Results, fn: Callable[[float], Any], derivative: Callable[[float], Any] | None, speed: Any,
                    parameters: dict[str, Any] | None, resolution: float, tol: float, closure_tol: float,
                    distance_points: int, pieces: int = 256) -> PathCheck:
    """A callable path: box enclosures q(m) ± L h of each piece, bisected like the segments."""
    if derivative is None or not callable(derivative):
        raise RegionError("check_path: a callable path needs its derivative (derivative=callable)")
    n = len(analysis.variables)
    grid = np.linspace(0.0, 1.0, pieces + 1)
    P = _along(fn, grid, n, "path")
    _along(derivative, grid, n, "derivative")  # the derivative is checked to be callable and well-formed here
    bound = None if speed is None else np.broadcast_to(np.asarray(speed, float), (n,))
    space, poly = _condition_along(analysis, P, parameters, closure_tol, "path")
    crossings = []
    for cluster in _clusters(sorted(_open_callable_pieces(poly, fn, derivative, bound, grid, resolution, n))):
        kind, t = _callable_event(poly, fn, cluster[0][1], cluster[-1][2], n)
        crossings.append(_event(analysis, space, _along(fn, [t], n, "path")[0], t, kind, tol, 0))
    best, at = _closest(analysis, space, P, distance_points, crossings)
    return PathCheck(crossings, best, at, bound is not None, pieces, P, analysis)
