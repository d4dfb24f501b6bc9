"""Boxes of configuration variables and design parameters, and the polynomials over them.

A box is a dict ``{name: (lo, hi)}`` (a number fixes a dimension). :func:`resolve` checks it
against an :class:`~gasing.Analysis` — every configuration variable given, parameters only
where they are still symbolic, finite bounds in order — intersects it with the joint or
stroke ``limits``, and :func:`targets` turns the closed forms to certify (the essential
condition or the redundant ``conditions``, leg factors, constraint conditions) and the
loop closures into :class:`~gasing.regions.intervals.Polynomial` tables over the box's
dimensions. Everything is read from the public Analysis (sympy expressions).
"""

from __future__ import annotations

import math
import numbers
import weakref
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any, cast

import numpy as np
import sympy as sp

from .. import values
from ..algebra.trigpoly import TrigPoly
from ..errors import ArgumentTypeError, ConfigurationError, GasingError
from ..singularity.results import exact_polys
from ..text import describe
from .intervals import Polynomial, RegionError

if TYPE_CHECKING:
    from ..singularity.results import Results

__all__ = ["Space", "Target", "resolve", "targets", "closure_polynomials", "witness_verified", "KINDS", "MAX_DEPTH", "MAX_BOXES", "integer", "real", "check_kinds"]

KINDS = ("essential", "leg", "constraint")

#: Bounds of certify's ``depth`` and ``max_boxes``: a level of two million boxes of ten
#: dimensions holds some 300 MB of bounds and enclosures.
MAX_DEPTH = 200
MAX_BOXES = 2_000_000


# -- the arguments of the regional entry points, checked where they come in ---------------


def integer(value: Any, what: str, lo: int, hi: int) -> int:
    """An integer argument in [lo, hi]: a bool or a non-integer (1.5) is an
    :class:`ArgumentTypeError`, one out of range a :class:`RegionError` naming the range."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Integral):
        raise ArgumentTypeError(f"{what}: expected an integer, got {describe(value)}")
    n = int(value)
    if not lo <= n <= hi:
        raise RegionError(f"{what}: expected an integer from {lo} to {hi}, got {n}")
    return n


def real(value: Any, what: str, lo: float, hi: float, open_lo: bool = True, open_hi: bool = False) -> float:
    """A real argument in the interval (lo, hi] (``open_lo``, ``open_hi`` say which ends are
    excluded): a bool or a non-number is an :class:`ArgumentTypeError`, NaN or a value
    outside a :class:`RegionError`."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ArgumentTypeError(f"{what}: expected a number, got {describe(value)}")
    x = values.as_float(value)
    if not (x > lo if open_lo else x >= lo) or not (x < hi if open_hi else x <= hi) or math.isnan(x):
        left, right = "(" if open_lo else "[", ")" if open_hi else "]"
        raise RegionError(f"{what}: expected a number in {left}{lo:g}, {hi:g}{right}, got {x:g}")
    return x


def check_kinds(kinds: Any) -> tuple[str, ...]:
    """The kinds of singularity asked for: a kind or a non-empty collection of :data:`KINDS`
    (none asked would leave every box undecided)."""
    kinds = (kinds,) if isinstance(kinds, str) else kinds
    try:
        kinds = tuple(kinds)
    except TypeError:
        raise ArgumentTypeError(f"kinds: expected kinds from {', '.join(KINDS)}, got {describe(kinds)}") from None
    if not kinds:
        raise RegionError(f"kinds: none given; choose from {', '.join(KINDS)}")
    for k in kinds:
        if not isinstance(k, str) or k not in KINDS:
            raise RegionError(f"kinds: unknown kind {k!r}; choose from {', '.join(KINDS)}")
    return kinds


def _limit(name: str, analysis: Results | None) -> float:
    """The largest magnitude of a dimension: :data:`~gasing.values.VALUE_LIMIT` for a
    configuration variable, :data:`~gasing.values.GEOMETRY_LIMIT` for a design parameter."""
    if analysis is not None and name in {p.name for p in analysis.parameters}:
        return values.GEOMETRY_LIMIT
    return values.VALUE_LIMIT


@dataclass(frozen=True)
class Space:
    """The dimensions of a box and the values held fixed."""

    names: tuple[str, ...]  # box dimensions: configuration variables, then design parameters
    kinds: tuple[str, ...]  # "angle" or "length" per dimension
    variables: tuple[str, ...]  # configuration variable names (a prefix of names)
    fixed: dict[str, float]  # parameter name -> value held fixed (free parameters only)
    lo: np.ndarray
    hi: np.ndarray

    def box(self, lo: Iterable[float], hi: Iterable[float]) -> dict[str, tuple[float, float]]:
        """The box ``{name: (lo, hi)}`` of bounds in the order of ``names``."""
        return {n: (float(a), float(b)) for n, a, b in zip(self.names, lo, hi)}

    def point(self, x: Iterable[float]) -> dict[str, float]:
        """A configuration dict (with the box's parameters) at a point."""
        return {n: float(v) for n, v in zip(self.names, x)}

    def analysis_config(self, x: Iterable[float]) -> dict[str, float]:
        """The configuration as :meth:`Analysis.evaluate` takes it (fixed parameters added)."""
        return {**self.point(x), **{k: float(v) for k, v in self.fixed.items()}}

    @property
    def volume_dims(self) -> np.ndarray:
        """Per dimension: has the box a width there (not a fixed value)?"""
        return self.hi > self.lo


@dataclass(frozen=True)
class Target:
    """Closed forms whose *common* zeros are one kind of singularity.

    The set is excluded from a box as soon as one of ``polynomials`` provably has no
    zero there (for one polynomial: when it has none).
    """

    kind: str
    label: str
    polynomials: tuple[Polynomial, ...]


def _bounds(name: str, value: Any, where: str, limit: float = values.VALUE_LIMIT) -> tuple[float, float]:
    """``(lo, hi)`` of one dimension: a pair, or a number fixing it; finite, within
    ``limit`` in magnitude and in order."""
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        lo = hi = float(value)
    else:
        try:
            lo, hi = (float(v) for v in value)
        except (TypeError, ValueError):
            raise RegionError(f"{where} {name}: expected (lo, hi) or a number, got {describe(value)}") from None
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise RegionError(f"{where} {name}: bounds must be finite, got ({lo}, {hi})")
    for x in (lo, hi):
        try:
            values.number(x, f"{where} {name}", limit)
        except ConfigurationError as e:
            raise RegionError(str(e)) from None
    if lo > hi:
        raise RegionError(f"{where} {name}: lower bound {lo:g} above upper bound {hi:g}")
    return lo, hi


def _check_box_names(analysis: Results, box: dict[str, Any], where: str) -> None:
    """Every name of the box a configuration variable or a free parameter; every variable given."""
    variables = [v.name for v in analysis.variables]
    free = [p.name for p in analysis.free_parameters]
    all_params = [p.name for p in analysis.parameters]
    for name in box:
        if name not in variables and name not in free:
            if name in all_params:
                raise RegionError(
                    f"{where}: parameter {name} was substituted (numeric=True); analyse with numeric=False to vary it"
                )
            raise RegionError(f"{where}: unknown name {name!r}; variables are {', '.join(variables)}")
    missing = [v for v in variables if v not in box]
    if missing:
        raise RegionError(f"{where}: no range for {', '.join(missing)}")


def _within_limits(bounds: dict[str, tuple[float, float]], limits: Mapping[str, Any] | None) -> None:
    """Intersect the box's bounds with joint or stroke limits (in place)."""
    for name, value in (limits or {}).items():
        name = str(name)
        if name not in bounds:
            raise RegionError(f"limits: {name!r} is not a dimension of the box ({', '.join(bounds)})")
        a, b = _bounds(name, value, "limits", math.inf)
        lo, hi = max(bounds[name][0], a), min(bounds[name][1], b)
        if lo > hi:
            raise RegionError(f"limits: {name} ∈ [{a:g}, {b:g}] leaves nothing of the box's [{bounds[name][0]:g}, {bounds[name][1]:g}]")
        bounds[name] = (lo, hi)


def _fixed_parameters(analysis: Results, bounds: dict[str, tuple[float, float]],
                      parameters: Mapping[str, Any] | None) -> dict[str, float]:
    """The free parameters that are no dimension of the box: the given values, else the defaults."""
    free = [p.name for p in analysis.free_parameters]
    fixed = {}
    for name, value in (parameters or {}).items():
        name = str(name)
        if name not in free:
            raise RegionError(f"parameters: {name!r} is not a free parameter ({', '.join(free) or 'none'})")
        if name in bounds:
            raise RegionError(f"parameters: {name} is also a dimension of the box")
        try:
            fixed[name] = values.number(value, f"parameters: {name}", values.GEOMETRY_LIMIT)
        except ConfigurationError as e:
            raise RegionError(str(e)) from None
    for p, v in analysis.parameters.items():
        if p.name in free and p.name not in bounds and p.name not in fixed:
            fixed[p.name] = v
    return fixed


def resolve(analysis: Results, box: Mapping[str, Any], limits: Mapping[str, Any] | None = None,
            parameters: Mapping[str, Any] | None = None, where: str = "box") -> Space:
    """The :class:`Space` of a box over an analysis."""
    if not isinstance(box, dict) or not box:
        raise RegionError(f"{where}: expected a dict {{name: (lo, hi)}}")
    box = {str(k): v for k, v in box.items()}
    _check_box_names(analysis, box, where)
    bounds = {n: _bounds(n, box[n], where, _limit(n, analysis)) for n in box}
    _within_limits(bounds, limits)
    fixed = _fixed_parameters(analysis, bounds, parameters)
    variables = [v.name for v in analysis.variables]
    kinds = {v.name: v.kind for v in analysis.mechanism.variables}
    names = tuple(variables + [p.name for p in analysis.free_parameters if p.name in bounds])
    return Space(
        names=names,
        kinds=tuple(kinds.get(n, "length") for n in names),
        variables=tuple(variables),
        fixed=fixed,
        lo=np.array([bounds[n][0] for n in names]),
        hi=np.array([bounds[n][1] for n in names]),
    )


def _expr(item: Any) -> Any:
    """The expression of a factor (or the expression itself)."""
    return getattr(item, "expr", item)


_CACHE: weakref.WeakKeyDictionary[Any, dict[Any, Polynomial]] = weakref.WeakKeyDictionary()


def _poly(space: Space, expr: Any, where: str, analysis: Results | None = None) -> Polynomial:
    """The Polynomial of an expression over the space (cached per analysis and space): read from
    the table of an exact TrigPoly (given, or a factor's ``.poly``), else parsed from sympy."""
    exact = expr if isinstance(expr, TrigPoly) else getattr(expr, "poly", None)
    if exact is None:
        expr = _expr(expr)
    key = (space.names, space.kinds, tuple(sorted((k, str(v)) for k, v in space.fixed.items())),
           exact if exact is not None else expr)
    cache = _CACHE.setdefault(analysis, {}) if analysis is not None else {}
    if key not in cache:
        if exact is not None:
            cache[key] = Polynomial.from_trigpoly(exact, space.names, space.kinds, fixed=space.fixed, where=where)
        else:
            cache[key] = Polynomial.from_expr(expr, space.names, space.kinds, fixed=space.fixed, where=where)
    return cache[key]


def conditions(analysis: Results) -> list[Any]:
    """The essential conditions: ``analysis.conditions`` (redundant mechanisms) or ``[condition]``
    (their TrigPolys where the analysis has them)."""
    exact = exact_polys(analysis, "conditions")
    if exact:
        return list(exact)
    many = getattr(analysis, "conditions", None)
    return list(many) if many else [analysis.condition]


def targets(analysis: Results, space: Space,
            kinds: str | Iterable[str] = ("essential",)) -> tuple[list[Target], tuple[Polynomial, ...]]:
    """The :class:`Target` list for ``kinds`` and the closure polynomials."""
    kinds = check_kinds(kinds)
    out = []
    if "essential" in kinds:
        found = conditions(analysis)
        if len(found) == 1 and exact_polys(analysis, "conditions") and hasattr(type(analysis), "squarefree_poly"):
            # a square factor once (the 3-UPU wrist's det²): it changes sign where the condition only touches 0
            found = [cast(Any, analysis).squarefree_poly]
        polys = tuple(_poly(space, c, "condition", analysis) for c in found)
        out.append(Target("essential", "singularity", polys))
    if "leg" in kinds:
        seen = set()
        for f in analysis.leg_factors:
            e = sp.expand(f.expr)
            if e in seen or e.is_number:
                continue
            seen.add(e)
            exact = getattr(f, "poly", None)
            out.append(Target("leg", f.meaning, (_poly(space, exact if exact is not None else e, f"leg factor {e}", analysis),)))
    if "constraint" in kinds and analysis.constraint:
        exact_constraint = exact_polys(analysis, "constraint")
        polys = tuple(_poly(space, c, "constraint", analysis) for c in (exact_constraint or analysis.constraint))
        out.append(Target("constraint", "constraint singularity", polys))
    return out, closure_polynomials(analysis, space)


def closure_polynomials(analysis: Results, space: Space) -> tuple[Polynomial, ...]:
    """The loop closures' polynomials over ``space`` (their TrigPolys where the analysis has them)."""
    exact_closures = exact_polys(analysis, "closure")
    return tuple(_poly(space, c, f"closure {label!r}", analysis)
                 for (label, _), c in zip(analysis.closures, exact_closures or [c for _, c in analysis.closures]))


def witness_verified(analysis: Results, space: Space, x: np.ndarray, kind: str, tol: float) -> bool:
    """The independent SVD test at a witness of ``kind`` (it also checks the loop closures):
    certify's singular boxes and clearance's outer radius both rest on it."""
    try:
        ev = analysis.evaluate(space.analysis_config(x))
    except GasingError:
        return False
    if kind == "leg":
        return bool(ev["leg_singular"])
    if kind == "constraint":
        return bool(ev["constraint_singular"])
    return ev["normalized"] <= tol or bool(ev["leg_singular"])
