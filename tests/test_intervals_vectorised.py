"""The vectorised interval evaluation (gasing.regions.intervals) against exact values.

A polynomial's enclosure over a box is evaluated for many boxes at once from its monomial
table (shared partial products, blocks of boxes); each must contain the polynomial's value,
computed independently in 50-digit arithmetic (mpmath), at every point looked at — with no
slack — and the floating-point values must agree with it to rounding.
"""

from fractions import Fraction

import mpmath
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from gasing.regions.intervals import CHUNK, Polynomial

DIMS = ("a", "b", "L")
KINDS = ("angle", "angle", "length")
SQRT3 = (float(np.nextafter(np.sqrt(3.0), -np.inf)), float(np.nextafter(np.sqrt(3.0), np.inf)))

# exponents over the slots cos a, sin a, cos b, sin b, L, sqrt(3)
monomial = st.tuples(*[st.integers(0, 3)] * 5, st.integers(0, 1))
coefficient = st.fractions(min_value=-20, max_value=20, max_denominator=7).filter(lambda q: q != 0)


def exact(terms, x):
    """The value at a point (a float row), in 50 digits."""
    with mpmath.workdps(50):
        a, b, L = (mpmath.mpf(float(v)) for v in x)
        gens = [mpmath.cos(a), mpmath.sin(a), mpmath.cos(b), mpmath.sin(b), L, mpmath.sqrt(3)]
        total = mpmath.mpf(0)
        for e, c in terms.items():
            t = mpmath.mpf(c.numerator) / c.denominator
            for g, k in zip(gens, e):
                t *= g ** k
            total += t
        return total


@pytest.mark.slow
@settings(max_examples=20, deadline=None)
@given(st.dictionaries(monomial, coefficient, min_size=1, max_size=40), st.integers(0, 2**32 - 1),
       st.sampled_from([0.0, 1e-6, 1e-2, 1.0]))
def test_enclosures_over_many_boxes_contain_the_exact_values(terms, seed, width):
    p = Polynomial(DIMS, KINDS, terms, [SQRT3])
    rng = np.random.default_rng(seed)
    n = 3 * CHUNK // max(len(terms), 1) + 7  # several blocks of boxes
    lo = rng.uniform(-4, 4, (n, 3))
    hi = lo + width * rng.random((n, 3))
    a, b = p.enclose(lo, hi)
    na, nb = p.natural(lo, hi)
    rows = rng.choice(n, 8, replace=False)
    for r in rows:
        for x in (lo[r], hi[r], lo[r] + rng.random(3) * (hi[r] - lo[r])):
            v = exact(p.terms, x)
            assert a[r] <= v <= b[r]
            assert na[r] <= v <= nb[r]
            assert abs(p.values(x[None])[0] - v) <= 1e-9 * (1 + float(abs(v))) * sum(abs(float(c)) for c in terms.values())
    assert np.all(a <= b) and np.all(na <= nb)


def test_the_gradient_values_are_the_derivatives():
    terms = {(2, 1, 0, 1, 1, 0): Fraction(3, 2), (0, 0, 1, 0, 2, 1): Fraction(-1, 3), (0, 0, 0, 0, 0, 0): Fraction(5)}
    p = Polynomial(DIMS, KINDS, terms, [SQRT3])
    x = np.array([[0.3, -1.1, 2.0], [2.5, 0.4, -0.7]])
    h = 1e-6
    numeric = np.stack([(p.values(x + h * np.eye(3)[i]) - p.values(x - h * np.eye(3)[i])) / (2 * h) for i in range(3)],
                       axis=1)
    assert np.allclose(p.gradient_values(x), numeric, rtol=1e-7, atol=1e-7)
