"""The inputs of parroblib's Maple inverse Jacobians (``*_Jinv.m``) for a robot gasing built.

parroblib ships, for some robots, ``sym_<class>/<kinematics>/hd_G<g>P<p>A<a>/<robot>_Jinv.m``:
straight-line MATLAB that Maple (the HybrDyn toolbox) wrote, ``Jinv = <robot>_Jinv(xP, qJ, pkin,
koppelP, legFrame)``. :mod:`gasing.importers.maple` parses it as data; this module says what to
feed it, as learnt from the conventions of the three projects' own files (nothing copied):

* **Output.** ``Jinv`` [n x n], n the platform's degrees of freedom: row i is leg i's actuated
  joint rate (one actuated joint per leg; parroblib_generate_mapleinput writes them as the
  ``AKTIV`` vector) for a unit platform velocity ``sD`` in the class's coordinates — the velocity of
  the platform frame's origin and the angular velocity about the base axes (2T1R ``(vx, vy,
  ωz)``; 3T0R ``(vx, vy, vz)``; 3T1R ``(vx, vy, vz, ωz)``; 3T3R ``(v; ω)``; ParRob.jacobi_qa_x
  multiplies it by the Euler-angle Jacobian only afterwards, which does not change its rank
  away from gimbal lock). For 3T0R and 3T1R it is the inverse Jacobian *within the intended
  motion*: a platform motion outside it (a constraint singularity) is not seen by it.
* **xP** (``ParRob.convert_parameter_class2toolbox``: ``x(I_EE)``): the platform pose's intended
  coordinates, in the order x, y, z, φx, φy, φz of those the class has; the rotation of
  3T3R is XYZ Euler angles, ``Rx(φx) Ry(φy) Rz(φz)`` (the ``xyz`` of the Maple input's
  ``xE_s``), which is gasing's free pose (:data:`~gasing.importers.parroblib.CLASSES`).
* **qJ** [NQJ_LEG_bc x nleg]: column i is leg i, row j its joint coordinate j (``q`` of
  serroblib's MDH, θ = q + offset or d = q + offset), for the first ``NQJ_LEG_bc`` joints only:
  those that place the leg's platform coupling point ("bc" = before the cut joint; the
  joints after it, a U or S joint at the coupling point, do not move that point). It is the
  row count the file's header documents (``qJ [3x4]``): 2 for 2T1R, 3 for the spatial classes.
* **pkin**: the leg's kinematic parameters in the order the header documents
  (``pkin=[a2,a3,alpha2,d1]'``): serroblib's symbolic MDH cells of the (variant) chain, lengths
  and angles in radians. Their values are those gasing drew (``Built.lengths``, and the angle of
  ``Built.angles``' cosine and sine), or the value the actuation table fixes for a structural
  angle (``p``/``b`` 0, ``o`` π/2). ``[dummy]`` (a chain without parameters) is one 0.
* **koppelP** [nleg x 3]: the platform coupling points B_i in platform coordinates (rows: legs),
  ``r_P_B_all'`` of ``align_platform_coupling``: P1–P3 and P7–P10 on the circle of the platform
  radius at 2π(i-1)/nleg; P4–P6 three pairs at 0°, 120°, 240°, the two points of a pair the
  pair distance apart (radius / 2, as parroblib_create_robot_class sets it) across the radius.
* **legFrame** [nleg x 3]: the XYZ Euler angles ``phi_W_0`` of each leg's base frame,
  ``R = Rx(a) Ry(b) Rz(c)``, from ``align_base_coupling`` with β_i = 2π(i-1)/nleg (pairs:
  γ = 0°, 120°, 240°): G1, G5 ``(0, 0, π/2 + β)``; G2, G6 ``(-π/2, -β, -π/2)``; G3, G7
  ``(-π/2, -π/2 - β, 0)``; G4, G8 the angles of ``Rz(π/2 + β) Rx(-30°)`` (cone and pyramid
  angle 30°, parroblib_create_robot_class); G9 ``(π/2, 0, π/2)``; G10 ``0``. The Maple code of a
  method reads only the entries its method leaves free (parroblib_generate_mapleinput's
  ``leg_frame``: G1/G5 the third, G2/G3/G6/G7 the second, G4/G8 all three; 2T1R always the
  third), so the fixed entries must be the ones above. The base positions are no input: they do
  not change the velocity relation.

Everything is returned as float numpy arrays (:func:`inputs`); nothing read is executed.
"""

from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np

from ..errors import SpecError
from . import maple
from .parroblib import Built, structural_angles

__all__ = ["documented_shape", "leg_frames", "coupling_points", "parameter_values", "pose_values", "inputs",
           "bc_joints"]

_SHAPE = re.compile(r"^%\s*(?P<name>[A-Za-z]+)\s*\[(?P<rows>[0-9]+)x(?P<cols>[0-9]+)\]", re.MULTILINE)
_HEADER_LIMIT = 64 * 1024
_CONE = math.pi / 6  # G4 cone / G8 pyramid angle (parroblib_create_robot_class)


def documented_shape(path: str | Path, name: str) -> tuple[int, int]:
    """The shape ``[rows x cols]`` the file's header documents for an input (``% qJ [3x4]``)."""
    try:
        text = Path(path).read_text(encoding="utf-8", errors="replace")[:_HEADER_LIMIT]
    except OSError as err:
        raise SpecError(f"{path}: cannot be read ({err.strerror})") from None
    for m in _SHAPE.finditer(text):
        if m.group("name") == name:
            return int(m.group("rows")), int(m.group("cols"))
    raise SpecError(f"{path}: the header documents no shape for {name}")


def _rx(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[1.0, 0, 0], [0, c, -s], [0, s, c]])


def _rz(a: float) -> np.ndarray:
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])


def euler_xyz_angles(R: np.ndarray) -> tuple[float, float, float]:
    """``(a, b, c)`` with ``R = Rx(a) Ry(b) Rz(c)`` (the branch with cos b > 0)."""
    a = math.atan2(-R[1, 2], R[2, 2])
    b = math.atan2(R[0, 2], math.hypot(R[0, 0], R[0, 1]))
    c = math.atan2(-R[0, 1], R[0, 0])
    return a, b, c


def _circle_angles(nleg: int) -> list[float]:
    return [2 * math.pi * i / nleg for i in range(nleg)]


def _pair_angles() -> list[float]:
    return [2 * math.pi * i / 3 for i in range(3) for _ in (1, 2)]


def leg_frames(built: Built) -> np.ndarray:
    """``legFrame`` [nleg x 3] (module docstring)."""
    robot = built.robot
    m, n = robot.base_method, robot.nleg
    if robot.dof_class in ("2T0R", "2T1R"):
        m = 1
    if m in (5, 6, 7, 8):
        if n != 6:
            raise SpecError(f"parroblib {robot.name}: base coupling G{m} is defined for 6 legs only")
        angles = _pair_angles()
    else:
        angles = _circle_angles(n)
    rows = []
    for b in angles:
        if m in (1, 5):
            rows.append((0.0, 0.0, math.pi / 2 + b))
        elif m in (2, 6):
            rows.append((-math.pi / 2, -b, -math.pi / 2))
        elif m in (3, 7):
            rows.append((-math.pi / 2, -math.pi / 2 - b, 0.0))
        elif m in (4, 8):
            rows.append(euler_xyz_angles(_rz(math.pi / 2 + b) @ _rx(-_CONE)))
        elif m == 9:
            rows.append((math.pi / 2, 0.0, math.pi / 2))
        elif m == 10:
            rows.append((0.0, 0.0, 0.0))
        else:
            raise SpecError(f"parroblib {robot.name}: base coupling method G{m} is not defined")
    return np.array(rows, dtype=float)


def coupling_points(built: Built) -> np.ndarray:
    """``koppelP`` [nleg x 3] (module docstring), from the platform radius gasing drew."""
    robot = built.robot
    m, n = robot.platform_method, robot.nleg
    r = float(built.lengths["platform_radius"])
    if m in (4, 5, 6):
        if n != 6:
            raise SpecError(f"parroblib {robot.name}: platform coupling P{m} is defined for 6 legs only")
        d = r / 2
        rows = []
        for i in range(3):
            g = 2 * math.pi * i / 3
            for j in (1, 2):
                rows.append(_rz(g) @ np.array([r, (-1) ** j * d / 2, 0.0]))
        return np.array(rows)
    if m not in (1, 2, 3, 7, 8, 9, 10):
        raise SpecError(f"parroblib {robot.name}: platform coupling method P{m} is not defined")
    return np.array([[r * math.cos(b), r * math.sin(b), 0.0] for b in _circle_angles(n)])


def parameter_values(built: Built, names: tuple[str, ...]) -> np.ndarray:
    """``pkin`` for the documented parameter names (module docstring)."""
    robot = built.robot
    structural = structural_angles(robot.chain)
    codes = robot.structural_names if robot.structural_names and not any(
        s.startswith("Winkel") for s in robot.structural_names) else structural
    out = []
    for name in names:
        if name in built.lengths:
            out.append(float(built.lengths[name]))
        elif name in built.angles:
            c, s = built.angles[name]
            out.append(math.atan2(float(s), float(c)))
        elif name == "dummy":
            out.append(0.0)
        elif name in codes:
            k = codes.index(name)
            code = robot.structural[k] if k < len(robot.structural) else "a"
            if code in ("p", "b"):
                out.append(0.0)
            elif code == "o":
                out.append(math.pi / 2)
            else:
                raise SpecError(f"parroblib {robot.name}: pkin {name} has no value (structural code {code!r})")
        else:
            raise SpecError(f"parroblib {robot.name}: pkin {name} is not a parameter of chain {robot.chain.name}")
    return np.array(out, dtype=float)


def pose_values(built: Built, config: dict) -> np.ndarray:
    """``xP``: the free pose's values at a configuration, in the class's order."""
    by_name = {str(k): float(v) for k, v in config.items()}
    return np.array([by_name[str(s)] for s in built.pose], dtype=float)


def bc_joints(path: str | Path, built: Built) -> int:
    """NQJ_LEG_bc: the joints per leg that ``qJ`` holds (the header's row count)."""
    rows, cols = documented_shape(path, "qJ")
    if cols != built.robot.nleg or rows > len(built.robot.chain.joints):
        raise SpecError(f"{path}: qJ [{rows}x{cols}] does not fit {built.robot.nleg} legs of "
                        f"{len(built.robot.chain.joints)} joints")
    return rows


def inputs(built: Built, path: str | Path, config: dict) -> dict[str, np.ndarray]:
    """The keyword arguments of :meth:`~gasing.importers.maple.MatlabFunction.evaluate` for the
    file ``path`` at an assembled configuration ``config`` (``{symbol: value}``) of ``built``."""
    nbc = bc_joints(path, built)
    by_name = {str(k): float(v) for k, v in config.items()}
    qJ = np.array([[by_name[str(q)] for q in leg[:nbc]] for leg in built.leg_variables], dtype=float).T
    return {
        "xP": pose_values(built, config),
        "qJ": qJ,
        "pkin": parameter_values(built, maple.documented_vector(path, "pkin")),
        "koppelP": coupling_points(built),
        "legFrame": leg_frames(built),
    }
