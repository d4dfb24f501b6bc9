"""The motion space of a mechanism: its dimension, its coordinates among G6's, its centre.

A screw is written in G6 as 6 coordinates (ω; v_O) (docs/design.md §2). A mechanism moves in

* the whole screw space (``spatial``, 6-D);
* the plane (``planar``): twists (ω_z; v_x, v_y), the coordinates e3, e4, e5 (Eqs. 16-17);
* the rotations about a centre c (``spherical``): once the moments are taken about c
  (v_c = v_O + ω × c = v_O - c × ω), the twists (ω), the coordinates e1, e2, e3.

:class:`MotionSpace` is the one home of these coordinates. It restricts a 6-coordinate screw to
the space (moving a spherical screw's moment to the centre first) and embeds a vector of the
space back, for exact screws (ring elements, with an optional ``reduce``) and floats alike:

* :meth:`MotionSpace.embed` — a dual or a blade coordinate: in place, zero elsewhere (the frame
  with the centre at the origin);
* :meth:`MotionSpace.embed_twist` — a twist of the space as a world screw (ω; v_O): for a
  spherical space v_O = c × ω, the rotation about the centre.

>>> MotionSpace("planar").restrict((0, 0, 1, 2, 3, 0))
((1, 2, 3), (0, 0, 0))
>>> MotionSpace("planar").embed((1, 2, 3))
(0, 0, 1, 2, 3, 0)
>>> s = MotionSpace("spherical", (1, 0, 0))
>>> s.embed_twist((0, 0, 1))      # a rotation about z through (1, 0, 0): v_O = c × ω
(0, 0, 1, 0, -1, 0)
>>> s.restrict(s.embed_twist((0, 0, 1)))
((0, 0, 1), (0, 0, 0))
>>> s.g6_indices((0, 2)), MotionSpace("planar").g6_indices((0, 2))
((0, 2), (2, 4))
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

__all__ = ["MotionSpace", "SUBSPACES", "COORDINATES", "DIMENSIONS"]

#: The motion spaces, by name.
SUBSPACES = ("spatial", "planar", "spherical")

#: The 0-based G6 coordinates each motion space keeps: planar (ω_z; v_x, v_y) in e3, e4, e5;
#: spherical ω (moments about the centre) in e1, e2, e3.
COORDINATES: dict[str, tuple[int, ...]] = {"spatial": (0, 1, 2, 3, 4, 5), "planar": (2, 3, 4), "spherical": (0, 1, 2)}

#: The dimension of each motion space.
DIMENSIONS = {k: len(v) for k, v in COORDINATES.items()}


def _cross(u: Sequence[Any], v: Sequence[Any]) -> tuple[Any, Any, Any]:
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


@dataclass(frozen=True)
class MotionSpace:
    """A motion space: ``kind`` (spatial, planar, spherical) and, for a spherical one, its
    ``center`` (exact numbers, ring elements or floats; None is the origin)."""

    kind: str = "spatial"
    center: tuple[Any, ...] | None = None

    def __post_init__(self) -> None:
        if self.kind not in COORDINATES:
            raise ValueError(f"motion space must be one of {', '.join(SUBSPACES)}, got {self.kind!r}")
        if self.center is not None:
            object.__setattr__(self, "center", tuple(self.center))

    @property
    def dimension(self) -> int:
        """N: 6 in space, 3 in the plane or about a point."""
        return DIMENSIONS[self.kind]

    @property
    def coordinates(self) -> tuple[int, ...]:
        """The 0-based G6 coordinates the space keeps, in the space's order."""
        return COORDINATES[self.kind]

    @property
    def outside(self) -> tuple[int, ...]:
        """The 0-based G6 coordinates a screw of the space has zero."""
        return tuple(i for i in range(6) if i not in self.coordinates)

    def with_center(self, center: Sequence[Any] | None) -> MotionSpace:
        """The same space with its centre given in another number type (exact, ring, float)."""
        return MotionSpace(self.kind, None if center is None else tuple(center))

    def about_center(self, screw: Sequence[Any], reduce: Callable[[Any], Any] | None = None) -> list[Any]:
        """A screw (ω; v_O) with its moment taken about the centre (spherical), else as it is."""
        s = list(screw)
        if self.kind == "spherical" and self.center is not None:
            u = s[:3]
            cxu = _cross(self.center, u)  # v_c = v_O - c × ω
            s = u + [(m - x) if reduce is None else reduce(m - x) for m, x in zip(s[3:], cxu)]
        return s

    def restrict(
        self, screw: Sequence[Any], reduce: Callable[[Any], Any] | None = None
    ) -> tuple[tuple[Any, ...], tuple[Any, ...]]:
        """A 6-coordinate screw (ω; v_O) in the space's coordinates, and its coordinates outside
        the space (all zero for a screw of the space); a spherical screw's moment is moved to the
        centre first."""
        s = self.about_center(screw, reduce)
        return tuple(s[i] for i in self.coordinates), tuple(s[i] for i in self.outside)

    def embed(self, v: Sequence[Any], zero: Any = 0) -> tuple[Any, ...]:
        """A vector of the space as its 6 G6 coordinates, ``zero`` elsewhere (a dual or a blade
        coordinate; for a spherical space, in the frame with the centre at the origin)."""
        if self.kind == "spatial":
            return tuple(v)
        out = [zero] * 6
        for x, i in zip(v, self.coordinates):
            out[i] = x
        return tuple(out)

    def embed_twist(self, t: Sequence[Any], zero: Any = 0) -> tuple[Any, ...]:
        """A twist of the space as a world screw (ω; v_O): for a spherical space the rotation
        about the centre, v_O = c × ω (the inverse of :meth:`restrict` on screws of the space)."""
        out = list(self.embed(t, zero))
        if self.kind == "spherical" and self.center is not None and any(self.center):
            out[3:] = _cross(self.center, out[:3])
        return tuple(out)

    def g6_indices(self, key: Sequence[int]) -> tuple[int, ...]:
        """0-based indices of the space's basis (a blade's key) as 0-based G6 indices."""
        return tuple(self.coordinates[i] for i in key)
