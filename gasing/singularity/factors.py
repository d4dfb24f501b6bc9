"""Factoring the reduced condition and saying what each factor means (docs/design.md §3).

A factor is

* ``constant`` — a number (including the radicals of the layout);
* ``design`` — it involves design parameters only: the design is degenerate where it
  vanishes (a zero radius, a zero link length);
* ``leg`` — on its zero set a leg's own passive screws are dependent (a leg
  singularity, e.g. d3 = 0 makes ¹S2 and ¹S4 coincide): the factors of the content of the
  leg's passive blade (the gcd of its Plücker coordinates), split off every leg alike, and
  the factors of the reduced condition that are factors of a joint axis's squared length
  (an axis written as a cross product, zero where its two vectors are parallel: the 3-UPU
  wrist's |OA_i × A_iB_i|², never negative); the joints involved are named by sampling the
  zero set and checking the screws (SVD), or are the joint whose axis vanishes;
* ``parametrisation`` — where the pose variables stop being coordinates of the platform
  (the gimbal lock of Euler angles): the content of a free pose's twist basis, or of a
  chain leg without active or dummy joints (a pose written as a passive chain);
* ``essential`` — the singularity proper: the legs' passive twist systems share a twist.
"""

from __future__ import annotations

import html
import random
from collections.abc import Callable, Iterator, Mapping
from dataclasses import FrozenInstanceError
from typing import TYPE_CHECKING, Any, ClassVar

import numpy as np
import sympy as sp

from .. import tolerances
from ..algebra import budget
from ..algebra.ring import Poly as RingElement
from ..algebra.ring import evaluate_float
from ..text import html_math, html_prose, html_table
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
        return [html.escape(self.kind), math_cell(self.expr), str(self.multiplicity), html_prose(self.meaning)]

    def _repr_html_(self) -> str:
        return html_table([self.html_cells()], header=self.HTML_HEADER)


def math_cell(expr: sp.Expr) -> str:
    """An expression for an HTML table cell: presentation MathML (it reads without MathJax),
    folded away when long, or its number of terms when too long to read (see
    :func:`gasing.text.html_math`)."""
    return html_math(lambda: sp.mathml(expr, printer="presentation"), len(sp.Add.make_args(sp.expand(expr))))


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


#: The quotient-ring steps' sizes are bounded by the factoring budget
#: (:func:`gasing.algebra.budget.factoring_affordable`): FLINT's multivariate factorisation
#: cannot be interrupted, so a larger factor keeps its polynomial-ring factorisation (complete
#: there, maybe not in the quotient ring).


def _half_angle_basis(ctx: Any, t: Any, d: int) -> dict[tuple[int, int], Any]:
    """(1 - t²)^a (2t)^b (1 + t²)^(d-a-b): c^a s^b of degree ≤ d times (1 + t²)^d."""
    return {(a, b): (1 - t * t) ** a * (2 * t) ** b * (1 + t * t) ** (d - a - b)
            for a in range(d + 1) for b in range(d + 1 - a)}


def quotient_factors(ring: TrigRing, p: Poly) -> tuple[Poly, list[tuple[Poly, int]]] | None:
    """A factorisation of ``p`` in the quotient ring (cos² + sin² = 1 of each angle), which the
    normal form (linear in each cosine) hides: ``(unit, [(factor, multiplicity)])`` with
    ``p = unit · Π factor^multiplicity`` exactly (checked), or None when ``p`` is too large
    (beyond :func:`gasing.algebra.budget.factoring_affordable`) or involves no angle.

    With t = tan(θ/2), c = (1 - t²)/(1 + t²) and s = 2t/(1 + t²), ``p · Π (1 + t²)^d`` is a
    polynomial P in the t's (d the degree of p in c, s), factored by FLINT. A factor f of
    degree k in t is the trigonometric polynomial f/(1 + t²)^⌈k/2⌉; two factors of odd degree
    in the same t are merged into one when the degrees do not add up (the quotient ring is
    not a unique factorisation domain: c² = (1 - s)(1 + s)), and a degree P lacks is a root
    at θ = π, the factor 1 + cos θ. Squares and repeated factors come out as multiplicities.
    """

    if not budget.factoring_affordable(len(p), "a quotient-ring factorisation"):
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
    and the other generators (None past :data:`gasing.algebra.budget.HALF_ANGLE_TERMS` terms)."""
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
        if len(P) > budget.HALF_ANGLE_TERMS:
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
    if not budget.factoring_affordable(len(F), "a division in the quotient ring"):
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
    angle (each merge of two odd factors saves one); None when that cannot be done.

    Two distinct odd factors are merged before one is squared, as many copies at once as
    both have: (1 + t)² G² (G odd) becomes ((1 + t) G)², the square of a trigonometric
    polynomial (the 3-UPU wrist's det², issue 18), not (1 + sin θ) · G²/(1 + t²)^k, two
    irreducible factors that each hide the square; and (1 - t)² (1 + t)² becomes cos² θ, not
    (1 - sin θ)(1 + sin θ)."""
    def excess(k: int) -> int:
        return sum(((fk[k] + 1) // 2) * m for _, m, fk in items) - d[k]

    for k in range(len(d)):
        while (over := excess(k)) > 0:
            odd = sorted((i for i, (_, m, fk) in enumerate(items) if fk[k] % 2 and m), key=lambda i: -items[i][1])
            if len(odd) >= 2:
                i, j = odd[0], odd[1]
                (f, m, fk), (g, mg, gk) = items[i], items[j]
                n = min(m, mg, over)
                items[i][1] -= n
                items[j][1] -= n
                items.append([f * g, n, [x + y for x, y in zip(fk, gk)]])
            elif odd and items[odd[0]][1] >= 2:
                f, m, fk = items[odd[0]]
                n = min(m // 2, over)
                items[odd[0]][1] -= 2 * n
                items.append([f * f, n, [2 * x for x in fk]])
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
    what is left without a linear generator goes to sympy's ``factor_list``. Each factor is
    then split further in the quotient ring (:func:`quotient_factors`), and squares hidden
    across factors are put together (:func:`hidden_squares`).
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
    unit, out = hidden_squares(ring, list(merged.items()))
    return const * unit, out


def _sign_sample(ring: TrigRing, count: int = 12, seed: int = 11) -> np.ndarray:
    """Generator values (count × generators) at random real configurations: random angles,
    lengths and parameters, the radicals' and constant angles' own values."""
    rng = random.Random(seed)
    rows = []
    for _ in range(count):
        drawn: dict[Any, float] = {}
        for kind, sym in ring.generator_kinds().values():
            if sym in drawn:
                continue
            if kind == "angle":
                drawn[sym] = rng.uniform(-np.pi, np.pi)
            elif kind in ("length", "param"):
                drawn[sym] = rng.uniform(-3.0, 3.0)
        vals = ring.float_values(drawn)
        rows.append([float(vals.get(i, 0.0)) for i in range(ring.ngens)])
    return np.array(rows)


def _one_sign(f: Poly, points: np.ndarray) -> bool:
    """Whether ``f`` takes one sign (or zero) at the sample points."""
    values = evaluate_float(f, [points[:, i] for i in range(points.shape[1])])
    return not (np.any(values > 0) and np.any(values < 0))


def _square_groups(roots: list[tuple[int, Any, tuple[int, ...]]]) -> Iterator[tuple[tuple[int, ...], Any]]:
    """Groups of factors whose half-angle roots multiply to a trigonometric polynomial: their
    degrees' parities add up to zero in every angle (one factor of even degrees alone, pairs,
    then up to four: (1 + sin θ1)(1 + sin θ2) Q with Q odd in both); ``(indices, root product)``,
    smallest groups first (a caller skips groups that overlap one it took)."""
    import itertools

    largest = 4 if len(roots) <= 12 else 2
    for size in range(1, largest + 1):
        for group in itertools.combinations(roots, size):
            if any(sum(par[k] for _, _, par in group) % 2 for k in range(len(group[0][2]))):
                continue
            H = group[0][1]
            for _, Hj, _ in group[1:]:
                H = H * Hj
            yield tuple(i for i, _, _ in group), H


def _root_over_radical(ring: TrigRing, f: Poly, F: Any, others: list[int], ctx: Any) -> Any:
    """H with F = λ H² modulo r² = k (λ rational), for a half-angle form F linear in one radical
    generator r of ``f``; None when there is no such H (or ``f`` has no radical, or several).

    Writing F = A + r B and H ∝ X + r Y: A = λ(X² + kY²), B = 2λXY, so A² - kB² = λ²(X² - kY²)²
    is a square S² over Q, (A + S)/2 = λX² (or (A - S)/2 = λkY²) a rational multiple u of a
    square X'², and then H = X' + r B/(2u X'), F = u H² exactly (r² = k)."""
    from flint.utils.flint_exceptions import DomainError

    used = [(ir, k) for ir, k in ring.radical_index if f.degree(ring.gens[ir])]
    if len(used) != 1:
        return None
    ir, k = used[0]
    pos = others.index(ir)
    parts: list[dict[tuple[int, ...], Any]] = [{}, {}]
    for exps, coeff in F.to_dict().items():
        if exps[pos] > 1:
            return None
        parts[exps[pos]][exps[:pos] + (0,) + exps[pos + 1:]] = coeff
    A, B = ctx.from_dict(parts[0]), ctx.from_dict(parts[1])
    if B.is_zero() or A.is_zero():
        return None
    r = ctx.gens()[pos]
    try:
        S = ((A * A - B * B * int(k)) / (A * A - B * B * int(k)).leading_coefficient()).sqrt()
    except DomainError:
        return None
    found = []
    for U2 in (A + _scaled_root(A, B, S, k), A - _scaled_root(A, B, S, k)):  # 2λX² or 2λkY²
        if U2.is_zero():
            continue
        u2 = U2.leading_coefficient()  # 2u
        try:
            X = (U2 / u2).sqrt()
        except DomainError:
            continue
        q, rem = divmod(B, X * u2)
        if rem.is_zero():
            found.append((len(q), len(X) + len(q), X + r * q))
    # the two roots differ by the unit r/k: the one with fewer radical terms (√3 c + s, not 3c + √3 s)
    return min(found, key=lambda x: x[:2])[2] if found else None


def _scaled_root(A: Any, B: Any, S: Any, k: Any) -> Any:
    """S scaled so that S² = A² - kB² (S is a root up to a rational constant; the constant is
    fixed by the leading terms, A² - kB² = λ²(X² - kY²)² having a rational square root)."""
    N = A * A - B * B * int(k)
    c = N.leading_coefficient() / (S * S).leading_coefficient()
    num, den = int(c.p), int(c.q)
    rn, rd = _isqrt_exact(num), _isqrt_exact(den)
    if rn is None or rd is None:
        return S * 0
    return S * rn / rd


def _isqrt_exact(n: int) -> int | None:
    """√n when n is a perfect square (n ≥ 0), else None."""
    import math

    if n < 0:
        return None
    r = math.isqrt(n)
    return r if r * r == n else None


def _angle_pairs(ring: TrigRing, p: Poly) -> list[tuple[int, int]]:
    """The (cos, sin) generator pairs of the angles an element involves."""
    degs = p.degrees()
    return [(ic, is_) for ic, is_ in ring.trig_pairs if degs[ic] or degs[is_]]


def hidden_squares(ring: TrigRing, factors: list[tuple[Poly, int]]) -> tuple[flint.fmpq, list[tuple[Poly, int]]]:
    """Squares hidden across irreducible factors: ``(constant, factors)`` with the same product.

    An irreducible f of the quotient ring may be, in half-angle form, a square:
    f = c · H²/(1 + t²)^d, d its trigonometric degree (1 + sin θ = (1 + t)²/(1 + t²); its root
    H is not a trigonometric polynomial when d is odd). Two such factors whose degrees have the
    same parity in every angle multiply to c · P², P = H_f H_g/(1 + t²)^((d_f + d_g)/2) a
    trigonometric polynomial: f^a g^b = c^n P^(2n) f^(a-n) g^(b-n), n = min(a, b) (the 3-UPU
    wrist with a 120° layout: det² came out as (1 + sin θ) times a 48-term factor, each never
    negative). A factor whose degrees are all even is c · P² itself. Factors larger than
    :func:`gasing.algebra.budget.factoring_affordable` allows are left as they are; every
    replacement is checked exactly in the ring."""
    import flint
    from flint.utils.flint_exceptions import DomainError

    const = flint.fmpq(1)
    roots: list[tuple[int, Any, tuple[int, ...]]] = []  # (index, H, parity of the degrees)
    pairs_all = sorted({pr for f, _ in factors for pr in _angle_pairs(ring, f)})
    if not pairs_all:
        return const, factors
    others, ctx, ts = _half_angle_context(ring, pairs_all)
    signs = _sign_sample(ring)
    for i, (f, _) in enumerate(factors):
        if not _angle_pairs(ring, f) or not budget.factoring_affordable(len(f), "a square root"):
            continue
        if not _one_sign(f, signs):  # c·H² never changes sign: a cheap screen before any root
            continue
        d = _angle_degrees(f, pairs_all)
        F = _half_angle_form(f, pairs_all, others, ctx, ts, d)
        if F is None or F.is_zero():
            continue
        try:
            H = (F / F.leading_coefficient()).sqrt()
        except DomainError:  # not a square over Q: maybe over Q(√k)
            H = _root_over_radical(ring, f, F, others, ctx)
            if H is None:
                continue
        roots.append((i, H, tuple(k % 2 for k in d)))
    polys = [f for f, _ in factors]
    mults = [m for _, m in factors]
    extra: list[tuple[Poly, int]] = []
    used: set[int] = set()
    for js, H in _square_groups(roots):
        if any(j in used for j in js):
            continue
        n = min(mults[j] for j in js)
        fg = ring.one
        for j in js:
            fg = ring.reduce(fg * polys[j])
        dk = _angle_degrees(fg, pairs_all)
        P = _from_half_angle(ring, H, others, pairs_all, [k // 2 for k in dk])
        P2 = ring.reduce(P * P)
        if P.is_ground or not P2:
            continue
        c = fg.LC / P2.LC
        if ring.reduce(P2 * c) != fg:  # the identity must hold exactly
            continue
        const *= c**n
        for j in js:
            mults[j] -= n
            used.add(j)
        _, P = P.primitive()
        if P.LC < 0:  # as factor_normal_form's other factors: primitive, positive leading coefficient
            P = -P
        const *= (P2.LC / ring.reduce(P * P).LC) ** n
        extra.append((P, 2 * n))
    result = [(f, m) for f, m in zip(polys, mults) if m] + extra
    merged: dict[Poly, int] = {}
    for f, m in result:
        merged[f] = merged.get(f, 0) + m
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
    leg factor is a genuine singularity that coincides with the leg's, and stays essential;
    one that divides a joint axis's squared length is that leg's own (:func:`_axis_norms`).
    Factoring is complete in the quotient ring within the budget (:func:`factor_normal_form`,
    :func:`quotient_factors`, :func:`hidden_squares`). Returns ``(factors, essential polys
    [(f, m)])``.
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
    axes = _axis_norms(derivation)
    numbers = _split_axis_norms(derivation, kinds, numbers, entries, axes)
    factors = [(entry[0], _factor(derivation, evaluator, entry, leg_polys, axes)) for entry in entries]
    factors += _parametrisation_factors(ring, kinds, derivation.parametrisation)
    merged = _merge_design_factors(factors)
    out = []
    ratio = ring.to_expr(ring.reduce(numbers))
    if not ratio.is_Rational:  # nsimplify rounds a rational below ~1e-30 to 0 (a layout in metres)
        ratio = sp.nsimplify(ratio)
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
        if kind != "essential" or not budget.factoring_affordable(len(q), "a hidden factor's division"):
            k += 1
            continue
        for g in candidates:
            if g == q or len(g) >= len(q) or not _vanishes_where(ring, q, g, derivation.mechanism.parameters):
                continue
            cof = divide_in_quotient(ring, q, g)
            if cof is None:
                continue
            numbers = _split_entry(ring, kinds, entries, k, (g, m, "essential", None), cof, numbers)
            break
        else:
            k += 1
    return _merge_entries(numbers, entries)


def _split_entry(ring: TrigRing, kinds: Mapping[int, tuple[str, Any]], entries: list[_Entry], k: int,
                 divisor: _Entry, cof: Poly, numbers: Poly) -> Poly:
    """Entry ``k`` replaced by its exact divisor (the entry ``divisor``, with entry ``k``'s
    multiplicity) and followed by the classified factors of the cofactor ``cof``, each with
    that multiplicity; the numbers collected so far, updated."""
    m = divisor[1]
    entries[k] = divisor
    rest: list[_Entry] = []
    numbers = _classify(ring, kinds, cof, "essential", None, numbers, rest)
    entries[k + 1:k + 1] = [(f, mf * m, kf, lf) for f, mf, kf, lf in rest]
    return numbers


def _axis_norms(derivation: Derivation) -> dict[Poly, tuple[int, str]]:
    """The irreducible factors (normalised, not numbers) of each joint axis's squared length
    |u|², for the legs' active and passive screws: {factor: (leg index, joint screw name)}
    (the first screw wins).

    An axis written as a cross product (a U joint's ``{cross = [OA, "LEG"]}``) is zero where
    its two vectors are parallel; its squared length is a sum of squares that never changes
    sign, so its real zeros (the axis zero: the leg's screws dependent) are not found by a
    sign change, and the content of the leg's blade (a gcd of Plücker coordinates) need not
    contain it; but Eq. (15) does (the 3-UPU wrist's Π |OA_i × A_iB_i|², issue 18)."""
    ring = derivation.ring
    kinds = generator_kinds(ring)
    out: dict[Poly, tuple[int, str]] = {}
    for j, leg in enumerate(derivation.legs):
        for i in leg.indices("active", "passive"):
            u = _axis(derivation.mechanism.subspace, leg.screws[i])
            if u is None:
                continue
            norm = ring.reduce(sum((ring.one * x * x for x in u), ring.zero))
            if not norm or norm.is_ground or is_number(ring, norm):
                continue
            _, pairs = factor_normal_form(ring, norm)
            for f, _ in pairs:
                if not ({kinds[k][0] for k in _used(f)} <= _NUMBERS | {"param"}):
                    out.setdefault(normalise(ring, f), (j, leg.names[i]))
    return out


def _axis(subspace: str, screw: tuple[Any, ...]) -> tuple[Any, ...] | None:
    """A joint screw's axis direction: a 6-D screw's primary part, or its secondary part when
    that is zero (a slider); a spherical screw itself; a planar slider's (v_x, v_y) (a planar
    revolute's ω_z is constant: None)."""
    if len(screw) == 6:
        v = screw[:3]
        return v if any(v) else screw[3:]
    if subspace == "spherical":
        return screw
    return None if screw[0] else screw[1:]


def _split_axis_norms(derivation: Derivation, kinds: Mapping[int, tuple[str, Any]], numbers: Poly,
                      entries: list[_Entry], axes: Mapping[Poly, tuple[int, str]]) -> Poly:
    """Essential factors that are, or are divisible in the quotient ring by, a factor of a
    joint axis's squared length (:func:`_axis_norms`) become ``leg`` factors of that leg
    (their cofactor stays essential). Returns the numeric part, updated."""
    if not axes:
        return numbers
    ring = derivation.ring
    k = 0
    while k < len(entries):
        q, m, kind, leg = entries[k]
        if kind != "essential":
            k += 1
            continue
        if q in axes:
            entries[k] = (q, m, "leg", axes[q][0])
            k += 1
            continue
        for g, (j, _) in axes.items():
            if g == q or not _degrees_fit(ring, g, q) or not _vanishes_at_complex_zeros(ring, q, g):
                continue
            cof = divide_in_quotient(ring, q, g)
            if cof is None:
                continue
            numbers = _split_entry(ring, kinds, entries, k, (g, m, "leg", j), cof, numbers)
            break
        else:
            k += 1
    return _merge_entries(numbers, entries)


def _vanishes_at_complex_zeros(ring: TrigRing, f: Poly, g: Poly, seed: int = 5) -> bool:
    """Whether ``f`` vanishes (to round-off, :data:`gasing.tolerances.HIDDEN_FACTOR` of the sum
    of its terms' sizes) at the complex zeros of ``g`` along one variable, every other generator
    at random real values, twice: necessary for g | f, and it screens a squared axis length
    (a sum of squares: no real zero to sample) before the exact division. True when ``g``
    involves no variable."""
    kinds = generator_kinds(ring)
    target = _variable_to_solve(kinds, _used(g))
    if target is None:
        return True
    rng = random.Random(seed)
    idx = ring.positions(target)
    for _ in range(2):
        fixed = _random_generator_values(ring, kinds, target, {}, rng)
        _, terms = partial_evaluate(ring, g, fixed)
        roots = _complex_roots(terms, len(idx) == 2)
        if not len(roots):
            return True
        for t in roots[:2]:
            point: dict[int, complex] = dict(fixed)
            if len(idx) == 1:
                point[idx[0]] = complex(t)
            else:
                point[idx[0]], point[idx[1]] = (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)
            value, size = _complex_value(f, point)
            if abs(value) > tolerances.HIDDEN_FACTOR * max(size, tolerances.TINY):
                return False
    return True


def _complex_value(f: Poly, point: Mapping[int, complex]) -> tuple[complex, float]:
    """``(Σ terms, Σ |terms|)`` of ``f`` at a complex point (generator index -> value), on the
    cached float table a generator at a time (numpy), not term by term in Python: the 6-RUS's
    328,409-term condition was screened 24 times at 3.5 s each (#18)."""
    E, C = f.float_arrays()
    terms = C.astype(complex)
    for i in np.nonzero(E.any(axis=0))[0].tolist():
        terms = terms * np.power(complex(point[i]), E[:, i])
    return complex(terms.sum()), float(np.abs(terms).sum())


def _complex_roots(terms: Mapping[Monomial, float], angle: bool) -> np.ndarray:
    """The complex roots of a univariate element given as {exponents: coefficient}: a length's
    (exponents (e,)) or an angle's in t = tan(θ/2) (exponents (e_c, e_s), times (1 + t²)^D)."""
    P = np.polynomial.polynomial
    if not angle:
        deg = max((m[0] for m in terms), default=0)
        coeffs = np.zeros(deg + 1)
        for m, c in terms.items():
            coeffs[m[0]] += c
    else:
        D = max((m[0] + m[1] for m in terms), default=0)
        coeffs = np.zeros(2 * D + 1)
        for (ec, es), c in terms.items():
            term = P.polymul(P.polymul(P.polypow([1.0, 0.0, -1.0], ec), P.polypow([0.0, 2.0], es)),
                             P.polypow([1.0, 0.0, 1.0], D - ec - es))
            coeffs[: len(term)] += float(c) * term
    coeffs = np.trim_zeros(coeffs, "b")
    if len(coeffs) < 2 or not np.all(np.isfinite(coeffs)):
        return np.zeros(0, complex)
    roots = P.polyroots(coeffs)
    return roots[np.abs(1 + roots * roots) > 1e-6] if angle else roots  # t = ±i is no angle


def _degrees_fit(ring: TrigRing, g: Poly, f: Poly) -> bool:
    """Whether g involves no generator f lacks but radicals (necessary for g | f in the ring:
    a radical of g may cancel against its conjugate in f)."""
    radicals = {i for i, _ in ring.radical_index}
    return all(b or not a or i in radicals for i, (a, b) in enumerate(zip(g.degrees(), f.degrees())))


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


def _factor(derivation: Derivation, evaluator: Evaluator, entry: _Entry, leg_polys: Mapping[Poly, str],
            axes: Mapping[Poly, tuple[int, str]] | None = None) -> Factor:
    """The factor of an entry, with its expression (built on first use when large) and meaning."""
    q, m, kind, j = entry
    ring = derivation.ring
    expr = ring.to_expr(q) if len(q) <= 64 else (lambda q=q: ring.to_expr(q))
    if kind == "design":
        meaning = f"degenerate design where {sp.sstr(expr)} = 0"
    elif kind == "leg" and axes and q in axes and axes[q][0] == j:
        meaning = (f"leg {derivation.legs[j].name} singular (the axis of {axes[q][1]} is zero: a factor of its squared "
                   "length, never negative, zero only where that axis vanishes)")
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
