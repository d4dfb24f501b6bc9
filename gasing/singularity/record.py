"""The derivation's records: frozen values the engine builds once and every part reads.

* :class:`LegSystem` — one leg's screws after expansion (U -> 2, S -> 3, C -> 2) and dummy
  completion, built complete;
* :class:`Context` — what the engine's functions share while they derive (the mechanism, the
  ring, the kinematics, the parameter values substituted, the legs' systems, the motion space
  with its centre in the ring): one argument instead of five;
* :class:`Derivation` — everything derived, in ring form, which the parts of an analysis read.

This module imports nothing else of :mod:`gasing.singularity`, so that every engine module can
name these types without an import circle (tests/test_layers.py forbids circles).
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import numpy as np
import sympy as sp

from ..algebra.ring import Poly, TrigRing
from ..algebra.space import MotionSpace
from ..mechanism.kinematics import Kinematics
from ..mechanism.model import Mechanism

if TYPE_CHECKING:
    from ..mechanism.model import Leg

__all__ = ["LegSystem", "Context", "Derivation", "ConstraintBlade"]

#: ``(conditions, {leg: h_j}, complete)``: the constraint's conditions as the derivation computes them.
ConstraintBlade = tuple[list[Poly], dict[int, Poly], bool]


@dataclass(frozen=True)
class LegSystem:
    """The screws of one leg after expansion (U -> 2, S -> 3, C -> 2) and dummy completion.

    ``screws`` are in the twist space V (6-D, or 3-D for planar and spherical mechanisms);
    ``names`` and ``roles`` run alongside; ``auto_dummies`` counts the dummies gasing added
    (named ``<leg>Sd1``, ``<leg>Sd2`` ...).
    """

    name: str
    names: tuple[str, ...]
    roles: tuple[str, ...]  # "active", "passive" or "dummy", one per screw
    screws: tuple[tuple[Any, ...], ...]  # tuples of ring elements (Poly), or of exact numbers
    auto_dummies: int = 0
    generating: bool = False
    leg: Leg | None = None  # the model's Leg for an anchored leg

    def __post_init__(self) -> None:
        object.__setattr__(self, "names", tuple(self.names))
        object.__setattr__(self, "roles", tuple(self.roles))
        object.__setattr__(self, "screws", tuple(tuple(s) for s in self.screws))
        if not len(self.names) == len(self.roles) == len(self.screws):
            raise ValueError(f"leg {self.name!r}: names, roles and screws must run alongside")

    def indices(self, *roles: str) -> list[int]:
        """Positions of the joints with one of the given roles."""
        return [i for i, r in enumerate(self.roles) if r in roles]

    @property
    def passive(self) -> list[tuple[Any, ...]]:
        """The passive joints' screws."""
        return [self.screws[i] for i in self.indices("passive")]

    @property
    def actuated(self) -> list[int]:
        """Positions of the active and dummy joints: the duals of Eq. (15)."""
        return self.indices("active", "dummy")


@dataclass(frozen=True, eq=False)
class Context:
    """What the engine's functions share while they derive: the mechanism, its ring, the
    kinematics in that ring, the parameter values substituted (all of them when numeric), the
    legs' complete screw systems and the motion space (its centre in the ring)."""

    mechanism: Mechanism
    ring: TrigRing
    kinematics: Kinematics
    values: Mapping[sp.Symbol, sp.Expr]
    systems: tuple[LegSystem, ...] = ()
    space: MotionSpace = field(default_factory=MotionSpace)

    @property
    def dimension(self) -> int:
        """N, the dimension of the twist space."""
        return self.space.dimension

    def with_systems(self, systems: tuple[LegSystem, ...]) -> Context:
        """The same context with the legs' systems (once they are built complete)."""
        return Context(self.mechanism, self.ring, self.kinematics, self.values, tuple(systems), self.space)


@dataclass(frozen=True, eq=False)
class Derivation:
    """Everything the engine derived, in ring form: the result the parts of an analysis
    (:class:`~gasing.analysis.Analysis`) read. Built once by :func:`~.derive.derive`; the
    constraint (Eq. 22), which can be far larger than the reduced condition, is computed when
    first asked for, by ``constraint_of``."""

    context: Context
    base: int
    reduced: Poly  # the wedge of the legs' primitive blades of non-freedom
    contents: dict[int, Poly | None]  # leg index -> g_j split off that leg's blade of non-freedom
    leg_duals: dict[int, tuple[Poly, ...]]  # leg index -> primitive dual, for a_j = 1 legs
    closures: list[tuple[str, Poly]]  # (label, closure equation)
    constraint_of: Callable[[Context, str], ConstraintBlade] = field(repr=False)
    parametrisation: Poly | None = None  # content of the free pose's twist basis (or None)
    conditions: list[Poly] = field(default_factory=list)  # vanishing together (redundant actuation)
    redundancy: str = "none"

    @property
    def mechanism(self) -> Mechanism:
        return self.context.mechanism

    @property
    def ring(self) -> TrigRing:
        return self.context.ring

    @property
    def kinematics(self) -> Kinematics:
        return self.context.kinematics

    @property
    def values(self) -> Mapping[sp.Symbol, sp.Expr]:
        """The parameters substituted (all of them when numeric)."""
        return self.context.values

    @property
    def legs(self) -> tuple[LegSystem, ...]:
        return self.context.systems

    @property
    def dimension(self) -> int:
        return self.mechanism.dimension

    @functools.cached_property
    def center(self) -> np.ndarray | None:
        """A spherical mechanism's centre as floats (parameters substituted), else None."""
        mech = self.mechanism
        if mech.subspace != "spherical":
            return None
        return np.array([float(sp.sympify(x).xreplace(dict(self.values)).xreplace(mech.parameters))
                         for x in mech.center])

    @functools.cached_property
    def space(self) -> MotionSpace:
        """The motion space, its centre (spherical) as floats: restricts and embeds numeric screws."""
        c = self.center
        return MotionSpace(self.mechanism.subspace, None if c is None else tuple(float(x) for x in c))

    @functools.cached_property
    def _constraint_blade(self) -> ConstraintBlade:
        return self.constraint_of(self.context, self.redundancy)

    @property
    def constraint(self) -> list[Poly]:
        """Ring elements: the coefficients of the wedge of the dummy duals (primitive), Eq. (22);
        with redundant constraints (where that wedge vanishes identically) the minors whose common
        zeros are where the constraint wrenches lose rank. Computed when first asked for (it can
        be far larger than the reduced condition)."""
        return self._constraint_blade[0]

    @property
    def constraint_contents(self) -> dict[int, Poly]:
        """Leg index -> h_j, split off that leg's constraint wrenches."""
        return self._constraint_blade[1]

    @property
    def constraint_complete(self) -> bool:
        """False when redundant constraints gave more rank minors than were formed
        (:func:`~.redundancy.constraint_rank_conditions`): the conditions are then a subset."""
        return self._constraint_blade[2]
