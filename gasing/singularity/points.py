"""Sample configurations of a derivation's ring, and ring elements evaluated there.

Exact rational points put every angle on the unit circle (c = (1-t²)/(1+t²),
s = 2t/(1+t²), docs/design.md §3), so identities checked there are exact; float points are for
the numeric rank tests (dependent screws, generic rank).
"""

from __future__ import annotations

import random
from collections.abc import Mapping, Sequence
from typing import Any

import sympy as sp

from ..algebra.names import radical_name
from ..algebra.ring import Poly, TrigRing, evaluate_float_scalars, unit_circle_point

__all__ = ["random_rational_point", "exact_value", "float_value", "random_float_point", "evaluate_rows"]


def random_rational_point(
    ring: TrigRing, rng: random.Random, values: Mapping[sp.Symbol, sp.Expr] | None = None
) -> dict[Poly, sp.Rational]:
    """Exact rational values of all non-radical generators (angles on the unit circle)."""
    vals = {}
    for th in ring.angles:
        c, s = unit_circle_point(sp.Rational(rng.randint(-9, 9), rng.randint(10, 13)))
        vals[ring.cos[th]] = c
        vals[ring.sin[th]] = s
    for a in ring.constants:  # any point of the circle satisfies the ring's relation
        c, s = unit_circle_point(sp.Rational(rng.randint(-9, 9), rng.randint(10, 13)))
        vals[ring.constant_cos[a]] = c
        vals[ring.constant_sin[a]] = s
    for v in ring.lengths:
        vals[ring.gen[v]] = sp.Rational(rng.randint(7, 40), rng.randint(5, 9))
    for p in ring.parameters:
        default = (values or {}).get(p)
        vals[ring.gen[p]] = sp.Rational(rng.randint(7, 40), rng.randint(5, 9)) if default is None else default
    return vals


def exact_value(ring: TrigRing, p: Poly | Any, point: Mapping[Poly, Any]) -> sp.Expr:
    """Evaluate a ring element exactly at ``point`` (generator -> rational); radicals stay exact."""
    subs = [(g, sp.QQ.convert(v)) for g, v in point.items()]
    q = p.evaluate(subs) if subs and hasattr(p, "evaluate") else p
    if hasattr(q, "as_expr"):
        expr = q.as_expr()
        return sp.expand(expr.xreplace({sp.Symbol(radical_name(k)): sp.sqrt(k) for k in ring.radicals}))
    return sp.Rational(q) if q is not None else sp.Integer(0)


def float_value(ring: TrigRing, p: Any, values: Sequence[float]) -> float:
    """Evaluate a ring element at float generator values (a list in generator order)."""
    return p(*values) if hasattr(p, "float_arrays") else float(p)


def random_float_point(ring: TrigRing, rng: random.Random) -> list[float]:
    """Float values of all generators at a random configuration (angles in [-3, 3], lengths and
    parameters in [0.5, 3]; radicals and constant angles exact), in generator order: the ring's
    own layout (:meth:`~gasing.algebra.ring.TrigRing.float_values`)."""
    values: dict[sp.Symbol, float] = {th: rng.uniform(-3.0, 3.0) for th in ring.angles}
    values |= {v: rng.uniform(0.5, 3.0) for v in ring.lengths}
    values |= {p: rng.uniform(0.5, 3.0) for p in ring.parameters}
    by_index = ring.float_values(values)
    return [float(by_index[i]) for i in range(ring.ngens)]


def evaluate_rows(ring: TrigRing, rows: Sequence[Sequence[Poly]], point: Sequence[float]) -> list[list[float]]:
    """Float values of a matrix of ring elements at a point (generator index -> float)."""
    if all(isinstance(v, float) for v in point):  # checked once for the matrix, not per element
        return [[evaluate_float_scalars(x, point) for x in r] for r in rows]
    return [[float_value(ring, x, point) for x in r] for r in rows]
