"""A JSON Schema of the spec format, generated from the reader's own key tables.

The keys come from :mod:`gasing.mechanism.spec` (``TOP_KEYS``, ``CHAIN_KEYS``,
``JOINT_KEYS``, ``LEG_KEYS`` and the closure tables); this module says only what each
key holds (:data:`VALUES`) and which keys a table cannot do without (:data:`REQUIRED`).
A key the reader accepts that has no entry in :data:`VALUES` is an error here, so the
schema cannot silently fall behind the reader. ``gasing/spec.schema.json`` is the
generated file shipped in the package (editors read it: taplo, Even Better TOML); a test
regenerates it and compares the bytes.

Usage::

    python -m gasing.mechanism.schema            # print the schema
    python -m gasing.mechanism.schema --write    # rewrite gasing/spec.schema.json

>>> s = schema()
>>> s["properties"]["subspace"]["enum"][:2]
['spatial', 'planar']
>>> sorted(s["definitions"]["closure"]["anyOf"][0]["required"])
['expression', 'label']
"""

from __future__ import annotations

import argparse
import json
import sys
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from ..algebra.space import SUBSPACES
from . import expr, spec
from .joints import JOINT_KINDS

__all__ = ["VALUES", "REQUIRED", "SCHEMA_PATH", "schema", "schema_text", "key_tables", "required_keys"]

#: Where the generated schema is shipped.
SCHEMA_PATH = Path(__file__).resolve().parent.parent / "spec.schema.json"

#: Schema id (a name, not a location: the file is in the package).
SCHEMA_ID = "https://gasing.invalid/spec.schema.json"

_VALUE = {"$ref": "#/definitions/value"}
_VECTOR = {"$ref": "#/definitions/vector"}
_AXIS = {"$ref": "#/definitions/axis"}


def _text(description: str) -> dict[str, Any]:
    """The schema of a string key with its documentation."""
    return {"type": "string", "description": description}


#: What each key holds: ``{table: {key: schema fragment}}``; a fragment's description is
#: the key's documentation in the reference (docs/ and editors' hover text).
VALUES: dict[str, dict[str, dict[str, Any]]] = {
    "top": {
        "name": _text("The mechanism's name (default: the file's stem)."),
        "description": _text("One line describing the mechanism."),
        "subspace": {
            "enum": list(SUBSPACES),
            "default": "spatial",
            "description": "The twist space of the platform: spatial (6) or planar (3).",
        },
        "center": {**_VECTOR, "description": "The fixed point of a spherical mechanism (subspace = \"spherical\")."},
        "redundant_actuation": {
            "type": "boolean",
            "default": False,
            "description": "The mechanism is redundantly actuated: more active joints than degrees of freedom.",
        },
        "chain_leg": {
            "type": "string",
            "default": "1",
            "description": "The name of the generating leg, the one the pose chain describes.",
        },
        "parameters": {
            "type": "object",
            "description": "Design parameters: name = default value (a number or a constant expression).",
            "propertyNames": {"pattern": "^[A-Za-z][A-Za-z0-9_]*$"},
            "additionalProperties": _VALUE,
        },
        "chain": {
            "type": "array",
            "minItems": 1,
            "description": "The platform pose chain, base to platform: the generating leg's joints "
            "(R, P) and fixed motions (translate, rotate).",
            "items": {"$ref": "#/definitions/chain_element"},
        },
        "chain_dummies": {
            "type": "array",
            "description": "Dummy (locked) joints completing the generating leg.",
            "items": {"$ref": "#/definitions/dummy_joint"},
        },
        "legs": {
            "type": "array",
            "description": "The other legs, each anchored at the base and the platform.",
            "items": {"$ref": "#/definitions/leg"},
        },
        "closures": {
            "type": "array",
            "description": "Loop-closure equations: a distance, a plane or an expression equal to zero.",
            "items": {"$ref": "#/definitions/closure"},
        },
        "extra_variables": {
            "type": "object",
            "description": "Configuration variables not in the pose chain: name = \"angle\" | \"length\".",
            "propertyNames": {"pattern": "^[A-Za-z][A-Za-z0-9_]*$"},
            "additionalProperties": {"enum": ["angle", "length"]},
        },
    },
    "chain": {
        "kind": {"description": "R (revolute), P (prismatic), translate or rotate."},
        "name": _text("The joint's name, as the paper writes it (e.g. 1S1)."),
        "variable": {"type": "string", "pattern": "^[A-Za-z][A-Za-z0-9_]*$",
                     "description": "The joint variable: an angle (R) or a length (P); for translate and "
                     "rotate, a coordinate of a free platform pose."},
        "axis": {**_VECTOR, "description": "The joint axis (R, P) or rotation axis (rotate), in the frame reached so far."},
        "point": {**_VECTOR, "description": "A point on the revolute axis (default: the origin of the current frame)."},
        "role": {"enum": ["active", "passive"], "default": "passive", "description": "Driven (active) or passive."},
        "vector": {**_VECTOR, "description": "The fixed translation."},
        "angle": {**_VALUE, "description": "The fixed rotation angle (radians)."},
    },
    "joint": {
        "kind": {"description": ", ".join(f"{k.letter} ({k.name})" for k in JOINT_KINDS.values()) + "."},
        "name": _text("The joint's name (e.g. 2S1)."),
        "role": {"enum": ["active", "passive", "dummy"], "default": "passive",
                 "description": "Driven (active), passive, or dummy (locked, completes the leg); the roles "
                 "a kind allows: " + "; ".join(f"{k.letter} {', '.join(k.roles)}" for k in JOINT_KINDS.values())
                 + " (an active C drives its translation)."},
        "frame": {"enum": ["base", "platform"], "default": "base",
                  "description": "Whether point and axis are fixed in the base or move with the platform."},
        "point": {**_VECTOR, "description": "The joint's centre (U, S) or a point on its axis (R, C)."},
        "axis": {**_AXIS, "description": "The joint axis (R, P, C): 3 values, \"LEG\" (along the leg) or {cross = [a, b]}."},
        "axes": {"type": "array", "minItems": 2, "maxItems": 2, "items": _AXIS,
                 "description": "The two axes of a universal joint, base side first."},
    },
    "leg": {
        "name": {"type": ["string", "integer"], "description": "The leg's name (the paper's leg number)."},
        "joints": {"type": "array", "minItems": 1, "items": {"$ref": "#/definitions/joint"},
                   "description": "The leg's joints, base to platform."},
        "base_anchor": {**_VECTOR, "description": "Where the leg meets the base (default: its first joint's point)."},
        "platform_anchor": {**_VECTOR,
                            "description": "Where the leg meets the platform, in the platform frame "
                            "(default: its last joint's point)."},
    },
    "closure": {
        "label": _text("What the closure says, in words (e.g. |C - D| = c)."),
        "expression": {**_VALUE, "description": "An expression in the variables and parameters equal to zero."},
        "base_point": {**_VECTOR, "description": "A point fixed in the base."},
        "platform_point": {**_VECTOR, "description": "A point fixed in the platform (platform frame)."},
        "length": {**_VALUE, "description": "The distance between base_point and the moved platform_point."},
        "normal": {**_VECTOR, "description": "The normal (base frame) of the plane through base_point that "
                   "contains the moved platform_point."},
    },
}

#: Keys a table cannot do without (the reader reports "missing key" otherwise).
REQUIRED: dict[str, Any] = {
    "chain": {"R": ("kind", "variable"), "P": ("kind", "variable"), "translate": ("kind", "vector"),
              "rotate": ("kind", "axis", "angle")},
    "joint": spec.JOINT_REQUIRED,  # from the joint kinds' table
    "leg": ("name", "joints"),
    "closure": {"expression": spec.EXPRESSION_KEYS, "distance": spec.DISTANCE_KEYS, "plane": spec.PLANE_KEYS},
}


def _chain_forms() -> dict[tuple[str, str | None], tuple[str, ...]]:
    """``{(kind, form): keys}`` of the pose chain's elements: one form per kind, or, where
    the reader has them (``CONSTANT_CHAIN_KEYS`` / ``FREE_CHAIN_KEYS``), a constant and a
    free form of translate and rotate, every key of a form required."""
    constant = spec.CONSTANT_CHAIN_KEYS
    free = spec.FREE_CHAIN_KEYS
    out: dict[tuple[str, str | None], tuple[str, ...]] = {}
    for kind, keys in spec.CHAIN_KEYS.items():
        if kind in constant and kind in free:
            out[(kind, "constant")] = constant[kind]
            out[(kind, "free")] = free[kind]
        else:
            out[(kind, None)] = keys
    return out


def required_keys(table: str, variant: str | None = None) -> tuple[str, ...]:
    """The keys the reader requires in a table of :func:`key_tables`."""
    if table == "top":
        return ("chain",)
    if table == "leg":
        return REQUIRED["leg"]
    if table == "chain":
        kind, _, form = (variant or "").partition(" ")
        forms = _chain_forms()
        if (kind, "constant") in forms:
            return forms[(kind, form or "constant")]
        return REQUIRED["chain"][kind]
    return REQUIRED[table][variant]


def key_tables() -> dict[tuple[str, str | None], tuple[str, ...]]:
    """The reader's key tables: ``{(table, variant): keys}`` with variant None where a
    table has one form (a chain element's variant is its kind, and ``"<kind> free"`` for
    the free form of translate and rotate)."""
    tables: dict[tuple[str, str | None], tuple[str, ...]] = {("top", None): spec.TOP_KEYS, ("leg", None): spec.LEG_KEYS}
    tables |= {("chain", kind if form != "free" else f"{kind} free"): keys
               for (kind, form), keys in _chain_forms().items()}
    tables |= {("joint", k): keys for k, keys in spec.JOINT_KEYS.items()}
    tables |= {
        ("closure", "expression"): spec.EXPRESSION_KEYS,
        ("closure", "distance"): spec.DISTANCE_KEYS,
        ("closure", "plane"): spec.PLANE_KEYS,
    }
    return tables


def _properties(table: str, keys: Iterable[str], where: str) -> dict[str, dict[str, Any]]:
    """The schema fragments of a table's keys (every key must have one in :data:`VALUES`)."""
    out = {}
    for key in keys:
        if key not in VALUES[table]:
            raise KeyError(
                f"spec key {where}.{key} has no schema entry: say what it holds in "
                "gasing.mechanism.schema.VALUES and regenerate (python -m gasing.mechanism.schema --write)"
            )
        out[key] = dict(VALUES[table][key])
    return out


def _variant(
    table: str,
    kind: str,
    keys: Iterable[str],
    required: Iterable[str],
    extra: dict[str, dict[str, Any]] | None = None,
    title: str | None = None,
) -> dict[str, Any]:
    """The schema of one form of a table (a chain element's kind, a joint's kind, a closure's form)."""
    props = _properties(table, keys, f"{table}[{kind}]")
    if "kind" in props:
        props["kind"] = {**props["kind"], "const": kind}
    if extra:
        for key, value in extra.items():
            props[key] = {**props[key], **value}
    return {
        "title": title or f"{table} {kind}",
        "type": "object",
        "properties": props,
        "required": list(required),
        "additionalProperties": False,
    }


def schema() -> dict[str, Any]:
    """The JSON Schema (draft-07, which taplo reads) of a spec file, as a dict."""
    top = _properties("top", spec.TOP_KEYS, "top")
    chain = [
        _variant("chain", kind, keys, required_keys("chain", kind if form != "free" else f"{kind} free"),
                 title=f"chain {kind}" + (f" ({form})" if form else ""))
        for (kind, form), keys in _chain_forms().items()
    ]
    def kind_text(k: str) -> dict[str, Any]:
        return {"description": f"{k} ({JOINT_KINDS[k].name}): {JOINT_KINDS[k].text}."}

    joints = [
        _variant("joint", k, keys, REQUIRED["joint"][k],
                 {"kind": kind_text(k), "role": {"enum": list(JOINT_KINDS[k].roles)}})
        for k, keys in spec.JOINT_KEYS.items()
    ]
    dummies = [
        _variant("joint", k, keys, REQUIRED["joint"][k],
                 {"kind": kind_text(k), "role": {"enum": ["dummy"], "default": "dummy"}})
        for k, keys in spec.JOINT_KEYS.items()
        if "dummy" in JOINT_KINDS[k].roles
    ]
    closures = [
        _variant("closure", v, keys, REQUIRED["closure"][v])
        for v, keys in (("expression", spec.EXPRESSION_KEYS), ("distance", spec.DISTANCE_KEYS),
                        ("plane", spec.PLANE_KEYS))
    ]
    leg = {
        "title": "leg",
        "type": "object",
        "properties": _properties("leg", spec.LEG_KEYS, "legs[]"),
        "required": list(REQUIRED["leg"]),
        "additionalProperties": False,
    }
    return {
        "$schema": "http://json-schema.org/draft-07/schema#",
        "$id": SCHEMA_ID,
        "title": "gasing mechanism spec",
        "description": "A parallel manipulator for gasing (TOML). Generated from gasing.mechanism.spec; "
        "do not edit: python -m gasing.mechanism.schema --write.",
        "type": "object",
        "properties": top,
        "required": ["chain"],
        "additionalProperties": False,
        "definitions": {
            "value": {
                "description": "A number or an expression in gasing's safe expression language: "
                "+ - * / **, " + ", ".join(expr.FUNCTIONS) + ", " + ", ".join(expr.CONSTANTS)
                + ", the parameters and the variables.",
                "anyOf": [{"type": "number"}, {"type": "string", "minLength": 1}],
            },
            "vector": {"type": "array", "minItems": 3, "maxItems": 3, "items": _VALUE},
            "axis": {
                "anyOf": [
                    {"$ref": "#/definitions/vector"},
                    {"const": "LEG", "description": "Along the leg (base anchor to platform anchor)."},
                    {
                        "type": "object",
                        "properties": {"cross": {"type": "array", "minItems": 2, "maxItems": 2,
                                                 "items": {"$ref": "#/definitions/axis"}}},
                        "required": ["cross"],
                        "additionalProperties": False,
                        "description": "The cross product of two axes.",
                    },
                ]
            },
            "chain_element": {"anyOf": chain},
            "joint": {"anyOf": joints},
            "dummy_joint": {"anyOf": dummies},
            "leg": leg,
            "closure": {"anyOf": closures},
        },
    }


def schema_text() -> str:
    """The schema as the shipped file's text (sorted keys nowhere: the reader's order)."""
    return json.dumps(schema(), indent=2, ensure_ascii=False) + "\n"


def main(argv: list[str] | None = None) -> int:
    """Print the schema, or with ``--write`` rewrite the shipped file."""
    parser = argparse.ArgumentParser(prog="python -m gasing.mechanism.schema", description=__doc__.split("\n\n")[0])
    parser.add_argument("--write", action="store_true", help=f"rewrite {SCHEMA_PATH.name} in the package")
    args = parser.parse_args(argv)
    if args.write:
        SCHEMA_PATH.write_text(schema_text(), encoding="utf-8", newline="\n")
        print(SCHEMA_PATH)
    else:
        sys.stdout.write(schema_text())
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
