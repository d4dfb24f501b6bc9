"""The polynomial ring the derivation works in (DESIGN §3), on python-flint.

A revolute variable θ enters only through ``c = cos θ`` and ``s = sin θ`` with
``c² + s² = 1``; a prismatic variable is itself a generator; design parameters are
generators when they stay symbolic; the square roots of rationals (``sqrt(3)`` in an
equilateral layout) are products of the generators ``r_p = √p``, ``r_p² = p``, one for each
prime ``p`` dividing a square-free radicand (``√6 = r_2 r_3``); the cosine and sine of a
constant angle outside ℚ(√·) (``cos(3/5)``) are a pair of generators with the same
relation as a variable's. The *normal form* replaces ``c²`` by ``1 - s²`` and ``r²`` by
``p``, so every element is at most linear in each cosine and each prime radical: a unique
representative, and "no cos appears squared". (The square-free products of distinct primes'
square roots are linearly independent over ℚ, so a basis of products of prime radicals makes
the form unique where radicals depend on each other: √2·√3 − √6 is 0 in the ring, as it is in
value. A radicand k is never a generator itself unless it is prime.)

The arithmetic is FLINT's (``fmpq_mpoly``, lexicographic order): products, the division
by the relations that gives the normal form, gcds and factorisations are done in C.
:class:`Poly` wraps an ``fmpq_mpoly`` behind the small interface the engine uses (the
same names as sympy's ``PolyElement``: ``iterterms``, ``degree``, ``coeff_wrt``,
``evaluate``, ``exquo``, ``gcd``, ``factor_list`` ...); sympy appears only at the edges
(:meth:`TrigRing.from_expr`, :meth:`TrigRing.to_expr`).
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterable, Iterator, Mapping, Sequence
from fractions import Fraction
from typing import Any, NoReturn, TypeAlias

import flint
import numpy as np
import sympy as sp

from .names import angle_names, constant_names, radical_name
from .trigpoly import Generator as GeneratorInfo
from .trigpoly import TrigPoly

__all__ = ["TrigRing", "Poly", "unit_circle_point", "radicals_in", "evaluate_float_scalars"]

#: An exponent tuple, one entry per generator of the ring.
Monomial: TypeAlias = tuple[int, ...]
#: A generator named by its element, its position or its name (``cos_theta1``).
Generator: TypeAlias = "Poly | int | str | sp.Symbol"


def unit_circle_point(t: Any) -> tuple[sp.Rational, sp.Rational]:
    """Exact rational point (c, s) on the unit circle: c = (1-t²)/(1+t²), s = 2t/(1+t²)."""
    t = sp.Rational(t)
    return (1 - t**2) / (1 + t**2), 2 * t / (1 + t**2)


def radicals_in(exprs: Iterable[Any]) -> tuple[int, ...]:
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


def prime_factors(k: int) -> tuple[int, ...]:
    """The distinct primes dividing ``k >= 1``, ascending (the radical basis of ``√k``)."""
    k = int(k)
    if k < 1:
        raise ValueError(f"a radicand must be a positive integer, got {k}")
    return tuple(sorted(int(p) for p, _ in flint.fmpz(k).factor()))


def square_free_part(q: Any) -> tuple[sp.Rational, int]:
    """``(m, k)`` with ``√q = m·√k``, ``m`` rational and ``k`` a square-free integer (``q > 0``)."""
    q = sp.Rational(q)
    if q <= 0:
        raise ValueError(f"not a positive rational: {q}")
    n = int(q.p) * int(q.q)  # √(p/q) = √(p q) / q
    square, k = 1, 1
    for p, e in flint.fmpz(n).factor():
        square *= int(p) ** (int(e) // 2)
        if int(e) % 2:
            k *= int(p)
    return sp.Rational(square, int(q.q)), k


def _fmpq(x: Any) -> flint.fmpq:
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


def to_rational(q: flint.fmpq) -> sp.Rational:
    """An ``fmpq`` as a sympy Rational."""
    return sp.Rational(int(q.p), int(q.q))


class Poly:
    """An element of a :class:`TrigRing` (an ``fmpq_mpoly`` with its ring)."""

    __slots__ = ("p", "R", "_arrays", "_float_terms")
    p: flint.fmpq_mpoly
    R: TrigRing
    _arrays: tuple[np.ndarray, np.ndarray] | None
    _float_terms: list[tuple[float, tuple[tuple[int, int], ...]]] | None

    def __init__(self, p: flint.fmpq_mpoly, R: TrigRing) -> None:
        self.p = p
        self.R = R
        self._arrays = None
        self._float_terms = None

    # -- arithmetic ----------------------------------------------------------------
    def _other(self, x: Any) -> Any:
        if isinstance(x, Poly):
            return x.p
        if isinstance(x, flint.fmpq_mpoly):
            return x
        return _fmpq(x)

    def __add__(self, x: Any) -> Poly:
        return Poly(self.p + self._other(x), self.R)

    __radd__ = __add__

    def __sub__(self, x: Any) -> Poly:
        return Poly(self.p - self._other(x), self.R)

    def __rsub__(self, x: Any) -> Poly:
        return Poly(self._other(x) - self.p, self.R)

    def __mul__(self, x: Any) -> Poly:
        return Poly(self.p * self._other(x), self.R)

    __rmul__ = __mul__

    def __neg__(self) -> Poly:
        return Poly(-self.p, self.R)

    def __pos__(self) -> Poly:
        return self

    def __pow__(self, k: int) -> Poly:
        return Poly(self.p ** int(k), self.R)

    def __truediv__(self, x: Any) -> Poly:
        if isinstance(x, Poly):
            return self.exquo(x)
        return Poly(self.p / _fmpq(x), self.R)

    def __bool__(self) -> bool:
        return not self.p.is_zero()

    def __eq__(self, x: object) -> bool:
        if isinstance(x, Poly):
            return self.p == x.p
        try:
            return self.p == self._other(x)
        except TypeError:
            return NotImplemented

    def __hash__(self) -> int:
        # cheap and consistent with ==: equal polynomials agree on all of these
        p = self.p
        if p.is_zero():
            return 0
        lc = p.leading_coefficient()
        return hash((len(p), tuple(int(d) for d in p.degrees()), int(lc.p), int(lc.q)))

    def __len__(self) -> int:
        return len(self.p)

    def __str__(self) -> str:
        """FLINT's text (generators g0, g1, ... in the ring's order): fast and deterministic."""
        return str(self.p)

    def __repr__(self) -> str:
        return sp.sstr(self.R.to_expr(self))

    # -- the PolyElement-like interface --------------------------------------------
    @property
    def ring(self) -> TrigRing:
        """The ring this element belongs to."""
        return self.R

    def iterterms(self) -> Iterator[tuple[Monomial, flint.fmpq]]:
        return zip(self.monoms(), self.p.coeffs())

    def terms(self) -> list[tuple[Monomial, flint.fmpq]]:
        return list(self.iterterms())

    def itermonoms(self) -> Iterator[Monomial]:
        return iter(self.monoms())

    def monoms(self) -> list[Monomial]:
        """Exponent tuples (Python ints), in the ring's lex order."""
        return [tuple(map(int, m)) for m in self.p.monoms()]

    def coeffs(self) -> list[flint.fmpq]:
        return self.p.coeffs()

    @property
    def LC(self) -> flint.fmpq:
        return self.p.leading_coefficient() if self else flint.fmpq(0)

    @property
    def is_ground(self) -> bool:
        return self.p.is_constant()

    def degrees(self) -> Monomial:
        return tuple(map(int, self.p.degrees()))

    def degree(self, x: Generator) -> int:
        if not self:
            return -1
        return int(self.p.degrees()[self.R.index(x)])

    def coeff_wrt(self, x: Generator, k: int) -> Poly:
        """The coefficient of ``x**k`` (a polynomial in the other generators).

        Computed inside FLINT — the k-th derivative in x at x = 0, over k! — never term by term
        in Python: a normal form of 10⁵ terms takes milliseconds, not seconds (#18)."""
        i = self.R.index(x)
        k = int(k)
        q = self.p
        if k < 0 or q.is_zero() or k > int(q.degrees()[i]):
            return self.R.zero
        for _ in range(k):
            q = q.derivative(i)
        q = q.subs({self.R._flint_names[i]: 0})
        return Poly(q / math.factorial(k) if k > 1 else q, self.R)

    def evaluate(self, x: Any, value: Any = None) -> sp.Rational | Poly:
        """Substitute values for generators: ``evaluate(x, v)`` or ``evaluate([(x, v), ...])``.

        Returns a sympy Rational when every generator of the element got a value,
        otherwise an element of the same ring.
        """
        pairs = [(x, value)] if value is not None or not isinstance(x, (list, tuple)) else list(x)
        names = self.R._flint_names
        subs: dict[str | int, flint.fmpq] = {names[self.R.index(g)]: _fmpq(v) for g, v in pairs}
        q = self.p.subs(subs) if subs else self.p
        if q.is_constant():
            return to_rational(q.leading_coefficient()) if not q.is_zero() else sp.Integer(0)
        return Poly(q, self.R)

    def exquo(self, q: Any) -> Poly:
        """Exact division (raises ``ArithmeticError`` when not exact)."""
        other = self._other(q)
        try:
            return Poly(self.p / other, self.R)
        except Exception as err:  # flint's DomainError
            raise ArithmeticError(f"division not exact: {err}") from None

    def gcd(self, q: Any) -> Poly:
        return Poly(self.p.gcd(self._other(q)), self.R)

    def factor_list(self) -> tuple[flint.fmpq, list[tuple[Poly, int]]]:
        c, pairs = self.p.factor()
        return c, [(Poly(f, self.R), m) for f, m in pairs]

    def primitive(self) -> tuple[flint.fmpq, Poly]:
        """``(content, primitive)`` with an integer-coefficient primitive part."""
        if not self:
            return flint.fmpq(0), self
        # each coefficient p_i/q_i in lowest terms: the content is gcd(p_i)/lcm(q_i)
        coeffs = self.p.coeffs()
        num = math.gcd(*(int(c.p) for c in coeffs))
        den = math.lcm(*(int(c.q) for c in coeffs))
        content = flint.fmpq(num, den)
        return content, Poly(self.p / content, self.R)

    def frozen(self) -> TrigPoly:
        """The element as a :class:`~gasing.algebra.trigpoly.TrigPoly`: the same polynomial with
        its generators' meaning, free of the ring (picklable)."""
        return TrigPoly(self.R.descriptors, self.p)

    def as_expr(self) -> sp.Expr:
        """The sympy expression in the generator symbols (``cos_theta1``, ``sqrt_3`` ...)."""
        syms = self.R.gen_symbols
        terms = []
        for monom, coeff in self.iterterms():
            factors = [syms[i] ** e for i, e in enumerate(monom) if e]
            terms.append(sp.Mul(to_rational(coeff), *factors))
        return sp.Add(*terms)

    # -- numeric -------------------------------------------------------------------
    def float_arrays(self) -> tuple[np.ndarray, np.ndarray]:
        """``(exponents (T, n) int array, coefficients (T,) float array)`` (cached)."""
        if self._arrays is None:
            n = self.R.ngens
            monoms = self.monoms()
            E = np.array(monoms, dtype=np.int64).reshape(len(monoms), n)
            C = np.array([float(c) for c in self.p.coeffs()], dtype=float)
            self._arrays = (E, C)
        return self._arrays

    def __call__(self, *values: Any) -> Any:
        """Float value at generator values (floats or broadcastable arrays, generator order)."""
        return evaluate_float(self, values)


def evaluate_float(p: Poly | Any, values: Sequence[Any]) -> Any:
    """The value of a ring element at float generator values (scalars or arrays)."""
    if not isinstance(p, Poly):
        return float(p)
    if len(p.p) <= 8 and all(isinstance(v, float) for v in values):
        return _evaluate_few_terms(p, values)
    E, C = p.float_arrays()
    if not len(C):
        return 0.0 * np.asarray(values[0] if values else 0.0, dtype=float)
    arrays = [np.asarray(v, dtype=float) for v in values]
    if all(a.ndim == 0 for a in arrays):
        V = np.array([float(a) for a in arrays])
        return float(C @ np.prod(V[None, :] ** E, axis=1))
    return _evaluate_on_arrays(E, C, arrays)


def evaluate_float_scalars(p: Poly | Any, values: Sequence[float]) -> float:
    """:func:`evaluate_float` at Python floats (the caller has checked they are): the same
    value, without checking them again per element."""
    if not isinstance(p, Poly):
        return float(p)
    if len(p.p) <= 8:
        return _evaluate_few_terms(p, values)
    return float(evaluate_float(p, values))


def _evaluate_few_terms(p: Poly, values: Sequence[float]) -> float:
    """A small element at float scalars, term by term in Python (cheaper than numpy there)."""
    if p._float_terms is None:  # (coefficient, ((generator, exponent), ...)) per term, cached
        p._float_terms = [(float(c), tuple((i, e) for i, e in enumerate(m) if e)) for m, c in p.iterterms()]
    total = 0.0
    for c, powers in p._float_terms:
        for i, e in powers:
            c *= values[i] ** e
        total += c
    return total


def _evaluate_on_arrays(E: np.ndarray, C: np.ndarray, arrays: list[np.ndarray]) -> Any:
    """Σ_t C_t Π_i x_i^E_ti over broadcast arrays, each power computed once."""
    total: Any = 0.0
    powers: dict[tuple[int, int], np.ndarray] = {}
    for row, c in zip(E, C):
        term = c
        for i, e in enumerate(row):
            if e:
                key = (i, int(e))
                if key not in powers:
                    powers[key] = arrays[i] ** int(e)
                term = term * powers[key]
        total = total + term
    return total + 0.0 * np.broadcast_arrays(*arrays)[0]


def _cosine_sine_generators(
    gens: Sequence[Poly], angles: Iterable[sp.Expr], positions: Iterator[int]
) -> tuple[dict[sp.Expr, Poly], dict[sp.Expr, Poly], list[tuple[int, int]]]:
    """The cos and sin generators of each angle (variable or constant), at the next two
    positions each: ``({angle: cos}, {angle: sin}, [(cos index, sin index)])``."""
    cos: dict[sp.Expr, Poly] = {}
    sin: dict[sp.Expr, Poly] = {}
    pairs: list[tuple[int, int]] = []
    for a in angles:
        ic, is_ = next(positions), next(positions)
        cos[a], sin[a] = gens[ic], gens[is_]
        pairs.append((ic, is_))
    return cos, sin, pairs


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
        Positive integers ``k`` whose ``sqrt(k)`` appears in the geometry; the ring's radical
        generators are the primes dividing them (:attr:`radicals`), and :meth:`sqrt` gives
        the element of any ``√k`` built from them.
    constants : sequence of sympy.Expr
        Constant angles α (outside ℚ(√·)) whose ``cos α``, ``sin α`` are generators with
        ``cos² + sin² = 1``, printed as ``cos(α)``, ``sin(α)``.
    """

    def __init__(
        self,
        angles: Iterable[sp.Symbol] = (),
        lengths: Iterable[sp.Symbol] = (),
        parameters: Iterable[sp.Symbol] = (),
        radicals: Iterable[int] = (),
        constants: Iterable[sp.Expr] = (),
    ) -> None:
        self.angles: tuple[sp.Symbol, ...] = tuple(angles)
        self.lengths: tuple[sp.Symbol, ...] = tuple(lengths)
        self.parameters: tuple[sp.Symbol, ...] = tuple(parameters)
        # the radical basis: the primes of the radicands given (√6 is r_2 r_3)
        self.radicals: tuple[int, ...] = tuple(sorted({p for k in radicals for p in prime_factors(k)}))
        self.constants: tuple[sp.Expr, ...] = tuple(constants)
        generators = self._generators()
        names = [name for name, _ in generators]
        if len(set(names)) != len(names):
            raise ValueError(f"clashing generator names: {names}")
        self._names = tuple(names)
        self.ngens = len(names)
        # FLINT's own generator names are ASCII (g0, g1, ...): a variable may be any identifier
        self._flint_names = tuple(f"g{k}" for k in range(len(names)))
        self.ctx = flint.fmpq_mpoly_ctx.get(self._flint_names if names else ("_unused",), "lex")
        self.gens: tuple[Poly, ...] = tuple(Poly(g, self) for g in self.ctx.gens())[: self.ngens]
        self._index = {name: k for k, name in enumerate(names)}
        self.gen_symbols: tuple[sp.Symbol, ...] = tuple(sp.Symbol(n) for n in names)
        self._name_generators()
        # the relations of the normal form, leading monomials c² and r²
        self._relations = [(ic, self.gens[ic].p ** 2 + self.gens[is_].p ** 2 - 1)
                           for ic, is_ in self.trig_pairs + self.constant_pairs]
        self._relations += [(ir, self.gens[ir].p ** 2 - k) for ir, k in self.radical_index]
        # sympy's atoms (cos θ, a length, √k, cos α ...) <-> the generator symbols
        self._sub = {atom: sp.Symbol(name) for name, atom in generators}
        self._back = {sp.Symbol(name): atom for name, atom in generators}
        self._atoms = [atom for _, atom in generators]
        self._expr_cache: dict[sp.Expr, Poly] = {}
        self.zero = Poly(self.ctx.constant(0), self)
        self.one = Poly(self.ctx.constant(1), self)

    @classmethod
    def shared(
        cls,
        angles: Iterable[sp.Symbol] = (),
        lengths: Iterable[sp.Symbol] = (),
        parameters: Iterable[sp.Symbol] = (),
        radicals: Iterable[int] = (),
        constants: Iterable[sp.Expr] = (),
    ) -> TrigRing:
        """The ring of these generators, one per set of them in a process (the last
        :data:`SHARED_RINGS` kept): a ring is immutable but for its cache of converted
        expressions, which derivations of the same mechanism then share."""
        return _shared_ring(tuple(angles), tuple(lengths), tuple(parameters), tuple(radicals), tuple(constants))

    def _generators(self) -> list[tuple[str, sp.Expr]]:
        """(name, sympy atom) of every generator in the ring's order: cos and sin of each angle,
        the lengths, the parameters, √k of each radical, cos and sin of each constant angle."""
        out: list[tuple[str, sp.Expr]] = []
        for th in self.angles:
            cos_name, sin_name = angle_names(th.name)
            out += [(cos_name, sp.cos(th)), (sin_name, sp.sin(th))]
        out += [(v.name, v) for v in self.lengths + self.parameters]
        out += [(radical_name(k), sp.sqrt(k)) for k in self.radicals]
        for i, a in enumerate(self.constants):
            cos_name, sin_name = constant_names(i)
            out += [(cos_name, sp.cos(a)), (sin_name, sp.sin(a))]
        return out

    @property
    def descriptors(self) -> tuple[GeneratorInfo, ...]:
        """What each generator stands for, in order (the generators of a
        :class:`~gasing.algebra.trigpoly.TrigPoly`)."""
        out = self.__dict__.get("_descriptors")
        if out is None:
            kinds = self.generator_kinds()
            role = {i: kinds[i][0] for i in kinds}
            for ic, is_ in self.trig_pairs:
                role[ic], role[is_] = "cos", "sin"
            for ic, is_ in self.constant_pairs:
                role[ic], role[is_] = "cosk", "sink"
            out = tuple(GeneratorInfo(role[i], kinds[i][1], self._names[i]) for i in range(self.ngens))
            self.__dict__["_descriptors"] = out
        return out

    def generator_kinds(self) -> dict[int, tuple[str, Any]]:
        """Generator index -> what it stands for: ``("angle", θ)`` (its cos and its sin),
        ``("length", v)``, ``("param", p)``, ``("radical", k)`` or ``("constant", α)``."""
        owners: list[tuple[str, Any]] = [("angle", th) for th in self.angles for _ in "cs"]
        owners += [("length", v) for v in self.lengths] + [("param", p) for p in self.parameters]
        owners += [("radical", k) for k in self.radicals] + [("constant", a) for a in self.constants for _ in "cs"]
        return dict(enumerate(owners))

    def positions(self, owner: Any) -> list[int]:
        """The generator indices of a variable, parameter, radical or constant angle: (cos, sin)
        for an angle, one index otherwise (see :meth:`generator_kinds`)."""
        return [i for i, (_, o) in self.generator_kinds().items() if o == owner]

    def float_values(self, values: Mapping[sp.Symbol, Any]) -> dict[int, Any]:
        """Generator index -> float (or numpy array) value, from values of the ring's symbols:
        an angle gives its cos and sin, a length or parameter itself, √k and a constant angle's
        cos and sin are known. Generators whose symbol has no value are left out."""
        out: dict[int, Any] = {}
        for i, (kind, owner) in self.generator_kinds().items():
            if i in out:
                continue
            if kind == "radical":
                out[i] = math.sqrt(owner)
            elif kind == "constant":
                out[i], out[i + 1] = math.cos(float(owner)), math.sin(float(owner))
            elif owner in values:
                if kind == "angle":
                    out[i], out[i + 1] = np.cos(values[owner]), np.sin(values[owner])
                else:
                    out[i] = values[owner]
        return out

    def _name_generators(self) -> None:
        """The generators by role: ``cos``/``sin`` of each angle, ``gen`` of each length and
        parameter, ``radical`` of each √k, ``constant_cos``/``constant_sin`` of each constant
        angle; and their indices: ``trig_pairs`` (cos, sin), ``radical_index`` (index, k),
        ``constant_pairs`` (cos, sin)."""
        gens = self.gens
        positions = iter(range(self.ngens))
        self.cos, self.sin, self.trig_pairs = _cosine_sine_generators(gens, self.angles, positions)
        self.gen: dict[sp.Symbol, Poly] = {v: gens[next(positions)] for v in self.lengths + self.parameters}
        self.radical: dict[int, Poly] = {}
        self.radical_index: list[tuple[int, int]] = []
        for k in self.radicals:
            i = next(positions)
            self.radical[k] = gens[i]
            self.radical_index.append((i, k))
        self.constant_cos, self.constant_sin, self.constant_pairs = _cosine_sine_generators(
            gens, self.constants, positions
        )

    def sqrt(self, q: Any) -> Poly:
        """The element ``√q`` of a positive rational ``q`` (``m · Π r_p``; raises ``ValueError``
        when a prime of its square-free part is not among the ring's radicals)."""
        m, k = square_free_part(q)
        out = self.ground(m)
        for p in prime_factors(k):
            if p not in self.radical:
                raise ValueError(f"sqrt({k}) needs sqrt({p}), which is not a generator of this ring")
            out = out * self.radical[p]
        return out

    def _radical_symbols(self, expr: sp.Expr) -> dict[sp.Expr, sp.Expr]:
        """Each power ``q**(±1/2)`` of a rational in ``expr`` -> its product of the generator
        symbols of the prime radicals (sympy writes √6, the ring r_2 r_3)."""
        symbol = {k: self.gen_symbols[i] for i, k in self.radical_index}
        out: dict[sp.Expr, sp.Expr] = {}
        for atom in expr.atoms(sp.Pow):
            if not (atom.base.is_Rational and atom.base > 0 and atom.exp in (sp.Rational(1, 2), -sp.Rational(1, 2))):
                continue
            base = atom.base if atom.exp > 0 else 1 / atom.base  # q**(-1/2) = √(1/q)
            m, k = square_free_part(base)
            primes = prime_factors(k)
            if any(p not in symbol for p in primes):
                continue  # left as it is: refused below, naming it
            out[atom] = sp.Mul(m, *(symbol[p] for p in primes))
        return out

    @property
    def ring(self) -> TrigRing:
        """The ring itself (sympy's ``PolyElement.ring`` spelling)."""
        return self

    def index(self, x: Generator) -> int:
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
    def extended(self, lengths: Iterable[sp.Symbol]) -> TrigRing:
        """This ring with more length generators (after its own lengths)."""
        return TrigRing(self.angles, self.lengths + tuple(lengths), self.parameters, self.radicals, self.constants)

    def embed(self, x: Poly | Any, other: TrigRing) -> Poly:
        """An element of this ring as an element of ``other`` (which has all its generators)."""
        if not isinstance(x, Poly):
            return other.ground(x)
        if not self.ngens:
            return other.ground(x.p.leading_coefficient() if not x.p.is_zero() else 0)
        images = [other.gens[other.index(name)].p for name in self._names]
        return Poly(x.p.compose(*images, ctx=other.ctx), other)

    def substitute(self, x: Poly, other: TrigRing, values: Mapping[str, Any]) -> Poly:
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
    def from_dict(self, d: Mapping[Monomial, Any]) -> Poly:
        """An element from ``{exponent tuple: rational coefficient}``."""
        if not d:
            return self.zero
        if not self.ngens:  # a ring without generators holds the rationals
            return self.ground(sum(_fmpq(c) for c in d.values()))
        return Poly(self.ctx.from_dict({tuple(m): _fmpq(c) for m, c in d.items()}), self)

    def ground(self, q: Any) -> Poly:
        return Poly(self.ctx.constant(_fmpq(q)), self)

    def from_expr(self, expr: Any, where: str = "expression") -> Poly:
        """Convert a sympy expression (polynomial in sin/cos of the angles, the
        lengths, the parameters, the radicals and the constant angles) into the normal form."""
        expr = sp.sympify(expr)
        hit = self._expr_cache.get(expr)
        if hit is not None:
            return hit
        out = self._from_expr(expr, where)
        self._expr_cache[expr] = out
        return out

    def _from_expr(self, expr: sp.Expr, where: str) -> Poly:
        if expr.is_Number:
            return self.ground(expr) if expr.is_Rational else self._bad(expr, where)
        trig = [a for a in expr.atoms(sp.sin, sp.cos) if a.args[0].free_symbols]
        if trig:
            expr = sp.expand_trig(expr)
        expr = sp.expand(expr)
        expr = expr.xreplace(self._radical_symbols(expr))  # √6 -> r_2 r_3, 3**(-1/2) -> r_3/3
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

    def _bad(self, expr: sp.Expr, where: str) -> NoReturn:
        raise ValueError(
            f"{where}: {sp.sstr(expr.xreplace(self._back))} is not a polynomial in the "
            "sines and cosines of the angle variables, the length variables and the "
            "parameters (with rational coefficients and square roots of rationals)"
        )

    def to_expr(self, p: Poly | Any, fast: bool | None = None) -> sp.Expr:
        """The sympy expression of an element, in cos/sin of the angles: the expression of its
        :class:`~gasing.algebra.trigpoly.TrigPoly` (``Add`` of ``Mul`` of the atoms, sympy's
        public constructors; ``fast`` is accepted for compatibility and ignored)."""
        if not isinstance(p, Poly):  # a plain number
            return to_rational(p) if isinstance(p, flint.fmpq) else sp.sympify(p)
        return p.frozen().expr

    def cosine_quotient(self, p: Poly, ic: int, is_: int) -> Poly | None:
        """``p / cos θ`` in the quotient ring when cos θ divides ``p`` there without dividing it
        as a polynomial, else None (``ic``, ``is_``: the generator indices of cos θ, sin θ).

        With p = A c + B in normal form (A, B free of c), cos θ divides p iff B vanishes at
        c = 0, s = ±1: then B = (1 - s²) B' = c² B' and p / c = A + c B', again a normal form.
        """
        c, s = self.gens[ic], self.gens[is_]
        if p.degree(c) <= 0 and p.degree(s) < 2:
            return None
        b = p.coeff_wrt(c, 0)
        if not b:
            return None  # p = A c: a polynomial factor, found by a gcd or a factorisation
        if b.evaluate(s, 1) or b.evaluate(s, -1):
            return None
        return self.reduce(p.coeff_wrt(c, 1) + c * b.exquo(1 - s * s))

    # -- normal form -------------------------------------------------------------
    def reduce(self, p: Poly | Any) -> Poly:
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


#: Rings kept by :meth:`TrigRing.shared` (each with its cache of converted expressions).
SHARED_RINGS = 32


@functools.lru_cache(maxsize=SHARED_RINGS)
def _shared_ring(angles: tuple[sp.Symbol, ...], lengths: tuple[sp.Symbol, ...], parameters: tuple[sp.Symbol, ...],
                 radicals: tuple[int, ...], constants: tuple[sp.Expr, ...]) -> TrigRing:
    return TrigRing(angles, lengths, parameters, radicals, constants)
