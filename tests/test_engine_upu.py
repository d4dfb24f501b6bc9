"""Tsai's 3-UPU translational manipulator (issue #8, problem 2): fast, and right against an
independent numpy wrench-rank model."""

import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

import gasing
from gasing.mechanism.spec import read_spec

SPECS = Path(__file__).parent / "specs"
A, B = 2.0, 1.0
ALPHAS = [np.pi / 2, np.pi * 7 / 6, np.pi * 11 / 6]


def passive(x, y, z):
    """Each leg's passive twists: U at the base (t, t × L), U at the platform (t × L, t)."""
    out = []
    for al in ALPHAS:
        e = np.array([np.cos(al), np.sin(al), 0.0])
        t = np.array([-np.sin(al), np.cos(al), 0.0])
        base, top = A * e, np.array([x, y, z]) + B * e
        n = np.cross(t, top - base)
        line = lambda u, p: np.concatenate([u, np.cross(p, u)])  # noqa: E731
        out.append(np.array([line(t, base), line(n, base), line(n, top), line(t, top)]))
    return out


def gap(x, y, z):
    rows = []
    for s in passive(x, y, z):
        _, sv, vt = np.linalg.svd(s)
        rows += list(vt[4:])
    sv = np.linalg.svd(np.array(rows), compute_uv=False)
    return sv[-1] / sv[0]


@pytest.fixture(scope="module")
def upu():
    return gasing.analyze(read_spec(SPECS / "tsai_3upu_free.toml").mechanism, numeric=True)


def test_three_upu_condition_against_numpy(upu):
    f = upu.lambdify()
    rng = np.random.default_rng(1)
    for q in rng.uniform(-1.5, 1.5, (30, 3)) + [0, 0, 2]:
        if abs(f(*q)) > 1e-3 * abs(f(0.1, 0.2, 1.0)):
            assert gap(*q) > 1e-8
    # its zero set: z = 0 aside, the cylinder x² + y² = 4 (a - b)²
    for t in np.linspace(0, 2 * np.pi, 7):
        q = (2 * (A - B) * np.cos(t), 2 * (A - B) * np.sin(t), 1.3)
        assert abs(f(*q)) < 1e-12 * abs(f(0.1, 0.2, 1.3))
        assert gap(*q) < 1e-9


def test_three_upu_leg_factors_make_the_legs_singular(upu):
    legs = sorted(f.meaning.split()[1] for f in upu.leg_factors)
    assert legs == ["1", "2", "3"]
    # leg 1's factor vanishes where its leg is parallel to its outer U axes (y = a - b, z = 0)
    (leg1,) = [f for f in upu.leg_factors if f.meaning.startswith("leg 1 ")]
    x, y, z = (gasing.symbol(n) for n in "xyz")
    assert leg1.expr.subs({x: 0.3, y: A - B, z: 0}) == 0
    assert np.linalg.svd(passive(0.3, A - B, 0.0)[0], compute_uv=False)[-1] < 1e-12
    assert leg1.expr.subs({x: 0.3, y: 0.2, z: 1.0}) != 0
    assert np.linalg.svd(passive(0.3, 0.2, 1.0)[0], compute_uv=False)[-1] > 1e-3


def test_three_upu_derives_fast_in_a_fresh_process():
    code = (
        "import time; t = time.perf_counter(); import gasing; from gasing.mechanism.spec import read_spec; "
        f"gasing.analyze(read_spec({str(SPECS / 'tsai_3upu_free.toml')!r}).mechanism); "
        "print(time.perf_counter() - t)"
    )
    start = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert float(out.stdout.strip()) < 10.0 and time.perf_counter() - start < 20.0
