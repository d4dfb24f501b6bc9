"""Conditions of 10⁵ terms and more (#18: lambdify of a 4,321-term condition raised
RecursionError): the TrigPoly evaluates any size by blocks of terms, lambdify reads it, and
the generated Python module of a condition deeper than Python's recursion limit compiles and
agrees. The polynomials are synthetic, over the four-bar's generators; every value is
compared with the exact value computed by flint at a point with exact binary coordinates."""

from __future__ import annotations

import random
import sys

import flint
import numpy as np
import pytest

import gasing
from gasing.algebra.trigpoly import TrigPoly
from gasing.export.codegen import python_source


@pytest.fixture(scope="module")
def four_bar():
    return gasing.analyze(gasing.models.four_bar(), numeric=True)


def _synthetic(gens, count, max_sin, seed=1):
    """``count`` distinct terms in normal form (cos linear), small exact coefficients."""
    rng = random.Random(seed)
    terms = {}
    while len(terms) < count:
        m = tuple(rng.randint(0, 1) if g.kind == "cos" else rng.randint(0, max_sin) for g in gens)
        terms[m] = flint.fmpq(rng.choice([-3, -2, -1, 1, 2, 3]), rng.randint(1, 4)) / flint.fmpq(2) ** sum(m)
    return TrigPoly.from_terms(gens, terms)


def _exact_at(poly, gvals):
    """The exact value at exact binary generator values (fmpq), and the sum of |terms|."""
    ctx = poly.poly.context()
    q = [flint.fmpq(*float(v).as_integer_ratio()) for v in gvals]
    value = poly.poly.subs({ctx.names()[i]: q[i] for i in range(len(q))})
    t = poly.table
    size = float(np.abs(t.floats) @ np.prod(np.abs(np.array(gvals, dtype=float))[None, :] ** t.exponents, axis=1))
    return float(value.leading_coefficient()) if not value.is_zero() else 0.0, size


@pytest.mark.slow
def test_a_100000_term_polynomial_evaluates_by_blocks(four_bar):
    gens = four_bar.condition_poly.gens
    big = _synthetic(gens, 100_000, 300)
    gvals = [0.75, -0.5, 0.625, 0.875]  # exact binary numbers (not on the circle: any values will do)
    exact, size = _exact_at(big, gvals)
    assert abs(big.evaluate_generators(gvals) - exact) <= 1e-13 * size
    arr = big.evaluate_generators([np.array([0.75, 0.5]), -0.5, 0.625, 0.875])
    assert arr.shape == (2,) and abs(arr[0] - exact) <= 1e-13 * size


@pytest.mark.slow
def test_lambdify_of_a_100000_term_condition(four_bar):
    big = _synthetic(four_bar.condition_poly.gens, 100_000, 300, seed=2)
    an = gasing.analyze(gasing.models.four_bar(), numeric=True)
    an.report.__dict__["condition_poly"] = big  # the report's exact condition, replaced
    f = an.lambdify()
    theta1 = np.linspace(-1.0, 1.0, 3)
    values = f(theta1, 0.3)
    assert values.shape == (3,)
    for t, v in zip(theta1, values):
        exact, size = _exact_at(big, [np.cos(t), np.sin(t), np.cos(0.3), np.sin(0.3)])
        assert abs(v - exact) <= 1e-12 * size


@pytest.mark.slow
def test_generated_module_of_a_condition_deeper_than_the_recursion_limit(four_bar):
    # sin θ2 up to the power 1500: the Horner form nests deeper than Python's default limit
    big = _synthetic(four_bar.condition_poly.gens, 400, 1500, seed=3)
    an = gasing.analyze(gasing.models.four_bar(), numeric=True)
    an.report.__dict__["condition_poly"] = big
    an.report.__dict__["conditions_polys"] = [big]
    # Python's default limit (1000), whatever an earlier import (jedi sets 3000) left behind
    before = sys.getrecursionlimit()
    sys.setrecursionlimit(1000)
    try:
        assert max(m[3] for m, _ in big.terms()) > sys.getrecursionlimit()
        source = python_source(an)
        assert sys.getrecursionlimit() == 1000  # restored
    finally:
        sys.setrecursionlimit(before)
    namespace: dict = {}
    exec(compile(source, "generated", "exec"), namespace)  # noqa: S102 - our own generated module
    t1, t2 = 0.4, -0.7
    exact, size = _exact_at(big, [np.cos(t1), np.sin(t1), np.cos(t2), np.sin(t2)])
    assert abs(float(namespace["condition"](t1, t2)) - exact) <= 1e-12 * size
    assert abs(float(an.lambdify()(t1, t2)) - exact) <= 1e-12 * size


@pytest.mark.slow
def test_generated_c_and_octave_of_a_20000_term_condition(four_bar, tmp_path):
    """The C header (compiled by gcc) and the Octave function of a 20,000-term condition with
    powers up to sin³⁰⁰ (Horner nests 300 deep), against FLINT's exact value (#18: generated
    code for conditions of 10⁵ terms and more; generating 20,000 takes ~15 s of CPU a format)."""
    import shutil
    import subprocess

    from gasing.export.codegen import c_source
    from gasing.export.octave import octave_source

    big = _synthetic(four_bar.condition_poly.gens, 20_000, 300, seed=4)
    an = gasing.analyze(gasing.models.four_bar(), numeric=True)
    an.report.__dict__["condition_poly"] = big
    an.report.__dict__["conditions_polys"] = [big]
    t1, t2 = 0.4, -0.7
    exact, size = _exact_at(big, [np.cos(t1), np.sin(t1), np.cos(t2), np.sin(t2)])
    values = []
    if shutil.which("gcc"):
        (tmp_path / "four_bar.h").write_text(c_source(an))
        (tmp_path / "main.c").write_text('#include <stdio.h>\n#include "four_bar.h"\n'
                                         f'int main(void) {{ printf("%.17g\\n", four_bar_condition({t1}, {t2})); return 0; }}\n')
        subprocess.run(["gcc", "-O0", "-std=c99", "-o", str(tmp_path / "main"), str(tmp_path / "main.c"), "-lm"],
                       check=True, timeout=600)
        values.append(float(subprocess.run([str(tmp_path / "main")], check=True, capture_output=True, text=True).stdout))
    octave = shutil.which("octave-cli") or shutil.which("octave")
    if octave:
        (tmp_path / "four_bar.m").write_text(octave_source(an))
        run = subprocess.run([octave, "--no-gui", "--no-init-file", "--eval", f"printf('%.17g\\n', four_bar({t1}, {t2}))"],
                             cwd=tmp_path, check=True, capture_output=True, text=True, timeout=600)
        values.append(float(run.stdout.strip().splitlines()[-1]))
    if not values:
        pytest.skip("neither gcc nor octave is installed")
    for v in values:
        assert abs(v - exact) <= 1e-12 * size, (v, exact)
