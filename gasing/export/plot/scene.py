"""The numbers behind a picture: joint points, joint axes, wrenches and lines of a
mechanism at a configuration, all computed from gasing's results (no drawing here).

Joint points are the mechanism's joint points moved by the pose chain (the platform
motion of the derivation, Eq. 9), joint axes come from the numeric joint screws, the
wrenches along the legs are the polars of the paper's duals
(:meth:`~gasing.Analysis.duals`, Eq. 14).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
import sympy as sp

from ...errors import ConfigurationError
from ...mechanism.model import Prismatic, Revolute
from ...singularity.numeric import complement_basis, relative_rank_gap
from ...singularity.twist import embed, restrict_twist
from ...tolerances import ROUNDOFF, SINGULAR_TOL, TINY

if TYPE_CHECKING:
    from ...singularity.results import Results

__all__ = [
    "PAPER_LABELS",
    "config_values",
    "config_text",
    "pretty",
    "joint_points",
    "paper_points",
    "paper_label",
    "joint_axes",
    "polar_wrenches",
    "leg_wrenches",
    "force_line",
    "line_distance",
    "closest_point",
    "clip_line",
    "wrenches_dependent",
    "leg_chains",
    "driven_joints",
    "chain_revolutes",
]

#: The paper's names of the joint points of the bundled models (label -> joint name).
#: ``"platform"`` is the origin of the platform frame.
PAPER_LABELS = {
    "four_bar": {"A": "1S1", "B": "1S2", "C": "2S2", "D": "2S1"},
    "rrprr_3sps": {
        "O": "1S1",
        "W": "platform",
        **{f"B{j}": f"{j}U" for j in "234"},
        **{f"P{j}": f"{j}S" for j in "234"},
    },
}

#: Below this norm (relative) a direction or a force is taken as zero when drawing: round-off.
_NEGLIGIBLE = ROUNDOFF


# -- configurations ----------------------------------------------------------------
def config_values(analysis: Results, config: Mapping[Any, float]) -> tuple[dict[Any, float], dict[Any, float]]:
    """(variables -> float, free parameters -> float) from ``{name: value}``."""
    names = {v.name: v for v in analysis.variables}
    free = {p.name: p for p in analysis.free_parameters}
    fixed = {p.name for p in analysis.parameters} - set(free)
    variables, params = {}, {p: float(analysis.parameters[p]) for p in free.values()}
    for k, v in dict(config).items():
        key = k.name if isinstance(k, sp.Symbol) else str(k)
        if key in names:
            variables[names[key]] = float(v)
        elif key in free:
            params[free[key]] = float(v)
        elif key in fixed:
            raise ConfigurationError(f"configuration: parameter {key} was fixed by numeric=True")
        else:
            raise ConfigurationError(f"configuration: unknown name {key!r}; variables are {', '.join(names)}")
    missing = [n for n, s in names.items() if s not in variables]
    if missing:
        raise ConfigurationError(f"configuration: no value for {', '.join(missing)}")
    return variables, params


def pretty(name: str) -> str:
    """A variable name with its Greek prefix as a letter: ``theta1`` -> ``θ1``."""
    greek = {"theta": "θ", "phi": "φ", "psi": "ψ", "alpha": "α"}
    for k, g in greek.items():
        if name.startswith(k):
            return g + name[len(k):]
    return name


def config_text(analysis: Results, config: Mapping[Any, float]) -> str:
    """``θ1 = 30.0°, d3 = 1.5`` for a figure title."""
    v, _ = config_values(analysis, config)
    parts = []
    for w in analysis.mechanism.variables:
        s, x, kind = w.symbol, v[w.symbol], w.kind
        x = float(x) + 0.0  # no "-0.0"
        text = f"{np.degrees(x):.1f}°" if kind == "angle" else f"{x:.3g}"
        parts.append(f"{pretty(s.name)} = {'0.0°' if text == '-0.0°' else text}")
    return ", ".join(parts)


def _evaluate(analysis, rows, config):
    """Float values, an array (k, m), of rows of ring elements or sympy expressions in the
    configuration variables and free parameters, at a configuration."""
    ring = analysis.derivation.ring
    variables, params = config_values(analysis, config)
    args = list(analysis.variables) + list(analysis.free_parameters)
    exprs = [[ring.to_expr(c) if hasattr(c, "as_expr") else sp.sympify(c) for c in row] for row in rows]
    if not exprs:
        return np.zeros((0, 0))
    fn = sp.lambdify(args, exprs, "numpy")
    values = fn(*[variables[a] if a in variables else params[a] for a in args])
    return np.array(values, dtype=float).reshape(len(exprs), len(exprs[0]))


# -- points and axes ---------------------------------------------------------------
def chain_revolutes(analysis: Results) -> list[str]:
    """Names of the pose chain's revolutes, in chain order."""
    return [el.name or el.variable.name for el in analysis.mechanism.chain if isinstance(el, Revolute)]


def _chain_joints(analysis: Results, kinds: tuple[type[Revolute] | type[Prismatic], ...]) -> tuple[list[str], list[Any], Any]:
    """Names and points (ring elements) of the pose chain's joints of the given kinds, each
    moved by the motions before it (Eq. 9) — a prismatic joint's point is the origin of the
    frame it slides in — and the platform motion."""
    kin = analysis.derivation.kinematics
    prefixes, platform = kin.chain_motions()
    names, elements = [], []
    for i, el in enumerate(analysis.mechanism.chain):
        if isinstance(el, kinds):  # the joints (a free translate/rotate has a variable, no name)
            names.append(el.name or el.variable.name)
            p = el.point if isinstance(el, Revolute) else (0, 0, 0)
            where = f"chain[{i}].point" if isinstance(el, Revolute) else f"chain[{i}]"
            elements.append(prefixes[i].point(kin.vector(p, where)))
    return names, elements, platform


def joint_points(analysis: Results, config: Mapping[Any, float]) -> dict[str, np.ndarray]:
    """World points of the mechanism's joints at a configuration.

    Returns ``{joint name: array(3)}`` for every revolute of the pose chain (its point,
    moved by the motions before it, Eq. 9) and every R, U or S joint of the other legs
    (base points as given, platform points moved by the platform pose), plus
    ``"platform"``, the origin of the platform frame. Dummy joints are left out.

    >>> import gasing
    >>> an = gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)
    >>> p = joint_points(an, dict(theta1=0, theta2=0, d3=1.5, theta4=0, theta5=0))
    >>> [round(float(x), 6) + 0 for x in p["platform"]], [round(float(x), 6) + 0 for x in p["2S"]]
    ([0.0, 0.0, 1.5], [0.0, 1.0, 1.5])
    """
    d = analysis.derivation
    kin = d.kinematics
    mech = analysis.mechanism
    names, elements, platform = _chain_joints(analysis, (Revolute,))
    for leg in mech.legs:
        for j in leg.joints:
            if j.point is None or j.role == "dummy":
                continue
            p = kin.vector(j.point, f"joint {j.name!r}")
            names.append(j.name)
            elements.append(platform.point(p) if j.frame == "platform" else p)
    zero = d.ring.zero
    names.append("platform")
    elements.append(platform.point((zero, zero, zero)))
    values = _evaluate(analysis, elements, config)
    return {n: np.asarray(v, dtype=float) for n, v in zip(names, values)}


def paper_label(analysis: Results) -> Callable[[str], str]:
    """A function joint name -> the paper's letter for it (the name itself if none)."""
    names = {v: k for k, v in PAPER_LABELS.get(analysis.name, {}).items()}
    return lambda n: names.get(n, n)


def paper_points(analysis: Results, config: Mapping[Any, float]) -> dict[str, np.ndarray]:
    """The joint points of a bundled model under the paper's letters.

    Four-bar: A, B, C, D (Fig. 1). 5-dof manipulator: O (base of the RRPRR leg),
    W (its wrist, the platform origin), B2..B4 (base points of the SPS legs),
    P2..P4 (their platform points).
    """
    labels = PAPER_LABELS.get(analysis.name)
    if labels is None:
        raise ValueError(
            f"paper_points: no paper labels for mechanism {analysis.name!r}; "
            f"known: {', '.join(sorted(PAPER_LABELS))} (use joint_points)"
        )
    pts = joint_points(analysis, config)
    return {label: pts[name] for label, name in labels.items()}


def joint_axes(analysis: Results, config: Mapping[Any, float]) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """``{joint name: (point, unit direction)}`` of every real joint of the pose chain.

    The direction is the screw's ω for a revolute and its v for a prismatic joint
    (from :meth:`~gasing.Analysis.screws_at`); the point is the joint's point, or for a
    prismatic joint the origin of the frame it slides in.
    """
    mech = analysis.mechanism
    names, elements, _ = _chain_joints(analysis, (Revolute, Prismatic))
    points = _evaluate(analysis, elements, config)
    screws = analysis.screws_at(config, closures=False)[mech.chain_leg]
    out = {}
    for n, p in zip(names, points):
        s = np.asarray(screws[n], dtype=float)
        u = s[:3] if np.linalg.norm(s[:3]) > _NEGLIGIBLE else s[3:]
        out[n] = (np.asarray(p, dtype=float), u / np.linalg.norm(u))
    return out


def driven_joints(analysis: Results) -> set[str]:
    """Names of the driven (active) joints of every leg."""
    return {n for leg in analysis.derivation.legs for i, n in enumerate(leg.names) if leg.roles[i] == "active"}


def leg_chains(analysis: Results, points: dict[str, Any]) -> dict[str, list[str]]:
    """Joint-point polylines of each leg, base to platform: {leg: [joint names]}."""
    mech = analysis.mechanism
    out = {mech.chain_leg: [n for n in chain_revolutes(analysis) if n in points]}
    for leg in mech.legs:
        out[leg.name] = [j.name for j in leg.joints if j.name in points]
    return out


# -- wrenches ----------------------------------------------------------------------
def polar_wrenches(analysis: Results, config: Mapping[Any, float],
                   roles: Sequence[str] = ("dummy",)) -> dict[str, dict[str, np.ndarray]]:
    """The wrenches ``(f; m_O)`` that are the polars of the paper's duals, at a configuration.

    For every leg, the duals :meth:`~gasing.Analysis.duals` of its joints with the given
    roles (``"dummy"`` and/or ``"active"``) are evaluated and their parts swapped
    (Eq. 14: ``R_k = D~_k``). With the default, these are the wrenches of constraint
    ¹Cd, ²Cd of the four-bar (Eqs. 16-17, :meth:`~gasing.Analysis.wrenches_of_constraint`);
    with ``roles=("active",)`` the dual of an SPS leg's P joint gives the line ʲC along the
    leg (Eq. 27). Returns ``{leg: {joint: array(6)}}``, legs without such joints left out.
    """
    out = {}
    for leg in analysis.derivation.legs:
        names = [leg.names[i] for i in leg.indices(*roles)]
        if not names:
            continue
        duals = analysis.duals(leg.name)
        values = _evaluate(analysis, [duals[n] for n in names], config)
        out[leg.name] = {n: np.concatenate([v[3:], v[:3]]) for n, v in zip(names, values)}
    return out


def leg_wrenches(analysis: Results, config: Mapping[Any, float],
                 roles: Sequence[str] = ("active", "passive")) -> dict[str, np.ndarray]:
    """Wrenches each leg transmits, computed numerically (SVD) from the joint screws.

    An independent check of :func:`polar_wrenches`. For every leg, an orthonormal basis
    of the wrenches ``(f; m_O)`` reciprocal to the screws of the joints with the given
    roles, within the mechanism's twist space (Eq. 14: a dual's polar is a reciprocal
    wrench). With the default roles these are the leg's wrenches of constraint — ¹Cd and
    ²Cd of the four-bar (Eqs. 16-17), forces along the legs; with ``roles=("passive",)``
    the wrenches the leg resists with its active joints locked — the line ʲC along an
    SPS leg (Eq. 27).

    Returns ``{leg name: array (k, 6)}`` (k may be 0).
    """
    d = analysis.derivation
    screws = analysis.screws_at(config, closures=False)
    n = analysis.dimension
    out = {}
    for leg in d.legs:
        rows = [np.asarray(screws[leg.name][leg.names[i]], dtype=float) for i in leg.indices(*roles)]
        rows = [_restricted(r, analysis) for r in rows]
        basis = complement_basis(np.array(rows).reshape(len(rows), n)) if rows else np.eye(n)
        duals = [embed(b, n, analysis.mechanism.subspace) for b in basis]  # duals: zero elsewhere
        out[leg.name] = np.array([np.concatenate([x[3:], x[:3]]) for x in duals]).reshape(len(duals), 6)
    return out


def _restricted(screw: np.ndarray, analysis: Results) -> np.ndarray:
    """A world screw (ω; v_O) in the motion space's coordinates (the spherical centre moved to
    the origin first, as the derivation does)."""
    return restrict_twist(screw, analysis.mechanism.subspace, analysis.derivation.center)[0]


def wrenches_dependent(rows: Sequence[np.ndarray]) -> bool:
    """Whether wrenches are linearly dependent (the legs' constraints coincide, Eq. 22)."""
    rows = [r / np.linalg.norm(r) for r in rows if np.any(r)]
    if len(rows) < 2:
        return False
    return relative_rank_gap(np.array(rows)) <= SINGULAR_TOL


# -- lines -------------------------------------------------------------------------
def force_line(wrench: Any) -> tuple[np.ndarray, np.ndarray, float]:
    """``(point, unit direction, pitch)`` of a wrench ``(f; m_O)``: its axis (a line
    of force when the pitch is zero); ``point`` is the axis point nearest the origin."""
    w = np.asarray(wrench, dtype=float)
    f, m = w[:3], w[3:]
    nf = np.linalg.norm(f)
    if nf <= _NEGLIGIBLE * max(float(np.linalg.norm(m)), TINY):
        raise ValueError("force_line: a pure couple (f = 0) has no line of action")
    return np.cross(f, m) / nf**2, f / nf, float(f @ m / nf**2)


def line_distance(p: Any, u: Any, q: Any, v: Any) -> float:
    """Distance between the lines through ``p`` along ``u`` and through ``q`` along ``v``."""
    p, u, q, v = (np.asarray(x, dtype=float) for x in (p, u, q, v))
    n = np.cross(u, v)
    if np.linalg.norm(n) <= _NEGLIGIBLE * np.linalg.norm(u) * np.linalg.norm(v):
        w = q - p
        return float(np.linalg.norm(w - u * (w @ u) / (u @ u)))
    return float(abs((q - p) @ n) / np.linalg.norm(n))


def closest_point(p: np.ndarray, u: np.ndarray, q: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The point of the line (p, u) closest to the line (q, v) (lines not parallel)."""
    w = p - q
    a, b, c, d, e = u @ u, u @ v, v @ v, u @ w, v @ w
    den = a * c - b * b
    t = (b * e - c * d) / den if abs(den) > 1e-15 else 0.0
    return p + t * u


def clip_line(p: np.ndarray, u: np.ndarray, lo: np.ndarray,
              hi: np.ndarray) -> tuple[np.ndarray, np.ndarray] | None:
    """The segment of the line p + t u inside the box [lo, hi] (None if it misses the box)."""
    t0, t1 = -np.inf, np.inf
    for k in range(3):
        if abs(u[k]) < _NEGLIGIBLE:
            if not lo[k] <= p[k] <= hi[k]:
                return None
            continue
        a, b = sorted(((lo[k] - p[k]) / u[k], (hi[k] - p[k]) / u[k]))
        t0, t1 = max(t0, a), min(t1, b)
    if t0 >= t1:
        return None
    return p + t0 * u, p + t1 * u
