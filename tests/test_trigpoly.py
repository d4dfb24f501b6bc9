"""TrigPoly: the exact polynomial with its generators' meaning, and the consumers that read its
table (regions, codegen, printing) instead of parsing sympy."""

from __future__ import annotations

import copy
import importlib
import math
import pickle
import random
from fractions import Fraction

import flint
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import gasing
from gasing.algebra.ring import TrigRing, unit_circle_point
from gasing.algebra.trigpoly import rational_circle_point
from gasing.export import printing
from gasing.regions.intervals import Polynomial

codegen_plan = importlib.import_module("gasing.export.codegen.plan")

th, ph, d, a = sp.symbols("theta phi d a", real=True)
R = TrigRing([th, ph], [d], [a], [2, 3])
C, S, CP, SP = R.cos[th], R.sin[th], R.cos[ph], R.sin[ph]
D, A, R2, R3 = R.gen[d], R.gen[a], R.radical[2], R.radical[3]


def _element(rng: random.Random, terms: int = 8):
    """A random ring element in normal form."""
    gens = [C, S, CP, SP, D, A, R2, R3]
    p = R.zero
    for _ in range(terms):
        t = R.ground(Fraction(rng.randint(-9, 9), rng.randint(1, 5)))
        for g in rng.sample(gens, rng.randint(0, 4)):
            t = t * g ** rng.randint(1, 2)
        p = p + t
    return R.reduce(p)


def _sympy_value(expr, values):
    return float(expr.xreplace({s: sp.Float(values[s.name], 30) for s in expr.free_symbols}).evalf(30))


@pytest.fixture(scope="module")
def analyses():
    return [gasing.analyze(gasing.models.bundled(n), numeric=num)
            for n, num in (("four_bar", False), ("rrprr_3sps", True), ("rrprr_3sps", False))]


def test_pickle_copy_and_the_table():
    p = _element(random.Random(1)).frozen()
    q = pickle.loads(pickle.dumps(p))
    assert q == p and hash(q) == hash(p) and q.gens == p.gens
    assert copy.deepcopy(p) == p and copy.copy(p) is p
    t = p.table
    assert t.exponents.shape == (len(p), len(R.gens))
    rebuilt = R.reduce(R.from_dict({tuple(m): c for m, c in zip(t.exponents.tolist(), t.coefficients)}))
    assert rebuilt.frozen() == p
    assert all(f == int(c.p) / int(c.q) for f, c in zip(t.floats, t.coefficients))
    with pytest.raises(AttributeError):
        p.gens = ()


@given(st.integers(0, 10_000))
@settings(max_examples=25, deadline=None)
def test_evaluate_agrees_with_the_expression(seed):
    rng = random.Random(seed)
    p = _element(rng).frozen()
    values = {"theta": rng.uniform(-3, 3), "phi": rng.uniform(-3, 3), "d": rng.uniform(-2, 2), "a": rng.uniform(-2, 2)}
    exact = _sympy_value(p.expr, values)
    scale = 1 + sum(abs(float(c)) for c in p.table.floats) * 30
    assert abs(p.evaluate(values) - exact) <= 1e-12 * scale
    # arrays broadcast, one value per point
    thetas = np.array([values["theta"], 0.5])
    arr = p.evaluate({**values, "theta": thetas})
    assert arr.shape == (2,) and abs(arr[0] - exact) <= 1e-12 * scale


@given(st.integers(0, 10_000))
@settings(max_examples=8, deadline=None)
def test_derivative_is_the_derivative_in_normal_form(seed):
    rng = random.Random(seed)
    p = _element(rng).frozen()
    for var, sym in (("theta", th), ("d", d), ("a", a)):
        dp = p.derivative(var)
        assert all(m[0] <= 1 and m[2] <= 1 for m, _ in dp.terms())  # no cos squared
        values = {"theta": rng.uniform(-3, 3), "phi": rng.uniform(-3, 3), "d": rng.uniform(-2, 2), "a": rng.uniform(-2, 2)}
        expected = _sympy_value(sp.diff(p.expr, sym), values)
        scale = 1 + sum(abs(float(c)) for c in p.table.floats) * 60
        assert abs(dp.evaluate(values) - expected) <= 1e-11 * scale


@given(st.fractions(min_value=-5, max_value=5, max_denominator=7), st.fractions(min_value=-3, max_value=3, max_denominator=5))
@settings(max_examples=30, deadline=None)
def test_fix_and_univariate_are_exact(t, dv):
    rng = random.Random(int(t * 1000) + 7)
    p = _element(rng, 10)
    c, s = unit_circle_point(sp.Rational(t))
    fixed = p.frozen().fix({"phi": (flint.fmpq(int(c.p), int(c.q)), flint.fmpq(int(s.p), int(s.q))), "d": dv, "a": 2})
    assert set(fixed.variables()) <= {"theta"}
    no_rad = fixed.without_radicals()
    assert not [g for g in no_rad.gens if g.kind == "radical"]
    # the univariate in u = tan(θ/2) at a rational u is the value at the circle point times (1+u²)^D
    u = Fraction(3, 7)
    cu, su = unit_circle_point(sp.Rational(u))
    deg = no_rad.half_angle_degree("theta")
    uni = no_rad.univariate("theta")
    at = no_rad.fix({"theta": (flint.fmpq(int(cu.p), int(cu.q)), flint.fmpq(int(su.p), int(su.q)))})
    value = at.poly.leading_coefficient() if at else 0
    assert uni(flint.fmpq(u.numerator, u.denominator)) == value * (1 + flint.fmpq(u.numerator, u.denominator) ** 2) ** deg
    # and the fixed polynomial, radicals kept, is the original with those values substituted
    ring_fixed = p.evaluate([(CP, c), (SP, s), (D, sp.Rational(dv)), (A, 2)])
    expected = ring_fixed.frozen().expr if hasattr(ring_fixed, "frozen") else ring_fixed
    assert sp.expand(expected - fixed.expr) == 0


@given(st.integers(0, 10_000), st.sampled_from([("theta",), ("d",), ("theta", "a"), ("phi", "d", "a"), ()]))
@settings(max_examples=8, deadline=None)
def test_split_is_the_polynomial_in_those_generators(seed, dims):
    rng = random.Random(seed)
    p = _element(rng, 10).frozen()
    parts = p.split(dims)
    idx = p.split_generators(dims)
    chosen = [p.gens[i] for i in idx]
    assert [g.variable for g in chosen] == [v for v in ("theta", "theta", "phi", "phi", "d", "a")
                                            if v in dims]
    # against sympy: the polynomial in those generators' atoms, its coefficients in the others
    atoms = [g.atom for g in chosen]
    expected = dict(sp.Poly(p.expr, *atoms).terms()) if atoms else ({(): p.expr} if p else {})
    assert set(parts) == set(expected)
    assert list(parts) == sorted(parts, reverse=True)
    for key, coeff in parts.items():
        assert not set(coeff.variables()) & set(dims)
        assert sp.expand(coeff.expr - expected[key]) == 0
    # and exactly back: Σ Π gᵢ^eᵢ · coefficient is the polynomial
    total = sp.Add(*(sp.Mul(*(a ** e for a, e in zip(atoms, key))) * c.expr for key, c in parts.items()))
    assert sp.expand(total - p.expr) == 0


def test_split_fixes_like_fix():
    # fixing the split variables' values in the monomials gives the polynomial fixed there
    p = _element(random.Random(5), 12).frozen()
    c, s = flint.fmpq(3, 5), flint.fmpq(4, 5)
    total = None
    for (ec, es, ed), coeff in p.split(["theta", "d"]).items():
        term = coeff.poly * (c ** ec * s ** es * flint.fmpq(-2, 3) ** ed)
        total = term if total is None else total + term
    fixed = p.fix({"theta": (c, s), "d": flint.fmpq(-2, 3)})
    assert fixed.gens == next(iter(p.split(["theta", "d"]).values())).gens
    assert fixed.poly == total
    with pytest.raises(KeyError, match="not a variable"):
        p.split(["nope"])
    assert type(p).from_terms(p.gens, {}).split(["theta"]) == {}


def test_rational_circle_point_is_on_the_circle_and_near_the_angle():
    for theta in (0.0, 0.3, -2.9, math.pi, 3.1, 1e-9):
        c, s = rational_circle_point(theta)
        assert c * c + s * s == 1
        assert abs(float(c) - math.cos(theta)) < 1e-14 and abs(float(s) - math.sin(theta)) < 1e-14


def test_univariate_refuses_other_generators():
    p = (C * D + S).frozen()
    with pytest.raises(ValueError, match="also depends on d"):
        p.univariate("theta")
    assert p.fix({"d": 2}).univariate("theta") == flint.fmpq_poly([2, 2, -2])  # 2(1-t²) + 2t


@pytest.mark.slow
def test_the_printed_text_is_sympys(analyses):
    for an in analyses:
        polys = [an.condition_poly, an.reduced_poly, *an.constraint_polys, *(p for _, p in an.closure_polys)]
        polys += [f.poly for f in an.factors if f.poly is not None]
        for p in polys:
            e = p.expr
            assert printing.sstr(p) == sp.sstr(e)
            assert printing.latex(p) == sp.latex(e, order="lex")
            terms = e.as_ordered_terms(order="lex") if e.is_Add else [e]
            assert printing.latex_terms(p) == [sp.latex(t, order="lex") for t in terms]
        assert sp.expand(an.condition_poly.expr - an.condition) == 0


def test_a_radical_product_prints_as_sympy_folds_it():
    p = R.reduce(R2 * R3 * C * 3 + R2 * S - D * R3 / 2 + 5).frozen()
    assert printing.sstr(p) == sp.sstr(p.expr)
    assert "sqrt(6)" in printing.sstr(p)


def test_regions_read_the_table(analyses):
    an = analyses[1]  # rrprr_3sps numeric
    names = [v.name for v in an.variables]
    kinds = [v.kind for v in an.mechanism.variables]
    from_table = Polynomial.from_trigpoly(an.condition_poly, names, kinds)
    from_sympy = Polynomial.from_expr(an.condition, names, kinds)
    rng = np.random.default_rng(3)
    pts = rng.uniform(-2, 2, size=(50, len(names)))
    assert np.allclose(from_table.values(pts), from_sympy.values(pts), rtol=1e-12, atol=1e-12)
    lo, hi = from_table.enclose(pts - 0.01, pts + 0.01)
    v = from_sympy.values(pts)
    assert np.all(lo <= v) and np.all(v <= hi)
    # a symbolic parameter fixed to a number, as from_expr fixes it
    sym = analyses[2]
    fixed = {"r_b": 2, "r_p": 1}
    t2 = Polynomial.from_trigpoly(sym.condition_poly, names, kinds, fixed=fixed)
    s2 = Polynomial.from_expr(sym.condition, names, kinds, fixed=fixed)
    assert np.allclose(t2.values(pts), s2.values(pts), rtol=1e-12, atol=1e-9)
    with pytest.raises(Exception, match="r_b"):
        Polynomial.from_trigpoly(sym.condition_poly, names, kinds)


def test_codegen_reads_the_table(analyses):
    for an in analyses:
        gens = codegen_plan._generators(an.mechanism.variables, tuple(an.free_parameters))
        polys = [an.condition_poly, *an.constraint_polys, *(p for _, p in an.closure_polys)]
        exprs = [an.condition, *an.constraint, *(c for _, c in an.closures)]
        for p, e in zip(polys, exprs):
            from_table = codegen_plan._terms(p, gens, "test")
            from_sympy = codegen_plan._terms(e, gens, "test")
            assert from_table.keys() == from_sympy.keys()
            for k in from_table:
                assert from_table[k] == pytest.approx(from_sympy[k], rel=1e-15, abs=1e-300)
