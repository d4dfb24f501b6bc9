"""The singularity polynomials of a derivation and their factors (Eqs. 15-27).

:class:`Conditions` is the factor report of an analysis: the essential condition (the
product of the essential factors), the reduced condition it comes from (Eqs. 21/27),
the constraint-singularity conditions (Eq. 22), every factor with what it means, and the
dummy-dependent scalar relating the literal Eq. (15) to the reduced condition. It prints
itself through sympy's printing protocol (``sp.latex(conditions)``, ``sp.sstr``).
"""

from __future__ import annotations

import functools
import signal
import threading
from collections.abc import Callable
from typing import Any

import sympy as sp

from ..algebra import budget
from ..algebra.ring import Poly, TrigRing
from ..algebra.trigpoly import TrigPoly
from ..errors import ConfigurationError, NoSingleConditionError, TooLargeError, UnknownNameError
from ..text import html_table, shorten
from .derive import Derivation
from .factors import Factor, factor_normal_form, factorise, is_number, normalise
from .numeric import Evaluator
from .verify import spurious_scalar

__all__ = ["Conditions", "WHICH", "IDEAL_TEST_TERMS", "no_common_zero"]

#: What :meth:`Conditions.expressions` (and ``Analysis.lambdify``) can give.
WHICH = ("condition", "conditions", "reduced", "constraint", "closure")

#: Largest constraint system (total terms) whose common zeros are decided by a Gröbner basis:
#: small systems take milliseconds; sympy's Buchberger has no time limit, so larger ones (the
#: 3-RPS: about 17,000 terms) are left undecided rather than risk an unbounded computation.
IDEAL_TEST_TERMS = 60

#: Most generators (cosines, sines, lengths, parameters, radicals) such a system may involve.
IDEAL_TEST_GENERATORS = 6

#: Seconds the Gröbner basis may take (in the main thread, where a timer can stop it);
#: past it the question is left undecided.
IDEAL_TEST_SECONDS = 2.0


def no_common_zero(ring: TrigRing, elements: list[Poly]) -> bool:
    """True when the polynomials provably have no common zero, real or complex: their ideal
    together with the ring's relations (cos² + sin² = 1 of each angle, r² = k of each √k)
    contains 1, i.e. its reduced Gröbner basis is ``[1]``. False when that is not shown —
    there is a common zero, or the system is too large to decide in bounded time (more than
    :data:`IDEAL_TEST_TERMS` terms or :data:`IDEAL_TEST_GENERATORS` generators, or a basis
    not done in :data:`IDEAL_TEST_SECONDS`).

    One non-constant element needs no basis: it always has a complex zero on the ring's
    variety (a product of complex circles and lines, irreducible), because over a real field
    the only units of the circle's coordinate ring are the constants — c + i·s is a unit only
    over ℚ(i)."""
    if not elements:
        return False
    if any(e.is_ground for e in elements):  # a non-zero constant never vanishes
        return any(bool(e) for e in elements if e.is_ground)
    if len(elements) == 1 or sum(len(e) for e in elements) > IDEAL_TEST_TERMS:
        return False
    used = {i for e in elements for m in e.monoms() for i, k in enumerate(m) if k}
    syms = ring.gen_symbols
    relations = []
    for ic, is_ in list(ring.trig_pairs) + list(ring.constant_pairs):
        if {ic, is_} & used:
            used |= {ic, is_}
            relations.append(syms[ic] ** 2 + syms[is_] ** 2 - 1)
    for ir, k in ring.radical_index:
        if ir in used:
            relations.append(syms[ir] ** 2 - k)
    if len(used) > IDEAL_TEST_GENERATORS:
        return False
    gens = [syms[i] for i in sorted(used)]
    system = [e.as_expr() for e in elements] + relations
    basis = within_seconds(IDEAL_TEST_SECONDS, lambda: sp.groebner(system, *gens, order="grevlex", domain="QQ"))
    return basis is not None and list(basis.exprs) == [1]


def expanded_within_budget(a: Poly, b: Poly, where: str) -> None:
    """Before expanding ``a · b`` for a view (not for the derivation, which keeps its factors
    apart): raise :class:`~gasing.errors.TooLargeError` when the product may exceed
    :data:`~gasing.algebra.budget.TERM_LIMIT` terms (its bound, ``terms(a) × terms(b)``) — a
    6-RUS's 328,409-term essential factor times a leg's 30-term factor grew past 14 GB before
    (#18); its factors stay available, one by one, in ``Analysis.factors``."""
    bound = len(a) * len(b)
    if not (a.is_ground or b.is_ground) and bound > budget.TERM_LIMIT:
        raise TooLargeError(
            f"too large: {where}: the expanded product of {len(a)} and {len(b)} terms may have up to "
            f"{bound:.3g} terms (the limit is {budget.TERM_LIMIT}); the factors are in Analysis.factors "
            "(Factor.poly), the essential condition in Analysis.condition_poly"
        )
    budget.product(a, b, where)


class _OutOfTime(Exception):
    pass


def within_seconds(seconds: float, work: Callable[[], Any]) -> Any:
    """``work()``, or None when it takes more than ``seconds``: a real-time timer, in the main
    thread, when no timer is running already (a caller's own budget — a test's alarm — then
    bounds it); elsewhere ``work`` runs as the structural bounds before it allow."""
    if (threading.current_thread() is not threading.main_thread() or not hasattr(signal, "setitimer")
            or signal.getitimer(signal.ITIMER_REAL)[0]):
        return work()

    def stop(signum: int, frame: Any) -> None:
        raise _OutOfTime

    previous = signal.signal(signal.SIGALRM, stop)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        return work()
    except _OutOfTime:
        return None
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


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
        factors, essential = factorise(derivation, evaluator)
        self.factors = tuple(factors)
        self._essential = essential
        product = ring.one
        for f, m in essential:
            product = product * f**m
        self.element = ring.reduce(product) if essential else ring.one
        self.elements: list[Poly] = [self.element]
        minors = list(derivation.conditions)
        single = len(minors) == 1 and (minors[0].is_ground or minors[0] == derivation.reduced)
        if derivation.redundancy != "none" and not single and not no_common_zero(ring, minors):
            # redundancy without a single polynomial (:mod:`.redundancy`): the minors vanish
            # together exactly at the singularities (they may: not shown otherwise)
            self.element = None
            self.elements = minors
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
    def reduced_element(self) -> Poly:
        """Eq. (15) without its dummy-dependent scalar (:attr:`dummy_scalar`), as a ring element:
        the legs' contents Π_j g_j times the wedge of their primitive blades (Eqs. 21/27). It is
        exactly the product of :attr:`factors` with their multiplicities — the constant factor
        included — leaving out only a free pose's parametrisation factors (``in_reduced``
        False)."""
        d = self.derivation
        ring = d.ring
        p = d.reduced
        for j in sorted(d.contents):
            g = d.contents[j]
            if g is not None:
                expanded_within_budget(p, g, f"the reduced condition of {self.name!r} with leg {d.legs[j].name}'s factor")
                p = budget.result(ring.reduce(p * g), f"the reduced condition of {self.name!r}")
        return p

    @functools.cached_property
    def reduced(self) -> sp.Expr:
        """The reduced condition itself (Eqs. 21/27) with every leg factor, expanded: the product
        of :attr:`factors` (see :attr:`reduced_element`)."""
        return self.derivation.ring.to_expr(self.reduced_element)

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
    def has_dummies(self) -> bool:
        """Whether any leg has dummy (locked) joints, so that Eq. (22) exists at all."""
        return any(leg.indices("dummy") for leg in self.derivation.legs)

    @functools.cached_property
    def constraint_free(self) -> bool:
        """True when the mechanism provably has no constraint singularity anywhere: it has no
        dummy joints, or the constraint conditions cannot vanish together
        (:func:`no_common_zero`; the planar five-bar's cos θ1 and sin θ1). False when that is
        not shown: the conditions may vanish together (see :attr:`constraint`)."""
        if not self.has_dummies:
            return True
        return bool(self.constraint_elements) and no_common_zero(self.derivation.ring, self.constraint_elements)

    @property
    def constraint_summary(self) -> str:
        """One line saying what is known of the constraint singularities (Eq. 22)."""
        n = len(self.constraint_elements)
        if not self.has_dummies:
            return "none (no dummy joints)"
        if not n:
            return ("not derived: the wedge of the dummy duals (Eq. 22) vanishes identically "
                    "(redundant constraints)")
        if n == 1:
            return ("none: the condition of Eq. (22) is a non-zero constant" if self.constraint_free
                    else "where the condition of Eq. (22) vanishes")
        if self.constraint_free:
            return (f"none: the {n} conditions of Eq. (22) have no common zero "
                    "(with cos^2 + sin^2 = 1 their ideal contains 1)")
        return f"where all {n} conditions of Eq. (22) vanish together"

    @functools.cached_property
    def constraint_factors(self) -> list[tuple[sp.Expr, str]]:
        """``(expr, leg)`` split off each leg's constraint wrenches (where it degenerates); a
        number (a radical of the layout: it never vanishes) is none."""
        d = self.derivation
        out = []
        for j, h in sorted(d.constraint_contents.items()):
            _, pairs = factor_normal_form(d.ring, h)
            keep = d.ring.one
            for f, m in pairs:
                if not is_number(d.ring, f):
                    keep = keep * f**m
            if not keep.is_ground:
                out.append((d.ring.to_expr(normalise(d.ring, d.ring.reduce(keep))), d.legs[j].name))
        return out

    # -- the exact polynomials (TrigPoly): what printing, regions and codegen read ------
    @functools.cached_property
    def condition_poly(self) -> TrigPoly:
        """The essential condition as a :class:`~gasing.algebra.trigpoly.TrigPoly` (see :meth:`single`)."""
        return self.single().frozen()

    @functools.cached_property
    def squarefree_poly(self) -> TrigPoly:
        """The essential condition without its multiplicities: the product of the distinct essential
        factors, each once (a TrigPoly; same zero set as :attr:`condition_poly`). Where a factor
        is a square (the 3-UPU wrist's det², which never changes sign), this product changes
        sign where the condition only touches zero: certify's witnesses need the sign change."""
        ring = self.derivation.ring
        self.single()
        product = ring.one
        for f, _ in self._essential:
            product = product * f
        return ring.reduce(product).frozen()

    @functools.cached_property
    def conditions_polys(self) -> list[TrigPoly]:
        """:attr:`conditions` as TrigPolys."""
        if self.element is not None:
            return [self.condition_poly]
        return [c.frozen() for c in self.elements]

    @functools.cached_property
    def reduced_poly(self) -> TrigPoly:
        """:attr:`reduced` as a TrigPoly (the product of :attr:`factors`)."""
        return self.reduced_element.frozen()

    @functools.cached_property
    def constraint_polys(self) -> list[TrigPoly]:
        """:attr:`constraint` as TrigPolys."""
        return [c.frozen() for c in self.constraint_elements]

    @functools.cached_property
    def closure_polys(self) -> list[tuple[str, TrigPoly]]:
        """:attr:`closures` as ``(label, TrigPoly)``."""
        return [(label, c.frozen()) for label, c in self.derivation.closures]

    def of_kind(self, kind: str) -> tuple[Factor, ...]:
        """The factors of one kind (``"essential"``, ``"leg"``, ``"design"``...)."""
        return tuple(f for f in self.factors if f.kind == kind)

    @functools.cached_property
    def dummy_scalar(self) -> sp.Expr:
        """Π σ_j det(S^j)^(a_j-1): Eq. (15) over :attr:`reduced` (dummy-dependent)."""
        return spurious_scalar(self.derivation, contents=False)

    def terms(self, which: str = "condition") -> int:
        """Number of terms of the expanded ``"condition"`` or ``"reduced"`` polynomial (another
        ``which`` raises :class:`~gasing.errors.UnknownNameError`, a KeyError)."""
        if not isinstance(which, str) or which not in ("condition", "reduced"):
            raise UnknownNameError(f"terms: which must be 'condition' or 'reduced', got {shorten(repr(which))}")
        # only the one asked for: the reduced condition is an expanded product, formed on demand
        p = self.element if which == "condition" else self.reduced_element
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
        return [sp.Eq(c, 0, evaluate=False) for c in self.conditions]

    def _latex(self, printer: Any) -> str:
        return r" \wedge ".join(printer._print(e) for e in self._equations())

    def _sympystr(self, printer: Any) -> str:
        return " and ".join(f"{printer._print(c)} = 0" for c in self.conditions)

    def _repr_latex_(self) -> str:
        if self.element is None:  # the polynomials that vanish together
            return "$" + sp.latex(self) + "$"
        return "$" + sp.latex(sp.Eq(self.condition, 0, evaluate=False)) + "$"

    def _repr_html_(self) -> str:
        return html_table([f.html_cells() for f in self.factors], header=Factor.HTML_HEADER)

    def __repr__(self) -> str:
        return f"<Conditions of {self.name}: {len(self.elements)} polynomial(s), {len(self.factors)} factors>"

