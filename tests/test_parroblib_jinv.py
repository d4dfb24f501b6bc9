"""parroblib's Maple inverse Jacobians (``*_Jinv.m``, unmodified parroblib files read as data)
against gasing, beyond the planar 2T1R ones of test_parroblib.py: the input mapping of
gasing.importers.parroblib_jinv and the comparison of tests/jinv_support.py on a seeded sample,
one robot per class and per coupling-method family (the full run over every robot is
benchmarks/parroblib_maple.py)."""

from __future__ import annotations

import math
from pathlib import Path

import jinv_support
import numpy as np
import pytest

from gasing.errors import SpecError
from gasing.importers import maple, parroblib, parroblib_jinv

DATA = Path(__file__).parent / "data" / "parroblib"
PAR = DATA / "robsynth-parroblib"


def _path(name: str) -> Path:
    path = jinv_support.jinv_path(DATA, name)
    assert path is not None, name
    return path


# -- the mapping, without assembling (fast) -----------------------------------------------------------
def test_documented_shapes_and_vectors():
    p = _path("P6RRRRRR10V3G1P4A1")
    assert parroblib_jinv.documented_shape(p, "qJ") == (3, 6)
    assert parroblib_jinv.documented_shape(p, "koppelP") == (6, 3)
    assert parroblib_jinv.documented_shape(p, "xP") == (6, 1)
    assert maple.documented_vector(p, "pkin") == ("a2", "a3", "a4", "alpha2", "alpha3", "alpha4", "d1", "d2", "d3",
                                                 "d4")
    with pytest.raises(SpecError, match="no shape for nothing"):
        parroblib_jinv.documented_shape(p, "nothing")


@pytest.mark.slow
def test_leg_frames_follow_the_base_coupling_conventions():
    """XYZ Euler angles of align_base_coupling: they recompose to the rotation of the method
    (G4: Rz(π/2 + β) Rx(-30°)), and the entries the Maple code does not read are the fixed ones."""
    robot = parroblib.read_robot("P3PRRRR8V2G4P2A1", DATA)
    built = parroblib.build(robot, seed="P3PRRRR8V2G4P2A1#1", short_links=True)
    frames = parroblib_jinv.leg_frames(built)
    for i, (a, b, c) in enumerate(frames):
        beta = 2 * math.pi * i / 3
        R = np.array(parroblib.euler_xyz(a, b, c).evalf(), dtype=float)
        want = np.array((parroblib.rotation_z(math.cos(math.pi / 2 + beta), math.sin(math.pi / 2 + beta))
                         * parroblib.rotation_x(math.cos(-math.pi / 6), math.sin(-math.pi / 6))).evalf(), dtype=float)
        assert np.allclose(R, want, atol=1e-12)
    g2 = parroblib_jinv.leg_frames(parroblib.build(parroblib.read_robot("P3RRRRR1V1G2P2A1", DATA)))
    assert np.allclose(g2[:, 0], -math.pi / 2) and np.allclose(g2[:, 2], -math.pi / 2)
    assert np.allclose(g2[:, 1], [0, -2 * math.pi / 3, -4 * math.pi / 3])


@pytest.mark.slow
def test_pair_coupling_points_and_parameters():
    built = parroblib.build(parroblib.read_robot("P6RRRRRR10V3G1P4A1", DATA))
    k = parroblib_jinv.coupling_points(built)
    r = float(built.lengths["platform_radius"])
    assert k.shape == (6, 3) and np.allclose(k[:, 2], 0)
    assert np.allclose(np.linalg.norm(k[0] - k[1]), r / 2)  # the pair distance: radius / 2
    assert np.allclose((k[0] + k[1]) / 2, [r, 0, 0])
    names = maple.documented_vector(_path("P6RRRRRR10V3G1P4A1"), "pkin")
    pkin = parroblib_jinv.parameter_values(built, names)
    assert pkin[names.index("a2")] == float(built.lengths["a2"])
    with pytest.raises(SpecError, match="not a parameter of chain"):
        parroblib_jinv.parameter_values(built, ("a9",))


# -- Maple's matrix equals gasing's actuated rates (one configuration each) ---------------------------
@pytest.mark.slow
@pytest.mark.parametrize("name", ["P3RRR1G1P1A1", "P3RRRRR1V1G2P2A1"])
def test_maple_matrix_is_gasings_actuated_rates(name):
    """At one assembled configuration, every entry of Maple's Jinv equals the actuated joint rate
    gasing's leg screws need for that unit platform velocity (relative 1e-9)."""
    import random

    from gasing.batch import assemble_random
    from gasing.singularity.architecture import _Model

    built = parroblib.build(parroblib.read_robot(name, DATA))
    model = _Model(built.mechanism)
    v = assemble_random(model, random.Random("jinv-matrix"))
    assert v is not None
    cfg = model.point(v)
    J = np.asarray(maple.read_function(_path(name)).evaluate(**parroblib_jinv.inputs(built, _path(name), cfg)))
    G, resid = jinv_support.gasing_jinv(model, v, built, cfg)
    assert resid < 1e-9
    assert np.max(np.abs(J - G)) < 1e-9 * np.max(np.abs(G))
    # a wrong convention is seen: legFrame's free angle off by 0.1 changes the matrix
    wrong = parroblib_jinv.inputs(built, _path(name), cfg)
    wrong["legFrame"] = wrong["legFrame"] + 0.1
    J2 = np.asarray(maple.read_function(_path(name)).evaluate(**wrong))
    assert np.max(np.abs(J2 - G)) > 1e-3 * np.max(np.abs(G))


# -- the seeded sample: one robot per class and coupling family (slow) --------------------------------
#: (robot, configurations of each kind): 2T1R G1P1; 3T0R G3P3, G4 (cone: every legFrame entry
#: read) and G1 (all first axes vertical: constraint-singular everywhere, turning about z, which
#: Jinv does not see); 3T1R G3P1 and G2P1; 3T3R G1 with paired platform points P4.
SAMPLE = [("P3RRR1G1P1A2", 10), ("P3RPRRR12V1G3P3A1", 10), ("P3PRRRR8V2G4P2A1", 10), ("P3RRRRR1V1G1P1A2", 6),
          ("P4PRRRR1G3P1A1", 10), ("P4PRRRR8V1G2P1A1", 10), ("P6RRRRRR10V3G1P4A1", 3)]


@pytest.mark.slow
@pytest.mark.parametrize("name,want", SAMPLE)
def test_maple_inverse_jacobian_is_singular_exactly_where_gasing_is(name, want):
    r = jinv_support.compare(name, DATA, want=want, budget=600)
    assert not r.disagreements, r.disagreements[:3]
    assert not r.skipped, r.skipped
    assert r.singular >= want and r.regular + r.constraint_only >= want, r
    assert r.mismatch < 1e-9, r.mismatch
    if name == "P3RRRRR1V1G1P1A2":  # constraint-singular everywhere; Jinv regular there
        assert r.regular == 0 and r.constraint_only >= want and r.constraint_jinv_singular == 0, r


@pytest.mark.slow
def test_the_derived_condition_agrees_too():
    """P3RPRRR12V1G3P3A1 derives in ~5 s: at every compared configuration gasing's closed-form
    condition (an.evaluate) says singular exactly where the numeric ranks and Maple do."""
    r = jinv_support.compare("P3RPRRR12V1G3P3A1", DATA, want=10, budget=600, derive=True)
    assert not r.disagreements, r.disagreements[:3]
    assert r.derived_checked >= 20 and r.singular >= 10 and r.regular + r.constraint_only >= 10, r
