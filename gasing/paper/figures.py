"""Configurations of the paper's figures, found with gasing's solver: Fig. 1b (the
four-bar's actuation singularity), Fig. 2 (its constraint singularity) and Figs. 4a/4b
(the 5-dof manipulator's pure rotation and general screw)."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from ..tolerances import DRAWN_PITCH

if TYPE_CHECKING:
    from ..singularity.results import Results

__all__ = ["fig1b_configuration", "fig2_configuration", "fig4_configurations"]


def fig1b_configuration(analysis: Results) -> dict[str, float]:
    """A singular configuration of the four-bar on its closure curve (D, C, B collinear)."""
    sols = analysis.solve("theta1")
    if not sols:
        raise ValueError("this four-bar has no singular configuration on its closure curve")
    return max(sols, key=lambda c: c["theta1"])


def fig2_configuration(analysis: Results) -> dict[str, float]:
    """A constraint-singular configuration: all four pivots on the x axis (θ1 = θ2 = 0).

    It lies on the closure curve only when a + b = c + d (e.g. c = 1 with a = b = 2, d = 3);
    the configuration is returned with the value of c that makes it so, so pass it to an
    analysis with symbolic parameters (``numeric=False``), or analyse
    ``four_bar().with_parameters(c=...)`` and drop ``"c"``.
    """
    p = {s.name: float(v) for s, v in analysis.parameters.items()}
    c = p["a"] + p["b"] - p["d"]
    if c <= 0:
        raise ValueError("no constraint-singular linkage of this kind: a + b - d <= 0")
    return {"theta1": 0.0, "theta2": 0.0, "c": c}


def fig4_configurations(analysis: Results, d3: float = 1.5) -> dict[str, dict[str, float]]:
    """Configurations of Fig. 4: ``"a"`` pure rotation, ``"b"`` a general screw.

    ``"a"`` is θ1 = θ2 = θ4 = θ5 = 0 with the given d3; ``"b"`` is found with
    :meth:`Analysis.solve` along d3 (d3 > 0) for fixed angles on a small grid, the first
    root whose uncontrollable twist has a finite non-zero pitch.
    """
    a = {"theta1": 0.0, "theta2": 0.0, "d3": float(d3), "theta4": 0.0, "theta5": 0.0}
    grid = [0.2, 0.4, -0.3, 0.6, -0.5]
    for t2 in grid:
        for t4 in grid:
            for t5 in grid:
                sols = analysis.solve("d3", {"theta1": 0.3, "theta2": t2, "theta4": t4, "theta5": t5})
                for s in sols:
                    if s["d3"] <= 0.2:
                        continue
                    tw = analysis.uncontrollable_twist(s)
                    if tw.kind == "screw" and np.isfinite(tw.pitch) and abs(tw.pitch) > DRAWN_PITCH:
                        return {"a": a, "b": s}
    raise ValueError("no Fig. 4b configuration found on the search grid")
