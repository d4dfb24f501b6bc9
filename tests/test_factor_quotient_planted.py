"""Complete factorisation in the quotient ring, tested with products planted on purpose (issue 18).

The quotient ring Q[cos θ, sin θ]/(cos² + sin² - 1) is not a unique factorisation domain, and its
normal form (linear in each cosine) hides products: a square P² of a trigonometric polynomial may
come out of the polynomial ring as two irreducible factors that never change sign, e.g.
P = (1 + sin θ)·A + cos θ·B gives P² = (1 + sin θ)·((1 + sin θ)A² + 2 cos θ AB + (1 - sin θ)B²).
What must hold whatever P is: the factors multiply back to the element exactly, and the square
of anything factors with every multiplicity even (it is a square).
"""

from __future__ import annotations

import random

import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gasing
from gasing.algebra import budget
from gasing.singularity.factors import factor_normal_form, hidden_squares, normalise, quotient_factors


@pytest.fixture(scope="module")
def four_bar_ring():
    """The symbolic four-bar's ring: angles θ1, θ2 and the parameters a, d."""
    an = gasing.analyze(gasing.models.four_bar())
    ring = an.derivation.ring
    th1, th2 = an.variables
    c1, s1, c2, s2 = (ring.from_expr(f(v)) for v in (th1, th2) for f in (sp.cos, sp.sin))
    a, d = (ring.from_expr(an.symbol(n)) for n in ("a", "d"))
    return ring, (c1, s1, c2, s2, a, d)


def _back(ring, p):
    """factor_normal_form's factors {normalised factor: multiplicity}; their product is p exactly."""
    const, pairs = factor_normal_form(ring, p)
    product = ring.one * const
    for f, m in pairs:
        product = ring.reduce(product * f**m)
    assert product == p
    out: dict = {}
    for f, m in pairs:
        key = normalise(ring, f)
        out[key] = out.get(key, 0) + m
    return out


def _combination(ring, pool, coeffs):
    f = ring.zero
    for g, k in zip(pool, coeffs):
        f = f + g * k
    return ring.reduce(f)


coefficients = st.lists(st.integers(-3, 3), min_size=5, max_size=5)


@settings(max_examples=8, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(ca=coefficients, cb=coefficients)
def test_a_square_hidden_across_two_factors_comes_back_as_a_square(four_bar_ring, ca, cb):
    """P = (1 + s1) A + c1 B vanishes at θ1 = -π/2; P² is (1 + s1) times a factor in the
    polynomial ring, each never negative; the factorisation gives P's factors, squared."""
    ring, (c1, s1, c2, s2, a, d) = four_bar_ring
    pool = [ring.one, c2, s2, a, d]
    A, B = _combination(ring, pool, ca), _combination(ring, pool, cb)
    P = ring.reduce((ring.one + s1) * A + c1 * B)
    if P.is_ground:
        return
    got = _back(ring, ring.reduce(P * P))
    assert all(m % 2 == 0 for m in got.values()), got
    # and P itself comes back with each factor once as often
    mine = _back(ring, P)
    assert {f: 2 * m for f, m in mine.items()} == got


def test_the_wrists_shape_one_plus_sin_times_a_half_angle_square(four_bar_ring):
    """(1 + s1)·Q with Q = (1 + s1)a² + 2 c1 a d + (1 - s1) d²: not a square in the polynomial ring
    (two irreducible factors), but ((1 + s1) a + c1 d)² in the quotient ring."""
    ring, (c1, s1, c2, s2, a, d) = four_bar_ring
    Q = ring.reduce((ring.one + s1) * a * a + c1 * a * d * 2 + (ring.one - s1) * d * d)
    p = ring.reduce((ring.one + s1) * Q)
    assert len(p.p.factor()[1]) == 2  # the polynomial ring's factorisation: (1 + s1) and Q
    P = ring.reduce((ring.one + s1) * a + c1 * d)
    assert _back(ring, p) == {normalise(ring, P): 2}
    # hidden_squares alone pairs the two factors
    const, out = hidden_squares(ring, [(ring.one + s1, 1), (Q, 1)])
    assert [(normalise(ring, f), m) for f, m in out] == [(normalise(ring, P), 2)]


def test_cos_squared_is_cos_twice_not_one_minus_sin_times_one_plus_sin(four_bar_ring):
    ring, (c1, s1, c2, s2, a, d) = four_bar_ring
    p = ring.reduce((ring.one - s1) * (ring.one + s1) * (a * s2 + d))
    assert _back(ring, p) == {normalise(ring, c1): 2, normalise(ring, a * s2 + d): 1}


@pytest.mark.parametrize("seed", range(8))
def test_repeated_and_hidden_factors_come_back_with_their_multiplicities(four_bar_ring, seed):
    """Random irreducible factors, some hidden squares (P² with P of odd half-angle degree),
    multiplied with random multiplicities: the multiplicities come back."""
    ring, (c1, s1, c2, s2, a, d) = four_bar_ring
    rng = random.Random(seed)
    pool = [ring.one, c1, s1, c2, s2, a, d, c1 * s2, s1 * c2, a * c1, d * s2]
    planted: dict = {}
    product = ring.one
    while len(planted) < rng.randint(2, 3):
        f = _combination(ring, rng.sample(pool, 3), [rng.choice([-3, -2, -1, 1, 2, 3]) for _ in range(3)])
        if f.is_ground or len(_back(ring, f)) != 1 or next(iter(_back(ring, f).values())) != 1:
            continue  # irreducible in the quotient ring
        m = rng.randint(1, 3)
        planted[normalise(ring, f)] = planted.get(normalise(ring, f), 0) + m
        product = ring.reduce(product * f**m)
    assert _back(ring, product) == planted


@pytest.fixture(scope="module")
def radical_ring(rrprr_numeric):
    """The 5-dof manipulator's ring (√3 among its generators) and cos/sin of θ1, θ2 and √3."""
    ring = rrprr_numeric.derivation.ring
    th1, th2 = rrprr_numeric.variables[:2]
    c1, s1, c2, s2 = (ring.from_expr(f(v)) for v in (th1, th2) for f in (sp.cos, sp.sin))
    return ring, (c1, s1, c2, s2, ring.from_expr(sp.sqrt(3)))


def test_a_square_with_a_radical(radical_ring):
    """(√3 cos θ1 + sin θ1 + cos θ2)²: its normal form has r = √3 to the first power only (r² = 3
    folded in), so it is no polynomial square in r; it comes back as a square."""
    ring, (c1, s1, c2, s2, r) = radical_ring
    P = ring.reduce(r * c1 + s1 + c2)
    got = _back(ring, ring.reduce(P * P))
    assert got == {normalise(ring, P): 2}
    # any multiple of P by a unit of the layout (√3 is one) is as good a root: the square is the same
    P3 = ring.reduce(r * P + P * 2)
    ((f, m),) = _back(ring, ring.reduce(P3 * P3)).items()
    assert m == 2 and normalise(ring, ring.reduce(f * f)) == normalise(ring, ring.reduce(P3 * P3))


def test_a_hidden_square_with_a_radical(radical_ring):
    """P = (1 + s1)·√3 + c1·(s2 - 1)·... with the radical: P² splits as (1 + s1) times a factor;
    it comes back as P squared."""
    ring, (c1, s1, c2, s2, r) = radical_ring
    P = ring.reduce((ring.one + s1) * (r + s2) + c1 * (ring.one - r * c2))
    got = _back(ring, ring.reduce(P * P))
    assert all(m % 2 == 0 for m in got.values()), got


@settings(max_examples=10, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(co=st.lists(st.integers(-2, 2), min_size=12, max_size=12))
def test_hidden_squares_over_the_radicals(radical_ring, co):
    """P = (1 + s1)(A + √3 B) + c1 (C + √3 D), A-D from {1, c2, s2}: P² factors with every
    multiplicity even, and the factors multiply back exactly."""
    ring, (c1, s1, c2, s2, r) = radical_ring
    pool = [ring.one, c2, s2]
    A, B, C, D = (_combination(ring, pool, co[3 * i:3 * i + 3]) for i in range(4))
    P = ring.reduce((ring.one + s1) * (A + r * B) + c1 * (C + r * D))
    if P.is_ground:
        return
    got = _back(ring, ring.reduce(P * P))
    assert all(m % 2 == 0 for m in got.values()), got


@pytest.mark.slow
def test_a_product_beyond_the_old_1500_term_skip_is_factored(four_bar_ring):
    """P³ F, 2,772 terms (more than the 1,500 that skipped the quotient step), P = (1 + s1) F + c1 G
    vanishing at θ1 = -π/2 (its cube splits as (1 + s1) times factors that hide P): within the
    budget it is factored completely, P with multiplicity 3."""
    ring, (c1, s1, c2, s2, a, d) = four_bar_ring
    rng = random.Random(3)
    pool = [ring.one, c1, s1, c2, s2, a, d, c1 * s2, s1 * c2, a * c1, d * s2, a * d, a * a * s2, d * d * c1]
    F = _combination(ring, pool, [rng.choice([-2, -1, 1, 2]) for _ in pool])
    G = _combination(ring, pool[::-1], [rng.choice([-3, -1, 1, 3]) for _ in pool])
    P = ring.reduce((ring.one + s1) * F + c1 * G)
    p = ring.reduce(ring.reduce(P * P) * ring.reduce(P * F))
    assert 1500 < len(p) <= budget.FACTOR_TERMS
    assert _back(ring, p) == {normalise(ring, P): 3, **_back(ring, F)}


def test_beyond_the_budget_the_polynomial_factorisation_is_kept(four_bar_ring, monkeypatch):
    """Past the factoring budget quotient_factors declines (None) and the element keeps its
    polynomial-ring factors, which still multiply back exactly."""
    ring, (c1, s1, c2, s2, a, d) = four_bar_ring
    P = ring.reduce((ring.one + s1) * a + c1 * d)
    p = ring.reduce(P * P * (a * s2 + d))
    monkeypatch.setattr(budget, "FACTOR_TERMS", 3)
    assert quotient_factors(ring, p) is None
    got = _back(ring, p)
    assert normalise(ring, P) not in got  # the square stays hidden: the budget said no
    monkeypatch.undo()
    assert _back(ring, p)[normalise(ring, P)] == 2


def test_factoring_affordable_says_no_past_the_terms_and_the_half_angle_terms():
    assert budget.factoring_affordable(10)
    assert not budget.factoring_affordable(budget.FACTOR_TERMS + 1)
    assert not budget.factoring_affordable(10, half_angle_terms=budget.HALF_ANGLE_TERMS + 1)
