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
    p = (a[0] * b[0], a[0] * b[1], a[1] * b[0], a[1] * b[1])
    return np.minimum(np.minimum(p[0], p[1]), np.minimum(p[2], p[3])), np.maximum(np.maximum(p[0], p[1]), np.maximum(p[2], p[3]))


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
        """Enclosures of the generators (cos, sin, lengths, constants) over each box."""
        gens: list[Interval] = []
        for kind, i in self._slots:
            if kind == "cos":
                c, s = cos_sin_range(lo[:, i], hi[:, i])
                gens += [c, s]
            elif kind == "len":
                gens.append((lo[:, i].astype(float), hi[:, i].astype(float)))
            elif kind == "const":
                a, b = self.constants[i]
                gens.append((np.full(lo.shape[0], a), np.full(lo.shape[0], b)))
        return gens

    def _sum_terms(self, gens: list[Interval], n: int, cache: dict[str, Any] | None = None) -> Interval:
        """Rigorous enclosure of the sum of terms given generator enclosures (``cache``
        shares the generators' powers between polynomials over the same boxes)."""
        if not self.terms:
            return np.zeros(n), np.zeros(n)
        cache = {} if cache is None else cache
        if "mags" not in cache:
            cache["mags"] = [np.maximum(np.abs(g[0]), np.abs(g[1])) for g in gens]
        mags = cache["mags"]
        powers = cache.setdefault("powers", {})
        mag_powers = cache.setdefault("mag_powers", {})
        prefixes = cache.setdefault("prefixes", {})
        lo, hi, mag = np.zeros(n), np.zeros(n), np.zeros(n)
        roundings = 0
        for e, (cl, ch) in zip(self._exponents, self._coeffs):
            acc: Interval | None = None
            m: Any = None
            count = 1
            key: tuple[tuple[int, int], ...] = ()
            for g in np.flatnonzero(e):
                k = int(e[g])
                key = key + ((int(g), k),)
                count += k + 1
                if key in prefixes:
                    acc, m = prefixes[key]
                    continue
                if (g, k) not in powers:
                    powers[(g, k)] = _pow(gens[g], k)
                    mag_powers[(g, k)] = mags[g] ** k
                acc = powers[(g, k)] if acc is None else _mul(acc, powers[(g, k)])
                m = mag_powers[(g, k)] if m is None else m * mag_powers[(g, k)]
                if len(key) <= PREFIX_DEPTH:
                    prefixes[key] = acc, m
            c = max(abs(cl), abs(ch))
            term: Interval
            if acc is None:
                term, m = (np.full(n, cl), np.full(n, ch)), np.full(n, c)
            elif cl == ch:
                a, b = acc[0] * cl, acc[1] * cl
                term, m = ((a, b) if cl >= 0 else (b, a)), m * c
            else:
                term, m = _mul(acc, (np.full(n, cl), np.full(n, ch))), m * c
            lo, hi, mag = lo + term[0], hi + term[1], mag + m
            roundings = max(roundings, count)
        err = 2.0 * (roundings + len(self.terms) + 2) * U * mag + UNDERFLOW * (roundings + len(self.terms))
        return _widen(lo, hi, err)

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
        """The natural extension over boxes and the gradient enclosures ``{dim: (lo, hi)}``."""
        n = lo.shape[0]
        gens = self._generator_intervals(lo, hi)
        cache: dict[str, Any] = {}
        nat = self._sum_terms(gens, n, cache)
        widths = hi - lo
        grads = {i: g._sum_terms(gens, n, cache) for i, g in enumerate(self.gradient)
                 if np.any(widths[:, i] > 0) and not g.is_zero}
        return nat, grads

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

    def values(self, points: Any) -> np.ndarray:
        """Floating-point values at points (array (N, D)); not rigorous."""
        points = np.atleast_2d(np.asarray(points, float))
        cols: list[np.ndarray] = []
        for kind, i in self._slots:
            if kind == "cos":
                cols += [np.cos(points[:, i]), np.sin(points[:, i])]
            elif kind == "len":
                cols.append(points[:, i])
            elif kind == "const":
                cols.append(np.full(points.shape[0], 0.5 * (self.constants[i][0] + self.constants[i][1])))
        out = np.zeros(points.shape[0])
        powers: dict[tuple[int, int], np.ndarray] = {}
        for e, c in zip(self._exponents, self._coeff_float):
            term = np.full(points.shape[0], c)
            for g, k in enumerate(e):
                if k:
                    if (g, k) not in powers:
                        powers[(g, k)] = cols[g] ** int(k)
                    term = term * powers[(g, k)]
            out = out + term
        return out

    def gradient_values(self, points: Any) -> np.ndarray:
        """Floating-point gradient (N, D) at points; not rigorous."""
        points = np.atleast_2d(np.asarray(points, float))
        return np.stack([g.values(points) if not g.is_zero else np.zeros(points.shape[0]) for g in self.gradient], axis=1)

    def signs(self, points: Any) -> np.ndarray:
        """Rigorous signs at points: +1, -1, or 0 where the enclosure contains 0."""
        lo, hi = self.natural(points, points)
        return np.where(lo > 0, 1, np.where(hi < 0, -1, 0))

    def __repr__(self) -> str:
        return f"<Polynomial of {len(self.terms)} terms in {', '.join(self.dimensions)}>"
