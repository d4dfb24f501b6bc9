"""What the commands share: the exit statuses, the one-line usage errors, ``NAME=VALUE``
arguments, the mechanism a command works on (a :class:`Target`), and the derivation with
progress on stderr and errors worded for that target.

Nothing here imports sympy or numpy at import time: building the parser must stay light
(``gasing --help``; benchmarks/bench_startup.py).
"""

from __future__ import annotations

import argparse
import contextlib
import threading
import time
from collections.abc import Iterable, Iterator
from pathlib import Path
from typing import TYPE_CHECKING, Any, NoReturn, Protocol, TextIO, TypeVar

from .. import values
from ..errors import GasingError
from ..text import one_line, shorten

if TYPE_CHECKING:
    import sympy as sp

    from .. import Analysis
    from ..mechanism import Mechanism
    from ..mechanism.spec import Spec

__all__ = [
    "EXIT_OK", "EXIT_FAILURE", "EXIT_USAGE", "EXIT_SINGULAR", "EXIT_UNDECIDED", "EXIT_INTERRUPTED", "EXIT_STATUSES",
    "EXAMPLES", "PROGRESS_DELAY", "UsageError", "Parser", "Subcommands", "Assignment", "assignment", "parameter",
    "by_name", "assignments", "Target", "progress", "on_terminal", "analyze",
]

#: Exit statuses, the same for every command (scripts can rely on them).
EXIT_OK = 0
EXIT_FAILURE = 1
EXIT_USAGE = 2
EXIT_SINGULAR = 3
EXIT_UNDECIDED = 4
EXIT_INTERRUPTED = 130
EXIT_STATUSES = (
    (EXIT_OK, "success (for a verdict: no singularity found)"),
    (EXIT_FAILURE, "runtime failure: bad spec, degenerate geometry, configuration off a closure"),
    (EXIT_USAGE, "usage error: unknown command or option, malformed or out-of-range argument"),
    (EXIT_SINGULAR, "a singularity was found (check --fail-if-singular)"),
    (EXIT_UNDECIDED, "undecided remains and no singularity was found"),
    (EXIT_INTERRUPTED, "interrupted (Ctrl-C)"),
)

#: Seconds a derivation (or a certification) may take before progress is reported on stderr
#: (on a terminal only: :func:`on_terminal`).
PROGRESS_DELAY = 0.5

#: The examples and the exit statuses closing ``gasing --help`` and the help of ``list``,
#: ``derive`` and ``check``.
EXAMPLES = """\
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

Value = TypeVar("Value")


class UsageError(Exception):
    """A malformed command line: reported as ``gasing: error: ...``, exit status 2."""


class Parser(argparse.ArgumentParser):
    """argparse with one-line errors (the usage is one `gasing --help` away)."""

    def error(self, message: str) -> NoReturn:
        """Raise the error as a :class:`UsageError` naming the command's ``--help``."""
        raise UsageError(f"{message} (see `{self.prog} --help`)")


class Subcommands(Protocol):
    """What :meth:`argparse.ArgumentParser.add_subparsers` returns, as the command modules
    use it: each adds its commands' parsers (``add_parsers(sub)``)."""

    def add_parser(self, name: str, **kwargs: Any) -> argparse.ArgumentParser:
        """A new subcommand's parser."""
        ...


# -- NAME=VALUE arguments ----------------------------------------------------------------


class Assignment:
    """One ``NAME=VALUE`` argument, parsed; ``text`` is how the user wrote it."""

    def __init__(self, name: str, value: sp.Expr, text: str) -> None:
        self.name, self.value, self.text = name, value, text

    def __str__(self) -> str:
        return self.text


def assignment(item: str, limit: float = values.VALUE_LIMIT) -> Assignment:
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
    return Assignment(name, parsed, item)


def parameter(item: str) -> Assignment:
    """argparse type of ``--param NAME=VALUE``: as :func:`assignment`, within the
    geometry's range :data:`gasing.values.GEOMETRY_LIMIT`."""
    return assignment(item, values.GEOMETRY_LIMIT)


def by_name(pairs: Iterable[tuple[str, Value]], what: str) -> dict[str, Value]:
    """``(name, value)`` pairs given as ``what`` -> {name: value}; a name given twice is a
    usage error."""
    out: dict[str, Value] = {}
    for name, value in pairs:
        if name in out:
            raise UsageError(f"{what} {name} is given twice")
        out[name] = value
    return out


def assignments(items: Iterable[Assignment], what: str) -> dict[str, sp.Expr]:
    """Parsed ``NAME=VALUE`` arguments -> {name: sympy value}; a name given twice is a usage error."""
    return by_name(((item.name, item.value) for item in items), what)


# -- the mechanism a command works on ----------------------------------------------------


class Target:
    """A mechanism to work on (bundled, or read from a spec file) and how to word errors
    about it."""

    mechanism: Mechanism
    spec: Spec | None
    source: str
    #: The spec file read (``"-"``: stdin), None for a bundled mechanism.
    file: str | None

    def __init__(self, name: str) -> None:
        from .. import models
        from ..mechanism.spec import read_spec

        if name in models.BUNDLED:
            self.mechanism = models.bundled(name)
            self.spec = None
            self.source = name
            self.file = None
        elif name == "-" or name.endswith(".toml") or _exists(name):
            self.spec = read_spec(name)  # "-": stdin; a FIFO or a device is refused
            self.mechanism = self.spec.mechanism
            self.source = name
            self.file = name
        else:
            raise GasingError(
                f"{shorten(name)}: neither a bundled mechanism ({', '.join(sorted(models.BUNDLED))}) nor a spec file"
            )

    def explain(self, error: Exception) -> str:
        """A one-line message for an engine error about this mechanism (naming the spec
        file, and where a degenerate leg is written in it)."""
        return self.spec.explain(error) if self.spec else f"{self.source}: {error}"

    @contextlib.contextmanager
    def explained(self) -> Iterator[None]:
        """Re-raise a :class:`GasingError` of the block worded by :meth:`explain`."""
        try:
            yield
        except GasingError as e:
            raise GasingError(self.explain(e)) from None

    def with_parameters(self, given: dict[str, sp.Expr]) -> None:
        """Change the named parameters' values; an unknown name is an error naming the known ones."""
        known = {p.name for p in self.mechanism.parameters}
        unknown = sorted(set(given) - known)
        if unknown:
            raise GasingError(
                f"{shorten(self.source)}: unknown parameter {shorten(', '.join(unknown))}; "
                f"parameters are {', '.join(sorted(known)) or 'none'}"
            )
        self.mechanism = self.mechanism.with_parameters(**given) if given else self.mechanism

    def parameter_names(self) -> set[str]:
        """The names of the mechanism's design parameters."""
        return {p.name for p in self.mechanism.parameters}


def _exists(name: str) -> bool:
    try:
        return Path(name).exists()
    except (OSError, ValueError):  # a NUL byte, a name too long
        return False


# -- the work -----------------------------------------------------------------------------


def on_terminal(stream: Any) -> bool:
    """Whether ``stream`` is a terminal: progress is shown there only, never in a file, a
    pipe or a captured stream (a log or a script reads the result lines alone)."""
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError, OSError):  # no isatty, or a closed stream
        return False


@contextlib.contextmanager
def progress(what: str, stream: TextIO) -> Iterator[None]:
    """Report on ``stream`` when the block takes more than PROGRESS_DELAY seconds, if
    ``stream`` is a terminal (:func:`on_terminal`); elsewhere nothing is printed."""
    if not on_terminal(stream):
        yield
        return
    start = time.perf_counter()
    shown = threading.Event()

    def announce() -> None:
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
            seconds = time.perf_counter() - start
            print(f"gasing: {one_line(what, 200)}: done in {seconds:.1f} s", file=stream, flush=True)


def analyze(target: Target, numeric: bool, stderr: TextIO) -> Analysis:
    """The analysis of ``target`` (:func:`gasing.analyze`), with progress on ``stderr`` and
    errors worded for the target."""
    from .. import analyze as analyze_mechanism

    with target.explained(), progress(f"deriving {target.mechanism.name}", stderr):
        return analyze_mechanism(target.mechanism, numeric=numeric)
