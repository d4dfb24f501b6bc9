"""G6 algebra: the coordinate fast path agrees with galgebra (Eqs. 10-14)."""

import itertools

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from gasing.algebra import exterior, g6
from gasing.algebra._galgebra import g6 as build
from gasing.singularity.legs import duals, jacobi_sign, joint_rates

small = st.integers(min_value=-4, max_value=4).map(sp.Integer)
vec6 = st.tuples(*[small] * 6)


def test_pseudoscalar_squares_to_minus_one():
    A = build()
    assert (A.I6 * A.I6).scalar() == -1
    assert (A.I6 * A.I6_inv).scalar() == 1


@given(st.lists(vec6, min_size=5, max_size=5))
@settings(max_examples=25, deadline=None)
@pytest.mark.slow
def test_cofactor_vector_is_the_dual_of_eq13(vs):
    dual = g6.coordinates(g6.dual(g6.wedge(*[g6.vector(v) for v in vs])))
    assert dual == exterior.cofactor_vector(vs)
    # x · D = det[x, v1, ..., v5]
    x = (1, -2, 3, 0, 5, 1)
    assert exterior.dot(x, dual) == exterior.det([list(x)] + [list(v) for v in vs])


@given(st.integers(min_value=1, max_value=5), st.lists(vec6, min_size=5, max_size=5))
@settings(max_examples=25, deadline=None)
@pytest.mark.slow
def test_complement_matches_galgebra_for_every_grade(k, vs):
    vs = vs[:k]
    blade = g6.wedge(*[g6.vector(v) for v in vs])
    expected = g6.blade_coefficients(g6.dual(blade), 6 - k)
    got = exterior.complement(exterior.wedge_vectors(vs), 6)
    got = {tuple(i + 1 for i in key): v for key, v in got.items() if v}
    assert got == expected


@given(st.lists(vec6, min_size=4, max_size=4))
@settings(max_examples=20, deadline=None)
@pytest.mark.slow
def test_coordinate_wedge_matches_galgebra(vs):
    a = exterior.wedge_vectors(vs[:2])
    b = exterior.wedge_vectors(vs[2:])
    got = {tuple(i + 1 for i in k): v for k, v in exterior.wedge(a, b).items()}
    assert got == g6.blade_coefficients(g6.wedge(*[g6.vector(v) for v in vs]), 4)


@given(vec6, vec6)
@settings(max_examples=20, deadline=None)
def test_reciprocal_product_is_inner_with_polar(s, w):
    S, W = g6.vector(s), g6.vector(w)
    expected = sum(a * b for a, b in zip(s[:3], w[3:])) + sum(a * b for a, b in zip(s[3:], w[:3]))
    assert g6.reciprocal(S, W) == expected == g6.inner(S, g6.polar(W))


@given(st.lists(vec6, min_size=6, max_size=6))
@settings(max_examples=20, deadline=None)
@pytest.mark.slow
def test_polar_of_a_dual_is_a_reciprocal_wrench_eq14(vs):
    ds = duals(vs)
    det = exterior.det([list(v) for v in vs])
    for k, d in enumerate(ds):
        R = g6.polar(g6.vector(d))
        for i, s in enumerate(vs):
            expected = (-1) ** k * det if i == k else 0
            assert g6.reciprocal(g6.vector(s), R) == expected


@given(st.lists(vec6, min_size=6, max_size=6), vec6)
@settings(max_examples=15, deadline=None)
def test_joint_rates_reproduce_the_twist_eq14(vs, rates):
    if exterior.det([list(v) for v in vs]) == 0:
        return
    twist = [sum(r * v[i] for r, v in zip(rates, vs)) for i in range(6)]
    assert joint_rates(vs, twist) == list(rates)


@given(st.lists(vec6, min_size=6, max_size=6), st.sets(st.integers(0, 5), min_size=1, max_size=4))
@settings(max_examples=30, deadline=None)
@pytest.mark.slow
def test_jacobi_wedge_of_duals_eq18_eq26(vs, K):
    """D_K = σ det(S)^(|K|-1) (∧ S_rest) I^{-1}, checked with galgebra."""
    K = sorted(K)
    ds = duals(vs)
    lhs = g6.wedge(*[g6.vector(ds[k]) for k in K])
    rest = [g6.vector(v) for i, v in enumerate(vs) if i not in K]
    rhs_blade = g6.dual(g6.wedge(*rest)) if rest else g6.dual(g6.vector([0] * 6) + 1)
    det = exterior.det([list(v) for v in vs])
    sigma = jacobi_sign(6, K)
    rhs = sigma * det ** (len(K) - 1) * rhs_blade
    assert g6.blade_coefficients(lhs, len(K)) == g6.blade_coefficients(rhs, len(K))


@given(st.integers(2, 4), st.lists(vec6, min_size=4, max_size=4))
@settings(max_examples=20, deadline=None)
@pytest.mark.slow
def test_factor_blade_reproduces_the_blade(k, vs):
    blade = g6.wedge(*[g6.vector(v) for v in vs[:k]])
    if not g6.blade_coefficients(blade, k):
        return
    factors = g6.factor_blade(blade, k)
    assert g6.blade_coefficients(g6.wedge(*factors), k) == {
        key: sp.nsimplify(v) for key, v in g6.blade_coefficients(blade, k).items()
    }


def test_restricting_subspace_is_e126():
    assert g6.blade_coefficients(g6.restricting_subspace(), 3) == {(1, 2, 6): 1}


def test_permutation_sign():
    for p in itertools.permutations(range(4)):
        assert exterior.permutation_sign(p) == sp.combinatorics.Permutation(list(p)).signature()
