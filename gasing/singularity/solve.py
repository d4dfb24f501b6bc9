"""Where is the mechanism singular? Real roots of the closed form in one variable.

With every other variable fixed, the essential condition is an exact polynomial in one
length, or — through the half-angle substitution c = (1-t²)/(1+t²), s = 2t/(1+t²) — in
t = tan(θ/2) for an angle (:meth:`~gasing.algebra.trigpoly.TrigPoly.univariate`). The fixed
values are made exact first: a length or a parameter is the binary number its double is
(an irrational default such as √2 its nearest double), an angle the rational point of the
unit circle whose half-angle tangent is the double tan(θ/2) (within a few ulps of the angle).
Radicals (√3 of a layout) are eliminated by resultants, and the roots of the conjugates that
this adds are dropped by evaluating the polynomial with its radicals in ball arithmetic.
The real roots are then isolated rigorously by FLINT (``complex_roots`` of the square-free
factors: disjoint enclosures, real roots with an imaginary part exactly zero), refined until
each enclosure is at most :data:`ROOT_WIDTH` · max(1, abs(x)) wide; θ = π is a root exactly when
the degree in t drops. No tolerance on digits, no ``nsimplify``.

A mechanism with loop closures (the four-bar) leaves one more variable free per closure:
the condition and the closure are solved together by resultants in flint (eliminating each
variable in turn), and the pairs of real roots on which both polynomials' ball enclosures
contain 0 are kept. Every root returned is checked against the numeric rank test (SVD of the
legs' dual spaces); what fails is not hidden but reported beside the result (:class:`Roots`),
and :attr:`Roots.enclosures` gives the enclosure of each accepted root.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from typing import Any

import flint
import numpy as np
import sympy as sp

from .. import tolerances, values
from ..algebra.ring import TrigRing
from ..algebra.trigpoly import TrigPoly, exact_rational
from ..errors import ArgumentTypeError, ConfigurationError
from ..text import describe
from .conditions import Conditions
from .derive import Derivation
from .diagnosis import Diagnosis
from .numeric import wrap_angle

__all__ = ["Roots", "Solver", "fixed_values", "real_root_enclosures", "roots_of", "ROOT_WIDTH"]

#: Every root :meth:`Solver.solve` returns is enclosed in an interval of at most this width
#: times max(1, abs(root)) (radians for an angle).
ROOT_WIDTH = 1e-12
#: Working precisions (bits) tried in turn until every enclosure is narrow enough.
PRECISIONS = (64, 128, 256, 512, 1024, 4096)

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

    def __init__(self, accepted: Iterable[dict] = (), candidates: Iterable[dict] = (), rejected: Iterable[tuple[dict, str]] = (),
                 enclosures: Iterable[dict] = ()):
        super().__init__(accepted)
        self.candidates = list(candidates)
        self.rejected = list(rejected)
        #: for each accepted root, ``{name: (lo, hi)}`` of the solved variables: an interval
        #: that contains the exact root (of the polynomial at the exact fixed values), at most
        #: ROOT_WIDTH · max(1, abs(x)) wide
        self.enclosures = list(enclosures)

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
        exact = exact_values(d.ring, self.diagnosis.parameters, fixed_syms)
        condition = self.conditions.single().frozen().fix(exact)
        base = {k.name: v for k, v in fixed_syms.items()}
        if not closures:
            found = [({target.name: r}) for r in roots_of(condition, target.name, self.kinds[target])]
        elif len(closures) == 1:
            found = self._with_closure(condition, closures[0].frozen().fix(exact), target, free[0])
        else:
            raise ConfigurationError("solve: more than one loop closure is not supported yet")
        candidates = [{**base, **{k: _midpoint(b) for k, b in f.items()}} for f in found]
        boxes = [{k: (float(b.lower()), float(b.upper())) for k, b in f.items()} for f in found]
        return self._checked(candidates, target, boxes)

    def _checked(self, candidates: list[dict[str, float]], target: sp.Symbol,
                 boxes: list[dict[str, tuple[float, float]]] | None = None) -> Roots:
        """The candidates that pass the rank test, sorted and de-duplicated, as :class:`Roots`
        (a candidate off the closures is rejected with the ``ConfigurationError``'s message);
        ``boxes`` the enclosures of the candidates' solved variables."""
        angles = {v.name for v, kind in self.kinds.items() if kind == "angle"}
        wrapped, out, rejected = [], [], []
        box_of: dict[int, dict[str, tuple[float, float]]] = {}
        for n, cfg in enumerate(candidates):
            cfg = {k: (float(wrap_angle(v)) if k in angles else v) for k, v in cfg.items()}
            wrapped.append(cfg)
            try:
                ev = self.diagnosis.evaluate(cfg)
            except ConfigurationError as err:
                rejected.append((cfg, f"{type(err).__name__}: {err}"))
                continue
            if ev["normalized"] <= ACCEPT_GAP:
                out.append(cfg)
                if boxes is not None:
                    box_of[id(cfg)] = boxes[n]
            else:
                rejected.append((cfg, f"rank test: relative gap {ev['normalized']:.3g} > {ACCEPT_GAP:g}"))
        out.sort(key=lambda c: c[target.name])
        unique: list[dict[str, float]] = []
        for c in out:
            if not any(all(abs(c[k] - u[k]) < SAME_ROOT for k in c) for u in unique):
                unique.append(c)
        return Roots(unique, wrapped, rejected, [box_of[id(c)] for c in unique if id(c) in box_of])

    def _with_closure(self, condition: TrigPoly, closure: TrigPoly, target: sp.Symbol,
                      other: sp.Symbol) -> list[dict[str, flint.arb]]:
        """Solve {condition = 0, closure = 0} for (target, other), both exact in those two
        variables: the real roots of the resultants eliminating each in turn, paired where
        both polynomials' ball enclosures contain 0."""
        names = (target.name, other.name)
        kinds = (self.kinds[target], self.kinds[other])
        f, g = (_bivariate(p.numbers_fixed().without_radicals(), names) for p in (condition, closure))
        ctx = f.context()
        pairs: list[tuple[flint.arb, flint.arb]] = []
        for prec in PRECISIONS:
            firsts = _resultant_roots(f, g, ctx.names()[1], prec)
            seconds = _resultant_roots(f, g, ctx.names()[0], prec)
            pairs = []
            for r1 in firsts:
                for r2 in seconds:
                    if all(_arb_eval2(h, r1, r2).contains(0) for h in (f, g)) and _arb_contains_zero(
                            condition, names, kinds, (r1, r2)) and _arb_contains_zero(closure, names, kinds, (r1, r2)):
                        pairs.append((r1, r2))
            if all(_narrow(r) for pair in pairs for r in pair):
                break
        return [{n: _from_half_angle(r, k) for n, r, k in zip(names, pair, kinds)} for pair in pairs]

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
        exact = exact_values(self.derivation.ring, self.diagnosis.parameters, fixed_syms)
        closure = closures[0].frozen().fix(exact)
        return [{**base, free[0].name: _midpoint(r)} for r in roots_of(closure, free[0].name, self.kinds[free[0]])]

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


def exact_values(ring: TrigRing, parameters: Mapping[sp.Symbol, sp.Expr],
                 fixed: Mapping[sp.Symbol, float]) -> dict[str, Any]:
    """Name -> exact value for the fixed variables and the ring's parameters: rationals stay
    exact, a double is the binary number it is (an irrational parameter its nearest double);
    an angle stays a float (:meth:`~gasing.algebra.trigpoly.TrigPoly.fix` takes its rational
    circle point)."""
    out: dict[str, Any] = {}
    for p in ring.parameters:
        v = fixed.get(p, parameters.get(p))
        out[p.name] = _exact(v)
    for v, x in fixed.items():
        if v.name not in out:
            out[v.name] = x if v in ring.angles else _exact(x)
    return out


def _exact(v: Any) -> flint.fmpq:
    """A value as an exact rational (a sympy Rational exactly, anything else through its double)."""
    if isinstance(v, sp.Basic) and v.is_Rational:
        return exact_rational(v)
    return exact_rational(float(v))


def _narrow(r: flint.arb) -> bool:
    """An enclosure at most ROOT_WIDTH · max(1, |mid|) wide (in the solved coordinate)."""
    return float(r.rad()) * 2 <= ROOT_WIDTH * max(1.0, abs(float(r.mid())))


def _midpoint(b: flint.arb) -> float:
    return float(b.mid())


def real_root_enclosures(poly: flint.fmpq_poly, prec: int = 64) -> list[flint.arb]:
    """The real roots of an exact univariate, each once, as disjoint ``arb`` enclosures
    (ascending), at the working precision ``prec`` (bits): FLINT's ``complex_roots`` of each
    square-free factor — real roots come with an imaginary part exactly zero. The zero
    polynomial has no isolated roots (``[]``)."""
    if poly.is_zero() or poly.degree() < 1:
        return []
    old = flint.ctx.prec
    try:
        flint.ctx.prec = prec
        out = []
        for factor, _ in poly.factor_squarefree()[1]:
            if factor.degree() < 1:
                continue
            found: list[Any] = list(factor.complex_roots())
            for root, _ in found:
                if root.imag.is_zero():
                    out.append(root.real)
    finally:
        flint.ctx.prec = old
    return sorted(out, key=lambda r: float(r.mid()))


def roots_of(poly: TrigPoly, name: str, kind: str) -> list[flint.arb]:
    """Enclosures of the real roots of ``poly`` (exact, in ``name`` and numbers only) in that
    variable (an angle: radians in (-π, π]), each narrower than ROOT_WIDTH relative."""
    with_numbers = poly
    poly = poly.numbers_fixed().without_radicals()
    uni = poly.univariate(name)
    if uni.is_zero():
        return []  # zero for every value of the variable: no isolated roots (as before)
    roots: list[flint.arb] = []
    for prec in PRECISIONS:
        found = [r for r in real_root_enclosures(uni, prec)
                 if _arb_contains_zero(with_numbers, (name,), (kind,), (r,))]
        roots = [_from_half_angle(r, kind) for r in found]
        if all(_narrow(r) for r in roots):
            break
    if kind == "angle" and poly and uni.degree() < 2 * poly.half_angle_degree(name) and not with_numbers.fix({name: (flint.fmpq(-1), flint.fmpq(0))}):
        roots.append(flint.arb.pi())  # θ = π (t = ∞): the degree in t dropped, and the value there is 0
    return sorted(roots, key=lambda r: float(r.mid()))


def _from_half_angle(r: flint.arb, kind: str) -> flint.arb:
    """A root in t = tan(θ/2) as an enclosure of θ = 2 atan t (a length as it is)."""
    return 2 * r.atan() if kind == "angle" else r


def _arb_contains_zero(poly: TrigPoly, names: tuple[str, ...], kinds: tuple[str, ...],
                       roots: tuple[flint.arb, ...]) -> bool:
    """Whether the ball enclosure of ``poly`` (its radicals and constant angles as balls) at the
    roots (half-angle tangents for angles) contains 0: False proves the point is no zero."""
    values: list[flint.arb] = []
    by_name = dict(zip(names, zip(kinds, roots)))
    for g in poly.gens:
        if g.kind == "radical":
            values.append(flint.arb(int(g.owner)).sqrt())
        elif g.kind in ("cosk", "sink"):
            alpha = flint.arb(str(sp.N(g.owner, 40)))  # constant angles: outside ℚ(√·), rare
            values.append(alpha.cos() if g.kind == "cosk" else alpha.sin())
        elif g.variable in by_name:
            kind, r = by_name[g.variable]
            if g.kind == "cos":
                values.append((1 - r * r) / (1 + r * r))
            elif g.kind == "sin":
                values.append(2 * r / (1 + r * r))
            else:
                values.append(r)
        else:
            values.append(flint.arb(0))  # not used: the polynomial is free of it
    total = flint.arb(0)
    for m, c in poly.terms():
        term = flint.arb(c)
        for v, e in zip(values, m):
            if e:
                term *= v ** e
        total += term
    return bool(total.contains(0))


def _bivariate(poly: TrigPoly, names: tuple[str, str]) -> flint.fmpq_mpoly:
    """``poly`` (exact, in two variables only) as an ``fmpq_mpoly`` in (x0, x1): the variable
    itself for a length, t = tan(θ/2) for an angle, multiplied by (1 + t²)^D."""
    ctx = flint.fmpq_mpoly_ctx.get(("x0", "x1"), "lex")
    x = ctx.gens()
    pieces = []
    for k, name in enumerate(names):
        idx = [i for i, g in enumerate(poly.gens) if g.variable == name]
        pieces.append((idx, poly.half_angle_degree(name) if len(idx) == 2 else 0, x[k]))
    other = [poly.gens[i].name for i in poly.used() if not any(i in idx for idx, _, _ in pieces)]
    if other:
        raise ValueError(f"not bivariate in {names}: it also depends on {', '.join(other)}")
    total = ctx.constant(0)
    for m, c in poly.terms():
        term = ctx.constant(c)
        for idx, deg, t in pieces:
            if len(idx) == 1:
                term *= t ** m[idx[0]]
            else:
                ec, es = m[idx[0]], m[idx[1]]
                term *= (1 - t * t) ** ec * (2 * t) ** es * (1 + t * t) ** (deg - ec - es)
        total += term
    return total


def _resultant_roots(f: flint.fmpq_mpoly, g: flint.fmpq_mpoly, eliminate: str, prec: int) -> list[flint.arb]:
    """Real root enclosures of Res(f, g) with ``eliminate`` eliminated (a univariate in the other)."""
    res = f.resultant(g, eliminate)
    keep = 0 if eliminate == "x1" else 1
    coeffs: dict[int, flint.fmpq] = {}
    for m, c in zip(res.monoms(), res.coeffs()):
        coeffs[int(m[keep])] = c
    uni = flint.fmpq_poly([coeffs.get(k, 0) for k in range(max(coeffs, default=0) + 1)])
    return real_root_enclosures(uni, prec)


def _arb_eval2(h: flint.fmpq_mpoly, a: flint.arb, b: flint.arb) -> flint.arb:
    """Ball enclosure of a bivariate at (a, b)."""
    total = flint.arb(0)
    for m, c in zip(h.monoms(), h.coeffs()):
        total += flint.arb(c) * a ** int(m[0]) * b ** int(m[1])
    return total
