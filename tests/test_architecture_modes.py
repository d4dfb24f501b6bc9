"""The architecture verdict per assembly mode (gasing.singularity.architecture): the assemblies
grouped by their ranks, each mode's rank confirmed by an independent numpy model at one of its
assemblies, the single-mode case, determinism and pickling, and what the CLI and the batch make
of a robot singular in one of its modes.

parroblib data: unmodified tables in tests/data/parroblib (README there)."""

from __future__ import annotations

import json
import pickle
from pathlib import Path

import pytest
import sympy as sp
from parroblib_independent import independent_rank_loss

import gasing
from gasing.batch import COLUMNS, Row, label_agrees
from gasing.cli import main
from gasing.importers import parroblib
from gasing.mechanism.model import Joint, Leg, Mechanism, Rotate, Translate
from gasing.singularity import architecture
from gasing.singularity.architecture import AGREEING, Mode, Verdict, generic_verdict

DATA = Path(__file__).parent / "data" / "parroblib"


def planar_3rpr(base, platform_points=((0, 0, 0), (1, 0, 0), (0, 1, 0))) -> Mechanism:
    """A planar 3-RPR, slider lengths free (the closures are the platform's rigidity)."""
    x, y, phi = sp.symbols("x y phi")
    legs = []
    for i, (b, p) in enumerate(zip(base, platform_points), start=1):
        legs.append(Leg(str(i), (
            Joint("R", f"{i}R1", point=b, axis=(0, 0, 1)),
            Joint("P", f"{i}P", role="active", axis=(1, 0, 0)),
            Joint("R", f"{i}R2", frame="platform", point=p, axis=(0, 0, 1)),
        )))
    chain = (Translate(axis=(1, 0, 0), variable=x), Translate(axis=(0, 1, 0), variable=y),
             Rotate((0, 0, 1), variable=phi))
    return Mechanism("rpr", chain, tuple(legs), subspace="planar")


REGULAR_3RPR = [(0, 0, 0), (2, 0, 0), (sp.Rational(1, 2), sp.Rational(3, 2), 0)]


# -- one mode (fast) -------------------------------------------------------------------------------
def test_a_single_mode_mechanism_has_one_mode_and_stops_early():
    v = generic_verdict(planar_3rpr(REGULAR_3RPR), seed="one")
    assert len(v.modes) == 1 and not v.mode_dependent and not v.singular_modes
    (m,) = v.modes
    # every assembly in the one mode, and no more than the early-stop count were made
    assert m.assemblies == v.points == AGREEING
    assert (m.generic_rank_loss, m.platform_rank_loss, m.mobility_ok) == (v.generic_rank_loss, v.platform_rank_loss,
                                                                         v.mobility == "ok")
    assert v.summary().startswith("architecture: regular")


def test_concurrent_legs_are_singular_in_their_one_mode():
    """All three legs end at the platform origin: rank loss 1 in every configuration, one mode."""
    v = generic_verdict(planar_3rpr([(0, 0, 0)] * 3), seed="c")
    assert [(m.generic_rank_loss, m.singular) for m in v.modes] == [(1, True)]
    assert v.architecture_singular and not v.mode_dependent


def test_the_verdict_is_deterministic_for_a_seed_and_pickles():
    m = planar_3rpr(REGULAR_3RPR)
    a, b = generic_verdict(m, seed=7, points=8, agreeing=4), generic_verdict(m, seed=7, points=8, agreeing=4)
    assert a == b
    back = pickle.loads(pickle.dumps(a))
    assert back == a and back.modes == a.modes and isinstance(back.modes[0], Mode)
    assert back.configuration(0) == a.configuration(0)


def test_the_mode_configuration_is_on_the_closures():
    m = planar_3rpr(REGULAR_3RPR)
    v = generic_verdict(m, seed=3)
    model = architecture._Model(m)  # noqa: SLF001 - the verdict's own closure residual
    at = v.configuration(0)
    import numpy as np

    r = model.residual(np.array([at[s.name] for s in model.variables]))
    assert float(np.linalg.norm(r)) < 1e-9


def test_a_point_where_a_regular_component_loses_rank_is_not_a_mode():
    """The perturbation test (architecture._confirmed): an assembly ON the 3-RPR's singular set
    (Eq. 15 = 0, found by solving the closures together with the independent condition that the
    three distal lines meet in a point) has rank loss 1, yet re-solving from perturbed starts
    lands on generic points with loss 0: not a component of its own. A generic assembly and the
    concurrent 3-RPR's everywhere-singular assembly pass."""
    import random

    import numpy as np

    m = planar_3rpr(REGULAR_3RPR)
    model = architecture._Model(m)  # noqa: SLF001 - the verdict's own closure model
    names = [s.name for s in model.variables]

    def concurrent(cfg):
        # the three leg lines (base pivot -> platform pivot) through one point: det of their
        # homogeneous line coordinates, from the configuration's pose alone (no gasing screws)
        c = {s.name: float(v) for s, v in cfg.items()}
        x, y, phi = c["x"], c["y"], c["phi"]
        rows = []
        for b, p in zip(REGULAR_3RPR, ((0, 0), (1, 0), (0, 1))):
            px = x + np.cos(phi) * p[0] - np.sin(phi) * p[1]
            py = y + np.sin(phi) * p[0] + np.cos(phi) * p[1]
            rows.append(np.cross([float(b[0]), float(b[1]), 1.0], [px, py, 1.0]))
        return [float(np.linalg.det(np.array(rows)))]

    at = architecture.assembled(m, seed="on-singular", extra=concurrent)
    assert at is not None
    v = np.array([at[s] for s in model.variables])
    key = architecture._losses(model, v)  # noqa: SLF001
    assert key[0] == 1  # the uncontrolled twist exists there
    rng = random.Random(0)
    assert not architecture._confirmed(model, v, key, rng)  # noqa: SLF001
    g = generic_verdict(m, seed="g", points=4, agreeing=2)
    w = np.array([g.configuration(0)[n] for n in names])
    assert architecture._confirmed(model, w, architecture._losses(model, w), rng)  # noqa: SLF001
    c = planar_3rpr([(0, 0, 0)] * 3)
    cm = architecture._Model(c)  # noqa: SLF001
    cv = generic_verdict(c, seed="c", points=4, agreeing=2)
    u = np.array([cv.configuration(0)[s.name] for s in cm.variables])
    assert architecture._confirmed(cm, u, architecture._losses(cm, u), rng)  # noqa: SLF001


def test_bad_sample_sizes_are_refused():
    m = planar_3rpr(REGULAR_3RPR)
    for kw in ({"points": 0}, {"agreeing": 0}, {"points": True}):
        with pytest.raises(gasing.errors.MechanismError, match="positive integer"):
            generic_verdict(m, **kw)


# -- labels against modes (fast, plain data) ---------------------------------------------------------
def _two_mode_verdict() -> Verdict:
    modes = (Mode(0, 0, True, 13), Mode(1, 1, True, 19))
    return Verdict(False, 0, 0, "ok", 6, 32, "regular", modes, ((("q", 0.0),), (("q", 1.0),)))


def test_a_label_agrees_with_any_modes_platform_loss():
    v = _two_mode_verdict()
    assert v.mode_dependent and v.singular_modes == (Mode(1, 1, True, 19),)
    assert label_agrees(v, 0) and label_agrees(v, 1) and not label_agrees(v, 2)
    assert v.modes_cell() == "0,0×13;1,1×19"
    assert v.summary() == ("architecture singular in 1 of 2 assembly modes: rank loss 1 at 19 of 32 assemblies, "
                           "regular at 13")
    # a verdict built without modes (older callers): its own ranks, as before
    plain = Verdict(True, 1, 1, "ok", 6, 2, "x")
    assert label_agrees(plain, 1) and not label_agrees(plain, 0)
    # no platform loss (no free pose): the generic one is compared
    assert label_agrees(Verdict(True, 2, None, "ok", 6, 24, "x", (Mode(2, None, True, 24),)), 2)


def test_a_mode_with_the_wrong_mobility_never_agrees():
    """Label 0 (a working robot) against a robot whose legs leave fewer degrees of freedom than
    its class has is a disagreement, whatever the rank loss inside them; so is any label."""
    wrong = Verdict(True, 0, 0, "wrong", 6, 24, "x", (Mode(0, 0, False, 24),))
    assert not label_agrees(wrong, 0) and not label_agrees(wrong, 1)
    assert not label_agrees(Verdict(True, 0, 0, "wrong", 6, 2, "x"), 0)  # a verdict without modes
    mixed = Verdict(False, 0, 0, "ok", 6, 32, "x", (Mode(0, 0, True, 20), Mode(2, 2, False, 12)))
    assert label_agrees(mixed, 0) and not label_agrees(mixed, 2)


def test_the_agreement_table_judges_stored_rows_by_the_same_rule():
    """benchmarks/parroblib_agreement.py re-judges CSV rows from their stored cells; for every
    combination of modes it must say what label_agrees says of the verdict."""
    import importlib.util
    import itertools

    path = Path(__file__).parent.parent / "benchmarks" / "parroblib_agreement.py"
    spec = importlib.util.spec_from_file_location("parroblib_agreement", path)
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    pool = [Mode(g, p, ok, 3) for g, p, ok in itertools.product((0, 1, 2), (0, 1, None), (True, False))]
    for k in (1, 2):
        for modes in itertools.combinations(pool, k):
            v = Verdict(False, 0, 0, "ok", 6, 3 * k, "x", modes)
            for label in (0, 1, 2):
                row = {"modes": v.modes_cell(), "label": str(label), "platform_rank_loss": "", "generic_rank_loss": "",
                       "mobility": ""}
                assert script.agrees(row) == label_agrees(v, label), (row, modes)


def test_mode_cells_and_words():
    assert Mode(2, 2, False, 6).cell() == "2,2,wrong×6" and Mode(1, None, True, 3).cell() == "1,-×3"
    for m in (Mode(2, 2, False, 6), Mode(1, None, True, 3), Mode(0, 0, True, 24)):
        assert Mode.from_cell(m.cell()) == m
    with pytest.raises(gasing.errors.MechanismError, match="mode cell"):
        Mode.from_cell("1,1,odd×3")
    assert Mode(1, 0, True, 26).describe() == "rank loss 1 (0 in the platform's degrees of freedom)"
    assert Mode(0, 0, False, 4).describe() == "mobility wrong" and Mode(0, 0, True, 4).describe() == "regular"


def test_rows_carry_the_modes_column():
    row = Row("a", "regular", generic_rank_loss=0, platform_rank_loss=0, label=1, agrees=True, modes="0,0×13;1,1×19")
    assert pickle.loads(pickle.dumps(row)) == row
    assert COLUMNS[-1] == "modes" and row.cells()[COLUMNS.index("modes")] == "0,0×13;1,1×19"


# -- two modes: P4RRPRR8G1P1A1 (label 1), checked independently (slow) --------------------------------
@pytest.fixture(scope="module")
def p4rrprr8():
    name = "P4RRPRR8G1P1A1"
    built = parroblib.build(parroblib.read_robot(name, DATA))
    return built, generic_verdict(built.mechanism, seed=name)


@pytest.mark.slow
def test_p4rrprr8_has_two_modes_each_confirmed_by_an_independent_model(p4rrprr8):
    """Its closure set has a regular component and one on which the robot loses a platform
    degree of freedom everywhere (benchmarks/results/parroblib_disagreements.md §3). At the
    verdict's configuration of each mode, plain-numpy MDH frames (not gasing's kinematics) give
    the mode's rank loss; parroblib's label (1, computed by robotics-toolbox) is one mode's."""
    built, v = p4rrprr8
    assert v.mode_dependent and len(v.modes) == 2
    assert sorted(m.generic_rank_loss for m in v.modes) == [0, 1]
    assert sum(m.assemblies for m in v.modes) == v.points > AGREEING  # it went on past the early stop
    for i, m in enumerate(v.modes):
        at = v.configuration(i)
        assert independent_rank_loss(built, at) == m.generic_rank_loss, (m, at)
    assert label_agrees(v, built.robot.rank_loss) and built.robot.rank_loss == 1
    # the verdict's own fields stay the regular-most mode's, as without modes
    assert (v.architecture_singular, v.generic_rank_loss, v.platform_rank_loss) == (False, 0, 0)
    assert v.modes[0] == max(v.modes, key=lambda m: (not m.singular, -m.generic_rank_loss))
    assert "architecture singular in 1 of 2 assembly modes" in v.summary()


@pytest.mark.slow
def test_p3rrr1_has_one_mode_confirmed_independently():
    name = "P3RRR1G1P1A1"
    built = parroblib.build(parroblib.read_robot(name, DATA))
    v = generic_verdict(built.mechanism, seed=name)
    assert len(v.modes) == 1 and v.points == AGREEING
    assert independent_rank_loss(built, v.configuration(0)) == v.modes[0].generic_rank_loss == 0


@pytest.mark.slow
def test_derive_names_the_modes_and_exits_3(capsys):
    """Singular in one of its modes is a singularity found (exit 3); the engine derives no
    condition for this robot (its reason on stderr), so the verdict alone is printed."""
    code = main(["derive", "parroblib:P4RRPRR8G1P1A1", "--data", str(DATA)])
    out, err = capsys.readouterr()
    assert code == 3
    assert out.startswith("parroblib:P4RRPRR8G1P1A1: architecture singular in 1 of 2 assembly modes: rank loss 1 at ")
    assert len(out.splitlines()) == 1
    code = main(["derive", "parroblib:P4RRPRR8G1P1A1", "--data", str(DATA), "--format", "json"])
    doc = json.loads(capsys.readouterr().out)
    assert code == 3 and doc["architecture"]["mode_dependent"] is True and doc["label"] == 1
    assert sorted((m["generic_rank_loss"], m["platform_rank_loss"]) for m in doc["architecture"]["modes"]) == \
        [(0, 0), (1, 1)]


@pytest.mark.slow
def test_a_derived_robot_with_a_singular_mode_prints_both(monkeypatch, capsys):
    """The derivation path: the condition is printed (it is the regular mode's) with the verdict
    line above it (text) or on stderr (generated code), exit 3. The verdict is replaced by a
    two-mode one so that a quick robot takes this path: what is tested is the CLI's handling."""
    import gasing.batch

    real = gasing.batch.generic_verdict

    def two_modes(mech, seed=0, **kw):
        v = real(mech, seed=seed, **kw)
        return Verdict(v.architecture_singular, v.generic_rank_loss, v.platform_rank_loss, v.mobility, v.dimension,
                       v.points + 3, v.reason, (*v.modes, Mode(1, 1, True, 3)), (*v.configurations, ()))

    monkeypatch.setattr(gasing.batch, "generic_verdict", two_modes)
    code = main(["derive", "parroblib:P3RRR1G1P1A1", "--data", str(DATA), "--numeric"])
    out, err = capsys.readouterr()
    assert code == 3
    first, blank, rest = out.split("\n", 2)
    assert first == ("parroblib:P3RRR1G1P1A1: architecture singular in 1 of 2 assembly modes: "
                     f"rank loss 1 at 3 of {AGREEING + 3} assemblies, regular at {AGREEING}")
    assert blank == "" and "singularity condition" in rest
    code = main(["derive", "parroblib:P3RRR1G1P1A1", "--data", str(DATA), "--numeric", "--format", "python"])
    out, err = capsys.readouterr()
    assert code == 3 and "assembly modes" in err and "assembly modes" not in out and "def " in out
