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

import re
from collections.abc import Mapping
from dataclasses import dataclass

import sympy as sp

from ..errors import SpecError

__all__ = ["ExpressionError", "FUNCTIONS", "CONSTANTS", "RESERVED", "parse", "tokenize", "Token"]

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


class ExpressionError(SpecError):
    """An expression that cannot be read; the message says what and at which column."""


@dataclass(frozen=True)
class Token:
    """One token: ``kind`` is ``"number"``, ``"name"``, ``"op"`` or ``"end"``."""

    kind: str
    text: str
    column: int  # 1-based


_NUMBER = re.compile(r"(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?")
_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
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
