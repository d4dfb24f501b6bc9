"""The joint kinds of an anchored leg: one table that every layer reads.

A joint kind says, in one place,

* its letter (``R``) and name (``revolute``), and one line of documentation;
* the keys it takes besides ``kind``, ``name``, ``role`` and ``frame`` (``point``, ``axis``,
  ``axes``), and which of them it cannot do without;
* the roles it may have (a U or S joint is only passive);
* its elementary screws: a rotation or a translation along one of its axes (``axis``,
  ``axes[0]``, ``axes[1]``) or along a base axis (``x``, ``y``, ``z``: the three revolutes
  of a spherical joint), each either carrying the joint's role or always passive.

The model (:class:`~gasing.mechanism.model.Joint`) validates a joint against it, the spec
reader (:mod:`gasing.mechanism.spec`) takes its keys and required keys from it, the schema
generator (:mod:`gasing.mechanism.schema`) its keys, required keys and roles, the kinematics
(:meth:`~gasing.mechanism.kinematics.Kinematics.joint_screws`) its screws, and the paper's
notation (:mod:`gasing.paper.notation`) its letters. A new joint kind is one entry of
:data:`JOINT_KINDS`.

>>> JOINT_KINDS["C"].screw_names("2C")
['2C.1', '2C.2']
>>> JOINT_KINDS["C"].screw_roles("active")
['passive', 'active']
>>> JOINT_KINDS["U"].roles
('passive',)
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["Elementary", "JointKind", "JOINT_KINDS", "COMMON_KEYS", "BASE_AXES"]

#: Keys every joint takes, in the reader's order, before its kind's own.
COMMON_KEYS = ("kind", "name", "role", "frame")

#: The base frame's unit axes, by name (a spherical joint's three revolutes).
BASE_AXES = {"x": (1, 0, 0), "y": (0, 1, 0), "z": (0, 0, 1)}


@dataclass(frozen=True)
class Elementary:
    """One elementary screw of a joint.

    ``motion`` is ``"rotation"`` (a revolute through the joint's point) or ``"translation"``;
    ``axis`` names its direction: ``"axis"``, ``"axes[0]"``, ``"axes[1]"`` (the joint's own
    axes, in its frame) or ``"x"``, ``"y"``, ``"z"`` (the base frame's axes); ``driven``: the
    screw takes the joint's role (active, passive or dummy), else it is always passive.
    """

    motion: str
    axis: str
    driven: bool = True

    def __post_init__(self) -> None:
        if self.motion not in ("rotation", "translation"):
            raise ValueError(f"elementary screw: motion must be rotation or translation, got {self.motion!r}")
        if self.axis not in ("axis", "axes[0]", "axes[1]", *BASE_AXES):
            raise ValueError(f"elementary screw: unknown axis {self.axis!r}")


@dataclass(frozen=True)
class JointKind:
    """A kind of joint of an anchored leg (see the module's documentation)."""

    letter: str
    name: str
    geometry: tuple[str, ...]  # keys besides COMMON_KEYS, in the reader's order
    required: tuple[str, ...]  # of ``geometry``, the ones without a default
    roles: tuple[str, ...]  # allowed roles
    screws: tuple[Elementary, ...]
    text: str  # one line: what the joint is

    @property
    def keys(self) -> tuple[str, ...]:
        """Every key a joint of this kind takes (spec files, schema), in the reader's order."""
        return COMMON_KEYS + self.geometry

    @property
    def needs_point(self) -> bool:
        """Whether a screw of the joint is a rotation (its line needs a point)."""
        return any(e.motion == "rotation" for e in self.screws)

    def screw_names(self, name: str) -> list[str]:
        """The names of the joint's elementary screws: the joint's own for one screw,
        ``name.1``, ``name.2`` ... for several."""
        if len(self.screws) == 1:
            return [name]
        return [f"{name}.{k + 1}" for k in range(len(self.screws))]

    def screw_roles(self, role: str) -> list[str]:
        """The roles of the joint's elementary screws for a joint of role ``role``."""
        return [role if e.driven else "passive" for e in self.screws]


_ROLES = ("active", "passive", "dummy")

#: Every joint kind an anchored leg (or the generating leg's dummies) may use, by letter.
JOINT_KINDS: dict[str, JointKind] = {
    k.letter: k
    for k in (
        JointKind("R", "revolute", ("point", "axis"), ("point", "axis"), _ROLES,
                  (Elementary("rotation", "axis"),),
                  "a rotation about an axis through a point"),
        JointKind("P", "prismatic", ("axis",), ("axis",), _ROLES,
                  (Elementary("translation", "axis"),),
                  "a translation along an axis"),
        JointKind("U", "universal", ("point", "axes"), ("point", "axes"), ("passive",),
                  (Elementary("rotation", "axes[0]"), Elementary("rotation", "axes[1]")),
                  "two revolutes about two axes through one centre, base side first"),
        JointKind("S", "spherical", ("point",), ("point",), ("passive",),
                  tuple(Elementary("rotation", a) for a in BASE_AXES),
                  "three revolutes about the base axes x, y, z through one centre"),
        JointKind("C", "cylindrical", ("point", "axis"), ("point", "axis"), ("active", "passive"),
                  (Elementary("rotation", "axis", driven=False), Elementary("translation", "axis")),
                  "a rotation about and a translation along one axis; when active, the "
                  "translation is driven"),
    )
}
