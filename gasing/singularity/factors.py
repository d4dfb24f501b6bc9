"""Factoring the reduced condition and saying what each factor means (docs/design.md §3).

A factor is

* ``constant`` — a number (including the radicals of the layout);
* ``design`` — it involves design parameters only: the design is degenerate where it
  vanishes (a zero radius, a zero link length);
* ``leg`` — on its zero set a leg's own passive screws are dependent (a leg
  singularity, e.g. d3 = 0 makes ¹S2 and ¹S4 coincide): exactly the factors of the
  content of the leg's passive blade (the gcd of its Plücker coordinates), split off every
  leg alike; the joints involved are named by sampling the zero set and checking the
  screws (SVD);
* ``parametrisation`` — where the pose variables stop being coordinates of the platform
  (the gimbal lock of Euler angles): the content of a free pose's twist basis, or of a
  chain leg without active or dummy joints (a pose written as a passive chain);
* ``essential`` — the singularity proper: the legs' passive twist systems share a twist.
"""

from __future__ import annotations

import html
import random
from collections.abc import Callable, Mapping
from dataclasses import FrozenInstanceError
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
import sympy as sp

from .. import tolerances
from ..algebra.ring import Poly as RingElement
from ..algebra.ring import evaluate_float
from ..text import html_math, html_table
from .numeric import null_support, real_roots, scaled_rank_gap

if TYPE_CHECKING:
    import flint

    from ..algebra.ring import Monomial, Poly, TrigRing
    from ..algebra.trigpoly import TrigPoly
    from .numeric import Evaluator
    from .record import Derivation

__all__ = ["Factor", "factorise", "factor_normal_form", "normalise", "sample_zero_set", "generator_kinds", "math_cell",
           "is_number"]


class Factor:
    """One factor of the reduced condition (frozen): ``expr``, ``multiplicity``, ``kind``,
    ``meaning``, and ``in_reduced`` — whether it is a factor of ``Analysis.reduced``: every
    factor is, except a free pose's parametrisation factors (the gimbal lock of the pose's
    coordinates, which Eq. (15) does not contain). ``expr`` may be given as a function that
    builds it, called on first use (a large essential factor is a polynomial of thousands of
    terms). ``poly`` is the exact polynomial (a :class:`~gasing.algebra.trigpoly.TrigPoly`;
    None for the constant). Factors copy, deepcopy and pickle (the expression is built first)."""

    __slots__ = ("_expr", "_make", "multiplicity", "kind", "meaning", "in_reduced", "poly")
    _expr: sp.Expr | None
    _make: Callable[[], sp.Expr] | None
    multiplicity: int
    kind: str  # "constant", "design", "leg", "parametrisation" or "essential"
    meaning: str
    in_reduced: bool
    poly: TrigPoly | None

    def __init__(self, expr: sp.Expr | Callable[[], sp.Expr], multiplicity: int, kind: str, meaning: str,
                 in_reduced: bool = True, poly: TrigPoly | None = None):
        lazy = callable(expr) and not isinstance(expr, sp.Basic)
        for name, value in (("_expr", None if lazy else expr), ("_make", expr if lazy else None),
                            ("multiplicity", multiplicity), ("kind", kind), ("meaning", meaning),
                            ("in_reduced", bool(in_reduced)), ("poly", poly)):
            object.__setattr__(self, name, value)

    def __reduce__(self) -> tuple[Any, ...]:
        # the lazy builder is a closure over the ring (not picklable): hand over the expression
        return (Factor, (self.expr, self.multiplicity, self.kind, self.meaning, self.in_reduced, self.poly))

    @property
    def expr(self) -> sp.Expr:
        if self._make is not None:
            object.__setattr__(self, "_expr", self._make())
            object.__setattr__(self, "_make", None)
        return self._expr

    def __setattr__(self, name: str, value: object) -> None:
        raise FrozenInstanceError(f"cannot assign to field {name!r}")

    def _key(self) -> tuple[sp.Expr, int, str, str, bool]:
        return (self.expr, self.multiplicity, self.kind, self.meaning, self.in_reduced)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, Factor) and self._key() == other._key()

    def __hash__(self) -> int:
        return hash(self._key())

    def __repr__(self) -> str:
        extra = "" if self.in_reduced else ", in_reduced=False"
        return (f"Factor(expr={self.expr!r}, multiplicity={self.multiplicity!r}, kind={self.kind!r}, "
                f"meaning={self.meaning!r}{extra})")

    def _latex(self, printer: Any) -> str:
        m = f"^{{{self.multiplicity}}}" if self.multiplicity > 1 else ""
        return rf"\left({printer._print(self.expr)}\right){m}\ \text{{— {self.kind}: {self.meaning}}}"

    def _sympystr(self, printer: Any) -> str:
        m = f"**{self.multiplicity}" if self.multiplicity > 1 else ""
        return f"({printer._print(self.expr)}){m}  # {self.kind}: {self.meaning}"

    def _repr_latex_(self) -> str:
        return "$" + sp.latex(self) + "$"

    #: The columns of :meth:`html_cells`.
    HTML_HEADER: ClassVar[tuple[str, ...]] = ("kind", "factor", "multiplicity", "meaning")

    def html_cells(self) -> list[str]:
        """The factor as HTML table cells: kind, expression, multiplicity, meaning (escaped)."""
        return [html.escape(self.kind), math_cell(self.expr), str(self.multiplicity), html.escape(self.meaning)]

    def _repr_html_(self) -> str:
        return html_table([self.html_cells()], header=self.HTML_HEADER)


def math_cell(expr: sp.Expr) -> str:
    """An expression for an HTML table cell: its LaTeX, or its number of terms when too
    long to read (see :func:`gasing.text.html_math`)."""
    return html_math(sp.latex(expr), lambda: len(sp.Add.make_args(sp.expand(expr))))


def normalise(ring: TrigRing, p: Poly) -> Poly:
    """Primitive over ZZ with a positive leading coefficient: a canonical representative."""
    if not p:
        return p
    _, p = p.primitive()
    if p.LC < 0:  # deterministic: positive leading coefficient in the ring's lex order
        p = -p
    return p


def generator_kinds(ring: TrigRing) -> dict[int, tuple[str, Any]]:
    """Map generator index -> ('angle', θ) | ('length', v) | ('param', p) | ('radical', k) | ('constant', α)
    (:meth:`TrigRing.generator_kinds <gasing.algebra.ring.TrigRing.generator_kinds>`)."""
    return ring.generator_kinds()


#: Generator kinds whose factors are numbers (a radical, cos of a constant angle).
_NUMBERS = {"radical", "constant"}


def is_number(ring: TrigRing, p: Poly) -> bool:
    """Whether a ring element is a number: it involves no generator but radicals and the cos and
    sin of constant angles (never zero unless it is the zero element)."""
    kinds = ring.generator_kinds()
    return all(kinds[i][0] in _NUMBERS for i in _used(p))


def _used(p: Poly) -> set[int]:
    """The indices of the generators an element involves."""
    return {i for i, e in enumerate(p.degrees()) if e} if p else set()


def partial_evaluate(ring: TrigRing, p: Poly, fixed: Mapping[int, float]) -> tuple[list[int], dict[Monomial, float]]:
    """Evaluate the generators in ``fixed`` (index -> float); returns {free monomial: coeff}."""
    out: dict[Monomial, float] = {}
    free = [i for i in range(ring.ring.ngens) if i not in fixed]
    for monom, coeff in p.iterterms():
        c = float(coeff)
        for i, v in fixed.items():
            if monom[i]:
                c *= v ** monom[i]
        key = tuple(monom[i] for i in free)
        out[key] = out.get(key, 0.0) + c
    return free, out


def univariate_in(ring: TrigRing, p: Poly, var: sp.Symbol, fixed_values: Mapping[int, float]) -> list[float]:
    """Real roots of ``p`` in one variable (angle: radians in (-π, π]; length: reals),
    with every other generator fixed to the floats in ``fixed_values`` (index -> value)."""
    idx = ring.positions(var)
    free, terms = partial_evaluate(ring, p, {i: v for i, v in fixed_values.items() if i not in idx})
    if len(idx) == 1:  # a length: ordinary polynomial
        deg = max((m[0] for m in terms), default=0)
        coeffs = [0.0] * (deg + 1)
        for m, c in terms.items():
            coeffs[deg - m[0]] += c
        return list(real_roots(coeffs))
    # an angle: c = (1-t²)/(1+t²), s = 2t/(1+t²); multiply by (1+t²)^D
    P = np.polynomial.polynomial
    D = max((m[0] + m[1] for m in terms), default=0)
    total = np.zeros(2 * D + 1)
    for (ec, es), c in terms.items():
        term = P.polymul(P.polymul(P.polypow([1.0, 0.0, -1.0], ec), P.polypow([0.0, 2.0], es)), P.polypow([1.0, 0.0, 1.0], D - ec - es))
        total[: len(term)] += float(c) * term
    poly = np.poly1d(total[::-1])
    roots = [2 * np.arctan(t) for t in real_roots(poly.coeffs)]
    # θ = π (t = ∞) is a root when the degree dropped
    at_pi = sum(c * (-1.0) ** ec * (0.0 if es else 1.0) for (ec, es), c in terms.items())
    scale = max([abs(c) for c in terms.values()] + [tolerances.TINY])
    if abs(at_pi) <= tolerances.ROOT_AT_PI * scale:
        roots.append(np.pi)
    return sorted(roots)


def sample_zero_set(ring: TrigRing, p: Poly, values: Mapping, count: int = 4, seed: int = 7) -> list[dict[int, float]]:
    """Up to ``count`` real points on ``p = 0``: (index -> float) generator assignments."""
    kinds = generator_kinds(ring)
    target = _variable_to_solve(kinds, _used(p))
    if target is None:
        return []
    rng = random.Random(seed)
    points: list[dict[int, float]] = []
    for _ in range(40):
        fixed = _random_generator_values(ring, kinds, target, values, rng)
        roots = univariate_in(ring, p, target, fixed)
        if roots:
            points.append(_with_variable(fixed, ring.positions(target), roots[0]))
        if len(points) >= count:
            break
    return points


def _variable_to_solve(kinds: Mapping[int, tuple[str, Any]], used: set[int]) -> sp.Symbol | None:
    """The variable a zero set is sampled along: a length if ``p`` has one, else an angle
    (the first by name); None when ``p`` involves no variable."""
    var_gens = [i for i in used if kinds[i][0] in ("angle", "length")]
    if not var_gens:
        return None
    lengths = sorted({kinds[i][1] for i in var_gens if kinds[i][0] == "length"}, key=str)
    angles = sorted({kinds[i][1] for i in var_gens if kinds[i][0] == "angle"}, key=str)
    return lengths[0] if lengths else angles[0]


def _random_generator_values(
    ring: TrigRing, kinds: Mapping[int, tuple[str, Any]], target: sp.Symbol, values: Mapping, rng: random.Random
) -> dict[int, float]:
    """Floats for every generator but ``target``'s (:meth:`TrigRing.float_values` of): a random
    angle, a random length, a parameter's value (random when it has none); a constant angle's
    cos and sin and √k are known."""
    drawn: dict[Any, float] = {}
    for kind, sym in kinds.values():  # generator order: one draw per angle, length, parameter
        if sym == target or sym in drawn:
            continue
        if kind == "angle":
            drawn[sym] = rng.uniform(-np.pi, np.pi)
        elif kind == "length":
            drawn[sym] = rng.uniform(0.3, 3.0)
        elif kind == "param":
            drawn[sym] = float(values.get(sym, rng.uniform(0.5, 3.0)))  # draws either way: same sequence
    skip = set(ring.positions(target))
    return {i: float(v) for i, v in ring.float_values(drawn).items() if i not in skip}


def _with_variable(fixed: dict[int, float], positions: list[int], root: float) -> dict[int, float]:
    """The point ``fixed`` with the solved variable set to ``root`` (an angle as its cos and sin)."""
    pt = dict(fixed)
    if len(positions) == 1:
        pt[positions[0]] = root
    else:
        pt[positions[0]], pt[positions[1]] = np.cos(root), np.sin(root)
    return pt


def _dependent_joints(
    derivation: Derivation, evaluator: Evaluator, leg_index: int, points: list[dict[int, float]]
) -> list[str]:
    """Names of the joints of one leg that are dependent at sample points of a zero set."""
    leg = derivation.legs[leg_index]
    f = evaluator.function(("leg", leg_index), [list(s) for s in leg.screws])
    idx = leg.indices("active", "passive")
    names = set()
    for pt in points:
        vals = [pt[i] for i in range(derivation.ring.ring.ngens)]
        m = np.array(f(*vals), dtype=float)[idx]
        if m.shape[0] <= m.shape[1] and scaled_rank_gap(m, derivation.mechanism.subspace) < tolerances.LEG_DEPENDENT:
            names |= set(null_support(m, [leg.names[i] for i in idx]))
    return sorted(names)


def _leg_meaning(derivation: Derivation, evaluator: Evaluator, leg_index: int, f: Poly, note: str = "") -> str:
    """What a leg factor means: the leg is singular, with the joints found dependent on its zero set."""
    params = dict(derivation.mechanism.parameters)
    joints = _dependent_joints(derivation, evaluator, leg_index, sample_zero_set(derivation.ring, f, params))
    what = f"joints {', '.join(joints)} dependent" if joints else "its joint screws dependent"
    return f"leg {derivation.legs[leg_index].name} singular ({what}){note}"


def _extract_cosines(ring: TrigRing, p: Poly, factors: list[tuple[Poly, int]]) -> Poly:
    """Split off the factors cos θ that the normal form hides.

    In Q[c, s]/(c² + s² - 1), cos θ divides f = A c + B (A, B free of c) iff f vanishes
    where c = 0, s = ±1, i.e. iff B(s = 1) = B(s = -1) = 0; then B = (1 - s²) B' = c² B'
    and f = c (A + c B'), again a normal form. (sin θ factors are polynomial factors and
    are found by the ordinary factorisation.) Typical source: two axes of a leg aligning,
    like the gimbal lock of a sphere modelled as three revolutes.
    """
    for ic, is_ in ring.trig_pairs:
        while (q := ring.cosine_quotient(p, ic, is_)) is not None:
            factors.append((ring.gens[ic], 1))
            p = q
    return p


#: Largest factor (terms) split further in the quotient ring, and largest polynomial (terms)
#: its half-angle form may have: FLINT's multivariate factorisation cannot be interrupted, so
#: larger ones keep their polynomial-ring factorisation (complete there, maybe not in the ring).
QUOTIENT_TERMS = 1500
HALF_ANGLE_TERMS = 40000


def _half_angle_basis(ctx: Any, t: Any, d: int) -> dict[tuple[int, int], Any]:
    """(1 - t²)^a (2t)^b (1 + t²)^(d-a-b): c^a s^b of degree ≤ d times (1 + t²)^d."""
    return {(a, b): (1 - t * t) ** a * (2 * t) ** b * (1 + t * t) ** (d - a - b)
            for a in range(d + 1) for b in range(d + 1 - a)}


def quotient_factors(ring: TrigRing, p: Poly) -> tuple[Poly, list[tuple[Poly, int]]] | None:
    """A factorisation of ``p`` in the quotient ring (cos² + sin² = 1 of each angle), which the
    normal form (linear in each cosine) hides: ``(unit, [(factor, multiplicity)])`` with
    ``p = unit · Π factor^multiplicity`` exactly (checked), or None when ``p`` is too large
    (:data:`QUOTIENT_TERMS`, :data:`HALF_ANGLE_TERMS`) or involves no angle.

    With t = tan(θ/2), c = (1 - t²)/(1 + t²) and s = 2t/(1 + t²), ``p · Π (1 + t²)^d`` is a
    polynomial P in the t's (d the degree of p in c, s), factored by FLINT. A factor f of
    degree k in t is the trigonometric polynomial f/(1 + t²)^⌈k/2⌉; two factors of odd degree
    in the same t are merged into one when the degrees do not add up (the quotient ring is
    not a unique factorisation domain: c² = (1 - s)(1 + s)), and a degree P lacks is a root
    at θ = π, the factor 1 + cos θ. Squares and repeated factors come out as multiplicities.
    """

    if len(p) > QUOTIENT_TERMS:
        return None
    degs = p.degrees()
    pairs = [(ic, is_) for ic, is_ in ring.trig_pairs if degs[ic] or degs[is_]]
    if not pairs:
        return None
    d = [max((m[ic] + m[is_] for m in p.itermonoms()), default=0) for ic, is_ in pairs]
    if max(d) <= 1:
        # trigonometric degree is additive (the ring is a domain): a product of degree at most
        # one in every angle has each angle in one factor only, so it is a product of
        # polynomials, which the polynomial-ring factorisation has already split
        return None
    others, ctx, ts = _half_angle_context(ring, pairs)
    P = _half_angle_form(p, pairs, others, ctx, ts, d)
    if P is None:
        return None
    _, found = P.factor()
    units = [1 + t * t for t in ts]  # (1 + t²)/(1 + t²): a constant
    paired = _pair_odd_factors([[f, m, [f.degrees()[len(others) + k] for k in range(len(pairs))]] for f, m in found], d)
    if paired is None:
        return None
    items: list[list[Any]] = paired
    proper = [it for it in items if not any(it[0] == u for u in units)]
    lefts = [d[k] - sum(((fk[k] + 1) // 2) * m for _, m, fk in items) for k in range(len(pairs))]
    if len(proper) == 1 and proper[0][1] == 1 and not any(lefts):
        return None  # irreducible in the quotient ring too: nothing to map back
    product = ring.one
    out: list[tuple[Poly, int]] = []
    for f, m, fdeg in items:
        q = _from_half_angle(ring, f, others, pairs, [(k + 1) // 2 for k in fdeg])
        if not q.is_ground:
            out.append((q, m))
        product = ring.reduce(product * q**m)
    for k, (ic, _) in enumerate(pairs):
        left = d[k] - sum(((fk[k] + 1) // 2) * m for _, m, fk in items)
        if left > 0:  # roots at θ = π
            out.append((ring.one + ring.gens[ic], left))
            product = ring.reduce(product * (ring.one + ring.gens[ic]) ** left)
    if not product:
        return None
    unit = p.LC / product.LC
    if ring.reduce(product * unit) != p:  # the identity must hold exactly
        return None
    return ring.one * unit, out


def _half_angle_context(ring: TrigRing, pairs: list[tuple[int, int]]) -> tuple[list[int], Any, Any]:
    """The generators kept (all but the angles' cos and sin), a FLINT context of them and one t
    per angle, and the t's."""
    import flint

    angle_gens = {i for pr in pairs for i in pr}
    others = [i for i in range(ring.ngens) if i not in angle_gens]
    ctx = flint.fmpq_mpoly_ctx.get(tuple(f"g{i}" for i in others) + tuple(f"t{k}" for k in range(len(pairs))), "lex")
    return others, ctx, ctx.gens()[len(others):]


def _angle_degrees(p: Poly, pairs: list[tuple[int, int]]) -> list[int]:
    """The trigonometric degree of a normal form in each angle: the largest e_c + e_s."""
    return [max((m[ic] + m[is_] for m in p.itermonoms()), default=0) for ic, is_ in pairs]


def _half_angle_form(p: Poly, pairs: list[tuple[int, int]], others: list[int], ctx: Any, ts: Any,
                     d: list[int]) -> Any:
    """``p · Π (1 + t²)^d`` with c = (1 - t²)/(1 + t²), s = 2t/(1 + t²): a polynomial in the t's
    and the other generators (None past :data:`HALF_ANGLE_TERMS` terms)."""
    bases = [_half_angle_basis(ctx, t, dk) for t, dk in zip(ts, d)]
    groups: dict[tuple[tuple[int, int], ...], dict[tuple[int, ...], Any]] = {}
    for monom, coeff in p.iterterms():
        key = tuple((monom[ic], monom[is_]) for ic, is_ in pairs)
        rest = tuple(monom[i] for i in others) + (0,) * len(pairs)
        groups.setdefault(key, {})[rest] = coeff
    P = ctx.constant(0)
    for key, rest_terms in groups.items():
        term = ctx.from_dict(rest_terms)
        for basis, ab in zip(bases, key):
            term = term * basis[ab]
        P = P + term
        if len(P) > HALF_ANGLE_TERMS:
            return None
    return P


def divide_in_quotient(ring: TrigRing, f: Poly, g: Poly) -> Poly | None:
    """``q`` with ``f = q · g`` in the ring (cos² + sin² = 1, r² = k), or None when g does not
    divide f there (or the forms are too large).

    A factor the normal form hides — over the radicals too, which the factorisation of
    :func:`quotient_factors` treats as free variables: g's conjugates (r → -r) make
    N = g · ḡ free of the radicals, and g | f iff N | f · ḡ, which is polynomial division of
    the half-angle forms."""
    if g.is_ground or not f:
        return None
    cofactor = ring.one
    for ir, _ in ring.radical_index:
        if g.degree(ring.gens[ir]) or cofactor.degree(ring.gens[ir]):
            conj = _flip(ring, g * cofactor, ir)
            cofactor = ring.reduce(cofactor * conj)
    norm = ring.reduce(g * cofactor)
    if any(norm.degree(ring.gens[ir]) for ir, _ in ring.radical_index):
        return None
    F = ring.reduce(f * cofactor)
    used = [i for i, e in enumerate(F.degrees()) if e] + [i for i, e in enumerate(norm.degrees()) if e]
    pairs = [(ic, is_) for ic, is_ in ring.trig_pairs if ic in used or is_ in used]
    if len(F) > QUOTIENT_TERMS * 4:
        return None
    others, ctx, ts = _half_angle_context(ring, pairs)
    dF, dN = _angle_degrees(F, pairs), _angle_degrees(norm, pairs)
    PF, PN = _half_angle_form(F, pairs, others, ctx, ts, dF), _half_angle_form(norm, pairs, others, ctx, ts, dN)
    if PF is None or PN is None:
        return None
    q, rem = divmod(PF, PN)
    if rem != 0:
        return None
    m = [a - b for a, b in zip(dF, dN)]
    qdeg = q.degrees()[len(others):]
    if any(k < 0 or j > 2 * k for j, k in zip(qdeg, m)):
        return None
    out = _from_half_angle(ring, q, others, pairs, m)
    return out if ring.reduce(out * g) == f else None


def _flip(ring: TrigRing, p: Poly, ir: int) -> Poly:
    """p with the radical generator ``ir`` negated (its conjugate)."""
    terms = {}
    for monom, coeff in p.iterterms():
        terms[tuple(monom)] = -coeff if monom[ir] % 2 else coeff
    return _ring_poly(ring, terms)


def _pair_odd_factors(items: list[list[Any]], d: list[int]) -> list[list[Any]] | None:
    """Merge factors of odd degree in one t while their images' degrees exceed p's in that
    angle (each merge of two odd factors saves one); None when that cannot be done."""
    def excess(k: int) -> int:
        return sum(((fk[k] + 1) // 2) * m for _, m, fk in items) - d[k]

    for k in range(len(d)):
        while excess(k) > 0:
            odd = [i for i, (_, m, fk) in enumerate(items) if fk[k] % 2 and m]
            if not odd:
                return None
            i = odd[0]
            f, m, fk = items[i]
            if m >= 2:
                items[i][1] -= 2
                items.append([f * f, 1, [2 * x for x in fk]])
            elif len(odd) >= 2:
                j = odd[1]
                g, _, gk = items[j]
                items[i][1] -= 1
                items[j][1] -= 1
                items.append([f * g, 1, [x + y for x, y in zip(fk, gk)]])
            else:
                return None
            items = [it for it in items if it[1]]
    return items


def _from_half_angle(ring: TrigRing, f: Any, others: list[int], pairs: list[tuple[int, int]], m: list[int]) -> Poly:
    """f(t)/Π(1 + t²)^m as a ring element: t^(2a)/(1+t²)^m = ((1-c)/2)^a ((1+c)/2)^(m-a) and
    t^(2a+1)/(1+t²)^m = (s/2) ((1-c)/2)^a ((1+c)/2)^(m-1-a)."""
    half = ring.one * _HALF
    cache: dict[tuple[int, int, int], Poly] = {}

    def image(k: int, j: int) -> Poly:
        key = (k, j, m[k])
        if key not in cache:
            c, s = ring.gens[pairs[k][0]], ring.gens[pairs[k][1]]
            a = j // 2
            down, up = (ring.one - c) * half, (ring.one + c) * half
            cache[key] = ring.reduce(down**a * up ** (m[k] - a) if j % 2 == 0 else s * half * down**a * up ** (m[k] - 1 - a))
        return cache[key]

    groups: dict[tuple[int, ...], dict[tuple[int, ...], Any]] = {}
    n = len(others)
    for exps, coeff in f.to_dict().items():
        full = [0] * ring.ngens
        for i, e in zip(others, exps[:n]):
            full[i] = e
        groups.setdefault(tuple(exps[n:]), {})[tuple(full)] = coeff
    total = ring.zero
    for js, terms in groups.items():
        term = _ring_poly(ring, terms)
        for k, j in enumerate(js):
            term = term * image(k, j)
        total = total + ring.reduce(term)
    return ring.reduce(total)


_HALF = sp.Rational(1, 2)


def _ring_poly(ring: TrigRing, terms: dict[tuple[int, ...], Any]) -> Poly:
    """A ring element from {exponents over all generators: coefficient}."""
    if ring.ctx.nvars() == ring.ngens:
        return RingElement(ring.ctx.from_dict(terms), ring)
    out = ring.zero
    for exps, coeff in terms.items():
        mono = ring.one * coeff
        for i, e in enumerate(exps):
            if e:
                mono = mono * ring.gens[i] ** e
        out = out + mono
    return out


def factor_normal_form(ring: TrigRing, p: Poly) -> tuple[flint.fmpq, list[tuple[Poly, int]]]:
    """Exact factorisation of a normal-form element: ``(constant, [(factor, multiplicity)])``.

    A normal form is linear in every cosine (and every radical). Writing
    ``f = A x + B`` for such a generator x, any factorisation of f has exactly one
    factor containing x, and the others divide both A and B: so ``f = h · (f / h)``
    with ``h = gcd(A, B)``, the cofactor is irreducible, and only h (free of x) is
    left to factor. A gcd is far cheaper than multivariate factorisation (Wang);
    what is left without a linear generator goes to sympy's ``factor_list``.
    """
    linear = [i for i, j in ring.trig_pairs + ring.constant_pairs] + [i for i, _ in ring.radical_index]
    factors: list[tuple[Poly, int]] = []
    const = ring.one.LC

    def rec(f: Poly) -> None:
        nonlocal const
        if f.is_ground:
            const *= f.LC if f else 0
            return
        degs = f.degrees()
        for i in linear:
            if degs[i] == 1:
                x = ring.gens[i]
                a, b = f.coeff_wrt(x, 1), f.coeff_wrt(x, 0)
                h = a.gcd(b) if b else a
                g = f.exquo(h)
                factors.append((g, 1))
                rec(h)
                return
        c, pairs = f.factor_list()
        const *= c
        factors.extend(pairs)

    p = _extract_cosines(ring, p, factors)
    rec(p)
    # each factor split further in the quotient ring where the normal form hides a product
    split: list[tuple[Poly, int]] = []
    for f, m in factors:
        q = quotient_factors(ring, f)
        if q is None or (len(q[1]) <= 1 and all(k == 1 for _, k in q[1])):
            split.append((f, m))
            continue
        const *= q[0].LC ** m
        split.extend((g, k * m) for g, k in q[1])
    factors = split
    # merge repeated factors (a sympy factor_list never repeats; a monomial split or a
    # square in the quotient ring may)
    merged: dict[Poly, int] = {}
    for f, m in factors:
        c, f = f.primitive()
        if f.LC < 0:
            f, c = -f, -c
        const *= c**m
        merged[f] = merged.get(f, 0) + m  # the final sign is fixed by normalise()
    return const, list(merged.items())


ORDER = {"constant": 0, "design": 1, "parametrisation": 2, "leg": 3, "essential": 4}
ESSENTIAL_MEANING = "singularity: the legs' passive twist systems share a twist (Eq. 15)"


#: A classified factor before it is described: (primitive factor, multiplicity, kind, leg index or None).
_Entry = tuple["Poly", int, str, "int | None"]


def factorise(derivation: Derivation, evaluator: Evaluator) -> tuple[list[Factor], list[tuple[Poly, int]]]:
    """Factor Eq. (15) without its spurious scalars and classify each factor.

    The pieces are factored apart: each leg's content g_j (its factors are ``leg``
    factors of that leg, or ``parametrisation`` factors for a chain without active or
    dummy joints), the free pose's parametrisation content, and the reduced condition
    (``design`` and ``essential`` factors). A factor of the reduced condition equal to a
    leg factor is a genuine singularity that coincides with the leg's, and stays essential.
    Returns ``(factors, essential polys [(f, m)])``.
    """
    ring = derivation.ring
    kinds = generator_kinds(ring)
    numbers = ring.one  # the numeric part: rational constants and factors of radicals
    entries: list[_Entry] = []
    for j in sorted(derivation.contents):
        g = derivation.contents[j]
        if g is not None and not g.is_ground:
            kind_of = "leg" if derivation.legs[j].actuated else "parametrisation"
            numbers = _classify(ring, kinds, g, kind_of, j, numbers, entries)
        elif g is not None:
            numbers = numbers * g.LC
    leg_polys = {q: derivation.legs[j].name for q, _, kind, j in entries if kind == "leg" and j is not None}
    numbers = _classify(ring, kinds, derivation.reduced, "essential", None, numbers, entries)
    numbers = _split_hidden(derivation, kinds, numbers, entries, list(leg_polys))
    factors = [(entry[0], _factor(derivation, evaluator, entry, leg_polys)) for entry in entries]
    factors += _parametrisation_factors(ring, kinds, derivation.parametrisation)
    merged = _merge_design_factors(factors)
    out = []
    ratio = sp.nsimplify(ring.to_expr(ring.reduce(numbers)))
    if ratio != 1:
        out.append(Factor(ratio, 1, "constant", "constant"))
    rest = [fac for _, fac in _ordered(merged)]
    essential_polys = [(f, fac.multiplicity) for f, fac in merged if fac.kind == "essential"]
    return out + rest, essential_polys


def _ordered(merged: list[tuple[Poly, Factor]]) -> list[tuple[Poly, Factor]]:
    """The factors in a deterministic order: kind, then size, then the polynomial's own text
    (no sympy printing) and the meaning — the text made only where kind and size tie (the
    FLINT text of a 10⁵-term essential factor takes seconds, and is never needed to order it)."""
    groups: dict[tuple[int, int], list[tuple[Poly, Factor]]] = {}
    for qf in merged:
        groups.setdefault((ORDER[qf[1].kind], len(qf[0])), []).append(qf)
    out: list[tuple[Poly, Factor]] = []
    for key in sorted(groups):
        tied = groups[key]
        out += sorted(tied, key=lambda qf: (str(qf[0]), qf[1].meaning)) if len(tied) > 1 else tied
    return out


#: Largest single constraint polynomial (terms) tried as a hidden factor of the essential ones.
HIDDEN_CANDIDATE_TERMS = 300


def _split_hidden(derivation: Derivation, kinds: Mapping[int, tuple[str, Any]], numbers: Poly,
                  entries: list[_Entry], leg_polys: list[Poly]) -> Poly:
    """Essential factors that a known polynomial divides in the quotient ring (radicals
    included, :func:`divide_in_quotient`) split into it and their cofactor: the legs' factors
    (a leg singularity inside the essential one) and a single constraint polynomial of
    Eq. (22) (a constraint singularity merged with the actuation one, as for a 3-RUU).
    Returns the numeric part, updated."""
    ring = derivation.ring
    candidates = list(leg_polys) + _single_constraint(derivation)
    if not candidates:
        return numbers
    k = 0
    while k < len(entries):
        q, m, kind, leg = entries[k]
        if kind != "essential" or len(q) > QUOTIENT_TERMS * 4:
            k += 1
            continue
        for g in candidates:
            if g == q or len(g) >= len(q) or not _vanishes_where(ring, q, g, derivation.mechanism.parameters):
                continue
            cof = divide_in_quotient(ring, q, g)
            if cof is None:
                continue
            entries[k] = (g, m, "essential", None)
            rest: list[_Entry] = []
            numbers = _classify(ring, kinds, cof, "essential", None, numbers, rest)
            entries[k + 1:k + 1] = [(f, mf * m, kf, lf) for f, mf, kf, lf in rest]
            break
        else:
            k += 1
    return _merge_entries(numbers, entries)


def _vanishes_where(ring: TrigRing, f: Poly, g: Poly, values: Mapping) -> bool:
    """Whether ``f`` vanishes (to round-off) at two real points of ``g = 0``: necessary for
    g | f, and far cheaper than the exact division it screens (True when no point is found)."""
    points = sample_zero_set(ring, g, values, count=2)
    for pt in points:
        vals = [pt[i] for i in range(ring.ngens)]
        scale = sum(abs(float(c)) * float(np.prod([abs(vals[i]) ** e for i, e in enumerate(m) if e]))
                    for m, c in f.iterterms())
        if abs(float(evaluate_float(f, vals))) > tolerances.HIDDEN_FACTOR * max(scale, tolerances.TINY):
            return False
    return True


def _single_constraint(derivation: Derivation) -> list[Poly]:
    """``[c]`` when Eq. (22) is one polynomial c (normalised) small enough to try as a hidden
    factor (:data:`HIDDEN_CANDIDATE_TERMS`), else ``[]``."""
    ring = derivation.ring
    if derivation.redundancy != "none" or not any(leg.indices("dummy") for leg in derivation.legs):
        return []
    constraint = [c for c in derivation.constraint if c]
    if len(constraint) == 1 and not is_number(ring, constraint[0]) and len(constraint[0]) <= HIDDEN_CANDIDATE_TERMS:
        return [normalise(ring, constraint[0])]
    return []


def _merge_entries(numbers: Poly, entries: list[_Entry]) -> Poly:
    """Equal essential entries merged (multiplicities added), in place; ``numbers`` unchanged."""
    seen: dict[Poly, int] = {}
    out: list[_Entry] = []
    for q, m, kind, leg in entries:
        if kind == "essential" and q in seen:
            i = seen[q]
            out[i] = (q, out[i][1] + m, kind, leg)
            continue
        if kind == "essential":
            seen[q] = len(out)
        out.append((q, m, kind, leg))
    entries[:] = out
    return numbers


def _classify(
    ring: TrigRing,
    kinds: Mapping[int, tuple[str, Any]],
    p: Poly,
    kind_of: str,
    leg: int | None,
    numbers: Poly,
    entries: list[_Entry],
) -> Poly:
    """Factor ``p`` and append its factors to ``entries`` as ``kind_of`` (``design`` when they
    involve parameters only); numeric factors go to ``numbers``, which is returned."""
    const, pairs = factor_normal_form(ring, p)
    numbers = numbers * const
    for f, m in pairs:
        used_kinds = {kinds[i][0] for i in _used(f)}
        if used_kinds <= _NUMBERS:
            numbers = ring.reduce(numbers * f**m)
            continue
        q = normalise(ring, f)
        numbers = numbers * (f.LC / q.LC) ** m
        kind = "design" if used_kinds <= _NUMBERS | {"param"} else kind_of
        entries.append((q, m, kind, leg))
    return numbers


def _factor(derivation: Derivation, evaluator: Evaluator, entry: _Entry, leg_polys: Mapping[Poly, str]) -> Factor:
    """The factor of an entry, with its expression (built on first use when large) and meaning."""
    q, m, kind, j = entry
    ring = derivation.ring
    expr = ring.to_expr(q) if len(q) <= 64 else (lambda q=q: ring.to_expr(q))
    if kind == "design":
        meaning = f"degenerate design where {sp.sstr(expr)} = 0"
    elif kind == "leg":
        assert j is not None
        meaning = _leg_meaning(derivation, evaluator, j, q)
    elif kind == "parametrisation":
        assert j is not None
        meaning = f"the pose variables of leg {derivation.legs[j].name} (a chain of passive joints) stop being coordinates of the platform"
    else:
        also = leg_polys.get(q)
        meaning = ESSENTIAL_MEANING + (f" — where leg {also} is also singular" if also else "")
        if q in _single_constraint(derivation):
            meaning += " — a constraint singularity (Eq. 22 vanishes)"
    return Factor(expr, m, kind, meaning, poly=q.frozen())


def _parametrisation_factors(
    ring: TrigRing, kinds: Mapping[int, tuple[str, Any]], parametrisation: Poly | None
) -> list[tuple[Poly, Factor]]:
    """The factors of the free pose's parametrisation content that involve variables."""
    if parametrisation is None or parametrisation.is_ground:
        return []
    out = []
    _, pairs = factor_normal_form(ring, parametrisation)
    for f, m in pairs:
        if {kinds[i][0] for i in _used(f)} <= _NUMBERS | {"param"}:
            continue
        q = normalise(ring, f)
        out.append((q, Factor(ring.to_expr(q), m, "parametrisation",
                              "the free pose's coordinates are singular here (e.g. the gimbal lock of "
                              "Euler angles); not a factor of Eq. (15), which the pose only parametrises",
                              in_reduced=False, poly=q.frozen())))
    return out


def _merge_design_factors(factors: list[tuple[Poly, Factor]]) -> list[tuple[Poly, Factor]]:
    """Equal design factors merged (multiplicities added); everything else keeps its own entry."""
    merged: list[tuple[Poly, Factor]] = []
    for q, fac in factors:
        for k, (q2, fac2) in enumerate(merged):
            if fac.kind == fac2.kind == "design" and q == q2:
                merged[k] = (q, Factor(fac.expr, fac.multiplicity + fac2.multiplicity, "design", fac.meaning,
                                         poly=fac.poly))
                break
        else:
            merged.append((q, fac))
    return merged
