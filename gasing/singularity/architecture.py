"""The architecture verdict (:func:`generic_verdict`): is a mechanism singular in every
configuration it can be assembled in?

A mechanism is *architecturally singular* when Eq. (15) vanishes on the whole closure set. At a
configuration, the platform twists the actuators do not control are those every leg can make
with its drives locked, the intersection of the legs' passive-screw spans; their dimension is
the rank loss ``N - rank`` of the legs' stacked passive duals (the wrenches of constraint and
actuation, Eqs. 13-14). At random assembled configurations (the loop closures solved
numerically from random starts) the largest rank is the generic one, so

* ``generic_rank_loss`` = dim ∩_legs span(passive screws) at a generic assembled
  configuration (0: Eq. (15) is not identically zero on the closures);
* ``platform_rank_loss`` = the part of it inside the intended motion (the free pose's twists):
  the rank loss of the inverse Jacobian in the platform's intended degrees of freedom, which is
  what parroblib's label "Rangverlust Plattform-FG" counts;
* ``mobility`` is ``"ok"`` when every leg can make every intended platform twist, else
  ``"wrong"`` (the legs leave the platform fewer degrees of freedom than its pose has).

**Assembly modes.** The closure set can have several components (assembly modes) with different
ranks: for parroblib's P4RRPRR8G1P1A1 random assemblies give (generic, platform) rank loss
(0, 0) at 13 of 32 and (1, 1) at 19, a whole component on which the robot loses a platform
degree of freedom everywhere. On an irreducible component the rank loss is the generic (smallest)
one except on a proper subvariety, which an assembly from a random start meets with probability
0; so every distinct value of (generic loss, platform loss, mobility) among the assemblies is a
component's own, and the verdict groups the assemblies by it into :attr:`Verdict.modes` (two
components with the same ranks are one mode here: nothing above tells them apart). The fields
``generic_rank_loss``, ``platform_rank_loss`` and ``mobility`` are the regular-most values over
all assemblies (the smallest losses; ``"ok"`` if any assembly is), as with one mode.
The solver (Levenberg-Marquardt) started outside the workspace can stop on its boundary, where
legs are singular — measure zero, yet reachable by a minimiser — and a "mode" found only there
would be an artefact. So every mode but the regular-most one is confirmed: from its first
assembly perturbed by 1e-3 the closures are solved again 3 times, and each solution must keep
the mode's ranks (:func:`_confirmed`); the assemblies of a mode that fails are left out and
counted in :attr:`Verdict.unconfirmed`. For P4RRPRR8G1P1A1 both modes pass (the closures'
Jacobian also has the same rank, 20, in both).

**How many assemblies.** A mode whose share of the random starts is p is missed by k
assemblies with probability (1 - p)^k. Measured on the 46 parroblib robots whose label disagreed
with the earlier 2-assembly verdict (32 assemblies each), the minority mode's share was often
3/32 to 6/32 (P4RPRRR8G1P3A1: 3 of 32, the first of them the 18th assembly): 8 assemblies miss
a 10 % mode with probability 0.43, 16 with 0.19, 24 with 0.08. The verdict therefore takes
``agreeing`` = 24 assemblies and stops there when all of them fall in one mode (a mode with a
share over 12 % is then excluded at 95 % confidence: 0.88^24 < 0.05); when they do not, it goes
on to ``points`` = 32 attempts, for the modes' counts. Stopping early loses no detection power
against a fixed sample of 24 (a second mode seen by then is kept), and the rule counts
assemblies, not seconds: the verdict is deterministic for a seed. Two attempts that assemble
nothing end it (the caller draws other dimensions), and so do :data:`FAILURES` failed attempts
(each costs up to 6 starts of 60 iterations); ``points`` says how many assemblies it rests on.
Cost, at a load of about 2 on 2 cores: an assembly takes 0.02-0.1 s for the 3T0R and 3T1R robots
and 0.2-0.45 s for the 6-legged 3T3R ones (the finite-difference Jacobian is one vectorised call),
against 0.3-7 s to build the numeric model; ``benchmarks/verdict_modes.py`` prints the verdict's
time at 2 assemblies and with the rule above.

The screws are gasing's own, from :class:`~gasing.mechanism.Kinematics` evaluated in
double precision at the assembled configuration; ranks are taken with a relative gap.
"""

from __future__ import annotations

import math
import random
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any, NamedTuple

import numpy as np
import sympy as sp

from ..errors import MechanismError
from ..mechanism.kinematics import Kinematics
from ..mechanism.model import Distance, Mechanism, Plane

__all__ = ["Verdict", "Mode", "generic_verdict", "assemble_random", "assembled", "screws_at", "rank", "RANK_TOL",
           "ASSEMBLY_TOL", "ASSEMBLIES", "AGREEING", "FAILURES", "CONFIRMATIONS", "PERTURBATION"]

RANK_TOL = 1e-8
#: Closure residual (relative to the geometry's scale) accepted as assembled.
ASSEMBLY_TOL = 1e-11
#: Attempts at an assembly the verdict makes at most, and the number of assemblies after which
#: it stops when all of them fall in one mode (module docstring: "How many assemblies").
ASSEMBLIES = 32
AGREEING = 24
#: Failed attempts after which the verdict stops (with the assemblies it has).
FAILURES = 8


class Mode(NamedTuple):
    """One assembly mode: the assemblies that share their ranks (module docstring)."""

    generic_rank_loss: int
    platform_rank_loss: int | None  # None without a free pose
    mobility_ok: bool
    assemblies: int  # how many of the verdict's assemblies fell in this mode

    @property
    def singular(self) -> bool:
        """Whether the mechanism is singular everywhere in this mode."""
        return bool(self.generic_rank_loss) or not self.mobility_ok

    def describe(self) -> str:
        """The mode's ranks in words ("regular", "rank loss 1", ...)."""
        if not self.singular:
            return "regular"
        parts = []
        if self.generic_rank_loss:
            text = f"rank loss {self.generic_rank_loss}"
            if self.platform_rank_loss is not None and self.platform_rank_loss != self.generic_rank_loss:
                text += f" ({self.platform_rank_loss} in the platform's degrees of freedom)"
            parts.append(text)
        if not self.mobility_ok:
            parts.append("mobility wrong")
        return ", ".join(parts)

    def cell(self) -> str:
        """The mode in a CSV cell: ``generic,platform[,wrong]×count`` ("-" for no platform loss)."""
        platform = "-" if self.platform_rank_loss is None else str(self.platform_rank_loss)
        return f"{self.generic_rank_loss},{platform}{'' if self.mobility_ok else ',wrong'}×{self.assemblies}"

    @classmethod
    def from_cell(cls, text: str) -> Mode:
        """The mode a :meth:`cell` wrote (a ``modes`` column read back)."""
        ranks, _, count = text.partition("×")
        parts = ranks.split(",")
        if len(parts) not in (2, 3) or parts[2:] not in ([], ["wrong"]) or not count.isdigit():
            raise MechanismError(f"mode cell {text[:40]!r} is not generic,platform[,wrong]×count")
        return cls(int(parts[0]), None if parts[1] == "-" else int(parts[1]), parts[2:] != ["wrong"], int(count))


@dataclass(frozen=True)
class Verdict:
    """The architecture verdict of a mechanism (see the module's docstring)."""

    architecture_singular: bool
    generic_rank_loss: int
    platform_rank_loss: int | None  # None without a free pose (the intended motion is everything)
    mobility: str  # "ok" | "wrong"
    dimension: int
    points: int  # assembled configurations the ranks were taken at
    reason: str
    #: the assembly modes, the regular-most first (then the larger); their counts sum to ``points``
    modes: tuple[Mode, ...] = ()
    #: one assembled configuration of each mode (its first), ``(variable name, value)`` pairs,
    #: in the order of ``modes``: where to look at a mode (``gasing check --at``)
    configurations: tuple[tuple[tuple[str, float], ...], ...] = ()
    #: assemblies left out because their mode failed the perturbation test (module docstring):
    #: points where a regular component's ranks drop, not a component of their own
    unconfirmed: int = 0

    def configuration(self, mode: int) -> dict[str, float]:
        """The assembled configuration of ``modes[mode]``, variable name -> value."""
        return dict(self.configurations[mode])

    @property
    def mode_dependent(self) -> bool:
        """Whether the assemblies fall in more than one mode (the ranks depend on the mode)."""
        return len(self.modes) > 1

    @property
    def singular_modes(self) -> tuple[Mode, ...]:
        """The modes in which the mechanism is singular everywhere."""
        return tuple(m for m in self.modes if m.singular)

    def summary(self) -> str:
        """The verdict in one line (naming the modes when there are several)."""
        if self.mode_dependent:
            singular = sorted(self.singular_modes, key=lambda m: -m.assemblies)
            regular = [m for m in self.modes if not m.singular]
            parts = [f"{m.describe()} at {m.assemblies} of {self.points} assemblies" for m in singular]
            parts += [f"regular at {m.assemblies}" for m in regular]
            return (f"architecture singular in {len(singular)} of {len(self.modes)} assembly modes: "
                    + ", ".join(parts))
        if not self.architecture_singular:
            return f"architecture: regular (generic rank loss 0 at {self.points} assembled configurations)"
        return f"architecture singular: {self.reason}"

    def modes_cell(self) -> str:
        """The modes in a CSV cell, e.g. ``0,0×13;1,1×19``."""
        return ";".join(m.cell() for m in self.modes)


# -- a numeric ring for gasing's own kinematics ----------------------------------------------------
class _F(float):
    """A float that also multiplies and adds exact rationals (the ring's coefficients)."""

    def _o(self, other: Any) -> float:
        return float(other)

    def __add__(self, o: Any) -> _F:
        return _F(float(self) + self._o(o))

    __radd__ = __add__

    def __sub__(self, o: Any) -> _F:
        return _F(float(self) - self._o(o))

    def __rsub__(self, o: Any) -> _F:
        return _F(self._o(o) - float(self))

    def __mul__(self, o: Any) -> _F:
        return _F(float(self) * self._o(o))

    __rmul__ = __mul__

    def __truediv__(self, o: Any) -> _F:
        return _F(float(self) / self._o(o))

    def __neg__(self) -> _F:
        return _F(-float(self))

    def __pow__(self, e: Any, mod: None = None) -> _F:
        return _F(float(self) ** float(e))


class _NumericRing:
    """Duck-typed stand-in for :class:`~gasing.algebra.ring.TrigRing` at one configuration:
    every generator is its value, so :class:`Kinematics` computes float screws."""

    def __init__(self, point: dict[sp.Symbol, float], parameters: dict[sp.Symbol, sp.Expr]):
        self.one = _F(1.0)
        self.zero = _F(0.0)
        self.cos = {s: _F(math.cos(v)) for s, v in point.items()}
        self.sin = {s: _F(math.sin(v)) for s, v in point.items()}
        self.gen = {s: _F(v) for s, v in point.items()}
        self.constant_cos: dict[sp.Expr, _F] = {}
        self.constant_sin: dict[sp.Expr, _F] = {}
        self.subs: dict[sp.Basic, sp.Basic] = {s: sp.Float(v, 17) for s, v in point.items()}
        self.subs.update({k: sp.sympify(v) for k, v in parameters.items()})
        self.cache: dict[sp.Expr, _F] = {}

    def from_expr(self, expr: Any, where: str = "expression") -> _F:
        e = sp.sympify(expr)
        hit = self.cache.get(e)
        if hit is None:
            try:
                hit = _F(complex(e.xreplace(self.subs).evalf(17)).real)
            except (TypeError, ValueError):
                raise MechanismError(f"{where}: {str(e)[:80]} is not a number at the configuration") from None
            self.cache[e] = hit
        return hit


# -- numeric model --------------------------------------------------------------------------------
class _Model:
    """A mechanism's closures as a fast numeric function of its variable vector."""

    def __init__(self, mechanism: Mechanism):
        self.mechanism = mechanism
        self.params = {k: sp.sympify(v) for k, v in mechanism.parameters.items()}
        self.variables = [v.symbol for v in mechanism.variables]
        self.kinds = [v.kind for v in mechanism.variables]
        exprs = []
        self.geometric: list[Distance | Plane] = []
        for c in mechanism.closures:
            if isinstance(c, (Distance, Plane)):
                self.geometric.append(c)
            else:
                exprs.append(sp.sympify(c[1]).xreplace(self.params))
        compiled = _geometric_expressions(mechanism, self.geometric) if self.geometric else None
        if compiled is not None:  # the same residuals, as expressions: one vectorised call, no kinematics
            exprs.extend(e.xreplace(self.params) for e in compiled)
            self.geometric = []
        self._expr_fn: Callable[..., Any] | None = None
        if exprs:
            self._expr_fn = sp.lambdify(self.variables, exprs, modules="numpy", cse=True, docstring_limit=0)
        self.n_closures = len(exprs) + len(self.geometric)
        #: further equations on the configuration (:func:`assembled`'s ``extra``)
        self.extra: Callable[[dict[sp.Symbol, float]], Sequence[float]] | None = None
        # the joints' coordinates, evaluated together (the numeric ring's cache is seeded with them)
        self._joint_exprs: list[sp.Expr] = []
        seen: set[sp.Expr] = set()
        for leg in mechanism.legs:
            for j in leg.joints:
                for vec in (j.point, j.axis, *(j.axes or ())):
                    if isinstance(vec, tuple):
                        for c in vec:
                            e = sp.sympify(c)
                            if e.free_symbols and e not in seen:
                                seen.add(e)
                                self._joint_exprs.append(e)
        self._joint_fn: Callable[..., Any] | None = None
        if self._joint_exprs:
            subs = [e.xreplace(self.params) for e in self._joint_exprs]
            self._joint_fn = sp.lambdify(self.variables, subs, modules="numpy", cse=True, docstring_limit=0)

    def point(self, v: np.ndarray) -> dict[sp.Symbol, float]:
        return {s: float(x) for s, x in zip(self.variables, v)}

    def kinematics(self, v: np.ndarray) -> Kinematics:
        ring = _NumericRing(self.point(v), self.params)
        if self._joint_fn is not None:
            values = np.asarray(self._joint_fn(*v), dtype=float).ravel()
            ring.cache.update({e: _F(x) for e, x in zip(self._joint_exprs, values)})
        return Kinematics(self.mechanism, ring)  # type: ignore[arg-type]

    def residual_rows(self, points: np.ndarray) -> np.ndarray | None:
        """The residuals at each row of ``points`` (configurations × variables) in one vectorised
        call, one row each; ``None`` where they need the kinematics (geometric closures) or an
        extra condition (:func:`assembled`): then :meth:`residual` point by point."""
        if self.geometric or self._expr_fn is None or self.extra is not None:
            return None
        m = points.shape[0]
        out = self._expr_fn(*points.T)
        return np.stack([np.broadcast_to(np.asarray(x, dtype=float), (m,)) for x in out], axis=1)

    def residual(self, v: np.ndarray) -> np.ndarray:
        out: list[float] = []
        if self._expr_fn is not None:
            out.extend(np.asarray(self._expr_fn(*v), dtype=float).ravel())
        if self.geometric:
            kin = self.kinematics(v)
            for c in self.geometric:
                p = np.array(kin.platform.point(kin.vector(c.platform_point, "closure")), dtype=float)
                b = np.array(kin.vector(c.base_point, "closure"), dtype=float)
                if isinstance(c, Distance):
                    length = float(kin.convert(c.length, "closure"))  # type: ignore[arg-type]
                    out.append(float((p - b) @ (p - b)) - length**2)
                else:
                    n = np.array(kin.vector(c.normal, "closure"), dtype=float)
                    out.append(float((p - b) @ n))
        if self.extra is not None:
            out.extend(float(x) for x in self.extra(self.point(v)))
        return np.array(out, dtype=float)


def _geometric_expressions(mechanism: Mechanism, closures: Sequence[Distance | Plane]) -> list[sp.Expr] | None:
    """The Distance and Plane closures' residuals (as :meth:`_Model.residual` computes them) as
    sympy expressions, from gasing's kinematics in the derivation's ring with the parameters
    substituted; ``None`` where that ring cannot be built (then they are evaluated point by point)."""
    from ..errors import GasingError
    from .derive import build_ring

    try:
        ring, values = build_ring(mechanism, numeric=True)
        kin = Kinematics(mechanism, ring, values)
        out = []
        for c in closures:
            p = kin.platform.point(kin.vector(c.platform_point, "closure"))
            b = kin.vector(c.base_point, "closure")
            if isinstance(c, Distance):
                length = kin.convert(c.length, "closure")
                poly = sum(((x - y) ** 2 for x, y in zip(p, b)), ring.zero) - length ** 2
            else:
                n = kin.vector(c.normal, "closure")
                poly = sum(((x - y) * z for x, y, z in zip(p, b, n)), ring.zero)
            out.append(ring.to_expr(poly))
        return out
    except (GasingError, ValueError, TypeError):
        return None


def _jacobian(model: _Model, v: np.ndarray, r0: np.ndarray) -> np.ndarray:
    """Forward differences of the residual at ``v`` (all columns in one vectorised call when the
    closures allow it)."""
    h = 1e-7
    shifted = v + h * np.eye(len(v))
    rows = model.residual_rows(shifted)
    if rows is not None:
        return (rows - r0).T / h
    return np.array([(model.residual(w) - r0) / h for w in shifted]).T


def _random_start(model: _Model, rng: random.Random) -> np.ndarray:
    return np.array([rng.uniform(-math.pi, math.pi) if k == "angle" else rng.uniform(-1.0, 1.0)
                     for k in model.kinds])


def _solve(model: _Model, v: np.ndarray, iterations: int = 60) -> np.ndarray | None:
    """Damped Gauss-Newton (Levenberg-Marquardt) on the closures from ``v``: a configuration with
    residual below :data:`ASSEMBLY_TOL` (10x that when the steps stall), or ``None``."""
    r = model.residual(v)
    lam = 1e-3
    for _ in range(iterations):
        norm = float(np.linalg.norm(r))
        if not math.isfinite(norm):
            return None
        if norm < ASSEMBLY_TOL:
            return v
        J = _jacobian(model, v, r)
        JtJ, g = J.T @ J, J.T @ r
        improved = False
        while lam < 1e8:
            step = np.linalg.lstsq(JtJ + lam * np.eye(len(v)), g, rcond=None)[0]
            w = v - step
            rw = model.residual(w)
            if float(np.linalg.norm(rw)) < norm:
                v, r = w, rw
                lam = max(lam / 10, 1e-12)
                improved = True
                break
            lam *= 10
        if not improved:
            break
    return v if float(np.linalg.norm(r)) < ASSEMBLY_TOL * 10 else None


def assemble_random(model: _Model, rng: random.Random, tries: int = 6, iterations: int = 60) -> np.ndarray | None:
    """A configuration on the loop closures, found by damped Gauss-Newton (Levenberg-Marquardt)
    from random starts; ``None`` if none converged."""
    if model.n_closures == 0:
        return _random_start(model, rng)
    for _ in range(tries):
        v = _solve(model, _random_start(model, rng), iterations)
        if v is not None:
            return v
    return None


#: Re-solves from a perturbed start that confirm a minority mode, and the perturbation's size.
CONFIRMATIONS = 3
PERTURBATION = 1e-3


def _confirmed(model: _Model, v: np.ndarray, key: tuple[int, int | None, bool], rng: random.Random) -> bool:
    """Whether the assembly ``v`` lies on a component of its own ranks: from
    :data:`CONFIRMATIONS` starts perturbed by :data:`PERTURBATION` the closures are solved again
    and every solution keeps the ranks ``key`` (and at least one converges). A point of a
    regular component where the ranks drop (a proper subvariety: a workspace boundary, a folded
    leg) fails: the nearby solutions are generic points of that component, with the smaller
    losses."""
    kept = 0
    for _ in range(CONFIRMATIONS):
        w = v + np.array([rng.gauss(0.0, PERTURBATION) for _ in v])
        s = _solve(model, w) if model.n_closures else w
        if s is None:
            continue
        if _losses(model, s) != key:
            return False
        kept += 1
    return kept > 0


def assembled(mechanism: Mechanism, seed: int | str = 0,
              extra: Callable[[dict[sp.Symbol, float]], Sequence[float]] | None = None,
              tries: int = 12) -> dict[sp.Symbol, float] | None:
    """A configuration on the mechanism's loop closures (and on ``extra(config) = 0`` when
    given: a singularity condition, say), found from random starts; ``None`` if none was."""
    model = _Model(mechanism)
    if extra is not None:
        model.extra = extra
        model.n_closures += 1
    v = assemble_random(model, random.Random(f"gasing-assembled:{seed}"), tries=tries)
    return None if v is None else model.point(v)


def _project(mechanism: Mechanism, s: np.ndarray, center: np.ndarray | None) -> np.ndarray:
    """A G6 screw (v; b) in the mechanism's motion-space coordinates."""
    if mechanism.subspace == "planar":
        return s[[2, 3, 4]]
    if mechanism.subspace == "spherical":
        assert center is not None
        b = s[3:] - np.cross(center, s[:3])
        return np.concatenate([s[:3], b])[[0, 1, 2]]
    return s


def screws_at(model: _Model, v: np.ndarray) -> tuple[list[tuple[str, list[tuple[str, np.ndarray]]]], list[np.ndarray]]:
    """Every leg's (role, screw) list and the free pose's twists at configuration ``v``,
    in motion-space coordinates (gasing's :class:`Kinematics`, in floats)."""
    mech = model.mechanism
    kin = model.kinematics(v)
    center = None
    if mech.subspace == "spherical":
        center = np.array([float(kin.convert(c, "center")) for c in mech.center])  # type: ignore[arg-type]
    legs: list[tuple[str, list[tuple[str, np.ndarray]]]] = []
    if mech.has_generating_leg:
        chain = [(e.role, _project(mech, np.array(e.screw, dtype=float), center)) for e in kin.chain_screws()]
        legs.append((mech.chain_leg, chain))
    for leg in mech.legs:
        legs.append((leg.name, [(e.role, _project(mech, np.array(e.screw, dtype=float), center))
                                for e in kin.leg_screws(leg)]))
    free = [_project(mech, np.array(t, dtype=float), center) for t in kin.free_screws()]
    return legs, free


def rank(rows: Sequence[np.ndarray] | np.ndarray, tol: float = RANK_TOL) -> int:
    """The numeric rank of a set of vectors (relative singular-value gap)."""
    a = np.atleast_2d(np.asarray(rows, dtype=float))
    if a.size == 0:
        return 0
    sv = np.linalg.svd(a, compute_uv=False)
    if sv[0] == 0:
        return 0
    return int(np.sum(sv > tol * sv[0]))


def _basis(rows: Sequence[np.ndarray], n: int, tol: float = RANK_TOL) -> np.ndarray:
    """An orthonormal basis (rows) of the span of ``rows``."""
    if not len(rows):
        return np.zeros((0, n))
    a = np.asarray(rows, dtype=float)
    u, sv, vt = np.linalg.svd(a)
    k = int(np.sum(sv > tol * sv[0])) if sv.size and sv[0] > 0 else 0
    return vt[:k]


def _intersection_dim(spans: Iterable[np.ndarray], n: int) -> int:
    """dim of the intersection of subspaces given by basis rows: n - rank of their complements."""
    comps = []
    for b in spans:
        if b.shape[0] == 0:
            return 0
        # the orthogonal complement of span(b)
        _, sv, vt = np.linalg.svd(np.vstack([b, np.zeros((max(0, n - b.shape[0]), n))]))
        comps.append(vt[b.shape[0]:])
    stacked = np.vstack(comps) if comps else np.zeros((0, n))
    return n - rank(stacked) if stacked.shape[0] else n


def _losses(model: _Model, v: np.ndarray) -> tuple[int, int | None, bool]:
    """(rank loss, intended rank loss, mobility ok) at one configuration."""
    mech = model.mechanism
    n = mech.dimension
    legs, free = screws_at(model, v)
    passive_spans, all_spans = [], []
    for _, screws in legs:
        passive_spans.append(_basis([s for role, s in screws if role == "passive"], n))
        all_spans.append(_basis([s for role, s in screws if role != "dummy"], n))
    loss = _intersection_dim(passive_spans, n)
    if not free:
        return loss, None, True
    T = _basis(free, n)
    mobility = all(rank(np.vstack([b, T])) == b.shape[0] for b in all_spans)
    inter = _intersection_dim(passive_spans, n)
    if inter == 0:
        return loss, 0, mobility
    # dim(T ∩ X) = dim T + dim X - dim(T + X), X the intersection of the passive spans
    X = _intersection_basis(passive_spans, n)
    both = rank(np.vstack([T, X]))
    return loss, T.shape[0] + X.shape[0] - both, mobility


def _intersection_basis(spans: Sequence[np.ndarray], n: int) -> np.ndarray:
    comps = []
    for b in spans:
        _, sv, vt = np.linalg.svd(np.vstack([b, np.zeros((max(0, n - b.shape[0]), n))]))
        comps.append(vt[b.shape[0]:])
    stacked = np.vstack(comps)
    _, sv, vt = np.linalg.svd(np.vstack([stacked, np.zeros((max(0, n - stacked.shape[0]), n))]))
    k = int(np.sum(sv > RANK_TOL * sv[0])) if sv[0] > 0 else 0
    return vt[k:]


def generic_verdict(mechanism: Mechanism, seed: int | str = 0, points: int = ASSEMBLIES,
                    agreeing: int = AGREEING) -> Verdict:
    """The architecture verdict (module docstring): ranks at random assembled configurations,
    the defaults of the design parameters substituted — ``agreeing`` assemblies when they all
    fall in one mode, else up to ``points`` attempts; grouped into assembly modes. Deterministic
    for a ``seed``. Raises :class:`~gasing.errors.MechanismError` when no configuration on the
    closures is found (two attempts that assemble nothing end the search)."""
    if not isinstance(mechanism, Mechanism):
        raise MechanismError(f"generic_verdict: expected a Mechanism, got {type(mechanism).__name__}")
    if isinstance(points, bool) or not isinstance(points, int) or points < 1:
        raise MechanismError(f"generic_verdict: points must be a positive integer, got {points!r}")
    if isinstance(agreeing, bool) or not isinstance(agreeing, int) or agreeing < 1:
        raise MechanismError(f"generic_verdict: agreeing must be a positive integer, got {agreeing!r}")
    rng = random.Random(f"gasing-verdict:{seed}")
    model = _Model(mechanism)
    losses: list[tuple[int, int | None, bool]] = []
    configs: list[tuple[tuple[str, float], ...]] = []
    failures = 0
    for _ in range(points):
        if failures >= (FAILURES if losses else 2):
            break  # two attempts found nothing: the dimensions, not the starts (the caller re-draws)
        if len(losses) >= agreeing and len(set(losses)) == 1:
            break
        v = assemble_random(model, rng)
        if v is None:
            failures += 1
            continue
        losses.append(_losses(model, v))
        configs.append(tuple((str(k), float(x)) for k, x in zip(model.variables, v)))
    if not losses:
        raise MechanismError(f"mechanism {mechanism.name!r}: no configuration satisfying its "
                             f"{model.n_closures} loop closures was found from random starts")
    losses, configs, unconfirmed = _drop_unconfirmed(model, losses, configs, rng)
    loss = min(x[0] for x in losses)
    intended = None if losses[0][1] is None else min(int(x[1] or 0) for x in losses)
    mobility = "ok" if any(x[2] for x in losses) else "wrong"
    n = mechanism.dimension
    reasons = []
    if mobility == "wrong":
        reasons.append("the legs leave the platform fewer degrees of freedom than its pose has")
    if loss:
        reasons.append(f"generic rank loss {loss}: {loss} platform twist(s) every leg makes with its drives "
                       f"locked, in every assembled configuration (Eq. 15 vanishes identically)")
    return Verdict(bool(loss) or mobility == "wrong", loss, intended, mobility, n, len(losses),
                   "; ".join(reasons) or "regular", *_modes(losses, configs), unconfirmed)


def _regular_first(key: tuple[int, int | None, bool]) -> tuple[bool, int, int]:
    """The order of assembly modes, the regular-most first: mobility ok, then the smaller losses."""
    return (not key[2], key[0], key[1] or 0)


def _drop_unconfirmed(model: _Model, losses: list[tuple[int, int | None, bool]],
                      configs: list[tuple[tuple[str, float], ...]], rng: random.Random
                      ) -> tuple[list[tuple[int, int | None, bool]], list[tuple[tuple[str, float], ...]], int]:
    """The assemblies without those of modes that fail :func:`_confirmed` at their first
    assembly (the regular-most mode — smallest losses, mobility ok — is never tested: ranks only
    drop on special sets), and how many were dropped."""
    if len(set(losses)) < 2:
        return losses, configs, 0
    best = min(set(losses), key=_regular_first)
    first: dict[tuple[int, int | None, bool], tuple[tuple[str, float], ...]] = {}
    for x, c in zip(losses, configs):
        first.setdefault(x, c)
    false = {k for k, c in first.items()
             if k != best and not _confirmed(model, np.array([x for _, x in c]), k, rng)}
    kept = [(x, c) for x, c in zip(losses, configs) if x not in false]
    return [x for x, _ in kept], [c for _, c in kept], len(losses) - len(kept)


def _modes(losses: Sequence[tuple[int, int | None, bool]], configs: Sequence[tuple[tuple[str, float], ...]]
           ) -> tuple[tuple[Mode, ...], tuple[tuple[tuple[str, float], ...], ...]]:
    """The assemblies' (loss, intended loss, mobility ok) grouped into modes, the regular-most
    first (mobility ok, then the smaller losses), equal ranks by their count; and the first
    configuration of each."""
    counts: dict[tuple[int, int | None, bool], int] = {}
    first: dict[tuple[int, int | None, bool], tuple[tuple[str, float], ...]] = {}
    for x, c in zip(losses, configs):
        counts[x] = counts.get(x, 0) + 1
        first.setdefault(x, c)
    keys = sorted(counts, key=lambda k: (*_regular_first(k), -counts[k]))
    return tuple(Mode(g, p, ok, counts[(g, p, ok)]) for g, p, ok in keys), tuple(first[k] for k in keys)
