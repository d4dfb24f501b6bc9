"""The architecture verdict and catalogue runs (gasing.batch, ``gasing batch``)."""

from __future__ import annotations

import csv
import io
import pickle

import pytest
import sympy as sp

import gasing
from gasing.batch import COLUMNS, Row, Task, generic_verdict, run, run_one, sample, write_csv
from gasing.cli import main
from gasing.errors import ArchitectureSingularError, MechanismError
from gasing.mechanism import Joint, Leg, Mechanism, Rotate, Translate, symbol
from gasing.mechanism.model import LEG


def planar_3rpr(platform_points):
    """A planar 3-RPR with driven sliders, base triangle fixed, platform points as given."""
    x, y, phi = symbol("x"), symbol("y"), symbol("phi")
    base = [(0, 0, 0), (5, 0, 0), (1, 4, 0)]
    legs = []
    for i, (b, p) in enumerate(zip(base, platform_points), start=1):
        legs.append(Leg(str(i), (
            Joint("R", f"{i}R1", point=b, axis=(0, 0, 1)),
            Joint("P", f"{i}P", role="active", axis=LEG),
            Joint("R", f"{i}R2", frame="platform", point=p, axis=(0, 0, 1)),
        )))
    chain = (Translate(axis=(1, 0, 0), variable=x), Translate(axis=(0, 1, 0), variable=y),
             Rotate((0, 0, 1), variable=phi))
    return Mechanism("rpr", chain, tuple(legs), subspace="planar")


def test_regular_mechanism_has_no_rank_loss():
    v = generic_verdict(planar_3rpr([(0, 0, 0), (2, 0, 0), (sp.Rational(1, 2), sp.Rational(3, 2), 0)]))
    assert not v.architecture_singular
    assert (v.generic_rank_loss, v.platform_rank_loss, v.mobility) == (0, 0, "ok")


def test_concurrent_legs_are_architecturally_singular():
    """All three legs end at the platform's origin: they always meet there, and the rotation
    about that point is never controlled (rank loss 1, in every configuration)."""
    m = planar_3rpr([(0, 0, 0)] * 3)
    v = generic_verdict(m)
    assert v.architecture_singular and v.generic_rank_loss == 1 and v.platform_rank_loss == 1
    assert "rank loss 1" in v.summary()


def test_the_engine_error_becomes_the_verdict():
    m = planar_3rpr([(0, 0, 0)] * 3)
    with pytest.raises(ArchitectureSingularError) as info:
        gasing.analyze(m)
    assert isinstance(info.value, MechanismError)  # what the engine raised before: caught the same way
    assert info.value.verdict.generic_rank_loss == 1


def test_analysis_facade_has_the_verdict():
    an = gasing.analyze(planar_3rpr([(0, 0, 0), (2, 0, 0), (sp.Rational(1, 2), sp.Rational(3, 2), 0)]))
    assert an.architecture_singular is False and an.generic_rank_loss == 0


def test_rows_pickle_and_write_csv():
    row = Row("a", "derived", terms=3, factor_kinds="essential", seconds=1.5, peak_mb=80.0, label=0, agrees=True)
    assert pickle.loads(pickle.dumps(row)) == row
    task = Task("four_bar", "bundled")
    assert pickle.loads(pickle.dumps(task)) == task
    buf = io.StringIO()
    write_csv([row], buf)
    rows = list(csv.reader(io.StringIO(buf.getvalue())))
    assert tuple(rows[0]) == COLUMNS
    assert rows[1][:2] == ["a", "derived"] and rows[1][COLUMNS.index("agrees")] == "yes"


def test_sample_is_reproducible():
    names = [f"n{i}" for i in range(100)]
    assert sample(names, 10, 3) == sample(names, 10, 3)
    assert sample(names, 10, 3) != sample(names, 10, 4)
    assert sample(names, 200) == names


def test_over_time_budget_is_a_row():
    row = run_one(Task("rrprr_3sps", "bundled", derive=True), seconds=0.05)
    assert row.status == "over budget" and "time" in row.reason


def test_over_memory_budget_is_a_row():
    row = run_one(Task("rrprr_3sps", "bundled", derive=True), seconds=60, memory_mb=1)
    assert row.status == "over budget", row


def test_refused_is_a_row():
    row = run_one(Task("nonexistent_mechanism", "bundled"), seconds=30)
    assert row.status == "refused" and row.reason


@pytest.mark.slow
def test_cli_batch_writes_one_row_per_mechanism(tmp_path, capsys):
    out = tmp_path / "rows.csv"
    assert main(["batch", "planar_3rpr", "agile_eye", "--no-derive", "--quiet", "-o", str(out)]) == 0
    rows = list(csv.DictReader(out.open(encoding="utf-8")))
    assert [r["name"] for r in rows] == ["planar_3rpr", "agile_eye"]
    assert all(r["status"] == "regular" and r["generic_rank_loss"] == "0" for r in rows)
    assert main(["batch", "planar_3rpr", "--quiet"]) == 0
    rows = list(csv.DictReader(io.StringIO(capsys.readouterr().out)))
    assert rows[0]["status"] == "derived" and int(rows[0]["terms"]) > 0


@pytest.mark.slow
def test_dask_local_cluster_gives_the_same_rows():
    tasks = [Task("planar_3rpr", "bundled", derive=False), Task("agile_eye", "bundled", derive=False)]
    local = run(tasks, seconds=60)
    dask = run(tasks, seconds=60, workers=2)
    assert [(r.name, r.status, r.generic_rank_loss) for r in local] == \
        [(r.name, r.status, r.generic_rank_loss) for r in dask]


def test_cli_usage_errors(capsys):
    assert main(["batch"]) == 2
    assert main(["batch", "parroblib:P3PRRR1G4P7A1"]) == 2  # no --data
    assert "--data" in capsys.readouterr().err


# -- parroblib robots whose first draw of dimensions does not assemble ----------------------------
PARROBLIB_DATA = __import__("pathlib").Path(__file__).parent / "data" / "parroblib"


def test_short_links_are_drawn_from_the_wider_range():
    from gasing.importers import parroblib

    robot = parroblib.read_robot("P3RRR1G1P1A1", PARROBLIB_DATA)
    normal = parroblib.build(robot, seed="s")
    short = parroblib.build(robot, seed="s", short_links=True)
    links = [k for k in normal.lengths if not k.endswith("radius")]
    assert all(1 <= normal.lengths[k] <= 2 for k in links)
    assert all(sp.Rational(1, 16) <= short.lengths[k] <= 2 for k in links)
    assert normal.mechanism == parroblib.build(robot, seed="s").mechanism  # reproducible


@pytest.mark.slow
def test_a_robot_is_tried_at_other_dimensions_when_the_first_draw_does_not_assemble(monkeypatch):
    import gasing.batch as batch

    calls = []
    real = batch.generic_verdict

    def first_draw_fails(mech, seed=0, points=2):
        calls.append(mech)
        if len(calls) == 1:
            raise MechanismError(f"mechanism {mech.name!r}: no configuration satisfying its 9 loop closures was found")
        return real(mech, seed=seed, points=points)

    monkeypatch.setattr(batch, "generic_verdict", first_draw_fails)
    row = batch.evaluate(Task("P3RRR1G1P1A1", "parroblib", str(PARROBLIB_DATA), derive=False))
    assert row.status == "regular" and row.agrees is True
    assert row.reason == "assembled at the dimensions of seed P3RRR1G1P1A1#1 (links in [1/16, 2])"
    assert len(calls) == 2 and calls[0] != calls[1]  # another mechanism: other lengths


def test_no_draw_assembles_is_the_first_error(monkeypatch):
    import gasing.batch as batch

    def never(mech, seed=0, points=2):
        raise MechanismError(f"mechanism {mech.name!r}: no configuration satisfying its loop closures was found")

    monkeypatch.setattr(batch, "generic_verdict", never)
    row = batch.evaluate(Task("P3RRR1G1P1A1", "parroblib", str(PARROBLIB_DATA), derive=False))
    assert row.status == "refused" and "no configuration" in row.reason and row.label == 0
