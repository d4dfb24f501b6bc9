"""An independent rank model of parroblib robots (base coupling G1): plain-numpy modified-DH
frames of each leg and tests/independent.py's reciprocal wrenches, not gasing's kinematics.
Only the drawn dimensions (``Built.lengths``, ``Built.angles``) are taken from gasing.
Shared by tests/test_parroblib.py and tests/test_architecture_modes.py."""

from __future__ import annotations

import math

import numpy as np
from independent import prismatic, reciprocal_basis, revolute, rot

from gasing.importers import parroblib

__all__ = ["mdh_value", "independent_rank_loss"]


def mdh_value(cell: str, built: parroblib.Built) -> float:
    """A table cell's number for the independent model: 0, ±pi/k, or the value gasing drew."""
    t = cell.strip()
    if t.lstrip("-").isdigit():
        return float(t)
    if t.lstrip("-").startswith("pi"):
        k = t.lstrip("-").split("/")
        value = math.pi / (float(k[1]) if len(k) > 1 else 1.0)
        return -value if t.startswith("-") else value
    if t in built.lengths:
        return float(built.lengths[t])
    c, s = built.angles[t]
    return math.atan2(float(s), float(c))


def independent_rank_loss(built: parroblib.Built, cfg: dict) -> int:
    """6 - rank of the legs' stacked reciprocal wrenches, from plain-numpy MDH frames
    (T_i = Rz(β) Tz(b) Rx(α) Tx(a) Rz(θ) Tz(d), base coupling G1) and tests/independent.py."""
    robot = built.robot
    assert robot.base_method == 1
    q = {str(k): v for k, v in cfg.items()}
    r_b = float(built.lengths["base_radius"])
    wrenches = []
    for i in range(robot.nleg):
        b = 2 * math.pi * i / robot.nleg
        R, p = rot("z", math.pi / 2 + b), r_b * np.array([math.cos(b), math.sin(b), 0.0])
        passive = []
        for j, cj in enumerate(robot.chain.joints):
            v = {k: mdh_value(getattr(cj, k), built) if k not in ("theta", "d") or not getattr(cj, k).startswith("q")
                 else 0.0 for k in ("beta", "b", "alpha", "a", "theta", "d", "offset")}
            R = R @ rot("z", v["beta"])
            p = p + R @ np.array([0.0, 0.0, v["b"]])
            R = R @ rot("x", v["alpha"])
            p = p + R @ np.array([v["a"], 0.0, 0.0])
            qj = q[f"q{i + 1}_{j + 1}"]
            if (j + 1) not in robot.actuation[i]:
                passive.append(revolute(R[:, 2], p) if cj.kind == "R" else prismatic(R[:, 2]))
            theta = qj + v["offset"] if cj.kind == "R" else v["theta"]
            d = v["d"] if cj.kind == "R" else qj + v["offset"]
            R = R @ rot("z", theta)
            p = p + R @ np.array([0.0, 0.0, d])
        wrenches.append(reciprocal_basis(passive))
    s = np.linalg.svd(np.vstack(wrenches), compute_uv=False)
    return 6 - int(np.sum(s > 1e-8 * s[0]))
