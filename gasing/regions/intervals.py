"""Rigorous interval enclosures of gasing's closed forms, vectorised over boxes (docs/design.md §8).

A closed form is a polynomial in the cosines and sines of the angle variables, the lengths,
the design parameters and a few constants (``sqrt(3)``). :class:`Polynomial` holds it as a
table of exact rational coefficients and exponents over those *generators*, built from the
sympy expression alone (no engine internals), and evaluates it

* in floating point at many points (:meth:`Polynomial.values`) — for sampling;
* as an interval enclosure over many boxes at once (:meth:`Polynomial.enclose`): the
  natural interval extension of the monomial sum intersected with the mean-value form
  ``F(m) + Σ ∂F/∂x_i(X) (X_i - m_i)``, which is second-order tight on small boxes.

Outward rounding: the endpoints are computed in round-to-nearest and then widened by an
a-posteriori bound on the rounding error, ``2 γ_K Σ_t |c_t| Π_g mag(g)^e`` with
``γ_K = K u`` (u the unit roundoff, K the number of roundings along any endpoint: the
products of a term plus the additions of the sum) and ``mag`` the largest magnitude of a
generator's enclosure — the classical bound for sums of products (Higham, *Accuracy and
Stability*, §3.1), doubled for safety, plus a tiny absolute term for underflow. This is as
rigorous as rounding every operation outward with ``np.nextafter`` and ten times faster.
cos/sin of an endpoint are widened by :data:`TRIG_SLACK` (a few ulps of 1, far above libm's
error) and the range of cos/sin over an angle interval includes ±1 whenever the interval
might contain the extremum. Rational coefficients that are not binary floats become
one-ulp intervals. The enclosures therefore contain every exact value of the polynomial on
the box: an enclosure that excludes 0 *proves* that the polynomial has no zero there.

>>> import sympy as sp
>>> x = sp.Symbol("x")
>>> p = Polynomial.from_expr(sp.cos(x) * sp.sin(x), ["x"], ["angle"])
>>> lo, hi = p.enclose(np.array([[0.1]]), np.array([[0.2]]))
>>> bool(lo[0] <= np.sin(0.2) / 2 and np.sin(0.4) / 2 <= hi[0])    # sin x cos x = sin(2x)/2
True
>>> bool(lo[0] > 0)                                                  # no zero in the box: proved
True
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from fractions import Fraction
from typing import Any

import numpy as np
import sympy as sp

from ..algebra.names import angle_names, radical_name
from ..algebra.trigpoly import TrigPoly
from ..errors import GasingError

__all__ = ["Polynomial", "cos_sin_range", "TRIG_SLACK", "RegionError"]

#: Absolute widening of np.cos/np.sin values (4 ulps of 1; libm is within 1 ulp).
TRIG_SLACK = 4 * np.finfo(float).eps

#: An interval enclosure per box: arrays ``(lo, hi)`` of equal shape.
Interval = tuple[np.ndarray, np.ndarray]

_DOWN, _UP = -np.inf, np.inf
HALF_PI = np.pi / 2


class RegionError(GasingError, ValueError):
    """A box, path or scan that cannot be worked on (names what and where)."""


# -- interval primitives on (lo, hi) arrays --------------------------------------------


U = np.finfo(float).eps / 2  # unit roundoff
UNDERFLOW = 1e-290  # absolute slack for underflow (an interval bound's, not tolerances.TINY)
PREFIX_DEPTH = 3  # partial products of up to this many factors are shared between terms


def _mul(a: Interval, b: Interval) -> Interval:
    """Interval product in round-to-nearest (the caller accounts for the rounding)."""
    p1, p2, p3, p4 = a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1]
    lo = np.minimum(p1, p2)
    np.minimum(lo, p3, out=lo)
    np.minimum(lo, p4, out=lo)
    np.maximum(p1, p2, out=p1)
    np.maximum(p1, p3, out=p1)
    np.maximum(p1, p4, out=p1)
    return lo, p1


def _pow(a: Interval, n: int) -> Interval:
    """a**n in round-to-nearest (n - 1 roundings; even powers are >= 0)."""
    if n == 1:
        return a
    if n % 2 == 0:
        hi = np.maximum(np.abs(a[0]), np.abs(a[1]))
        lo = np.where((a[0] <= 0) & (a[1] >= 0), 0.0, np.minimum(np.abs(a[0]), np.abs(a[1])))
        return lo ** n, hi ** n  # pow of a float is within 1 ulp; counted as n roundings
    return _mul(_pow(a, n - 1), a)


def _widen(lo: np.ndarray, hi: np.ndarray, err: np.ndarray) -> Interval:
    """``[lo - err, hi + err]``."""
    return lo - err, hi + err


def cos_sin_range(lo: Any, hi: Any) -> tuple[Interval, Interval]:
    """Rigorous enclosures ``(cos_lo, cos_hi), (sin_lo, sin_hi)`` of cos and sin over [lo, hi]."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    c = np.stack([np.cos(lo), np.cos(hi)])
    s = np.stack([np.sin(lo), np.sin(hi)])
    c_lo, c_hi = c.min(0) - TRIG_SLACK, c.max(0) + TRIG_SLACK
    s_lo, s_hi = s.min(0) - TRIG_SLACK, s.max(0) + TRIG_SLACK
    # quarter-turn multiples k·π/2 that [lo, hi] might contain (a margin makes "might" safe)
    margin = 1e-12 * np.maximum(1.0, np.maximum(np.abs(lo), np.abs(hi)))
    k_lo = np.ceil((lo - margin) / HALF_PI)
    k_hi = np.floor((hi + margin) / HALF_PI)
    full = (k_hi - k_lo) >= 3

    def contains(r: int) -> np.ndarray:  # some k ≡ r (mod 4) in [k_lo, k_hi]
        first = k_lo + np.mod(r - k_lo, 4)
        return full | (first <= k_hi)

    c_hi = np.where(contains(0), 1.0, c_hi)
    c_lo = np.where(contains(2), -1.0, c_lo)
    s_hi = np.where(contains(1), 1.0, s_hi)
    s_lo = np.where(contains(3), -1.0, s_lo)
    clip = lambda x: np.clip(x, -1.0, 1.0)  # noqa: E731
    return (clip(c_lo), clip(c_hi)), (clip(s_lo), clip(s_hi))


def _number_interval(q: Any) -> tuple[float, float]:
    """A number (float, int, Fraction or sympy number) as a float interval containing it."""
    if isinstance(q, float):
        return (q, q)
    if isinstance(q, int):
        q = Fraction(q)
    if not isinstance(q, Fraction):
        q = sp.sympify(q)
        if not q.is_Rational:
            f = float(q.evalf(30))
            return (float(np.nextafter(f, _DOWN)), float(np.nextafter(f, _UP)))
        q = Fraction(int(q.p), int(q.q))
    f = float(q)  # correctly rounded
    if Fraction(f) == q:
        return (f, f)
    return (float(np.nextafter(f, _DOWN)), float(np.nextafter(f, _UP)))


# -- the generators of a box -----------------------------------------------------------


def _dimension_generators(dimensions: Sequence[str], kinds: Sequence[str], by_name: dict[str, Any],
                          slot_of: dict[Any, Any]) -> list[Any]:
    """A placeholder per generator of the box's dimensions — cos and sin of an angle, a length
    itself — recorded in ``slot_of`` (what each replaces)."""
    gens = []
    for name, kind in zip(dimensions, kinds):
        sym = by_name.get(name, sp.Symbol(name))
        if kind == "angle":
            c, s = (sp.Dummy(n) for n in angle_names(name))
            slot_of[sp.cos(sym)], slot_of[sp.sin(sym)] = c, s
            gens += [c, s]
        else:
            g = sp.Dummy(name)
            slot_of[sym] = g
            gens.append(g)
    return gens


def _fixed_generators(fixed: dict[str, Any], by_name: dict[str, Any],
                      slot_of: dict[Any, Any]) -> tuple[list[Any], list[tuple[float, float]]]:
    """A constant generator and its enclosure for each fixed name the expression uses."""
    gens, constants = [], []
    for name, value in fixed.items():
        if name not in by_name:
            continue
        g = sp.Dummy(name)
        slot_of[by_name[name]] = g
        gens.append(g)
        constants.append(_number_interval(value))
    return gens, constants


def _square_root_generators(body: Any, slot_of: dict[Any, Any]) -> tuple[list[Any], list[tuple[float, float]]]:
    """A constant generator and its enclosure for each square root of a rational (``sqrt(3)``)."""
    gens, constants = [], []
    for r in sorted(body.atoms(sp.Pow), key=sp.default_sort_key):
        if r.exp == sp.Rational(1, 2) and r.base.is_Rational and r not in slot_of:
            g = sp.Dummy(radical_name(r.base) if r.base.is_Integer else f"sqrt_({r.base})")
            slot_of[r] = g
            gens.append(g)
            constants.append(_number_interval(r))
    return gens, constants


# -- polynomials over the generators of a box -------------------------------------------


CHUNK = 1 << 13  # box-by-term entries evaluated at once (a cache-sized block: measured fastest)


class _Bundle:
    """The monomial tables of several polynomials over the same generators, stacked, and
    evaluated as interval enclosures over many boxes at once.

    The generators are grouped by dimension (an angle's cosine and sine together, a length
    alone); the constants' powers are folded into the coefficients (box-independent). Per
    group, the enclosures of the distinct monomials in its generators are computed once per
    box and gathered for every term; the product over groups is one vectorised interval
    product per group, the sum per polynomial one segmented sum. The rounding is bounded
    as term by term (any order of the same K multiplications obeys the same γ_K): per
    polynomial ``2 γ_K Σ_t mag(term_t)``, K the largest number of roundings of a term plus
    the number of terms; ``mag(term_t)`` = |c_t| Π mag(g)^e, read from the computed term
    (within a relative γ_K of it, inflated for that)."""

    def __init__(self, polys: Sequence[Polynomial]) -> None:
        live = [p for p in polys if not p.is_zero]
        self.n_out = len(polys)
        self.which = np.array([k for k, p in enumerate(polys) if not p.is_zero], dtype=int)
        slots = polys[0]._slots
        E = np.concatenate([p._exponents for p in live]) if live else np.zeros((0, len(slots)), int)
        cl = np.array([c[0] for p in live for c in p._coeffs], float)
        ch = np.array([c[1] for p in live for c in p._coeffs], float)
        sizes = np.array([len(p.terms) for p in live], int)
        self.starts = np.concatenate([[0], np.cumsum(sizes)[:-1]]).astype(int) if live else np.zeros(0, int)
        count = 1 + np.where(E > 0, E + 1, 0).sum(1) if len(E) else np.zeros(0, int)
        roundings = np.maximum.reduceat(count, self.starts) if live else np.zeros(0)
        self.k_err = 2.0 * (roundings + sizes + 2) * U * (1 + 1e-10)
        self.k_under = UNDERFLOW * (roundings + sizes + 1)
        self.T = len(E)
        # constants folded into the coefficients
        constants = polys[0].constants
        for j, (kind, i) in enumerate(slots):
            if kind == "const" and len(E) and E[:, j].any():
                a, b = _pow((np.full(len(E), constants[i][0]), np.full(len(E), constants[i][1])), 1)
                for row in np.flatnonzero(E[:, j]):
                    pa, pb = _pow((a[row:row + 1], b[row:row + 1]), int(E[row, j]))
                    cl[row], ch[row] = (min(cl[row] * pa[0], cl[row] * pb[0], ch[row] * pa[0], ch[row] * pb[0]),
                                        max(cl[row] * pa[0], cl[row] * pb[0], ch[row] * pa[0], ch[row] * pb[0]))
        self.cl, self.ch = cl, ch
        cf = np.array([float(c) for p in live for c in p._coeff_float], float)
        for j, (kind, i) in enumerate(slots):
            if kind == "const" and len(E):
                cf = cf * (0.5 * (constants[i][0] + constants[i][1])) ** E[:, j]
        self.cf = cf
        self.point = bool(np.all(cl == ch))
        self.neg = cl < 0
        # groups: the slots of one dimension; per group, its distinct monomials and each term's
        self.groups: list[tuple[list[int], np.ndarray, np.ndarray]] = []
        dims: dict[int, list[int]] = {}
        for j, (kind, i) in enumerate(slots):
            if kind != "const":
                dims.setdefault(i, []).append(j)
        for cols in dims.values():
            sub = E[:, cols]
            if not len(E) or not sub.any():
                continue
            uniq, where = np.unique(sub, axis=0, return_inverse=True)
            self.groups.append((cols, uniq, where.reshape(-1)))
        self.groups.sort(key=lambda g: len(g[1]))
        # the partial products shared between terms: level k holds the distinct products of
        # the first k + 1 groups' monomials, each its parent's (level k - 1) times one monomial
        self.levels: list[tuple[np.ndarray, np.ndarray]] = []
        self.final = np.zeros(len(E), int)
        if self.groups:
            W = np.stack([w for _, _, w in self.groups], axis=1)
            previous: np.ndarray = np.zeros(len(E), int)
            for k in range(W.shape[1]):
                uniq_k, first, inv = np.unique(W[:, :k + 1], axis=0, return_index=True, return_inverse=True)
                inv = inv.reshape(-1)
                parent = previous[first]
                self.levels.append((parent, uniq_k[:, k]))
                previous = inv
            self.final = previous

    def _group_table(self, gens: list[Interval], cols: list[int], uniq: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
        """Enclosures (n, U) of the group's distinct monomials over the boxes: per generator a
        table of its powers' enclosures, gathered and multiplied."""
        acc: Interval | None = None
        for j, ks in zip(cols, uniq.T):
            top = int(ks.max())
            if top == 0:
                continue
            lo_p, hi_p = [np.ones(n)], [np.ones(n)]
            for k in range(1, top + 1):
                a, b = _pow(gens[j], k)
                lo_p.append(a)
                hi_p.append(b)
            f = (np.stack(lo_p, 1)[:, ks], np.stack(hi_p, 1)[:, ks])
            acc = f if acc is None else _mul(acc, f)
        return (np.ones((n, len(uniq))), np.ones((n, len(uniq)))) if acc is None else acc

    def values(self, cols: list[np.ndarray], n: int) -> list[np.ndarray]:
        """Floating-point values of each polynomial at n points whose generator values are ``cols`` (not rigorous)."""
        out = [np.zeros(n) for _ in range(self.n_out)]
        if not len(self.which) or n == 0:
            return out
        tables = []
        for gcols, uniq, _ in self.groups:
            t: np.ndarray | None = None
            for j, ks in zip(gcols, uniq.T):
                top = int(ks.max())
                if top == 0:
                    continue
                P = np.empty((n, top + 1))
                P[:, 0] = 1.0
                for k in range(1, top + 1):
                    P[:, k] = P[:, k - 1] * cols[j]
                t = P[:, ks] if t is None else t * P[:, ks]
            tables.append(np.ones((n, len(uniq))) if t is None else t)
        step = max(1, CHUNK // max(self.T, 1))
        res = np.empty((n, len(self.which)))
        for r0 in range(0, n, step):
            r1 = min(n, r0 + step)
            acc = None
            for k, (parent, mono) in enumerate(self.levels):
                f = tables[k][r0:r1][:, mono]
                acc = f if acc is None else acc[:, parent] * f
            terms = self.cf[None, :] * (np.ones((r1 - r0, self.T)) if acc is None else acc[:, self.final])
            res[r0:r1] = np.add.reduceat(terms, self.starts, axis=1)
        for j, w in enumerate(self.which):
            out[w] = res[:, j]
        return out

    def evaluate(self, gens: list[Interval], n: int) -> list[Interval]:
        """Enclosures of each polynomial over the n boxes whose generator enclosures are ``gens``."""
        out: list[Interval] = [(np.zeros(n), np.zeros(n)) for _ in range(self.n_out)]
        if not len(self.which) or n == 0:
            return out
        tables = [self._group_table(gens, cols, uniq, n) for cols, uniq, _ in self.groups]
        T = self.T
        step = max(1, CHUNK // max(T, 1))
        k = len(self.which)
        lo_all, hi_all, mag_all = np.empty((n, k)), np.empty((n, k)), np.empty((n, k))
        for r0 in range(0, n, step):
            r1 = min(n, r0 + step)
            acc: Interval | None = None
            for k, (parent, mono) in enumerate(self.levels):
                tl, th = tables[k]
                f = (tl[r0:r1][:, mono], th[r0:r1][:, mono])
                acc = f if acc is None else _mul((acc[0][:, parent], acc[1][:, parent]), f)
            acc_lo, acc_hi = (None, None) if acc is None else (acc[0][:, self.final], acc[1][:, self.final])
            if acc_lo is None or acc_hi is None:  # constants only
                t_lo, t_hi = np.broadcast_to(self.cl, (r1 - r0, T)), np.broadcast_to(self.ch, (r1 - r0, T))
            elif self.point:
                a, b = acc_lo * self.cl, acc_hi * self.cl
                t_lo, t_hi = np.where(self.neg, b, a), np.where(self.neg, a, b)
            else:
                t_lo, t_hi = _mul((acc_lo, acc_hi), (np.broadcast_to(self.cl, acc_lo.shape),
                                                    np.broadcast_to(self.ch, acc_lo.shape)))
            lo_all[r0:r1] = np.add.reduceat(t_lo, self.starts, axis=1)
            hi_all[r0:r1] = np.add.reduceat(t_hi, self.starts, axis=1)
            mag_all[r0:r1] = np.add.reduceat(np.maximum(np.abs(t_lo), np.abs(t_hi)), self.starts, axis=1)
        err = self.k_err * mag_all + self.k_under
        for j, w in enumerate(self.which):
            out[w] = _widen(lo_all[:, j], hi_all[:, j], err[:, j])
        return out


class Polynomial:
    """A closed form as exact monomials over the generators of a box's dimensions.

    Parameters
    ----------
    dimensions : sequence of str
        Names of the box's dimensions (configuration variables, then any design
        parameters given as intervals).
    kinds : sequence of str
        ``"angle"`` (enters through cos and sin) or ``"length"`` (enters as itself).
    terms : dict
        ``{exponents: Fraction}`` over the generators: for each dimension, in order, two
        exponents for an angle (cos, sin) or one for a length; then one per constant.
    constants : sequence of (float, float)
        Enclosures of the constants (fixed parameter values, square roots).
    """

    def __init__(self, dimensions: Iterable[str], kinds: Iterable[str], terms: Mapping[tuple[int, ...], Any],
                 constants: Iterable[tuple[float, float]] = ()) -> None:
        self.dimensions = tuple(dimensions)
        self.kinds = tuple(kinds)
        self.constants = tuple(constants)
        self.terms = {k: Fraction(v) for k, v in terms.items() if v}
        slots: list[tuple[str, int]] = []
        for i, kind in enumerate(self.kinds):
            slots += [("cos", i), ("sin", i)] if kind == "angle" else [("len", i)]
        slots += [("const", j) for j in range(len(self.constants))]
        self._slots = slots
        keys = sorted(self.terms)
        self._exponents = np.array(keys, dtype=int).reshape(len(keys), len(slots))
        self._coeffs = [_number_interval(self.terms[k]) for k in keys]
        self._coeff_float = np.array([float(self.terms[k]) for k in keys])
        self._gradient: list[Polynomial] | None = None
        self._bundles: dict[tuple[int, ...], _Bundle] | None = None

    # -- construction ---------------------------------------------------------------
    @classmethod
    def from_expr(cls, expr: Any, dimensions: Sequence[str], kinds: Sequence[str], fixed: Mapping[str, Any] | None = None,
                  where: str = "condition") -> Polynomial:
        """From a sympy expression in sin/cos of the angle dimensions, the length dimensions,
        and the names in ``fixed`` (``{name: number}``: substituted as constants)."""
        expr = sp.sympify(expr)
        by_name = {s.name: s for s in expr.free_symbols}
        slot_of: dict[Any, Any] = {}
        gens = _dimension_generators(dimensions, kinds, by_name, slot_of)
        const_gens, constants = _fixed_generators(dict(fixed or {}), by_name, slot_of)
        body = expr.xreplace(slot_of)
        root_gens, root_constants = _square_root_generators(body, slot_of)
        body = body.xreplace(slot_of)
        all_gens = gens + const_gens + root_gens
        leftover = body.free_symbols - set(all_gens)
        if leftover or body.has(sp.sin, sp.cos):
            what = ", ".join(sorted(str(s.name) for s in leftover)) or "a trigonometric term"
            raise RegionError(f"{where}: depends on {what}, which is neither a box dimension nor fixed")
        try:
            poly = sp.Poly(body, *all_gens, domain=sp.QQ)
        except sp.PolynomialError as e:
            raise RegionError(f"{where}: not a polynomial in the box's generators ({e})") from None
        terms = {m: Fraction(int(c.numerator), int(c.denominator)) for m, c in poly.terms()}
        return cls(dimensions, kinds, terms, constants + root_constants)

    @classmethod
    def from_trigpoly(cls, poly: TrigPoly, dimensions: Sequence[str], kinds: Sequence[str],
                      fixed: Mapping[str, Any] | None = None, where: str = "condition") -> Polynomial:
        """From an exact :class:`~gasing.algebra.trigpoly.TrigPoly`, reading its monomial table:
        each generator becomes a slot of a dimension (an angle's cosine or sine, a length), a
        fixed name's constant, or a constant of its own (a radical √p, a constant angle's cosine
        or sine), enclosed exactly as :meth:`from_expr` encloses them."""
        fixed = dict(fixed or {})
        dimensions, kinds = tuple(dimensions), tuple(kinds)
        column: dict[tuple[str, str], int] = {}
        n_slots = 0
        for name, kind in zip(dimensions, kinds):
            if kind == "angle":
                column[("cos", name)], column[("sin", name)] = n_slots, n_slots + 1
                n_slots += 2
            else:
                column[("len", name)] = n_slots
                n_slots += 1
        used = poly.used()
        where_to: dict[int, int] = {}
        constants: list[tuple[float, float]] = []
        for i in used:
            g = poly.gens[i]
            var = g.variable
            key = (g.kind, str(var)) if g.kind in ("cos", "sin") else ("len", str(var))
            if var is not None and key in column:
                where_to[i] = column[key]
            elif var is not None and var in fixed and g.kind not in ("cos", "sin"):
                where_to[i] = n_slots + len(constants)
                constants.append(_number_interval(fixed[var]))
            elif g.is_number:
                where_to[i] = n_slots + len(constants)
                constants.append(_number_interval(g.atom))
            else:
                what = str(var) if g.kind not in ("cos", "sin") else f"{var} (an angle)"
                raise RegionError(f"{where}: depends on {what}, which is neither a box dimension nor fixed")
        width = n_slots + len(constants)
        table = poly.table
        E = np.zeros((len(table), width), dtype=np.int64)
        for i, j in where_to.items():
            E[:, j] = table.exponents[:, i]
        terms = {tuple(row): Fraction(int(c.p), int(c.q)) for row, c in zip(E.tolist(), table.coefficients)}
        return cls(dimensions, kinds, terms, constants)

    @property
    def exponents(self) -> np.ndarray:
        """The exponents, an int array (terms, generators), in sorted term order."""
        return self._exponents

    @property
    def float_coefficients(self) -> np.ndarray:
        """The coefficients rounded to floats, in the order of :attr:`exponents`."""
        return self._coeff_float

    @property
    def is_zero(self) -> bool:
        """No terms: the zero polynomial."""
        return not self.terms

    def derivative(self, i: int) -> Polynomial:
        """∂/∂x_i as a Polynomial (for an angle, −sin ∂/∂cos + cos ∂/∂sin)."""
        out: dict[tuple[int, ...], Any] = {}
        slot = {s: k for k, s in enumerate(self._slots)}
        for monomial, c in self.terms.items():
            m = list(monomial)
            if self.kinds[i] == "angle":
                ic, is_ = slot[("cos", i)], slot[("sin", i)]
                if m[ic]:
                    e = m.copy(); e[ic] -= 1; e[is_] += 1  # noqa: E702
                    out[tuple(e)] = out.get(tuple(e), 0) - c * m[ic]
                if m[is_]:
                    e = m.copy(); e[is_] -= 1; e[ic] += 1  # noqa: E702
                    out[tuple(e)] = out.get(tuple(e), 0) + c * m[is_]
            else:
                k = slot[("len", i)]
                if m[k]:
                    e = m.copy(); e[k] -= 1  # noqa: E702
                    out[tuple(e)] = out.get(tuple(e), 0) + c * m[k]
        return Polynomial(self.dimensions, self.kinds, out, self.constants)

    @property
    def gradient(self) -> list[Polynomial]:
        """The partial derivatives, one per dimension (built once)."""
        if self._gradient is None:
            self._gradient = [self.derivative(i) for i in range(len(self.dimensions))]
        return self._gradient

    # -- evaluation -----------------------------------------------------------------
    def _generator_intervals(self, lo: np.ndarray, hi: np.ndarray) -> list[Interval]:
        """Enclosures of the generators (cos, sin, lengths, constants) over each box (the
        angles' cosines and sines in one vectorised call)."""
        angles = [i for kind, i in self._slots if kind == "cos"]
        if angles:
            (cl, ch), (sl, sh) = cos_sin_range(lo[:, angles], hi[:, angles])
        column = {i: k for k, i in enumerate(angles)}
        gens: list[Interval] = []
        for kind, i in self._slots:
            if kind == "cos":
                k = column[i]
                gens += [(cl[:, k], ch[:, k]), (sl[:, k], sh[:, k])]
            elif kind == "len":
                gens.append((lo[:, i].astype(float), hi[:, i].astype(float)))
            elif kind == "const":
                a, b = self.constants[i]
                gens.append((np.full(lo.shape[0], a), np.full(lo.shape[0], b)))
        return gens

    def _bundle(self, dims: tuple[int, ...]) -> _Bundle:
        """The polynomial and its partial derivatives along ``dims`` as one table (built once)."""
        if self._bundles is None:
            self._bundles = {}
        if dims not in self._bundles:
            self._bundles[dims] = _Bundle([self] + [self.gradient[i] for i in dims])
        return self._bundles[dims]

    def _sum_terms(self, gens: list[Interval], n: int) -> Interval:
        """Rigorous enclosure of the sum of terms given generator enclosures."""
        return self._bundle(()).evaluate(gens, n)[0]

    def natural(self, lo: Any, hi: Any) -> Interval:
        """The natural interval extension over boxes ``lo, hi`` (arrays (N, D))."""
        lo, hi = np.atleast_2d(np.asarray(lo, float)), np.atleast_2d(np.asarray(hi, float))
        return self._sum_terms(self._generator_intervals(lo, hi), lo.shape[0])

    def enclose(self, lo: Any, hi: Any, smear: bool = False, monotone: bool = True) -> Any:
        """A rigorous enclosure ``(lo, hi)`` of the polynomial over each box (arrays (N, D)).

        The natural extension intersected with the mean-value form; with ``monotone``,
        where the gradient's enclosure proves F monotone in some dimensions, the lower
        (upper) bound is taken on the face where those dimensions are at their minimising
        (maximising) ends. With ``smear``, also the array (N, D) of |∂F/∂x_i| · width_i
        over each box (which dimension to split).
        """
        lo, hi = np.atleast_2d(np.asarray(lo, float)), np.atleast_2d(np.asarray(hi, float))
        (a, b), grads = self._enclose(lo, hi)
        widths = hi - lo
        smears = np.zeros(lo.shape)
        inc = np.zeros(lo.shape, bool)
        dec = np.zeros(lo.shape, bool)
        for i, d in grads.items():
            smears[:, i] = np.maximum(np.abs(d[0]), np.abs(d[1])) * widths[:, i]
            inc[:, i] = (d[0] > 0) & (widths[:, i] > 0)
            dec[:, i] = (d[1] < 0) & (widths[:, i] > 0)
        rows = np.flatnonzero((inc | dec).any(1)) if monotone else np.zeros(0, int)
        if len(rows):
            lo_r, hi_r, up, down = lo[rows], hi[rows], inc[rows], dec[rows]
            at_lo = (np.where(up, lo_r, np.where(down, hi_r, lo_r)), np.where(up, lo_r, np.where(down, hi_r, hi_r)))
            at_hi = (np.where(up, hi_r, np.where(down, lo_r, lo_r)), np.where(up, hi_r, np.where(down, lo_r, hi_r)))
            (lower, _), _ = self._enclose(*at_lo)
            (_, upper), _ = self._enclose(*at_hi)
            a = a.copy()
            b = b.copy()
            a[rows] = np.maximum(a[rows], lower)
            b[rows] = np.minimum(b[rows], upper)
        return ((a, b), smears) if smear else (a, b)

    def natural_and_gradient(self, lo: np.ndarray, hi: np.ndarray) -> tuple[Interval, dict[int, Interval]]:
        """The natural extension over boxes and the gradient enclosures ``{dim: (lo, hi)}``
        (the polynomial and its partial derivatives evaluated together, one table)."""
        n = lo.shape[0]
        gens = self._generator_intervals(lo, hi)
        widths = hi - lo
        dims = [i for i, g in enumerate(self.gradient) if np.any(widths[:, i] > 0) and not g.is_zero]
        out = self._bundle(tuple(dims)).evaluate(gens, n)
        return out[0], dict(zip(dims, out[1:]))

    def _enclose(self, lo: np.ndarray, hi: np.ndarray) -> tuple[Interval, dict[int, Interval]]:
        """Natural ∩ mean-value enclosure, and the gradient enclosures ``{dim: (lo, hi)}``."""
        nat, grads = self.natural_and_gradient(lo, hi)
        widths = hi - lo
        if not np.any(widths > 0):
            return nat, grads
        n = lo.shape[0]
        mid = np.clip(0.5 * (lo + hi), lo, hi)
        f_lo, f_hi = self._sum_terms(self._generator_intervals(mid, mid), n)
        mv_lo, mv_hi, mag = f_lo, f_hi, np.maximum(np.abs(f_lo), np.abs(f_hi))
        count = 1
        for i, d in grads.items():
            a, b = lo[:, i] - mid[:, i], hi[:, i] - mid[:, i]  # each within u|.| of the exact
            step = (a - 2 * U * np.abs(a), b + 2 * U * np.abs(b))
            p = _mul(d, step)
            mv_lo, mv_hi = mv_lo + p[0], mv_hi + p[1]
            mag = mag + np.maximum(np.abs(p[0]), np.abs(p[1]))
            count += 2
        mv_lo, mv_hi = _widen(mv_lo, mv_hi, 2.0 * (count + 2) * U * mag + UNDERFLOW)
        return (np.maximum(nat[0], mv_lo), np.minimum(nat[1], mv_hi)), grads

    def _columns(self, points: np.ndarray) -> list[np.ndarray]:
        """The generators' values at points (cos, sin, lengths; constants at their midpoints)."""
        cols: list[np.ndarray] = []
        for kind, i in self._slots:
            if kind == "cos":
                cols += [np.cos(points[:, i]), np.sin(points[:, i])]
            elif kind == "len":
                cols.append(points[:, i])
            elif kind == "const":
                cols.append(np.full(points.shape[0], 0.5 * (self.constants[i][0] + self.constants[i][1])))
        return cols

    def values(self, points: Any) -> np.ndarray:
        """Floating-point values at points (array (N, D)); not rigorous."""
        points = np.atleast_2d(np.asarray(points, float))
        return self._bundle(()).values(self._columns(points), points.shape[0])[0]

    def value_and_gradient(self, points: Any) -> tuple[np.ndarray, np.ndarray]:
        """Floating-point values (N,) and gradient (N, D) at points, from one table; not rigorous."""
        points = np.atleast_2d(np.asarray(points, float))
        dims = tuple(range(len(self.dimensions)))
        out = self._bundle(dims).values(self._columns(points), points.shape[0])
        return out[0], np.stack(out[1:], axis=1)

    def gradient_values(self, points: Any) -> np.ndarray:
        """Floating-point gradient (N, D) at points; not rigorous."""
        points = np.atleast_2d(np.asarray(points, float))
        dims = tuple(range(len(self.dimensions)))
        out = self._bundle(dims).values(self._columns(points), points.shape[0])
        return np.stack(out[1:], axis=1)

    def signs(self, points: Any) -> np.ndarray:
        """Rigorous signs at points: +1, -1, or 0 where the enclosure contains 0."""
        lo, hi = self.natural(points, points)
        return np.where(lo > 0, 1, np.where(hi < 0, -1, 0))

    def __repr__(self) -> str:
        return f"<Polynomial of {len(self.terms)} terms in {', '.join(self.dimensions)}>"
