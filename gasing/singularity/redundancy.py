"""Redundant constraints and redundant actuation (DESIGN §7)."""

from __future__ import annotations

from ..errors import MechanismError

__all__ = ["redundant_conditions"]


def redundant_conditions(mechanism, ring, kin, values, systems):
    n = mechanism.dimension
    total = sum(len(leg.actuated) for leg in systems)
    active = sum(len(leg.indices("active")) for leg in systems)
    dummies = sum(len(leg.indices("dummy")) for leg in systems)
    raise MechanismError(
        f"mechanism {mechanism.name!r}: {active} active and {dummies} dummy joints give {total} duals, "
        f"but Eq. (15) needs {n} (one per dimension of the {mechanism.subspace} twist space); with these "
        f"legs the mechanism needs {n - dummies} active joints"
    )
