"""Factoring in the quotient ring cos² + sin² = 1, where the normal form hides products (issue 18).

Products are planted on purpose: known factors multiplied in the ring, normal-formed (so a
square like (c + s)² becomes the irreducible-looking polynomial 1 + 2cs), then factored; the
factors come back with their multiplicities, and the product of what comes back is the
element exactly.
"""

from __future__ import annotations

import random

import pytest
import sympy as sp

import gasing
from gasing.singularity.factors import factor_normal_form, normalise, quotient_factors


@pytest.fixture(scope="module")
def ring_and_gens(four_bar):
    """The symbolic four-bar's ring: angles θ1, θ2 and the parameters a, b, c, d."""
    ring = four_bar.derivation.ring
    th1, th2 = four_bar.variables
    c1, s1, c2, s2 = (ring.from_expr(f(v)) for v in (th1, th2) for f in (sp.cos, sp.sin))
    a, d = (ring.from_expr(four_bar.symbol(n)) for n in ("a", "d"))
    return ring, (c1, s1, c2, s2, a, d)


def _factors_back(ring, p):
    const, pairs = factor_normal_form(ring, p)
    product = ring.one * const
    for f, m in pairs:
        product = ring.reduce(product * f**m)
    assert product == p  # what comes back multiplies to the element, exactly
    return {normalise(ring, f): m for f, m in pairs}


def test_a_square_hidden_by_the_normal_form(ring_and_gens):
    ring, (c1, s1, c2, s2, a, d) = ring_and_gens
    g = c1 + s1
    p = ring.reduce(g * g)
    assert len(p.p.factor()[1]) == 1  # 1 + 2cs: irreducible as a polynomial
    assert _factors_back(ring, p) == {normalise(ring, g): 2}


def test_difference_of_squares_and_a_root_at_pi(ring_and_gens):
    ring, (c1, s1, c2, s2, a, d) = ring_and_gens
    got = _factors_back(ring, ring.reduce((c1 + s1) * (c1 - s1)))  # = 1 - 2 s²
    assert got == {normalise(ring, c1 + s1): 1, normalise(ring, c1 - s1): 1}
    got = _factors_back(ring, ring.reduce((ring.one + c2) ** 2 * (a * s1 - d)))
    assert got == {normalise(ring, ring.one + c2): 2, normalise(ring, a * s1 - d): 1}


def _random_factor(ring, gens, rng):
    c1, s1, c2, s2, a, d = gens
    pool = [ring.one, c1, s1, c2, s2, a, d, c1 * s2, s1 * c2, a * c1, d * s2]
    while True:
        f = ring.zero
        for g in rng.sample(pool, 3):
            f = f + g * rng.choice([-3, -2, -1, 1, 2, 3])
        f = ring.reduce(f)
        if not f.is_ground and quotient_factors(ring, f) is None and len(factor_normal_form(ring, f)[1]) == 1:
            return f  # irreducible, in the polynomial ring and in the quotient ring


@pytest.mark.parametrize("seed", range(12))
def test_planted_products_come_back_with_their_multiplicities(ring_and_gens, seed):
    ring, gens = ring_and_gens
    rng = random.Random(seed)
    planted: dict = {}
    product = ring.one
    for _ in range(rng.randint(2, 3)):
        f = _random_factor(ring, gens, rng)
        m = rng.randint(1, 3)
        key = normalise(ring, f)
        planted[key] = planted.get(key, 0) + m
        product = ring.reduce(product * f**m)
    got = _factors_back(ring, product)
    assert got == planted


def test_the_analysis_lists_a_planted_square():
    """The four-bar's essential condition times a planted square (c1 + s1)²: both come back,
    the square as multiplicity 2."""
    an = gasing.analyze(gasing.models.four_bar(), numeric=True)
    ring = an.derivation.ring
    th1 = an.variables[0]
    c1, s1 = ring.from_expr(sp.cos(th1)), ring.from_expr(sp.sin(th1))
    p = ring.reduce(an.condition_element * (c1 + s1) ** 2)
    got = _factors_back(ring, p)
    assert got[normalise(ring, c1 + s1)] == 2 and got[normalise(ring, an.condition_element)] == 1
