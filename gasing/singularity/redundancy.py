"""Redundant constraints and redundant actuation (DESIGN §7).

When the legs' duals outnumber the dimension N of the twist space, the wedge of all of
them (Eq. 15) vanishes identically. The mechanism is singular where the span of the legs'
blades of non-freedom C_j (primitive, as in :mod:`.derive`) loses rank. With ``b_j`` a
sub-blade of C_j of grade ``k_j`` (a contraction ``e_R ⌋ C_j``, which spans C_j's
sub-blades) and Σ k_j = N, every wedge ``b_1 ^ ... ^ b_L`` is a maximal minor of the
stacked wrenches; the span is deficient exactly where all of them vanish together.

The engine returns their greatest common divisor when it is not a constant — a single
polynomial whose zero set is the singular hypersurface (the four-bar described as
spatial gives the planar four-bar's condition) — and otherwise the minors themselves
(redundant actuation: a planar 4-RRR with four drives is singular only where all four
3×3 minors vanish). The case is named by comparing the drives with the degrees of
freedom, N minus the generic rank of the legs' constraint wrenches (at a random point).
"""

from __future__ import annotations

import itertools
import random

import numpy as np

from .. import tolerances
from ..algebra import exterior
from ..errors import DegenerateLegError, MechanismError
from .numeric import complement_basis

__all__ = ["redundant_conditions", "contraction"]

#: Cap on the maximal minors formed (they are many for wide legs; the gcd settles early).
_MAX_MINORS = 400


def contraction(blade, rows, n):
    """``e_R ⌋ B`` for a blade B (sorted index tuples -> coefficients) and sorted indices R."""
    out = {}
    r = tuple(rows)
    for q, coeff in blade.items():
        if not set(r) <= set(q):
            continue
        rest = tuple(i for i in q if i not in r)
        # e_R ⌋ e_Q = sign · e_rest with e_Q = sign · e_R ^ e_rest
        s = exterior.permutation_sign(r + rest)
        out[rest] = out[rest] + (coeff if s > 0 else -coeff) if rest in out else (coeff if s > 0 else -coeff)
    return {k: v for k, v in out.items() if v}


def _generic_rank(mechanism, ring, systems, roles):
    """Rank of the span of the legs' complements of the screws of ``roles`` at a random point."""
    from .derive import evaluate_rows, random_float_point

    rng = random.Random(31)
    pt = random_float_point(ring, rng)
    rows = []
    for leg in systems:
        screws = np.array(evaluate_rows(ring, [leg.screws[i] for i in leg.indices(*roles)], pt), dtype=float)
        basis = complement_basis(screws) if screws.size else np.eye(mechanism.dimension)
        rows += list(basis)
    if not rows:
        return 0
    s = np.linalg.svd(np.array(rows), compute_uv=False)
    return int(np.sum(s > tolerances.REDUNDANCY_RANK * s[0]))


def _grade(blade):
    return len(next(iter(blade))) if blade else 0


def redundant_conditions(mechanism, ring, kin, values, systems):
    """``(reduced, base, contents, leg_duals, conditions, redundancy)`` for T > N duals."""
    from .derive import primitive_complement

    n = mechanism.dimension
    contents, blades, leg_duals = {}, [], {}
    for j, leg in enumerate(systems):
        c, g = primitive_complement(mechanism, ring, kin, values, leg)
        contents[j] = g
        blades.append(c)
        if len(leg.actuated) == 1:
            leg_duals[j] = tuple(c.get((i,), ring.zero) for i in range(n))
    a = [_grade(b) for b in blades]
    base = max(range(len(systems)), key=lambda j: (a[j], -j))
    dof = n - _generic_rank(mechanism, ring, systems, ("active", "passive"))
    drives = sum(len(leg.indices("active")) for leg in systems)
    redundancy = "actuation" if drives > dof else "constraint"
    if redundancy == "actuation" and not getattr(mechanism, "redundant_actuation", False):
        total = sum(len(leg.actuated) for leg in systems)
        dummies = sum(len(leg.indices("dummy")) for leg in systems)
        raise MechanismError(
            f"mechanism {mechanism.name!r}: {drives} active and {dummies} dummy joints give {total} duals, "
            f"but Eq. (15) needs {n} (one per dimension of the {mechanism.subspace} twist space); the legs "
            f"leave {dof} degrees of freedom, so the mechanism needs {dof} active joints (if the extra "
            "drives are intended, declare redundant_actuation = true)"
        )
    if _generic_rank(mechanism, ring, systems, ("passive",)) < n:
        raise DegenerateLegError(
            f"mechanism {mechanism.name!r}: the legs' wrenches span less than the {n}-dimensional twist "
            "space in every configuration — the mechanism is singular everywhere"
        )

    def sub_blades(j, k):
        if k == 0:
            yield {(): ring.one}
            return
        if k == a[j]:
            yield blades[j]
            return
        for rows in itertools.combinations(range(n), a[j] - k):
            b = contraction(blades[j], rows, n)
            if b:
                yield b

    minors, g = [], None
    splits = [s for s in itertools.product(*[range(x + 1) for x in a]) if sum(s) == n]
    for split in splits:
        for choice in itertools.product(*[list(sub_blades(j, k)) for j, k in enumerate(split)]):
            acc = {(): ring.one}
            for b in choice:
                acc = {key: ring.reduce(v) for key, v in exterior.wedge(acc, b).items()}
                acc = {key: v for key, v in acc.items() if v}
                if not acc:
                    break
            value = acc.get(tuple(range(n)))
            if not value:
                continue
            minors.append(value)
            g = value if g is None else g.gcd(value)
            if len(minors) >= _MAX_MINORS:
                break
        if len(minors) >= _MAX_MINORS:
            break
    if not minors:
        raise DegenerateLegError(
            f"mechanism {mechanism.name!r}: every maximal minor of the legs' wrenches vanishes identically"
        )
    if not g.is_ground:
        return g, base, contents, leg_duals, [g], redundancy
    # no single polynomial: the minors, made primitive and without repeats
    from .factors import normalise

    seen, out = set(), []
    for m in minors:
        m = normalise(ring, m)
        if m not in seen:
            seen.add(m)
            out.append(m)
    out.sort(key=lambda p: (len(p), str(p)))
    return ring.zero, base, contents, leg_duals, out, redundancy
