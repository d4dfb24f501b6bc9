"""A spherical mechanism at a configuration (the Agile Eye): drawn in 3-D about its centre.

Every joint axis of a spherical mechanism passes through its centre, so its joint *points*
coincide; what a drawing can show are the axes. Each joint axis is drawn from the centre to
the unit sphere (its direction from :meth:`~gasing.Analysis.screws_at`), each link as the
great-circle arc between the axes it joins, the base as the closed triangle through the
first (driven) axes of the legs, the platform as the closed triangle through their last
axes. Gids: ``"centre"``, ``"axis <joint>"``, ``"leg <name>"``, ``"base"``, ``"platform"``.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from . import primitives as draw
from .scene import config_text

if TYPE_CHECKING:
    from ...singularity.results import Results

__all__ = ["draw_spherical", "spherical_axes"]

_LEG_COLOURS = ("tab:blue", "tab:green", "tab:purple", "tab:brown")


def spherical_axes(analysis: Results, config: Mapping[Any, float]) -> dict[str, list[tuple[str, np.ndarray]]]:
    """``{leg: [(joint, unit axis direction)]}`` base to platform, each axis pointing to the
    side of the previous one (a line has two directions: the drawing takes the nearer)."""
    screws = analysis.screws_at(config)
    out = {}
    for leg, joints in screws.items():
        axes: list[tuple[str, np.ndarray]] = []
        for name, s in joints.items():
            u = np.asarray(s[:3], dtype=float)
            if np.linalg.norm(u) < 1e-12:
                continue
            u = u / np.linalg.norm(u)
            if axes and u @ axes[-1][1] < 0:
                u = -u
            axes.append((name, u))
        out[leg] = axes
    return out


def _arc(u: np.ndarray, v: np.ndarray, n: int = 24) -> np.ndarray:
    """Points of the great-circle arc from u to v on the unit sphere."""
    w = np.clip(u @ v, -1.0, 1.0)
    angle = np.arccos(w)
    if angle < 1e-9:
        return np.array([u, v])
    t = np.linspace(0.0, 1.0, n)[:, None]
    return (np.sin((1 - t) * angle) * u + np.sin(t * angle) * v) / np.sin(angle)


def draw_spherical(analysis: Results, config: Mapping[Any, float], ax: Any = None, title: str | None = None,
                   labels: bool = True, legend: bool = True) -> Any:
    """Draw a spherical mechanism about its centre (see the module); ``legend`` names what
    is drawn, outside the axes (:func:`~.primitives.legend`)."""
    ev = analysis.evaluate(config)
    ax = draw.new_axes(ax, projection="3d")
    centre = np.asarray([float(c) for c in analysis.mechanism.center], dtype=float)
    legs = spherical_axes(analysis, config)
    sphere = np.linspace(0, 2 * np.pi, 60)
    for plane in ((0, 1), (0, 2), (1, 2)):  # the unit sphere's three great circles, faint
        ring = np.zeros((60, 3))
        ring[:, plane[0]], ring[:, plane[1]] = np.cos(sphere), np.sin(sphere)
        ax.plot(*(centre + ring).T, color="0.85", lw=0.6)
    firsts, lasts = [], []
    for k, (leg, axes) in enumerate(legs.items()):
        colour = _LEG_COLOURS[k % len(_LEG_COLOURS)]
        for name, u in axes:
            (line,) = ax.plot(*np.array([centre, centre + 1.15 * u]).T, color="0.4", lw=0.8, ls="--")
            line.set_gid(f"axis {name}")
            if labels:
                ax.text(*(centre + 1.2 * u), name, fontsize=7)
        path = np.vstack([_arc(u, v) for (_, u), (_, v) in zip(axes, axes[1:])]) if len(axes) > 1 else None
        if path is not None:
            (line,) = ax.plot(*(centre + path).T, color=colour, lw=3)
            line.set_gid(f"leg {leg}")
            line.set_label(f"leg {leg}")
        if axes:
            firsts.append(centre + axes[0][1])
            lasts.append(centre + axes[-1][1])
    if len(firsts) >= 2:
        draw.polygon(ax, firsts, "base", "0.35")
    if len(lasts) >= 2:
        draw.polygon(ax, lasts, "platform", "tab:orange")
    draw.markers(ax, [centre], "centre", marker="o", color="k", ms=5)
    if title is None:
        state = "singular" if ev["singular"] else "regular"
        title = f"{analysis.name}: {state}\n{config_text(analysis, config)}"
    ax.set_title(title, fontsize=9)
    draw.cube_frame(ax, centre, 1.2)
    if legend:
        draw.legend(ax)
    return ax
