"""Mechanism spec files: a TOML description read into a :class:`~gasing.mechanism.Mechanism`.

A spec file says in TOML what the Python classes of :mod:`gasing.mechanism.model` say
in code, key for key: ``name``, ``description``, ``subspace`` (``spatial``, ``planar`` or
``spherical``, with its ``center``), ``chain_leg``, the
``[parameters]`` with their defaults, the pose ``[[chain]]`` (the generating leg), its
``[[chain_dummies]]``, the anchored ``[[legs]]`` with their ``[[legs.joints]]``, the
``[[closures]]`` (distance, plane or expression) and the ``[extra_variables]``. Values are numbers or strings in the
safe expression language of :mod:`gasing.mechanism.expr`; nothing in a file is ever
evaluated as Python.

Every error is a :class:`~gasing.errors.SpecError` whose message names the file and the
key path, positions counting from 1 in file order::

    four_bar.toml: legs[1].joints[1].axis: expected 3 numbers or expressions, got 2

Unknown keys are errors, so that a typo is never silently ignored.

>>> spec = parse_spec('''
... name = "slider"
... [parameters]
... h = 1
... [[chain]]
... kind = "P"
... variable = "x"
... axis = [1, 0, 0]
... role = "active"
... ''', "slider.toml")
>>> spec.mechanism.parameters
{h: 1}
>>> [v.name for v in spec.mechanism.variables]
['x']
>>> parse_spec('name = "x"\\nchian = []', "typo.toml")
Traceback (most recent call last):
...
gasing.errors.SpecError: typo.toml: chian: unknown key; expected one of center, chain, chain_dummies, chain_leg, closures, description, extra_variables, legs, name, parameters, redundant_actuation, subspace
"""

from __future__ import annotations

import keyword
import math
import re
import tomllib
from collections.abc import Callable, Collection, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

import sympy as sp

from ..algebra.names import GENERATOR_PREFIXES
from ..algebra.space import SUBSPACES
from ..errors import DegenerateLegError, GasingError, MechanismError, SpecError
from ..text import MAX_ARGUMENT, printable, shorten
from . import expr
from .joints import JOINT_KINDS
from .model import (
    LEG,
    Axis,
    ChainElement,
    Closure,
    Cross,
    Distance,
    Joint,
    Leg,
    Mechanism,
    Plane,
    Prismatic,
    Revolute,
    Rotate,
    Translate,
    Variable,
    Vector,
    symbol,
)

__all__ = ["Spec", "parse_spec", "read_spec", "NAME_PATTERN", "MAX_SPEC_BYTES"]

T = TypeVar("T")

#: Largest spec file read (bytes): a spec is a few kilobytes.
MAX_SPEC_BYTES = 1 << 20

#: What a parameter or variable may be called.
NAME_PATTERN = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")

#: The keys each table of a spec file may hold (top level, chain elements, joints, legs,
#: closures), in the reader's order; :mod:`gasing.mechanism.schema` is generated from them.
TOP_KEYS = (
    "name", "description", "subspace", "center", "redundant_actuation", "chain_leg", "parameters", "chain",
    "chain_dummies", "legs", "closures", "extra_variables",
)
CHAIN_KEYS = {
    "R": ("kind", "name", "variable", "axis", "point", "role"),
    "P": ("kind", "name", "variable", "axis", "role"),
    # constant: vector / angle; free (a coordinate of a free pose): axis and variable
    "translate": ("kind", "vector", "axis", "variable"),
    "rotate": ("kind", "axis", "angle", "variable"),
}
#: The two forms of translate / rotate: a constant motion (a rigid link) or a free one
#: (a coordinate of a free platform pose, moving the platform without being a joint).
CONSTANT_CHAIN_KEYS = {"translate": ("kind", "vector"), "rotate": ("kind", "axis", "angle")}
FREE_CHAIN_KEYS = {"translate": ("kind", "axis", "variable"), "rotate": ("kind", "axis", "variable")}
#: A joint's keys and required keys, by kind: from the joint kinds' table (:mod:`.joints`).
JOINT_KEYS = {letter: kind.keys for letter, kind in JOINT_KINDS.items()}
JOINT_REQUIRED = {letter: ("kind", "name") + kind.required for letter, kind in JOINT_KINDS.items()}
LEG_KEYS = ("name", "joints", "base_anchor", "platform_anchor")
DISTANCE_KEYS = ("label", "base_point", "platform_point", "length")
PLANE_KEYS = ("label", "base_point", "platform_point", "normal")
EXPRESSION_KEYS = ("label", "expression")


@dataclass(frozen=True)
class Spec:
    """A mechanism read from a spec file, with where each of its legs was written.

    Attributes
    ----------
    mechanism : Mechanism
    source : str
        The file as the user named it (for messages).
    legs : dict
        Leg name -> key path in the file (``"chain"`` for the generating leg).
    """

    mechanism: Mechanism
    source: str
    legs: dict[str, str] = field(default_factory=dict)

    def explain(self, error: BaseException) -> str:
        """A one-line message for an engine error about this mechanism, naming the file
        and, for a degenerate leg, where that leg is written."""
        leg = error.leg if isinstance(error, DegenerateLegError) else None
        where = self.legs.get(leg) if leg is not None else None
        return f"{self.source}: {where}: {error}" if where else f"{self.source}: {error}"


class Reader:
    """Walks the TOML document, keeping the file name for messages: :func:`parse_spec` reads a
    whole document with :meth:`document`; each table has its own method (``chain_element``,
    ``joint``, ``leg``, ``closure``), which the schema's tests call one by one."""

    def __init__(self, source: str) -> None:
        self.source = source
        self.names: dict[str, sp.Symbol] = {}  # expression names: parameter and variable symbols

    def error(self, path: str, message: str) -> SpecError:
        """The error at a key path (file name, path and message shortened and printable)."""
        source, path = printable(shorten(self.source)), printable(shorten(path))
        message = printable(shorten(message, 3 * MAX_ARGUMENT))
        return SpecError(f"{source}: {path}: {message}" if path else f"{source}: {message}")

    # -- shapes ------------------------------------------------------------------
    def table(self, raw: Any, path: str, allowed: Collection[str], required: Iterable[str] = ()) -> dict[str, Any]:
        """A TOML table with only ``allowed`` keys and all ``required`` ones."""
        if not isinstance(raw, dict):
            raise self.error(path, f"expected a table, got {_describe(raw)}")
        for key in raw:
            if key not in allowed:
                raise self.error(_join(path, key), f"unknown key; expected one of {', '.join(sorted(allowed))}")
        for key in required:
            if key not in raw:
                raise self.error(path, f"missing key {key!r}")
        return raw

    def array(self, raw: Any, path: str) -> list[Any]:
        """A TOML array (of tables)."""
        if not isinstance(raw, list):
            raise self.error(path, f"expected an array of tables, got {_describe(raw)}")
        return raw

    def text(self, raw: Any, path: str, choices: Sequence[str] | None = None) -> str:
        """A string, one of ``choices`` when given."""
        if not isinstance(raw, str):
            raise self.error(path, f"expected a string, got {_describe(raw)}")
        if choices is not None and raw not in choices:
            raise self.error(path, f"expected one of {', '.join(choices)}, got {_short(raw)}")
        return raw

    def boolean(self, raw: Any, path: str) -> bool:
        """true or false."""
        if not isinstance(raw, bool):
            raise self.error(path, f"expected true or false, got {_describe(raw)}")
        return raw

    def identifier(self, raw: Any, path: str) -> str:
        """A parameter or variable name: a letter then letters, digits or _, not reserved."""
        name = self.text(raw, path)
        if not NAME_PATTERN.match(name):
            raise self.error(path, f"{_short(name)} is not a name (a letter, then letters, digits or _)")
        if name in expr.RESERVED or name == "LEG" or keyword.iskeyword(name):
            raise self.error(path, f"{_short(name)} is reserved")
        if name.startswith(GENERATOR_PREFIXES):
            raise self.error(path, f"{_short(name)}: names beginning with {', '.join(GENERATOR_PREFIXES)} are reserved")
        return name

    # -- values ------------------------------------------------------------------
    def value(self, raw: Any, path: str, names: Mapping[str, sp.Symbol] | None = None) -> sp.Expr:
        """A number or an expression string -> sympy expression."""
        if isinstance(raw, bool):
            raise self.error(path, f"expected a number or an expression, got {_describe(raw)}")
        if isinstance(raw, int):
            return sp.Integer(raw)
        if isinstance(raw, float):
            if not math.isfinite(raw):
                raise self.error(path, f"expected a finite number, got {raw}")
            return sp.Rational(repr(raw))
        if isinstance(raw, str):
            try:
                return expr.parse(raw, self.names if names is None else names)
            except expr.ExpressionError as e:
                raise self.error(path, str(e)) from None
        raise self.error(path, f"expected a number or an expression, got {_describe(raw)}")

    def vector(self, raw: Any, path: str) -> Vector:
        """Three numbers or expressions."""
        if not isinstance(raw, list):
            raise self.error(path, f"expected 3 numbers or expressions, got {_describe(raw)}")
        if len(raw) != 3:
            raise self.error(path, f"expected 3 numbers or expressions, got {len(raw)}")
        return tuple(self.value(c, f"{path}[{i + 1}]") for i, c in enumerate(raw))

    def axis(self, raw: Any, path: str) -> Axis:
        """An axis: 3 values, ``"LEG"`` or ``{cross = [a, b]}``."""
        if raw == "LEG":
            return LEG
        if isinstance(raw, dict):
            self.table(raw, path, ("cross",), ("cross",))
            pair = raw["cross"]
            if not isinstance(pair, list) or len(pair) != 2:
                raise self.error(f"{path}.cross", "expected a pair of axes [first, second]")
            return Cross(self.axis(pair[0], f"{path}.cross[1]"), self.axis(pair[1], f"{path}.cross[2]"))
        if isinstance(raw, str):
            raise self.error(path, f'expected 3 numbers or expressions, "LEG" or {{cross = [a, b]}}, got {_short(raw)}')
        return self.vector(raw, path)

    def build(self, path: str, constructor: Callable[..., T], *args: Any, **kwargs: Any) -> T:
        """Call a model constructor, reporting its MechanismError at ``path``."""
        try:
            return constructor(*args, **kwargs)
        except MechanismError as e:
            raise self.error(path, str(e)) from None

    # -- the document --------------------------------------------------------------
    def document(self, doc: dict[str, Any], default_name: str) -> tuple[Mechanism, dict[str, str]]:
        """The mechanism of a whole document, and leg name -> key path."""
        self.table(doc, "", TOP_KEYS)
        parameters = self.parameters(doc.get("parameters", {}))
        chain_raw = self.array(doc.get("chain", []), "chain")
        if not chain_raw:
            raise self.error("chain", "the pose chain needs at least one element (the generating leg's joints)")
        chain_variables = self.chain_variables(chain_raw)
        extra = self.extra_variables(doc.get("extra_variables", {}), chain_variables)
        for name, path in {**chain_variables, **{v.name: p for v, p in extra}}.items():
            if name in self.names:
                raise self.error(path, f"{_short(name)} is a parameter; a variable needs another name")
        for name in chain_variables:
            self.names[name] = symbol(name)
        for v, _ in extra:
            self.names[v.name] = v.symbol

        chain = tuple(self.chain_element(el, f"chain[{i + 1}]") for i, el in enumerate(chain_raw))
        dummies = tuple(
            self.joint(j, f"chain_dummies[{i + 1}]", dummy=True)
            for i, j in enumerate(self.array(doc.get("chain_dummies", []), "chain_dummies"))
        )
        chain_leg = str(self.text(doc.get("chain_leg", "1"), "chain_leg"))
        generating = any(getattr(el, "free", None) is None for el in chain if not isinstance(el, (Translate, Rotate)))
        legs, where = [], ({chain_leg: "chain"} if generating else {})
        for i, raw in enumerate(self.array(doc.get("legs", []), "legs")):
            path = f"legs[{i + 1}]"
            leg = self.leg(raw, path)
            if leg.name in where:
                raise self.error(_join(path, "name"), f"leg name {leg.name!r} is already used by {where[leg.name]}")
            where[leg.name] = path
            legs.append(leg)
        self.unique_joint_names(chain_raw, chain, dummies, chain_leg, legs)
        closures = tuple(
            self.closure(c, f"closures[{i + 1}]") for i, c in enumerate(self.array(doc.get("closures", []), "closures"))
        )
        name = self.text(doc.get("name", default_name), "name")
        description = self.text(doc.get("description", ""), "description")
        subspace = self.text(doc.get("subspace", "spatial"), "subspace", SUBSPACES)
        center = self.vector(doc["center"], "center") if "center" in doc else (0, 0, 0)
        if "center" in doc and subspace != "spherical":
            raise self.error("center", 'a center belongs to a spherical mechanism (subspace = "spherical")')
        mechanism = self.build(
            "",
            Mechanism,
            name=name,
            description=description,
            chain=chain,
            chain_dummies=dummies,
            chain_leg=chain_leg,
            legs=tuple(legs),
            parameters=parameters,
            subspace=subspace,
            closures=closures,
            extra_variables=tuple(v for v, _ in extra),
            center=center,
            redundant_actuation=self.boolean(doc.get("redundant_actuation", False), "redundant_actuation"),
        )
        return mechanism, where

    def unique_joint_names(
        self,
        chain_raw: list[Any],
        chain: Sequence[ChainElement],
        dummies: Sequence[Joint],
        chain_leg: str,
        legs: Sequence[Leg],
    ) -> None:
        """Joint names are unique across the mechanism: a repeated one names both places."""
        seen: dict[str, tuple[str, str]] = {}
        motions = [i for i, el in enumerate(chain_raw) if el.get("kind") in ("R", "P")]
        places = [(el.name or el.variable.name, f"chain[{i + 1}]", chain_leg) for i, el in zip(motions, (
            el for el in chain if isinstance(el, (Revolute, Prismatic))))]
        places += [(d.name, f"chain_dummies[{i + 1}].name", chain_leg) for i, d in enumerate(dummies)]
        for k, leg in enumerate(legs):
            places += [(j.name, f"legs[{k + 1}].joints[{i + 1}].name", leg.name) for i, j in enumerate(leg.joints)]
        for name, path, leg_name in places:
            if name in seen:
                first, first_leg = seen[name]
                raise self.error(
                    path,
                    f"joint name {_short(name)} of leg {_short(leg_name)} is already used by {first} (leg "
                    f"{_short(first_leg)}); joint names must be unique across the mechanism",
                )
            seen[name] = (path, leg_name)

    def parameters(self, raw: Any) -> dict[sp.Symbol, sp.Expr]:
        """The ``[parameters]`` table: symbol -> default value (real constants)."""
        if not isinstance(raw, dict):
            raise self.error("parameters", f"expected a table name = default, got {_describe(raw)}")
        out = {}
        for name, default in raw.items():
            path = f"parameters.{name}"
            self.identifier(name, path)
            # a default is a number: constants only, no names
            value = self.value(default, path, names={})
            if not value.is_real:
                raise self.error(path, f"expected a real number, got {value}")
            sym = symbol(name)
            out[sym] = value
            self.names[name] = sym
        return out

    def chain_variables(self, chain_raw: list[Any]) -> dict[str, str]:
        """The chain's variable names -> their key paths (each used once)."""
        found: dict[str, str] = {}
        for i, el in enumerate(chain_raw):
            path = f"chain[{i + 1}]"
            if isinstance(el, dict) and el.get("kind") in ("R", "P", "translate", "rotate") and "variable" in el:
                name = self.identifier(el["variable"], f"{path}.variable")
                if name in found:
                    raise self.error(f"{path}.variable", f"{_short(name)} is already the variable of {found[name]}")
                found[name] = f"{path}.variable"
        return found

    def extra_variables(self, raw: Any, chain_variables: Mapping[str, str]) -> list[tuple[Variable, str]]:
        """The ``[extra_variables]`` table: (variable, key path) pairs."""
        if not isinstance(raw, dict):
            raise self.error("extra_variables", f"expected a table name = \"angle\" | \"length\", got {_describe(raw)}")
        out = []
        for name, kind in raw.items():
            path = f"extra_variables.{name}"
            self.identifier(name, path)
            if name in chain_variables:
                raise self.error(path, f"{_short(name)} is already the variable of {chain_variables[name].rsplit('.', 1)[0]}")
            kind = self.text(kind, path, ("angle", "length"))
            out.append((Variable(symbol(name), kind), path))
        return out

    def chain_element(self, raw: Any, path: str) -> ChainElement:
        """One element of the pose chain (R, P, translate, rotate; constant or free)."""
        if not isinstance(raw, dict):
            raise self.error(path, f"expected a table, got {_describe(raw)}")
        if "kind" not in raw:
            raise self.error(path, f"missing key 'kind' (one of {', '.join(CHAIN_KEYS)})")
        kind = self.text(raw["kind"], _join(path, "kind"), tuple(CHAIN_KEYS))
        if kind == "R":
            self.table(raw, path, CHAIN_KEYS[kind], ("variable",))
            return self.build(
                path,
                Revolute,
                self.names[raw["variable"]],
                axis=self.vector(raw.get("axis", [0, 0, 1]), _join(path, "axis")),
                point=self.vector(raw.get("point", [0, 0, 0]), _join(path, "point")),
                role=self.text(raw.get("role", "passive"), _join(path, "role"), ("active", "passive")),
                name=self.text(raw.get("name", ""), _join(path, "name")),
            )
        if kind == "P":
            self.table(raw, path, CHAIN_KEYS[kind], ("variable",))
            return self.build(
                path,
                Prismatic,
                self.names[raw["variable"]],
                axis=self.vector(raw.get("axis", [0, 0, 1]), _join(path, "axis")),
                role=self.text(raw.get("role", "passive"), _join(path, "role"), ("active", "passive")),
                name=self.text(raw.get("name", ""), _join(path, "name")),
            )
        if kind == "translate":
            if "variable" in raw:  # free: a coordinate of the platform pose
                self.table(raw, path, FREE_CHAIN_KEYS[kind], FREE_CHAIN_KEYS[kind][1:])
                return self.build(
                    path, Translate, axis=self.vector(raw["axis"], _join(path, "axis")), variable=self.names[raw["variable"]]
                )
            self.table(raw, path, CONSTANT_CHAIN_KEYS[kind], CONSTANT_CHAIN_KEYS[kind][1:])
            return self.build(path, Translate, self.vector(raw["vector"], _join(path, "vector")))
        if "variable" in raw:
            self.table(raw, path, FREE_CHAIN_KEYS[kind], FREE_CHAIN_KEYS[kind][1:])
            return self.build(
                path, Rotate, self.vector(raw["axis"], _join(path, "axis")), variable=self.names[raw["variable"]]
            )
        self.table(raw, path, CONSTANT_CHAIN_KEYS[kind], CONSTANT_CHAIN_KEYS[kind][1:])
        return self.build(
            path, Rotate, self.vector(raw["axis"], _join(path, "axis")), self.value(raw["angle"], _join(path, "angle"))
        )

    def joint(self, raw: Any, path: str, dummy: bool = False) -> Joint:
        """A joint of an anchored leg (or a dummy of the generating leg)."""
        if not isinstance(raw, dict):
            raise self.error(path, f"expected a table, got {_describe(raw)}")
        if "kind" not in raw:
            raise self.error(path, f"missing key 'kind' (one of {', '.join(JOINT_KEYS)})")
        kind = self.text(raw["kind"], _join(path, "kind"), tuple(JOINT_KEYS))
        self.table(raw, path, JOINT_KEYS[kind], JOINT_REQUIRED[kind][1:])
        roles = ("dummy",) if dummy else ("active", "passive", "dummy")
        role = self.text(raw.get("role", "dummy" if dummy else "passive"), _join(path, "role"), roles)
        kwargs: dict[str, Any] = {}
        if "point" in raw:
            kwargs["point"] = self.vector(raw["point"], _join(path, "point"))
        if "axis" in raw:
            kwargs["axis"] = self.axis(raw["axis"], _join(path, "axis"))
        if "axes" in raw:
            axes = raw["axes"]
            if not isinstance(axes, list) or len(axes) != 2:
                raise self.error(_join(path, "axes"), "expected a pair of axes [first, second]")
            kwargs["axes"] = tuple(self.axis(a, f"{path}.axes[{i + 1}]") for i, a in enumerate(axes))
        return self.build(
            path,
            Joint,
            kind,
            self.text(raw["name"], _join(path, "name")),
            role=role,
            frame=self.text(raw.get("frame", "base"), _join(path, "frame"), ("base", "platform")),
            **kwargs,
        )

    def leg(self, raw: Any, path: str) -> Leg:
        """An anchored leg."""
        self.table(raw, path, LEG_KEYS, ("name", "joints"))
        name = raw["name"]
        if isinstance(name, int) and not isinstance(name, bool):
            name = str(name)
        name = self.text(name, _join(path, "name"))
        raw_joints = self.array(raw["joints"], _join(path, "joints"))
        if not raw_joints:
            raise self.error(_join(path, "joints"), "a leg needs at least one joint")
        joints = tuple(self.joint(j, f"{path}.joints[{i + 1}]") for i, j in enumerate(raw_joints))
        anchors = {
            key: self.vector(raw[key], _join(path, key)) for key in ("base_anchor", "platform_anchor") if key in raw
        }
        return self.build(path, Leg, name, joints, **anchors)

    def closure(self, raw: Any, path: str) -> Closure:
        """A loop closure: an expression, a plane or a distance."""
        if not isinstance(raw, dict):
            raise self.error(path, f"expected a table, got {_describe(raw)}")
        if "expression" in raw:
            self.table(raw, path, EXPRESSION_KEYS, EXPRESSION_KEYS)
            return (self.text(raw["label"], _join(path, "label")), self.value(raw["expression"], _join(path, "expression")))
        if "normal" in raw:
            self.table(raw, path, PLANE_KEYS, PLANE_KEYS)
            return self.build(path, Plane, *self.closure_points(raw, path), self.vector(raw["normal"], _join(path, "normal")))
        if "length" not in raw and not any(k in raw for k in DISTANCE_KEYS[1:3]):
            raise self.error(
                path,
                "a closure is an expression (label, expression), a distance (label, base_point, "
                "platform_point, length) or a plane (label, base_point, platform_point, normal)",
            )
        self.table(raw, path, DISTANCE_KEYS, DISTANCE_KEYS)
        return self.build(path, Distance, *self.closure_points(raw, path), self.value(raw["length"], _join(path, "length")))

    def closure_points(self, raw: dict[str, Any], path: str) -> tuple[str, Vector, Vector]:
        """The label, base point and platform point that a distance and a plane closure share."""
        return (
            self.text(raw["label"], _join(path, "label")),
            self.vector(raw["base_point"], _join(path, "base_point")),
            self.vector(raw["platform_point"], _join(path, "platform_point")),
        )


def _short(value: Any) -> str:
    """A value as it is quoted in a message: its repr, cut to MAX_ARGUMENT characters."""
    return shorten(repr(value))


def _join(path: str, key: str) -> str:
    """The key path of ``key`` inside ``path``."""
    return f"{path}.{key}" if path else key


def _describe(raw: Any) -> str:
    """What a TOML value is, as a message says it (``the number 3``, ``a table``)."""
    if isinstance(raw, bool):
        return "true" if raw else "false"
    if isinstance(raw, (int, float)):
        return f"the number {raw}"
    if isinstance(raw, str):
        return f"the string {_short(raw)}"
    if isinstance(raw, list):
        return f"an array of {len(raw)}"
    if isinstance(raw, dict):
        return "a table"
    return type(raw).__name__


def parse_spec(text: str, source: str = "<spec>") -> Spec:
    """Read a spec from TOML text; ``source`` names it in messages.

    Raises
    ------
    SpecError
        Malformed TOML, an unknown key, a bad value (naming the key path), or a
        description the model rejects.
    """
    if not isinstance(text, str):
        raise SpecError(f"{shorten(source)}: expected the spec's text (a str), got {type(text).__name__}")
    where_ = printable(shorten(source))
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise SpecError(f"{where_}: {printable(e)}") from None
    except RecursionError:
        raise SpecError(f"{where_}: the TOML is nested too deeply") from None
    reader = Reader(source)
    default_name = Path(source).stem if source and not source.startswith("<") else "mechanism"
    try:
        mechanism, where = reader.document(doc, default_name)
    except SpecError:
        raise
    except GasingError as e:  # anything the model raised outside a constructor call
        raise SpecError(f"{where_}: {printable(shorten(str(e), 3 * MAX_ARGUMENT))}") from None
    except RecursionError:
        raise SpecError(f"{where_}: an expression or axis is nested too deeply") from None
    return Spec(mechanism, source, where)


def read_spec(path: str | Path) -> Spec:
    """Read a spec file: UTF-8 TOML (a leading byte-order mark is allowed), at most
    :data:`MAX_SPEC_BYTES`. A file that is not UTF-8 is a :class:`SpecError` naming the file
    and the first bad byte; ``OSError`` propagates when the file cannot be read."""
    from .. import values  # a regular file or "-" (stdin), under the size cap; never a FIFO

    name = values.input_path(path, "read_spec", SpecError)
    data = values.read_input(name, MAX_SPEC_BYTES, "spec file", SpecError)
    path = Path(name) if name != "-" else Path("<stdin>")
    if len(data) > MAX_SPEC_BYTES:
        raise SpecError(f"{shorten(str(path))}: larger than {MAX_SPEC_BYTES} bytes; a spec file is a few kilobytes")
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as e:
        line = data.count(b"\n", 0, e.start) + 1
        raise SpecError(
            f"{shorten(str(path))}: not UTF-8 text (byte 0x{data[e.start]:02x} at offset {e.start}, line {line}); "
            "save the spec as UTF-8"
        ) from None
    return parse_spec(text.removeprefix("\ufeff"), str(path))
