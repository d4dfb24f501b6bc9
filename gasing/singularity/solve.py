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

from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp

from .. import tolerances
from ..errors import ConfigurationError, DegenerateLegError
from .factors import generator_kinds, univariate_in

if TYPE_CHECKING:
    from .analysis import Analysis

__all__ = ["Roots", "solve", "solve_exact", "assemble"]

#: A candidate root is kept when the relative rank gap of the legs' duals there is at most
#: this (see :mod:`gasing.tolerances`).
ACCEPT_GAP = tolerances.ACCEPT_GAP
#: Two roots closer than this in every variable are one (a double root found twice).
SAME_ROOT = tolerances.SAME_ROOT


class Roots(list):
    """The singular configurations :func:`solve` found (a list, as before), with what it
    dropped beside them.

    Attributes
    ----------
    candidates : list of dict
        Every real root of the closed form (with the closures) before the rank check.
    rejected : list of (dict, str)
        The candidates that were dropped, each with the reason: the rank test's gap, a leg
        singular there, or a configuration off the closures.
    """

    def __init__(self, accepted: Iterable[dict] = (), candidates: Iterable[dict] = (), rejected: Iterable[tuple[dict, str]] = ()):
        super().__init__(accepted)
        self.candidates = list(candidates)
        self.rejected = list(rejected)

def _index(ring, var):
    kinds = generator_kinds(ring)
    return [i for i, k in kinds.items() if k[1] == var]


def _fixed_generators(analysis, fixed):
    """Generator index -> float for the fixed variables, parameters and radicals."""
    ring = analysis.derivation.ring
    kinds = generator_kinds(ring)
    out = {}
    for i, (kind, sym) in kinds.items():
        if kind == "radical":
            out[i] = float(np.sqrt(sym))
        elif kind == "param":
            out[i] = float(fixed.get(sym, analysis.parameters[sym]))
        elif sym in fixed:
            v = float(fixed[sym])
            pair = _index(ring, sym)
            if kind == "angle":
                out[pair[0]], out[pair[1]] = np.cos(v), np.sin(v)
            else:
                out[i] = v
    return out


def solve(analysis: Analysis, variable: str | sp.Symbol, fixed: Mapping | None = None) -> Roots:
    """Singular configurations along ``variable`` with the other variables fixed.

    Parameters
    ----------
    variable : str or sympy.Symbol
    fixed : dict
        Values of the other configuration variables (all of them, less one per loop
        closure), and optionally of free parameters.

    Returns
    -------
    Roots
        A list of full configurations ``{name: float}`` sorted by ``variable``, each
        singular by the numeric rank test; ``.candidates`` are all the roots found before
        that test and ``.rejected`` the ones it dropped, with the reason.
    """
    fixed = dict(fixed or {})
    target = analysis.symbol(variable) if isinstance(variable, str) else variable
    if target not in analysis.variables:
        raise ConfigurationError(f"solve: {target} is not a configuration variable")
    fixed_syms = {}
    for k, v in fixed.items():
        try:
            fixed_syms[analysis.symbol(k if isinstance(k, str) else k.name)] = float(v)
        except KeyError:
            raise ConfigurationError(f"solve: unknown name {k!r} in fixed") from None
    d = analysis.derivation
    ring = d.ring
    free = [v for v in analysis.variables if v not in fixed_syms and v != target]
    closures = [c for _, c in d.closures]
    if len(free) != len(closures):
        need = len(analysis.variables) - 1 - len(closures)
        raise ConfigurationError(
            f"solve: fix {need} of the other variables "
            f"({', '.join(v.name for v in analysis.variables if v != target)}); "
            f"{len(fixed_syms)} given"
        )
    values = _fixed_generators(analysis, fixed_syms)
    condition = analysis.condition_element
    candidates = []
    if not closures:
        for r in univariate_in(ring, condition, target, values):
            candidates.append({**{k.name: v for k, v in fixed_syms.items()}, target.name: float(r)})
    elif len(closures) == 1:
        candidates = _solve_with_closure(analysis, condition, closures[0], target, free[0], fixed_syms, values)
    else:
        raise ConfigurationError("solve: more than one loop closure is not supported yet")
    return _checked(analysis, candidates, target)


def _checked(analysis, candidates, target):
    """The candidates that pass the rank test, sorted and de-duplicated, as :class:`Roots`."""
    angles = _angles(analysis)
    wrapped, out, rejected = [], [], []
    for cfg in candidates:
        cfg = {k: (float(np.angle(np.exp(1j * v))) if analysis.symbol(k) in angles else v) for k, v in cfg.items()}
        wrapped.append(cfg)
        try:
            ev = analysis.evaluate(cfg)
        except (DegenerateLegError, ConfigurationError) as err:
            rejected.append((cfg, f"{type(err).__name__}: {err}"))
            continue
        if ev["normalized"] <= ACCEPT_GAP:
            out.append(cfg)
        else:
            rejected.append((cfg, f"rank test: relative gap {ev['normalized']:.3g} > {ACCEPT_GAP:g}"))
    out.sort(key=lambda c: c[target.name])
    unique = []
    for c in out:
        if not any(all(abs(c[k] - u[k]) < SAME_ROOT for k in c) for u in unique):
            unique.append(c)
    return Roots(unique, wrapped, rejected)


def _angles(analysis):
    return {v.symbol for v in analysis.mechanism.variables if v.kind == "angle"}


def _solve_with_closure(analysis, condition, closure, target, other, fixed_syms, values):
    """Solve {condition = 0, closure = 0} for (target, other) by a resultant."""
    ring = analysis.derivation.ring
    t1, t2 = sp.Symbol("_t1"), sp.Symbol("_t2")
    f = _bivariate(ring, condition, target, other, values, t1, t2)
    g = _bivariate(ring, closure, target, other, values, t1, t2)
    res = sp.Poly(sp.resultant(f, g, t2), t1)
    roots1 = _real_poly_roots(res)
    out = []
    is_angle = {v.symbol: v.kind == "angle" for v in analysis.mechanism.variables}
    for r1 in roots1:
        v1 = 2 * np.arctan(r1) if is_angle[target] else r1
        # the other variable: common real roots of f(r1, t2) and g(r1, t2)
        fr = sp.Poly(f.subs(t1, r1), t2)
        for r2 in _real_poly_roots(fr):
            if abs(complex(g.subs({t1: r1, t2: r2}))) > tolerances.COMMON_ROOT_RESIDUAL * max(1.0, float(sum(abs(c) for c in sp.Poly(g.subs(t1, r1), t2).coeffs()))):
                continue
            v2 = 2 * np.arctan(r2) if is_angle[other] else r2
            out.append({**{k.name: v for k, v in fixed_syms.items()}, target.name: float(v1), other.name: float(v2)})
    return out


def _real_poly_roots(poly):
    coeffs = [float(c) for c in poly.all_coeffs()]
    if len(coeffs) <= 1:
        return []
    c = np.trim_zeros(np.array(coeffs), "f")
    if c.size <= 1:
        return []
    roots = np.roots(c / np.max(np.abs(c)))
    real = roots[np.abs(roots.imag) < tolerances.RESULTANT_ROOT_IMAG * np.maximum(1, np.abs(roots))].real
    return sorted(set(np.round(real, 12)))


def _bivariate(ring, p, a, b, values, ta, tb):
    """``p`` as a sympy expression in (ta, tb): half-angle tangents for angles."""
    kinds = generator_kinds(ring)
    ia, ib = _index(ring, a), _index(ring, b)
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


def solve_exact(analysis: Analysis, variable: str | sp.Symbol) -> tuple[list[sp.Expr], sp.Expr]:
    """Closed-form singular values of a prismatic variable, as sympy expressions.

    The essential condition is a polynomial in each length variable; up to degree 2
    gasing gives its roots in closed form in the other variables (and the parameters). For the
    5-dof manipulator it is *linear* in d3, so the singular set is the graph
    ``d3 = -B/A`` over the four angles, and where A = B = 0 (Fig. 4a: all angles zero)
    every d3 is singular. Returns ``(roots, leading)``: the list of roots and the
    leading coefficient, whose zero set is where the degree drops.
    """
    target = analysis.symbol(variable) if isinstance(variable, str) else variable
    kinds = {v.symbol: v.kind for v in analysis.mechanism.variables}
    if kinds.get(target) != "length":
        raise ConfigurationError(
            f"solve_exact: {target} is not a length variable (angles: use solve() for numeric roots)"
        )
    ring = analysis.derivation.ring
    x = ring.gen[target]
    p = analysis.condition_element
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


def assemble(analysis: Analysis, fixed: Mapping) -> list[dict[str, float]]:
    """Configurations that satisfy the loop closures, the variables in ``fixed`` fixed.

    With one closure and one free variable the closure is a polynomial in that variable
    (its half-angle tangent for an angle) whose real roots are the assembly modes; with
    several, a damped Newton iteration from deterministic starts finds the assembly modes
    it reaches (not guaranteed to be all of them). A mechanism without closures needs
    every variable fixed and returns that configuration.
    """
    fixed_syms = {}
    for k, v in dict(fixed).items():
        try:
            fixed_syms[analysis.symbol(k if isinstance(k, str) else k.name)] = float(v)
        except KeyError:
            raise ConfigurationError(f"assemble: unknown name {k!r}") from None
    closures = [c for _, c in analysis.derivation.closures]
    free = [v for v in analysis.variables if v not in fixed_syms]
    if len(free) != len(closures):
        raise ConfigurationError(
            f"assemble: {len(closures)} loop closure(s) determine {len(closures)} variable(s); "
            f"{len(free)} left free ({', '.join(v.name for v in free) or 'none'})"
        )
    base = {k.name: v for k, v in fixed_syms.items()}
    if not closures:
        return [base]
    if len(closures) > 1:
        return _assemble_newton(analysis, fixed_syms, free)
    ring = analysis.derivation.ring
    values = _fixed_generators(analysis, fixed_syms)
    out = []
    for r in univariate_in(ring, closures[0], free[0], values):
        out.append({**base, free[0].name: float(r)})
    return out


def _assemble_newton(analysis, fixed_syms, free, starts=48, seed=1):
    """Several closures: damped Newton from deterministic starts; distinct converged roots."""
    exprs = [c for _, c in analysis.closures]
    subs = {**fixed_syms, **{p: v for p, v in analysis.parameters.items() if p not in fixed_syms}}
    exprs = [e.subs(subs) for e in exprs]
    jac = [[sp.diff(e, v) for v in free] for e in exprs]
    f = sp.lambdify(free, exprs, "numpy")
    J = sp.lambdify(free, jac, "numpy")
    kinds = {v.symbol: v.kind for v in analysis.mechanism.variables}
    rng = np.random.default_rng(seed)
    found = []
    for _ in range(starts):
        x = np.array([rng.uniform(-np.pi, np.pi) if kinds[v] == "angle" else rng.uniform(0.2, 3.0) for v in free])
        for _ in range(60):
            r = np.array(f(*x), dtype=float)
            if np.max(np.abs(r)) < tolerances.NEWTON_CONVERGED:
                break
            try:
                step = np.linalg.lstsq(np.array(J(*x), dtype=float), -r, rcond=None)[0]
            except np.linalg.LinAlgError:
                break
            x = x + step * min(1.0, 1.0 / max(tolerances.NEWTON_STEP_FLOOR, np.max(np.abs(step))))
        if np.max(np.abs(np.array(f(*x), dtype=float))) > tolerances.NEWTON_ACCEPT:
            continue
        x = np.array([np.angle(np.exp(1j * xi)) if kinds[v] == "angle" else xi for xi, v in zip(x, free)])
        if not any(_same(x, y, free, kinds) for y in found):
            found.append(x)
    base = {k.name: v for k, v in fixed_syms.items()}
    out = [{**base, **{v.name: float(xi) for v, xi in zip(free, x)}} for x in found]
    return sorted(out, key=lambda c: tuple(c[v.name] for v in free))


def _same(x, y, free, kinds, tol=tolerances.SAME_POINT):
    for a, b, v in zip(x, y, free):
        d = abs(np.angle(np.exp(1j * (a - b)))) if kinds[v] == "angle" else abs(a - b)
        if d > tol * max(1.0, abs(a)):
            return False
    return True
