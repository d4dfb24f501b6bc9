"""Pictures of a mechanism at a configuration and of its singular set (Figs. 1, 2, 4).

Everything drawn is derived from gasing: joint points are the mechanism's joint points
moved by the pose chain (the platform motion of the derivation), joint axes from the
numeric joint screws, the wrenches along the legs are the polars of the paper's duals
(:meth:`~gasing.Analysis.duals`, Eq. 14), the uncontrollable twist
from :meth:`~gasing.Analysis.uncontrollable_twist`, the curves from
:meth:`~gasing.Analysis.lambdify`. Nothing here knows the four-bar or the 5-dof
manipulator except the letters the paper uses for their points (:data:`PAPER_LABELS`).

matplotlib is an optional extra (``pip install 'gasing[plot]'``); it is imported only
when something is drawn. Every artist gasing draws carries a ``gid`` naming what it
is (``"link AB"``, ``"force 1"``, ``"twist axis"``, ``"singular set"`` ...), so a
test or a caller can find the data behind a picture.

>>> import gasing
>>> from gasing.export import plot
>>> an = gasing.analyze(gasing.models.four_bar())
>>> p = plot.paper_points(an, {"theta1": 0.0, "theta2": 0.0})
>>> [float(x) for x in p["B"]]
[2.0, 0.0, 0.0]
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from ..errors import ConfigurationError
from ..mechanism.model import Revolute
from ..singularity.numeric import complement_basis, relative_rank_gap
from ..singularity.twist import SINGULAR_TOL, embed

__all__ = [
    "PAPER_LABELS",
    "joint_points",
    "paper_points",
    "joint_axes",
    "polar_wrenches",
    "leg_wrenches",
    "force_line",
    "line_distance",
    "closure_configurations",
    "draw_planar",
    "draw_spatial",
    "plot_singular_set",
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

_MISSING = "gasing.export.plot needs matplotlib; install it with: pip install 'gasing[plot]'"


def _pyplot():
    try:
        import matplotlib.pyplot as plt
    except ImportError:
        raise ImportError(_MISSING) from None
    return plt


# -- configurations ----------------------------------------------------------------
def _values(analysis, config):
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


def _evaluate(analysis, rows, config):
    """Float values, an array (k, m), of rows of ring elements or sympy expressions in the
    configuration variables and free parameters, at a configuration."""
    ring = analysis.derivation.ring
    variables, params = _values(analysis, config)
    args = list(analysis.variables) + list(analysis.free_parameters)
    exprs = [[ring.to_expr(c) if hasattr(c, "as_expr") else sp.sympify(c) for c in row] for row in rows]
    if not exprs:
        return np.zeros((0, 0))
    fn = sp.lambdify(args, exprs, "numpy")
    values = fn(*[variables[a] if a in variables else params[a] for a in args])
    return np.array(values, dtype=float).reshape(len(exprs), len(exprs[0]))


def joint_points(analysis, config):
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
    prefixes, platform = kin.chain_motions()
    names, elements = [], []
    for i, el in enumerate(mech.chain):
        if isinstance(el, Revolute):
            names.append(el.name or el.variable.name)
            elements.append(prefixes[i].point(kin.vector(el.point, f"chain[{i}].point")))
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


def paper_points(analysis, config):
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


def joint_axes(analysis, config):
    """``{joint name: (point, unit direction)}`` of every real joint of the pose chain.

    The direction is the screw's ω for a revolute and its v for a prismatic joint
    (from :meth:`~gasing.Analysis.screws_at`); the point is the joint's point, or for a
    prismatic joint the origin of the frame it slides in.
    """
    d = analysis.derivation
    kin = d.kinematics
    mech = analysis.mechanism
    prefixes, _ = kin.chain_motions()
    names, elements = [], []
    for i, el in enumerate(mech.chain):
        if hasattr(el, "variable"):
            names.append(el.name or el.variable.name)
            p = el.point if isinstance(el, Revolute) else (0, 0, 0)
            elements.append(prefixes[i].point(kin.vector(p, f"chain[{i}]")))
    points = _evaluate(analysis, elements, config)
    screws = analysis.screws_at(config)[mech.chain_leg]
    out = {}
    for n, p in zip(names, points):
        s = np.asarray(screws[n], dtype=float)
        u = s[:3] if np.linalg.norm(s[:3]) > 1e-12 else s[3:]
        out[n] = (np.asarray(p, dtype=float), u / np.linalg.norm(u))
    return out


# -- wrenches ----------------------------------------------------------------------
def polar_wrenches(analysis, config, roles=("dummy",)):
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


def leg_wrenches(analysis, config, roles=("active", "passive")):
    """Wrenches each leg transmits, computed numerically (SVD) from the joint screws.

    An independent check of :func:`polar_wrenches`. For every leg, an orthonormal basis of the wrenches ``(f; m_O)`` reciprocal to the
    screws of the joints with the given roles, within the mechanism's twist space
    (Eq. 14: a dual's polar is a reciprocal wrench). With the default roles these are
    the leg's wrenches of constraint — ¹Cd and ²Cd of the four-bar (Eqs. 16-17), forces
    along the legs; with ``roles=("passive",)`` the wrenches the leg resists with its
    active joints locked — the line ʲC along an SPS leg (Eq. 27).

    Returns ``{leg name: array (k, 6)}`` (k may be 0).
    """
    d = analysis.derivation
    screws = analysis.screws_at(config)
    n = analysis.dimension
    out = {}
    for leg in d.legs:
        rows = [np.asarray(screws[leg.name][leg.names[i]], dtype=float) for i in leg.indices(*roles)]
        rows = [r[[2, 3, 4]] if n == 3 else r for r in rows]
        basis = complement_basis(np.array(rows).reshape(len(rows), n)) if rows else np.eye(n)
        duals = [embed(b, n) for b in basis]
        out[leg.name] = np.array([np.concatenate([x[3:], x[:3]]) for x in duals]).reshape(len(duals), 6)
    return out


def force_line(wrench):
    """``(point, unit direction, pitch)`` of a wrench ``(f; m_O)``: its axis (a line
    of force when the pitch is zero); ``point`` is the axis point nearest the origin."""
    w = np.asarray(wrench, dtype=float)
    f, m = w[:3], w[3:]
    nf = np.linalg.norm(f)
    if nf <= 1e-12 * max(np.linalg.norm(m), 1e-300):
        raise ValueError("force_line: a pure couple (f = 0) has no line of action")
    return np.cross(f, m) / nf**2, f / nf, float(f @ m / nf**2)


def line_distance(p, u, q, v):
    """Distance between the lines through ``p`` along ``u`` and through ``q`` along ``v``."""
    p, u, q, v = (np.asarray(x, dtype=float) for x in (p, u, q, v))
    n = np.cross(u, v)
    if np.linalg.norm(n) <= 1e-12 * np.linalg.norm(u) * np.linalg.norm(v):
        w = q - p
        return float(np.linalg.norm(w - u * (w @ u) / (u @ u)))
    return float(abs((q - p) @ n) / np.linalg.norm(n))


def _closest_point(p, u, q, v):
    """The point of the line (p, u) closest to the line (q, v) (lines not parallel)."""
    w = p - q
    a, b, c, d, e = u @ u, u @ v, v @ v, u @ w, v @ w
    den = a * c - b * b
    t = (b * e - c * d) / den if abs(den) > 1e-15 else 0.0
    return p + t * u


def closure_configurations(analysis, free, fixed, n=1441):
    """Configurations on the loop closure with every variable but ``free`` fixed.

    The closure (``lambdify("closure")``, one equation) is sampled along ``free`` —
    over (-π, π] for an angle, ``(0, 10)`` for a length — and each sign change refined by
    bisection; tangential (double) roots are not found. Returns a list of full
    configurations ``{name: float}`` sorted by ``free`` (the assembly modes), e.g. the
    two ways the four-bar closes for a given crank angle.
    """
    if len(analysis.closures) != 1:
        raise ConfigurationError(
            f"closure_configurations: needs exactly one loop closure, {analysis.name!r} has {len(analysis.closures)}"
        )
    names = [v.name for v in analysis.variables]
    if free not in names:
        raise ConfigurationError(f"closure_configurations: {free!r} is not a configuration variable")
    fixed = dict(fixed)
    kind = {v.name: v.kind for v in analysis.mechanism.variables}[free]
    lo, hi = (-np.pi, np.pi) if kind == "angle" else (0.0, 10.0)
    f = analysis.lambdify("closure")
    params = {k: float(v) for k, v in fixed.items() if k in {p.name for p in analysis.free_parameters}}
    rest = {k: float(v) for k, v in fixed.items() if k not in params}
    missing = [m for m in names if m != free and m not in rest]
    if missing:
        raise ConfigurationError(f"closure_configurations: fix {', '.join(missing)}")

    def g(t):
        t = np.asarray(t, dtype=float)
        return f(*[t if m == free else np.full_like(t, rest[m]) for m in names], **params)[0]

    ts = np.linspace(lo, hi, n)
    vals = g(ts)
    out = []
    for i in np.nonzero(np.sign(vals[:-1]) * np.sign(vals[1:]) <= 0)[0]:
        a, b = ts[i], ts[i + 1]
        fa = vals[i]
        if fa == 0:
            b = a
        for _ in range(200):
            if b - a <= 4e-16 * max(1.0, abs(a)):
                break
            m = 0.5 * (a + b)
            fm = float(g(np.array([m]))[0])
            if np.sign(fm) == np.sign(fa) and fm != 0:
                a, fa = m, fm
            else:
                b = m
        root = 0.5 * (a + b)
        if not any(abs(root - c[free]) < 1e-9 for c in out):
            out.append({**rest, **params, free: float(root)})
    return sorted(out, key=lambda c: c[free])


def _dependent(rows):
    """Whether wrenches are linearly dependent (the legs' constraints coincide, Eq. 22)."""
    rows = [r / np.linalg.norm(r) for r in rows if np.any(r)]
    if len(rows) < 2:
        return False
    return relative_rank_gap(np.array(rows)) <= SINGULAR_TOL


# -- drawing helpers ---------------------------------------------------------------
def _axes(ax, projection=None):
    plt = _pyplot()
    if ax is None:
        fig = plt.figure(figsize=(6.4, 5.2) if projection else (6.0, 4.8))
        ax = fig.add_subplot(projection=projection)
    return ax


def _segment(ax, p, q, gid, planar=True, **style):
    if planar:
        (line,) = ax.plot([p[0], q[0]], [p[1], q[1]], **style)
    else:
        (line,) = ax.plot([p[0], q[0]], [p[1], q[1]], [p[2], q[2]], **style)
    line.set_gid(gid)
    return line


def _clip(p, u, lo, hi):
    """The segment of the line p + t u inside the box [lo, hi] (None if it misses the box)."""
    t0, t1 = -np.inf, np.inf
    for k in range(3):
        if abs(u[k]) < 1e-12:
            if not lo[k] <= p[k] <= hi[k]:
                return None
            continue
        a, b = sorted(((lo[k] - p[k]) / u[k], (hi[k] - p[k]) / u[k]))
        t0, t1 = max(t0, a), min(t1, b)
    if t0 >= t1:
        return None
    return p + t0 * u, p + t1 * u


def _twist_text(tw):
    if tw.kind == "rotation":
        return "pure rotation (pitch h = 0)"
    if tw.kind == "translation":
        return "pure translation (pitch h = ∞)"
    return f"general screw, pitch h = {tw.pitch:.4g}"


# -- planar mechanisms (Figs. 1-2) -------------------------------------------------
def _driven_joints(analysis):
    return {n for leg in analysis.derivation.legs for i, n in enumerate(leg.names) if leg.roles[i] == "active"}


def _leg_chains(analysis, points):
    """Joint-point polylines of each leg, base to platform: {leg: [joint names]}."""
    mech = analysis.mechanism
    chain = [el.name or el.variable.name for el in mech.chain if isinstance(el, Revolute)]
    out = {mech.chain_leg: [n for n in chain if n in points]}
    for leg in mech.legs:
        out[leg.name] = [j.name for j in leg.joints if j.name in points]
    return out


def draw_planar(analysis, config, ax=None, forces=True, twist="auto", title=None, labels=True):
    """Draw a planar mechanism (the four-bar of Figs. 1-2) at a configuration.

    Legs are drawn from their base pivot to their platform pivot, the platform (the
    coupler) between the legs' platform pivots, the ground between the base pivots.
    ``forces`` draws each leg's wrench of constraint (:func:`polar_wrenches`: ¹Cd, ²Cd)
    as its line of action with an arrow on the leg; ``twist`` (``"auto"``: when
    singular) marks the instantaneous centre of the uncontrollable twist. The default
    title says whether the configuration is regular, singular or constraint-singular.

    Raises :class:`~gasing.errors.ConfigurationError` off the loop closure.

    Gids: ``"pivot <label>"``, ``"link <XY>"`` (a leg), ``"platform"``, ``"ground"``,
    ``"force <leg>"`` (the line; its arrow is ``"force arrow <leg>"``), ``"centre"``.
    """
    if analysis.dimension != 3:
        raise ValueError(f"draw_planar: {analysis.name!r} is not planar; use draw_spatial")
    ev = analysis.evaluate(config)
    ax = _axes(ax)
    pts = joint_points(analysis, config)
    names = {v: k for k, v in PAPER_LABELS.get(analysis.name, {}).items()}
    label = lambda n: names.get(n, n)  # noqa: E731
    chains = _leg_chains(analysis, pts)
    bases = [c[0] for c in chains.values() if c]
    tops = [c[-1] for c in chains.values() if c]
    scene = np.array([pts[n][:2] for c in chains.values() for n in c])
    size = float(np.ptp(scene, axis=0).max()) or 1.0
    ground = [pts[n] for n in bases]
    if len(ground) >= 2:
        _segment(ax, ground[0], ground[-1], "ground", color="0.55", lw=1.5, ls="--", zorder=1)
    colours = ["tab:blue", "tab:green", "tab:purple", "tab:brown"]
    for k, (leg, chain) in enumerate(chains.items()):
        for p, q in zip(chain, chain[1:]):
            _segment(ax, pts[p], pts[q], f"link {label(p)}{label(q)}", color=colours[k % 4], lw=4, zorder=3,
                     solid_capstyle="round")
    for p, q in zip(tops, tops[1:]):
        _segment(ax, pts[p], pts[q], "platform", color="tab:orange", lw=6, zorder=2, solid_capstyle="round")
    driven = _driven_joints(analysis)
    for n in sorted({n for c in chains.values() for n in c}):
        ground_pivot = n in bases
        (m,) = ax.plot(*pts[n][:2], marker="^" if ground_pivot else "o", ms=11 if ground_pivot else 9,
                       color="k" if ground_pivot else "white", mec="k", mew=1.5, zorder=5, ls="none")
        m.set_gid(f"pivot {label(n)}")
        if n in driven:
            (r,) = ax.plot(*pts[n][:2], marker="o", ms=22, mfc="none", mec="tab:red", mew=2, zorder=4, ls="none",
                           label="driven joint")
            r.set_gid(f"driven {label(n)}")
        if labels:
            ax.annotate(label(n), pts[n][:2], xytext=(7, 7), textcoords="offset points", fontsize=12, zorder=6)
    wrenches = polar_wrenches(analysis, config)
    constraint_singular = _dependent([w for ws in wrenches.values() for w in ws.values()])
    for k, (leg, ws) in enumerate(wrenches.items() if forces else ()):
        for i, w in enumerate(ws.values()):
            if not np.any(w):
                continue
            p, u, _ = force_line(w)
            chain = chains.get(leg, [])
            mid = np.mean([pts[n] for n in chain], axis=0) if chain else p
            foot = p + u * ((mid - p) @ u)
            gid = f"force {leg}" if len(ws) == 1 else f"force {leg}.{i + 1}"
            ends = foot - 1.5 * size * u, foot + 1.5 * size * u
            _segment(ax, ends[0], ends[1], gid, color="tab:red", lw=1.2, ls=(0, (6, 3)) if k else "-",
                     alpha=0.8, zorder=2, label=f"wrench of constraint {leg}Cd")
            arrow = ax.annotate("", xy=tuple(foot[:2] + 0.22 * size * u[:2]), xytext=tuple(foot[:2] - 0.22 * size * u[:2]),
                                arrowprops=dict(arrowstyle="-|>", color="tab:red", lw=2.2, mutation_scale=18), zorder=4)
            arrow.set_gid(f"force arrow {leg}")
            if labels:
                normal = np.array([u[1], -u[0]])
                if normal @ (foot[:2] - scene.mean(axis=0)) < 0:  # label on the outer side of the leg
                    normal = -normal
                ax.annotate(f"$^{{{leg}}}C_d$", foot[:2], xytext=tuple(18 * normal - (6, 6)), textcoords="offset points",
                            color="tab:red", fontsize=12)
    singular = ev["singular"]
    if twist == "auto":
        twist = singular
    if twist:
        tw = analysis.uncontrollable_twist(config)
        if tw.point is not None:
            (c,) = ax.plot(tw.point[0], tw.point[1], marker="*", ms=16, color="gold", mec="k", zorder=7, ls="none",
                           label="centre of the uncontrollable twist")
            c.set_gid("centre")
    if title is None:
        state = "constraint singular" if constraint_singular else ("singular" if singular else "regular")
        title = f"{analysis.name}: {state} ({_config_text(analysis, config)})"
    ax.set_title(title, fontsize=10)
    ax.set_aspect("equal")
    mid = 0.5 * (scene.min(axis=0) + scene.max(axis=0))
    half = np.maximum(0.5 * np.ptp(scene, axis=0) + 0.35 * size, [0.0, 0.4 * size])
    ax.set_xlim(mid[0] - half[0], mid[0] + half[0])
    ax.set_ylim(mid[1] - half[1], mid[1] + half[1])
    ax.grid(True, alpha=0.3)
    return ax


def _config_text(analysis, config):
    v, _ = _values(analysis, config)
    parts = []
    for w in analysis.mechanism.variables:
        s, x, kind = w.symbol, v[w.symbol], w.kind
        parts.append(f"{_pretty(s.name)} = {np.degrees(x):.1f}°" if kind == "angle" else f"{_pretty(s.name)} = {x:.3g}")
    return ", ".join(parts)


def _pretty(name):
    greek = {"theta": "θ", "phi": "φ", "psi": "ψ", "alpha": "α"}
    for k, g in greek.items():
        if name.startswith(k):
            return g + name[len(k):]
    return name


# -- spatial mechanisms (Fig. 4) ---------------------------------------------------
def draw_spatial(analysis, config, ax=None, twist="auto", axes=True, extend_legs=False, title=None, labels=True):
    """Draw a spatial mechanism (the 5-dof manipulator of Figs. 3-4) at a configuration.

    Base polygon through the legs' base points, platform polygon through their platform
    points, each anchored leg base to platform, the generating leg through its chain's
    joint points to the platform origin. ``axes`` draws the chain's revolute axes
    (labelled J1, J2, ... in chain order, the prismatic one on the leg);
    ``extend_legs`` draws, across the scene, the line of the wrench along each anchored
    leg (ʲC of Eq. 27, :func:`leg_wrenches` with ``roles=("passive",)``) and the line of
    the generating leg's prismatic joint; ``twist`` (``"auto"``: when singular) draws
    the axis of the uncontrollable twist and states its kind and pitch in the title.

    Gids: ``"base"``, ``"platform"``, ``"leg <name>"``, ``"axis <joint>"``,
    ``"wrench line <leg>"``, ``"leg line <leg>"``, ``"twist axis"``, ``"twist meets legs"``
    (where the twist axis crosses the lines of the legs), ``"point <label>"``.
    """
    ev = analysis.evaluate(config)
    ax = _axes(ax, projection="3d")
    pts = joint_points(analysis, config)
    names = {v: k for k, v in PAPER_LABELS.get(analysis.name, {}).items()}
    label = lambda n: names.get(n, n)  # noqa: E731
    mech = analysis.mechanism
    base = [leg.joints[0].name for leg in mech.legs if leg.joints[0].name in pts]
    top = [leg.joints[-1].name for leg in mech.legs if leg.joints[-1].name in pts]
    singular = ev["singular"]
    tw = analysis.uncontrollable_twist(config) if (singular if twist == "auto" else twist) else None
    scene = np.array(list(pts.values()))
    centre = scene.mean(axis=0)
    if tw is not None and tw.point is not None:
        p, u = np.asarray(tw.point), np.asarray(tw.direction)
        scene = np.vstack([scene, p + u * ((centre - p) @ u)])
    lo, hi = scene.min(axis=0), scene.max(axis=0)
    centre = 0.5 * (lo + hi)
    size = float((hi - lo).max()) or 1.0
    box = centre - 0.55 * size, centre + 0.55 * size
    for gid, loop_names, colour in (("base", base, "0.35"), ("platform", top, "tab:orange")):
        if len(loop_names) >= 2:
            loop = [pts[n] for n in loop_names] + [pts[loop_names[0]]]
            (line,) = ax.plot(*np.array(loop).T, color=colour, lw=2.5)
            line.set_gid(gid)
            if len(loop_names) >= 3:
                from mpl_toolkits.mplot3d.art3d import Poly3DCollection

                poly = Poly3DCollection([np.array(loop[:-1])], alpha=0.18, facecolor=colour)
                poly.set_gid(gid + " face")
                ax.add_collection3d(poly)
    for leg in mech.legs:
        ends = [j.name for j in leg.joints if j.name in pts]
        if len(ends) >= 2:
            _segment(ax, pts[ends[0]], pts[ends[-1]], f"leg {leg.name}", planar=False, color="tab:blue", lw=3)
    chain = [el.name or el.variable.name for el in mech.chain if isinstance(el, Revolute)]
    path = np.array([pts[n] for n in chain] + [pts["platform"]])
    (line,) = ax.plot(*path.T, color="tab:green", lw=4)
    line.set_gid(f"leg {mech.chain_leg}")
    chain_axes = joint_axes(analysis, config)
    if axes:
        half = 0.22 * size
        for k, (n, (p, u)) in enumerate(chain_axes.items()):
            if n not in pts:  # prismatic: its axis is the leg itself
                tip = 0.5 * (path[0] + path[-1])
            else:
                _segment(ax, p - half * u, p + half * u, f"axis {n}", planar=False, color="darkgreen", lw=1.3, ls="-.")
                tip = max((p - half * u, p + half * u), key=lambda q: np.linalg.norm(q - centre))
            if labels:
                ax.text(*tip, f" J{k + 1}", color="darkgreen", fontsize=8)
    lines = {}  # the lines of the legs: wrenches along the anchored legs, the P axis of the chain
    for leg, ws in polar_wrenches(analysis, config, roles=("active", "dummy")).items():
        if leg != mech.chain_leg and len(ws) == 1 and np.any(next(iter(ws.values()))):
            p, u, _ = force_line(next(iter(ws.values())))
            lines[f"wrench line {leg}"] = (p, u)
    for n, (p, u) in chain_axes.items():
        if n not in pts:
            lines[f"leg line {mech.chain_leg}"] = (p, u)
    if extend_legs:
        for gid, (p, u) in lines.items():
            seg = _clip(p, u, *box)
            if seg is not None:
                colour = "tab:green" if gid.startswith("leg line") else "tab:blue"
                _segment(ax, seg[0], seg[1], gid, planar=False, color=colour, lw=0.8, ls=":")
    text = ""
    if tw is not None:
        text = "uncontrollable twist: " + _twist_text(tw)
        if tw.point is not None:
            p, u = np.asarray(tw.point), np.asarray(tw.direction)
            seg = _clip(p, u, *box)
            if seg is not None:
                _segment(ax, seg[0], seg[1], "twist axis", planar=False, color="tab:red", lw=2.5)
            meets = []
            for gid, (q, v) in lines.items():
                if line_distance(p, u, q, v) <= 1e-9 * size:
                    meets.append(_closest_point(p, u, q, v))
            if meets:
                xs, ys, zs = np.array(meets).T
                (m,) = ax.plot(xs, ys, zs, ls="none", marker="o", ms=7, mfc="none", mec="tab:red", mew=2)
                m.set_gid("twist meets legs")
    for n, p in pts.items():
        (m,) = ax.plot([p[0]], [p[1]], [p[2]], marker="o", color="k", ms=3, ls="none")
        m.set_gid(f"point {label(n)}")
        if labels and n in names:
            ax.text(*p, " " + names[n], fontsize=9)
    if title is None:
        state = "singular" if singular else "regular"
        title = f"{analysis.name}: {state}\n{_config_text(analysis, config)}" + (f"\n{text}" if text else "")
    ax.set_title(title, fontsize=9)
    ax.set_xlim(centre[0] - 0.55 * size, centre[0] + 0.55 * size)
    ax.set_ylim(centre[1] - 0.55 * size, centre[1] + 0.55 * size)
    ax.set_zlim(centre[2] - 0.55 * size, centre[2] + 0.55 * size)
    ax.set_box_aspect((1, 1, 1))
    ax.set_xlabel("x")
    ax.set_ylabel("y")
    ax.set_zlabel("z")
    return ax


# -- singular sets in a plane of two variables -------------------------------------
def _grid_values(analysis, x, y, fixed, xlim, ylim, n):
    names = [v.name for v in analysis.variables]
    fixed = dict(fixed or {})
    free = {p.name for p in analysis.free_parameters}
    params = {k: float(v) for k, v in fixed.items() if k in free}
    rest = {k: float(v) for k, v in fixed.items() if k not in free}
    others = [m for m in names if m not in (x, y)]
    missing = [m for m in others if m not in rest]
    unknown = set(rest) - set(others)
    if unknown:
        raise ConfigurationError(f"plot_singular_set: unknown or plotted name(s) in fixed: {', '.join(sorted(unknown))}")
    if missing:
        raise ConfigurationError(f"plot_singular_set: fix {', '.join(missing)}")
    xs = np.linspace(*xlim, n)
    ys = np.linspace(*ylim, n)
    X, Y = np.meshgrid(xs, ys)
    args = [X if m == x else Y if m == y else np.full_like(X, rest[m]) for m in names]
    return X, Y, args, params


def _default_range(analysis, name):
    kind = {v.name: v.kind for v in analysis.mechanism.variables}[name]
    return (-np.pi, np.pi) if kind == "angle" else (0.05, 3.0)


def _common_zeros(f, X, Y, args_of, tol=1e-9):
    """Points where every component of ``f`` vanishes (isolated zeros, refined by Gauss-Newton)."""
    Z = f(*args_of(X, Y))
    if Z.ndim == 2:
        Z = Z[None]
    scale = np.maximum(np.abs(Z).reshape(len(Z), -1).max(axis=1), 1e-300)[:, None, None]
    G = np.sum((Z / scale) ** 2, axis=0)
    found = []
    cand = np.argwhere(G <= min(1e-3, np.quantile(G, 0.001) * 10 + 1e-14))
    h = 1e-7 * max(float(np.ptp(X)), float(np.ptp(Y)), 1.0)

    def vec(p):
        v = f(*args_of(np.array([p[0]]), np.array([p[1]])))
        return np.asarray(v, dtype=float).reshape(-1) / scale.reshape(-1)

    for i, j in cand[:200]:
        p = np.array([X[i, j], Y[i, j]], dtype=float)
        for _ in range(30):
            r = vec(p)
            if np.max(np.abs(r)) < tol:
                break
            J = np.stack([(vec(p + h * e) - r) / h for e in np.eye(2)], axis=1)
            step, *_ = np.linalg.lstsq(J, -r, rcond=None)
            p = p + step
            if np.linalg.norm(step) < 1e-14:
                break
        if np.max(np.abs(vec(p))) < tol and X.min() - 1e-9 <= p[0] <= X.max() + 1e-9 and Y.min() - 1e-9 <= p[1] <= Y.max() + 1e-9:
            if not any(np.linalg.norm(p - q) < 1e-6 for q in found):
                found.append(p)
    return np.array(found).reshape(-1, 2)


def plot_singular_set(analysis, x=None, y=None, fixed=None, ax=None, xlim=None, ylim=None, n=361,
                      constraint=True, closure=True, points=(), legend=True):
    """The singular set in the plane of two configuration variables, the others fixed.

    Draws the zero set of the essential condition (``lambdify("condition")``), of the
    loop closures (``lambdify("closure")``, when the mechanism has any), and the
    constraint-singular set — the points where all of ``lambdify("constraint")`` vanish
    together (Eq. 22), refined numerically and marked. ``points`` are configurations to
    mark (e.g. ``analysis.solve(...)``: the singular configurations on the closure).
    ``fixed`` holds values of the other variables and, for a symbolic analysis, of
    parameters. Angles are in radians (the axes are labelled in radians).

    Gids: ``"singular set"``, ``"closure"``, ``"constraint singular"``, ``"points"``.
    """
    names = [v.name for v in analysis.variables]
    x = x or names[0]
    y = y or names[1]
    for v in (x, y):
        if v not in names:
            raise ConfigurationError(f"plot_singular_set: {v!r} is not a configuration variable ({', '.join(names)})")
    xlim = xlim or _default_range(analysis, x)
    ylim = ylim or _default_range(analysis, y)
    X, Y, args, params = _grid_values(analysis, x, y, fixed, xlim, ylim, n)
    ax = _axes(ax)
    handles = []

    def args_of(Xg, Yg):
        return [Xg if m == x else Yg if m == y else np.full_like(Xg, float(a.flat[0]), dtype=float)
                for m, a in zip(names, args)]

    cond = np.broadcast_to(analysis.lambdify("condition")(*args, **params), X.shape)
    from matplotlib.lines import Line2D

    cs = ax.contour(X, Y, cond, levels=[0.0], colors="tab:red", linewidths=2.0)
    cs.set_gid("singular set")
    handles.append(Line2D([], [], color="tab:red", lw=2, label="singular set (condition = 0)"))
    if closure and analysis.closures:
        vals = analysis.lambdify("closure")(*args, **params)
        for k, c in enumerate(vals):
            cc = ax.contour(X, Y, np.broadcast_to(c, X.shape), levels=[0.0], colors="tab:blue", linewidths=1.5)
            cc.set_gid("closure" if k == 0 else f"closure {k + 1}")
        handles.append(Line2D([], [], color="tab:blue", lw=1.5, label="loop closure"))
    if constraint and analysis.constraint:
        f = analysis.lambdify("constraint")

        def fc(*a):
            return f(*a, **params)

        rest = _fixed_vars(args, names, x, y)
        zeros = [z for z in _common_zeros(fc, X, Y, args_of)
                 if not _leg_degenerate(analysis, {**rest, x: z[0], y: z[1], **params})]
        zeros = np.array(zeros).reshape(-1, 2)
        style = dict(ls="none", marker="s", ms=9, mfc="none", mec="tab:purple", mew=2)
        (m,) = ax.plot(zeros[:, 0], zeros[:, 1], **style)
        m.set_gid("constraint singular")
        if len(zeros):
            handles.append(Line2D([], [], label="constraint singular (Eq. 22)", **style))
    if points:
        xy = np.array([[float(p[x]), float(p[y])] for p in points]).reshape(-1, 2)
        (m,) = ax.plot(xy[:, 0], xy[:, 1], ls="none", marker="o", ms=8, color="k")
        m.set_gid("points")
        handles.append(Line2D([], [], ls="none", marker="o", ms=8, color="k", label="singular configurations"))
    ax.set_xlabel(_axis_label(analysis, x))
    ax.set_ylabel(_axis_label(analysis, y))
    ax.set_xlim(*xlim)
    ax.set_ylim(*ylim)
    ax.grid(True, alpha=0.3)
    if fixed:
        kinds = {v.name: v.kind for v in analysis.mechanism.variables}
        ax.set_title(", ".join(f"{_pretty(k)} = {v:.3g}" + (" rad" if kinds.get(k) == "angle" else "")
                               for k, v in fixed.items()), fontsize=10)
    if legend:
        ax.legend(handles=handles, fontsize=8, loc="upper right", framealpha=0.9)
    return ax


def _fixed_vars(args, names, x, y):
    return {m: float(a.flat[0]) for m, a in zip(names, args) if m not in (x, y)}


def _leg_degenerate(analysis, config):
    """Whether some leg's own (non-dummy) joint screws are dependent: a leg singularity."""
    screws = analysis.screws_at(config)
    for leg in analysis.derivation.legs:
        rows = np.array([screws[leg.name][leg.names[i]] for i in leg.indices("active", "passive")])
        rows = rows[:, [2, 3, 4]] if analysis.dimension == 3 else rows
        if rows.shape[0] and rows.shape[0] <= rows.shape[1] and relative_rank_gap(rows) <= SINGULAR_TOL:
            return True
    return False


def _axis_label(analysis, name):
    kind = {v.name: v.kind for v in analysis.mechanism.variables}[name]
    return f"{_pretty(name)} (rad)" if kind == "angle" else _pretty(name)
