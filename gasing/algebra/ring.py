"""The polynomial ring the derivation works in (DESIGN §3).

A revolute variable θ enters only through ``c = cos θ`` and ``s = sin θ`` with
``c² + s² = 1``; a prismatic variable is itself a generator; design parameters are
generators when they stay symbolic; a square root of a rational (``sqrt(3)`` in an
equilateral layout) is a generator ``r`` with ``r² = k``. The *normal form* replaces
``c²`` by ``1 - s²`` and ``r²`` by ``k``, so every element is at most linear in each
cosine and each radical: a unique representative, and "no cos appears squared".

Working here instead of with trigonometric sympy expressions is what makes the
derivation fast and exact: products are sparse-polynomial products over QQ.
"""

from __future__ import annotations


import sympy as sp
from sympy.polys.orderings import lex
from sympy.polys.rings import PolyRing

__all__ = ["TrigRing", "unit_circle_point", "radicals_in"]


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
    """

    def __init__(self, angles=(), lengths=(), parameters=(), radicals=()):
        self.angles = tuple(angles)
        self.lengths = tuple(lengths)
        self.parameters = tuple(parameters)
        self.radicals = tuple(radicals)
        names = []
        for th in self.angles:
            names += [f"cos_{th.name}", f"sin_{th.name}"]
        names += [v.name for v in self.lengths]
        names += [p.name for p in self.parameters]
        names += [f"sqrt_{k}" for k in self.radicals]
        if len(set(names)) != len(names):
            raise ValueError(f"clashing generator names: {names}")
        self.ring = PolyRing(names, sp.QQ, lex)
        gens = self.ring.gens
        self.gen_symbols = tuple(sp.Symbol(n) for n in names)
        i = 0
        self.cos, self.sin = {}, {}
        self._trig_pairs = []
        for th in self.angles:
            self.cos[th], self.sin[th] = gens[i], gens[i + 1]
            self._trig_pairs.append((i, i + 1))
            i += 2
        self.gen = {}
        for v in self.lengths + self.parameters:
            self.gen[v] = gens[i]
            i += 1
        self.radical = {}
        self._radical_index = []
        for k in self.radicals:
            self.radical[k] = gens[i]
            self._radical_index.append((i, k))
            i += 1
        # sympy-side names of the generators (used to parse expressions)
        self._sub = {}
        for th in self.angles:
            self._sub[sp.cos(th)] = sp.Symbol(f"cos_{th.name}")
            self._sub[sp.sin(th)] = sp.Symbol(f"sin_{th.name}")
        for v in self.lengths + self.parameters:
            self._sub[v] = sp.Symbol(v.name)
        for k in self.radicals:
            self._sub[sp.sqrt(k)] = sp.Symbol(f"sqrt_{k}")
        self._back = {}
        for th in self.angles:
            self._back[sp.Symbol(f"cos_{th.name}")] = sp.cos(th)
            self._back[sp.Symbol(f"sin_{th.name}")] = sp.sin(th)
        for v in self.lengths + self.parameters:
            self._back[sp.Symbol(v.name)] = v
        for k in self.radicals:
            self._back[sp.Symbol(f"sqrt_{k}")] = sp.sqrt(k)
        self._monomial_cache = {}
        self._atoms = [self._back[g] for g in self.gen_symbols]

    # -- conversion --------------------------------------------------------------
    @property
    def zero(self):
        return self.ring.zero

    @property
    def one(self):
        return self.ring.one

    def from_expr(self, expr, where="expression"):
        """Convert a sympy expression (polynomial in sin/cos of the angles, the
        lengths, the parameters and the radicals) into the normal form."""
        expr = sp.sympify(expr)
        if expr.is_Number:
            return self.ring.ground_new(sp.QQ.convert(expr)) if expr.is_Rational else self._bad(expr, where)
        trig = [a for a in expr.atoms(sp.sin, sp.cos) if a.args[0].free_symbols]
        if trig:
            expr = sp.expand_trig(expr)
        expr = sp.expand(expr)
        for k in self.radicals:
            # sqrt(k)/k style terms come as k**(-1/2)
            expr = expr.subs(sp.Pow(k, -sp.Rational(1, 2)), sp.sqrt(k) / k)
        expr = expr.xreplace(self._sub)
        try:
            p = self.ring.from_expr(expr)
        except Exception:  # noqa: BLE001 - sympy raises several types here
            return self._bad(expr, where)
        return self.reduce(p)

    def _bad(self, expr, where):
        raise ValueError(
            f"{where}: {sp.sstr(expr.xreplace(self._back))} is not a polynomial in the "
            "sines and cosines of the angle variables, the length variables and the "
            "parameters (with rational coefficients and square roots of rationals)"
        )

    def to_expr(self, p):
        """The sympy expression of an element, in cos/sin of the angles (built term by term)."""
        if not hasattr(p, "iterterms"):  # a plain number
            return sp.sympify(p)
        atoms = self._atoms
        terms = []
        for monom, coeff in p.iterterms():
            factors = [atoms[i] ** e if e > 1 else atoms[i] for i, e in enumerate(monom) if e]
            terms.append(sp.Mul(sp.Rational(coeff.numerator, coeff.denominator), *factors))
        return sp.Add(*terms)

    # -- normal form -------------------------------------------------------------
    def _reduced_monomial(self, monom):
        cached = self._monomial_cache.get(monom)
        if cached is not None:
            return cached
        R = self.ring
        exps = list(monom)
        factor = R.one
        for ic, is_ in self._trig_pairs:
            q, r = divmod(exps[ic], 2)
            if q:
                exps[ic] = r
                factor = factor * (1 - R.gens[is_] ** 2) ** q
        coeff = 1
        for ir, k in self._radical_index:
            q, r = divmod(exps[ir], 2)
            if q:
                exps[ir] = r
                coeff *= k**q
        out = factor.mul_monom(tuple(exps)) * coeff
        self._monomial_cache[monom] = out
        return out

    def reduce(self, p):
        """Normal form: no cos squared, no radical squared."""
        needs = [i for pair in self._trig_pairs for i in pair[:1]] + [i for i, _ in self._radical_index]
        if not needs:
            return p
        clean = {}
        dirty = []
        for monom, coeff in p.iterterms():
            if any(monom[i] >= 2 for i in needs):
                dirty.append((monom, coeff))
            else:
                clean[monom] = coeff
        if not dirty:
            return p
        out = self.ring.from_dict(clean) if clean else self.ring.zero
        for monom, coeff in dirty:
            out += self._reduced_monomial(monom) * coeff
        return out
