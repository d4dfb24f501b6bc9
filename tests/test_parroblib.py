"""The parroblib importer checked against code nobody here wrote: parroblib's own tables, its
rank-loss labels ("Rangverlust Plattform-FG") and its Maple-generated inverse Jacobians.

The data are unmodified files of SchapplM/robsynth-parroblib and SchapplM/robsynth-serroblib
(MIT, commits in tests/data/parroblib/README.md)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from parroblib_independent import independent_rank_loss

import gasing
from gasing.batch import assembled, generic_verdict, screws_at
from gasing.cli import main
from gasing.errors import ArchitectureSingularError, SpecError
from gasing.importers import maple, parroblib

DATA = Path(__file__).parent / "data" / "parroblib"
JINV = DATA / "robsynth-parroblib" / "sym_2T1R"


# -- reading the tables (fast) ---------------------------------------------------------------------
def test_name_parts():
    parts = parroblib.parse_name("P3PRRRR8V1G4P2A1")
    assert (parts["nleg"], parts["joints"], parts["number"], parts["variant"]) == ("3", "PRRRR", "8", "V1")
    assert (parts["base"], parts["platform"], parts["act"]) == ("4", "2", "1")
    for bad in ("P3PRRR1G4P7", "S4PRRR1", "P3PRRR1G4P7A1; rm", ""):
        with pytest.raises(SpecError, match="not an actuated robot name"):
            parroblib.parse_name(bad)


def test_robot_record_is_what_the_tables_say():
    r = parroblib.read_robot("P3PRRR1G4P7A1", DATA)
    assert (r.dof_class, r.nleg, r.chain.name, r.base_method, r.platform_method) == ("3T0R", 3, "S4PRRR1", 4, 7)
    assert r.actuation == ((1,), (1,), (1,))
    assert r.rank_loss == 0
    assert "".join(j.kind for j in r.chain.joints) == "PRRR"
    assert [j.a for j in r.chain.joints] == ["0", "a2", "a3", "a4"]
    assert parroblib.read_robot("P3PRRR1G1P1A1", DATA).rank_loss == 2
    assert parroblib.read_robot("P4PRRR1G1P1A1", DATA).rank_loss == 3


def test_class_listing():
    names = parroblib.robot_names(DATA, "3T0R")
    assert [n for n in names if n.startswith("P3PRRR1G")] == [
        "P3PRRR1G1P1A1", "P3PRRR1G2P2A1", "P3PRRR1G3P3A1", "P3PRRR1G4P7A1", "P3PRRR1G9P7A1"]
    # the other rows are those of the actuation tables the other tests added, in table order
    tables = sorted(p.parent.name for p in (DATA / "robsynth-parroblib" / "sym_3T0R").glob("*/actuation.csv"))
    assert [parroblib.parse_name(n)["joints"] for n in names] and all(
        any(n.startswith(t + "G") for t in tables) for n in names)
    assert "P3PRRRR8G2P2A1" in names and "P3PRRRR8V1G1P1A1" in names
    with pytest.raises(SpecError, match="class"):
        parroblib.robot_names(DATA, "9T9R")


def test_errors_are_one_line(tmp_path):
    with pytest.raises(SpecError, match="robsynth-parroblib"):
        parroblib.read_robot("P3PRRR1G4P7A1", tmp_path)
    with pytest.raises(SpecError, match="no kinematics P3PRRR9"):
        parroblib.read_robot("P3PRRR9G4P7A1", DATA)
    with pytest.raises(SpecError, match="no robot P3PRRR1G4P7A9"):
        parroblib.read_robot("P3PRRR1G4P7A9", DATA)
    # a table cell outside the tables' grammar is refused, never evaluated
    for side in ("robsynth-parroblib", "robsynth-serroblib"):
        (tmp_path / side).mkdir()
    par, ser = tmp_path / "robsynth-parroblib", tmp_path / "robsynth-serroblib"
    (par / "sym_2T1R" / "P3RRR1").mkdir(parents=True)
    for f in ("sym_2T1R/sym_2T1R_list.csv", "sym_2T1R/P3RRR1/actuation.csv"):
        (par / f).write_text((DATA / "robsynth-parroblib" / f).read_text(encoding="utf-8"), encoding="utf-8")
    (ser / "mdl_3dof").mkdir()
    table = (DATA / "robsynth-serroblib" / "mdl_3dof" / "S3RRR.csv").read_text(encoding="utf-8")
    (ser / "mdl_3dof" / "S3RRR.csv").write_text(table.replace(";a2;", ";__import__('os');", 1), encoding="utf-8")
    with pytest.raises(SpecError, match=r"cannot read|cannot be read|is not"):
        parroblib.mechanism("P3RRR1G1P1A1", tmp_path)


def test_mdh_geometry_of_a_planar_leg():
    """S3RRR1 (T_i = Rz(β) Tz(b) Rx(α) Tx(a) Rz(θ) Tz(d), θ = q): every axis is the base z-axis
    (G1 couples the legs with z up); joint 2 sits a2 from joint 1 in the plane, at height d1."""
    b = parroblib.build(parroblib.read_robot("P3RRR1G1P1A1", DATA))
    lengths = b.lengths
    for leg in b.mechanism.legs:
        j1, j2, j3 = leg.joints
        assert all(tuple(j.axis) == (0, 0, 1) for j in (j1, j2, j3))
        d = sp.Matrix(j2.point) - sp.Matrix(j1.point)
        assert sp.simplify(d[0] ** 2 + d[1] ** 2 - lengths["a2"] ** 2) == 0
        assert sp.simplify(d[2] - lengths["d1"]) == 0
        assert [j.role for j in leg.joints] == ["active", "passive", "passive"]
    # base coupling G1: the legs' first axes on a circle of the base radius, 120° apart
    firsts = [sp.Matrix(leg.joints[0].point) for leg in b.mechanism.legs]
    r = lengths["base_radius"]
    assert all(sp.simplify(p[0] ** 2 + p[1] ** 2 - r**2) == 0 for p in firsts)
    assert sp.simplify(firsts[0].dot(firsts[1]) + r**2 / 2) == 0


def test_random_values_are_reproducible_and_rational():
    a = parroblib.build(parroblib.read_robot("P3PRRR1G4P7A1", DATA))
    b = parroblib.build(parroblib.read_robot("P3PRRR1G4P7A1", DATA))
    c = parroblib.build(parroblib.read_robot("P3PRRR1G4P7A1", DATA), seed="other")
    assert a.lengths == b.lengths and a.angles == b.angles
    assert a.lengths != c.lengths
    assert all(isinstance(v, sp.Rational) for v in a.lengths.values())
    for cs in a.angles.values():  # on the unit circle, exactly
        assert sp.simplify(cs[0] ** 2 + cs[1] ** 2) == 1


def test_maple_reader_is_a_parser_not_an_evaluator():
    f = maple.read_function(JINV / "P3RRR1" / "hd_G1P1A1" / "P3RRR1G1P1A1_Jinv.m")
    assert f.name == "P3RRR1G1P1A1_Jinv" and f.output == "Jinv"
    assert f.inputs == ("xP", "qJ", "pkin", "koppelP", "legFrame")
    tree = maple.parse_expression("-(t1 + 0.2e1 * sin(qJ(1,2))) ^ 2 / t3")
    assert maple.evaluate(tree, {"t1": 1.0, "t3": 4.0, "qJ": np.array([[0.0, math.pi / 2]])}) == pytest.approx(-9 / 4)
    for bad in ("system('ls')", "x = 1", "a(1.5)", "[1, 2; 3]", "'text'", "a; b"):
        with pytest.raises(SpecError):
            maple.parse_expression(bad)
    with pytest.raises(SpecError, match="unknown name 'eval'"):  # indexing a name nobody defined
        maple.evaluate(maple.parse_expression("eval(1)"), {})


# -- the labels (slow: each robot is built and assembled) --------------------------------------------
LABELLED = ["P3RRR1G1P1A1", "P3RPR1G1P1A1", "P3PRRR1G1P1A1", "P3PRRR1G2P2A1", "P3PRRR1G3P3A1",
            "P3PRRR1G4P7A1", "P3PRRR1G9P7A1", "P4PRRR1G1P1A1"]


@pytest.mark.slow
@pytest.mark.parametrize("name", LABELLED)
def test_verdict_agrees_with_the_label(name):
    robot = parroblib.read_robot(name, DATA)
    v = generic_verdict(parroblib.build(robot).mechanism, seed=name)
    assert v.platform_rank_loss == robot.rank_loss
    assert v.architecture_singular == (robot.rank_loss > 0)
    assert v.mobility == "ok"


@pytest.mark.slow
def test_architecture_singular_is_a_verdict_not_an_engine_error(capsys):
    m = parroblib.mechanism("P3PRRR1G1P1A1", DATA)
    with pytest.raises(ArchitectureSingularError) as info:
        gasing.analyze(m, numeric=True)
    assert info.value.verdict.generic_rank_loss == 3 and info.value.verdict.platform_rank_loss == 2
    assert main(["derive", "parroblib:P3PRRR1G1P1A1", "--data", str(DATA)]) == 3
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1 and "architecture singular" in out[0]
    assert main(["derive", "parroblib:P3PRRR1G1P1A1", "--data", str(DATA), "--format", "json"]) == 3
    doc = json.loads(capsys.readouterr().out)
    assert doc["architecture"]["architecture_singular"] is True and doc["label"] == 2


@pytest.mark.slow
def test_derive_a_working_robot_with_its_verdict(capsys):
    assert main(["derive", "parroblib:P3PRRR1G4P7A1", "--data", str(DATA), "--format", "json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["architecture"]["architecture_singular"] is False
    assert doc["architecture"]["generic_rank_loss"] == 0
    an = gasing.analyze(parroblib.mechanism("P3PRRR1G4P7A1", DATA), numeric=True)
    assert an.architecture_singular is False and an.generic_rank_loss == 0


# -- the Maple inverse Jacobians (slow: a derivation each) ---------------------------------------------
#: every Maple inverse Jacobian the test data ship (unmodified parroblib files), by robot
JINV_FILES = {p.name[: -len("_Jinv.m")]: p for p in sorted(JINV.glob("*/hd_*/*_Jinv.m"))}


def _jinv_inputs(built: parroblib.Built, cfg: dict, pkin_names: tuple[str, ...]) -> dict:
    """Jinv's arguments at a configuration: xP = (x, y, φz), qJ[j, i] = joint j of leg i,
    pkin by name, koppelP the platform coupling points (P1), legFrame the XYZ Euler angles of
    the legs' base frames (G1: (0, 0, π/2 + β_i))."""
    by_name = {str(k): float(v) for k, v in cfg.items()}
    n = built.robot.nleg
    betas = [2 * math.pi * i / n for i in range(n)]
    r_p = float(built.lengths["platform_radius"])
    return {
        "xP": np.array([by_name["x"], by_name["y"], by_name["phiz"]]),
        "qJ": np.array([[by_name[f"q{i + 1}_{j + 1}"] for i in range(n)] for j in range(2)]),
        "pkin": np.array([float(built.lengths.get(p, 0)) for p in pkin_names]),
        "koppelP": np.array([[r_p * math.cos(b), r_p * math.sin(b), 0.0] for b in betas]),
        "legFrame": np.array([[0.0, 0.0, math.pi / 2 + b] for b in betas]),
    }


def _hadamard(J: np.ndarray) -> float:
    """|det J| over the product of its rows' norms: 0 singular, 1 orthogonal rows."""
    return abs(float(np.linalg.det(J))) / float(np.prod(np.linalg.norm(J, axis=1)))


def _compare_with_maple(name: str, want: int) -> None:
    """``want`` assembled configurations on gasing's singular set (the closures plus the
    derived condition = 0) and ``want`` regular ones: Maple's inverse Jacobian is singular at
    the first and regular at the second (relative determinant 1e-6)."""
    path = JINV_FILES[name]
    built = parroblib.build(parroblib.read_robot(name, DATA))
    jinv = maple.read_function(path)
    pkin = maple.documented_vector(path, "pkin")
    assert pkin, f"{path.name}: no documented pkin vector"
    an = gasing.analyze(built.mechanism, numeric=True)
    f = an.lambdify()
    variables = an.variables

    def condition(cfg):
        return [float(f(*[cfg[v] for v in variables]))]

    singular = regular = 0
    for k in range(6 * want):
        if singular >= want and regular >= want:
            break
        want_singular = singular < want and (k % 2 == 0 or regular >= want)
        cfg = assembled(built.mechanism, seed=f"{name}:{k}", extra=condition if want_singular else None)
        if cfg is None:
            continue
        J = np.asarray(jinv.evaluate(**_jinv_inputs(built, cfg, pkin)), dtype=float)
        if not np.all(np.isfinite(J)):
            continue  # a leg singularity: the inverse Jacobian itself is undefined there
        verdict = an.evaluate({str(v): cfg[v] for v in variables})
        if verdict["leg_singular"]:
            continue
        if verdict["singular"]:
            assert _hadamard(J) < 1e-6, (name, cfg)
            singular += 1
        else:
            assert _hadamard(J) > 1e-6, (name, cfg)
            regular += 1
    assert singular >= want and regular >= want, (singular, regular)


def test_every_shipped_inverse_jacobian_is_read_with_its_documented_inputs():
    assert len(JINV_FILES) == 8  # parroblib ships 8 for 2T1R (4 kinematics x 2 actuations)
    for name, path in JINV_FILES.items():
        f = maple.read_function(path)
        assert f.inputs[:3] == ("xP", "qJ", "pkin") and f.output == "Jinv"
        pkin = maple.documented_vector(path, "pkin")
        cells = {c for cj in parroblib.read_robot(name, DATA).chain.joints for c in (cj.a, cj.d, cj.b)}
        assert pkin and set(pkin) <= cells, (name, pkin)  # every pkin entry is an MDH length cell


def _planar_wedge(model, v) -> float:
    """Eq. (15) of a planar 3-leg robot with two passive joints per leg, in floats from
    gasing's own screws: det[w_1 w_2 w_3], w_i = the wrench reciprocal to leg i's passive
    screws (their cross product in the planar (ω_z; v_x, v_y) coordinates of the G6 screws)."""
    legs, _ = screws_at(model, v)
    rows = []
    for _, screws in legs:
        p = [s[[2, 3, 4]] if len(s) == 6 else s for role, s in screws if role == "passive"]
        assert len(p) == 2
        rows.append(np.cross(p[0], p[1]))
    return float(np.linalg.det(np.array(rows)))


@pytest.mark.slow
@pytest.mark.parametrize("name", ["P3RRR1G1P1A1", "P3PRR1G1P1A2"])
def test_gasing_screws_and_maple_agree_without_derivation(name):
    """The subset without a derivation (10-30 s each on the loaded 2-core machine): at assembled configurations on the zero set of
    Eq. (15) in floats from gasing's screws, and at random ones, Maple's inverse Jacobian is
    singular exactly where Eq. (15) vanishes (3 of each)."""
    from gasing.singularity.architecture import _Model

    path = JINV_FILES[name]
    built = parroblib.build(parroblib.read_robot(name, DATA))
    jinv = maple.read_function(path)
    pkin = maple.documented_vector(path, "pkin")
    model = _Model(built.mechanism)
    symbols = model.variables

    def wedge(cfg):
        return [_planar_wedge(model, np.array([cfg[s] for s in symbols]))]

    singular = regular = 0
    for k in range(40):
        if singular >= 3 and regular >= 3:
            break
        want_singular = singular < 3 and (k % 2 == 0 or regular >= 3)
        cfg = assembled(built.mechanism, seed=f"fast:{name}:{k}", extra=wedge if want_singular else None)
        if cfg is None:
            continue
        J = np.asarray(jinv.evaluate(**_jinv_inputs(built, cfg, pkin)), dtype=float)
        if not np.all(np.isfinite(J)):
            continue
        w = abs(wedge(cfg)[0])
        if w < 1e-9:
            assert _hadamard(J) < 1e-6, (name, cfg)
            singular += 1
        elif w > 1e-3:
            assert _hadamard(J) > 1e-6, (name, cfg)
            regular += 1
    assert singular >= 3 and regular >= 3, (singular, regular)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(JINV_FILES))
def test_condition_vanishes_where_the_maple_inverse_jacobian_is_singular(name):
    _compare_with_maple(name, 10)


# -- assembly modes: a label that is one mode's rank (slow) ----------------------------------------
@pytest.mark.slow
def test_label_one_is_the_rank_of_one_assembly_mode():
    """P4RRPRR8G1P1A1 (label 1): gasing's verdict is regular (rank loss 0 at generic assemblies),
    but its closure set has a second component on which the robot loses a platform degree of
    freedom everywhere. Random starts land on both; the rank loss at each assembly is taken
    independently (plain numpy MDH, tests/independent.py); a random start cannot land on a
    lower-dimensional singular subset, so each value that occurs is a whole component's."""
    import collections

    name = "P4RRPRR8G1P1A1"
    built = parroblib.build(parroblib.read_robot(name, DATA))
    assert built.robot.rank_loss == 1
    losses: collections.Counter = collections.Counter()
    for k in range(16):
        cfg = assembled(built.mechanism, seed=f"modes:{name}:{k}")
        if cfg is not None:
            losses[independent_rank_loss(built, cfg)] += 1
    assert set(losses) == {0, 1} and min(losses.values()) >= 2, losses
    assert generic_verdict(built.mechanism, seed=name).generic_rank_loss == 0


def test_p9_and_p10_have_a_generic_tilt_not_the_p3_p2_frames():
    """align_platform_coupling: P9 = P3 followed by Rx(-φ), P10 = P2 followed by Ry(-φ); with the
    default φ = 0 they would be P3 and P2 robots (and took their rank loss). The tilt is drawn."""
    import dataclasses

    robot = parroblib.read_robot("P3RRR1G1P1A1", DATA)
    for tilted, plain in ((9, 3), (10, 2)):
        a = parroblib.build(dataclasses.replace(robot, platform_method=tilted), seed="t")
        b = parroblib.build(dataclasses.replace(robot, platform_method=plain), seed="t")
        c, s = a.angles["platform_tilt"]
        assert c**2 + s**2 == 1 and s != 0
        assert a.mechanism.closures != b.mechanism.closures
