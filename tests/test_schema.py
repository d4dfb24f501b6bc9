"""The JSON Schema of spec files: shipped as generated, valid for every spec, and in
agreement with the reader key by key (checked by experiment on both, not by comparing
the tables the schema was made from)."""

import copy
import json
import re
import tomllib
from pathlib import Path

import pytest

from gasing.errors import GasingError, SpecError
from gasing.mechanism import schema as schema_module
from gasing.mechanism.model import symbol
from gasing.mechanism.spec import Reader, parse_spec

jsonschema = pytest.importorskip("jsonschema")

ROOT = Path(__file__).resolve().parent.parent
SPECS = sorted(
    [*ROOT.glob("derivations/**/*.toml"), *(ROOT / "gasing" / "specs").glob("*.toml")], key=str
)
VALIDATOR = jsonschema.Draft7Validator(schema_module.schema())


def _schema_ok(instance, definition=None):
    if definition is None:
        return VALIDATOR.is_valid(instance)
    sub = {**schema_module.schema(), "$ref": f"#/definitions/{definition}"}
    return jsonschema.Draft7Validator(sub).is_valid(instance)


def test_shipped_schema_is_the_generated_one():
    shipped = schema_module.SCHEMA_PATH.read_text(encoding="utf-8")
    assert shipped == schema_module.schema_text(), "regenerate: python -m gasing.mechanism.schema --write"
    jsonschema.Draft7Validator.check_schema(json.loads(shipped))


def test_schema_is_package_data():
    from importlib.resources import files

    assert files("gasing").joinpath("spec.schema.json").read_text(encoding="utf-8") == schema_module.schema_text()


@pytest.mark.parametrize("path", SPECS, ids=lambda p: str(p.relative_to(ROOT)))
def test_every_spec_validates(path):
    doc = tomllib.loads(path.read_text(encoding="utf-8"))
    errors = sorted(VALIDATOR.iter_errors(doc), key=lambda e: list(e.path))
    assert not errors, f"{path.name}: {errors[0].message} at {list(errors[0].path)}"


def test_specs_were_found():
    assert {p.name for p in SPECS} >= {"four_bar.toml", "rrprr_3sps.toml", "three_rps.toml"}


# -- agreement, by experiment ----------------------------------------------------------

# A full example of every form the reader knows, every key present.
EXAMPLES = {
    ("chain_element", "chain", "R"): {"kind": "R", "name": "1S1", "variable": "q", "axis": [0, 0, 1],
                                      "point": [0, 0, 0], "role": "active"},
    ("chain_element", "chain", "P"): {"kind": "P", "name": "1S3", "variable": "q", "axis": [0, 0, 1],
                                      "role": "passive"},
    ("chain_element", "chain", "translate"): {"kind": "translate", "vector": ["a", 0, 0]},
    ("chain_element", "chain", "rotate"): {"kind": "rotate", "axis": [1, 0, 0], "angle": "pi/3"},
    # the free forms, where the reader has them (a coordinate of a free platform pose)
    ("chain_element", "chain", "translate free"): {"kind": "translate", "axis": [1, 0, 0], "variable": "q"},
    ("chain_element", "chain", "rotate free"): {"kind": "rotate", "axis": [0, 0, 1], "variable": "q"},
    ("joint", "joint", "R"): {"kind": "R", "name": "2S1", "role": "passive", "frame": "base",
                              "point": [1, 0, 0], "axis": [0, 0, 1]},
    ("joint", "joint", "P"): {"kind": "P", "name": "2P", "role": "active", "frame": "base", "axis": "LEG"},
    ("joint", "joint", "U"): {"kind": "U", "name": "2U", "role": "passive", "frame": "base",
                              "point": [1, 0, 0], "axes": [[1, 0, 0], {"cross": [[1, 0, 0], [0, 0, 1]]}]},
    ("joint", "joint", "S"): {"kind": "S", "name": "2S", "role": "passive", "frame": "platform",
                              "point": [0, "a", 0]},
    ("joint", "joint", "C"): {"kind": "C", "name": "2C", "role": "active", "frame": "base",
                              "point": [1, 0, 0], "axis": [1, 0, 0]},
    ("leg", "leg", None): {"name": "2", "base_anchor": [0, 0, 0], "platform_anchor": [1, 0, 0], "joints": [
        {"kind": "R", "name": "2R", "point": [0, 0, 0], "axis": [0, 0, 1]},
        {"kind": "P", "name": "2P", "role": "active", "axis": "LEG"},
        {"kind": "S", "name": "2S", "frame": "platform", "point": [1, 0, 0]},
    ]},
    ("closure", "closure", "expression"): {"label": "x = a", "expression": "q - a"},
    ("closure", "closure", "distance"): {"label": "|C - D| = a", "base_point": [0, 0, 0],
                                         "platform_point": [1, 0, 0], "length": "a"},
    ("closure", "closure", "plane"): {"label": "in a plane", "base_point": [0, 0, 0],
                                      "platform_point": [1, 0, 0], "normal": [0, 1, 0]},
}


def _read(method, raw):
    reader = Reader("t.toml")
    reader.names = {"a": symbol("a"), "q": symbol("q")}
    call = {"chain_element": reader.chain_element, "joint": reader.joint, "leg": reader.leg,
            "closure": reader.closure}[method]
    try:
        call(raw, "x[1]")
    except SpecError as e:
        return str(e)
    except GasingError:  # a model error: the keys were fine
        return None
    return None


FORMS = schema_module.key_tables()
EXAMPLES = {key: example for key, example in EXAMPLES.items() if (key[1], key[2]) in FORMS}


def _variants():
    return [
        pytest.param(definition, table, variant, example, id=f"{table}-{variant}")
        for (definition, table, variant), example in EXAMPLES.items()
    ]


def test_every_form_of_the_reader_has_an_example():
    forms = set(FORMS) - {("top", None)}
    assert forms == {(t, v) for (_, t, v) in EXAMPLES}


@pytest.mark.parametrize("definition, table, variant, example", _variants())
def test_schema_and_reader_agree_key_by_key(definition, table, variant, example):
    assert set(example) == set(schema_module.key_tables()[(table, variant)]), "the example uses every key"
    assert _read(definition, example) is None
    assert _schema_ok(example, definition)
    for key in example:  # without each key: required in one iff required in the other
        raw = {k: v for k, v in example.items() if k != key}
        reader_error = _read(definition, raw)
        assert (reader_error is None) == _schema_ok(raw, definition), (key, reader_error)
    for key in ("kindd", "nmae", "points"):  # a typo is rejected by both
        raw = {**example, key: 1}
        assert "unknown key" in (_read(definition, raw) or "")
        assert not _schema_ok(raw, definition)


@pytest.mark.parametrize("key, bad", [
    ("role", "driven"), ("frame", "world"), ("kind", "H"), ("point", [1, 2]), ("axis", "x"), ("name", 3),
])
def test_bad_values_are_rejected_by_both(key, bad):
    for (definition, table, _), example in EXAMPLES.items():
        if key in example and definition == "joint":
            raw = {**example, key: bad}
            assert _read(definition, raw) is not None, (table, key)
            assert not _schema_ok(raw, definition), (table, key)


def test_dummy_joints_must_be_dummies_in_both():
    joint = {"kind": "R", "name": "1Sd", "role": "active", "point": [0, 0, 0], "axis": [0, 0, 1]}
    reader = Reader("t.toml")
    with pytest.raises(SpecError, match="role"):
        reader.joint(joint, "chain_dummies[1]", dummy=True)
    assert not _schema_ok(joint, "dummy_joint")
    assert _schema_ok({**joint, "role": "dummy"}, "dummy_joint")


def test_whole_documents_agree():
    text = (ROOT / "derivations" / "four_bar.toml").read_text(encoding="utf-8")
    doc = tomllib.loads(text)
    assert VALIDATOR.is_valid(doc)
    for key in list(doc):  # every top-level key removed: the schema requires only chain
        smaller = {k: v for k, v in doc.items() if k != key}
        if not VALIDATOR.is_valid(smaller):
            assert key == "chain"
            with pytest.raises(SpecError, match="chain"):
                parse_spec('name = "x"\n[parameters]\na = 1\n', "x.toml")
    typo = copy.deepcopy(doc)
    typo["paramters"] = {}
    assert not VALIDATOR.is_valid(typo)
    with pytest.raises(SpecError, match="paramters: unknown key"):
        parse_spec(text + "\nparamters = 1\n", "x.toml")
    for key, bad in (("subspace", "cylindrical"), ("chain_leg", 1), ("extra_variables", {"x": "angel"})):
        assert not VALIDATOR.is_valid({**doc, key: bad})
        with pytest.raises(SpecError, match=key):
            changed = re.sub(rf"^{key} = .*\n", "", text, flags=re.M)
            parse_spec(changed.replace('name = "four_bar"', f'name = "four_bar"\n{key} = {_toml(bad)}', 1), "x.toml")


def _toml(value):
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{k} = {_toml(v)}" for k, v in value.items()) + " }"
    return json.dumps(value)


def test_a_key_without_a_schema_entry_is_an_error(monkeypatch):
    from gasing.mechanism import spec

    monkeypatch.setattr(spec, "LEG_KEYS", spec.LEG_KEYS + ("colour",))
    with pytest.raises(KeyError, match=r"legs\[\]\.colour has no schema entry"):
        schema_module.schema()
