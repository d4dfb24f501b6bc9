"""The expression graph of generated code: hash-consed nodes, greedy Horner forms.

A polynomial ``{monomial: coefficient}`` in the generators becomes a node of a
:class:`Graph` in greedy multivariate Horner form (:func:`horner`); building all outputs
of one function in one graph shares every common subexpression (hash-consing), which
:func:`~gasing.export.codegen.plan.schedule` then names.
"""

from __future__ import annotations

import math
from typing import Any

__all__ = ["Graph", "Node", "Monomial", "Terms", "LEAVES", "content", "horner"]

#: A node: ``("const", c)``, ``("gen", i)``, ``("neg", a)`` or ``(op, a, b)`` with op one of
#: ``add``, ``sub``, ``mul`` (a, b are node indices).
Node = tuple[Any, ...]
#: Exponents of the generators in one term.
Monomial = tuple[int, ...]
#: A polynomial: monomial -> float coefficient.
Terms = dict[Monomial, float]

#: The operations of a graph's leaves (no arithmetic).
LEAVES = ("const", "gen")


class Graph:
    """Hash-consed nodes ``("const", c)``, ``("gen", i)``, ``("neg", a)``, ``(op, a, b)``.

    Constants are non-negative; a sign is a ``neg`` node, folded into ``sub`` where it
    meets an addition, so ``x - y`` is never written ``x + -1.0*y``.
    """

    def __init__(self) -> None:
        self.nodes: list[Node] = []
        self._index: dict[Node, int] = {}

    def _node(self, key: Node) -> int:
        if key not in self._index:
            self._index[key] = len(self.nodes)
            self.nodes.append(key)
        return self._index[key]

    def op(self, n: int) -> str:
        """The operation of node ``n``."""
        op: str = self.nodes[n][0]
        return op

    def children(self, n: int) -> tuple[int, ...]:
        """The operands of an arithmetic node (none for a leaf)."""
        return () if self.op(n) in LEAVES else tuple(self.nodes[n][1:])

    def const(self, value: float) -> int:
        """A constant (a ``neg`` of its magnitude when negative)."""
        value = float(value)
        return self.neg(self._node(("const", -value))) if value < 0 else self._node(("const", value))

    def gen(self, i: int) -> int:
        """The ``i``-th generator."""
        return self._node(("gen", i))

    def neg(self, a: int) -> int:
        """``-a`` (a double negation cancels)."""
        return int(self.nodes[a][1]) if self.op(a) == "neg" else self._node(("neg", a))

    def _is_one(self, a: int) -> bool:
        return self.nodes[a] == ("const", 1.0)

    def mul(self, a: int, b: int) -> int:
        """``a*b``: signs pulled out, a factor 1 dropped, constants on the left."""
        if self.op(a) == "neg":
            return self.neg(self.mul(self.nodes[a][1], b))
        if self.op(b) == "neg":
            return self.neg(self.mul(a, self.nodes[b][1]))
        if self._is_one(a):
            return b
        if self._is_one(b):
            return a
        if self.op(b) == "const":  # constants on the left: 2.0*x
            a, b = b, a
        return self._node(("mul", a, b))

    def add(self, a: int, b: int) -> int:
        """``a + b``, written ``a - c`` where ``b = -c``."""
        neg_a, neg_b = self.op(a) == "neg", self.op(b) == "neg"
        if neg_a and neg_b:
            return self.neg(self.add(self.nodes[a][1], self.nodes[b][1]))
        if neg_b:
            return self._node(("sub", a, self.nodes[b][1]))
        if neg_a:
            return self._node(("sub", b, self.nodes[a][1]))
        return self._node(("add", a, b))


def content(terms: Terms) -> int:
    """The integer content of integer-valued coefficients, signed like them (else 1)."""
    values = list(terms.values())
    if len(values) < 2 or not all(v == int(v) and abs(v) < 2**52 for v in values):
        return 1
    g = 0
    for v in values:
        g = math.gcd(g, int(abs(v)))
    return -g if all(v < 0 for v in values) else g


def _monomial_node(graph: Graph, monom: Monomial, coeff: float) -> int:
    """A single term ``coeff * x0^k0 * x1^k1 ...`` as a product, generators in order."""
    node = graph.const(coeff)
    for i, power in enumerate(monom):
        for _ in range(power):
            node = graph.mul(node, graph.gen(i))
    return node


def _split_on(terms: Terms, best: int) -> tuple[Terms, Terms]:
    """``(terms with generator best, divided by it; the terms without it)``."""
    with_x, without = {}, {}
    for monom, coeff in terms.items():
        if monom[best]:
            with_x[monom[:best] + (monom[best] - 1,) + monom[best + 1 :]] = coeff
        else:
            without[monom] = coeff
    return with_x, without


def horner(graph: Graph, terms: Terms, ngens: int, last_first: bool) -> int:
    """A node for ``{monomial: coefficient}`` in greedy Horner form: the generator in most
    terms is factored out first (ties to the last generator with ``last_first``, else the
    first); an integer content is pulled out."""
    if not terms:
        return graph.const(0.0)
    g = content(terms)
    if g not in (0, 1):
        inner = horner(graph, {m: v / g for m, v in terms.items()}, ngens, last_first)
        return graph.neg(inner) if g == -1 else graph.mul(graph.const(g), inner)
    if len(terms) == 1:
        ((monom, coeff),) = terms.items()
        return _monomial_node(graph, monom[:ngens], coeff)
    counts = [len(column) - column.count(0) for column in zip(*terms)]  # terms with each generator
    best = max(range(ngens), key=lambda i: (counts[i], i if last_first else -i))
    with_x, without = _split_on(terms, best)
    node = graph.mul(graph.gen(best), horner(graph, with_x, ngens, last_first))
    return graph.add(node, horner(graph, without, ngens, last_first)) if without else node
