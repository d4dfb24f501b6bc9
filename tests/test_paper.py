"""gasing.paper: what a joint is comes from its role, and every printed identity is built
from the computed values (issue: a joint named like a dummy, a fixed λ string)."""

import random

import sympy as sp

import gasing
from gasing import paper
from gasing.algebra.ring import unit_circle_point
from gasing.mechanism.model import Distance, Joint, Leg, Mechanism, Revolute, Translate, symbol


def _renamed_four_bar():
    """The paper's four-bar with joint names that mislead any rule based on names: the
    driven crank ends in "d", the dummies do not, the passive elbow starts with "e"."""
    th1, th2 = symbol("theta1"), symbol("theta2")
    a, b, c, d = (symbol(n) for n in "abcd")
    z = (0, 0, 1)
    chain = (
        Revolute(th1, z, role="active", name="1cranked"),
        Translate((a, 0, 0)),
        Revolute(th2, z, role="passive", name="1elbow"),
    )
    rocker = Leg("2", (
        Joint("R", "2ground", point=(d, 0, 0), axis=z),
        Joint("R", "2e6", point=(b, 0, 0), axis=z, frame="platform"),
        Joint("P", "2slide", role="dummy", axis=(1, 0, 0)),
    ))
    return Mechanism(
        name="four_bar", description="renamed four-bar", chain=chain,
        chain_dummies=(Joint("P", "1slide", role="dummy", axis=(1, 0, 0)),), legs=(rocker,),
        parameters={a: 2, b: 2, c: 2, d: 3}, subspace="planar",
        closures=(Distance("|C - D| = c", (d, 0, 0), (b, 0, 0), c),),
    )


def test_roles_not_names_decide_what_a_joint_is():
    reference = {e.number: e for e in paper.equations(gasing.analyze(gasing.models.four_bar()))}
    renamed = {e.number: e for e in paper.equations(gasing.analyze(_renamed_four_bar()))}
    assert list(renamed) == list(reference) == ["16", "17", "18", "19", "20", "21", "22"]
    assert renamed["18"].holds is True and renamed["20"].holds is True
    assert sp.expand(renamed["21"].value - reference["21"].value) == 0
    assert sp.expand(renamed["18"].value["c"] - reference["18"].value["c"]) == 0
    # Eq. (20)'s c is the driven joint's D·S, not the dummy's (a name ending in "d" misled it)
    assert sp.expand(renamed["20"].value["c"] - reference["18"].value["c"]) == 0
    # the renamed joints are the ones rendered
    assert r"{}^{1}D_{\mathrm{cranked}}" in renamed["16"].latex and r"{}^{1}D_{\mathrm{slide}}" in renamed["16"].latex
    assert "elbow" not in renamed["16"].latex.split("=")[0].split(r"\wedge")[0]


def test_eq26_lambda_is_minus_det_squared_and_is_printed_from_that_value():
    an = gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)
    eq = {e.number: e for e in paper.equations(an)}["26"]
    leg = an.derivation.legs[0]
    ring = an.derivation.ring
    # det(1S) by sympy's own determinant, independent of gasing's exterior algebra
    S = sp.Matrix([[ring.to_expr(x) for x in s] for s in leg.screws])
    rng = random.Random(26)
    names = [v.name for v in an.variables]
    for _ in range(4):
        subs = {}
        for v in an.mechanism.variables:
            if v.kind == "angle":
                c, s = unit_circle_point(sp.Rational(rng.randint(-9, 9), rng.randint(10, 13)))
                subs[sp.cos(v.symbol)], subs[sp.sin(v.symbol)] = c, s
            else:
                subs[v.symbol] = sp.Rational(rng.randint(7, 40), 9)
        det = S.xreplace(subs).det()
        lam = sp.nsimplify(eq.value["lambda"].xreplace(subs))
        assert sp.simplify(lam + det**2) == 0, names
    assert eq.value["lambda_to_det_squared"] == -1
    assert eq.latex.endswith(r"= -\det\left({}^1S\right)^2")
    assert eq.value["ratio_to_paper"] == -1 and eq.latex.count(r"-\lambda") == 1
