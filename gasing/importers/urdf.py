"""URDF plus loop closures -> :class:`~gasing.mechanism.Mechanism`.

A closed-loop robot in the pinocchio ecosystem is a URDF *tree* and a list of pairs of frames
that must coincide (the ``closed_loop`` list of a ``robot.yaml``, as in the
``Gepetto/example-parallel-robots`` collection): ``type`` ``6d`` makes the two frames coincide
(a weld), ``3d`` only their origins (a spherical joint at the common point); ``name_mot`` lists
the actuated joints.

The URDF conventions are followed exactly: a joint's ``origin`` (``xyz``, then ``rpy`` as
fixed-axis roll-pitch-yaw, ``R = Rz(yaw) Ry(pitch) Rx(roll)``) places the joint frame in the
parent link's frame, and its ``axis`` (default ``1 0 0``) is given in the joint frame; the
child link's frame is the joint frame moved by the joint. A frame named in a closure is a
link, or a joint (its child link's frame, as pinocchio places a joint's frame).

What is imported is the closed-loop part, found from the graph: each closure closes the loop
through the tree path between its two links; loops that share a joint form one group, and
each group becomes one mechanism (its base the group's body nearest the root). Joints outside
every loop are dropped and reported. Inside a loop, three consecutive revolutes with concurrent
axes are a spherical joint, two adjacent coaxial revolutes are one (the body between them only
spins: an idle freedom), and of two spherical joints at the ends of a rod the first becomes a
universal joint across the rod (the rod's spin about its own axis is idle too). The loop is cut
into a pose chain (revolute/prismatic joints only, the generating leg) and an anchored leg whose
joints are written with as few joint angles as possible, closed by a distance (and a plane)
constraint across one rigid link; a loop whose axes are all parallel is planar.

Numbers are snapped (``tol``, default 1e-9): a length to a rational of denominator at most
1000, an angle to a multiple of pi/12; what does not snap is rounded to the shortest decimal
within ``tol`` (angles: an exact rotation whose half-angle tangent is that decimal). Every snap
and rounding is reported. Nothing read is executed: XML is parsed with the standard library
(no DTD, no entities), the closures with ``yaml.safe_load`` (or a dict).
"""

from __future__ import annotations

import math
import re
import xml.etree.ElementTree as ET
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path
from typing import Any

import sympy as sp

from ..errors import MechanismError, SpecError
from ..mechanism.model import (
    LEG,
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
    symbol,
)

__all__ = ["read_urdf", "parse_urdf", "UrdfImport", "ImportedMechanism", "Snap", "DEFAULT_TOLERANCE"]

#: Default snapping tolerance (absolute, in the file's units after ``scale``; radians for angles).
DEFAULT_TOLERANCE = 1e-9
#: Largest denominator of a snapped length.
MAX_DENOMINATOR = 1000
#: Largest URDF file read (bytes).
MAX_BYTES = 16 * 2**20
#: Joint types gasing imports, and the ones it refuses (with the reason).
SUPPORTED = ("revolute", "continuous", "prismatic", "fixed")
REFUSED = {
    "floating": "a floating joint (6 free coordinates) is not a joint of a mechanism",
    "planar": "a planar joint is not supported (model it as two prismatic joints and a revolute)",
}
_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
_RESERVED = {"sqrt", "sin", "cos", "pi", "LEG", "E", "I", "oo", "nan", "zoo", "S", "N", "O", "Q"}


# -- what an import returns -----------------------------------------------------------------
@dataclass(frozen=True)
class Snap:
    """One number replaced by an exact value: where it was, the value read, the value used."""

    where: str
    read: str
    exact: sp.Expr
    kind: str  # "snapped" (a small rational or a multiple of pi/12) or "rounded"

    def __str__(self) -> str:
        return f"{self.where}: {self.read} -> {sp.sstr(self.exact)} ({self.kind})"


@dataclass(frozen=True)
class ImportedMechanism:
    """One closed-loop group of a URDF as a mechanism, with what the import did to get it."""

    name: str
    mechanism: Mechanism
    joints: tuple[str, ...]  # the URDF joints of the group (fixed ones included)
    actuated: tuple[str, ...]
    closures: tuple[tuple[str, str, str], ...]  # (frame A, frame B, "3d" | "6d")
    variables: Mapping[str, tuple[tuple[str, int], ...]]  # gasing variable -> ((urdf joint, sign), ...)
    notes: tuple[str, ...]
    coordinates: Mapping[str, PlanarPoint | PoseCoordinate] = field(default_factory=dict)  # free-pose variable -> how to compute it
    branch: tuple[tuple[str, str], ...] = ()  # links whose relative orientation is constant on the modelled branch
    #: singular sets of the loops inside a leg, outside the condition: (label, expression, scale); singular
    #: where |expression| / scale (a sine) is below the tolerance
    internal: tuple[tuple[str, sp.Expr, float], ...] = ()

    def internal_singular(self, config: Mapping[str, float], tol: float = 1e-7) -> list[str]:
        """The internal loops (flat parallelograms) singular at a gasing configuration ``config``."""
        values = {symbol(k): float(v) for k, v in config.items()}
        return [label for label, expr, scale in self.internal if abs(float(expr.xreplace(values))) <= tol * scale]

    def configuration(self, joint_values: Mapping[str, float]) -> dict[str, float]:
        """gasing's configuration from URDF joint values (``{joint: value}``; missing ones are 0)."""
        out = {v: sum(s * float(joint_values.get(j, 0.0)) for j, s in terms) for v, terms in self.variables.items()}
        out.update({v: p.value(joint_values) for v, p in self.coordinates.items()})
        return out


@dataclass(frozen=True)
class UrdfImport:
    """A URDF with its closures, read: one mechanism per closed-loop group, and the report."""

    robot: str
    mechanisms: tuple[ImportedMechanism, ...]
    refused: tuple[tuple[str, str], ...]  # (group name, one-line reason)
    dropped: tuple[str, ...]  # joints outside every loop
    snaps: tuple[Snap, ...]
    tolerance: float
    scale: float

    @property
    def mechanism(self) -> Mechanism:
        """The one mechanism (an error naming the groups when there are several or none)."""
        if len(self.mechanisms) == 1:
            return self.mechanisms[0].mechanism
        names = ", ".join(m.name for m in self.mechanisms) or "none"
        why = "; ".join(f"{g}: {r}" for g, r in self.refused)
        raise MechanismError(
            f"URDF {self.robot!r}: {len(self.mechanisms)} mechanisms ({names}){'; refused ' + why if why else ''}; "
            "use .mechanisms"
        )

    def get(self, name: str) -> Mechanism:
        """The mechanism of the group called ``name``."""
        for m in self.mechanisms:
            if m.name == name:
                return m.mechanism
        raise MechanismError(f"URDF {self.robot!r}: no mechanism {name!r}; there are {', '.join(m.name for m in self.mechanisms)}")

    def report(self) -> str:
        """What the import did, in lines: mechanisms, refusals, dropped joints, every snap."""
        lines = [f"URDF robot {self.robot!r}: {len(self.mechanisms)} mechanism(s), {len(self.refused)} group(s) refused"]
        for m in self.mechanisms:
            lines.append(
                f"  {m.name}: {len(m.joints)} joints, actuated {', '.join(m.actuated) or 'none'}, "
                f"{m.mechanism.subspace}, closures {', '.join(f'{a}={b} ({t})' for a, b, t in m.closures)}"
            )
            lines.extend(f"    {n}" for n in m.notes)
        lines.extend(f"  refused {g}: {r}" for g, r in self.refused)
        if self.dropped:
            lines.append(f"  dropped (outside every loop): {', '.join(self.dropped)}")
        snapped = [s for s in self.snaps if s.kind == "snapped"]
        rounded = [s for s in self.snaps if s.kind == "rounded"]
        lines.append(
            f"  {len(snapped)} number(s) snapped, {len(rounded)} rounded (tolerance {self.tolerance:g}, scale {self.scale:g})"
        )
        lines.extend(f"    {s}" for s in self.snaps)
        return "\n".join(lines)


# -- exact numbers ----------------------------------------------------------------------------
class Numbers:
    """Snaps the numbers of a file to exact values and remembers every snap."""

    def __init__(self, tol: float, exact: bool):
        if not (isinstance(tol, (int, float)) and 0 < tol < 1e-2 and math.isfinite(tol)):
            raise SpecError(f"tolerance {tol!r}: must be a number in (0, 0.01)")
        self.tol = float(tol)
        self.exact = exact
        self.snaps: list[Snap] = []

    def length(self, text: str, scale: Fraction, where: str) -> sp.Expr:
        """A length (a coordinate of ``xyz``) times ``scale``, exactly."""
        value = _decimal(text, where) * scale
        if not self.exact:
            return sp.Rational(value.numerator, value.denominator)
        near = value.limit_denominator(MAX_DENOMINATOR)
        if abs(float(value - near)) <= self.tol:
            return self._use(where, text, sp.Rational(near.numerator, near.denominator), value, "snapped")
        return self._use(where, text, _shortest(value, self.tol), value, "rounded")

    def angle(self, text: str, where: str) -> tuple[sp.Expr, sp.Expr]:
        """``(cos, sin)`` of an angle, exactly: a multiple of pi/12, else a rational point on the circle."""
        value = _decimal(text, where)
        f = float(value)
        k = round(f / (math.pi / 12))
        if abs(f - k * math.pi / 12) <= self.tol and self.exact:
            a = sp.pi * sp.Rational(k, 12)
            if k != 0 or value != 0:
                self._use(where, text, a, None, "snapped")
            return sp.cos(a), sp.sin(a)
        # the nearest rational point: c = (1 - t^2)/(1 + t^2), s = 2t/(1 + t^2) with t = tan(a/2),
        # folded into (-pi/2, pi/2] so that t stays small
        flip = abs(f) > math.pi / 2
        g = f - math.copysign(math.pi, f) if flip else f
        t = _shortest(Fraction(math.tan(g / 2)), self.tol / 4 if self.exact else 1e-16)
        c = (1 - t**2) / (1 + t**2)
        s = 2 * t / (1 + t**2)
        if flip:
            c, s = -c, -s
        self._use(where, text, sp.Float(2 * math.atan(float(t)) + (math.copysign(math.pi, f) if flip else 0), 17), None,
                  "rounded")
        return c, s

    def _use(self, where: str, text: str, exact: sp.Expr, value: Fraction | None, kind: str) -> sp.Expr:
        if value is None or sp.Rational(value.numerator, value.denominator) != exact:
            self.snaps.append(Snap(where, text, exact, kind))
        return exact


def _decimal(text: str, where: str) -> Fraction:
    """A number of the file as an exact fraction (decimal notation only)."""
    try:
        value = Fraction(text)
    except (ValueError, ZeroDivisionError):
        raise SpecError(f"{where}: {text[:60]!r} is not a number") from None
    if abs(value) > 1e6:
        raise SpecError(f"{where}: {text[:60]!r} is out of range (magnitude at most 1e6)")
    return value


def _shortest(value: Fraction, tol: float) -> sp.Rational:
    """The decimal with the fewest digits within ``tol`` of ``value``."""
    for digits in range(0, 18):
        q = 10**digits
        r = Fraction(round(value * q), q)
        if abs(float(value - r)) <= tol:
            return sp.Rational(r.numerator, r.denominator)
    return sp.Rational(value.numerator, value.denominator)


# -- exact frames -----------------------------------------------------------------------------
Mat = Any  # a sympy 3x3 Matrix
Vec = Any  # a sympy 3x1 Matrix


def _rpy(c: Sequence[tuple[sp.Expr, sp.Expr]]) -> Mat:
    """URDF's fixed-axis roll-pitch-yaw: ``Rz(yaw) Ry(pitch) Rx(roll)``, from (cos, sin) pairs."""
    (cr, sr), (cp, sp_), (cy, sy) = c
    rx = sp.Matrix([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = sp.Matrix([[cp, 0, sp_], [0, 1, 0], [-sp_, 0, cp]])
    rz = sp.Matrix([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return _simplify(rz * ry * rx)


def _simplify(m: Any) -> Any:
    return m.applyfunc(lambda e: sp.expand(sp.radsimp(sp.expand(e))))


def _rotation(axis: Vec, c: sp.Expr, s: sp.Expr) -> Mat:
    """Rotation by the angle of (cos, sin) about a unit ``axis`` (Rodrigues)."""
    x, y, z = axis
    k = sp.Matrix([[0, -z, y], [z, 0, -x], [-y, x, 0]])
    return c * sp.eye(3) + s * k + (1 - c) * (axis * axis.T)


def _floats(v: Any) -> list[float]:
    return [float(sp.N(e, 17)) for e in v]


# -- the URDF tree ----------------------------------------------------------------------------
@dataclass
class UJoint:
    """A URDF joint, its numbers exact."""

    name: str
    type: str
    parent: str
    child: str
    rotation: Mat
    translation: Vec
    axis: Vec
    mimic: bool


def parse_urdf(text: str, source: str = "<urdf>", *, tol: float = DEFAULT_TOLERANCE, scale: float = 1,
               exact: bool = True) -> tuple[str, dict[str, UJoint], str, Numbers]:
    """The robot name, its joints by name, the root link, and the snapping record."""
    if "<!DOCTYPE" in text or "<!ENTITY" in text:
        raise SpecError(f"{source}: a DOCTYPE or ENTITY declaration is not allowed in a URDF")
    if "xacro" in text[:4096].lower() or "<xacro:" in text:
        raise SpecError(f"{source}: xacro is not supported; expand it first (xacro robot.urdf.xacro > robot.urdf)")
    try:
        root = ET.fromstring(text)
    except ET.ParseError as exc:
        raise SpecError(f"{source}: not well-formed XML ({exc})") from None
    if root.tag != "robot":
        raise SpecError(f"{source}: the root element is <{root.tag}>, not <robot>")
    try:
        factor = Fraction(str(scale)) if not isinstance(scale, Fraction) else scale
    except (ValueError, ZeroDivisionError):
        raise SpecError(f"scale {scale!r}: not a number") from None
    if not 0 < factor <= 1e4:
        raise SpecError(f"scale {scale!r}: must be in (0, 1e4]")
    numbers = Numbers(tol, exact)
    links = [e.get("name") for e in root.findall("link")]
    if any(n is None for n in links):
        raise SpecError(f"{source}: a <link> without a name")
    joints: dict[str, UJoint] = {}
    children: set[str] = set()
    for i, e in enumerate(root.findall("joint")):
        name = e.get("name")
        where = f"{source}: joint {name!r}" if name else f"{source}: joint[{i + 1}]"
        if not name:
            raise SpecError(f"{where}: no name")
        if name in joints:
            raise SpecError(f"{where}: defined twice")
        kind = e.get("type") or ""
        if kind not in SUPPORTED and kind not in REFUSED:
            raise SpecError(f"{where}: unknown joint type {kind!r}")
        parent, child = e.find("parent"), e.find("child")
        if parent is None or child is None or not parent.get("link") or not child.get("link"):
            raise SpecError(f"{where}: needs <parent link=...> and <child link=...>")
        origin = e.find("origin")
        xyz = (origin.get("xyz") if origin is not None else None) or "0 0 0"
        rpy = (origin.get("rpy") if origin is not None else None) or "0 0 0"
        axis_e = e.find("axis")
        axis_text = (axis_e.get("xyz") if axis_e is not None else None) or "1 0 0"
        parts = [xyz.split(), rpy.split(), axis_text.split()]
        if any(len(p) != 3 for p in parts):
            raise SpecError(f"{where}: origin xyz, rpy and axis xyz need 3 numbers each")
        t = sp.Matrix([numbers.length(x, factor, f"{where} origin xyz[{k + 1}]") for k, x in enumerate(parts[0])])
        r = _rpy([numbers.angle(a, f"{where} origin rpy[{k + 1}]") for k, a in enumerate(parts[1])])
        axis = sp.Matrix([numbers.length(a, Fraction(1), f"{where} axis[{k + 1}]") for k, a in enumerate(parts[2])])
        if kind in ("revolute", "continuous", "prismatic"):
            norm2 = sp.nsimplify(sum(a**2 for a in axis))
            if norm2 == 0:
                raise SpecError(f"{where}: the axis is zero")
            if norm2 != 1:
                axis = axis / sp.sqrt(norm2)
        joints[name] = UJoint(name, kind, parent.get("link") or "", child.get("link") or "", r, t, axis,
                              e.find("mimic") is not None)
        if joints[name].child in children:
            raise SpecError(f"{where}: link {joints[name].child!r} has two parents (a URDF is a tree)")
        children.add(joints[name].child)
    roots = [n for n in links if n not in children]
    if len(roots) != 1:
        raise SpecError(f"{source}: the links form {len(roots)} trees ({', '.join(map(str, roots[:5]))}); a URDF has one root")
    for j in joints.values():
        for link in (j.parent, j.child):
            if link not in links:
                raise SpecError(f"{source}: joint {j.name!r} names the unknown link {link!r}")
    return root.get("name") or "robot", joints, str(roots[0]), numbers


# -- closures -----------------------------------------------------------------------------------
def _closures(closures: Any, source: str) -> tuple[list[tuple[str, str, str]], list[str], dict[str, str]]:
    """``[(frame A, frame B, "3d" | "6d")]`` and the actuated joints, from a yaml path or a dict."""
    if closures is None:
        raise SpecError(f"{source}: no closures given (a robot.yaml path or a dict with closed_loop, type, name_mot)")
    where = "closures"
    if isinstance(closures, (str, Path)):
        path = Path(closures)
        where = str(path)
        try:
            raw = path.read_bytes()
        except OSError as exc:
            raise SpecError(f"{path}: cannot read ({exc.strerror or exc})") from None
        if len(raw) > 2**20:
            raise SpecError(f"{path}: larger than 1 MiB")
        try:
            text = raw.decode("utf-8-sig")
        except UnicodeDecodeError:
            raise SpecError(f"{path}: not UTF-8") from None
        data = _load_yaml(text, where)
    elif isinstance(closures, Mapping):
        data = dict(closures)
    else:
        raise SpecError(f"closures: expected a yaml path or a dict, got {type(closures).__name__}")
    if not isinstance(data, Mapping):
        raise SpecError(f"{where}: expected a mapping with closed_loop, type and name_mot")
    pairs = data.get("closed_loop")
    kinds = data.get("type")
    motors = data.get("name_mot", [])
    if not isinstance(pairs, list) or not pairs:
        raise SpecError(f"{where}: closed_loop must be a non-empty list of [frame A, frame B] pairs")
    if not isinstance(kinds, list) or len(kinds) != len(pairs):
        raise SpecError(f"{where}: type must list '3d' or '6d' for each of the {len(pairs)} closures")
    if not isinstance(motors, list) or not all(isinstance(m, str) for m in motors):
        raise SpecError(f"{where}: name_mot must be a list of joint names")
    out = []
    for i, (p, k) in enumerate(zip(pairs, kinds)):
        if not (isinstance(p, list) and len(p) == 2 and all(isinstance(x, str) for x in p)):
            raise SpecError(f"{where}: closed_loop[{i + 1}] must be two frame names")
        kind = str(k).lower()
        if kind not in ("3d", "6d"):
            raise SpecError(f"{where}: type[{i + 1}] is {k!r}; expected '3d' or '6d'")
        out.append((p[0], p[1], kind))
    # the collection's joint replacements: joint_name[i] becomes a SPHERICAL, UJOINT_AB (a revolute
    # about the joint frame's A axis, then one about its B axis, at the joint origin) or FIXED joint
    names = data.get("joint_name", [])
    types = data.get("joint_type", [])
    if not isinstance(names, list) or not isinstance(types, list) or len(names) != len(types):
        raise SpecError(f"{where}: joint_name and joint_type must be lists of the same length")
    overrides: dict[str, str] = {}
    for i, (n, t) in enumerate(zip(names, types)):
        kind = str(t).upper()
        if not isinstance(n, str) or not (kind in ("SPHERICAL", "FIXED") or re.fullmatch(r"UJOINT_[XYZ]{2}", kind)):
            raise SpecError(f"{where}: joint_type[{i + 1}] is {t!r}; expected SPHERICAL, FIXED or UJOINT_ followed by two of X, Y, Z")
        overrides[n] = kind
    return out, list(motors), overrides


def _load_yaml(text: str, where: str) -> Any:
    try:
        import yaml  # type: ignore[import-untyped]
    except ImportError:
        raise SpecError(f"{where}: reading yaml needs pyyaml (pip install 'gasing[urdf]'), or pass the closures as a dict") from None
    try:
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise SpecError(f"{where}: not valid yaml ({str(exc).splitlines()[0]})") from None


# -- the loops ----------------------------------------------------------------------------------
@dataclass
class Item:
    """One step along a loop, in the frame reached: a constant transform, a joint motion, a sphere."""

    kind: str  # "const", "R", "P", "S"
    rotation: Mat = None
    translation: Vec = None
    axis: Vec = None  # R, P: unit axis in the current frame
    joints: tuple[tuple[str, int], ...] = ()  # (urdf joint, +1 forward / -1 backward)
    active: bool = False


@dataclass
class LoopJoint:
    """A joint of the loop as gasing sees it: R, P or S, the items that make it and the consts after it."""

    kind: str
    items: list[Item]
    names: tuple[str, ...]
    active: bool
    after: list[Item] = field(default_factory=list)  # constant transforms to the next joint
    idle_rod: bool = False  # an S whose rod's spin is idle: modelled as U across the rod


def _path_to_root(joints_by_child: Mapping[str, UJoint], link: str) -> list[UJoint]:
    out = []
    while link in joints_by_child:
        j = joints_by_child[link]
        out.append(j)
        link = j.parent
    return out


def _steps(path_down: Sequence[UJoint], motors: set[str]) -> list[Item]:
    """Items from the top body down a tree path (joints parent -> child)."""
    out: list[Item] = []
    for j in path_down:
        out.append(Item("const", rotation=j.rotation, translation=j.translation))
        if j.type == "SPHERICAL":
            out.append(Item("S", joints=((j.name, 1),)))
        elif j.type.startswith("UJOINT_"):
            for letter in j.type[-2:]:
                e = sp.Matrix([int(letter == "X"), int(letter == "Y"), int(letter == "Z")])
                out.append(Item("R", axis=e, joints=((f"{j.name}_{letter}", 1),)))
        elif j.type in ("revolute", "continuous"):
            out.append(Item("R", axis=j.axis, joints=((j.name, 1),), active=j.name in motors))
        elif j.type == "prismatic":
            out.append(Item("P", axis=j.axis, joints=((j.name, 1),), active=j.name in motors))
    return out


def _reverse(items: Sequence[Item]) -> list[Item]:
    """The same path walked the other way: inverses in reverse order."""
    out: list[Item] = []
    for it in reversed(items):
        if it.kind == "const":
            rt = it.rotation.T
            out.append(Item("const", rotation=rt, translation=_simplify(-(rt * it.translation))))
        else:
            out.append(Item(it.kind, axis=it.axis, joints=tuple((n, -s) for n, s in it.joints), active=it.active))
    return out


def _compose(items: Sequence[Item]) -> tuple[Mat, Vec]:
    r, t = sp.eye(3), sp.zeros(3, 1)
    for it in items:
        t = t + r * it.translation
        r = r * it.rotation
    return _simplify(r), _simplify(t)


def _group(items: list[Item], notes: list[str]) -> list[LoopJoint]:
    """Loop items -> loop joints: coaxial revolutes merged, three concurrent revolutes an S."""
    # split into [leading consts], joint, consts, joint, consts ...
    lead: list[Item] = []
    seq: list[LoopJoint] = []
    for it in items:
        if it.kind == "const":
            (seq[-1].after if seq else lead).append(it)
        else:
            seq.append(LoopJoint(it.kind, [it], tuple(n for n, _ in it.joints), it.active))
    # the frame of each joint's axis, at zero joint values, relative to the loop start
    def frames() -> list[tuple[Mat, Vec]]:
        r, t = _compose(lead)
        out = []
        for lj in seq:
            out.append((r, t))
            rr, tt = _compose(lj.after)
            t = t + r * tt
            r = r * rr
        return out

    # three consecutive concurrent revolutes with no link between them: a spherical joint
    fr = frames()
    i = 0
    out: list[LoopJoint] = []
    while i < len(seq):
        if i + 2 < len(seq) and all(seq[k].kind == "R" and len(seq[k].items) == 1 for k in range(i, i + 3)):
            pts = [fr[k][1] for k in range(i, i + 3)]
            axes = [fr[k][0] * seq[k].items[0].axis for k in range(i, i + 3)]
            if _zero(pts[1] - pts[0]) and _zero(pts[2] - pts[0]) and abs(float(sp.N(sp.Matrix.hstack(*axes).det()))) > 1e-6:
                if any(seq[k].active for k in range(i, i + 3)):
                    raise MechanismError(f"joints {', '.join(n for k in range(i, i + 3) for n in seq[k].names)}: "
                                         "an actuated joint inside a spherical group is not supported")
                names = tuple(n for k in range(i, i + 3) for n in seq[k].names)
                out.append(LoopJoint("S", [it for k in range(i, i + 3) for it in seq[k].items], names, False,
                                     seq[i].after + seq[i + 1].after + seq[i + 2].after))
                i += 3
                continue
        out.append(seq[i])
        i += 1
    seq = out
    changed = True
    while changed:  # merge two adjacent coaxial revolutes (the body between spins idly)
        changed = False
        fr = frames()
        for i in range(len(seq) - 1):
            a, b = seq[i], seq[i + 1]
            if a.kind == b.kind == "R" and len(a.items) == len(b.items) == 1 and not (a.active and b.active):
                (ra, ta), (rb, tb) = fr[i], fr[i + 1]
                ua, ub = ra * a.items[0].axis, rb * b.items[0].axis
                d = tb - ta
                if _zero(ua.cross(ub)) and _zero(d.cross(ua)):
                    notes.append(f"joints {', '.join(a.names)} and {', '.join(b.names)} are coaxial: one revolute "
                                 "(the body between them only spins, an idle freedom)")
                    item = a.items[0]
                    sign = 1 if _zero(ua - ub) else -1
                    merged = Item("R", axis=item.axis, joints=item.joints + tuple((n, s * sign) for n, s in b.items[0].joints),
                                  active=a.active or b.active)
                    # b's axis equals a's up to sign, and a's consts between them keep the line:
                    # the merged joint sits where a is, then a's and b's consts follow
                    seq[i : i + 2] = [LoopJoint("R", [merged], a.names + b.names, a.active or b.active, a.after + b.after)]
                    changed = True
                    break
    out = seq
    if lead:
        out[0:0] = [LoopJoint("lead", [], (), False, lead)]
    return out


def _length(square: sp.Expr, notes: list[str], what: str) -> sp.Expr:
    """The length whose square is ``square``: exact when that is a rational square, else the
    shortest decimal within 1e-12 of it (a closure's length only; the condition never uses it)."""
    square = sp.nsimplify(square)
    root = sp.sqrt(square)
    if root.is_Rational:
        return root
    value = float(sp.N(root, 30))
    near = _shortest(Fraction(value), 1e-12 * max(1.0, value))
    notes.append(f"{what}: length {value:.15g} rounded to {near} (within 1e-12)")
    return near


def _zero(v: Any) -> bool:
    return all(abs(x) < 1e-12 for x in _floats(v))


# -- building the mechanism ---------------------------------------------------------------------
class Names:
    """gasing names for URDF joint names: ``[A-Za-z][A-Za-z0-9_]*``, unique, not reserved."""

    def __init__(self) -> None:
        self.used: set[str] = set()

    def __call__(self, raw: str) -> str:
        name = re.sub(r"[^A-Za-z0-9_]", "_", raw)
        if not name or not name[0].isalpha():
            name = "j_" + name
        if name in _RESERVED or name.startswith(("cos_", "sin_", "sqrt_")) or not _NAME.match(name):
            name = "j_" + name
        base, k = name, 2
        while name in self.used:
            name = f"{base}_{k}"
            k += 1
        self.used.add(name)
        return name


class Walker:
    """Exact kinematics along loop joints: the frame reached as functions of joint variables."""

    def __init__(self, rotation: Mat, translation: Vec):
        self.r, self.t = rotation, translation

    def const(self, items: Sequence[Item]) -> None:
        for it in items:
            self.t = self.t + self.r * it.translation
            self.r = self.r * it.rotation

    def move(self, it: Item, var: sp.Symbol | None) -> None:
        """Move through a joint item by its variable (``None``: a joint at zero)."""
        if var is None:
            return
        if it.kind == "R":
            self.r = self.r * _rotation(it.axis, sp.cos(var), sp.sin(var))
        elif it.kind == "P":
            self.t = self.t + self.r * it.axis * var


def _planar(seq: Sequence[LoopJoint], start: Mat) -> sp.Matrix | None:
    """The common direction of every revolute axis (and normal to every slider), if there is one."""
    w = Walker(start, sp.zeros(3, 1))
    axes: list[list[float]] = []
    sliders: list[list[float]] = []
    exact: list[tuple[str, Any]] = []
    for lj in seq:
        if lj.kind == "S":
            return None
        for it in lj.items:
            (axes if it.kind == "R" else sliders).append(_floats(w.r * it.axis))
            exact.append((it.kind, _simplify(w.r * it.axis)))
        w.const(lj.after)
    if not axes:
        return None
    n = axes[0]
    for a in axes:
        if abs(abs(sum(x * y for x, y in zip(a, n))) - 1) > 1e-12:
            return None
    for s in sliders:
        if abs(sum(x * y for x, y in zip(s, n))) > 1e-12:
            return None
    k = max(range(3), key=lambda i: abs(n[i]))
    if abs(abs(n[k]) - 1) > 1e-12:
        return None  # planar but not along a coordinate axis: treated as spatial
    for kind, a in exact:  # exactly (numbers not snapped: within rounding only, so spatial)
        if (kind == "R" and any(a[i] != 0 for i in range(3) if i != k)) or (kind == "P" and a[k] != 0):
            return None
    # a signed permutation that takes the common axis to z
    perm = {0: [[0, 0, -1], [0, 1, 0], [1, 0, 0]], 1: [[1, 0, 0], [0, 0, -1], [0, 1, 0]], 2: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}[k]
    return sp.Matrix(perm)



@dataclass
class Built:
    """A mechanism built from one loop, with its variable table and notes."""

    mechanism: Mechanism
    variables: dict[str, tuple[tuple[str, int], ...]]
    notes: list[str]


def _leg_cut(leg: Sequence[LoopJoint], planar: bool) -> tuple[int, int] | None:
    """``(cost, s)`` for an anchored leg (joints from the base): cut between ``leg[s - 1]`` (base
    side, written with the joint values before it) and ``leg[s]`` (platform side)."""
    best: tuple[int, int] | None = None
    r = len(leg)
    for s in range(1, r):
        if any(j.kind not in ("R", "P") for j in list(leg[: s - 1]) + list(leg[s + 1 :])):
            continue
        pair = (leg[s - 1].kind, leg[s].kind)
        if not (pair in (("S", "S"), ("R", "S"), ("S", "R")) or (planar and pair == ("R", "R"))):
            continue
        used = list(leg[: s - 1]) + list(leg[s + 1 :])
        cost = len(used) + sum(len(j.items[0].joints) > 1 for j in used)
        if best is None or cost < best[0]:
            best = (cost, s)
    return best


def _choose_cut(joints: Sequence[LoopJoint], planar: bool) -> tuple[int, int, int] | None:
    """``(cost, k, s)``: the chain is ``joints[:k]``; the anchored leg, from the base, is
    ``reversed(joints[k:])``, cut between its joints ``s - 1`` (base side) and ``s`` (platform side)."""
    m = len(joints)
    best: tuple[int, int, int] | None = None
    for k in range(1, m - 1):
        if any(j.kind not in ("R", "P") for j in joints[:k]):
            continue
        leg = list(reversed(joints[k:]))
        r = len(leg)
        for s in range(1, r):
            if any(j.kind not in ("R", "P") for j in leg[: s - 1] + leg[s + 1 :]):
                continue
            pair = (leg[s - 1].kind, leg[s].kind)
            if not (pair in (("S", "S"), ("R", "S"), ("S", "R")) or (planar and pair == ("R", "R"))):
                continue
            cost = k + (s - 1) + (r - s - 1)
            # prefer variables that are single URDF joints (a merged pair's is a sum)
            used = list(joints[:k]) + leg[: s - 1] + leg[s + 1 :]
            merged = sum(len(j.items[0].joints) > 1 for j in used)
            if best is None or (cost + merged, -k) < (best[0], -best[1]):
                best = (cost + merged, k, s)
    return best


def _build(name: str, seq: list[LoopJoint], names: Names, description: str) -> Built:
    """One loop, ``C0 J1 C1 ... Jm Cm`` from the base around to it, as a pose chain ``J1 .. Jk``
    (the platform is the body after ``Ck``) and an anchored leg ``Jm .. Jk+1`` from the base."""
    notes: list[str] = []
    lead = seq[0].after if seq and seq[0].kind == "lead" else []
    joints = [lj for lj in seq if lj.kind != "lead"]
    rot = _planar([LoopJoint("lead", [], (), False, lead)] + joints, sp.eye(3))
    planar = rot is not None
    start = rot if rot is not None else sp.eye(3)
    cut = _choose_cut(joints, planar)
    if cut is None:
        kinds = "-".join(j.kind for j in joints)
        raise MechanismError(f"loop {kinds}: no supported cut (a pose chain of R/P joints and a leg closed across one "
                             "rigid link: sphere-sphere, revolute-sphere, or revolute-revolute in a plane)")
    _, k, s = cut
    return _assemble(name, lead, joints[:k], [([], list(reversed(joints[k:])), s)], planar, start, names,
                     description, notes)


def _assemble(name: str, lead: list[Item], chain_joints: Sequence[LoopJoint],
              legs_spec: Sequence[tuple[list[Item], list[LoopJoint], int]], planar: bool, start: Mat, names: Names,
              description: str, notes: list[str]) -> Built:
    """The mechanism: the pose chain ``chain_joints`` (after ``lead``) from the base to the platform,
    and per anchored leg ``(platform-side lead, joints from the base, cut s)``."""
    table: dict[str, tuple[tuple[str, int], ...]] = {}

    def var_of(lj: LoopJoint, sign: int = 1) -> sp.Symbol:
        it = lj.items[0]
        vname = names("q_" + "__".join(n for n, _ in it.joints))
        table[vname] = tuple((n, sign * sg) for n, sg in it.joints)
        return symbol(vname)

    def role(lj: LoopJoint) -> str:
        return "active" if lj.active else "passive"

    def jname(lj: LoopJoint) -> str:
        return names("_".join(lj.names))

    # -- the pose chain: translations and joints, the constant rotations carried along (acc)
    chain: list[Any] = []
    acc = start

    def consts(items: Sequence[Item]) -> None:
        nonlocal acc
        for c in items:
            v = _simplify(acc * c.translation)
            if any(x != 0 for x in v):
                chain.append(Translate(tuple(v)))
            acc = _simplify(acc * c.rotation)

    consts(lead)
    for lj in chain_joints:
        it = lj.items[0]
        axis = tuple(_simplify(acc * it.axis))
        var = var_of(lj)
        if it.kind == "R":
            chain.append(Revolute(var, axis=axis, role=role(lj), name=jname(lj)))
        else:
            chain.append(Prismatic(var, axis=axis, role=role(lj), name=jname(lj)))
        consts(lj.after)
    # true platform coordinates x -> the chain frame's: acc x; the platform's pose in the base frame
    pose = Walker(start, sp.zeros(3, 1))
    pose.const(lead)
    for lj, el in zip(chain_joints, [e for e in chain if isinstance(e, (Revolute, Prismatic))]):
        pose.move(lj.items[0], el.variable)
        pose.const(lj.after)
    to_true = acc.T

    extra: list[Variable] = []
    closures: list[Any] = []
    legs: list[Leg] = []
    for leg_lead, leg, s in legs_spec:
        out_joints: list[Joint] = []
        # base side: from the base, the loop walked backwards
        w = Walker(start, sp.zeros(3, 1))
        base_point: Vec = None
        base_axis: Vec = None
        for i in range(s):
            lj = leg[i]
            w.const(_reverse(lj.after))
            p = _simplify(w.t)
            if lj.kind == "S":
                base_point = p
                break
            u = _simplify(w.r * lj.items[0].axis)
            if i == s - 1:
                base_point, base_axis = p, u
            out_joints.append(Joint(lj.kind, jname(lj), role=role(lj), point=tuple(p) if lj.kind == "R" else None, axis=tuple(u)))
            if i < s - 1:
                var = var_of(lj)
                extra.append(Variable(var, "angle" if lj.kind == "R" else "length"))
                w.r = w.r * _rotation(lj.items[0].axis, sp.cos(var), -sp.sin(var)) if lj.kind == "R" else w.r
                if lj.kind == "P":
                    w.t = w.t - w.r * lj.items[0].axis * var
        # platform side: from the platform, the loop walked forwards (true platform coordinates)
        pw = Walker(acc, sp.zeros(3, 1))
        pw.const(leg_lead)
        plat: list[Joint] = []
        plat_point: Vec = None
        plat_axis: Vec = None
        for i in range(len(leg) - 1, s - 1, -1):
            lj = leg[i]
            p = _simplify(pw.t)
            if lj.kind == "S":
                plat.append(Joint("S", jname(lj), point=tuple(p), frame="platform"))
                plat_point = p
            else:
                u = _simplify(pw.r * lj.items[0].axis)
                plat.append(Joint(lj.kind, jname(lj), role=role(lj), point=tuple(p) if lj.kind == "R" else None,
                                  axis=tuple(u), frame="platform"))
                if i == s:
                    plat_point, plat_axis = p, u
                else:
                    var = var_of(lj)
                    extra.append(Variable(var, "angle" if lj.kind == "R" else "length"))
                    pw.move(lj.items[0], var)
            pw.const(lj.after)
        # the rigid link across the cut: leg[s] --(leg[s].after)--> leg[s-1], at zero joint values
        link_r, link_t = _compose(leg[s].after)
        pair = (leg[s - 1].kind, leg[s].kind)
        label = f"{name}: link {'/'.join(leg[s].names)} - {'/'.join(leg[s - 1].names)}"
        base_joint: Joint | None = None
        anchors: dict[str, Any] = {}
        if pair == ("S", "S"):
            length = _length(_simplify(link_t.T * link_t)[0], notes, label)
            closures.append(Distance(label, tuple(base_point), tuple(plat_point), length))
            d = _floats(link_t)
            k_min = min(range(3), key=lambda i: abs(d[i]))
            ax1 = Cross(LEG, (int(k_min == 0), int(k_min == 1), int(k_min == 2)))
            base_joint = Joint("U", jname(leg[s - 1]), point=tuple(base_point), axes=(ax1, Cross(LEG, ax1)))
            anchors = {"base_anchor": tuple(base_point), "platform_anchor": tuple(plat_point)}
            notes.append(f"the rod {'/'.join(leg[s].names)} - {'/'.join(leg[s - 1].names)} spins idly about itself: "
                         "its first sphere is a universal joint across the rod")
        elif pair == ("S", "R"):
            # a sphere on the base side, a revolute on the platform side: the centre stays in the
            # plane normal to the revolute's axis, at its distance from it (expressions: the plane
            # moves with the platform)
            a = leg[s].items[0].axis
            h = _simplify(link_t.T * a)[0]
            r2 = _simplify(link_t.T * link_t)[0] - h**2
            point = pose.t + pose.r * (to_true * plat_point)
            axis = pose.r * (to_true * plat_axis)
            rel = base_point - point
            closures.append((label + " (plane)", sp.expand((rel.T * axis)[0] - h)))
            off = rel - h * axis
            closures.append((label, sp.expand((off.T * off)[0] - r2)))
        elif pair[0] in ("R",) and pair[1] == "S":
            u_local = link_r * leg[s - 1].items[0].axis
            h = _simplify(-(link_t.T * u_local))[0]
            r2 = _simplify(link_t.T * link_t)[0] - h**2
            foot = tuple(_simplify(base_point + h * base_axis))
            closures.append(Plane(label + " (plane)", foot, tuple(plat_point), tuple(base_axis)))
            closures.append(Distance(label, foot, tuple(plat_point), _length(r2, notes, label)))
        else:  # two parallel revolutes in a plane
            length = _length(_simplify(link_t.T * link_t)[0], notes, label)
            closures.append(Distance(label, tuple(base_point), tuple(plat_point), length))
        if base_joint is not None:
            out_joints.append(base_joint)
        elif pair[0] == "S":
            out_joints.append(Joint("S", jname(leg[s - 1]), point=tuple(base_point)))
        out_joints.extend(reversed(plat))
        legs.append(Leg(names("leg_" + "_".join(leg[0].names)), tuple(out_joints), **anchors))
    mech = Mechanism(
        name=name,
        chain=tuple(chain),
        legs=tuple(legs),
        chain_leg=names("chain_" + "_".join(chain_joints[0].names)),
        subspace="planar" if planar else "spatial",
        closures=tuple(closures),
        extra_variables=tuple(extra),
        description=description,
    )
    return Built(mech, table, notes)


# -- the graph: loops, groups, the mechanisms ---------------------------------------------------
def _frame_link(frame: str, joints: Mapping[str, UJoint], links: set[str], where: str) -> str:
    if frame in joints:
        return joints[frame].child
    if frame in links:
        return frame
    raise SpecError(f"{where}: frame {frame!r} is neither a link nor a joint of the URDF")


def build(robot: str, joints: dict[str, UJoint], root: str, numbers: Numbers, pairs: Sequence[tuple[str, str, str]],
          motors: Sequence[str], scale: float, source: str) -> UrdfImport:
    """The mechanisms of a parsed URDF and its closures."""
    by_child = {j.child: j for j in joints.values()}
    links = {j.parent for j in joints.values()} | {j.child for j in joints.values()} | {root}
    unknown = [m for m in motors if m not in joints]
    if unknown:
        raise SpecError(f"{source}: name_mot lists {', '.join(map(repr, unknown[:5]))}, not joints of the URDF")
    motor_set = set(motors)
    depth = {link: len(_path_to_root(by_child, link)) for link in links}
    loops = []
    for i, (fa, fb, kind) in enumerate(pairs):
        a = _frame_link(fa, joints, links, f"closures[{i + 1}]")
        b = _frame_link(fb, joints, links, f"closures[{i + 1}]")
        up_a, up_b = _path_to_root(by_child, a), _path_to_root(by_child, b)
        common = {j.name for j in up_a} & {j.name for j in up_b}
        pa = [j for j in up_a if j.name not in common]
        pb = [j for j in up_b if j.name not in common]
        top = pa[-1].parent if pa else (pb[-1].parent if pb else a)
        loops.append((fa, fb, kind, list(reversed(pa)), list(reversed(pb)), top))
    # loops sharing a joint are one group (union-find over the loops)
    parent = list(range(len(loops)))

    def find(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    owner: dict[str, int] = {}
    for i, lp in enumerate(loops):
        for j in lp[3] + lp[4]:
            if j.type == "fixed":
                continue
            if j.name in owner:
                parent[find(i)] = find(owner[j.name])
            else:
                owner[j.name] = i
    groups: dict[int, list[int]] = {}
    for i in range(len(loops)):
        groups.setdefault(find(i), []).append(i)
    names = Names()
    mechanisms: list[ImportedMechanism] = []
    refused: list[tuple[str, str]] = []
    in_loops: set[str] = set()
    for gi, members in enumerate(sorted(groups.values())):
        gjoints = sorted({j.name for i in members for j in loops[i][3] + loops[i][4]})
        in_loops |= set(gjoints)
        gname = _group_name(robot, [loops[i] for i in members], gi, len(groups))
        try:
            imp = _import_group(gname, [loops[i] for i in members], joints, motor_set, names, robot, depth)
        except MechanismError as exc:
            refused.append((gname, str(exc)))
            continue
        mechanisms.append(imp)
    dropped = tuple(sorted(n for n, j in joints.items() if n not in in_loops and j.type != "fixed"))
    return UrdfImport(robot, tuple(mechanisms), tuple(refused), dropped, tuple(numbers.snaps), numbers.tol, float(scale))


def _group_name(robot: str, loops: Sequence[Any], index: int, count: int) -> str:
    base = re.sub(r"[^A-Za-z0-9_]", "_", robot) or "robot"
    if not base[0].isalpha():
        base = "r_" + base
    if count == 1:
        return base
    first = re.sub(r"[^A-Za-z0-9_]", "_", loops[0][0])
    return f"{base}_{first}"


def _import_group(gname: str, loops: Sequence[Any], joints: Mapping[str, UJoint], motors: set[str], names: Names,
                  robot: str, depth: Mapping[str, int]) -> ImportedMechanism:
    """One group of loops sharing joints -> one mechanism (single loops only, for now)."""
    members = [j for lp in loops for j in lp[3] + lp[4]]
    for j in members:
        if j.mimic:
            raise MechanismError(f"joint {j.name!r} is a mimic joint (a coupling of two joint values): not supported")
        if j.type in REFUSED:
            raise MechanismError(f"joint {j.name!r}: {REFUSED[j.type]}")
    if len(loops) > 1:
        return _import_multi(gname, loops, joints, motors, names, robot, depth)
    fa, fb, kind, pa, pb, top = loops[0]
    actuated = tuple(sorted(j.name for j in members if j.name in motors))
    if not actuated:
        raise MechanismError(f"loop {fa}={fb}: no actuated joint in it (name_mot)")
    errors = []
    for first, second in ((pa, pb), (pb, pa)):
        items = _steps(first, motors)
        if kind == "3d":
            items.append(Item("S", joints=((f"{fa}={fb}", 1),)))
        items += _reverse(_steps(second, motors))
        notes: list[str] = []
        try:
            seq = _group(items, notes)
            built = _build(gname, seq, names, f"imported from the URDF robot {robot!r}: closure {fa} = {fb} ({kind})")
        except MechanismError as exc:
            errors.append(str(exc))
            continue
        return ImportedMechanism(gname, built.mechanism, tuple(sorted(j.name for j in members)), actuated,
                                 ((fa, fb, kind),), built.variables, tuple(notes + built.notes))
    raise MechanismError(errors[-1])


def _import_multi(gname: str, loops: Sequence[Any], joints: Mapping[str, UJoint], motors: set[str], names: Names,
                  robot: str, depth: Mapping[str, int]) -> ImportedMechanism:
    """Several closures sharing joints: a parallel mechanism when the loops meet in one body
    (the platform) and every path between it and the base (the legs) is a serial chain."""
    members = {j.name: j for lp in loops for j in lp[3] + lp[4]}
    edges: list[tuple[str, str, Any]] = [(j.parent, j.child, j) for j in members.values()]
    for fa, fb, kind, pa, pb, top in loops:
        a = pa[-1].child if pa else top
        b = pb[-1].child if pb else top
        edges.append((a, b, (fa, fb, kind)))
    adjacent: dict[str, list[int]] = {}
    for i, (u, v, _) in enumerate(edges):
        adjacent.setdefault(u, []).append(i)
        adjacent.setdefault(v, []).append(i)
    base = min((lp[5] for lp in loops), key=lambda n: depth.get(n, 0))
    branch = sorted(n for n, es in adjacent.items() if len(es) >= 3 and n != base)
    where = f"{len(loops)} closures ({', '.join(lp[0] + '=' + lp[1] for lp in loops)})"
    if len(branch) != 1 or len(adjacent.get(base, ())) != len(adjacent[branch[0]]):
        bodies = ", ".join(branch[:4]) or "none"
        try:
            return _import_parallelograms(gname, loops, joints, motors, names, robot, depth, where)
        except MechanismError as exc:
            raise MechanismError(f"coupled loops (bodies {bodies} join them besides the base {base!r}): {exc}") from None
    platform = branch[0]
    arcs: list[list[Item]] = []  # from the platform to the base
    for e0 in adjacent[platform]:
        items: list[Item] = []
        node, edge = platform, e0
        while True:
            u, v, what = edges[edge]
            nxt = v if u == node else u
            if isinstance(what, UJoint):
                step = _steps([what], motors)
                items += step if what.parent == node else _reverse(step)
            elif what[2] == "3d":
                items.append(Item("S", joints=((f"{what[0]}={what[1]}", 1),)))
            node = nxt
            if node == base:
                break
            if node == platform or len(adjacent[node]) != 2:
                raise MechanismError(f"{where}: the path from {platform!r} meets {node!r}: not a serial leg")
            edge = next(i for i in adjacent[node] if i != edge)
        arcs.append(items)
    notes: list[str] = [f"platform {platform!r}, base {base!r}, {len(arcs)} legs"]
    grouped = []
    for items in arcs:
        seq = _group(items, notes)
        lead = seq[0].after if seq and seq[0].kind == "lead" else []
        grouped.append((lead, [lj for lj in seq if lj.kind != "lead"], items))
    # planar when every leg's revolute axes are parallel to one coordinate axis
    rots = []
    for _, _, items in grouped:
        seq = _group(_reverse(items), [])
        lead = seq[0].after if seq and seq[0].kind == "lead" else []
        rots.append(_planar([LoopJoint("lead", [], (), False, lead)] + [lj for lj in seq if lj.kind != "lead"], sp.eye(3)))
    planar = all(r is not None for r in rots) and all(r == rots[0] for r in rots)
    start = rots[0] if planar else sp.eye(3)
    best = None
    uncut: list[str] = []  # legs (their joint kinds from the base) without a supported cut
    for c, (_, cj, _items) in enumerate(grouped):
        if any(j.kind not in ("R", "P") for j in cj):
            continue
        cuts = []
        for o, (lead_o, oj, _) in enumerate(grouped):
            if o == c:
                continue
            cut = _leg_cut(list(reversed(oj)), planar)
            if cut is None:
                uncut.append("-".join(j.kind for j in reversed(oj)))
                break
            cuts.append((lead_o, list(reversed(oj)), cut[1], cut[0]))
        else:
            cost = len(cj) + sum(x[3] for x in cuts)
            if best is None or cost < best[0]:
                best = (cost, c, cuts)
    if best is None:
        if not uncut:
            kinds = ", ".join("-".join(j.kind for j in reversed(g[1])) for g in grouped)
            if all(_is_sps(items) for _, _, items in grouped):  # every leg S-P-S: the platform's pose is free
                return _import_free_pose(gname, grouped, platform, base, members, joints, motors, names, robot,
                                         where, notes, loops)
            raise MechanismError(f"{where}: no leg of revolute/prismatic joints only for the pose chain, and not "
                                 f"every leg S-P-S for a free pose (legs {kinds} from the base): not supported")
        raise MechanismError(f"{where}: leg {sorted(set(uncut))[0]} (from the base) has no supported cut (sphere-sphere, "
                             "revolute-sphere, revolute-revolute in a plane): not supported")
    _, c, cuts = best
    chain_seq = _group(_reverse(grouped[c][2]), notes)
    chain_lead = chain_seq[0].after if chain_seq and chain_seq[0].kind == "lead" else []
    chain_joints = [lj for lj in chain_seq if lj.kind != "lead"]
    actuated = tuple(sorted(n for n in members if n in motors))
    if not actuated:
        raise MechanismError(f"{where}: no actuated joint in them (name_mot)")
    built = _assemble(gname, chain_lead, chain_joints, [(lead, leg, s) for lead, leg, s, _ in cuts], planar, start,
                      names, f"imported from the URDF robot {robot!r}: {where}", notes)
    return ImportedMechanism(gname, built.mechanism, tuple(sorted(members)), actuated,
                             tuple((lp[0], lp[1], lp[2]) for lp in loops), built.variables, tuple(built.notes))


# -- S-P-S legs: the platform's pose is free ---------------------------------------------------
def _is_sps(items: list[Item]) -> bool:
    """Whether the leg (its items from the platform to the base) is sphere, prismatic, sphere."""
    seq = [lj for lj in _group(_reverse(items), []) if lj.kind != "lead"]
    return [lj.kind for lj in seq] == ["S", "P", "S"]


@dataclass(frozen=True)
class PoseCoordinate:
    """One coordinate of a free 6-dof pose, computed from URDF joint values: the platform link's
    frame in the base link's frame (both moved by the joints on their tree paths from the root),
    ``x``, ``y``, ``z`` its origin and ``psi``, ``theta``, ``phi`` its rotation
    ``Rz(psi) Ry(theta) Rx(phi)`` (the chain's order; ``theta`` in [-pi/2, pi/2])."""

    base_path: tuple[tuple[str, tuple[float, ...], tuple[float, ...], tuple[float, ...], str], ...]
    platform_path: tuple[tuple[str, tuple[float, ...], tuple[float, ...], tuple[float, ...], str], ...]
    which: str  # "x", "y", "z", "psi", "theta", "phi"

    def frame(self, joint_values: Mapping[str, float]) -> tuple[Any, Any]:
        """The platform link's rotation and origin in the base link's frame."""
        rb, tb = _walk(self.base_path, joint_values)
        rp, tp = _walk(self.platform_path, joint_values)
        return rb.T @ rp, rb.T @ (tp - tb)

    def value(self, joint_values: Mapping[str, float]) -> float:
        import numpy as np

        r, t = self.frame(joint_values)
        if self.which in ("x", "y", "z"):
            return float(t["xyz".index(self.which)])
        if self.which == "theta":
            return float(np.arcsin(np.clip(-r[2, 0], -1.0, 1.0)))
        if self.which == "psi":
            return float(np.arctan2(r[1, 0], r[0, 0]))
        return float(np.arctan2(r[2, 1], r[2, 2]))


def _walk(path: Sequence[tuple[str, tuple[float, ...], tuple[float, ...], tuple[float, ...], str]],
          joint_values: Mapping[str, float]) -> tuple[Any, Any]:
    """A link's frame from the root: the joints of its tree path (name, R, t, axis, type) at ``joint_values``."""
    import numpy as np

    r, t = np.eye(3), np.zeros(3)
    for name, rot, trans, axis, kind in path:
        t = t + r @ np.array(trans)
        r = r @ np.array(rot).reshape(3, 3)
        q = float(joint_values.get(name, 0.0))
        if kind == "P":
            t = t + r @ (np.array(axis) * q)
        elif kind == "R":
            a = np.array(axis)
            k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
            r = r @ (np.cos(q) * np.eye(3) + np.sin(q) * k + (1 - np.cos(q)) * np.outer(a, a))
    return r, t


def _tree_path(joints: Mapping[str, UJoint], link: str) -> tuple[tuple[str, tuple[float, ...], tuple[float, ...],
                                                                         tuple[float, ...], str], ...]:
    by_child = {j.child: j for j in joints.values()}
    out = []
    for j in reversed(_path_to_root(by_child, link)):
        kind = "R" if j.type in ("revolute", "continuous") else ("P" if j.type == "prismatic" else "const")
        out.append((j.name, tuple(_floats(j.rotation)), tuple(_floats(j.translation)), tuple(_floats(j.axis)), kind))
    return tuple(out)


def _import_free_pose(gname: str, grouped: Sequence[tuple[list[Item], list[LoopJoint], list[Item]]], platform: str,
                      base: str, members: Mapping[str, UJoint], joints: Mapping[str, UJoint], motors: set[str],
                      names: Names, robot: str, where: str, notes: list[str], loops: Sequence[Any]) -> ImportedMechanism:
    """Legs that are all sphere - prismatic - sphere (a Gough-Stewart platform): the platform's pose
    is free (x, y, z, then Rz(psi) Ry(theta) Rx(phi) of the platform link's frame in the base
    link's), and each leg is U-P-S along the line of its two centres: the rod's spin about
    itself is idle, so its first sphere is a universal joint across the rod (the U's axes are
    LEG x e and LEG x (LEG x e), e the coordinate axis least along the leg at the zero pose),
    and its slider is along the leg (``LEG``): no leg variable, no closure."""
    legs: list[Leg] = []
    for lead_p, _, items in grouped:
        seq = _group(_reverse(items), [])
        lead_b = seq[0].after if seq and seq[0].kind == "lead" else []
        s_b, slider, s_p = [lj for lj in seq if lj.kind != "lead"]
        w = Walker(sp.eye(3), sp.zeros(3, 1))
        w.const(lead_b)
        b_pt = _simplify(w.t)
        w.const(s_b.after)
        u = _simplify(w.r * slider.items[0].axis)
        w.const(slider.after)
        c_pt = _simplify(w.t)  # the platform-side centre at the zero pose, in the base frame
        label = f"leg {'/'.join(s_b.names)} - {'/'.join(slider.names)} - {'/'.join(s_p.names)}"
        d = _floats(c_pt - b_pt)
        size = math.sqrt(sum(x * x for x in d))
        if size < 1e-9 or any(abs(x) > 1e-9 * size for x in _floats((c_pt - b_pt).cross(u))):
            raise MechanismError(f"{where}: {label}: the slider is not along the line of the two sphere centres: "
                                 "not supported")
        if not slider.active:
            raise MechanismError(f"{where}: {label}: its slider is not actuated (an S-P-S leg without a drive "
                                 "constrains nothing): not supported")
        p_pt = _compose(lead_p)[1]  # the platform-side centre in the platform's frame
        uf = _floats(u)
        k_min = min(range(3), key=lambda i: abs(uf[i]))
        ax1 = Cross(LEG, (int(k_min == 0), int(k_min == 1), int(k_min == 2)))
        legs.append(Leg(names("leg_" + "_".join(slider.names)), (
            Joint("U", names("_".join(s_b.names)), point=tuple(b_pt), axes=(ax1, Cross(LEG, ax1))),
            Joint("P", names("_".join(slider.names)), role="active", axis=LEG),
            Joint("S", names("_".join(s_p.names)), point=tuple(p_pt), frame="platform")),
            base_anchor=tuple(b_pt), platform_anchor=tuple(p_pt)))
        notes.append(f"{label}: U-P-S along the leg (the rod spins idly about itself: its first sphere is a "
                     "universal joint across the rod)")
    coords = ("x", "y", "z", "psi", "theta", "phi")
    var = {c: symbol(names(f"{c}_{platform}")) for c in coords}
    chain = (Translate(axis=(1, 0, 0), variable=var["x"]), Translate(axis=(0, 1, 0), variable=var["y"]),
             Translate(axis=(0, 0, 1), variable=var["z"]), Rotate((0, 0, 1), variable=var["psi"]),
             Rotate((0, 1, 0), variable=var["theta"]), Rotate((1, 0, 0), variable=var["phi"]))
    notes.insert(0, f"platform {platform!r} on {len(legs)} S-P-S legs from the base {base!r}: a free pose "
                    f"(its frame's origin {', '.join(str(var[c]) for c in coords[:3])}, then "
                    f"Rz({var['psi']}) Ry({var['theta']}) Rx({var['phi']}))")
    mech = Mechanism(name=gname, chain=chain, legs=tuple(legs), subspace="spatial",
                     description=f"imported from the URDF robot {robot!r}: {where}, S-P-S legs, free pose")
    base_path, plat_path = _tree_path(joints, base), _tree_path(joints, platform)
    coordinates = {str(var[c]): PoseCoordinate(base_path, plat_path, c) for c in coords}
    return ImportedMechanism(gname, mech, tuple(sorted(members)), tuple(sorted(n for n in members if n in motors)),
                             tuple((lp[0], lp[1], lp[2]) for lp in loops), {}, tuple(notes), coordinates)


# -- coupled planar loops: parallelograms as circular translations ------------------------------
@dataclass(frozen=True)
class PlanarPoint:
    """A point of a link moved by the URDF joints on the tree path to it, projected on one
    in-plane coordinate (a platform coordinate of a free pose, computed from joint values)."""

    path: tuple[tuple[str, tuple[float, ...], tuple[float, ...], tuple[float, ...], str], ...]  # (joint, R, t, axis, type)
    point: tuple[float, ...]
    row: tuple[float, ...]

    def value(self, joint_values: Mapping[str, float]) -> float:
        import numpy as np

        r, t = np.eye(3), np.zeros(3)
        for name, rot, trans, axis, kind in self.path:
            t = t + r @ np.array(trans)
            r = r @ np.array(rot).reshape(3, 3)
            q = float(joint_values.get(name, 0.0))
            if kind == "P":
                t = t + r @ (np.array(axis) * q)
            elif kind == "R":
                a = np.array(axis)
                k = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
                r = r @ (np.cos(q) * np.eye(3) + np.sin(q) * k + (1 - np.cos(q)) * np.outer(a, a))
        return float(np.array(self.row) @ (t + r @ np.array(self.point)))


class _Bodies:
    """The links of a loop group joined into rigid bodies (fixed joints, 6d closures), each link's
    frame in its body's frame, and the revolutes as hinges between bodies."""

    def __init__(self, members: Mapping[str, UJoint], loops: Sequence[Any], joints: Mapping[str, UJoint], where: str):
        links: set[str] = set()
        for j in members.values():
            links |= {j.parent, j.child}
        adj: dict[str, list[tuple[str, Mat, Vec]]] = {n: [] for n in links}
        for j in members.values():
            if j.type == "fixed":
                rt = j.rotation.T
                adj[j.parent].append((j.child, j.rotation, j.translation))
                adj[j.child].append((j.parent, rt, _simplify(-(rt * j.translation))))
        for fa, fb, kind, pa, pb, top in loops:
            a = pa[-1].child if pa else top
            b = pb[-1].child if pb else top
            if kind != "6d":
                raise MechanismError(f"{where}: closure {fa}={fb} is 3d: a sphere in coupled planar loops is not supported")
            for x in (fa, fb):
                if x not in joints and x not in links:
                    raise MechanismError(f"{where}: closure frame {x!r} is not a link of the group")
            adj.setdefault(a, []).append((b, sp.eye(3), sp.zeros(3, 1)))
            adj.setdefault(b, []).append((a, sp.eye(3), sp.zeros(3, 1)))
        self.body: dict[str, str] = {}
        self.frame: dict[str, tuple[Mat, Vec]] = {}
        for start in sorted(adj):
            if start in self.body:
                continue
            self.body[start], self.frame[start] = start, (sp.eye(3), sp.zeros(3, 1))
            todo = [start]
            while todo:
                u = todo.pop()
                ru, tu = self.frame[u]
                for v, r, t in adj[u]:
                    if v not in self.body:
                        self.body[v] = start
                        self.frame[v] = (_simplify(ru * r), _simplify(tu + ru * t))
                        todo.append(v)
        # hinges: (joint, parent body, child body, point and axis in each)
        self.hinges: list[tuple[str, str, str, tuple[Vec, Vec], tuple[Vec, Vec]]] = []
        for j in sorted(members.values(), key=lambda j: j.name):
            if j.type == "fixed":
                continue
            if j.type not in ("revolute", "continuous"):
                raise MechanismError(f"{where}: joint {j.name!r} ({j.type}) in coupled loops (only revolutes there): not supported")
            rp, tp = self.frame[j.parent]
            rc, tc = self.frame[j.child]
            self.hinges.append((j.name, self.body[j.parent], self.body[j.child],
                                (_simplify(tp + rp * j.translation), _simplify(rp * j.rotation * j.axis)),
                                (tc, _simplify(rc * j.axis))))


def _coaxial(a: tuple[Vec, Vec], b: tuple[Vec, Vec]) -> bool:
    (p, u), (q, w) = a, b
    return _zero(u.cross(w)) and _zero((q - p).cross(u))


def _import_parallelograms(gname: str, loops: Sequence[Any], joints: Mapping[str, UJoint], motors: set[str],
                           names: Names, robot: str, depth: Mapping[str, int], where: str) -> ImportedMechanism:
    """Coupled loops of a planar group whose coupling is parallelograms (a planar Delta).

    A parallelogram four-bar (two opposite bodies B0, B2 joined by two rods of equal length whose
    pins on B0 and on B2 are equally far apart) keeps B2's orientation that of B0 on its
    parallelogram branch: B2 moves on a circular translation, a Pi joint whose coordinate is the
    crank's angle. The follower rod (the one whose two pins carry no other body) is dropped; the
    bodies locked to the base's orientation through such parallelograms are the candidates for
    the platform, which is the one farthest from the base along them. The platform then only
    translates: its pose is free (x, y), every leg is anchored, and

    * a leg of two free bodies (R-R-R) is the usual crank, with the distance closure across its
      second body;
    * a leg of two cranks of parallelograms (Pi-Pi) has the twists n x (C - A) (the first crank,
      pivot A, tip C) and n x (P - C) (the second, to the platform pin P) -- both translations,
      the twists the leg's revolutes leave once its end keeps its orientation. Where
      sin(d_k) = 0, d_k the angle between the crank k and the side of B0 it turns against,
      parallelogram k is flat and, the drives locked, the leg's closed chain gains a rotation
      (the dyad of the follower and B2 is stretched): those flat configurations are singular.
      The Pi model cannot see them (its twists stay independent there), so they are the
      import's internal singular sets (``internal``), beside the condition, not factors of it:
      writing the passive twist times sin(d1) sin(d2) would put them in Eq. (15) as axis-length
      leg factors, but the numeric verdict (``Analysis.evaluate``, unit screws) would not see
      them, and the condition and the verdict would disagree.
    """
    members = {j.name: j for lp in loops for j in lp[3] + lp[4]}
    bodies = _Bodies(members, loops, joints, where)
    base = bodies.body[min((lp[5] for lp in loops), key=lambda n: depth.get(n, 0))]
    # every hinge axis of a body parallel: a planar linkage
    for name, p, c, hp, hc in bodies.hinges:
        for b, h in ((p, hp), (c, hc)):
            for name2, p2, c2, hp2, hc2 in bodies.hinges:
                h2 = hp2 if p2 == b else (hc2 if c2 == b else None)
                if h2 is not None and not _zero(h[1].cross(h2[1])):
                    raise MechanismError(f"{where}: coupled loops that are not planar (joints {name}, {name2}): not supported")
    # pins: hinges coaxial on a body are one pin; a pin joins every body on it
    keys = [(b, i) for i, (_, p, c, _, _) in enumerate(bodies.hinges) for b in (p, c)]
    up = {k: k for k in keys}

    def find(k: Any) -> Any:
        while up[k] != k:
            up[k] = up[up[k]]
            k = up[k]
        return k

    line = {}
    for i, (_, p, c, hp, hc) in enumerate(bodies.hinges):
        line[(p, i)], line[(c, i)] = hp, hc
        up[find((p, i))] = find((c, i))
    for k1 in keys:
        for k2 in keys:
            if k1 < k2 and k1[0] == k2[0] and _coaxial(line[k1], line[k2]):
                up[find(k1)] = find(k2)
    pins: dict[Any, dict[str, tuple[Vec, Vec]]] = {}
    for k in keys:
        pins.setdefault(find(k), {}).setdefault(k[0], line[k])
    pin_ids = {k: i for i, k in enumerate(sorted(pins, key=lambda k: (k[1], k[0])))}
    pin = {pin_ids[k]: v for k, v in pins.items()}  # pin -> {body: (point, axis) in the body's frame}
    on: dict[str, set[int]] = {}
    for q, bs in pin.items():
        for b in bs:
            on.setdefault(b, set()).add(q)

    def dist2(b: str, q1: int, q2: int) -> sp.Expr:
        (p1, u), (p2, _) = pin[q1][b], pin[q2][b]
        d = p2 - p1
        return sp.nsimplify(sp.expand((d.T * d)[0] - (d.T * u)[0] ** 2))

    def close(a: sp.Expr, b: sp.Expr) -> bool:
        return abs(float(a - b)) <= 1e-9 * max(1.0, abs(float(a)), abs(float(b)))

    # parallelograms: rods r1 (pins q01 on B0, q12 on B2) and r3 (q30 on B0, q23 on B2)
    rods = sorted(b for b, qs in on.items() if len(qs) == 2 and b != base)
    found: list[dict[str, Any]] = []
    for i, r1 in enumerate(rods):
        for r3 in rods[i + 1 :]:
            for q01 in sorted(on[r1]):
                q12 = next(q for q in on[r1] if q != q01)
                for q30 in sorted(on[r3]):
                    q23 = next(q for q in on[r3] if q != q30)
                    if len({q01, q12, q30, q23}) < 4:
                        continue
                    for b0 in sorted(set(pin[q01]) & set(pin[q30]) - {r1, r3}):
                        for b2 in sorted(set(pin[q12]) & set(pin[q23]) - {r1, r3, b0}):
                            if not (close(dist2(r1, q01, q12), dist2(r3, q30, q23))
                                    and close(dist2(b0, q01, q30), dist2(b2, q12, q23))
                                    and float(dist2(b0, q01, q30)) > 0 and float(dist2(r1, q01, q12)) > 0):
                                continue
                            if all(f["rods"] != (r1, r3) for f in found):
                                found.append({"rods": (r1, r3), "pins": (q01, q12, q23, q30), "b0": b0, "b2": b2})
    if not found:
        raise MechanismError(f"{where}: coupled loops without a parallelogram between them: not supported")

    paras = []
    for f in found:
        r1, r3 = f["rods"]
        q01, q12, q23, q30 = f["pins"]

        def plain(rod: str) -> bool:  # its pins join it to one other body each (bodies that only spin aside)
            return all(sum(len(on[b]) >= 2 for b in pin[q]) == 2 for q in on[rod]) and not any(
                n in motors for n, p, c, _, _ in bodies.hinges if rod in (p, c))

        if plain(r3) and not plain(r1):
            crank, follower, ends = r1, r3, (q01, q12)
        elif plain(r1) and not plain(r3):
            crank, follower, ends = r3, r1, (q30, q23)
        elif plain(r3):
            crank, follower, ends = r1, r3, (q01, q12)
        else:
            raise MechanismError(f"{where}: parallelogram {r1}/{r3}: both rods carry other bodies (no follower to drop): "
                                 "not supported")
        side0 = (q01, q30) if crank == r1 else (q30, q01)  # B0's side from the crank's pivot
        side2 = (q12, q23) if crank == r1 else (q23, q12)
        paras.append({"crank": crank, "follower": follower, "b0": f["b0"], "b2": f["b2"], "ends": ends,
                      "side0": side0, "side2": side2})
    # one parallelogram per follower (the same four-bar is found from both rods at most once here)
    followers = {para["follower"] for para in paras}
    if len(followers) != len(paras) or any(para["crank"] in followers for para in paras):
        raise MechanismError(f"{where}: parallelograms sharing a rod: not supported")
    # bodies locked to the base's orientation, as a tree from the base
    locked = {base: 0}
    parent_para: dict[str, dict[str, Any]] = {}
    grew = True
    while grew:
        grew = False
        for para in paras:
            for a, b in ((para["b0"], para["b2"]), (para["b2"], para["b0"])):
                if a in locked and b not in locked:
                    locked[b] = locked[a] + 1
                    parent_para[b] = para if a == para["b0"] else dict(
                        para, b0=para["b2"], b2=para["b0"], side0=para["side2"], side2=para["side0"],
                        ends=para["ends"][::-1])
                    grew = True
    if len(locked) != len(paras) + 1:
        raise MechanismError(f"{where}: a parallelogram not locked to the base's orientation: not supported")
    deepest = max(locked.values())
    tops = sorted(b for b, d in locked.items() if d == deepest)
    if deepest == 0 or len(tops) != 1:
        raise MechanismError(f"{where}: the parallelograms lock {len(tops)} bodies equally far from the base: no platform")
    platform = tops[0]
    # the legs: paths base -> platform through pins and bodies that are neither locked nor followers
    free_bodies = {b for b in on if b not in locked and b not in followers}
    legs_found: list[list[Any]] = []

    def walk(path: list[Any], seen: set[str]) -> None:
        body = path[-1]
        for q in sorted(on[body]):
            if q in path[1::2]:
                continue
            for nb in sorted(pin[q]):
                if nb == body or nb in seen:
                    continue
                if nb == platform:
                    legs_found.append(path + [q, nb])
                elif nb in free_bodies:
                    walk(path + [q, nb], seen | {nb})

    walk([base], {base})
    used = [b for leg in legs_found for b in leg[2:-1:2]]
    spinning = {b for b in free_bodies if len(on[b]) < 2}  # bodies on one pin only spin (an idle freedom)
    if len(used) != len(set(used)) or set(used) != free_bodies - spinning or len(legs_found) < 2:
        raise MechanismError(f"{where}: after the parallelograms, not a platform ({platform!r}) on disjoint serial legs: "
                             "not supported")
    cranks = {para["crank"]: para for para in parent_para.values()}
    # exact planar geometry in the base's frame: a signed permutation taking the axis to z
    n_base = pin[next(iter(on[base]))][base][1]
    nf = _floats(n_base)
    ax = max(range(3), key=lambda i: abs(nf[i]))
    if abs(abs(nf[ax]) - 1) > 1e-12 or any(n_base[i] != 0 for i in range(3) if i != ax):
        raise MechanismError(f"{where}: planar coupled loops whose axis is not a coordinate axis of {base!r}: not supported")
    perm = sp.Matrix({0: [[0, 0, -1], [0, 1, 0], [1, 0, 0]], 1: [[1, 0, 0], [0, 0, -1], [0, 1, 0]],
                      2: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}[ax])

    def flat(v: Vec) -> Vec:
        w = _simplify(perm * v)
        return sp.Matrix([w[0], w[1], 0])

    def cross_z(a: Vec, b: Vec) -> sp.Expr:
        return sp.expand(a[0] * b[1] - a[1] * b[0])

    def perp(a: Vec) -> Vec:  # z x a
        return sp.Matrix([-a[1], a[0], 0])

    notes = [f"platform {platform!r} (its orientation locked to the base's by {len(paras)} parallelogram(s)), "
             f"base {base!r}, {len(legs_found)} legs"]
    for para in paras:
        notes.append(f"parallelogram {para['b0']}/{para['crank']}/{para['b2']}/{para['follower']}: a circular translation (Pi) "
                     f"driven by the crank {para['crank']!r}; the follower {para['follower']!r} is dropped; its flat configurations are "
                     "leg factors (only its parallelogram branch is modelled)")

    def direct(q: int, a: str, b: str) -> tuple[UJoint, int]:
        """The URDF joint that hinges body ``b`` to body ``a`` at pin ``q``, and +1 when a is its parent's body."""
        for i, (n, p, c, _, _) in enumerate(bodies.hinges):
            if {p, c} == {a, b} and pin_ids[find((p, i))] == q:
                return members[n], (1 if p == a else -1)
        raise MechanismError(f"{where}: bodies {a!r} and {b!r} share pin {q} through other bodies only: not supported")

    def placed(q: int, a: str, b: str, var: sp.Symbol) -> tuple[Mat, Vec]:
        """Body b's frame in the base frame when b turns by ``var`` on its hinge to the base ``a``."""
        j, s = direct(q, a, b)
        rot = _rotation(j.axis, sp.cos(var), s * sp.sin(var))
        if s == 1:
            ra, ta = bodies.frame[j.parent]
            rb, tb = bodies.frame[j.child]
            r = ra * j.rotation * rot
            t = ta + ra * j.translation
        else:
            ra, ta = bodies.frame[j.child]
            rb, tb = bodies.frame[j.parent]
            rt = j.rotation.T
            r = ra * rot * rt
            t = ta + r * (-(j.translation))
        # body frame = link frame * (link in body)^-1
        rbt = rb.T
        return _simplify(r * rbt), _simplify(t - r * rbt * tb)

    table: dict[str, tuple[tuple[str, int], ...]] = {}
    extra: list[Variable] = []
    internal: list[tuple[str, sp.Expr, float]] = []
    x, y = symbol(names("x_" + platform)), symbol(names("y_" + platform))
    P = sp.Matrix([x, y, 0])
    legs: list[Leg] = []
    closures: list[Any] = []
    for leg in legs_found:
        lb = leg[2:-1:2]
        lq = leg[1::2]
        kinds = ["pi" if b in cranks else "r" for b in lb]
        label = f"{gname}: leg {'/'.join(lb)}"
        if len(lb) != 2:
            raise MechanismError(f"{where}: leg {'/'.join(lb)} has {len(lb)} bodies: only legs of two are supported")
        j0, s0 = direct(lq[0], base, lb[0])
        v0 = symbol(names("q_" + j0.name))
        table[str(v0)] = ((j0.name, 1),)
        extra.append(Variable(v0, "angle"))
        r1, t1 = placed(lq[0], base, lb[0], v0)
        a_pt = flat(pin[lq[0]][base][0])
        c_pt = flat(t1 + r1 * pin[lq[1]][lb[0]][0])
        length = _length(dist2(lb[1], lq[1], lq[2]), notes, label)
        closures.append(Distance(label, tuple(c_pt), (0, 0, 0), length))
        mid, j1_sign = direct(lq[1], lb[0], lb[1])
        if mid.name in motors:
            raise MechanismError(f"{where}: leg {'/'.join(lb)}: an actuated joint past the leg's first: not supported")
        role0 = "active" if j0.name in motors else "passive"
        if kinds == ["r", "r"]:
            last, _ = direct(lq[2], lb[1], platform)
            if last.name in motors:
                raise MechanismError(f"{where}: leg {'/'.join(lb)}: the platform's joint is actuated: not supported")
            z = (0, 0, 1)
            legs.append(Leg(names("leg_" + j0.name), (
                Joint("R", names(j0.name), role=role0, point=tuple(a_pt), axis=z),
                Joint("R", names(mid.name), point=tuple(c_pt), axis=z),
                Joint("R", names(last.name), point=(0, 0, 0), axis=z, frame="platform"))))
        elif kinds == ["pi", "pi"]:
            para1, para2 = cranks[lb[0]], cranks[lb[1]]
            if not (para1["b0"] == base and para1["b2"] == para2["b0"] and para2["b2"] == platform):
                raise MechanismError(f"{where}: leg {'/'.join(lb)}: its cranks do not lock base to platform in turn: "
                                     "not supported")
            # B0 sides, in the base frame: parallelogram 1's on the base; parallelogram 2's on B2 of 1,
            # turned as the parallelogram holds it (its side 2 parallel to side 0 of parallelogram 1)
            s01 = flat(pin[para1["side0"][1]][base][0] - pin[para1["side0"][0]][base][0])
            mid_body = para1["b2"]
            s21 = flat(_zero_frame(joints, bodies, base, mid_body, pin[para1["side2"][1]][mid_body][0]
                                   - pin[para1["side2"][0]][mid_body][0]))
            s02 = flat(_zero_frame(joints, bodies, base, mid_body, pin[para2["side0"][1]][mid_body][0]
                                   - pin[para2["side0"][0]][mid_body][0]))
            n2 = (s21.T * s21)[0]
            cos_a, sin_a = sp.expand((s21.T * s01)[0] / n2), sp.expand(cross_z(s21, s01) / n2)
            w2 = sp.Matrix([cos_a * s02[0] - sin_a * s02[1], sin_a * s02[0] + cos_a * s02[1], 0])
            d1 = cross_z(c_pt - a_pt, s01)
            d2 = cross_z(P - c_pt, w2)
            role1 = "active" if mid.name in motors else "passive"
            if role0 == role1 == "active":
                raise MechanismError(f"{where}: leg {'/'.join(lb)}: both cranks actuated: not supported")
            legs.append(Leg(names("leg_" + j0.name), (
                Joint("P", names(j0.name), role=role0, axis=tuple(sp.expand(e) for e in perp(c_pt - a_pt))),
                Joint("P", names(mid.name), role=role1, axis=tuple(sp.expand(e) for e in perp(P - c_pt))))))
            for para, d, crank2, side in ((para1, d1, dist2(lb[0], lq[0], lq[1]), s01), (para2, d2, dist2(lb[1], lq[1], lq[2]), w2)):
                norm = math.sqrt(float(crank2) * float(sp.expand((side.T * side)[0])))
                label_k = f"parallelogram {para['b0']}/{para['crank']}/{para['b2']}/{para['follower']} flat"
                internal.append((label_k, d, norm))
                notes.append(f"{label_k} where {sp.sstr(d)} = 0: singular (the drives locked, the leg's closed chain "
                             "gains a rotation); not in the condition, which is the parallelograms' Pi model's")
        else:
            raise MechanismError(f"{where}: leg {'/'.join(lb)} mixes cranks of parallelograms and free bodies: not supported")
    chain = (Translate(axis=(1, 0, 0), variable=x), Translate(axis=(0, 1, 0), variable=y))
    mech = Mechanism(name=gname, chain=chain, legs=tuple(legs), subspace="planar", closures=tuple(closures),
                     extra_variables=tuple(extra),
                     description=f"imported from the URDF robot {robot!r}: {where}, parallelograms as circular translations")
    # the platform pin's coordinates from joint values: the tree path to a link of the platform
    plat_pin = legs_found[0][-2]
    link = next(n for n in sorted(bodies.body) if bodies.body[n] == platform and n in bodies.frame)
    by_child = {j.child: j for j in joints.values()}
    path = list(reversed(_path_to_root(by_child, link)))
    top = next(i for i, j in enumerate(path) if bodies.body.get(j.parent) == base and bodies.body.get(j.child) != base) \
        if bodies.body.get(link) != base else len(path)
    path = path[top:]
    rl, tl = bodies.frame[link]
    pt = rl.T * (pin[plat_pin][platform][0] - tl)  # the pin in the link's frame
    rb, tb = bodies.frame[path[0].parent] if path else (sp.eye(3), sp.zeros(3, 1))
    steps: list[tuple[str, tuple[float, ...], tuple[float, ...], tuple[float, ...], str]] = [
        ("", tuple(_floats(rb)), tuple(_floats(tb)), (0.0, 0.0, 0.0), "const")]
    for j in path:
        kind = "R" if j.type in ("revolute", "continuous") else ("P" if j.type == "prismatic" else "const")
        steps.append((j.name, tuple(_floats(j.rotation)), tuple(_floats(j.translation)), tuple(_floats(j.axis)), kind))
    coords = {str(x): PlanarPoint(tuple(steps), tuple(_floats(pt)), tuple(_floats(perm.row(0)))),
              str(y): PlanarPoint(tuple(steps), tuple(_floats(pt)), tuple(_floats(perm.row(1))))}
    branch = tuple((para["b0"], para["b2"]) for para in parent_para.values())  # bodies are named after a link of theirs
    return ImportedMechanism(gname, mech, tuple(sorted(members)), tuple(sorted(n for n in members if n in motors)),
                             tuple((lp[0], lp[1], lp[2]) for lp in loops), table, tuple(notes), coords, branch,
                             tuple(internal))


def _zero_frame(joints: Mapping[str, UJoint], bodies: _Bodies, base: str, body: str, v: Vec) -> Vec:
    """A vector of ``body``'s frame in the base's frame with every joint at zero (its rotation
    about the common axis differs from the assembled one by a constant angle only)."""
    by_child = {j.child: j for j in joints.values()}
    link = body
    r = sp.eye(3)
    while bodies.body.get(link) != base:
        j = by_child[link]
        r = j.rotation * r
        link = j.parent
    rl, _ = bodies.frame[link]
    rb, _ = bodies.frame[body]
    return _simplify(rl * r * rb.T * v)


def read_urdf(urdf: str | Path, closures: Any = None, *, tol: float = DEFAULT_TOLERANCE, scale: float = 1,
              exact: bool = True, name: str | None = None) -> UrdfImport:
    """Read a URDF and its loop closures (a ``robot.yaml`` path or the same content as a dict).

    Returns a :class:`UrdfImport`: ``.mechanisms`` (one per closed-loop group, each named),
    ``.mechanism`` when there is exactly one, ``.refused``, ``.dropped``, ``.snaps`` and
    ``.report()``. ``tol`` is the snapping tolerance, ``scale`` multiplies every length (1e-3 for
    a file in millimetres), ``exact=False`` snaps nothing (every number its exact decimal value).
    ``name`` names the robot (default: the file's stem, or its folder's name for ``robot.urdf``).
    """
    path = Path(urdf)
    if path.suffix == ".xacro" or path.name.endswith(".urdf.xacro"):
        raise SpecError(f"{path}: xacro is not supported; expand it first (xacro {path.name} > robot.urdf)")
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise SpecError(f"{path}: cannot read ({exc.strerror or exc})") from None
    if len(raw) > MAX_BYTES:
        raise SpecError(f"{path}: larger than {MAX_BYTES // 2**20} MiB")
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError:
        raise SpecError(f"{path}: not UTF-8") from None
    _, joints, root, numbers = parse_urdf(text, str(path), tol=tol, scale=scale, exact=exact)
    pairs, motors, overrides = _closures(closures, str(path))
    for n, kind in overrides.items():
        if n not in joints:  # as the collection's loader does: a name the URDF lacks changes nothing
            continue
        if kind in ("SPHERICAL", "FIXED") or kind.startswith("UJOINT_"):
            joints[n].type = "fixed" if kind == "FIXED" else kind
    robot = name or (path.parent.name if path.stem == "robot" and path.parent.name else path.stem)
    return build(robot, joints, root, numbers, pairs, motors, scale, str(path))


# -- a mechanism as a spec file ---------------------------------------------------------------
def _toml_value(e: Any) -> str:
    """One geometric value in the spec language: a TOML integer, or a quoted expression."""
    e = sp.sympify(e)
    if e.is_Integer:
        return str(int(e))
    return '"' + sp.sstr(e).replace("\\", "\\\\").replace('"', '\\"') + '"'


def _toml_vector(v: Any) -> str:
    return "[" + ", ".join(_toml_value(c) for c in v) + "]"


def _toml_axis(a: Any) -> str:
    if a is LEG:
        return '"LEG"'
    if isinstance(a, Cross):
        return "{ cross = [" + _toml_axis(a.first) + ", " + _toml_axis(a.second) + "] }"
    return _toml_vector(a)


def _toml_string(text: str) -> str:
    out = text.replace("\\", "\\\\").replace('"', '\\"')
    return '"' + "".join(ch if ch.isprintable() else f"\\u{ord(ch):04x}" for ch in out) + '"'


def to_toml(mechanism: Mechanism, header: str = "") -> str:
    """The mechanism as a gasing spec file (read back by :func:`gasing.read_spec` to the same mechanism)."""
    lines = [f"# {line}" for line in header.splitlines()] + [
        f"name = {_toml_string(mechanism.name)}",
        f"description = {_toml_string(mechanism.description)}",
        f'subspace = "{mechanism.subspace}"',
        f"chain_leg = {_toml_string(mechanism.chain_leg)}",
    ]
    if mechanism.extra_variables:
        lines += ["", "[extra_variables]"] + [f'{v.name} = "{v.kind}"' for v in mechanism.extra_variables]
    for el in mechanism.chain:
        lines += ["", "[[chain]]"]
        if isinstance(el, Translate) and el.variable is not None:  # a coordinate of a free pose
            lines += ['kind = "translate"', f"axis = {_toml_vector(el.axis)}", f'variable = "{el.variable.name}"']
        elif isinstance(el, Translate):
            lines += ['kind = "translate"', f"vector = {_toml_vector(el.vector)}"]
        elif isinstance(el, Rotate) and el.variable is not None:  # an angle of a free pose
            lines += ['kind = "rotate"', f"axis = {_toml_vector(el.axis)}", f'variable = "{el.variable.name}"']
        elif isinstance(el, (Revolute, Prismatic)):
            kind = "R" if isinstance(el, Revolute) else "P"
            lines += [f'kind = "{kind}"', f"name = {_toml_string(el.name)}", f'variable = "{el.variable.name}"',
                      f"axis = {_toml_vector(el.axis)}", f'role = "{el.role}"']
            if isinstance(el, Revolute) and any(c != 0 for c in el.point):
                lines.append(f"point = {_toml_vector(el.point)}")
        else:
            raise MechanismError(f"to_toml: chain element {el!r} is not written by the importer")
    for leg in mechanism.legs:
        lines += ["", "[[legs]]", f"name = {_toml_string(leg.name)}"]
        if leg.base_anchor is not None:
            lines.append(f"base_anchor = {_toml_vector(leg.base_anchor)}")
        if leg.platform_anchor is not None:
            lines.append(f"platform_anchor = {_toml_vector(leg.platform_anchor)}")
        for j in leg.joints:
            lines += ["", "[[legs.joints]]", f'kind = "{j.kind}"', f"name = {_toml_string(j.name)}"]
            if j.role != "passive":
                lines.append(f'role = "{j.role}"')
            if j.frame != "base":
                lines.append(f'frame = "{j.frame}"')
            if j.point is not None:
                lines.append(f"point = {_toml_vector(j.point)}")
            if j.axis is not None:
                lines.append(f"axis = {_toml_axis(j.axis)}")
            if j.axes is not None:
                lines.append("axes = [" + ", ".join(_toml_axis(a) for a in j.axes) + "]")
    for c in mechanism.closures:
        lines += ["", "[[closures]]"]
        if isinstance(c, Distance):
            lines += [f"label = {_toml_string(c.label)}", f"base_point = {_toml_vector(c.base_point)}",
                      f"platform_point = {_toml_vector(c.platform_point)}", f"length = {_toml_value(c.length)}"]
        elif isinstance(c, Plane):
            lines += [f"label = {_toml_string(c.label)}", f"base_point = {_toml_vector(c.base_point)}",
                      f"platform_point = {_toml_vector(c.platform_point)}", f"normal = {_toml_vector(c.normal)}"]
        else:
            lines += [f"label = {_toml_string(c[0])}", f"expression = {_toml_value(c[1])}"]
    return "\n".join(lines) + "\n"
