"""The expression language's expansion budget is a real bound, sin and cos included
(issue #18, "Resource budgets ...: expression expansion (estimated terms/degree)").

The estimate (``gasing.mechanism.expr.expansion``) is checked against what the ring does with
an accepted expression — ``sympy.expand(sympy.expand_trig(e))``, as
``TrigRing.from_expr`` — on expressions drawn from the language's grammar with hypothesis;
it is exact for the multiple-angle and addition formulas; and the expressions whose expansion
used to run away under sin/cos (nested ones included: their multiples are the inner expansion's
coefficients) are refused before anything is expanded.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest
import sympy as sp
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from gasing.mechanism import expr

ROOT = Path(__file__).parent.parent
A, B = sp.symbols("a b", real=True)
NAMES = {"a": A, "b": B}
HANG = 5.0  # seconds: refusing or estimating expands nothing


def _degree(expanded: sp.Expr) -> int:
    """Total degree of an expanded sum in the generators with variables (symbols, sin/cos of them)."""
    best = 0
    for term in sp.Add.make_args(expanded):
        d = 0
        for factor in sp.Mul.make_args(term):
            base, k = factor.as_base_exp()
            if base.free_symbols and (base.is_Symbol or isinstance(base, (sp.sin, sp.cos))):
                d += int(k)
        best = max(best, d)
    return best


def _actual(value: sp.Expr) -> tuple[int, int]:
    """Terms and degree of the expansion the ring makes (gasing.algebra.ring.TrigRing.from_expr)."""
    trig = [t for t in value.atoms(sp.sin, sp.cos) if t.args[0].free_symbols]
    expanded = sp.expand(sp.expand_trig(value) if trig else value)
    return len(sp.Add.make_args(expanded)), _degree(expanded)


_LINEAR = st.builds(lambda n, m, c: f"{n}*a + {m}*b{c}", st.integers(-9, 9), st.integers(-9, 9),
                    st.sampled_from(["", " + pi/6", " + 1", " - pi/2", " + 1/3"]))
_TRIG = st.builds(lambda f, arg: f"{f}({arg})", st.sampled_from(["sin", "cos"]), _LINEAR)
_LEAF = st.sampled_from(["a", "b", "2", "1/3", "pi/6", "sqrt(2)", "sqrt(3)", "cos(1)"]) | _TRIG
_EXPRESSIONS = st.recursive(_LEAF, lambda kids: st.one_of(
    st.builds(lambda x, op, y: f"({x}) {op} ({y})", kids, st.sampled_from(["+", "-", "*"]), kids),
    st.builds(lambda x, n: f"({x})**{n}", kids, st.integers(0, 5)),
    st.builds(lambda f, x: f"{f}({x})", st.sampled_from(["sin", "cos"]), kids),
), max_leaves=6)


@pytest.mark.slow
@settings(max_examples=150, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
@given(_EXPRESSIONS)
def test_the_estimate_bounds_the_expansion_the_ring_makes(text):
    start = time.perf_counter()
    try:
        value = expr.parse(text, NAMES)
    except expr.ExpressionError as e:
        assert time.perf_counter() - start < HANG
        message = str(e)
        assert "the limit is" in message or "division by zero" in message, message
        return
    terms, degree = expr.expansion(value)
    assert time.perf_counter() - start < HANG
    assume(terms <= 3000)  # the true expansion affordable in a test
    got_terms, got_degree = _actual(value)
    assert got_terms <= terms and got_degree <= degree, (text, (got_terms, got_degree), (terms, degree))


@pytest.mark.parametrize("k", [1, 2, 3, 4, 7, 10, 25, 60, 100])
@pytest.mark.parametrize("f", ["sin", "cos"])
def test_multiple_angles_are_estimated_exactly(f, k):
    value = expr.parse(f"{f}({k}*a)", NAMES)
    assert expr.expansion(value) == _actual(value) == ((k + 1) // 2 if f == "sin" else k // 2 + 1, k)


@pytest.mark.parametrize("n", [1, 2, 3, 5, 8])
def test_sums_of_angles_are_estimated_exactly(n):
    names = {f"x{i}": sp.Symbol(f"x{i}", real=True) for i in range(n)}
    for f in ("sin", "cos"):
        value = expr.parse(f"{f}({' + '.join(names)})", names)
        assert expr.expansion(value) == _actual(value) == (2 ** (n - 1), n)


@pytest.mark.parametrize("text, match", [
    ("sin(101*a)", r"degree 101; the limit is 10000 terms and degree 100"),
    ("cos(1000000*a)", r"5e\+05 terms of degree 1000000"),
    ("cos(a+b+a*b+a**2+b**2+a**3+b**3+a**4+b**4+a*b**2+a**2*b+a**3*b+a*b**3+a**2*b**2+a**4*b)", r"1.64e\+04 terms"),
    ("cos(2*cos(20*a))", "more than 1e18 terms"),
    ("sin(a + sin(30*b))", "more than 1e18 terms"),
    ("cos(3*cos(3*a)*sin(2*b) + 5*sin(4*a))", "the limit is 10000 terms"),
    ("sqrt(((a+b+2)**40)*((a+b+3)**40))", "the limit is 10000 terms"),
    ("(sqrt(2)+sqrt(3)+sqrt(5)+sqrt(7)+sqrt(11))**100", r"4.6e\+06 terms of degree 0"),
    ("(cos(a)+sin(a)+cos(b)+sin(b)+a+b)**20", "the limit is 10000 terms"),
])
def test_runaway_expansions_under_sin_and_cos_are_refused_before_expanding(text, match):
    """Each of these was accepted by the budget of the last round (sin and cos counted as one
    term of degree 1, constants as one term); the ring's expansion then ran for minutes."""
    start = time.perf_counter()
    with pytest.raises(expr.ExpressionError, match=match):
        expr.parse(text, NAMES)
    assert time.perf_counter() - start < HANG


@pytest.mark.slow
def test_a_spec_with_a_runaway_trig_value_is_refused_within_the_tests_budget(tmp_path):
    """End to end: on the last round's main this derivation expanded cos(2*cos(20*a)) for
    more than the test's 60 s (killed); now the spec reader refuses it, naming the value."""
    text = (ROOT / "derivations" / "four_bar.toml").read_text(encoding="utf-8")
    assert 'vector = ["a", 0, 0]' in text
    spec = tmp_path / "fb.toml"
    spec.write_text(text.replace('vector = ["a", 0, 0]', 'vector = ["cos(2*cos(20*a))", 0, 0]'), encoding="utf-8")
    result = subprocess.run([sys.executable, "-m", "gasing", "derive", str(spec)], capture_output=True, text=True,
                            timeout=60, env=dict(os.environ, PYTHONPATH=str(ROOT)), cwd=ROOT)
    assert result.returncode == 1 and result.stdout == ""
    assert "chain[2].vector[1]" in result.stderr and "the limit is 10000 terms" in result.stderr, result.stderr
