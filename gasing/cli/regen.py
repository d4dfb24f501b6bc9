"""Regenerate the derived files of a directory of spec files.

For every ``NAME.toml`` in the directory, ``NAME.py`` (numpy module), ``NAME.h`` (C99
header), ``NAME.m`` (MATLAB/Octave) and ``NAME.tex`` (standalone LaTeX) are written beside it, each with a header
naming gasing's version, the spec and this command. The output depends on nothing but the
specs and gasing (gasing prints its own expressions: not sympy's printers or version): a test
regenerates ``derivations/`` into a temporary directory and compares the bytes. It is a
command over the :class:`~gasing.analysis.Analysis` façade, so it lives with the command line.

Usage::

    python -m gasing.cli.regen derivations           # rewrite derivations/*.py, .h, .tex
    python -m gasing.cli.regen derivations --check   # exit 1 if any file would change
    python -m gasing.cli.regen derivations --out /tmp/derived

A spec that cannot be read, or a directory that cannot be, is one line on stderr and exit
status 2 (no traceback); ``--check`` exits 1 when a derived file is stale.
"""

from __future__ import annotations

import argparse
import os
import sys
from collections.abc import Callable
from pathlib import Path

from ..analysis import analyze
from ..errors import GasingError
from ..export import codegen, latex, octave
from ..mechanism.spec import read_spec
from ..text import one_line

__all__ = ["COMMAND", "SUFFIXES", "derived_files", "regenerate", "stale", "main"]

COMMAND = "python -m gasing.cli.regen derivations"

#: The suffixes of the derived files (a spec's ``NAME.toml`` gives ``NAME`` + each).
SUFFIXES = (".py", ".h", ".m", ".tex")

#: Exit status of a spec or directory that cannot be read.
ERROR_STATUS = 2

_Path = str | os.PathLike[str]


def derived_files(spec_path: _Path, label: str | None = None) -> dict[str, str]:
    """``{file name: text}`` of the files derived from one spec.

    ``label`` names the spec in the headers (default: ``<directory>/<file>``), so that
    the text does not depend on where the directory is.
    """
    spec_path = Path(spec_path)
    label = label or f"{spec_path.parent.name}/{spec_path.name}"
    spec = read_spec(spec_path)
    analysis = analyze(spec.mechanism)
    program = codegen.plan(analysis)
    stem = spec_path.stem
    return {
        f"{stem}.py": codegen.python_source(program, label, COMMAND),
        f"{stem}.h": codegen.c_source(program, label, COMMAND),
        f"{stem}.m": octave.octave_source(program, label, COMMAND),
        f"{stem}.tex": latex.document(analysis, codegen.header_lines(label, COMMAND)),
    }


def regenerate(spec_dir: _Path, out_dir: _Path | None = None, log: Callable[[str], object] | None = None) -> list[Path]:
    """Write the derived files of every spec in ``spec_dir`` to ``out_dir`` (default: the
    same directory); returns the paths written, in order."""
    spec_dir = Path(spec_dir)
    out_dir = Path(out_dir) if out_dir is not None else spec_dir
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for spec_path in _specs(spec_dir):
        if log:
            log(f"deriving {spec_path.name}")
        for name, text in derived_files(spec_path).items():
            codegen.write(out_dir / name, text)
            written.append(out_dir / name)
    return written


def stale(spec_dir: _Path) -> list[Path]:
    """The derived files in ``spec_dir`` that differ from a regeneration (or are missing)."""
    spec_dir = Path(spec_dir)
    out = []
    for spec_path in _specs(spec_dir):
        for name, text in derived_files(spec_path).items():
            path = spec_dir / name
            if not path.exists() or path.read_bytes() != text.encode("utf-8"):
                out.append(path)
    return out


def _specs(spec_dir: _Path) -> list[Path]:
    """The spec files of a directory, sorted (an error if it is not a directory)."""
    spec_dir = Path(spec_dir)
    if not spec_dir.is_dir():
        raise NotADirectoryError(2, "no such directory", str(spec_dir))
    return sorted(spec_dir.glob("*.toml"))


def _message(error: BaseException) -> str:
    """One line naming what went wrong and where."""
    if isinstance(error, OSError) and error.filename and error.strerror:
        return one_line(f"{error.filename}: {error.strerror}")
    return one_line(str(error))


def _run(args: argparse.Namespace) -> int:
    """Check or regenerate as the parsed arguments say; the exit status."""
    _specs(args.spec_dir)
    if args.check:
        bad = stale(args.spec_dir)
        for path in bad:
            print(f"stale: {path}", file=sys.stderr)
        return 1 if bad else 0
    for path in regenerate(args.spec_dir, args.out, log=lambda m: print(m, file=sys.stderr)):
        print(path)
    return 0


def main(argv: list[str] | None = None) -> int:
    """The command line: the exit status (0 done, 1 stale with ``--check``, 2 bad input)."""
    parser = argparse.ArgumentParser(prog="python -m gasing.cli.regen", description=__doc__.split("\n\n")[0])
    parser.add_argument("spec_dir", nargs="?", default="derivations", help="directory of *.toml specs")
    parser.add_argument("--out", help="write here instead of beside the specs")
    parser.add_argument("--check", action="store_true", help="write nothing; exit 1 if a derived file is stale")
    args = parser.parse_args(argv)
    try:
        return _run(args)
    except (GasingError, OSError) as e:
        print(f"{parser.prog}: error: {_message(e)}", file=sys.stderr)
        return ERROR_STATUS


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
