"""Screws as vectors of the Euclidean algebra G6 (Tanev, Eqs. 10-15).

A screw ``S = v1 e1 + v2 e2 + v3 e3 + b1 e4 + b2 e5 + b3 e6`` (Eq. 10) has primary part
``v`` (direction, or ω of a twist) and secondary part ``b`` (moment, or v_O).

* dual of a blade: ``A I6^{-1}`` with ``I6^{-1} = -I6`` (Eq. 13);
* elliptic polar ``S~ = (b; v)``; reciprocal product ``S∘W = v·c + b·w = S·W~``,
  so the polar of a dual is a wrench reciprocal to the screws it is dual to (Eq. 14).

These functions return galgebra multivectors; they are the literal, readable form of
the paper's algebra and the verification path of the engine, whose fast path works on
coordinates (:mod:`gasing.algebra.exterior`).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Sequence
from typing import Any

import sympy as sp

from ._galgebra import Multivector, g6

__all__ = [
    "vector",
    "coordinates",
    "wedge",
    "dual",
    "pseudoscalar_inverse",
    "inner",
    "polar",
    "reciprocal",
    "blade_coefficients",
    "pseudoscalar_coefficient",
    "restricting_subspace",
    "factor_blade",
]


def vector(coefficients: Iterable[Any]) -> Multivector:
    """The G6 vector with the six given coefficients (Eq. 10)."""
    coefficients = tuple(coefficients)
    if len(coefficients) != 6:
        raise ValueError(f"a screw has 6 coefficients, got {len(coefficients)}")
    return g6().vector(coefficients)


def coordinates(v_mv: Multivector) -> tuple[sp.Expr, ...]:
    """The six coefficients of a G6 vector."""
    a = g6()
    return tuple(a.coefficient(v_mv, i) for i in range(1, 7))


def wedge(*blades: Multivector) -> Multivector:
    """Outer product of G6 multivectors, left to right."""
    a = g6()
    out = a.scalar(1)
    for b in blades:
        out = out ^ b
    return out


def pseudoscalar_inverse() -> Multivector:
    """``I6^{-1} = -e1 e2 e3 e4 e5 e6``."""
    return g6().I6_inv


def dual(blade: Multivector) -> Multivector:
    """``A I6^{-1}`` (Eq. 13)."""
    return blade * g6().I6_inv


def inner(a_mv: Multivector, b_mv: Multivector) -> sp.Expr:
    """Scalar inner product of two G6 vectors (Euclidean metric)."""
    return sp.expand((a_mv | b_mv).scalar())


def polar(v_mv: Multivector) -> Multivector:
    """Elliptic polar: swap primary and secondary parts."""
    c = coordinates(v_mv)
    return vector(c[3:] + c[:3])


def reciprocal(s_mv: Multivector, w_mv: Multivector) -> sp.Expr:
    """Reciprocal product ``S∘W = v·c + b·w = S·W~``."""
    return inner(s_mv, polar(w_mv))


def blade_coefficients(blade: Multivector, grade: int) -> dict[tuple[int, ...], sp.Expr]:
    """Coefficients of a G6 blade on the sorted basis blades of ``grade``.

    Returns a dict mapping 1-based index tuples to non-zero coefficients.
    """
    a = g6()
    out: dict[tuple[int, ...], sp.Expr] = {}
    for idx in itertools.combinations(range(1, 7), grade):
        c = a.coefficient(blade, *idx)
        if c != 0:
            out[idx] = c
    return out


def pseudoscalar_coefficient(blade: Multivector) -> sp.Expr:
    """The coefficient of a 6-blade on ``e1 e2 ... e6``."""
    return g6().coefficient(blade, 1, 2, 3, 4, 5, 6)


def restricting_subspace(indices: Sequence[int] = (1, 2, 6)) -> Multivector:
    """The blade of a restricting subspace; ``e126`` for planar x-y motion (Eqs. 16-17)."""
    return g6().blade(*indices)


def factor_blade(blade: Multivector, grade: int) -> tuple[Multivector, ...]:
    """Factor a ``grade``-blade of G6 into ``grade`` explicit vectors.

    Returns vectors ``(f1, ..., fk)`` with ``f1 ^ ... ^ fk == blade``, found by
    projecting basis vectors onto the blade (the standard factorisation of a blade:
    pick the largest coordinate ``e_I``; the vectors ``e_i ⌋ (e_{I} ...)`` span it).
    This is how the third wrench of constraint of the four-bar is obtained from the
    2-blade of Eq. (18).
    """
    coeffs = blade_coefficients(blade, grade)
    if not coeffs:
        raise ValueError("the zero blade has no factors")
    # The basis blade with the simplest non-zero coefficient picks the factor directions.
    key = min(coeffs, key=lambda k: (sp.count_ops(coeffs[k]), k))
    a = g6()
    # Contract the blade with e_{key \ i}^{-1} for each i in key: a vector of the
    # blade whose key-coordinates are (± coeffs[key]) e_i, so the vectors are independent.
    factors = []
    for i in key:
        sub = tuple(j for j in key if j != i)
        coeff_sub = a.blade(*sub)
        # vector in the blade: (e_{sub})^{-1} ⌋ blade, with e_sub^{-1} = reverse(e_sub)
        v = coeff_sub.rev() < blade
        factors.append(v)
    # The vectors span the blade; rescale so that their wedge equals it exactly.
    w = wedge(*factors)
    scale = sp.cancel(a.coefficient(w, *key) / coeffs[key])
    if scale == 0:
        raise ValueError("blade factorisation failed: dependent factors")
    factors[0] = factors[0] * (1 / scale)
    return tuple(factors)
