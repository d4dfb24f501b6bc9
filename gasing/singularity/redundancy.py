"""Redundant constraints and redundant actuation (docs/design.md §7).

When the legs' duals outnumber the dimension N of the twist space, the wedge of all of
them (Eq. 15) vanishes identically. The mechanism is singular where the span of the legs'
blades of non-freedom C_j (primitive, as in :mod:`.derive`) loses rank. With ``b_j`` a
sub-blade of C_j of grade ``k_j`` (a contraction ``e_R ⌋ C_j``, which spans C_j's
sub-blades) and Σ k_j = N, every wedge ``b_1 ^ ... ^ b_L`` is a maximal minor of the
stacked wrenches; the span is deficient exactly where all of them vanish together.

The engine returns their greatest common divisor g as the reduced condition. The minors
vanish together on V(g) and where every m/g vanishes: when some m/g is a constant that is
V(g) alone, a single polynomial (the four-bar described as spatial gives the planar
four-bar's condition); otherwise the minors themselves are the conditions, vanishing
together exactly at the singularities (redundant actuation: a planar 4-RRR with four
drives is singular only where all four 3×3 minors vanish; a gcd of design parameters
alone, r_b·r_p, does not make a single polynomial). When a minor is a non-zero constant
the span never loses rank and nothing but the legs' own singularities (their contents,
split off before) is singular (an isotropic 3-CRR). The case is named by
comparing the drives with the degrees of freedom, N minus the generic rank of the legs'
constraint wrenches (at a random point).

Every minor is formed — the answer is exact — except that the enumeration stops at the
first non-zero constant minor (it decides the question: no common zero); more than
:data:`MAX_MINORS` minors is refused with a one-line :class:`~gasing.errors.MechanismError`
instead of a partial answer.
"""

from __future__ import annotations

import itertools
import random
from collections.abc import Iterable, Iterator, Sequence

import numpy as np

from .. import tolerances
from ..algebra import exterior
from ..algebra.exterior import Blade
from ..algebra.ring import Poly, TrigRing
from ..errors import DegenerateLegError, MechanismError
from ..mechanism.model import Mechanism
from .blades import constraint_blades, primitive_blades, wedge_reduced
from .factors import normalise
from .numeric import complement_basis
from .points import evaluate_rows, random_float_point
from .record import Context, LegSystem

__all__ = ["constraint_rank_conditions", "redundant_conditions", "contraction", "MAX_MINORS"]

#: Most rank minors formed for one question; beyond it the derivation is refused (every minor
#: is needed for an exact answer, and their number grows as a product of binomials).
MAX_MINORS = 20000


def contraction(blade: Blade, rows: Iterable[int], n: int) -> Blade:
    """``e_R ⌋ B`` for a blade B (sorted index tuples -> coefficients) and sorted indices R."""
    out: Blade = {}
    r = tuple(rows)
    for q, coeff in blade.items():
        if not set(r) <= set(q):
            continue
        rest = tuple(i for i in q if i not in r)
        # e_R ⌋ e_Q = sign · e_rest with e_Q = sign · e_R ^ e_rest
        s = exterior.permutation_sign(r + rest)
        out[rest] = out[rest] + (coeff if s > 0 else -coeff) if rest in out else (coeff if s > 0 else -coeff)
    return {k: v for k, v in out.items() if v}


def _generic_rank(mechanism: Mechanism, ring: TrigRing, systems: Sequence[LegSystem], roles: tuple[str, ...]) -> int:
    """Rank of the span of the legs' complements of the screws of ``roles`` at a random point."""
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


def redundant_conditions(
    ctx: Context,
) -> tuple[Poly, int, dict[int, Poly | None], dict[int, tuple[Poly, ...]], list[Poly], str]:
    """``(reduced, base, contents, leg_duals, conditions, redundancy)`` for T > N duals."""
    mechanism, ring, systems = ctx.mechanism, ctx.ring, ctx.systems
    n = mechanism.dimension
    contents, leg_duals, blades = primitive_blades(ctx)
    a = [exterior.grade(b) for b in blades]
    base = max(range(len(systems)), key=lambda j: (a[j], -j))
    redundancy = _redundancy_kind(mechanism, ring, systems)
    _check_wrenches_span(mechanism, ring, systems)
    minors = _all_minors(mechanism, _maximal_minors(ring, blades, n), "maximal minors of the legs' wrenches")
    if not minors:
        raise DegenerateLegError(
            f"mechanism {mechanism.name!r}: every maximal minor of the legs' wrenches vanishes identically"
        )
    g = minors[0]
    for m in minors[1:]:
        if g.is_ground:
            break
        g = g.gcd(m)
    if minors[-1].is_ground:  # a non-zero constant minor: the span never loses rank
        return minors[-1], base, contents, leg_duals, [ring.one], redundancy
    # the minors vanish together on V(g) and where all the m/g do: when one m/g is a constant
    # that is V(g) alone, a single polynomial; otherwise the set of the minors themselves
    if not g.is_ground and any(m.exquo(g).is_ground for m in minors):
        return g, base, contents, leg_duals, [g], redundancy
    return g, base, contents, leg_duals, _distinct_primitive(ring, minors), redundancy


def _all_minors(mechanism: Mechanism, minors: Iterator[Poly], what: str) -> list[Poly]:
    """Every minor of the iterator, or those up to the first non-zero constant one (which
    decides that they have no common zero; it is then the last of the list). More than
    :data:`MAX_MINORS` is refused: a subset of the minors would give a larger zero set."""
    out: list[Poly] = []
    for m in minors:
        out.append(m)
        if m.is_ground:
            break
        if len(out) > MAX_MINORS:
            raise MechanismError(
                f"mechanism {mechanism.name!r}: more than {MAX_MINORS} {what} (too many to decide the "
                "redundancy exactly); remove the redundant legs or joints, or substitute parameters"
            )
    return out


def _redundancy_kind(mechanism: Mechanism, ring: TrigRing, systems: Sequence[LegSystem]) -> str:
    """``"actuation"`` when the drives outnumber the degrees of freedom (N minus the generic rank of
    the legs' constraint wrenches), else ``"constraint"``; extra drives must be declared."""
    n = mechanism.dimension
    dof = n - _generic_rank(mechanism, ring, systems, ("active", "passive"))
    drives = sum(len(leg.indices("active")) for leg in systems)
    redundancy = "actuation" if drives > dof else "constraint"
    if redundancy == "actuation" and not mechanism.redundant_actuation:
        total = sum(len(leg.actuated) for leg in systems)
        dummies = sum(len(leg.indices("dummy")) for leg in systems)
        raise MechanismError(
            f"mechanism {mechanism.name!r}: {drives} active and {dummies} dummy joints give {total} duals, "
            f"but Eq. (15) needs {n} (one per dimension of the {mechanism.subspace} twist space); the legs "
            f"leave {dof} degrees of freedom, so the mechanism needs {dof} active joints (if the extra "
            "drives are intended, declare redundant_actuation = true)"
        )
    return redundancy


def _check_wrenches_span(mechanism: Mechanism, ring: TrigRing, systems: Sequence[LegSystem]) -> None:
    """The legs' wrenches (complements of their passive screws) span the twist space generically."""
    n = mechanism.dimension
    if _generic_rank(mechanism, ring, systems, ("passive",)) < n:
        raise DegenerateLegError(
            f"mechanism {mechanism.name!r}: the legs' wrenches span less than the {n}-dimensional twist "
            "space in every configuration — the mechanism is singular everywhere"
        )


def _sub_blades(ring: TrigRing, blade: Blade, k: int, n: int) -> Iterator[Blade]:
    """The non-zero sub-blades of grade ``k`` of a blade (its contractions ``e_R ⌋ B``)."""
    a = exterior.grade(blade)
    if k == 0:
        yield {(): ring.one}
        return
    if k == a:
        yield blade
        return
    for rows in itertools.combinations(range(n), a - k):
        b = contraction(blade, rows, n)
        if b:
            yield b


def _maximal_minors(ring: TrigRing, blades: list[Blade], n: int) -> Iterator[Poly]:
    """The non-zero maximal minors ``b_1 ^ ... ^ b_L`` (b_j a sub-blade of C_j of grade k_j,
    Σ k_j = N) of the stacked wrenches, split by split."""
    grades = [exterior.grade(b) for b in blades]
    splits = [s for s in itertools.product(*[range(x + 1) for x in grades]) if sum(s) == n]
    for split in splits:
        for choice in itertools.product(*[list(_sub_blades(ring, blades[j], k, n)) for j, k in enumerate(split)]):
            value = _top_coefficient(ring, choice, n)
            if value:
                yield value


def _top_coefficient(ring: TrigRing, blades: Iterable[Blade], n: int) -> Poly | None:
    """The coefficient of e_1 ^ ... ^ e_N in the wedge of the blades (None when it vanishes)."""
    return wedge_reduced(ring, blades).get(tuple(range(n)))


def constraint_rank_conditions(ctx: Context) -> tuple[list[Poly], dict[int, Poly], bool]:
    """Where the legs' constraint wrenches lose rank, when they are redundant (docs/design.md §7).

    With C_j the primitive blade of leg j's constraint wrenches (the complement of its real
    screws, as in Eq. 22) and r the generic rank of their span, every wedge b_1 ^ ... ^ b_L of
    sub-blades b_j of C_j with Σ k_j = r has as coefficients r×r minors of the stacked
    constraint wrenches; all of them vanish together exactly where the span drops below r —
    the constraint singularities. Without redundancy (r = Σ grades) they are the coefficients
    of Eq. (22) itself. Returns ``(conditions, {leg: h_j}, complete)``: the minors made
    primitive and without repeats (just the constant when one of them is a non-zero constant:
    no constraint singularity), each leg's split-off content, and whether every minor was
    formed — always True: they all are, or more than :data:`MAX_MINORS` is refused.
    """
    mechanism, ring, systems = ctx.mechanism, ctx.ring, ctx.systems
    blades, contents = constraint_blades(ctx)
    r = _generic_rank(mechanism, ring, systems, ("active", "passive"))
    if not blades or r == 0:
        return [], contents, True
    minors = _all_minors(mechanism, _rank_minors(ring, blades, r, mechanism.dimension),
                         "rank minors of the legs' constraint wrenches")
    if minors and minors[-1].is_ground:
        return [ring.one], contents, True
    return _distinct_primitive(ring, minors), contents, True


def _rank_minors(ring: TrigRing, blades: list[Blade], r: int, n: int) -> Iterator[Poly]:
    """The non-zero r×r minors of the stacked wrenches of the blades (in an n-D space): every
    coefficient of every wedge of sub-blades of grades k_j with Σ k_j = r."""
    grades = [exterior.grade(b) for b in blades]
    splits = [s for s in itertools.product(*[range(x + 1) for x in grades]) if sum(s) == r]
    for split in splits:
        subs = [list(_sub_blades(ring, blades[j], k, n)) for j, k in enumerate(split)]
        for choice in itertools.product(*subs):
            yield from wedge_reduced(ring, choice).values()


def _distinct_primitive(ring: TrigRing, minors: list[Poly]) -> list[Poly]:
    """The minors made primitive (:func:`~.factors.normalise`), without repeats, smallest first."""
    seen, out = set(), []
    for m in minors:
        m = normalise(ring, m)
        if m not in seen:
            seen.add(m)
            out.append(m)
    out.sort(key=lambda p: (len(p), str(p)))
    return out
