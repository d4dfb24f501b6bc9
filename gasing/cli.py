"""The ``gasing`` command: argument parsing over the library, nothing else.

Every error is one line on stderr and exit status 2, never a traceback (set
``GASING_DEBUG=1`` to see one); progress goes to stderr when a derivation takes more
than a moment; results go to stdout, or to a file with ``-o``.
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

import sympy as sp

from . import models
from .errors import GasingError
from .export import codegen, latex
from .mechanism import expr as expressions
from .mechanism.spec import read_spec
from .regions import cli as regions_cli
from .singularity.analysis import analyze
from .singularity.twist import SINGULAR_TOL

__all__ = ["main"]

#: Seconds a derivation may take before progress is reported on stderr.
PROGRESS_DELAY = 0.5

FORMATS = ("text", "latex", "python", "c", "json")

#: Characters beyond which ``derive --format text`` lists an essential factor as "below".
LONG = 300

_EXAMPLES = """\
examples:
  gasing list
  gasing derive four_bar
  gasing derive rrprr_3sps --format python -o rrprr_3sps.py
  gasing derive derivations/rrprr_3sps.toml --format c -o rrprr_3sps.h --param r_b=2.5
  gasing derive four_bar --format latex -o four_bar.tex
  gasing check rrprr_3sps --at theta1=0 theta2=0 d3=1.5 theta4=0 theta5=0
  gasing check four_bar --at theta1=pi/2 theta2=-pi/2 c=sqrt(5) --json

TARGET is a bundled mechanism (see `gasing list`) or a TOML spec file.
Values are numbers or expressions such as pi/4 or sqrt(2)/2 (angles in radians).
"""


class _UsageError(Exception):
    pass


class _Parser(argparse.ArgumentParser):
    """argparse with one-line errors (the usage is one `gasing --help` away)."""

    def error(self, message):
        raise _UsageError(f"{message} (see `{self.prog} --help`)")


def _version():
    from . import __version__

    return __version__


def _parser():
    parser = _Parser(
        prog="gasing",
        description="Closed-form singularity conditions of limited-mobility parallel manipulators "
        "with geometric algebra (Tanev, ARK 2008).",
        epilog=_EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action="version", version=f"gasing {_version()} (sympy {sp.__version__})")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    sub.required = True

    sub.add_parser("list", help="the bundled mechanisms", description="List the bundled mechanisms.")

    derive = sub.add_parser(
        "derive",
        help="derive the singularity conditions",
        description="Derive the singularity conditions of a mechanism: the factored condition, the "
        "constraint-singularity conditions and the loop closures (text, json), the paper's equations "
        "and the expanded polynomial (latex), or code that imports nothing but numpy (python) or "
        "a C99 header (c).",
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
        "--param", action="append", default=[], metavar="NAME=VALUE", help="change a parameter's default (repeatable)"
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
        "--at", nargs="+", action="extend", required=True, metavar="NAME=VALUE",
        help="every configuration variable, and optionally parameters",
    )
    check.add_argument("--json", action="store_true", help="print JSON")
    check.add_argument(
        "--tol", type=float, default=SINGULAR_TOL, help=f"relative singular-value tolerance (default {SINGULAR_TOL:g})"
    )
    regions_cli.add_parsers(sub)
    return parser


# -- helpers ---------------------------------------------------------------------------


def _assignments(items, what):
    """``["a=2", "b=pi/3"]`` -> {"a": sympy value}; values in the safe expression language."""
    out = {}
    for item in items:
        name, sep, value = item.partition("=")
        name = name.strip()
        if not sep or not name or not value.strip():
            raise GasingError(f"{what} {item!r}: expected NAME=VALUE")
        try:
            parsed = expressions.parse(value.strip())
        except expressions.ExpressionError as e:
            raise GasingError(f"{what} {name}={value}: {e}") from None
        if not parsed.is_number or not parsed.is_real:
            raise GasingError(f"{what} {name}={value}: not a real number")
        if name in out:
            raise GasingError(f"{what} {name} is given twice")
        out[name] = parsed
    return out


class _Target:
    """A mechanism to work on and how to word errors about it."""

    def __init__(self, name):
        if name in models.BUNDLED:
            self.mechanism = models.bundled(name)
            self.spec = None
            self.source = name
        elif name.endswith(".toml") or Path(name).exists():
            self.spec = read_spec(name)
            self.mechanism = self.spec.mechanism
            self.source = name
        else:
            raise GasingError(
                f"{name}: neither a bundled mechanism ({', '.join(sorted(models.BUNDLED))}) nor a spec file"
            )

    def explain(self, error):
        return self.spec.explain(error) if self.spec else f"{self.source}: {error}"

    def with_parameters(self, values):
        known = {p.name for p in self.mechanism.parameters}
        unknown = sorted(set(values) - known)
        if unknown:
            raise GasingError(
                f"{self.source}: unknown parameter {', '.join(unknown)}; parameters are {', '.join(sorted(known)) or 'none'}"
            )
        self.mechanism = self.mechanism.with_parameters(**values) if values else self.mechanism


@contextlib.contextmanager
def _progress(what, stream):
    """Report on ``stream`` when the block takes more than PROGRESS_DELAY seconds."""
    start = time.perf_counter()
    shown = threading.Event()

    def announce():
        shown.set()
        print(f"gasing: {what} ...", file=stream, flush=True)

    timer = threading.Timer(PROGRESS_DELAY, announce)
    timer.daemon = True
    timer.start()
    try:
        yield
    finally:
        timer.cancel()
        if shown.is_set():
            print(f"gasing: {what}: done in {time.perf_counter() - start:.1f} s", file=stream, flush=True)


def _analyze(target, numeric, stderr):
    try:
        with _progress(f"deriving {target.mechanism.name}", stderr):
            return analyze(target.mechanism, numeric=numeric)
    except GasingError as e:
        raise GasingError(target.explain(e)) from None


def _emit(text, output, stdout):
    if output:
        codegen.write(output, text)
    else:
        stdout.write(text if text.endswith("\n") else text + "\n")


def _command_line(args):
    parts = ["gasing derive", args.target]
    if args.format != "text":
        parts.append(f"--format {args.format}")
    if args.numeric:
        parts.append("--numeric")
    parts += [f"--param {p}" for p in args.param]
    if args.output:
        parts.append(f"-o {args.output}")
    return " ".join(parts)


# -- commands ----------------------------------------------------------------------


def _list(args, stdout, stderr):
    width = max(len(n) for n in models.BUNDLED)
    for name in models.BUNDLED:
        stdout.write(f"{name:<{width}}  {models.bundled(name).description}\n")
    return 0


def _text(analysis):
    m = analysis.mechanism
    lines = [f"{m.name}: {m.description}" if m.description else m.name]
    lines.append(f"variables: {', '.join(f'{v.name} ({v.kind})' for v in m.variables)}")
    if analysis.parameters:
        state = "substituted" if analysis.numeric else "symbolic"
        lines.append(
            f"parameters ({state}): " + ", ".join(f"{p} = {sp.sstr(v)}" for p, v in analysis.parameters.items())
        )
    lines += ["", "singularity condition (the reduced condition, factored):"]
    width = max(len(f.kind) for f in analysis.factors) if analysis.factors else 0
    for f in analysis.factors:
        power = f"  (multiplicity {f.multiplicity})" if f.multiplicity > 1 else ""
        body = sp.sstr(f.expr)
        if f.kind == "essential" and len(body) > LONG:
            body = f"<{len(sp.Add.make_args(f.expr))} terms, below>"
        lines.append(f"  {f.kind:<{width}}  {body}{power}")
        if f.kind != "constant":
            lines.append(f"  {'':<{width}}  -> {f.meaning}")
    lines += ["", f"essential condition ({analysis.terms()} terms):", f"  {sp.sstr(analysis.condition)} = 0"]
    lines.append("")
    if analysis.constraint:
        lines.append("constraint singularity (all vanish together):")
        lines += [f"  {sp.sstr(c)} = 0" for c in analysis.constraint]
    else:
        lines.append("constraint singularity: none (no dummy joints)")
    if analysis.closures:
        lines += ["", "loop closures:"]
        lines += [f"  {label}:  {sp.sstr(c)} = 0" for label, c in analysis.closures]
    return "\n".join(lines) + "\n"


def _json_derive(analysis, source):
    m = analysis.mechanism
    data = {
        "name": m.name,
        "description": m.description,
        "source": source,
        "numeric": analysis.numeric,
        "variables": [{"name": v.name, "kind": v.kind} for v in m.variables],
        "parameters": {p.name: float(v) for p, v in analysis.parameters.items()},
        "free_parameters": [p.name for p in analysis.free_parameters],
        "condition": sp.sstr(analysis.condition),
        "terms": analysis.terms(),
        "factors": [
            {"expression": sp.sstr(f.expr), "multiplicity": f.multiplicity, "kind": f.kind, "meaning": f.meaning}
            for f in analysis.factors
        ],
        "constraint": [sp.sstr(c) for c in analysis.constraint],
        "closures": [{"label": label, "expression": sp.sstr(c)} for label, c in analysis.closures],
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
                header = codegen.header_lines(target.source, command)
                text = latex.document(analysis, header) if args.output else latex.equations_latex(analysis)
            elif args.format == "python":
                text = codegen.python_source(analysis, target.source, command)
            else:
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
    values = _assignments(args.at, "--at")
    parameters = {p.name for p in target.mechanism.parameters}
    target.with_parameters({k: v for k, v in values.items() if k in parameters})
    config = {k: float(v) for k, v in values.items() if k not in parameters}
    analysis = _analyze(target, True, stderr)
    try:
        result = analysis.evaluate(config)
        singular = result["normalized"] <= args.tol
        twist = analysis.uncontrollable_twist(config, tol=args.tol) if singular else None
    except GasingError as e:
        raise GasingError(target.explain(e)) from None
    if args.json:
        data = {
            "singular": bool(singular),
            "condition": result["condition"],
            "normalized": result["normalized"],
            "tolerance": args.tol,
            "constraint": result["constraint"],
            "twist": _twist_json(twist),
        }
        stdout.write(json.dumps(data, indent=2) + "\n")
        return 0
    at = ", ".join(f"{k}={v:.6g}" for k, v in config.items())
    lines = [f"{analysis.name} at {at}"]
    verdict = "singular" if singular else "not singular"
    lines.append(f"  {verdict}: relative smallest singular value {result['normalized']:.3g} (tolerance {args.tol:g})")
    lines.append(f"  condition: {result['condition']:.6g}")
    if twist is not None:
        pitch = "inf" if math.isinf(twist.pitch) else f"{twist.pitch:.6g}"
        through = "" if twist.point is None else f" through {_vec(twist.point)}"
        lines.append(f"  uncontrollable twist: {twist.kind}, pitch {pitch}, axis {_vec(twist.direction)}{through}")
        lines.append(f"  wrench not resisted: {_vec(twist.wrench)}")
    stdout.write("\n".join(lines) + "\n")
    return 0


_COMMANDS = {"list": _list, "derive": _derive, "check": _check, **regions_cli.COMMANDS}


def _error(stderr, message):
    print("gasing: " + " ".join(str(message).split()), file=stderr)


def main(argv=None, stdout=None, stderr=None):
    """Run the ``gasing`` command; returns the exit status (0, or 2 on any error)."""
    stdout = stdout or sys.stdout
    stderr = stderr or sys.stderr
    try:
        with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
            args = _parser().parse_args(argv)
        return _COMMANDS[args.command](args, stdout, stderr)
    except SystemExit as e:  # --help
        return e.code if isinstance(e.code, int) else 0
    except _UsageError as e:
        _error(stderr, f"error: {e}")
    except (GasingError, tomllib.TOMLDecodeError) as e:
        _error(stderr, str(e))
    except OSError as e:
        _error(stderr, f"{e.filename}: {e.strerror}" if e.filename and e.strerror else str(e))
    except Exception as e:  # noqa: BLE001 - never a traceback; say what broke
        if os.environ.get("GASING_DEBUG"):
            raise
        _error(stderr, f"internal error ({type(e).__name__}): {e} (GASING_DEBUG=1 shows the traceback)")
    return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
