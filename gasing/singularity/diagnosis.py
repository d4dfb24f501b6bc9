"""The numeric diagnosis of configurations: singular or not, the uncontrollable twist, the screws.

A configuration from outside (``{name or symbol: value}``, values numbers or strings of
the safe expression language) is checked once — every variable given, every value
finite and in range, on the loop closures — and then evaluated by SVD (the rank test,
independent of the closed form) and by the closed form itself. :meth:`Diagnosis.lambdify`
gives the closed forms as numpy functions.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
import sympy as sp

from .. import tolerances, values
from ..errors import ArgumentTypeError, ConfigurationError, UnknownNameError
from ..text import describe, shorten
from ..tolerances import SINGULAR_TOL
from ..values import check_arrays
from .conditions import Conditions
from .derive import Derivation
from .numeric import Evaluator, floating_point, relative_rank_gap
from .twist import Twist, constraint_gap, embed_screw, leg_singularities, twist_at, wrench_matrix

__all__ = ["Diagnosis"]


class Diagnosis:
    """Configurations of one derivation checked and evaluated numerically."""

    def __init__(self, derivation: Derivation, evaluator: Evaluator, conditions: Conditions, numeric: bool = False):
        self.derivation = derivation
        self.evaluator = evaluator
        self.conditions = conditions
        self.numeric = numeric
        mechanism = derivation.mechanism
        self.variables: tuple[sp.Symbol, ...] = tuple(v.symbol for v in mechanism.variables)
        self.parameters: dict[sp.Symbol, sp.Expr] = dict(mechanism.parameters)

    # -- names and values from outside ------------------------------------------------
    def symbol(self, name: str) -> sp.Symbol:
        """The sympy symbol of a variable or parameter by name (raises
        :class:`~gasing.errors.UnknownNameError`, a ``KeyError``, listing the names)."""
        for s in self.variables + tuple(self.parameters):
            if s.name == name:
                return s
        raise UnknownNameError(f"{self.derivation.mechanism.name}: unknown name {shorten(repr(name))}; {self.known_names()}")

    def known_names(self) -> str:
        """The variables and parameters, for a message."""
        out = "variables are " + ", ".join(v.name for v in self.variables)
        if self.parameters:
            out += "; parameters are " + ", ".join(p.name for p in self.parameters)
        return out

    def configuration(self, config: object) -> dict[sp.Symbol, float]:
        """``{symbol: float}`` from a configuration ``{name or symbol: value}``; values are
        numbers or strings of the safe expression language (``"pi/4"``), finite and at most
        :data:`gasing.values.VALUE_LIMIT` in magnitude."""
        if not isinstance(config, Mapping):
            raise ArgumentTypeError(
                f"configuration: expected a dict {{name: value}} of {', '.join(v.name for v in self.variables)}, "
                f"got {describe(config)}"
            )
        out = {}
        names = {v.name: v for v in self.variables}
        for k, v in config.items():
            if not isinstance(k, (str, sp.Symbol)):
                raise ArgumentTypeError(f"configuration: a name is a string or a sympy Symbol, got {describe(k)}")
            key = k.name if isinstance(k, sp.Symbol) else k
            if key in names:
                out[names[key]] = values.number(v, f"configuration {key}")
            elif key in {p.name for p in self.parameters}:
                if self.numeric:
                    raise ConfigurationError(f"configuration: parameter {key} was fixed by numeric=True")
                out[self.symbol(key)] = values.number(v, f"configuration {key}")
            else:
                raise UnknownNameError(f"configuration: unknown name {shorten(repr(key))}; {self.known_names()}")
        missing = [n for n in names if names[n] not in out]
        if missing:
            raise ConfigurationError(f"configuration: no value for {', '.join(missing)}")
        return out

    @staticmethod
    def text(config: Mapping[sp.Symbol, float]) -> str:
        """A checked configuration for a message: ``theta1=0.5, theta2=1``."""
        return ", ".join(f"{k.name}={v:.6g}" for k, v in config.items())

    def check_closure(self, config: Mapping[sp.Symbol, float], tol: float = tolerances.CLOSURE) -> None:
        """Raise :class:`~gasing.errors.ConfigurationError` if a loop closure is violated."""
        if not self.conditions.closures:
            return
        ev = self.evaluator
        vals = ev.generator_values(config)
        for label, c in self.derivation.closures:
            r = float(ev.function(("closure", label), c)(*vals))
            scale = max(1.0, sum(abs(float(x)) for x in c.coeffs()))
            if abs(r) > tol * scale:
                raise ConfigurationError(
                    f"configuration {self.text(config)} violates the closure {label!r} (residual {r:.3g})"
                )

    def leg_screws(self, config: object, closures: bool = True) -> tuple[dict[sp.Symbol, float], list[np.ndarray]]:
        """The checked configuration and the numeric screws of every leg there: on the loop
        closures (else :class:`~gasing.errors.ConfigurationError`), or with ``closures=False``
        at any joint values."""
        cfg = self.configuration(config)
        with floating_point(f"configuration {self.text(cfg)}"):
            if closures:
                self.check_closure(cfg)
            return cfg, self.evaluator.screws(cfg)

    # -- what the analysis answers ----------------------------------------------------
    def evaluate(self, config: object) -> dict[str, Any]:
        """The state of the mechanism at a configuration, numerically (SVD).

        Returns a dict: ``singular`` (bool), ``condition`` (the closed form's value),
        ``normalized`` (relative smallest singular value of the legs' dual spaces, in
        [0, 1], in scale-free coordinates: the same in metres and in millimetres, see
        :mod:`.numeric`), ``constraint`` (values of :attr:`Conditions.constraint <.conditions.Conditions.constraint>`),
        ``constraint_singular`` (bool: the legs' constraint wrenches are dependent),
        ``leg_singular`` (list of ``(leg, joints)`` whose own screws are dependent — a leg
        singularity, where the mechanism is singular too).
        """
        cfg = self.configuration(config)
        ev, cond = self.evaluator, self.conditions
        with floating_point(f"configuration {self.text(cfg)}"):
            self.check_closure(cfg)
            vals = ev.generator_values(cfg)
            conds = [float(ev.function(("conditions", i), c)(*vals)) for i, c in enumerate(cond.elements)]
            screws = ev.screws(cfg)
            legs = leg_singularities(self.derivation, screws)
            gap = relative_rank_gap(wrench_matrix(self.derivation, screws))
            cgap = constraint_gap(self.derivation, screws)
            constraint = [
                float(ev.function(("constraint", i), c)(*vals)) for i, c in enumerate(cond.constraint_elements)
            ]
        return {
            "singular": gap <= SINGULAR_TOL or bool(legs),
            "condition": conds[0] if cond.element is not None else None,
            "conditions": conds,
            "normalized": gap,
            "constraint": constraint,
            "constraint_singular": cgap is not None and cgap <= SINGULAR_TOL,
            "leg_singular": legs,
        }

    def is_singular(self, config: object, tol: float = SINGULAR_TOL) -> bool:
        """Whether the mechanism is singular at a configuration: the relative smallest singular
        value of the legs' dual spaces is at most ``tol``, or a leg is itself singular there —
        the rule of ``evaluate()["singular"]`` (at the default ``tol``) and of ``gasing check``."""
        tol = values.tolerance(tol)
        state = self.evaluate(config)
        return state["normalized"] <= tol or bool(state["leg_singular"])

    def uncontrollable_twist(self, config: object, tol: float = SINGULAR_TOL) -> Twist:
        """The twist that runs away at a singular configuration (see :func:`~.twist.twist_at`)."""
        tol = values.tolerance(tol)
        cfg, screws = self.leg_screws(config)
        with floating_point(f"configuration {self.text(cfg)}"):
            return twist_at(self.derivation, screws, self.text(cfg), tol=tol)

    def screws_at(self, config: object, closures: bool = True) -> dict[str, dict[str, np.ndarray]]:
        """Numeric joint screws of every leg: ``{leg: {joint: 6-vector}}``, at a configuration
        on the loop closures (else :class:`~gasing.errors.ConfigurationError`); with
        ``closures=False`` at any joint values, each leg an open chain (figures of a whole
        grid of configurations use this)."""
        _, screws = self.leg_screws(config, closures)
        d = self.derivation
        return {leg.name: {j: embed_screw(d, row) for j, row in zip(leg.names, s)} for leg, s in zip(d.legs, screws)}

    def _evaluator_of(self, which: str, free: tuple[sp.Symbol, ...]) -> Callable[..., Any]:
        """``fn(*variables, *free parameters)`` of the expression(s) ``which`` names, evaluated
        from the exact polynomials' tables (no generated code: no recursion limit, any size);
        a list for the stacked ones."""
        c = self.conditions
        sources: dict[str, Callable[[], Any]] = {
            "condition": lambda: c.condition_poly,
            "reduced": lambda: c.reduced_poly,
            "constraint": lambda: list(c.constraint_polys),
            "conditions": lambda: list(c.conditions_polys),
            "closure": lambda: [q for _, q in c.closure_polys],
        }
        if not isinstance(which, str) or which not in sources:
            c.expressions(which)  # raises the ConfigurationError naming the choices
        polys = sources[which]()
        names = [v.name for v in self.variables] + [p.name for p in free]

        def fn(*values: Any) -> Any:
            point = dict(zip(names, values))
            if isinstance(polys, list):
                return [q.evaluate(point) for q in polys]
            return polys.evaluate(point)

        return fn

    def lambdify(self, which: str = "condition") -> Callable[..., np.ndarray]:
        """A numpy-vectorised function ``f(*variables, **parameters)`` of the expression(s)
        ``which`` names (:meth:`Conditions.expressions`), defaults filled in."""
        free = tuple(self.derivation.ring.parameters)
        fn = self._evaluator_of(which, free)
        defaults = {p.name: float(self.parameters[p]) for p in free}
        names = [v.name for v in self.variables]
        stacked = which in ("constraint", "closure", "conditions")
        substituted = {p.name for p in self.parameters} - set(defaults)

        def f(*values: Any, **params: Any) -> np.ndarray:
            check_arrays(values + tuple(params.values()), f.__name__)  # "a" is no angle
            if len(values) != len(names):
                raise ArgumentTypeError(
                    f"{f.__name__}: expected {len(names)} configuration values ({', '.join(names)}), got {len(values)}"
                )
            unknown = set(params) - set(defaults)
            if unknown:
                fixed = sorted(unknown & substituted)
                hint = f" ({', '.join(fixed)} substituted by numeric=True)" if fixed else ""
                raise ArgumentTypeError(
                    f"{f.__name__}: unknown parameter(s) {shorten(', '.join(sorted(unknown)))}{hint}; "
                    f"free: {', '.join(defaults) or 'none'}"
                )
            p = {**defaults, **params}
            out = fn(*values, *(p[q.name] for q in free))
            if stacked:
                return np.stack(np.broadcast_arrays(*[np.asarray(o, dtype=float) for o in out]))
            return np.asarray(out, dtype=float) + 0.0 * np.asarray(values[0] if values else 0.0, dtype=float)

        f.__name__ = f"{self.derivation.mechanism.name}_{which}"
        f.__doc__ = f"{which} of {self.derivation.mechanism.name}: f({', '.join(names)}, **parameters)"
        return f
