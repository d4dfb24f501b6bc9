"""``gasing list`` and ``gasing derive``: the bundled mechanisms, and a mechanism's
singularity conditions as text, JSON, LaTeX or generated code."""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable
from typing import TYPE_CHECKING, Any, TextIO

from ..errors import GasingError, NoSingleConditionError
from ..text import one_line
from . import batch, common, importing, output

if TYPE_CHECKING:
    from .. import Analysis

__all__ = [
    "FORMATS", "RENDERERS", "LONG", "TEXT_TERMS", "add_parsers", "list_mechanisms", "derive_conditions", "command_line",
    "text_report", "json_report", "single_condition", "polynomial_text",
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
    derive.add_argument(
        "--full", action="store_true",
        help=f"text: print every polynomial whole (by default one of more than {TEXT_TERMS} terms is summarised)",
    )
    importing.add_urdf_options(derive)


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
    """``gasing derive``: the analysis of the target rendered in ``--format``.

    A parroblib target gets its architecture verdict first. Singular in every assembly mode:
    the verdict in one line (or JSON), exit 3. Singular in some of its assembly modes and regular
    in another: the derivation (the regular mode's condition, which vanishes identically on the
    singular mode) with the verdict line naming the modes (text: above the report; JSON: under
    ``architecture``; code and LaTeX: on stderr), or the verdict alone when the engine derives
    nothing (its reason on stderr), and exit 3 too — a design that loses a
    platform degree of freedom in every configuration of one of its assembly modes is a
    singularity found (the exit-status table), whichever mode it happens to be assembled in."""
    from .output import check_output

    target = importing.UrdfTarget(args, stderr) if importing.is_urdf(args.target) else batch.target(args.target, args.data)
    inputs = [target.file, getattr(args, "closures", None)]
    check_output(args.output, inputs)  # before the work: -o '' or -o the spec (or URDF, closures) itself
    target.with_parameters(common.assignments(args.param, "--param"))
    if isinstance(target, batch.ParroblibTarget):  # the verdict first: cheap, and said loudly
        from ..batch import parroblib_verdict

        with target.explained(), common.progress(f"architecture of {target.mechanism.name}", stderr):
            # at dimensions that assemble: the drawn ones, else adjusted (said in one line)
            target.mechanism, verdict, note = parroblib_verdict(target.robot.name, args.data, target.mechanism)
        if note:
            stderr.write(f"gasing: {target.source}: {note}\n")
        if verdict.architecture_singular:
            return batch.emit_verdict(target, verdict, args, stdout)
    try:
        analysis = common.analyze(target, args.numeric, stderr)
    except GasingError as err:
        found = batch.verdict_of(err)
        if found is None and isinstance(target, batch.ParroblibTarget) and verdict.singular_modes:
            # singular in one of its assembly modes, and the engine derives no condition for the
            # other: the verdict is the finding, the engine's reason a note
            stderr.write(f"gasing: note: no derivation: {one_line(str(err))}\n")
            found = verdict
        if found is None:
            raise
        return batch.emit_verdict(target, found, args, stdout)
    singular_mode = False
    if isinstance(target, batch.ParroblibTarget):
        analysis.__dict__["verdict"] = verdict  # known: the report includes it
        # regular in one assembly mode, singular everywhere in another: the derivation (of the
        # regular mode, whose condition vanishes on the other) and the verdict line; exit 3
        singular_mode = bool(verdict.singular_modes)
    render = RENDERERS[args.format]
    with target.explained(), common.progress(f"writing {args.format}", stderr):
        if args.format == "text":
            text = text_report(analysis, args.full)
        else:
            text = render(analysis, target.source, command_line(args), args.output is not None)
    if singular_mode:
        line = f"{target.source}: {verdict.summary()}\n"
        if args.format == "text":
            text = line + "\n" + text
        elif args.format != "json":  # generated code or LaTeX: the line is no part of the file
            stderr.write(line)
    output.emit(text, args.output, stdout, inputs)
    return common.EXIT_SINGULAR if singular_mode else common.EXIT_OK


def command_line(args: argparse.Namespace) -> str:
    """The ``gasing derive`` command that made a file, for its header."""
    parts = ["gasing derive", args.target]
    if args.format != "text":
        parts.append(f"--format {args.format}")
    if args.numeric:
        parts.append("--numeric")
    parts += [f"--param {p.text}" for p in args.param]
    if args.output is not None:
        parts.append(f"-o {args.output}")
    return " ".join(parts)


def single_condition(analysis: Analysis) -> Any:
    """The one singularity polynomial (its exact TrigPoly where the analysis has it, which the
    printers read without building the sympy expression), or None for redundant actuation
    (``conditions`` then)."""
    from ..singularity.results import exact_polys

    try:
        exact = exact_polys(analysis, "condition")
        return exact[0] if exact else analysis.condition
    except NoSingleConditionError:
        return None


def _printed(analysis: Analysis, which: str) -> list[Any]:
    """What the printers read for ``"conditions"``, ``"constraint"`` or ``"closure"``: the
    exact TrigPolys, or the sympy expressions when the analysis has none (or they were set)."""
    from ..singularity.results import exact_polys

    exact = exact_polys(analysis, which)
    if exact is not None:
        return exact
    if which == "closure":
        return [c for _, c in analysis.closures]
    return list(getattr(analysis, which))


def _factor_body(factor: Any) -> Any:
    """A factor's exact polynomial, or its expression (the constant)."""
    poly = getattr(factor, "poly", None)
    return factor.expr if poly is None else poly


# -- the renderers (RENDERERS, below) --------------------------------------------------------


def text_report(analysis: Analysis, full: bool = False) -> str:
    """``--format text``: the mechanism, its factored condition with each factor's meaning,
    the essential condition (or the conditions of redundant actuation), the constraint
    singularity and the loop closures. A polynomial of more than :data:`TEXT_TERMS` terms
    is summarised by its first terms and its size unless ``full`` (``--full``)."""
    lines = _mechanism_lines(analysis) + [""] + _factor_lines(analysis, full) + _condition_lines(analysis, full) + [""]
    lines += _constraint_lines(analysis, full) + _closure_lines(analysis, full)
    if not full and any(_SUMMARISED in line for line in lines):
        lines.append(f"(polynomials of more than {TEXT_TERMS} terms summarised: --full prints them whole, "
                     "--format json too)")
    return "\n".join(lines) + "\n"


_SUMMARISED = " terms in all) = 0"


def _term_count(poly: Any) -> int:
    """The number of terms of an exact polynomial (a TrigPoly) or of a sympy expression."""
    import sympy as sp

    from ..algebra.trigpoly import TrigPoly

    return len(poly) if isinstance(poly, TrigPoly) else len(sp.Add.make_args(poly))


def polynomial_text(poly: Any, full: bool = False) -> str:
    """``poly = 0`` for the text report (``poly`` a TrigPoly, read without building sympy, or
    a sympy expression): whole, or — more than :data:`TEXT_TERMS` terms and not ``full`` —
    its first three terms and its number of terms (printing a polynomial of 10⁵ terms takes
    minutes and fills no useful screen)."""
    import sympy as sp

    from ..algebra.trigpoly import TrigPoly
    from ..export import printing

    terms = _term_count(poly)
    if full or terms <= TEXT_TERMS:
        return f"{printing.sstr(poly)} = 0"
    if isinstance(poly, TrigPoly):
        head = printing.sstr(poly.head(3))  # the first three terms in the printed order
    else:
        head = printing.sstr(sp.Add(*poly.as_ordered_terms(order="lex")[:3], evaluate=False))
    return f"{head} + ... ({terms}{_SUMMARISED}"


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


def _factor_lines(analysis: Analysis, full: bool = False) -> list[str]:
    """The reduced condition, factored, as :mod:`gasing.export.factored` shows it everywhere:
    the product with each distinct factor once (repeated ones as powers), short factors in
    it, the others by name (g₁, g₂, ..., F); then each factor's name, kind, power and meaning,
    and a named one in full once (summarised beyond :data:`TEXT_TERMS` terms unless
    ``full``)."""
    from ..export import factored

    if not analysis.factors:
        return ["singularity condition: no single polynomial (the conditions below vanish together)"]
    shown = factored.shown_factors(analysis.factors)
    lines = ["singularity condition (the reduced condition, factored):",
             f"  {factored.product_text(shown, _sstr)} = 0", "where"]
    names = {id(s): "constant" if s.kind == "constant" else factored.subscript_name(s.name) if not s.inline
             else _sstr(s.expr) for s in shown}
    width = max(len(n) for n in names.values())
    polys = {factored.shown_key(f): _factor_body(f) for f in analysis.factors}  # no sympy of a huge factor
    for s in shown:
        name = names[id(s)]
        if s.kind == "constant":
            lines.append(f"  {name:<{width}}  a number, {_sstr(s.original)}")
            continue
        power = f", power {s.power}" if s.power > 1 else ""
        size = "" if s.inline else f", {s.terms} term{'s' if s.terms != 1 else ''}"
        what = "; ".join(one_line(factored.meaning_text(m)) for m in s.meanings)
        lines.append(f"  {name:<{width}}  {', '.join(s.kinds)}{power}{size}: {what}")
        if not s.inline:
            exact = polys[s.original]
            body = (polynomial_text(exact, full) if _term_count(exact) > TEXT_TERMS and not full
                    else f"{_sstr(s.expr)} = 0")
            lines.append(f"  {'':<{width}}  {name} = {body.removesuffix(' = 0')}")
    return lines


def _sstr(expr: Any) -> str:
    from ..export import printing

    return printing.sstr(expr)


def _condition_lines(analysis: Analysis, full: bool = False) -> list[str]:
    """The essential condition: the product of the essential factors by name where they
    are named above (each polynomial is printed once), else in full; for redundant
    actuation the conditions that vanish together."""
    from ..export import factored

    condition = single_condition(analysis)
    if condition is not None:
        named = factored.essential_text(factored.shown_factors(analysis.factors), analysis.factors, _sstr)
        if named is not None:
            return ["", f"essential condition ({analysis.terms()} terms, factors above): {named} = 0"]
        return ["", f"essential condition ({analysis.terms()} terms):", f"  {polynomial_text(condition, full)}"]
    lines = ["", f"singularity ({analysis.redundancy} redundancy, {analysis.terms()} terms): all vanish together"]
    return lines + [f"  {polynomial_text(c, full)}" for c in _printed(analysis, "conditions")]


def _constraint_lines(analysis: Analysis, full: bool = False) -> list[str]:
    """The constraint-singularity conditions, each longer than :data:`TEXT_TERMS` terms
    shortened to its first terms (unless ``full``); or why there is none."""
    constraint = _printed(analysis, "constraint")
    if analysis.constraint_free or not constraint:
        return [f"constraint singularity: {analysis.constraint_summary}"]
    lines = ["constraint singularity (all vanish together):"]
    # the 3-RPS's run to thousands of terms: a terminal page each
    return lines + [f"  {polynomial_text(c, full)}" for c in constraint]


def _closure_lines(analysis: Analysis, full: bool = False) -> list[str]:
    """The loop closures, each with its label."""
    if not analysis.closures:
        return []
    return ["", "loop closures:"] + [f"  {one_line(label)}:  {polynomial_text(c, full)}"
                                     for (label, _), c in zip(analysis.closures, _printed(analysis, "closure"))]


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
        "conditions": [printing.sstr(c) for c in _printed(analysis, "conditions")],
        "redundancy": analysis.redundancy,
        "terms": analysis.terms(),
        "factors": [
            {"expression": printing.sstr(_factor_body(f)), "multiplicity": f.multiplicity, "kind": f.kind, "meaning": f.meaning}
            for f in analysis.factors
        ],
        "constraint": [printing.sstr(c) for c in _printed(analysis, "constraint")],
        "constraint_free": analysis.constraint_free,
        "constraint_summary": analysis.constraint_summary,
        "closures": [{"label": label, "expression": printing.sstr(c)}
                     for (label, _), c in zip(analysis.closures, _printed(analysis, "closure"))],
    }
    if "verdict" in analysis.__dict__:  # the architecture verdict, where it was computed
        data["architecture"] = batch.verdict_data(analysis.verdict)
    return json.dumps(data, indent=2) + "\n"


def _text(analysis: Analysis, source: str, command: str, standalone: bool, full: bool = False) -> str:
    return text_report(analysis, full)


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
