"""The derivation: from a mechanism to its reduced singularity polynomial (Eqs. 15-27).

Eq. (15) says the mechanism is singular when the duals of all active and dummy joints
are linearly dependent. Leg by leg, the wedge of those duals is (Jacobi, Eqs. 18/26)

    D_{K_j} = σ_j · det(S^j)^(a_j - 1) · (P_j) I^{-1},

where P_j is the wedge of the leg's *passive* screws and a_j the number of its active
and dummy joints. So

    Eq. (15) = Π_j σ_j det(S^j)^(a_j-1) · ∧_j (P_j I^{-1}),

and the second factor — the wedge of the legs' blades of non-freedom — is the
*reduced condition*: passive joints only, no dummy (Eqs. 20-21, 27). It is computed
here directly:

* when every leg but one (the *base* leg b) has a single dual (a_j = 1), as the small
  determinant ``det[D^j · P_b,i]`` of reciprocal products (Eq. 27);
* otherwise as the full coordinate wedge of the blades of non-freedom.

A single dual ``D^j = P_j I^{-1}`` may carry a factor g_j that only says the leg's own
passive screws are degenerate (a U joint whose axes turn coplanar with the leg); it is
split off exactly — on generic symbols for the leg's platform points, where the gcd is
cheap — and reported, so that ``D^j / g_j`` is the line of the wrench (ʲC of Eq. 27).
"""

from __future__ import annotations

import itertools
import math
import random
from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from ..algebra import exterior
from ..algebra.ring import TrigRing, radicals_in, unit_circle_point
from ..errors import DegenerateLegError, MechanismError
from ..mechanism.kinematics import Kinematics
from ..mechanism.model import Distance, Plane
from .legs import LegSystem

__all__ = ["Derivation", "derive", "PLANAR_COORDINATES"]

# Planar twists live in span(e3, e4, e5) = (ω_z; v_x, v_y) (DESIGN §2).
PLANAR_COORDINATES = (2, 3, 4)


@dataclass
class Derivation:
    """Everything the engine derived, in ring form (internal; see :class:`Analysis`)."""

    mechanism: object
    ring: TrigRing
    kinematics: Kinematics
    values: dict
    legs: list
    base: int
    reduced: object  # ring element: the wedge of the blades of non-freedom / Π g_j
    contents: dict  # leg index -> g_j (ring element) split off that leg's blade of non-freedom
    base_content: object  # gcd of the base leg's passive-blade coordinates (divides ``reduced``)
    leg_duals: dict  # leg index -> primitive dual (tuple of ring elements), for a_j = 1 legs
    constraint: list  # ring elements: coefficients of the wedge of the dummy duals (primitive)
    constraint_contents: dict  # leg index -> h_j split off that leg's constraint wrenches
    closures: list  # (label, ring element)
    notes: list = field(default_factory=list)

    @property
    def dimension(self):
        return self.mechanism.dimension


def _rng():
    return random.Random(20080625)


def random_rational_point(ring, rng, values=None):
    """Exact rational values of all non-radical generators (angles on the unit circle)."""
    vals = {}
    for th in ring.angles:
        c, s = unit_circle_point(sp.Rational(rng.randint(-9, 9), rng.randint(10, 13)))
        vals[ring.cos[th]] = c
        vals[ring.sin[th]] = s
    for v in ring.lengths:
        vals[ring.gen[v]] = sp.Rational(rng.randint(7, 40), rng.randint(5, 9))
    for p in ring.parameters:
        default = (values or {}).get(p)
        vals[ring.gen[p]] = sp.Rational(rng.randint(7, 40), rng.randint(5, 9)) if default is None else default
    return vals


def exact_value(ring, p, point):
    """Evaluate a ring element exactly at ``point`` (generator -> rational); radicals stay exact."""
    subs = [(g, sp.QQ.convert(v)) for g, v in point.items()]
    q = p.evaluate(subs) if subs else p
    if hasattr(q, "as_expr"):
        expr = q.as_expr()
        return sp.expand(expr.xreplace({sp.Symbol(f"sqrt_{k}"): sp.sqrt(k) for k in ring.radicals}))
    return sp.Rational(q) if q is not None else sp.Integer(0)


def float_value(ring, p, values):
    """Evaluate a ring element at float generator values (a list in generator order)."""
    total = 0.0
    for monom, coeff in p.iterterms():
        t = float(coeff)
        for v, e in zip(values, monom):
            if e:
                t *= v**e
        total += t
    return total


def random_float_point(ring, rng):
    """Float values of all generators at a random configuration (radicals exact)."""
    vals = []
    for _ in ring.angles:
        th = rng.uniform(-3.0, 3.0)
        vals += [math.cos(th), math.sin(th)]
    vals += [rng.uniform(0.5, 3.0) for _ in ring.lengths]
    vals += [rng.uniform(0.5, 3.0) for _ in ring.parameters]
    vals += [math.sqrt(k) for k in ring.radicals]
    return vals


def _gap(rows):
    """Relative smallest singular value of a float matrix (0 when rank-deficient)."""
    if not rows:
        return 1.0
    m = np.array(rows, dtype=float)
    sv = np.linalg.svd(m, compute_uv=False)
    return float(sv[-1] / sv[0]) if sv[0] > 0 else 0.0


def _null_support(rows, names):
    m = np.array(rows, dtype=float)
    v = np.linalg.svd(m.T)[2][-1]
    return [n for n, x in zip(names, v) if abs(x) > 1e-6]


def _collect_radicals(mechanism, values):
    exprs = [sp.sympify(e).xreplace(values) for e in mechanism.expressions()]
    for el in mechanism.chain:
        axis = getattr(el, "axis", None)
        if axis is not None:
            ax = sp.Matrix([sp.sympify(a).xreplace(values) for a in axis])
            n2 = sp.simplify(ax.dot(ax))
            if not n2.free_symbols and n2 != 0:
                exprs += [sp.radsimp(c / sp.sqrt(n2)) for c in ax]
        angle = getattr(el, "angle", None)
        if angle is not None:
            exprs += [sp.cos(angle), sp.sin(angle)]
    exprs += list(values.values())
    return radicals_in(exprs)


def build_ring(mechanism, numeric):
    """The ring of a derivation and the parameter values substituted (all, if numeric)."""
    values = dict(mechanism.parameters) if numeric else {}
    angles = [v.symbol for v in mechanism.variables if v.kind == "angle"]
    lengths = [v.symbol for v in mechanism.variables if v.kind == "length"]
    params = [] if numeric else list(mechanism.parameters)
    try:
        ring = TrigRing(angles, lengths, params, _collect_radicals(mechanism, values))
    except ValueError as err:
        raise MechanismError(f"mechanism {mechanism.name!r}: {err}") from None
    return ring, values


def _restrict(mechanism, leg_name, screw_name, s, ring):
    if mechanism.subspace == "spatial":
        return tuple(s)
    for i in range(6):
        if i not in PLANAR_COORDINATES and s[i]:
            raise MechanismError(
                f"leg {leg_name!r} joint {screw_name!r}: its screw leaves the x-y plane "
                f"(component e{i + 1} = {ring.to_expr(s[i])}); a planar mechanism's joints must be "
                "revolutes about z or sliders in the plane"
            )
    return tuple(s[i] for i in PLANAR_COORDINATES)


def _leg_systems(mechanism, ring, kin):
    chain = kin.chain_screws()
    systems = [
        LegSystem(
            mechanism.chain_leg,
            [s.name for s in chain],
            [s.role for s in chain],
            [_restrict(mechanism, mechanism.chain_leg, s.name, s.screw, ring) for s in chain],
            generating=True,
        )
    ]
    for leg in mechanism.legs:
        scr = kin.leg_screws(leg)
        systems.append(
            LegSystem(
                leg.name,
                [s.name for s in scr],
                [s.role for s in scr],
                [_restrict(mechanism, leg.name, s.name, s.screw, ring) for s in scr],
            )
        )
    return systems


def _evaluate_rows(ring, rows, point):
    return [[float_value(ring, x, point) for x in r] for r in rows]


#: Below this relative singular value at two random configurations, screws are dependent.
_DEPENDENT = 1e-9


def _check_legs(mechanism, ring, systems):
    """Counts, dummy completion and identically-dependent screws, leg by leg."""
    n = mechanism.dimension
    rng = _rng()
    points = [random_float_point(ring, rng) for _ in range(2)]
    zero = ring.zero
    for leg in systems:
        if len(leg.screws) > n:
            hint = " (model an S-P-S leg as U-P-S, as the paper does)" if mechanism.subspace == "spatial" else ""
            raise MechanismError(
                f"leg {leg.name!r}: {len(leg.screws)} joint screws ({', '.join(leg.names)}) in a "
                f"{n}-dimensional twist space; a leg can have at most {n}{hint}"
            )
        real_idx = leg.indices("active", "passive")
        real = [leg.screws[i] for i in real_idx]
        gaps = [_gap(_evaluate_rows(ring, real, pt)) for pt in points]
        if max(gaps) < _DEPENDENT:
            involved = _null_support(_evaluate_rows(ring, real, points[0]), [leg.names[i] for i in real_idx])
            raise DegenerateLegError(
                f"leg {leg.name!r}: joint screws {', '.join(involved)} are linearly dependent in every "
                "configuration; the leg's joints do not form a serial chain of independent axes",
                leg=leg.name,
                joints=involved,
            )
        if max(_gap(_evaluate_rows(ring, leg.screws, pt)) for pt in points) < _DEPENDENT:
            dummies = [leg.names[i] for i in leg.indices("dummy")]
            raise DegenerateLegError(
                f"leg {leg.name!r}: dummy screw(s) {', '.join(dummies)} depend on the leg's joints; "
                "choose a dummy joint independent of them",
                leg=leg.name,
                joints=dummies,
            )
        k = 0
        while len(leg.screws) < n:
            candidate = tuple(ring.one if i == k else zero for i in range(n))
            trial = leg.screws + [candidate]
            if _gap(_evaluate_rows(ring, trial, points[0])) > 1e-6:
                leg.screws.append(candidate)
                leg.names.append(f"{leg.name}Sd{leg.auto_dummies + 1}")
                leg.roles.append("dummy")
                leg.auto_dummies += 1
            k += 1
            if k > n:
                raise MechanismError(f"leg {leg.name!r}: could not complete the leg with dummy screws")
    total = sum(len(leg.actuated) for leg in systems)
    if total != n:
        active = sum(len(leg.indices("active")) for leg in systems)
        dummies = sum(len(leg.indices("dummy")) for leg in systems)
        raise MechanismError(
            f"mechanism {mechanism.name!r}: {active} active and {dummies} dummy joints give {total} duals, "
            f"but Eq. (15) needs {n} (one per dimension of the twist space); with these legs the "
            f"mechanism needs {n - dummies} active joints"
        )


def _content(values, zero):
    g = zero
    for x in values:
        if x:
            g = x if not g else g.gcd(x)
    return g


def _split_content(blade, zero, one):
    """``blade = g · primitive`` with g the gcd of the coefficients."""
    g = _content(blade.values(), zero)
    if not g:
        return blade, one
    return {k: v.exquo(g) for k, v in blade.items()}, g


def _primitive_complement(mechanism, ring, kin, values, leg_index, leg_system, roles=("passive",)):
    """The leg's blade of non-freedom ``P_j I^{-1}`` split as ``g_j · C_j`` (Eqs. 13, 18).

    ``roles`` selects the screws: the passive ones (the blade of non-freedom), or the real
    ones, active and passive (the leg's constraint wrenches, the duals of its dummies).

    For an anchored leg the blade is computed on generic symbols for the world
    coordinates of the leg's platform points — small polynomials, where the gcd is cheap —
    and the real coordinates are substituted afterwards.
    """
    n = mechanism.dimension
    passive_idx = leg_system.indices(*roles)
    if leg_system.generating:
        passive = [leg_system.screws[i] for i in passive_idx]
        blade = exterior.complement(exterior.wedge_vectors(passive, ring.zero), n)
        blade = {k: ring.reduce(v) for k, v in blade.items() if v}
        return _split_content(blade, ring.zero, ring.one)
    leg = mechanism.legs[leg_index - 1]
    # generic symbols for the world coordinates of the leg's platform points; platform
    # directions are moved by the pose (they keep the structure, e.g. planarity)
    keys_p = []
    for j in leg.joints:
        if j.frame == "platform" and j.point is not None and j.point not in keys_p:
            keys_p.append(j.point)
    if leg.platform_anchor is not None and leg.platform_anchor not in keys_p:
        keys_p.append(leg.platform_anchor)
    extra = [sp.Symbol(f"_P{i}{c}") for i in range(len(keys_p)) for c in "xyz"]
    aux = TrigRing(ring.angles, ring.lengths + tuple(extra), ring.parameters, ring.radicals)
    amap = _AuxMap(aux, ring)
    aux_kin = Kinematics(mechanism, aux, values)
    gens = [aux.gen[s] for s in extra]
    pmap = {k: tuple(gens[3 * i : 3 * i + 3]) for i, k in enumerate(keys_p)}
    platform = kin.platform

    def direction(a):
        return tuple(amap.embed(x) for x in platform.direction(kin.vector(a, f"leg {leg.name!r}")))

    scr = [s for j in leg.joints for s in aux_kin.joint_screws(j, leg, None, pmap.__getitem__, direction)]
    scr = [_restrict(mechanism, leg.name, s.name, s.screw, aux) for s in scr]
    passive = [scr[i] for i in passive_idx]
    blade = exterior.complement(exterior.wedge_vectors(passive, aux.zero), n)
    blade, g = _split_content({k: v for k, v in blade.items() if v}, aux.zero, aux.one)
    # substitute the real world coordinates of the platform points
    world = []
    for k in keys_p:
        world += list(platform.point(kin.vector(k, f"leg {leg.name!r}")))
    blade = {k: amap.transfer(v, world) for k, v in blade.items()}
    return {k: v for k, v in blade.items() if v}, amap.transfer(g, world)


class _AuxMap:
    """Maps an aux ring (main generators with extra length generators spliced in after the
    main lengths) to the main ring, substituting values for the extra generators."""

    def __init__(self, aux, main):
        self.aux, self.main = aux, main
        na = 2 * len(main.angles)
        nl = len(main.lengths)
        nextra = len(aux.lengths) - nl
        n_aux = aux.ring.ngens
        self.main_pos = list(range(na + nl)) + list(range(na + nl + nextra, n_aux))
        self.extra_pos = list(range(na + nl, na + nl + nextra))

    def embed(self, p):
        """A main ring element as an aux ring element."""
        R = self.aux.ring
        n = R.ngens
        out = {}
        for monom, coeff in p.iterterms():
            m = [0] * n
            for e, pos in zip(monom, self.main_pos):
                m[pos] = e
            out[tuple(m)] = coeff
        return R.from_dict(out) if out else R.zero

    def transfer(self, p, extra_values):
        R = self.main.ring
        out = R.zero
        powers = {}
        for monom, coeff in p.iterterms():
            term = R.from_dict({tuple(monom[i] for i in self.main_pos): coeff})
            for k, pos in enumerate(self.extra_pos):
                e = monom[pos]
                if e:
                    if (k, e) not in powers:
                        powers[(k, e)] = extra_values[k] ** e
                    term = term * powers[(k, e)]
            out += term
        return self.main.reduce(out)


def wedge_sign(n, grades_before, a_b, r):
    """Sign relating ``∧_j (P_j I^{-1})`` (legs in order) to ``det M``, M = [c_k · p_i].

    The base leg's blade (grade a_b) moves to the front past ``grades_before`` vectors;
    then (P_b I^{-1}) ^ C = (-1)^{(N-r) r} C ^ (P_b I^{-1}) = (-1)^{(N-r) r} (C ⌋ P_b) I^{-1},
    C ⌋ P_b = (-1)^{r(r-1)/2} det[c_k · p_i], and I^{-1} = (-1)^{N(N-1)/2} I.
    """
    e = a_b * grades_before + (n - r) * r + r * (r - 1) // 2 + n * (n - 1) // 2
    return -1 if e % 2 else 1


def reduced_condition(mechanism, ring, kin, values, systems):
    """The wedge of the legs' blades of non-freedom, without dummies (Eqs. 21, 27).

    With base leg b (the one with most duals) and the other legs' blades C_j, the
    condition is det M with M = [c_k · p_i] (rows: a basis of each C_j, columns: the
    passive screws p_i of leg b). By Cauchy-Binet and the generalised Laplace expansion,

        det M = Σ over ordered partitions (G_j) of the columns, |G_j| = a_j:
                sgn(G) Π_j <C_j, ∧_{i∈G_j} p_i>,

    a sum of products of blade contractions. With single duals (a_j = 1) it is the
    determinant of reciprocal products of Eq. (27), det[¹S_i ∘ ʲC].
    """
    n = mechanism.dimension
    zero = ring.zero
    a = [len(s.actuated) for s in systems]
    base = max(range(len(systems)), key=lambda j: (a[j], -j))
    p_base = systems[base].passive
    r = len(p_base)
    contents, leg_duals, blades = {}, {}, []
    for j, leg in enumerate(systems):
        if j == base:
            continue
        c, g = _primitive_complement(mechanism, ring, kin, values, j, leg)
        contents[j] = g
        blades.append((a[j], c))
        if a[j] == 1:
            leg_duals[j] = tuple(c.get((i,), zero) for i in range(n))
    wedges, contractions, memo = {}, {}, {}

    def contraction(k, group):
        key = (k, group)
        if key not in contractions:
            if group not in wedges:
                wedges[group] = exterior.wedge_vectors([p_base[i] for i in group], zero)
            w = wedges[group]
            total = zero
            for idx, coeff in blades[k][1].items():
                other = w.get(idx)
                if other:
                    total = total + coeff * other
            contractions[key] = ring.reduce(total)
        return contractions[key]

    def expand(k, rest):
        if k == len(blades):
            return ring.one
        key = (k, rest)
        if key in memo:
            return memo[key]
        total = zero
        for group in itertools.combinations(rest, blades[k][0]):
            c = contraction(k, group)
            if not c:
                continue
            remaining = tuple(i for i in rest if i not in group)
            sub = expand(k + 1, remaining)
            if not sub:
                continue
            term = ring.reduce(c * sub)
            total = total + term if exterior.permutation_sign(group + remaining) > 0 else total - term
        memo[key] = total
        return total

    value = expand(0, tuple(range(r)))
    grades_before = sum(a[j] for j in range(base))
    return wedge_sign(n, grades_before, a[base], r) * value, base, contents, leg_duals


def constraint_blade(mechanism, ring, kin, values, systems):
    """Coefficients of the wedge of the dummy duals (Eq. 22), dummy-free.

    Leg by leg, the wedge of the dummy duals is σ det(S^j)^(q_j-1) (∧ real screws) I^{-1};
    that blade is split as h_j · (primitive blade) like the blades of non-freedom. Returns
    ``(coefficients, contents)``: the coefficients of the wedge of the primitive blades
    (they vanish together at a constraint singularity) and ``{leg: h_j}``, whose zero sets
    are where a leg's own constraint wrenches degenerate.
    """
    blade = {(): ring.one}
    contents = {}
    any_dummy = False
    for j, leg in enumerate(systems):
        if not leg.indices("dummy"):
            continue
        any_dummy = True
        c, h = _primitive_complement(mechanism, ring, kin, values, j, leg, roles=("active", "passive"))
        contents[j] = h
        blade = exterior.wedge(blade, c)
    if not any_dummy:
        return [], {}
    return [ring.reduce(blade[k]) for k in sorted(blade)], contents


def closure_equations(mechanism, ring, kin):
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


def derive(mechanism, numeric=False):
    """Run the engine on a mechanism; ``numeric`` substitutes the default parameters first."""
    ring, values = build_ring(mechanism, numeric)
    kin = Kinematics(mechanism, ring, values)
    systems = _leg_systems(mechanism, ring, kin)
    _check_legs(mechanism, ring, systems)
    reduced, base, contents, leg_duals = reduced_condition(mechanism, ring, kin, values, systems)
    if not reduced:
        raise DegenerateLegError(
            f"mechanism {mechanism.name!r}: the reduced condition vanishes identically — the "
            "mechanism is singular in every configuration (its legs' passive twist systems always "
            "share a twist)"
        )
    constraint, constraint_contents = constraint_blade(mechanism, ring, kin, values, systems)
    passive_blade = exterior.wedge_vectors(systems[base].passive, ring.zero)
    base_content = _content([ring.reduce(v) for v in passive_blade.values()], ring.zero) or ring.one
    return Derivation(
        mechanism=mechanism,
        ring=ring,
        kinematics=kin,
        values=values,
        legs=systems,
        base=base,
        reduced=reduced,
        contents=contents,
        base_content=base_content,
        leg_duals=leg_duals,
        constraint=constraint,
        constraint_contents=constraint_contents,
        closures=closure_equations(mechanism, ring, kin),
    )
