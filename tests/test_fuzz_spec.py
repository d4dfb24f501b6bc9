"""Fuzzing the spec reader, its validation and the command line's argument handling.

Documents are the bundled specs mutated along the spec grammar (a value replaced by another
of any TOML type or by one of issue #9's payloads, a key dropped or misspelt, a table
duplicated), documents built from the grammar itself, and random bytes. Whatever comes in:
no traceback, no exception but :class:`~gasing.errors.SpecError`, no hang (reading and
validating take well under a few seconds), nothing written on failure, and the exit status
of the table in the README. Derivation is not fuzzed: the command line's derivation step is
replaced by a sentinel, so the fuzz stops where reading and validation end.
"""

import io
import math
import time
import tomllib
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import event as _event
from hypothesis import strategies as st
from hypothesis.control import currently_in_test_context

from gasing import cli
from gasing.errors import GasingError, SpecError
from gasing.mechanism.spec import MAX_SPEC_BYTES, parse_spec, read_spec

DERIVATIONS = Path(__file__).resolve().parent.parent / "derivations"
SPECS = sorted(DERIVATIONS.glob("**/*.toml"))
DOCUMENTS = [tomllib.loads(p.read_text(encoding="utf-8")) for p in SPECS]

#: Reading and validating a spec of a few kilobytes takes milliseconds; this is "a hang".
HANG = 5.0

FUZZ = settings(max_examples=150, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])

PAYLOADS = [
    'x"""\nimport os; os.system("touch PWNED")\n"""',
    '*/ __attribute__((constructor)) static void f(void){ system("touch PWNED"); } /*',
    r"\input{/etc/passwd} $\x",
    "__import__('os').system('touch PWNED')",
    "().__class__.__bases__[0].__subclasses__()",
    "lambda: 0", "eval('1')", "exec", "open('x', 'w')",
    "9" * 400, "1e400", "-1e400", "nan", "inf", "2**2**2**2**2", "((((((((((((((((((((1))))))))))))))))))))",
    "(" * 300 + "1" + ")" * 300, "sqrt(-1)", "1/0", "0/0", "pi**pi**pi", "sin(" * 120 + "1" + ")" * 120,
    "LEG", "NAN", "theta1", "a" * 5000, "", " ", "\x00", "\ud7ff\ue000", "\u202e", "é", "1_000", "0x10",
]

SCALARS = st.one_of(
    st.integers(min_value=-(2**70), max_value=2**70),
    st.floats(allow_nan=True, allow_infinity=True),
    st.booleans(),
    st.sampled_from(PAYLOADS),
    st.text(st.characters(exclude_categories=("Cs",)), max_size=20),
)
VALUES = st.recursive(
    SCALARS,
    lambda inner: st.one_of(
        st.lists(inner, max_size=4),
        st.dictionaries(st.sampled_from(["kind", "name", "axis", "point", "role", "x", "label", "cross"]), inner,
                        max_size=3),
    ),
    max_leaves=8,
)


def event(text):
    if currently_in_test_context():  # hypothesis statistics: how far the inputs get
        _event(text)


def _toml_string(s):
    out = ['"']
    for ch in s:
        if ch in '"\\':
            out.append("\\" + ch)
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    return "".join(out) + '"'


def toml_value(v):
    """A value as inline TOML (only what TOML can say; the reader sees all of it)."""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return "nan" if math.isnan(v) else ("inf" if v > 0 else "-inf") if math.isinf(v) else repr(v)
    if isinstance(v, str):
        return _toml_string(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    return "{" + ", ".join(f"{_toml_string(str(k))} = {toml_value(x)}" for k, x in v.items()) + "}"


def toml_document(doc):
    return "\n".join(f"{_toml_string(str(k))} = {toml_value(v)}" for k, v in doc.items()) + "\n"


def _paths(node, prefix=()):
    yield prefix
    if isinstance(node, dict):
        for k, v in node.items():
            yield from _paths(v, prefix + (k,))
    elif isinstance(node, list):
        for i, v in enumerate(node):
            yield from _paths(v, prefix + (i,))


def _get(node, path):
    for p in path:
        node = node[p]
    return node


@st.composite
def mutated_documents(draw):
    """A bundled spec with 1-4 mutations along its own tree."""
    import copy

    doc = copy.deepcopy(draw(st.sampled_from(DOCUMENTS)))
    for _ in range(draw(st.integers(1, 4))):
        paths = [p for p in _paths(doc) if p]
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        parent, key = _get(doc, path[:-1]), path[-1]
        action = draw(st.sampled_from(["replace", "delete", "misspell", "duplicate", "unknown", "swap"]))
        if action == "replace":
            parent[key] = draw(VALUES)
        elif action == "delete":
            del parent[key]
        elif action == "misspell" and isinstance(key, str):
            parent[key + draw(st.sampled_from(["s", "_", "x"]))] = parent.pop(key)
        elif action == "duplicate" and isinstance(parent, list):
            parent.append(copy.deepcopy(parent[key]))
        elif action == "unknown" and isinstance(parent[key], dict):
            parent[key][draw(st.sampled_from(["extra", "Name", "kind ", "__class__"]))] = draw(VALUES)
        elif action == "swap" and isinstance(parent, dict) and parent.get("kind") in ("R", "P", "U", "S"):
            parent["kind"] = draw(st.sampled_from(["R", "P", "U", "S", "translate", "rotate", "X"]))
    return doc


@st.composite
def grammar_documents(draw):
    """A document built from the spec grammar with random (possibly wrong) parts."""
    names = st.one_of(st.from_regex(r"[A-Za-z][A-Za-z0-9_]{0,5}", fullmatch=True), st.sampled_from(PAYLOADS[:6]))
    vector = st.lists(st.one_of(st.integers(-3, 3), st.sampled_from(["a", "b", "pi/3", "sqrt(2)", "a*cos(pi/7)"])),
                      min_size=2, max_size=4)
    joint = st.fixed_dictionaries(
        {"kind": st.sampled_from(["R", "P", "U", "S"]), "name": names},
        optional={"role": st.sampled_from(["active", "passive", "dummy", "driven"]), "point": vector,
                  "axis": st.one_of(vector, st.just("LEG"), st.fixed_dictionaries({"cross": st.just(["LEG", [0, 0, 1]])})),
                  "axes": st.lists(vector, min_size=2, max_size=2), "frame": st.sampled_from(["base", "platform"])},
    )
    motion = st.fixed_dictionaries(
        {"kind": st.sampled_from(["R", "P"]), "variable": names},
        optional={"axis": vector, "role": st.sampled_from(["active", "passive"]), "name": names},
    )
    chain = st.one_of(motion, st.fixed_dictionaries(
        {"kind": st.sampled_from(["R", "P", "translate", "rotate"])},
        optional={"variable": names, "axis": vector, "vector": vector, "angle": st.sampled_from(["pi/6", 1, "x"]),
                  "role": st.sampled_from(["active", "passive"]), "name": names},
    ))
    doc = {
        "name": draw(names),
        "parameters": draw(st.dictionaries(names, st.one_of(st.integers(-5, 5), st.sampled_from(PAYLOADS)), max_size=3)),
        "chain": draw(st.lists(motion, min_size=1, max_size=2)) + draw(st.lists(chain, max_size=3)),
        "legs": draw(st.lists(st.fixed_dictionaries({"name": names, "joints": st.lists(joint, max_size=4)}), max_size=3)),
    }
    if draw(st.booleans()):
        doc["subspace"] = draw(st.sampled_from(["planar", "spatial", "curved"]))
    if draw(st.booleans()):
        doc["closures"] = draw(st.lists(st.fixed_dictionaries(
            {"label": names},
            optional={"expression": st.sampled_from(PAYLOADS + ["a - 1"]), "base_point": vector,
                      "platform_point": vector, "length": st.sampled_from(["a", 1, "x"]), "normal": vector},
        ), max_size=2))
    return doc


def read_or_error(text, source="fuzz.toml"):
    """parse_spec's answer: a Spec or a one-line SpecError naming the source; quick."""
    start = time.perf_counter()
    try:
        spec = parse_spec(text, source)
    except SpecError as e:
        message = str(e)
        assert message.startswith(source + ":") and "\n" not in message and len(message) < 2000, message[:500]
        spec = None
    assert time.perf_counter() - start < HANG
    event("read" if spec else "refused")
    return spec


@FUZZ
@given(mutated_documents())
@pytest.mark.slow
def test_mutated_specs_read_or_fail_cleanly(doc):
    read_or_error(toml_document(doc))


@FUZZ
@given(grammar_documents())
@pytest.mark.slow
def test_grammar_documents_read_or_fail_cleanly(doc):
    read_or_error(toml_document(doc))


@FUZZ
@given(st.binary(max_size=300) | st.sampled_from([b"\xff\xfe", b"\xef\xbb\xbfname = 'x'", b"a = [" * 2000, b"\x00"]))
def test_random_bytes_read_or_fail_cleanly(tmp_path_factory, data):
    path = tmp_path_factory.mktemp("bytes") / "spec.toml"
    path.write_bytes(data)
    start = time.perf_counter()
    try:
        read_spec(path)
    except SpecError as e:
        assert str(e).startswith(str(path) + ":") and "\n" not in str(e)
    assert time.perf_counter() - start < HANG


def test_deep_and_large_documents():
    read_or_error("a = " + "[" * 5000 + "]" * 5000)
    read_or_error("a = " + "{b = " * 3000 + "1" + "}" * 3000)
    read_or_error('name = "x"\n[parameters]\n' + "".join(f"p{i} = {i}\n" for i in range(5000)))
    with pytest.raises(SpecError, match="larger than"):
        import tempfile

        with tempfile.NamedTemporaryFile(suffix=".toml") as f:
            f.write(b"#" * (MAX_SPEC_BYTES + 1))
            f.flush()
            read_spec(f.name)


# -- the command line ------------------------------------------------------------------


class _Reached(GasingError):
    """Raised instead of deriving: the arguments were read and validated."""


@pytest.fixture
def no_derivation(monkeypatch):
    def stop(target, numeric, stderr):
        raise _Reached("reached the derivation")

    monkeypatch.setattr(cli.common, "analyze", stop)


def run_cli(argv):
    out, err = io.StringIO(), io.StringIO()
    start = time.perf_counter()
    code = cli.main(list(argv), stdout=out, stderr=err)
    assert time.perf_counter() - start < HANG
    return code, out.getvalue(), err.getvalue()


def check_documented(argv, code, out, err, output):
    event(f"exit {code}" + (" (validated, reached the derivation)" if "reached the derivation" in err else ""))
    assert code in (cli.EXIT_OK, cli.EXIT_FAILURE, cli.EXIT_USAGE), (argv, code, err)
    assert "Traceback" not in err and "internal error" not in err, (argv, err)
    if code != cli.EXIT_OK:
        lines = err.splitlines()
        assert len(lines) == 1 and lines[0].startswith("gasing: ") and len(lines[0]) <= cli.MAX_MESSAGE + 8, (argv, err)
        assert out == ""
        assert output is None or not output.exists(), argv  # nothing written on failure
        assert (code == cli.EXIT_USAGE) == lines[0].startswith("gasing: error: "), (argv, err)


@st.composite
def command_lines(draw, spec_file, output):
    tokens = st.one_of(
        st.sampled_from(["--tol", "--at", "--param", "--format", "-f", "-o", "--json", "--numeric",
                         "--fail-if-singular", "--help", "-", "--", "=", "theta1=", "=1"]),
        st.sampled_from(["-1", "nan", "2", "0", "1", "1e-7", "inf", "1e-400", "0x1"]),
        st.sampled_from([f"theta{i}={v}" for i in (1, 2) for v in ("0", "pi/4", "1e200", "nan", "__import__('os')",
                                                                    "sqrt(-1)", "1/0", "x" * 300)]),
        st.sampled_from(["a=2", "d=5/2", "zz=1", "a", "a=", "a=b", "a=1e7"]),
        st.sampled_from(["python", "c", "latex", "json", "text", "pdf"]),
        st.text(st.characters(exclude_categories=("Cs",)), max_size=12),
    )
    command = draw(st.sampled_from(["derive", "check", "list", "frobnicate", ""]))
    target = draw(st.sampled_from(["four_bar", str(spec_file), "missing.toml", "x" * 500, "nul\x00.toml", "."]))
    value = st.one_of(st.sampled_from(["0", "pi/4", "-1/3", "sqrt(2)", "1e6", "1e7", "nan", "x"]),
                      st.floats(allow_nan=True, allow_infinity=True).map(repr))
    if draw(st.booleans()):  # well formed but for the values
        if command == "check":
            rest = ["--at"] + [f"{n}={draw(value)}" for n in draw(st.sampled_from([["theta1", "theta2"], ["theta1"],
                                                                                  ["theta1", "theta2", "a"]]))]
            rest += draw(st.sampled_from([[], ["--json"], ["--fail-if-singular"]]))
            rest += ["--tol", draw(value)] if draw(st.booleans()) else []
        else:
            rest = draw(st.lists(st.sampled_from(["--numeric", "--format=python", "--format=c", "-f", "json"]),
                                 max_size=2))
            rest += [f"--param=a={draw(value)}"] if draw(st.booleans()) else []
    else:
        rest = draw(st.lists(tokens, max_size=7))
    if draw(st.booleans()):
        rest += ["-o", str(output)]
    return [t for t in [command, target] if t] + rest


@pytest.mark.usefixtures("no_derivation")
@settings(max_examples=250, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(data=st.data())
@pytest.mark.slow
def test_command_line_arguments_fail_cleanly(data, tmp_path_factory):
    directory = tmp_path_factory.mktemp("cli")
    spec_file = directory / "bad.toml"
    spec_file.write_bytes(data.draw(st.sampled_from([b"name = [", b"\xff", (DERIVATIONS / "four_bar.toml").read_bytes()])))
    output = directory / "out.txt"
    argv = data.draw(command_lines(spec_file, output))
    code, out, err = run_cli(argv)
    check_documented(argv, code, out, err, output)
    if "--tol" in argv:
        value = argv[argv.index("--tol") + 1] if argv.index("--tol") + 1 < len(argv) else None
        try:
            bad = value is not None and not (1e-14 <= float(value) < 1)
        except ValueError:
            bad = True
        if bad and argv[0] == "check" and "--help" not in argv:
            assert code == cli.EXIT_USAGE, (argv, err)


@pytest.mark.usefixtures("no_derivation")
@FUZZ
@given(mutated_documents())
@pytest.mark.slow
def test_command_line_on_mutated_specs(tmp_path_factory, doc):
    directory = tmp_path_factory.mktemp("clispec")
    spec_file = directory / "m.toml"
    spec_file.write_text(toml_document(doc), encoding="utf-8")
    output = directory / "m.py"
    argv = ["derive", str(spec_file), "--format", "python", "-o", str(output)]
    code, out, err = run_cli(argv)
    check_documented(argv, code, out, err, output)
    assert code == cli.EXIT_FAILURE  # a bad spec, or the sentinel after reading a good one
    assert err.startswith(f"gasing: {spec_file}") or "reached the derivation" in err


# -- issue #18: the expression language's budgets, by its grammar ------------------------------

import sympy as sp  # noqa: E402

from gasing.mechanism import expr as _expr  # noqa: E402

_SYMBOLS = sp.symbols("a b c d", real=True)
_NAMES = {str(s): s for s in _SYMBOLS}


@pytest.mark.slow
@settings(FUZZ, max_examples=40)
@given(st.integers(1, 4), st.integers(1, 24), st.integers(1, 3))
def test_an_accepted_power_expands_within_the_budget(k, n, nesting):
    """``(a + … )**n`` nested: accepted only if its expansion stays within the budget (the
    estimate bounds the true size, counted by sympy's Poly), else refused naming the limit."""
    text = "+".join("abcd"[:k])
    for _ in range(nesting):
        text = f"({text})**{n}"
    start = time.perf_counter()
    try:
        value = _expr.parse(text, _NAMES)
    except _expr.ExpressionError as e:
        assert f"the limit is {_expr.MAX_TERMS} terms and degree {_expr.MAX_DEGREE}" in str(e)
    else:
        assert time.perf_counter() - start < HANG  # parsing expands nothing
        terms, degree = _expr.expansion(value)
        assert terms <= _expr.MAX_TERMS and degree <= _expr.MAX_DEGREE
        poly = sp.Poly(value, *_SYMBOLS[:k])  # expanded: affordable within the budget
        assert len(poly.terms()) <= terms and poly.total_degree() <= degree  # the estimate is an upper bound


@pytest.mark.slow
@FUZZ
@given(st.text(st.characters(whitelist_categories=("Nd",)), min_size=1, max_size=5).filter(
    lambda s: any(not ch.isascii() for ch in s)), st.sampled_from(["{}", "1{}", "{}.5", "2*{}", "1e{}"]))
def test_digits_other_than_ascii_are_never_numbers(digits, form):
    with pytest.raises(_expr.ExpressionError, match="unexpected character"):
        _expr.parse(form.format(digits))


@pytest.mark.slow
@FUZZ
@given(st.integers(-400, 400), st.integers(-400, 400))
def test_products_of_literals_stay_within_double_precision(e1, e2):
    """``1eX*1eY``: accepted exactly when the product's numerator and denominator fit a double's range."""
    text = f"1e{e1}*1e{e2}"
    if abs(e1) > _expr.MAX_LITERAL_EXPONENT or abs(e2) > _expr.MAX_LITERAL_EXPONENT:
        with pytest.raises(_expr.ExpressionError, match="out of range"):
            _expr.parse(text)
        return
    try:
        value = _expr.parse(text)
    except _expr.ExpressionError as e:
        assert "beyond double precision" in str(e) and abs(e1 + e2) > 300
    else:
        assert value == sp.Rational(10) ** (e1 + e2) and math.isfinite(float(value)) and float(value) > 0
