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


def test_division_over_the_radicals(rrprr_numeric):
    """A factor with √3 in it, hidden in a product the normal form expands (r² = 3 folded in):
    found by dividing with its conjugate's help; a non-factor is not."""
    from gasing.singularity.factors import divide_in_quotient

    ring = rrprr_numeric.derivation.ring
    th1, th2 = rrprr_numeric.variables[:2]
    c1, s1, c2, s2 = (ring.from_expr(f(v)) for v in (th1, th2) for f in (sp.cos, sp.sin))
    r = ring.from_expr(sp.sqrt(3))
    g, h = ring.reduce(r * c1 + s2 + 1), ring.reduce(c2 - r * s1 * c1)
    f = ring.reduce(g * h * g)
    q = divide_in_quotient(ring, f, g)
    assert q is not None and ring.reduce(q * g) == f
    assert ring.reduce(divide_in_quotient(ring, q, g) * g) == q
    assert divide_in_quotient(ring, h, g) is None


@pytest.mark.slow
def test_three_ruu_actuation_and_constraint_singularities_apart():
    """The 3-RUU's 604-term essential condition was one factor; in the quotient ring (with √3)
    it is Eq. (22)'s single polynomial (a constraint singularity) times a 34-term one."""
    from pathlib import Path

    an = gasing.analyze(gasing.read_spec(Path(__file__).parent / "specs" / "three_ruu.toml").mechanism)
    ring = an.derivation.ring
    ess = an.essential_factors
    assert len(ess) == 2 and len(an.condition_element) == 604
    constraint = normalise(ring, an.report.constraint_elements[0])
    polys = [normalise(ring, ring.from_expr(f.expr)) for f in ess]
    assert constraint in polys
    assert "constraint singularity" in ess[polys.index(constraint)].meaning
    product = ring.one
    for p, f in zip(polys, ess):
        product = ring.reduce(product * p**f.multiplicity)
    assert normalise(ring, product) == normalise(ring, an.condition_element)
