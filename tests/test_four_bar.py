"""Sec. 3.1 reproduced: the four-bar as a 1-dof planar parallel manipulator (Eqs. 16-22)."""

import independent as ind
import numpy as np
import pytest
import sympy as sp

import gasing
from gasing import paper
from gasing.errors import ConfigurationError
from gasing.singularity import verify

th1, th2 = gasing.symbol("theta1"), gasing.symbol("theta2")
a, b, c, d = (gasing.symbol(n) for n in "abcd")


def test_variables_parameters(four_bar):
    assert four_bar.variables == (th1, th2)
    assert four_bar.parameters == {a: 2, b: 2, c: 2, d: 3}
    assert four_bar.free_parameters == (a, b, c, d)


def test_eq21_is_collinearity_of_D_C_B(four_bar):
    """The essential condition is the collinearity of D, C, B, and has neither c nor the crank."""
    B = sp.Matrix([a * sp.cos(th1), a * sp.sin(th1)])
    C = B + b * sp.Matrix([sp.cos(th1 + th2), sp.sin(th1 + th2)])
    D = sp.Matrix([d, 0])
    cross = (C - B)[0] * (D - B)[1] - (C - B)[1] * (D - B)[0]
    ratio = sp.simplify(sp.expand_trig(cross) / four_bar.condition)
    assert ratio.free_symbols <= {b} and ratio != 0
    assert c not in four_bar.condition.free_symbols
    eq21 = {e.number: e for e in paper.equations(four_bar)}["21"]
    assert sp.simplify(sp.expand_trig(eq21.value) / four_bar.condition).free_symbols <= {b}


def test_normal_form(four_bar):
    poly = sp.Poly(four_bar.condition, sp.cos(th1), sp.sin(th1), sp.cos(th2), sp.sin(th2))
    assert all(m[0] <= 1 and m[2] <= 1 for m in poly.monoms())


def test_factors_name_their_meaning(four_bar):
    kinds = {f.kind for f in four_bar.factors}
    assert "essential" in kinds
    design = [f for f in four_bar.factors if f.kind == "design"]
    assert [f.expr for f in design] == [b]


@pytest.mark.slow
def test_eq15_literal_equals_scalar_times_reduced(four_bar):
    """Eq. (15) with galgebra = Π σ det^(a-1) · reduced at exact rational configurations."""
    checked = 0
    for pt in verify.rational_points(four_bar, 25):
        s = verify.scalar_at(four_bar, pt)
        r = verify.reduced_at(four_bar, pt)
        if s == 0 or r == 0:
            continue
        assert verify.literal_condition(four_bar, pt, "galgebra") == sp.expand(s * r)
        checked += 1
    assert checked >= 20


def test_eq16_to_eq20_as_printed(four_bar):
    eqs = {e.number: e for e in paper.equations(four_bar)}
    assert [e.number for e in paper.equations(four_bar)] == ["16", "17", "18", "19", "20", "21", "22"]
    assert eqs["18"].holds is True  # 1D1 ^ 1Dd = c (1S2 ^ e126) I^-1 with c = 1D1 · 1S1
    assert eqs["20"].holds is True  # every member of the chain of Eq. (20) is equal (galgebra)
    # Eq. (19) is the literal Eq. (15): its e345 coefficient is the 3x3 det of the duals
    (coeff,) = eqs["19"].value.values()
    pts = verify.rational_points(four_bar, 3)
    ring = four_bar.derivation.ring
    for pt in pts:
        subs = {ring.to_expr(g): v for g, v in pt.items()}
        assert sp.simplify(coeff.subs(subs) - verify.literal_condition(four_bar, pt, "cofactor")) == 0


def test_eq16_duals_are_reciprocal_to_the_other_joints(four_bar):
    eq16 = {e.number: e for e in paper.equations(four_bar)}["16"].value
    screws = four_bar.derivation.legs[0]
    ring = four_bar.derivation.ring
    names = screws.names
    for dual_name, dual in eq16.items():
        D = sp.Matrix(dual)
        for n, s in zip(names, screws.screws):
            S6 = sp.Matrix([0, 0] + [ring.to_expr(x) for x in s] + [0])
            value = sp.simplify(D.dot(S6))
            if n == dual_name:
                assert value != 0
            else:
                assert value == 0


def test_eq22_is_the_coincidence_of_AB_and_DC(four_bar):
    """All constraint conditions vanish iff θ1, θ1 + θ2 ∈ {0, π} (all pivots on the x axis)."""
    on = [(0, 0), (0, sp.pi), (sp.pi, 0), (sp.pi, sp.pi)]
    for t1, t2 in on:
        assert all(sp.simplify(e.subs({th1: t1, th2: t2})) == 0 for e in four_bar.constraint)
    rng = np.random.default_rng(1)
    f = four_bar.lambdify("constraint")
    for t1, t2 in rng.uniform(-3, 3, size=(50, 2)):
        assert np.max(np.abs(f(t1, t2))) > 1e-6
    # the constraint singularity is a subset of the singularity (Eq. 19 vs 22)
    for t1, t2 in on:
        assert sp.simplify(four_bar.condition.subs({th1: t1, th2: t2})) == 0


def test_fig1b_singular_and_not_when_2S1_driven(four_bar_numeric, four_bar_2s1):
    cfg = paper.fig1b_configuration(four_bar_numeric)
    assert four_bar_numeric.is_singular(cfg)
    assert not four_bar_2s1.is_singular(cfg)
    # dead position of the crank: cos θ1 = (a² + d² - (b + c)²) / (2 a d) = -1/4
    assert np.cos(cfg["theta1"]) == pytest.approx(-0.25, abs=1e-10)
    A, B, C, D = ind.four_bar_points(cfg["theta1"], cfg["theta2"])
    assert abs(np.cross(C - B, D - B)[2]) < 1e-9
    tw = four_bar_numeric.uncontrollable_twist(cfg)
    assert tw.kind == "rotation"


def test_fig2_constraint_singular():
    mech = gasing.models.four_bar().with_parameters(c=1)  # a + b = c + d
    an = gasing.analyze(mech, numeric=True)
    cfg = paper.fig2_configuration(an)
    ev = an.evaluate({"theta1": cfg["theta1"], "theta2": cfg["theta2"]})
    assert ev["singular"]
    assert max(abs(x) for x in ev["constraint"]) < 1e-12
    # it stays singular whichever joint is driven (the constraint singularity involves all joints)
    an2 = gasing.analyze(gasing.models.four_bar(driven="2S1").with_parameters(c=1), numeric=True)
    assert an2.is_singular({"theta1": 0.0, "theta2": 0.0})


@pytest.mark.slow
def test_zero_set_matches_independent_svd_along_the_closure_curve(four_bar_numeric):
    """Along the closure curve the closed form vanishes exactly where the wrench matrix drops rank."""
    f = four_bar_numeric.lambdify("condition")
    for branch in (0, 1):
        ts = np.linspace(-np.pi, np.pi, 4001)
        vals, gaps, keep = [], [], []
        for t1 in ts:
            sols = ind.four_bar_theta2(t1)
            if not sols:
                continue
            t2 = sols[branch]
            vals.append(float(f(t1, t2)))
            gaps.append(ind.wrench_gap(ind.four_bar_passive(t1, t2)))
            keep.append(t1)
        vals, gaps = np.array(vals), np.array(gaps)
        # every sign change of the closed form sits at a near-zero of the independent gap
        changes = np.nonzero(np.sign(vals[1:]) != np.sign(vals[:-1]))[0]
        for i in changes:
            assert min(gaps[i], gaps[i + 1]) < 5e-3
        # and away from the closed form's zeros the independent matrix has full rank
        far = np.abs(vals) > 0.05 * np.max(np.abs(vals))
        assert np.all(gaps[far] > 1e-4)
    # the singular configurations solved from the closed form are rank-deficient independently
    sols = four_bar_numeric.solve("theta1")
    assert len(sols) >= 2  # the crank's two dead positions, cos θ1 = -1/4 (Fig. 1b)
    for cfg in sols:
        assert ind.wrench_gap(ind.four_bar_passive(cfg["theta1"], cfg["theta2"])) < 1e-9


def test_driving_2S1_changes_the_condition(four_bar_2s1):
    """Driving ²S1 instead: the condition is in the new passive joints (A, B, C collinear)."""
    f = four_bar_2s1.lambdify("condition")
    sols = four_bar_2s1.solve("theta1")
    assert len(sols) >= 2  # A, B, C collinear on the closure: cos θ1 = 7/8, θ2 = 0, twice
    for cfg in sols:
        assert ind.wrench_gap(ind.four_bar_passive_driven_2s1(cfg["theta1"], cfg["theta2"])) < 1e-9
        A, B, C, D = ind.four_bar_points(cfg["theta1"], cfg["theta2"])
        assert abs(np.cross(B - A, C - A)[2]) < 1e-9
    assert abs(float(f(0.3, 0.0))) < 1e-12  # A, B, C collinear when θ2 = 0


def test_lambdify_defaults_and_parameters(four_bar):
    f = four_bar.lambdify()
    expr = four_bar.condition
    val = float(expr.subs({th1: 0.3, th2: -1.1, a: 2, b: 2, d: 3}))
    assert f(0.3, -1.1) == pytest.approx(val)
    assert f(0.3, -1.1, d=4.0) == pytest.approx(float(expr.subs({th1: 0.3, th2: -1.1, a: 2, b: 2, d: 4})))
    arr = f(np.array([0.3, 0.4]), np.array([-1.1, 0.2]))
    assert arr.shape == (2,)
    with pytest.raises(TypeError):
        f(0.3, -1.1, e=1.0)


def test_uncontrollable_twist_of_fig1b_is_about_the_instant_centre(four_bar_numeric):
    cfg = paper.fig1b_configuration(four_bar_numeric)
    tw = four_bar_numeric.uncontrollable_twist(cfg)
    A, B, C, D = ind.four_bar_points(cfg["theta1"], cfg["theta2"])
    # with the crank locked the coupler can only turn about B
    assert np.allclose(tw.point[:2], B[:2], atol=1e-8)
    assert np.allclose(np.abs(tw.direction), [0, 0, 1])


def test_assemble_gives_both_modes_on_the_closure(four_bar_numeric):
    modes = four_bar_numeric.assemble({"theta1": 0.5})
    assert len(modes) == 2
    expected = sorted(ind.four_bar_theta2(0.5))
    got = sorted(np.angle(np.exp(1j * np.array([m["theta2"] for m in modes]))))
    assert np.allclose(got, np.angle(np.exp(1j * np.array(expected))), atol=1e-9)
    for m in modes:
        ev = four_bar_numeric.evaluate(m)
        assert not ev["singular"] and not ev["constraint_singular"] and not ev["leg_singular"]


def test_evaluate_flags_a_leg_singularity_without_raising(rrprr_numeric):
    ev = rrprr_numeric.evaluate(dict(theta1=0.3, theta2=0.2, d3=0.0, theta4=0.1, theta5=0.2))
    assert ev["singular"] and ev["leg_singular"] == [("1", ["1S2", "1S4"])]
    # is_singular follows the same rule (it used to look at the rank gap only)
    assert rrprr_numeric.is_singular(dict(theta1=0.3, theta2=0.2, d3=0.0, theta4=0.1, theta5=0.2))


def test_every_configuration_question_checks_the_loop_closures(four_bar_numeric):
    # θ1 = 0.5, θ2 = 0.1 is not an assembly of the four-bar: every question refuses it
    off = {"theta1": 0.5, "theta2": 0.1}
    an = four_bar_numeric
    for ask in (an.evaluate, an.is_singular, an.screws_at, an.uncontrollable_twist,
                lambda c: an.joint_rates(c, [0, 0, 1, 0, 0, 0])):
        with pytest.raises(ConfigurationError, match="violates the closure"):
            ask(off)
