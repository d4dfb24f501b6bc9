"""One of the paper's equations as gasing computed it, and the product the equations share."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from ..algebra import exterior
from ..algebra.ring import Poly, TrigRing

__all__ = ["Equation", "ring_dot"]


@dataclass(frozen=True)
class Equation:
    """One of the paper's equations: its number, what it says, and gasing's value.

    ``latex`` is rendered from ``value`` (and the joints' names), never written by hand;
    ``holds`` says whether an identity the paper states holds exactly (None where the
    equation states no identity).
    """

    number: str
    title: str
    latex: str
    value: object = field(default=None, compare=False, repr=False)
    holds: bool | None = None

    def _repr_latex_(self) -> str:
        return r"$$" + self.latex + r"\tag{" + self.number + "}$$"


def ring_dot(ring: TrigRing, u: Sequence[Any], v: Sequence[Any]) -> Poly:
    """The Euclidean product ``u · v`` of two G6 coordinate vectors of ring elements, reduced
    (the ``S_i · D_k`` of Eqs. 18-20 and 26; ``S · W~`` is the reciprocal product)."""
    return ring.reduce(exterior.dot(u, v, ring.zero))
