"""The generated numpy module: a plan written as Python that imports nothing but numpy.

Each function has three paths over the same operations in the same order (so the same
bits): floats (a scalar kernel), numpy arrays (a block kernel writing BLOCK values at a
time into preallocated buffers, :class:`BlockKernel`) and other array types (the plain
ufunc expressions, which keep e.g. a dask array lazy).
"""

from __future__ import annotations

from typing import Any

from .. import escape
from .graph import LEAVES
from .plan import Function, Program
from .render import body, doc_lines, header_lines, number, program_of, renamed

__all__ = ["python_source", "BLOCK", "PYTHON_OWN", "PYTHON_RESERVED", "BlockKernel"]

#: Names of the generated Python module itself (and numpy's usual aliases).
PYTHON_OWN = frozenset(
    {"BLOCK", "NAME", "VARIABLES", "PARAMETERS", "CLOSURES", "condition", "constraint", "closure", "np", "numpy"}
)
#: Names an argument of the generated Python takes renamed (a trailing ``_``).
PYTHON_RESERVED = escape.PYTHON_RESERVED | PYTHON_OWN

#: Values per block when the generated numpy code evaluates arrays: the temporaries of a
#: block stay in cache.
BLOCK = 8192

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

#: numpy ufunc of each binary operation of the graph.
_UFUNCS = {"add": "add", "sub": "subtract", "mul": "multiply"}


# -- cosines and sines ---------------------------------------------------------------


def _trig_groups(fn: Function) -> tuple[list[tuple[str, str, str]], list[tuple[str, str, str]]]:
    """``(both, single)``: angles needing their cosine and sine ``(angle, cos, sin)``, and
    the cosines or sines needed alone ``(kind, angle, name)``."""
    both = [(v, c, s) for v, (c, s) in fn.trig.items() if c and s]
    single = [(kind, v, g) for v, (c, s) in fn.trig.items() if not (c and s)
              for kind, g in (("cos", c), ("sin", s)) if g]
    return both, single


def _trig_scalar(fn: Function, indent: str) -> list[str]:
    """The scalar path's trig lines: one numpy call per kind over a tuple of floats."""
    both, single = _trig_groups(fn)
    lines = []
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
    return lines


def _trig_arrays(fn: Function, indent: str) -> list[str]:
    """The array path's trig lines: one ufunc call per angle."""
    both, single = _trig_groups(fn)
    return ([f"{indent}{c}, {s} = _cos_sin(_np.tan(0.5*{v}))" for v, c, s in both]
            + [f"{indent}{g} = _np.{kind}({v})" for kind, v, g in single])


def _python_trig(fn: Function, indent: str, scalar: bool) -> list[str]:
    """Lines computing the cosines and sines a function needs.

    An angle needing both costs one tangent, turned into both by ``_cos_sin``. The scalar
    path computes the same operations on floats, so a float and an array argument give
    the same bits.
    """
    return _trig_scalar(fn, indent) if scalar else _trig_arrays(fn, indent)


def _python_lazy(fn: Function, kernel: str, arguments: str, indent: str) -> list[str]:
    """Lines of the path for other array types: the plain ufunc expressions."""
    if not fn.outputs:
        return [f"{indent}return _np.zeros((0,) + _np.broadcast_shapes(*(_np.shape(v) for v in ({arguments},))))"]
    out = _python_trig(fn, indent, scalar=False)
    if fn.name == "condition":
        return out + [f"{indent}return {kernel}"]
    return out + [f"{indent}return _np.stack(_np.broadcast_arrays(*{kernel}))"]


# -- the block kernel ------------------------------------------------------------------


class _Buffers:
    """Block buffers ``_b0, _b1, ...``, each reused once its value is dead (lowest free first)."""

    def __init__(self) -> None:
        self.free: list[int] = []
        self.count = 0

    def take(self) -> int:
        if self.free:
            return self.free.pop(0)
        self.count += 1
        return self.count - 1

    def give(self, k: int) -> None:
        self.free.append(k)
        self.free.sort()


class BlockKernel:
    """``_<name>_blocks(_out, _args)``: a function's plan evaluated BLOCK values at a time
    into preallocated buffers with ``out=`` (no temporary arrays), the same operations in
    the same order as the expression kernel, so the same bits.

    Each node's value takes the lowest free buffer and gives it back after its last read
    (a generator's buffer after the last read of the generator); an output read by no other
    node is written straight into ``_out``.
    """

    def __init__(self, program: Program, fn: Function) -> None:
        self.program, self.fn, self.graph = program, fn, fn.graph
        self.buffers = _Buffers()
        self.lines: list[str] = []
        self.where: dict[Any, str] = {}  # node or generator name -> its text
        self.outputs = set(fn.outputs)
        self.last = self._last_reads()
        self._trig()
        self.alive = self._generator_lifetimes()
        self.direct = self._direct_outputs()
        self._operations()
        self._copy_outputs()

    def _last_reads(self) -> dict[int, int]:
        """Node -> position (1, 2, ... in evaluation order) of the node reading it last."""
        last = {}
        nodes = self.graph.nodes
        for position, n in enumerate(self.fn.nodes, start=1):  # arithmetic nodes: operands after the op
            for child in nodes[n][1:]:
                last[child] = position
        return last

    def _buffer(self) -> str:
        return f"_b{self.buffers.take()}"

    def _release(self, text: str) -> None:
        self.buffers.give(int(text[2:]))

    def _trig(self) -> None:
        """The cosines and sines, into buffers: from one tan(θ/2) when both are needed."""
        for name, (c, s) in self.fn.trig.items():
            if c and s:
                t, u, w, cb = (self._buffer() for _ in range(4))
                self.lines += [
                    f"_np.multiply(0.5, {name}, {t})", f"_np.tan({t}, {t})",
                    f"_np.multiply({t}, {t}, {u})", f"_np.add(1.0, {u}, {w})",
                    f"_np.divide(1.0, {w}, {w})", f"_np.subtract(1.0, {u}, {cb})",
                    f"_np.multiply({cb}, {w}, {cb})", f"_np.add({t}, {t}, {t})",
                    f"_np.multiply({t}, {w}, {t})",
                ]
                self._release(u)
                self._release(w)
                self.where[c], self.where[s] = cb, t
            else:
                kind, g = ("cos", c) if c else ("sin", s)
                k = self._buffer()
                self.lines.append(f"_np.{kind}({name}, {k})")
                self.where[g] = k

    def _generator_lifetimes(self) -> dict[str, int]:
        """Buffered generator -> position of its last read (0: never read)."""
        generators = self.program.generators
        by_gen = {n: generators[node[1]] for n, node in enumerate(self.graph.nodes) if node[0] == "gen"}
        return {g: max((self.last.get(n, 0) for n, gg in by_gen.items() if gg == g), default=0) for g in self.where}

    def _destination(self, k: int) -> str:
        return "_out" if self.fn.name == "condition" else f"_out[{k}]"

    def _direct_outputs(self) -> dict[int, str]:
        """Outputs no other node reads: computed straight into their row of ``_out``."""
        direct: dict[int, str] = {}
        for k, n in enumerate(self.fn.outputs):
            if n not in direct and self.graph.op(n) not in LEAVES and n not in self.last:
                direct[n] = self._destination(k)
        return direct

    def _text(self, n: int) -> str:
        node = self.graph.nodes[n]
        if node[0] == "const":
            return number(node[1])
        if node[0] == "gen":
            name = self.program.generators[node[1]]
            return self.where.get(name, name)
        return self.where[n]

    def _free_dead(self, operands: list[int], position: int) -> None:
        """Give back what is read at ``position`` for the last time (before a target is taken)."""
        nodes = self.graph.nodes
        for ch in operands:
            if nodes[ch][0] not in LEAVES and self.last.get(ch) == position and ch not in self.outputs:
                self._release(self.where[ch])
        for g, end in list(self.alive.items()):
            if end == position:
                self._release(self.where[g])
                del self.alive[g]

    def _operations(self) -> None:
        """One ufunc call with ``out=`` per arithmetic node."""
        for position, n in enumerate(self.fn.nodes, start=1):
            op, *operands = self.graph.nodes[n]
            args = [self._text(ch) for ch in operands]
            self._free_dead(operands, position)
            target = self.where[n] = self.direct[n] if n in self.direct else self._buffer()
            if op == "neg":
                self.lines.append(f"_np.negative({args[0]}, {target})")
            else:
                self.lines.append(f"_np.{_UFUNCS[op]}({args[0]}, {args[1]}, {target})")

    def _copy_outputs(self) -> None:
        """Outputs not computed in place (a leaf, a value read again, a repeated output)."""
        for k, n in enumerate(self.fn.outputs):
            dest = self._destination(k)
            if self.direct.get(n) != dest:
                self.lines.append(f"_np.copyto({dest}, {self._text(n)})")

    def source(self) -> list[str]:
        """The lines of the block kernel's definition."""
        count = self.buffers.count
        arguments = self.program.arguments
        unpack = ", ".join(f"_b{k}" for k in range(count)) + ("," if count == 1 else "")
        params = ", ".join(arguments) + ("," if len(arguments) == 1 else "")
        head = [
            "", "",
            f"def _{self.fn.name}_blocks(_out_all, _args):",
            f"    # BLOCK values at a time into {count} preallocated buffers (each ufunc's out): no temporary arrays",
            "    _n = _out_all.shape[-1]",
            f"    _buffers = _np.empty(({count}, min(BLOCK, _n)))",
            "    for _start in range(0, _n, BLOCK):",
            "        _stop = min(_start + BLOCK, _n)",
            f"        ({unpack}), ({params}) = _block_views(_buffers, _args, _start, _stop)" if count else
            f"        _, ({params}) = _block_views(_buffers, _args, _start, _stop)",
            "        _out = _out_all[..., _start:_stop]",
        ]
        return head + [f"        {line}" for line in self.lines]


# -- the module --------------------------------------------------------------------------


def _python_function(program: Program, fn: Function) -> list[str]:
    """The kernel (generator values -> outputs), the block kernel and the public function."""
    single = fn.name == "condition"
    lines, outs = body(fn, program.generators, lambda t, text: f"    {t} = {text}")
    kernel = f"_{fn.name}_kernel({', '.join(fn.generators)})"
    out = ["", "", f"def {kernel}:"] + lines
    out.append(f"    return {outs[0]}" if single else "    return (" + "".join(f"{o}, " for o in outs).rstrip() + ")")
    if fn.outputs:
        out += BlockKernel(program, fn).source()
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


def python_source(analysis_or_program: Any, source: str = "<analysis>",
                  command: str = "gasing derive --format python") -> str:
    """The text of a Python module that imports nothing but numpy.

    It defines ``NAME``, ``VARIABLES``, ``PARAMETERS`` (name -> default), ``CLOSURES``
    (labels) and ``condition``, ``constraint``, ``closure``, each called as
    ``f(*variables, **parameters)`` with floats or arrays (broadcast together).
    """
    program, renaming = renamed(program_of(analysis_or_program), PYTHON_RESERVED)
    doc = doc_lines(program, renaming, "Python")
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
