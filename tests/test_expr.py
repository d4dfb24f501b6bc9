"""The safe expression language of spec files and the command line."""

import builtins

import pytest
import sympy as sp
import sympy.parsing.sympy_parser as sympy_parser
from hypothesis import given, settings
from hypothesis import strategies as st

from gasing.mechanism.expr import ExpressionError, parse

a, b, c = (sp.Symbol(n, real=True) for n in "abc")
NAMES = {"a": a, "b": b, "c": c}


@pytest.mark.parametrize(
    "text, value",
    [
        ("0.25", sp.Rational(1, 4)),
        ("1e-3", sp.Rational(1, 1000)),
        ("2.5E2", sp.Integer(250)),
        (".5", sp.Rational(1, 2)),
        ("7", sp.Integer(7)),
        ("-2**2", sp.Integer(-4)),
        ("2**3**2", sp.Integer(512)),
        ("2**-1", sp.Rational(1, 2)),
        ("(1 + 2)*3", sp.Integer(9)),
        ("1 - 2 - 3", sp.Integer(-4)),
        ("12/3/2", sp.Integer(2)),
        ("--3", sp.Integer(3)),
        ("+3", sp.Integer(3)),
        ("sin(pi/6)", sp.Rational(1, 2)),
        ("cos(7*pi/6)", -sp.sqrt(3) / 2),
        ("sqrt(12)", 2 * sp.sqrt(3)),
        ("4**0.5", sp.Integer(2)),
    ],
)
def test_numbers_are_exact(text, value):
    assert parse(text) == value


def test_names_are_the_declared_symbols():
    e = parse("a*cos(b) - c**2/2", NAMES)
    assert sp.simplify(e - (a * sp.cos(b) - c**2 / 2)) == 0
    assert e.free_symbols == {a, b, c}


def test_left_associativity_and_precedence():
    assert sp.expand(parse("a - b - c", NAMES) - (a - b - c)) == 0
    assert sp.expand(parse("a/b/c", NAMES) - a / (b * c)) == 0
    assert sp.expand(parse("-a**2", NAMES) + a**2) == 0
    assert sp.expand(parse("a*b**2", NAMES) - a * b**2) == 0


def test_symbolic_exponents_are_refused():
    with pytest.raises(ExpressionError, match="exponent"):
        parse("a**b", NAMES)


@pytest.mark.parametrize(
    "text, column",
    [
        ("1 +", 4),
        ("2a", 2),
        ("a ^ 2", 3),
        ("sin 2", 5),
        ("(1", 3),
        ("1)", 2),
        ("x", 1),
        ("1/0", 2),
        ("0**-1", 2),
        ("sqrt(-4)", 1),
        ("(-8)**(1/3)", 5),
        ("((2**100)**100)**100", 10),
    ],
)
def test_errors_name_the_column(text, column):
    with pytest.raises(ExpressionError, match=f"column {column}"):
        parse(text, {"a": a})


def test_empty_and_too_long():
    with pytest.raises(ExpressionError, match="empty"):
        parse("   ")
    with pytest.raises(ExpressionError, match="longer"):
        parse("1+" * 6000 + "1")
    with pytest.raises(ExpressionError, match="nested"):
        parse("(" * 200 + "1" + ")" * 200)


def test_reserved_names_cannot_be_declared():
    with pytest.raises(ExpressionError, match="reserved"):
        parse("1", {"pi": a})


@pytest.mark.parametrize(
    "text",
    [
        "__import__('os').system('touch pwned')",
        "().__class__.__bases__[0].__subclasses__()",
        "open('pwned', 'w')",
        "exec('1')",
        "lambda: 0",
        "a.real",
        "[1, 2]",
        "a if b else c",
        "globals()",
    ],
)
def test_nothing_is_evaluated(text, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ExpressionError):
        parse(text, NAMES)
    assert not (tmp_path / "pwned").exists()


def test_parsing_never_calls_eval_or_sympify(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("the expression parser evaluated a string")

    monkeypatch.setattr(builtins, "eval", refuse)
    monkeypatch.setattr(builtins, "exec", refuse)
    monkeypatch.setattr(sp, "sympify", refuse)
    monkeypatch.setattr(sp, "parse_expr", refuse)
    monkeypatch.setattr(sympy_parser, "parse_expr", refuse)
    e = parse("r_b*cos(7*pi/6) + sqrt(3)/2*a**2 - 0.5", {**NAMES, "r_b": b})
    assert sp.simplify(e - (-sp.sqrt(3) / 2 * b + sp.sqrt(3) / 2 * a**2 - sp.Rational(1, 2))) == 0


# -- property: rendering an expression tree and parsing it gives the tree back --------

_leaves = st.one_of(
    st.integers(min_value=0, max_value=50).map(lambda n: (str(n), sp.Integer(n))),
    st.sampled_from([("a", a), ("b", b), ("c", c), ("pi", sp.pi)]),
)


def _extend(children):
    binary = st.tuples(st.sampled_from(["+", "-", "*"]), children, children).map(
        lambda t: (
            f"({t[1][0]}) {t[0]} ({t[2][0]})",
            {"+": t[1][1] + t[2][1], "-": t[1][1] - t[2][1], "*": t[1][1] * t[2][1]}[t[0]],
        )
    )
    unary = st.tuples(st.sampled_from(["-", "sin", "cos"]), children).map(
        lambda t: (f"-({t[1][0]})", -t[1][1]) if t[0] == "-" else (f"{t[0]}({t[1][0]})", getattr(sp, t[0])(t[1][1]))
    )
    power = st.tuples(children, st.integers(min_value=0, max_value=3)).map(
        lambda t: (f"({t[0][0]})**{t[1]}", t[0][1] ** t[1])
    )
    return st.one_of(binary, unary, power)


@settings(max_examples=150, deadline=None)
@given(st.recursive(_leaves, _extend, max_leaves=12))
def test_round_trip(pair):
    text, value = pair
    try:
        parsed = parse(text, NAMES)
    except ExpressionError as e:  # sin of sin(5 a) and the like: the expansion budget's bound (#18)
        assert "the limit is" in str(e), str(e)
        return
    assert parsed == value
