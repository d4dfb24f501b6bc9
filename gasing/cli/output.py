"""Where a command's result goes: ``-o FILE``, written safely.

* A regular file (or a new one) is replaced whole or not at all: the text goes to a
  temporary file beside it, then is renamed over it (:func:`gasing.export.codegen.write`).
* A symbolic link is written through: the file it points to is replaced, the link stays.
* Anything else that exists — a device (``/dev/null``, ``/dev/full``), a FIFO, a terminal —
  is written to in place, as a shell's ``>`` would: it is never replaced by a regular file.
* ``-o ''`` and ``-o`` naming one of the command's input files (the spec, the waypoints)
  are usage errors: nothing is written.
"""

from __future__ import annotations

import os
import stat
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
    (no space on ``/dev/full``, a missing folder) propagates naming ``path``."""
    check_output(path, inputs)
    data = text.encode("utf-8")
    try:
        real = os.path.realpath(path)  # through symbolic links, to the file itself
        mode = os.stat(real).st_mode
    except FileNotFoundError:
        mode = None
    except ValueError:  # a NUL character
        raise OSError(22, "not a valid file name", shorten(path)) from None
    except OSError as e:  # a loop of links, a folder that cannot be read
        raise OSError(e.errno, e.strerror, shorten(path)) from None
    if mode is not None and stat.S_ISDIR(mode):
        raise OSError(21, "Is a directory", shorten(path))
    if mode is not None and not stat.S_ISREG(mode):  # a device, a FIFO: written in place
        try:
            with open(real, "wb") as f:
                f.write(data)
        except OSError as e:
            raise OSError(e.errno, e.strerror, shorten(path)) from None
        return
    from ..export import codegen

    try:
        codegen.write(real, text)
    except OSError as e:
        raise OSError(e.errno, e.strerror, shorten(path)) from None


def emit(text: str, output: str | None, stdout: TextIO, inputs: Iterable[str | None] = ()) -> None:
    """Write a command's result to the file ``output`` (:func:`write_output`: whole or not at
    all, never over one of the ``inputs``), else to ``stdout``."""
    if output is not None:
        write_output(output, text, inputs)
    else:
        stdout.write(text if text.endswith("\n") else text + "\n")
