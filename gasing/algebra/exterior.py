"""Coordinate exterior algebra over any commutative ring: the engine's fast path.

A screw is a tuple of N ring elements (N = 6 in space, 3 in the plane or about a point: the
coordinates of :class:`~gasing.algebra.space.MotionSpace`); a blade is a
dict mapping sorted 0-based index tuples to coefficients. The dual by the
pseudoscalar's inverse (Eq. 13) has the closed form used here:

    (e_Q) I^{-1} = sgn(Q, R) · (-1)^{a(N-1) + a(a-1)/2} · e_R,   R = complement of Q, a = |R|,

so the dual of the wedge of ``N-1`` vectors is their signed cofactor vector
``D_k = (-1)^k · minor_k`` (0-based k), and ``x · D = det[x, v_1, ..., v_{N-1}]``.
galgebra checks every one of these formulas in the tests.
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable, Sequence
from typing import Any, TypeAlias

from . import budget

#: Sorted 0-based basis indices: ``(0, 2)`` is e1 ^ e3.
Indices: TypeAlias = tuple[int, ...]
#: A blade (or a multivector of one grade) in coordinates: sorted index tuple -> coefficient.
Blade: TypeAlias = dict[Indices, Any]
#: Rows of ring elements (screws, or any vectors).
Matrix: TypeAlias = Sequence[Sequence[Any]]

__all__ = [
    "Blade",
    "permutation_sign",
    "det",
    "minors",
    "wedge_vectors",
    "complement",
    "wedge",
    "cofactor_vector",
    "dot",
    "dual_sign",
    "grade",
    "joint_dual",
    "jacobi_sign",
]


def permutation_sign(seq: Iterable[int]) -> int:
    """Sign of the permutation that sorts ``seq`` (0 if an entry repeats)."""
    seq = list(seq)
    sign = 1
    for i in range(len(seq)):
        for j in range(i + 1, len(seq)):
            if seq[i] > seq[j]:
                sign = -sign
            elif seq[i] == seq[j]:
                return 0
    return sign


def det(rows: Matrix, zero: Any = 0) -> Any:
    """Determinant of a square matrix of ring elements.

    Laplace expansion along the rows with memoised minors (exact, no division), which
    for the small matrices here (N <= 6, sparse polynomial entries) beats Bareiss.
    """
    n = len(rows)
    if n == 0:
        return 1
    if any(len(r) != n for r in rows):
        raise ValueError("det of a non-square matrix")
    cache: dict[tuple[int, Indices], Any] = {}

    def minor(row: int, cols: Indices) -> Any:
        # determinant of rows[row:] restricted to the columns ``cols``
        if row == n:
            return 1
        key = (row, cols)
        if key in cache:
            return cache[key]
        total = zero
        r = rows[row]
        for pos, col in enumerate(cols):
            entry = r[col]
            if not entry:
                continue
            sub = minor(row + 1, cols[:pos] + cols[pos + 1 :])
            if not sub:
                continue
            budget.product(entry, sub, "a determinant")
            term = entry * sub
            total = total + term if pos % 2 == 0 else total - term
        cache[key] = budget.result(total, "a determinant")
        return total

    return minor(0, tuple(range(n)))


def minors(rows: Matrix, zero: Any = 0) -> Blade:
    """All maximal minors of a k x N matrix: ``{sorted column tuple: minor}``."""
    k = len(rows)
    n = len(rows[0]) if rows else 0
    out: Blade = {}
    for cols in itertools.combinations(range(n), k):
        out[cols] = det([[r[c] for c in cols] for r in rows], zero)
    return out


def wedge_vectors(rows: Matrix, zero: Any = 0) -> Blade:
    """The blade ``v_1 ^ ... ^ v_k`` in coordinates (its Plücker coordinates)."""
    return {cols: m for cols, m in minors(rows, zero).items() if m}


def grade(blade: Blade) -> int:
    """The grade of a blade in coordinates (0 for the empty blade, zero)."""
    return len(next(iter(blade))) if blade else 0


def dual_sign(n: int, q: Sequence[int]) -> tuple[int, Indices]:
    """Sign s with ``e_Q I^{-1} = s · e_R`` for sorted Q, R = complement."""
    r = tuple(i for i in range(n) if i not in q)
    a = len(r)
    return permutation_sign(tuple(q) + r) * (-1) ** (a * (n - 1) + a * (a - 1) // 2), r


def complement(blade: Blade, n: int) -> Blade:
    """The dual ``A I^{-1}`` (Eq. 13) of a blade in coordinates."""
    out: Blade = {}
    for q, coeff in blade.items():
        s, r = dual_sign(n, q)
        out[r] = coeff if s > 0 else -coeff
    return out


def wedge(a: Blade, b: Blade) -> Blade:
    """Outer product of two blades (or any multivectors of one grade) in coordinates."""
    out: Blade = {}
    for i, ca in a.items():
        for j, cb in b.items():
            if set(i) & set(j):
                continue
            s = permutation_sign(i + j)
            key = tuple(sorted(i + j))
            budget.product(ca, cb, "a wedge of blades")
            term = ca * cb if s > 0 else -(ca * cb)
            out[key] = out[key] + term if key in out else term
    return {k: budget.result(v, "a wedge of blades") for k, v in out.items() if v}


def cofactor_vector(rows: Matrix, zero: Any = 0) -> tuple[Any, ...]:
    """The dual ``(v_1 ^ ... ^ v_{N-1}) I^{-1}`` of N-1 vectors: ``(-1)^k minor_k``."""
    n = len(rows) + 1
    out = []
    for k in range(n):
        cols = tuple(c for c in range(n) if c != k)
        m = det([[r[c] for c in cols] for r in rows], zero)
        out.append(m if k % 2 == 0 else -m)
    return tuple(out)


def joint_dual(screws: Matrix, k: int, zero: Any = 0) -> tuple[Any, ...]:
    """The paper's dual ``D_k = (∧_{i≠k} S_i) I^{-1}`` of screw ``k`` of a full set (Eq. 13):
    the cofactor vector of the other screws, in their order."""
    return cofactor_vector([s for i, s in enumerate(screws) if i != k], zero)


def jacobi_sign(n: int, positions: Sequence[int]) -> int:
    """σ with ``D_{k1} ^ ... ^ D_{ka} = σ det(S)^(a-1) (∧_{i∉K} S_i) I^{-1}`` (Jacobi's
    complementary-minor theorem, Eqs. 18 and 26), D_k the duals of :func:`joint_dual`.

    ``positions`` are the 0-based positions of the joints in K, in the order of the
    wedge. Derived at S = identity (both sides are polynomial identities).
    """
    positions = tuple(positions)
    # D_k = (-1)^k e_k (0-based) at S = I; the wedge of those in the given order:
    sign_duals = (-1) ** sum(positions) * permutation_sign(positions)
    rest = tuple(i for i in range(n) if i not in positions)
    s_dual, _ = dual_sign(n, rest)  # e_rest I^{-1} = s_dual e_{sorted K}
    return sign_duals * s_dual


def dot(u: Iterable[Any], v: Iterable[Any], zero: Any = 0) -> Any:
    """Euclidean inner product of two coordinate vectors."""
    total = zero
    for a, b in zip(u, v):
        if a and b:
            total = total + a * b
    return total
