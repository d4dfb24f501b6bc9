"""The bundled catalogue, each mechanism checked against its independent numpy model.

For every bundled mechanism (``gasing.models.BUNDLED``: the catalogue, the paper's two
and the 3-RPS):

* random configurations on the loop closures: gasing's condition is ≈ 0 exactly where
  the independent wrench-rank model (tests/independent_catalogue.py) is rank-deficient;
* along random 1-D slices through the configuration space (on the closures), every sign
  change of gasing's condition is a singular configuration of the independent model, and
  every zero of the independent σ_n/σ_1 is a zero of gasing's condition;
* every factor means what its kind says: on a leg factor's zero set some leg's own joint
  screws are dependent; on a parametrisation factor's the free pose's Jacobian drops rank;
  on an essential factor's zero set the stacked wrenches lose rank (also where a leg is
  singular there too: the 3T1R's d4 = 0 puts all four wrench lines in the base plane, a
  genuine singularity beyond the UPS legs' own).

Tests that need engine features not yet available are strict xfails naming the gap.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from catalogue_helpers import REGULAR, Slice, conditions_of, derived, function_of, model, slices

import gasing
from gasing.models import BUNDLED, CATALOGUE

#: Mechanisms whose derivation needs an engine feature this branch does not have yet.
NEEDS_ENGINE = {}
#: Factor classification needing the engine (a factor of the wrong kind).
NEEDS_ENGINE_FACTORS = dict(NEEDS_ENGINE)
REDUNDANT = {"planar_4rrr"}
#: Mechanisms without parallel singularities apart from their legs' own (see the Agile Eye tests).
NO_TYPE2 = {"agile_eye", "translational_3crr"}
#: Mechanisms whose condition is a square (it touches zero without changing sign): the 3-UPU
#: wrist's det[m_i]² (tests/test_factor_quotient_wrist.py); its zeros are the independent model's.
SQUARE_CONDITION = {"three_upu_wrist"}
#: Mechanisms whose leg factors change sign only between assembly branches: the factor (a leg
#: stretched) vanishes where two branches of the closure set meet (a fold, the workspace's
#: boundary), so a search for sign changes along one branch finds no point (300 assembled
#: samples of the 3-CRR: each leg factor positive on 52 %, negative on 48 %, by branch).
LEG_FOLDS = {"translational_3crr": "leg factors vanish only at folds of the closure set (no sign change on a branch)"}


def params(names, table):
    return [
        pytest.param(n, marks=pytest.mark.xfail(strict=True, reason=table[n])) if n in table else n
        for n in names
    ]


#: Mechanisms whose condition is too large for these tests' sympy functions (328,409 terms for
#: the 6-RUS): tests/test_hexa.py checks them against their independent models with gasing's own
#: evaluation instead.
HEAVY = {"hexa_6rus": "tests/test_hexa.py"}

#: Every bundled mechanism: the catalogue, the paper's two and the 3-RPS (the heavy ones apart).
ALL = [n for n in BUNDLED if n not in HEAVY]
NON_REDUNDANT = [n for n in ALL if n not in REDUNDANT]


# -- the catalogue itself -----------------------------------------------------------


def test_every_catalogue_spec_is_shipped_in_the_package():
    from importlib import resources

    files = {p.name for p in resources.files("gasing").joinpath("specs").iterdir() if p.name.endswith(".toml")}
    assert files == {f"{n}.toml" for n in CATALOGUE}
    assert set(CATALOGUE) <= set(gasing.models.BUNDLED)


def test_the_pyproject_ships_the_specs():
    import tomllib
    from pathlib import Path

    pyproject = tomllib.loads((Path(__file__).resolve().parent.parent / "pyproject.toml").read_text())
    assert "specs/*.toml" in pyproject["tool"]["setuptools"]["package-data"]["gasing"]


@pytest.mark.parametrize("name", params(CATALOGUE, {k: v for k, v in NEEDS_ENGINE.items() if k != "planar_4rrr"}))
def test_spec_loads_with_its_reference_and_the_model_agrees_on_variables(name):
    import re

    m = gasing.models.bundled(name)
    assert m.name == name
    assert re.search(r"\((?:[^()]*\D)?(19|20)\d\d\)$", m.description), m.description  # "(Author YEAR)"
    assert [v.name for v in m.variables] == list(model(name).names)
    text = gasing.models.spec_path(name).read_text(encoding="utf-8")
    assert "Reference" in text  # the geometry and the literature in comments


def test_bundled_planar_3rrr_is_the_derivations_spec():
    from pathlib import Path

    from gasing.mechanism.spec import read_spec

    ours = gasing.models.bundled("planar_3rrr")
    theirs = read_spec(Path(__file__).resolve().parent.parent / "derivations" / "planar_3rrr.toml").mechanism
    assert {**ours.__dict__, "description": ""} == {**theirs.__dict__, "description": ""}


def test_unknown_catalogue_name_is_a_clear_error():
    with pytest.raises(gasing.MechanismError, match="unknown catalogue mechanism 'nope'"):
        gasing.models.spec_path("nope")


# -- the independent models are what the specs say (closures, sanity) ---------------


@pytest.mark.parametrize("name", ALL)
def test_independent_model_samples_lie_on_its_closures(name):
    m = model(name)
    rng = np.random.default_rng(11)
    for _ in range(10):
        q = m.sample(rng)
        r = m.closure(q)
        assert r.size == 0 or np.max(np.abs(r)) < 1e-8
        assert len(q) == len(m.names)


# -- gasing against the independent model ---------------------------------------------


@pytest.mark.parametrize("name", params(ALL, NEEDS_ENGINE))
def test_closures_agree_with_the_independent_geometry(name):
    """gasing's loop closures vanish on the independent model's configurations."""
    an, m = derived(name), model(name)
    if not an.closures:
        assert m.closure(m.p_center).size == 0 or len(m.names) == m.dof
        return
    closure = an.lambdify("closure")
    rng = np.random.default_rng(2)
    qs = np.array([m.sample(rng) for _ in range(20)])
    res = closure(*qs.T)
    assert np.max(np.abs(res)) < 1e-8


@pytest.mark.parametrize("name", params(ALL, NEEDS_ENGINE))
def test_random_configurations_agree(name):
    """condition ≈ 0 ⇔ the independent stack of wrenches is rank-deficient."""
    an, m = derived(name), model(name)
    f = conditions_of(an)
    rng = np.random.default_rng(3)
    qs = np.array([m.sample(rng) for _ in range(40)])
    values = np.max(np.abs(f(qs)), axis=0)
    scale = np.median(values)
    assert scale > 0
    gaps = np.array([m.gap(q) for q in qs])
    gasing_singular = values < REGULAR * scale
    independent_singular = gaps < REGULAR
    assert list(gasing_singular) == list(independent_singular)
    assert len(qs) == 40 and not gasing_singular.all()


@pytest.mark.parametrize("name", params(NON_REDUNDANT, NEEDS_ENGINE))
@pytest.mark.slow
def test_slice_roots_agree(name):
    """Sign changes of gasing's condition along slices are singular for the independent
    model, and the independent model's zeros along the same slices are zeros of gasing's
    condition (bisection / golden section to ~1e-13 in the slice parameter)."""
    an, m = derived(name), model(name)
    f = conditions_of(an)
    def cond(q):
        q = np.asarray(q, float)
        out = f(np.atleast_2d(q))[0]
        return float(out[0]) if q.ndim == 1 else out

    found_gasing = found_independent = 0
    for s in slices(m, seed=5, count=6, half=2.0):
        roots, vals = s.sign_roots(cond)
        scale = np.nanmax(np.abs(vals))
        for t in roots:
            q = s.q(t)
            assert m.gap(q) < 1e-6, (name, q, m.gap(q))
            found_gasing += 1
        iroots, _ = s.gap_roots()
        for t in iroots:
            q = s.q(t)
            assert abs(cond(q)) < REGULAR * scale, (name, q, cond(q) / scale)
            found_independent += 1
        # the two root sets are the same points of the slice
        for t in iroots:
            assert roots and min(abs(np.array(roots) - t)) < 1e-5 or abs(cond(s.q(t))) < 1e-9 * scale
    if name in NO_TYPE2:
        # the Agile Eye: det ≤ 0 everywhere, zero only where a leg folds (v_i ∥ u_i)
        assert found_gasing == 0, found_gasing
    elif name in SQUARE_CONDITION:
        assert found_gasing == 0 and found_independent >= 2, (found_gasing, found_independent)
    else:
        assert found_gasing >= 2 and found_independent >= 2, (found_gasing, found_independent)


def _factor_points(an, m, expr, limit=4):
    """Points on the closures where ``expr`` changes sign: along random slices, and for a
    mechanism without closures (a free pose) also along the coordinate lines of the
    factor's variables through random configurations, over a whole turn or ±3 lengths."""
    g = function_of(an, expr)
    lines = list(slices(m, seed=5, count=6, half=2.0))
    if m.dof == len(m.names):
        lines += slices(m, seed=7, count=3, half=6.0)
        rng = np.random.default_rng(17)
        used = {s.name for s in sp.sympify(expr).free_symbols}
        for i, name in enumerate(m.names):
            if name in used:
                for _ in range(2):
                    p0 = m.sample(rng)
                    p0[i] = 0.0
                    e = np.zeros(m.dof)
                    e[i] = 1.0
                    lines.append(Slice(m, p0, e, m.branches[0], half=3.1))
    out = []
    for s in lines:
        roots, _ = s.sign_roots(g, limit=limit - len(out))
        out += [s.q(t) for t in roots]
        if len(out) >= limit:
            break
    return out


@pytest.mark.parametrize("name", params(ALL, NEEDS_ENGINE_FACTORS))
@pytest.mark.slow
def test_every_factor_means_what_its_kind_says(name):
    if name in LEG_FOLDS:
        pytest.skip(LEG_FOLDS[name])
    an, m = derived(name), model(name)
    checked = 0
    factors = list(an.factors) + [f for f in an.leg_factors if f not in an.factors]
    for factor in factors:
        if factor.kind in ("constant", "design"):
            assert not (sp.sympify(factor.expr).free_symbols & set(an.variables)), factor
            continue
        for q in _factor_points(an, m, factor.expr):
            legs = m.leg_gaps(q)
            if factor.kind == "leg":
                assert min(legs) < 1e-6, (name, factor.expr, legs)
            elif factor.kind == "parametrisation":
                assert m.parametrisation_gap(q) < 1e-6, (name, factor.expr)
            else:
                assert factor.kind == "essential", factor.kind
                assert m.gap(q) < 1e-6, (name, factor.expr, m.gap(q))
                assert m.parametrisation_gap(q) > 1e-6, (name, factor.expr, "a parametrisation singularity")
            checked += 1
    if any(f.kind not in ("constant", "design") for f in factors):
        assert checked >= 2, checked


# -- the command line on a redundantly actuated mechanism ---------------------------------


@pytest.mark.slow
def test_cli_derives_and_checks_the_redundant_4rrr():
    """No single polynomial: text, json and latex list the polynomials that vanish together;
    ``check`` at the home pose (all four distal lines through the centre) reports singular,
    with the uncontrollable rotation about the centre."""
    import io
    import json

    from gasing import cli

    def run(*argv):
        out, err = io.StringIO(), io.StringIO()
        return cli.main(list(argv), stdout=out, stderr=err), out.getvalue(), err.getvalue()

    an = derived("planar_4rrr")
    code, out, err = run("derive", "planar_4rrr", "--numeric", "--format", "json")
    assert code == 0, err
    data = json.loads(out)
    assert data["condition"] is None and data["redundancy"] == "actuation"
    assert len(data["conditions"]) == len(an.conditions) >= 2
    for fmt in ("text", "latex"):
        code, out, err = run("derive", "planar_4rrr", "--numeric", "--format", fmt)
        assert code == 0 and "vanish together" in out, err
    home = model("planar_4rrr").home_configuration()
    at = [f"{n}={float(v)!r}" for n, v in zip(model("planar_4rrr").names, home)]
    code, out, err = run("check", "planar_4rrr", "--at", *at, "--json")
    data = json.loads(out)
    assert data["singular"] and data["condition"] is None and len(data["conditions"]) == len(an.conditions)
    assert data["twist"]["kind"] == "rotation" and np.allclose(data["twist"]["point"], [0, 0, 0], atol=1e-9)
    assert np.allclose(np.abs(data["twist"]["direction"]), [0, 0, 1])
