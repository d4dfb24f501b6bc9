"""The derivation: from a mechanism to its reduced singularity polynomial (Eqs. 15-27).

Eq. (15) says the mechanism is singular when the duals of all active and dummy joints
are linearly dependent. Leg by leg, the wedge of those duals is (Jacobi, Eqs. 18/26)

    D_{K_j} = σ_j · det(S^j)^(a_j - 1) · (P_j) I^{-1},

where P_j is the wedge of the leg's *passive* screws and a_j the number of its active
and dummy joints. Every leg's blade of non-freedom is split the same way into its
content and a primitive part, ``P_j I^{-1} = g_j · C_j`` (docs/design.md §7, "leg factors,
uniformly"): g_j vanishes exactly where the leg's own screws degenerate (a U joint
whose axes turn coplanar with the leg, two axes of a leg aligning). So

    Eq. (15) = Π_j σ_j det(S^j)^(a_j-1) · Π_j g_j · (C_1 ^ ... ^ C_L),

and the last factor is the *reduced condition*: passive joints only, no dummy, no leg
singularity, the same whatever the order of the legs (up to sign) and whichever leg
generates the pose (Eqs. 20-21, 27).

The motion space is the whole screw space (6-D), the plane (span(e3, e4, e5),
Eqs. 16-17) or the rotations about a centre c (span(e1, e2, e3) once c is moved to the
origin, docs/design.md §7). When the legs' duals outnumber its dimension (redundant constraints
or actuation) the rank of their span is taken generically, and the condition is the set
of maximal minors that vanish together (:mod:`.redundancy`). The legs' blades of non-freedom
and their split are in :mod:`.blades`, the sample configurations in :mod:`.points`.
"""

from __future__ import annotations

import dataclasses
import functools
import random
from collections.abc import Mapping, Sequence

import sympy as sp

from .. import tolerances
from ..algebra import exterior
from ..algebra.exterior import Blade
from ..algebra.ring import Poly, TrigRing, radicals_in
from ..algebra.space import MotionSpace
from ..errors import DegenerateLegError, MechanismError
from ..mechanism.kinematics import Kinematics, constant_angles
from ..mechanism.model import Distance, Mechanism, Plane
from .blades import constraint_blades, primitive_blades, split_content, wedge_reduced
from .numeric import null_support, scaled_rank_gap
from .points import evaluate_rows, random_float_point
from .record import ConstraintBlade, Context, Derivation, LegSystem
from .redundancy import constraint_rank_conditions, redundant_conditions

__all__ = ["Derivation", "derive"]


def _rng() -> random.Random:
    return random.Random(20080625)


def _gap(rows: list[list[float]], subspace: str) -> float:
    """The scale-free rank measure (:func:`~gasing.singularity.numeric.scaled_rank_gap`: moments
    over the largest moment arm, every row a unit vector) of a float matrix of screws, 1 for no
    rows (nothing depends): the same in metres and in millimetres, so that a 3-RPS of radius 1000
    completes its legs with dummies as the one of radius 1 does."""
    if not rows:
        return 1.0
    return scaled_rank_gap(rows, subspace)


def _collect_radicals(mechanism: Mechanism, values: Mapping[sp.Symbol, sp.Expr]) -> tuple[int, ...]:
    exprs = tuple(sp.sympify(e) for e in mechanism.expressions())
    axes = tuple(tuple(sp.sympify(a) for a in axis) for axis in (getattr(el, "axis", None) for el in mechanism.chain)
                 if axis is not None)
    angles = tuple(angle for angle in (getattr(el, "angle", None) for el in mechanism.chain) if angle is not None)
    return _radicals_of(exprs, axes, angles, tuple(values.items()))


@functools.lru_cache(maxsize=256)
def _radicals_of(exprs: tuple[sp.Expr, ...], axes: tuple[tuple[sp.Expr, ...], ...], angles: tuple[sp.Expr, ...],
                 items: tuple[tuple[sp.Symbol, sp.Expr], ...]) -> tuple[int, ...]:
    """The radicals of a mechanism's expressions, its chain's unit axes and its constant angles
    at the values ``items`` (a pure function of sympy values: kept, a warm derivation reads it)."""
    values = dict(items)
    found = [e.xreplace(values) for e in exprs]
    for axis in axes:
        ax = sp.Matrix([a.xreplace(values) for a in axis])
        n2 = sp.simplify(ax.dot(ax))
        if not n2.free_symbols and n2 != 0:
            found += [sp.radsimp(c / sp.sqrt(n2)) for c in ax]
    for angle in angles:
        found += [sp.cos(angle), sp.sin(angle)]
    found += list(values.values())
    return radicals_in(found)


def build_ring(mechanism: Mechanism, numeric: bool) -> tuple[TrigRing, dict[sp.Symbol, sp.Expr]]:
    """The ring of a derivation and the parameter values substituted (all, if numeric)."""
    values = dict(mechanism.parameters) if numeric else {}
    angles = [v.symbol for v in mechanism.variables if v.kind == "angle"]
    lengths = [v.symbol for v in mechanism.variables if v.kind == "length"]
    params = [] if numeric else list(mechanism.parameters)
    try:
        ring = TrigRing.shared(
            angles, lengths, params, _collect_radicals(mechanism, values), constant_angles(mechanism, values)
        )
    except ValueError as err:
        raise MechanismError(f"mechanism {mechanism.name!r}: {err}") from None
    return ring, values


_LEAVES = {
    "planar": "its screw leaves the x-y plane (a planar mechanism's joints must be revolutes about z "
    "or sliders in the plane)",
    "spherical": "its screw is not a rotation about the centre {c} (a spherical mechanism's joints must "
    "be revolutes whose axes pass through the centre)",
}


def exact_space(mechanism: Mechanism, kin: Kinematics) -> MotionSpace:
    """The mechanism's motion space with its centre in the ring (parameters as the derivation has them)."""
    if mechanism.subspace != "spherical":
        return mechanism.space
    return mechanism.space.with_center(kin.vector(mechanism.center, "center"))


def restrict(mechanism: Mechanism, space: MotionSpace, ring: TrigRing, screw: Sequence[Poly], where: str) -> tuple[Poly, ...]:
    """A screw in the mechanism's motion space (:meth:`~gasing.algebra.space.MotionSpace.restrict`:
    spatial as it is, planar in span(e3, e4, e5), spherical about the centre in span(e1, e2, e3)).
    Raises when it leaves the space."""
    inside, outside = space.restrict(screw, ring.reduce)
    if any(outside):
        sub = mechanism.subspace
        text = _LEAVES[sub].format(c=tuple(mechanism.center) if sub == "spherical" else None)
        raise MechanismError(f"{where}: {text}")
    return inside


def _draft_systems(ctx: Context) -> list[LegSystem]:
    """Every leg's joint screws in the motion space, before dummy completion."""
    mechanism, kin = ctx.mechanism, ctx.kinematics
    systems = []

    def screws(found: list, leg_name: str) -> list[tuple[Poly, ...]]:
        return [restrict(mechanism, ctx.space, ctx.ring, s.screw, f"leg {leg_name!r} joint {s.name!r}") for s in found]

    chain = kin.chain_screws()
    if mechanism.has_generating_leg:
        systems.append(LegSystem(mechanism.chain_leg, tuple(s.name for s in chain), tuple(s.role for s in chain),
                                 tuple(screws(chain, mechanism.chain_leg)), generating=True))
    for leg in mechanism.legs:
        scr = kin.leg_screws(leg)
        systems.append(LegSystem(leg.name, tuple(s.name for s in scr), tuple(s.role for s in scr),
                                 tuple(screws(scr, leg.name)), leg=leg))
    return systems


#: Below this relative singular value at two random configurations, screws are dependent.
_DEPENDENT = tolerances.DEPENDENT


def _complete_legs(ctx: Context, drafts: list[LegSystem]) -> tuple[tuple[LegSystem, ...], int]:
    """Counts, identically-dependent screws and dummy completion, leg by leg: the legs' systems
    complete, and the total number of duals (active and dummy joints)."""
    mechanism, ring = ctx.mechanism, ctx.ring
    n = mechanism.dimension
    rng = _rng()
    points = [random_float_point(ring, rng) for _ in range(2)]
    systems = []
    for leg in drafts:
        _check_leg_size(mechanism, leg)
        _check_independent_joints(ring, leg, points, mechanism.subspace)
        _check_independent_dummies(ring, leg, points, mechanism.subspace)
        systems.append(_complete_with_dummies(ring, leg, n, points[0], mechanism.subspace))
    return tuple(systems), _check_dual_count(mechanism, systems)


def _check_leg_size(mechanism: Mechanism, leg: LegSystem) -> None:
    """A leg has at most N joint screws in the N-dimensional twist space."""
    n = mechanism.dimension
    if len(leg.screws) > n:
        hint = " (model an S-P-S leg as U-P-S, as the paper does)" if mechanism.subspace == "spatial" else ""
        raise MechanismError(
            f"leg {leg.name!r}: {len(leg.screws)} joint screws ({', '.join(leg.names)}) in a "
            f"{n}-dimensional twist space ({mechanism.subspace}); a leg can have at most {n}{hint}"
        )


def _check_independent_joints(ring: TrigRing, leg: LegSystem, points: list[list[float]], subspace: str) -> None:
    """The leg's real (active and passive) screws are not dependent at every configuration
    (dependent at both random points: a serial chain of dependent axes)."""
    real_idx = leg.indices("active", "passive")
    real = [leg.screws[i] for i in real_idx]
    gaps = [_gap(evaluate_rows(ring, real, pt), subspace) for pt in points]
    if real and max(gaps) < _DEPENDENT:
        involved = null_support(evaluate_rows(ring, real, points[0]), [leg.names[i] for i in real_idx])
        raise DegenerateLegError(
            f"leg {leg.name!r}: joint screws {', '.join(involved)} are linearly dependent in every "
            "configuration; the leg's joints do not form a serial chain of independent axes",
            leg=leg.name,
            joints=involved,
        )


def _check_independent_dummies(ring: TrigRing, leg: LegSystem, points: list[list[float]], subspace: str) -> None:
    """The given dummy screws are independent of the leg's joints (at one of the random points)."""
    if max(_gap(evaluate_rows(ring, leg.screws, pt), subspace) for pt in points) < _DEPENDENT:
        dummies = [leg.names[i] for i in leg.indices("dummy")]
        raise DegenerateLegError(
            f"leg {leg.name!r}: dummy screw(s) {', '.join(dummies)} depend on the leg's joints; "
            "choose a dummy joint independent of them",
            leg=leg.name,
            joints=dummies,
        )


def _complete_with_dummies(ring: TrigRing, leg: LegSystem, n: int, point: list[float], subspace: str) -> LegSystem:
    """The leg completed with unit dummy screws e_k (k = 1, 2, ...) independent of its screws at
    ``point`` until it has N screws (full mobility); they are named ``<leg>Sd1``, ``<leg>Sd2`` ..."""
    screws, names, roles = list(leg.screws), list(leg.names), list(leg.roles)
    added = k = 0
    while len(screws) < n:
        candidate = tuple(ring.one if i == k else ring.zero for i in range(n))
        if _gap(evaluate_rows(ring, screws + [candidate], point), subspace) > tolerances.INDEPENDENT_DUMMY:
            added += 1
            screws.append(candidate)
            names.append(f"{leg.name}Sd{added}")
            roles.append("dummy")
        k += 1
        if k > n:
            raise MechanismError(f"leg {leg.name!r}: could not complete the leg with dummy screws")
    if not added:
        return leg
    return dataclasses.replace(leg, names=tuple(names), roles=tuple(roles), screws=tuple(screws), auto_dummies=added)


def _check_dual_count(mechanism: Mechanism, systems: list[LegSystem]) -> int:
    """Eq. (15) needs at least N duals (active and dummy joints); returns how many there are."""
    n = mechanism.dimension
    total = sum(len(leg.actuated) for leg in systems)
    if total < n:
        active = sum(len(leg.indices("active")) for leg in systems)
        dummies = sum(len(leg.indices("dummy")) for leg in systems)
        raise MechanismError(
            f"mechanism {mechanism.name!r}: {active} active and {dummies} dummy joints give {total} duals, "
            f"but Eq. (15) needs {n} (one per dimension of the {mechanism.subspace} twist space); with these "
            f"legs the mechanism needs {n - dummies} active joints"
        )
    return total


def reduced_condition(ctx: Context) -> tuple[Poly, int, dict[int, Poly | None], dict[int, tuple[Poly, ...]], list[Blade]]:
    """The wedge of the legs' primitive blades of non-freedom (Eqs. 21, 27), legs in order.

    Every leg j is treated alike: its blade of non-freedom ``P_j I^{-1}`` (grade a_j, the
    number of its active and dummy joints) is split as ``g_j · C_j`` — the content g_j,
    whose zero set is where the leg's own passive screws degenerate, and a primitive
    blade C_j — and the reduced condition is ``C_1 ^ C_2 ^ ... ^ C_L``. So

        Eq. (21) = Π_j g_j · (C_1 ^ ... ^ C_L),

    independent of the order of the legs (up to sign) and of which leg generates the pose.
    With single duals (a_j = 1) for all legs but one (leg b), this is the determinant of
    reciprocal products of Eq. (27), det[ᵇS_i ∘ ʲC], divided by g_b (up to sign).

    Returns ``(reduced, base, contents, leg_duals, blades)``.
    """
    systems = ctx.systems
    a = [len(s.actuated) for s in systems]
    base = max(range(len(systems)), key=lambda j: (a[j], -j))
    contents, leg_duals, blades = primitive_blades(ctx)
    top = wedge_reduced(ctx.ring, blades).get(tuple(range(ctx.dimension)), ctx.ring.zero)
    return top, base, contents, leg_duals, blades


def constraint_blade(ctx: Context) -> tuple[list[Poly], dict[int, Poly]]:
    """Coefficients of the wedge of the dummy duals (Eq. 22), dummy-free.

    Leg by leg, the wedge of the dummy duals is σ det(S^j)^(q_j-1) (∧ real screws) I^{-1};
    that blade is split as h_j · (primitive blade) like the blades of non-freedom. Returns
    ``(coefficients, contents)``: the coefficients of the wedge of the primitive blades
    (they vanish together at a constraint singularity) and ``{leg: h_j}``, whose zero sets
    are where a leg's own constraint wrenches degenerate.
    """
    blades, contents = constraint_blades(ctx)
    if not blades:  # no dummy joints
        return [], {}
    blade = wedge_reduced(ctx.ring, blades)
    return [blade[k] for k in sorted(blade)], contents


def constraint_conditions(ctx: Context, redundancy: str) -> ConstraintBlade:
    """The constraint's conditions (Eq. 22), or with redundant constraints — where that wedge
    vanishes identically — the rank minors of the legs' constraint wrenches (:mod:`.redundancy`)."""
    if redundancy != "none":
        return constraint_rank_conditions(ctx)
    return (*constraint_blade(ctx), True)


def closure_equations(ctx: Context) -> list[tuple[str, Poly]]:
    """The loop closures (Distance, Plane or an expression) as ring elements, with their labels."""
    mechanism, ring, kin = ctx.mechanism, ctx.ring, ctx.kinematics
    out = []
    for c in mechanism.closures:
        if isinstance(c, Distance):
            p = kin.platform.point(kin.vector(c.platform_point, f"closure {c.label!r}"))
            b = kin.vector(c.base_point, f"closure {c.label!r}")
            length = kin.convert(c.length, f"closure {c.label!r}")
            expr = sum(((x - y) ** 2 for x, y in zip(p, b)), ring.zero) - length**2
            out.append((c.label, ring.reduce(expr)))
        elif isinstance(c, Plane):
            p = kin.platform.point(kin.vector(c.platform_point, f"closure {c.label!r}"))
            b = kin.vector(c.base_point, f"closure {c.label!r}")
            n = kin.vector(c.normal, f"closure {c.label!r}")
            expr = sum(((x - y) * z for x, y, z in zip(p, b, n)), ring.zero)
            out.append((c.label, ring.reduce(expr)))
        else:
            out.append((c[0], kin.convert(c[1], f"closure {c[0]!r}")))
    return out


def parametrisation_content(ctx: Context) -> Poly | None:
    """The content of the wedge of the free pose's twist basis (None without free elements).

    Where it vanishes the pose variables stop being coordinates of the platform (the
    gimbal lock of Euler angles): a factor of kind "parametrisation" (docs/design.md §7).
    """
    ring = ctx.ring
    basis = ctx.kinematics.free_screws()
    if not basis:
        return None
    rows = [restrict(ctx.mechanism, ctx.space, ring, s, "the free pose") for s in basis]
    blade = {k: ring.reduce(v) for k, v in exterior.wedge_vectors(rows, ring.zero).items()}
    _, g = split_content(ring, blade)
    return g


def derive(mechanism: Mechanism, numeric: bool = False) -> Derivation:
    """Run the engine on a mechanism; ``numeric`` substitutes the default parameters first."""
    ring, values = build_ring(mechanism, numeric)
    kin = Kinematics(mechanism, ring, values)
    draft = Context(mechanism, ring, kin, values, space=exact_space(mechanism, kin))
    systems, total = _complete_legs(draft, _draft_systems(draft))
    ctx = draft.with_systems(systems)
    n = mechanism.dimension
    conditions: list[Poly] = []
    redundancy = "none"
    if total > n:
        reduced, base, contents, leg_duals, conditions, redundancy = redundant_conditions(ctx)
    else:
        reduced, base, contents, leg_duals, _ = reduced_condition(ctx)
    if not reduced and not conditions:
        raise DegenerateLegError(
            f"mechanism {mechanism.name!r}: the reduced condition vanishes identically — the "
            "mechanism is singular in every configuration (its legs' passive twist systems always "
            "share a twist)"
        )
    return Derivation(
        context=ctx,
        base=base,
        reduced=reduced,  # zero when redundant actuation leaves no single polynomial
        contents=contents,
        leg_duals=leg_duals,
        closures=closure_equations(ctx),
        constraint_of=constraint_conditions,
        parametrisation=parametrisation_content(ctx),
        conditions=conditions if conditions else [reduced],
        redundancy=redundancy,
    )
