"""solve() on exact univariates: rigorous real-root isolation in flint, checked against exact
identities and against an independent numeric root finder (numpy on the sympy condition)."""

from __future__ import annotations

import math

import flint
import numpy as np
import pytest
import sympy as sp

import gasing
from gasing.algebra.ring import TrigRing
from gasing.singularity.solve import ROOT_WIDTH, real_root_enclosures, roots_of

th, d = sp.symbols("theta d", real=True)
R = TrigRing([th], [d], [], [3])
C, S, D, R3 = R.cos[th], R.sin[th], R.gen[d], R.radical[3]


def _contains(ball, x: float) -> bool:
    return float(ball.lower()) <= x <= float(ball.upper())


def _width_ok(ball) -> bool:
    return float(ball.upper()) - float(ball.lower()) <= ROOT_WIDTH * max(1.0, abs(float(ball.mid())))


def test_known_roots_are_isolated_and_enclosed():
    x = flint.fmpq_poly([0, 1])
    p = (x * x - 2) * (3 * x - 1) * (x + 5) ** 2 * (x * x + 1)
    roots = real_root_enclosures(p)
    assert len(roots) == 4  # ±√2, 1/3, -5 (double, once); ±i are not real
    for ball, value in zip(roots, (-5.0, -math.sqrt(2), 1 / 3, math.sqrt(2))):
        assert _contains(ball, value)
    assert not any(a.overlaps(b) for a, b in zip(roots, roots[1:]))  # disjoint


def test_roots_closer_than_a_double_can_tell_are_two():
    eps = flint.fmpq(1, 10**30)
    x = flint.fmpq_poly([0, 1])
    p = (x - 1) * (x - 1 - eps) * (x + 2)
    roots = real_root_enclosures(p, prec=256)
    assert len(roots) == 3
    old, flint.ctx.prec = flint.ctx.prec, 256
    try:  # checked in 256-bit arithmetic (1 + 1e-30 is 1 in a double)
        assert not roots[1].overlaps(roots[2])
        assert roots[1].contains(flint.arb(1)) and roots[2].overlaps(flint.arb(1 + eps)) and not roots[1].overlaps(flint.arb(1 + eps))
    finally:
        flint.ctx.prec = old


def test_angle_roots_including_pi_and_without_the_conjugates():
    # sin θ = 0 at 0 and π (t = ∞: the degree in t drops)
    roots = roots_of(R.reduce(S).frozen(), "theta", "angle")
    assert len(roots) == 2 and _contains(roots[0], 0.0) and _contains(roots[1], math.pi)
    # cos θ = √3/2 at ±π/6; eliminating √3 adds cos θ = -√3/2, whose roots ±5π/6 are dropped
    roots = roots_of(R.reduce(C - R3 / 2).frozen(), "theta", "angle")
    assert len(roots) == 2
    assert _contains(roots[0], -math.pi / 6) and _contains(roots[1], math.pi / 6)
    assert all(_width_ok(r) for r in roots)
    # a length: d² = 3 d - 2 at d = 1, 2
    roots = roots_of(R.reduce(D * D - 3 * D + 2).frozen(), "d", "length")
    assert [round(float(r.mid()), 12) for r in roots] == [1.0, 2.0]


@pytest.fixture(scope="module")
def rrprr():
    return gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)


def test_rrprr_d3_roots_agree_with_numpy_on_the_sympy_condition(rrprr):
    d3 = rrprr.symbol("d3")
    rng = np.random.default_rng(11)
    compared = 0
    for angles in rng.uniform(-1.2, 1.2, size=(5, 4)):
        fixed = dict(zip(("theta1", "theta2", "theta4", "theta5"), map(float, angles)))
        roots = rrprr.solve("d3", fixed)
        # independent: substitute the floats in the sympy condition, numpy's roots in d3
        subs = {rrprr.symbol(k): v for k, v in fixed.items()}
        poly = sp.Poly(rrprr.condition.xreplace(subs), d3)
        coeffs = [float(c) for c in poly.all_coeffs()]
        numeric = sorted(r.real for r in np.roots(coeffs) if abs(r.imag) < 1e-9)
        candidates = sorted(c["d3"] for c in roots.candidates)
        assert len(candidates) == len(numeric)
        for a, b in zip(candidates, numeric):
            assert a == pytest.approx(b, rel=1e-7, abs=1e-9)
        assert len(roots.enclosures) == len(roots)
        for cfg, box in zip(roots, roots.enclosures):
            lo, hi = box["d3"]
            assert lo <= cfg["d3"] <= hi and hi - lo <= ROOT_WIDTH * max(1.0, abs(cfg["d3"]))
        compared += len(numeric)
    assert compared >= 3


def test_four_bar_with_its_closure_the_dead_positions(four_bar=None):
    fb = gasing.analyze(gasing.models.four_bar(), numeric=True)
    roots = fb.solve("theta1")
    # Fig. 1b (a = 1, b = 3, c = 2, d = 4 by default): the crank's dead positions, cos θ1 = -1/4
    assert len(roots) >= 2
    for cfg, box in zip(roots, roots.enclosures):
        assert math.cos(cfg["theta1"]) == pytest.approx(-0.25, abs=1e-12)
        for name, (lo, hi) in box.items():
            assert lo <= cfg[name] <= hi and hi - lo <= ROOT_WIDTH * max(1.0, abs(cfg[name]))
