"""Numeric evaluation of a derivation: screws, ranks and univariate roots.

Ring elements are evaluated numerically term by term (no ``lambdify``); a
configuration ``{variable: value}`` becomes generator values (cos/sin of the angles,
the lengths, the parameters, the radicals).

**The scale-free rank measure** (:func:`screw_scale`, :func:`scale_free`). A screw's
direction part is a number, its moment part a length: changing the unit of length by λ
multiplies every moment coordinate by λ (a slider's screw (0; u) keeps its size, its
joint rate takes the λ), so σ_min/σ_max of a matrix of screws, or of the wrenches
reciprocal to them, would change with the unit. Every numeric rank question (is the
configuration singular, is a leg singular, are the constraint wrenches dependent, the
uncontrollable twist) is asked in scale-free coordinates instead: the moment coordinates
divided by the characteristic length L of the configuration — the largest
|moment|/|direction| of its rotational joint screws (the farthest joint axis from the
origin, pitch included). L changes with the unit exactly as the moments do, so the measure
is unit-free, and it is invariant under rotations of the world frame.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Hashable, Iterator, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from .. import tolerances
from ..algebra.ring import evaluate_float
from ..algebra.space import COORDINATES
from ..errors import ConfigurationError

if TYPE_CHECKING:
    from .record import Derivation

__all__ = ["Evaluator", "floating_point", "relative_rank_gap", "null_support", "complement_basis", "real_roots",
           "screw_scale", "scale_free", "scaled_rank_gap", "configuration_scale"]


class Evaluator:
    """Numeric generator values and fast evaluation of ring elements for one derivation."""

    def __init__(self, derivation: Derivation):
        self.d = derivation
        ring = derivation.ring
        self.ring = ring
        self.parameters = dict(derivation.mechanism.parameters)
        self._cache: dict[Hashable, Callable[..., Any]] = {}

    def generator_values(self, config: Mapping) -> list[Any]:
        """Float values of every generator, from ``{symbol: value}`` (angles in radians)."""
        ring = self.ring
        given: dict[Any, Any] = {v: np.asarray(_lookup(config, v), dtype=float) for v in ring.angles + ring.lengths}
        for p in ring.parameters:
            given[p] = np.asarray(_lookup(config, p), dtype=float) if p in config or p.name in config else float(self.parameters[p])
        values = ring.float_values(given)
        return [values[i] for i in range(ring.ngens)]

    def function(self, key: Hashable, elements: Any) -> Callable[..., Any]:
        """A numpy function of the generator values returning the elements (any nesting of lists)."""
        if key not in self._cache:
            self._cache[key] = lambda *values: _map(lambda p: evaluate_float(p, values), elements)
        return self._cache[key]

    def screws(self, config: Mapping) -> list[np.ndarray]:
        """Numeric screws of every leg (list of arrays, rows = screws) at a configuration."""
        vals = self.generator_values(config)
        out = []
        for j, leg in enumerate(self.d.legs):
            f = self.function(("leg", j), [list(s) for s in leg.screws])
            out.append(np.array(f(*vals), dtype=float))
        return out


@contextlib.contextmanager
def floating_point(where: str) -> Iterator[None]:
    """Floating-point trouble (overflow, invalid values, a failed SVD) as one clear
    ConfigurationError instead of numpy warnings and a wrong answer."""
    try:
        with np.errstate(over="raise", invalid="raise", divide="raise"):
            yield
    except (FloatingPointError, np.linalg.LinAlgError) as e:
        raise ConfigurationError(
            f"{where}: the numeric evaluation failed ({e}); the values are too large for double precision"
        ) from None


def _lookup(config, sym):
    if sym in config:
        return config[sym]
    if sym.name in config:
        return config[sym.name]
    raise ConfigurationError(f"configuration: no value for {sym.name}")


def _map(f, x):
    if isinstance(x, (list, tuple)):
        return [_map(f, y) for y in x]
    return f(x)


def relative_rank_gap(matrix: ArrayLike) -> float:
    """σ_min / σ_max of a matrix (0 for a rank-deficient square matrix)."""
    s = np.linalg.svd(np.asarray(matrix, dtype=float), compute_uv=False)
    if s.size == 0 or s[0] == 0:
        return 0.0
    return float(s[-1] / s[0])


def _moment_columns(subspace: str) -> list[int]:
    """The coordinates of a motion space's screws that are moments (lengths): spatial (v; b)
    columns 3-5, planar (ω_z; v_x, v_y) columns 1-2, spherical none."""
    keep = COORDINATES.get(subspace, tuple(range(6)))
    return [k for k, i in enumerate(keep) if i >= 3]


def screw_scale(screws: Sequence[ArrayLike], subspace: str = "spatial") -> np.ndarray:
    """The factors that take screws (rows, in the motion space's coordinates) to scale-free
    coordinates: 1 for a direction coordinate, 1/L for a moment coordinate, with L the largest
    |moment|/|direction| over the rotational rows of all ``screws`` (1 when there is none, or
    when every rotational axis passes through the origin: then the rows' span does not change
    with the unit)."""
    moments = _moment_columns(subspace)
    rows = [np.atleast_2d(np.asarray(m, dtype=float)) for m in screws if np.size(m)]
    dim = rows[0].shape[1] if rows else len(COORDINATES.get(subspace, range(6)))
    out = np.ones(dim)
    if not moments or not rows:
        return out
    directions = [k for k in range(dim) if k not in moments]
    m = np.vstack(rows)
    v = np.linalg.norm(m[:, directions], axis=1)
    b = np.linalg.norm(m[:, moments], axis=1)
    rotational = v > tolerances.ROUNDOFF * np.maximum(b, tolerances.TINY)
    length = float(np.max(b[rotational] / v[rotational])) if rotational.any() else 0.0
    if length > tolerances.ROUNDOFF:
        out[moments] = 1.0 / length
    return out


def scale_free(screws: Sequence[ArrayLike], scale: np.ndarray) -> list[np.ndarray]:
    """The screws (each an array of rows) in scale-free coordinates (see :func:`screw_scale`),
    every non-zero row made a unit vector (a row's size is its joint rate's unit: a slider's
    (0; u) keeps its size when the unit of length changes, a revolute's moment does not; the
    span, all that the rank questions ask about, is the same)."""
    out = []
    for m in screws:
        if not np.size(m):
            out.append(np.asarray(m, dtype=float))
            continue
        rows = np.atleast_2d(np.asarray(m, dtype=float)) * scale
        norms = np.linalg.norm(rows, axis=1, keepdims=True)
        out.append(rows / np.where(norms > 0, norms, 1.0))
    return out


def configuration_scale(derivation: Derivation, leg_screws: Sequence[np.ndarray]) -> np.ndarray:
    """:func:`screw_scale` of a configuration: from every leg's joint (active and passive)
    screws there, dummies left out (they are arbitrary)."""
    joints = [s[leg.indices("active", "passive")] for leg, s in zip(derivation.legs, leg_screws)]
    return screw_scale(joints, derivation.mechanism.subspace)


def scaled_rank_gap(rows: ArrayLike, subspace: str = "spatial") -> float:
    """σ_min/σ_max of a matrix of screws in scale-free coordinates (:func:`screw_scale` of the
    rows themselves): the unit-free rank measure of one set of screws."""
    m = np.atleast_2d(np.asarray(rows, dtype=float))
    return relative_rank_gap(scale_free([m], screw_scale([m], subspace))[0])


def null_support(rows: ArrayLike, names: Sequence[str], tol: float = tolerances.NULL_SUPPORT) -> list[str]:
    """The names of the rows that take part in their (near) dependency: where the unit
    combination of rows with the smallest singular value has a component above ``tol``."""
    v = np.linalg.svd(np.asarray(rows, dtype=float).T)[2][-1]
    return [n for n, x in zip(names, v) if abs(x) > tol]


def complement_basis(rows: ArrayLike, tol: float = tolerances.COMPLEMENT_RANK) -> np.ndarray:
    """Orthonormal basis of the Euclidean orthogonal complement of the row space."""
    m: np.ndarray = np.atleast_2d(np.asarray(rows, dtype=float))
    n = m.shape[1]
    if m.shape[0] == 0:
        return np.eye(n)
    u, s, vt = np.linalg.svd(m)
    rank = int(np.sum(s > tol * max(s[0], tolerances.TINY)))
    return vt[rank:]


def wrap_angle(x: Any) -> Any:
    """An angle (or array of them) wrapped to (-π, π]."""
    return np.angle(np.exp(1j * np.asarray(x)))


def real_roots(coefficients: ArrayLike, tol: float = tolerances.REAL_ROOT_IMAG) -> np.ndarray:
    """Real roots of a polynomial given by coefficients (highest degree first)."""
    c = np.trim_zeros(np.asarray(coefficients, dtype=float), "f")
    if c.size <= 1:
        return np.array([])
    scale = np.max(np.abs(c))
    c = c / scale
    roots = np.roots(c)
    keep = np.abs(roots.imag) <= tol * np.maximum(1.0, np.abs(roots))
    return np.sort(roots[keep].real)
