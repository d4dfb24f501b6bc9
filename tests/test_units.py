"""Numeric answers do not depend on the unit of length (issue 18).

Every bundled mechanism is rebuilt in "millimetres": every length of its geometry (joint
points, translations, anchors, closure points and lengths, the centre) multiplied by 1000,
and every length variable too. At random configurations on the loop closures (the
independent model's sampler) the rank measure ``evaluate()["normalized"]``, the verdicts
(singular, leg singular, constraint singular) and ``is_singular`` are the same in both, and
so is the uncontrollable twist's pitch (a length: × 1000) where there is one.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
import sympy as sp
from independent_catalogue import MODELS

import gasing
from gasing.mechanism.model import Distance, Leg, Plane, Revolute, Translate
from gasing.singularity import numeric

SCALE = 1000


def _vec(v, lengths):
    """A geometric vector in millimetres: λ · v(length variables / λ)."""
    if v is None:
        return None
    sub = {s: s / SCALE for s in lengths}
    return tuple(sp.expand(SCALE * sp.sympify(x).xreplace(sub)) for x in v)


def _joint(j, lengths):
    return dataclasses.replace(j, point=_vec(j.point, lengths)) if j.point is not None else j


def millimetres(mech):
    """The same mechanism with every length multiplied by 1000 (parameters keep their values:
    the expressions they appear in are scaled)."""
    lengths = [v.symbol for v in mech.variables if v.kind == "length"]
    chain = []
    for el in mech.chain:
        if isinstance(el, Revolute):
            el = dataclasses.replace(el, point=_vec(el.point, lengths))
        elif isinstance(el, Translate) and el.vector is not None:
            el = dataclasses.replace(el, vector=_vec(el.vector, lengths))
        chain.append(el)
    legs = []
    for leg in mech.legs:
        assert isinstance(leg, Leg)
        legs.append(dataclasses.replace(leg, joints=tuple(_joint(j, lengths) for j in leg.joints),
                                        base_anchor=_vec(leg.base_anchor, lengths),
                                        platform_anchor=_vec(leg.platform_anchor, lengths)))
    closures = []
    for c in mech.closures:
        if isinstance(c, Distance):
            c = dataclasses.replace(c, base_point=_vec(c.base_point, lengths),
                                    platform_point=_vec(c.platform_point, lengths),
                                    length=_vec((c.length,), lengths)[0])
        elif isinstance(c, Plane):
            c = dataclasses.replace(c, base_point=_vec(c.base_point, lengths),
                                    platform_point=_vec(c.platform_point, lengths))
        else:
            pytest.skip(f"{mech.name}: an expression closure cannot be rescaled generically")
        closures.append(c)
    return dataclasses.replace(mech, chain=tuple(chain), legs=tuple(legs), closures=tuple(closures),
                               chain_dummies=tuple(_joint(j, lengths) for j in mech.chain_dummies),
                               center=_vec(mech.center, lengths))


def _same(a, b, rel=1e-12, floor=1e-15):
    """Equal to ``rel`` relative, or to ``floor`` absolute: the SVD of a matrix of unit rows
    rounds σ_min by ~1e-16 whatever its size, so a near-singular σ_min/σ_max ~ 1e-5 is only
    reproducible to ~1e-11 relative."""
    return abs(a - b) <= max(rel * max(abs(a), abs(b)), floor)


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(gasing.models.BUNDLED))
def test_metres_and_millimetres_give_the_same_answers(name):
    mech = gasing.models.bundled(name)
    an_m = gasing.analyze(mech, numeric=True)
    an_mm = gasing.analyze(millimetres(mech), numeric=True)
    lengths = {v.symbol.name for v in mech.variables if v.kind == "length"}
    model = MODELS[name]
    rng = np.random.default_rng(18)
    checked = 0
    for _ in range(6):
        q = model.sample(rng)
        cfg = dict(zip(model.names, map(float, q)))
        cfg_mm = {k: (v * SCALE if k in lengths else v) for k, v in cfg.items()}
        try:
            ev_m = an_m.evaluate(cfg)
        except gasing.errors.ConfigurationError:
            continue  # the independent chart and gasing's closures disagree at round-off: skip
        ev_mm = an_mm.evaluate(cfg_mm)
        assert _same(ev_m["normalized"], ev_mm["normalized"]), (cfg, ev_m["normalized"], ev_mm["normalized"])
        for key in ("singular", "constraint_singular", "leg_singular"):
            assert ev_m[key] == ev_mm[key], (key, cfg)
        assert an_m.is_singular(cfg) == an_mm.is_singular(cfg_mm)
        checked += 1
    assert checked >= 3


def test_the_unscaled_measure_would_change_with_the_unit(rrprr_numeric):
    """The reproduction of the issue: rrprr_3sps at one pose had 0.0198 in metres and 2.9e-5 in
    millimetres (σ_min/σ_max of the raw wrench matrix); the scale-free one agrees to 1e-12."""
    cfg = {"theta1": 0.3, "theta2": 0.4, "d3": 1.5, "theta4": -0.2, "theta5": 0.6}
    d = rrprr_numeric.derivation
    screws = rrprr_numeric.evaluator.screws(cfg)
    mm = [s * np.array([1, 1, 1, SCALE, SCALE, SCALE]) for s in screws]  # moments in mm
    mm = [np.array([r / np.linalg.norm(r[3:]) if not r[:3].any() else r for r in s]) for s in mm]  # sliders: (0; u)
    from gasing.singularity.twist import wrench_matrix

    raw = [numeric.relative_rank_gap(np.vstack([numeric.complement_basis(s[leg.indices("passive")])
                                                for leg, s in zip(d.legs, x)])) for x in (screws, mm)]
    assert not _same(raw[0], raw[1], 1e-2, 0.0)  # the raw measure moves with the unit
    gaps = [numeric.relative_rank_gap(wrench_matrix(d, x)) for x in (screws, mm)]
    assert _same(gaps[0], gaps[1])
    assert _same(gaps[0], rrprr_numeric.evaluate(cfg)["normalized"])


def test_screw_scale_is_the_largest_moment_over_direction():
    rows = np.array([[0, 0, 1, 2, 0, 0], [0, 0, 0, 0, 0, 1], [1, 0, 0, 0, 0, 3]], dtype=float)
    assert np.allclose(numeric.screw_scale([rows]), [1, 1, 1, 1 / 3, 1 / 3, 1 / 3])
    through_origin = np.array([[0, 0, 1, 0, 0, 0], [0, 0, 0, 0, 0, 1]], dtype=float)
    assert np.allclose(numeric.screw_scale([through_origin]), 1)
    planar = np.array([[1, 0, 5], [0, 1, 0]], dtype=float)  # (ω_z; v_x, v_y)
    assert np.allclose(numeric.screw_scale([planar], "planar"), [1, 1 / 5, 1 / 5])
    assert np.allclose(numeric.screw_scale([planar[:, :3]], "spherical"), 1)


def test_uncontrollable_twist_in_millimetres(rrprr_numeric):
    """Fig. 4a's configuration: the same rotation axis; its point scales with the unit."""
    an_mm = gasing.analyze(millimetres(gasing.models.rrprr_3sps()), numeric=True)
    t_m = rrprr_numeric.uncontrollable_twist({"theta1": 0, "theta2": 0, "d3": 1.5, "theta4": 0, "theta5": 0})
    t_mm = an_mm.uncontrollable_twist({"theta1": 0, "theta2": 0, "d3": 1500, "theta4": 0, "theta5": 0})
    assert t_m.kind == t_mm.kind == "rotation"
    assert np.allclose(t_m.direction, t_mm.direction, atol=1e-9)
    assert np.allclose(np.array(t_m.point) * SCALE, t_mm.point, atol=1e-6)
    assert _same(t_m.gap, t_mm.gap, 1e-6) or max(t_m.gap, t_mm.gap) < 1e-12


def test_normalized_is_the_independent_unit_free_measure(rrprr_numeric):
    """gasing's measure agrees with tests/independent.py's numpy-only one (L from the same joint
    screws: d3 ≥ 4 puts the farthest axis at the platform's spheres in both models)."""
    from independent import rrprr_scaled_gap

    rng = np.random.default_rng(3)
    for _ in range(8):
        q = np.r_[rng.uniform(-1, 1, 2), rng.uniform(4, 6), rng.uniform(-1, 1, 2)]
        cfg = dict(zip(("theta1", "theta2", "d3", "theta4", "theta5"), q))
        assert _same(rrprr_numeric.evaluate(cfg)["normalized"], rrprr_scaled_gap(*q), 1e-9)


# -- issue #18, the leftovers: the derivation's rank checks and joint rates use the same measure --

REGULAR = {"theta1": 0.3, "theta2": 0.4, "d3": 1.5, "theta4": -0.2, "theta5": 0.6}


@pytest.fixture(scope="module")
def rrprr_millimetres():
    return gasing.analyze(millimetres(gasing.models.rrprr_3sps()), numeric=True)


def _in_millimetres(rows):
    """Screw rows with lengths in mm: moments × 1000; a slider's (0; u) keeps its unit axis."""
    mm = np.asarray(rows, dtype=float) * np.array([1, 1, 1, SCALE, SCALE, SCALE])
    return np.array([r / np.linalg.norm(r[3:]) if not r[:3].any() and r[3:].any() else r for r in mm])


def test_the_derivations_rank_check_is_unit_free(rrprr_numeric):
    """derive's dependence and dummy checks (derive._gap) give the same figure in metres and in
    millimetres to 1e-12 relative; the column scaling they used before did not (a slider's
    moment column is not scaled with the revolutes')."""
    from gasing.singularity import derive

    checked = 0
    for leg, s in zip(rrprr_numeric.derivation.legs, rrprr_numeric.evaluator.screws(REGULAR)):
        for rows in (s, s[leg.indices("active", "passive")]):
            mm = _in_millimetres(rows)
            assert _same(derive._gap(rows.tolist(), "spatial"), derive._gap(mm.tolist(), "spatial"))
            checked += 1
        if leg.name == "1":  # the RRPRR leg, a slider among revolutes: the old measure moved
            def columns(m):
                return numeric.relative_rank_gap(m / np.abs(m).max(axis=0))
            assert not _same(columns(s), columns(_in_millimetres(s)), 1e-3, 0.0)
    assert checked == 8


def test_joint_rates_do_not_depend_on_the_unit(rrprr_numeric, rrprr_millimetres):
    """The same twist in mm/s: revolute rates equal to 1e-12 relative, the slider's × 1000. Near
    Fig. 4a (ε = 1e-4) the last round's joint_rates answered in metres and raised DummyInSpanError
    in millimetres (it asked the raw σ_min/σ_max of the leg's screws)."""
    twist = [0.1, 0.2, 0.3, 0.4, 0.5, 0.6]
    twist_mm = twist[:3] + [SCALE * x for x in twist[3:]]
    eps = 1e-4
    near = {"theta1": eps, "theta2": eps, "d3": 1.5, "theta4": eps, "theta5": eps}
    sliders = {"1S3", "2P", "3P", "4P"}  # the P joints (metres per second)
    for cfg, rel in ((REGULAR, 1e-12), (near, 1e-9)):
        rates = rrprr_numeric.joint_rates(cfg, twist)
        rates_mm = rrprr_millimetres.joint_rates(dict(cfg, d3=cfg["d3"] * SCALE), twist_mm)
        assert rates.keys() == rates_mm.keys()
        for leg in rates:
            assert rates[leg].keys() == rates_mm[leg].keys()
            for joint, r in rates[leg].items():
                expected = r * SCALE if joint in sliders else r
                assert _same(expected, rates_mm[leg][joint], rel, 1e-12), (cfg, leg, joint, r, rates_mm[leg][joint])


@pytest.mark.slow
def test_solve_path_and_certify_witnesses_do_not_depend_on_the_unit(rrprr_numeric, rrprr_millimetres):
    """The issue's list: solve's acceptance gap, certify's witness check and path's verification
    read the same scale-free measure: the same roots (× 1000), crossings, boxes and witnesses."""
    rng = np.random.default_rng(5)
    for angles in rng.uniform(-1, 1, size=(3, 4)):
        fixed = dict(zip(("theta1", "theta2", "theta4", "theta5"), angles))
        roots, roots_mm = rrprr_numeric.solve("d3", fixed), rrprr_millimetres.solve("d3", fixed)
        assert len(roots) == len(roots_mm) >= 1 and len(roots.candidates) == len(roots_mm.candidates)
        for r, r_mm in zip(roots, roots_mm):
            assert _same(r["d3"] * SCALE, r_mm["d3"], 1e-9)
    a, b = [0.05, 0.1, 1.2, -0.1, 0.2], [-0.05, -0.1, 1.8, 0.1, -0.2]
    path = rrprr_numeric.check_path([a, b])
    path_mm = rrprr_millimetres.check_path([[*a[:2], a[2] * SCALE, *a[3:]], [*b[:2], b[2] * SCALE, *b[3:]]])
    assert path.status == path_mm.status == "singular"
    assert [(c.kind, c.verified) for c in path.crossings] == [(c.kind, c.verified) for c in path_mm.crossings]
    assert all(_same(c.t, c_mm.t, 1e-9) for c, c_mm in zip(path.crossings, path_mm.crossings))
    box = {"theta1": (-0.05, 0.05), "theta2": (-0.05, 0.05), "d3": (1.4, 1.6), "theta4": (-0.05, 0.05),
           "theta5": (-0.05, 0.05)}
    cert = rrprr_numeric.certify(box, depth=3)
    cert_mm = rrprr_millimetres.certify(dict(box, d3=(1400, 1600)), depth=3)
    assert cert.summary() == cert_mm.summary() and cert.status == cert_mm.status
    assert len(cert.witnesses) == len(cert_mm.witnesses) >= 1
