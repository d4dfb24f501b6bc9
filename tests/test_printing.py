"""The fast polynomial printers write exactly what sympy writes."""

from __future__ import annotations

import pytest
import sympy as sp

import gasing
from gasing.export import printing


@pytest.fixture(scope="module", params=[("four_bar", False), ("four_bar", True), ("rrprr_3sps", False), ("rrprr_3sps", True)])
def expressions(request):
    name, numeric = request.param
    an = gasing.analyze(gasing.models.bundled(name), numeric=numeric)
    return [an.condition, an.reduced, *an.constraint, *(c for _, c in an.closures), *(f.expr for f in an.factors)]


def test_sstr_and_latex_equal_sympy(expressions):
    for e in expressions:
        assert printing.sstr(e) == sp.sstr(e)
        assert printing.latex(e) == sp.latex(e, order="lex")
        terms = e.as_ordered_terms(order="lex") if e.is_Add else [e]
        assert printing.latex_terms(e) == [sp.latex(t, order="lex") for t in terms]


def test_coefficients_radicals_and_fallback():
    x, y = sp.symbols("x y")
    t = sp.Symbol("theta1")
    cases = [
        sp.Rational(3, 2) * sp.sqrt(3) * x**2 * sp.sin(t) - sp.Rational(1, 7) * y + 5 * sp.cos(t) ** 3 * x - 11,
        -x * y - sp.sqrt(2) * x / 3 + 1000003 * y**2 + sp.Rational(2, 1000003) * x * y**3,
        1 - x,  # sympy's special two-term order
        x,
        sp.Integer(-4),
        sp.sin(x + y) + x,  # not a polynomial in atoms: sympy prints it
        (x + 1) * y + x,  # an unexpanded product: sympy prints it
    ]
    for e in cases:
        assert printing.sstr(e) == sp.sstr(e), e
        assert printing.latex(e) == sp.latex(e, order="lex"), e
