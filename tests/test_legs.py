"""Per-leg results (Eqs. 12-14, 18, 26) through the public Analysis API."""

import numpy as np
import sympy as sp

from gasing.algebra import exterior


def _wedge(vectors):
    blade = {(): 1}
    for v in vectors:
        blade = exterior.wedge(blade, {(i + 1,): x for i, x in enumerate(v) if x != 0})
    return blade


def test_wedge_of_duals_is_scalar_times_blade_of_nonfreedom(four_bar, rrprr_numeric):
    for an, leg in ((four_bar, "1"), (rrprr_numeric, "1")):
        duals = an.duals(leg)
        scalar, blade = an.blade_of_nonfreedom(leg)
        lhs = _wedge(list(duals.values()))
        keys = set(lhs) | set(blade)
        syms = sorted(set().union(*(sp.sympify(v).free_symbols for v in list(lhs.values()) + [scalar])), key=str)
        rng = np.random.default_rng(2)
        for k in keys:
            diff = sp.lambdify(syms, lhs.get(k, 0) - scalar * blade.get(k, 0))
            size = sp.lambdify(syms, sp.Abs(lhs.get(k, 0)) + 1)
            for x in rng.uniform(-2, 2, size=(5, len(syms))):
                assert abs(diff(*x)) <= 1e-9 * size(*x)


def test_wrenches_of_constraint_are_reciprocal_to_the_real_joints(four_bar_numeric, rrprr_numeric):
    rng = np.random.default_rng(4)
    for an, leg, cfg in (
        (rrprr_numeric, "1", dict(theta1=0.3, theta2=0.2, d3=1.3, theta4=0.1, theta5=0.2)),
    ):
        screws = an.screws_at(cfg)[leg]
        (name, wrench), = an.wrenches_of_constraint(leg).items()
        subs = {an.symbol(k): v for k, v in cfg.items()}
        w = np.array([float(sp.sympify(x).subs(subs)) for x in wrench])
        for joint, s in screws.items():
            if joint == name:
                continue
            assert abs(s[:3] @ w[3:] + s[3:] @ w[:3]) < 1e-9
    # four-bar: 2Cd is the force along DC (through D)
    (w2,) = four_bar_numeric.wrenches_of_constraint("2").values()
    cfg = four_bar_numeric.solve("theta1")[0]
    subs = {four_bar_numeric.symbol(k): v for k, v in cfg.items()}
    f = np.array([float(sp.sympify(x).subs(subs)) for x in w2])
    B = 2 * np.array([np.cos(cfg["theta1"]), np.sin(cfg["theta1"]), 0])
    C = B + 2 * np.array([np.cos(cfg["theta1"] + cfg["theta2"]), np.sin(cfg["theta1"] + cfg["theta2"]), 0])
    D = np.array([3.0, 0, 0])
    assert np.allclose(np.cross(f[:3], C - D), 0, atol=1e-9)
    assert np.allclose(f[3:], np.cross(D, f[:3]), atol=1e-9)
    del rng


def test_joint_rates_recover_a_twist_of_the_leg(rrprr_numeric):
    cfg = dict(theta1=0.3, theta2=0.2, d3=1.3, theta4=0.1, theta5=0.2)
    s = rrprr_numeric.screws_at(cfg)["1"]
    coeffs = {"1S1": 0.7, "1S2": 0.2, "1S3": -0.5, "1S4": 1.0, "1S5": 0.1}
    twist = sum(c * s[n] for n, c in coeffs.items())
    rates = rrprr_numeric.joint_rates(cfg, twist)["1"]
    for n, c in coeffs.items():
        assert abs(rates[n] - c) < 1e-9
    assert abs(rates["1Sd"]) < 1e-9
