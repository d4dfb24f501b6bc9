"""Certified singularity-free regions: subdivide a box into free, singular and undecided boxes.

Each level bisects every box that is not yet proved free, along the dimension where the
mean-value form is widest (|∂F/∂x_i| · width_i), down to ``depth`` bisections. A box is

* **free** when, for every requested kind, some closed form of that kind provably has no
  zero in it (a rigorous interval enclosure excluding 0, :mod:`~gasing.regions.intervals`),
  or when a loop closure provably has no zero in it (no configuration of the mechanism lies
  in the box);
* **singular** (a leaf at the depth limit) when it holds a verified singular configuration,
  its *witness*: without loop closures, two points of the box where the rigorous enclosure
  of the condition has opposite signs — the intermediate value theorem along the segment
  between them, which lies in the box, proves a zero — refined by bisection on rigorous
  signs and then checked by the independent SVD rank test of
  :meth:`~gasing.Analysis.evaluate`; with loop closures, two points on the closures (found
  by Gauss–Newton projection) joined by a traced path on the closures, the root refined
  along it and checked by the same SVD test (which also checks the closure);
* **undecided** otherwise.

Sets that are common zeros of several polynomials (redundant conditions, constraint
singularities) get a witness only where the SVD test itself confirms one.
"""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable, Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import GasingError
from ..tolerances import ON_CLOSURE, PROJECTED, ROUNDOFF, SINGULAR_TOL, TINY
from . import DEFAULT_DEPTH
from .boxes import resolve, targets, witness_verified
from .report import Certification

if TYPE_CHECKING:
    from ..singularity.results import Results

__all__ = ["certify", "SINGULAR_TOL"]



def _excluded(poly, lo, hi):
    a, b = poly.enclose(lo, hi)
    return (a > 0) | (b < 0)


def _free_mask(tgts, closures, lo, hi, enclosure="best"):
    """Boxes proved free, and the smear (N, D) of the first condition (where to split)."""
    n = lo.shape[0]
    free = np.zeros(n, bool)
    for c in closures:
        free |= _excluded(c, lo, hi)
    smear = np.zeros(lo.shape)
    all_excluded = np.ones(n, bool)
    for t in tgts:
        excluded = np.zeros(n, bool)
        for k, p in enumerate(t.polynomials):
            if enclosure == "natural":  # the plain interval extension (a baseline)
                (a, b), s = p.natural(lo, hi), hi - lo
            else:
                (a, b), s = p.enclose(lo, hi, smear=True)
            if k == 0:  # each target's smear, relative: every target gets its dimensions split
                smear += s / (s.max(1, keepdims=True) + TINY)
            excluded |= (a > 0) | (b < 0)
        all_excluded &= excluded
    free |= all_excluded
    if not tgts:
        smear = hi - lo
    return free, smear


def _split(lo, hi, smear, root_width):
    """Bisect each box along its widest-smear dimension (ties and zero smear: widest relative)."""
    width = hi - lo
    rel = np.where(root_width > 0, width / np.where(root_width > 0, root_width, 1.0), 0.0)
    score = np.where(width > 0, smear + TINY * rel, -1.0)
    score = np.where(np.all(smear[:, width.any(0)] <= 0, axis=1)[:, None], rel, score)
    dim = np.argmax(score, axis=1)
    rows = np.arange(lo.shape[0])
    mid = 0.5 * (lo[rows, dim] + hi[rows, dim])
    hi1, lo2 = hi.copy(), lo.copy()
    hi1[rows, dim] = mid
    lo2[rows, dim] = mid
    return np.concatenate([lo, lo2]), np.concatenate([hi1, hi])


def _candidates(lo, hi, rng, count=64):
    """Points per box (M, P, D): the centre, corners (or a sample of them), random points."""
    m, d = lo.shape
    live = np.flatnonzero((hi - lo).max(0) > 0)
    pts = [0.5 * (lo + hi)]
    if len(live) <= 6:
        for bits in range(2 ** len(live)):
            x = lo.copy()
            for j, k in enumerate(live):
                if bits >> j & 1:
                    x[:, k] = hi[:, k]
            pts.append(x)
    else:
        for _ in range(count):
            pick = rng.integers(0, 2, size=(m, d)).astype(bool)
            pts.append(np.where(pick, hi, lo))
    for _ in range(count // 4):
        pts.append(np.clip(lo + rng.random((m, d)) * (hi - lo), lo, hi))
    return np.stack(pts, axis=1)


def _bisect(poly, a, b, sa, iterations=60):
    """Refine sign changes between points a (sign sa) and b (sign -sa), rigorously; rows."""
    for _ in range(iterations):
        mid = 0.5 * (a + b)
        s = poly.signs(mid)
        same = s == sa
        zero = s == 0
        a = np.where(same[:, None], mid, a)
        b = np.where((~same & ~zero)[:, None], mid, b)
        if np.all(zero | (np.abs(b - a).max(1) == 0)):
            break
        a = np.where(zero[:, None], mid, a)
        b = np.where(zero[:, None], mid, b)
    return 0.5 * (a + b)


def _sign_change_witnesses(poly, lo, hi, rng):
    """Rows with a rigorous sign change of ``poly`` in the box, and the refined roots."""
    pts = _candidates(lo, hi, rng)
    m, p, d = pts.shape
    v = poly.values(pts.reshape(-1, d)).reshape(m, p)
    rows = np.arange(m)
    a, b = pts[rows, np.argmax(v, 1)], pts[rows, np.argmin(v, 1)]
    sa, sb = poly.signs(a), poly.signs(b)
    ok = (sa > 0) & (sb < 0)
    roots = np.full((m, d), np.nan)
    if ok.any():
        roots[ok] = _bisect(poly, a[ok], b[ok], 1)
    # no sign change, but a candidate whose enclosure holds 0 (a zero on a face): the SVD
    # test alone decides for it
    rest = np.flatnonzero(~ok)
    if len(rest):
        z = pts[rest, np.argmin(np.abs(v[rest]), 1)]
        zero = poly.signs(z) == 0
        roots[rest[zero]] = z[zero]
        ok[rest[zero]] = True
    return ok, roots


def _project(closures, x, iterations=30):
    """Gauss–Newton (minimum-norm steps) onto the closures, rows of x; returns x, residual."""
    for _ in range(iterations):
        r = np.stack([c.values(x) for c in closures], axis=1)
        if np.all(np.abs(r) < PROJECTED):
            break
        J = np.stack([c.gradient_values(x) for c in closures], axis=1)  # (P, k, D)
        step = np.einsum("pdk,pk->pd", np.linalg.pinv(J), r)
        x = x - step
    r = np.stack([c.values(x) for c in closures], axis=1)
    return x, np.abs(r).max(1)


def _closure_witness(poly, closures, lo, hi, rng, steps=64):
    """A root of ``poly`` on the closures inside one box (numeric; None if none is found)."""
    pts = _candidates(lo[None], hi[None], rng)[0]
    pts, res = _project(closures, pts)
    scale = max(1.0, float(np.abs(hi).max()))
    inside = (res < ON_CLOSURE) & np.all((pts >= lo - ROUNDOFF * scale) & (pts <= hi + ROUNDOFF * scale), axis=1)
    pts = pts[inside]
    if len(pts) < 2:
        return None
    s = poly.signs(pts)
    if not (np.any(s > 0) and np.any(s < 0)):
        return None
    pairs = [(p, q) for p in pts[s > 0][:8] for q in pts[s < 0][:8]]
    for p, q in pairs:
        path, _ = _project(closures, p + np.linspace(0, 1, steps + 1)[:, None] * (q - p))
        inside = np.all((path >= lo - ROUNDOFF * scale) & (path <= hi + ROUNDOFF * scale))
        jumps = np.abs(np.diff(path, axis=0)).max() <= 4 * np.abs(q - p).max() / steps + ROUNDOFF
        if not (inside and jumps):
            continue
        sp_ = poly.signs(path)
        k = np.flatnonzero((sp_[:-1] > 0) & (sp_[1:] < 0))
        if not len(k):
            continue
        ta, tb = k[0] / steps, (k[0] + 1) / steps
        for _ in range(55):
            t = 0.5 * (ta + tb)
            x, _ = _project(closures, (p + t * (q - p))[None])
            sx = poly.signs(x)[0]
            if sx == 0:
                break
            ta, tb = (t, tb) if sx > 0 else (ta, t)
        return x[0]
    return None


def _witnesses(analysis, space, tgts, closures, lo, hi, tol, rng):
    """For leaf boxes: index -> (kind, witness) where a singular configuration is verified."""
    found = {}
    m = lo.shape[0]
    for t in tgts:
        todo = np.array([i for i in range(m) if i not in found], dtype=int)
        if not len(todo):
            break
        poly = t.polynomials[0]
        if closures:
            roots = {}
            for i in todo:
                x = _closure_witness(poly, closures, lo[i], hi[i], rng)
                if x is not None:
                    roots[i] = x
        else:
            ok, r = _sign_change_witnesses(poly, lo[todo], hi[todo], rng)
            roots = {int(i): r[k] for k, i in enumerate(todo) if ok[k]}
        if len(t.polynomials) > 1:  # common zeros: also try each box's centre
            for i in todo:
                roots.setdefault(int(i), 0.5 * (lo[i] + hi[i]))
        for i, x in roots.items():
            if witness_verified(analysis, space, x, t.kind, tol):
                found[i] = (t.kind, x)
    return found


def _arguments(depth: Any, max_boxes: Any, kinds: Any, tol: Any) -> tuple[int, int, tuple[str, ...], float]:
    """certify's arguments, checked (:mod:`gasing.regions.boxes`): depth and max_boxes bounded integers."""
    from .. import values
    from .boxes import MAX_BOXES, MAX_DEPTH, check_kinds, integer

    return (integer(depth, "certify: depth", 0, MAX_DEPTH), integer(max_boxes, "certify: max_boxes", 1, MAX_BOXES),
            check_kinds(kinds), values.tolerance(tol, "certify: tol"))


def certify(analysis: Results, box: Mapping[str, Any], depth: int = DEFAULT_DEPTH, kinds: str | Iterable[str] = ("essential",),
            limits: Mapping[str, Any] | None = None, parameters: Mapping[str, Any] | None = None,
            tol: float = SINGULAR_TOL,
            max_boxes: int = 200_000, seed: int = 0, progress: Callable[[int, int, float | None], Any] | None = None,
            enclosure: str = "best", witnesses: bool = True) -> Certification:
    """Partition a box into certified-free, singular and undecided sub-boxes.

    Parameters
    ----------
    analysis : gasing.Analysis
    box : dict
        ``{name: (lo, hi)}`` for every configuration variable (a number fixes one), and
        optionally for free design parameters.
    depth : int
        Bisections along any branch (each halves one dimension).
    kinds : sequence of str
        ``"essential"`` (the default: the singularity condition, or every one of
        ``analysis.conditions`` for a redundant mechanism), ``"leg"`` (each leg's own
        singularities), ``"constraint"`` (constraint singularities).
    limits : dict
        Joint or stroke limits ``{name: (lo, hi)}``: the box is cut down to them.
    parameters : dict
        Values for free parameters not in the box (default: the mechanism's).
    tol : float
        Relative smallest singular value at which a witness is accepted as singular.
    max_boxes : int
        Stop subdividing when a level would hold more boxes (the result says so).
    progress : callable or None
        Called as ``progress(level, active, free_fraction)`` after each level.
    enclosure : str
        ``"best"`` (natural ∩ mean-value ∩ monotonicity forms) or ``"natural"`` (the plain
        interval extension alone: a baseline, as rigorous and much looser).
    witnesses : bool
        Look for a verified singular configuration in each leaf box (False: every leaf box
        not proved free is undecided — for callers that need the free boxes alone).

    Returns
    -------
    Certification
    """
    start = time.perf_counter()
    if enclosure not in ("best", "natural"):
        raise GasingError(f"certify: enclosure must be 'best' or 'natural', got {enclosure!r}")
    depth, max_boxes, kinds, tol = _arguments(depth, max_boxes, kinds, tol)
    space = resolve(analysis, box, limits, parameters)
    tgts, closures = targets(analysis, space, kinds)
    rng = np.random.default_rng(seed)
    root_width = space.hi - space.lo
    lo, hi = space.lo[None, :].copy(), space.hi[None, :].copy()
    free_lo, free_hi = [], []
    truncated = False
    level = 0
    while True:
        if tgts or closures:
            free, smear = _free_mask(tgts, closures, lo, hi, enclosure)
        else:
            free, smear = np.zeros(len(lo), bool), hi - lo
        free_lo.append(lo[free])
        free_hi.append(hi[free])
        lo, hi, smear = lo[~free], hi[~free], smear[~free]
        if progress is not None:
            progress(level, len(lo), None)
        if level >= depth or not len(lo) or not (hi > lo).any():
            break
        if 2 * len(lo) > max_boxes:
            truncated = True
            break
        lo, hi = _split(lo, hi, smear, root_width)
        level += 1
    found = _witnesses(analysis, space, tgts, closures, lo, hi, tol, rng) if witnesses else {}
    singular = sorted(found)
    undecided = [i for i in range(len(lo)) if i not in found]
    return Certification(
        space=space,
        kinds=tuple(t.kind for t in tgts),
        depth=level,
        free=(np.concatenate(free_lo), np.concatenate(free_hi)),
        singular=(lo[singular], hi[singular]),
        undecided=(lo[undecided], hi[undecided]),
        witnesses=[found[i] for i in singular],
        truncated=truncated,
        seconds=time.perf_counter() - start,
        analysis=analysis,
    )
