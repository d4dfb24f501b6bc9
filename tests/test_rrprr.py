"""Sec. 3.2 reproduced: the 5-dof RRPRR + 3 SPS manipulator (Eqs. 23-27, Fig. 4)."""

import independent as ind
import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import gasing
from gasing import paper
from gasing.singularity import verify
from gasing.singularity.points import exact_value

NAMES = ("theta1", "theta2", "d3", "theta4", "theta5")
th1, th2, d3, th4, th5 = (gasing.symbol(n) for n in NAMES)
r_b, r_p = gasing.symbol("r_b"), gasing.symbol("r_p")


def cfg(*v):
    return dict(zip(NAMES, map(float, v)))


def test_model_variables_and_parameters(rrprr):
    assert rrprr.variables == (th1, th2, d3, th4, th5)
    assert rrprr.parameters == {r_b: 2, r_p: 1}


def test_factor_structure(rrprr, rrprr_numeric):
    """constant × d3 × r_b × r_p² × one essential factor (docs/design.md §3)."""
    kinds = [(f.kind, f.expr, f.multiplicity) for f in rrprr.factors]
    assert ("leg", d3, 1) in kinds
    assert ("design", r_b, 1) in kinds and ("design", r_p, 2) in kinds
    essential = [f for f in rrprr.factors if f.kind == "essential"]
    assert len(essential) == 1
    leg = [f for f in rrprr.factors if f.kind == "leg"][0]
    assert "1S2" in leg.meaning and "1S4" in leg.meaning  # d3 = 0: J2 and J4 coincide
    # the numeric closed form is the symbolic one with r_b = 2, r_p = 1 (up to a constant)
    ratio = sp.simplify(rrprr.condition.subs({r_b: 2, r_p: 1}) / rrprr_numeric.condition)
    assert ratio.is_number and ratio != 0
    assert 20 <= rrprr_numeric.terms() <= 100


def test_normal_form(rrprr):
    gens = [f(t) for t in (th1, th2, th4, th5) for f in (sp.cos, sp.sin)] + [d3, r_b, r_p]
    poly = sp.Poly(rrprr.condition, *gens)
    assert all(m[i] <= 1 for m in poly.monoms() for i in (0, 2, 4, 6))


@pytest.mark.slow
def test_eq15_literal_equals_scalar_times_eq27_at_20_rational_points(rrprr_numeric):
    checked = 0
    for pt in verify.rational_points(rrprr_numeric, 26):
        s = verify.scalar_at(rrprr_numeric, pt)
        r = verify.reduced_at(rrprr_numeric, pt)
        if s == 0 or r == 0:
            continue
        literal = verify.literal_condition(rrprr_numeric, pt, "galgebra")
        assert sp.expand(literal - s * r) == 0
        checked += 1
        if checked == 20:
            break
    assert checked == 20


@pytest.mark.slow  # about 0.5 s: exact Eq. (15) with symbolic parameters
def test_eq15_identity_with_symbolic_parameters(rrprr):
    for pt in verify.rational_points(rrprr, 4, seed=11):
        s, r = verify.scalar_at(rrprr, pt), verify.reduced_at(rrprr, pt)
        assert sp.expand(verify.literal_condition(rrprr, pt, "cofactor") - s * r) == 0


@pytest.mark.slow
def test_eqs23_to_27(rrprr_numeric):
    eqs = paper.equations(rrprr_numeric)
    assert [e.number for e in eqs] == ["23", "24", "25", "26", "27"]
    by = {e.number: e for e in eqs}
    leg = rrprr_numeric.derivation.legs[0]
    ring = rrprr_numeric.derivation.ring
    S = [sp.Matrix([ring.to_expr(x) for x in s]) for s in leg.screws]
    # each dual is orthogonal to the five other screws of the leg (Eqs. 23-25)
    for number, k in (("23", 0), ("24", 2), ("25", 5)):
        D = sp.Matrix(by[number].value)
        for i, s in enumerate(S):
            val = sp.simplify(D.dot(s))
            assert (val != 0) if i == k else (val == 0)
    # Eq. (26): the sign against the paper's λ, established (not copied): D13d = -λ (...) I^-1
    assert by["26"].value["ratio_to_paper"] == -1
    assert by["26"].value["sigma"] == 1
    # Eq. (27): det[1S_i ∘ jC] is the reduced condition times leg 1's content (d3), which
    # every leg has split off its blade of non-freedom alike
    m = by["27"].value["matrix"]
    det = sp.expand(m.det(method="berkowitz"))
    pts = verify.rational_points(rrprr_numeric, 3, seed=5)
    d = rrprr_numeric.derivation
    ratios = set()
    for pt in pts:
        subs = {ring.to_expr(g): v for g, v in pt.items()}
        g1 = exact_value(ring, d.contents[d.base], pt)
        product = g1 * verify.reduced_at(rrprr_numeric, pt)
        assert product != 0
        ratios.add(sp.nsimplify(sp.simplify(det.subs(subs) / product)))
    assert ratios in ({1}, {-1}), ratios  # one sign, the same at every point (the order of the wedge)


def test_sps_duals_are_the_lines_along_the_legs(rrprr_numeric):
    """ʲD = ʲC~: the polar of each SPS dual is the force line from base to platform point."""
    d = rrprr_numeric.derivation
    f = rrprr_numeric.evaluator
    rng = np.random.default_rng(3)
    for _ in range(5):
        q = rng.uniform(-1, 1, 5) + np.array([0, 0, 1.5, 0, 0])
        c = cfg(*q)
        vals = f.generator_values({rrprr_numeric.symbol(k): v for k, v in c.items()})
        for j, (base, top) in zip((1, 2, 3), ind.sps_points(*q)):
            dual = np.array([float(f.function(("dual", j), list(d.leg_duals[j]))(*vals)[i]) for i in range(6)])
            wrench = ind.polar(dual)
            u = top - base
            line = np.concatenate([u, np.cross(base, u)])
            assert np.linalg.matrix_rank(np.vstack([wrench, line]), tol=1e-9) == 1


@pytest.mark.slow
def test_zero_set_matches_independent_svd(rrprr_numeric):
    f = rrprr_numeric.lambdify()
    rng = np.random.default_rng(0)
    # random configurations: regular for both
    for q in rng.uniform(-1.2, 1.2, size=(40, 5)) + np.array([0, 0, 1.6, 0, 0]):
        if abs(float(f(*q))) > 1e-3:
            assert ind.rrprr_gap(*q) > 1e-8
    # roots of the closed form in d3: rank-deficient in the independent model
    found = 0
    for angles in rng.uniform(-1, 1, size=(15, 4)):
        fixed = dict(zip(("theta1", "theta2", "theta4", "theta5"), angles))
        for c in rrprr_numeric.solve("d3", fixed):
            q = [c[n] for n in NAMES]
            assert ind.rrprr_gap(*q) < 1e-9
            found += 1
    assert found >= 5
    # sign changes along d3 of the closed form and of the independent determinant coincide
    for angles in rng.uniform(-1, 1, size=(6, 4)):
        ds = np.linspace(0.2, 4.0, 1500)
        vals = np.array([float(f(angles[0], angles[1], x, angles[2], angles[3])) for x in ds])
        dets = np.array([ind.rrprr_wrench_det(angles[0], angles[1], x, angles[2], angles[3]) for x in ds])
        cf = np.nonzero(np.diff(np.sign(vals)))[0]
        ci = np.nonzero(np.diff(np.sign(dets)))[0]
        # the SVD basis may flip sign between samples: compare the closed form's changes with |det| minima
        for i in cf:
            window = np.abs(dets[max(i - 2, 0) : i + 3])
            assert window.min() < 0.05 * np.abs(dets).max()
        assert len(ci) >= len(cf)


@given(st.floats(min_value=0.2, max_value=5.0))
@settings(max_examples=15, deadline=None)
def test_fig4a_pure_rotation_about_an_axis_meeting_all_legs(d3_value):
    an = _numeric()
    c = cfg(0, 0, d3_value, 0, 0)
    assert an.is_singular(c)
    tw = an.uncontrollable_twist(c)
    assert tw.kind == "rotation" and tw.pitch == 0.0
    axis_d, axis_p = np.array(tw.direction), np.array(tw.point)
    s = ind.rrprr_screws(0, 0, d3_value, 0, 0)
    J2, J4, P = s[1][:3], s[3][:3], s[2][3:]
    assert np.allclose(np.cross(axis_d, J2), 0, atol=1e-9) and np.allclose(np.cross(axis_d, J4), 0, atol=1e-9)
    assert abs(axis_d @ P) < 1e-9
    # meets every leg: the RRPRR leg axis (O -> W) and the three SPS lines
    lines = [(np.zeros(3), np.array([0, 0, 1.0]))]
    lines += [(b, t - b) for b, t in ind.sps_points(0, 0, d3_value, 0, 0)]
    for p, u in lines:
        n = np.cross(axis_d, u)
        assert abs((p - axis_p) @ n) < 1e-9 * max(1.0, np.linalg.norm(n))
    # where it is: through the common point of the SPS lines, (0, 0, r_b d3 / (r_b - r_p))
    assert np.allclose(axis_p, [0, 0, 2 * d3_value], atol=1e-8)


_CACHE = {}


def _numeric():
    if "an" not in _CACHE:
        _CACHE["an"] = gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)
    return _CACHE["an"]


def test_fig4b_general_screw(rrprr_numeric):
    figs = paper.fig4_configurations(rrprr_numeric)
    c = figs["b"]
    assert c["d3"] > 0
    tw = rrprr_numeric.uncontrollable_twist(c)
    assert tw.kind == "screw" and np.isfinite(tw.pitch) and abs(tw.pitch) > 1e-3
    q = [c[n] for n in NAMES]
    assert ind.rrprr_gap(*q) < 1e-9
    # the twist is reciprocal to every leg wrench of the independent model
    t = np.array(tw.screw)
    for twists in ind.rrprr_passive(*q):
        for w in ind.reciprocal_basis(twists):
            assert abs(t[:3] @ w[3:] + t[3:] @ w[:3]) < 1e-8


def test_solver_values_are_singular_and_exact_in_d3(rrprr_numeric):
    fixed = {"theta1": 0.3, "theta2": 0.2, "theta4": 0.2, "theta5": -0.3}
    sols = rrprr_numeric.solve("d3", fixed)
    assert sols
    f = rrprr_numeric.lambdify()
    for c in sols:
        assert abs(float(f(*[c[n] for n in NAMES]))) < 1e-9
        assert ind.rrprr_gap(*[c[n] for n in NAMES]) < 1e-9  # the independent model, not solve's own check
    # along an angle too (half-angle substitution)
    sols = rrprr_numeric.solve("theta2", {"theta1": 0.1, "d3": 1.2, "theta4": 0.3, "theta5": 0.4})
    assert sols and all(ind.rrprr_gap(*[c[n] for n in NAMES]) < 1e-9 for c in sols)


def test_not_singular_raises(rrprr_numeric):
    with pytest.raises(gasing.NotSingularError):
        rrprr_numeric.uncontrollable_twist(cfg(0.3, 0.2, 1.3, 0.1, 0.2))


def test_leg_singularity_is_reported_not_returned(rrprr_numeric):
    with pytest.raises(gasing.DegenerateLegError, match="1S2"):
        rrprr_numeric.uncontrollable_twist(cfg(0.3, 0.2, 0.0, 0.1, 0.2))


@pytest.mark.slow
def test_condition_is_linear_in_d3_and_fig4a_is_where_both_coefficients_vanish(rrprr):
    roots, leading = rrprr.solve_exact("d3")
    assert len(roots) == 1
    (root,) = roots
    assert sp.cancel(sp.together(sp.expand(rrprr.condition).subs(d3, root))) == 0
    zero = {th1: 0, th2: 0, th4: 0, th5: 0}
    assert leading.subs(zero) == 0
    assert sp.Poly(rrprr.condition, d3).all_coeffs()[1].subs(zero) == 0
    # the closed-form root agrees with the numeric solver
    angles = {"theta1": 0.3, "theta2": 0.2, "theta4": 0.2, "theta5": -0.3}
    (num,) = [c["d3"] for c in gasing.analyze(gasing.models.rrprr_3sps(), numeric=True).solve("d3", angles)]
    subs = {rrprr.symbol(k): v for k, v in angles.items()} | {r_b: 2, r_p: 1}
    assert float(root.subs(subs)) == pytest.approx(num, rel=1e-10)


@pytest.mark.slow
def test_dummy_scalar_relates_eq15_to_the_reduced_condition(rrprr_numeric):
    """dummy_scalar × Analysis.reduced = Eq. (15) as galgebra wedges the six duals."""
    ring = rrprr_numeric.derivation.ring
    checked = 0
    for pt in verify.rational_points(rrprr_numeric, 3, seed=9):
        subs = {ring.to_expr(g): v for g, v in pt.items()}
        scalar = sp.nsimplify(sp.expand(rrprr_numeric.dummy_scalar.subs(subs)))
        literal = verify.literal_condition(rrprr_numeric, pt, "galgebra")
        assert literal != 0
        reduced = sp.nsimplify(sp.expand(rrprr_numeric.reduced.subs(subs)))
        assert sp.expand(literal - scalar * reduced) == 0
        checked += 1
    assert checked == 3
