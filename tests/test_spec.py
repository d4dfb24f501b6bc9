"""Spec files: the reference specs give the bundled mechanisms; bad files give clear errors."""

from pathlib import Path

import pytest
import sympy as sp

import gasing
from gasing import models
from gasing.errors import DegenerateLegError, SpecError
from gasing.mechanism import LEG, Cross, Distance, Plane, Prismatic, Revolute, Rotate, Translate
from gasing.mechanism.spec import parse_spec, read_spec

DERIVATIONS = Path(__file__).resolve().parent.parent / "derivations"
FOUR_BAR = (DERIVATIONS / "four_bar.toml").read_text()


def _same(a, b):
    return sp.simplify(sp.sympify(a) - sp.sympify(b)) == 0


@pytest.mark.parametrize("name", ["four_bar", "rrprr_3sps"])
def test_reference_specs_are_the_bundled_mechanisms(name):
    spec = read_spec(DERIVATIONS / f"{name}.toml")
    bundled = getattr(models, name)()
    assert spec.mechanism == bundled
    a, b = gasing.analyze(spec.mechanism), gasing.analyze(bundled)
    assert _same(a.condition, b.condition)
    assert len(a.constraint) == len(b.constraint)
    assert all(_same(x, y) for x, y in zip(a.constraint, b.constraint))
    assert [label for label, _ in a.closures] == [label for label, _ in b.closures]
    assert all(_same(x, y) for (_, x), (_, y) in zip(a.closures, b.closures))
    assert [(f.kind, f.multiplicity) for f in a.factors] == [(f.kind, f.multiplicity) for f in b.factors]
    assert all(_same(f.expr, g.expr) for f, g in zip(a.factors, b.factors))


def test_legs_are_located_in_the_file():
    spec = read_spec(DERIVATIONS / "rrprr_3sps.toml")
    assert spec.legs == {"1": "chain", "2": "legs[1]", "3": "legs[2]", "4": "legs[3]"}


EVERY_KEY = """
name = "every_key"
description = "uses every key of the format"
subspace = "spatial"
chain_leg = "A"

[parameters]
h = "sqrt(2)"
w = 0.5

[extra_variables]
phi = "angle"
s = "length"

[[chain]]
kind = "rotate"
axis = [0, 0, 1]
angle = "pi/6"

[[chain]]
kind = "translate"
vector = [0, 0, "h"]

[[chain]]
kind = "R"
name = "A1"
variable = "theta"
axis = [1, 0, 0]
point = [0, "w", 0]
role = "active"

[[chain]]
kind = "P"
name = "A2"
variable = "d"
axis = [0, 0, 1]

[[chain_dummies]]
kind = "R"
name = "Ad"
frame = "platform"
point = [0, 0, 0]
axis = [0, 1, 0]

[[legs]]
name = "B"
base_anchor = ["w", 0, 0]
platform_anchor = [0, "w", 0]
joints = [
  { kind = "U", name = "BU", point = ["w", 0, 0], axes = [[1, 0, 0], { cross = ["LEG", [1, 0, 0]] }] },
  { kind = "P", name = "BP", role = "active", axis = "LEG" },
  { kind = "S", name = "BS", frame = "platform", point = [0, "w", 0] },
]

[[closures]]
label = "a distance"
base_point = ["w", 0, 0]
platform_point = [0, "w", 0]
length = "s"

[[closures]]
label = "an expression"
expression = "cos(phi) - sin(theta)*d"
"""


def test_every_key_reaches_the_model():
    m = parse_spec(EVERY_KEY, "every_key.toml").mechanism
    h, w, theta, d, phi, s = (gasing.symbol(n) for n in ("h", "w", "theta", "d", "phi", "s"))
    assert m.name == "every_key" and m.chain_leg == "A" and m.subspace == "spatial"
    assert m.parameters == {h: sp.sqrt(2), w: sp.Rational(1, 2)}
    assert [(v.name, v.kind) for v in m.variables] == [("theta", "angle"), ("d", "length"), ("phi", "angle"), ("s", "length")]
    rot, tr, rev, pri = m.chain
    assert isinstance(rot, Rotate) and rot.angle == sp.pi / 6
    assert isinstance(tr, Translate) and tr.vector == (0, 0, h)
    assert isinstance(rev, Revolute) and rev.role == "active" and rev.point == (0, w, 0) and rev.variable == theta
    assert isinstance(pri, Prismatic) and pri.role == "passive" and pri.variable == d
    (dummy,) = m.chain_dummies
    assert dummy.role == "dummy" and dummy.frame == "platform"
    (leg,) = m.legs
    u, p, sph = leg.joints
    assert u.axes[0] == (1, 0, 0) and isinstance(u.axes[1], Cross) and u.axes[1].first is LEG
    assert p.axis is LEG and p.role == "active"
    assert sph.kind == "S" and sph.frame == "platform"
    assert leg.base_anchor == (w, 0, 0)
    dist, (label, e) = m.closures
    assert isinstance(dist, Distance) and dist.length == s
    assert label == "an expression" and _same(e, sp.cos(phi) - sp.sin(theta) * d)


def _error(text, name="bad.toml"):
    with pytest.raises(SpecError) as info:
        parse_spec(text, name)
    message = str(info.value)
    assert "\n" not in message
    return message


@pytest.mark.parametrize(
    "old, new, where",
    [
        ('axis = [1, 0, 0]\n\n[[legs]]', 'axis = [1, 0]\n\n[[legs]]', "chain_dummies[1].axis: expected 3 numbers or expressions, got 2"),
        ('point = ["d", 0, 0]\naxis = [0, 0, 1]', 'point = ["d", 0, 0]\naxis = [0, 0]', "legs[1].joints[1].axis: expected 3"),
        ('point = ["b", 0, 0]', 'point = ["bb", 0, 0]', "legs[1].joints[2].point[1]: unknown name 'bb' at column 1"),
        ('frame = "platform"', 'frame = "coupler"', "legs[1].joints[2].frame: expected one of base, platform"),
        ('role = "dummy"', 'rol = "dummy"', "legs[1].joints[3].rol: unknown key"),
        ('subspace = "planar"', 'subspace = "flat"', "subspace: expected one of spatial, planar"),
        ('subspace = "planar"', 'subspace = "planar"\nplanar = true', "planar: unknown key"),
        ("a = 2\n", "a = true\n", "parameters.a: expected a number or an expression, got true"),
        ("a = 2\n", 'a = "theta1"\n', "parameters.a: unknown name 'theta1'"),
        ("d = 3 ", "theta1 = 3 ", "chain[1].variable: 'theta1' is a parameter"),
        ('variable = "theta2"', 'variable = "theta1"', "chain[3].variable: 'theta1' is already the variable of chain[1].variable"),
        ('variable = "theta2"', 'variable = "sin"', "chain[3].variable: 'sin' is reserved"),
        ('variable = "theta2"', 'variable = "cos_x"', "chain[3].variable: 'cos_x': names beginning with cos_"),
        ('kind = "translate"', 'kind = "slide"', "chain[2].kind: expected one of R, P, translate, rotate"),
        ('vector = ["a", 0, 0]', 'vector = "a"', "chain[2].vector: expected 3 numbers or expressions, got the string 'a'"),
        ('length = "c"', 'length = "c"\nnormal = [0, 0, 1]', "closures[1].length: unknown key"),
        ('length = "c"', 'lenght = "c"', "closures[1].lenght: unknown key"),
        ('length = "c"', "", "closures[1]: missing key 'length'"),
        ('kind = "R"\nname = "2S1"', 'kind = "U"\nname = "2S1"', "legs[1].joints[1].axis: unknown key"),
        ('name = "1Sd"', 'name = "1Sd"\nrole = "active"', "chain_dummies[1].role: expected one of dummy"),
        ('axis = [0, 0, 1]\nrole = "active"', 'axis = ["1/0", 0, 1]\nrole = "active"', "chain[1].axis[1]: division by zero"),
        ("[[legs]]", "[[legs]", "bad.toml: "),
    ],
)
def test_errors_name_the_file_and_the_key_path(old, new, where):
    assert old in FOUR_BAR
    message = _error(FOUR_BAR.replace(old, new, 1))
    assert message.startswith("bad.toml: ")
    assert where in message


def test_plane_closures_and_automatic_dummies():
    spec = read_spec(DERIVATIONS / "more" / "three_rps.toml")
    assert spec.mechanism == models.three_rps()
    r_b, r_p = gasing.symbol("r_b"), gasing.symbol("r_p")
    first, second = spec.mechanism.closures
    assert isinstance(first, Plane) and isinstance(second, Plane)
    # α = 210°: B = r_b (cos α, sin α, 0), T = r_p (cos α, sin α, 0), u = (-sin α, cos α, 0)
    assert first.base_point == (-sp.sqrt(3) * r_b / 2, -r_b / 2, 0)
    assert first.platform_point == (-sp.sqrt(3) * r_p / 2, -r_p / 2, 0)
    assert first.normal == (sp.Rational(1, 2), -sp.sqrt(3) / 2, 0)
    assert spec.mechanism.chain_dummies == ()


def test_model_errors_are_located():
    text = FOUR_BAR.replace('kind = "R"\nname = "2S1"', 'kind = "S"\nname = "2S1"\nrole = "active"', 1)
    text = text.replace('point = ["d", 0, 0]\naxis = [0, 0, 1]', 'point = ["d", 0, 0]', 1)
    message = _error(text)
    assert "legs[1].joints[1]" in message and "can only be passive" in message


def test_repeated_leg_name():
    text = FOUR_BAR.replace('name = "2"', 'name = "1"', 1)
    assert "legs[1].name: leg name '1' is already used by chain" in _error(text)


def test_degenerate_geometry_names_the_file_and_the_leg():
    # the rocker's two pivots on one line: its screws are dependent in every configuration
    text = FOUR_BAR.replace('frame = "platform"           # C = (b, 0, 0) in the coupler\'s frame\npoint = ["b", 0, 0]', 'point = ["d", 0, 0]')
    assert text != FOUR_BAR
    spec = parse_spec(text, "rocker.toml")
    with pytest.raises(DegenerateLegError) as info:
        gasing.analyze(spec.mechanism)
    message = spec.explain(info.value)
    assert message.startswith("rocker.toml: legs[1]: ")
    assert "2S1" in message and "2S2" in message


def test_a_spec_executes_nothing(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    text = FOUR_BAR.replace('vector = ["a", 0, 0]', "vector = [\"__import__('os').system('touch pwned')\", 0, 0]")
    assert "chain[2].vector[1]" in _error(text)
    assert not (tmp_path / "pwned").exists()


def test_read_spec_uses_the_file_name(tmp_path):
    path = tmp_path / "my_linkage.toml"
    path.write_text(FOUR_BAR.replace('name = "four_bar"\n', ""))
    spec = read_spec(path)
    assert spec.mechanism.name == "my_linkage"
    assert spec.source == str(path)
    with pytest.raises(OSError):
        read_spec(tmp_path / "missing.toml")
