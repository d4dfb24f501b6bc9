"""Pictures of regional results (matplotlib: ``pip install 'gasing[plot]'``)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from .boxes import conditions
from .drawable import COLOURS, Certification, PathCheck, Scan  # protocols: no import circle with the results

__all__ = ["plot_certification", "plot_scan", "plot_path", "slice_point", "boxes_in_slice"]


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


def slice_point(cert: Certification, at: dict[str, float] | None = None) -> dict[str, float]:
    """The point a slice goes through: ``at`` where given, the box's centre elsewhere."""
    point = {n: 0.5 * (a + b) for n, (a, b) in cert.box.items()}
    point.update({n: float(v) for n, v in (at or {}).items() if n in point})
    return point


def boxes_in_slice(cert: Certification, x: str, y: str, point: dict[str, float]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """``{kind: (lo, hi)}`` of the boxes the slice through ``point`` (every dimension but x
    and y held at its value) cuts: the boxes whose range in those dimensions holds it."""
    dims = list(cert.dimensions)
    others = [i for i, n in enumerate(dims) if n not in (x, y)]
    at = np.array([point[dims[i]] for i in others])
    out = {}
    for which in ("free", "undecided", "singular"):
        lo, hi = cert.arrays(which)
        if len(lo) and others:
            keep = np.all((lo[:, others] <= at) & (at <= hi[:, others]), axis=1)
            lo, hi = lo[keep], hi[keep]
        out[which] = (lo, hi)
    return out


def _draw_boxes(ax: Any, cert: Certification, ix: int, iy: int, point: dict[str, float]) -> None:
    """The boxes the slice through ``point`` cuts, opaque (a slice has no overlaps): what is
    free there shows free."""
    from matplotlib.patches import Rectangle

    dims = list(cert.dimensions)
    for which, (lo, hi) in boxes_in_slice(cert, dims[ix], dims[iy], point).items():
        for a, b in zip(lo, hi):
            ax.add_patch(Rectangle((a[ix], a[iy]), b[ix] - a[ix], b[iy] - a[iy], facecolor=COLOURS[which],
                                   edgecolor="white", linewidth=0.3, gid=f"box {which}"))


def _on_slice(cert: Certification, w: Mapping[str, float], x: str, y: str, point: Mapping[str, float]) -> bool:
    """Whether a witness lies within 2 % of the box's width of the slice in every other dimension."""
    return all(abs(w[n] - point[n]) <= 0.02 * (b - a) for n, (a, b) in cert.box.items() if n not in (x, y) and n in w)


def _draw_volume_bar(ax: Any, cert: Certification) -> None:
    """The certified volume fractions as one bar, each kind's length its share of the whole box."""
    left = 0.0
    for which in ("free", "undecided", "singular"):
        share = cert.fractions[which]
        if share > 0:
            ax.barh([0], [share], left=[left], height=1.0, color=COLOURS[which], gid=f"volume {which}",
                    label=f"{which} {100 * share:.1f}%")
            left += share
    ax.set_xlim(0, 1)
    ax.set_ylim(-0.5, 0.5)
    ax.set_yticks([])
    ax.set_xticks([0, 0.25, 0.5, 0.75, 1.0], ["0", "25%", "50%", "75%", "100%"], fontsize=7)
    ax.set_title("share of the whole box's volume", fontsize=8)
    ax.legend(loc="upper center", bbox_to_anchor=(0.5, -0.6), ncol=3, fontsize=7, frameon=False)


def _has_curve(cert: Certification, x: str, y: str) -> bool:
    """Whether a zero curve can be drawn: one essential condition, certified, and a 2-D plane."""
    (x0, x1), (y0, y1) = cert.box[x], cert.box[y]
    return "essential" in cert.kinds and x1 > x0 and y1 > y0 and len(conditions(cert.analysis)) == 1


def _draw_singular_curve(ax: Any, cert: Certification, x: str, y: str, point: dict[str, float]) -> None:
    """The condition's zero curve on the slice through ``point``."""
    an = cert.analysis
    (x0, x1), (y0, y1) = cert.box[x], cert.box[y]
    centre = point
    X, Y = np.meshgrid(np.linspace(x0, x1, 240), np.linspace(y0, y1, 240))
    args = {**centre, **cert.fixed}
    values = [X if v.name == x else Y if v.name == y else np.full_like(X, args[v.name]) for v in an.variables]
    params = {p.name: (X if p.name == x else Y if p.name == y else args[p.name]) for p in an.free_parameters}
    F = an.lambdify()(*values, **params)
    ax.contour(X, Y, F, levels=[0.0], colors="k", linewidths=1.0)
    ax.plot([], [], "k-", label="singular curve")


def _label_certification(ax: Any, cert: Certification, x: str, y: str, point: dict[str, float]) -> None:
    """Limits (a unit width for a fixed dimension), axis names, legend and a title saying
    where the slice is."""
    from matplotlib.patches import Patch

    (x0, x1), (y0, y1) = cert.box[x], cert.box[y]
    ax.set_xlim(x0, x1 if x1 > x0 else x0 + 1)
    ax.set_ylim(y0, y1 if y1 > y0 else y0 + 1)
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    handles = [Patch(color=COLOURS[k], label=k) for k in ("free", "undecided", "singular")]
    ax.legend(handles=handles + ax.get_legend_handles_labels()[0], loc="upper right", fontsize=7, framealpha=0.85)
    others = ", ".join(f"{n} = {point[n]:.3g}" for n in cert.dimensions if n not in (x, y))
    ax.set_title(f"certified {cert.status} (depth {cert.depth})" + (f"\nslice at {others}" if others else ""),
                 fontsize=9)


def plot_certification(cert: Certification, x: str | None = None, y: str | None = None, ax: Any = None,
                       curve: bool = True, witnesses: bool = True, at: dict[str, float] | None = None) -> Any:
    """The certified boxes on the slice through a point (``at``, default the box's centre) in
    the (x, y) plane, with the condition's zero curve on the same slice, and under it a bar of
    the certified volume fractions of the whole box (a projection of boxes on top of one
    another would show a free volume as singular). Returns the slice's axes."""
    plt = _pyplot()
    x, y = _widest_pair(cert, x, y)
    if ax is None:
        _, ax = plt.subplots(figsize=(5.5, 4.8))
    point = slice_point(cert, at)
    _draw_boxes(ax, cert, list(cert.dimensions).index(x), list(cert.dimensions).index(y), point)
    if curve and _has_curve(cert, x, y):
        _draw_singular_curve(ax, cert, x, y, point)
    near = [w for w in cert.witnesses if _on_slice(cert, w, x, y, point)] if witnesses else []
    if near:  # the singular witnesses on (near) this slice: the others belong to other slices
        ax.plot([w[x] for w in near], [w[y] for w in near], "k.", markersize=2, label="witnesses on the slice")
    _label_certification(ax, cert, x, y, point)
    bar = ax.inset_axes((0.0, -0.36, 1.0, 0.07))
    _draw_volume_bar(bar, cert)
    return ax


#: What a scan's quantities are, for the colour bar and the title.
SCAN_LABELS = {
    "free_fraction": ("share of the samples farther than eps from the singularity", "free share of the box"),
    "min_distance": ("minimum relative distance |F| / Σ|terms| (unitless)", "distance to the singularity"),
    "singular_fraction": ("share of the samples closer than eps", "near-singular share of the box"),
}


def plot_scan(result: Scan, values: str = "free_fraction", ax: Any = None) -> Any:
    """Heat map of a two-parameter scan (``values``: an attribute of the result), on an
    honest scale: shares from 0 to 1, distances from 0; the designs whose condition changes
    sign in the box (a certain singularity, whatever the share says) crossed out."""
    plt = _pyplot()
    names = list(result.designs)
    if len(names) != 2:
        raise ValueError("plot_scan needs a scan over exactly two parameters")
    grids = [result.axes[n] for n in names]
    z = np.asarray(getattr(result, values))
    if ax is None:
        _, ax = plt.subplots(figsize=(5.5, 4.5))
    share = values.endswith("fraction")
    vmax = 1.0 if share else max(float(np.nanmax(z)), 1e-12)
    mesh = ax.pcolormesh(grids[1], grids[0], z, shading="nearest", cmap="viridis", vmin=0.0, vmax=vmax)
    bar_label, title = SCAN_LABELS.get(values, (values.replace("_", " "), values.replace("_", " ")))
    ax.figure.colorbar(mesh, ax=ax, label=bar_label)
    crossed = np.asarray(result.sign_change).astype(bool)
    if crossed.any():
        ax.plot(np.asarray(result.designs[names[1]])[crossed], np.asarray(result.designs[names[0]])[crossed],
                "x", color="#e41a1c", ms=7, mew=1.5, ls="none", label="sign change: singular")
        ax.legend(loc="upper right", fontsize=7, framealpha=0.85)
    ax.set_xlabel(names[1])
    ax.set_ylabel(names[0])
    ax.set_title(f"{title} ({result.samples} samples a design)", fontsize=9)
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
    for kind, style in (("crossing", dict(marker="o", color=COLOURS["singular"])),
                        ("touch", dict(marker="s", color="#ff7f00"))):
        ts = [c.t for c in result.crossings if c.kind == kind]
        if ts:  # a legend entry only for what is there
            ax.plot(ts, [0.0] * len(ts), linestyle="none", markersize=6, label=kind, **style)
    ax.set_xlabel("t along the path")
    ax.set_ylabel("condition")
    ax.set_title(f"{result.status}: {len(result.crossings)} crossing(s); min distance {result.min_distance:.2g}",
                 fontsize=10)
    ax.legend(loc="best", fontsize=7)
    return ax
