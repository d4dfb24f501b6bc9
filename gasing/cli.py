"""The ``gasing`` command: argument parsing over the library, nothing else.

Every error is one line on stderr, never a traceback (set ``GASING_DEBUG=1`` to see one),
and the exit status says what happened (:data:`EXIT_STATUSES`, the same table in
``gasing --help`` and the README): 0 success, 1 a runtime failure, 2 a usage error, 3 a
singularity found, 4 undecided. Progress goes to stderr when a derivation takes more than
a moment; results go to stdout, or to a file with ``-o`` (written whole or not at all:
nothing is written when the command fails).
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import os
import sys
import threading
import time
import tomllib
from pathlib import Path

from . import values
from .errors import GasingError, NoSingleConditionError
from .export.escape import one_line, shorten
from .regions import cli as regions_cli  # light: argument parsing only, the work is imported lazily

# sympy, numpy and the engine are imported by the commands that need them, so that
# `gasing --help`, `--version` and `list` start in a few tens of milliseconds
# (benchmarks/bench_startup.py).

#: Default of ``check --tol``: gasing.singularity.twist.SINGULAR_TOL (a test checks they agree;
#: written here so that building the parser imports no numpy).
DEFAULT_TOL = 1e-7

__all__ = [
    "main", "EXIT_OK", "EXIT_FAILURE", "EXIT_USAGE", "EXIT_SINGULAR", "EXIT_UNDECIDED", "EXIT_STATUSES",
]

#: Exit statuses, the same for every command (scripts can rely on them).
EXIT_OK = 0
EXIT_FAILURE = 1
EXIT_USAGE = 2
EXIT_SINGULAR = 3
EXIT_UNDECIDED = 4
EXIT_STATUSES = (
    (EXIT_OK, "success (for a verdict: no singularity found)"),
    (EXIT_FAILURE, "runtime failure: bad spec, degenerate geometry, configuration off a closure"),
    (EXIT_USAGE, "usage error: unknown command or option, malformed or out-of-range argument"),
    (EXIT_SINGULAR, "a singularity was found (check --fail-if-singular)"),
    (EXIT_UNDECIDED, "undecided remains and no singularity was found"),
)

#: Longest error line (characters); each echoed argument is cut to 200.
MAX_MESSAGE = 1000

#: Seconds a derivation may take before progress is reported on stderr.
PROGRESS_DELAY = 0.5

FORMATS = ("text", "latex", "python", "c", "octave", "json")

#: Characters beyond which ``derive --format text`` lists an essential factor as "below".
LONG = 300

_EXAMPLES = """\
examples:
  gasing list
  gasing derive four_bar
  gasing derive rrprr_3sps --format python -o rrprr_3sps.py
  gasing derive derivations/rrprr_3sps.toml --format c -o rrprr_3sps.h --param r_b=2.5
  gasing derive four_bar --format latex -o four_bar.tex
  gasing derive four_bar --format octave -o four_bar.m
  gasing check rrprr_3sps --at theta1=0 theta2=0 d3=1.5 theta4=0 theta5=0
  gasing check four_bar --at theta1=pi/2 theta2=-pi/2 c=sqrt(5) --json

TARGET is a bundled mechanism (see `gasing list`) or a TOML spec file.
Values are numbers or expressions such as pi/4 or sqrt(2)/2 (angles in radians), finite,
magnitude at most 1e6 (parameters: 1e4); --tol is between 1e-14 and 1 (1 excluded).

exit status:
""" + "\n".join(f"  {code}  {meaning}" for code, meaning in EXIT_STATUSES) + "\n"


class _UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (the usage is one `gasing --help` away)."""

    def error(self, message):
        raise _UsageError(f"{message} (see `{self.prog} --help`)")


def _sympy_version():
    """sympy's version without importing sympy (its release.py), else from its metadata."""
    import importlib.util
    import re

    spec = importlib.util.find_spec("sympy")
    for folder in (spec.submodule_search_locations or []) if spec else []:
        try:
            with open(os.path.join(folder, "release.py"), encoding="utf-8") as f:
                found = re.search(r"""__version__\s*=\s*["']([^"']+)["']""", f.read())
        except OSError:
            continue
        if found:
            return found.group(1)
    from importlib.metadata import version  # pragma: no cover - an unusual sympy layout

    return version("sympy")


def _version():
    from ._version import __version__

    return f"gasing {__version__} (sympy {_sympy_version()})"


class _VersionAction(argparse.Action):
    """``--version``, with the versions looked up only when asked (no sympy import)."""

    def __init__(self, option_strings, dest=argparse.SUPPRESS, default=argparse.SUPPRESS, help=None):
        super().__init__(option_strings, dest=dest, default=default, nargs=0, help=help)

    def __call__(self, parser, namespace, values, option_string=None):
        parser._print_message(_version() + "\n", sys.stdout)
        parser.exit()


def _parser():
    parser = _Parser(
        prog="gasing",
        description="Closed-form singularity conditions of limited-mobility parallel manipulators "
        "with geometric algebra (Tanev, ARK 2008).",
        epilog=_EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action=_VersionAction, help="show the versions of gasing and sympy and exit")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    sub.add_parser(
        "list", help="the bundled mechanisms", description="List the bundled mechanisms.",
        epilog=_EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter,
    )

    derive = sub.add_parser(
        "derive",
        help="derive the singularity conditions",
        description="Derive the singularity conditions of a mechanism: the factored condition, the "
        "constraint-singularity conditions and the loop closures (text, json), the paper's equations "
        "and the expanded polynomial (latex), or code that imports nothing but numpy (python), "
        "a C99 header (c) or a MATLAB/Octave function file (octave).",
        epilog=_EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    derive.add_argument("target", metavar="TARGET", help="bundled mechanism name or spec file (.toml)")
    derive.add_argument("--format", "-f", choices=FORMATS, default="text", help="output format (default: text)")
    derive.add_argument("-o", "--output", metavar="FILE", help="write to FILE (latex: a standalone document)")
    derive.add_argument(
        "--numeric", action="store_true", help="substitute the parameter values before deriving (smaller, faster)"
    )
    derive.add_argument(
        "--param", action="append", default=[], metavar="NAME=VALUE", type=_parameter,
        help="change a parameter's default (repeatable)",
    )

    check = sub.add_parser(
        "check",
        help="is a configuration singular?",
        description="Evaluate a configuration: singular or not (relative smallest singular value of the "
        "legs' dual spaces against a tolerance), the closed-form condition there, and the "
        "uncontrollable twist of a singular configuration. In --json, a pitch of a pure translation "
        "(infinite) is null.",
        epilog=_EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    check.add_argument("target", metavar="TARGET", help="bundled mechanism name or spec file (.toml)")
    check.add_argument(
        "--at", nargs="+", action="extend", required=True, metavar="NAME=VALUE", type=_assignment,
        help="every configuration variable, and optionally parameters",
    )
    check.add_argument("--json", action="store_true", help="print JSON")
    check.add_argument(
        "--tol", type=_tolerance, default=DEFAULT_TOL,
        help=f"relative singular-value tolerance, in [1e-14, 1) (default {DEFAULT_TOL:g})",
    )
    check.add_argument(
        "--fail-if-singular", action="store_true",
        help=f"exit with status {EXIT_SINGULAR} if the configuration is singular",
    )
    regions_cli.add_parsers(sub)
    return parser


# -- helpers ---------------------------------------------------------------------------


class _Assignment:
    """One ``NAME=VALUE`` argument, parsed; ``text`` is how the user wrote it."""

    def __init__(self, name, value, text):
        self.name, self.value, self.text = name, value, text

    def __str__(self):
        return self.text


def _assignment(item, limit=values.VALUE_LIMIT):
    """argparse type of ``NAME=VALUE``: the value in the safe expression language, finite
    and within ``limit`` (else a usage error)."""
    name, sep, value = item.partition("=")
    name = name.strip()
    if not sep or not name or not value.strip():
        raise argparse.ArgumentTypeError(f"{shorten(repr(item))}: expected NAME=VALUE")
    if not name.isidentifier():
        raise argparse.ArgumentTypeError(f"{shorten(repr(item))}: {shorten(repr(name))} is not a name")
    try:
        parsed = values.exact(value, name, limit)
    except GasingError as e:
        raise argparse.ArgumentTypeError(str(e)) from None
    return _Assignment(name, parsed, item)


def _parameter(item):
    """argparse type of ``--param NAME=VALUE``: as :func:`_assignment`, within the
    geometry's range :data:`gasing.values.GEOMETRY_LIMIT`."""
    return _assignment(item, values.GEOMETRY_LIMIT)


def _tolerance(text):
    """argparse type of ``--tol``: a number in [1e-14, 1) (:data:`gasing.values.MIN_TOLERANCE`)."""
    try:
        return values.tolerance(float(text), "--tol")
    except (ValueError, GasingError):
        raise argparse.ArgumentTypeError(
            f"{shorten(repr(text))}: expected a number between {values.MIN_TOLERANCE:g} and 1, 1 excluded "
            f"(default {DEFAULT_TOL:g})"
        ) from None


def _assignments(items, what):
    """Parsed ``NAME=VALUE`` arguments -> {name: sympy value}; a name given twice is a usage error."""
    out = {}
    for item in items:
        if item.name in out:
            raise _UsageError(f"{what} {item.name} is given twice")
        out[item.name] = item.value
    return out


class _Target:
    """A mechanism to work on and how to word errors about it."""

    def __init__(self, name):
        from . import models
        from .mechanism.spec import read_spec

        if name in models.BUNDLED:
            self.mechanism = models.bundled(name)
            self.spec = None
            self.source = name
        elif name.endswith(".toml") or _exists(name):
            self.spec = read_spec(name)
            self.mechanism = self.spec.mechanism
            self.source = name
        else:
            raise GasingError(
                f"{shorten(name)}: neither a bundled mechanism ({', '.join(sorted(models.BUNDLED))}) nor a spec file"
            )

    def explain(self, error):
        return self.spec.explain(error) if self.spec else f"{self.source}: {error}"

    def with_parameters(self, given):
        known = {p.name for p in self.mechanism.parameters}
        unknown = sorted(set(given) - known)
        if unknown:
            raise GasingError(
                f"{shorten(self.source)}: unknown parameter {shorten(', '.join(unknown))}; "
                f"parameters are {', '.join(sorted(known)) or 'none'}"
            )
        self.mechanism = self.mechanism.with_parameters(**given) if given else self.mechanism


def _exists(name):
    try:
        return Path(name).exists()
    except (OSError, ValueError):  # a NUL byte, a name too long
        return False


@contextlib.contextmanager
def _progress(what, stream):
    """Report on ``stream`` when the block takes more than PROGRESS_DELAY seconds."""
    start = time.perf_counter()
    shown = threading.Event()

    def announce():
        shown.set()
        print(f"gasing: {one_line(what, 200)} ...", file=stream, flush=True)

    timer = threading.Timer(PROGRESS_DELAY, announce)
    timer.daemon = True
    timer.start()
    try:
        yield
    finally:
        timer.cancel()
        if shown.is_set():
            print(f"gasing: {one_line(what, 200)}: done in {time.perf_counter() - start:.1f} s", file=stream, flush=True)


def _analyze(target, numeric, stderr):
    from .analysis import analyze

    try:
        with _progress(f"deriving {target.mechanism.name}", stderr):
            return analyze(target.mechanism, numeric=numeric)
    except GasingError as e:
        raise GasingError(target.explain(e)) from None


def _emit(text, output, stdout):
    if output:
        from .export import codegen

        codegen.write(output, text)
    else:
        stdout.write(text if text.endswith("\n") else text + "\n")


def _command_line(args):
    parts = ["gasing derive", args.target]
    if args.format != "text":
        parts.append(f"--format {args.format}")
    if args.numeric:
        parts.append("--numeric")
    parts += [f"--param {p.text}" for p in args.param]
    if args.output:
        parts.append(f"-o {args.output}")
    return " ".join(parts)


# -- commands ----------------------------------------------------------------------


def _list(args, stdout, stderr):
    from .listing import bundled

    entries = bundled()  # data: no mechanism is built, no sympy imported
    width = max(len(n) for n, _ in entries)
    for name, description in entries:
        stdout.write(f"{name:<{width}}  {description}\n")
    return 0


def _text(analysis):
    import sympy as sp

    from .export import printing

    m = analysis.mechanism
    # free text from a spec reaches the terminal as one line without control characters
    lines = [one_line(f"{m.name}: {m.description}" if m.description else m.name)]
    lines.append(f"variables: {', '.join(f'{v.name} ({v.kind})' for v in m.variables)}")
    if analysis.parameters:
        state = "substituted" if analysis.numeric else "symbolic"
        lines.append(
            f"parameters ({state}): " + ", ".join(f"{p} = {printing.sstr(v)}" for p, v in analysis.parameters.items())
        )
    lines += ["", "singularity condition (the reduced condition, factored):" if analysis.factors else
              "singularity condition: no single polynomial (the conditions below vanish together)"]
    width = max(len(f.kind) for f in analysis.factors) if analysis.factors else 0
    for f in analysis.factors:
        power = f"  (multiplicity {f.multiplicity})" if f.multiplicity > 1 else ""
        body = printing.sstr(f.expr)
        if f.kind == "essential" and len(body) > LONG:
            body = f"<{len(sp.Add.make_args(f.expr))} terms, below>"
        lines.append(f"  {f.kind:<{width}}  {body}{power}")
        if f.kind != "constant":
            lines.append(f"  {'':<{width}}  -> {one_line(f.meaning)}")
    if _single_condition(analysis) is not None:
        lines += ["", f"essential condition ({analysis.terms()} terms):", f"  {printing.sstr(analysis.condition)} = 0"]
    else:  # redundant actuation: no single polynomial
        lines += ["", f"singularity ({analysis.redundancy} redundancy, {analysis.terms()} terms): all vanish together"]
        lines += [f"  {printing.sstr(c)} = 0" for c in analysis.conditions]
    lines.append("")
    if analysis.constraint:
        lines.append("constraint singularity (all vanish together):")
        lines += [f"  {printing.sstr(c)} = 0" for c in analysis.constraint]
    else:
        lines.append("constraint singularity: none (no dummy joints)")
    if analysis.closures:
        lines += ["", "loop closures:"]
        lines += [f"  {one_line(label)}:  {printing.sstr(c)} = 0" for label, c in analysis.closures]
    return "\n".join(lines) + "\n"


def _single_condition(analysis):
    """The one singularity polynomial, or None for redundant actuation (``conditions`` then)."""
    try:
        return analysis.condition
    except NoSingleConditionError:
        return None


def _json_derive(analysis, source):
    from .export import printing

    m = analysis.mechanism
    data = {
        "name": m.name,
        "description": m.description,
        "source": source,
        "numeric": analysis.numeric,
        "variables": [{"name": v.name, "kind": v.kind} for v in m.variables],
        "parameters": {p.name: float(v) for p, v in analysis.parameters.items()},
        "free_parameters": [p.name for p in analysis.free_parameters],
        "condition": None if _single_condition(analysis) is None else printing.sstr(analysis.condition),
        "conditions": [printing.sstr(c) for c in analysis.conditions],
        "redundancy": analysis.redundancy,
        "terms": analysis.terms(),
        "factors": [
            {"expression": printing.sstr(f.expr), "multiplicity": f.multiplicity, "kind": f.kind, "meaning": f.meaning}
            for f in analysis.factors
        ],
        "constraint": [printing.sstr(c) for c in analysis.constraint],
        "closures": [{"label": label, "expression": printing.sstr(c)} for label, c in analysis.closures],
    }
    return json.dumps(data, indent=2) + "\n"


def _derive(args, stdout, stderr):
    target = _Target(args.target)
    target.with_parameters(_assignments(args.param, "--param"))
    analysis = _analyze(target, args.numeric, stderr)
    command = _command_line(args)
    try:
        with _progress(f"writing {args.format}", stderr):
            if args.format == "text":
                text = _text(analysis)
            elif args.format == "json":
                text = _json_derive(analysis, target.source)
            elif args.format == "latex":
                from .export import codegen, latex

                header = codegen.header_lines(target.source, command)
                text = latex.document(analysis, header) if args.output else latex.equations_latex(analysis)
            elif args.format == "python":
                from .export import codegen

                text = codegen.python_source(analysis, target.source, command)
            elif args.format == "octave":
                from .export import octave

                text = octave.octave_source(analysis, target.source, command)
            else:
                from .export import codegen

                text = codegen.c_source(analysis, target.source, command)
    except GasingError as e:
        raise GasingError(target.explain(e)) from None
    _emit(text, args.output, stdout)
    return 0


def _twist_json(twist):
    if twist is None:
        return None
    def floats(v):
        return [x + 0.0 for x in v]  # + 0.0: no "-0.0"

    return {
        "kind": twist.kind,
        "pitch": None if math.isinf(twist.pitch) else twist.pitch + 0.0,
        "direction": floats(twist.direction),
        "point": None if twist.point is None else floats(twist.point),
        "wrench": floats(twist.wrench),
    }


def _vec(v):
    return "(" + ", ".join(f"{x + 0.0:.6g}" for x in v) + ")"  # + 0.0: no "-0"


def _check(args, stdout, stderr):
    target = _Target(args.target)
    given = _assignments(args.at, "--at")
    parameters = {p.name for p in target.mechanism.parameters}
    target.with_parameters({k: v for k, v in given.items() if k in parameters})
    config = {k: float(v) for k, v in given.items() if k not in parameters}
    analysis = _analyze(target, True, stderr)
    status = EXIT_SINGULAR if args.fail_if_singular else EXIT_OK
    try:
        result = analysis.evaluate(config)
        legs = result.get("leg_singular") or []
        singular = bool(legs) or result["normalized"] <= args.tol
        # at a leg singularity Eq. (15) does not apply: the leg itself gains or loses a freedom
        twist = analysis.uncontrollable_twist(config, tol=args.tol) if singular and not legs else None
    except GasingError as e:
        raise GasingError(target.explain(e)) from None
    if args.json:
        data = {
            "singular": bool(singular),
            "condition": result["condition"],
            "conditions": result["conditions"],
            "normalized": result["normalized"],
            "tolerance": args.tol,
            "constraint": result["constraint"],
            "leg_singular": [{"leg": leg, "joints": list(joints)} for leg, joints in legs],
            "twist": _twist_json(twist),
        }
        stdout.write(json.dumps(data, indent=2) + "\n")
        return status if singular else EXIT_OK
    at = ", ".join(f"{k}={v:.6g}" for k, v in config.items())
    lines = [f"{one_line(analysis.name)} at {at}"]
    verdict = "singular" if singular else "not singular"
    if legs:
        verdict = "singular (leg singularity: " + "; ".join(
            f"leg {one_line(leg)} joints {', '.join(one_line(j) for j in joints)} dependent" for leg, joints in legs
        ) + ")"
    lines.append(f"  {verdict}: relative smallest singular value {result['normalized']:.3g} (tolerance {args.tol:g})")
    if result["condition"] is not None:
        lines.append(f"  condition: {result['condition']:.6g}")
    else:
        lines.append(f"  conditions: {', '.join(f'{c:.6g}' for c in result['conditions'])}")
    if twist is not None:
        pitch = "inf" if math.isinf(twist.pitch) else f"{twist.pitch:.6g}"
        through = "" if twist.point is None else f" through {_vec(twist.point)}"
        lines.append(f"  uncontrollable twist: {twist.kind}, pitch {pitch}, axis {_vec(twist.direction)}{through}")
        lines.append(f"  wrench not resisted: {_vec(twist.wrench)}")
    stdout.write("\n".join(lines) + "\n")
    return status if singular else EXIT_OK


_COMMANDS = {"list": _list, "derive": _derive, "check": _check, **regions_cli.COMMANDS}


def _error(stderr, message):
    """One line on stderr: whitespace collapsed, control characters (terminal escapes)
    written as ``\\xNN``, at most MAX_MESSAGE characters."""
    print("gasing: " + one_line(message, MAX_MESSAGE), file=stderr)


def main(argv=None, stdout=None, stderr=None):
    """Run the ``gasing`` command; returns the exit status (see :data:`EXIT_STATUSES`)."""
    stdout = stdout or sys.stdout
    stderr = stderr or sys.stderr
    try:
        try:
            with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
                args = _parser().parse_args(argv)
        except SystemExit as e:  # --help, --version
            return e.code if isinstance(e.code, int) else EXIT_OK
        return _COMMANDS[args.command](args, stdout, stderr)
    except _UsageError as e:
        _error(stderr, f"error: {e}")
        return EXIT_USAGE
    except (GasingError, tomllib.TOMLDecodeError) as e:
        _error(stderr, str(e))
    except OSError as e:
        _error(stderr, f"{e.filename}: {e.strerror}" if e.filename and e.strerror else str(e))
    except RecursionError:
        _error(stderr, "the input is nested too deeply")
    except Exception as e:  # noqa: BLE001 - never a traceback; say what broke
        if os.environ.get("GASING_DEBUG"):
            raise
        _error(stderr, f"internal error ({type(e).__name__}): {e} (GASING_DEBUG=1 shows the traceback)")
    return EXIT_FAILURE


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
