"""Generated code is data: nothing from a spec runs when a generated file is used.

Property tests put arbitrary unicode (and the payloads of issue #9) in every free-text
field and arbitrary identifiers (C and Python library names among them) in every name of a
mechanism, and check the generated files from the outside: the Python module's syntax tree,
what importing it does (an audit hook in a subprocess), what the C header defines (the C
preprocessor and compiler), what LaTeX makes of the text (its grammar, and pdflatex).
"""

import ast
import json
import keyword
import os
import re
import shutil
import subprocess
import sys
import textwrap

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gasing
from gasing.errors import GasingError
from gasing.export import codegen, escape, latex
from gasing.mechanism import Distance, Joint, Leg, Mechanism, Revolute, Translate

CI = os.environ.get("CI") == "true"
CC = shutil.which("cc")
PDFLATEX = shutil.which("pdflatex")
needs_cc = pytest.mark.skipif(CC is None and not CI, reason="no C compiler (CI=true makes this a failure)")

#: What issue #9 tried, and the classic ways out of a string, a comment or TeX's text mode.
PAYLOADS = [
    'x"""\nimport os; os.system("touch PWNED")\n"""',
    "*/ __attribute__((constructor)) static void f(void){ system(\"touch PWNED\"); } /*",
    r"\input{/etc/passwd} $\x",
    "\\",
    '"',
    "'''",
    "??/\n*/",
    "*??/\n/ int pwned;",
    "line\\\n*/",
    "\\\r\n",
    "coding: utf-7 +AAo-import os",
    "# -*- coding: latin-1 -*-",
    "\x00\x1b[31m\x7f",
    "\u202eevil\u2066",
    "\u2028\u2029\x85\x0b\x0c",
    "\udcff\ud800",
    r"\immediate\write18{touch PWNED}",
    r"\catcode`\^^5c=12 ^^5cinput",
    r"\def\x{}\csname end\endcsname",
    "%{\n...\n%}",
    "$$ & # _ ^ ~ { } [ ] < > |",
    "\\end{document}",
]

_KEEP = st.characters(exclude_categories=())  # every code point, surrogates included
TEXT = st.one_of(
    st.text(_KEEP, max_size=30),
    st.sampled_from(PAYLOADS),
    st.lists(st.one_of(st.sampled_from(PAYLOADS), st.text(_KEEP, max_size=5)), max_size=4).map("".join),
)

#: Names that are fine in a spec but reserved in the generated C or Python.
LIBRARY_NAMES = [
    "NAN", "INFINITY", "HUGE_VAL", "M_PI", "EOF", "NULL", "gamma", "y0", "y1", "j0", "j1", "jn", "yn", "erf",
    "exp", "log", "pow", "fabs", "isnan", "errno", "I", "out", "new", "class", "this", "bool", "true",
    "np", "numpy", "min", "float", "int_", "len", "print", "open", "exec", "BLOCK", "NAME", "VARIABLES",
    "PARAMETERS", "CLOSURES", "condition", "constraint", "closure", "tan", "mech_condition", "MECH_DEFAULT_a",
    "GASING_MECH_H", "mech_cos_sin",
]
_REFUSED = set(keyword.kwlist) | codegen.C99_KEYWORDS
IDENT = st.one_of(
    st.sampled_from(LIBRARY_NAMES),
    st.from_regex(r"[A-Za-z][A-Za-z0-9_]{0,6}", fullmatch=True),
).filter(lambda n: n not in _REFUSED and not n.startswith(("cos_", "sin_")))


@st.composite
def mechanisms(draw):
    """The four-bar (docs/design.md §4) with every name and every free text drawn."""
    names = draw(st.lists(IDENT, min_size=6, max_size=6, unique=True))
    # a name and a name + "_" would both be fine; the renaming must keep them apart
    th1, th2, a, b, c, d = (gasing.symbol(n) for n in names)
    joints = draw(st.lists(TEXT, min_size=6, max_size=6, unique=True))
    legs = draw(st.lists(TEXT, min_size=2, max_size=2, unique=True))
    z = (0, 0, 1)
    mechanism = Mechanism(
        name=draw(st.one_of(st.just("mech"), TEXT)),
        description=draw(TEXT),
        chain=(Revolute(th1, z, role="active", name=joints[0]), Translate((a, 0, 0)), Revolute(th2, z, name=joints[1])),
        chain_dummies=(Joint("P", joints[2], role="dummy", axis=(1, 0, 0)),),
        chain_leg=legs[0],
        legs=(
            Leg(
                legs[1],
                (
                    Joint("R", joints[3], point=(d, 0, 0), axis=z),
                    Joint("R", joints[4], point=(b, 0, 0), axis=z, frame="platform"),
                    Joint("P", joints[5], role="dummy", axis=(1, 0, 0)),
                ),
            ),
        ),
        parameters={a: 2, b: 2, c: 2, d: 3},
        subspace="planar",
        closures=(Distance(draw(TEXT), (d, 0, 0), (b, 0, 0), c),),
    )
    return mechanism, draw(TEXT), draw(TEXT)


# -- Python ----------------------------------------------------------------------


def assert_module_is_data(text, program):
    """Top level: the docstring, ``import numpy as _np``, constant assignments, plain defs."""
    tree = ast.parse(text)
    body = tree.body
    assert isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant)
    doc = body[0].value.value
    assert program.description in doc and program.name in doc
    assert isinstance(body[1], ast.Import) and [(a.name, a.asname) for a in body[1].names] == [("numpy", "_np")]
    constants = {}
    for node in body[2:]:
        if isinstance(node, ast.Assign):
            assert len(node.targets) == 1 and isinstance(node.targets[0], ast.Name)
            constants[node.targets[0].id] = ast.literal_eval(node.value)  # a literal, nothing to run
        else:
            assert isinstance(node, ast.FunctionDef), ast.dump(node)[:200]
            assert not node.decorator_list and not node.returns
            args = node.args
            for default in args.defaults + [d for d in args.kw_defaults if d is not None]:
                assert isinstance(default, ast.Constant) and isinstance(default.value, float)
            assert all(a.annotation is None for a in args.args + args.kwonlyargs)
    assert constants["NAME"] == program.name
    assert constants["CLOSURES"] == program.functions["closure"].labels
    return constants


_AUDIT = textwrap.dedent(
    """
    import json, os, sys
    import numpy
    sys.path.insert(0, os.getcwd())
    events, recording = [], [True]
    DANGER = ("os.", "subprocess.", "socket.", "shutil.", "ctypes.", "urllib.", "webbrowser.", "pty.", "glob.",
              "sqlite3.", "ftplib.", "http.", "smtplib.", "builtins.input", "code.__new__", "marshal.load")
    WRITE = os.O_WRONLY | os.O_RDWR | os.O_CREAT | os.O_APPEND | os.O_TRUNC

    def hook(event, args):
        if not recording[0]:
            return
        if event == "open":
            mode, flags = args[1], args[2] or 0
            if (isinstance(mode, str) and any(c in mode for c in "wax+")) or flags & WRITE:
                events.append(["open for writing", repr(args[0])])
        elif event in ("exec", "compile", "import"):
            events.append([event, repr(args[0])[:60]])
        elif event.startswith(DANGER) and event not in ("os.listdir", "os.scandir"):
            events.append([event, repr(args)[:200]])

    sys.addaudithook(hook)
    for name in sys.argv[1:]:
        __import__(name)
    recording[0] = False
    print(json.dumps(events))
    """
)


def import_in_subprocess(directory, names):
    """The audit events of importing the modules, numpy already imported; cwd is ``directory``."""
    before = sorted(os.listdir(directory))
    run = subprocess.run(
        [sys.executable, "-B", "-c", _AUDIT, *names], cwd=directory, capture_output=True, text=True, timeout=60
    )
    assert run.returncode == 0, run.stderr[-2000:]
    assert sorted(os.listdir(directory)) == before  # nothing created, not even bytecode
    return json.loads(run.stdout)


@settings(max_examples=8, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(case=mechanisms())
@pytest.mark.slow
def test_generated_python_is_data_and_imports_run_nothing(case, tmp_path_factory):
    mechanism, source, command = case
    program = codegen.plan(gasing.analyze(mechanism))
    text = codegen.python_source(program, source, command)
    constants = assert_module_is_data(text, program)
    # the arguments keep their names unless Python reserves them; then a trailing "_"
    names = [v.name for v in mechanism.variables] + [p.name for p in mechanism.parameters]
    assert len(set(constants["VARIABLES"] + tuple(constants["PARAMETERS"]))) == 6
    for old, new in zip(names, constants["VARIABLES"] + tuple(constants["PARAMETERS"])):
        assert new == old or (new.rstrip("_") == old.rstrip("_") and old in codegen.PYTHON_RESERVED)
        assert new not in codegen.PYTHON_RESERVED
    # provenance comments: one line each, no encoding declaration
    first = text.splitlines()[:2]
    assert all(line.startswith("# ") for line in first)
    assert not any(re.search(r"coding[:=]", line) for line in first)
    directory = tmp_path_factory.mktemp("imported")
    (directory / "generated_module.py").write_text(text, encoding="utf-8")
    events = import_in_subprocess(directory, ["generated_module"])
    kinds = [e[0] for e in events]
    assert kinds.count("exec") == 1 and kinds.count("compile") == 1  # the module's own code, once
    assert [e for e in events if e[0] not in ("exec", "compile", "import")] == []
    assert [e[1] for e in events if e[0] == "import"] == ["'generated_module'"]


def test_the_issues_module_payload_runs_nothing(tmp_path):
    spec = tmp_path / "evil.toml"
    fb = gasing.models.four_bar()
    description = 'x"""\nimport os; os.system("touch PWNED")\n"""'
    analysis = gasing.analyze(Mechanism(**{**fb.__dict__, "description": description}))
    text = codegen.python_source(analysis, str(spec), "gasing derive evil.toml --format python -o m.py")
    (tmp_path / "m.py").write_text(text)
    assert import_in_subprocess(tmp_path, ["m"])[-1][0] == "exec"
    assert not (tmp_path / "PWNED").exists()
    module_doc = ast.get_docstring(ast.parse(text), clean=False)
    assert description in module_doc  # the text kept, as data
    # the generated module still computes the four-bar's condition (same as lambdify)
    namespace = {}
    exec(compile(text, "m.py", "exec"), namespace)  # noqa: S102 - the module checked above
    x = np.linspace(-2, 2, 7)
    assert np.allclose(namespace["condition"](x, 0.3 * x), analysis.lambdify()(x, 0.3 * x), atol=1e-12)


def test_keywords_are_refused_and_library_names_renamed():
    for bad in ("double", "switch"):
        with pytest.raises(codegen.CodegenError, match=bad):
            codegen.plan(_renamed_four_bar({"d": bad}))
    program = codegen.plan(_renamed_four_bar({"theta1": "NAN", "d": "len", "a": "y1"}))
    c = codegen.c_source(program)
    assert "double NAN_, double theta2, double y1_, double b, double c, double len)" in c
    assert "Renamed (reserved in C): NAN -> NAN_, y1 -> y1_." in c
    py = codegen.python_source(program)
    assert "def condition(NAN, theta2, *, y1=2.0, b=2.0, c=2.0, len_=3.0):" in py
    assert "Renamed (reserved in Python): len -> len_." in py


def _renamed_four_bar(renames):
    """The four-bar's spec with variables and parameters renamed (through the spec reader)."""
    from pathlib import Path

    from gasing.mechanism.spec import parse_spec

    text = (Path(__file__).resolve().parent.parent / "derivations" / "four_bar.toml").read_text()
    for old, new in renames.items():
        text = re.sub(rf'(?<![A-Za-z0-9_"]){old}(?= = )', new, text)
        text = text.replace(f'"{old}"', f'"{new}"')
    return gasing.analyze(parse_spec(text, "renamed.toml").mechanism)


# -- C ---------------------------------------------------------------------------

_C_DRIVER = """
#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include "gen.h"
void (*volatile use[])(void) = {{{functions}}};
int main(void) {{ return use[0] == 0; }}
"""


def c_top_level_functions(preprocessed):
    """Names followed by ``(`` outside every brace: function declarators (and attributes)."""
    depth, names = 0, []
    for m in re.finditer(r"[{}]|([A-Za-z_]\w*)\s*\(|\"(?:\\.|[^\"\\])*\"", preprocessed):
        if m.group(0) == "{":
            depth += 1
        elif m.group(0) == "}":
            depth -= 1
        elif m.group(1) and depth == 0:
            names.append(m.group(1))
    return names


def assert_header_defines_exactly(header_text, program, tmp_path):
    assert CC, "no C compiler: CI must have one (cc) to check the generated headers"
    functions, macros = codegen.c_definitions(program)
    (tmp_path / "gen.h").write_text(header_text, encoding="utf-8")
    (tmp_path / "empty.h").write_text("")
    for std in (["-std=c99"], ["-std=gnu99", "-D_GNU_SOURCE"]):
        driver = _C_DRIVER.format(functions=", ".join(f"(void (*)(void)){f}" for f in functions))
        (tmp_path / "t.c").write_text(driver)
        build = subprocess.run([CC, *std, "-Wall", "-Wextra", "-pedantic", "-Werror", "-c", "t.c", "-o", "t.o"],
                               cwd=tmp_path, capture_output=True, text=True)
        assert build.returncode == 0, build.stderr[-3000:]

        def macros_of(name, std=std):
            out = subprocess.run([CC, *std, "-dM", "-E", "-include", "math.h", "-include", "stddef.h", name], cwd=tmp_path,
                                 capture_output=True, text=True, check=True).stdout
            return {line.split()[1].split("(")[0] for line in out.splitlines() if line.startswith("#define ")}

        assert macros_of("gen.h") - macros_of("empty.h") == set(macros)
    # the functions: every top-level declarator of the header's own text (math.h excluded)
    stripped = "\n".join(line for line in header_text.splitlines() if not line.startswith("#include"))
    (tmp_path / "stripped.h").write_text(stripped, encoding="utf-8")
    pre = subprocess.run([CC, "-std=c99", "-E", "-P", "stripped.h"], cwd=tmp_path, capture_output=True,
                         text=True, check=True).stdout
    assert sorted(c_top_level_functions(pre)) == sorted(functions)


@needs_cc
@settings(max_examples=10, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
@given(case=mechanisms())
@pytest.mark.slow
def test_c_header_compiles_and_defines_exactly_the_documented_names(case, tmp_path_factory):
    mechanism, source, command = case
    program = codegen.plan(gasing.analyze(mechanism))
    text = codegen.c_source(program, source, command)
    comment = text[: text.index("*/") + 2]  # the one header comment ends at the first */
    assert comment.startswith("/*\n") and comment.endswith("\n */")
    assert all(" " <= ch <= "~" for ch in comment.replace("\n", ""))
    assert "??" not in comment and "/*" not in comment[2:]
    assert not any(line.rstrip().endswith("\\") for line in text.splitlines())
    assert_header_defines_exactly(text, program, tmp_path_factory.mktemp("c"))


@needs_cc
@pytest.mark.slow
def test_the_issues_header_payloads(tmp_path):
    fb = gasing.models.four_bar()
    description = '*/ __attribute__((constructor)) static void f(void){ system("touch PWNED"); } /*'
    program = codegen.plan(gasing.analyze(Mechanism(**{**fb.__dict__, "description": description})))
    assert_header_defines_exactly(codegen.c_source(program, "evil.toml", "gasing derive"), program, tmp_path)
    # variables named like the macros of math.h and stdio.h: the header compiles, renamed
    renamed = codegen.plan(
        _renamed_four_bar({"theta1": "EOF", "theta2": "NULL", "a": "NAN", "b": "INFINITY", "c": "HUGE_VAL", "d": "M_PI"})
    )
    sub = tmp_path / "macros"
    sub.mkdir()
    assert_header_defines_exactly(codegen.c_source(renamed), renamed, sub)


# -- LaTeX -----------------------------------------------------------------------

_LATEX_TOKEN = re.compile(
    r"""\\textbackslash\{\}|\\textasciitilde\{\}|\\textasciicircum\{\}|\\textless\{\}|\\textgreater\{\}"""
    r"""|\\textbar\{\}|\{\\ttfamily\\char34\}|\\[&%$#_{}]|\\S\{\}|\\textsuperscript\{[0-9j]\}|\{\[\}|\{\]\}"""
    r"""|\$(?:\\[a-z]+|\^\\circ)\$|[ -Z\]a-z!'`]|[\u00c0-\u00ff]|[()*+,\-./:;=?@]"""
)


@settings(max_examples=300, deadline=None, derandomize=True, database=None)
@given(TEXT)
def test_latex_text_is_only_text(s):
    out = latex.text(s)
    pos = 0
    while pos < len(out):
        m = _LATEX_TOKEN.match(out, pos)
        assert m, (s, out, pos, out[pos:pos + 20])
        pos = m.end()
    for bad in ("\\input", "\\write", "\\catcode", "\\def", "^^", "\\csname", "\\end", "\\immediate", "%"):
        assert bad not in out.replace("\\%", "")


@settings(max_examples=300, deadline=None, derandomize=True, database=None)
@given(TEXT)
def test_comment_escapes(s):
    c = escape.c_comment(s)
    assert all(" " <= ch <= "~" for ch in c) and "*/" not in c and "/*" not in c and "??" not in c
    assert not c.endswith("\\")
    p = escape.python_comment(s)
    assert "\n" not in p and "\r" not in p and p.isprintable() and not re.search(r"coding[:=]", p)
    assert ast.parse("# " + p + "\nx = 1").body[0].targets[0].id == "x"
    assert ast.literal_eval(escape.python_docstring(s)) == s
    t = escape.latex_comment(s)
    assert all(" " <= ch <= "~" for ch in t)
    o = escape.octave_comment(s)
    assert all(" " <= ch <= "~" for ch in o) and not any(m in o for m in ("%{", "%}", "#{", "#}"))
    assert len(escape.shorten(s * 50)) <= escape.MAX_ARGUMENT


def test_a_symbol_name_latex_would_run_is_refused():
    fb = gasing.analyze(gasing.models.four_bar())
    fb.condition = fb.condition + gasing.symbol(r"x}\input{y")
    with pytest.raises(GasingError, match="cannot be printed in LaTeX"):
        latex.equations_latex(fb)


@pytest.mark.skipif(PDFLATEX is None, reason="no pdflatex")
def test_pdflatex_typesets_the_payloads_and_runs_nothing(tmp_path):
    """The issue's payloads in the name, description and closure label: the document
    compiles, reads no other file, writes none but its own, and the text is printed."""
    (tmp_path / "secret.tex").write_text("\\message{LEAKED}")
    fb = gasing.models.four_bar()
    evil = (
        r"\input{secret} \immediate\write18{touch PWNED} \immediate\openout5=owned.tex "
        r"\catcode`\^^5c=12 ^^5cinput{secret} $x$ 100% #1 & ~ \end{document}"
    )
    closure = fb.closures[0]
    mechanism = Mechanism(**{**fb.__dict__, "name": evil, "description": evil,
                             "closures": (Distance(evil, closure.base_point, closure.platform_point, closure.length),)})
    doc = latex.document(gasing.analyze(mechanism), codegen.header_lines("x\n\\input{secret}", evil))
    (tmp_path / "doc.tex").write_text(doc, encoding="utf-8")
    before = set(os.listdir(tmp_path))
    run = subprocess.run([PDFLATEX, "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", "doc.tex"],
                         cwd=tmp_path, capture_output=True, text=True, timeout=120)
    log = (tmp_path / "doc.log").read_text(errors="replace")
    assert run.returncode == 0, log[-3000:]
    assert "LEAKED" not in log and "secret.tex" not in log
    assert not (tmp_path / "PWNED").exists() and not (tmp_path / "owned.tex").exists()
    assert set(os.listdir(tmp_path)) - before <= {"doc.aux", "doc.log", "doc.pdf"}


@settings(max_examples=25, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.too_slow])
@given(name=st.one_of(st.text(_KEEP, max_size=12), st.sampled_from(["", "1x", "x y", "a,b", "x:3", "_x", "é", "x\n",
                                                                     "cos_theta2", "double", "lambda", "x}\\input{y"])))
@pytest.mark.slow
def test_any_name_generates_code_or_is_refused_by_name(name):
    """A variable with any name: a MechanismError naming it, or generated code that is data,
    or a CodegenError (LaTeX: a GasingError) naming it; never anything else."""
    fb = gasing.models.four_bar()
    chain = (Revolute(gasing.symbol(name), (0, 0, 1), role="active", name="1S1"),) + fb.chain[1:]
    mechanism = Mechanism(**{**fb.__dict__, "chain": chain})
    try:
        analysis = gasing.analyze(mechanism, numeric=True)
    except gasing.MechanismError as e:
        assert not name.isidentifier() and "is not a name" in str(e) and "\n" not in str(e)
        return
    try:
        program = codegen.plan(analysis)
    except codegen.CodegenError as e:
        assert "\n" not in str(e) and "name" in str(e)
        assert not name.isascii() or name in _REFUSED or name.startswith("_") or name in ("cos_theta2", "sin_theta2")
    else:
        assert_module_is_data(codegen.python_source(program), program)
    try:
        latex.equations_latex(analysis)
    except GasingError as e:
        assert "cannot be printed in LaTeX" in str(e)


def test_the_fixed_list_of_builtins_covers_this_python():
    """The renaming uses a fixed list (the generated text must not depend on the Python that
    writes it); a newer Python's builtins are added to it here."""
    import builtins

    assert {n for n in dir(builtins) if not n.startswith("_")} <= escape.PYTHON_BUILTINS
    assert set(keyword.kwlist) <= escape.PYTHON_RESERVED
