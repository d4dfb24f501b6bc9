"""``gasing clearance``: exit statuses against --radius, JSON, one-line errors."""

import io
import json

import pytest
from independent_catalogue import MODELS

from gasing.cli import EXIT_OK, EXIT_SINGULAR, EXIT_UNDECIDED, EXIT_USAGE, main

AT = ["--at", "x=1", "y=1", "phi=0.3"]


def run(*argv):
    out, err = io.StringIO(), io.StringIO()
    status = main(["clearance", "planar_3rpr", *AT, *argv], out, err)
    return status, out.getvalue(), err.getvalue()


@pytest.fixture(scope="module")
def bounds():
    status, out, _ = run("--over", "phi", "--format", "json")
    assert status == EXIT_OK
    return json.loads(out)


def test_json_bounds_and_a_model_singular_witness(bounds):
    assert bounds["status"] == "bounded" and bounds["r_in"] <= bounds["r_out"]
    assert bounds["gap"] <= 0.01
    w = bounds["witness"]
    assert MODELS["planar_3rpr"].gap([w["x"], w["y"], w["phi"]]) < 1e-6


def test_exit_zero_within_r_in_three_beyond_r_out(bounds):
    assert run("--over", "phi", "--radius", str(0.9 * bounds["r_in"]))[0] == EXIT_OK
    status, out, _ = run("--over", "phi", "--radius", str(1.1 * bounds["r_out"]))
    assert status == EXIT_SINGULAR and "singular" in out


def test_a_radius_inside_the_gap_is_decided_by_tightening(bounds):
    r = 0.5 * (bounds["r_in"] + bounds["r_out"])
    status, out, _ = run("--over", "phi", "--radius", str(r), "--format", "json")
    data = json.loads(out)
    assert status in (EXIT_OK, EXIT_SINGULAR)
    assert (data["r_in"] >= r) if status == EXIT_OK else (data["r_out"] <= r)


def test_undecided_when_nothing_is_found_within_the_searched_radius():
    status, out, _ = run("--over", "phi", "--max-radius", "0.1", "--radius", "0.5")
    assert status == EXIT_UNDECIDED and "no singularity within 0.1" in out


@pytest.mark.parametrize("argv, code", [
    (["--tol", "2"], EXIT_USAGE), (["--radius", "-1"], EXIT_USAGE), (["--shape", "cube"], EXIT_USAGE),
    (["--over", "nope"], 1), (["--scale", "phi=-1"], 1),
])
def test_bad_arguments_are_one_line_errors(argv, code):
    status, out, err = run(*argv)
    assert status == code and not out
    assert err.strip().count("\n") <= 2 and "Traceback" not in err
