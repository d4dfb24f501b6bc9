"""The ``gasing`` command: thin over the library, one-line errors, the documented exit statuses
(1 a runtime failure, 2 a usage error)."""

import importlib.util
import io
import json
import math
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

import gasing
from gasing import cli, paper
from gasing.mechanism.expr import parse

DERIVATIONS = Path(__file__).resolve().parent.parent / "derivations"


def run(*argv):
    out, err = io.StringIO(), io.StringIO()
    code = cli.main(list(argv), stdout=out, stderr=err)
    return code, out.getvalue(), err.getvalue()


def names_of(analysis):
    return {s.name: s for s in analysis.variables + tuple(analysis.parameters)}


def test_list_shows_every_bundled_mechanism():
    code, out, _ = run("list")
    assert code == 0
    lines = out.splitlines()
    assert [line.split()[0] for line in lines] == list(gasing.models.BUNDLED)
    for line, name in zip(lines, gasing.models.BUNDLED):
        assert gasing.models.bundled(name).description in line


@pytest.mark.parametrize("target", ["four_bar", str(DERIVATIONS / "rrprr_3sps.toml")])
def test_derive_json_is_the_analysis(target):
    code, out, err = run("derive", target, "--format", "json")
    assert code == 0, err
    data = json.loads(out)
    a = gasing.analyze(gasing.models.bundled(data["name"]))
    names = names_of(a)
    assert [v["name"] for v in data["variables"]] == [v.name for v in a.variables]
    assert data["parameters"] == {p.name: float(v) for p, v in a.parameters.items()}
    assert sp.simplify(parse(data["condition"], names) - a.condition) == 0
    assert len(data["constraint"]) == len(a.constraint)
    for text, c in zip(data["constraint"], a.constraint):
        assert sp.simplify(parse(text, names) - c) == 0
    for item, (label, c) in zip(data["closures"], a.closures):
        assert item["label"] == label and sp.simplify(parse(item["expression"], names) - c) == 0
    for item, f in zip(data["factors"], a.factors):
        assert item["kind"] == f.kind and item["multiplicity"] == f.multiplicity
        assert sp.simplify(parse(item["expression"], names) - f.expr) == 0


def test_derive_numeric_and_param():
    code, out, _ = run("derive", "four_bar", "--format", "json", "--numeric", "--param", "d=5/2")
    assert code == 0
    data = json.loads(out)
    assert data["numeric"] and data["free_parameters"] == [] and data["parameters"]["d"] == 2.5
    a = gasing.analyze(gasing.models.four_bar().with_parameters(d=sp.Rational(5, 2)), numeric=True)
    assert sp.simplify(parse(data["condition"], names_of(a)) - a.condition) == 0
    assert a.condition.free_symbols <= set(a.variables)


def test_derive_text_has_every_part():
    code, out, _ = run("derive", "four_bar")
    assert code == 0
    a = gasing.analyze(gasing.models.four_bar())
    for f in a.factors:
        assert f.kind in out and f.meaning in out or f.kind == "constant"
    assert out.count(" = 0") >= 1 + len(a.constraint) + len(a.closures)


def test_derive_python_module_is_importable(tmp_path):
    path = tmp_path / "fb.py"
    code, _, err = run("derive", "four_bar", "--format", "python", "-o", str(path), "--param", "a=5/2")
    assert code == 0, err
    spec = importlib.util.spec_from_file_location("fb", path)
    m = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(m)
    assert m.PARAMETERS["a"] == 2.5
    a = gasing.analyze(gasing.models.four_bar())
    x = np.linspace(-3, 3, 50)
    assert np.allclose(m.condition(x, 0.7 * x, a=2.5), a.lambdify()(x, 0.7 * x, a=2.5), atol=1e-12)
    assert "gasing derive four_bar --format python --param a=5/2" in path.read_text().splitlines()[1]


@pytest.mark.skipif(shutil.which("cc") is None, reason="no C compiler")
def test_derive_c_header_compiles(tmp_path):
    header = tmp_path / "rr.h"
    code, _, _ = run("derive", "rrprr_3sps", "--format", "c", "-o", str(header))
    assert code == 0
    (tmp_path / "t.c").write_text('#include "rr.h"\nint main(void){return rrprr_3sps_condition(0,0,1.5,0,0,2,1) != 0.0;}\n')
    build = subprocess.run(["cc", "-std=c99", "-Wall", "-Werror", "t.c", "-o", "t", "-lm"], cwd=tmp_path, capture_output=True)
    assert build.returncode == 0, build.stderr
    assert subprocess.run([str(tmp_path / "t")]).returncode == 0  # Fig. 4a is singular


@pytest.mark.slow
def test_derive_latex_document_has_the_paper_equations_in_order(tmp_path):
    path = tmp_path / "fb.tex"
    code, _, _ = run("derive", "four_bar", "--format", "latex", "-o", str(path))
    assert code == 0
    tex = path.read_text()
    assert tex.index(r"\documentclass{article}") < tex.index(r"\begin{document}") < tex.index(r"\end{document}")
    tags = [int(t.split("}")[0]) for t in tex.split(r"\tag{")[1:]]
    assert tags == list(range(16, 23))
    assert tex.count("{") == tex.count("}")
    assert tex.count(r"\begin{") == tex.count(r"\end{")
    code, fragment, _ = run("derive", "rrprr_3sps", "--format", "latex")
    assert code == 0 and r"\documentclass" not in fragment
    assert [int(t.split("}")[0]) for t in fragment.split(r"\tag{")[1:]] == list(range(23, 28))
    code, other, _ = run("derive", str(DERIVATIONS / "planar_3rrr.toml"), "--format", "latex")
    assert code == 0 and r"\tag{" not in other and r"\begin{multline*}" in other


def _config(d):
    return [f"{k}={v!r}" for k, v in d.items()]


def test_check_fig4a_is_a_pure_rotation_parallel_to_j2():
    code, out, _ = run("check", "rrprr_3sps", "--at", *_config({"theta1": 0, "theta2": 0, "d3": 1.5, "theta4": 0, "theta5": 0}), "--json")
    assert code == 0
    data = json.loads(out)
    assert data["singular"] is True and abs(data["condition"]) < 1e-12
    twist = data["twist"]
    assert twist["kind"] == "rotation" and twist["pitch"] == 0
    assert abs(abs(twist["direction"][0]) - 1) < 1e-9  # parallel to J2 and J4 (the x axis at θ = 0)
    # the axis meets the RRPRR leg (the z axis) where the SPS lines meet: height 3 = d3 r_b / (r_b - r_p)
    assert np.allclose(twist["point"], [0, 0, 3], atol=1e-9)


def test_check_fig4b_is_a_general_screw():
    a = gasing.analyze(gasing.models.rrprr_3sps())
    config = paper.fig4_configurations(a)["b"]
    code, out, _ = run("check", "rrprr_3sps", "--at", *_config(config), "--json")
    data = json.loads(out)
    assert code == 0 and data["singular"]
    assert data["twist"]["kind"] == "screw" and math.isfinite(data["twist"]["pitch"]) and data["twist"]["pitch"] != 0


def test_check_regular_configuration():
    code, out, _ = run("check", "rrprr_3sps", "--at", "theta1=0.3", "theta2=0.2", "d3=1.5", "theta4=pi/10", "theta5=-0.2", "--json")
    data = json.loads(out)
    assert code == 0 and data["singular"] is False and data["twist"] is None
    a = gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)
    assert math.isclose(data["condition"], a.lambdify()(0.3, 0.2, 1.5, math.pi / 10, -0.2), rel_tol=1e-9)


@pytest.mark.parametrize("angles, d3", [((0.0, 0.0, 0.0, 0.0), 1.5), ((0.3, 0.2, 0.2, -0.3), 0.7)])
def test_check_accepts_a_negative_slider_displacement_a_pose_of_the_other_branch(angles, d3):
    """d3 is the signed displacement of the RRPRR leg's slider, the pose Rz(θ1) Rx(θ2) Tz(d3)
    Rx(θ4) Ry(θ5): Rx(π) maps z to -z, so (θ2, -d3, θ4) is the pose of (θ2 + π, d3, θ4 - π),
    every joint axis on the same line. A negative d3 is a configuration, not an error: `check`
    gives it the verdict of the independent model and of the other branch, twist included."""
    import independent as ind

    t1, t2, t4, t5 = angles
    negative = {"theta1": t1, "theta2": t2, "d3": -d3, "theta4": t4, "theta5": t5}
    branch = {"theta1": t1, "theta2": t2 + math.pi, "d3": d3, "theta4": t4 - math.pi, "theta5": t5}
    _, _, _, rp_n, w_n = ind.rrprr_frames(*negative.values())
    _, _, _, rp_b, w_b = ind.rrprr_frames(*branch.values())
    assert np.allclose(rp_n, rp_b, atol=1e-12) and np.allclose(w_n, w_b, atol=1e-12)  # one platform pose
    singular = bool(ind.rrprr_gap(*negative.values()) < 1e-9)
    assert singular == (d3 == 1.5) and (singular or ind.rrprr_gap(*negative.values()) > 1e-8)
    results = []
    for config in (negative, branch):
        code, out, err = run("check", "rrprr_3sps", "--at", *_config(config), "--json")
        assert code == 0, err
        results.append(json.loads(out))
    for data in results:
        assert data["singular"] is singular
    assert math.isclose(results[0]["normalized"], results[1]["normalized"], rel_tol=1e-6, abs_tol=1e-12)
    if singular:
        (a, b) = (r["twist"] for r in results)
        assert a["kind"] == b["kind"] == "rotation" and a["pitch"] == b["pitch"] == 0
        assert np.allclose(np.abs(np.dot(a["direction"], b["direction"])), 1, atol=1e-9)  # one axis line
        assert np.allclose(a["point"], b["point"], atol=1e-9)  # d3 r_b / (r_b - r_p) below the base: (0, 0, -3)
        assert np.allclose(a["point"], [0, 0, -3], atol=1e-9)


def test_check_four_bar_dead_position_and_parameter():
    a = gasing.analyze(gasing.models.four_bar())
    config = paper.fig1b_configuration(a)
    code, out, _ = run("check", "four_bar", "--at", *_config(config), "--json")
    assert code == 0 and json.loads(out)["singular"] is True
    # Fig. 2: all pivots on a line needs c = a + b - d; the parameter goes in --at too
    code, out, _ = run("check", "four_bar", "--at", "theta1=0", "theta2=0", "c=1", "--json")
    data = json.loads(out)
    assert code == 0 and data["singular"] and max(abs(v) for v in data["constraint"]) < 1e-12


# (argv, exit status): 1 where the target is read and found wanting, 2 where the command line
# itself is malformed (argparse, NAME=VALUE syntax, a value's syntax or range)
ERRORS = [
    (("derive", "no_such_mechanism"), 1),
    (("derive", "missing.toml"), 1),
    (("derive", "four_bar", "--format", "pdf"), 2),
    (("derive", "four_bar", "--param", "zz=1"), 1),
    (("derive", "four_bar", "--param", "a=__import__('os')"), 2),
    (("derive", "four_bar", "--param", "a"), 2),
    (("check", "four_bar", "--at", "theta1=1"), 1),
    (("check", "four_bar", "--at", "theta1=1", "theta2=1"), 1),  # off the closure curve
    (("check", "rrprr_3sps", "--at", "theta1=0", "theta2=0", "d3=1", "theta4=0", "theta9=0"), 1),
    (("check", "rrprr_3sps"), 2),
    (("frobnicate",), 2),
    ((), 2),
]


@pytest.mark.parametrize("argv, status", ERRORS)
def test_errors_are_one_line_and_exit_status(argv, status):
    code, out, err = run(*argv)
    assert code == status
    assert out == ""
    lines = [line for line in err.splitlines() if not line.startswith("gasing: deriving")]
    assert len(lines) == 1 and lines[0].startswith("gasing: ")
    assert "Traceback" not in err


def test_bad_spec_file_names_file_and_key(tmp_path):
    text = (DERIVATIONS / "four_bar.toml").read_text().replace('axis = [1, 0, 0]\n\n[[legs]]', 'axis = [1, 0]\n\n[[legs]]')
    path = tmp_path / "bad.toml"
    path.write_text(text)
    code, _, err = run("derive", str(path))
    assert code == 1
    assert err.strip() == f"gasing: {path}: chain_dummies[1].axis: expected 3 numbers or expressions, got 2"
    path.write_text("name = [")
    code, _, err = run("derive", str(path))
    assert code == 1 and len(err.splitlines()) == 1 and str(path) in err


def test_degenerate_spec_names_file_and_leg(tmp_path):
    text = (DERIVATIONS / "four_bar.toml").read_text()
    text = text.replace('frame = "platform"           # C = (b, 0, 0) in the coupler\'s frame\npoint = ["b", 0, 0]', 'point = ["d", 0, 0]')
    path = tmp_path / "rocker.toml"
    path.write_text(text)
    code, _, err = run("derive", str(path))
    assert code == 1
    assert err.startswith(f"gasing: {path}: legs[1]: ") and len(err.splitlines()) == 1


def test_help_has_examples():
    code, out, _ = run("--help")
    assert code == 0 and "examples:" in out and "gasing derive" in out
    code, out, _ = run("derive", "--help")
    assert code == 0 and "--format" in out and "examples:" in out


def test_the_help_examples_run(tmp_path, monkeypatch):
    monkeypatch.chdir(DERIVATIONS.parent)
    examples = [line.split()[1:] for line in cli.EXAMPLES.splitlines() if line.startswith("  gasing ")]
    assert len(examples) >= 5
    for argv in examples:
        if "-o" in argv:
            i = argv.index("-o") + 1
            argv[i] = str(tmp_path / argv[i])
        code, _, err = run(*argv)
        assert code == 0, (argv, err)


def test_version_names_gasing_and_sympy():
    code, out, _ = run("--version")
    assert code == 0 and gasing.__version__ in out and sp.__version__ in out


def test_progress_goes_to_stderr(monkeypatch):
    class Terminal(io.StringIO):
        def isatty(self):
            return True

    monkeypatch.setattr(cli.common, "PROGRESS_DELAY", 0.0)
    out, err = io.StringIO(), Terminal()
    code = cli.main(["derive", "four_bar", "--format", "json"], stdout=out, stderr=err)
    assert code == 0
    json.loads(out.getvalue())  # stdout stays clean
    assert "deriving four_bar" in err.getvalue()  # on a terminal (tests/test_progress.py: elsewhere nothing)


@pytest.mark.slow
def test_console_script():
    exe = shutil.which("gasing", path=str(Path(sys.executable).parent))
    if exe is None:
        pytest.skip("console script not installed")
    done = subprocess.run([exe, "list"], capture_output=True, text=True)
    assert done.returncode == 0 and "rrprr_3sps" in done.stdout
    done = subprocess.run([exe, "derive", "nope"], capture_output=True, text=True)
    assert done.returncode == 1 and len(done.stderr.splitlines()) == 1
    done = subprocess.run([exe, "check", "four_bar", "--at", "theta1=1", "--tol", "2"], capture_output=True, text=True)
    assert done.returncode == 2 and len(done.stderr.splitlines()) == 1


def test_path_waypoints_with_blank_lines_and_a_byte_order_mark(tmp_path):
    """A spreadsheet's CSV (a byte-order mark, blank lines) is the same path: the same crossing,
    where the independent model is singular; an error names the file's own line."""
    import independent as ind

    rows = ["theta1,theta2,d3,theta4,theta5", "0.3,0.2,0.6,0.2,-0.3", "0.3,0.2,1.2,0.2,-0.3"]
    plain, sheet = tmp_path / "plain.csv", tmp_path / "sheet.csv"
    plain.write_text("\n".join(rows) + "\n", encoding="utf-8")
    sheet.write_bytes(b"\xef\xbb\xbf" + "\r\n\r\n".join(rows).encode() + b"\r\n\r\n")
    results = []
    for f in (plain, sheet):
        code, out, err = run("path", "rrprr_3sps", "--waypoints", str(f), "--json")
        assert code == cli.EXIT_SINGULAR, err
        results.append(json.loads(out))
    assert results[0]["crossings"] == results[1]["crossings"] and len(results[0]["crossings"]) == 1
    crossing = results[0]["crossings"][0]["configuration"]
    assert 0.6 < crossing["d3"] < 1.2 and ind.rrprr_gap(*crossing.values()) < 1e-9
    # the bad value is on the file's line 6 (the third record)
    sheet.write_text("\n" + rows[0] + "\n\n" + rows[1] + "\n\n0.4,0.6,x1,0.3,0.2\n", encoding="utf-8")
    code, out, err = run("path", "rrprr_3sps", "--waypoints", str(sheet))
    assert code == cli.EXIT_FAILURE and out == "" and err.count("\n") == 1 and "line 6, column d3" in err
    sheet.write_bytes(rows[0].encode() + b"\n0.3,0.2,0.6,0.2,-0.3\n0.3,0.2,\xff,0.2,-0.3\n")
    code, out, err = run("path", "rrprr_3sps", "--waypoints", str(sheet))
    assert code == cli.EXIT_FAILURE and err.count("\n") == 1 and "not UTF-8" in err and "line 3" in err
    assert "internal error" not in err


def test_scan_threshold_and_seed_are_checked(tmp_path):
    """ρ = |F| / Σ|terms| is never negative, so an --eps at or below 0 (or NaN) would count no
    sample as close and could pass a design as free: a usage error; so is a seed numpy refuses."""
    box = ["theta1=0.3:0.4", "theta2=0.5:0.6", "theta4=0.2:0.3", "theta5=0.1:0.2", "d3=1.4:1.6"]
    scan = ["scan", "rrprr_3sps", "--param", "r_b=2:2.5:2", "--box", *box, "--samples", "200"]
    for bad in (["--eps", "0"], ["--eps", "-1"], ["--eps", "nan"], ["--eps", "inf"], ["--seed", "-1"]):
        code, out, err = run(*scan, *bad)
        assert code == cli.EXIT_USAGE and out == "" and err.count("\n") == 1, (bad, err)
    # a tiny positive eps and a large seed are fine: the share below eps is 0 where the sampled
    # minimum of ρ exceeds eps (this box is away from the singular set: no sign change)
    code, out, err = run(*scan, "--eps", "1e-300", "--seed", str(2**70))
    assert code == cli.EXIT_OK, err
    rows = [line.split(",") for line in out.splitlines()[1:]]
    assert len(rows) == 2 and all(float(r[1]) > 1e-300 and float(r[2]) == 0 and r[3] == "false" for r in rows)
