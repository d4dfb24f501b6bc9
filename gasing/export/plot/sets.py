"""Sets in the plane of two configuration variables: the loop closure's configurations
and the singular set (the zero set of the essential condition, the closure curves, the
constraint-singular points of Eq. 22)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np

from ...errors import ConfigurationError
from ...singularity.numeric import relative_rank_gap
from ...tolerances import DRAWN_SAME, SAME_ROOT, SINGULAR_TOL, TINY
from . import primitives as draw
from .scene import pretty

if TYPE_CHECKING:
    from ...singularity.results import Results

__all__ = ["closure_configurations", "plot_singular_set"]


def _bisect(g, a, b, fa):
    """A root of ``g`` in [a, b] with a sign change (``fa = g(a)``), to about 4 ulp."""
    if fa == 0:
        b = a
    for _ in range(200):
        if b - a <= 4e-16 * max(1.0, abs(a)):
            break
        m = 0.5 * (a + b)
        fm = g(m)
        if np.sign(fm) == np.sign(fa) and fm != 0:
            a, fa = m, fm
        else:
            b = m
    return 0.5 * (a + b)


def _split_fixed(analysis: Results, fixed: dict[str, float] | None) -> tuple[dict[str, float], dict[str, float]]:
    """``(free parameters, the rest)`` of the values in ``fixed``, as floats."""
    free = {p.name for p in analysis.free_parameters}
    fixed = dict(fixed or {})
    params = {k: float(v) for k, v in fixed.items() if k in free}
    rest = {k: float(v) for k, v in fixed.items() if k not in free}
    return params, rest


def _sign_change_roots(g: Callable[[np.ndarray], np.ndarray], lo: float, hi: float, n: int) -> list[float]:
    """The roots of ``g`` on [lo, hi] where its sign changes between ``n`` samples, refined
    by bisection; roots closer than SAME_ROOT are one."""
    ts = np.linspace(lo, hi, n)
    vals = g(ts)
    roots: list[float] = []
    for i in np.nonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) <= 0)[0]:
        root = _bisect(lambda t: float(g(np.array([t]))[0]), ts[i], ts[i + 1], vals[i])
        if not any(abs(root - r) < SAME_ROOT for r in roots):
            roots.append(float(root))
    return roots


def closure_configurations(analysis: Results, free: str, fixed: dict[str, float], n: int = 1441) -> list[dict[str, float]]:
    """Configurations on the loop closure with every variable but ``free`` fixed.

    The closure (``lambdify("closure")``, one equation) is sampled along ``free`` —
    over (-π, π] for an angle, ``(0, 10)`` for a length — and each sign change refined by
    bisection; tangential (double) roots are not found. Returns a list of full
    configurations ``{name: float}`` sorted by ``free`` (the assembly modes), e.g. the
    two ways the four-bar closes for a given crank angle.
    """
    if len(analysis.closures) != 1:
        raise ConfigurationError(
            f"closure_configurations: needs exactly one loop closure, {analysis.name!r} has {len(analysis.closures)}"
        )
    names = [v.name for v in analysis.variables]
    if free not in names:
        raise ConfigurationError(f"closure_configurations: {free!r} is not a configuration variable")
    kind = {v.name: v.kind for v in analysis.mechanism.variables}[free]
    lo, hi = (-np.pi, np.pi) if kind == "angle" else (0.0, 10.0)
    f = analysis.lambdify("closure")
    params, rest = _split_fixed(analysis, fixed)
    missing = [m for m in names if m != free and m not in rest]
    if missing:
        raise ConfigurationError(f"closure_configurations: fix {', '.join(missing)}")

    def g(t: np.ndarray) -> np.ndarray:
        t = np.asarray(t, dtype=float)
        return f(*[t if m == free else np.full_like(t, rest[m]) for m in names], **params)[0]

    out = [{**rest, **params, free: root} for root in _sign_change_roots(g, lo, hi, n)]
    return sorted(out, key=lambda c: c[free])


# -- singular sets in a plane of two variables -------------------------------------
def _grid_values(analysis, x, y, fixed, xlim, ylim, n):
    names = [v.name for v in analysis.variables]
    params, rest = _split_fixed(analysis, fixed)
    others = [m for m in names if m not in (x, y)]
    missing = [m for m in others if m not in rest]
    unknown = set(rest) - set(others)
    if unknown:
        raise ConfigurationError(f"plot_singular_set: unknown or plotted name(s) in fixed: {', '.join(sorted(unknown))}")
    if missing:
        raise ConfigurationError(f"plot_singular_set: fix {', '.join(missing)}")
    xs = np.linspace(xlim[0], xlim[1], n)
    ys = np.linspace(ylim[0], ylim[1], n)
    X, Y = np.meshgrid(xs, ys)
    args = [X if m == x else Y if m == y else np.full_like(X, rest[m]) for m in names]
    return X, Y, args, params


def _default_range(analysis, name):
    kind = {v.name: v.kind for v in analysis.mechanism.variables}[name]
    return (-np.pi, np.pi) if kind == "angle" else (0.05, 3.0)


#: Grid points whose summed squared (scaled) components are below this start a refinement:
#: at most 200 of them, the lowest 0.1 % of the grid when that is larger.
_START = 1e-3
#: ... and those within this of the lowest, so that a grid with exact zeros keeps its near-zeros.
_START_FLOOR = 1e-14
#: Forward-difference step of the refinement's Jacobian, relative to the plotted range
#: (about √ε: the derivative's truncation and rounding errors balance there).
_DIFFERENCE_STEP = 1e-7


def _common_zeros(f, X, Y, args_of, tol=SAME_ROOT):
    """Points where every component of ``f`` vanishes (isolated zeros, refined by Gauss-Newton):
    a scaled residual below ``tol``, inside the grid, points closer than ``DRAWN_SAME`` one."""
    Z = f(*args_of(X, Y))
    if Z.ndim == 2:
        Z = Z[None]
    scale = np.maximum(np.abs(Z).reshape(len(Z), -1).max(axis=1), TINY)[:, None, None]
    G = np.sum((Z / scale) ** 2, axis=0)
    found: list[np.ndarray] = []
    cand = np.argwhere(G <= min(_START, np.quantile(G, 0.001) * 10 + _START_FLOOR))
    h = _DIFFERENCE_STEP * max(float(np.ptp(X)), float(np.ptp(Y)), 1.0)

    def vec(p):
        v = f(*args_of(np.array([p[0]]), np.array([p[1]])))
        return np.asarray(v, dtype=float).reshape(-1) / scale.reshape(-1)

    for i, j in cand[:200]:
        p = np.array([X[i, j], Y[i, j]], dtype=float)
        for _ in range(30):
            r = vec(p)
            if np.max(np.abs(r)) < tol:
                break
            J = np.stack([(vec(p + h * e) - r) / h for e in np.eye(2)], axis=1)
            step, *_ = np.linalg.lstsq(J, -r, rcond=None)
            p = p + step
            if np.linalg.norm(step) < TINY + DRAWN_SAME * h:
                break
        slack = DRAWN_SAME * max(float(np.ptp(X)), float(np.ptp(Y)), 1.0)
        inside = X.min() - slack <= p[0] <= X.max() + slack and Y.min() - slack <= p[1] <= Y.max() + slack
        if np.max(np.abs(vec(p))) < tol and inside:
            if not any(np.linalg.norm(p - q) < 1e3 * slack for q in found):
                found.append(p)
    return np.array(found).reshape(-1, 2)


def plot_singular_set(analysis: Results, x: str | None = None, y: str | None = None, fixed: dict[str, float] | None = None,
                      ax: Any = None, xlim: tuple[float, float] | None = None, ylim: tuple[float, float] | None = None,
                      n: int = 361, constraint: bool = True, closure: bool = True,
                      points: Sequence[dict[str, float]] = (), legend: bool = True) -> Any:
    """The singular set in the plane of two configuration variables, the others fixed.

    Draws the zero set of the essential condition (``lambdify("condition")``), of the
    loop closures (``lambdify("closure")``, when the mechanism has any), and the
    constraint-singular set — the points where all of ``lambdify("constraint")`` vanish
    together (Eq. 22), refined numerically and marked. ``points`` are configurations to
    mark (e.g. ``analysis.solve(...)``: the singular configurations on the closure).
    ``fixed`` holds values of the other variables and, for a symbolic analysis, of
    parameters. Angles are in radians (the axes are labelled in radians). The ``legend``
    is outside the axes, at their right (several panels share one below them with
    :func:`~.primitives.figure_legend`).

    Gids: ``"singular set"``, ``"closure"``, ``"constraint singular"``, ``"points"``.
    """
    names = [v.name for v in analysis.variables]
    x = x or names[0]
    y = y or names[1]
    for v in (x, y):
        if v not in names:
            raise ConfigurationError(f"plot_singular_set: {v!r} is not a configuration variable ({', '.join(names)})")
    xlim = xlim or _default_range(analysis, x)
    ylim = ylim or _default_range(analysis, y)
    X, Y, args, params = _grid_values(analysis, x, y, fixed, xlim, ylim, n)
    ax = draw.new_axes(ax)
    from matplotlib.lines import Line2D

    handles = [_contours(ax, X, Y, [analysis.lambdify("condition")(*args, **params)], "singular set",
                         "tab:red", 2.0, "singular set (condition = 0)", Line2D)]
    if closure and analysis.closures:
        handles.append(_contours(ax, X, Y, analysis.lambdify("closure")(*args, **params), "closure",
                                 "tab:blue", 1.5, "loop closure", Line2D))
    if constraint and analysis.constraint:
        handles += _constraint_points(ax, analysis, X, Y, args, names, x, y, params, Line2D)
    if points:
        xy = np.array([[float(p[x]), float(p[y])] for p in points]).reshape(-1, 2)
        (m,) = ax.plot(xy[:, 0], xy[:, 1], ls="none", marker="o", ms=8, color="k")
        m.set_gid("points")
        handles.append(Line2D([], [], ls="none", marker="o", ms=8, color="k", label="singular configurations"))
    _frame(ax, analysis, x, y, xlim, ylim, fixed)
    if legend:  # outside the axes, at their right: it covers no curve (figure_legend: below several panels)
        ax.legend(handles=handles, fontsize=8, loc="upper left", bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0)
    return ax


def _contours(ax, X, Y, values, gid, colour, width, label, line_type):
    """Zero contours of each of ``values`` (gids ``gid``, ``"<gid> 2"``, ...); the legend handle."""
    for k, c in enumerate(values):
        cs = ax.contour(X, Y, np.broadcast_to(c, X.shape), levels=[0.0], colors=colour, linewidths=width)
        cs.set_gid(gid if k == 0 else f"{gid} {k + 1}")
    return line_type([], [], color=colour, lw=width, label=label)


def _constraint_points(ax, analysis, X, Y, args, names, x, y, params, line_type):
    """Mark where all constraint conditions vanish together (Eq. 22), leg singularities left out."""
    f = analysis.lambdify("constraint")

    def fc(*a):
        return f(*a, **params)

    def args_of(Xg, Yg):
        return [Xg if m == x else Yg if m == y else np.full_like(Xg, float(a.flat[0]), dtype=float)
                for m, a in zip(names, args)]

    rest = _fixed_vars(args, names, x, y)
    kept = [z for z in _common_zeros(fc, X, Y, args_of)
            if not _leg_degenerate(analysis, {**rest, x: z[0], y: z[1], **params})]
    zeros = np.array(kept).reshape(-1, 2)
    style = dict(ls="none", marker="s", ms=9, mfc="none", mec="tab:purple", mew=2)
    (m,) = ax.plot(zeros[:, 0], zeros[:, 1], **style)
    m.set_gid("constraint singular")
    return [line_type([], [], label="constraint singular (Eq. 22)", **style)] if len(zeros) else []


def _frame(ax, analysis, x, y, xlim, ylim, fixed):
    ax.set_xlabel(_axis_label(analysis, x))
    ax.set_ylabel(_axis_label(analysis, y))
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.grid(True, alpha=0.3)
    if fixed:
        kinds = {v.name: v.kind for v in analysis.mechanism.variables}
        ax.set_title(", ".join(f"{pretty(k)} = {v:.3g}" + (" rad" if kinds.get(k) == "angle" else "")
                               for k, v in fixed.items()), fontsize=10)


def _fixed_vars(args, names, x, y):
    return {m: float(a.flat[0]) for m, a in zip(names, args) if m not in (x, y)}


def _leg_degenerate(analysis, config):
    """Whether some leg's own (non-dummy) joint screws are dependent: a leg singularity."""
    screws = analysis.screws_at(config, closures=False)
    for leg in analysis.derivation.legs:
        rows = np.array([screws[leg.name][leg.names[i]] for i in leg.indices("active", "passive")])
        rows = rows[:, [2, 3, 4]] if analysis.dimension == 3 else rows
        if rows.shape[0] and rows.shape[0] <= rows.shape[1] and relative_rank_gap(rows) <= SINGULAR_TOL:
            return True
    return False


def _axis_label(analysis, name):
    kind = {v.name: v.kind for v in analysis.mechanism.variables}[name]
    return f"{pretty(name)} (rad)" if kind == "angle" else pretty(name)
