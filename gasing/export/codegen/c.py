"""The generated C99 header: a plan written as ``static inline`` functions.

For each function of the plan, one taking the variables and the parameters, one taking the
cosines and sines of the angles instead (``_trig``), and for ``condition`` the loops over
arrays (``_n``) that compilers vectorise; :func:`c_definitions` lists every name defined.
"""

from __future__ import annotations

from typing import Any

from .. import escape
from .plan import Function, Program
from .render import body, doc_lines, header_lines, number, program_of, renamed

__all__ = ["c_source", "c_definitions", "C_RESERVED"]

#: Names an argument of the generated C takes renamed (a trailing ``_``).
C_RESERVED = escape.C_RESERVED | {"out"}

_C_DOCS = {
    "condition": "Zero exactly at the singular configurations",
    "constraint": "The COUNT expressions vanishing together at constraint singularities, written to out",
    "closure": "The COUNT loop-closure residuals (zero where the mechanism assembles), written to out",
    "conditions": "The COUNT polynomials vanishing together exactly at the singular configurations, written to out",
}


def _c_trig(program: Program, fn: Function) -> list[str]:
    """C lines computing the cosines and sines a function needs (see the Python module's)."""
    lines = []
    for v, (c, s) in fn.trig.items():
        if c and s:
            lines += [f"    double {c}, {s};", f"    {program.identifier}_cos_sin({v}, &{c}, &{s});"]
        else:
            kind, g = ("cos", c) if c else ("sin", s)
            lines.append(f"    const double {g} = {kind}({v});")
    return lines


def _c_signature(returns: str, name: str, out_param: list[str], arguments: tuple[str, ...]) -> str:
    """``static inline <returns> <name>(...)``: ``void`` for no parameters."""
    return f"static inline {returns} {name}({', '.join(out_param + [f'double {a}' for a in arguments]) or 'void'})"


def _c_function(program: Program, fn: Function) -> list[str]:
    """``<name>_<what>_trig`` (from the cosines and sines), ``<name>_<what>`` (from the
    variables) and, for the condition, its array entries."""
    ident = program.identifier
    single = fn.name == "condition"
    lines, results = body(fn, program.generators, lambda t, text: f"    const double {t} = {text};")
    returns = "double" if single else "void"
    out_param = [] if single else [f"double out[{max(len(fn.outputs), 1)}]"]
    what = _C_DOCS[fn.name].replace("COUNT", f"{ident.upper()}_{fn.name.upper()}_COUNT")
    kernel = f"{ident}_{fn.name}_trig"
    out = ["", f"/* {what}; from the cosines and sines of the angles: ({', '.join(fn.generators)}). */"]
    out += [_c_signature(returns, kernel, out_param, fn.generators), "{"]
    if not single and not fn.outputs:
        out.append("    (void)out;")
    out += lines
    out += [f"    return {results[0]};"] if single else [f"    out[{i}] = {r};" for i, r in enumerate(results)]
    out += ["}", "", f"/* {what}. */"]
    out += [_c_signature(returns, f"{ident}_{fn.name}", out_param, program.arguments), "{"]
    out += [f"    (void){a};" for a in program.arguments if a not in fn.generators and a not in fn.trig]
    out += _c_trig(program, fn)
    call = ", ".join(([] if single else ["out"]) + list(fn.generators))
    out += [f"    {'return ' if single else ''}{kernel}({call});", "}"]
    if single:
        out += _c_array_entries(program, fn)
    return out


def _c_array_entries(program: Program, fn: Function) -> list[str]:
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


def c_source(analysis_or_program: Any, source: str = "<analysis>", command: str = "gasing derive --format c") -> str:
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
    program = program_of(analysis_or_program)
    ident = program.identifier
    guard = f"GASING_{ident.upper()}_H"
    defaults = dict(program.parameters)  # the macros keep the parameters' own spelling
    program, renaming = renamed(program, C_RESERVED | set(_c_own_names(program)))
    comment = header_lines(source, command) + [""] + doc_lines(program, renaming, "C")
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


def c_definitions(analysis_or_program: Any) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """``(functions, macros)``: every name :func:`c_source` defines, as its docstring says."""
    program = program_of(analysis_or_program)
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


def _c_own_names(program: Program) -> tuple[str, ...]:
    """Every name the header defines, which no argument may take."""
    functions, macros = c_definitions(program)
    return functions + macros
