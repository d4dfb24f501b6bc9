"""A small, safe expression language for spec files and the command line.

A value in a spec file is a number or a string such as ``"r_b*cos(7*pi/6)"``. The
string is read by gasing's own tokenizer and recursive-descent parser, which builds the
sympy object directly; nothing is ever evaluated as Python (no ``eval``, no
``sympify`` or ``parse_expr`` of the text).

Grammar (``**`` binds tighter than a unary sign on its left and is right-associative)::

    expression := term (("+" | "-") term)*
    term       := unary (("*" | "/") unary)*
    unary      := ("+" | "-") unary | power
    power      := atom ("**" unary)?
    atom       := NUMBER | NAME | FUNCTION "(" expression ")" | "(" expression ")"

Numbers are exact: ``0.25`` is 1/4 and ``1e-3`` is 1/1000. The functions are
``sqrt``, ``sin`` and ``cos``; the constant is ``pi``; every other name must be one the
caller declares (a design parameter or a configuration variable).

>>> import sympy as sp
>>> r_b = sp.Symbol("r_b", real=True)
>>> parse("r_b*cos(7*pi/6)", {"r_b": r_b})
-sqrt(3)*r_b/2
>>> parse("2**-1 + 0.25")
3/4
>>> parse("__import__('os')")
Traceback (most recent call last):
...
gasing.mechanism.expr.ExpressionError: unexpected character "'" at column 12
>>> parse("__import__")
Traceback (most recent call last):
...
gasing.mechanism.expr.ExpressionError: unknown name '__import__' at column 1
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass

import sympy as sp

from ..errors import SpecError

__all__ = ["ExpressionError", "FUNCTIONS", "CONSTANTS", "RESERVED", "parse", "tokenize", "Token", "expansion",
           "check_budget"]

#: The functions an expression may call (one argument each).
FUNCTIONS = {"sqrt": sp.sqrt, "sin": sp.sin, "cos": sp.cos}
#: The constants an expression may name.
CONSTANTS = {"pi": sp.pi}
#: Names a parameter or variable may not take.
RESERVED = frozenset(FUNCTIONS) | frozenset(CONSTANTS)

#: Longest expression text accepted (characters) and deepest nesting.
MAX_LENGTH = 10_000
MAX_DEPTH = 100
#: Largest magnitude of an exponent, and of a number literal's decimal exponent.
MAX_EXPONENT = 100
MAX_LITERAL_EXPONENT = 308
#: Largest exact number a power may produce, in bits.
MAX_BITS = 4096
#: Most digits of a number literal (the limits of double precision need about 330).
MAX_DIGITS = 400
#: Largest numerator or denominator of a number in a finished expression, in bits: a number
#: beyond it has no double-precision value (1e-600 would print as 0, 1e400 as inf).
MAX_NUMBER_BITS = 1024
#: Budget of an expression's expansion, estimated before anything is expanded: at most this
#: many terms and this total degree (``(a+b+c+d)**100`` has 176,851 terms).
MAX_TERMS = 10_000
MAX_DEGREE = 100


class ExpressionError(SpecError):
    """An expression that cannot be read; the message says what and at which column."""


@dataclass(frozen=True)
class Token:
    """One token: ``kind`` is ``"number"``, ``"name"``, ``"op"`` or ``"end"``."""

    kind: str
    text: str
    column: int  # 1-based


# ASCII only: \d alone would read Arabic-Indic digits, "1٠5" as 105
_NUMBER = re.compile(r"(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?", re.ASCII)
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*", re.ASCII)
_OPERATORS = ("**", "+", "-", "*", "/", "(", ")")


def tokenize(text: str) -> list[Token]:
    """The tokens of ``text``, ending with an ``"end"`` token."""
    if not isinstance(text, str):
        raise ExpressionError(f"expected a string, got {type(text).__name__}")
    if len(text) > MAX_LENGTH:
        raise ExpressionError(f"expression longer than {MAX_LENGTH} characters")
    tokens: list[Token] = []
    i = 0
    while i < len(text):
        ch = text[i]
        if ch in " \t":
            i += 1
            continue
        m = _NUMBER.match(text, i)
        if m:
            tokens.append(Token("number", m.group(), i + 1))
            i = m.end()
            continue
        m = _NAME.match(text, i)
        if m:
            tokens.append(Token("name", m.group(), i + 1))
            i = m.end()
            continue
        op = next((o for o in _OPERATORS if text.startswith(o, i)), None)
        if op is None:
            hint = "; use ** for powers" if ch == "^" else ""
            raise ExpressionError(f"unexpected character {ch!r} at column {i + 1}{hint}")
        tokens.append(Token("op", op, i + 1))
        i += len(op)
    tokens.append(Token("end", "", len(text) + 1))
    return tokens


def _number(token: Token) -> sp.Rational:
    """The exact value of a number token (a decimal is exact: ``0.1`` is 1/10)."""
    mantissa, _, exponent = token.text.lower().partition("e")
    digits = sum(ch.isdigit() for ch in mantissa)
    if digits > MAX_DIGITS or len(exponent) > 6:
        raise ExpressionError(f"number of {digits} digits at column {token.column}; at most {MAX_DIGITS}")
    if exponent and abs(int(exponent)) > MAX_LITERAL_EXPONENT:
        raise ExpressionError(f"number {token.text} out of range at column {token.column}")
    return sp.Rational(token.text) if ("." in mantissa or exponent) else sp.Integer(mantissa)


class _Parser:
    """A recursive-descent parser of the expression language (one per expression)."""

    def __init__(self, text: str, names: Mapping[str, sp.Expr]) -> None:
        self.tokens = tokenize(text)
        self.pos = 0
        self.names = names
        self.depth = 0

    # -- token stream ------------------------------------------------------------
    @property
    def token(self) -> Token:
        return self.tokens[self.pos]

    def accept(self, *ops: str) -> Token | None:
        t = self.token
        if t.kind == "op" and t.text in ops:
            self.pos += 1
            return t
        return None

    def expect(self, op: str) -> None:
        if not self.accept(op):
            raise self.error(f"expected {op!r}")

    def error(self, what: str) -> ExpressionError:
        t = self.token
        found = "the end of the expression" if t.kind == "end" else repr(t.text)
        return ExpressionError(f"{what}, found {found} at column {t.column}")

    def nested(self) -> None:
        self.depth += 1
        if self.depth > MAX_DEPTH:
            raise ExpressionError(f"expression nested deeper than {MAX_DEPTH} levels")

    # -- grammar -----------------------------------------------------------------
    def parse(self) -> sp.Expr:
        if self.token.kind == "end":
            raise ExpressionError("empty expression")
        value = self.expression()
        if self.token.kind != "end":
            raise self.error("expected an operator")
        for n in value.atoms(sp.Rational):
            if max(n.p.bit_length(), n.q.bit_length()) > MAX_NUMBER_BITS:
                magnitude = round((n.p.bit_length() - n.q.bit_length()) * math.log10(2))
                raise ExpressionError(f"a number of magnitude about 1e{magnitude} is beyond double precision; "
                                      "numbers have magnitudes from 1e-308 to 1e308")
        check_budget(value)
        return value

    def expression(self) -> sp.Expr:
        value = self.term()
        while True:
            if self.accept("+"):
                value = value + self.term()
            elif self.accept("-"):
                value = value - self.term()
            else:
                return value

    def term(self) -> sp.Expr:
        value = self.unary()
        while True:
            if self.accept("*"):
                value = value * self.unary()
            elif t := self.accept("/"):
                divisor = self.unary()
                if divisor == 0:
                    raise ExpressionError(f"division by zero at column {t.column}")
                value = value / divisor
            else:
                return value

    def unary(self) -> sp.Expr:
        self.nested()
        try:
            if self.accept("-"):
                return -self.unary()
            if self.accept("+"):
                return self.unary()
            return self.power()
        finally:
            self.depth -= 1

    def power(self) -> sp.Expr:
        base = self.atom()
        t = self.accept("**")
        if not t:
            return base
        exponent = self.unary()
        if not exponent.is_Rational or abs(exponent) > MAX_EXPONENT:
            raise ExpressionError(
                f"the exponent at column {t.column} must be a rational number of magnitude at most {MAX_EXPONENT}"
            )
        if base == 0 and exponent < 0:
            raise ExpressionError(f"division by zero at column {t.column}")
        if base.is_negative and not exponent.is_integer:
            raise ExpressionError(f"fractional power of a negative number at column {t.column}")
        if base.is_Rational and max(base.p.bit_length(), base.q.bit_length()) * abs(exponent) > MAX_BITS:
            raise ExpressionError(f"the power at column {t.column} is too large a number")
        check_budget(base, f" at column {t.column}", exponent)  # before sympy is asked for the power
        return base**exponent

    def atom(self) -> sp.Expr:
        t = self.token
        if t.kind == "number":
            self.pos += 1
            return _number(t)
        if t.kind == "name":
            self.pos += 1
            if t.text in FUNCTIONS:
                if not self.accept("("):
                    raise self.error(f"expected '(' after {t.text}")
                argument = self.expression()
                self.expect(")")
                if t.text == "sqrt" and argument.is_negative:
                    raise ExpressionError(f"square root of a negative number at column {t.column}")
                return FUNCTIONS[t.text](argument)
            if t.text in CONSTANTS:
                return CONSTANTS[t.text]
            if t.text in self.names:
                return self.names[t.text]
            known = ", ".join(sorted(self.names))
            raise ExpressionError(
                f"unknown name {t.text!r} at column {t.column}" + (f"; known names: {known}" if known else "")
            )
        if self.accept("("):
            self.nested()
            value = self.expression()
            self.depth -= 1
            self.expect(")")
            return value
        raise self.error("expected a number, a name or '('")


def expansion(expr: sp.Expr) -> tuple[int, int]:
    """An upper bound on the number of terms and the total degree of ``expr`` expanded as the
    ring does it (``sympy.expand(sympy.expand_trig(expr))``), computed without expanding.

    The degree is counted in the expansion's generators that carry a variable (symbols, and
    sin/cos of a symbol after the multiple-angle and addition formulas); the terms count
    every term of the expanded sum. A sum adds terms, a product multiplies them, an integer
    power ``p**n`` of t terms in k generators of degree d has at most
    min(C(t+n-1, n), C(k+dn, k)) terms. sin and cos follow sympy's ``expand_trig``:
    ``sin(a + b)`` is ``sin a cos b + cos a sin b`` (term counts multiply and add), ``sin(n x)``
    and ``cos(n x)`` for an integer n are Chebyshev polynomials of degree abs(n) in sin x, cos x
    (ceil(abs(n)/2) and abs(n)//2 + 1 terms); a constant (``cos(1)``, ``sqrt(2)``) is a term of
    degree 0. The arguments of what stays unexpanded (``sqrt(p)``, ``sin(x*y)``) are expanded
    too: their sizes bound the result as well. For sin or cos of an expression holding sin or
    cos of a variable, the multiples are the inner expansion's coefficients: a bound L on their
    sum (the sum of the absolute coefficients, tracked alongside) gives at most
    2^(T-1) (L//2 + 1)^T terms of degree L + T for T summands.
    """
    size = _Sizes().of(expr)
    return size.bounded_terms, size.bounded_degree


#: A count beyond any budget (the estimates stop growing there: no astronomic integers).
_HUGE = 10**18


@dataclass(frozen=True)
class _Size:
    """An expansion's bounds: ``terms``; ``degree`` in the generators with variables and
    ``full`` counting constant generators too; ``gens``, the generators; ``inner``, the
    largest (terms, degree) of an argument expanded inside an unexpanded atom; ``l1``, a bound
    (at least 1) on the sum of the absolute values of the expansion's rational coefficients."""

    terms: int
    degree: int
    full: int
    gens: frozenset[sp.Basic]
    inner: tuple[int, int] = (1, 0)
    l1: int = 1

    @property
    def bounded_terms(self) -> int:
        return max(self.terms, self.inner[0])

    @property
    def bounded_degree(self) -> int:
        return max(self.degree, self.inner[1])


def _cap(n: int) -> int:
    return min(n, _HUGE)


def _power_capped(base: int, n: int) -> int:
    """``base**n``, capped at :data:`_HUGE` (no astronomic integers)."""
    if base <= 1:
        return base
    if n * math.log2(base) > 62:
        return _HUGE
    return _cap(base**n)


def _combine(parts: list[_Size], terms: int, degree: int, full: int, l1: int) -> _Size:
    return _Size(_cap(terms), min(degree, _HUGE), min(full, _HUGE), frozenset().union(*(p.gens for p in parts)),
                 max((p.inner for p in parts), default=(1, 0)), _cap(l1))


class _Sizes:
    """:func:`expansion`'s walk over an expression (memoised per subexpression)."""

    def __init__(self) -> None:
        self.memo: dict[sp.Basic, _Size] = {}

    def of(self, e: sp.Basic) -> _Size:
        hit = self.memo.get(e)
        if hit is None:
            hit = self.memo[e] = self._of(e)
        return hit

    def _atom(self, e: sp.Basic, args: list[_Size] | None = None) -> _Size:
        """One generator (a symbol, a constant, an unexpanded function or root), its arguments expanded inside."""
        args = args or []
        inner = max([(a.bounded_terms, a.bounded_degree) for a in args] + [(1, 0)])
        l1 = 1
        if not e.free_symbols:  # a constant generator: sqrt(2)**2 folds to 2, so count its size
            try:
                l1 = max(1, math.ceil(abs(complex(e))))
            except (TypeError, ValueError, OverflowError):
                l1 = _HUGE
        return _Size(1, 1 if e.free_symbols else 0, 1, frozenset([e]), inner, _cap(l1))

    def _of(self, e: sp.Basic) -> _Size:
        if e.is_Rational:
            return _Size(1, 0, 0, frozenset(), l1=_cap(max(1, math.ceil(abs(e.p) / e.q))))
        if e.is_Symbol or e.is_Atom:
            return self._atom(e)
        if e.is_Add:
            parts = [self.of(a) for a in e.args]
            return _combine(parts, sum(p.terms for p in parts), max(p.degree for p in parts),
                            max(p.full for p in parts), sum(p.l1 for p in parts))
        if e.is_Mul:
            parts = [self.of(a) for a in e.args]
            return _combine(parts, math.prod(p.terms for p in parts), sum(p.degree for p in parts),
                            sum(p.full for p in parts), math.prod(p.l1 for p in parts))
        if e.is_Pow and e.exp.is_Integer:
            return self.power(self.of(e.base), abs(int(e.exp)))
        if isinstance(e, (sp.sin, sp.cos)):
            arg = e.args[0]
            inner = self.of(arg)
            if arg.free_symbols and any(t.args[0].free_symbols for t in arg.atoms(sp.sin, sp.cos)):
                part = self.nested_trig(inner)
            else:
                sin_part, cos_part = self.trig(arg)
                part = sin_part if isinstance(e, sp.sin) else cos_part
            return _Size(part.terms, part.degree, part.full, part.gens,
                         max(part.inner, (inner.bounded_terms, inner.bounded_degree)), part.l1)
        return self._atom(e, [self.of(a) for a in e.args])  # sqrt(p), abs(x): one term, p expanded inside

    def power(self, base: _Size, n: int) -> _Size:
        """Bounds of ``base**n`` expanded (multinomial, and monomials of bounded degree)."""
        if base.terms == 1 or n <= 1:
            terms = base.terms if n == 1 else 1
        elif base.full * n > 100 * MAX_DEGREE or base.terms > _HUGE // 2:  # refused anyway: no astronomic binomials
            terms = _HUGE
        else:
            k = max(len(base.gens), 1)
            terms = min(math.comb(base.terms + n - 1, n), math.comb(k + base.full * n, k))
        return _Size(_cap(terms), min(base.degree * n, _HUGE), min(base.full * n, _HUGE), base.gens, base.inner,
                     _power_capped(base.l1, n))

    def trig(self, arg: sp.Expr) -> tuple[_Size, _Size]:
        """Bounds of ``expand_trig(sin(arg))`` and of ``cos(arg)``, following sympy's recursion
        (``arg`` holds no sin/cos of a variable). The sum of absolute coefficients of a
        Chebyshev polynomial of degree k is at most (1 + √2)^k, and the addition formula doubles it."""
        if not arg.free_symbols:  # a constant: sin(1) or a number
            atom = _Size(1, 0, 1, frozenset([sp.sin(arg), sp.cos(arg)]))
            return atom, atom
        if arg.is_Add:
            first, rest = arg.as_two_terms()
            (s1, c1), (s2, c2) = self.trig(first), self.trig(rest)
            parts = [s1, c1, s2, c2]
            degree = max(s1.degree, c1.degree) + max(s2.degree, c2.degree)
            full = max(s1.full, c1.full) + max(s2.full, c2.full)
            l1 = 2 * max(s1.l1, c1.l1) * max(s2.l1, c2.l1)
            return (_combine(parts, s1.terms * c2.terms + s2.terms * c1.terms, degree, full, l1),
                    _combine(parts, c1.terms * c2.terms + s1.terms * s2.terms, degree, full, l1))
        n, rest = arg.as_coeff_Mul(rational=True)
        if arg.is_Mul and n.is_Integer:  # a Chebyshev polynomial in sin(rest), cos(rest)
            k = abs(int(n))  # sin(k x): ceil(k/2) terms (odd k: T_k(sin x); even: cos x U_(k-1)(sin x))
            gens = frozenset([sp.sin(rest), sp.cos(rest)])  # cos(k x) = T_k(cos x): k//2 + 1 terms
            l1 = _cap(math.ceil((1 + math.sqrt(2)) ** k)) if k < 48 else _HUGE  # Σ|coeff| of T_k, U_(k-1)
            return (_Size(_cap((k + 1) // 2), k, k, gens, l1=l1), _Size(_cap(k // 2 + 1), k, k, gens, l1=l1))
        atom = _Size(1, 1, 1, frozenset([sp.sin(arg), sp.cos(arg)]))
        return atom, atom

    def nested_trig(self, arg: _Size) -> _Size:
        """Bounds of sin or cos of an expression holding sin or cos of a variable, from the
        argument's bounds: at most T = ``arg.terms`` summands whose integer multiples sum to at
        most L = ``arg.l1`` (each summand's generators are new atoms)."""
        t, total = arg.terms, arg.l1
        if t >= 64 or total > 100 * MAX_DEGREE:
            return _Size(_HUGE, _HUGE, _HUGE, arg.gens, l1=_HUGE)
        terms = _cap(2 ** (t - 1) * _power_capped(total // 2 + 1, t))
        l1 = _cap(2 ** (t - 1) * _power_capped(3, total))  # (1 + √2)^k < 3^k
        return _Size(terms, total + t, total + t, arg.gens, l1=l1)


def check_budget(expr: sp.Expr, where: str = "", power: sp.Expr | None = None) -> None:
    """Refuse an expression (or the power ``expr**power``) whose expansion would exceed
    :data:`MAX_TERMS` terms or :data:`MAX_DEGREE` in degree, naming the size and the limit."""
    sizes = _Sizes()
    size = sizes.of(expr)
    if power is not None:
        if not power.is_Integer:
            return
        size = sizes.power(size, abs(int(power)))
    terms, degree = size.bounded_terms, size.bounded_degree
    if terms > MAX_TERMS or degree > MAX_DEGREE:
        size_text = f"{terms:.3g}" if terms < _HUGE else "more than 1e18"
        degree_text = f"{degree}" if degree < _HUGE else "more than 1e18"
        raise ExpressionError(f"the expression{where} expands to about {size_text} terms of degree {degree_text}; "
                              f"the limit is {MAX_TERMS} terms and degree {MAX_DEGREE}")


def parse(text: str, names: Mapping[str, sp.Expr] | None = None) -> sp.Expr:
    """The sympy expression of ``text``.

    Parameters
    ----------
    text : str
    names : mapping of str to sympy.Expr, optional
        The names the expression may use besides ``pi`` and the functions.

    Raises
    ------
    ExpressionError
        With the column of the offending token.
    """
    names = dict(names or {})
    clash = sorted(RESERVED & set(names))
    if clash:
        raise ExpressionError(f"{', '.join(clash)} is reserved and cannot be declared as a name")
    return _Parser(text, names).parse()
