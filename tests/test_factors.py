"""Factoring in the quotient ring Q[c, s]/(c² + s² - 1) and the factors' meanings."""

import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import gasing
from gasing.algebra.ring import TrigRing
from gasing.singularity.factors import factor_normal_form

th, ph, d = (sp.Symbol(n, real=True) for n in ("th", "ph", "d"))
R = TrigRing([th, ph], [d])
c, s, c2, s2, D = R.cos[th], R.sin[th], R.cos[ph], R.sin[ph], R.gen[d]

small = st.integers(-3, 3)


def _product(const, pairs):
    out = R.one * const
    for f, m in pairs:
        out = R.reduce(out * f**m)
    return out


@given(small, small, small)
@settings(max_examples=25, deadline=None)
def test_factorisation_multiplies_back_in_the_quotient_ring(i, j, k):
    f = R.reduce((c + i * s2 + j) * (c2 * D + k * s + 1) * (c + 2 * s - k))
    if not f:
        return
    const, pairs = factor_normal_form(R, f)
    assert _product(const, pairs) == f


def test_hidden_cosine_is_found():
    """cos θ · (cos θ + d) has the normal form 1 - s² + d c: no polynomial factor c."""
    f = R.reduce(c * (c + D))
    assert f == 1 - s**2 + D * c
    const, pairs = factor_normal_form(R, f)
    assert (c, 1) in pairs
    assert _product(const, pairs) == f


def test_gimbal_lock_of_a_three_revolute_sphere_is_a_leg_factor():
    an = gasing.analyze(gasing.models.three_rps(), numeric=True)
    phi2 = gasing.symbol("phi2")
    legs = [f for f in an.factors if f.kind == "leg"]
    assert any(f.expr == sp.cos(phi2) and "1S.1" in f.meaning and "1S.3" in f.meaning for f in legs)
    # the essential condition no longer vanishes identically on cos φ2 = 0
    assert sp.expand(an.condition.subs(phi2, sp.pi / 2)) != 0


def test_a_leg_factor_with_a_genuine_power_keeps_it_essential():
    """Swap the sphere's first two axes in the 3-RPS chain: cos φ2 then divides the reduced
    condition twice — once for the gimbal lock (leg 1's screws), once as a genuine singularity
    (the platform plane holds leg 1 and its R axis). Only the first power is a leg factor."""
    from dataclasses import replace

    base = gasing.models.three_rps()
    chain = list(base.chain)
    i1 = next(i for i, el in enumerate(chain) if getattr(el, "name", "") == "1S.1")
    chain[i1], chain[i1 + 1] = replace(chain[i1], axis=(0, 1, 0)), replace(chain[i1 + 1], axis=(1, 0, 0))
    an = gasing.analyze(replace(base, chain=tuple(chain)), numeric=True)
    phi2 = gasing.symbol("phi2")
    cos_factors = {f.kind: f.multiplicity for f in an.factors if f.expr == sp.cos(phi2)}
    assert cos_factors == {"leg": 1, "essential": 1}
    assert sp.expand(an.condition.subs(phi2, sp.pi / 2)) == 0
