"""Shared machinery of the catalogue tests: derivations (cached, with a time limit) and
1-D slices through the configuration space on the loop closures."""

from __future__ import annotations

import functools
import signal

import numpy as np
import sympy as sp
from independent_catalogue import MODELS

import gasing

#: Seconds one derivation may take inside the tests before it counts as a failure.
DERIVE_LIMIT = 60

#: Relative thresholds: the independent model's σ_n/σ_1 and gasing's |condition| relative
#: to its scale along a slice (or over a random sample).
SINGULAR = 1e-7
REGULAR = 1e-6


class DerivationTimeout(Exception):
    pass


@functools.cache
def _derive(name):
    def alarm(signum, frame):
        raise DerivationTimeout(f"{name}: derivation took more than {DERIVE_LIMIT} s")

    old = signal.signal(signal.SIGALRM, alarm)
    signal.alarm(DERIVE_LIMIT)
    try:
        return ("ok", gasing.analyze(gasing.models.bundled(name), numeric=True))
    except Exception as e:  # noqa: BLE001 - re-raised by derived(), cached so it costs once
        return ("error", e)
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)


def derived(name):
    """``gasing.analyze(bundled(name), numeric=True)``, once per run; re-raises its error."""
    status, value = _derive(name)
    if status == "error":
        raise value
    return value


def conditions_of(an):
    """The list of polynomials that vanish together (``an.conditions`` when the engine has
    it, else ``[an.condition]``), as one numpy function q -> array (K, ...)."""
    exprs = list(getattr(an, "conditions", None) or [an.condition])
    subs = {p: v for p, v in an.parameters.items() if p in an.free_parameters}
    exprs = [sp.sympify(e).xreplace(subs) for e in exprs]
    fn = sp.lambdify(list(an.variables), exprs, "numpy", cse=True)

    def f(q):
        q = np.asarray(q, float)
        cols = [q[..., i] for i in range(q.shape[-1])]
        out = fn(*cols)
        return np.stack(np.broadcast_arrays(*[np.asarray(o, float) + 0 * cols[0] for o in out]))

    return f


def function_of(an, expr):
    """A numpy function q -> value of one expression in the analysis' variables."""
    subs = {p: v for p, v in an.parameters.items()}
    fn = sp.lambdify(list(an.variables), sp.sympify(expr).xreplace(subs), "numpy")
    return lambda q: np.asarray(fn(*[np.asarray(q, float)[..., i] for i in range(len(an.variables))]), float) + 0.0


def model(name):
    return MODELS[name]


class Slice:
    """A straight segment p0 + t·e in a model's chart, mapped onto the closures.

    ``runs`` are the index ranges of consecutive grid points where the mechanism can be
    assembled (same branch), so brackets never jump across a gap.
    """

    def __init__(self, m, p0, e, branch, half=1.0, n=161):
        self.m, self.p0, self.e, self.branch = m, np.asarray(p0, float), np.asarray(e, float), branch
        self.t = np.linspace(-half, half, n)
        # continuation outwards from the middle: each point's closure solve starts at its neighbour's
        qs = [None] * n
        mid = n // 2
        for order in (range(mid, n), range(mid - 1, -1, -1)):
            near = qs[mid] if order.start != mid else None
            for i in order:
                qs[i] = self.m.chart(self.p0 + self.t[i] * self.e, self.branch, near=near)
                near = qs[i] if qs[i] is not None else near
        self.valid = np.array([q is not None for q in qs])
        width = len(m.names)
        self.qs = np.array([q if q is not None else np.full(width, np.nan) for q in qs])

    def q(self, t):
        """The configuration at t, continued from the nearest grid point."""
        i = int(np.argmin(np.where(self.valid, np.abs(self.t - t), np.inf)))
        near = self.qs[i] if self.valid[i] else None
        return self.m.chart(self.p0 + t * self.e, self.branch, near=near)

    def runs(self):
        out, start = [], None
        for i, ok in enumerate(self.valid):
            if ok and start is None:
                start = i
            if (not ok or i == len(self.valid) - 1) and start is not None:
                end = i if ok else i - 1
                if end > start:
                    out.append((start, end))
                start = None
        return out

    def sign_roots(self, f, limit=None):
        """Zeros of a scalar function of q where it changes sign, by bisection to 1e-13 in t.

        A bracket whose bisection does not end at a small value (|f| ≥ 1e-6 of the slice's
        largest) is a jump of the chart (two assembly modes meeting), not a zero, and is
        left out."""
        vals = np.full(len(self.t), np.nan)
        idx = np.where(self.valid)[0]
        vals[idx] = f(self.qs[idx])
        roots = []
        for a, b in self.runs():
            for i in range(a, b):
                if limit is not None and len(roots) >= limit:
                    return roots, vals
                if np.sign(vals[i]) * np.sign(vals[i + 1]) < 0:
                    lo, hi, flo = self.t[i], self.t[i + 1], vals[i]
                    for _ in range(60):
                        mid = 0.5 * (lo + hi)
                        qm = self.q(mid)
                        if qm is None:
                            break
                        fm = float(f(qm[None])[0])
                        if np.sign(fm) == np.sign(flo):
                            lo, flo = mid, fm
                        else:
                            hi = mid
                        if hi - lo < 1e-13:
                            break
                    qr = self.q(0.5 * (lo + hi))
                    if qr is not None and abs(float(f(qr[None])[0])) < 1e-6 * np.nanmax(np.abs(vals)):
                        roots.append(0.5 * (lo + hi))
        return roots, vals

    def gap_roots(self, gap=None):
        """Zeros of the independent model's σ_n/σ_1: local minima, refined by golden section."""
        gap = gap or self.m.gap
        g = np.full(len(self.t), np.inf)
        for i in np.where(self.valid)[0]:
            g[i] = gap(self.qs[i])
        roots = []
        for a, b in self.runs():
            for i in range(a + 1, b):
                if g[i] <= g[i - 1] and g[i] < g[i + 1]:
                    lo, hi = self.t[i - 1], self.t[i + 1]
                    r = (np.sqrt(5) - 1) / 2
                    x1, x2 = hi - r * (hi - lo), lo + r * (hi - lo)
                    f1, f2 = gap(self.q(x1)), gap(self.q(x2))
                    for _ in range(80):
                        if f1 < f2:
                            hi, x2, f2 = x2, x1, f1
                            x1 = hi - r * (hi - lo)
                            f1 = gap(self.q(x1))
                        else:
                            lo, x1, f1 = x1, x2, f2
                            x2 = lo + r * (hi - lo)
                            f2 = gap(self.q(x2))
                        if hi - lo < 1e-14:
                            break
                    t = x1 if f1 < f2 else x2
                    if min(f1, f2) < SINGULAR:
                        roots.append(t)
        return roots, g


def slices(m, seed, count=4, half=1.0):
    """Random slices through the sampling box of a model (seeded), each with at least a
    quarter of its points assemblable; computed once per run (they are deterministic)."""
    return _slices(m.name, seed, count, half)


@functools.cache
def _slices(name, seed, count, half):
    m = MODELS[name]
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(20 * count):
        if len(out) == count:
            break
        p0 = m.p_center + m.p_scale * rng.uniform(-0.5, 0.5, m.dof)
        e = m.p_scale * rng.normal(size=m.dof)
        e /= np.linalg.norm(e / m.p_scale)
        branch = m.branches[rng.integers(len(m.branches))]
        probe = Slice(m, p0, e, branch, half=half, n=9)
        if probe.valid.mean() < 0.25:
            continue
        s = Slice(m, p0, e, branch, half=half)
        if s.valid.mean() >= 0.25:
            out.append(s)
    return tuple(out)
