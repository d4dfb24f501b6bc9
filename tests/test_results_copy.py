"""Result objects copy, deepcopy and pickle (issue 18), and ``Roots`` is not a plain list.

Each object makes the round trip through ``copy.copy``, ``copy.deepcopy`` and ``pickle`` and
comes back with the same answers. An analysis travels as its mechanism and is derived again
on the other side (python-flint's ring context does not pickle; the derivation is
deterministic, so the copy's conditions and factors are equal to the original's).
"""

from __future__ import annotations

import copy
import pickle

import numpy as np
import pytest

import gasing
from gasing import paper
from gasing.singularity.factors import Factor
from gasing.singularity.solve import Roots

NAMES = ["theta1", "theta2", "d3", "theta4", "theta5"]
FIG4A_BOX = {"theta1": (-0.05, 0.05), "theta2": (-0.05, 0.05), "d3": (1.4, 1.6), "theta4": (-0.05, 0.05),
             "theta5": (-0.05, 0.05)}


def _round_trips(obj):
    return [copy.copy(obj), copy.deepcopy(obj), pickle.loads(pickle.dumps(obj))]


def _fig4b_path(an):
    b = paper.fig4_configurations(an)["b"]
    q = np.array([b[n] for n in NAMES])
    d = np.array([0.1, 0.1, 0.3, 0.1, 0.1])
    return [q - 0.37 * d, q + 0.63 * d]


def test_factor_round_trips(four_bar):
    eager = four_bar.factors[-1]
    lazy = Factor(lambda: eager.expr, eager.multiplicity, eager.kind, eager.meaning)  # built on first use
    for f in (eager, lazy):
        for g in _round_trips(f):
            assert g == eager and g.expr == eager.expr and g.in_reduced


def test_analysis_round_trips(four_bar_numeric):
    an = four_bar_numeric
    for other in _round_trips(an):
        assert other is not an and other.numeric == an.numeric
        assert other.condition == an.condition and other.factors == an.factors
        assert other.reduced == an.reduced and other.mechanism.name == an.mechanism.name


def test_an_unpickled_mechanism_with_leg_directions_derives(rrprr_numeric):
    """The ``LEG`` axis of the SPS legs survives a pickle as the one instance the engine tests."""
    from gasing.mechanism.model import LEG

    m = pickle.loads(pickle.dumps(rrprr_numeric.mechanism))
    assert m.legs[0].joints[1].axis is LEG
    assert gasing.analyze(m, numeric=True).condition == rrprr_numeric.condition


def test_roots_round_trip_and_are_not_a_plain_list(rrprr_numeric):
    roots = rrprr_numeric.solve("d3", {"theta1": 0.1, "theta2": 0.2, "theta4": 0.1, "theta5": 0.3})
    assert isinstance(roots, Roots) and len(roots) >= 1
    plain = list(roots)
    assert roots != plain and plain != roots and not roots == plain and not plain == roots
    for r in _round_trips(roots):
        assert isinstance(r, Roots) and r == roots and r.candidates == roots.candidates
        assert r.rejected == roots.rejected
    assert Roots() != [] and Roots() == Roots()


def test_twist_round_trips(rrprr_numeric):
    t = rrprr_numeric.uncontrollable_twist({"theta1": 0, "theta2": 0, "d3": 1.5, "theta4": 0, "theta5": 0})
    assert all(u == t for u in _round_trips(t))


@pytest.mark.slow
def test_path_and_crossing_round_trip(rrprr_numeric):
    result = rrprr_numeric.check_path(_fig4b_path(rrprr_numeric))
    crossing = result.crossings[0]
    for c in _round_trips(crossing):
        assert isinstance(c, type(crossing)) and tuple(c) == tuple(crossing)
        assert (c.t, c.kind, c.distance, c.verified, c.segment) == (
            crossing.t, crossing.kind, crossing.distance, crossing.verified, crossing.segment)
        assert c.twist == crossing.twist
    for r in _round_trips(result):
        assert r.status == result.status == "singular" and r.as_dict() == result.as_dict()


@pytest.mark.slow
def test_certification_round_trips(rrprr_numeric):
    cert = rrprr_numeric.certify(FIG4A_BOX, depth=5)
    for c in _round_trips(cert):
        assert c.status == cert.status and c.fractions == cert.fractions
        assert c.witnesses == cert.witnesses and c.singular == cert.singular and c.free == cert.free


def test_scan_round_trips(rrprr):
    box = {"theta1": (-0.3, 0.3), "theta2": (-0.3, 0.3), "d3": (1.0, 2.0), "theta4": (-0.3, 0.3), "theta5": (-0.3, 0.3)}
    scan = rrprr.scan({"r_b": [2.0, 2.5]}, box, samples=50)
    for s in _round_trips(scan):
        assert np.array_equal(s.min_distance, scan.min_distance) and s.rows() == scan.rows()


def _path_in_a_worker(an, path):
    return an.check_path(path)


def _scan_in_a_worker(an):
    box = {"theta1": (-0.3, 0.3), "theta2": (-0.3, 0.3), "d3": (1.0, 2.0), "theta4": (-0.3, 0.3), "theta5": (-0.3, 0.3)}
    return an.scan({"r_b": [2.0, 2.5]}, box, samples=50)


@pytest.mark.slow
def test_dask_path_and_scan_return_them(rrprr, rrprr_numeric):
    """Worker processes get the analysis pickled and send the PathCheck and the Scan back."""
    dask = pytest.importorskip("dask")
    path = _fig4b_path(rrprr_numeric)
    got_path, got_scan = dask.compute(dask.delayed(_path_in_a_worker)(rrprr_numeric, path),
                                      dask.delayed(_scan_in_a_worker)(rrprr), scheduler="processes", num_workers=2)
    here = rrprr_numeric.check_path(path)
    assert got_path.status == "singular" and got_path.as_dict() == here.as_dict()
    assert got_path.analysis.condition == rrprr_numeric.condition
    assert np.array_equal(got_scan.min_distance, _scan_in_a_worker(rrprr).min_distance)
