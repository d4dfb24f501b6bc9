"""Pictures of regional results (matplotlib: ``pip install 'gasing[plot]'``)."""

from __future__ import annotations

from typing import Any

import numpy as np

from .boxes import conditions
from .drawable import COLOURS, Certification, PathCheck, Scan  # protocols: no import circle with the results

__all__ = ["plot_certification", "plot_scan", "plot_path"]


def _pyplot() -> Any:
    """matplotlib.pyplot, or an ImportError naming the extra."""
    try:
        import matplotlib.pyplot as plt
    except ImportError:  # pragma: no cover - matplotlib is an extra
        raise ImportError("plotting needs matplotlib: pip install 'gasing[plot]'") from None
    return plt


def _widest_pair(cert: Certification, x: str | None, y: str | None) -> tuple[str, str]:
    """The plane to project on: ``x`` and ``y`` as given, the widest dimensions of the box otherwise."""
    widths = {n: b - a for n, (a, b) in cert.box.items()}
    ranked = sorted(cert.dimensions, key=lambda n: -widths[n])
    if x is None or y is None:
        x = x or next(n for n in ranked if n != y)
        y = y or next(n for n in ranked if n != x)
    return x, y


def _draw_boxes(ax: Any, cert: Certification, ix: int, iy: int) -> None:
    """The free, undecided and singular boxes projected on the plane, with their volume fractions."""
    from matplotlib.patches import Rectangle

    for which, alpha in (("free", 0.25), ("undecided", 0.5), ("singular", 0.35)):
        lo, hi = cert.arrays(which)
        for a, b in zip(lo, hi):
            ax.add_patch(Rectangle((a[ix], a[iy]), b[ix] - a[ix], b[iy] - a[iy], facecolor=COLOURS[which],
                                   edgecolor=COLOURS[which], linewidth=0.3, alpha=alpha))
        ax.plot([], [], "s", color=COLOURS[which], label=f"{which} {100 * cert.fractions[which]:.1f}%")


def _has_curve(cert: Certification, x: str, y: str) -> bool:
    """Whether a zero curve can be drawn: one essential condition, certified, and a 2-D plane."""
    (x0, x1), (y0, y1) = cert.box[x], cert.box[y]
    return "essential" in cert.kinds and x1 > x0 and y1 > y0 and len(conditions(cert.analysis)) == 1


def _draw_singular_curve(ax: Any, cert: Certification, x: str, y: str) -> None:
    """The condition's zero curve on the slice of the box through its centre."""
    an = cert.analysis
    (x0, x1), (y0, y1) = cert.box[x], cert.box[y]
    centre = {n: 0.5 * (a + b) for n, (a, b) in cert.box.items()}
    X, Y = np.meshgrid(np.linspace(x0, x1, 240), np.linspace(y0, y1, 240))
    args = {**centre, **cert.fixed}
    values = [X if v.name == x else Y if v.name == y else np.full_like(X, args[v.name]) for v in an.variables]
    params = {p.name: (X if p.name == x else Y if p.name == y else args[p.name]) for p in an.free_parameters}
    F = an.lambdify()(*values, **params)
    ax.contour(X, Y, F, levels=[0.0], colors="k", linewidths=1.0)
    others = ", ".join(f"{n} = {centre[n]:.3g}" for n in cert.dimensions if n not in (x, y))
    ax.plot([], [], "k-", label="singular curve" + (f" ({others})" if others else ""))


def _label_certification(ax: Any, cert: Certification, x: str, y: str) -> None:
    """Limits (a unit width for a fixed dimension), axis names, legend and title."""
    (x0, x1), (y0, y1) = cert.box[x], cert.box[y]
    ax.set_xlim(x0, x1 if x1 > x0 else x0 + 1)
    ax.set_ylim(y0, y1 if y1 > y0 else y0 + 1)
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.legend(loc="upper right", fontsize=7, framealpha=0.85)
    ax.set_title(f"certified: {cert.status} (depth {cert.depth})", fontsize=10)


def plot_certification(cert: Certification, x: str | None = None, y: str | None = None, ax: Any = None,
                       curve: bool = True, witnesses: bool = True) -> Any:
    """2-D projection of the boxes; the condition's zero curve on the slice through the centre."""
    plt = _pyplot()
    x, y = _widest_pair(cert, x, y)
    if ax is None:
        _, ax = plt.subplots(figsize=(5.5, 4.5))
    _draw_boxes(ax, cert, list(cert.dimensions).index(x), list(cert.dimensions).index(y))
    if curve and _has_curve(cert, x, y):
        _draw_singular_curve(ax, cert, x, y)
    if witnesses and cert.witnesses:
        ax.plot([w[x] for w in cert.witnesses], [w[y] for w in cert.witnesses], "k.", markersize=2, label="witnesses")
    _label_certification(ax, cert, x, y)
    return ax


def plot_scan(result: Scan, values: str = "free_fraction", ax: Any = None) -> Any:
    """Heat map of a two-parameter scan (``values``: an attribute of the result)."""
    plt = _pyplot()
    names = list(result.designs)
    if len(names) != 2:
        raise ValueError("plot_scan needs a scan over exactly two parameters")
    grids = [result.axes[n] for n in names]
    z = np.asarray(getattr(result, values))
    if ax is None:
        _, ax = plt.subplots(figsize=(5.5, 4.5))
    mesh = ax.pcolormesh(grids[1], grids[0], z, shading="nearest", cmap="viridis")
    ax.figure.colorbar(mesh, ax=ax, label=values.replace("_", " "))
    ax.set_xlabel(names[1])
    ax.set_ylabel(names[0])
    return ax


def plot_path(result: PathCheck, ax: Any = None, samples: int = 2001) -> Any:
    """The essential condition along a checked path, its crossings and touches marked."""
    plt = _pyplot()
    P = np.asarray(result.waypoints, float)
    an = result.analysis
    if an is None:
        raise ValueError("plot_path needs the path check of an analysis (Analysis.check_path)")
    t = np.linspace(0.0, 1.0, samples)
    u = t * (len(P) - 1)
    k = np.minimum(u.astype(int), len(P) - 2)
    q = P[k] + (u - k)[:, None] * (P[k + 1] - P[k])
    F = an.lambdify()(*q.T)
    if ax is None:
        _, ax = plt.subplots(figsize=(6, 3.2))
    ax.axhline(0.0, color="0.6", linewidth=0.8)
    ax.plot(t, F, "-", color="#377eb8", linewidth=1.2, label="condition along the path")
    for c in result.crossings:
        style = dict(marker="o", color="#e41a1c") if c.kind == "crossing" else dict(marker="s", color="#ff7f00")
        ax.plot([c.t], [0.0], linestyle="none", markersize=6, **style)
    ax.plot([], [], "o", color="#e41a1c", label="crossing")
    ax.set_xlabel("t along the path")
    ax.set_ylabel("condition")
    ax.set_title(f"{result.status}: {len(result.crossings)} crossing(s); min distance {result.min_distance:.2g}",
                 fontsize=10)
    ax.legend(loc="best", fontsize=7)
    return ax
