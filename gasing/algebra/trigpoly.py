"""A frozen exact polynomial with the meaning of its generators: what the layers hand each other.

A :class:`TrigPoly` is a python-flint ``fmpq_mpoly`` (lexicographic order) plus one
:class:`Generator` per variable of it, saying what the variable stands for: the cosine or the
sine of an angle variable, a length variable, a design parameter, the square root of a prime
(the radical basis of :mod:`.ring`), or the cosine or sine of a constant angle. From that
alone it gives

* its monomial table (:attr:`TrigPoly.table`: exponents, exact and float coefficients; built
  once) — what interval enclosures, code generation and printing read, instead of parsing a
  sympy expression back into a table;
* its value at float values of the variables, scalars or numpy arrays (:meth:`TrigPoly.evaluate`);
* exact operations: :meth:`~TrigPoly.derivative` (in the normal form again: no cos squared),
  :meth:`~TrigPoly.fix` (exact values substituted), :meth:`~TrigPoly.univariate` (an exact
  ``fmpq_poly`` in one length, or in t = tan(θ/2) for an angle),
  :meth:`~TrigPoly.without_radicals` (the radicals eliminated by resultants);
* :meth:`~TrigPoly.ordered_rows`, its terms in sympy's printing order, from which
  :mod:`gasing.export.printing` writes text and LaTeX without building the expression;
* :attr:`~TrigPoly.expr`, the sympy expression, built on first use (public sympy API only).

A TrigPoly pickles and copies: its state is the generators and the exact terms; the flint
context is looked up again (python-flint keeps one per set of names).
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any, cast

import flint
import numpy as np
import sympy as sp

__all__ = ["Generator", "Table", "TrigPoly", "rational_circle_point", "exact_rational"]

#: Generator kinds standing for numbers (their value is known, not a variable's).
NUMBER_KINDS = frozenset({"radical", "cosk", "sink"})
#: Generator kinds standing for a variable or a parameter itself.
PLAIN_KINDS = frozenset({"length", "param"})


@dataclass(frozen=True)
class Generator:
    """What one variable of a :class:`TrigPoly` stands for.

    ``kind`` is ``"cos"`` or ``"sin"`` (of the angle variable ``owner``, a sympy Symbol),
    ``"length"`` or ``"param"`` (the Symbol ``owner`` itself), ``"radical"`` (√``owner``,
    ``owner`` a prime) or ``"cosk"`` / ``"sink"`` (of the constant angle ``owner``, a sympy
    number). ``name`` is the generator's name (``cos_theta1``, ``d3``, ``sqrt_3``, ``cosk_0``).
    """

    kind: str
    owner: Any
    name: str

    @property
    def atom(self) -> sp.Expr:
        """The sympy expression the generator stands for (``cos(theta1)``, ``d3``, ``sqrt(3)``)."""
        if self.kind in ("cos", "cosk"):
            return sp.cos(self.owner)
        if self.kind in ("sin", "sink"):
            return sp.sin(self.owner)
        if self.kind == "radical":
            return sp.sqrt(self.owner)
        return self.owner

    @property
    def is_number(self) -> bool:
        """A radical or a constant angle's cosine or sine: a known number."""
        return self.kind in NUMBER_KINDS

    @property
    def variable(self) -> str | None:
        """The name of the variable or parameter it belongs to (None for a number)."""
        return None if self.is_number else str(self.owner.name)

    def float_value(self) -> float:
        """The value of a number generator."""
        if self.kind == "radical":
            return math.sqrt(self.owner)
        if self.kind == "cosk":
            return math.cos(float(self.owner))
        if self.kind == "sink":
            return math.sin(float(self.owner))
        raise ValueError(f"{self.name} is a variable, not a number")


@dataclass(frozen=True)
class Table:
    """The monomial table of a polynomial: ``exponents`` (T, n) int64, ``coefficients`` the exact
    rationals (``flint.fmpq``), ``floats`` their nearest doubles and ``fractions`` them as
    integer pairs, in the polynomial's order."""

    exponents: np.ndarray
    coefficients: tuple[Any, ...]
    floats: np.ndarray
    #: the coefficients as (numerator, denominator) Python ints (they hash fast; an fmpq does not)
    fractions: tuple[tuple[int, int], ...] = ()
    #: the exponents as tuples of Python ints, and the doubles as a list (what pure-Python readers read)
    rows: tuple[tuple[int, ...], ...] = ()
    float_list: tuple[float, ...] = ()

    def __len__(self) -> int:
        return len(self.coefficients)


def exact_rational(x: Any) -> flint.fmpq:
    """An exact rational: an int, a Fraction, a sympy Rational, an fmpq, or a float (the binary
    number it is, exactly). Raises ``ValueError`` for anything else (an irrational sympy number)."""
    if isinstance(x, flint.fmpq):
        return x
    if isinstance(x, (bool, np.bool_)):
        raise ValueError(f"not a number: {x!r}")
    if isinstance(x, (int, np.integer)):
        return flint.fmpq(int(x))
    if isinstance(x, (float, np.floating)):
        if not math.isfinite(float(x)):
            raise ValueError(f"not a finite number: {x!r}")
        f = Fraction(float(x))
        return flint.fmpq(f.numerator, f.denominator)
    if isinstance(x, Fraction):
        return flint.fmpq(x.numerator, x.denominator)
    if isinstance(x, sp.Basic) and x.is_Rational:
        return flint.fmpq(int(x.p), int(x.q))
    raise ValueError(f"not an exact rational: {x!r}")


def rational_circle_point(angle: Any) -> tuple[flint.fmpq, flint.fmpq]:
    """An exact point (c, s) of the unit circle for an angle: the rational t of the double
    tan(θ/2) gives c = (1-t²)/(1+t²), s = 2t/(1+t²) (within a few ulps of cos θ, sin θ).
    A pair of rationals is taken as the point itself (and checked: c² + s² = 1)."""
    if isinstance(angle, tuple):
        c, s = (exact_rational(v) for v in angle)
        if c * c + s * s != 1:
            raise ValueError(f"({c}, {s}) is not on the unit circle")
        return c, s
    theta = float(angle)
    if not math.isfinite(theta):
        raise ValueError(f"not a finite angle: {angle!r}")
    theta = math.remainder(theta, 2 * math.pi)
    if abs(theta) >= math.pi - 1e-300:  # θ = ±π: t = ∞
        return flint.fmpq(-1), flint.fmpq(0)
    t = exact_rational(math.tan(theta / 2))
    d = 1 + t * t
    return (1 - t * t) / d, 2 * t / d


def _context(n: int) -> flint.fmpq_mpoly_ctx:
    """The flint context of ``n`` variables (ASCII names g0, g1, ...; one per n, cached by flint)."""
    return flint.fmpq_mpoly_ctx.get(tuple(f"g{k}" for k in range(n)) or ("_unused",), "lex")


def _trig_pairs(gens: Sequence[Generator]) -> list[tuple[int, int]]:
    """(cos index, sin index) of each angle and constant angle (cos first, sin next)."""
    out = []
    for i, g in enumerate(gens):
        if g.kind in ("cos", "cosk"):
            j = i + 1
            if j >= len(gens) or gens[j].kind != ("sin" if g.kind == "cos" else "sink") or gens[j].owner != g.owner:
                raise ValueError(f"generator {g.name} is not followed by the sine of the same angle")
            out.append((i, j))
    return out


class TrigPoly:
    """A frozen polynomial over ℚ in generators with a meaning (see the module's docstring).

    Parameters
    ----------
    gens : sequence of Generator
        One per variable of ``poly``, in order; an angle's (constant angle's) cosine is
        followed by its sine.
    poly : flint.fmpq_mpoly
        The polynomial, in a context of ``len(gens)`` variables (or a rational for none).
    """

    __slots__ = ("gens", "_p", "_cache", "__weakref__")
    gens: tuple[Generator, ...]
    _p: flint.fmpq_mpoly
    _cache: dict[str, Any]

    def __init__(self, gens: Sequence[Generator], poly: Any) -> None:
        gens = tuple(gens)
        ctx = _context(len(gens))
        if not isinstance(poly, flint.fmpq_mpoly):
            poly = ctx.constant(exact_rational(poly))
        elif poly.context() is not ctx:
            if poly.context().nvars() != max(len(gens), 1):
                raise ValueError(f"{poly.context().nvars()} variables for {len(gens)} generators")
            poly = ctx.from_dict(poly.to_dict())
        object.__setattr__(self, "gens", gens)
        object.__setattr__(self, "_p", poly)
        object.__setattr__(self, "_cache", {})
        _trig_pairs(gens)  # checks the layout

    @classmethod
    def from_terms(cls, gens: Sequence[Generator], terms: Mapping[tuple[int, ...], Any]) -> TrigPoly:
        """From ``{exponent tuple: rational}``."""
        gens = tuple(gens)
        ctx = _context(len(gens))
        if not gens:
            return cls(gens, sum((exact_rational(c) for c in terms.values()), flint.fmpq(0)))
        return cls(gens, ctx.from_dict({tuple(m): exact_rational(c) for m, c in terms.items() if c}))

    # -- immutability, pickling, comparison ------------------------------------------
    def __setattr__(self, name: str, value: object) -> None:
        raise AttributeError(f"TrigPoly is frozen: cannot set {name!r}")

    def __reduce__(self) -> tuple[Any, ...]:
        terms = {m: (int(c.p), int(c.q)) for m, c in self.terms()}
        return (_rebuild, (self.gens, terms))

    def __copy__(self) -> TrigPoly:
        return self

    def __deepcopy__(self, memo: dict[int, Any]) -> TrigPoly:
        return self

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, TrigPoly):
            return NotImplemented
        return self.gens == other.gens and self._p == other._p

    def __hash__(self) -> int:
        return hash((self.gens, len(self), tuple(self.table.exponents[:1].ravel()) if len(self) else ()))

    def __len__(self) -> int:
        return 0 if self._p.is_zero() else len(self._p)

    def __bool__(self) -> bool:
        return not self._p.is_zero()

    @property
    def poly(self) -> flint.fmpq_mpoly:
        """The flint polynomial."""
        return self._p

    @property
    def names(self) -> tuple[str, ...]:
        """The generators' names, in order."""
        return tuple(g.name for g in self.gens)

    @property
    def is_constant(self) -> bool:
        return bool(self._p.is_constant())

    def variables(self) -> tuple[str, ...]:
        """The names of the variables and parameters the polynomial depends on, in generator order."""
        used = self.used()
        out: list[str] = []
        for i in used:
            v = self.gens[i].variable
            if v is not None and v not in out:
                out.append(v)
        return tuple(out)

    def used(self) -> tuple[int, ...]:
        """Indices of the generators that occur."""
        out = self._cache.get("used")
        if out is None:
            if not self:
                out = ()
            else:
                degs = self._p.degrees()
                out = tuple(i for i in range(len(self.gens)) if int(degs[i]) > 0)
            self._cache["used"] = out
        return out

    def terms(self) -> Iterator[tuple[tuple[int, ...], flint.fmpq]]:
        """``(exponents, coefficient)`` of each term, in the polynomial's (lex) order."""
        if not self:
            return iter(())
        if not self.gens:
            return iter([((), self._p.leading_coefficient())])
        return zip((tuple(map(int, m)) for m in self._p.monoms()), self._p.coeffs())

    # -- the table ----------------------------------------------------------------------
    @property
    def table(self) -> Table:
        """The monomial table (built once)."""
        t = self._cache.get("table")
        if t is None:
            n = len(self.gens)
            rows = list(self.terms())
            monoms = tuple(m for m, _ in rows)
            E = np.array(monoms, dtype=np.int64).reshape(len(rows), n)
            coeffs = tuple(c for _, c in rows)
            fractions = tuple((int(c.p), int(c.q)) for c in coeffs)
            floats = tuple(p / q for p, q in fractions)  # correctly rounded
            t = self._cache["table"] = Table(E, coeffs, np.array(floats, dtype=float), fractions, monoms, floats)
        return t

    def __str__(self) -> str:
        """Deterministic text: flint's, with the generators' own names."""
        if not self.gens:
            return str(self._p)
        text = self._p.str()
        for k in range(len(self.gens) - 1, -1, -1):  # g10 before g1
            text = text.replace(f"g{k}", self.gens[k].name)
        return text

    def __repr__(self) -> str:
        return f"<TrigPoly: {len(self)} terms in {', '.join(self.names[i] for i in self.used()) or 'no generators'}>"

    # -- float evaluation ----------------------------------------------------------------
    def generator_values(self, values: Mapping[Any, Any]) -> list[Any]:
        """Float (or array) value of every generator used, from values of the variables and
        parameters by name or Symbol (numbers are known). Unused generators get 0.0."""
        by_name = {(k if isinstance(k, str) else k.name): v for k, v in values.items()}
        out: list[Any] = [0.0] * len(self.gens)
        used = set(self.used())
        for i, g in enumerate(self.gens):
            if i not in used:
                continue
            if g.is_number:
                out[i] = g.float_value()
                continue
            name = g.variable
            if name not in by_name:
                raise KeyError(f"no value for {name}")
            v = by_name[name]
            if g.kind == "cos":
                out[i] = np.cos(v)
            elif g.kind == "sin":
                out[i] = np.sin(v)
            else:
                out[i] = v
        return out

    def evaluate(self, values: Mapping[Any, Any]) -> Any:
        """The value at float values (scalars or broadcastable arrays) of the variables and
        parameters (angles in radians); an array has the broadcast shape of all the values given."""
        out = self.evaluate_generators(self.generator_values(values))
        shape = np.broadcast_shapes(*(np.shape(v) for v in values.values()))
        return out if shape == () else out + np.zeros(shape)

    def evaluate_generators(self, gvals: Sequence[Any]) -> Any:
        """The value at values of the generators (in order; scalars or arrays)."""
        t = self.table
        arrays = [np.asarray(v, dtype=float) for v in gvals]
        if not len(t):
            shape = np.broadcast_shapes(*(a.shape for a in arrays)) if arrays else ()
            return 0.0 if shape == () else np.zeros(shape)
        if all(a.ndim == 0 for a in arrays) and len(t) <= 10_000:
            V = np.array([float(a) for a in arrays]) if arrays else np.zeros(0)
            return float(t.floats @ np.prod(V[None, :] ** t.exponents, axis=1)) if arrays else float(t.floats.sum())
        out = _evaluate_on_arrays(t.exponents, t.floats, arrays)
        return float(out) if out.shape == () else out

    # -- exact operations ------------------------------------------------------------------
    def _relations(self) -> list[tuple[int, flint.fmpq_mpoly]]:
        gens = _context(len(self.gens)).gens()
        rels = [(ic, gens[ic] ** 2 + gens[is_] ** 2 - 1) for ic, is_ in _trig_pairs(self.gens)]
        rels += [(i, gens[i] ** 2 - int(g.owner)) for i, g in enumerate(self.gens) if g.kind == "radical"]
        return rels

    def _reduced(self, q: flint.fmpq_mpoly) -> flint.fmpq_mpoly:
        """The normal form: no cosine squared, no radical squared."""
        if q.is_zero() or not self.gens:
            return q
        for i, rel in self._relations():
            if int(q.degrees()[i]) >= 2:
                q = divmod(q, rel)[1]
        return q

    def _positions(self, var: Any) -> list[int]:
        name = var if isinstance(var, str) else var.name
        out = [i for i, g in enumerate(self.gens) if g.variable == name]
        if not out:
            raise KeyError(f"{name} is not a variable or parameter of this polynomial "
                           f"(its generators: {', '.join(self.names)})")
        return out

    def derivative(self, var: Any) -> TrigPoly:
        """∂/∂var (an angle: d cos θ = -sin θ dθ, d sin θ = cos θ dθ), in the normal form."""
        idx = self._positions(var)
        if not self.gens:
            return self
        names = _context(len(self.gens)).names()
        if len(idx) == 1:
            return TrigPoly(self.gens, self._p.derivative(names[idx[0]]))
        ic, is_ = idx
        gens = _context(len(self.gens)).gens()
        d = -gens[is_] * self._p.derivative(names[ic]) + gens[ic] * self._p.derivative(names[is_])
        return TrigPoly(self.gens, self._reduced(d))

    def fix(self, values: Mapping[Any, Any]) -> TrigPoly:
        """Exact values substituted for variables or parameters (by name or Symbol): a length
        or parameter an exact rational (a float is the binary number it is), an angle a float
        (taken at :func:`rational_circle_point`) or an exact point ``(cos, sin)``. The result
        keeps only the other generators."""
        subs: dict[int, flint.fmpq] = {}
        for k, v in values.items():
            idx = self._positions(k)
            if len(idx) == 2:
                subs[idx[0]], subs[idx[1]] = rational_circle_point(v)
            else:
                subs[idx[0]] = exact_rational(v)
        if not subs:
            return self
        ctx = _context(len(self.gens))
        q = self._p.subs({ctx.names()[i]: v for i, v in subs.items()})
        keep = [i for i in range(len(self.gens)) if i not in subs]
        return _project(self, q, keep)

    def split_generators(self, dims: Sequence[Any]) -> tuple[int, ...]:
        """The indices of the generators of the variables or parameters ``dims`` (an angle's
        cosine and sine, a length itself), in generator order: the key layout of :meth:`split`."""
        idx: set[int] = set()
        for d in dims:
            idx.update(self._positions(d))
        return tuple(sorted(idx))

    def split(self, dims: Sequence[Any]) -> dict[tuple[int, ...], TrigPoly]:
        """The polynomial as a polynomial in the generators of ``dims`` (variables or
        parameters by name or Symbol) with coefficients in the others:
        ``{exponents: coefficient}``, the exponents those of :meth:`split_generators` (in that
        order), each coefficient a TrigPoly over the remaining generators (an angle's cosine
        and sine leave together, so the layout holds). Exactly
        ``self == Σ Π gᵢ^eᵢ · coefficient``; the keys in decreasing lexicographic order, the
        zero polynomial splits into ``{}``."""
        idx = self.split_generators(dims)
        chosen = set(idx)
        keep = [i for i in range(len(self.gens)) if i not in chosen]
        gens = tuple(self.gens[i] for i in keep)
        groups: dict[tuple[int, ...], dict[tuple[int, ...], flint.fmpq]] = {}
        for m, c in self.terms():
            groups.setdefault(tuple(m[i] for i in idx), {})[tuple(m[i] for i in keep)] = c
        return {key: TrigPoly.from_terms(gens, groups[key]) for key in sorted(groups, reverse=True)}

    def numbers_fixed(self) -> TrigPoly:
        """The constant angles' cosines and sines substituted by the rational point of the
        circle nearest the angle (see :func:`rational_circle_point`); radicals stay exact."""
        pairs = [(ic, is_) for ic, is_ in _trig_pairs(self.gens) if self.gens[ic].kind == "cosk"]
        if not pairs:
            return self
        ctx = _context(len(self.gens))
        subs: dict[str | int, Any] = {}
        for ic, is_ in pairs:
            c, s = rational_circle_point(float(self.gens[ic].owner))
            subs[ctx.names()[ic]], subs[ctx.names()[is_]] = c, s
        q = self._p.subs(subs)
        keep = [i for i in range(len(self.gens)) if ctx.names()[i] not in subs]
        return _project(self, q, keep)

    def without_radicals(self) -> TrigPoly:
        """A polynomial free of radicals whose zeros contain this one's: the resultant with
        r² - p for each radical r = √p (the product of the conjugates, up to sign)."""
        out = self
        while True:
            rad = [i for i in out.used() if out.gens[i].kind == "radical"]
            if not rad:
                keep = [k for k, g in enumerate(out.gens) if g.kind != "radical"]
                return out if len(keep) == len(out.gens) else _project(out, out._p, keep)
            i = rad[0]
            ctx = _context(len(out.gens))
            r = ctx.gens()[i]
            q = out._p.resultant(r * r - int(out.gens[i].owner), ctx.names()[i])
            out = _project(out, q, [k for k in range(len(out.gens)) if k != i])

    def half_angle_degree(self, var: Any) -> int:
        """For an angle, the largest total degree D in its (cos, sin): the univariate in
        t = tan(θ/2) is the polynomial times (1 + t²)^D."""
        idx = self._positions(var)
        if len(idx) != 2:
            raise ValueError(f"{var} is not an angle")
        ic, is_ = idx
        return max((m[ic] + m[is_] for m, _ in self.terms()), default=0)

    def univariate(self, var: Any) -> flint.fmpq_poly:
        """The exact univariate of a polynomial in one variable only: in the length itself, or
        in t = tan(θ/2) for an angle (c = (1-t²)/(1+t²), s = 2t/(1+t²), times (1 + t²)^D, D of
        :meth:`half_angle_degree`; its degree is below 2D exactly when θ = π is a zero).
        Raises ``ValueError`` when another generator occurs (fix it first)."""
        idx = self._positions(var)
        other = [self.gens[i].name for i in self.used() if i not in idx]
        if other:
            raise ValueError(f"not univariate in {var}: it also depends on {', '.join(other)}")
        if len(idx) == 1:
            coeffs: dict[int, flint.fmpq] = {}
            for m, c in self.terms():
                coeffs[m[idx[0]]] = c
            deg = max(coeffs, default=0)
            return flint.fmpq_poly([coeffs.get(k, 0) for k in range(deg + 1)])
        ic, is_ = idx
        D = self.half_angle_degree(var)
        one_minus, two_t, one_plus = flint.fmpq_poly([1, 0, -1]), flint.fmpq_poly([0, 2]), flint.fmpq_poly([1, 0, 1])
        total = flint.fmpq_poly([])
        for m, c in self.terms():
            total += c * one_minus ** m[ic] * two_t ** m[is_] * one_plus ** (D - m[ic] - m[is_])
        return total

    # -- printing order and the sympy view -------------------------------------------------
    def _number_parts(self) -> tuple[list[int], dict[tuple[int, ...], tuple[sp.Expr, sp.Expr, complex]]]:
        """The number generators, and per number part that occurs (their exponents) the
        part as sympy folds it: ``(its rational, the rest, its complex value)``."""
        numbers = [i for i, g in enumerate(self.gens) if g.is_number]
        cache: dict[tuple[int, ...], tuple[sp.Expr, sp.Expr, complex]] = {}
        if numbers:
            keys = set(map(tuple, self.table.exponents[:, numbers].tolist()))
        else:
            keys = {()} if len(self) else set()
        for nkey in keys:
            part = sp.Mul(*(self.gens[i].atom ** e for i, e in zip(numbers, nkey) if e))
            nr, rest = part.as_coeff_Mul()
            cache[nkey] = (nr, rest, complex(part))
        return numbers, cache

    def printing_order(self) -> list[int]:
        """The table's row indices in sympy's printing order (see :meth:`ordered_rows`):
        computed from the exponents and the coefficients' values alone (no sympy term is built)."""
        known: list[int] | None = self._cache.get("order")
        if known is not None:
            return known
        t = self.table
        order: list[int] = []
        symbolic = [i for i, g in enumerate(self.gens) if not g.is_number]
        by_key = sorted(symbolic, key=lambda i: sp.default_sort_key(self.gens[i].atom))
        numbers, parts = self._number_parts()
        if len(t):
            # each term's coefficient as sympy ranks it: the complex value of rational × number part
            if numbers:
                part_keys = list(map(tuple, t.exponents[:, numbers].tolist()))
            else:
                part_keys = [()] * len(t)
            values = np.empty(len(t), dtype=complex)
            for k, ((p, q), nkey) in enumerate(zip(t.fractions, part_keys)):
                nr, _, value = parts[nkey]
                values[k] = value * (p / q if nr == 1 else (p * int(nr.p)) / (q * int(nr.q)))
            # Expr._parse_order: (negated lex monomial, noncommutative part, coefficient
            # ((is complex, imag), (real, imag))); np.lexsort is stable and takes the primary key last
            columns = [values.real, values.imag, values.imag != 0]
            columns += [-t.exponents[:, i] for i in reversed(by_key)]
            order = np.lexsort(columns).tolist()
        self._cache["order"] = order
        return order

    def ordered_rows(self) -> list[tuple[tuple[sp.Rational, sp.Expr], tuple[sp.Expr, ...]]]:
        """The terms as sympy prints them: ``[((rational, number part), (factor, ...))]`` in
        sympy's lexicographic order (``as_ordered_terms(order="lex")``; the symbols sorted by
        ``default_sort_key``, a term's number part the product of its radicals and constant
        cosines, which sympy folds: √2·√3 is √6), factors in sympy's order. Built from the
        table, without the expression."""
        rows = self._cache.get("rows")
        if rows is None:
            rows = self._cache["rows"] = self._rows(self.printing_order())
        return rows

    def _rows(self, indices: Sequence[int]) -> list[tuple[tuple[sp.Rational, sp.Expr], tuple[sp.Expr, ...]]]:
        """The printed rows of the table's rows ``indices``, in that order."""
        t = self.table
        symbolic = [i for i, g in enumerate(self.gens) if not g.is_number]
        numbers, parts = self._number_parts()
        # every power that occurs, built once and ranked once by sympy's factor order
        powers: dict[tuple[int, int], sp.Expr] = {}
        for i in symbolic:
            for e in np.unique(t.exponents[:, i]).tolist():
                if e:
                    powers[(i, e)] = self.gens[i].atom ** e
        ranked = sorted(powers, key=lambda ie: powers[ie].sort_key())
        by_rank = [powers[ie] for ie in ranked]
        # each term's factors in rank order, for all terms at once: the rank of every
        # (generator, exponent) it has, absent ones last; argsort per row (ranks are distinct)
        idx = np.asarray(indices, dtype=np.int64)
        E = t.exponents[idx][:, symbolic] if len(idx) else np.zeros((0, len(symbolic)), dtype=np.int64)
        absent = len(ranked)
        R = np.full(E.shape, absent, dtype=np.int64)
        for c, i in enumerate(symbolic):
            top = int(E[:, c].max()) if len(E) else 0
            lut = np.full(top + 1, absent, dtype=np.int64)
            for r, (gi, e) in enumerate(ranked):
                if gi == i:
                    lut[e] = r
            R[:, c] = lut[E[:, c]]
        R.sort(axis=1)
        counts = cast(list[int], (R < absent).sum(axis=1).tolist())
        sorted_ranks = cast(list[list[int]], R.tolist())
        rationals: dict[tuple[int, int, tuple[int, ...]], sp.Rational] = {}
        out = []
        for k, ranks, n in zip(indices, sorted_ranks, counts):
            row, (p, q) = t.rows[k], t.fractions[k]
            nkey = tuple(row[i] for i in numbers)
            nr, rest, _ = parts[nkey]
            rational = rationals.get((p, q, nkey))
            if rational is None:  # coefficients repeat: each built once
                rational = rationals[(p, q, nkey)] = sp.Rational(p, q) * nr
            out.append(((rational, rest), tuple(by_rank[r] for r in ranks[:n])))
        return out

    def head(self, k: int) -> TrigPoly:
        """The first ``k`` terms in the printed order (:meth:`ordered_rows`), as a TrigPoly.

        A large polynomial (more than :data:`HEAD_DIRECT` terms, its rows not built yet) is not
        sorted whole: FLINT re-orders it in a context whose lex order is the printed order of the
        symbols (the numbers last), the terms of its first ``k`` symbolic monomials are read there,
        and those few are ordered as :meth:`ordered_rows` orders them — the same terms, without a
        sympy object per term (the 6-RUS's 328,409 terms: seconds, not minutes)."""
        if len(self) > HEAD_DIRECT and "order" not in self._cache and self.gens:
            return self._candidates(k).head(k)
        t = self.table
        chosen = self.printing_order()[:k]
        return TrigPoly.from_terms(self.gens, {t.rows[i]: t.coefficients[i] for i in chosen})

    def _candidates(self, k: int) -> TrigPoly:
        """The terms whose symbolic monomial is one of the first ``k`` in the printed order."""
        symbolic = [i for i, g in enumerate(self.gens) if not g.is_number]
        numbers = [i for i, g in enumerate(self.gens) if g.is_number]
        order = sorted(symbolic, key=lambda i: sp.default_sort_key(self.gens[i].atom)) + numbers
        names = self._p.context().names()
        printed = flint.fmpq_mpoly_ctx.get(tuple(names[i] for i in order), "lex")
        q = self._p.project_to_context(printed)  # by name: the same polynomial, terms re-ordered
        seen: list[tuple[int, ...]] = []
        terms: dict[tuple[int, ...], Any] = {}
        width = len(symbolic)
        for t in range(len(q)):
            m = tuple(int(e) for e in q.monomial(t))
            if m[:width] not in seen:
                if len(seen) == k:
                    break
                seen.append(m[:width])
            full = [0] * len(self.gens)
            for i, e in zip(order, m):
                full[i] = e
            terms[tuple(full)] = q.coefficient(t)
        return TrigPoly.from_terms(self.gens, terms)

    @property
    def expr(self) -> sp.Expr:
        """The sympy expression in the generators' atoms (built on first use, then kept)."""
        e = self._cache.get("expr")
        if e is None:
            atoms = [g.atom for g in self.gens]
            powers: dict[tuple[int, int], sp.Expr] = {}
            terms = []
            for m, c in self.terms():
                factors = []
                for i, k in enumerate(m):
                    if k:
                        if (i, k) not in powers:
                            powers[(i, k)] = atoms[i] ** k
                        factors.append(powers[(i, k)])
                terms.append(sp.Mul(sp.Rational(int(c.p), int(c.q)), *factors))
            e = self._cache["expr"] = sp.Add(*terms)
        return e


#: Terms beyond which :meth:`TrigPoly.head` reads the first terms from a re-ordered copy
#: instead of sorting every row.
HEAD_DIRECT = 5000

#: Elements of the (terms × points) block evaluated at once on arrays.
BLOCK = 1 << 20


def _evaluate_on_arrays(E: np.ndarray, F: np.ndarray, arrays: Sequence[np.ndarray]) -> np.ndarray:
    """Σ_t F_t Π_i x_i^E_ti over broadcast arrays, vectorised over blocks of terms (no
    recursion, no generated code: any number of terms), each power of a generator computed once."""
    shape = np.broadcast_shapes(*(a.shape for a in arrays))
    flat = [np.broadcast_to(a, shape).ravel() for a in arrays]
    n_points = int(np.prod(shape)) if shape else 1
    used = [i for i in range(E.shape[1]) if E[:, i].any()]
    powers = {}
    for i in used:
        top = int(E[:, i].max())
        table = np.empty((top + 1, n_points))
        table[0] = 1.0
        for k in range(1, top + 1):
            table[k] = table[k - 1] * flat[i]
        powers[i] = table
    out = np.zeros(n_points)
    step = max(1, BLOCK // max(n_points, 1))
    for start in range(0, len(F), step):
        e = E[start:start + step]
        acc = np.repeat(F[start:start + step, None], n_points, axis=1)
        for i in used:
            acc *= powers[i][e[:, i]]
        out += acc.sum(axis=0)
    return out.reshape(shape)


def _project(source: TrigPoly, q: flint.fmpq_mpoly, keep: Sequence[int]) -> TrigPoly:
    """``q`` (in ``source``'s context, free of the generators not in ``keep``) over ``keep``."""
    gens = tuple(source.gens[i] for i in keep)
    # a constant angle's or an angle's cos kept without its sin would break the layout: keep pairs
    terms = {tuple(int(m[i]) for i in keep): c for m, c in zip(q.monoms(), q.coeffs())} if not q.is_zero() else {}
    return TrigPoly.from_terms(gens, terms)


def _rebuild(gens: tuple[Generator, ...], terms: Mapping[tuple[int, ...], tuple[int, int]]) -> TrigPoly:
    return TrigPoly.from_terms(gens, {m: flint.fmpq(p, q) for m, (p, q) in terms.items()})
