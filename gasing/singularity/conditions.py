"""The singularity polynomials of a derivation and their factors (Eqs. 15-27).

:class:`Conditions` is the factor report of an analysis: the essential condition (the
product of the essential factors), the reduced condition it comes from (Eqs. 21/27),
the constraint-singularity conditions (Eq. 22), every factor with what it means, and the
dummy-dependent scalar relating the literal Eq. (15) to the reduced condition. It prints
itself through sympy's printing protocol (``sp.latex(conditions)``, ``sp.sstr``).
"""

from __future__ import annotations

import functools
from typing import Any

import sympy as sp

from ..algebra.ring import Poly
from ..errors import ConfigurationError, NoSingleConditionError
from ..text import html_table, shorten
from .derive import Derivation
from .factors import Factor, factorise, normalise
from .numeric import Evaluator
from .verify import spurious_scalar

__all__ = ["Conditions", "WHICH"]

#: What :meth:`Conditions.expressions` (and ``Analysis.lambdify``) can give.
WHICH = ("condition", "conditions", "reduced", "constraint", "closure")


class Conditions:
    """The singularity polynomials of one derivation, in ring form and as sympy expressions.

    ``factors`` are every factor of the reduced condition; ``element`` the essential
    condition as a ring element (``None`` for redundant actuation without a single
    polynomial), ``elements`` the polynomials that vanish together at the singularities.
    """

    def __init__(self, derivation: Derivation, evaluator: Evaluator):
        self.derivation = derivation
        ring = derivation.ring
        self.factors: tuple[Factor, ...]
        self.element: Poly | None
        if derivation.reduced:
            factors, essential = factorise(derivation, evaluator)
            self.factors = tuple(factors)
            product = ring.one
            for f, m in essential:
                product = product * f**m
            self.element = ring.reduce(product) if essential else ring.one
            self.elements: list[Poly] = [self.element]
        else:  # redundant actuation: no single polynomial, the minors vanish together
            self.factors = ()
            self.element = None
            self.elements = list(derivation.conditions)
        self.closures: list[tuple[str, sp.Expr]] = [(label, ring.to_expr(c)) for label, c in derivation.closures]

    @property
    def name(self) -> str:
        """The mechanism's name."""
        return self.derivation.mechanism.name

    def single(self) -> Poly:
        """The essential condition as a ring element; raises
        :class:`~gasing.errors.NoSingleConditionError` for redundant actuation without one."""
        if self.element is None:
            raise NoSingleConditionError(
                f"mechanism {self.name!r}: redundant {self.derivation.redundancy} — no single polynomial vanishes "
                f"exactly at the singularities; they are where all {len(self.elements)} polynomials of "
                "Analysis.conditions vanish together"
            )
        return self.element

    @functools.cached_property
    def condition(self) -> sp.Expr:
        """The essential singularity polynomial (see :meth:`single`)."""
        return self.derivation.ring.to_expr(self.single())

    @functools.cached_property
    def conditions(self) -> list[sp.Expr]:
        """``[condition]``, or the maximal minors that vanish together (redundant actuation)."""
        if self.element is not None:
            return [self.condition]
        return [self.derivation.ring.to_expr(c) for c in self.elements]

    @functools.cached_property
    def reduced(self) -> sp.Expr:
        """The reduced condition itself (Eqs. 21/27), all factors, expanded."""
        return self.derivation.ring.to_expr(self.derivation.reduced)

    @functools.cached_property
    def constraint_elements(self) -> list[Poly]:
        """The constraint polynomials (ring elements), primitive, without repeats, sorted."""
        ring = self.derivation.ring
        constraint: list[Poly] = []
        seen = set()
        for c in self.derivation.constraint:
            if not c:
                continue
            c = normalise(ring, c)
            if c in seen:
                continue
            seen.add(c)
            constraint.append(c)
        constraint.sort(key=lambda c: (len(c), str(c)))
        return constraint

    @functools.cached_property
    def constraint(self) -> list[sp.Expr]:
        """Expressions vanishing together exactly at constraint singularities (Eq. 22)."""
        return [self.derivation.ring.to_expr(c) for c in self.constraint_elements]

    @functools.cached_property
    def constraint_factors(self) -> list[tuple[sp.Expr, str]]:
        """``(expr, leg)`` split off each leg's constraint wrenches (where it degenerates)."""
        d = self.derivation
        return [(d.ring.to_expr(normalise(d.ring, h)), d.legs[j].name)
                for j, h in sorted(d.constraint_contents.items()) if not h.is_ground]

    def of_kind(self, kind: str) -> tuple[Factor, ...]:
        """The factors of one kind (``"essential"``, ``"leg"``, ``"design"``...)."""
        return tuple(f for f in self.factors if f.kind == kind)

    @functools.cached_property
    def dummy_scalar(self) -> sp.Expr:
        """Π σ_j det(S^j)^(a_j-1) Π g_j: Eq. (15) over the reduced condition (dummy-dependent)."""
        return spurious_scalar(self.derivation)

    def terms(self, which: str = "condition") -> int:
        """Number of terms of the expanded ``"condition"`` or ``"reduced"`` polynomial."""
        p = {"condition": self.element, "reduced": self.derivation.reduced}[which]
        if p is None:
            return sum(len(c) for c in self.elements)
        return len(p)

    def expressions(self, which: str) -> Any:
        """The expression(s) named by ``which`` (one of :data:`WHICH`): one expression for
        ``"condition"`` and ``"reduced"``, a list for the others."""
        if which == "condition":
            return self.condition
        if which == "reduced":
            return self.reduced
        if which == "constraint":
            return list(self.constraint)
        if which == "conditions":
            return list(self.conditions)
        if which == "closure":
            return [c for _, c in self.closures]
        raise ConfigurationError(
            f"which must be 'condition', 'conditions', 'reduced', 'constraint' or 'closure', got {shorten(repr(which))}"
        )

    # -- printing (sympy's protocol: a fresh printer per call, no state) ----------
    def _equations(self) -> list[sp.Eq]:
        return [sp.Eq(c, 0) for c in self.conditions]

    def _latex(self, printer: Any) -> str:
        return r" \wedge ".join(printer._print(e) for e in self._equations())

    def _sympystr(self, printer: Any) -> str:
        return " and ".join(f"{printer._print(c)} = 0" for c in self.conditions)

    def _repr_latex_(self) -> str:
        return "$" + sp.latex(sp.Eq(self.condition, 0)) + "$"

    def _repr_html_(self) -> str:
        return html_table([f.html_cells() for f in self.factors], header=Factor.HTML_HEADER)

    def __repr__(self) -> str:
        return f"<Conditions of {self.name}: {len(self.elements)} polynomial(s), {len(self.factors)} factors>"

