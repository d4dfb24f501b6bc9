"""Where is the mechanism singular? Real roots of the closed form in one variable.

With every other variable fixed, the essential condition is a polynomial in one length,
or — through the half-angle substitution c = (1-t²)/(1+t²), s = 2t/(1+t²) — in
t = tan(θ/2) for an angle; its real roots are isolated with numpy. A mechanism with
loop closures (the four-bar) leaves one more variable free per closure: the condition
and the closure are solved together by eliminating the free variable with a resultant.
Every root returned is checked against the numeric rank test (SVD of the legs' dual
spaces); what fails is not hidden but reported beside the result (:class:`Roots`).
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from typing import Any

import numpy as np
import sympy as sp

from .. import tolerances, values
from ..algebra.ring import Poly, TrigRing
from ..errors import ArgumentTypeError, ConfigurationError
from ..text import describe
from .conditions import Conditions
from .derive import Derivation
from .diagnosis import Diagnosis
from .factors import generator_kinds, univariate_in
from .numeric import real_roots, wrap_angle

__all__ = ["Roots", "Solver", "fixed_values"]

#: A candidate root is kept when the relative rank gap of the legs' duals there is at most
#: this (see :mod:`gasing.tolerances`).
ACCEPT_GAP = tolerances.ACCEPT_GAP
#: Two roots closer than this in every variable are one (a double root found twice).
SAME_ROOT = tolerances.SAME_ROOT


class Roots(list):
    """The singular configurations :meth:`Solver.solve` found (a list, as before), with what it
    dropped beside them.

    Attributes
    ----------
    candidates : list of dict
        Every real root of the closed form (with the closures) before the rank check.
    rejected : list of (dict, str)
        The candidates that were dropped, each with the reason: the rank test's gap above
        :data:`~gasing.tolerances.ACCEPT_GAP`, or a configuration off the closures.
    """

    def __init__(self, accepted: Iterable[dict] = (), candidates: Iterable[dict] = (), rejected: Iterable[tuple[dict, str]] = ()):
        super().__init__(accepted)
        self.candidates = list(candidates)
        self.rejected = list(rejected)

    # equal to another Roots with the same candidates and rejections, never to a plain list
    # (a subclass's __eq__ is tried first, on either side of ==)
    def __eq__(self, other: object) -> bool:
        return (isinstance(other, Roots) and list(self) == list(other) and self.candidates == other.candidates
                and self.rejected == other.rejected)

    def __ne__(self, other: object) -> bool:
        return not self == other

    __hash__ = None  # mutable, like a list


def fixed_values(fixed: object, what: str) -> dict[Any, float] | None:
    """Fixed values for solve/assemble: numbers or expression strings, checked like a
    configuration's (names are checked by the solver)."""
    if fixed is None:
        return None
    if not isinstance(fixed, Mapping):
        raise ArgumentTypeError(f"{what}: expected a dict {{name: value}}, got {describe(fixed)}")
    return {k: values.number(v, f"{what} {k.name if isinstance(k, sp.Symbol) else k}") for k, v in fixed.items()}


class Solver:
    """Singular configurations along one variable, and assembly modes, of one derivation."""

    def __init__(self, derivation: Derivation, conditions: Conditions, diagnosis: Diagnosis):
        self.derivation = derivation
        self.conditions = conditions
        self.diagnosis = diagnosis
        self.variables = diagnosis.variables
        self.kinds = {v.symbol: v.kind for v in derivation.mechanism.variables}

    def _symbols(self, fixed: Mapping, unknown: str) -> dict[sp.Symbol, float]:
        """``{symbol: value}`` of fixed values by name; ``unknown`` the message for a
        name that is none (``{!r}`` is the name)."""
        out = {}
        for k, v in fixed.items():
            try:
                out[self.diagnosis.symbol(k if isinstance(k, str) else k.name)] = float(v)
            except KeyError:
                raise ConfigurationError(unknown.format(k)) from None
        return out

    def _target(self, variable: str | sp.Symbol) -> sp.Symbol:
        return self.diagnosis.symbol(variable) if isinstance(variable, str) else variable

    def solve(self, variable: str | sp.Symbol, fixed: Mapping | None = None) -> Roots:
        """Singular configurations along ``variable`` with the other variables fixed.

        ``fixed`` gives the other configuration variables (all of them, less one per loop
        closure), and optionally free parameters. Returns :class:`Roots`: full
        configurations ``{name: float}`` sorted by ``variable``, each singular by the
        numeric rank test, with ``.candidates`` and ``.rejected`` beside them.
        """
        fixed = fixed_values(fixed, "solve: fixed") or {}
        target = self._target(variable)
        if target not in self.variables:
            raise ConfigurationError(f"solve: {target} is not a configuration variable")
        fixed_syms = self._symbols(fixed, "solve: unknown name {!r} in fixed")
        d = self.derivation
        free = [v for v in self.variables if v not in fixed_syms and v != target]
        closures = [c for _, c in d.closures]
        if len(free) != len(closures):
            need = len(self.variables) - 1 - len(closures)
            raise ConfigurationError(
                f"solve: fix {need} of the other variables "
                f"({', '.join(v.name for v in self.variables if v != target)}); "
                f"{len(fixed_syms)} given"
            )
        gens = generator_values(d.ring, self.diagnosis.parameters, fixed_syms)
        condition = self.conditions.single()
        base = {k.name: v for k, v in fixed_syms.items()}
        if not closures:
            candidates = [{**base, target.name: float(r)} for r in univariate_in(d.ring, condition, target, gens)]
        elif len(closures) == 1:
            candidates = self._with_closure(condition, closures[0], target, free[0], base, gens)
        else:
            raise ConfigurationError("solve: more than one loop closure is not supported yet")
        return self._checked(candidates, target)

    def _checked(self, candidates: list[dict[str, float]], target: sp.Symbol) -> Roots:
        """The candidates that pass the rank test, sorted and de-duplicated, as :class:`Roots`
        (a candidate off the closures is rejected with the ``ConfigurationError``'s message)."""
        angles = {v.name for v, kind in self.kinds.items() if kind == "angle"}
        wrapped, out, rejected = [], [], []
        for cfg in candidates:
            cfg = {k: (float(wrap_angle(v)) if k in angles else v) for k, v in cfg.items()}
            wrapped.append(cfg)
            try:
                ev = self.diagnosis.evaluate(cfg)
            except ConfigurationError as err:
                rejected.append((cfg, f"{type(err).__name__}: {err}"))
                continue
            if ev["normalized"] <= ACCEPT_GAP:
                out.append(cfg)
            else:
                rejected.append((cfg, f"rank test: relative gap {ev['normalized']:.3g} > {ACCEPT_GAP:g}"))
        out.sort(key=lambda c: c[target.name])
        unique: list[dict[str, float]] = []
        for c in out:
            if not any(all(abs(c[k] - u[k]) < SAME_ROOT for k in c) for u in unique):
                unique.append(c)
        return Roots(unique, wrapped, rejected)

    def _with_closure(self, condition: Poly, closure: Poly, target: sp.Symbol, other: sp.Symbol,
                      base: dict[str, float], gens: dict[int, float]) -> list[dict[str, float]]:
        """Solve {condition = 0, closure = 0} for (target, other) by a resultant."""
        ring = self.derivation.ring
        t1, t2 = sp.Symbol("_t1"), sp.Symbol("_t2")
        f = bivariate(ring, condition, target, other, gens, t1, t2)
        g = bivariate(ring, closure, target, other, gens, t1, t2)
        res = sp.Poly(sp.resultant(f, g, t2), t1)
        out = []
        for r1 in real_poly_roots(res):
            v1 = 2 * np.arctan(r1) if self.kinds[target] == "angle" else r1
            # the other variable: common real roots of f(r1, t2) and g(r1, t2)
            for r2 in real_poly_roots(sp.Poly(f.subs(t1, r1), t2)):
                if abs(complex(g.subs({t1: r1, t2: r2}))) > tolerances.COMMON_ROOT_RESIDUAL * max(1.0, float(sum(abs(c) for c in sp.Poly(g.subs(t1, r1), t2).coeffs()))):
                    continue
                v2 = 2 * np.arctan(r2) if self.kinds[other] == "angle" else r2
                out.append({**base, target.name: float(v1), other.name: float(v2)})
        return out

    def solve_exact(self, variable: str | sp.Symbol) -> tuple[list[sp.Expr], sp.Expr]:
        """Closed-form singular values of a prismatic variable, as sympy expressions.

        The essential condition is a polynomial in each length variable; up to degree 2
        gasing gives its roots in closed form in the other variables (and the parameters). For the
        5-dof manipulator it is *linear* in d3, so the singular set is the graph
        ``d3 = -B/A`` over the four angles, and where A = B = 0 (Fig. 4a: all angles zero)
        every d3 is singular. Returns ``(roots, leading)``: the list of roots and the
        leading coefficient, whose zero set is where the degree drops.
        """
        target = self._target(variable)
        if self.kinds.get(target) != "length":
            raise ConfigurationError(
                f"solve_exact: {target} is not a length variable (angles: use solve() for numeric roots)"
            )
        ring = self.derivation.ring
        x = ring.gen[target]
        p = self.conditions.single()
        degree = p.degree(x)
        if degree < 1:
            raise ConfigurationError(f"solve_exact: the condition does not depend on {target}")
        if degree > 2:
            raise ConfigurationError(f"solve_exact: degree {degree} in {target}; use solve() for numeric roots")
        coeffs = [ring.to_expr(p.coeff_wrt(x, k)) for k in range(degree, -1, -1)]
        if degree == 1:
            a, b = coeffs
            return [-b / a], a
        a, b, c = coeffs
        disc = sp.sqrt(b**2 - 4 * a * c)
        return [(-b - disc) / (2 * a), (-b + disc) / (2 * a)], a

    def assemble(self, fixed: object) -> list[dict[str, float]]:
        """Configurations that satisfy the loop closures, the variables in ``fixed`` fixed.

        With one closure and one free variable the closure is a polynomial in that variable
        (its half-angle tangent for an angle) whose real roots are the assembly modes; with
        several, a damped Newton iteration from deterministic starts finds the assembly modes
        it reaches (not guaranteed to be all of them). A mechanism without closures needs
        every variable fixed and returns that configuration.
        """
        fixed_syms = self._symbols(dict(fixed_values(fixed, "assemble") or {}), "assemble: unknown name {!r}")
        closures = [c for _, c in self.derivation.closures]
        free = [v for v in self.variables if v not in fixed_syms]
        if len(free) != len(closures):
            raise ConfigurationError(
                f"assemble: {len(closures)} loop closure(s) determine {len(closures)} variable(s); "
                f"{len(free)} left free ({', '.join(v.name for v in free) or 'none'})"
            )
        base = {k.name: v for k, v in fixed_syms.items()}
        if not closures:
            return [base]
        if len(closures) > 1:
            return self._assemble_newton(fixed_syms, free)
        ring = self.derivation.ring
        gens = generator_values(ring, self.diagnosis.parameters, fixed_syms)
        return [{**base, free[0].name: float(r)} for r in univariate_in(ring, closures[0], free[0], gens)]

    def _assemble_newton(self, fixed_syms: dict[sp.Symbol, float], free: list[sp.Symbol],
                         starts: int = 48, seed: int = 1) -> list[dict[str, float]]:
        """Several closures: damped Newton from deterministic starts; distinct converged roots."""
        residual, jacobian = closure_functions(self.conditions.closures, self.diagnosis.parameters, fixed_syms, free)
        angle = [self.kinds[v] == "angle" for v in free]
        rng = np.random.default_rng(seed)
        found: list[np.ndarray] = []
        for _ in range(starts):
            x = np.array([rng.uniform(-np.pi, np.pi) if a else rng.uniform(0.2, 3.0) for a in angle])
            x = damped_newton(residual, jacobian, x)
            if np.max(np.abs(residual(x))) > tolerances.NEWTON_ACCEPT:
                continue
            x = np.array([wrap_angle(xi) if a else xi for xi, a in zip(x, angle)])
            if not any(same_point(x, y, angle) for y in found):
                found.append(x)
        base = {k.name: v for k, v in fixed_syms.items()}
        out = [{**base, **{v.name: float(xi) for v, xi in zip(free, x)}} for x in found]
        return sorted(out, key=lambda c: tuple(c[v.name] for v in free))


Vector = Callable[[np.ndarray], np.ndarray]


def closure_functions(closures: Iterable[tuple[str, sp.Expr]], parameters: Mapping[sp.Symbol, sp.Expr],
                      fixed: Mapping[sp.Symbol, float], free: list[sp.Symbol]) -> tuple[Vector, Vector]:
    """The closures' residual and Jacobian in the free variables, numpy functions of a vector;
    each closure divided by the size of its coefficients (as ``check_closure`` measures it),
    so that Newton's absolute thresholds mean the same in metres and in millimetres."""
    subs = {**fixed, **{p: v for p, v in parameters.items() if p not in fixed}}
    exprs = []
    for _, e in closures:
        e = sp.expand(e.subs(subs))
        size = sum(abs(float(c)) for c in e.as_coefficients_dict().values())
        exprs.append(e / max(1.0, size))
    f = sp.lambdify(free, exprs, "numpy")
    J = sp.lambdify(free, [[sp.diff(e, v) for v in free] for e in exprs], "numpy")
    return (lambda x: np.array(f(*x), dtype=float)), (lambda x: np.array(J(*x), dtype=float))


def damped_newton(residual: Vector, jacobian: Vector, x: np.ndarray, steps: int = 60) -> np.ndarray:
    """Newton's iteration from ``x``, least-squares steps capped at length 1 in every component."""
    for _ in range(steps):
        r = residual(x)
        if np.max(np.abs(r)) < tolerances.NEWTON_CONVERGED:
            break
        try:
            step = np.linalg.lstsq(jacobian(x), -r, rcond=None)[0]
        except np.linalg.LinAlgError:
            break
        x = x + step * min(1.0, 1.0 / max(tolerances.NEWTON_STEP_FLOOR, np.max(np.abs(step))))
    return x


def same_point(x: np.ndarray, y: np.ndarray, angle: list[bool], tol: float = tolerances.SAME_POINT) -> bool:
    """Whether two solutions agree in every variable (angles modulo 2π), relatively."""
    for a, b, is_angle in zip(x, y, angle):
        d = abs(wrap_angle(a - b)) if is_angle else abs(a - b)
        if d > tol * max(1.0, abs(a)):
            return False
    return True


def generator_values(ring: TrigRing, parameters: Mapping[sp.Symbol, sp.Expr],
                     fixed: Mapping[sp.Symbol, float]) -> dict[int, float]:
    """Generator index -> float for the fixed variables, parameters, radicals and constant angles."""
    values = {p: float(fixed.get(p, parameters[p])) for p in ring.parameters}
    values.update({v: float(x) for v, x in fixed.items() if v not in values})
    return {i: float(x) for i, x in ring.float_values(values).items()}


#: Digits the resultant's roots are rounded to before duplicates are merged (SAME_ROOT, 1e-9,
#: is well above the rounding).
ROOT_DIGITS = 12


def real_poly_roots(poly: sp.Poly) -> list[float]:
    """The real roots of a univariate sympy polynomial, numerically, rounded and distinct."""
    real = real_roots([float(c) for c in poly.all_coeffs()], tolerances.RESULTANT_ROOT_IMAG)
    return sorted(set(np.round(real, ROOT_DIGITS)))


def bivariate(ring: TrigRing, p: Poly, a: sp.Symbol, b: sp.Symbol, values: Mapping[int, float],
              ta: sp.Symbol, tb: sp.Symbol) -> sp.Expr:
    """``p`` as a sympy expression in (ta, tb): half-angle tangents for angles."""
    kinds = generator_kinds(ring)
    ia, ib = ring.positions(a), ring.positions(b)
    deg = {}
    for idx in (ia, ib):
        if len(idx) == 2:
            deg[idx[0]] = max((m[idx[0]] + m[idx[1]] for m in p.itermonoms()), default=0)
    expr = 0
    for monom, coeff in p.iterterms():
        term = sp.Rational(int(coeff.numerator), int(coeff.denominator))
        for i, e in enumerate(monom):
            if e and i not in ia and i not in ib:
                v = values[i]
                term *= (sp.nsimplify(v) if kinds[i][0] in ("param", "radical") else sp.Rational(v)) ** e
        for idx, t in ((ia, ta), (ib, tb)):
            if len(idx) == 1:
                term *= t ** monom[idx[0]]
            else:
                ec, es = monom[idx[0]], monom[idx[1]]
                term *= (1 - t**2) ** ec * (2 * t) ** es * (1 + t**2) ** (deg[idx[0]] - ec - es)
        expr += term
    return sp.expand(expr)
