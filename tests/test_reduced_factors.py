"""``Analysis.reduced`` is the product of ``Analysis.factors``; redundancy is exact (issue 18).

* For every bundled mechanism the reduced condition equals the product of its factors with
  their multiplicities, exactly, in the ring — the constant factor is the stated constant,
  and a free pose's parametrisation factors (``in_reduced`` False) are the only ones left out.
* Redundant constraints whose rank minors have a constant gcd (a 3-CRR with orthogonal C
  axes): the reduced condition is the legs' coplanarity factors, no essential singularity,
  checked against an independent numpy rank test.
* Redundant actuation (the planar 4-RRR): no single polynomial, and its LaTeX shows the set.
* Every minor is formed: the only limit is a refusal, never a silent cut.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from independent import prismatic, revolute, scale_free_gap, wrench_gap
from independent_catalogue import circle_intersection

import gasing
from gasing.errors import MechanismError, NoSingleConditionError
from gasing.singularity import redundancy

SPECS = Path(__file__).parent / "specs"


def _product_in_ring(an):
    ring = an.derivation.ring
    prod = ring.one
    for f in an.factors:
        if f.in_reduced:
            prod = ring.reduce(prod * ring.from_expr(f.expr) ** f.multiplicity)
    return prod


def _check_product(an):
    name = an.name
    reduced = an.report.reduced_element
    assert reduced, f"{name}: the reduced condition is 0"
    assert _product_in_ring(an) == reduced
    # at most one constant, and it is the stated one; every other factor involves a symbol
    constants = [f for f in an.factors if f.kind == "constant"]
    assert len(constants) <= 1 and all(f.expr.is_number and f.expr != 0 for f in constants)
    assert all(f.expr.free_symbols for f in an.factors if f.kind != "constant")
    assert all(f.in_reduced for f in an.factors if f.kind != "parametrisation")


#: over a second to derive and factor: the slow (symbolic) variant covers them
_HEAVY = {"three_prs", "general_gough_stewart", "planar_3rrr", "hexa_6rus"}

#: Reduced conditions too large to expand (refused, TooLargeError: the 6-RUS's 328,409-term
#: essential factor times its six legs' factors): tests/test_hexa.py checks the product at points.
_UNEXPANDED = {"hexa_6rus"}


@pytest.mark.parametrize("name", sorted(set(gasing.models.BUNDLED) - _HEAVY))
def test_reduced_is_the_product_of_the_factors(name):
    _check_product(gasing.analyze(gasing.models.bundled(name), numeric=True))


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(set(gasing.models.BUNDLED) - _UNEXPANDED))
def test_reduced_is_the_product_of_the_factors_symbolic(name):
    _check_product(gasing.analyze(gasing.models.bundled(name)))


def test_rrprr_reduced_holds_the_leg_factors(rrprr):
    """The issue's case: reduced/condition was −3√3/8 with d3, g₂, g₃, g₄ listed but missing."""
    ring = rrprr.derivation.ring
    rest = ring.one
    for f in rrprr.factors:
        if f.kind in ("leg", "design", "constant"):
            rest = ring.reduce(rest * ring.from_expr(f.expr) ** f.multiplicity)
    assert ring.reduce(rest * rrprr.condition_element) == rrprr.report.reduced_element
    d3 = ring.from_expr(rrprr.symbol("d3"))
    assert [f.expr for f in rrprr.leg_factors][0] == rrprr.symbol("d3")
    assert rrprr.report.reduced_element.exquo(d3)  # d3 = 0, the leg singularity, divides reduced


def test_free_pose_parametrisation_is_left_out_of_reduced():
    an = gasing.analyze(gasing.models.bundled("tsai_3upu"))
    out = [f for f in an.factors if not f.in_reduced]
    assert all(f.kind == "parametrisation" for f in out)


def test_factor_flag_round_trips():
    f = gasing.singularity.factors.Factor(sp.Symbol("x"), 2, "parametrisation", "m", in_reduced=False)
    assert "in_reduced=False" in repr(f) and f != gasing.singularity.factors.Factor(sp.Symbol("x"), 2, "parametrisation", "m")


# -- redundant constraints with a constant gcd: the 3-CRR -----------------------------------


@pytest.fixture(scope="module")
def crr():
    return gasing.analyze(gasing.read_spec(SPECS / "three_crr_orthogonal.toml").mechanism)


def _crr_legs(x, y, z, branch=(1, 1, 1)):
    """numpy only: per leg, (joint screws, passive screws), or None where it does not assemble."""
    t = np.array([x, y, z])
    e = np.eye(3)
    out, angles = [], []
    # leg i: C along e_i through A_i, elbow E_i at 1 from A_i and from B_i (in the plane ⟂ e_i)
    specs = [(0, (1, 2), np.array([0, 2, 0.0]), np.array([0, 1, 0.0])),
             (1, (2, 0), np.array([0, 0, 2.0]), np.array([0, 0, 1.0])),
             (2, (0, 1), np.array([2, 0, 0.0]), np.array([1, 0, 0.0]))]
    for (i, (p, q), a, b_local), br in zip(specs, branch):
        b = t + b_local
        c = circle_intersection((a[p], a[q]), 1.0, (b[p], b[q]), 1.0, br)
        if c is None:
            return None, None
        elbow = b.copy()
        elbow[p], elbow[q] = c[0], c[1]
        passive = [revolute(e[i], a), revolute(e[i], elbow), revolute(e[i], b)]
        out.append((np.array(passive + [prismatic(e[i])]), np.array(passive)))
        rel = elbow - a  # the spec's φ: E = A + (cos φ, sin φ) in the (p, q) plane ... as written
        angles.append(rel)
    return out, angles


def _crr_config(x, y, z, angles):
    # E1 = (x, 2 + cos φ1, sin φ1); E2 = (sin φ2, y, 2 + cos φ2); E3 = (2 + cos φ3, sin φ3, z)
    r1, r2, r3 = angles
    return {"x": x, "y": y, "z": z, "phi1": float(np.arctan2(r1[2], r1[1])),
            "phi2": float(np.arctan2(r2[0], r2[2])), "phi3": float(np.arctan2(r3[1], r3[0]))}


def test_crr_reduced_is_its_leg_factors(crr):
    assert crr.redundancy == "constraint"
    assert crr.report.reduced_element and crr.reduced != 0
    assert _product_in_ring(crr) == crr.report.reduced_element
    legs = crr.leg_factors
    assert len(legs) == 3 and sorted(f.meaning.split()[1] for f in legs) == ["1", "2", "3"]
    assert crr.essential_factors == ()
    assert crr.condition == 1  # isotropic: no actuation singularity
    assert crr.constraint_free


def test_crr_against_the_independent_rank_test(crr):
    rng = np.random.default_rng(11)
    reduced = crr.lambdify("reduced")
    checked = 0
    for _ in range(20):
        x, y, z = rng.uniform(-0.4, 0.4, 3)
        legs, angles = _crr_legs(x, y, z, branch=tuple(rng.choice([-1, 1], 3)))
        if legs is None:
            continue
        cfg = _crr_config(x, y, z, angles)
        gap = wrench_gap([p for _, p in legs])
        ev = crr.evaluate(cfg)
        assert gap > 1e-3 and not ev["singular"] and ev["normalized"] > 1e-3
        assert np.isclose(ev["normalized"], scale_free_gap([j for j, _ in legs], [p for _, p in legs]), rtol=1e-9)
        assert abs(float(reduced(*cfg.values()))) > 1e-6
        checked += 1
    assert checked >= 10


def test_crr_stretched_leg_is_a_leg_singularity(crr):
    """Leg 1 stretched (|A1 B1| = 2 in its plane): its three parallel axes coplanar."""
    x, y, z = 0.1, -1.0, 0.0  # B1 = (x, 0, 0): two units from A1 = (0, 2, 0)... in the y-z plane
    legs, angles = _crr_legs(x, y, z)
    own = np.linalg.svd(legs[0][0], compute_uv=False)
    assert own[-1] / own[0] < 1e-7  # numpy: leg 1's joint screws are dependent
    cfg = _crr_config(x, y, z, angles)
    ev = crr.evaluate(cfg)
    assert ev["singular"] and [leg for leg, _ in ev["leg_singular"]] == ["1"]
    assert abs(float(crr.lambdify("reduced")(*cfg.values()))) < 1e-12


# -- redundant actuation: no single polynomial ------------------------------------------------


@pytest.mark.slow
def test_planar_4rrr_latex_shows_the_set():
    an = gasing.analyze(gasing.models.bundled("planar_4rrr"))
    with pytest.raises(NoSingleConditionError):
        _ = an.condition
    text = an._repr_latex_()
    assert text.startswith("$") and text.count(r"\wedge") == len(an.conditions) - 1 == 3
    assert an.reduced != 0


def test_every_minor_or_a_refusal(monkeypatch):
    """No silent cap: with the limit below the 4-RRR's four minors the derivation is refused."""
    monkeypatch.setattr(redundancy, "MAX_MINORS", 3)
    with pytest.raises(MechanismError, match="more than 3 maximal minors"):
        gasing.analyze(gasing.models.bundled("planar_4rrr"))
    monkeypatch.setattr(redundancy, "MAX_MINORS", 4)
    assert len(gasing.analyze(gasing.models.bundled("planar_4rrr")).conditions) == 4


# -- a constant is never a constraint factor --------------------------------------------------


def test_a_radical_is_not_a_constraint_factor():
    """A spherical leg of two axes 60° apart: its constraint wrench's content is √3 (a number)."""
    from gasing.mechanism.model import Joint, Leg, Mechanism, Revolute, symbol

    t1, t2 = symbol("theta1"), symbol("theta2")
    half = sp.Rational(1, 2)
    m = Mechanism(
        name="spherical_pair", subspace="spherical",
        chain=(Revolute(t1, (0, 0, 1), role="active", name="1R1"), Revolute(t2, (sp.sqrt(3) * half, 0, half), name="1R2")),
        legs=(Leg("2", (Joint("R", "2R1", role="active", point=(0, 0, 0), axis=(1, 0, 0)),
                        Joint("R", "2R2", point=(0, 0, 0), axis=(0, 1, 0), frame="platform"),
                        Joint("R", "2R3", point=(0, 0, 0), axis=(1, 1, 1), frame="platform"))),),
    )
    an = gasing.analyze(m)
    ring = an.derivation.ring
    assert ring.to_expr(an.derivation.constraint_contents[0]) == sp.sqrt(3)  # the case
    assert an.constraint_factors == []
