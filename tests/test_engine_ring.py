"""The python-flint ring against sympy's own polynomial arithmetic (issue #10, item 2)."""

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from gasing.algebra.ring import TrigRing

th, ph, d, a = (sp.Symbol(n, real=True) for n in ("th", "ph", "d", "a"))
R = TrigRing([th, ph], [d], [a], [3])
C1, S1, C2, S2, D, A, Q = (sp.Symbol(n) for n in ("cos_th", "sin_th", "cos_ph", "sin_ph", "d", "a", "sqrt_3"))
GENS = (C1, S1, C2, S2, D, A, Q)
RELATIONS = [C1**2 + S1**2 - 1, C2**2 + S2**2 - 1, Q**2 - 3]

monomial = st.tuples(*[st.integers(0, 3) for _ in GENS], st.integers(-5, 5))
polys = st.lists(monomial, min_size=1, max_size=12)


def build(terms):
    """The same polynomial as a sympy expression and as a ring element (not yet reduced)."""
    expr = sum(c * sp.Mul(*[g**e for g, e in zip(GENS, m)]) for *m, c in terms)
    coeffs = {}
    for *m, c in terms:
        coeffs[tuple(m)] = coeffs.get(tuple(m), 0) + c
    return expr, R.from_dict({m: c for m, c in coeffs.items() if c})


@given(polys, polys)
@settings(max_examples=40, deadline=None)
@pytest.mark.slow
def test_product_and_normal_form_agree_with_sympy(x, y):
    ex, px = build(x)
    ey, py = build(y)
    # the normal form: sympy's remainder by the relations (a Gröbner basis in lex, c > s)
    _, rem = sp.reduced(sp.expand(ex * ey), RELATIONS, *GENS, order="lex")
    mine = R.reduce(px * py)
    assert sp.expand(mine.as_expr() - rem) == 0
    for m in mine.itermonoms():
        assert m[0] <= 1 and m[2] <= 1 and m[6] <= 1


@given(polys, polys, polys)
@settings(max_examples=25, deadline=None)
@pytest.mark.slow
def test_gcd_and_exact_division_agree_with_sympy(x, y, z):
    _, px = build(x)
    _, py = build(y)
    _, pz = build(z)
    if not px or not py or not pz:
        return
    g = (px * pz).gcd(py * pz)
    assert sp.simplify(g.as_expr() / sp.gcd((px * pz).as_expr(), (py * pz).as_expr())).is_number
    assert (px * pz).exquo(pz) == px


@given(polys)
@settings(max_examples=40, deadline=None)
def test_expression_building_equals_sympys(x):
    # the ring's expression (public constructors, from the TrigPoly) equals sympy's own
    # expansion of the same polynomial written over the atoms
    _, p = build(x)
    atoms = {sym: g.atom for sym, g in zip(R.gen_symbols, R.descriptors)}
    expected = sp.expand(p.as_expr().xreplace(atoms))
    built = R.to_expr(p)
    assert built == expected and sp.srepr(built) == sp.srepr(expected)


@given(polys)
@settings(max_examples=30, deadline=None)
def test_numeric_evaluation_matches_sympy(x):
    import math

    ex, p = build(x)
    vals = [0.3, -0.7, 1.1, 0.4, 1.7, -0.9, math.sqrt(3)]
    expected = float(ex.subs(dict(zip(GENS, vals))))
    assert math.isclose(p(*vals), expected, rel_tol=1e-9, abs_tol=1e-9)
