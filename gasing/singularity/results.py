"""What the layers above the engine read from an analysis: the :class:`Results` protocol.

The paper's equations, the documents, the drawings and the verification take an analysis
(:class:`gasing.analysis.Analysis`, which satisfies this protocol) without importing it —
the façade sits above them all.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any, Protocol

import numpy as np
import sympy as sp

from ..algebra.ring import Poly
from ..algebra.trigpoly import TrigPoly
from ..mechanism.model import Mechanism
from .derive import Derivation
from .factors import Factor
from .solve import Roots
from .twist import Twist

__all__ = ["Results", "exact_polys"]


class Results(Protocol):
    """The members of an analysis that export, paper, regions and verification read."""

    @property
    def derivation(self) -> Derivation: ...
    @property
    def mechanism(self) -> Mechanism: ...
    @property
    def name(self) -> str: ...
    @property
    def numeric(self) -> bool: ...
    @property
    def dimension(self) -> int: ...
    @property
    def redundancy(self) -> str: ...
    @property
    def variables(self) -> tuple[sp.Symbol, ...]: ...
    @property
    def parameters(self) -> dict[sp.Symbol, sp.Expr]: ...
    @property
    def factors(self) -> tuple[Factor, ...]: ...
    @property
    def condition(self) -> sp.Expr: ...
    @property
    def condition_element(self) -> Poly | None: ...
    @property
    def conditions(self) -> list[sp.Expr]: ...
    @property
    def constraint(self) -> list[sp.Expr]: ...
    @property
    def constraint_free(self) -> bool: ...
    @property
    def constraint_summary(self) -> str: ...
    @property
    def closures(self) -> list[tuple[str, sp.Expr]]: ...
    @property
    def free_parameters(self) -> tuple[sp.Symbol, ...]: ...
    @property
    def leg_factors(self) -> tuple[Factor, ...]: ...
    @property
    def condition_poly(self) -> TrigPoly: ...
    @property
    def conditions_polys(self) -> list[TrigPoly]: ...
    @property
    def constraint_polys(self) -> list[TrigPoly]: ...
    @property
    def closure_polys(self) -> list[tuple[str, TrigPoly]]: ...

    def terms(self, which: str = "condition") -> int: ...
    def assemble(self, fixed: Mapping) -> list[dict[str, float]]: ...
    def solve(self, variable: str | sp.Symbol, fixed: Mapping | None = None) -> Roots: ...
    def uncontrollable_twist(self, config: Mapping, tol: float = ...) -> Twist: ...
    def evaluate(self, config: Mapping) -> dict[str, Any]: ...
    def lambdify(self, which: str = "condition") -> Callable[..., np.ndarray]: ...
    def screws_at(self, config: Mapping, closures: bool = True) -> dict[str, dict[str, np.ndarray]]: ...
    def duals(self, leg: str) -> dict[str, tuple[sp.Expr, ...]]: ...


def _is_view(analysis: Any, which: str, own: Any) -> bool:
    """Whether ``analysis.<which>`` (``own``, cached on the analysis) is still the view of its
    report's exact polynomial, not a value set on the analysis since."""
    report = getattr(analysis, "report", None)
    cached = getattr(report, "__dict__", {})
    member = {"closure": "closures"}.get(which, which)
    if member == "closures":
        return own is getattr(report, "closures", None)
    if member == "conditions":
        condition = analysis.__dict__.get("condition", cached.get("condition"))
        return own is cached.get("conditions") or (
            isinstance(own, list) and len(own) == 1 and own[0] is condition and _is_view(analysis, "condition", condition))
    return own is cached.get(member)


def exact_polys(analysis: Any, which: str) -> list[TrigPoly] | None:
    """The exact polynomials (:class:`~gasing.algebra.trigpoly.TrigPoly`) of ``which`` —
    ``"condition"`` (one), ``"conditions"``, ``"constraint"`` or ``"closure"`` — for a consumer
    that reads the table instead of parsing sympy; None when the analysis has none, or when its
    sympy member was set by hand since (then that expression is what counts)."""
    names = {"condition": "condition_poly", "conditions": "conditions_polys", "constraint": "constraint_polys",
             "closure": "closure_polys"}
    if which not in names or not hasattr(type(analysis), names[which]):
        return None
    member = {"closure": "closures"}.get(which, which)
    own = getattr(analysis, "__dict__", {}).get(member)
    if own is not None and not _is_view(analysis, which, own):
        return None
    if which == "conditions":  # [condition]: a condition set by hand counts too
        condition = getattr(analysis, "__dict__", {}).get("condition")
        if condition is not None and not _is_view(analysis, "condition", condition):
            return None
    polys = getattr(analysis, names[which])
    if which == "condition":
        return [polys]
    if which == "closure":
        return [p for _, p in polys]
    return list(polys)
