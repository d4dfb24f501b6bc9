"""``gasing derive``'s text: every factor shown and named, once, as the LaTeX and HTML show them
(issue #20). Nothing is parsed back: the report is compared with the exact objects it prints
(``an.factors``, ``an.reduced``, ``an.condition``), their products expanded exactly."""

from collections import Counter

import pytest
import sympy as sp

import gasing
from gasing.cli import derive
from gasing.export import factored, printing

NAMES = ["four_bar", "schoenflies_rrrp_3ups"] + [pytest.param(n, marks=pytest.mark.slow)
                                                 for n in ("rrprr_3sps", "tsai_3upu", "agile_eye")]


@pytest.fixture(scope="module", params=NAMES)
def report(request):
    an = gasing.analyze(gasing.models.bundled(request.param))
    return an, derive.text_report(an)


def _at(expr, an, seed):
    """expr (a polynomial in sin, cos of the angles and the other symbols, unfolded) at a
    rational point of every angle's circle and rational values of the rest: an exact number."""
    import random

    rng = random.Random(seed)
    subs = {}
    for v, var in zip(an.variables, an.mechanism.variables):
        if var.kind == "angle":
            t = sp.Rational(rng.randint(-9, 9), rng.randint(1, 9))
            subs[sp.sin(v)], subs[sp.cos(v)] = 2 * t / (1 + t**2), (1 - t**2) / (1 + t**2)
    angles = {v for v, var in zip(an.variables, an.mechanism.variables) if var.kind == "angle"}
    rest = sorted(set(an.variables) - angles, key=str) + sorted(set(an.parameters), key=str)
    subs.update({x: sp.Rational(rng.randint(1, 9), rng.randint(1, 5)) for x in rest})
    return sp.expand(expr.xreplace(subs))


def _equal_at_points(a, b, an, sign=False):
    for seed in range(3):
        x, y = _at(a, an, seed), _at(b, an, seed)
        assert y.is_number and y != 0
        assert x - y == 0 or sign and x + y == 0, seed


def test_the_factors_are_each_listed_once_with_their_added_powers(report):
    an, text = report
    shown = factored.shown_factors(an.factors)
    # the rows stand for an.factors exactly: each distinct expression once, its multiplicities added
    wanted = Counter()
    for f in an.factors:
        wanted[f.expr] += f.multiplicity
    assert Counter({s.original: s.power for s in shown}) == wanted
    assert len({s.original for s in shown}) == len(shown)
    # ... and their product is the reduced condition (the constant included), exactly
    product = sp.Mul(*[f.expr ** f.multiplicity for f in an.factors if f.in_reduced])
    _equal_at_points(product, an.reduced, an)
    lines = text.splitlines()
    lines.remove(_product_line(text))
    for s in shown:
        if s.kind == "constant":
            continue
        name = factored.subscript_name(s.name) if not s.inline else printing.sstr(s.expr)
        rows = [line for line in lines if line.startswith(f"  {name} ")]
        assert len(rows) == 1, (s.name, rows)  # one row per distinct factor
        if s.power > 1:
            assert f"power {s.power}" in rows[0]
            assert f"{_in_product(s)}**{s.power}" in _product_line(text)
        for meaning in s.meanings:
            assert factored.meaning_text(meaning) in rows[0]


def _product_line(text):
    lines = text.splitlines()
    return lines[lines.index("singularity condition (the reduced condition, factored):") + 1]


def _in_product(s):
    if not s.inline:
        return factored.subscript_name(s.name)
    body = printing.sstr(s.expr)
    atom = s.expr.is_Symbol or s.expr.is_Function
    return f"({body})" if len(sp.Add.make_args(s.expr)) > 1 or (s.power > 1 and not atom) else body


def test_each_polynomial_is_printed_once_folded_exactly(report):
    an, text = report
    for s in factored.shown_factors(an.factors):
        if s.kind == "constant":
            assert s.original == -1 and _product_line(text).startswith("  -") or printing.sstr(s.original) in text
            continue
        if s.inline:
            assert _in_product(s) in _product_line(text)
            continue
        # the folded form is the same polynomial as the factor
        assert sp.expand(sp.expand_trig(s.expr) - s.original) == 0
        full = printing.sstr(s.expr)
        assert text.count(full) == 1, s.name
        assert f"{factored.subscript_name(s.name)} = {full}" in text
        assert factored.subscript_name(s.name) in _product_line(text)
    # the essential condition is not printed again: it is the product of the essential factors
    essential = [f for f in an.factors if f.kind == "essential"]
    _equal_at_points(sp.Mul(*[f.expr ** f.multiplicity for f in essential]), an.condition, an, sign=True)
    named = factored.essential_text(factored.shown_factors(an.factors), an.factors, printing.sstr)
    assert f"factors above): {named} = 0" in text
    if len(sp.Add.make_args(an.condition)) > 1:
        assert printing.sstr(an.condition) not in text or len(essential) == 1 and factored.fold_trig(
            an.condition) == an.condition


@pytest.mark.slow
def test_meanings_name_joints_as_the_paper_does():
    assert factored.meaning_text("leg 2 singular (joints 2S.1, 2U.2, 1S2, 1Sd dependent)") == (
        "leg 2 singular (joints ²S₁, ²U₂, ¹S₂, ¹Sd dependent)")
    an = gasing.analyze(gasing.models.rrprr_3sps())
    text = derive.text_report(an)
    assert "¹S₂, ¹S₄" in text and "1S2" not in text and "2S.1" not in text
