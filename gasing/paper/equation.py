"""One of the paper's equations as gasing computed it."""

from __future__ import annotations

from dataclasses import dataclass, field

__all__ = ["Equation"]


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

    def _repr_latex_(self):
        return r"$$" + self.latex + r"\tag{" + self.number + "}$$"
