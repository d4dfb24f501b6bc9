"""Bad input: one clear error naming what and where; degenerate geometry detected, never 0."""

import pytest

import gasing
from gasing import models
from gasing.mechanism import Joint, Leg, Mechanism, Revolute, Translate


def test_coincident_revolutes_are_a_degenerate_leg():
    base = models.four_bar()
    z = (0, 0, 1)
    d = gasing.symbol("d")
    bad = Leg("2", (Joint("R", "2S1", point=(d, 0, 0), axis=z), Joint("R", "2S2", point=(d, 0, 0), axis=z),
                    Joint("P", "2Sd", role="dummy", axis=(1, 0, 0))))
    mech = Mechanism(name="bad", chain=base.chain, chain_dummies=base.chain_dummies, legs=(bad,),
                     parameters=base.parameters, subspace="planar")
    with pytest.raises(gasing.DegenerateLegError) as err:
        gasing.analyze(mech)
    assert "leg '2'" in str(err.value) and "2S1" in str(err.value) and "2S2" in str(err.value)
    assert "\n" not in str(err.value)


def test_dependent_dummy_is_reported():
    base = models.four_bar()
    mech = Mechanism(name="bad", chain=base.chain,
                     chain_dummies=(Joint("R", "1Sd", role="dummy", point=(0, 0, 0), axis=(0, 0, 1)),),
                     legs=base.legs, parameters=base.parameters, subspace="planar")
    with pytest.raises(gasing.DegenerateLegError, match="1Sd"):
        gasing.analyze(mech)


def test_wrong_number_of_active_joints():
    base = models.four_bar()
    j = base.legs[0].joints
    leg2 = Leg("2", (Joint("R", "2S1", role="active", point=j[0].point, axis=(0, 0, 1)), j[1], j[2]))
    mech = Mechanism(name="two_drives", chain=base.chain, chain_dummies=base.chain_dummies, legs=(leg2,),
                     parameters=base.parameters, subspace="planar")
    with pytest.raises(gasing.MechanismError, match="needs 1 active"):
        gasing.analyze(mech)


def test_screw_leaving_the_plane():
    base = models.four_bar()
    j = base.legs[0].joints
    leg2 = Leg("2", (Joint("R", "2S1", point=j[0].point, axis=(1, 0, 0)), j[1], j[2]))
    mech = Mechanism(name="warped", chain=base.chain, chain_dummies=base.chain_dummies, legs=(leg2,),
                     parameters=base.parameters, subspace="planar")
    with pytest.raises(gasing.MechanismError, match="leaves the x-y plane"):
        gasing.analyze(mech)


def test_too_many_joints_suggests_ups():
    base = models.rrprr_3sps()
    leg = base.legs[0]
    sps = Leg("2", (Joint("S", "2S0", point=leg.joints[0].point), leg.joints[1], leg.joints[2]),
              base_anchor=leg.joints[0].point, platform_anchor=leg.joints[2].point)
    mech = Mechanism(name="sps", chain=base.chain, chain_dummies=base.chain_dummies,
                     legs=(sps,) + base.legs[1:], parameters=base.parameters)
    with pytest.raises(gasing.MechanismError, match="U-P-S"):
        gasing.analyze(mech)


@pytest.mark.parametrize(
    "kwargs, match",
    [
        (dict(kind="X", name="j"), "kind"),
        (dict(kind="R", name="j", role="driven", point=(0, 0, 0), axis=(0, 0, 1)), "role"),
        (dict(kind="R", name="j", axis=(0, 0, 1)), "needs a point"),
        (dict(kind="R", name="j", point=(0, 0), axis=(0, 0, 1)), "expected 3"),
        (dict(kind="S", name="j", role="active", point=(0, 0, 0)), "only be passive"),
        (dict(kind="R", name="j", point=(0, 0, 0), axis="z"), "expected 3"),
    ],
)
def test_joint_validation(kwargs, match):
    with pytest.raises(gasing.MechanismError, match=match):
        Joint(**kwargs)


def test_unknown_symbol_in_geometry():
    base = models.four_bar()
    j = base.legs[0].joints
    e = gasing.symbol("e")
    leg2 = Leg("2", (Joint("R", "2S1", point=(e, 0, 0), axis=(0, 0, 1)), j[1], j[2]))
    with pytest.raises(gasing.MechanismError, match="e, which is neither"):
        Mechanism(name="x", chain=base.chain, chain_dummies=base.chain_dummies, legs=(leg2,),
                  parameters=base.parameters, subspace="planar")


def test_configuration_errors(four_bar_numeric):
    with pytest.raises(gasing.ConfigurationError, match="no value for theta2"):
        four_bar_numeric.evaluate({"theta1": 0.1})
    with pytest.raises(gasing.ConfigurationError, match="unknown name"):
        four_bar_numeric.evaluate({"theta1": 0.1, "theta2": 0.2, "phi": 1})
    with pytest.raises(gasing.ConfigurationError, match="violates the closure"):
        four_bar_numeric.evaluate({"theta1": 0.1, "theta2": 0.2})
    with pytest.raises(gasing.ConfigurationError, match="fix"):
        four_bar_numeric.solve("theta1", {"theta2": 0.3})


def test_identically_singular_mechanism_is_an_error():
    """A mechanism whose legs always share a passive twist: reported, not returned as 0."""
    th1, th2 = gasing.symbol("theta1"), gasing.symbol("theta2")
    z = (0, 0, 1)
    a = gasing.symbol("a")
    chain = (Revolute(th1, z, role="active", name="1S1"), Translate((a, 0, 0)), Revolute(th2, z, name="1S2"))
    # leg 2 pivots at the crank's end B in the platform frame and at A: always collinear with B
    leg2 = Leg("2", (Joint("R", "2S1", point=(0, 0, 0), axis=z), Joint("R", "2S2", point=(0, 0, 0), axis=z, frame="platform"),
                     Joint("P", "2Sd", role="dummy", axis=(1, 0, 0))))
    mech = Mechanism(name="degenerate", chain=chain, chain_dummies=(Joint("P", "1Sd", role="dummy", axis=(1, 0, 0)),),
                     legs=(leg2,), parameters={a: 2}, subspace="planar")
    with pytest.raises(gasing.MechanismError, match="singular in every configuration"):
        gasing.analyze(mech)
