"""The command line against issue #9's cases: hostile specs, bad arguments, exit statuses."""

import ast
import io
import re
import shutil
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

from gasing import cli

ROOT = Path(__file__).resolve().parent.parent
FOUR_BAR = (ROOT / "derivations" / "four_bar.toml").read_text(encoding="utf-8")
FIG4A = ["theta1=0", "theta2=0", "d3=1.5", "theta4=0", "theta5=0"]
REGULAR = ["theta1=0.3", "theta2=0.2", "d3=1.5", "theta4=pi/10", "theta5=-0.2"]
CC = shutil.which("cc")


def run(*argv):
    out, err = io.StringIO(), io.StringIO()
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # no numpy warnings on the way
        code = cli.main(list(argv), stdout=out, stderr=err)
    err = "\n".join(line for line in err.getvalue().splitlines() if not line.startswith("gasing: deriving"))
    return code, out.getvalue(), err


def spec_with(tmp_path, name, **fields):
    text = FOUR_BAR
    for key, value in fields.items():
        toml = '"' + "".join(
            "\\" + ch if ch in '"\\' else f"\\u{ord(ch):04x}" if ord(ch) < 0x20 or ord(ch) == 0x7F else ch
            for ch in value
        ) + '"'
        text = re.sub(rf"(?m)^{key} = .*$", lambda m, key=key, toml=toml: f"{key} = {toml}", text, count=1)
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


EVIL = {
    "python": 'x"""\nimport os; os.system("touch PWNED")\n"""',
    "c": '*/ __attribute__((constructor)) static void f(void){ system("touch PWNED"); } /*',
    "backslash": r"\input{/etc/passwd} $\x",
}


@pytest.mark.parametrize("payload", list(EVIL))
@pytest.mark.slow
def test_hostile_descriptions_generate_inert_files(tmp_path, payload, monkeypatch):
    monkeypatch.chdir(tmp_path)
    spec = spec_with(tmp_path, "evil.toml", description=EVIL[payload])
    for fmt, out in (("python", "m.py"), ("c", "m.h"), ("latex", "m.tex")):
        code, _, err = run("derive", str(spec), "--format", fmt, "-o", out)
        assert code == 0, err
    module = (tmp_path / "m.py").read_text()
    assert EVIL[payload] in ast.get_docstring(ast.parse(module), clean=False)  # parses; the text is data
    header = (tmp_path / "m.h").read_text()
    assert header.index("*/") == header.index(" */\n#ifndef") + 1  # the first comment ends where it should
    tex = (tmp_path / "m.tex").read_text()
    assert "\\input{" not in tex and "\\x" not in tex.replace("\\textbackslash{}x", "")
    if CC:
        (tmp_path / "t.c").write_text('#include "m.h"\nint main(void){return 0;}\n')
        build = subprocess.run([CC, "-std=c99", "-Wall", "-Werror", "t.c", "-o", "t", "-lm"], cwd=tmp_path,
                               capture_output=True, text=True)
        assert build.returncode == 0, build.stderr
        subprocess.run(["./t"], cwd=tmp_path, check=True)
    subprocess.run([sys.executable, "-c", "import m"], cwd=tmp_path, check=True)
    assert not (tmp_path / "PWNED").exists()


@pytest.mark.skipif(CC is None, reason="no C compiler")
def test_variables_named_like_c_macros_compile(tmp_path):
    text = FOUR_BAR
    for old, new in [("theta1", "NAN"), ("theta2", "INFINITY"), ("d", "M_PI"), ("c", "EOF"), ("b", "NULL"),
                     ("a", "HUGE_VAL")]:
        text = re.sub(rf'(?m)^{old} = ', f"{new} = ", text)
        text = text.replace(f'"{old}"', f'"{new}"')
    (tmp_path / "macros.toml").write_text(text)
    code, _, err = run("derive", str(tmp_path / "macros.toml"), "--format", "c", "-o", str(tmp_path / "m.h"))
    assert code == 0, err
    (tmp_path / "t.c").write_text('#include <stdio.h>\n#include "m.h"\n'
                                  'int main(void){return four_bar_condition(0.1, 0.2, 2, 2, 2, 3) == 0.0;}\n')
    build = subprocess.run([CC, "-std=c99", "-Wall", "-Werror", "t.c", "-o", "t", "-lm"], cwd=tmp_path,
                           capture_output=True, text=True)
    assert build.returncode == 0, build.stderr
    assert subprocess.run(["./t"], cwd=tmp_path).returncode == 0


@pytest.mark.parametrize("tol", ["-1", "nan", "2", "0", "1", "inf", "x", "1e-300", "1e-15"])
def test_tol_outside_the_unit_interval_is_a_usage_error(tol):
    code, out, err = run("check", "rrprr_3sps", "--at", *FIG4A, "--tol", tol)
    assert code == cli.EXIT_USAGE and out == ""
    assert err.startswith("gasing: error: argument --tol: ") and "between 1e-14 and 1" in err and "\n" not in err


def test_the_readme_configurations_keep_their_verdicts():
    code, out, _ = run("check", "rrprr_3sps", "--at", *FIG4A, "--tol", "1e-3")
    assert code == 0 and "  singular:" in out and "uncontrollable twist: rotation" in out
    code, out, _ = run("check", "rrprr_3sps", "--at", *REGULAR, "--tol", "0.001")
    assert code == 0 and "not singular" in out and "twist" not in out


def test_huge_values_are_a_clear_error_not_a_wrong_diagnosis():
    code, out, err = run("check", "rrprr_3sps", "--at", "theta1=0", "theta2=0", "d3=1e200", "theta4=0", "theta5=0")
    assert code == cli.EXIT_USAGE and out == ""
    assert err == "gasing: error: argument --at: d3: 1e+200 is out of range; values are finite with magnitude " \
                  "at most 1e+06 (see `gasing check --help`)"
    code, out, err = run("check", "rrprr_3sps", "--at", "theta1=0", "theta2=0", "d3=1e6", "theta4=0", "theta5=0")
    assert code == 0 and "  singular:" in out and err == ""  # Fig. 4a is singular for every d3 > 0


def test_a_spec_that_is_not_utf8_is_named(tmp_path):
    path = tmp_path / "latin1.toml"
    path.write_bytes(b'name = "caf\xe9"\n')
    code, out, err = run("derive", str(path))
    assert code == cli.EXIT_FAILURE and out == ""
    assert err == f"gasing: {path}: not UTF-8 text (byte 0xe9 at offset 11, line 1); save the spec as UTF-8"


def test_long_arguments_are_shortened_in_messages(tmp_path):
    for argv in (["derive", "x" * 100_000], ["check", "four_bar", "--at", "theta1=" + "1" * 100_000],
                 ["derive", "four_bar", "--param", "a" * 100_000 + "=1"]):
        code, _, err = run(*argv)
        assert code in (cli.EXIT_FAILURE, cli.EXIT_USAGE)
        assert len(err) <= cli.MAX_MESSAGE + 10 and "more]" in err and "\n" not in err


def test_fail_if_singular_exits_3():
    assert run("check", "rrprr_3sps", "--at", *FIG4A, "--fail-if-singular")[0] == cli.EXIT_SINGULAR
    assert run("check", "rrprr_3sps", "--at", *FIG4A, "--fail-if-singular", "--json")[0] == cli.EXIT_SINGULAR
    assert run("check", "rrprr_3sps", "--at", *REGULAR, "--fail-if-singular")[0] == cli.EXIT_OK
    assert run("check", "rrprr_3sps", "--at", *FIG4A)[0] == cli.EXIT_OK


def test_nothing_is_written_when_a_command_fails(tmp_path):
    out = tmp_path / "out.py"
    bad = tmp_path / "bad.toml"
    bad.write_text("name = [")
    assert run("derive", str(bad), "--format", "python", "-o", str(out))[0] == cli.EXIT_FAILURE
    assert not out.exists()
    # a name code generation refuses (a C keyword): the spec reads, the output is not written
    spec = tmp_path / "kw.toml"
    spec.write_text(FOUR_BAR.replace('"d"', '"double"').replace("\nd = 3", "\ndouble = 3"))
    out.write_text("previous")
    code, _, err = run("derive", str(spec), "--format", "c", "-o", str(out))
    assert code == cli.EXIT_FAILURE and "'double'" in err
    assert out.read_text() == "previous"  # untouched
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.toml", "kw.toml", "out.py"]  # no temporary left


def test_terminal_escapes_in_a_spec_do_not_reach_the_terminal(tmp_path):
    spec = spec_with(tmp_path, "esc.toml", description="\x1b]0;owned\x07\x1b[2J red\rline")
    code, out, _ = run("derive", str(spec))
    assert code == 0 and "\x1b" not in out and "\r" not in out and "\\x1b]0;owned" in out


def test_exit_statuses_are_documented_in_help_and_readme():
    code, out, _ = run("--help")
    assert code == 0
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    for status, meaning in cli.EXIT_STATUSES:
        assert f"  {status}  {meaning}" in out
        assert re.search(rf"^\| {status} \| .+ \|$", readme, re.M), status
    assert (cli.EXIT_OK, cli.EXIT_FAILURE, cli.EXIT_USAGE, cli.EXIT_SINGULAR, cli.EXIT_UNDECIDED) == (0, 1, 2, 3, 4)
    for command in ("derive", "check"):
        assert "exit status:" in run(command, "--help")[1]


def test_a_leg_singularity_is_a_singular_verdict_not_a_failure():
    """d3 = 0 makes ¹S2 and ¹S4 coincide (the independent model says so): `check` reports a
    leg singularity as singular — exit 3 with --fail-if-singular, 0 without — not a failure."""
    import json

    import independent as ind
    import numpy as np

    at = ["theta1=0.2", "theta2=0.1", "d3=0", "theta4=0.3", "theta5=0.4"]
    s = ind.rrprr_screws(0.2, 0.1, 0.0, 0.3, 0.4)
    assert np.linalg.matrix_rank(np.array([s[1], s[3]]), tol=1e-12) == 1  # independent: 1S2 ∥ 1S4 through O
    code, out, err = run("check", "rrprr_3sps", "--at", *at, "--fail-if-singular")
    assert code == cli.EXIT_SINGULAR, err
    assert "leg singularity" in out and "1S2" in out and "1S4" in out
    code, out, _ = run("check", "rrprr_3sps", "--at", *at, "--json")
    data = json.loads(out)
    assert code == cli.EXIT_OK and data["singular"] is True and data["twist"] is None
    assert {"leg": "1", "joints": ["1S2", "1S4"]} in data["leg_singular"]
