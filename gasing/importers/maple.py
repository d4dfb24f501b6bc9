"""Maple-generated MATLAB functions read as data, never executed.

parroblib ships inverse Jacobians (``*_Jinv.m``) that Maple's code generation wrote as straight-line
MATLAB: assignments ``t12 = <expression>;`` of the arithmetic subset (numbers, names, indexing
``qJ(1,2)``, ``+ - * / ^``, unary minus, parentheses, ``sin``, ``cos``, ``sqrt``, ...), a matrix
literal ``[a, b; c, d]`` and the output ``Jinv = t1;``. :func:`read_function` parses such a
file into expression trees with this module's own tokenizer and recursive-descent parser;
:meth:`MatlabFunction.evaluate` evaluates them with floats for given inputs. Anything outside the
subset (a loop, a call of an unknown function, a string) is a :class:`~gasing.errors.SpecError`
naming the file and line. Comment lines, ``function``, ``assert``, ``%#codegen`` are skipped.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import SpecError

__all__ = ["MatlabFunction", "read_function", "parse_expression", "evaluate", "documented_vector"]

_HEADER_LIMIT = 64 * 1024  # the documented inputs are in the first comment block

#: The functions an expression may call, and what they compute.
FUNCTIONS = {"sin": math.sin, "cos": math.cos, "tan": math.tan, "sqrt": math.sqrt, "atan2": math.atan2,
             "abs": abs, "exp": math.exp, "log": math.log, "atan": math.atan, "asin": math.asin,
             "acos": math.acos}
_TOKEN = re.compile(r"\s*(?:(?P<num>(?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?)|(?P<name>[A-Za-z_][A-Za-z0-9_]*)"
                    r"|(?P<op>\.\^|\.\*|\./|[-+*/^(),;\[\]]))")
_MAX_LINE = 200_000
_MAX_DEPTH = 200


@dataclass(frozen=True)
class Num:
    value: float


@dataclass(frozen=True)
class Name:
    name: str


@dataclass(frozen=True)
class Index:
    name: str
    indices: tuple[int, ...]  # 1-based, as written


@dataclass(frozen=True)
class Call:
    function: str
    args: tuple[Node, ...]


@dataclass(frozen=True)
class Unary:
    op: str
    operand: Node


@dataclass(frozen=True)
class Binary:
    op: str
    left: Node
    right: Node


@dataclass(frozen=True)
class MatrixLiteral:
    rows: tuple[tuple[Node, ...], ...]


Node = Num | Name | Index | Call | Unary | Binary | MatrixLiteral


class _Parser:
    def __init__(self, text: str, where: str):
        self.where = where
        self.tokens: list[tuple[str, str]] = []
        pos = 0
        text = text.rstrip()
        while pos < len(text):
            m = _TOKEN.match(text, pos)
            if not m or m.end() == pos:
                rest = text[pos:].lstrip()
                if not rest:
                    break
                raise SpecError(f"{where}: cannot read {rest[:20]!r}")
            kind = m.lastgroup or ""
            self.tokens.append((kind, m.group(kind)))
            pos = m.end()
        self.i = 0
        self.depth = 0

    def peek(self) -> tuple[str, str] | None:
        return self.tokens[self.i] if self.i < len(self.tokens) else None

    def take(self, value: str | None = None) -> tuple[str, str]:
        t = self.peek()
        if t is None or (value is not None and t[1] != value):
            raise SpecError(f"{self.where}: expected {value or 'more'}, got {t[1] if t else 'the end'!r}")
        self.i += 1
        return t

    def done(self) -> None:
        if self.peek() is not None:
            raise SpecError(f"{self.where}: unexpected {self.peek()[1]!r}")  # type: ignore[index]

    # expression := term (('+'|'-') term)*
    def expression(self) -> Node:
        self.depth += 1
        if self.depth > _MAX_DEPTH:
            raise SpecError(f"{self.where}: nested too deeply")
        node = self.term()
        while (t := self.peek()) and t[1] in ("+", "-"):
            self.take()
            node = Binary(t[1], node, self.term())
        self.depth -= 1
        return node

    def term(self) -> Node:
        node = self.unary()
        while (t := self.peek()) and t[1] in ("*", "/", ".*", "./"):
            self.take()
            node = Binary(t[1].lstrip("."), node, self.unary())
        return node

    def unary(self) -> Node:
        t = self.peek()
        if t and t[1] in ("-", "+"):
            self.take()
            operand = self.unary()
            return Unary("-", operand) if t[1] == "-" else operand
        return self.power()

    def power(self) -> Node:
        base = self.atom()
        t = self.peek()
        if t and t[1] in ("^", ".^"):
            self.take()
            return Binary("^", base, self.unary())  # right-associative through unary
        return base

    def atom(self) -> Node:
        t = self.take()
        kind, text = t
        if kind == "num":
            return Num(float(text))
        if kind == "name":
            nxt = self.peek()
            if nxt and nxt[1] == "(":
                self.take("(")
                args = [self.expression()]
                while self.peek() and self.peek()[1] == ",":  # type: ignore[index]
                    self.take(",")
                    args.append(self.expression())
                self.take(")")
                if text in FUNCTIONS:
                    return Call(text, tuple(args))
                if all(isinstance(a, Num) and float(a.value).is_integer() and a.value >= 1 for a in args):
                    return Index(text, tuple(int(a.value) for a in args))  # type: ignore[union-attr]
                raise SpecError(f"{self.where}: {text}(...) is neither a known function nor indexing by integers")
            return Name(text)
        if text == "(":
            node = self.expression()
            self.take(")")
            return node
        if text == "[":
            rows: list[list[Node]] = [[]]
            while True:
                nxt = self.peek()
                if nxt is None:
                    raise SpecError(f"{self.where}: unclosed [")
                if nxt[1] == "]":
                    self.take("]")
                    break
                if nxt[1] == ";":
                    self.take(";")
                    rows.append([])
                    continue
                if nxt[1] == ",":
                    self.take(",")
                    continue
                rows[-1].append(self.expression())
            rows = [r for r in rows if r]
            if len({len(r) for r in rows}) > 1:
                raise SpecError(f"{self.where}: matrix rows of different lengths")
            return MatrixLiteral(tuple(tuple(r) for r in rows))
        raise SpecError(f"{self.where}: unexpected {text!r}")


def parse_expression(text: str, where: str = "expression") -> Node:
    """One expression of the subset as a tree."""
    p = _Parser(text, where)
    node = p.expression()
    p.done()
    return node


def evaluate(node: Node, env: Mapping[str, object]) -> object:
    """A tree's value: floats, or a numpy array for a matrix literal. ``env`` maps names to
    floats or numpy arrays (indexed 1-based, as MATLAB does)."""
    if isinstance(node, Num):
        return node.value
    if isinstance(node, Name):
        if node.name not in env:
            raise SpecError(f"unknown name {node.name!r}")
        return env[node.name]
    if isinstance(node, Index):
        if node.name not in env:
            raise SpecError(f"unknown name {node.name!r}")
        arr = np.asarray(env[node.name], dtype=float)
        idx = tuple(i - 1 for i in node.indices)
        try:
            if arr.ndim == 2 and len(idx) == 1:  # linear indexing, column-major as MATLAB
                return float(arr.flatten(order="F")[idx[0]])
            return float(arr[idx])
        except IndexError:
            raise SpecError(f"{node.name}{node.indices}: index out of range") from None
    if isinstance(node, Call):
        args = [float(evaluate(a, env)) for a in node.args]  # type: ignore[arg-type]
        fn: Any = FUNCTIONS[node.function]
        return float(fn(*args))
    if isinstance(node, Unary):
        return -float(evaluate(node.operand, env))  # type: ignore[arg-type]
    if isinstance(node, Binary):
        a = float(evaluate(node.left, env))  # type: ignore[arg-type]
        b = float(evaluate(node.right, env))  # type: ignore[arg-type]
        if node.op == "+":
            return a + b
        if node.op == "-":
            return a - b
        if node.op == "*":
            return a * b
        if node.op == "/":
            return a / b if b != 0 else math.copysign(math.inf, a) if a else math.nan
        return a**b
    if isinstance(node, MatrixLiteral):
        return np.array([[float(evaluate(c, env)) for c in row] for row in node.rows])  # type: ignore[arg-type]
    raise SpecError(f"not an expression node: {node!r}")


@dataclass(frozen=True)
class MatlabFunction:
    """A straight-line generated function: its name, inputs, output and assignments in order."""

    name: str
    inputs: tuple[str, ...]
    output: str
    assignments: tuple[tuple[str, Node], ...]

    def evaluate(self, **inputs: object) -> object:
        """The output for the given inputs (floats / numpy arrays by input name)."""
        missing = [n for n in self.inputs if n not in inputs]
        if missing:
            raise SpecError(f"{self.name}: missing inputs {', '.join(missing)}")
        env: dict[str, object] = dict(inputs)
        for target, node in self.assignments:
            env[target] = evaluate(node, env)
        return env[self.output]


_FUNCTION = re.compile(r"^function\s+(\w+)\s*=\s*(\w+)\s*\((.*)$")
_ASSIGN = re.compile(r"^([A-Za-z_][A-Za-z0-9_]*)\s*=\s*(.+);\s*$")


def documented_vector(path: str | Path, name: str) -> tuple[str, ...]:
    """The element names of an input vector as the file's header documents it
    (``%   pkin=[a2,a3,d1]';``): read from the comment, never evaluated; ``()`` if absent."""
    try:
        text = Path(path).read_text(encoding="utf-8", errors="replace")[:_HEADER_LIMIT]
    except OSError as err:
        raise SpecError(f"{path}: cannot be read ({err.strerror})") from None
    m = re.search(r"^%\s*" + re.escape(name) + r"\s*=\s*\[([A-Za-z0-9_,\s]*)\]'?;?\s*$", text, re.MULTILINE)
    if not m:
        return ()
    names = tuple(n.strip() for n in m.group(1).split(",") if n.strip())
    for n in names:
        if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", n):
            raise SpecError(f"{path}: {name} element {n[:20]!r} is not a name")
    return names


def read_function(path: str | Path) -> MatlabFunction:
    """A Maple-generated ``.m`` file parsed (see the module's docstring)."""
    p = Path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as err:
        raise SpecError(f"{p}: cannot be read ({err})") from None
    lines = text.splitlines()
    header = ""
    assignments: list[tuple[str, Node]] = []
    output = name = ""
    i = 0
    while i < len(lines):
        line = lines[i].split("%", 1)[0].strip() if not lines[i].lstrip().startswith("%") else ""
        i += 1
        if not line:
            continue
        if line.startswith("function"):
            while line.endswith("...") and i < len(lines):  # continuation of the signature
                line = line[:-3] + lines[i].strip()
                i += 1
            header = line
            continue
        if line.startswith("assert"):
            while not line.rstrip().endswith(";") and i < len(lines):
                line = lines[i].strip()
                i += 1
            continue
        if line.startswith("end") and line.strip() in ("end", "end;"):
            continue
        if len(line) > _MAX_LINE:
            raise SpecError(f"{p}:{i}: line longer than {_MAX_LINE} characters")
        m = _ASSIGN.match(line)
        if not m:
            raise SpecError(f"{p}:{i}: not an assignment of the arithmetic subset: {line[:60]!r}")
        assignments.append((m.group(1), parse_expression(m.group(2), f"{p}:{i}")))
    hm = _FUNCTION.match(header)
    if not hm:
        raise SpecError(f"{p}: no function signature")
    output, name = hm.group(1), hm.group(2)
    args = hm.group(3).replace("...", "").rstrip(") ;")
    inputs = tuple(a.strip() for a in args.split(",") if a.strip())
    if output not in {t for t, _ in assignments}:
        raise SpecError(f"{p}: the output {output} is never assigned")
    return MatlabFunction(name, inputs, output, tuple(assignments))
