"""A spec whose numbers hold radicals that depend on each other (#18): sympy folds √2·√3 into
√6, and the ring's basis of prime radicals takes the product back apart."""

import math
from pathlib import Path

import sympy as sp

import gasing
from gasing.mechanism.spec import read_spec

FIVE_BAR = Path(gasing.__file__).parent / "specs" / "planar_five_bar.toml"


def _spec(tmp_path, a):
    text = FIVE_BAR.read_text().replace("a = 1  ", f'a = "{a}"  ', 1)
    assert f'a = "{a}"' in text
    path = tmp_path / "five_bar.toml"
    path.write_text(text)
    return read_spec(path).mechanism


def test_a_product_of_dependent_radicals_is_accepted_in_a_spec(tmp_path):
    product = gasing.analyze(_spec(tmp_path, "sqrt(2)*(1 + sqrt(3))/2"), numeric=True)
    written_out = gasing.analyze(_spec(tmp_path, "sqrt(2)/2 + sqrt(6)/2"), numeric=True)
    assert sp.expand(product.condition - written_out.condition) == 0
    assert product.condition.has(sp.sqrt(6)) and product.condition.has(sp.sqrt(2))
    # the same value as the symbolic condition with a substituted afterwards
    symbolic = gasing.analyze(gasing.models.bundled("planar_five_bar"))
    values = {p.name: float(v) for p, v in symbolic.parameters.items()}
    values["a"] = (math.sqrt(2) + math.sqrt(6)) / 2
    point = {"theta1": 0.3, "theta2": -1.1, "phi2": 0.7}
    subs = {s: point.get(s.name, values.get(s.name)) for s in symbolic.condition.free_symbols}
    expected = float(symbolic.condition.xreplace(subs).evalf(30))
    got = float(product.condition.xreplace({s: point[s.name] for s in product.condition.free_symbols}).evalf(30))
    # the essential factors agree up to the constant split off (l2 = 2 is a design factor there)
    ratio = got / expected
    other = {"theta1": -0.4, "theta2": 0.9, "phi2": 2.0}
    subs2 = {s: other.get(s.name, values.get(s.name)) for s in symbolic.condition.free_symbols}
    expected2 = float(symbolic.condition.xreplace(subs2).evalf(30))
    got2 = float(product.condition.xreplace({s: other[s.name] for s in product.condition.free_symbols}).evalf(30))
    assert math.isclose(got2 / expected2, ratio, rel_tol=1e-12)


def test_a_15_and_75_degree_layout_beside_sqrt3_has_a_unique_normal_form():
    """The issue's case: cos 15° = (√6 + √2)/4 and cos 75° = (√6 − √2)/4 beside √3. Identities
    among them are ring zeros, and a non-zero combination is no ring zero."""
    from gasing.algebra.ring import TrigRing, radicals_in

    th = sp.Symbol("theta1", real=True)
    c15, c75, s15, s75 = (sp.cos(sp.pi / 12), sp.cos(5 * sp.pi / 12), sp.sin(sp.pi / 12), sp.sin(5 * sp.pi / 12))
    exprs = [c15, c75, s15, s75, sp.sqrt(3)]
    ring = TrigRing([th], [], [], sorted(radicals_in(exprs)))
    assert ring.radicals == (2, 3)
    zeros = [c15 * c75 - sp.Rational(1, 4), sp.sqrt(3) * c15 - (3 * sp.sqrt(2) + sp.sqrt(6)) / 4, c15 - s75,
             c15**2 + s15**2 - 1, 2 * c15 * s15 - sp.Rational(1, 2),
             sp.sqrt(3) * (c15 * sp.cos(th) + s15 * sp.sin(th)) - (3 * sp.sqrt(2) + sp.sqrt(6)) / 4 * sp.cos(th)
             - (3 * sp.sqrt(2) - sp.sqrt(6)) / 4 * sp.sin(th)]
    for z in zeros:
        assert sp.N(z.subs(th, 0.37), 30) == 0 or abs(sp.N(z.subs(th, 0.37), 30)) < 1e-25  # the test's own check
        assert not ring.from_expr(z), z
    for nz in (c15 - c75, sp.sqrt(3) * c15 - sp.sqrt(6) / 4, c15 * sp.cos(th) - c75):
        assert ring.from_expr(nz), nz
