"""The legs' blades of non-freedom, each split as content × primitive part (Eqs. 13, 18, 26).

For leg j the complement ``(∧ passive S_i) I^{-1}`` of its passive screws is split the same
way for every leg, ``g_j · C_j`` (docs/design.md §7, "leg factors, uniformly"): g_j vanishes where
the leg's own screws degenerate, and the wedge of the primitive parts C_j is the reduced
condition (:mod:`.derive`). The complement of a leg's real (active and passive) screws,
split the same way, gives its constraint wrenches (Eq. 22).
"""

from __future__ import annotations

from collections.abc import Iterable

import sympy as sp

from ..algebra import budget, exterior
from ..algebra.exterior import Blade
from ..algebra.ring import Poly, TrigRing
from ..mechanism.kinematics import Kinematics
from ..mechanism.model import Leg, Vector
from .record import Context, LegSystem

__all__ = ["split_content", "primitive_complement", "primitive_blades", "constraint_blades", "wedge_reduced"]


def _content(values: Iterable[Poly], zero: Poly) -> Poly:
    """The gcd of the non-zero values (``zero`` when all vanish), stopping at a constant."""
    g = zero
    for x in values:
        if x:
            g = x if not g else g.gcd(x)
            if g.is_ground:
                break
    return g


def split_content(ring: TrigRing, blade: Blade) -> tuple[Blade, Poly]:
    """``blade = g · primitive``: g the gcd of the coordinates, with the cosines hidden by
    the normal form (cos θ dividing every coordinate in the quotient ring) taken out too.

    The same for every leg, whichever leg it is and wherever it comes in the mechanism
    (docs/design.md §7 "Leg factors, uniformly"). Returns ``(primitive, g)``, g monic.
    """
    blade = {k: v for k, v in blade.items() if v}
    g = _content(blade.values(), ring.zero)
    if not g:
        return blade, ring.one
    g = g * (1 / g.LC)
    blade = {k: v.exquo(g) for k, v in blade.items()}
    for ic, is_ in ring.trig_pairs:
        while (divided := _divided_by_cosine(ring, blade, ic, is_)) is not None:
            blade = divided
            g = ring.reduce(g * ring.gens[ic])
    return blade, g


def _divided_by_cosine(ring: TrigRing, blade: Blade, ic: int, is_: int) -> Blade | None:
    """Every coordinate divided by cos θ in the quotient ring, or None when one is not divisible."""
    out: Blade = {}
    for k, v in blade.items():
        q = ring.cosine_quotient(v, ic, is_)
        if q is None:
            return None
        out[k] = q
    return out


def _leg_blade(ctx: Context, leg_system: LegSystem, roles: tuple[str, ...] = ("passive",)) -> tuple[Blade, Poly]:
    """The complement ``(∧ S_i) I^{-1}`` of a leg's screws of the given roles (Eqs. 13, 18).

    ``roles`` selects the screws: the passive ones (the blade of non-freedom), or the real
    ones, active and passive (the leg's constraint wrenches, the duals of its dummies).

    For an anchored leg of a spatial mechanism the blade is computed on generic symbols
    for the world coordinates of the leg's platform points — small polynomials — and the
    real coordinates are substituted afterwards (a composition in the ring); the result
    is the same blade, only computed faster. Returns ``(blade, content found on the way)``.
    """
    idx = leg_system.indices(*roles)
    leg = leg_system.leg
    keys_p = _platform_points(leg) if leg is not None and ctx.mechanism.subspace == "spatial" else []
    if leg is None or not keys_p:
        return _complement_of_screws(ctx.ring, [leg_system.screws[i] for i in idx], ctx.dimension)
    return _complement_on_generic_points(ctx, leg, idx, keys_p)


def _platform_points(leg: Leg) -> list[Vector]:
    """The distinct platform-frame points of an anchored leg (joint points, then its anchor)."""
    keys_p: list[Vector] = []
    for j in leg.joints:
        if j.frame == "platform" and j.point is not None and j.point not in keys_p:
            keys_p.append(j.point)
    if leg.platform_anchor is not None and leg.platform_anchor not in keys_p:
        keys_p.append(leg.platform_anchor)
    return keys_p


def _split_complement(ring: TrigRing, screws: list[tuple[Poly, ...]], n: int) -> tuple[Blade, Poly]:
    """``(∧ screws) I^{-1}`` split as ``(primitive, content)``, coordinates as the products give them.
    No screws (a leg whose joints are all driven): the empty wedge is the scalar 1, its
    complement the pseudoscalar ``I^{-1}``, and the content is 1."""
    if not screws:
        return exterior.complement({(): ring.one}, n), ring.one
    blade = exterior.complement(exterior.wedge_vectors(screws, ring.zero), n)
    return split_content(ring, {k: v for k, v in blade.items() if v})


def _complement_of_screws(ring: TrigRing, screws: list[tuple[Poly, ...]], n: int) -> tuple[Blade, Poly]:
    """``(∧ screws) I^{-1}`` as ``(primitive, content)``, both in normal form."""
    # the content of the unreduced coordinates first: reducing by r² = k (or c² + s² = 1)
    # can hide a common factor that is plain in the products themselves
    blade, g = _split_complement(ring, screws, n)
    return {k: ring.reduce(v) for k, v in blade.items()}, ring.reduce(g)


def _complement_on_generic_points(ctx: Context, leg: Leg, idx: list[int], keys_p: list[Vector]) -> tuple[Blade, Poly]:
    """The complement of the screws ``idx`` of an anchored leg, with generic symbols
    ``_P<i>x, _P<i>y, _P<i>z`` for the world coordinates of its platform points ``keys_p``;
    the content is split off there (cheap and exact), then the real coordinates are substituted."""
    ring, kin = ctx.ring, ctx.kinematics
    extra = [sp.Symbol(f"_P{i}{c}") for i in range(len(keys_p)) for c in "xyz"]
    aux = ring.extended(extra)
    aux_kin = Kinematics(ctx.mechanism, aux, ctx.values)
    gens = [aux.gen[s] for s in extra]
    pmap = {k: (gens[3 * i], gens[3 * i + 1], gens[3 * i + 2]) for i, k in enumerate(keys_p)}
    platform = kin.platform

    def direction(a: Vector) -> tuple[Poly, ...]:
        return tuple(ring.embed(x, aux) for x in platform.direction(kin.vector(a, f"leg {leg.name!r}")))

    scr = [s for j in leg.joints for s in aux_kin.joint_screws(j, leg, None, pmap.__getitem__, direction)]
    blade, g = _split_complement(aux, [scr[i].screw for i in idx], ctx.dimension)
    world = {}
    for i, k in enumerate(keys_p):
        for c, x in zip("xyz", platform.point(kin.vector(k, f"leg {leg.name!r}"))):
            world[f"_P{i}{c}"] = x
    out = {}
    for key, v in blade.items():
        w = aux.substitute(v, ring, world)
        if w:
            out[key] = w
    return out, aux.substitute(g, ring, world)


def primitive_complement(ctx: Context, leg_system: LegSystem, roles: tuple[str, ...] = ("passive",)) -> tuple[Blade, Poly]:
    """The leg's blade ``(∧ S_i) I^{-1}`` split as ``g_j · C_j`` (content × primitive part).

    The same for every leg: the gcd of the blade's coordinates (and the cosines the
    normal form hides) is split off; for an anchored leg first on generic symbols for
    its platform points, then once more after their real coordinates are substituted.
    """
    ring = ctx.ring
    blade, g = _leg_blade(ctx, leg_system, roles)
    blade, g2 = split_content(ring, blade)
    g = ring.reduce(g * g2)
    lc = g.LC
    return {k: v * lc for k, v in blade.items()}, g * (1 / lc)


def primitive_blades(ctx: Context) -> tuple[dict[int, Poly | None], dict[int, tuple[Poly, ...]], list[Blade]]:
    """Every leg's blade of non-freedom split as ``g_j · C_j``: ``(contents {j: g_j},
    leg_duals {j: C_j as a vector, for legs with one dual}, [C_j])``."""
    n, zero = ctx.dimension, ctx.ring.zero
    contents: dict[int, Poly | None] = {}
    leg_duals: dict[int, tuple[Poly, ...]] = {}
    blades: list[Blade] = []
    for j, leg in enumerate(ctx.systems):
        c, g = primitive_complement(ctx, leg)
        contents[j] = g
        blades.append(c)
        if len(leg.actuated) == 1:
            leg_duals[j] = tuple(c.get((i,), zero) for i in range(n))
    return contents, leg_duals, blades


def constraint_blades(ctx: Context) -> tuple[list[Blade], dict[int, Poly]]:
    """Every leg with dummy joints: the primitive blade of its constraint wrenches (the
    complement of its real screws; the wedge of its dummy duals, Eq. 22, up to σ det(S^j)^(q_j-1))
    and ``{leg index: h_j}``, the content split off, whose zero set is where the leg's own
    constraint wrenches degenerate."""
    blades: list[Blade] = []
    contents: dict[int, Poly] = {}
    for j, leg in enumerate(ctx.systems):
        if leg.indices("dummy"):
            c, contents[j] = primitive_complement(ctx, leg, roles=("active", "passive"))
            blades.append(c)
    return blades, contents


def wedge_reduced(ring: TrigRing, blades: Iterable[Blade]) -> Blade:
    """The wedge of the blades, in the order given, reduced, without zero coefficients (empty
    when it vanishes).

    The blades are wedged smallest first (fewer and smaller products); the sign of the
    reordering, Π (-1)^(a_i a_j) over the pairs of grades that swap, keeps the value of the
    order given.
    """
    blades = list(blades)
    order = sorted(range(len(blades)), key=lambda j: (len(blades[j]), j))
    grades = [exterior.grade(b) for b in blades]
    sign = 1
    for x in range(len(order)):
        for y in range(x + 1, len(order)):
            if order[x] > order[y] and (grades[order[x]] * grades[order[y]]) % 2:
                sign = -sign
    acc: Blade = {(): ring.one}
    for j in order:
        acc = {key: budget.result(ring.reduce(v), "the wedge of the legs' blades")
               for key, v in exterior.wedge(acc, blades[j]).items()}
        acc = {key: v for key, v in acc.items() if v}
        if not acc:
            return acc
    return acc if sign > 0 else {key: -v for key, v in acc.items()}
