"""The mechanism model: joints, legs, the platform pose chain, the motion subspace.

A mechanism is described the way the paper treats it (Sec. 3):

* the platform pose is a chain of elementary motions in named configuration
  variables; its jointed elements form the *generating leg* (leg 1 of the four-bar,
  the RRPRR leg of the 5-dof manipulator), whose joint screws are the chain's axes
  moved by the motions before them (Eq. 9);
* every other leg is anchored at base points and platform points, so its screws
  follow the pose;
* each joint is ``active`` (driven), ``passive``, or ``dummy`` (driven but locked,
  added so that a leg has full mobility);
* U and S joints are two and three intersecting revolutes, a C joint a revolute and a slider
  on one axis (every kind is an entry of :data:`~gasing.mechanism.joints.JOINT_KINDS`);
* a restricting subspace makes a mechanism planar (``e1 ^ e2 ^ e6``, Eqs. 16-17);
* design parameters are sympy symbols with default values; loop-closure equations
  are recorded where a leg imposes them.

Everything here is a small frozen value that validates itself on construction.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from typing import Any, TypeAlias

import sympy as sp

from ..algebra.space import DIMENSIONS, SUBSPACES, MotionSpace
from ..errors import ArgumentTypeError, MechanismError
from .joints import JOINT_KINDS

__all__ = [
    "ROLES",
    "KINDS",
    "FRAMES",
    "Cross",
    "LEG",
    "Joint",
    "Revolute",
    "Prismatic",
    "Translate",
    "Rotate",
    "Leg",
    "Variable",
    "Distance",
    "Plane",
    "Mechanism",
    "symbol",
    "LegDirection",
    "Vector",
    "Axis",
    "Closure",
    "ChainElement",
]

ROLES = ("active", "passive", "dummy")
#: The joint kinds of an anchored leg (:data:`~gasing.mechanism.joints.JOINT_KINDS`).
KINDS = tuple(JOINT_KINDS)
FRAMES = ("base", "platform")


def symbol(name: str) -> sp.Symbol:
    """The sympy symbol gasing uses for a variable or parameter name (real)."""
    return sp.Symbol(name, real=True)


#: Three numbers or sympy expressions (a point, a direction, a translation), stored as a tuple.
Vector: TypeAlias = "tuple[sp.Expr, sp.Expr, sp.Expr]"
#: A joint axis: a 3-vector, the leg's direction :data:`LEG`, or a :class:`Cross` of two axes.
Axis: TypeAlias = "Vector | LegDirection | Cross"
#: A loop closure: a :class:`Distance`, a :class:`Plane` or ``(label, expression = 0)``.
Closure: TypeAlias = "Distance | Plane | tuple[str, sp.Expr]"
#: An element of the platform pose chain.
ChainElement: TypeAlias = "Revolute | Prismatic | Translate | Rotate"


def _vector(value: Any, what: str) -> Vector:
    """Three numbers or sympy expressions as a tuple (floats made rational); ``what`` names it in errors."""
    if isinstance(value, str):
        raise MechanismError(f"{what}: expected 3 numbers or expressions, got {value!r}")
    try:
        items = tuple(value)
    except TypeError:
        raise MechanismError(f"{what}: expected 3 numbers or expressions, got {value!r}") from None
    if len(items) != 3:
        raise MechanismError(f"{what}: expected 3 numbers, got {len(items)}")
    out: list[sp.Expr] = []
    for c in items:
        if isinstance(c, str):
            raise MechanismError(f"{what}: component {c!r} is a string; pass sympy expressions")
        out.append(sp.nsimplify(c, rational=True) if isinstance(c, float) else sp.sympify(c))
    return (out[0], out[1], out[2])


def _require_symbol(variable: Any, what: str) -> None:
    """A pose-chain variable must be a sympy Symbol."""
    if not isinstance(variable, sp.Symbol):
        raise MechanismError(f"{what}: the variable must be a sympy Symbol")


def _require_chain_role(role: str, what: str) -> None:
    """A joint of the pose chain is driven or passive (dummies complete the leg separately)."""
    if role not in ("active", "passive"):
        raise MechanismError(f"{what}: role must be 'active' or 'passive'")


class LegDirection:
    """The direction from a leg's base anchor to its platform anchor (the one instance is :data:`LEG`)."""

    def __repr__(self) -> str:
        return "LEG"

    def __reduce__(self) -> str:
        """Pickled by name: unpickled, it is the one instance again (the engine tests ``is LEG``)."""
        return "LEG"


LEG = LegDirection()


@dataclass(frozen=True)
class Cross:
    """An axis given as the cross product of two axes (each a 3-vector or ``LEG``)."""

    first: Axis
    second: Axis

    def __post_init__(self) -> None:
        object.__setattr__(self, "first", _axis(self.first, "Cross.first"))
        object.__setattr__(self, "second", _axis(self.second, "Cross.second"))


def _axis(value: Any, what: str) -> Axis:
    """An axis as stored: ``LEG`` and ``Cross`` as they are, anything else a 3-vector."""
    if value is LEG or isinstance(value, Cross):
        return value
    return _vector(value, what)


@dataclass(frozen=True)
class Joint:
    """A joint of an anchored leg.

    Parameters
    ----------
    kind : {"R", "P", "U", "S", "C"}
        A key of :data:`~gasing.mechanism.joints.JOINT_KINDS`, which says what each kind needs.
    name : str
        The paper's label, e.g. ``"2S1"``.
    role : {"active", "passive", "dummy"}
        The roles the kind allows (U, S: passive; C: active or passive, active driving its slider).
    point : 3-vector, optional
        A point on the axis (R, C), the centre (U, S).
    axis : 3-vector, ``LEG`` or ``Cross``, optional
        Direction (R, P, C); for U the pair ``axes`` is used instead.
    axes : pair of axes, optional
        The two axes of a U joint.
    frame : {"base", "platform"}
        Frame of ``point`` and ``axis``. A platform-frame joint moves with the pose.
    """

    kind: str
    name: str
    role: str = "passive"
    point: Vector | None = None
    axis: Axis | None = None
    axes: tuple[Axis, Axis] | None = None
    frame: str = "base"

    def __post_init__(self) -> None:
        where = f"joint {self.name!r}"
        kind = JOINT_KINDS.get(self.kind) if isinstance(self.kind, str) else None
        if kind is None:
            raise MechanismError(f"{where}: kind must be one of {', '.join(KINDS)}, got {self.kind!r}")
        if self.role not in ROLES:
            raise MechanismError(f"{where}: role must be one of {', '.join(ROLES)}, got {self.role!r}")
        if self.frame not in FRAMES:
            raise MechanismError(f"{where}: frame must be 'base' or 'platform', got {self.frame!r}")
        needs = {"point": "a point", "axis": "an axis", "axes": "two axes"}
        for key in ("point", "axis", "axes"):
            if key in kind.required and getattr(self, key) is None:
                raise MechanismError(f"{where}: a {self.kind} joint needs {needs[key]}")
        if self.point is not None:
            object.__setattr__(self, "point", _vector(self.point, f"{where}.point"))
        if "axis" in kind.geometry:
            object.__setattr__(self, "axis", _axis(self.axis, f"{where}.axis"))
        if "axes" in kind.geometry:
            if self.axes is None or len(tuple(self.axes)) != 2:
                raise MechanismError(f"{where}: a {self.kind} joint needs two axes")
            first, second = (_axis(a, f"{where}.axes[{i}]") for i, a in enumerate(self.axes))
            object.__setattr__(self, "axes", (first, second))
        if self.role not in kind.roles:
            only = "can only be passive" if kind.roles == ("passive",) else f"can be {' or '.join(kind.roles)}"
            raise MechanismError(f"{where}: a {self.kind} joint {only}, got {self.role!r}")


@dataclass(frozen=True)
class Revolute:
    """A revolute joint of the pose chain: rotation by ``variable`` about ``axis``
    through ``point``, both in the frame reached by the elements before it."""

    variable: sp.Symbol
    axis: Vector = (0, 0, 1)
    point: Vector = (0, 0, 0)
    role: str = "passive"
    name: str = ""

    def __post_init__(self) -> None:
        what = f"revolute {self.name!r}"
        _require_symbol(self.variable, what)
        object.__setattr__(self, "axis", _vector(self.axis, f"{what}.axis"))
        object.__setattr__(self, "point", _vector(self.point, f"{what}.point"))
        _require_chain_role(self.role, what)


@dataclass(frozen=True)
class Prismatic:
    """A prismatic joint of the pose chain: translation by ``variable`` along ``axis``."""

    variable: sp.Symbol
    axis: Vector = (0, 0, 1)
    role: str = "passive"
    name: str = ""

    def __post_init__(self) -> None:
        what = f"prismatic {self.name!r}"
        _require_symbol(self.variable, what)
        object.__setattr__(self, "axis", _vector(self.axis, f"{what}.axis"))
        _require_chain_role(self.role, what)


@dataclass(frozen=True)
class Translate:
    """A translation of the pose chain: constant, ``Translate(vector)`` (a rigid link), or
    free, ``Translate(axis=..., variable=x)``: the platform moves by ``x`` along ``axis``
    without being a joint of any leg (a coordinate of a free pose, docs/design.md §7)."""

    vector: Vector | None = None
    axis: Vector | None = None
    variable: sp.Symbol | None = None

    def __post_init__(self) -> None:
        if self.variable is None:
            if self.vector is None or self.axis is not None:
                raise MechanismError("translate: give a vector (constant), or an axis and a variable (free)")
            object.__setattr__(self, "vector", _vector(self.vector, "translate"))
            return
        _require_symbol(self.variable, "translate")
        if self.vector is not None or self.axis is None:
            raise MechanismError(f"translate {self.variable}: a free translation takes an axis and no vector")
        object.__setattr__(self, "axis", _vector(self.axis, f"translate {self.variable}.axis"))

    @property
    def free(self) -> bool:
        """Whether this is a coordinate of a free pose (it has a variable) rather than a constant."""
        return self.variable is not None


@dataclass(frozen=True)
class Rotate:
    """A rotation of the pose chain about ``axis`` (through the origin of the frame reached):
    constant, ``Rotate(axis, angle)`` (any constant expression: ``3/5``, ``pi/7``), or free,
    ``Rotate(axis, variable=psi)`` (a coordinate of a free pose, docs/design.md §7)."""

    axis: Vector
    angle: sp.Expr | None = None
    variable: sp.Symbol | None = None

    def __post_init__(self) -> None:
        what = f"rotate {self.variable}" if self.variable is not None else "rotate"
        object.__setattr__(self, "axis", _vector(self.axis, f"{what}.axis"))
        if self.variable is None:
            if self.angle is None:
                raise MechanismError("rotate: give an angle (constant) or a variable (free)")
            object.__setattr__(self, "angle", sp.sympify(self.angle))
            return
        _require_symbol(self.variable, "rotate")
        if self.angle is not None:
            raise MechanismError(f"{what}: a free rotation takes a variable and no angle")

    @property
    def free(self) -> bool:
        """Whether this is a coordinate of a free pose (it has a variable) rather than a constant."""
        return self.variable is not None


@dataclass(frozen=True)
class Leg:
    """An anchored leg: a serial chain of joints from the base to the platform.

    ``base_anchor`` and ``platform_anchor`` define the ``LEG`` direction; by default
    the first joint's point and the last joint's point.
    """

    name: str
    joints: tuple[Joint, ...]
    base_anchor: Vector | None = None
    platform_anchor: Vector | None = None

    def __post_init__(self) -> None:
        try:
            joints = tuple(self.joints)
        except TypeError:
            raise ArgumentTypeError(f"leg {self.name!r}: joints must be a sequence of Joint, got {self.joints!r}") from None
        if not joints:
            raise MechanismError(f"leg {self.name!r}: no joints")
        for j in joints:
            if not isinstance(j, Joint):
                raise MechanismError(f"leg {self.name!r}: {j!r} is not a Joint")
        names = [j.name for j in joints]
        if len(set(names)) != len(names):
            raise MechanismError(f"leg {self.name!r}: repeated joint names {names}")
        object.__setattr__(self, "joints", joints)
        if self.base_anchor is not None:
            object.__setattr__(self, "base_anchor", _vector(self.base_anchor, f"leg {self.name!r}.base_anchor"))
        if self.platform_anchor is not None:
            object.__setattr__(
                self, "platform_anchor", _vector(self.platform_anchor, f"leg {self.name!r}.platform_anchor")
            )
        uses_leg = any(_mentions_leg(j) for j in joints)
        if uses_leg:
            if self.base_anchor is None:
                first = joints[0]
                if first.point is None or first.frame != "base":
                    raise MechanismError(
                        f"leg {self.name!r}: an axis along the leg needs a base_anchor "
                        "(or a first joint with a point in the base frame)"
                    )
                object.__setattr__(self, "base_anchor", first.point)
            if self.platform_anchor is None:
                last = joints[-1]
                if last.point is None or last.frame != "platform":
                    raise MechanismError(
                        f"leg {self.name!r}: an axis along the leg needs a platform_anchor "
                        "(or a last joint with a point in the platform frame)"
                    )
                object.__setattr__(self, "platform_anchor", last.point)


def _mentions_leg(joint: Joint) -> bool:
    """Whether an axis of the joint is (or is a cross product with) the leg's direction."""

    def has(a: Axis | None) -> bool:
        if a is LEG:
            return True
        if isinstance(a, Cross):
            return has(a.first) or has(a.second)
        return False

    return has(joint.axis) or any(has(a) for a in (joint.axes or ()))


@dataclass(frozen=True)
class Distance:
    """Loop closure ``|platform_point - base_point| = length`` imposed by a rigid link.

    ``platform_point`` is in the platform frame, ``base_point`` in the base frame.
    """

    label: str
    base_point: Vector
    platform_point: Vector
    length: sp.Expr

    def __post_init__(self) -> None:
        object.__setattr__(self, "base_point", _vector(self.base_point, f"closure {self.label!r}.base_point"))
        object.__setattr__(
            self, "platform_point", _vector(self.platform_point, f"closure {self.label!r}.platform_point")
        )
        object.__setattr__(self, "length", sp.sympify(self.length))


@dataclass(frozen=True)
class Plane:
    """Loop closure ``(platform_point - base_point) · normal = 0``: a platform point kept in a
    base-frame plane (an R-P-S leg keeps its sphere centre in the plane normal to its R axis)."""

    label: str
    base_point: Vector
    platform_point: Vector
    normal: Vector

    def __post_init__(self) -> None:
        for attr in ("base_point", "platform_point", "normal"):
            object.__setattr__(self, attr, _vector(getattr(self, attr), f"closure {self.label!r}.{attr}"))


@dataclass(frozen=True)
class Variable:
    """A configuration variable: ``kind`` is ``"angle"`` (revolute) or ``"length"`` (prismatic)."""

    symbol: sp.Symbol
    kind: str

    def __post_init__(self) -> None:
        if self.kind not in ("angle", "length"):
            raise MechanismError(f"variable {self.symbol}: kind must be 'angle' or 'length'")

    @property
    def name(self) -> str:
        """The variable's name."""
        return str(self.symbol.name)


@dataclass(frozen=True)
class Mechanism:
    """A parallel manipulator with limited mobility.

    Parameters
    ----------
    name, description : str
    chain : sequence of Revolute / Prismatic / Translate / Rotate
        The platform pose: either the generating leg (its Revolute and Prismatic joints,
        named ``chain_leg``), or a free pose made of translations and rotations with
        variables (then every leg is anchored and there is no generating leg).
    chain_dummies : sequence of Joint
        Dummy joints completing the generating leg (Eqs. 16, 23-25).
    legs : sequence of Leg
        The other legs, anchored at the base and the platform.
    parameters : dict
        Design parameter symbol -> default value.
    subspace : {"spatial", "planar", "spherical"}
        ``planar`` restricts motion to the x-y plane (restricting subspace e126);
        ``spherical`` to rotations about ``center`` (every joint axis passes through it).
    closures : sequence of Distance, Plane or (label, expression)
        Loop-closure equations the legs impose (``expression = 0``).
    extra_variables : sequence of Variable
        Configuration variables beyond the chain's (leg-internal ones).
    center : 3-vector
        The fixed point of a spherical mechanism (default the origin).
    redundant_actuation : bool
        More drives than degrees of freedom on purpose: the condition is then the set of
        maximal minors that vanish together (otherwise extra drives are an error).
    """

    name: str
    chain: tuple[ChainElement, ...]
    legs: tuple[Leg, ...] = ()
    chain_dummies: tuple[Joint, ...] = ()
    chain_leg: str = "1"
    parameters: dict[sp.Symbol, sp.Expr] = field(default_factory=dict)
    subspace: str = "spatial"
    closures: tuple[Closure, ...] = ()
    extra_variables: tuple[Variable, ...] = ()
    description: str = ""
    center: Vector = (0, 0, 0)
    redundant_actuation: bool = False

    def __post_init__(self) -> None:
        self._freeze_fields()
        self._check_subspace()
        self._check_pose_chain()
        self._check_legs()
        self._check_joint_names()
        self._check_variables()
        self._check_expressions()

    def _freeze_fields(self) -> None:
        """Sequences as tuples, closures as Distance / Plane / (label, expression), parameters sympified."""
        object.__setattr__(self, "chain", tuple(self.chain))
        object.__setattr__(self, "legs", tuple(self.legs))
        object.__setattr__(self, "chain_dummies", tuple(self.chain_dummies))
        object.__setattr__(
            self,
            "closures",
            tuple(c if isinstance(c, (Distance, Plane)) else (str(c[0]), sp.sympify(c[1])) for c in self.closures),
        )
        object.__setattr__(self, "extra_variables", tuple(self.extra_variables))
        object.__setattr__(self, "parameters", {sp.sympify(k): sp.sympify(v) for k, v in dict(self.parameters).items()})

    def _check_subspace(self) -> None:
        """The motion subspace is known, and only a spherical mechanism has a centre."""
        if self.subspace not in SUBSPACES:
            raise MechanismError(
                f"mechanism {self.name!r}: subspace must be one of {', '.join(SUBSPACES)}, got {self.subspace!r}"
            )
        object.__setattr__(self, "center", _vector(self.center, f"mechanism {self.name!r}: center"))
        if self.subspace != "spherical" and any(sp.sympify(c) != 0 for c in self.center):
            raise MechanismError(f"mechanism {self.name!r}: a center is only meaningful for a spherical mechanism")

    def _check_pose_chain(self) -> None:
        """The chain is a generating leg or a free pose (not both), and its dummies are dummy Joints."""
        for el in self.chain:
            if not isinstance(el, (Revolute, Prismatic, Translate, Rotate)):
                raise MechanismError(f"mechanism {self.name!r}: {el!r} is not a pose-chain element")
        free = [el for el in self.chain if getattr(el, "free", False)]
        if free and self.has_generating_leg:
            raise MechanismError(
                f"mechanism {self.name!r}: the chain mixes joints (R, P: a generating leg) with free "
                "translations/rotations (a free pose); use one or the other"
            )
        if not self.has_generating_leg and self.chain_dummies:
            raise MechanismError(f"mechanism {self.name!r}: chain_dummies need a generating leg (R or P joints in the chain)")
        for d in self.chain_dummies:
            if not isinstance(d, Joint) or d.role != "dummy":
                raise MechanismError(f"mechanism {self.name!r}: chain_dummies must be dummy Joints")

    def _check_legs(self) -> None:
        """Every anchored leg is a Leg, and no two legs (the generating one included) share a name."""
        for leg in self.legs:
            if not isinstance(leg, Leg):
                raise MechanismError(f"mechanism {self.name!r}: {leg!r} is not a Leg")
        leg_names = ([self.chain_leg] if self.has_generating_leg else []) + [leg.name for leg in self.legs]
        if len(set(leg_names)) != len(leg_names):
            raise MechanismError(f"mechanism {self.name!r}: repeated leg names {leg_names}")

    def _joint_names_by_leg(self) -> list[tuple[str, list[str]]]:
        """(leg name, its joint names) for the generating leg (with its dummies) and every anchored leg."""
        chain_joints = [el.name or el.variable.name for el in self.chain if isinstance(el, (Revolute, Prismatic))]
        return [(self.chain_leg, chain_joints + [d.name for d in self.chain_dummies])] + [
            (leg.name, [j.name for j in leg.joints]) for leg in self.legs
        ]

    def _check_joint_names(self) -> None:
        """Joint names are unique across the mechanism (they name joints in factors, twists and errors)."""
        owner: dict[str, str] = {}  # joint name -> the leg it belongs to
        for leg_name, names in self._joint_names_by_leg():
            for n in names:
                if n in owner:
                    where = f"leg {owner[n]!r}" + (" (twice)" if owner[n] == leg_name else f" and leg {leg_name!r}")
                    raise MechanismError(
                        f"mechanism {self.name!r}: joint name {n!r} is used by {where}; joint names must be "
                        "unique across the mechanism (they name the joints in factors, twists and errors)"
                    )
                owner[n] = leg_name

    def _check_variables(self) -> None:
        """No configuration variable appears twice, and none is also a design parameter."""
        seen: set[sp.Symbol] = set()
        for v in self.variables:
            if v.symbol in seen:
                raise MechanismError(f"mechanism {self.name!r}: variable {v.name} is used twice")
            seen.add(v.symbol)
        clash = seen & set(self.parameters)
        if clash:
            raise MechanismError(
                f"mechanism {self.name!r}: {', '.join(sorted(s.name for s in clash))} is both a variable and a parameter"
            )

    def _check_expressions(self) -> None:
        """Every geometric expression is in the variables and parameters only."""
        known = {v.symbol for v in self.variables} | set(self.parameters)
        for where, expr in self._expressions():
            unknown = sp.sympify(expr).free_symbols - known
            if unknown:
                names = ", ".join(sorted(s.name for s in unknown))
                raise MechanismError(
                    f"mechanism {self.name!r}: {where} uses {names}, which is neither a variable nor a parameter"
                )

    @property
    def variables(self) -> tuple[Variable, ...]:
        """Configuration variables, chain order first, then the extra ones."""
        out = []
        for el in self.chain:
            if isinstance(el, (Revolute, Rotate)) and el.variable is not None:
                out.append(Variable(el.variable, "angle"))
            elif isinstance(el, (Prismatic, Translate)) and el.variable is not None:
                out.append(Variable(el.variable, "length"))
        return tuple(out) + self.extra_variables

    @property
    def has_generating_leg(self) -> bool:
        """Whether the chain holds joints (a generating leg) rather than a free pose."""
        return any(isinstance(el, (Revolute, Prismatic)) for el in self.chain)

    @property
    def dimension(self) -> int:
        """Dimension N of the twist space: 6 in space, 3 in the plane or about a point."""
        return DIMENSIONS[self.subspace]

    @property
    def space(self) -> MotionSpace:
        """The motion space (:class:`~gasing.algebra.space.MotionSpace`), its centre as sympy
        expressions (parameters symbolic)."""
        return MotionSpace(self.subspace, self.center if self.subspace == "spherical" else None)

    def _expressions(self) -> Iterator[tuple[str, sp.Expr]]:
        """(where, expression) for every geometric expression, where as the errors name it."""
        yield from self._chain_expressions()
        for leg in self.legs:
            for j in leg.joints:
                for c in _joint_components(j):
                    yield f"leg {leg.name!r} joint {j.name!r}", c
            for anchor in (leg.base_anchor, leg.platform_anchor):
                for c in anchor or ():
                    yield f"leg {leg.name!r} anchor", c
        for j in self.chain_dummies:
            for c in _joint_components(j):
                yield f"dummy {j.name!r}", c
        for c in self.center:
            yield "center", c
        for closure in self.closures:
            label, components = _closure_components(closure)
            for e in components:
                yield f"closure {label!r}", e

    def _chain_expressions(self) -> Iterator[tuple[str, sp.Expr]]:
        """(where, expression) for the axes, points, vectors and angles of the pose chain."""
        for i, el in enumerate(self.chain):
            for attr in ("axis", "point", "vector"):
                for c in getattr(el, attr, ()) or ():
                    yield f"chain[{i + 1}].{attr}", c
            if isinstance(el, Rotate) and el.angle is not None:
                yield f"chain[{i + 1}].angle", el.angle

    def expressions(self) -> list[sp.Expr]:
        """All geometric expressions (for collecting radicals)."""
        return [e for _, e in self._expressions()]

    def with_parameters(self, **values: Any) -> Mechanism:
        """A copy with some parameter defaults changed."""
        params = dict(self.parameters)
        by_name = {p.name: p for p in params}
        for k, v in values.items():
            if k not in by_name:
                raise MechanismError(f"mechanism {self.name!r}: unknown parameter {k!r}")
            params[by_name[k]] = sp.sympify(v)
        return Mechanism(**{**self.__dict__, "parameters": params})


def _closure_components(closure: Closure) -> tuple[str, tuple[sp.Expr, ...]]:
    """A closure's label and the expressions it is made of."""
    if isinstance(closure, Distance):
        return closure.label, closure.base_point + closure.platform_point + (closure.length,)
    if isinstance(closure, Plane):
        return closure.label, closure.base_point + closure.platform_point + closure.normal
    return closure[0], (closure[1],)


def _joint_components(j: Joint) -> tuple[sp.Expr, ...]:
    """The expressions of a joint's point and axes (the leg direction contributes none)."""

    def flat(a: Axis | None) -> tuple[sp.Expr, ...]:
        if a is None or isinstance(a, LegDirection):
            return ()
        if isinstance(a, Cross):
            return flat(a.first) + flat(a.second)
        return tuple(a)

    out: tuple[sp.Expr, ...] = tuple(j.point or ()) + flat(j.axis)
    for a in j.axes or ():
        out += flat(a)
    return out
