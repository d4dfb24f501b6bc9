"""Design optimisation over certified clearance (gasing.regions.optimise), re-checked.

The optimum's certificate is re-checked (every free box again, the partition, the witness by
the SVD test) and its witness is singular for the independent model; the four-bar's
clearance at a crank angle is tested against its dead positions, which the closure gives in
closed form (cos θ1 at a dead position where D, C, B are collinear)."""

import math

import independent as ind
import numpy as np
import pytest
import sympy as sp
from independent_catalogue import MODELS

import gasing
from gasing.regions import RegionError


@pytest.fixture(scope="module")
def four_bar_symbolic():
    return gasing.analyze(gasing.models.four_bar())


@pytest.fixture(scope="module")
def optimum(four_bar_symbolic):
    return four_bar_symbolic.optimise({"d": (2.5, 3.5)}, objective="clearance", at={"theta1": 1.0}, grid=3,
                                      refine=0, radius=0.3, samples=60)


@pytest.mark.slow
def test_the_optimum_is_the_best_certified_design_and_its_certificate_rechecks(optimum):
    assert optimum.best_value == max(optimum.values)
    d = optimum.best["d"]
    an = gasing.analyze(gasing.models.four_bar().with_parameters(d=sp.Rational(str(d))), numeric=True)
    cert = optimum.certificate
    assert cert.recheck(an)
    assert cert.r_in == optimum.best_value and cert.gap <= cert.tol
    # the witness is singular for the independent four-bar model of that design
    model = MODELS["four_bar"]
    w = np.array([cert.witness[n] for n in model.names])
    A, B, C, D = ind.four_bar_points(w[0], w[1], d=d)
    cross = (C - D)[0] * (B - D)[1] - (C - D)[1] * (B - D)[0]  # D, C, B collinear: the actuation singularity
    assert abs(cross) < 1e-6
    # the baseline ran on the same designs; the certified optimum is at least its pick
    assert len(optimum.baseline_safe) == len(optimum.designs)
    assert optimum.baseline_pick is None or optimum.best_value >= optimum.baseline_pick_value
    assert all(optimum.baseline_safe[optimum.designs.index(r)] for r in optimum.refuted)
    assert optimum.to_csv().splitlines()[0] == "d,value,baseline_safe,baseline_distance"


def test_bad_optimisations_are_one_line_errors(four_bar_symbolic):
    with pytest.raises(RegionError, match="not a design parameter"):
        four_bar_symbolic.optimise({"q": (1, 2)}, at={"theta1": 1.0})
    with pytest.raises(RegionError, match="objective must be"):
        four_bar_symbolic.optimise({"d": (1, 2)}, objective="speed", at={"theta1": 1.0})
    with pytest.raises(RegionError, match="lo <= hi"):
        four_bar_symbolic.optimise({"d": (3, 2)}, at={"theta1": 1.0})
    with pytest.raises(RegionError, match="grid"):
        four_bar_symbolic.optimise({"d": (2, 3)}, grid=1, at={"theta1": 1.0})


@pytest.mark.slow
def test_one_design_is_evaluated_with_its_certificate_and_baseline():
    from gasing.regions.optimise import evaluate_design

    out = evaluate_design(gasing.models.four_bar(), {"d": 3.0}, "clearance", {"at": {"theta1": 1.0}}, 0.3, 40,
                          1e5, 0)
    cert = out["certificate"]
    assert out["value"] == cert.r_in and cert.status == "bounded"
    # the crank's dead position of the default four-bar (a = b = c = 2, d = 3): cos θ1 = -1/4
    assert math.cos(cert.witness["theta1"]) == pytest.approx(-0.25, abs=1e-6)
    assert out["baseline_safe"] and 0 < out["baseline_distance"] <= 1


def test_a_mechanism_pickles_to_the_same_derivation():
    """Designs travel to dask workers pickled: LEG axes must stay the one LEG instance."""
    import pickle

    from gasing.mechanism.model import LEG

    assert pickle.loads(pickle.dumps(LEG)) is LEG
    m = gasing.models.bundled("planar_3rpr")
    a = gasing.analyze(pickle.loads(pickle.dumps(m)), numeric=True)
    b = gasing.analyze(m, numeric=True)
    assert sp.expand(a.condition - b.condition) == 0


def test_a_design_that_cannot_reach_home_is_the_worst_not_an_error():
    from gasing.regions.optimise import evaluate_design

    out = evaluate_design(gasing.models.four_bar(), {"d": 10.0}, "clearance", {"at": {"theta1": 1.0}}, 0.3, 10,
                          1e5, 0)  # a + b + c = 6 < d: the four-bar does not close
    assert out["value"] == -math.inf and not out["baseline_safe"] and "no assembly" in out["error"]


def test_the_sampled_rule_reads_the_svd_test_of_evaluate(four_bar_symbolic):
    """The baseline's measure, one sample and many at once, is evaluate()["normalized"]; and it
    falls towards 0 at the four-bar's dead position (cos θ1 = -1/4 for a = b = c = 2, d = 3)."""
    from gasing.regions.optimise import sampled_gap, sampled_gaps

    design = {"d": 3.0}
    t1 = np.array([0.3, 1.0, 1.5, math.acos(-0.25) - 1e-8])
    rows = []
    for t in t1:
        cfg = four_bar_symbolic.assemble({"theta1": float(t), **design})[0]
        rows.append([cfg["theta1"], cfg["theta2"]])
    rows = np.array(rows)
    many = sampled_gaps(four_bar_symbolic, ["theta1", "theta2"], rows, design)
    for row, g in zip(rows, many):
        cfg = {"theta1": row[0], "theta2": row[1], **design}
        one = sampled_gap(four_bar_symbolic, cfg)
        assert one == pytest.approx(four_bar_symbolic.evaluate(cfg)["normalized"], rel=1e-12, abs=1e-15)
        assert g == pytest.approx(one, rel=1e-12, abs=1e-15)
    assert many[-1] < 1e-3 < many[:-1].min()


@pytest.mark.slow
def test_a_spent_budget_stops_the_refinement_after_the_coarse_grid(four_bar_symbolic):
    opt = four_bar_symbolic.optimise({"d": (2.5, 3.5)}, objective="clearance", at={"theta1": 1.0}, grid=2,
                                     refine=3, radius=0.3, samples=20, budget=0.0, max_boxes=2000)
    assert [d["d"] for d in opt.designs] == [2.5, 3.5]  # the coarse grid only
    assert opt.best_value == max(opt.values) and opt.cpu_seconds > 0
    assert opt.certificate.recheck(four_bar_symbolic)
