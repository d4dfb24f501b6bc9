"""Fast printing of expanded polynomials, character for character like sympy's.

``sympy.sstr`` and ``sympy.latex`` spend ~0.3 ms on each term of a large polynomial
(they sort every factor of every term with full sort keys and print each power
afresh); the 3-RPS constraint polynomials have 17,000 terms. The printers here give
the same text from the same expression, term by term:

* the terms are ordered with sympy's own key (``Expr.as_ordered_terms``: the lexicographic
  monomial order over the generators sorted by ``default_sort_key``, then the
  coefficient), computed from each term's exponents;
* each distinct power (``sin(theta1)**2``) is printed, and its sort key taken, once;
* each distinct coefficient is printed once, by sympy, as ``coefficient * placeholder``,
  so fractions and radicals are written exactly as sympy writes them.

An expression that is not an expanded sum of such terms is handed to sympy as it is.

Each printer also takes a :class:`~gasing.algebra.trigpoly.TrigPoly`: its terms come from its
table in the same order (:meth:`~gasing.algebra.trigpoly.TrigPoly.ordered_rows`), so the text
is the same as the expression's, and the expression is never built.
Tests compare these printers with ``sympy.sstr`` / ``sympy.latex`` on every bundled
mechanism.
"""

from __future__ import annotations

from typing import Any

import sympy as sp
from sympy.core.exprtools import decompose_power

from ..algebra.trigpoly import TrigPoly

__all__ = ["sstr", "latex", "latex_terms", "ordered_terms"]

_PLACEHOLDER = sp.Symbol("GASINGPLACEHOLDER")
_PRIME = 1000003  # stands for a numerator in a printed pattern


def _factor_data(factor: Any, info: dict[Any, Any]) -> Any:
    """None for a number, ``(base, exponent, sort key)`` for a power of a non-number, False
    for a factor no polynomial term has (cached in ``info``; factors repeat)."""
    if factor in info:
        return info[factor]
    if factor.is_number:
        info[factor] = None
    elif not factor.is_commutative or factor.is_Add:
        return False
    else:
        base, exp = decompose_power(factor)
        info[factor] = (base, exp, factor.sort_key())
    return info[factor]


def _parse_term(term: Any, info: dict[Any, Any], coefficients: dict[tuple[Any, ...], tuple[Any, complex]]) -> Any:
    """``(coefficient, its complex value, sorted factors, {base: exponent})`` of one term, or
    None if it is not a number times powers of distinct non-numbers."""
    coeff_parts: list[Any] = []
    factors: list[Any] = []
    powers: dict[Any, Any] = {}
    for factor in sp.Mul.make_args(term):
        data = _factor_data(factor, info)
        if data is False:
            return None
        if data is None:
            coeff_parts.append(factor)
            continue
        base, exp, _ = data
        if exp <= 0 or base in powers:
            return None
        powers[base] = exp
        factors.append(factor)
    rational = sp.Integer(1)
    if coeff_parts and coeff_parts[0].is_Rational:
        rational = coeff_parts.pop(0)
    parts = tuple(coeff_parts)
    if parts not in coefficients:
        rest = sp.Mul(*parts) if len(parts) != 1 else parts[0]
        try:
            coefficients[parts] = (rest, complex(rest))
        except (TypeError, ValueError):
            return None
    rest, value = coefficients[parts]
    factors.sort(key=lambda f: info[f][2])
    return (rational, rest), value * (rational.p / rational.q), tuple(factors), powers


def ordered_terms(expr: Any) -> list[tuple[tuple[Any, Any], Any]] | None:
    """``[((rational, other numbers), (factor, ...))]`` of an expanded polynomial in sympy's lexicographic
    term order (what ``expr.as_ordered_terms(order="lex")`` gives), factors in sympy's
    factor order; None when ``expr`` is not a sum of number × powers of non-numbers."""
    if isinstance(expr, TrigPoly):
        return expr.ordered_rows()
    gens: dict[Any, None] = {}
    parsed: list[Any] = []
    info: dict[Any, Any] = {}  # factor -> None (a number) or (base, exponent, sort key); factors repeat
    coefficients: dict[tuple[Any, ...], tuple[Any, complex]] = {}  # the non-rational number factors -> (their product, its complex value)
    for term in sp.Add.make_args(expr):
        row = _parse_term(term, info, coefficients)
        if row is None:
            return None
        gens.update(dict.fromkeys(row[3]))
        parsed.append(row)
    order = sorted(gens, key=sp.default_sort_key)
    index = {g: i for i, g in enumerate(order)}
    keyed = []
    for coeff, value, factors, powers in parsed:
        monom = [0] * len(order)
        for base, exp in powers.items():
            monom[index[base]] = exp
        # Expr._parse_order: (negated lex monomial, noncommutative part, coefficient)
        keyed.append(((tuple(-e for e in monom), (), ((bool(value.imag), value.imag), (value.real, value.imag))),
                      coeff, factors))
    keyed.sort(key=lambda row: row[0])
    return [(coeff, factors) for _, coeff, factors in keyed]


class _Printer:
    """Caches of one printing call (no state survives it)."""

    def __init__(self, print_expr, join):
        self.print_expr = print_expr
        self.join = join
        self.factor_text = {}
        self.coeff_text = {}

    def factor(self, f):
        text = self.factor_text.get(f)
        if text is None:
            text = self.factor_text[f] = self.print_expr(f)
        return text

    def term(self, coeff, factors, negate=False):
        """The text of ``coeff * factors`` (``coeff`` a pair: rational, the other numbers)
        as the printer writes that product; ``negate`` prints its negative."""
        rational, rest = coeff
        if negate:
            rational = -rational
        if not factors:
            return self.print_expr(rational * rest)
        p, q = rational.p, rational.q
        key = (p < 0, abs(p) == 1, q, rest)
        pattern = self.coeff_text.get(key)
        if pattern is None:
            # the numerator as a placeholder prime too, so that one pattern serves every numerator
            numerator = 1 if abs(p) == 1 else (_PRIME if q % _PRIME else None)
            if numerator is None:
                return self.print_expr(rational * rest * sp.Mul(*factors))
            sign = -1 if p < 0 else 1
            pattern = self.print_expr(sp.Rational(sign * numerator, q) * rest * _PLACEHOLDER)
            if numerator != 1 and pattern.count(str(_PRIME)) != 1:
                return self.print_expr(rational * rest * sp.Mul(*factors))
            self.coeff_text[key] = pattern
        text = pattern.replace(_PLACEHOLDER.name, self.join.join(self.factor(f) for f in factors))
        return text if abs(p) == 1 else text.replace(str(_PRIME), str(abs(p)))


def _small(expr: Any) -> Any:
    """A TrigPoly of at most two terms as its expression (sympy orders "1 - x" specially), or
    any other argument sympified; a larger TrigPoly as it is."""
    if isinstance(expr, TrigPoly):
        return expr.expr if len(expr) <= 2 else expr
    return sp.sympify(expr)


def _is_sum(expr: Any) -> bool:
    return isinstance(expr, TrigPoly) or bool(expr.is_Add)


def sstr(expr: Any) -> str:
    """``sympy.sstr(expr)``, fast for an expanded polynomial (an expression or a TrigPoly)."""
    expr = _small(expr)
    if not _is_sum(expr) or (not isinstance(expr, TrigPoly) and len(expr.args) == 2):
        return sp.sstr(expr)  # small, or sympy's special "1 - x" ordering
    rows = ordered_terms(expr)
    if rows is None:
        return sp.sstr(expr)
    printer = _Printer(sp.sstr, "*")
    parts = []
    for coeff, factors in rows:
        t = printer.term(coeff, factors)
        if t.startswith("-"):
            parts += ["-", t[1:]]
        else:
            parts += ["+", t]
    sign = parts.pop(0)
    return ("" if sign == "+" else sign) + " ".join(parts)


def latex_terms(expr: Any) -> list[str]:
    """The LaTeX of each term of an expanded polynomial, in sympy's lexicographic order
    (each as ``sympy.latex(term)`` writes it, a negative one starting with ``-``)."""
    expr = _small(expr)
    rows = ordered_terms(expr) if _is_sum(expr) else None
    if rows is None:
        terms = expr.as_ordered_terms(order="lex") if expr.is_Add else [expr]
        return [sp.latex(t, order="lex") for t in terms]
    printer = _Printer(lambda e: sp.latex(e, order="lex"), " ")
    return [printer.term(coeff, factors) for coeff, factors in rows]


def latex(expr: Any) -> str:
    """``sympy.latex(expr, order="lex")``, fast for an expanded polynomial (or a TrigPoly)."""
    expr = _small(expr)
    if not _is_sum(expr):
        return sp.latex(expr, order="lex")
    rows = ordered_terms(expr)
    if rows is None:
        return sp.latex(expr, order="lex")
    printer = _Printer(lambda e: sp.latex(e, order="lex"), " ")
    out = []
    for i, (coeff, factors) in enumerate(rows):
        if i == 0:
            out.append(printer.term(coeff, factors))
        elif coeff[0] < 0:
            out += [" - ", printer.term(coeff, factors, negate=True)]
        else:
            out += [" + ", printer.term(coeff, factors)]
    return "".join(out)
