"""The parroblib catalogue of parallel robots, read into :class:`~gasing.mechanism.Mechanism`.

parroblib (``SchapplM/robsynth-parroblib``, MIT) lists symmetric parallel robots by name,
``P3PRRR1G4P7A1``: three legs of the serial chain ``S4PRRR1`` from serroblib
(``SchapplM/robsynth-serroblib``, MIT), the base coupling method G4 and the platform coupling
method P7 (as ``@ParRob/align_base_coupling.m`` and ``align_platform_coupling.m`` of
``SchapplM/robotics-toolbox`` define them), actuation number 1 of that kinematics. This module
reads only the databases' CSV tables (semicolon separated), from a directory holding the two
checkouts side by side as ``robsynth-parroblib/`` and ``robsynth-serroblib/``:

* ``sym_<class>/sym_<class>_list.csv``: kinematics name -> leg chain;
* ``sym_<class>/<base name>/actuation.csv``: the actuated joints of every leg, the label
  "Rangverlust Plattform-FG" (the generic rank loss of the platform's degrees of freedom,
  computed numerically by parroblib; 0 is a working robot) and the admissible values of the
  free structural angles ("Wertebereich": ``p`` 0, ``o`` 90°, ``b`` either, ``a`` any);
* ``mdl_<n>dof/S<n><joints>.csv`` of serroblib: the leg in modified Denavit–Hartenberg
  parameters after Khalil–Kleinfinger with β and b,
  ``T_i = Rz(β) Tz(b) Rx(α) Tx(a) Rz(θ) Tz(d)``, θ = q + offset for a revolute joint,
  d = q + offset for a prismatic one, the joint axis being frame i's z-axis; then the constant
  end-effector rotation ``phi_N_E`` (XYZ Euler angles, ``Rx Ry Rz``).

A leg i starts at its base frame ``(r_0_Ai, R_0_0i)`` from the base coupling method and ends,
through ``phi_N_E``, in the platform coupling frame ``B_i`` with ``(r_P_Bi, R_P_Bi)`` from the
platform method; the closure is ``T_0_0i · Π T_j(q) · R_N_E = T_0_P(x) · T_P_Bi`` (position
and orientation). The platform pose x is a free pose (:class:`~gasing.mechanism.Translate`,
:class:`~gasing.mechanism.Rotate` with variables) of the robot's class: 2T0R ``x, y``; 2T1R
``x, y, φz``; 3T0R ``x, y, z``; 3T1R ``x, y, z, φz``; 3T3R ``x, y, z`` and XYZ Euler angles.
Every leg joint is a base-frame joint whose point and axis are the chain's forward kinematics
in the leg's own variables ``q<leg>_<joint>`` (extra variables).

The tables leave lengths (``a2``, ``d3``) and free angles (``theta1``, ``alpha2``) and the
coupling methods' radii and angles symbolic: they get reproducible random rational values
seeded by the robot's name (links in [1, 2], coupling radii in [1/2, 1] so that the legs reach
the platform; angles with rational cosine and sine). The couplings' other parameters are those
``parroblib_create_robot_class.m`` sets: cone and pyramid angles 30°, pair distances half the
radius, P8's offset 0; P9/P10's tilt φ a generic angle (the dimensional synthesis that labels the
robots chooses it; ``parroblib_create_robot_class``'s default 0 makes P9 the P3 robot and P10 the
P2 one); and, as it does, ``phi_N_E`` is dropped (identity) for
a leg with more than one rotational degree of freedom., so
that what is derived is the generic robot. Angles the actuation table fixes (``p``, ``o``)
take their fixed values.

Nothing read is ever executed: every table cell is parsed by the small grammar of the tables
(integers, ``pi``, ``pi/k``, their negatives, names ``[A-Za-z][A-Za-z0-9_]*``).
"""

from __future__ import annotations

import csv
import dataclasses
import math
import random
import re
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import sympy as sp

from ..errors import MechanismError, SpecError
from ..mechanism.model import Joint, Leg, Mechanism, Rotate, Translate, Variable, symbol

__all__ = ["drawn_angles", "with_angle_codes",
    "CLASSES",
    "ChainJoint",
    "SerialChain",
    "Robot",
    "read_robot",
    "robot_names",
    "build",
    "mechanism",
    "parse_name",
    "structural_angles",
    "rotation_x",
    "rotation_y",
    "rotation_z",
    "euler_xyz",
    "Adjusted",
    "adjust_design",
    "ASSEMBLY_TOL",
]

#: The platform's degrees of freedom of each class: the free pose, in order.
CLASSES: dict[str, tuple[str, ...]] = {
    "2T0R": ("x", "y"),
    "2T1R": ("x", "y", "phiz"),
    "3T0R": ("x", "y", "z"),
    "3T1R": ("x", "y", "z", "phiz"),
    "3T3R": ("x", "y", "z", "phix", "phiy", "phiz"),
}

_NAME = re.compile(r"^P(?P<nleg>[1-9])(?P<joints>[RP]+)(?P<number>[0-9]+)(?P<variant>V[0-9]+)?"
                   r"G(?P<base>[0-9]+)P(?P<platform>[0-9]+)A(?P<act>[0-9]+)$")
_IDENT = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")
_CELL_LIMIT = 64
_FILE_LIMIT = 64 * 1024 * 1024


# -- small value types ---------------------------------------------------------------------------
@dataclass(frozen=True)
class ChainJoint:
    """One row of a serroblib table: the joint type and its MDH cells (as written)."""

    kind: str  # "R" or "P"
    beta: str
    b: str
    alpha: str
    a: str
    theta: str
    d: str
    offset: str


@dataclass(frozen=True)
class SerialChain:
    """A serroblib leg chain: its joints and the constant end-effector rotation ``phi_N_E``."""

    name: str
    joints: tuple[ChainJoint, ...]
    phi_n_e: tuple[str, str, str]
    rotations: int = 0  # the leg's rotational end-effector degrees of freedom (serroblib's "EE-FG")


@dataclass(frozen=True)
class Robot:
    """One actuated parroblib robot, as its tables describe it."""

    name: str
    dof_class: str
    nleg: int
    chain: SerialChain
    base_method: int
    platform_method: int
    actuation: tuple[tuple[int, ...], ...]  # per leg: the actuated joints, 1-based
    rank_loss: int | None  # the label "Rangverlust Plattform-FG" (None: not given)
    structural: str  # the first admissible combination of the free structural angles ("" if none)
    structural_names: tuple[str, ...]  # the angles that combination is for ("theta1", "alpha2")


def parse_name(name: str) -> dict[str, str]:
    """The parts of an actuated robot's name (``nleg``, ``joints``, ``number``, ``variant``,
    ``base``, ``platform``, ``act``); a :class:`~gasing.errors.SpecError` if it is not one."""
    m = _NAME.match(name)
    if not m:
        raise SpecError(f"parroblib: {name[:80]!r} is not an actuated robot name like P3PRRR1G4P7A1")
    return {k: (v or "") for k, v in m.groupdict().items()}


# -- reading the tables --------------------------------------------------------------------------
def _rows(path: Path) -> list[list[str]]:
    """The rows of a semicolon-separated table (UTF-8, bounded in size)."""
    try:
        if path.stat().st_size > _FILE_LIMIT:
            raise SpecError(f"{path}: larger than {_FILE_LIMIT} bytes")
        text = path.read_text(encoding="utf-8", errors="strict")
    except FileNotFoundError:
        raise SpecError(f"{path}: no such file (is the parroblib/serroblib checkout complete?)") from None
    except UnicodeDecodeError as err:
        raise SpecError(f"{path}: not UTF-8 (byte {err.start})") from None
    except OSError as err:
        raise SpecError(f"{path}: cannot be read ({err.strerror})") from None
    return [row for row in csv.reader(text.splitlines(), delimiter=";")]


def _roots(data: str | Path) -> tuple[Path, Path]:
    base = Path(data)
    par, ser = base / "robsynth-parroblib", base / "robsynth-serroblib"
    for p in (par, ser):
        if not p.is_dir():
            raise SpecError(f"parroblib: {p} is not a directory (DIR must hold robsynth-parroblib/ and "
                            "robsynth-serroblib/ side by side)")
    return par, ser


def _class_dirs(par: Path) -> Iterator[tuple[str, Path]]:
    for cls in CLASSES:
        d = par / f"sym_{cls}"
        if d.is_dir():
            yield cls, d


def _find_class(par: Path, base_name: str) -> tuple[str, Path]:
    for cls, d in _class_dirs(par):
        if (d / base_name / "actuation.csv").is_file():
            return cls, d
    for d in sorted(par.glob("sym_*")):
        if (d / base_name).is_dir():
            raise SpecError(f"parroblib: {base_name} is of class {d.name[4:]}, which gasing does not import "
                            f"(supported: {', '.join(CLASSES)})")
    raise SpecError(f"parroblib: no kinematics {base_name} in {par} (no sym_*/{base_name}/actuation.csv)")


def read_serial_chain(ser: Path, chain_name: str) -> SerialChain:
    """The leg chain ``chain_name`` (``S4PRRR1``, ``S5PRRRR8V1``) from serroblib's table."""
    m = re.match(r"^S([1-9])([RP]+)[0-9]+(V[0-9]+)?$", chain_name)
    if not m or len(m.group(2)) != int(m.group(1)):
        raise SpecError(f"serroblib: {chain_name[:80]!r} is not a chain name like S4PRRR1")
    n = int(m.group(1))
    path = ser / f"mdl_{n}dof" / f"S{n}{m.group(2)}.csv"
    for i, row in enumerate(_rows(path)):
        if row and row[0] == chain_name:
            if len(row) < 1 + 8 * n + 3:
                raise SpecError(f"{path}: row {i + 1} ({chain_name}) has {len(row)} cells, expected at least {1 + 8 * n + 3}")
            joints = []
            for j in range(n):
                cells = [c.strip() for c in row[1 + 8 * j: 9 + 8 * j]]
                if cells[0] not in ("R", "P"):
                    raise SpecError(f"{path}: row {i + 1} joint {j + 1}: type {cells[0][:20]!r} is not R or P")
                joints.append(ChainJoint(*cells))
            if "".join(jt.kind for jt in joints) != m.group(2):
                raise SpecError(f"{path}: row {i + 1}: joint types do not match the name {chain_name}")
            phi = tuple(c.strip() for c in row[1 + 8 * n: 4 + 8 * n])
            dof = [c.strip() for c in row[4 + 8 * n: 10 + 8 * n]]
            rotations = sum(1 for c in dof[3:6] if c == "1")
            return SerialChain(chain_name, tuple(joints), (phi[0], phi[1], phi[2]), rotations)
    raise SpecError(f"{path}: no chain {chain_name}")


def read_robot(name: str, data: str | Path) -> Robot:
    """The robot ``name`` from the checkouts in ``data`` (see the module's docstring)."""
    parts = parse_name(name)
    par, ser = _roots(data)
    base_name = f"P{parts['nleg']}{parts['joints']}{parts['number']}{parts['variant']}"
    kin_name = f"{base_name}G{parts['base']}P{parts['platform']}"
    cls, cdir = _find_class(par, base_name)
    chain_name = ""
    list_path = cdir / f"sym_{cls}_list.csv"
    for row in _rows(list_path)[1:]:
        if row and row[0] == kin_name:
            chain_name = row[1].strip() if len(row) > 1 else ""
            break
    if not chain_name:
        raise SpecError(f"{list_path}: no kinematics {kin_name}")
    chain = read_serial_chain(ser, chain_name)
    nleg, nj = int(parts["nleg"]), len(chain.joints)
    act_path = cdir / base_name / "actuation.csv"
    rows = _rows(act_path)
    header = rows[0] if rows else []
    for i, row in enumerate(rows[1:], start=2):
        if not row or row[0] != name:
            continue
        if len(row) < 1 + nleg * nj + 1:
            raise SpecError(f"{act_path}: row {i} ({name}) has {len(row)} cells, expected {1 + nleg * nj + 2}")
        actuation = []
        for leg in range(nleg):
            flags = row[1 + leg * nj: 1 + (leg + 1) * nj]
            if any(f.strip() not in ("0", "1") for f in flags):
                raise SpecError(f"{act_path}: row {i}: actuation of leg {leg + 1} is not 0/1 flags")
            actuation.append(tuple(j + 1 for j, f in enumerate(flags) if f.strip() == "1"))
        label_cell = row[1 + nleg * nj].strip()
        rank_loss = int(label_cell) if label_cell.isdigit() else None
        structural = row[2 + nleg * nj].strip() if len(row) > 2 + nleg * nj else ""
        names: tuple[str, ...] = ()
        head = header[-1] if header else ""
        if head.startswith("Wertebereich"):
            names = tuple(s.strip() for s in head[len("Wertebereich"):].split(",") if s.strip())
        first = structural.split(",")[0].strip()
        if not re.fullmatch(r"[pobau]*", first):
            raise SpecError(f"{act_path}: row {i}: structural angle code {first[:20]!r} is not of p, o, b, a, u")
        return Robot(name, cls, nleg, chain, int(parts["base"]), int(parts["platform"]),
                     tuple(actuation), rank_loss, first, names)
    raise SpecError(f"{act_path}: no robot {name}")


def robot_names(data: str | Path, dof_class: str) -> list[str]:
    """Every actuated robot of a class (``"3T0R"``) in the checkout, in table order."""
    if dof_class not in CLASSES:
        raise SpecError(f"parroblib: class {dof_class[:20]!r} is not one of {', '.join(CLASSES)}")
    par, _ = _roots(data)
    out = []
    for path in sorted((par / f"sym_{dof_class}").glob("*/actuation.csv")):
        for row in _rows(path)[1:]:
            if row and _NAME.match(row[0]):
                out.append(row[0])
    return out


# -- exact geometry ------------------------------------------------------------------------------
def _cell(text: str, where: str) -> sp.Expr | sp.Symbol:
    """A table cell: an integer, ``pi``, ``pi/k``, ``k*pi`` and negatives, or a name."""
    t = text.strip().replace(" ", "")
    if len(t) > _CELL_LIMIT or not t:
        raise SpecError(f"{where}: empty or overlong cell")
    sign = 1
    if t.startswith("-"):
        sign, t = -1, t[1:]
    if t.isdigit():
        return sign * sp.Integer(int(t))
    m = re.fullmatch(r"(?:([0-9]+)\*)?pi(?:/([0-9]+))?", t)
    if m:
        num = int(m.group(1)) if m.group(1) else 1
        den = int(m.group(2)) if m.group(2) else 1
        if den == 0:
            raise SpecError(f"{where}: division by zero in {text[:20]!r}")
        return sign * sp.Rational(num, den) * sp.pi
    if _IDENT.match(t) and sign == 1:
        return sp.Symbol(t)
    raise SpecError(f"{where}: cannot read {text[:20]!r} (an integer, pi/k or a name)")


@dataclass
class _Angle:
    """A constant angle as its exact cosine and sine."""

    c: sp.Expr
    s: sp.Expr

    @classmethod
    def of(cls, a: sp.Expr) -> _Angle:
        return cls(sp.cos(a), sp.sin(a))


def rotation_x(c: sp.Expr, s: sp.Expr) -> sp.Matrix:
    """Rx for an angle with cosine ``c`` and sine ``s``."""
    return sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]])


def rotation_y(c: sp.Expr, s: sp.Expr) -> sp.Matrix:
    """Ry for an angle with cosine ``c`` and sine ``s``."""
    return sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def rotation_z(c: sp.Expr, s: sp.Expr) -> sp.Matrix:
    """Rz for an angle with cosine ``c`` and sine ``s``."""
    return sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def _rx(a: sp.Expr) -> sp.Matrix:
    return rotation_x(sp.cos(a), sp.sin(a))


def _ry(a: sp.Expr) -> sp.Matrix:
    return rotation_y(sp.cos(a), sp.sin(a))


def _rz(a: sp.Expr) -> sp.Matrix:
    return rotation_z(sp.cos(a), sp.sin(a))


def euler_xyz(p1: sp.Expr, p2: sp.Expr, p3: sp.Expr) -> sp.Matrix:
    """The rotation of XYZ Euler angles (robotics-toolbox ``eulxyz2r``): ``Rx(p1) Ry(p2) Rz(p3)``."""
    return _rx(p1) * _ry(p2) * _rz(p3)


@dataclass
class _Values:
    """The reproducible random values of a robot's symbolic parameters (seeded by its name)."""

    rng: random.Random
    link_low: int = 16  # links in [link_low/16, 2]
    lengths: dict[str, sp.Rational] = field(default_factory=dict)
    angles: dict[str, _Angle] = field(default_factory=dict)
    design: dict[str, sp.Expr] = field(default_factory=dict)  # values replacing drawn lengths / tan(angle/2)
    drawn: dict[str, sp.Rational] = field(default_factory=dict)  # what was drawn for every length
    drawn_tangents: dict[str, sp.Rational] = field(default_factory=dict)  # tan(angle/2) drawn for every angle
    tangents: dict[str, sp.Expr] = field(default_factory=dict)  # tan(angle/2) used

    def length(self, key: str, low: int | None = None, high: int = 32) -> sp.Expr:
        """A generic length in [low/16, high/16] (links in [link_low/16, 2] by default), or the
        value ``design`` gives it (drawn all the same, so that the other draws do not move)."""
        if low is None:
            low = self.link_low
        if key not in self.drawn:
            self.drawn[key] = sp.Rational(self.rng.randint(low, high), 16)
            self.lengths[key] = self.design.get(key, self.drawn[key])
        return self.lengths[key]

    def angle(self, key: str) -> _Angle:
        """A generic angle: cosine and sine rational, (1 - t²)/(1 + t²) and 2t/(1 + t²)."""
        if key not in self.angles:
            t = sp.Rational(self.rng.choice([-1, 1]) * self.rng.randint(1, 12), self.rng.randint(13, 17))
            self.drawn_tangents[key] = t
            u = self.tangents[key] = self.design.get(key, t)  # drawn all the same (see length)
            self.angles[key] = _Angle((1 - u**2) / (1 + u**2), 2 * u / (1 + u**2))
        return self.angles[key]


def structural_angles(chain: SerialChain) -> tuple[str, ...]:
    """The chain's free structural angles (symbolic α and θ cells), in table order: joint by
    joint, α before θ — the order of the codes in "Wertebereich Winkel1"."""
    out = []
    for cj in chain.joints:
        for cell in (cj.alpha, cj.theta):
            t = cell.strip()
            if _IDENT.match(t) and not re.fullmatch(r"q[0-9]+|pi", t) and t not in out:
                out.append(t)
    return tuple(out)


def _coded_angles(robot: Robot) -> tuple[str, ...]:
    """The angles the robot's structural codes are for, in the codes' order."""
    names = robot.structural_names
    # "Wertebereich Winkel1" and "Wertebereich freie Winkel" (295 of the tables) name no angle:
    # the codes are then the chain's free angles in table order
    if not names or any("Winkel" in n for n in names):
        names = structural_angles(robot.chain)
    return names


def drawn_angles(robot: Robot) -> list[str]:
    """The free structural angles :func:`build` draws at random (code ``a``, "any", or none
    given), in table order: those :func:`with_angle_codes` can fix."""
    return [a for a in structural_angles(robot.chain) if _structural_value(robot, a) not in ("p", "o", "b")]


def with_angle_codes(robot: Robot, codes: dict[str, str]) -> Robot:
    """The robot with the admissible-value codes of some free structural angles replaced
    (``{"alpha2": "p"}``: α2 = 0; ``"o"``: 90°), the others as the tables say ('a' where they
    say nothing)."""
    names = _coded_angles(robot)
    for name, code in codes.items():
        if name not in names or code not in ("p", "o", "b", "a"):
            raise SpecError(f"parroblib {robot.name}: no free structural angle {name[:20]!r} with code {code[:4]!r}")
    out = "".join(codes.get(n, robot.structural[k] if k < len(robot.structural) else "a") for k, n in enumerate(names))
    return dataclasses.replace(robot, structural=out, structural_names=names)


def _structural_value(robot: Robot, name: str) -> str:
    """The admissible-value code of a free structural angle ('a' when the tables do not say)."""
    names = _coded_angles(robot)
    if name in names:
        k = names.index(name)
        if k < len(robot.structural):
            return robot.structural[k]
    return "a"


def _mdh_angle(cell: sp.Expr, robot: Robot, vals: _Values) -> _Angle:
    """A constant MDH angle (β, α, θ of a prismatic joint, an offset) exactly."""
    if isinstance(cell, sp.Symbol):
        code = _structural_value(robot, cell.name)
        if code == "p" or code == "b":
            return _Angle(sp.Integer(1), sp.Integer(0))
        if code == "o":
            return _Angle(sp.Integer(0), sp.Integer(1))
        return vals.angle(cell.name)
    return _Angle.of(cell)


def _mdh_length(cell: sp.Expr, vals: _Values) -> sp.Expr:
    return vals.length(cell.name) if isinstance(cell, sp.Symbol) else cell


@dataclass(frozen=True)
class _Frame:
    R: sp.Matrix
    p: sp.Matrix

    def then(self, R: sp.Matrix | None = None, p: Sequence[sp.Expr] | None = None) -> _Frame:
        """This frame followed by a rotation and then a translation in the new frame."""
        R2 = self.R if R is None else self.R * R
        p2 = self.p if p is None else self.p + R2 * sp.Matrix(p)
        return _Frame(R2, p2)


def _pair_layout(r: sp.Expr) -> list[tuple[sp.Expr, sp.Matrix]]:
    """``(γ, point)`` of the paired layouts (base G5–G8, platform P4–P6): three pairs at
    γ = 0°, 120°, 240° on the radius ``r``, the two of a pair r/2 apart
    (parroblib_create_robot_class: pair distance = radius / 2)."""
    d = r / 2
    return [(2 * sp.pi * i / 3, _rz(2 * sp.pi * i / 3) * sp.Matrix([r, (-1) ** j * d / 2, 0]))
            for i in range(3) for j in (1, 2)]


def _base_couplings(robot: Robot, vals: _Values) -> list[_Frame]:
    """``(R_0_0i, r_0_Ai)`` of every leg after ``align_base_coupling`` (its numeric branch)."""
    n, m = robot.nleg, robot.base_method
    r = vals.length("base_radius", 8, 16)
    out = []
    if m in (5, 6, 7, 8):
        if n != 6:
            raise SpecError(f"parroblib {robot.name}: base coupling G{m} is defined for 6 legs only")
        for g, pos in _pair_layout(r):
            if m == 5:
                R = _rz(sp.pi / 2 + g)
            elif m == 6:
                R = euler_xyz(-sp.pi / 2, -g, -sp.pi / 2)
            elif m == 7:
                R = euler_xyz(-sp.pi / 2, -sp.pi / 2 - g, 0)
            else:
                R = _rz(sp.pi / 2 + g) * _rx(-sp.pi / 6)  # 30° (parroblib_create_robot_class)
            out.append(_Frame(R, pos))
        return out
    if m not in (1, 2, 3, 4, 9, 10):
        raise SpecError(f"parroblib {robot.name}: base coupling method G{m} is not defined")
    for i in range(n):
        b = 2 * sp.pi * i / n
        pos = _rz(b) * sp.Matrix([r, 0, 0])
        if m in (1, 2, 3):
            R = _circle_rotation(m, b)
        elif m == 4:
            R = _rz(sp.pi / 2 + b) * _rx(-sp.pi / 6)  # cone angle 30° (parroblib_create_robot_class)
        elif m == 9:
            R = euler_xyz(sp.pi / 2, 0, sp.pi / 2)
        else:
            R = sp.eye(3)
        out.append(_Frame(R, pos))
    return out


def _circle_rotation(m: int, b: sp.Expr) -> sp.Matrix:
    """The orientation of a coupling frame at angle ``b`` on the circle, for method 1, 2 or 3:
    the same for the base (G1-G3, align_base_coupling) and the platform (P1-P3,
    align_platform_coupling)."""
    if m == 1:
        return _rz(sp.pi / 2 + b)
    if m == 2:
        return euler_xyz(-sp.pi / 2, -b, -sp.pi / 2)
    return euler_xyz(-sp.pi / 2, -sp.pi / 2 - b, 0)


def _platform_couplings(robot: Robot, vals: _Values) -> list[tuple[sp.Matrix, sp.Matrix | None]]:
    """``(r_P_Bi, R_P_Bi)`` of every leg after ``align_platform_coupling``; ``R_P_Bi`` is
    ``None`` for P7 (the orientation the leg's kinematics allows, found from the leg)."""
    n, m = robot.nleg, robot.platform_method
    r = vals.length("platform_radius", 8, 16)
    out: list[tuple[sp.Matrix, sp.Matrix | None]] = []
    if m in (4, 5, 6):
        if n != 6:
            raise SpecError(f"parroblib {robot.name}: platform coupling P{m} is defined for 6 legs only")
        for g, pos in _pair_layout(r):
            pair_R = {4: _rz(sp.pi / 2 + g), 5: euler_xyz(-sp.pi / 2, -g, -sp.pi / 2),
                      6: euler_xyz(-sp.pi / 2, -sp.pi / 2 - g, 0)}[m]
            out.append((pos, pair_R))
        return out
    if m not in (1, 2, 3, 7, 8, 9, 10):
        raise SpecError(f"parroblib {robot.name}: platform coupling method P{m} is not defined")
    for i in range(n):
        b = 2 * sp.pi * i / n
        pos = _rz(b) * sp.Matrix([r, 0, 0])
        R: sp.Matrix | None
        if m in (1, 2, 3):
            R = _circle_rotation(m, b)
        elif m == 7:
            R = None
        elif m == 8:  # psi_offset 0 (parroblib_create_robot_class)
            R = _ry(sp.pi / 2)
        elif m == 9:  # a generic tilt φ (tilt 0 is P3 itself)
            t = vals.angle("platform_tilt")
            R = _rx(-sp.pi / 2) * _ry(-sp.pi / 2 - b) * rotation_x(t.c, -t.s)
        else:  # m == 10, a generic tilt φ (tilt 0 is P2 itself)
            t = vals.angle("platform_tilt")
            R = _rx(-sp.pi / 2) * _ry(-b) * _rz(-sp.pi / 2) * rotation_y(t.c, -t.s)
        out.append((pos, R))
    return out


def _platform_rotation(dof_class: str, pose: dict[str, sp.Symbol]) -> sp.Matrix:
    R = sp.eye(3)
    for axis, rot in (("phix", rotation_x), ("phiy", rotation_y), ("phiz", rotation_z)):
        if axis in pose:
            R = R * rot(sp.cos(pose[axis]), sp.sin(pose[axis]))
    return R


@dataclass(frozen=True)
class Built:
    """A robot built: its mechanism, the values chosen for the tables' symbols (by name:
    lengths as rationals, angles as (cos, sin)), and the robot's record."""

    mechanism: Mechanism
    robot: Robot
    lengths: dict[str, sp.Rational]
    angles: dict[str, tuple[sp.Expr, sp.Expr]]
    pose: tuple[sp.Symbol, ...]
    leg_variables: tuple[tuple[sp.Symbol, ...], ...]
    drawn: dict[str, sp.Rational] = field(default_factory=dict)  # the lengths as drawn (before ``design``)
    tangents: dict[str, sp.Expr] = field(default_factory=dict)  # the angles' tan(angle/2) used
    drawn_tangents: dict[str, sp.Rational] = field(default_factory=dict)  # and as drawn

    @property
    def adjusted(self) -> tuple[tuple[str, sp.Rational, sp.Expr], ...]:
        """``(name, drawn, used)`` of every length whose value is not the drawn one, then of every
        angle whose tangent of the half angle is not (named ``tan(alpha3/2)``)."""
        out = [(k, self.drawn[k], v) for k, v in self.lengths.items() if k in self.drawn and v != self.drawn[k]]
        out += [(f"tan({k}/2)", self.drawn_tangents[k], v) for k, v in self.tangents.items()
                if k in self.drawn_tangents and v != self.drawn_tangents[k]]
        return tuple(out)


def build(robot: Robot, seed: str | None = None, short_links: bool = False,
          design: dict[str, sp.Expr] | None = None) -> Built:
    """The mechanism of a robot record; the random values are seeded by ``seed`` (default
    the robot's name), so the same robot always gives the same mechanism. Links are drawn
    in [1, 2], or in [1/16, 2] with ``short_links`` (offsets that a coupling's reach allows).
    ``design`` replaces drawn lengths by name (``"a2"``, ``"base_radius"``: the keys of
    :attr:`Built.lengths`) and drawn angles by the tangent of their half angle (``"alpha3"``:
    the keys of :attr:`Built.angles`; a rational tangent keeps cosine and sine rational) with
    other values; a symbol there becomes a design parameter of the mechanism, its default the
    drawn value (see :func:`adjust_design`)."""
    vals = _Values(random.Random(f"gasing-parroblib:{seed if seed is not None else robot.name}"),
                   link_low=1 if short_links else 16, design=dict(design or {}))
    pose_names = CLASSES[robot.dof_class]
    pose = {n: symbol(n) for n in pose_names}
    chain: list[Translate | Rotate] = []
    for n in pose_names:
        s = pose[n]
        if n in ("x", "y", "z"):
            chain.append(Translate(axis={"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}[n], variable=s))
        else:
            chain.append(Rotate({"phix": (1, 0, 0), "phiy": (0, 1, 0), "phiz": (0, 0, 1)}[n], variable=s))
    R_0_P = _platform_rotation(robot.dof_class, pose)
    p_0_P = sp.Matrix([pose.get("x", 0), pose.get("y", 0), pose.get("z", 0)])
    bases = _base_couplings(robot, vals)
    tops = _platform_couplings(robot, vals)
    # the chain's constant cells, once
    where = f"serroblib {robot.chain.name}"
    cells = []
    for j, cj in enumerate(robot.chain.joints):
        w = f"{where} joint {j + 1}"
        cells.append({k: _cell(getattr(cj, k), f"{w} {k}") for k in ("beta", "b", "alpha", "a", "theta", "d", "offset")})
    phi = [_cell(c, f"{where} phi_N_E") for c in robot.chain.phi_n_e]
    # parroblib_create_robot_class keeps phi_N_E only for a leg with at most one rotation
    R_N_E = euler_xyz(*phi) if robot.chain.rotations <= 1 else sp.eye(3)
    legs, extra, closures, leg_vars = [], [], [], []
    for i in range(robot.nleg):
        frame = _Frame(bases[i].R, bases[i].p)
        joints, qs = [], []
        for j, (cj, c) in enumerate(zip(robot.chain.joints, cells)):
            q = symbol(f"q{i + 1}_{j + 1}")
            qs.append(q)
            extra.append(Variable(q, "angle" if cj.kind == "R" else "length"))
            beta = _mdh_angle(c["beta"], robot, vals)
            alpha = _mdh_angle(c["alpha"], robot, vals)
            frame = frame.then(rotation_z(beta.c, beta.s), (0, 0, _mdh_length(c["b"], vals)))
            frame = frame.then(rotation_x(alpha.c, alpha.s), (_mdh_length(c["a"], vals), 0, 0))
            point = tuple(frame.p)
            axis = tuple(frame.R[:, 2])
            role = "active" if (j + 1) in robot.actuation[i] else "passive"
            joints.append(Joint(cj.kind, f"L{i + 1}J{j + 1}", role=role, point=point if cj.kind == "R" else None,
                                axis=axis))
            off = c["offset"]
            if cj.kind == "R":
                th = _Angle(sp.cos(q), sp.sin(q))
                if off != 0:
                    o = _mdh_angle(off, robot, vals)
                    th = _Angle(th.c * o.c - th.s * o.s, th.s * o.c + th.c * o.s)
                frame = frame.then(rotation_z(th.c, th.s), (0, 0, _mdh_length(c["d"], vals)))
            else:
                th = _mdh_angle(c["theta"], robot, vals)
                frame = frame.then(rotation_z(th.c, th.s), (0, 0, q + _mdh_length(off, vals)))
        end = frame.then(R_N_E)
        r_P_B, R_P_B = tops[i]
        if R_P_B is None:  # P7: the orientation the leg has, at a generic leg configuration
            R_P_B = _p7_orientation(end.R, qs, R_0_P, pose, vals, i)
        if i == 0 and "z" not in pose:
            # a planar class: the platform sits at the height the legs reach (constant)
            h = sp.expand(end.p[2] - (R_0_P * r_P_B)[2])
            if not (h.free_symbols & set(qs)) and h != 0:
                chain.insert(0, Translate((0, 0, h)))
                p_0_P = p_0_P + sp.Matrix([0, 0, h])
        target_p = p_0_P + R_0_P * r_P_B
        target_R = R_0_P * R_P_B
        for k in range(3):
            closures.append((f"leg {i + 1} position {'xyz'[k]}", end.p[k] - target_p[k]))
        for a in range(3):
            for b in range(3):
                closures.append((f"leg {i + 1} orientation R[{a + 1},{b + 1}]", end.R[a, b] - target_R[a, b]))
        legs.append(Leg(str(i + 1), tuple(joints)))
        leg_vars.append(tuple(qs))
    desc = (f"parroblib {robot.name}: {robot.nleg} x {robot.chain.name}, G{robot.base_method} "
            f"P{robot.platform_method}, class {robot.dof_class}")
    # an entry that holds identically (no variable, exactly zero: a leg that keeps that
    # orientation entry by its architecture) closes nothing; a spec would be refused for it
    closures = [(label, e) for label, e in closures if e.free_symbols or not sp.simplify(e) == 0]
    drawn_values = {**vals.drawn_tangents, **vals.drawn}
    params = {v: drawn_values[k] for k, v in vals.design.items() if isinstance(v, sp.Symbol) and k in drawn_values}
    mech = Mechanism(name=robot.name, chain=tuple(chain), legs=tuple(legs), closures=tuple(closures),
                     extra_variables=tuple(extra), description=desc, parameters=params)
    return Built(mech, robot, dict(vals.lengths), {k: (v.c, v.s) for k, v in vals.angles.items()},
                 tuple(pose[n] for n in pose_names), tuple(leg_vars), dict(vals.drawn), dict(vals.tangents),
                 dict(vals.drawn_tangents))


def _p7_orientation(R_end: sp.Matrix, qs: list[sp.Symbol], R_0_P: sp.Matrix, pose: dict[str, sp.Symbol],
                    vals: _Values, leg: int) -> sp.Matrix:
    """P7 couples each leg with the orientation its kinematics gives (``align_platform_coupling``
    solves the legs' position kinematics and reads it off): here the leg's end orientation at
    one generic leg configuration, with the platform at rest."""
    subs: dict[sp.Symbol, sp.Expr] = {}
    for k, q in enumerate(qs):
        a = vals.angle(f"p7_leg{leg + 1}_q{k + 1}")
        subs[sp.cos(q)] = a.c
        subs[sp.sin(q)] = a.s
    R = R_end.xreplace(subs)
    rest = R_0_P.xreplace({s: 0 for s in pose.values()})
    return (rest.T * R).applyfunc(sp.expand)


def mechanism(name: str, data: str | Path, seed: str | None = None) -> Mechanism:
    """The mechanism of the parroblib robot ``name`` read from ``data`` (see :func:`build`)."""
    return build(read_robot(name, data), seed).mechanism


# -- dimensions that assemble --------------------------------------------------------------------
#: Residual norm of the closures accepted as assembled (that of gasing.singularity.architecture).
ASSEMBLY_TOL = 1e-11
#: The grids the adjusted lengths are snapped to, coarsest first (denominators).
SNAP_DENOMINATORS = (16, 64, 256, 1024)


@dataclass(frozen=True)
class Adjusted:
    """A robot rebuilt at dimensions that assemble (:func:`adjust_design`): the rebuilt robot
    (its :attr:`Built.adjusted` lists the changed lengths), one configuration on its closures
    (symbol -> float) and the closures' residual norm there."""

    built: Built
    configuration: dict[sp.Symbol, float]
    residual: float

    def note(self) -> str:
        """The changed lengths in one line: ``assembled after adjusting dimensions: a2 17/16→…``."""
        parts = [f"{k} {d}→{v}" for k, d, v in self.built.adjusted]
        return "assembled after adjusting dimensions: " + (", ".join(parts) or "none")


def _closure_function(built: Built) -> tuple[Any, list[str], list[str]]:
    """The closures of a build whose lengths are parameters, as one numpy function of
    (variables..., lengths...), with the variables' kinds and the lengths' names."""
    import numpy as np

    mech = built.mechanism
    variables = [v.symbol for v in mech.variables]
    names = [str(s.name)[len("design_"):] for s in mech.parameters]
    exprs = [sp.sympify(c[1]) for c in mech.closures if isinstance(c, tuple)]
    fn = sp.lambdify(variables + list(mech.parameters), exprs, modules="numpy", cse=True, docstring_limit=0)

    def residual(v: Any) -> Any:
        return np.asarray(fn(*v), dtype=float).ravel()

    return residual, [v.kind for v in mech.variables], names


def _levenberg_marquardt(residual: Any, v: Any, free: Any, iterations: int = 80) -> tuple[Any, float]:
    """Damped Gauss–Newton on the coordinates ``free`` (a boolean mask) of ``v``, from ``v``:
    the point reached and its residual norm."""
    import numpy as np

    r = residual(v)
    lam, h = 1e-3, 1e-7
    idx = np.flatnonzero(free)
    for _ in range(iterations):
        norm = float(np.linalg.norm(r))
        if not np.isfinite(norm) or norm < ASSEMBLY_TOL / 10:
            break
        J = np.empty((len(r), len(idx)))
        for c, i in enumerate(idx):
            w = v.copy()
            w[i] += h
            J[:, c] = (residual(w) - r) / h
        JtJ, g = J.T @ J, J.T @ r
        while lam < 1e8:
            step = np.linalg.lstsq(JtJ + lam * np.eye(len(idx)), g, rcond=None)[0]
            w = v.copy()
            w[idx] -= step
            rw = residual(w)
            if float(np.linalg.norm(rw)) < norm:
                v, r = w, rw
                lam = max(lam / 10, 1e-12)
                break
            lam *= 10
        else:
            break
    return v, float(np.linalg.norm(r))


def _snapped(x: float, drawn: sp.Rational, fixed: dict[str, tuple[float, sp.Rational]], den: int,
             tangent: bool = False) -> sp.Rational:
    """A length on the grid 1/den (an angle's tan(angle/2): the nearest rational of denominator
    at most den — the tangents of angles that differ by a right angle or add up are rational
    functions of each other, not grid points): its drawn value if that is as near; never 0 (nor
    an angle of ±90°) and never equal to another value fixed so far unless the solution has
    them so (it moves a step instead)."""
    if abs(x - float(drawn)) <= 1 / (2 * den):
        return drawn
    if tangent:
        from fractions import Fraction

        f = Fraction(x).limit_denominator(den)
        q = sp.Rational(f.numerator, f.denominator)
        if abs(q) == 1 and abs(x - float(q)) > 1e-6:  # 90° only where the solution has it
            q += sp.Rational(1 if x > q else -1, den)
    else:
        q = sp.Rational(round(x * den), den)
    step = sp.Rational(1 if x >= 0 else -1, den)
    while (q == 0 and abs(x) > 1e-6) or any(q == v and abs(x - y) > 1e-6 for y, v in fixed.values()):
        q += step
    return q


def adjust_design(robot: Robot, seed: str | None = None, tries: int = 6) -> Adjusted:
    """The robot at dimensions that assemble, near the drawn ones; a
    :class:`~gasing.errors.MechanismError` saying why when none was found (no solution even with
    the lengths and drawn angles free, or a relation between them that no small rational met).

    The drawn lengths (coupling radii, the free MDH ``a``/``b``/``d`` cells) become unknowns
    beside the configuration: the closures are solved by Levenberg–Marquardt from a random
    configuration and the drawn lengths. When the lengths alone cannot close the loops, the
    angles gasing drew (free structural angles, P9/P10's tilt, P7's leg configuration) are
    unknowns too, as the tangent of their half angle (rational tangent, rational cosine and
    sine); the angles the tables or the coupling methods fix never move. The solution is pushed on past the
    drawn design by a random factor in [1.1, 1.5] (a least-squares solution tends to lie where
    the robot just reaches, a boundary of the assembling designs, where every assembly is a
    singular one), each length snapped to the grid 1/16 (else 1/64, 1/256, 1/1024: exact small
    rationals, what the derivation needs), the robot rebuilt with them and re-assembled with
    the lengths fixed, from the configuration found, to a residual below :data:`ASSEMBLY_TOL`.

    Why the result is generic among the designs that assemble: the set of (design,
    configuration) on the closures is a variety whose projection on the designs contains an
    open set (the designs that assemble); the random start, the random push and the snap land
    at a point of that open set that no polynomial condition singles out (no length is made 0
    or equal to another, an angle 0 only where the solution has it so, values that need no
    change keep their drawn value), so a property
    that holds there holds for almost every assembling design — the convention parroblib's
    own labels follow (its dimensional synthesis keeps dimensions where the inverse
    kinematics succeeds). Deterministic: every random choice is seeded by ``seed`` (default
    the robot's name)."""
    key = seed if seed is not None else robot.name
    first = build(robot, key)
    if not first.drawn:
        raise MechanismError(f"parroblib {robot.name}: no free lengths to adjust")
    rng = random.Random(f"gasing-parroblib-design:{key}")
    got = _adjusted(robot, key, first, list(first.drawn), rng, tries)
    if isinstance(got, Adjusted):
        return got
    why, best = got
    if first.drawn_tangents:
        # no design with the lengths alone: the drawn angles (free structural angles, P9/P10's
        # tilt, P7's leg configuration) free as well
        again = _adjusted(robot, key, first, list(first.drawn) + list(first.drawn_tangents), rng, tries)
        if isinstance(again, Adjusted):
            return again
        why, best = again
        if not why:
            raise MechanismError(f"parroblib {robot.name}: no dimensions assemble near the drawn ones: with every "
                                 f"length and drawn angle free the closures keep a least-squares residual ≥ "
                                 f"{min(best):.2g} from {tries} random starts")
    if not why:
        raise MechanismError(f"parroblib {robot.name}: no dimensions assemble near the drawn ones: with every "
                             f"length free the closures keep a least-squares residual ≥ {min(best):.2g} "
                             f"from {tries} random starts (the fixed angles forbid it)")
    raise MechanismError(f"parroblib {robot.name}: no rational dimensions found that assemble: {why[-1]}")


def _adjusted(robot: Robot, key: str, first: Built, free: list[str], rng: random.Random,
              tries: int) -> Adjusted | tuple[list[str], list[float]]:
    """:func:`adjust_design` with the values ``free`` (lengths, angles' tan(angle/2)) unknowns:
    the robot rebuilt, or why not (the reasons of the tries and their least-squares residuals)."""
    import numpy as np

    design = {k: sp.Symbol(f"design_{k}") for k in free}
    symbolic = build(robot, key, design=design)
    residual, kinds, names = _closure_function(symbolic)
    values = {**first.drawn_tangents, **first.drawn}
    drawn = [float(values[k]) for k in names]
    n = len(kinds)
    radii = [i for i, k in enumerate(names) if k.endswith("radius")]
    why: list[str] = []
    best: list[float] = []
    for _ in range(tries):
        start = [rng.uniform(-math.pi, math.pi) if k == "angle" else rng.uniform(-1.0, 1.0) for k in kinds]
        v0 = np.array(start + drawn, dtype=float)
        # the best configuration at the drawn design first, then the least change of the design
        v, _ = _levenberg_marquardt(residual, v0, np.arange(len(v0)) < n)
        v, norm = _levenberg_marquardt(residual, v, np.ones(len(v0), dtype=bool))
        push = rng.uniform(1.1, 1.5)
        best.append(norm)
        if norm > 1e-9 or not _admissible(v[n:], radii):
            if norm <= 1e-9:
                why.append("the solutions found need a radius ≤ 0 or a length over 8")
            continue
        # pushed on past the drawn design, back onto the closures (the assembling designs)
        w = v.copy()
        w[n:] = np.array(drawn) + push * (v[n:] - np.array(drawn))
        w, norm = _levenberg_marquardt(residual, w, np.ones(len(w), dtype=bool))
        if norm < 1e-9 and _admissible(w[n:], radii):
            v = w
        got = _snap_one_by_one(residual, v, n, names, values, frozenset(first.drawn_tangents))
        if isinstance(got, str):
            why.append(got)
            continue
        snapped, w, res = got
        built = build(robot, key, design=dict(snapped))
        config = {s.symbol: float(x) for s, x in zip(built.mechanism.variables, w[:n])}
        return Adjusted(built, config, res)
    return why, best


def _admissible(lengths: Any, radii: list[int]) -> bool:
    import numpy as np

    return bool(np.all(np.isfinite(lengths)) and all(lengths[i] > 0 for i in radii) and np.all(np.abs(lengths) <= 8))


def _snap_one_by_one(residual: Any, v: Any, n: int, names: list[str], drawn: dict[str, sp.Rational],
                     tangents: frozenset[str] = frozenset()) -> tuple[dict[str, sp.Rational], Any, float] | str:
    """The lengths of a solution ``v`` snapped one at a time, the others and the configuration
    solved again after each (so that a relation the assembly needs between lengths, a2 = d4
    say, survives on a common grid); the coarsest grid of :data:`SNAP_DENOMINATORS` that
    still assembles, for each. ``(lengths, solution, residual)``, or why not (a sentence)."""
    import numpy as np

    fixed: dict[str, tuple[float, sp.Rational]] = {}
    free = np.ones(len(v), dtype=bool)
    for i, k in enumerate(names):
        free[n + i] = False
        left = []
        for den in SNAP_DENOMINATORS:
            q = _snapped(float(v[n + i]), drawn[k], fixed, den, k in tangents)
            w = v.copy()
            w[n + i] = float(q)
            w, res = _levenberg_marquardt(residual, w, free)
            if res < ASSEMBLY_TOL:
                fixed[k] = (float(v[n + i]), q)
                v = w
                break
            left.append(f"{res:.1g}")
        else:
            grids = f"1/{SNAP_DENOMINATORS[0]} ... 1/{SNAP_DENOMINATORS[-1]}"
            rest = ", ".join(names[i + 1:])
            return (f"{k} leaves residuals {', '.join(left)} on the grids {grids} with the lengths before it "
                    "rational: the assembling designs satisfy a relation between these values"
                    + (f" that {rest} do not enter" if rest else ""))
    return {k: q for k, (_, q) in fixed.items()}, v, res
