"""The paper's equations (16)-(27), reproduced from gasing's objects.

Each :class:`Equation` carries the paper's formula — rendered from the legs' joint
names and the computed values — and the value gasing computed for it:

* :mod:`.four_bar` — Eqs. (16)-(22), the four-bar done literally in G6 with the
  restricting subspace ``e126`` appended (Eqs. 16-17) and the chain of equalities of
  Eq. (20) evaluated with galgebra's geometric product;
* :mod:`.rrprr` — Eqs. (23)-(27), the 5-dof manipulator, with the sign of Eq. (26)
  established by Jacobi's theorem rather than copied;
* :mod:`.figures` — the configurations of Figs. 1b, 2 and 4;
* :mod:`.notation` — the paper's notation in LaTeX (rendering only).
"""

from __future__ import annotations

from typing import TYPE_CHECKING

from .equation import Equation
from .figures import fig1b_configuration, fig2_configuration, fig4_configurations
from .four_bar import four_bar_equations
from .rrprr import rrprr_equations

if TYPE_CHECKING:
    from ..singularity.results import Results

__all__ = [
    "Equation",
    "equations",
    "four_bar_equations",
    "rrprr_equations",
    "fig1b_configuration",
    "fig2_configuration",
    "fig4_configurations",
]

#: The reference mechanisms and the equations that reproduce them.
_EQUATIONS = {"four_bar": four_bar_equations, "rrprr_3sps": rrprr_equations}


def equations(analysis: Results) -> tuple[Equation, ...]:
    """The paper's equations for a reference mechanism, in order.

    ``four_bar`` gives Eqs. (16)-(22), ``rrprr_3sps`` Eqs. (23)-(27).
    """
    name = analysis.mechanism.name
    if name not in _EQUATIONS:
        raise ValueError(
            f"the paper's equations are those of four_bar (16-22) and rrprr_3sps (23-27), not {name!r}"
        )
    return _EQUATIONS[name](analysis)
