"""Design scans: how close does each design come to a singularity over a box? numpy or dask.

For every design on a grid of parameter values, ``samples`` configurations are drawn
uniformly in the box (the same ones for every design: seeded per chunk, so that designs are
compared on common samples and every backend draws identical ones) and the closed form is
evaluated there. The distance to singularity reported is the **relative condition**

    ρ(q) = |F(q)| / Σ_t |c_t m_t(q)|        (0 at a singularity, at most 1)

— the condition's value over the sum of the magnitudes of its terms at the same point. It is
scale-free: unchanged when F is multiplied by a constant (its scale carries no meaning) and,
F being homogeneous in the lengths, when every length of the mechanism is scaled. Per design:

* ``min_distance`` — the smallest ρ over the samples;
* ``singular_fraction`` — the share of samples with ρ < ``eps`` (the singular set itself has
  measure zero); ``free_fraction`` = 1 − that;
* ``sign_change`` — some sample has F > δ Σ|terms| and another F < −δ Σ|terms|
  (δ = 1e-10, far above the rounding error): the box then certainly holds a singularity;
* with ``certify=True``, ``certified_free`` — the free volume fraction of
  :func:`~gasing.regions.certify.certify` at ``certify_depth`` (run locally).

The closed form is split once into design and configuration parts, F = Σ_j P_j(p) G_j(q), so
each sample's G_j is computed once for every design (the vectorised evaluation, over chunks
of designs × samples). Chunks are the same whatever runs them — numpy here, or
``dask.distributed`` (the ``scale`` extra): a ``LocalCluster`` with ``workers=K``, or an
existing cluster by ``scheduler`` address — and are combined by min, integer sums and
logical or, so every backend gives the same results: counts and signs exactly, distances
to their rounding error (a dask worker's ρ differed from this process's by up to 6e-17, in CI
with numpy 1.24).
"""

from __future__ import annotations

import re
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import IO, TYPE_CHECKING, Any

import numpy as np

from .. import values
from ..algebra.trigpoly import TrigPoly
from ..errors import ArgumentTypeError
from ..text import describe, shorten
from . import SCAN_EPS, SCAN_SAMPLES
from .boxes import MAX_DEPTH, conditions, integer, real, resolve
from .intervals import Polynomial, RegionError
from .report import figure_png, img_tag

if TYPE_CHECKING:
    from ..singularity.results import Results

__all__ = ["scan", "Scan", "DELTA", "sample_configurations"]

#: Relative margin for a sign to count (far above the rounding error of the evaluation).
DELTA = 1e-10

SAMPLE_CHUNK = 8192
DESIGN_CHUNK = 128
#: Largest grid of designs, and largest number of evaluations (designs × samples), a scan
#: accepts: checked before anything is allocated (a 10⁵ × 10⁵ grid would be 75 GiB).
MAX_DESIGNS = 1_000_000
MAX_EVALUATIONS = 10**11

_Task = tuple[slice, int, int]  # (designs, sample chunk, samples in it)
#: Per design of a task: min ρ, count ρ < eps, any F > δA, any F < −δA (numpy arrays).
_Result = tuple[Any, Any, Any, Any]


class Scan:
    """The result of :func:`scan`; arrays have the shape of the design grid."""

    def __init__(self, axes: dict[str, np.ndarray], min_distance: np.ndarray, singular_fraction: np.ndarray,
                 sign_change: np.ndarray, certified_free: np.ndarray | None, samples: int, eps: float, seconds: float,
                 backend: str) -> None:
        self.axes = axes
        grids = np.meshgrid(*axes.values(), indexing="ij")
        self.designs = {n: g for n, g in zip(axes, grids)}
        self.min_distance = min_distance
        self.singular_fraction = singular_fraction
        self.free_fraction = 1.0 - singular_fraction
        self.sign_change = sign_change
        self.certified_free = certified_free
        self.samples, self.eps, self.seconds, self.backend = samples, eps, seconds, backend

    @property
    def shape(self) -> tuple[int, ...]:
        """The shape of the design grid."""
        return self.min_distance.shape

    def rows(self) -> list[dict[str, Any]]:
        """One dict per design, in grid order."""
        out = []
        for idx in np.ndindex(*self.shape):
            row = {n: float(g[idx]) for n, g in self.designs.items()}
            row["min_distance"] = float(self.min_distance[idx])
            row["singular_fraction"] = float(self.singular_fraction[idx])
            row["sign_change"] = bool(self.sign_change[idx])
            if self.certified_free is not None:
                row["certified_free"] = float(self.certified_free[idx])
            out.append(row)
        return out

    def to_csv(self, stream: IO[str]) -> None:
        """Write the table as CSV (``repr`` of floats: exact round trip)."""
        rows = self.rows()
        keys = list(rows[0]) if rows else []
        stream.write(",".join(keys) + "\n")
        for r in rows:
            stream.write(",".join(repr(v) if isinstance(v, float) else str(v).lower() for v in r.values()) + "\n")

    def best(self) -> dict[str, float]:
        """The design with the largest minimum distance."""
        idx = np.unravel_index(int(np.argmax(self.min_distance)), self.shape)
        return {n: float(g[idx]) for n, g in self.designs.items()}

    def plot(self, values: str = "free_fraction", ax: Any = None) -> Any:
        """Heat map of a two-parameter scan (:func:`~gasing.regions.plot.plot_scan`)."""
        from .plot import plot_scan

        return plot_scan(self, values, ax=ax)

    def __repr__(self) -> str:
        shape = "×".join(str(s) for s in self.shape)
        return (f"<Scan of {shape} designs over {', '.join(self.axes)} × {self.samples} samples: min distance "
                f"{self.min_distance.min():.3g}..{self.min_distance.max():.3g}, sign change in "
                f"{int(self.sign_change.sum())} designs>")

    def _repr_html_(self) -> str:
        return (f"<p><b>Scan</b> of {'×'.join(str(s) for s in self.shape)} designs ({', '.join(self.axes)}), "
                f"{self.samples} samples each, eps = {self.eps:g}: minimum distance "
                f"{self.min_distance.min():.3g} to {self.min_distance.max():.3g}; a certain singularity "
                f"(sign change) in {int(self.sign_change.sum())} of {self.sign_change.size} designs; best design "
                f"{self.best()}</p>"
                + (img_tag(figure_png(lambda ax: self.plot("min_distance", ax=ax))) if len(self.axes) == 2 else ""))


def _tables(poly: Polynomial, n_config_slots: int, n_params: int) -> dict[str, Any]:
    """Split a Polynomial over (configuration dims, parameter dims) into design/config parts."""
    groups: dict[tuple[int, ...], list[tuple[tuple[int, ...], float]]] = {}
    consts = [0.5 * (a + b) for a, b in poly.constants]
    for e, c in zip(poly.exponents, poly.float_coefficients):
        cfg, par, cst = e[:n_config_slots], e[n_config_slots:n_config_slots + n_params], e[n_config_slots + n_params:]
        value = c * float(np.prod([v ** int(k) for v, k in zip(consts, cst)])) if len(cst) else c
        groups.setdefault(tuple(int(k) for k in par), []).append((tuple(int(k) for k in cfg), value))
    keys = sorted(groups)
    return {
        "param_exponents": np.array(keys, dtype=int).reshape(len(keys), n_params),
        "groups": [groups[k] for k in keys],
    }


def _config_columns(x: np.ndarray, kinds: list[str]) -> list[np.ndarray]:
    """The generator columns of sampled configurations: cos and sin of an angle, a length itself."""
    cols = []
    for i, k in enumerate(kinds):
        cols += [np.cos(x[:, i]), np.sin(x[:, i])] if k == "angle" else [x[:, i]]
    return cols


def _draw(lo: np.ndarray, hi: np.ndarray, seed: int, chunk: int, n: int) -> np.ndarray:
    """The ``n`` samples of one chunk, uniform in the box (seeded by ``(seed, chunk)``)."""
    rng = np.random.default_rng([seed, chunk])
    return lo + rng.random((n, len(lo))) * (hi - lo)


def sample_configurations(analysis: Results, over: dict[str, Any], samples: int, seed: int = 0) -> np.ndarray:
    """The configurations a scan draws (array (samples, n) in ``analysis.variables`` order)."""
    space = resolve(analysis, over, where="over")
    chunks = _sample_chunks(samples)
    lo, hi = space.lo[: len(space.variables)], space.hi[: len(space.variables)]
    return np.concatenate([_draw(lo, hi, seed, c, n) for c, n in chunks])


def _chunk(tables: dict[str, Any], kinds: list[str], lo: np.ndarray, hi: np.ndarray, seed: int, chunk: int, n: int,
           designs: np.ndarray, eps: float) -> _Result:
    """(min ρ, count ρ < eps, any F > δA, any F < -δA) for designs × one sample chunk."""
    x = _draw(lo, hi, seed, chunk, n)
    cols = _config_columns(x, kinds)
    G, Gabs = [], []
    for group in tables["groups"]:
        g, ga = np.zeros(n), np.zeros(n)
        for cfg, c in group:
            m = np.full(n, c)
            for col, k in zip(cols, cfg):
                if k:
                    m = m * col ** k
            g, ga = g + m, ga + np.abs(m)
        G.append(g)
        Gabs.append(ga)
    P = np.ones((len(G), len(designs)))
    for j, e in enumerate(tables["param_exponents"]):
        for i, k in enumerate(e):
            if k:
                P[j] = P[j] * designs[:, i] ** int(k)
    F = np.zeros((n, len(designs)))
    A = np.zeros((n, len(designs)))
    for j in range(len(G)):
        F += G[j][:, None] * P[j][None, :]
        A += Gabs[j][:, None] * np.abs(P[j])[None, :]
    rho = np.where(A > 0, np.abs(F) / np.where(A > 0, A, 1.0), 0.0)
    return rho.min(0), (rho < eps).sum(0), (F > DELTA * A).any(0), (F < -DELTA * A).any(0)


def _client(scheduler: Any, workers: int | None, processes: bool) -> tuple[Any, Any]:
    """``(client, owned)``: a given client (owned None), one for an address, or a LocalCluster's."""
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        raise RegionError("scan on dask needs the scale extra: pip install 'gasing[scale]'") from None
    if hasattr(scheduler, "submit"):
        return scheduler, None
    if scheduler not in (None, "local"):
        try:
            return Client(scheduler, timeout=30), "client"
        except (OSError, ValueError, TimeoutError) as e:
            raise RegionError(f"scan: cannot connect to the scheduler {shorten(repr(scheduler))}: {shorten(str(e))}") from None
    import logging

    # the cluster is gasing's own: its connection chatter (INFO records with tracebacks when
    # in-process comms close at shutdown) is not the user's business
    cluster = LocalCluster(n_workers=workers or 2, threads_per_worker=1, processes=processes,
                           dashboard_address=None, silence_logs=logging.ERROR)
    return Client(cluster), cluster


def _progress(progress: Any, total: int) -> tuple[Callable[[], Any], Callable[[], Any]]:
    """(update, close) for a progress bar: tqdm on stderr, or lines on a given stream."""
    if not progress:
        return lambda: None, lambda: None
    stream = progress if hasattr(progress, "write") else None
    try:
        if stream is not None:
            raise ImportError
        from tqdm.auto import tqdm

        bar = tqdm(total=total, desc="scan", unit="chunk", file=sys.stderr)
        return bar.update, bar.close
    except ImportError:
        state = {"done": 0, "last": time.perf_counter()}

        def update():
            state["done"] += 1
            now = time.perf_counter()
            if now - state["last"] > 0.5 or state["done"] == total:
                state["last"] = now
                print(f"gasing: scan {state['done']}/{total} chunks", file=stream or sys.stderr, flush=True)

        return update, lambda: None


def _design_axes(analysis: Results, parameters: Any) -> dict[str, np.ndarray]:
    """The grid's axes ``{parameter: values}``, checked against the free design parameters:
    finite numbers within :data:`gasing.values.GEOMETRY_LIMIT`, at most :data:`MAX_DESIGNS`
    designs in all."""
    if not isinstance(parameters, dict) or not parameters:
        raise RegionError("scan: parameters must be a dict {name: values}")
    free = [p.name for p in analysis.free_parameters]
    known = [p.name for p in analysis.parameters]
    axes = {}
    for name, given in parameters.items():
        if name not in free:
            if name in known:
                raise RegionError(f"scan: parameter {shorten(name)} was substituted (numeric=True); "
                                  "analyse with numeric=False to scan it")
            raise RegionError(f"scan: {shorten(repr(name))} is not a design parameter of the mechanism "
                              f"({', '.join(known) or 'it has none'})")
        try:
            v = np.atleast_1d(np.asarray(given, float))
        except (TypeError, ValueError):
            raise ArgumentTypeError(f"scan: values of {name} must be numbers, got {describe(given)}") from None
        if v.ndim != 1 or not v.size or not np.all(np.isfinite(v)):
            raise RegionError(f"scan: values of {name} must be a non-empty list of finite numbers")
        big = np.abs(v) > values.GEOMETRY_LIMIT
        if big.any():
            raise RegionError(f"scan: {name} = {float(v[big][0]):g} is out of range; parameters are finite with "
                              f"magnitude at most {values.GEOMETRY_LIMIT:g}")
        axes[name] = v
    designs = int(np.prod([float(len(v)) for v in axes.values()]))
    if designs > MAX_DESIGNS:
        raise RegionError(f"scan: a grid of {' × '.join(str(len(v)) for v in axes.values())} = {designs:.3g} designs, "
                          f"more than the limit of {MAX_DESIGNS}")
    return axes


def _check_request(analysis: Results, axes: dict[str, np.ndarray], over: dict[str, Any], samples: Any,
                   workers: int | None) -> int:
    """What a scan cannot do: loop closures, no samples, no workers, a scanned name in the box.
    Returns the number of samples (an int)."""
    if analysis.closures:
        raise RegionError("scan: mechanisms with loop closures are not supported (samples must lie on the closures)")
    samples = integer(samples, "scan: samples", 1, MAX_EVALUATIONS)
    designs = int(np.prod([len(v) for v in axes.values()]))
    if designs * samples > MAX_EVALUATIONS:
        raise RegionError(f"scan: {designs} designs × {samples} samples = {designs * samples:.3g} evaluations, "
                          f"more than the limit of {MAX_EVALUATIONS:.0e}")
    if workers is not None:
        integer(workers, "scan: workers", 1, 1024)
    if not isinstance(over, dict):
        raise RegionError("scan: over must be a dict {variable: (lo, hi)}")
    for name in over:
        if name in axes:
            raise RegionError(f"scan: {name} is scanned; give the box over configuration variables only")
    return samples


def _check_options(eps: Any, seed: Any, certify_depth: Any, scheduler: Any) -> float:
    """eps positive and finite, seed a non-negative integer, certify_depth bounded, scheduler
    None, "local", a client or an address ``[protocol://]host[:port]``. Returns eps."""
    eps = real(eps, "scan: eps", 0.0, np.inf, open_hi=True)
    integer(seed, "scan: seed", 0, 1 << 1024)  # numpy takes any size
    integer(certify_depth, "scan: certify_depth", 0, MAX_DEPTH)
    if scheduler is not None and not hasattr(scheduler, "submit"):
        if not isinstance(scheduler, str):
            raise ArgumentTypeError(f"scan: scheduler must be an address or a distributed.Client, got {describe(scheduler)}")
        if scheduler != "local" and not _ADDRESS.fullmatch(scheduler):
            raise RegionError(f"scan: scheduler {shorten(repr(scheduler))} is not an address such as tcp://host:8786")
    return eps


_ADDRESS = re.compile(r"[a-z][a-z0-9+.-]*://[^\s/][^\s]*|(?:\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9_.-]+)(?::\d{1,5})?",
                      re.ASCII)  # tcp://host:8786, inproc://host/pid/n, host:port


@dataclass(frozen=True)
class _Design:
    """The closed form split for a scan, F = Σ_j P_j(p) G_j(q) (:func:`_tables`), the kinds of
    the configuration variables and the box ``lo``..``hi`` the samples are drawn in."""

    tables: dict[str, Any]
    kinds: list[str]
    lo: np.ndarray
    hi: np.ndarray


def _split_condition(analysis: Results, over: dict[str, Any], axes: dict[str, np.ndarray]) -> _Design:
    """The essential condition over the box and the design axes, split into design and
    configuration parts."""
    space = resolve(analysis, {**over, **{n: (float(v.min()), float(v.max())) for n, v in axes.items()}}, where="over")
    variables = [n for n in space.names if n not in axes]
    kinds = [space.kinds[space.names.index(n)] for n in variables]
    conds = conditions(analysis)
    if len(conds) > 1:
        raise RegionError("scan: a redundantly actuated mechanism (several conditions that vanish together) "
                          "is not supported yet")
    make = Polynomial.from_trigpoly if isinstance(conds[0], TrigPoly) else Polynomial.from_expr
    poly = make(conds[0], variables + list(axes), kinds + ["length"] * len(axes), fixed=space.fixed)
    n_slots = sum(2 if k == "angle" else 1 for k in kinds)
    return _Design(
        tables=_tables(poly, n_slots, len(axes)),
        kinds=kinds,
        lo=np.array([space.lo[space.names.index(n)] for n in variables]),
        hi=np.array([space.hi[space.names.index(n)] for n in variables]),
    )


def _sample_chunks(samples: int) -> list[tuple[int, int]]:
    """``(chunk index, samples in it)``: SAMPLE_CHUNK samples each, the last one the rest."""
    return [(c, min(SAMPLE_CHUNK, samples - c * SAMPLE_CHUNK)) for c in range(-(-samples // SAMPLE_CHUNK))]


def _run_here(design: _Design, tasks: list[_Task], grid: np.ndarray, seed: int, eps: float,
              update: Callable[[], Any]) -> dict[int, _Result]:
    """Every task on numpy in this process."""
    results = {}
    for k, (b, c, n) in enumerate(tasks):
        results[k] = _chunk(design.tables, design.kinds, design.lo, design.hi, seed, c, n, grid[b], eps)
        update()
    return results


def _run_dask(design: _Design, tasks: list[_Task], grid: np.ndarray, seed: int, eps: float,
              update: Callable[[], Any], scheduler: Any, workers: int | None, processes: bool) -> dict[int, _Result]:
    """Every task on a dask cluster (gasing's own LocalCluster, closed after, or the user's)."""
    client, owned = _client(scheduler, workers, processes)
    results = {}
    try:
        from distributed import as_completed

        futures = {client.submit(_chunk, design.tables, design.kinds, design.lo, design.hi, seed, c, n, grid[b], eps,
                                 pure=False): k
                   for k, (b, c, n) in enumerate(tasks)}
        for fut in as_completed(futures):
            results[futures[fut]] = fut.result()
            update()
    finally:
        if owned is not None:
            client.close()
            if owned != "client":
                owned.close()
    return results


def _combine(tasks: list[_Task], results: dict[int, _Result], designs: int) -> _Result:
    """Per design: min ρ, count ρ < eps, any F > δA, any F < −δA over its chunks."""
    rho = np.full(designs, np.inf)
    count = np.zeros(designs, dtype=np.int64)
    pos = np.zeros(designs, bool)
    neg = np.zeros(designs, bool)
    for k, (b, _, _) in enumerate(tasks):
        r = results[k]
        rho[b] = np.minimum(rho[b], r[0])
        count[b] += r[1]
        pos[b] |= r[2]
        neg[b] |= r[3]
    return rho, count, pos, neg


def _certified_free(analysis: Results, over: dict[str, Any], axes: dict[str, np.ndarray], grid: np.ndarray,
                    depth: int) -> np.ndarray:
    """The certified free volume fraction of every design (run here)."""
    from .certify import certify as _certify

    return np.array([
        _certify(analysis, over, depth=depth, parameters={n: float(x) for n, x in zip(axes, design)}).fractions["free"]
        for design in grid
    ]).reshape(tuple(len(v) for v in axes.values()))


def scan(analysis: Results, parameters: dict[str, Any], over: dict[str, Any], samples: int = SCAN_SAMPLES, eps: float = SCAN_EPS,
         certify: bool = False, certify_depth: int = 8, scheduler: Any = None, workers: int | None = None,
         processes: bool = True, seed: int = 0, progress: Any = False) -> Scan:
    """The sampled distance to singularity of every design on a grid (see the module docs).

    Parameters
    ----------
    parameters : dict
        ``{name: values}`` of free design parameters (an analysis with ``numeric=False``);
        the grid is their outer product, in this order.
    over : dict
        The box ``{variable: (lo, hi)}`` of configuration variables.
    samples : int
        Configurations per design (the same for every design).
    eps : float
        Relative-condition threshold of ``singular_fraction``.
    scheduler : None, "local", an address (``"tcp://host:8786"``) or a distributed.Client
        None runs on numpy here (unless ``workers`` is given: a LocalCluster of that many).
    processes : bool
        Process (True) or thread workers of a LocalCluster.
    progress : bool or stream
        True: a tqdm bar on stderr (or lines, without tqdm); a stream: lines on it.
    """
    start = time.perf_counter()
    axes = _design_axes(analysis, parameters)
    samples = _check_request(analysis, axes, over, samples, workers)
    eps = _check_options(eps, seed, certify_depth, scheduler)
    design = _split_condition(analysis, over, axes)
    grid = np.stack([g.reshape(-1) for g in np.meshgrid(*axes.values(), indexing="ij")], axis=1)
    blocks = [slice(s, min(s + DESIGN_CHUNK, len(grid))) for s in range(0, len(grid), DESIGN_CHUNK)]
    tasks = [(b, c, n) for b in blocks for c, n in _sample_chunks(samples)]
    update, close = _progress(progress, len(tasks))
    if scheduler is None and workers is None:
        results, backend = _run_here(design, tasks, grid, seed, eps, update), "numpy"
    else:
        results, backend = _run_dask(design, tasks, grid, seed, eps, update, scheduler, workers, processes), "dask"
    close()
    rho, count, pos, neg = _combine(tasks, results, len(grid))
    shape = tuple(len(v) for v in axes.values())
    certified = _certified_free(analysis, over, axes, grid, certify_depth) if certify else None
    return Scan(axes, rho.reshape(shape), (count / samples).reshape(shape), (pos & neg).reshape(shape),
                certified, samples, eps, time.perf_counter() - start, backend)
