"""Per-leg screw systems and their duals (Tanev, Eqs. 12-14, 18, 26).

For a leg with (dummy-completed) screws S_1..S_N, the paper's dual of joint k is
``D_k = (S_1 ^ .. ^ S_{k-1} ^ S_{k+1} ^ .. ^ S_N) I^{-1}`` (Eqs. 12-13). It satisfies
``S_i · D_k = δ_ik (-1)^(k-1) det S``, i.e. ``D_k = (-1)^(k-1) adj(S) e_k``.
By Jacobi's complementary-minor theorem the wedge of the duals of a set K of joints is::

    D_K = σ_K · det(S)^(|K|-1) · (S_{not K}) I^{-1},      (Eq. 18, Eq. 26)

with a sign σ_K fixed by the positions of K (:func:`jacobi_sign`); the wedge of the
remaining (passive) screws, dualised, is the leg's *blade of non-freedom*.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import sympy as sp
from numpy.typing import ArrayLike

from .. import tolerances, values
from ..algebra import exterior
from ..errors import ArgumentTypeError, ConfigurationError, DummyInSpanError, UnknownNameError
from ..text import describe, shorten
from ..tolerances import SINGULAR_TOL
from .numeric import configuration_scale, floating_point, relative_rank_gap, scale_free
from .record import Derivation, LegSystem
from .twist import Twist, check_legs, embed_screw, restrict_twist

if TYPE_CHECKING:
    from .diagnosis import Diagnosis

#: Jacobi's sign (Eqs. 18, 26); its home is the exterior algebra.
jacobi_sign = exterior.jacobi_sign

__all__ = ["LegSystem", "Legs", "jacobi_sign", "duals", "joint_rates"]


def duals(screws: Sequence[Sequence[Any]], zero: Any = 0) -> list[tuple[Any, ...]]:
    """The paper's duals ``D_k`` of every joint of a full leg (Eq. 13), as coordinate tuples."""
    return [exterior.joint_dual(screws, k, zero) for k in range(len(screws))]


def joint_rates(screws: Sequence[Sequence[Any]], twist: Sequence[Any]) -> list[Any]:
    """Joint rates from a platform twist (Eq. 14): ``ω_k = (D_k · V_p) / (D_k · S_k)``."""
    ds = duals(screws)
    rates = []
    for k, (s, d) in enumerate(zip(screws, ds)):
        num = exterior.dot(d, twist)
        den = exterior.dot(d, s)
        if den == 0:
            raise ZeroDivisionError(f"joint {k}: D_k · S_k = 0, the leg's screws are dependent")
        rates.append(num / den)
    return rates


class Legs:
    """The legs' view of a derivation: duals, blades of non-freedom, wrenches of constraint
    (Eqs. 12-14, 18, 26) as sympy expressions, and joint rates at a configuration."""

    def __init__(self, derivation: Derivation, diagnosis: Diagnosis):
        self.derivation = derivation
        self.diagnosis = diagnosis

    def leg(self, name: object) -> LegSystem:
        """The screw system of the leg called ``name`` (raises :class:`~gasing.errors.UnknownNameError`)."""
        for system in self.derivation.legs:
            if system.name == str(name):
                return system
        raise UnknownNameError(
            f"no leg {shorten(repr(name))}; legs: {', '.join(s.name for s in self.derivation.legs)}"
        )

    def g6(self, v: Sequence) -> tuple[sp.Expr, ...]:
        """A dual of the motion space as its 6 G6 coefficients (planar ones in e3, e4, e5,
        spherical ones in e1, e2, e3 of the frame with the centre at the origin)."""
        ring = self.derivation.ring
        return self.derivation.mechanism.space.embed([ring.to_expr(x) for x in v], sp.Integer(0))

    def joint_names(self, leg: object) -> list[str]:
        """Names of a leg's elementary screws, in order (dummies last)."""
        return list(self.leg(leg).names)

    def duals(self, leg: object) -> dict[str, tuple[sp.Expr, ...]]:
        """The paper's duals ``D_k = (∧_{i≠k} S_i) I6^{-1}`` (Eqs. 12-13) of a leg's active and
        dummy joints, ``{joint: 6 sympy coefficients}``. For a planar mechanism these are the
        6-D duals with e126 appended (Eq. 16), which coincide with the planar computation."""
        system = self.leg(leg)
        ring = self.derivation.ring
        return {system.names[k]: self.g6([ring.reduce(x) for x in exterior.joint_dual(system.screws, k, ring.zero)])
                for k in system.actuated}

    def blade_of_nonfreedom(self, leg: object) -> tuple[sp.Expr, dict[tuple[int, ...], sp.Expr]]:
        """``(scalar, blade)`` with ``∧ D_k = scalar · (∧ passive S_i) I6^{-1}`` (Eqs. 18, 26):
        ``scalar`` is σ det(S)^(a-1) (Jacobi); ``blade`` maps 1-based G6 index tuples to the
        coefficients of ``(∧ passive) I6^{-1}``, in the coordinates :meth:`duals` uses (the motion
        space's: e3, e4, e5 planar, e1, e2, e3 spherical)."""
        system = self.leg(leg)
        ring = self.derivation.ring
        n = self.derivation.dimension
        a = len(system.actuated)
        det = ring.reduce(exterior.det([list(s) for s in system.screws], ring.zero))
        scalar = ring.to_expr(ring.reduce(jacobi_sign(n, system.actuated) * det ** (a - 1)))
        blade = exterior.complement(exterior.wedge_vectors(system.passive, ring.zero), n)
        space = self.derivation.mechanism.space
        return scalar, {tuple(i + 1 for i in space.g6_indices(k)): ring.to_expr(ring.reduce(v))
                        for k, v in blade.items() if v}

    def wrenches_of_constraint(self, leg: object) -> dict[str, tuple[sp.Expr, ...]]:
        """The wrenches ``C = D~`` (polars) of a leg's dummy joints (Eq. 14), ``{joint: (f; m_O)}``."""
        system = self.leg(leg)
        return {n: d[3:] + d[:3] for n, d in self.duals(leg).items()
                if system.roles[system.names.index(n)] == "dummy"}

    def joint_rates(self, config: object, twist: object) -> dict[str, dict[str, float]]:
        """Joint rates of every leg for a platform twist at a configuration (Eq. 14).

        ``twist`` is a :class:`~gasing.singularity.twist.Twist` (what
        ``Analysis.uncontrollable_twist`` returns) or 6 numbers (ω; v_O). Returns
        ``{leg: {joint: rate}}``; dummy joints get zero rate exactly when the twist is one
        the mechanism can make.

        Where a leg's dummy screws fall in the span of its joint screws (``D_k · S_k = 0``:
        the leg completed with dummies is degenerate though its real joints are not, so
        ``Analysis.evaluate`` reports no leg singularity — Fig. 4a is such a configuration), a
        twist the leg can make gets the unique rates of its real joints and zero dummy
        rates; any other twist raises :class:`~gasing.errors.DummyInSpanError` (a
        ``ZeroDivisionError``): its rates are not defined for this choice of dummies.
        Where the leg's real joints are themselves dependent (a leg singularity, as
        ``evaluate()["leg_singular"]`` reports) :class:`~gasing.errors.DegenerateLegError`
        is raised.
        """
        diagnosis = self.diagnosis
        cfg, screws = diagnosis.leg_screws(config)  # on the loop closures, or a ConfigurationError
        t = platform_twist(twist, self.derivation.mechanism.subspace, self.derivation.center)
        text = diagnosis.text(cfg)
        out = {}
        with floating_point(f"configuration {text}"):
            check_legs(self.derivation, screws, text)
            scale = configuration_scale(self.derivation, screws)  # the one scale-free measure (numeric)
            for system, s, unit_free in zip(self.derivation.legs, screws, scale_free(screws, scale)):
                if relative_rank_gap(unit_free) > SINGULAR_TOL:
                    leg_rates = [float(r) for r in joint_rates([list(r) for r in s], list(t))]
                else:
                    leg_rates = rates_dummy_in_span(system, s, t, text, scale)
                # per unit axis: a joint whose screw is k times a unit screw (an axis given as a
                # cross product of two directions) turns k times faster than its rate here
                lengths = [axis_length(embed_screw(self.derivation, row)) for row in s]
                out[system.name] = {n: r * k for n, r, k in zip(system.names, leg_rates, lengths)}
        return out


def axis_length(screw: np.ndarray) -> float:
    """The length of a joint screw's axis direction: |ω| for a revolute, |v| for a prismatic
    (ω = 0); 1 for a zero screw."""
    w = float(np.linalg.norm(screw[:3]))
    if w > tolerances.ROUNDOFF * max(1.0, float(np.abs(screw).max())):
        return w
    v = float(np.linalg.norm(screw[3:]))
    return v if v > 0 else 1.0


def platform_twist(twist: object, subspace: str = "spatial", center: ArrayLike | None = None) -> np.ndarray:
    """A twist given from outside (a :class:`~.twist.Twist` or 6 numbers (ω; v_O)),
    checked, as a vector of the mechanism's twist space: 6 components (spatial); (ω_z, v_x, v_y)
    (planar); ω (spherical: a rotation about the centre, v at the centre zero), the
    coordinates the legs' screws are restricted to (:func:`~.derive.restrict`)."""
    if isinstance(twist, Twist):
        twist = twist.screw
    what = f"joint_rates: the twist is a Twist or 6 numbers (ω; v_O), got {describe(twist)}"
    if twist is None or isinstance(twist, (str, bytes, dict)):
        raise ArgumentTypeError(what)
    try:
        t = np.asarray(twist, dtype=float)
    except (TypeError, ValueError):
        raise ArgumentTypeError(what) from None
    if t.shape != (6,):
        raise ConfigurationError(f"joint_rates: the twist needs 6 components (ω; v_O), got shape {t.shape}")
    if not np.all(np.isfinite(t)) or np.abs(t).max() > values.VALUE_LIMIT:
        raise ConfigurationError(
            f"joint_rates: the twist's components must be finite, magnitude at most {values.VALUE_LIMIT:g}"
        )
    restricted, outside = restrict_twist(t, subspace, center)
    if np.any(np.abs(outside) > tolerances.ROUNDOFF * max(1.0, float(np.abs(t).max()))):
        if subspace == "planar":
            raise ConfigurationError("joint_rates: a planar twist has ω_x = ω_y = v_z = 0")
        c = tuple((np.zeros(3) if center is None else np.asarray(center, dtype=float)).tolist())
        raise ConfigurationError(
            f"joint_rates: a spherical mechanism's twist is a rotation about its centre {c} "
            "(the velocity there, v_O + ω × c, must be zero)"
        )
    return restricted


def rates_dummy_in_span(leg: LegSystem, s: np.ndarray, twist: np.ndarray, text: str,
                        scale: np.ndarray | None = None) -> list[float]:
    """Rates where the completed leg is degenerate but its real screws are not: the
    twist must be one the real joints make (unique rates), the dummies rest. The residual is
    measured in the scale-free coordinates of ``scale`` (:func:`~.numeric.screw_scale`), so
    that the answer does not change with the unit of length."""
    if scale is not None:
        s, twist = np.asarray(s, dtype=float) * scale, np.asarray(twist, dtype=float) * scale
    real = leg.indices("active", "passive")
    coeffs, *_ = np.linalg.lstsq(s[real].T, twist, rcond=None)
    residual = np.linalg.norm(s[real].T @ coeffs - twist)
    if residual > SINGULAR_TOL * max(float(np.linalg.norm(twist)), tolerances.TINY) and np.linalg.norm(twist) > 0:
        dummies = [leg.names[i] for i in leg.indices("dummy")]
        raise DummyInSpanError(
            f"joint_rates: at {text} the dummy joint(s) {', '.join(dummies)} of leg {leg.name!r} lie in the "
            "span of its joint screws (D_k · S_k = 0) and the twist is not one the leg can make: its "
            "joint rates are not defined for these dummy screws",
            leg=leg.name,
        )
    out = [0.0] * len(leg.names)
    for i, c in zip(real, coeffs):
        out[i] = float(c) + 0.0
    return out
