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
import os
import sys
import tomllib
from collections.abc import Callable, Sequence
from typing import Any, NoReturn, TextIO

from ..errors import GasingError
from ..text import one_line, shorten
from . import batch, check, common, derive, importing, regions
from . import clearance as clearance_cli
from .check import DEFAULT_TOL
from .common import (
    EXAMPLES,
    EXIT_FAILURE,
    EXIT_INTERRUPTED,
    EXIT_OK,
    EXIT_SINGULAR,
    EXIT_STATUSES,
    EXIT_UNDECIDED,
    EXIT_USAGE,
    Parser,
    UsageError,
)

# The package: this module (the parser, main and the error report), common (what the
# commands share), one module per command group: derive (list, derive), check, regions
# (certify, path, scan). sympy, numpy and the engine are imported by the commands that need
# them, so that `gasing --help`, `--version` and `list` start in a few tens of milliseconds
# (benchmarks/bench_startup.py).

__all__ = [
    "main", "build_parser", "sympy_version", "version", "COMMANDS", "DEFAULT_TOL", "EXAMPLES", "MAX_MESSAGE",
    "EXIT_OK", "EXIT_FAILURE", "EXIT_USAGE", "EXIT_SINGULAR", "EXIT_UNDECIDED", "EXIT_INTERRUPTED", "EXIT_STATUSES",
    "common", "derive", "check", "regions", "batch",
]

#: Longest error line (characters); each echoed argument is cut to 200.
MAX_MESSAGE = 1000

#: Command name -> its function ``(args, stdout, stderr) -> exit status``.
COMMANDS: dict[str, Callable[[argparse.Namespace, TextIO, TextIO], int]] = {
    "list": derive.list_mechanisms, "derive": derive.derive_conditions, "check": check.check_configuration,
    "certify": regions.certify_box, "path": regions.check_path, "scan": regions.scan_designs,
    "clearance": clearance_cli.clearance_command,
    "batch": batch.run_batch,
}
COMMANDS["import"] = importing.import_urdf


def sympy_version() -> str:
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


def version() -> str:
    """What ``gasing --version`` prints: gasing's version and sympy's."""
    from .._version import __version__

    return f"gasing {__version__} (sympy {sympy_version()})"


class VersionAction(argparse.Action):
    """``--version``, with the versions looked up only when asked (no sympy import)."""

    def __init__(self, option_strings: Sequence[str], dest: str = argparse.SUPPRESS,
                 default: Any = argparse.SUPPRESS, help: str | None = None) -> None:
        super().__init__(option_strings, dest=dest, default=default, nargs=0, help=help)

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace, values: Any,
                 option_string: str | None = None) -> NoReturn:
        """Print the versions on stdout and exit."""
        with contextlib.suppress(OSError):  # as argparse prints --help: a closed pipe is no error
            sys.stdout.write(version() + "\n")
        parser.exit()


def build_parser() -> Parser:
    """The ``gasing`` argument parser, every command's subparser added."""
    parser = Parser(
        prog="gasing",
        description="Closed-form singularity conditions of limited-mobility parallel manipulators "
        "with geometric algebra (Tanev, ARK 2008).",
        epilog=EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action=VersionAction, help="show the versions of gasing and sympy and exit")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    sub.required = True
    derive.add_parsers(sub)
    check.add_parsers(sub)
    regions.add_parsers(sub)
    clearance_cli.add_parsers(sub)
    importing.add_parsers(sub)
    batch.add_parsers(sub)
    return parser


def report(stderr: TextIO, message: str) -> None:
    """One line on stderr: whitespace collapsed, control characters (terminal escapes)
    written as ``\\xNN``, at most MAX_MESSAGE characters."""
    print("gasing: " + one_line(message, MAX_MESSAGE), file=stderr)


def failure_message(error: Exception) -> str | None:
    """The one-line message of an expected runtime failure (bad input, a file that cannot be
    read, input nested too deeply), or None for an internal error."""
    if isinstance(error, (GasingError, tomllib.TOMLDecodeError)):
        return str(error)
    if isinstance(error, OSError):
        if error.filename and error.strerror:  # the file name cut to 200 characters, as every echoed argument
            return f"{shorten(str(error.filename))}: {error.strerror}"
        return str(error)
    if isinstance(error, RecursionError):
        return "the input is nested too deeply"
    return None


def run(argv: Sequence[str] | None, stdout: TextIO, stderr: TextIO) -> int:
    """Parse the command line and run the command (``--help`` and ``--version`` print and
    return 0); errors propagate."""
    try:
        with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
            args = build_parser().parse_args(argv)
    except SystemExit as e:  # --help, --version
        return e.code if isinstance(e.code, int) else EXIT_OK
    return COMMANDS[args.command](args, stdout, stderr)


def main(argv: Sequence[str] | None = None, stdout: TextIO | None = None, stderr: TextIO | None = None) -> int:
    """Run the ``gasing`` command; returns the exit status (see :data:`EXIT_STATUSES`)."""
    stdout = stdout or sys.stdout
    stderr = stderr or sys.stderr
    try:
        return run(argv, stdout, stderr)
    except UsageError as e:
        report(stderr, f"error: {e}")
        return EXIT_USAGE
    except KeyboardInterrupt:  # Ctrl-C: one line, the shell's status for SIGINT
        report(stderr, "interrupted")
        return EXIT_INTERRUPTED
    except Exception as e:  # noqa: BLE001 - never a traceback; say what broke
        message = failure_message(e)
        if message is None:
            if os.environ.get("GASING_DEBUG"):
                raise
            message = f"internal error ({type(e).__name__}): {e} (GASING_DEBUG=1 shows the traceback)"
        report(stderr, message)
        return EXIT_FAILURE
