"""The derivation's records are frozen and built complete: every leg has N screws after dummy
completion, its dummies named and counted, and nothing can be changed afterwards."""

import dataclasses

import pytest

import gasing
from gasing.singularity.record import Context, Derivation, LegSystem


@pytest.fixture(scope="module", params=["rrprr_3sps", "translational_3crr"])
def derivation(request):
    return gasing.analyze(gasing.models.bundled(request.param), numeric=True).derivation


def test_legs_are_built_complete(derivation):
    assert isinstance(derivation, Derivation) and isinstance(derivation.context, Context)
    assert derivation.legs is derivation.context.systems
    for leg in derivation.legs:
        assert isinstance(leg, LegSystem)
        assert len(leg.screws) == len(leg.names) == len(leg.roles) == derivation.dimension
        auto = [n for n in leg.names if n.startswith(f"{leg.name}Sd") and n[len(leg.name) + 2:].isdigit()]
        assert len(auto) == leg.auto_dummies
        assert (leg.leg is None) == leg.generating
    if derivation.mechanism.name == "translational_3crr":  # C, R, R: two dummies added to each leg
        assert [leg.auto_dummies for leg in derivation.legs] == [2, 2, 2]


def test_records_cannot_be_changed(derivation):
    leg = derivation.legs[1]
    with pytest.raises(dataclasses.FrozenInstanceError):
        leg.leg = None
    with pytest.raises(dataclasses.FrozenInstanceError):
        derivation.reduced = derivation.ring.zero
    with pytest.raises(AttributeError):
        leg.screws.append(leg.screws[0])
    with pytest.raises(ValueError, match="run alongside"):
        LegSystem("x", ("a",), ("passive", "active"), ((1,),))
