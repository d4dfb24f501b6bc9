"""A planar mechanism at a configuration (the four-bar of Figs. 1-2)."""

from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

import numpy as np

from . import primitives as draw
from .scene import (
    config_text,
    driven_joints,
    force_line,
    joint_points,
    leg_chains,
    paper_label,
    polar_wrenches,
    wrenches_dependent,
)

if TYPE_CHECKING:
    from ...singularity.results import Results

__all__ = ["draw_planar"]

_LEG_COLOURS = ("tab:blue", "tab:green", "tab:purple", "tab:brown")


def draw_planar(analysis: Results, config: Mapping[Any, float], ax: Any = None, forces: bool = True,
                twist: bool | str | None = "auto",
                title: str | None = None, labels: bool = True, legend: bool = True) -> Any:
    """Draw a planar mechanism (the four-bar of Figs. 1-2) at a configuration.

    Legs are drawn from their base pivot to their platform pivot, the platform (the
    coupler) between the legs' platform pivots, the ground between the base pivots.
    ``forces`` draws each leg's wrench of constraint (:func:`polar_wrenches`: ¹Cd, ²Cd)
    as its line of action with an arrow on the leg; ``twist`` (``"auto"``: when
    singular) marks the instantaneous centre of the uncontrollable twist. The default
    title says whether the configuration is regular, singular or constraint-singular;
    ``legend`` names what is drawn, outside the axes (:func:`~.primitives.legend`; several
    panels share one with :func:`~.primitives.figure_legend`). The frame is square in the
    data (equal scales) and fills the panel, so that panels side by side are the same size.

    Raises :class:`~gasing.errors.ConfigurationError` off the loop closure.

    Gids: ``"pivot <label>"``, ``"link <XY>"`` (a leg), ``"platform"``, ``"ground"``,
    ``"force <leg>"`` (the line; its arrow is ``"force arrow <leg>"``), ``"centre"``.
    """
    if analysis.dimension != 3:
        raise ValueError(f"draw_planar: {analysis.name!r} is not planar; use draw_spatial")
    ev = analysis.evaluate(config)
    ax = draw.new_axes(ax)
    pts = joint_points(analysis, config)
    label = paper_label(analysis)
    chains = leg_chains(analysis, pts)
    scene = np.array([pts[n][:2] for c in chains.values() for n in c])
    size = float(np.ptp(scene, axis=0).max()) or 1.0
    _draw_links(ax, pts, chains, label)
    _draw_pivots(ax, analysis, pts, chains, label, labels)
    wrenches = polar_wrenches(analysis, config)
    if forces:
        _draw_forces(ax, pts, chains, wrenches, scene, size, labels)
    singular = ev["singular"]
    if (singular if twist == "auto" else twist):
        tw = analysis.uncontrollable_twist(config)
        if tw.point is not None:
            draw.twist_centre(ax, tw.point)
    if title is None:
        constraint_singular = wrenches_dependent([w for ws in wrenches.values() for w in ws.values()])
        state = "constraint singular" if constraint_singular else ("singular" if singular else "regular")
        where = config_text(analysis, config)
        title = f"{analysis.name}: {state}"  # and the configuration, on a line of its own if long
        title += f" ({where})" if len(title) + len(where) <= 56 else f"\n{where}"
    ax.set_title(title, fontsize=10)
    _frame(ax, scene, size)
    if legend:
        draw.legend(ax)
    return ax


def _draw_links(ax, pts, chains, label):
    """Ground between the base pivots, each leg's links, the platform between the legs' ends."""
    bases = [c[0] for c in chains.values() if c]
    tops = [c[-1] for c in chains.values() if c]
    ring = [(bases[i], bases[(i + 1) % len(bases)]) for i in range(len(bases))] if len(bases) >= 3 else []
    for p, q in ring or ([(bases[0], bases[-1])] if len(bases) >= 2 else []):  # a closed base polygon
        draw.segment(ax, pts[p], pts[q], "ground", color="0.55", lw=1.5, ls="--", zorder=1)
    for k, (leg, chain) in enumerate(chains.items()):
        for p, q in zip(chain, chain[1:]):
            line = draw.link(ax, pts[p], pts[q], f"link {label(p)}{label(q)}", _LEG_COLOURS[k % 4], zorder=3)
            line.set_label(f"leg {leg}")
    edges = list(zip(tops, tops[1:])) + ([(tops[-1], tops[0])] if len(tops) >= 3 else [])  # closed platform
    for p, q in edges:
        draw.link(ax, pts[p], pts[q], "platform", "tab:orange", width=6, zorder=2)


def _draw_pivots(ax, analysis, pts, chains, label, labels):
    bases = {c[0] for c in chains.values() if c}
    driven = driven_joints(analysis)
    for n in sorted({n for c in chains.values() for n in c}):
        draw.pivot(ax, pts[n], f"pivot {label(n)}", ground=n in bases)
        if n in driven:
            draw.driven_ring(ax, pts[n], f"driven {label(n)}")
        if labels:
            ax.annotate(label(n), pts[n][:2], xytext=(7, 7), textcoords="offset points", fontsize=12, zorder=6)


def _draw_forces(ax, pts, chains, wrenches, scene, size, labels):
    """Each leg's wrench of constraint as its line of action, with the arrow on the leg."""
    for k, (leg, ws) in enumerate(wrenches.items()):
        for i, w in enumerate(ws.values()):
            if not np.any(w):
                continue
            p, u, _ = force_line(w)
            chain = chains.get(leg, [])
            mid = np.mean([pts[n] for n in chain], axis=0) if chain else p
            foot = p + u * ((mid - p) @ u)
            gid = f"force {leg}" if len(ws) == 1 else f"force {leg}.{i + 1}"
            draw.force(ax, foot, u, size, gid, f"force arrow {leg}", dashed=bool(k),
                       label=f"$^{{{leg}}}C_d$: leg {leg}'s wrench of constraint")
            if labels:
                normal = np.array([u[1], -u[0]])
                if normal @ (foot[:2] - scene.mean(axis=0)) < 0:  # label on the outer side of the leg
                    normal = -normal
                ax.annotate(f"$^{{{leg}}}C_d$", foot[:2], xytext=tuple(18 * normal - (6, 6)), textcoords="offset points",
                            color="tab:red", fontsize=12)


def _frame(ax, scene, size):
    """Equal scales, the panel's own size: the frame around the scene is the data limits
    (the force lines across it do not count), and matplotlib widens them to fill the panel."""
    mid = 0.5 * (scene.min(axis=0) + scene.max(axis=0))
    half = np.maximum(0.5 * np.ptp(scene, axis=0) + 0.35 * size, [0.0, 0.4 * size])
    ax.dataLim.set_points(np.array([mid - half, mid + half]))
    ax.set_xmargin(0.0)
    ax.set_ymargin(0.0)
    ax.set_autoscale_on(True)
    ax.autoscale_view()
    ax.set_aspect("equal", adjustable="datalim")  # the panel keeps its size; the limits grow
    ax.grid(True, alpha=0.3)
