"""The shared helpers that replaced the copies (joint dual, planar embedding, rank gap,
null support), checked against independent computations (sympy determinants, numpy)."""

import random

import numpy as np
import sympy as sp

from gasing.algebra import exterior
from gasing.algebra.space import MotionSpace
from gasing.singularity import legs, numeric, twist


def _screws(n, seed):
    rng = random.Random(seed)
    return [tuple(sp.Integer(rng.randint(-5, 5)) for _ in range(n)) for _ in range(n)]


def test_joint_dual_is_the_cofactor_identity_of_eq_13():
    for n in (3, 6):
        screws = _screws(n, n)
        d = sp.Matrix(screws).det()
        for k in range(n):
            dk = exterior.joint_dual(screws, k)
            for j, s in enumerate(screws):
                value = sum(a * b for a, b in zip(s, dk))
                # S_j · D_k = det[S_j, S_1..S_{k-1}, S_{k+1}..] : (-1)^k det for j = k, else 0
                assert value == ((-1) ** k * d if j == k else 0)
        assert legs.duals(screws) == [exterior.joint_dual(screws, k) for k in range(n)]


def test_planar_embedding_puts_omega_z_vx_vy_in_place():
    assert MotionSpace("planar").embed((1, 2, 3)) == (0, 0, 1, 2, 3, 0)
    assert MotionSpace("spatial").embed((1, 2, 3, 4, 5, 6)) == (1, 2, 3, 4, 5, 6)
    assert MotionSpace("planar").embed((7, 8, 9), sp.Integer(0)) == (0, 0, 7, 8, 9, 0)
    e = twist.embed([0.5, -1.0, 2.0], 3)
    assert isinstance(e, np.ndarray) and e.tolist() == [0.0, 0.0, 0.5, -1.0, 2.0, 0.0]
    # a planar twist (ω_z; v_x, v_y) embedded is a 3-D twist about z: ω ⟂ v, in the plane
    assert np.cross(e[:3], [0, 0, 1]).tolist() == [0, 0, 0] and e[5] == 0


def test_null_support_names_the_dependent_rows():
    rng = np.random.default_rng(3)
    a, b, c = rng.normal(size=(3, 6))
    rows = [a, b, 2 * a - 3 * b, c]
    assert numeric.null_support(rows, ["A", "B", "C", "D"]) == ["A", "B", "C"]
    assert numeric.relative_rank_gap(rows) < 1e-12
    assert numeric.relative_rank_gap([a, b, c]) > 1e-3
