"""The verification path: the literal Eq. (15) at exact rational configurations.

The production path never forms Eq. (15); this module does, two independent ways —
with galgebra's outer and geometric products on G6 multivectors (the paper's algebra,
Eqs. 12-15), and with coordinate cofactors — so that tests can prove

    Eq. (15) = scalar · reduced condition,
    scalar   = Π_j σ_j det(S^j)^(a_j - 1) · Π_j g_j,

exactly at rational points on the unit circle (docs/design.md §3). σ_j is the Jacobi sign
(:func:`~gasing.singularity.legs.jacobi_sign`), det(S^j) the leg's screw determinant
(dummies included: the *spurious*, dummy-dependent factor) and g_j the content split off
leg j's blade of non-freedom (:mod:`gasing.singularity.blades`).
"""

from __future__ import annotations

import random
from collections.abc import Mapping
from typing import Any, Protocol

import sympy as sp

from ..algebra import exterior
from ..algebra import g6 as G
from ..algebra.exterior import jacobi_sign
from ..algebra.space import MotionSpace
from .points import exact_value, random_rational_point
from .record import Derivation


class Results(Protocol):
    """What the verification reads of an analysis (:class:`~.results.Results` has it; named here,
    not imported, so that verify, below the results, makes no import circle)."""

    @property
    def derivation(self) -> Derivation: ...
    @property
    def parameters(self) -> dict[sp.Symbol, sp.Expr]: ...

__all__ = ["rational_points", "literal_condition", "scalar_at", "reduced_at", "spurious_scalar"]


def rational_points(analysis: Results, count: int = 20, seed: int = 2008) -> list[dict[Any, sp.Expr]]:
    """``count`` exact configurations (generator -> rational), angles on the unit circle."""
    rng = random.Random(seed)
    d = analysis.derivation
    params = {d.ring.gen[p]: v for p, v in analysis.parameters.items() if p in d.ring.gen}
    out = []
    for _ in range(count):
        pt = random_rational_point(d.ring, rng)
        pt.update({g: sp.Rational(v) for g, v in params.items()})
        out.append(pt)
    return out


def _exact_rows(analysis, rows, point):
    ring = analysis.derivation.ring
    return [[exact_value(ring, x, point) for x in r] for r in rows]


def _paper_duals(screws, positions):
    """``D_k = (∧_{i≠k} S_i) I^{-1}`` for the given positions (Eq. 13), exact."""
    return [tuple(sp.expand(x) for x in exterior.joint_dual(screws, k, sp.Integer(0))) for k in positions]


def literal_condition(analysis: Results, point: Mapping, method: str = "galgebra") -> sp.Expr:
    """The coefficient of ``I`` in Eq. (15), ``D_{a1} ^ ... ^ D_{dq}``, at an exact point.

    ``method="galgebra"`` wedges G6 multivectors and multiplies by I6^{-1} (Eqs. 12-13);
    ``"cofactor"`` uses coordinate cofactors. Planar mechanisms are done in their
    3-D twist space, which agrees exactly with the paper's 6-D form with e126 appended.
    """
    d = analysis.derivation
    n = d.dimension
    duals = []
    for leg in d.legs:
        screws = _exact_rows(analysis, leg.screws, point)
        if method == "cofactor":
            duals += _paper_duals(screws, leg.actuated)
        elif method == "galgebra":
            duals += _galgebra_duals(screws, leg.actuated, n)
        else:
            raise ValueError(f"method must be 'galgebra' or 'cofactor', got {method!r}")
    if method == "cofactor":
        return sp.expand(exterior.det([list(v) for v in duals], sp.Integer(0)))
    vecs = [G.vector(_paper_space(n).embed(v)) for v in duals]
    blade = G.wedge(*vecs)
    if n == 6:
        return sp.expand(G.pseudoscalar_coefficient(blade))
    return sp.expand(G.blade_coefficients(blade, 3).get((3, 4, 5), sp.Integer(0)))  # planar: in span(e3, e4, e5)


def _paper_space(n):
    """The paper's G6 form: a 3-D twist space in span(e3, e4, e5), with e126 appended (Eq. 16)."""
    return MotionSpace("spatial" if n == 6 else "planar")


def _galgebra_duals(screws, positions, n):
    """Eq. (13) with galgebra: ``(∧_{i≠k} S_i) I6^{-1}``; planar legs get e126 appended (Eq. 16)."""
    vecs = [G.vector(_paper_space(n).embed(s)) for s in screws]
    extra = [] if n == 6 else [G.restricting_subspace()]
    out = []
    for k in positions:
        blade = G.wedge(*[v for i, v in enumerate(vecs) if i != k], *extra)
        dual = G.dual(blade)
        c = G.coordinates(dual)
        out.append(c if n == 6 else (c[2], c[3], c[4]))
    return out


def scalar_at(analysis: Results, point: Mapping) -> sp.Expr:
    """``Π σ_j det(S^j)^(a_j-1) · Π g_j`` at an exact point."""
    d = analysis.derivation
    n = d.dimension
    total = sp.Integer(1)
    for j, leg in enumerate(d.legs):
        a = len(leg.actuated)
        sigma = jacobi_sign(n, leg.actuated)
        if a > 1:
            det = exterior.det(_exact_rows(analysis, leg.screws, point), sp.Integer(0))
            total *= sigma * det ** (a - 1)
        else:
            total *= sigma
        if j in d.contents:
            total *= exact_value(d.ring, d.contents[j], point)
    return sp.expand(total)


def reduced_at(analysis: Results, point: Mapping) -> sp.Expr:
    """The reduced condition at an exact point."""
    d = analysis.derivation
    return sp.expand(exact_value(d.ring, d.reduced, point))


def spurious_scalar(derivation: Derivation, contents: bool = True) -> sp.Expr:
    """The scalar of Eq. (15) over the derivation's reduced condition, ``Π σ_j det(S^j)^(a_j-1) Π g_j``,
    as a sympy expression (dummy-dependent); ``contents=False`` leaves out the legs' contents
    g_j: Eq. (15) over ``Analysis.reduced``, which holds them."""
    d = derivation
    ring = d.ring
    n = d.dimension
    total = ring.one
    for j, leg in enumerate(d.legs):
        a = len(leg.actuated)
        total = total * jacobi_sign(n, leg.actuated)
        if a > 1:
            total = total * ring.reduce(exterior.det([list(s) for s in leg.screws], ring.zero)) ** (a - 1)
        if contents and d.contents.get(j) is not None:
            total = total * d.contents[j]
    return ring.to_expr(ring.reduce(total))
