"""A mechanism the paper never saw: the 3-RPS, through the same engine (legs with two duals)."""

import independent as ind
import numpy as np
import pytest
import sympy as sp

import gasing
from gasing.singularity import verify
from gasing.singularity.factors import univariate_in

NAMES = ("theta1", "d1", "phi1", "phi2", "phi3")


@pytest.fixture(scope="module")
def rps():
    return gasing.analyze(gasing.models.three_rps(), numeric=True)


def test_structure(rps):
    assert [v.name for v in rps.variables] == list(NAMES)
    assert len(rps.closures) == 2
    legs = rps.derivation.legs
    assert all(len(leg.actuated) == 2 for leg in legs)  # driven P + one automatic dummy each
    assert [f.kind for f in rps.factors].count("essential") == 1
    assert any(f.kind == "leg" and f.expr == gasing.symbol("d1") for f in rps.factors)


@pytest.mark.slow
def test_eq15_literal_equals_scalar_times_reduced(rps):
    checked = 0
    for i, pt in enumerate(verify.rational_points(rps, 12, seed=3)):
        s, r = verify.scalar_at(rps, pt), verify.reduced_at(rps, pt)
        if s == 0 or r == 0:
            continue
        method = "galgebra" if i < 3 else "cofactor"
        assert sp.expand(verify.literal_condition(rps, pt, method) - s * r) == 0
        checked += 1
    assert checked >= 8


def test_zero_set_matches_independent_svd(rps):
    f = rps.lambdify()
    rng = np.random.default_rng(5)
    for q in rng.uniform(-0.8, 0.8, size=(30, 5)) + np.array([0, 1.8, 0, 0, 0]):
        if abs(float(f(*q))) > 1e-2:
            assert ind.wrench_gap(ind.three_rps_passive(*q)) > 1e-8
    ring = rps.derivation.ring
    d1 = gasing.symbol("d1")
    found = 0
    for q in rng.uniform(-0.8, 0.8, size=(10, 5)):
        fixed = {}
        for name, v in zip(NAMES, q):
            if name == "d1":
                continue
            fixed[list(ring.gen_symbols).index(sp.Symbol(f"cos_{name}"))] = np.cos(v)
            fixed[list(ring.gen_symbols).index(sp.Symbol(f"sin_{name}"))] = np.sin(v)
        for k in ring.radicals:
            fixed[list(ring.gen_symbols).index(sp.Symbol(f"sqrt_{k}"))] = np.sqrt(k)
        for root in univariate_in(ring, rps.condition_element, d1, fixed):
            cfg = dict(zip(NAMES, q))
            cfg["d1"] = root
            assert ind.wrench_gap(ind.three_rps_passive(*[cfg[n] for n in NAMES])) < 1e-8
            found += 1
    assert found >= 5


@pytest.mark.slow
def test_constraint_wrenches_are_forces_through_the_spheres_parallel_to_the_R_axes(rps):
    """Each RPS leg's constraint wrench (dual of its dummy) is that force, whatever the dummy."""
    modes = rps.assemble({"theta1": -0.5, "d1": 2.0, "phi3": 0.1})
    assert modes
    cfg = modes[0]
    closure = rps.lambdify("closure")
    assert np.max(np.abs(closure(*[cfg[n] for n in NAMES]))) < 1e-9
    for leg in ("2", "3"):
        (w,) = rps.wrenches_of_constraint(leg).values()
        subs = {rps.symbol(k): v for k, v in cfg.items()}
        w = np.array([complex(sp.sympify(x).subs(subs)).real for x in w])
        j = int(leg) - 1
        a = np.array([-np.sin(ind.RPS_ALPHAS[j]), np.cos(ind.RPS_ALPHAS[j]), 0.0])
        assert np.allclose(np.cross(w[:3], a), 0, atol=1e-9 * np.linalg.norm(w))
        screws = rps.screws_at(cfg)[leg]
        for name, s in screws.items():
            if "Sd" not in name:
                assert abs(s[:3] @ w[3:] + s[3:] @ w[:3]) < 1e-9 * np.linalg.norm(w)


@pytest.mark.slow
def test_assembly_is_the_same_in_millimetres():
    # the 3-RPS scaled by 1000 (mm instead of m) is the same mechanism: the same assembly
    # modes in the angles (Newton's thresholds are relative to each closure's size)
    unit = gasing.analyze(gasing.models.three_rps(), numeric=True)
    mm_mech = gasing.models.three_rps().with_parameters(r_b=2000, r_p=1000)
    mm = gasing.analyze(mm_mech, numeric=True)
    modes = unit.assemble({"theta1": -0.5, "d1": 2.0, "phi3": 0.1})
    mm_modes = mm.assemble({"theta1": -0.5, "d1": 2000.0, "phi3": 0.1})
    assert modes and len(mm_modes) == len(modes)
    for a, b in zip(modes, mm_modes):
        assert np.isclose(a["phi1"], b["phi1"], atol=1e-9) and np.isclose(a["phi2"], b["phi2"], atol=1e-9)
