"""``gasing list`` and ``gasing derive``: the bundled mechanisms, and a mechanism's
singularity conditions as text, JSON, LaTeX or generated code."""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from typing import TYPE_CHECKING, TextIO

from ..errors import GasingError, NoSingleConditionError
from ..text import one_line
from . import batch, common

if TYPE_CHECKING:
    import sympy as sp

    from .. import Analysis

__all__ = [
    "FORMATS", "RENDERERS", "LONG", "TEXT_TERMS", "add_parsers", "list_mechanisms", "derive_conditions", "command_line",
    "text_report", "json_report", "single_condition",
]

#: Characters beyond which ``derive --format text`` lists an essential factor as "below".
LONG = 300

#: Terms beyond which ``derive --format text`` shortens a constraint condition to its first
#: terms (the 3-RPS's twenty run to about 1,000 terms each; the other formats give them whole).
TEXT_TERMS = 200


def add_parsers(sub: common.Subcommands) -> None:
    """Add ``list`` and ``derive`` to the ``gasing`` subparsers."""
    sub.add_parser(
        "list", help="the bundled mechanisms", description="List the bundled mechanisms.",
        epilog=common.EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    derive = sub.add_parser(
        "derive",
        help="derive the singularity conditions",
        description="Derive the singularity conditions of a mechanism: the factored condition, the "
        "constraint-singularity conditions and the loop closures (text, json), the paper's equations "
        "and the expanded polynomial (latex), or code that imports nothing but numpy (python), "
        "a C99 header (c) or a MATLAB/Octave function file (octave).",
        epilog=common.EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    derive.add_argument("target", metavar="TARGET",
                        help="bundled mechanism name, spec file (.toml) or parroblib:NAME (with --data)")
    derive.add_argument("--data", metavar="DIR", help="parroblib:NAME: the directory holding robsynth-parroblib/ "
                        "and robsynth-serroblib/")
    derive.add_argument("--format", "-f", choices=FORMATS, default="text", help="output format (default: text)")
    derive.add_argument("-o", "--output", metavar="FILE", help="write to FILE (latex: a standalone document)")
    derive.add_argument(
        "--numeric", action="store_true", help="substitute the parameter values before deriving (smaller, faster)"
    )
    derive.add_argument(
        "--param", action="append", default=[], metavar="NAME=VALUE", type=common.parameter,
        help="change a parameter's default (repeatable)",
    )


# -- list ----------------------------------------------------------------------------------


def list_mechanisms(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    """``gasing list``: one line per bundled mechanism, its name and description."""
    from ..listing import bundled

    entries = bundled()  # data: no mechanism is built, no sympy imported
    width = max(len(n) for n, _ in entries)
    for name, description in entries:
        stdout.write(f"{name:<{width}}  {description}\n")
    return common.EXIT_OK


# -- derive --------------------------------------------------------------------------------


def derive_conditions(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    """``gasing derive``: the analysis of the target rendered in ``--format``."""
    target = batch.target(args.target, args.data)
    target.with_parameters(common.assignments(args.param, "--param"))
    if isinstance(target, batch.ParroblibTarget):  # the verdict first: cheap, and said loudly
        from ..batch import generic_verdict

        with target.explained(), common.progress(f"architecture of {target.mechanism.name}", stderr):
            verdict = generic_verdict(target.mechanism, seed=target.mechanism.name)
        if verdict.architecture_singular:
            return batch.emit_verdict(target, verdict, args, stdout)
    try:
        analysis = common.analyze(target, args.numeric, stderr)
    except GasingError as err:
        found = batch.verdict_of(err)
        if found is None:
            raise
        return batch.emit_verdict(target, found, args, stdout)
    if isinstance(target, batch.ParroblibTarget):
        analysis.__dict__["verdict"] = verdict  # known: the report includes it
    render = RENDERERS[args.format]
    with target.explained(), common.progress(f"writing {args.format}", stderr):
        text = render(analysis, target.source, command_line(args), bool(args.output))
    common.emit(text, args.output, stdout)
    return common.EXIT_OK


def command_line(args: argparse.Namespace) -> str:
    """The ``gasing derive`` command that made a file, for its header."""
    parts = ["gasing derive", args.target]
    if args.format != "text":
        parts.append(f"--format {args.format}")
    if args.numeric:
        parts.append("--numeric")
    parts += [f"--param {p.text}" for p in args.param]
    if args.output:
        parts.append(f"-o {args.output}")
    return " ".join(parts)


def single_condition(analysis: Analysis) -> sp.Expr | None:
    """The one singularity polynomial, or None for redundant actuation (``conditions`` then)."""
    try:
        return analysis.condition
    except NoSingleConditionError:
        return None


# -- the renderers (RENDERERS, below) --------------------------------------------------------


def text_report(analysis: Analysis) -> str:
    """``--format text``: the mechanism, its factored condition with each factor's meaning,
    the essential condition (or the conditions of redundant actuation), the constraint
    singularity and the loop closures."""
    lines = _mechanism_lines(analysis) + [""] + _factor_lines(analysis) + _condition_lines(analysis) + [""]
    lines += _constraint_lines(analysis) + _closure_lines(analysis)
    return "\n".join(lines) + "\n"


def _mechanism_lines(analysis: Analysis) -> list[str]:
    """The name and description, the variables, and the parameters' values."""
    from ..export import printing

    m = analysis.mechanism
    # free text from a spec reaches the terminal as one line without control characters
    lines = [one_line(f"{m.name}: {m.description}" if m.description else m.name)]
    lines.append(f"variables: {', '.join(f'{v.name} ({v.kind})' for v in m.variables)}")
    if analysis.parameters:
        state = "substituted" if analysis.numeric else "symbolic"
        lines.append(
            f"parameters ({state}): " + ", ".join(f"{p} = {printing.sstr(v)}" for p, v in analysis.parameters.items())
        )
    return lines


def _factor_lines(analysis: Analysis) -> list[str]:
    """The reduced condition, factored: each factor's kind, expression (a long essential
    factor only counted: it is printed below), multiplicity and meaning."""
    import sympy as sp

    from ..export import printing

    if not analysis.factors:
        return ["singularity condition: no single polynomial (the conditions below vanish together)"]
    lines = ["singularity condition (the reduced condition, factored):"]
    width = max(len(f.kind) for f in analysis.factors)
    for f in analysis.factors:
        power = f"  (multiplicity {f.multiplicity})" if f.multiplicity > 1 else ""
        body = printing.sstr(f.expr)
        if f.kind == "essential" and len(body) > LONG:
            body = f"<{len(sp.Add.make_args(f.expr))} terms, below>"
        lines.append(f"  {f.kind:<{width}}  {body}{power}")
        if f.kind != "constant":
            lines.append(f"  {'':<{width}}  -> {one_line(f.meaning)}")
    return lines


def _condition_lines(analysis: Analysis) -> list[str]:
    """The essential condition, or for redundant actuation the conditions that vanish together."""
    from ..export import printing

    if single_condition(analysis) is not None:
        return ["", f"essential condition ({analysis.terms()} terms):", f"  {printing.sstr(analysis.condition)} = 0"]
    lines = ["", f"singularity ({analysis.redundancy} redundancy, {analysis.terms()} terms): all vanish together"]
    return lines + [f"  {printing.sstr(c)} = 0" for c in analysis.conditions]


def _constraint_lines(analysis: Analysis) -> list[str]:
    """The constraint-singularity conditions, each longer than :data:`TEXT_TERMS` terms
    shortened to its first terms; or why there is none."""
    import sympy as sp

    from ..export import printing

    if analysis.constraint_free or not analysis.constraint:
        return [f"constraint singularity: {analysis.constraint_summary}"]
    lines = ["constraint singularity (all vanish together):"]
    long = 0
    for c in analysis.constraint:
        terms = sp.Add.make_args(c)
        if len(terms) <= TEXT_TERMS:
            lines.append(f"  {printing.sstr(c)} = 0")
        else:  # the 3-RPS's run to thousands of terms: a terminal page each
            long += 1
            head = printing.sstr(sp.Add(*terms[:3], evaluate=False))
            lines.append(f"  {head} + ... ({len(terms)} terms) = 0")
    if long:
        lines.append(f"  ({long} of {len(analysis.constraint)} shortened to their first terms here: "
                     "--format json gives them whole)")
    return lines


def _closure_lines(analysis: Analysis) -> list[str]:
    """The loop closures, each with its label."""
    from ..export import printing

    if not analysis.closures:
        return []
    return ["", "loop closures:"] + [f"  {one_line(label)}:  {printing.sstr(c)} = 0" for label, c in analysis.closures]


def json_report(analysis: Analysis, source: str) -> str:
    """``--format json``: the mechanism and every condition, expressions as sympy strings."""
    from ..export import printing

    m = analysis.mechanism
    condition = single_condition(analysis)
    data = {
        "name": m.name,
        "description": m.description,
        "source": source,
        "numeric": analysis.numeric,
        "variables": [{"name": v.name, "kind": v.kind} for v in m.variables],
        "parameters": {p.name: float(v) for p, v in analysis.parameters.items()},
        "free_parameters": [p.name for p in analysis.free_parameters],
        "condition": None if condition is None else printing.sstr(condition),
        "conditions": [printing.sstr(c) for c in analysis.conditions],
        "redundancy": analysis.redundancy,
        "terms": analysis.terms(),
        "factors": [
            {"expression": printing.sstr(f.expr), "multiplicity": f.multiplicity, "kind": f.kind, "meaning": f.meaning}
            for f in analysis.factors
        ],
        "constraint": [printing.sstr(c) for c in analysis.constraint],
        "constraint_free": analysis.constraint_free,
        "constraint_summary": analysis.constraint_summary,
        "closures": [{"label": label, "expression": printing.sstr(c)} for label, c in analysis.closures],
    }
    if "verdict" in analysis.__dict__:  # the architecture verdict, where it was computed
        data["architecture"] = batch.verdict_data(analysis.verdict)
    return json.dumps(data, indent=2) + "\n"


def _text(analysis: Analysis, source: str, command: str, standalone: bool) -> str:
    return text_report(analysis)


def _json(analysis: Analysis, source: str, command: str, standalone: bool) -> str:
    return json_report(analysis, source)


def _latex(analysis: Analysis, source: str, command: str, standalone: bool) -> str:
    """The paper's equations; written to a file, a standalone document with a header."""
    from ..export import codegen, latex

    if standalone:
        return latex.document(analysis, codegen.header_lines(source, command))
    return latex.equations_latex(analysis)


def _python(analysis: Analysis, source: str, command: str, standalone: bool) -> str:
    from ..export import codegen

    return codegen.python_source(analysis, source, command)


def _c(analysis: Analysis, source: str, command: str, standalone: bool) -> str:
    from ..export import codegen

    return codegen.c_source(analysis, source, command)


def _octave(analysis: Analysis, source: str, command: str, standalone: bool) -> str:
    from ..export import octave

    return octave.octave_source(analysis, source, command)


#: ``--format`` -> its renderer ``(analysis, source, command line, standalone file?) -> text``;
#: a new export format is registered here.
RENDERERS: dict[str, Callable[[Analysis, str, str, bool], str]] = {
    "text": _text, "latex": _latex, "python": _python, "c": _c, "octave": _octave, "json": _json,
}
#: The choices of ``--format``, in the order ``--help`` lists them.
FORMATS = tuple(RENDERERS)
