"""Drawing primitives shared by the planar and the spatial pictures.

Each draws one thing on a matplotlib axes — a link, a pivot, a joint axis, a polygon,
the line of a wrench, the axis or centre of a twist — sets its ``gid`` and returns the
artist, so that pictures are compositions of these and tests can find the data behind
every artist. ``planar`` primitives take the first two coordinates of 3-D points.

matplotlib is imported only when something is drawn.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

from ...regions.report import COLOURS as REGION_COLOURS
from .scene import clip_line

__all__ = [
    "MISSING_MATPLOTLIB",
    "pyplot",
    "new_axes",
    "segment",
    "link",
    "pivot",
    "driven_ring",
    "polygon",
    "joint_axis",
    "line_across",
    "force",
    "twist_axis",
    "twist_centre",
    "markers",
    "twist_text",
]

#: A point: 2 or 3 coordinates (planar primitives read the first two).
Point = Sequence[float] | np.ndarray

MISSING_MATPLOTLIB = "gasing.export.plot needs matplotlib; install it with: pip install 'gasing[plot]'"


def pyplot() -> Any:
    """``matplotlib.pyplot``, or one clear ImportError saying how to install it."""
    try:
        import matplotlib.pyplot as plt
    except ImportError:
        raise ImportError(MISSING_MATPLOTLIB) from None
    return plt


def new_axes(ax: Any = None, projection: str | None = None) -> Any:
    """``ax``, or the axes of a new figure (3-D when ``projection="3d"``)."""
    plt = pyplot()
    if ax is None:
        fig = plt.figure(figsize=(6.4, 5.2) if projection else (6.0, 4.8))
        ax = fig.add_subplot(projection=projection)
    return ax


def segment(ax: Any, p: Point, q: Point, gid: str, planar: bool = True, **style: Any) -> Any:
    """The straight segment from ``p`` to ``q``."""
    if planar:
        (line,) = ax.plot([p[0], q[0]], [p[1], q[1]], **style)
    else:
        (line,) = ax.plot([p[0], q[0]], [p[1], q[1]], [p[2], q[2]], **style)
    line.set_gid(gid)
    return line


def link(ax: Any, p: Point, q: Point, gid: str, colour: str, planar: bool = True, width: float = 4,
         **style: Any) -> Any:
    """A rigid link between two joint points (round caps in the plane)."""
    if planar:
        style.setdefault("solid_capstyle", "round")
    return segment(ax, p, q, gid, planar=planar, color=colour, lw=width, **style)


def pivot(ax: Any, p: Point, gid: str, ground: bool = False) -> Any:
    """A planar joint: a filled triangle on the ground, an open circle elsewhere."""
    (m,) = ax.plot(*p[:2], marker="^" if ground else "o", ms=11 if ground else 9,
                   color="k" if ground else "white", mec="k", mew=1.5, zorder=5, ls="none")
    m.set_gid(gid)
    return m


def driven_ring(ax: Any, p: Point, gid: str) -> Any:
    """The red ring that marks a driven joint in the plane."""
    (r,) = ax.plot(*p[:2], marker="o", ms=22, mfc="none", mec="tab:red", mew=2, zorder=4, ls="none",
                   label="driven joint")
    r.set_gid(gid)
    return r


def polygon(ax: Any, points: Sequence[Point], gid: str, colour: str, face: bool = True) -> Any:
    """A closed 3-D polygon through ``points`` (the base or the platform), with a
    translucent face (gid ``"<gid> face"``) when it has three corners or more."""
    loop = [np.asarray(p) for p in points] + [np.asarray(points[0])]
    (line,) = ax.plot(*np.array(loop).T, color=colour, lw=2.5)
    line.set_gid(gid)
    if face and len(points) >= 3:
        from mpl_toolkits.mplot3d.art3d import Poly3DCollection

        poly = Poly3DCollection([np.array(loop[:-1])], alpha=0.18, facecolor=colour)
        poly.set_gid(gid + " face")
        ax.add_collection3d(poly)
    return line


def joint_axis(ax: Any, p: np.ndarray, u: np.ndarray, half: float, gid: str) -> Any:
    """A stretch of a joint axis through ``p`` along ``u``, ``half`` either side."""
    return segment(ax, p - half * u, p + half * u, gid, planar=False, color="darkgreen", lw=1.3, ls="-.")


def line_across(ax: Any, p: np.ndarray, u: np.ndarray, box: tuple[np.ndarray, np.ndarray], gid: str,
                planar: bool = False, **style: Any) -> Any:
    """The part of the line ``p + t u`` inside ``box = (lo, hi)``; None if it misses."""
    seg = clip_line(p, u, *box)
    if seg is None:
        return None
    return segment(ax, seg[0], seg[1], gid, planar=planar, **style)


def force(ax: Any, foot: np.ndarray, u: np.ndarray, size: float, gid: str, arrow_gid: str, dashed: bool = False,
          label: str | None = None) -> tuple[Any, Any]:
    """A planar force: its line of action through ``foot`` along ``u``, across the scene
    (``size`` its extent), and an arrow at ``foot``. Returns (line, arrow)."""
    ends = foot - 1.5 * size * u, foot + 1.5 * size * u
    line = segment(ax, ends[0], ends[1], gid, color="tab:red", lw=1.2, ls=(0, (6, 3)) if dashed else "-",
                   alpha=0.8, zorder=2, label=label)
    arrow = ax.annotate("", xy=tuple(foot[:2] + 0.22 * size * u[:2]), xytext=tuple(foot[:2] - 0.22 * size * u[:2]),
                        arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=2.2, mutation_scale=18), zorder=4)
    arrow.set_gid(arrow_gid)
    return line, arrow


def twist_axis(ax: Any, p: np.ndarray, u: np.ndarray, box: tuple[np.ndarray, np.ndarray]) -> Any:
    """The axis of the uncontrollable twist, clipped to the scene box."""
    return line_across(ax, p, u, box, "twist axis", color="tab:red", lw=2.5)


def twist_centre(ax: Any, p: Point) -> Any:
    """The instantaneous centre of a planar uncontrollable twist."""
    (c,) = ax.plot(p[0], p[1], marker="*", ms=16, color="gold", mec="k", zorder=7, ls="none",
                   label="centre of the uncontrollable twist")
    c.set_gid("centre")
    return c


def markers(ax: Any, points: Any, gid: str, **style: Any) -> Any:
    """3-D marker points (e.g. where the twist axis meets the legs' lines)."""
    xs, ys, zs = np.array(points).reshape(-1, 3).T
    (m,) = ax.plot(xs, ys, zs, ls="none", **style)
    m.set_gid(gid)
    return m


def twist_text(tw: Any) -> str:
    """What a twist is, in words, for a title."""
    if tw.kind == "rotation":
        return "pure rotation (pitch h = 0)"
    if tw.kind == "translation":
        return "pure translation (pitch h = ∞)"
    return f"general screw, pitch h = {tw.pitch:.4g}"


# -- one style for every picture -------------------------------------------------------------

#: The colours of what a picture can say of a configuration or a box, shared by the drawings,
#: the singular sets and the regions' plots (whose colours they are: :data:`gasing.regions.report.COLOURS`).
STATE_COLOURS = {**REGION_COLOURS, "regular": REGION_COLOURS["free"]}

#: What a legend calls an artist, by the start of its gid (the first match names it).
LEGEND_NAMES = (
    ("base", "base", "0.35", "-"), ("ground", "base (ground)", "0.55", "--"), ("platform", "platform", "tab:orange", "-"),
    ("leg", "legs", "tab:blue", "-"), ("link", "legs", "tab:blue", "-"), ("axis", "joint axes", "0.4", "--"),
    ("force", "wrenches of constraint", "tab:red", "-"), ("twist axis", "uncontrollable twist", "tab:red", "-."),
    ("centre", "centre", "k", "none"),
)


def legend(ax: Any, loc: str = "upper right") -> Any:
    """A legend of what the picture shows, one entry per kind of thing drawn (from the gids)."""
    from matplotlib.lines import Line2D

    gids = [a.get_gid() or "" for a in [*ax.lines, *ax.collections, *ax.patches]]
    handles, seen = [], set()
    for prefix, name, colour, style in LEGEND_NAMES:
        if name in seen or not any(g == prefix or g.startswith(prefix + " ") for g in gids):
            continue
        seen.add(name)
        marker = "o" if style == "none" else None
        handles.append(Line2D([], [], color=colour, ls=style, marker=marker, lw=2, label=name))
    if handles:
        return ax.legend(handles=handles, loc=loc, fontsize=7, framealpha=0.85)
    return None
