"""parroblib robots whose drawn dimensions do not assemble, re-dimensioned
(:func:`gasing.importers.parroblib.adjust_design`): the adjusted design is exact (small
rationals), assembles — checked with an independent plain-numpy MDH forward kinematics, not
gasing's closures — and is the same for the same seed.

P4PRRRR6G1P1A1 (3T1R, label 0): four PRRRR legs; with the drawn lengths the offsets d2 + d3
along the legs' horizontal joint axes exceed what a4, a5 reach (benchmarks/results/
parroblib_disagreements.md, section 2). Data: unmodified parroblib/serroblib tables
(tests/data/parroblib/README.md)."""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from gasing.batch import assembled, generic_verdict, parroblib_verdict
from gasing.cli import main
from gasing.errors import MechanismError
from gasing.importers import parroblib

DATA = Path(__file__).parent / "data" / "parroblib"
NAME = "P4PRRRR6G1P1A1"


def _rot(axis: str, t: float) -> np.ndarray:
    c, s = math.cos(t), math.sin(t)
    return {"x": np.array([[1, 0, 0], [0, c, -s], [0, s, c]]), "y": np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            "z": np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]


def _number(cell: str, built: parroblib.Built) -> float:
    """A table cell as a float: an integer, ±pi/k, or the value of the build (lengths as the
    snapped rationals, angles from their cosine and sine)."""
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


def _independent_closure_residual(built: parroblib.Built, cfg: dict) -> float:
    """The largest closure error of a G1/P1 3T1R robot at ``cfg``: every leg's end frame from
    plain MDH frames T_i = Rz(β) Tz(b) Rx(α) Tx(a) Rz(θ) Tz(d) starting at the base circle
    (G1: at angle 2πi/n on the base radius, Rz(π/2 + angle)), against the platform's coupling
    frame (P1: the same on the platform radius, after the pose x, y, z, Rz(φz))."""
    robot = built.robot
    assert (robot.base_method, robot.platform_method, robot.dof_class) == (1, 1, "3T1R")
    q = {str(k): v for k, v in cfg.items()}
    R_0_P, p_0_P = _rot("z", q["phiz"]), np.array([q["x"], q["y"], q["z"]])
    r_b, r_p = float(built.lengths["base_radius"]), float(built.lengths["platform_radius"])
    phi = [_number(c, built) for c in robot.chain.phi_n_e]
    R_N_E = _rot("x", phi[0]) @ _rot("y", phi[1]) @ _rot("z", phi[2]) if robot.chain.rotations <= 1 else np.eye(3)
    worst = 0.0
    for i in range(robot.nleg):
        b = 2 * math.pi * i / robot.nleg
        R, p = _rot("z", math.pi / 2 + b), r_b * np.array([math.cos(b), math.sin(b), 0.0])
        for j, cj in enumerate(robot.chain.joints):
            v = {k: _number(getattr(cj, k), built) for k in ("beta", "b", "alpha", "a", "offset")}
            qj = q[f"q{i + 1}_{j + 1}"]
            R = R @ _rot("z", v["beta"])
            p = p + R @ np.array([0.0, 0.0, v["b"]])
            R = R @ _rot("x", v["alpha"])
            p = p + R @ np.array([v["a"], 0.0, 0.0])
            theta = qj + v["offset"] if cj.kind == "R" else _number(cj.theta, built)
            d = _number(cj.d, built) if cj.kind == "R" else qj + v["offset"]
            R = R @ _rot("z", theta)
            p = p + R @ np.array([0.0, 0.0, d])
        R = R @ R_N_E
        target_p = p_0_P + R_0_P @ (r_p * np.array([math.cos(b), math.sin(b), 0.0]))
        target_R = R_0_P @ _rot("z", math.pi / 2 + b)
        worst = max(worst, float(np.max(np.abs(p - target_p))), float(np.max(np.abs(R - target_R))))
    return worst


@pytest.fixture(scope="module")
def robot() -> parroblib.Robot:
    return parroblib.read_robot(NAME, DATA)


@pytest.fixture(scope="module")
def adjusted(robot: parroblib.Robot) -> parroblib.Adjusted:
    return parroblib.adjust_design(robot)


def test_a_design_replaces_drawn_lengths_and_nothing_else():
    """``build(design=...)``: the named lengths take the given values, every other draw (the
    other lengths, the angles) is the drawn one, and ``adjusted`` lists exactly the change."""
    robot = parroblib.read_robot("P3PRRR1G1P1A1", DATA)
    drawn = parroblib.build(robot)
    key = sorted(drawn.lengths)[0]
    other = drawn.lengths[key] + sp.Rational(1, 16)
    changed = parroblib.build(robot, design={key: other})
    assert changed.lengths[key] == other and changed.drawn == drawn.lengths
    assert {k: v for k, v in changed.lengths.items() if k != key} == {k: v for k, v in drawn.lengths.items() if k != key}
    assert changed.angles == drawn.angles
    assert changed.adjusted == ((key, drawn.lengths[key], other),) and drawn.adjusted == ()
    assert changed.mechanism.closures != drawn.mechanism.closures


@pytest.mark.slow
def test_drawn_dimensions_do_not_assemble(robot):
    """(a) At the drawn design the closures have no solution from 12 random starts (the
    verdict is refused), while the same solver assembles the adjusted design at once."""
    drawn = parroblib.build(robot)
    assert assembled(drawn.mechanism, seed="drawn", tries=12) is None
    with pytest.raises(MechanismError, match="no configuration"):
        generic_verdict(drawn.mechanism, seed=NAME)


@pytest.mark.slow
def test_adjusted_design_is_exact_and_assembles_independently(robot, adjusted):
    """(b) The adjusted design: small rationals (denominators dividing 1024), no length 0, the
    lengths that needed no change at their drawn value; the configuration found closes every
    leg in an independent plain-numpy MDH forward kinematics to < 1e-9 at the exact design."""
    built = adjusted.built
    assert built.adjusted, "the drawn design does not assemble: something must change"
    for k, v in built.lengths.items():
        assert isinstance(v, sp.Rational) and v != 0 and 1024 % v.q == 0, (k, v)
    changed = {k for k, _, _ in built.adjusted}
    assert all(built.lengths[k] == built.drawn[k] for k in built.lengths if k not in changed)
    assert adjusted.residual < parroblib.ASSEMBLY_TOL
    assert _independent_closure_residual(built, adjusted.configuration) < 1e-9
    # (the check can fail: the same configuration does not close the drawn design)
    assert _independent_closure_residual(parroblib.build(robot), adjusted.configuration) > 1e-3
    # and it is a real assembly of the rebuilt mechanism, found again from random starts
    cfg = assembled(built.mechanism, seed="again")
    assert cfg is not None and _independent_closure_residual(built, cfg) < 1e-9
    # the note names every change, drawn → used
    note = adjusted.note()
    assert note.startswith("assembled after adjusting dimensions: ")
    assert all(f"{k} {d}→{v}" in note for k, d, v in built.adjusted)


@pytest.mark.slow
def test_adjusted_design_is_deterministic(robot, adjusted):
    """(c) The same seed gives the same design and the same mechanism."""
    again = parroblib.adjust_design(robot)
    assert again.built.lengths == adjusted.built.lengths
    assert again.built.mechanism.closures == adjusted.built.mechanism.closures


@pytest.mark.slow
def test_verdict_at_the_adjusted_design_agrees_with_the_label(robot):
    """The batch's path: no assembly at the drawn design, the adjusted one named in the note,
    and the verdict there is the label's (rank loss 0)."""
    mech, verdict, note = parroblib_verdict(NAME, str(DATA))
    assert note.startswith("assembled after adjusting dimensions: ")
    assert verdict.platform_rank_loss == robot.rank_loss == 0 and verdict.mobility == "ok"
    assert mech.closures == parroblib.adjust_design(robot).built.mechanism.closures


@pytest.mark.slow
def test_derive_reports_the_adjusted_dimensions_in_one_line(capsys):
    """``gasing derive parroblib:NAME`` takes the batch's path: P3PRRRR8V1G1P1A1 (its drawn
    legs reach 1.60 where the couplings ask 1.82) is re-dimensioned, the changed lengths are
    said in one line, and the verdict at the adjusted design follows. Its PUU legs with a
    generic α2 leave the platform fewer than 3 translations, so α2 is set to 0 first (the same
    line says so) and the design re-dimensioned there: architecture singular, exit 3."""
    name = "P3PRRRR8V1G1P1A1"
    code = main(["derive", f"parroblib:{name}", "--data", str(DATA)])
    out, err = capsys.readouterr()
    lines = [line for line in err.splitlines() if "assembled after adjusting dimensions" in line]
    assert len(lines) == 1 and lines[0].startswith(f"gasing: parroblib:{name}: ")
    assert "free angle alpha2 = 0" in lines[0] and "assembled after adjusting dimensions: " in lines[0]
    assert code == 3 and "architecture singular" in out


def test_structural_codes_of_a_table_that_names_no_angle():
    """295 actuation tables head their last column "Wertebereich freie Winkel" (naming no angle,
    like "Wertebereich Winkel1"): the codes are the chain's free angles in table order.
    P4RRPRR6G1P8A1's "o" fixes S5RRPRR6's θ3 at 90° (nothing drawn for it); with θ3 drawn the
    robot assembled only where the solver drove θ3 to ±90° (benchmarks/results/
    parroblib_disagreements.md, section 2)."""
    robot = parroblib.read_robot("P4RRPRR6G1P8A1", DATA)
    assert robot.structural_names == ("freie Winkel",) and robot.structural == "o"
    assert parroblib.structural_angles(robot.chain) == ("theta3",)
    built = parroblib.build(robot)
    assert "theta3" not in built.angles
    other = parroblib.build(dataclasses.replace(robot, structural="a"))
    assert "theta3" in other.angles and other.mechanism.closures != built.mechanism.closures


# -- free structural angles that only special values make work (slow) ------------------------------
@pytest.mark.slow
def test_a_free_angle_drawn_at_random_is_set_where_the_legs_need_it():
    """P3PRRRR8G2P2A1 (label 0): its chain S5PRRRR8 leaves α2 free ('a'), and at the drawn value
    every assembly has the wrong mobility — the three legs' spans meet in a 3-D set holding only
    2 translations. With α2 = 0 (the leg a translational P-U-U) the robot is a regular 3T0R; the
    batch row takes that design and says so. (The independent MDH model of
    parroblib_independent.py has base coupling G1 only, and the G1 siblings do not assemble at
    the drawn lengths.)"""
    from gasing.batch import Task, evaluate

    name = "P3PRRRR8G2P2A1"
    robot = parroblib.read_robot(name, DATA)
    drawn = parroblib.build(robot)
    assert list(drawn.angles) == ["alpha2"] and drawn.angles["alpha2"] not in ((1, 0), (0, 1))
    v = generic_verdict(drawn.mechanism, seed=name, points=6, agreeing=6)
    assert v.modes and not any(m.mobility_ok for m in v.modes)
    row = evaluate(Task(name, "parroblib", str(DATA), derive=False))
    assert row.status == "regular" and row.agrees and row.label == 0
    assert row.reason.startswith("free angle alpha2 = 0")
    fixed = parroblib.build(robot, design={"alpha2": sp.Integer(0)})
    w = generic_verdict(fixed.mechanism, seed=name)
    assert [(m.generic_rank_loss, m.mobility_ok) for m in w.modes] == [(0, True)]
