"""A spatial mechanism at a configuration (the 5-dof manipulator of Figs. 3-4)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from ...tolerances import DRAWN_SAME
from . import primitives as draw
from .scene import (
    PAPER_LABELS,
    chain_revolutes,
    closest_point,
    config_text,
    force_line,
    joint_axes,
    joint_points,
    line_distance,
    paper_label,
    polar_wrenches,
)

if TYPE_CHECKING:
    from ...singularity.results import Results

__all__ = ["draw_spatial"]

#: The twist axis meets a leg's line when their distance is below this fraction of the scene.


def draw_spatial(analysis: Results, config: Mapping[Any, float], ax: Any = None, twist: bool | str | None = "auto",
                 axes: bool = True,
                 extend_legs: bool = False, title: str | None = None, labels: bool = True, legend: bool = True) -> Any:
    """Draw a spatial mechanism (the 5-dof manipulator of Figs. 3-4) at a configuration.

    Base polygon through the legs' base points, platform polygon through their platform
    points, each anchored leg base to platform, the generating leg through its chain's
    joint points to the platform origin. ``axes`` draws the chain's revolute axes
    (labelled J1, J2, ... in chain order, the prismatic one on the leg);
    ``extend_legs`` draws, across the scene, the line of the wrench along each anchored
    leg (ʲC of Eq. 27, :func:`leg_wrenches` with ``roles=("passive",)``) and the line of
    the generating leg's prismatic joint; ``twist`` (``"auto"``: when singular) draws
    the axis of the uncontrollable twist and states its kind and pitch in the title;
    ``legend`` names what is drawn, outside the axes (:func:`~.primitives.legend`).

    Gids: ``"base"``, ``"platform"``, ``"leg <name>"``, ``"axis <joint>"``,
    ``"wrench line <leg>"``, ``"leg line <leg>"``, ``"twist axis"``, ``"twist meets legs"``
    (where the twist axis crosses the lines of the legs), ``"point <label>"``.
    """
    ev = analysis.evaluate(config)
    ax = draw.new_axes(ax, projection="3d")
    pts = joint_points(analysis, config)
    singular = ev["singular"]
    tw = analysis.uncontrollable_twist(config) if (singular if twist == "auto" else twist) else None
    centre, size, box = _scene_box(pts, tw)
    path = _draw_body(ax, analysis, pts)
    chain_axes = joint_axes(analysis, config)
    if axes:
        _draw_chain_axes(ax, pts, chain_axes, path, centre, size, labels)
    lines = _leg_lines(analysis, config, pts, chain_axes)
    if extend_legs:
        for gid, (p, u) in lines.items():
            colour = "tab:green" if gid.startswith("leg line") else "tab:blue"
            draw.line_across(ax, p, u, box, gid, color=colour, lw=0.8, ls=":")
    text = ""
    if tw is not None:
        text = "uncontrollable twist: " + draw.twist_text(tw)
        if tw.point is not None:
            _draw_twist(ax, tw, lines, box, size)
    _draw_points(ax, analysis, pts, labels)
    if title is None:
        state = "singular" if singular else "regular"
        title = f"{analysis.name}: {state}\n{config_text(analysis, config)}" + (f"\n{text}" if text else "")
    ax.set_title(title, fontsize=9)
    draw.cube_frame(ax, centre, 0.55 * size)
    if legend:
        draw.legend(ax)
    return ax


def _scene_box(pts, tw):
    """Centre, size and bounding box of the scene (with the twist axis' nearest point)."""
    scene = np.array(list(pts.values()))
    centre = scene.mean(axis=0)
    if tw is not None and tw.point is not None:
        p, u = np.asarray(tw.point), np.asarray(tw.direction)
        scene = np.vstack([scene, p + u * ((centre - p) @ u)])
    lo, hi = scene.min(axis=0), scene.max(axis=0)
    centre = 0.5 * (lo + hi)
    size = float((hi - lo).max()) or 1.0
    return centre, size, (centre - 0.55 * size, centre + 0.55 * size)


def _draw_body(ax, analysis, pts):
    """Base and platform polygons, the anchored legs, the generating leg; its polyline."""
    mech = analysis.mechanism
    ends = [[j.name for j in leg.joints if j.name in pts] for leg in mech.legs]  # (a P joint has no point)
    base = [e[0] for e in ends if e]
    top = [e[-1] for e in ends if len(e) > 1]
    chain = [n for n in chain_revolutes(analysis) if n in pts]
    if len(base) < 3 and chain:  # the generating leg is a corner of the base and the platform too (3-RPS)
        base, top = [chain[0], *base], [chain[-1], *top]
    for gid, names, colour in (("base", base, "0.35"), ("platform", top, "tab:orange")):
        if len(names) >= 2:
            draw.polygon(ax, [pts[n] for n in names], gid, colour)
    for leg in mech.legs:
        ends = [j.name for j in leg.joints if j.name in pts]
        if len(ends) >= 2:
            draw.link(ax, pts[ends[0]], pts[ends[-1]], f"leg {leg.name}", "tab:blue", planar=False, width=3)
    path = np.array([pts[n] for n in chain_revolutes(analysis)] + [pts["platform"]])
    (line,) = ax.plot(*path.T, color="tab:green", lw=4)
    line.set_gid(f"leg {mech.chain_leg}")
    line.set_label(f"leg {mech.chain_leg}, the pose's chain")
    return path


def _draw_chain_axes(ax, pts, chain_axes, path, centre, size, labels):
    half = 0.22 * size
    for k, (n, (p, u)) in enumerate(chain_axes.items()):
        if n not in pts:  # prismatic: its axis is the leg itself
            tip = 0.5 * (path[0] + path[-1])
        else:
            draw.joint_axis(ax, p, u, half, f"axis {n}")
            tip = max((p - half * u, p + half * u), key=lambda q: np.linalg.norm(q - centre))
        if labels:
            ax.text(*tip, f" J{k + 1}", color="darkgreen", fontsize=8)


def _leg_lines(analysis, config, pts, chain_axes):
    """The lines of the legs: the wrench along each anchored leg, the chain's P axis."""
    mech = analysis.mechanism
    lines = {}
    for leg, ws in polar_wrenches(analysis, config, roles=("active", "dummy")).items():
        if leg != mech.chain_leg and len(ws) == 1 and np.any(next(iter(ws.values()))):
            p, u, _ = force_line(next(iter(ws.values())))
            lines[f"wrench line {leg}"] = (p, u)
    for n, (p, u) in chain_axes.items():
        if n not in pts:
            lines[f"leg line {mech.chain_leg}"] = (p, u)
    return lines


def _draw_twist(ax, tw, lines, box, size):
    """The twist axis and where it meets the lines of the legs."""
    p, u = np.asarray(tw.point), np.asarray(tw.direction)
    draw.twist_axis(ax, p, u, box)
    meets = [closest_point(p, u, q, v) for q, v in lines.values() if line_distance(p, u, q, v) <= DRAWN_SAME * size]
    if meets:
        draw.markers(ax, meets, "twist meets legs", marker="o", ms=7, mfc="none", mec="tab:red", mew=2)


def _draw_points(ax, analysis, pts, labels):
    label = paper_label(analysis)
    lettered = set(PAPER_LABELS.get(analysis.name, {}).values())
    for n, p in pts.items():
        draw.markers(ax, [p], f"point {label(n)}", marker="o", color="k", ms=3)
        if labels and n in lettered:
            ax.text(*p, " " + label(n), fontsize=9)


