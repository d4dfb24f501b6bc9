"""Where a command's result goes: ``-o FILE``, written safely.

The file is written by :func:`gasing.export.codegen.write`, the one home of the policy (and
the API's writer): a regular file is replaced whole or not at all, a symbolic link is written
through, a device or a FIFO is written in place, never replaced by a regular file. This module
adds the command line's own checks: ``-o ''`` and ``-o`` naming one of the command's input
files (the spec, the waypoints) are usage errors, and nothing is written.
"""

from __future__ import annotations

import os
from collections.abc import Iterable
from typing import TextIO

from ..text import shorten
from .common import UsageError

__all__ = ["check_output", "write_output"]


def _same_file(a: str, b: str) -> bool:
    try:
        return os.path.samefile(a, b)
    except (OSError, ValueError):
        return os.path.realpath(a) == os.path.realpath(b)


def check_output(path: str | None, inputs: Iterable[str | None] = ()) -> None:
    """Refuse an ``-o`` that is empty or names an input file (a :class:`UsageError`);
    ``None`` (no ``-o``) passes."""
    if path is None:
        return
    if not path.strip():
        raise UsageError("-o: empty file name (omit -o to write to stdout)")
    for given in inputs:
        if given and given != "-" and _same_file(path, given):
            raise UsageError(f"-o {shorten(path)}: is the input file {shorten(given)}; choose another output file")


def write_output(path: str, text: str, inputs: Iterable[str | None] = ()) -> None:
    """Write ``text`` (UTF-8) to ``path`` as the module docstring says; ``OSError``
    (no space on ``/dev/full``, a missing folder) propagates naming ``path``, shortened."""
    check_output(path, inputs)
    from ..export import codegen  # here, not at the top: `gasing list` and `--help` import no sympy

    try:
        codegen.write(path, text)
    except OSError as e:
        raise OSError(e.errno, e.strerror, shorten(path)) from None


def emit(text: str, output: str | None, stdout: TextIO, inputs: Iterable[str | None] = ()) -> None:
    """Write a command's result to the file ``output`` (:func:`write_output`: whole or not at
    all, never over one of the ``inputs``), else to ``stdout``."""
    if output is not None:
        write_output(output, text, inputs)
    else:
        stdout.write(text if text.endswith("\n") else text + "\n")
