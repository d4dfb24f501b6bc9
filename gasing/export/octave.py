"""Generated MATLAB/Octave code: a ``.m`` function file from the same plan as numpy and C.

The plan of :func:`gasing.export.codegen.plan` (Horner forms, shared subexpressions,
one ``tan(θ/2)`` per angle needing both its cosine and sine) is written with the
element-wise operators ``.*``, so every argument may be an array: the arguments broadcast
together (Octave's automatic broadcasting, MATLAB R2016b and later), and the results have
the broadcast size. The operations and their order are those of the numpy module.

The file defines one function, named after the mechanism (save it as ``NAME.m``)::

    condition = four_bar(theta1, theta2)                 % parameters at their defaults
    [condition, constraint, closure] = four_bar(theta1, theta2, a, b, c, d)

``constraint`` and ``closure`` are cell arrays (``1 x K``) of arrays of the broadcast
size. Free text (the description, the factors' meanings, the closures' labels) appears
only in comments, escaped by :func:`gasing.export.escape.octave_comment` (one comment
line each, printable ASCII, no block-comment marker); a name that is reserved in Octave
(``end``, ``pi``, the generated code's own ``g_...`` names) is renamed with a trailing ``_``.

>>> import gasing
>>> text = octave_source(gasing.analyze(gasing.models.four_bar()))
>>> text.splitlines()[3]
'function [condition, constraint, closure] = four_bar(theta1, theta2, a, b, c, d)'
"""

from __future__ import annotations

import re
from typing import Any

from ..text import shorten
from .codegen import CodegenError
from .codegen.render import doc_lines, header_lines, number, program_of, renamed, render
from .escape import octave_comment

__all__ = ["octave_source", "OCTAVE_RESERVED", "NAME_LENGTH_MAX"]

#: Octave/MATLAB keywords, the functions the generated code calls and the names it uses
#: for itself: an argument with one of these names is renamed (a trailing ``_``, as in the
#: Python and C output, :func:`gasing.export.escape.safe_names`).
OCTAVE_RESERVED = frozenset(
    # Octave's iskeyword() (Octave 9: arguments blocks and spmd included), MATLAB's, and the
    # classdef block words get and set
    """arguments break case catch classdef continue do else elseif end end_try_catch end_unwind_protect
    endarguments endclassdef endenumeration endevents endfor endfunction endif endmethods endparfor
    endproperties endspmd endswitch endwhile enumeration events for function get global if methods otherwise
    parfor persistent properties return set spmd switch try until unwind_protect unwind_protect_cleanup while
    nargin nargout error size zeros tan cos sin cellfun cell false true ans pi i j e inf nan eps
    condition constraint closure out g_z g_condition g_constraint g_closure g_cos_sin""".split()
)

#: Longest name MATLAB and Octave keep (``namelengthmax``): a longer function or argument
#: name is cut there, and the file no longer names its function.
NAME_LENGTH_MAX = 63


def _reserved(program):
    """OCTAVE_RESERVED and the temporaries ``tmp_<k>`` this program uses."""
    steps = max((len(fn.steps) for fn in program.functions.values()), default=0)
    return OCTAVE_RESERVED | {f"tmp_{k}" for k in range(steps)}


def _check(program):
    ident = program.identifier
    if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", ident) or ident in OCTAVE_RESERVED:
        raise CodegenError(f"{shorten(repr(ident))} cannot name an Octave function; rename the mechanism")
    for what, name in [("function", ident)] + [("argument", a) for a in program.arguments]:
        if len(name) > NAME_LENGTH_MAX:
            raise CodegenError(f"the {what} name {shorten(repr(name), 60)} has {len(name)} characters; MATLAB and "
                               f"Octave keep at most {NAME_LENGTH_MAX} (namelengthmax): rename it")


def _trig(fn):
    lines = []
    for v, (c, s) in fn.trig.items():
        if c and s:
            lines.append(f"  [{c}, {s}] = g_cos_sin({v});")
        else:
            kind, g = ("cos", c) if c else ("sin", s)
            lines.append(f"  {g} = {kind}({v});")
    return lines


def _kernel(program, fn):
    """A local function computing one of condition, constraint, closure."""
    names: dict[Any, str] = {}
    lines: list[str] = []
    for k, (_, n) in enumerate(fn.steps):
        t = f"tmp_{k}"
        lines.append(f"  {t} = {render(fn, program.generators, n, names, times='.*')};")
        names[n] = t
    outs = [render(fn, program.generators, n, names, times='.*') for n in fn.outputs]
    head = f"function out = g_{fn.name}({', '.join(program.arguments)})"
    if fn.name == "condition":
        body = [f"  out = {outs[0]};"]
    else:  # one assignment each: no expression inside a cell literal, where spaces separate
        body = [f"  out = cell(1, {len(outs)});"] + [f"  out{{{k + 1}}} = {o};" for k, o in enumerate(outs)]
    unused = [a for a in program.arguments if a not in fn.generators and a not in fn.trig]
    keep = [f"  % not needed here: {', '.join(unused)}"] if unused else []
    return ["", head, *keep, *_trig(fn), *lines, *body, "end"]


def octave_source(analysis_or_program: Any, source: str = "<analysis>",
                  command: str = "gasing derive --format octave") -> str:
    """The text of a MATLAB/Octave function file (see the module's documentation)."""
    program = program_of(analysis_or_program)
    _check(program)
    program, renaming = renamed(program, _reserved(program))
    _check(program)  # the names renamed (a trailing _) still within namelengthmax
    ident = program.identifier
    args = program.arguments
    nvar = len(program.variables)
    outputs = [name for name in ("condition", "constraint", "closure") if name in program.functions]
    doc = doc_lines(program, renaming, "Octave")
    out = [f"% {octave_comment(line)}" for line in header_lines(source, command)]
    out.append("")
    out.append(f"function [{', '.join(outputs)}] = {ident}({', '.join(args)})")
    help_lines = [f"{ident.upper()}  {doc[0]}", ""]
    help_lines += [
        f"condition = {ident}({', '.join(program.variables)}) evaluates the singularity condition with the",
        "design parameters at their defaults; any argument may be an array (they broadcast",
        "together, element-wise). " + (
            f"[{', '.join(outputs)}] = {ident}({', '.join(args)}) also returns"
            if len(outputs) > 1 else ""
        ),
    ]
    if len(outputs) > 1:
        help_lines.append("the other conditions as 1 x K cell arrays of arrays of the broadcast size.")
    help_lines += doc[1:]
    out += [f"% {octave_comment(line)}".rstrip() for line in help_lines]
    out.append("")
    out.append(f"  if nargin < {nvar}")
    out.append(f"    error('{ident}: expected the variables {', '.join(program.variables)}');")
    out.append("  end")
    for k, (name, value) in enumerate(program.parameters.items()):
        out.append(f"  if nargin < {nvar + k + 1}, {name} = {number(value)}; end")
    out.append(f"  g_z = zeros(size({' + '.join(args)}));  % the broadcast size")
    call = f"({', '.join(args)})"
    for k, name in enumerate(outputs):
        guard = f"  if nargout > {k}" if k else None
        if name == "condition":
            line = f"  condition = g_condition{call} + g_z;"
        else:
            line = f"    {name} = cellfun(@(v) v + g_z, g_{name}{call}, 'UniformOutput', false);"
        out += [guard, line, "  end"] if guard else [line]
    out.append("end")
    for name in outputs:
        out += _kernel(program, program.functions[name])
    out += [
        "",
        "function [c, s] = g_cos_sin(theta)",
        "  % cos(theta) and sin(theta) from t = tan(theta/2): one transcendental call for both",
        "  t = tan(0.5.*theta);",
        "  u = t.*t;",
        "  w = 1.0./(1.0 + u);",
        "  c = (1.0 - u).*w;",
        "  s = (t + t).*w;",
        "end",
    ]
    return "\n".join(out) + "\n"
