"""Design optimisation over certified objectives, with the sampled condition-number rule as baseline.

:func:`optimise` searches a box of design parameters ``{name: (lo, hi)}`` for the design that
maximises a *certified* objective:

* ``"clearance"`` — ``r_in`` of :func:`~gasing.regions.clearance.clearance` at a home
  configuration ``at`` (a dict, or a partial dict completed on the loop closures by
  :meth:`~gasing.Analysis.assemble`, its first assembly);
* ``"free_fraction"`` — the certified free volume fraction of a workspace ``box``
  (:func:`~gasing.regions.certify.certify` at ``depth``);
* ``"path"`` — the certified minimum clearance along a task path (``waypoints``,
  :func:`~gasing.regions.clearance.path_clearance`).

The search is a coarse grid of ``grid`` values per parameter, then ``refine`` rounds of a
grid of the same size over the cell around the best design so far. Each design is a
numeric analysis of the mechanism with those parameter values (exact rationals), so the
designs run on numpy in this process or, with ``workers=K`` or ``scheduler=`` (the ``scale``
extra), on ``dask.distributed`` — the same function on the same designs, the same results.

The **baseline**, in the same run, is the sampled condition-number rule of design
synthesis tools: a design is called *safe* when the condition number of the numeric
Jacobian stays below ``cond_limit`` (1e5) at ``samples`` configurations drawn in the box of
radius ``radius`` about the home configuration (projected onto the loop closures), and the
rule's pick is the safe design with the best sampled distance (the largest smallest
σ_min/σ_max). :attr:`Optimisation.refuted` lists every design the rule calls safe while its
certificate holds a verified singular configuration within ``radius`` (``r_out <= radius``).
"""

from __future__ import annotations

import itertools
import math
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from fractions import Fraction
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import GasingError
from .intervals import RegionError

if TYPE_CHECKING:
    from ..mechanism.model import Mechanism
    from ..singularity.results import Results

__all__ = ["optimise", "Optimisation", "OBJECTIVES", "COND_LIMIT", "DESIGN_BOXES", "evaluate_design", "sampled_gap", "sampled_gaps"]

OBJECTIVES = ("clearance", "free_fraction", "path")
#: The sampled rule's threshold on cond(J) (SchapplM/robsynth-structdimsynth's 1e5).
COND_LIMIT = 1e5


@dataclass(frozen=True, eq=False)
class Optimisation:
    """The designs tried, the best one with its certificate, and the baseline's verdicts."""

    objective: str
    parameters: tuple[str, ...]
    designs: tuple[dict[str, float], ...]
    values: tuple[float, ...]  # the certified objective of each design (a lower bound)
    best: dict[str, float]
    best_value: float
    certificate: Any  # the best design's Clearance / Certification / PathClearance
    baseline_safe: tuple[bool, ...]
    baseline_distance: tuple[float, ...]  # smallest sampled sigma_min/sigma_max per design
    baseline_pick: dict[str, float] | None
    baseline_pick_value: float | None  # the certified objective of the baseline's pick
    refuted: tuple[dict[str, float], ...]  # safe by the sampled rule, singular within radius by the certificate
    radius: float
    samples: int
    seconds: float
    backend: str
    witnesses: tuple[Any, ...] = field(default=(), repr=False)  # r_out per design (clearance objectives)
    cpu_seconds: float = 0.0  # CPU time of the designs' evaluations, summed over the processes that ran them

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready (the certificate summarised)."""
        return {"objective": self.objective, "parameters": list(self.parameters), "best": self.best,
                "best_value": self.best_value, "baseline_pick": self.baseline_pick,
                "baseline_pick_value": self.baseline_pick_value, "refuted": list(self.refuted),
                "radius": self.radius, "samples": self.samples, "seconds": self.seconds, "backend": self.backend,
                "designs": [{**d, "value": v, "baseline_safe": s, "baseline_distance": b}
                            for d, v, s, b in zip(self.designs, self.values, self.baseline_safe,
                                                  self.baseline_distance)]}

    def to_csv(self) -> str:
        """One row per design: the parameters, the certified objective, the baseline's verdict."""
        head = ",".join([*self.parameters, "value", "baseline_safe", "baseline_distance"])
        rows = [",".join([*(repr(d[p]) for p in self.parameters), repr(v), str(s), repr(b)])
                for d, v, s, b in zip(self.designs, self.values, self.baseline_safe, self.baseline_distance)]
        return "\n".join([head, *rows]) + "\n"

    def __repr__(self) -> str:
        best = ", ".join(f"{k}={v:.4g}" for k, v in self.best.items())
        return (f"<Optimisation of {self.objective} over {len(self.designs)} designs: best {best} "
                f"({self.best_value:.4g}); baseline pick {self.baseline_pick_value}; {len(self.refuted)} refuted>")

    def plot(self, ax: Any = None) -> Any:
        """The certified objective over the first two design parameters, the best design and the baseline's pick."""
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(5.5, 4.5))
        x = [d[self.parameters[0]] for d in self.designs]
        y = [d[self.parameters[-1]] for d in self.designs] if len(self.parameters) > 1 else list(self.values)
        sc = ax.scatter(x, y, c=self.values, cmap="viridis", s=40)
        plt.colorbar(sc, ax=ax, label=f"certified {self.objective}")
        unsafe = [i for i, s in enumerate(self.baseline_safe) if not s]
        ax.scatter([x[i] for i in unsafe], [y[i] for i in unsafe], marker="x", c="k", s=25,
                   label=f"rejected by cond > {COND_LIMIT:g}")
        ax.plot([self.best[self.parameters[0]]], [self.best[self.parameters[-1]]] if len(self.parameters) > 1
                else [self.best_value], "r*", ms=14, label="certified optimum")
        if self.baseline_pick is not None:
            ax.plot([self.baseline_pick[self.parameters[0]]], [self.baseline_pick[self.parameters[-1]]]
                    if len(self.parameters) > 1 else [self.baseline_pick_value], "ws", mec="k", ms=9,
                    label="sampled rule's pick")
        ax.set_xlabel(self.parameters[0])
        ax.set_ylabel(self.parameters[-1] if len(self.parameters) > 1 else self.objective)
        ax.legend(loc="best", fontsize="small")
        return ax


def _rational(v: float) -> Fraction:
    return Fraction(v).limit_denominator(10**6)


def _home(an: Results, at: Mapping[str, float], near: Mapping[str, float] | None = None) -> dict[str, float]:
    """The home configuration: ``at`` itself, or its completion on the loop closures — the
    assembly nearest ``near`` (values of the missing variables), else the first."""
    names = [v.name for v in an.variables]
    if all(n in at for n in names):
        return {n: float(at[n]) for n in names}
    sols = an.assemble(dict(at))
    if not sols:
        raise RegionError(f"optimise: no assembly with {at} for this design")
    if near:
        sols = sorted(sols, key=lambda q: max(abs(float(q[k]) - float(v)) for k, v in near.items()))
    return {n: float(sols[0][n]) for n in names}


#: Default bound on the boxes of one design's clearance search (bounded work per design:
#: an unfinished search still proves its r_in, the status says "undecided").
DESIGN_BOXES = 20_000

#: Per process: the symbolic analysis of each mechanism the designs vary (derived once, every
#: design a substitution of parameter values into its closed forms).
_ANALYSES: dict[str, Results] = {}


def _key(mechanism: Mechanism) -> str:
    import hashlib
    import pickle

    return hashlib.sha256(pickle.dumps(mechanism)).hexdigest()


def _symbolic(mechanism: Mechanism, names: Sequence[str]) -> Results | None:
    """The cached symbolic analysis of the mechanism, when the design's parameters are free in it."""
    from .. import analyze

    key = _key(mechanism)
    if key not in _ANALYSES:
        _ANALYSES[key] = analyze(mechanism)
    an = _ANALYSES[key]
    return an if set(names) <= {p.name for p in an.free_parameters} else None


def _home_on_closures(an: Results, at: Mapping[str, float], near: Mapping[str, float] | None,
                      design: Mapping[str, float]) -> dict[str, float] | None:
    """The home configuration of a design, chosen as :func:`_home` chooses it — the assembly
    nearest ``near`` (the largest difference; within 1e-9 a tie), ties and no ``near`` the first in the order of
    the free variables' values (angles in (-π, π]). One closure: the analysis' exact
    :meth:`~gasing.Analysis.assemble`. Several: vectorised Gauss–Newton on the closures'
    polynomials from ``at`` with ``near`` and from 48 seeded starts (no closure functions
    to generate per design). None when none converges (the caller then asks a numeric
    analysis of the design)."""
    from ..singularity.numeric import wrap_angle
    from .boxes import closure_polynomials, resolve
    from .clearance import gauss_newton

    names = [v.name for v in an.variables]
    if all(n in at for n in names):
        return {n: float(at[n]) for n in names}
    if len(an.closures) <= 1:
        try:
            home = _home(an, {**at, **design}, near)
        except GasingError:
            return None
        return {n: home[n] for n in names}
    near = dict(near or {})
    x0 = np.array([float(at[n]) if n in at else float(near.get(n, 0.0)) for n in names])
    space = resolve(an, {n: (v - 1.0, v + 1.0) for n, v in zip(names, x0)}, parameters=design)
    closures = closure_polynomials(an, space)
    live = np.array([i for i, n in enumerate(names) if n not in at], dtype=int)
    angle = np.array([space.kinds[i] == "angle" for i in range(len(names))])
    rng = np.random.default_rng(1)
    starts = np.repeat(x0[None], 49, 0)
    for i in live:
        starts[1:, i] = rng.uniform(-np.pi, np.pi, 48) if angle[i] else rng.uniform(0.2, 3.0, 48)
    x, res = gauss_newton(list(closures), starts, live)
    x = x[res < 1e-12]
    x[:, angle] = wrap_angle(x[:, angle])
    x = x[np.lexsort(tuple(x[:, i] for i in live[::-1]))] if len(x) else x  # the order assemble returns
    if near and len(x):
        cols = [names.index(k) for k in near if k in names]
        gap = np.max(np.abs(x[:, cols] - np.array([float(near[names[i]]) for i in cols])), 1)
        x = x[np.argsort(np.round(gap, 9), kind="stable")]  # within 1e-9: a tie, not rounding's choice
    for row in x:
        home = {n: float(v) for n, v in zip(names, row)}
        try:
            an.evaluate({**home, **design})  # on the closures by the analysis' own check
        except GasingError:
            continue
        return home
    return None


def sampled_gap(an: Results, config: Mapping[str, float]) -> float:
    """The sampled rule's measure at a configuration: the relative smallest singular value of
    the legs' wrench matrix, ``evaluate(config)["normalized"]`` alone (the rule needs nothing
    else: no closed form, leg or constraint test), on the loop closures (else a
    :class:`~gasing.errors.ConfigurationError`)."""
    from ..singularity.numeric import floating_point, relative_rank_gap
    from ..singularity.twist import wrench_matrix

    d: Any = getattr(an, "diagnosis", None)  # the Analysis façade's numeric side
    if d is None:
        return float(an.evaluate(config)["normalized"])
    _, screws = d.leg_screws(config)
    with floating_point("sampled rule"):
        return relative_rank_gap(wrench_matrix(d.derivation, screws))


def sampled_gaps(an: Results, names: Sequence[str], points: np.ndarray, values: Mapping[str, float]) -> np.ndarray | None:
    """:func:`sampled_gap` at many configurations (rows of ``points`` over ``names``, on the
    loop closures) at once: the legs' screws evaluated on arrays, then one SVD per sample.
    None when the analysis has no numeric side to evaluate on arrays (the caller then takes
    the samples one by one)."""
    from ..singularity.numeric import floating_point, relative_rank_gap
    from ..singularity.twist import wrench_matrix

    d: Any = getattr(an, "diagnosis", None)
    ev = getattr(d, "evaluator", None)
    if ev is None:
        return None
    n = len(points)
    config: dict[str, Any] = {**{k: float(v) for k, v in values.items()}, **{m: points[:, i] for i, m in enumerate(names)}}
    with floating_point("sampled rule"):
        vals = ev.generator_values(config)
        screws = []
        for j, leg in enumerate(d.derivation.legs):
            raw = ev.function(("leg", j), [list(row) for row in leg.screws])(*vals)
            screws.append(np.array([[np.broadcast_to(np.asarray(x, float), (n,)) for x in row] for row in raw]))
        return np.array([relative_rank_gap(wrench_matrix(d.derivation, [s[:, :, k] for s in screws])) for k in range(n)])


def evaluate_design(mechanism: Mechanism, design: Mapping[str, float], objective: str, options: Mapping[str, Any],
                    radius: float, samples: int, cond_limit: float, seed: int) -> dict[str, Any]:
    """One design: its certified objective and certificate, and the sampled rule's verdict
    (module-level, so that dask workers can run it).

    The mechanism is analysed once per process with its parameters symbolic; a design is
    that analysis with the design's values substituted (``parameters=``), exact rationals
    read as floats. The sampled rule stops at the first sample over ``cond_limit``: the
    design is then rejected, and its ``baseline_distance`` is that sample's. ``"cpu"`` is
    the process's CPU time spent on it."""
    cpu0 = time.process_time()
    out = _evaluate_design(mechanism, design, objective, options, radius, samples, cond_limit, seed)
    out["cpu"] = time.process_time() - cpu0
    return out


def _evaluate_design(mechanism: Mechanism, design: Mapping[str, float], objective: str, options: Mapping[str, Any],
                     radius: float, samples: int, cond_limit: float, seed: int) -> dict[str, Any]:
    """:func:`evaluate_design` without the CPU clock."""
    import sympy as sp

    from .. import analyze
    from .boxes import closure_polynomials, resolve
    from .certify import certify
    from .clearance import clearance, default_scale, path_clearance, project_to_closures

    exact = {k: _rational(v) for k, v in design.items()}
    values = {k: float(q) for k, q in exact.items()}
    an = _symbolic(mechanism, list(design))
    opts = dict(options)
    at = opts.pop("at", None)
    near = opts.pop("near", None)
    out: dict[str, Any] = {"design": dict(design)}
    home = None
    if at is not None and an is not None:
        home = _home_on_closures(an, at, near, values)
    if an is None or (at is not None and home is None):  # a numeric analysis of the design, its assembly
        an = analyze(mechanism.with_parameters(**{k: sp.Rational(q.numerator, q.denominator) for k, q in exact.items()}),
                     numeric=True)
        values = {}
        try:
            home = _home(an, at, near) if at is not None else None
        except GasingError as e:  # this design cannot reach the home configuration: the worst design
            return {**out, "value": -math.inf, "r_out": math.inf, "certificate": None, "error": str(e),
                    "baseline_distance": 0.0, "baseline_safe": False}
    params = {"parameters": values} if values else {}
    cert: Any
    try:
        if objective == "clearance":
            if home is None:
                raise RegionError("optimise: objective 'clearance' needs at= (the home configuration)")
            cert = clearance(an, home, **{"max_boxes": DESIGN_BOXES, **params, **opts})
            out.update(value=cert.r_in, r_out=cert.r_out, certificate=cert)
        elif objective == "free_fraction":
            cert = certify(an, opts.pop("box"), parameters=values or None, **opts)
            out.update(value=cert.fractions["free"], r_out=math.inf, certificate=cert)
        else:
            cert = path_clearance(an, opts.pop("waypoints"), **{"max_boxes": DESIGN_BOXES, **params, **opts})
            out.update(value=cert.r_in, r_out=cert.r_out, certificate=cert)
    except GasingError as e:
        out.update(value=-math.inf, r_out=math.inf, certificate=None, error=str(e))
    # the sampled rule about the home configuration (or the box's centre)
    rng = np.random.default_rng(seed)
    if home is None:
        box = options.get("box") or {}
        home = {n: 0.5 * (float(b[0]) + float(b[1])) if not isinstance(b, (int, float)) else float(b)
                for n, b in box.items()} if box else dict(options["waypoints"][0])
    names = [v.name for v in an.variables]
    c = np.array([home[n] for n in names])
    given = dict(options.get("scale") or {})
    scale = np.array([float(given[n]) if n in given else v
                      for n, v in default_scale(an, {**home, **values}, names).items()])
    pts = c + rng.uniform(-1, 1, (samples, len(names))) * radius * scale
    if an.closures:
        space = resolve(an, {n: (float(v) - 1.0, float(v) + 1.0) for n, v in zip(names, c)}, parameters=values or None)
        closures = closure_polynomials(an, space)
        pts = project_to_closures(closures, pts)
        pts = pts[np.abs((pts - c) / scale).max(1) <= radius]  # still in the box of radius ``radius``
    worst = math.inf
    gaps = sampled_gaps(an, names, pts, values) if len(pts) else None
    for k, p in enumerate(pts):
        try:
            g = gaps[k] if gaps is not None else sampled_gap(an, {**dict(zip(names, p)), **values})
        except GasingError:
            continue  # off the closures after projection: not a sample
        worst = min(worst, g)
        if worst <= 1.0 / cond_limit:
            break  # rejected: the rule's verdict is decided
    out["baseline_distance"] = worst
    out["baseline_safe"] = bool(worst > 1.0 / cond_limit)
    return out


def _grid(bounds: Mapping[str, tuple[float, float]], n: int) -> list[dict[str, float]]:
    axes = {k: np.linspace(lo, hi, n) if hi > lo else np.array([lo]) for k, (lo, hi) in bounds.items()}
    return [dict(zip(axes, map(float, v))) for v in itertools.product(*axes.values())]


def optimise(analysis: Results, parameters: Mapping[str, Sequence[float]], objective: str = "clearance",
             grid: int = 5, refine: int = 1, radius: float = 0.2, samples: int = 200, cond_limit: float = COND_LIMIT,
             workers: int | None = None, scheduler: Any = None, seed: int = 0, budget: float | None = None,
             **options: Any) -> Optimisation:
    """Maximise a certified objective over a box of design parameters (see the module docs).

    Parameters
    ----------
    parameters : dict
        ``{name: (lo, hi)}`` of design parameters of ``analysis.mechanism``.
    objective : str
        ``"clearance"`` (with ``at=``, and ``near=`` to choose the assembly that completes a
        partial ``at``), ``"free_fraction"`` (with ``box=``), ``"path"`` (with
        ``waypoints=``); the other options go to the objective's function (``over``,
        ``scale``, ``tol``, ``max_radius``, ``depth`` ...).
    grid, refine : int
        Values per parameter of each grid; rounds of refinement around the best design.
    radius, samples, cond_limit : float, int, float
        The baseline: ``samples`` configurations in the box of radius ``radius`` about home;
        safe when cond(J) <= ``cond_limit`` at all of them.
    workers, scheduler :
        Run the designs on a dask ``LocalCluster`` of ``workers`` processes, or on an existing
        scheduler (address or ``distributed.Client``); default: this process (numpy).
    budget : float
        Seconds: no refinement round starts after this (the coarse grid always runs). The
        work of each design is bounded by ``max_boxes`` (default :data:`DESIGN_BOXES`) of
        its clearance search, whose ``r_in`` stays proved when it stops early.
    """
    t0 = time.perf_counter()
    if objective not in OBJECTIVES:
        raise RegionError(f"optimise: objective must be one of {', '.join(OBJECTIVES)}, got {objective!r}")
    known = {p.name for p in analysis.mechanism.parameters}
    bounds: dict[str, tuple[float, float]] = {}
    for name, value in parameters.items():
        if name not in known:
            raise RegionError(f"optimise: {name!r} is not a design parameter ({', '.join(sorted(known)) or 'none'})")
        try:
            lo, hi = (float(v) for v in value)
        except (TypeError, ValueError):
            raise RegionError(f"optimise: {name}: expected (lo, hi), got {value!r}") from None
        if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
            raise RegionError(f"optimise: {name}: expected finite bounds lo <= hi, got ({lo}, {hi})")
        bounds[name] = (lo, hi)
    if not bounds:
        raise RegionError("optimise: no design parameter given")
    if int(grid) != grid or grid < 2:
        raise RegionError(f"optimise: grid must be an integer of at least 2, got {grid!r}")
    mechanism = analysis.mechanism
    if analysis.free_parameters:  # symbolic: this process's designs substitute into it
        _ANALYSES.setdefault(_key(mechanism), analysis)
    run, backend, close = _runner(workers, scheduler)
    results: list[dict[str, Any]] = []
    try:
        box = dict(bounds)
        for round_ in range(int(refine) + 1):
            if round_ and budget is not None and time.perf_counter() - t0 > budget:
                break
            designs = [d for d in _grid(box, int(grid)) if all(d != r["design"] for r in results)]
            results += run(designs, mechanism, objective, options, radius, samples, cond_limit, seed)
            best = max(results, key=lambda r: r["value"])
            box = {k: (max(bounds[k][0], best["design"][k] - (hi - lo) / (grid - 1)),
                       min(bounds[k][1], best["design"][k] + (hi - lo) / (grid - 1))) for k, (lo, hi) in box.items()}
    finally:
        close()
    best = max(results, key=lambda r: r["value"])
    safe = [r for r in results if r["baseline_safe"]]
    pick = max(safe, key=lambda r: r["baseline_distance"]) if safe else None
    refuted = tuple(r["design"] for r in results if r["baseline_safe"] and r["r_out"] <= radius)
    return Optimisation(
        objective=objective, parameters=tuple(bounds), designs=tuple(r["design"] for r in results),
        values=tuple(float(r["value"]) for r in results), best=best["design"], best_value=float(best["value"]),
        certificate=best["certificate"], baseline_safe=tuple(r["baseline_safe"] for r in results),
        baseline_distance=tuple(float(r["baseline_distance"]) for r in results),
        baseline_pick=None if pick is None else pick["design"],
        baseline_pick_value=None if pick is None else float(pick["value"]), refuted=refuted, radius=float(radius),
        samples=int(samples), seconds=time.perf_counter() - t0, backend=backend,
        witnesses=tuple(r["r_out"] for r in results), cpu_seconds=float(sum(r.get("cpu", 0.0) for r in results)))


def _runner(workers: int | None, scheduler: Any) -> tuple[Any, str, Any]:
    """How the designs run: here (numpy), or mapped over a dask.distributed client."""
    if workers is None and scheduler is None:
        def here(designs: list[dict[str, float]], *args: Any) -> list[dict[str, Any]]:
            return [evaluate_design(args[0], d, *args[1:]) for d in designs]
        return here, "numpy", lambda: None
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise GasingError("optimise: workers= and scheduler= need dask.distributed (pip install 'gasing[scale]')") from None
    cluster = None
    if isinstance(scheduler, Client):
        client, own = scheduler, False
    elif scheduler is not None:
        client, own = Client(scheduler), True
    else:
        import logging

        cluster = LocalCluster(n_workers=int(workers or 1), threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=logging.ERROR)
        client, own = Client(cluster), True

    def mapped(designs: list[dict[str, float]], *args: Any) -> list[dict[str, Any]]:
        futures = client.map(evaluate_design, [args[0]] * len(designs), designs, *([a] * len(designs) for a in args[1:]),
                             pure=False)
        return list(client.gather(futures))

    def close() -> None:
        if own:
            client.close()
        if cluster is not None:
            cluster.close()

    return mapped, f"dask ({len(client.scheduler_info().get('workers', {}))} workers)", close
