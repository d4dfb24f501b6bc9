"""Pictures of a mechanism at a configuration and of its singular set (Figs. 1, 2, 4).

Everything drawn is derived from gasing: joint points are the mechanism's joint points
moved by the pose chain (the platform motion of the derivation), joint axes from the
numeric joint screws, the wrenches along the legs are the polars of the paper's duals
(:meth:`~gasing.Analysis.duals`, Eq. 14), the uncontrollable twist
from :meth:`~gasing.Analysis.uncontrollable_twist`, the curves from
:meth:`~gasing.Analysis.lambdify`. Nothing here knows the four-bar or the 5-dof
manipulator except the letters the paper uses for their points (:data:`PAPER_LABELS`).

The package is layered: :mod:`.scene` computes the numbers behind a picture (points,
axes, wrenches, lines; no matplotlib), :mod:`.primitives` draws one thing each (a link,
a pivot, a joint axis, a polygon, a force, a twist axis), and :mod:`.planar`,
:mod:`.spatial` and :mod:`.sets` compose them into the paper's figures.

matplotlib is an optional extra (``pip install 'gasing[plot]'``); it is imported only
when something is drawn. Every artist gasing draws carries a ``gid`` naming what it
is (``"link AB"``, ``"force 1"``, ``"twist axis"``, ``"singular set"`` ...), so a
test or a caller can find the data behind a picture.

>>> import gasing
>>> from gasing.export import plot
>>> an = gasing.analyze(gasing.models.four_bar())
>>> p = plot.paper_points(an, {"theta1": 0.0, "theta2": 0.0})
>>> [float(x) for x in p["B"]]
[2.0, 0.0, 0.0]
"""

from __future__ import annotations

from .planar import draw_planar
from .primitives import STATE_COLOURS, figure_legend, legend, legend_handles
from .scene import (
    PAPER_LABELS,
    force_line,
    joint_axes,
    joint_points,
    leg_wrenches,
    line_distance,
    paper_points,
    polar_wrenches,
)
from .sets import closure_configurations, plot_singular_set
from .spatial import draw_spatial
from .spherical import draw_spherical

__all__ = [
    "PAPER_LABELS",
    "joint_points",
    "paper_points",
    "joint_axes",
    "polar_wrenches",
    "leg_wrenches",
    "force_line",
    "line_distance",
    "closure_configurations",
    "draw_planar",
    "draw_spatial",
    "draw_spherical",
    "legend",
    "legend_handles",
    "figure_legend",
    "STATE_COLOURS",
    "plot_singular_set",
]
