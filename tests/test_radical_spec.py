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
