"""The polynomial ring and its normal form (docs/design.md §3)."""

import math

import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from gasing.algebra.ring import TrigRing, radicals_in, unit_circle_point

th1, th2, d = sp.symbols("theta1 theta2 d", real=True)
a = sp.Symbol("a", real=True)
R = TrigRing([th1, th2], [d], [a], [3])
c1, s1 = R.cos[th1], R.sin[th1]


def test_normal_form_has_no_cos_squared():
    p = R.reduce(c1**4 + c1**2 * s1 + R.radical[3] ** 3)
    for monom in p.itermonoms():
        assert monom[0] <= 1  # cos θ1
        assert monom[-1] <= 1  # sqrt(3)
    assert p == R.reduce(p)  # idempotent


@given(st.fractions(min_value=-4, max_value=4, max_denominator=9))
@settings(max_examples=30, deadline=None)
def test_normal_form_keeps_values_on_the_circle(t):
    c, s = unit_circle_point(sp.Rational(t))
    assert c**2 + s**2 == 1
    p = (c1 + 2 * s1) ** 5 - c1**3 * R.gen[d]
    q = R.reduce(p)
    vals = {R.cos[th1]: c, R.sin[th1]: s, R.cos[th2]: 0, R.sin[th2]: 1, R.gen[d]: 2, R.gen[a]: 3, R.radical[3]: 0}
    at = lambda x: x.evaluate(list(vals.items()))  # noqa: E731
    assert at(p) == at(q)


def test_from_expr_expands_sums_of_angles():
    p = R.from_expr(sp.cos(th1 + th2) * a + sp.sqrt(3) / 2)
    expr = R.to_expr(p)
    assert sp.simplify(expr - (a * sp.cos(th1 + th2) + sp.sqrt(3) / 2)) == 0


def test_from_expr_rejects_non_polynomials():
    import pytest

    with pytest.raises(ValueError, match="not a polynomial"):
        R.from_expr(sp.tan(th1))
    with pytest.raises(ValueError, match="not a polynomial"):
        R.from_expr(1 / d)


def test_radicals_found():
    assert radicals_in([sp.sqrt(3) / 2, sp.cos(sp.pi * 7 / 6), 1 + sp.sqrt(2)]) == (2, 3)


def test_cosine_quotient_divides_by_the_cosine_the_normal_form_hides():
    # cos θ1 (cos θ1 + d sin θ2) has the normal form 1 - sin² θ1 + d cos θ1 sin θ2: cos θ1
    # divides it only in the quotient ring, and the quotient times cos θ1 gives it back
    ic, is_ = R.trig_pairs[0]
    q0 = c1 + R.gen[d] * R.sin[th2]
    p = R.reduce(c1 * q0)
    assert p.degree(c1) == 1 and p.coeff_wrt(c1, 0)  # not a polynomial multiple of c1
    q = R.cosine_quotient(p, ic, is_)
    assert q is not None and R.reduce(c1 * q) == p and q == R.reduce(q0)
    # no cosine factor: sin θ1 + 2, and cos θ2 (a different angle's cosine)
    assert R.cosine_quotient(R.reduce(s1 + 2), ic, is_) is None
    assert R.cosine_quotient(R.cos[th2], ic, is_) is None


def test_generator_kinds_follow_the_generators():
    kinds = R.generator_kinds()
    assert [kinds[i] for i in range(R.ngens)] == [
        ("angle", th1), ("angle", th1), ("angle", th2), ("angle", th2), ("length", d), ("param", a), ("radical", 3)
    ]
    assert R.cos[th2] == R.gens[2] and R.gen[a] == R.gens[5] and R.radical[3] == R.gens[6]


# -- radicals that depend on each other: a basis of products of prime radicals (#18) ----------

_RADICANDS = st.integers(min_value=1, max_value=60)
_TERM = st.tuples(st.integers(min_value=-5, max_value=5), st.lists(_RADICANDS, min_size=0, max_size=3))


def _value(terms):
    """Σ c Π √k to 60 digits, computed from the integers alone (mpmath, not the ring, not sympy)."""
    import mpmath

    with mpmath.workdps(60):
        return sum((c * mpmath.fprod(mpmath.sqrt(k) for k in ks) for c, ks in terms), mpmath.mpf(0))


@given(st.lists(_TERM, min_size=1, max_size=6), st.data())
@settings(max_examples=80, deadline=None)
def test_a_radical_element_is_zero_exactly_when_its_value_is(terms, data):
    # plant zeros: some terms again, negated and written with their radicands multiplied out
    # (√a·√b as √(ab)), so that zero sums of dependent radicals occur often
    picks = data.draw(st.lists(st.integers(0, len(terms) - 1), max_size=len(terms), unique=True))
    terms = terms + [(-terms[i][0], [math.prod(terms[i][1])]) for i in picks]
    radicands = sorted({k for _, ks in terms for k in ks}) or [1]
    R2 = TrigRing([th1], [], [], radicands)
    elem = R2.zero
    for c, ks in terms:
        t = R2.ground(c)
        for k in ks:
            t = t * R2.sqrt(k)
        elem = R2.reduce(elem + t)
    value = _value(terms)
    assert bool(elem) == (abs(value) > 1e-40)
    # the same element read from sympy (which folds √2·√3 into √6 itself), and times cos θ1
    expr = sp.Add(*(c * sp.Mul(*(sp.sqrt(k) for k in ks)) for c, ks in terms))
    assert R2.from_expr(expr) == elem
    assert bool(R2.reduce(elem * R2.cos[th1])) == bool(elem)
    # its float value agrees with the exact one
    vals = [0.0] * R2.ngens
    for i, k in R2.radical_index:
        vals[i] = math.sqrt(k)
    assert abs(float(elem(*vals)) - float(value)) <= 1e-9 * (1 + sum(abs(c) * 300 for c, _ in terms))


def test_sqrt2_sqrt3_minus_sqrt6_is_zero():
    R2 = TrigRing([], [], [], [2, 3, 6])
    assert R2.radicals == (2, 3)  # the basis: primes
    assert not R2.reduce(R2.sqrt(2) * R2.sqrt(3) - R2.sqrt(6))
    assert not R2.from_expr(sp.sqrt(2) * sp.sqrt(3) - sp.sqrt(6))
    assert R2.from_expr(sp.sqrt(6)) == R2.radical[2] * R2.radical[3]
    assert R2.to_expr(R2.from_expr(sp.sqrt(6) / 3 + 1 / sp.sqrt(3))) == sp.sqrt(6) / 3 + sp.sqrt(3) / 3
    assert R2.sqrt(sp.Rational(3, 4)) == R2.radical[3] / 2 and R2.sqrt(12) == 2 * R2.radical[3]


def test_a_radical_outside_the_ring_is_refused():
    import pytest

    R2 = TrigRing([], [], [], [2])
    with pytest.raises(ValueError, match="not a polynomial"):
        R2.from_expr(sp.sqrt(6))
    with pytest.raises(ValueError, match="sqrt\\(3\\)"):
        R2.sqrt(6)
