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


@pytest.mark.slow
def test_three_upu_derives_fast_in_a_fresh_process():
    code = (
        "import time; t = time.perf_counter(); import gasing; from gasing.mechanism.spec import read_spec; "
        f"gasing.analyze(read_spec({str(SPECS / 'tsai_3upu_free.toml')!r}).mechanism); "
        "print(time.perf_counter() - t)"
    )
    start = time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert float(out.stdout.strip()) < 10.0 and time.perf_counter() - start < 20.0


def tsai_3upu_leg1_chain():
    """The same 3-UPU with leg 1 as the pose chain (θ1, θ2, d1, θ3, θ4) and legs 2, 3 closing
    the loops: each keeps t_j, R t_j and its leg coplanar (its middle U axes parallel)."""
    import sympy as sp

    from gasing.mechanism import LEG, Cross, Joint, Leg, Mechanism, Prismatic, Revolute, Translate, symbol

    a, b = symbol("a"), symbol("b")
    th1, th2, d1, th3, th4 = (symbol(n) for n in ("theta1", "theta2", "d1", "theta3", "theta4"))

    def rot(axis, t):
        n = sp.Matrix(axis)
        K = sp.Matrix([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
        return sp.eye(3) + sp.sin(t) * K + (1 - sp.cos(t)) * K * K

    t1 = (-1, 0, 0)
    chain = (
        Translate((0, a, 0)), Revolute(th1, t1, name="1U1.1"), Revolute(th2, (0, 1, 0), name="1U1.2"),
        Prismatic(d1, (0, 0, 1), role="active", name="1P"), Revolute(th3, (0, 1, 0), name="1U2.1"),
        Revolute(th4, t1, name="1U2.2"), Translate((0, -b, 0)),
    )
    R = rot(t1, th1) * rot((0, 1, 0), th2) * rot((0, 1, 0), th3) * rot(t1, th4)
    origin = sp.Matrix([0, a, 0]) + rot(t1, th1) * rot((0, 1, 0), th2) * sp.Matrix([0, 0, d1]) - R * sp.Matrix([0, b, 0])
    legs, closures = [], []
    for j, al in ((2, sp.pi * 7 / 6), (3, sp.pi * 11 / 6)):
        e = sp.Matrix([sp.cos(al), sp.sin(al), 0])
        t = (-sp.sin(al), sp.cos(al), 0)
        base, top = tuple(a * e), tuple(b * e)
        legs.append(Leg(str(j), (
            Joint("U", f"{j}U1", point=base, axes=(t, Cross(t, LEG))),
            Joint("P", f"{j}P", role="active", axis=LEG),
            Joint("U", f"{j}U2", point=top, frame="platform", axes=(Cross(t, LEG), t)),
        )))
        L = origin + R * sp.Matrix(top) - sp.Matrix(base)
        closures.append((f"leg {j}: U axes", sp.expand(sp.Matrix.hstack(sp.Matrix(t), R * sp.Matrix(t), L).det())))
    return Mechanism(name="tsai_3upu_leg1_chain", chain=chain, legs=tuple(legs), parameters={a: 2, b: 1},
                     closures=tuple(closures))


def _chain_config(x, y, z):
    """θ1, θ2, d1, θ3, θ4 of a pure translation (x, y, z): leg 1 is L = d1 (s2, s1 c2, c1 c2)."""
    L = np.array([x, y + B - A, z])
    d1 = np.linalg.norm(L)
    t2 = np.arcsin(L[0] / d1)
    t1 = np.arctan2(L[1], L[2])
    return (t1, t2, d1, -t2, -t1)


@pytest.mark.slow
def test_three_upu_with_leg1_as_the_chain_has_the_same_singular_set(upu):
    chain = gasing.analyze(tsai_3upu_leg1_chain(), numeric=True)
    assert chain.terms() > 10000  # the same singular set, in far worse coordinates
    names = [v.name for v in chain.variables]
    f = upu.lambdify()

    def g(q):  # the ring's own numeric evaluation (a 20 000-term polynomial is past lambdify)
        cfg = {chain.symbol(n): v for n, v in zip(names, q)}
        return chain.condition_element(*chain.evaluator.generator_values(cfg))

    scale_f = abs(f(0.1, 0.2, 1.3))
    scale_g = abs(g(_chain_config(0.1, 0.2, 1.3)))
    for t in np.linspace(0.3, 2 * np.pi, 5):
        for r, zero in ((2 * (A - B), True), (0.7, False)):
            q = (r * np.cos(t), r * np.sin(t), 1.3)
            c = _chain_config(*q)
            vals = chain.evaluator.generator_values({chain.symbol(n): v for n, v in zip(names, c)})
            assert max(abs(p(*vals)) for _, p in chain.derivation.closures) < 1e-9  # on the closures
            if zero:
                assert abs(f(*q)) < 1e-12 * scale_f and abs(g(c)) < 1e-9 * scale_g
            else:
                assert abs(f(*q)) > 1e-4 * scale_f and abs(g(c)) > 1e-6 * scale_g
