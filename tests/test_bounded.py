"""The two "writing text" hangs of issue 18 end, and every Gröbner basis is bounded.

* ``constraint_summary`` of one non-constant polynomial needs no Gröbner basis (it always has
  a complex zero on the ring's variety): a 3-RUU whose Eq. (22) is one 47-term polynomial hung
  there for 50 minutes.
* the remaining Gröbner bases run under structural bounds and a timer, and answer
  "undecided" past them;
* three extra drives on the 5-dof manipulator (redundant actuation) derive and print.
"""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest
import sympy as sp

import gasing
from gasing.singularity import conditions

ROOT = Path(__file__).parent.parent
SPECS = Path(__file__).parent / "specs"


def _no_groebner(monkeypatch):
    def refuse(*args, **kwargs):
        raise AssertionError("a Gröbner basis was asked for")

    monkeypatch.setattr(sp, "groebner", refuse)


def test_one_polynomial_needs_no_basis(monkeypatch, four_bar):
    ring = four_bar.derivation.ring
    _no_groebner(monkeypatch)
    assert not conditions.no_common_zero(ring, [four_bar.condition_element])
    assert conditions.no_common_zero(ring, [ring.one])


def test_two_polynomials_still_decided(four_bar):
    """cos θ1 and sin θ1 never vanish together (the planar five-bar's case): the basis is [1]."""
    ring = four_bar.derivation.ring
    c, s = (ring.from_expr(f(four_bar.symbol("theta1"))) for f in (sp.cos, sp.sin))
    assert conditions.no_common_zero(ring, [c, s])
    assert not conditions.no_common_zero(ring, [c, c * s])


def test_within_seconds_stops_the_work():
    start = time.monotonic()
    assert conditions.within_seconds(0.2, lambda: time.sleep(5)) is None
    assert time.monotonic() - start < 2
    assert conditions.within_seconds(1.0, lambda: 7) == 7


def _run(args, timeout):
    env = {"PYTHONPATH": str(ROOT), "PATH": "/usr/bin:/bin"}
    start = time.monotonic()
    out = subprocess.run([sys.executable, "-m", "gasing", *args], capture_output=True, text=True, timeout=timeout,
                         env=env, cwd=ROOT)
    return out, time.monotonic() - start


@pytest.mark.slow
def test_three_ruu_summary_and_text(monkeypatch):
    an = gasing.analyze(gasing.read_spec(SPECS / "three_ruu.toml").mechanism)
    assert len(an.report.constraint_elements) == 1 and len(an.report.constraint_elements[0]) == 47
    _no_groebner(monkeypatch)
    assert an.constraint_summary == "where the condition of Eq. (22) vanishes"
    for fmt in ("text", "json"):
        out, _ = _run(["derive", str(SPECS / "three_ruu.toml"), "--format", fmt], timeout=120)
        assert out.returncode == 0, out.stderr
        assert "constraint" in out.stdout


@pytest.mark.slow
def test_three_extra_drives_derive_and_print():
    out, _ = _run(["derive", str(SPECS / "rrprr_6sps_redundant.toml")], timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    assert "redundant" in out.stdout


@pytest.mark.slow
def test_three_extra_drives_are_still_singular_at_fig_4a():
    """The minors' gcd is r_b·r_p-like (design only): that must not make a single polynomial —
    the set of minors vanishes at Fig. 4a, where the SVD test finds the mechanism singular."""
    an = gasing.analyze(gasing.read_spec(SPECS / "rrprr_6sps_redundant.toml").mechanism)
    assert an.condition_element is None and len(an.conditions) > 1
    fig4a = {"theta1": 0, "theta2": 0, "d3": 1.5, "theta4": 0, "theta5": 0}
    ev = an.evaluate(fig4a)
    assert ev["singular"] and not ev["leg_singular"]
    assert max(abs(v) for v in ev["conditions"]) < 1e-9 * max(1.0, *(abs(v) for v in an.evaluate(
        {"theta1": 0.3, "theta2": 0.2, "d3": 1.5, "theta4": 0.1, "theta5": 0.2})["conditions"]))
