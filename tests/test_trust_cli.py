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


# -- issue #18: files -------------------------------------------------------------------------

import os  # noqa: E402
import stat  # noqa: E402
import threading  # noqa: E402

IS_ROOT = hasattr(os, "geteuid") and os.geteuid() == 0
PATH_CSV = "theta1,theta2,d3,theta4,theta5\n0.3,0.2,1.5,0.31,-0.2\n0.35,0.2,1.5,0.31,-0.2\n"


def bounded(*argv, stdin=None, seconds=60, memory=1536 << 20):
    """``python -m gasing ARGV`` in a subprocess under the test's own budget: killed after
    ``seconds``, its address space capped at ``memory`` bytes (a resource case fails by
    exceeding them)."""
    import resource

    def limit():
        resource.setrlimit(resource.RLIMIT_AS, (memory, memory))

    env = dict(os.environ, PYTHONPATH=str(ROOT))
    return subprocess.run([sys.executable, "-m", "gasing", *argv], input=stdin, capture_output=True, text=True,
                          timeout=seconds, preexec_fn=limit, env=env, cwd=ROOT)


def test_o_empty_is_a_usage_error_not_stdout():
    code, out, err = run("derive", "four_bar", "-o", "")
    assert code == cli.EXIT_USAGE and out == "" and "empty file name" in err


def test_o_equal_to_an_input_is_refused(tmp_path):
    spec = tmp_path / "fb.toml"
    spec.write_text(FOUR_BAR, encoding="utf-8")
    (tmp_path / "link.toml").symlink_to(spec)
    for out in (spec, tmp_path / "link.toml", tmp_path / "." / "fb.toml"):
        code, stdout, err = run("derive", str(spec), "-o", str(out))
        assert code == cli.EXIT_USAGE and stdout == "" and "input file" in err, err
        assert spec.read_text(encoding="utf-8") == FOUR_BAR
    scan = tmp_path / "scan.toml"
    scan.write_text((ROOT / "derivations" / "rrprr_3sps.toml").read_text(encoding="utf-8"), encoding="utf-8")
    before = scan.read_text(encoding="utf-8")
    code, _, err = run("scan", str(scan), "--param", "r_b=2:3:2", "--box", "theta1=0:0.1", "theta2=0:0.1",
                       "d3=1:2", "theta4=0:0.1", "theta5=0:0.1", "--samples", "10", "-o", str(scan))
    assert code == cli.EXIT_USAGE and "input file" in err and scan.read_text(encoding="utf-8") == before


def test_o_writes_through_a_symlink(tmp_path):
    real = tmp_path / "real.txt"
    real.write_text("old")
    link = tmp_path / "link.txt"
    link.symlink_to(real)
    assert run("derive", "four_bar", "-o", str(link))[0] == 0
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert real.read_text().startswith("four_bar: ")
    dangling = tmp_path / "dangling.txt"
    dangling.symlink_to(tmp_path / "new.txt")
    assert run("derive", "four_bar", "-o", str(dangling))[0] == 0
    assert dangling.is_symlink() and (tmp_path / "new.txt").read_text().startswith("four_bar: ")


def test_o_writes_into_a_fifo_and_leaves_it_a_fifo(tmp_path):
    fifo = tmp_path / "out.fifo"
    os.mkfifo(fifo)
    got = []

    def read():
        with open(fifo, "rb") as f:
            got.append(f.read())

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    assert run("derive", "four_bar", "-o", str(fifo))[0] == 0
    reader.join(30)
    assert got and got[0].decode().startswith("four_bar: ")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.fifo"]  # no temporary left beside it


@pytest.mark.skipif(not IS_ROOT, reason="device nodes: mknod needs root (a FIFO and a symlink cover the rest)")
def test_o_writes_to_a_device_in_place(tmp_path):
    null, full = tmp_path / "null", tmp_path / "full"
    os.mknod(null, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    os.mknod(full, stat.S_IFCHR | 0o666, os.makedev(1, 7))
    assert run("derive", "four_bar", "-o", str(null))[0] == 0
    code, out, err = run("derive", "four_bar", "-o", str(full))
    assert code == cli.EXIT_FAILURE and out == "" and err == f"gasing: {full}: No space left on device"
    for node in (null, full):
        assert stat.S_ISCHR(os.lstat(node).st_mode)  # still the device, not a regular file
    assert sorted(p.name for p in tmp_path.iterdir()) == ["full", "null"]


def test_o_keeps_the_whole_or_nothing_replace_of_a_regular_file(tmp_path):
    out = tmp_path / "m.py"
    out.write_text("previous")
    os.chmod(out, 0o644)
    assert run("derive", "four_bar", "--format", "python", "-o", str(out))[0] == 0
    assert out.read_text().startswith("# Generated by gasing") and not out.is_symlink()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.py"]


@pytest.mark.slow
def test_a_fifo_spec_or_waypoint_file_is_refused_not_waited_on(tmp_path):
    fifo = tmp_path / "spec.toml"
    os.mkfifo(fifo)
    result = bounded("derive", str(fifo), seconds=30)
    assert result.returncode == cli.EXIT_FAILURE and "FIFO" in result.stderr and result.stdout == ""
    result = bounded("path", "rrprr_3sps", "--waypoints", str(fifo), seconds=60)
    assert result.returncode == cli.EXIT_FAILURE and "FIFO" in result.stderr, result.stderr


@pytest.mark.slow
def test_a_spec_on_stdin_is_read_under_the_cap():
    result = bounded("derive", "-", stdin=FOUR_BAR, seconds=60)
    assert result.returncode == 0 and result.stdout.startswith("four_bar: "), result.stderr
    result = bounded("derive", "-", stdin="#" * ((1 << 20) + 10), seconds=60)
    assert result.returncode == cli.EXIT_FAILURE and "larger than" in result.stderr


@pytest.mark.slow
def test_waypoints_from_dev_zero_are_refused_within_budget():
    result = bounded("path", "rrprr_3sps", "--waypoints", "/dev/zero", seconds=60)
    assert result.returncode == cli.EXIT_FAILURE and "device" in result.stderr and "Traceback" not in result.stderr


@pytest.mark.slow
def test_a_million_row_waypoint_file_is_refused_within_budget(tmp_path):
    big = tmp_path / "big.csv"
    with open(big, "w") as f:
        f.write("theta1,theta2,d3,theta4,theta5\n")
        f.writelines(f"{0.3 + 1e-7 * i:.9f},0.2,1.5,0.31,-0.2\n" for i in range(10**6))
    assert 25e6 < big.stat().st_size < 32 << 20  # under the byte cap: the row cap stops it
    result = bounded("path", "rrprr_3sps", "--waypoints", str(big), seconds=120)
    assert result.returncode == cli.EXIT_FAILURE, result.stderr
    assert f"more than {cli.regions.MAX_WAYPOINTS} waypoints" in result.stderr


def test_waypoint_file_caps_and_progress(tmp_path, monkeypatch):
    path = tmp_path / "w.csv"
    path.write_text("theta1,theta2,d3,theta4,theta5\n" + "0.3,0.2,1.5,0.31,-0.2\n" * 30)
    names = ["theta1", "theta2", "d3", "theta4", "theta5"]
    monkeypatch.setattr(cli.regions, "MAX_WAYPOINTS", 20)
    with pytest.raises(cli.regions.GasingError, match=r"line 22: more than 20 waypoints"):
        cli.regions.read_waypoints(path, names)
    monkeypatch.setattr(cli.regions, "MAX_WAYPOINTS", 100)
    monkeypatch.setattr(cli.regions, "MAX_WAYPOINT_BYTES", 100)
    with pytest.raises(cli.regions.GasingError, match=r"larger than the limit of 100 bytes"):
        cli.regions.read_waypoints(path, names)


# -- issue #18: inputs accepted or refused wrongly, exit statuses ------------------------------

BOX_ARGS = ["theta1=0.2:0.3", "theta2=0.2:0.3", "d3=1:2", "theta4=0.2:0.3", "theta5=0.2:0.3"]


@pytest.mark.parametrize("value", ["١", "1٠5", "१", "１"])
def test_unicode_digits_are_not_numbers(value):
    code, out, err = run("check", "four_bar", "--at", f"theta1={value}", "theta2=0")
    assert code == cli.EXIT_USAGE and out == "" and "unexpected character" in err, err


def test_unicode_digits_in_a_spec_are_refused(tmp_path):
    spec = tmp_path / "u.toml"
    spec.write_text(FOUR_BAR.replace("a = 2", 'a = "1٠5"'), encoding="utf-8")
    code, _, err = run("derive", str(spec))
    assert code == cli.EXIT_FAILURE and "unexpected character '٠'" in err


@pytest.mark.parametrize("argv, status, match", [
    (["certify", "rrprr_3sps", "--box", *BOX_ARGS, "--depth", "-1"], cli.EXIT_USAGE, "--depth"),
    (["certify", "rrprr_3sps", "--box", *BOX_ARGS, "--depth", "1000"], cli.EXIT_USAGE, "--depth"),
    (["check", "rrprr_3sps", "--at", *FIG4A, "r_b=1e5"], cli.EXIT_USAGE, r"r_b: 100000 is out of range"),
    (["certify", "rrprr_3sps", "--box", "theta1=-1e308:1e308", *BOX_ARGS[1:]], cli.EXIT_USAGE,
     r"theta1: -1e\+308 is out of range"),
    (["scan", "rrprr_3sps", "--param", "r_b=1:1e9:2", "--box", *BOX_ARGS], cli.EXIT_USAGE, "r_b: 1e"),
    (["scan", "rrprr_3sps", "--param", "r_b=1:2:100000", "--param", "r_p=0.5:1:100000", "--box", *BOX_ARGS],
     cli.EXIT_USAGE, r"100000 × 100000 = 1e\+10 designs, more than the limit of 1000000"),
    (["scan", "rrprr_3sps", "--param", "r_b=1:2:2", "--box", *BOX_ARGS, "--scheduler", "not a url"], cli.EXIT_USAGE,
     "expected an address"),
    (["check", "rrprr_3sps", "--at", "theta1=" + "9" * 9000, *FIG4A[1:]], cli.EXIT_USAGE, "at most 400"),
    (["check", "rrprr_3sps", "--at", "theta1=1e-300*1e-300", *FIG4A[1:]], cli.EXIT_USAGE, "beyond double precision"),
], ids=lambda v: " ".join(v)[:60] if isinstance(v, list) else str(v)[:20])
def test_bad_arguments_exit_as_the_table_says(argv, status, match):
    code, out, err = run(*argv)
    assert code == status and out == "", (code, err)
    assert re.search(match, err) and err.count("\n") == 0 and "internal error" not in err, err


def test_a_waypoint_beyond_the_limits_is_named(tmp_path):
    path = tmp_path / "w.csv"
    path.write_text("theta1,theta2,d3,theta4,theta5\n0,0,1,0,0\n0,0,1e300,0,0\n")
    code, out, err = run("path", "rrprr_3sps", "--waypoints", str(path))
    assert code == cli.EXIT_FAILURE and out == ""
    assert err == f"gasing: {path}: line 3, column d3: 1e+300 is out of range; values are finite with magnitude at most 1e+06"


def test_a_duplicate_waypoint_column_is_named(tmp_path):
    path = tmp_path / "w.csv"
    path.write_text("theta1,theta2,theta1,d3,theta4,theta5\n0,0,0,1,0,0\n0,0,0,1,0,0\n")
    code, _, err = run("path", "rrprr_3sps", "--waypoints", str(path))
    assert code == cli.EXIT_FAILURE and "column theta1 given twice" in err and "no column" not in err


@pytest.mark.slow
@pytest.mark.parametrize("value, match", [
    ("9" * 9000, "number of 9000 digits"), ("1e-300*1e-300 + d", "magnitude about 1e-600 is beyond double precision"),
    ("((a+b+c+d)**100)**100", "expands to about .* terms of degree .*; the limit is 10000 terms and degree 100"),
    ("(a+b+c+d)**100", r"expands to about 1.77e\+05 terms of degree 100"),
], ids=lambda v: str(v)[:24])
def test_spec_values_beyond_the_budgets_are_refused_within_the_tests_budget(tmp_path, value, match):
    spec = spec_with(tmp_path, "big.toml")
    spec.write_text(FOUR_BAR.replace('vector = ["a", 0, 0]', f'vector = ["{value}", 0, 0]'), encoding="utf-8")
    result = bounded("derive", str(spec), seconds=60, memory=1536 << 20)
    assert result.returncode == cli.EXIT_FAILURE and result.stdout == "", result.stderr
    assert re.search(match, result.stderr) and "internal error" not in result.stderr, result.stderr


def test_ctrl_c_is_one_line_and_exit_130(monkeypatch):
    def interrupted(args, stdout, stderr):
        raise KeyboardInterrupt

    monkeypatch.setitem(cli.COMMANDS, "list", interrupted)
    code, out, err = run("list")
    assert code == 130 == cli.EXIT_INTERRUPTED and out == "" and err == "gasing: interrupted"


@pytest.mark.slow
def test_sigint_during_a_certification_exits_130_without_a_traceback():
    import pty
    import signal

    env = dict(os.environ, PYTHONPATH=str(ROOT))
    box = ["theta1=-0.05:0.05", "theta2=-0.05:0.05", "theta4=-0.05:0.05", "theta5=-0.05:0.05", "d3=1.4:1.6"]
    leader, follower = pty.openpty()  # progress is shown on a terminal only
    proc = subprocess.Popen([sys.executable, "-m", "gasing", "certify", "rrprr_3sps", "--box", *box, "--depth", "30"],
                            stdout=subprocess.DEVNULL, stderr=follower, env=env, cwd=ROOT)
    os.close(follower)
    seen = b""
    try:
        while b"\n" not in seen:  # progress, once a step takes half a second: the work is under way
            seen += os.read(leader, 4096)
        assert seen.startswith(b"gasing: "), seen
        proc.send_signal(signal.SIGINT)
        proc.wait(timeout=60)
        while True:
            try:
                chunk = os.read(leader, 4096)
            except OSError:  # the child closed the terminal
                break
            if not chunk:
                break
            seen += chunk
    finally:
        proc.kill()
        os.close(leader)
    err = seen.decode("utf-8", "replace").replace("\r\n", "\n")
    assert proc.returncode == 130 and "Traceback" not in err and err.strip().splitlines()[-1] == "gasing: interrupted"
    assert "KeyboardInterrupt" not in err


# -- issue #18: one escaping policy for every text output ---------------------------------------

ESCAPES = "\x1b]0;owned\x07\x1b[2J\r"


def test_terminal_escapes_reach_no_text_output(tmp_path):
    """A spec named with terminal escapes: certify and path text, repr(Analysis) and API error
    messages show them escaped (derive and check did already)."""
    import gasing
    from gasing.mechanism.spec import parse_spec

    text = (ROOT / "derivations" / "rrprr_3sps.toml").read_text(encoding="utf-8")
    spec = tmp_path / "esc.toml"
    spec.write_text(re.sub(r'(?m)^name = .*$', lambda _: 'name = "rr\\u001b]0;owned\\u0007\\u001b[2J\\r"', text,
                           count=1), encoding="utf-8")
    code, out, err = run("certify", str(spec), "--box", *BOX_ARGS, "--depth", "2")
    assert code in (0, 3, 4) and "\x1b" not in out + err and "\r" not in out and "\\x1b]0;owned" in out
    waypoints = tmp_path / "w.csv"
    waypoints.write_text(PATH_CSV)
    code, out, err = run("path", str(spec), "--waypoints", str(waypoints))
    assert code == 0 and "\x1b" not in out + err and "\\x1b[2J" in out, err
    analysis = gasing.analyze(parse_spec(spec.read_text(encoding="utf-8"), str(spec)).mechanism, numeric=True)
    assert "\x1b" not in repr(analysis) and "\\x1b" in repr(analysis)
    with pytest.raises(gasing.GasingError) as info:
        analysis.mechanism.with_parameters(**{"x" + ESCAPES: 1})
    assert "\x1b" not in str(info.value) and "\r" not in str(info.value)
    assert "\x1b" not in str(gasing.errors.SpecError("leg " + ESCAPES))  # every gasing error prints escaped


@pytest.mark.parametrize("name", ["endspmd", "endarguments", "arguments", "spmd", "endparfor", "get", "set"])
def test_octave_reserved_words_are_renamed(tmp_path, name):
    from gasing.export import octave

    spec = tmp_path / "o.toml"
    spec.write_text(FOUR_BAR.replace("\nd = 3", f"\n{name} = 3").replace('"d"', f'"{name}"'), encoding="utf-8")
    code, out, err = run("derive", str(spec), "--format", "octave")
    assert code == 0, err
    header = next(line for line in out.splitlines() if line.startswith("function ["))
    assert f" {name}_)" in header and f"{name} -> {name}_" in out
    assert name in octave.OCTAVE_RESERVED
    assert not re.search(rf"(?m)^\s*{name}\b", out)  # never a statement that begins with the keyword


def test_an_octave_function_name_is_capped():
    import gasing
    from gasing.export import octave
    from gasing.mechanism.spec import parse_spec

    long = parse_spec(re.sub(r'(?m)^name = .*$', f'name = "{"n" * 20_000}"', FOUR_BAR, count=1), "long.toml")
    with pytest.raises(gasing.GasingError, match=f"has 20000 characters; MATLAB and Octave keep at most "
                                                 f"{octave.NAME_LENGTH_MAX}") as info:
        octave.octave_source(gasing.analyze(long.mechanism))
    assert len(str(info.value)) < 400
    ok = parse_spec(re.sub(r'(?m)^name = .*$', f'name = "{"n" * 63}"', FOUR_BAR, count=1), "ok.toml")
    assert f"= {'n' * 63}(theta1" in octave.octave_source(gasing.analyze(ok.mechanism))


def test_latex_with_a_double_quote_compiles(tmp_path):
    from tools import require_tool

    pdflatex = require_tool("pdflatex", "the LaTeX export is compiled")
    spec = spec_with(tmp_path, "q.toml", description='the "quoted" four-bar <a|b> ~ \\ ^')
    code, _, err = run("derive", str(spec), "--format", "latex", "-o", str(tmp_path / "q.tex"))
    assert code == 0, err
    tex = (tmp_path / "q.tex").read_text()
    assert "textquotedbl" not in tex
    build = subprocess.run([pdflatex, "-interaction=nonstopmode", "-halt-on-error", "q.tex"], cwd=tmp_path,
                           capture_output=True, text=True, timeout=120)
    assert build.returncode == 0, build.stdout[-2000:]


# -- issue #18: text output of huge polynomials ---------------------------------------------------


def test_huge_polynomials_are_summarised_in_text_unless_full():
    import sympy as sp

    from gasing.cli import derive

    x, y = sp.symbols("x y")
    big = sp.expand((1 + x + y) ** 30)  # 496 terms
    short = derive.polynomial_text(big)
    assert short.endswith(f" + ... ({len(big.args)} terms in all) = 0") and len(short) < 200
    whole = derive.polynomial_text(big, full=True)
    assert "..." not in whole and sp.expand(sp.sympify(whole.removesuffix(" = 0")) - big) == 0
    small = sp.expand((1 + x) ** 3)
    assert derive.polynomial_text(small) == derive.polynomial_text(small, full=True)


@pytest.mark.slow
def test_derive_text_summarises_a_large_condition_and_full_prints_it():
    code, out, err = run("derive", "planar_4rrr", "--numeric")
    assert code == 0, err
    assert re.search(r"\+ \.\.\. \(\d+ terms in all\) = 0", out) and "--full prints them whole" in out
    code, whole, err = run("derive", "planar_4rrr", "--numeric", "--full")
    assert code == 0 and "terms in all" not in whole and len(whole) > 2 * len(out)


# -- issue #18: messages that said the wrong thing -------------------------------------------------


def test_an_axis_of_length_1e_300_is_too_short_not_dependent(tmp_path):
    spec = tmp_path / "ax.toml"
    spec.write_text(FOUR_BAR.replace("axis = [1, 0, 0]", 'axis = ["1e-300", 0, 0]', 1), encoding="utf-8")
    code, _, err = run("derive", str(spec))
    assert code == cli.EXIT_FAILURE and "axis too short (length 1e-300)" in err and "depend" not in err


def test_long_paths_are_echoed_at_200_characters(tmp_path):
    far = tmp_path / ("d" * 200) / ("e" * 200)
    for argv in (["derive", str(far / "spec.toml")], ["derive", "four_bar", "-o", str(far / "out.txt")],
                 ["path", "rrprr_3sps", "--waypoints", str(far / "w.csv")]):
        code, _, err = run(*argv)
        assert code == cli.EXIT_FAILURE and "more]" in err, err
        assert len(err) < 300, (len(err), err)
