"""Generated code for the closed forms: a numpy module and a C99 header.

The conditions of an :class:`~gasing.singularity.analysis.Analysis` are polynomials in
the cosines and sines of the angle variables, the length variables and the free design
parameters (the engine's normal form, DESIGN §3). Code generation works on exactly that:

1. the cosine and sine of each angle are computed once, at the top of each function —
   from a single ``tan(θ/2)`` when both are needed (one transcendental call instead of
   two, accurate to a few ulps everywhere);
2. each polynomial is put in a greedy multivariate Horner form (the generator occurring
   in most terms is factored out first; integer contents are pulled out), trying two
   tie-breaks and keeping the cheaper (one tie-break for functions of more than
   ``TIE_BREAK_TERMS`` terms);
3. the expression graph of all outputs of a function is hash-consed, so a common
   subexpression is computed once and named ``_x0, _x1, ...`` in order of evaluation.

Every step is deterministic — sorted polynomial terms, ordered tie-breaks, no set or hash
iteration — so the generated text is byte-identical on every run, whatever
``PYTHONHASHSEED``. Every free symbol of the expressions must be a declared argument
(:class:`CodegenError` names any other). Rendering returns a string; :func:`write` puts
it in a file.

>>> import gasing
>>> from gasing.export import codegen
>>> program = codegen.plan(gasing.analyze(gasing.models.four_bar()))
>>> program.arguments
('theta1', 'theta2', 'a', 'b', 'c', 'd')
>>> program.operations("condition")
{'add': 1, 'sub': 1, 'mul': 4, 'neg': 0, 'tan': 2, 'sin': 0, 'cos': 0}
"""

from __future__ import annotations

import contextlib
import errno
import keyword
import math
import os
import re
import tempfile
from dataclasses import dataclass, field, replace
from pathlib import Path

import sympy as sp

from ..errors import GasingError
from . import escape

__all__ = [
    "CodegenError", "Program", "plan", "python_source", "c_source", "c_definitions", "header_lines", "write", "BLOCK",
]

#: Names refused outright (a keyword of C99 or of Python cannot name a variable in the
#: generated code, and is almost surely a mistake). Other names reserved in the target
#: language are renamed, see :func:`_renamed`.
C99_KEYWORDS = frozenset(
    """auto break case char const continue default do double else enum extern float for goto if inline
    int long register restrict return short signed sizeof static struct switch typedef union unsigned void
    volatile while""".split()
)
#: Names of the generated Python module itself (and numpy's usual aliases).
PYTHON_OWN = frozenset(
    {"BLOCK", "NAME", "VARIABLES", "PARAMETERS", "CLOSURES", "condition", "constraint", "closure", "np", "numpy"}
)
#: Names an argument of the generated C or Python takes renamed (a trailing ``_``).
C_RESERVED = escape.C_RESERVED | {"out"}
PYTHON_RESERVED = escape.PYTHON_RESERVED | PYTHON_OWN

#: Values per block when the generated numpy code evaluates arrays: the temporaries of a
#: block stay in cache.
BLOCK = 8192

#: Deepest inline expression before it is given a name (readability, and Python's limit
#: on nested parentheses).
MAX_INLINE_DEPTH = 12

FUNCTIONS = ("condition", "constraint", "closure")

#: Terms of one function above which the Horner form is built with one tie-break, not two.
TIE_BREAK_TERMS = 5000


class CodegenError(GasingError, ValueError):
    """Expressions that cannot be turned into code (an undeclared symbol, a bad name)."""


# -- expression graph ----------------------------------------------------------------


class _Graph:
    """Hash-consed nodes ``("const", c)``, ``("gen", i)``, ``("neg", a)``, ``(op, a, b)``.

    Constants are non-negative; a sign is a ``neg`` node, folded into ``sub`` where it
    meets an addition, so ``x - y`` is never written ``x + -1.0*y``.
    """

    def __init__(self):
        self.nodes = []
        self._index = {}

    def _node(self, key):
        if key not in self._index:
            self._index[key] = len(self.nodes)
            self.nodes.append(key)
        return self._index[key]

    def op(self, n):
        return self.nodes[n][0]

    def const(self, value):
        value = float(value)
        return self.neg(self._node(("const", -value))) if value < 0 else self._node(("const", value))

    def gen(self, i):
        return self._node(("gen", i))

    def neg(self, a):
        return self.nodes[a][1] if self.op(a) == "neg" else self._node(("neg", a))

    def _is_one(self, a):
        return self.nodes[a] == ("const", 1.0)

    def mul(self, a, b):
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

    def add(self, a, b):
        neg_a, neg_b = self.op(a) == "neg", self.op(b) == "neg"
        if neg_a and neg_b:
            return self.neg(self.add(self.nodes[a][1], self.nodes[b][1]))
        if neg_b:
            return self._node(("sub", a, self.nodes[b][1]))
        if neg_a:
            return self._node(("sub", b, self.nodes[a][1]))
        return self._node(("add", a, b))


def _content(terms):
    """The integer content of integer-valued coefficients, signed like them (else 1)."""
    values = list(terms.values())
    if len(values) < 2 or not all(v == int(v) and abs(v) < 2**52 for v in values):
        return 1
    g = 0
    for v in values:
        g = math.gcd(g, int(abs(v)))
    return -g if all(v < 0 for v in values) else g


def _horner(graph, terms, ngens, last_first):
    """A node for ``{monomial: coefficient}`` in greedy Horner form."""
    if not terms:
        return graph.const(0.0)
    g = _content(terms)
    if g not in (0, 1):
        inner = _horner(graph, {m: v / g for m, v in terms.items()}, ngens, last_first)
        return graph.neg(inner) if g == -1 else graph.mul(graph.const(g), inner)
    if len(terms) == 1:
        ((monom, coeff),) = terms.items()
        node = graph.const(coeff)
        for i in range(ngens):
            for _ in range(monom[i]):
                node = graph.mul(node, graph.gen(i))
        return node
    counts = [len(column) - column.count(0) for column in zip(*terms)]  # terms with each generator
    best = max(range(ngens), key=lambda i: (counts[i], i if last_first else -i))
    with_x, without = {}, {}
    for monom, coeff in terms.items():
        if monom[best]:
            with_x[monom[:best] + (monom[best] - 1,) + monom[best + 1 :]] = coeff
        else:
            without[monom] = coeff
    node = graph.mul(graph.gen(best), _horner(graph, with_x, ngens, last_first))
    return graph.add(node, _horner(graph, without, ngens, last_first)) if without else node


# -- the plan ------------------------------------------------------------------------


@dataclass(frozen=True)
class Function:
    """The evaluation plan of one generated function.

    ``steps`` are the named temporaries ``(name, node)`` in evaluation order, ``outputs``
    the result nodes, ``nodes`` every arithmetic node evaluated, ``generators`` the
    generator names the function reads, ``trig`` angle -> (cosine name or None, sine name
    or None).
    """

    name: str
    labels: tuple
    graph: _Graph = field(repr=False)
    outputs: tuple = ()
    steps: tuple = ()
    nodes: tuple = ()
    generators: tuple = ()
    trig: dict = field(default_factory=dict)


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
    variables: tuple
    parameters: dict
    fixed: dict
    generators: tuple
    functions: dict = field(repr=False)
    notes: tuple = ()

    @property
    def identifier(self):
        """The mechanism's name as a C identifier (prefix of the C functions)."""
        ident = re.sub(r"\W", "_", self.name.lower(), flags=re.ASCII)
        return ident if ident[:1].isalpha() else "m_" + ident

    @property
    def arguments(self):
        return self.variables + tuple(self.parameters)

    def operations(self, function):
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

    def flops(self, function, trig=True):
        """Floating-point operations per evaluation after CSE, transcendental calls excluded;
        with ``trig``, the 8 operations (one a division) turning each tan(θ/2) into cos θ, sin θ."""
        ops = self.operations(function)
        return ops["add"] + ops["sub"] + ops["mul"] + ops["neg"] + (8 * ops["tan"] if trig else 0)


def _check_names(names, what):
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


def _terms(expr, syms, subs, declared, where):
    """``{monomial: float}`` of an expression in the generators, after checking its symbols."""
    expr = sp.sympify(expr)
    # the engine's output, an expanded sum of monomials in sin/cos of the angles and the other
    # generators: read directly (every symbol in it is then a declared one)
    atoms = {**{trig: syms.index(g) for trig, g in subs.items()}, **{s: i for i, s in enumerate(syms) if s not in subs.values()}}
    fast = _monomials(expr, atoms)
    if fast is not None:
        return fast
    missing = expr.free_symbols - declared
    if missing:
        raise CodegenError(
            f"{where} uses {', '.join(sorted(s.name for s in missing))}, which is not among the declared "
            f"arguments ({', '.join(sorted(s.name for s in declared))})"
        )
    poly_expr = expr.xreplace(subs)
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


def _float(number):
    """A sympy number as the nearest float (through 30 digits, like every coefficient)."""
    return float(sp.sympify(number).evalf(30))


def _monomials(expr, index):
    """``{monomial: float coefficient}`` of an expanded sum of monomials in the generators
    (the engine's output), read term by term; None if ``expr`` is not of that form."""
    out = {}
    values = {}  # a term's irrational number factors -> their product to 30 digits (they repeat)
    kinds = {}  # factor -> (generator index, exponent), or None for a number (factors repeat)
    for term in sp.Add.make_args(expr):
        monom, numbers = [0] * len(index), []
        for factor in sp.Mul.make_args(term):
            if factor not in kinds:
                base, exp = factor.as_base_exp()
                if base in index and exp.is_Integer and exp > 0:
                    kinds[factor] = (index[base], int(exp))
                elif factor.free_symbols:
                    return None
                else:
                    kinds[factor] = None
            kind = kinds[factor]
            if kind is None:
                numbers.append(factor)
            else:
                monom[kind[0]] += kind[1]
        rational = numbers.pop(0) if numbers and numbers[0].is_Rational else sp.Integer(1)
        numbers = tuple(numbers)
        if numbers not in values:
            values[numbers] = sp.Mul(*numbers).evalf(30) if numbers else None
        rest = values[numbers]
        value = rational.p / rational.q if rest is None else float(rational * rest)
        key = tuple(monom)
        out[key] = out.get(key, 0.0) + value
    return {m: v for m, v in out.items() if v}


def _schedule(name, labels, graph, outputs, generators, angle_of):
    """Evaluation order of the nodes the outputs need; name those used twice or nested deep."""
    uses, order = {}, []

    def visit(n):
        uses[n] = uses.get(n, 0) + 1
        if uses[n] > 1:
            return
        if graph.op(n) not in ("const", "gen"):
            for child in graph.nodes[n][1:]:
                visit(child)
        order.append(n)

    for n in outputs:
        visit(n)
    depth, named = {}, []
    for n in order:  # children before parents
        if graph.op(n) in ("const", "gen"):
            depth[n] = 0
            continue
        d = 1 + max(depth[c] for c in graph.nodes[n][1:])
        if uses[n] > 1 or (d > MAX_INLINE_DEPTH and n not in outputs):
            named.append(n)
            d = 0
        depth[n] = d
    used_gens = sorted({graph.nodes[n][1] for n in order if graph.op(n) == "gen"})
    trig = {}
    for i in used_gens:
        if i in angle_of:
            angle, kind = angle_of[i]
            c, s = trig.get(angle, (None, None))
            trig[angle] = (generators[i], s) if kind == "cos" else (c, generators[i])
    return Function(
        name=name,
        labels=tuple(labels),
        graph=graph,
        outputs=tuple(outputs),
        steps=tuple((f"_x{k}", n) for k, n in enumerate(named)),
        nodes=tuple(n for n in order if graph.op(n) not in ("const", "gen")),
        generators=tuple(generators[i] for i in used_gens),
        trig=trig,
    )


def plan(analysis, which=FUNCTIONS):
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
    _check_names([v.name for v in variables], "variable")
    _check_names([p.name for p in free], "parameter")
    syms, subs, angle_of = [], {}, {}
    for v in variables:
        if v.kind == "angle":
            c, s = sp.Symbol(f"cos_{v.name}"), sp.Symbol(f"sin_{v.name}")
            subs[sp.cos(v.symbol)], subs[sp.sin(v.symbol)] = c, s
            angle_of[len(syms)], angle_of[len(syms) + 1] = (v.name, "cos"), (v.name, "sin")
            syms += [c, s]
    syms += [v.symbol for v in variables if v.kind == "length"] + list(free)
    generators = tuple(s.name for s in syms)
    trig_names = {generators[i] for i in angle_of}
    clash = sorted(trig_names & ({v.name for v in variables} | {p.name for p in free}))
    if clash:
        raise CodegenError(
            f"{', '.join(clash)} is both a name and the generated cosine or sine of an angle; rename it"
        )
    declared = {v.symbol for v in variables} | set(free)
    which = _conditions_instead(analysis, which)
    sources = {
        "condition": lambda: ([analysis.condition], ["condition"]),
        "conditions": lambda: (list(analysis.conditions), [f"conditions[{i}]" for i in range(len(analysis.conditions))]),
        "constraint": lambda: (list(analysis.constraint), [f"constraint[{i}]" for i in range(len(analysis.constraint))]),
        "closure": lambda: ([c for _, c in analysis.closures], [label for label, _ in analysis.closures]),
    }
    functions = {}
    for name in which:
        exprs, labels = sources[name]()
        polys = [_terms(e, syms, subs, declared, f"{name} {label!r}") for e, label in zip(exprs, labels)]
        candidates = []
        # both tie-breaks on functions of moderate size; one above TIE_BREAK_TERMS terms, where the
        # second costs as much again and gains little (0.5 % of the operations on the 3-RPS)
        tie_breaks = (False, True) if sum(len(p) for p in polys) <= TIE_BREAK_TERMS else (True,)
        for last_first in tie_breaks:
            graph = _Graph()
            outputs = [_horner(graph, p, len(syms), last_first) for p in polys]
            candidates.append(_schedule(name, labels, graph, outputs, generators, angle_of))
        functions[name] = min(candidates, key=lambda f: len(f.nodes))  # first on a tie
    return Program(
        name=mechanism.name,
        description=mechanism.description,
        variables=tuple(v.name for v in variables),
        parameters={p.name: float(analysis.parameters[p]) for p in free},
        fixed={p.name: float(v) for p, v in analysis.parameters.items()} if analysis.numeric else {},
        generators=generators,
        functions=functions,
        notes=tuple(_note(f) for f in analysis.factors if f.kind != "essential"),
    )


def _conditions_instead(analysis, which):
    """``conditions(*q)`` (shape (K, ...)) in place of ``condition`` when a redundantly
    actuated mechanism has no single polynomial (DESIGN §7)."""
    if "condition" in which and analysis.redundancy != "none" and len(analysis.conditions) > 1:
        return tuple("conditions" if name == "condition" else name for name in which)
    return which


def _note(factor):
    expr = sp.sstr(factor.expr)
    if factor.multiplicity > 1:
        expr = f"({expr})^{factor.multiplicity}" if len(sp.Add.make_args(factor.expr)) > 1 else f"{expr}^{factor.multiplicity}"
    return f"{expr}  ({factor.kind})" if factor.kind == "constant" else f"{expr}  ({factor.kind}: {factor.meaning})"


# -- rendering, shared ---------------------------------------------------------------


def number(value):
    """A float literal valid in Python, C and Octave (always with a point or exponent)."""
    text = repr(float(value))
    return text if ("e" in text or "." in text) else text + ".0"


def render(fn, generators, node, names, times="*"):
    """Text of a node: named temporaries by name, the rest inline, parenthesised wherever
    the grouping differs from left-to-right evaluation, so that every target computes the
    same operations in the same order. ``times`` is the product operator (``*`` for
    Python and C, ``.*`` for Octave, where unary minus binds tighter than ``.*`` too)."""
    graph = fn.graph

    def text(n, parent=0, right=False):
        if n in names:
            return names[n]
        node_ = graph.nodes[n]
        op = node_[0]
        if op == "const":
            return number(node_[1])
        if op == "gen":
            return generators[node_[1]]
        if op == "neg":
            s, prec = f"-{text(node_[1], 3)}", 3
        elif op == "mul":
            s, prec = f"{text(node_[1], 2)}{times}{text(node_[2], 2, right=True)}", 2
        else:
            s, prec = f"{text(node_[1], 1)} {'+' if op == 'add' else '-'} {text(node_[2], 1, right=True)}", 1
        return f"({s})" if prec < parent or (right and prec == parent) else s

    return text(node)


def _body(fn, generators, assign):
    """The temporaries (``assign(name, text)`` lines) and the outputs' texts."""
    names, lines = {}, []
    for t, n in fn.steps:
        lines.append(assign(t, render(fn, generators, n, names)))
        names[n] = t
    return lines, [render(fn, generators, n, names) for n in fn.outputs]


def header_lines(source, command):
    """The provenance lines every generated file starts with (without comment markers)."""
    import gasing

    return [
        f"Generated by gasing {gasing.__version__} from {source}",
        f"by `{command}`. Do not edit: regenerate.",
    ]


def _doc_lines(program, renamed=None, language=""):
    """The module docstring's / header comment's lines, as plain text (escaped by the
    renderer for its format)."""
    lines = [f"Singularity conditions of {program.name}" + (f": {program.description}." if program.description else ".")]
    lines += ["", f"Variables (angles in radians): {', '.join(program.variables)}."]
    if renamed:
        lines.append(
            f"Renamed (reserved in {language}): " + ", ".join(f"{old} -> {new}" for old, new in renamed.items()) + "."
        )
    if program.parameters:
        lines.append("Design parameters (defaults): " + ", ".join(f"{k} = {number(v)}" for k, v in program.parameters.items()) + ".")
    if program.fixed:
        lines.append("Parameters fixed when deriving: " + ", ".join(f"{k} = {number(v)}" for k, v in program.fixed.items()) + ".")
    lines += [
        "",
        "condition: zero exactly at the singular configurations (the essential factor of the",
        "reduced condition, Eqs. 21/27); its sign and scale carry no meaning.",
    ]
    if program.notes:
        lines.append("Factors of the reduced condition left out of it:")
        lines += [f"  {n}" for n in program.notes]
    if "constraint" in program.functions:
        k = len(program.functions["constraint"].outputs)
        lines += [
            f"constraint: {k} expressions, all zero exactly at the constraint singularities (Eq. 22)."
            if k
            else "constraint: none (the mechanism has no dummy joints)."
        ]
    if "closure" in program.functions and program.functions["closure"].outputs:
        lines.append("closure: the loop-closure residuals, zero where the mechanism assembles:")
        lines += [f"  {label} " for label in program.functions["closure"].labels]
    return [line.rstrip() for line in lines]


def _program(analysis_or_program):
    return analysis_or_program if isinstance(analysis_or_program, Program) else plan(analysis_or_program)


def _renamed(program, reserved):
    """The program with every argument and generator that is a reserved name of the target
    language renamed (a trailing ``_``, see :func:`escape.safe_names`), and the renaming."""
    names = list(program.arguments) + [g for g in program.generators if g not in program.arguments]
    mapping = escape.safe_names(names, reserved)
    changed = {old: new for old, new in mapping.items() if old != new}
    if not changed:
        return program, {}

    def r(n):
        return mapping.get(n, n) if n else n

    functions = {
        key: replace(
            fn,
            generators=tuple(r(g) for g in fn.generators),
            trig={r(v): (r(c), r(s)) for v, (c, s) in fn.trig.items()},
        )
        for key, fn in program.functions.items()
    }
    renamed = replace(
        program,
        variables=tuple(r(v) for v in program.variables),
        parameters={r(k): v for k, v in program.parameters.items()},
        generators=tuple(r(g) for g in program.generators),
        functions=functions,
    )
    return renamed, changed


# -- Python --------------------------------------------------------------------------

_PYTHON_HELPERS = '''

def _scalar(*values):
    for v in values:
        if not isinstance(v, (float, int)):
            return False
    return True


def _broadcast(*values):
    # the arrays broadcast together and flattened; a single value stays a float
    shape = _np.broadcast_shapes(*(_np.shape(v) for v in values))
    out = []
    for v in values:
        v = _np.asarray(v, dtype=float)
        out.append(float(v.reshape(-1)[0]) if v.size == 1 else _np.broadcast_to(v, shape).reshape(-1))
    return out, shape


def _numpy_only(*values):
    # ndarrays, numpy scalars and Python numbers or sequences; other array types (dask, ...) go
    # through the plain ufunc expressions and keep their own type (a dask result stays lazy)
    for v in values:
        if not isinstance(v, (_np.ndarray, _np.generic, float, int, list, tuple)):
            return False
    return True


def _block_views(buffers, args, start, stop):
    # the buffers' first stop - start columns and the arguments' values start:stop
    return list(buffers[:, : stop - start]), [a if isinstance(a, float) else a[start:stop] for a in args]


def _cos_sin(t):
    # cos θ and sin θ from t = tan(θ/2): one transcendental call for both
    u = t*t
    w = 1.0/(1.0 + u)
    return (1.0 - u)*w, (t + t)*w'''

_PYTHON_DOCS = {
    "condition": "Zero exactly at the singular configurations: a float, or an array of the broadcast shape.",
    "constraint": "The expressions vanishing together at constraint singularities, stacked along axis 0.",
    "closure": "The loop-closure residuals, stacked along axis 0 (zero where the mechanism assembles).",
    "conditions": "The polynomials vanishing together exactly at the singular configurations, stacked along axis 0.",
}


def _python_trig(fn, indent, scalar):
    """Lines computing the cosines and sines a function needs.

    An angle needing both costs one tangent, turned into both by ``_cos_sin``. The scalar
    path computes the same operations on floats, so a float and an array argument give
    the same bits.
    """
    both = [(v, c, s) for v, (c, s) in fn.trig.items() if c and s]
    single = [(kind, v, g) for v, (c, s) in fn.trig.items() if not (c and s) for kind, g in (("cos", c), ("sin", s)) if g]
    lines = []
    if scalar:
        if both:
            halves = ", ".join(f"0.5*{v}" for v, _, _ in both) + ("," if len(both) == 1 else "")
            lines.append(f"{indent}_t = _np.tan(({halves})).tolist()")
            lines += [f"{indent}{c}, {s} = _cos_sin(_t[{k}])" for k, (_, c, s) in enumerate(both)]
        for kind in ("cos", "sin"):
            group = [(g, v) for k, v, g in single if k == kind]
            if group:
                comma = "," if len(group) == 1 else ""
                names = ", ".join(g for g, _ in group) + comma
                lines.append(f"{indent}{names} = _np.{kind}(({', '.join(v for _, v in group)}{comma})).tolist()")
    else:
        lines += [f"{indent}{c}, {s} = _cos_sin(_np.tan(0.5*{v}))" for v, c, s in both]
        lines += [f"{indent}{g} = _np.{kind}({v})" for kind, v, g in single]
    return lines


def _python_lazy(fn, kernel, arguments, indent):
    """Lines of the path for other array types: the plain ufunc expressions."""
    if not fn.outputs:
        return [f"{indent}return _np.zeros((0,) + _np.broadcast_shapes(*(_np.shape(v) for v in ({arguments},))))"]
    out = _python_trig(fn, indent, scalar=False)
    if fn.name == "condition":
        return out + [f"{indent}return {kernel}"]
    return out + [f"{indent}return _np.stack(_np.broadcast_arrays(*{kernel}))"]


class _Buffers:
    """Block buffers ``_b0, _b1, ...``, each reused once its value is dead (lowest free first)."""

    def __init__(self):
        self.free, self.count = [], 0

    def take(self):
        if self.free:
            return self.free.pop(0)
        self.count += 1
        return self.count - 1

    def give(self, k):
        self.free.append(k)
        self.free.sort()


def _python_block_kernel(program, fn):
    """``_<name>_blocks(_out, _args)``: the function's plan evaluated BLOCK values at a time
    into preallocated buffers with ``out=`` (no temporary arrays), the same operations in
    the same order as the expression kernel, so the same bits."""
    graph = fn.graph
    generators = program.generators
    ops = {"add": "add", "sub": "subtract", "mul": "multiply"}
    # where each value is last read: generators (by name) and nodes, in evaluation order
    last, position = {}, 0
    for n in fn.nodes:
        position += 1
        for child in graph.nodes[n][1:]:
            last[child] = position
    outputs = set(fn.outputs)
    buffers, body, where = _Buffers(), [], {}  # where: node or generator -> its text
    for name, (c, s) in fn.trig.items():
        if c and s:
            t, u, w = buffers.take(), buffers.take(), buffers.take()
            cb = buffers.take()
            body += [
                f"_np.multiply(0.5, {name}, _b{t})", f"_np.tan(_b{t}, _b{t})",
                f"_np.multiply(_b{t}, _b{t}, _b{u})", f"_np.add(1.0, _b{u}, _b{w})",
                f"_np.divide(1.0, _b{w}, _b{w})", f"_np.subtract(1.0, _b{u}, _b{cb})",
                f"_np.multiply(_b{cb}, _b{w}, _b{cb})", f"_np.add(_b{t}, _b{t}, _b{t})",
                f"_np.multiply(_b{t}, _b{w}, _b{t})",
            ]
            buffers.give(u)
            buffers.give(w)
            where[c], where[s] = f"_b{cb}", f"_b{t}"
        else:
            kind, g = ("cos", c) if c else ("sin", s)
            k = buffers.take()
            body.append(f"_np.{kind}({name}, _b{k})")
            where[g] = f"_b{k}"
    by_gen = {}
    for n, node in enumerate(graph.nodes):
        if node[0] == "gen":
            by_gen[n] = generators[node[1]]
    alive = {g: max((last.get(n, 0) for n, gg in by_gen.items() if gg == g), default=0) for g in where}
    position = 0
    direct = {}
    for k, n in enumerate(fn.outputs):
        if n not in direct and graph.op(n) not in ("const", "gen") and n not in last:
            direct[n] = "_out" if fn.name == "condition" else f"_out[{k}]"

    def text(n):
        node = graph.nodes[n]
        if node[0] == "const":
            return number(node[1])
        if node[0] == "gen":
            return where.get(generators[node[1]], generators[node[1]])
        return where[n]

    for n in fn.nodes:
        position += 1
        node = graph.nodes[n]
        args = [text(ch) for ch in node[1:]]
        for ch in node[1:]:  # free what is read here for the last time (before taking a target)
            if graph.op(ch) not in ("const", "gen") and last.get(ch) == position and ch not in outputs:
                buffers.give(int(where[ch][2:]))
        for g, end in list(alive.items()):
            if end == position:
                buffers.give(int(where[g][2:]))
                del alive[g]
        if n in direct:
            target = where[n] = direct[n]
        else:
            target = f"_b{buffers.take()}"
            where[n] = target
        if node[0] == "neg":
            body.append(f"_np.negative({args[0]}, {target})")
        else:
            body.append(f"_np.{ops[node[0]]}({args[0]}, {args[1]}, {target})")
    for k, n in enumerate(fn.outputs):
        if n not in direct or direct[n] != ("_out" if fn.name == "condition" else f"_out[{k}]"):
            dest = "_out" if fn.name == "condition" else f"_out[{k}]"
            body.append(f"_np.copyto({dest}, {text(n)})")
    count = buffers.count
    unpack = ", ".join(f"_b{k}" for k in range(count)) + ("," if count == 1 else "")
    params = ", ".join(program.arguments) + ("," if len(program.arguments) == 1 else "")
    head = [
        "", "",
        f"def _{fn.name}_blocks(_out_all, _args):",
        f"    # BLOCK values at a time into {count} preallocated buffers (each ufunc's out): no temporary arrays",
        "    _n = _out_all.shape[-1]",
        f"    _buffers = _np.empty(({count}, min(BLOCK, _n)))",
        "    for _start in range(0, _n, BLOCK):",
        "        _stop = min(_start + BLOCK, _n)",
        f"        ({unpack}), ({params}) = _block_views(_buffers, _args, _start, _stop)" if count else
        f"        _, ({params}) = _block_views(_buffers, _args, _start, _stop)",
        "        _out = _out_all[..., _start:_stop]",
    ]
    return head + [f"        {line}" for line in body]


def _python_function(program, fn):
    """The kernel (generator values -> outputs), the block kernel and the public function."""
    single = fn.name == "condition"
    body, outs = _body(fn, program.generators, lambda t, text: f"    {t} = {text}")
    kernel = f"_{fn.name}_kernel({', '.join(fn.generators)})"
    out = ["", "", f"def {kernel}:"] + body
    out.append(f"    return {outs[0]}" if single else "    return (" + "".join(f"{o}, " for o in outs).rstrip() + ")")
    if fn.outputs:
        out += _python_block_kernel(program, fn)
    keywords = ", ".join(f"{k}={number(v)}" for k, v in program.parameters.items())
    arguments = ", ".join(program.arguments)
    out += ["", "", f"def {fn.name}({', '.join(program.variables)}{', *, ' + keywords if keywords else ''}):"]
    out.append(f'    """{_PYTHON_DOCS[fn.name]}"""')
    out.append(f"    if _scalar({arguments}):")
    out += _python_trig(fn, "        ", scalar=True)
    out.append(f"        return float({kernel})" if single else f"        return _np.array({kernel}, dtype=float)")
    out.append(f"    if not _numpy_only({arguments}):")
    out += _python_lazy(fn, kernel, arguments, "        ")
    out.append(f"    _args, _shape = _broadcast({arguments})")
    if not fn.outputs:
        return out + ["    return _np.zeros((0,) + _shape)"]
    if single:
        out += ["    _out = _np.empty(_shape)", f"    _{fn.name}_blocks(_out.reshape(-1), _args)",
                "    return _out if _out.ndim else float(_out)"]
        return out
    k = len(fn.outputs)
    return out + [f"    _out = _np.empty(({k},) + _shape)", f"    _{fn.name}_blocks(_out.reshape({k}, -1), _args)",
                  "    return _out"]


def python_source(analysis_or_program, source="<analysis>", command="gasing derive --format python"):
    """The text of a Python module that imports nothing but numpy.

    It defines ``NAME``, ``VARIABLES``, ``PARAMETERS`` (name -> default), ``CLOSURES``
    (labels) and ``condition``, ``constraint``, ``closure``, each called as
    ``f(*variables, **parameters)`` with floats or arrays (broadcast together).
    """
    program, renamed = _renamed(_program(analysis_or_program), PYTHON_RESERVED)
    doc = _doc_lines(program, renamed, "Python")
    doc += [
        "",
        "Every function takes the variables positionally (floats or arrays, broadcast together)",
        "and the design parameters by keyword. Imports nothing but numpy.",
        "",
    ]
    out = [f"# {escape.python_comment(line)}" for line in header_lines(source, command)]
    out += [escape.python_docstring("\n".join(doc))]
    out += [
        "",
        "import numpy as _np",
        "",
        f"NAME = {program.name!r}",
        f"VARIABLES = {tuple(program.variables)!r}",
        "PARAMETERS = {" + ", ".join(f"{k!r}: {number(v)}" for k, v in program.parameters.items()) + "}",
    ]
    if "closure" in program.functions:
        out.append(f"CLOSURES = {tuple(program.functions['closure'].labels)!r}")
    out.append(f"BLOCK = {BLOCK}  # values per block when evaluating arrays")
    out += _PYTHON_HELPERS.split("\n")
    for fn in program.functions.values():
        out += _python_function(program, fn)
    return "\n".join(out) + "\n"


# -- C -------------------------------------------------------------------------------

_C_DOCS = {
    "condition": "Zero exactly at the singular configurations",
    "constraint": "The COUNT expressions vanishing together at constraint singularities, written to out",
    "closure": "The COUNT loop-closure residuals (zero where the mechanism assembles), written to out",
    "conditions": "The COUNT polynomials vanishing together exactly at the singular configurations, written to out",
}


def _c_trig(program, fn):
    """C lines computing the cosines and sines a function needs (see :func:`_python_trig`)."""
    lines = []
    for v, (c, s) in fn.trig.items():
        if c and s:
            lines += [f"    double {c}, {s};", f"    {program.identifier}_cos_sin({v}, &{c}, &{s});"]
        else:
            kind, g = ("cos", c) if c else ("sin", s)
            lines.append(f"    const double {g} = {kind}({v});")
    return lines


def _c_function(program, fn):
    ident = program.identifier
    single = fn.name == "condition"
    body, results = _body(fn, program.generators, lambda t, text: f"    const double {t} = {text};")
    returns = "double" if single else "void"
    out_param = [] if single else [f"double out[{max(len(fn.outputs), 1)}]"]
    what = _C_DOCS[fn.name].replace("COUNT", f"{ident.upper()}_{fn.name.upper()}_COUNT")
    kernel = f"{ident}_{fn.name}_trig"
    out = ["", f"/* {what}; from the cosines and sines of the angles: ({', '.join(fn.generators)}). */"]
    out.append(f"static inline {returns} {kernel}({', '.join(out_param + [f'double {g}' for g in fn.generators]) or 'void'})")
    out.append("{")
    if not single and not fn.outputs:
        out.append("    (void)out;")
    out += body
    out += [f"    return {results[0]};"] if single else [f"    out[{i}] = {r};" for i, r in enumerate(results)]
    out += ["}", "", f"/* {what}. */"]
    out.append(f"static inline {returns} {ident}_{fn.name}({', '.join(out_param + [f'double {a}' for a in program.arguments]) or 'void'})")
    out.append("{")
    out += [f"    (void){a};" for a in program.arguments if a not in fn.generators and a not in fn.trig]
    out += _c_trig(program, fn)
    call = ", ".join(([] if single else ["out"]) + list(fn.generators))
    out += [f"    {'return ' if single else ''}{kernel}({call});", "}"]
    if single:
        out += _c_array_entries(program, fn)
    return out


def _c_array_entries(program, fn):
    """``<name>_condition_n`` and ``<name>_condition_trig_n``: n configurations at a time,
    a loop over the inlined scalar function that compilers vectorise (``restrict``
    pointers; see the header's note on flags)."""
    ident = program.identifier
    out = []
    for scalar, arrays, params, what in (
        (f"{ident}_condition", program.variables, tuple(program.parameters), "the variables"),
        (f"{ident}_condition_trig", tuple(g for g in fn.generators if g not in program.parameters),
         tuple(g for g in fn.generators if g in program.parameters), "the cosines and sines of the angles"),
    ):
        signature = ["size_t n"] + [f"const double *restrict {a}" for a in arrays] + [f"double {p}" for p in params]
        signature.append("double *restrict out")
        args = ", ".join([f"{a}[i]" for a in arrays] + list(params))
        out += [
            "",
            f"/* n configurations at once, from arrays of {what}: out[i] = {scalar}(..., i-th values, ...).",
            "   out must not overlap the inputs; the loop vectorises (see the flags above). */",
            f"static inline void {scalar}_n({', '.join(signature)})",
            "{",
            "    for (size_t i = 0; i < n; i++)",
            f"        out[i] = {scalar}({args});",
            "}",
        ]
    return out


def c_source(analysis_or_program, source="<analysis>", command="gasing derive --format c"):
    """The text of a C99 header of ``static inline`` functions.

    For each of ``condition``, ``constraint`` and ``closure`` there is
    ``<name>_<what>(...)`` taking the variables and the parameters, and
    ``<name>_<what>_trig(...)`` taking the cosines and sines of the angles instead (for a
    controller that has them already); the defaults are ``<NAME>_DEFAULT_<parameter>`` (the
    parameter as spelled), the output counts ``<NAME>_CONSTRAINT_COUNT`` and
    ``<NAME>_CLOSURE_COUNT``, the include guard ``GASING_<NAME>_H`` and the helper
    ``<name>_cos_sin`` — nothing else (:func:`c_definitions` lists them). ``<name>`` is the
    mechanism's name as a C identifier (:attr:`Program.identifier`). An argument named like
    a C or C++ keyword, a macro or function of ``<math.h>`` or a name of the header itself
    is renamed with a trailing ``_`` (the header comment says so); free text (name,
    description, labels, the source and the command) is escaped by :func:`escape.c_comment`.
    """
    program = _program(analysis_or_program)
    ident = program.identifier
    guard = f"GASING_{ident.upper()}_H"
    defaults = dict(program.parameters)  # the macros keep the parameters' own spelling
    program, renamed = _renamed(program, C_RESERVED | set(_c_own_names(program)))
    comment = header_lines(source, command) + [""] + _doc_lines(program, renamed, "C")
    out = ["/*"] + [(f" * {escape.c_comment(line)}" if escape.c_comment(line) else " *") for line in comment]
    out += [
        " *",
        " * C99, angles in radians; link with -lm. An angle whose cosine and sine are both needed",
        " * costs one tan(): with t = tan(theta/2), cos(theta) = (1 - t^2)/(1 + t^2) and",
        " * sin(theta) = 2t/(1 + t^2).",
        f" * {ident}_condition_n and {ident}_condition_trig_n evaluate n configurations from arrays;",
        " * compile with -O3 -march=native -ffast-math to vectorise them (tan from glibc's libmvec);",
        " * -O2 keeps IEEE semantics and scalar libm calls. With -std=c99 add -ffp-contract=fast",
        " * (strict ISO mode turns off the contraction of a*b + c into fused multiply-adds).",
        " */",
        f"#ifndef {guard}",
        f"#define {guard}",
        "",
        "#include <math.h>",
        "#include <stddef.h>",
        "",
    ]
    out += [f"#define {ident.upper()}_DEFAULT_{k} {number(v)}" for k, v in defaults.items()]
    out += [
        f"#define {ident.upper()}_{name.upper()}_COUNT {len(fn.outputs)}"
        for name, fn in program.functions.items()
        if name != "condition"
    ]
    out += [
        "",
        "/* cos(theta) and sin(theta) from t = tan(theta/2): one transcendental call for both. */",
        f"static inline void {ident}_cos_sin(double theta, double *c, double *s)",
        "{",
        "    const double t = tan(0.5*theta), u = t*t, w = 1.0/(1.0 + u);",
        "    *c = (1.0 - u)*w;",
        "    *s = (t + t)*w;",
        "}",
    ]
    for fn in program.functions.values():
        out += _c_function(program, fn)
    return "\n".join(out + ["", f"#endif /* {guard} */", ""])


def c_definitions(analysis_or_program):
    """``(functions, macros)``: every name :func:`c_source` defines, as its docstring says."""
    program = _program(analysis_or_program)
    ident, upper = program.identifier, program.identifier.upper()
    functions = [f"{ident}_cos_sin"]
    macros = [f"GASING_{upper}_H"] + [f"{upper}_DEFAULT_{k}" for k in program.parameters]
    for name in program.functions:
        functions += [f"{ident}_{name}", f"{ident}_{name}_trig"]
        if name == "condition":
            functions += [f"{ident}_condition_n", f"{ident}_condition_trig_n"]
        else:
            macros.append(f"{upper}_{name.upper()}_COUNT")
    return tuple(functions), tuple(macros)


def _c_own_names(program):
    """Every name the header defines, which no argument may take."""
    functions, macros = c_definitions(program)
    return functions + macros


def write(path, text):
    """Write generated text to ``path`` (UTF-8, ``\\n`` line ends), atomically: the file
    appears whole or not at all (a temporary file beside it, then renamed)."""
    path = Path(path)
    data = text.encode("utf-8")  # before anything is created: an unencodable text writes nothing
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as e:
        raise OSError(e.errno, e.strerror, str(path)) from None
    except ValueError:  # a NUL character in the name
        raise OSError(errno.EINVAL, "not a valid file name", str(path)) from None
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # as an ordinary new file (mkstemp makes it 0600)
        os.replace(tmp, path)
    except BaseException as e:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(e, OSError):
            raise OSError(e.errno, e.strerror, str(path)) from None
        raise
