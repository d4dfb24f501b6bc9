"""solve() reports what it drops: every candidate root is either returned or rejected with
a reason, and the independent numpy model agrees with each verdict (the candidates are
checked here, not only what solve() kept)."""

import independent as ind
import numpy as np
import pytest

import gasing

NAMES = ("theta1", "theta2", "d3", "theta4", "theta5")


@pytest.fixture(scope="module")
def rrprr():
    return gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)


@pytest.fixture(scope="module")
def four_bar():
    return gasing.analyze(gasing.models.four_bar(), numeric=True)


def _partition(roots):
    kept = [c for c in roots]
    dropped = [c for c, _ in roots.rejected]
    return kept, dropped


def test_every_candidate_is_kept_or_rejected_with_a_reason(four_bar):
    roots = four_bar.solve("theta1")
    assert isinstance(roots, list)  # the return value stays a list
    assert len(roots.candidates) >= 2
    kept, dropped = _partition(roots)
    for c in roots.candidates:
        assert c in kept or c in dropped
    assert all(isinstance(reason, str) and reason for _, reason in roots.rejected)
    # the kept ones are singular in the independent model, the candidates all lie on the closure
    for c in roots.candidates:
        A, B, C, D = ind.four_bar_points(c["theta1"], c["theta2"])
        assert abs(np.linalg.norm(C - D) - 2.0) < 1e-9
    for c in kept:
        assert ind.wrench_gap(ind.four_bar_passive(c["theta1"], c["theta2"])) < 1e-9
        assert np.cos(c["theta1"]) == pytest.approx(-0.25, abs=1e-9)  # Fig. 1b: the crank's dead positions


def test_candidates_agree_with_the_independent_model_along_d3(rrprr):
    rng = np.random.default_rng(5)
    seen = kept_total = 0
    for angles in rng.uniform(-1, 1, size=(10, 4)):
        fixed = dict(zip(("theta1", "theta2", "theta4", "theta5"), angles))
        roots = rrprr.solve("d3", fixed)
        for c in roots.candidates:
            seen += 1
            singular = ind.rrprr_gap(*[c[n] for n in NAMES]) < 1e-8
            assert singular == (c in roots), (c, roots.rejected)
        kept_total += len(roots)
    assert seen >= 10 and kept_total >= 5

