"""The code-generation plan of an analysis: generators, Horner forms, shared subexpressions.

:func:`plan` reads the closed forms of an analysis as polynomials in the generators (the
cosine and sine of each angle, the lengths, the free parameters), puts each in greedy
Horner form in one hash-consed graph per function (:mod:`.graph`) and schedules the
evaluation (:func:`schedule`: which nodes are named temporaries). The :class:`Program` it
returns is what every renderer (Python, C, Octave) writes.
"""

from __future__ import annotations

import functools
import keyword
import re
import sys
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

import flint
import numpy as np
import sympy as sp

from ...algebra.names import angle_names
from ...algebra.trigpoly import TrigPoly
from ...errors import GasingError
from ...singularity.results import exact_polys
from .. import escape
from .graph import LEAVES, Graph, Monomial, Terms, horner

if TYPE_CHECKING:
    from ...singularity.results import Results

__all__ = [
    "CodegenError", "Function", "Program", "plan", "schedule", "FUNCTIONS", "MAX_INLINE_DEPTH", "TIE_BREAK_TERMS",
    "C99_KEYWORDS",
]

#: Names refused outright (a keyword of C99 or of Python cannot name a variable in the
#: generated code, and is almost surely a mistake). Other names reserved in the target
#: language are renamed, see :func:`~gasing.export.codegen.render.renamed`.
C99_KEYWORDS = frozenset(
    """auto break case char const continue default do double else enum extern float for goto if inline
    int long register restrict return short signed sizeof static struct switch typedef union unsigned void
    volatile while""".split()
)

#: Deepest inline expression before it is given a name (readability, and Python's limit
#: on nested parentheses).
MAX_INLINE_DEPTH = 12

FUNCTIONS = ("condition", "constraint", "closure")

#: Terms of one function above which the Horner form is built with one tie-break, not two.
TIE_BREAK_TERMS = 5000


class CodegenError(GasingError, ValueError):
    """Expressions that cannot be turned into code (an undeclared symbol, a bad name)."""


@dataclass(frozen=True)
class Function:
    """The evaluation plan of one generated function.

    ``steps`` are the named temporaries ``(name, node)`` in evaluation order, ``outputs``
    the result nodes, ``nodes`` every arithmetic node evaluated, ``generators`` the
    generator names the function reads, ``trig`` angle -> (cosine name or None, sine name
    or None).
    """

    name: str
    labels: tuple[str, ...]
    graph: Graph = field(repr=False)
    outputs: tuple[int, ...] = ()
    steps: tuple[tuple[str, int], ...] = ()
    nodes: tuple[int, ...] = ()
    generators: tuple[str, ...] = ()
    trig: dict[str, tuple[str | None, str | None]] = field(default_factory=dict)


@dataclass(frozen=True)
class Program:
    """What to generate for one analysis (shared by the Python and the C output).

    Attributes
    ----------
    name, description : str
    variables : tuple of str
        Configuration variables, in the mechanism's order (angles in radians).
    parameters : dict
        Free design parameter name -> default (float).
    fixed : dict
        Parameters substituted before deriving (a numeric analysis) -> value.
    generators : tuple of str
        The polynomial's generators: ``cos_<angle>``, ``sin_<angle>``, lengths, parameters.
    functions : dict
        ``"condition"``, ``"constraint"``, ``"closure"`` -> :class:`Function`.
    notes : tuple of str
        The factors of the reduced condition left out of ``condition``, with their meaning.
    """

    name: str
    description: str
    variables: tuple[str, ...]
    parameters: dict[str, float]
    fixed: dict[str, float]
    generators: tuple[str, ...]
    functions: dict[str, Function] = field(repr=False)
    notes: tuple[str, ...] = ()

    @property
    def identifier(self) -> str:
        """The mechanism's name as a C identifier (prefix of the C functions)."""
        ident = re.sub(r"\W", "_", self.name.lower(), flags=re.ASCII)
        return ident if ident[:1].isalpha() else "m_" + ident

    @property
    def arguments(self) -> tuple[str, ...]:
        """The variables, then the free parameters: every generated function's arguments."""
        return self.variables + tuple(self.parameters)

    def operations(self, function: str) -> dict[str, int]:
        """Operations of one evaluation of ``function`` after CSE: add, sub, mul, neg, and
        the transcendental calls (a tan for each angle needing both its cosine and sine)."""
        fn = self.functions[function]
        counts = {"add": 0, "sub": 0, "mul": 0, "neg": 0}
        for n in fn.nodes:
            counts[fn.graph.op(n)] += 1
        counts["tan"] = sum(1 for c, s in fn.trig.values() if c and s)
        counts["sin"] = sum(1 for c, s in fn.trig.values() if s and not c)
        counts["cos"] = sum(1 for c, s in fn.trig.values() if c and not s)
        return counts

    def flops(self, function: str, trig: bool = True) -> int:
        """Floating-point operations per evaluation after CSE, transcendental calls excluded;
        with ``trig``, the 8 operations (one a division) turning each tan(θ/2) into cos θ, sin θ."""
        ops = self.operations(function)
        return ops["add"] + ops["sub"] + ops["mul"] + ops["neg"] + (8 * ops["tan"] if trig else 0)


# -- the generators ------------------------------------------------------------------


#: Where a polynomial's generators go in the code (see :meth:`Generators.layout`).
Layout = tuple[tuple[tuple[int, int], ...], frozenset[int], tuple[int, ...], bool]


@dataclass(frozen=True)
class Generators:
    """The polynomial ring of the generated code.

    ``symbols`` in order (cosine and sine of each angle, the lengths, the free
    parameters), ``trig`` the substitution cos(θ) -> ``cos_θ``, sin(θ) -> ``sin_θ``,
    ``angle_of`` generator index -> (angle name, "cos" or "sin"), ``declared`` the symbols
    an expression may use.
    """

    symbols: tuple[sp.Symbol, ...]
    trig: dict[Any, sp.Symbol]
    angle_of: dict[int, tuple[str, str]]
    declared: frozenset[sp.Symbol]

    @property
    def names(self) -> tuple[str, ...]:
        """The generators' names, in order."""
        return tuple(s.name for s in self.symbols)

    @functools.cached_property
    def columns(self) -> dict[tuple[str, str], int]:
        """Generator slot -> its column: ``("cos"/"sin", angle)`` or ``("plain", name)``."""
        return _columns(self)

    @functools.cached_property
    def _layouts(self) -> dict[int, tuple[Any, Layout]]:
        return {}

    def layout(self, descriptors: tuple[Any, ...]) -> Layout:
        """How a polynomial's generators (its :class:`~gasing.algebra.trigpoly.Generator` tuple)
        land in the code: ``((generator, column) of each variable generator that has a column,
        in column order; the variable generators that have none; the number generators; whether
        generator k is column k for every column)``; kept per tuple."""
        known = self._layouts.get(id(descriptors))
        if known is not None and known[0] is descriptors:
            return known[1]
        column = self.columns
        where_to: dict[int, int] = {}
        unslotted, numbers = [], []
        for i, g in enumerate(descriptors):
            if g.is_number:
                numbers.append(i)
                continue
            slot = (g.kind, str(g.variable)) if g.kind in ("cos", "sin") else ("plain", str(g.variable))
            if slot in column:
                where_to[i] = column[slot]
            else:
                unslotted.append(i)
        pairs = tuple(sorted(where_to.items(), key=lambda ij: ij[1]))
        n = len(self.symbols)
        identity = [i for i, _ in pairs] == list(range(n)) and [j for _, j in pairs] == list(range(n))
        out = (pairs, frozenset(unslotted), tuple(numbers), identity)
        self._layouts[id(descriptors)] = (descriptors, out)  # the tuple kept alive: its id stays its own
        return out


def _check_names(names: Iterable[str], what: str) -> None:
    """Refuse a name that cannot be an argument in Python and C (naming it)."""
    for n in names:
        if not (n.isidentifier() and n.isascii()):
            raise CodegenError(
                f"{what} name {escape.shorten(repr(n))} is not an identifier (ASCII letters, digits, _); "
                "rename it to generate code"
            )
        if keyword.iskeyword(n) or n in C99_KEYWORDS or n.startswith("_"):
            raise CodegenError(
                f"{what} name {n!r} is a keyword of the generated Python or C (or starts with _); rename it"
            )


def _generators(variables: Sequence[Any], free: Sequence[sp.Symbol]) -> Generators:
    """The generators of an analysis' variables and free parameters (checking the names)."""
    _check_names([v.name for v in variables], "variable")
    _check_names([p.name for p in free], "parameter")
    syms: list[sp.Symbol] = []
    subs: dict[Any, sp.Symbol] = {}
    angle_of: dict[int, tuple[str, str]] = {}
    for v in variables:
        if v.kind == "angle":
            c, s = (sp.Symbol(n) for n in angle_names(v.name))
            subs[sp.cos(v.symbol)], subs[sp.sin(v.symbol)] = c, s
            angle_of[len(syms)], angle_of[len(syms) + 1] = (v.name, "cos"), (v.name, "sin")
            syms += [c, s]
    syms += [v.symbol for v in variables if v.kind == "length"] + list(free)
    trig_names = {syms[i].name for i in angle_of}
    clash = sorted(trig_names & ({v.name for v in variables} | {p.name for p in free}))
    if clash:
        raise CodegenError(
            f"{', '.join(clash)} is both a name and the generated cosine or sine of an angle; rename it"
        )
    declared = frozenset({v.symbol for v in variables} | set(free))
    return Generators(tuple(syms), subs, angle_of, declared)


# -- reading the expressions -----------------------------------------------------------


def _float(number: Any) -> float:
    """A sympy number as the nearest float (through 30 digits, like every coefficient)."""
    return float(sp.sympify(number).evalf(30))


def _generator_power(factor: Any, index: dict[Any, int]) -> tuple[int, int] | None:
    """(generator index, exponent) of a factor that is a positive power of a generator, else None."""
    base, exp = factor.as_base_exp()
    if base in index and exp.is_Integer and exp > 0:
        return index[base], int(exp)
    return None


def _monomials(expr: Any, index: dict[Any, int]) -> Terms | None:
    """``{monomial: float coefficient}`` of an expanded sum of monomials in the generators
    (the engine's output), read term by term; None if ``expr`` is not of that form."""
    out: dict[Monomial, float] = {}
    values: dict[tuple[Any, ...], Any] = {}  # a term's irrational number factors -> their product to 30 digits
    kinds: dict[Any, tuple[int, int] | None] = {}  # factor -> (generator, exponent), None for a number
    for term in sp.Add.make_args(expr):
        monom, numbers = [0] * len(index), []
        for factor in sp.Mul.make_args(term):
            if factor not in kinds:
                kind = _generator_power(factor, index)
                if kind is None and factor.free_symbols:
                    return None  # not a monomial in the generators
                kinds[factor] = kind
            known = kinds[factor]
            if known is None:
                numbers.append(factor)
            else:
                monom[known[0]] += known[1]
        rational = numbers.pop(0) if numbers and numbers[0].is_Rational else sp.Integer(1)
        key_numbers = tuple(numbers)
        if key_numbers not in values:
            values[key_numbers] = sp.Mul(*key_numbers).evalf(30) if key_numbers else None
        rest = values[key_numbers]
        value = rational.p / rational.q if rest is None else float(rational * rest)
        key = tuple(monom)
        out[key] = out.get(key, 0.0) + value
    return {m: v for m, v in out.items() if v}


#: Bits of the ball arithmetic a coefficient with radicals is computed in before it is rounded
#: to a double (the rounding is then the only error, barring a tie within 2^-120).
COEFFICIENT_BITS = 128


def _number_value(poly: TrigPoly, numbers: Sequence[int], key: tuple[int, ...]) -> Any:
    """The number part of a term (its radicals and constant cosines and sines to the powers
    ``key``) as a ball (``flint.arb``) at the current precision; None when there is none."""
    value = None
    for i, e in zip(numbers, key):
        if e:
            g = poly.gens[i]
            if g.kind == "radical":
                x = flint.arb(int(g.owner)).sqrt()
            else:  # a constant angle's cosine or sine (outside ℚ(√·))
                angle = flint.arb(sp.Float(g.owner, 60).__str__())
                x = angle.cos() if g.kind == "cosk" else angle.sin()
            value = x ** e if value is None else value * x ** e
    return value


def _columns(gens: Generators) -> dict[tuple[str, str], int]:
    """Generator slot -> its column in the code: ``("cos"/"sin", angle)`` or ``("plain", name)``."""
    column: dict[tuple[str, str], int] = {}
    for i, sym in enumerate(gens.symbols):
        if i in gens.angle_of:
            angle, kind = gens.angle_of[i]
            column[(kind, angle)] = i
        else:
            column[("plain", sym.name)] = i
    return column


def _mapped_keys(table: Any, layout: Layout, n: int) -> list[Monomial]:
    """The table's monomials over the code's ``n`` generators (the layout's pairs: the
    polynomial's generator -> the code's column; the others, numbers or unused, dropped)."""
    pairs, _, _, identity = layout
    if identity:
        return list(table.rows) if table.exponents.shape[1] == n else [row[:n] for row in table.rows]
    if len(table) <= 32:
        place = [0] * n
        out = []
        for row in table.rows:
            for i, j in pairs:
                place[j] = row[i]
            out.append(tuple(place))
        return out
    picked = np.zeros((len(table), n), dtype=np.int64)
    picked[:, [j for _, j in pairs]] = table.exponents[:, [i for i, _ in pairs]]
    return list(map(tuple, picked.tolist()))


def _poly_terms(poly: TrigPoly, gens: Generators, where: str) -> Terms:
    """``{monomial: float}`` of an exact polynomial, read from its table: the generators of the
    code by name, the number generators (radicals, constant angles) folded into the coefficient,
    each coefficient the nearest double of the exact sum of the terms it gathers."""
    layout = gens.layout(poly.gens)
    _, unslotted, numbers, _ = layout
    used = poly.used()
    for i in used:
        if i in unslotted:
            g = poly.gens[i]
            raise CodegenError(
                f"{where} uses {g.variable}, which is not among the declared arguments "
                f"({', '.join(sorted(s.name for s in gens.declared))})"
            )
    numbers_used = any(i in numbers for i in used)
    table = poly.table
    keys = _mapped_keys(table, layout, len(gens.symbols))
    if not numbers_used:
        # distinct generators go to distinct columns: the monomials stay distinct, and each
        # coefficient is one exact rational, whose double the table holds (correctly rounded)
        return dict(zip(keys, table.float_list))
    floats = table.float_list
    parts = list(map(tuple, table.exponents[:, list(numbers)].tolist()))
    values: dict[tuple[int, ...], Any] = {}
    single: dict[tuple[int, int, tuple[int, ...]], float] = {}  # (coefficient, number part) -> its double
    old = flint.ctx.prec
    if len(set(keys)) == len(keys):  # each term alone at its monomial (a radical times a polynomial)
        out: dict[Monomial, float] = {}
        try:
            flint.ctx.prec = COEFFICIENT_BITS
            for t, k in enumerate(keys):
                part = parts[t]
                if not any(part):
                    if floats[t]:
                        out[k] = floats[t]  # correctly rounded
                    continue
                key = (*table.fractions[t], part)
                v = single.get(key)
                if v is None:  # coefficients and numbers repeat: each product computed once
                    if part not in values:
                        values[part] = _number_value(poly, numbers, part)
                    v = single[key] = float((flint.arb(table.coefficients[t]) * values[part]).mid())
                if v:
                    out[k] = v
        finally:
            flint.ctx.prec = old
        return out
    with_numbers = [any(part) for part in parts]
    count: dict[Monomial, int] = {}
    for k in keys:
        count[k] = count.get(k, 0) + 1
    out = {}
    rest: dict[Monomial, list[int]] = {}
    for t, k in enumerate(keys):
        if count[k] == 1 and not with_numbers[t]:
            if floats[t]:
                out[k] = floats[t]  # correctly rounded
        else:
            rest.setdefault(k, []).append(t)
    order = dict.fromkeys(keys)  # the table's order, which the Horner form's ties follow
    try:
        flint.ctx.prec = COEFFICIENT_BITS
        for k, rows in rest.items():
            if len(rows) == 1:  # one coefficient times a number: coefficients and numbers repeat
                t = rows[0]
                key = (*table.fractions[t], parts[t])
                if key not in single:
                    if parts[t] not in values:
                        values[parts[t]] = _number_value(poly, numbers, parts[t])
                    single[key] = float((flint.arb(table.coefficients[t]) * values[parts[t]]).mid())
                if single[key]:
                    out[k] = single[key]
                continue
            total = flint.arb(0)
            for t in rows:
                part = parts[t]
                if part not in values:
                    values[part] = _number_value(poly, numbers, part)
                c = flint.arb(table.coefficients[t])
                total += c if values[part] is None else c * values[part]
            value = float(total.mid())
            if value:
                out[k] = value
    finally:
        flint.ctx.prec = old
    return {k: out[k] for k in order if k in out}


def _terms(expr: Any, gens: Generators, where: str) -> Terms:
    """``{monomial: float}`` of an expression in the generators (or of an exact TrigPoly),
    after checking its symbols."""
    if isinstance(expr, TrigPoly):
        return _poly_terms(expr, gens, where)
    expr = sp.sympify(expr)
    syms = list(gens.symbols)
    # the engine's output, an expanded sum of monomials in sin/cos of the angles and the other
    # generators: read directly (every symbol in it is then a declared one)
    trig_symbols = set(gens.trig.values())
    atoms = {**{trig: syms.index(g) for trig, g in gens.trig.items()},
             **{s: i for i, s in enumerate(syms) if s not in trig_symbols}}
    fast = _monomials(expr, atoms)
    if fast is not None:
        return fast
    missing = expr.free_symbols - gens.declared
    if missing:
        raise CodegenError(
            f"{where} uses {', '.join(sorted(s.name for s in missing))}, which is not among the declared "
            f"arguments ({', '.join(sorted(s.name for s in gens.declared))})"
        )
    poly_expr = expr.xreplace(gens.trig)
    leftover = sorted(poly_expr.atoms(sp.Function), key=sp.default_sort_key)
    if leftover:
        raise CodegenError(
            f"{where}: {sp.sstr(leftover[0])} is not the sine or cosine of one angle variable; only "
            "polynomials in sin/cos of the angles, the lengths and the parameters can be generated"
        )
    exact = dict(sp.Poly(poly_expr, *syms).terms()) if syms else {(): poly_expr}
    out = {}
    for monom, coeff in exact.items():
        value = _float(coeff)
        if value:
            out[tuple(monom)] = value
    return out


# -- scheduling ------------------------------------------------------------------------


def _evaluation_order(graph: Graph, outputs: Sequence[int]) -> tuple[list[int], dict[int, int]]:
    """The nodes the outputs need, children before parents, and how often each is read."""
    uses: dict[int, int] = {}
    order: list[int] = []

    def first_visit(n: int) -> bool:
        uses[n] = uses.get(n, 0) + 1
        return uses[n] == 1

    # depth-first, children in order, iteratively: a graph may be deeper than Python's stack
    for root in outputs:
        stack = [(root, iter(graph.children(root)))] if first_visit(root) else []
        while stack:
            n, children = stack[-1]
            for child in children:
                if first_visit(child):
                    stack.append((child, iter(graph.children(child))))
                    break
            else:
                stack.pop()
                order.append(n)
    return order, uses


def _named(graph: Graph, order: Sequence[int], uses: dict[int, int], outputs: Sequence[int]) -> list[int]:
    """The nodes given a name: those read twice, and those nested deeper than MAX_INLINE_DEPTH."""
    depth: dict[int, int] = {}
    named = []
    for n in order:  # children before parents
        if graph.op(n) in LEAVES:
            depth[n] = 0
            continue
        d = 1 + max(depth[c] for c in graph.children(n))
        if uses[n] > 1 or (d > MAX_INLINE_DEPTH and n not in outputs):
            named.append(n)
            d = 0
        depth[n] = d
    return named


def _trig_needs(used_gens: Sequence[int], generators: Sequence[str],
                angle_of: dict[int, tuple[str, str]]) -> dict[str, tuple[str | None, str | None]]:
    """Angle -> (its cosine's name or None, its sine's name or None), for the generators used."""
    trig: dict[str, tuple[str | None, str | None]] = {}
    for i in used_gens:
        if i in angle_of:
            angle, kind = angle_of[i]
            c, s = trig.get(angle, (None, None))
            trig[angle] = (generators[i], s) if kind == "cos" else (c, generators[i])
    return trig


def schedule(name: str, labels: Sequence[str], graph: Graph, outputs: Sequence[int], generators: Sequence[str],
             angle_of: dict[int, tuple[str, str]]) -> Function:
    """Evaluation order of the nodes the outputs need; name those used twice or nested deep."""
    order, uses = _evaluation_order(graph, outputs)
    named = _named(graph, order, uses, outputs)
    used_gens = sorted({graph.nodes[n][1] for n in order if graph.op(n) == "gen"})
    return Function(
        name=name,
        labels=tuple(labels),
        graph=graph,
        outputs=tuple(outputs),
        steps=tuple((f"_x{k}", n) for k, n in enumerate(named)),
        nodes=tuple(n for n in order if graph.op(n) not in LEAVES),
        generators=tuple(generators[i] for i in used_gens),
        trig=_trig_needs(used_gens, generators, angle_of),
    )


# -- the plan --------------------------------------------------------------------------


def _conditions_instead(analysis: Results, which: Sequence[str]) -> tuple[str, ...]:
    """``conditions(*q)`` (shape (K, ...)) in place of ``condition`` when a redundantly
    actuated mechanism has no single polynomial (docs/design.md §7)."""
    if "condition" in which and analysis.redundancy != "none" and len(analysis.conditions) > 1:
        return tuple("conditions" if name == "condition" else name for name in which)
    return tuple(which)


def _expressions(analysis: Results, name: str) -> tuple[list[Any], list[str]]:
    """The expressions of one generated function and their labels: the exact TrigPolys where
    the analysis has them (read as tables), else the sympy expressions."""
    exact = exact_polys(analysis, name)
    if exact is None:
        return _sympy_expressions(analysis, name)
    if name == "closure":
        labels = [label for label, _ in analysis.closures]
    elif name == "condition":
        labels = ["condition"]
    else:
        labels = [f"{name}[{i}]" for i in range(len(exact))]
    return list(exact), labels


def _sympy_expressions(analysis: Results, name: str) -> tuple[list[Any], list[str]]:
    """The sympy expressions of one generated function and their labels."""
    sources: dict[str, Callable[[], tuple[list[Any], list[str]]]] = {
        "condition": lambda: ([analysis.condition], ["condition"]),
        "conditions": lambda: (list(analysis.conditions), [f"conditions[{i}]" for i in range(len(analysis.conditions))]),
        "constraint": lambda: (list(analysis.constraint), [f"constraint[{i}]" for i in range(len(analysis.constraint))]),
        "closure": lambda: ([c for _, c in analysis.closures], [label for label, _ in analysis.closures]),
    }
    return sources[name]()


def _function(name: str, exprs: Sequence[Any], labels: Sequence[str], gens: Generators) -> Function:
    """The cheapest plan of one function over the tie-breaks of the Horner form."""
    polys = [_terms(e, gens, f"{name} {label!r}") for e, label in zip(exprs, labels)]
    candidates = []
    # both tie-breaks on functions of moderate size; one above TIE_BREAK_TERMS terms, where the
    # second costs as much again and gains little (0.5 % of the operations on the 3-RPS)
    tie_breaks = (False, True) if sum(len(p) for p in polys) <= TIE_BREAK_TERMS else (True,)
    # the greedy Horner form recurses once per power it factors out: as deep as the degrees
    depth = sum(max((m[i] for p in polys for m in p), default=0) for i in range(len(gens.symbols)))
    limit = sys.getrecursionlimit()
    for last_first in tie_breaks:
        graph = Graph()
        try:
            sys.setrecursionlimit(max(limit, 4 * (depth + len(gens.symbols)) + 1000))
            outputs = [horner(graph, p, len(gens.symbols), last_first) for p in polys]
        finally:
            sys.setrecursionlimit(limit)
        candidates.append(schedule(name, labels, graph, outputs, gens.names, gens.angle_of))
    return min(candidates, key=lambda f: len(f.nodes))  # first on a tie


def _note(factor: Any) -> str:
    """A factor left out of ``condition``, with its multiplicity and meaning."""
    expr = sp.sstr(factor.expr)
    if factor.multiplicity > 1:
        expr = f"({expr})^{factor.multiplicity}" if len(sp.Add.make_args(factor.expr)) > 1 else f"{expr}^{factor.multiplicity}"
    return f"{expr}  ({factor.kind})" if factor.kind == "constant" else f"{expr}  ({factor.kind}: {factor.meaning})"


def plan(analysis: Results, which: Sequence[str] = FUNCTIONS) -> Program:
    """The code-generation plan of an analysis (see :class:`Program`).

    Raises
    ------
    CodegenError
        If an expression uses a symbol that is neither a configuration variable nor a free
        parameter (naming it), a function other than sin/cos of an angle, or a name that
        cannot be an argument in Python and C.
    """
    mechanism = analysis.mechanism
    variables = mechanism.variables
    free = tuple(analysis.free_parameters)
    gens = _generators(variables, free)
    functions = {name: _function(name, *_expressions(analysis, name), gens)
                 for name in _conditions_instead(analysis, which)}
    return Program(
        name=mechanism.name,
        description=mechanism.description,
        variables=tuple(v.name for v in variables),
        parameters={p.name: float(analysis.parameters[p]) for p in free},
        fixed={p.name: float(v) for p, v in analysis.parameters.items()} if analysis.numeric else {},
        generators=gens.names,
        functions=functions,
        notes=tuple(_note(f) for f in analysis.factors if f.kind != "essential"),
    )
