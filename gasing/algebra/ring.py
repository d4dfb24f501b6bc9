"""The polynomial ring the derivation works in (DESIGN §3), on python-flint.

A revolute variable θ enters only through ``c = cos θ`` and ``s = sin θ`` with
``c² + s² = 1``; a prismatic variable is itself a generator; design parameters are
generators when they stay symbolic; a square root of a rational (``sqrt(3)`` in an
equilateral layout) is a generator ``r`` with ``r² = k``; the cosine and sine of a
constant angle outside ℚ(√·) (``cos(3/5)``) are a pair of generators with the same
relation as a variable's. The *normal form* replaces ``c²`` by ``1 - s²`` and ``r²`` by
``k``, so every element is at most linear in each cosine and each radical: a unique
representative, and "no cos appears squared".

The arithmetic is FLINT's (``fmpq_mpoly``, lexicographic order): products, the division
by the relations that gives the normal form, gcds and factorisations are done in C.
:class:`Poly` wraps an ``fmpq_mpoly`` behind the small interface the engine uses (the
same names as sympy's ``PolyElement``: ``iterterms``, ``degree``, ``coeff_wrt``,
``evaluate``, ``exquo``, ``gcd``, ``factor_list`` ...); sympy appears only at the edges
(:meth:`TrigRing.from_expr`, :meth:`TrigRing.to_expr`).
"""

from __future__ import annotations

import math
from fractions import Fraction

import flint
import numpy as np
import sympy as sp

__all__ = ["TrigRing", "Poly", "unit_circle_point", "radicals_in"]


def unit_circle_point(t):
    """Exact rational point (c, s) on the unit circle: c = (1-t²)/(1+t²), s = 2t/(1+t²)."""
    t = sp.Rational(t)
    return (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2)


def radicals_in(exprs):
    """The integers k with ``sqrt(k)`` in the expressions (rationals are made integral)."""
    found = set()
    for e in exprs:
        for p in sp.sympify(e).atoms(sp.Pow):
            if p.exp == sp.Rational(1, 2) and p.base.is_Rational and p.base > 0:
                if p.base.is_Integer:
                    found.add(int(p.base))
                else:  # sqrt(p/q) = sqrt(p q) / q
                    found.add(int(p.base.p * p.base.q))
            elif p.exp == -sp.Rational(1, 2) and p.base.is_Integer and p.base > 0:
                found.add(int(p.base))
    return tuple(sorted(found))


def _fmpq(x):
    """A rational number (int, Fraction, sympy Rational, fmpq) as an ``fmpq``."""
    if isinstance(x, flint.fmpq):
        return x
    if isinstance(x, int):
        return flint.fmpq(x)
    if isinstance(x, Fraction):
        return flint.fmpq(x.numerator, x.denominator)
    if isinstance(x, sp.Rational):
        return flint.fmpq(int(x.p), int(x.q))
    if hasattr(x, "numerator") and hasattr(x, "denominator"):
        return flint.fmpq(int(x.numerator), int(x.denominator))
    raise TypeError(f"not a rational number: {x!r}")


def to_rational(q):
    """An ``fmpq`` as a sympy Rational."""
    return sp.Rational(int(q.p), int(q.q))


class Poly:
    """An element of a :class:`TrigRing` (an ``fmpq_mpoly`` with its ring)."""

    __slots__ = ("p", "R", "_arrays", "_float_terms")

    def __init__(self, p, R):
        self.p = p
        self.R = R
        self._arrays = None
        self._float_terms = None

    # -- arithmetic ----------------------------------------------------------------
    def _other(self, x):
        if isinstance(x, Poly):
            return x.p
        if isinstance(x, flint.fmpq_mpoly):
            return x
        return _fmpq(x)

    def __add__(self, x):
        return Poly(self.p + self._other(x), self.R)

    __radd__ = __add__

    def __sub__(self, x):
        return Poly(self.p - self._other(x), self.R)

    def __rsub__(self, x):
        return Poly(self._other(x) - self.p, self.R)

    def __mul__(self, x):
        return Poly(self.p * self._other(x), self.R)

    __rmul__ = __mul__

    def __neg__(self):
        return Poly(-self.p, self.R)

    def __pos__(self):
        return self

    def __pow__(self, k):
        return Poly(self.p ** int(k), self.R)

    def __truediv__(self, x):
        if isinstance(x, Poly):
            return self.exquo(x)
        return Poly(self.p / _fmpq(x), self.R)

    def __bool__(self):
        return not self.p.is_zero()

    def __eq__(self, x):
        if isinstance(x, Poly):
            return self.p == x.p
        try:
            return self.p == self._other(x)
        except TypeError:
            return NotImplemented

    def __hash__(self):
        # cheap and consistent with ==: equal polynomials agree on all of these
        p = self.p
        if p.is_zero():
            return 0
        lc = p.leading_coefficient()
        return hash((len(p), tuple(int(d) for d in p.degrees()), int(lc.p), int(lc.q)))

    def __len__(self):
        return len(self.p)

    def __str__(self):
        """FLINT's text (generators g0, g1, ... in the ring's order): fast and deterministic."""
        return str(self.p)

    def __repr__(self):
        return sp.sstr(self.R.to_expr(self))

    # -- the PolyElement-like interface --------------------------------------------
    @property
    def ring(self):
        return self.R

    def iterterms(self):
        return zip(self.monoms(), self.p.coeffs())

    def terms(self):
        return list(self.iterterms())

    def itermonoms(self):
        return iter(self.monoms())

    def monoms(self):
        """Exponent tuples (Python ints), in the ring's lex order."""
        return [tuple(map(int, m)) for m in self.p.monoms()]

    def coeffs(self):
        return self.p.coeffs()

    @property
    def LC(self):
        return self.p.leading_coefficient() if self else flint.fmpq(0)

    @property
    def is_ground(self):
        return self.p.is_constant()

    def degrees(self):
        return tuple(map(int, self.p.degrees()))

    def degree(self, x):
        if not self:
            return -1
        return int(self.p.degrees()[self.R.index(x)])

    def coeff_wrt(self, x, k):
        """The coefficient of ``x**k`` (a polynomial in the other generators)."""
        i = self.R.index(x)
        out = {}
        for m, c in self.iterterms():
            if m[i] == k:
                m = list(m)
                m[i] = 0
                out[tuple(m)] = c
        return self.R.from_dict(out)

    def evaluate(self, x, value=None):
        """Substitute values for generators: ``evaluate(x, v)`` or ``evaluate([(x, v), ...])``.

        Returns a sympy Rational when every generator of the element got a value,
        otherwise an element of the same ring.
        """
        pairs = [(x, value)] if value is not None or not isinstance(x, (list, tuple)) else list(x)
        names = self.R._flint_names
        subs = {names[self.R.index(g)]: _fmpq(v) for g, v in pairs}
        q = self.p.subs(subs) if subs else self.p
        if q.is_constant():
            return to_rational(q.leading_coefficient()) if not q.is_zero() else sp.Integer(0)
        return Poly(q, self.R)

    def exquo(self, q):
        """Exact division (raises ``ArithmeticError`` when not exact)."""
        other = self._other(q)
        try:
            return Poly(self.p / other, self.R)
        except Exception as err:  # flint's DomainError
            raise ArithmeticError(f"division not exact: {err}") from None

    def gcd(self, q):
        return Poly(self.p.gcd(self._other(q)), self.R)

    def factor_list(self):
        c, pairs = self.p.factor()
        return c, [(Poly(f, self.R), m) for f, m in pairs]

    def primitive(self):
        """``(content, primitive)`` with an integer-coefficient primitive part."""
        if not self:
            return flint.fmpq(0), self
        coeffs = self.p.coeffs()
        den = math.lcm(*(int(c.q) for c in coeffs))
        num = math.gcd(*(int(c.p) * (den // int(c.q)) for c in coeffs))
        content = flint.fmpq(num, den)
        return content, Poly(self.p / content, self.R)

    def as_expr(self):
        """The sympy expression in the generator symbols (``cos_theta1``, ``sqrt_3`` ...)."""
        syms = self.R.gen_symbols
        terms = []
        for monom, coeff in self.iterterms():
            factors = [syms[i] ** e for i, e in enumerate(monom) if e]
            terms.append(sp.Mul(to_rational(coeff), *factors))
        return sp.Add(*terms)

    # -- numeric -------------------------------------------------------------------
    def float_arrays(self):
        """``(exponents (T, n) int array, coefficients (T,) float array)`` (cached)."""
        if self._arrays is None:
            n = self.R.ngens
            monoms = self.monoms()
            E = np.array(monoms, dtype=np.int64).reshape(len(monoms), n)
            C = np.array([float(c) for c in self.p.coeffs()], dtype=float)
            self._arrays = (E, C)
        return self._arrays

    def __call__(self, *values):
        """Float value at generator values (floats or broadcastable arrays, generator order)."""
        return evaluate_float(self, values)


def evaluate_float(p, values):
    """The value of a ring element at float generator values (scalars or arrays)."""
    if not isinstance(p, Poly):
        return float(p)
    if len(p.p) <= 8 and all(isinstance(v, float) for v in values):
        if p._float_terms is None:  # (coefficient, ((generator, exponent), ...)) per term, cached
            p._float_terms = [(float(c), tuple((i, e) for i, e in enumerate(m) if e)) for m, c in p.iterterms()]
        total = 0.0
        for c, powers in p._float_terms:
            for i, e in powers:
                c *= values[i] ** e
            total += c
        return total
    E, C = p.float_arrays()
    if not len(C):
        return 0.0 * np.asarray(values[0] if values else 0.0, dtype=float)
    arrays = [np.asarray(v, dtype=float) for v in values]
    if all(a.ndim == 0 for a in arrays):
        V = np.array([float(a) for a in arrays])
        return float(C @ np.prod(V[None, :] ** E, axis=1))
    total = 0.0
    powers = {}
    for row, c in zip(E, C):
        term = c
        for i, e in enumerate(row):
            if e:
                key = (i, e)
                if key not in powers:
                    powers[key] = arrays[i] ** int(e)
                term = term * powers[key]
        total = total + term
    return total + 0.0 * np.broadcast_arrays(*arrays)[0]


class TrigRing:
    """Polynomial ring over QQ for a set of configuration variables and parameters.

    Parameters
    ----------
    angles : sequence of sympy.Symbol
        Revolute variables; each gives the generators ``cos_<name>, sin_<name>``.
    lengths : sequence of sympy.Symbol
        Prismatic variables, generators as they are.
    parameters : sequence of sympy.Symbol
        Design parameters kept symbolic.
    radicals : sequence of int
        Square-free integers ``k`` whose ``sqrt(k)`` appears in the geometry.
    constants : sequence of sympy.Expr
        Constant angles α (outside ℚ(√·)) whose ``cos α``, ``sin α`` are generators with
        ``cos² + sin² = 1``, printed as ``cos(α)``, ``sin(α)``.
    """

    def __init__(self, angles=(), lengths=(), parameters=(), radicals=(), constants=()):
        self.angles = tuple(angles)
        self.lengths = tuple(lengths)
        self.parameters = tuple(parameters)
        self.radicals = tuple(radicals)
        self.constants = tuple(constants)
        names = []
        for th in self.angles:
            names += [f"cos_{th.name}", f"sin_{th.name}"]
        names += [v.name for v in self.lengths]
        names += [p.name for p in self.parameters]
        names += [f"sqrt_{k}" for k in self.radicals]
        for i, _ in enumerate(self.constants):
            names += [f"cosk_{i}", f"sink_{i}"]
        if len(set(names)) != len(names):
            raise ValueError(f"clashing generator names: {names}")
        self._names = tuple(names)
        self.ngens = len(names)
        # FLINT's own generator names are ASCII (g0, g1, ...): a variable may be any identifier
        self._flint_names = tuple(f"g{k}" for k in range(len(names)))
        self.ctx = flint.fmpq_mpoly_ctx.get(self._flint_names if names else ("_unused",), "lex")
        self.gens = tuple(Poly(g, self) for g in self.ctx.gens())[: self.ngens]
        self._index = {}
        self.gen_symbols = tuple(sp.Symbol(n) for n in names)
        gens = self.gens
        i = 0
        self.cos, self.sin = {}, {}
        # generator indices (cos, sin) of each angle, (index, k) of each √k, (cos, sin) of each constant angle
        self.trig_pairs = []
        for th in self.angles:
            self.cos[th], self.sin[th] = gens[i], gens[i + 1]
            self.trig_pairs.append((i, i + 1))
            i += 2
        self.gen = {}
        for v in self.lengths + self.parameters:
            self.gen[v] = gens[i]
            i += 1
        self.radical = {}
        self.radical_index = []
        for k in self.radicals:
            self.radical[k] = gens[i]
            self.radical_index.append((i, k))
            i += 1
        self.constant_cos, self.constant_sin = {}, {}
        self.constant_pairs = []
        for a in self.constants:
            self.constant_cos[a], self.constant_sin[a] = gens[i], gens[i + 1]
            self.constant_pairs.append((i, i + 1))
            i += 2
        for k in range(len(gens)):
            self._index[names[k]] = k
        # the relations of the normal form, leading monomials c² and r²
        self._relations = []
        for ic, is_ in self.trig_pairs + self.constant_pairs:
            c, s = gens[ic].p, gens[is_].p
            self._relations.append((ic, c * c + s * s - 1))
        for ir, k in self.radical_index:
            r = gens[ir].p
            self._relations.append((ir, r * r - k))
        # sympy-side names of the generators (used to parse expressions)
        self._sub = {}
        for th in self.angles:
            self._sub[sp.cos(th)] = sp.Symbol(f"cos_{th.name}")
            self._sub[sp.sin(th)] = sp.Symbol(f"sin_{th.name}")
        for v in self.lengths + self.parameters:
            self._sub[v] = sp.Symbol(v.name)
        for k in self.radicals:
            self._sub[sp.sqrt(k)] = sp.Symbol(f"sqrt_{k}")
        for i, a in enumerate(self.constants):
            self._sub[sp.cos(a)] = sp.Symbol(f"cosk_{i}")
            self._sub[sp.sin(a)] = sp.Symbol(f"sink_{i}")
        self._back = {}
        for th in self.angles:
            self._back[sp.Symbol(f"cos_{th.name}")] = sp.cos(th)
            self._back[sp.Symbol(f"sin_{th.name}")] = sp.sin(th)
        for v in self.lengths + self.parameters:
            self._back[sp.Symbol(v.name)] = v
        for k in self.radicals:
            self._back[sp.Symbol(f"sqrt_{k}")] = sp.sqrt(k)
        for i, a in enumerate(self.constants):
            self._back[sp.Symbol(f"cosk_{i}")] = sp.cos(a)
            self._back[sp.Symbol(f"sink_{i}")] = sp.sin(a)
        self._atoms = [self._back[g] for g in self.gen_symbols]
        self._expr_cache = {}
        self.zero = Poly(self.ctx.constant(0), self)
        self.one = Poly(self.ctx.constant(1), self)

    @property
    def ring(self):
        """The ring itself (sympy's ``PolyElement.ring`` spelling)."""
        return self

    def index(self, x):
        """Position of a generator (a generator element, or its name)."""
        if isinstance(x, Poly):
            monoms = x.p.monoms()
            if len(monoms) == 1 and sum(monoms[0]) == 1 and x.p.coeffs()[0] == 1:
                return [int(e) for e in monoms[0]].index(1)
            raise ValueError(f"{x} is not a generator")
        if isinstance(x, int):
            return x
        return self._index[str(x)]

    # -- other rings ---------------------------------------------------------------
    def extended(self, lengths):
        """This ring with more length generators (after its own lengths)."""
        return TrigRing(self.angles, self.lengths + tuple(lengths), self.parameters, self.radicals, self.constants)

    def embed(self, x, other):
        """An element of this ring as an element of ``other`` (which has all its generators)."""
        if not isinstance(x, Poly):
            return other.ground(x)
        if not self.ngens:
            return other.ground(x.p.leading_coefficient() if not x.p.is_zero() else 0)
        images = [other.gens[other.index(name)].p for name in self._names]
        return Poly(x.p.compose(*images, ctx=other.ctx), other)

    def substitute(self, x, other, values):
        """An element of this ring in ``other``: generators ``other`` lacks get ``values[name]``
        (elements of ``other``); the result is reduced to the normal form."""
        images = []
        for name in self._names:
            if name in other._index:
                images.append(other.gens[other.index(name)].p)
            else:
                v = values[name]
                images.append(v.p if isinstance(v, Poly) else other.ground(v).p)
        return other.reduce(Poly(x.p.compose(*images, ctx=other.ctx), other))

    # -- conversion --------------------------------------------------------------
    def from_dict(self, d):
        """An element from ``{exponent tuple: rational coefficient}``."""
        if not d:
            return self.zero
        if not self.ngens:  # a ring without generators holds the rationals
            return self.ground(sum(_fmpq(c) for c in d.values()))
        return Poly(self.ctx.from_dict({tuple(m): _fmpq(c) for m, c in d.items()}), self)

    def ground(self, q):
        return Poly(self.ctx.constant(_fmpq(q)), self)

    def from_expr(self, expr, where="expression"):
        """Convert a sympy expression (polynomial in sin/cos of the angles, the
        lengths, the parameters, the radicals and the constant angles) into the normal form."""
        expr = sp.sympify(expr)
        hit = self._expr_cache.get(expr)
        if hit is not None:
            return hit
        out = self._from_expr(expr, where)
        self._expr_cache[expr] = out
        return out

    def _from_expr(self, expr, where):
        if expr.is_Number:
            return self.ground(expr) if expr.is_Rational else self._bad(expr, where)
        trig = [a for a in expr.atoms(sp.sin, sp.cos) if a.args[0].free_symbols]
        if trig:
            expr = sp.expand_trig(expr)
        expr = sp.expand(expr)
        for k in self.radicals:
            # sqrt(k)/k style terms come as k**(-1/2)
            expr = expr.subs(sp.Pow(k, -sp.Rational(1, 2)), sp.sqrt(k) / k)
        expr = expr.xreplace(self._sub)
        if not expr.free_symbols <= set(self.gen_symbols):
            return self._bad(expr, where)
        try:
            poly = sp.Poly(expr, *self.gen_symbols, domain=sp.QQ) if self.gen_symbols else None
        except Exception:  # noqa: BLE001 - sympy raises several types here
            return self._bad(expr, where)
        if poly is None:
            return self._bad(expr, where)
        return self.reduce(self.from_dict(dict(poly.terms())))

    def _bad(self, expr, where):
        raise ValueError(
            f"{where}: {sp.sstr(expr.xreplace(self._back))} is not a polynomial in the "
            "sines and cosines of the angle variables, the length variables and the "
            "parameters (with rational coefficients and square roots of rationals)"
        )

    def to_expr(self, p, fast=None):
        """The sympy expression of an element, in cos/sin of the angles (built term by term).

        Large elements are assembled the way sympy itself would store them — each term's
        factors and then the terms sorted by sympy's canonical order, so the expression is
        the same (``==``) as ``Add(*[Mul(...)])`` — without re-deriving assumptions for each
        product, which is what makes sympy slow on tens of thousands of terms.
        """
        if not isinstance(p, Poly):  # a plain number
            return to_rational(p) if isinstance(p, flint.fmpq) else sp.sympify(p)
        atoms = self._atoms
        if fast is None:
            fast = len(p.p) > 64
        if not fast:
            terms = []
            for monom, coeff in p.iterterms():
                factors = [atoms[i] ** e if e > 1 else atoms[i] for i, e in enumerate(monom) if e]
                terms.append(sp.Mul(to_rational(coeff), *factors))
            return sp.Add(*terms)
        from sympy.core.basic import _args_sortkey

        powers = {}
        terms = []
        any_unusual = False
        for monom, coeff in p.iterterms():
            factors = []
            for i, e in enumerate(monom):
                if e:
                    key = (i, e)
                    if key not in powers:
                        powers[key] = atoms[i] ** e if e > 1 else atoms[i]
                    factors.append(powers[key])
            factors.sort(key=_args_sortkey)
            c = to_rational(coeff)
            unusual = any(not isinstance(f, (sp.Pow, sp.Symbol, sp.Function)) for f in factors) or any(
                isinstance(f, sp.Pow) and f.base.is_Number for f in factors
            )
            if c != 1:
                factors.insert(0, c)
            if len(factors) == 1:
                terms.append(factors[0])
            elif unusual:
                any_unusual = True
                terms.append(sp.Mul(*factors))  # a number among the atoms: let sympy decide
            else:
                terms.append(sp.Mul._from_args(factors, is_commutative=True))
        if not terms:
            return sp.Integer(0)
        if len(terms) == 1:
            return terms[0]
        rest = [t for t in terms if not t.is_Number]
        if any_unusual or len(rest) + 1 < len(terms) or any(not t.is_Mul and not t.is_Atom and not t.is_Pow and not t.is_Function for t in rest):
            return sp.Add(*terms)  # numbers to add up, or anything unusual: let sympy decide
        numbers = [t for t in terms if t.is_Number and t != 0]
        rest.sort(key=_args_sortkey)
        return sp.Add._from_args(numbers + rest) if numbers or len(rest) > 1 else rest[0]

    # -- normal form -------------------------------------------------------------
    def reduce(self, p):
        """Normal form: no cos squared, no radical squared (division by the relations)."""
        if not isinstance(p, Poly):
            return self.ground(p)
        if not self._relations or p.p.is_zero():
            return p
        q = p.p
        degs = [int(e) for e in q.degrees()]
        changed = False
        for i, rel in self._relations:
            if degs[i] >= 2:
                q = divmod(q, rel)[1]
                changed = True
        return Poly(q, self) if changed else p
