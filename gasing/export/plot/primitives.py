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
    "cube_frame",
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
    "legend",
    "legend_handles",
    "figure_legend",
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


def cube_frame(ax: Any, centre: Point, half: float) -> None:
    """A 3-D axes framed as a cube of half-width ``half`` about ``centre``, equal scales, few
    ticks (the labels of a 3-D axis crowd), axes labelled x, y, z."""
    from matplotlib.ticker import MaxNLocator

    for set_lim, c in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), centre):
        set_lim(c - half, c + half)
    ax.set_box_aspect((1, 1, 1))
    for axis in (ax.xaxis, ax.yaxis, ax.zaxis):
        axis.set_major_locator(MaxNLocator(nbins=4, steps=[1, 2, 5, 10]))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")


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

#: What a legend calls an artist, by the start of its gid (the first match names it); the
#: entry is drawn in the style of the first artist of that kind (its colour, line, marker).
LEGEND_NAMES = (
    ("ground", "base (ground)"), ("base", "base"), ("platform", "platform"), ("link", "legs"),
    ("leg line", "line of the prismatic joint"), ("leg", "legs"), ("axis", "joint axes"),
    ("pivot", "joints"), ("driven", "driven joint"), ("force", "wrench of constraint (line of action)"),
    ("wrench line", "line of a leg's wrench"), ("twist axis", "axis of the uncontrollable twist"),
    ("twist meets legs", "where the twist axis meets a leg's line"), ("centre", "centre"),
)


def _entry_name(prefix: str, name: str, artist: Any) -> str:
    """The entry's text; a leg's label (``"leg 2"``), a base pivot, the twist's centre."""
    label = artist.get_label() or ""
    if prefix in ("link", "leg", "force") and label and not label.startswith("_"):
        return label
    if prefix == "pivot":
        return "base joint" if artist.get_marker() == "^" else "joint"
    if prefix == "centre":
        return "centre of the uncontrollable twist" if artist.get_marker() == "*" else "centre of the sphere"
    return name


def legend_handles(ax: Any) -> list[Any]:
    """Proxy artists for a legend of what ``ax`` shows, one per kind of thing drawn (from the
    gids; a leg of its own colour, a base pivot and a joint each once), in the style drawn."""
    from matplotlib.lines import Line2D

    handles: list[tuple[int, Any]] = []
    seen: set[str] = set()
    for artist in ax.lines:
        gid = artist.get_gid() or ""
        for k, (prefix, name) in enumerate(LEGEND_NAMES):
            if not (gid == prefix or gid.startswith(prefix + " ")):
                continue
            text = _entry_name(prefix, name, artist)
            if text not in seen:
                seen.add(text)
                handles.append((k, _proxy(artist, text, Line2D)))
            break
    return [h for _, h in sorted(handles, key=lambda kh: kh[0])]


def _proxy(artist: Any, text: str, line_type: Any) -> Any:
    """A legend entry in the style of a drawn line (its width and marker size capped)."""
    return line_type([], [], color=artist.get_color(), ls=artist.get_linestyle(),
                     lw=min(float(artist.get_linewidth()), 3.0), marker=artist.get_marker(),
                     ms=min(float(artist.get_markersize()), 9.0), mfc=artist.get_markerfacecolor(),
                     mec=artist.get_markeredgecolor(), mew=artist.get_markeredgewidth(), label=text)


def _copied(handle: Any, text: str) -> Any:
    """A new entry like a legend's own handle (that one belongs to the legend)."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    if isinstance(handle, Line2D):
        return _proxy(handle, text, Line2D)
    if isinstance(handle, Patch):
        return Patch(facecolor=handle.get_facecolor(), edgecolor=handle.get_edgecolor(), label=text)
    return None


def legend(ax: Any, loc: str = "upper left", outside: bool = True) -> Any:
    """A legend of what the picture shows (:func:`legend_handles`): outside the axes, at
    their right (``outside``), so that it covers nothing drawn; None if nothing is named."""
    handles = legend_handles(ax)
    if not handles:
        return None
    where = dict(loc=loc, bbox_to_anchor=(1.02, 1.0), borderaxespad=0.0) if outside else dict(loc=loc)
    return ax.legend(handles=handles, fontsize=7, framealpha=0.85, **where)


def figure_legend(fig: Any, axes: Sequence[Any] | None = None, ncol: int | None = None, fontsize: float = 8) -> Any:
    """One legend for a figure of several panels, below them: the entries of every panel's
    legend (each panel's own is removed) and of what the drawings show (:func:`legend_handles`),
    each once. The panels are laid out again above it (``tight_layout``), unless the figure
    has a layout engine of its own (``layout="constrained"``: the legend goes outside)."""
    axes = list(fig.axes if axes is None else axes)
    handles: list[Any] = []
    seen: set[str] = set()
    for ax in axes:
        own = ax.get_legend()
        found = []
        if own is not None:
            found = [_copied(h, t.get_text()) for h, t in zip(own.legend_handles, own.get_texts())]
            own.remove()
        for h in found + legend_handles(ax):
            if h is not None and h.get_label() not in seen:
                seen.add(h.get_label())
                handles.append(h)
    if not handles:
        return None
    ncol = ncol or min(len(handles), 4)
    if fig.get_layout_engine() is not None and type(fig.get_layout_engine()).__name__ == "ConstrainedLayoutEngine":
        return fig.legend(handles=handles, loc="outside lower center", ncol=ncol, fontsize=fontsize, frameon=False)
    leg = fig.legend(handles=handles, loc="lower center", ncol=ncol, fontsize=fontsize, frameon=False,
                     bbox_to_anchor=(0.5, 0.0))
    fig.draw_without_rendering()  # the legend's height, to lay the panels out above it
    height = leg.get_window_extent().height / fig.bbox.height
    fig.tight_layout(rect=(0.0, min(height + 0.01, 0.5), 1.0, 1.0))
    return leg
