"""The Hexa-type 6-RUS of the catalogue (gasing/specs/hexa_6rus.toml; issue #18) against its
independent numpy model (tests/independent_catalogue.py: Hexa6RUS, its own rotation matrices,
the arm angles from the rods' circles, the rank of the stacked reciprocal wrenches by SVD).

Its essential condition has 328,409 terms in twelve variables (the pose and six arm angles), so
the generic catalogue tests, which build sympy functions of every condition, leave it out
(test_catalogue.HEAVY); here gasing's own evaluation is used: ``Analysis.lambdify`` (numpy, by
blocks of terms) and the exact TrigPoly. Every test derives it once (about 7 s of CPU), so all
are slow.
"""

from __future__ import annotations

import random

import flint
import numpy as np
import pytest
from catalogue_helpers import REGULAR, SINGULAR, slices
from independent_catalogue import MODELS

import gasing

pytestmark = pytest.mark.slow

NAME = "hexa_6rus"


@pytest.fixture(scope="module")
def hexa():
    return gasing.analyze(gasing.models.bundled(NAME), numeric=True)


@pytest.fixture(scope="module")
def model():
    return MODELS[NAME]


def _function(an):
    f = an.lambdify()
    return lambda qs: np.asarray(f(*np.atleast_2d(np.asarray(qs, float)).T), float)


def test_the_spec_and_the_model_agree_on_variables_and_closures(hexa, model):
    assert [str(v) for v in hexa.variables] == list(model.names)
    assert hexa.mechanism.description.endswith("(Pierrot, Dauchez & Fournier 1991)")
    closure = hexa.lambdify("closure")
    rng = np.random.default_rng(2)
    qs = np.array([model.sample(rng) for _ in range(10)])
    assert np.max(np.abs(model.closure(qs[0]))) < 1e-12
    assert np.max(np.abs(closure(*qs.T))) < 1e-8
    # the home pose: every arm horizontal, outwards
    assert np.allclose(model.chart(model.p_center)[6:], 0.0, atol=1e-12)


def test_the_factors(hexa):
    kinds = [f.kind for f in hexa.factors]
    assert kinds.count("leg") == 6 and kinds.count("essential") == 1 and kinds.count("parametrisation") == 1
    assert len(hexa.condition_poly) == hexa.terms() == 328409
    # the six legs' factors: one per leg
    assert sorted(f.meaning.split()[1] for f in hexa.factors if f.kind == "leg") == ["1", "2", "3", "4", "5", "6"]


def test_random_configurations_agree(hexa, model):
    """condition ≈ 0 ⇔ the independent stack of the six rods' wrenches is rank-deficient."""
    f = _function(hexa)
    rng = np.random.default_rng(3)
    qs = np.array([model.sample(rng) for _ in range(24)])
    values = np.abs(f(qs))
    scale = np.median(values)
    gaps = np.array([model.gap(q) for q in qs])
    assert scale > 0
    assert list(values < REGULAR * scale) == list(gaps < REGULAR)
    assert not (gaps < REGULAR).any()  # random configurations are regular


def _refine(s, f, lo, hi, flo):
    """A sign change of f along a slice, narrowed to 1e-13 in t by 32 sections a step (one
    array evaluation a step: a single point of this condition costs as much as 32)."""
    while hi - lo > 1e-13:
        ts = np.linspace(lo, hi, 33)
        qs = [s.q(t) for t in ts]
        if any(q is None for q in qs):
            return None
        vals = f(np.array(qs))
        k = next((i for i in range(32) if np.sign(vals[i + 1]) != np.sign(flo)), None)
        if k is None:
            return None
        lo, hi, flo = ts[k], ts[k + 1], vals[k]
    return 0.5 * (lo + hi)


def test_singular_configurations_agree_along_slices(hexa, model):
    """Every sign change of gasing's condition along a slice (on the closures) is singular for the
    independent model, and every zero of the model's σ_6/σ_1 there is a zero of the condition."""
    f = _function(hexa)
    found, zeros = [], []
    for s in slices(model, 5, count=3):
        idx = np.where(s.valid)[0]
        vals = np.full(len(s.t), np.nan)
        vals[idx] = f(s.qs[idx])
        for a, b in s.runs():
            for i in range(a, b):
                if np.sign(vals[i]) * np.sign(vals[i + 1]) < 0:
                    t = _refine(s, f, s.t[i], s.t[i + 1], vals[i])
                    if t is not None:
                        found.append((s, t))
        roots, _ = s.gap_roots()
        zeros += [(s, t, np.nanmax(np.abs(vals))) for t in roots]
    assert len(found) >= 2 and len(zeros) >= 2
    for s, t in found:
        assert model.gap(s.q(t)) < SINGULAR, t
    for s, t, size in zeros:
        assert abs(f(s.q(t)[None])[0]) < 1e-9 * size, t


def _exact_value(poly, gvals):
    """The exact value of a TrigPoly at generator values that are exact binary numbers."""
    ctx = poly.poly.context()
    q = [flint.fmpq(*float(v).as_integer_ratio()) for v in gvals]
    value = poly.poly.subs({ctx.names()[i]: q[i] for i in range(len(q))})
    return float(value.leading_coefficient()) if not value.is_zero() else 0.0


def test_lambdify_and_the_generated_python_module_agree_with_the_exact_polynomial(hexa):
    """The 328,409-term condition through ``lambdify`` and through the generated numpy module
    (`gasing derive hexa_6rus --format python`), against FLINT's exact value at configurations
    whose cosines and sines are exact binary numbers (rational points on the circles, rounded)."""
    from gasing.export.codegen import python_source

    poly = hexa.condition_poly
    f = hexa.lambdify()
    namespace: dict = {}
    exec(compile(python_source(hexa), "hexa_6rus.py", "exec"), namespace)  # noqa: S102 - our own generated module
    size = float(np.abs(poly.table.floats).sum())
    rng = random.Random(18)
    for _ in range(2):
        q = [rng.uniform(-1, 1) for _ in hexa.variables]
        gvals = poly.generator_values(dict(zip([str(v) for v in hexa.variables], q)))
        exact = _exact_value(poly, gvals)
        for value in (float(f(*q)), float(namespace["condition"](*q))):
            assert abs(value - exact) <= 1e-12 * size, (value, exact)


def test_the_factors_multiply_to_the_reduced_condition_and_its_expansion_is_refused(hexa):
    """``an.reduced`` expanded would be the 328,409-term essential factor times six leg factors:
    refused by its size bound before any work (it grew past 14 GB before); the identity
    reduced = Π factors (parametrisation left out) holds at random points of the circles, the
    reduced condition taken as the derivation has it, its wedge times the legs' contents."""
    d = hexa.derivation
    with pytest.raises(gasing.errors.TooLargeError, match="may have up to"):
        _ = hexa.report.reduced_element
    rng = random.Random(7)
    names = [str(v) for v in hexa.variables]
    for _ in range(3):
        cfg = dict(zip(names, (rng.uniform(-1, 1) for _ in names)))
        reduced = d.reduced.frozen().evaluate(cfg)
        for g in d.contents.values():
            if g is not None:
                reduced *= g.frozen().evaluate(cfg)
        product = 1.0
        for f in hexa.factors:
            if f.in_reduced:
                product *= (float(f.expr) if f.poly is None else f.poly.evaluate(cfg)) ** f.multiplicity
        assert abs(product - reduced) <= 1e-9 * abs(reduced), (product, reduced)


def test_the_text_and_latex_reports_name_every_factor_without_expanding_the_essential_one(hexa):
    # the 328,409-term essential factor is shown by name (F), bounded, and never built in sympy;
    # every other named factor is printed once with its meaning (issues #18, #20)
    from gasing.cli.derive import text_report
    from gasing.export import factored, latex

    shown = factored.shown_factors(hexa.factors)
    text = text_report(hexa)
    assert len(text) < 100_000 and " * F = 0" in text
    lines = text.splitlines()
    for s in shown:
        if s.kind == "constant" or s.inline:
            continue
        name = factored.subscript_name(s.name)
        rows = [line for line in lines if line.split()[:1] == [name] and line.split()[1:2] != ["="]]
        assert len(rows) == 1 and s.kinds[0] in rows[0], name  # its row: name, kind, meaning
        printed = sum(line.strip().startswith(f"{name} = ") for line in lines)
        assert printed == 1, name  # its polynomial once (a summary beyond the text limit)
    (big,) = [s for s in shown if s.terms > factored.MAX_FOLD_TERMS]
    assert big.kind == "essential" and big.terms == 328_409
    tex = latex.document(hexa)
    assert len(tex) < 200_000 and "328409" in tex.replace(",", "").replace("{", "").replace("}", "")
