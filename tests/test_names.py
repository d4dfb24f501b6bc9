"""The ring's generator names are the ones gasing.algebra.names makes, and the spec reader
reserves every prefix the ring uses (a parameter called cosk_0 would clash with a constant
angle's cosine)."""

import pytest
import sympy as sp

from gasing.algebra import names
from gasing.algebra.ring import TrigRing
from gasing.errors import SpecError
from gasing.mechanism.spec import parse_spec


def test_the_rings_generators_are_named_by_the_names_module():
    th, d, a = sp.Symbol("th", real=True), sp.Symbol("d", real=True), sp.Symbol("a", real=True)
    ring = TrigRing([th], [d], [a], (2, 3), (sp.Rational(3, 5),))
    expected = [*names.angle_names("th"), "d", "a", names.radical_name(2), names.radical_name(3),
                *names.constant_names(0)]
    assert [s.name for s in ring.gen_symbols] == expected
    for name in expected:
        assert name in ("d", "a") or name.startswith(names.GENERATOR_PREFIXES)


@pytest.mark.parametrize("name", ["cos_x", "sin_x", "sqrt_2", "cosk_0", "sink_1"])
def test_the_spec_reader_reserves_every_prefix(name):
    with pytest.raises(SpecError, match=rf"parameters\.{name}: .* are reserved"):
        parse_spec(f'[parameters]\n{name} = 1\n[[chain]]\nkind = "P"\nvariable = "x"\nrole = "active"\n', "t.toml")


def test_no_module_spells_a_generator_name_itself():
    # one home: a generator's name is made by gasing.algebra.names, never by an f-string elsewhere
    import pathlib
    import re

    root = pathlib.Path(names.__file__).resolve().parent.parent
    pattern = re.compile(r"""f["'](?:cos|sin|sqrt|cosk|sink|c|s)_\{""")
    offenders = [f"{path.relative_to(root)}:{k}" for path in sorted(root.rglob("*.py")) if path.name != "names.py"
                 for k, line in enumerate(path.read_text().splitlines(), 1) if pattern.search(line)]
    assert offenders == []
