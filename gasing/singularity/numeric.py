"""Numeric evaluation of a derivation: screws, ranks and univariate roots.

Ring elements are evaluated numerically term by term (no ``lambdify``); a
configuration ``{variable: value}`` becomes generator values (cos/sin of the angles,
the lengths, the parameters, the radicals).
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable, Hashable, Iterator, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from .. import tolerances
from ..algebra.ring import evaluate_float
from ..errors import ConfigurationError

if TYPE_CHECKING:
    from .record import Derivation

__all__ = ["Evaluator", "floating_point", "relative_rank_gap", "null_support", "complement_basis", "real_roots"]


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
