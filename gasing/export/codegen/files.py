"""Writing generated text to a file, safely: the one home of gasing's file-writing policy.

* A regular file (or a new one) is replaced whole or not at all: the text goes to a
  temporary file beside it, then is renamed over it.
* A symbolic link is written through: the file it points to is written (by the rule above, or
  the next one), the link stays a link. A dangling link creates the file it names.
* Anything else that exists — a device (``/dev/null``, ``/dev/full``), a FIFO, a terminal —
  is written to in place, as a shell's ``>`` would: it is never replaced by a regular file.
* A folder is refused (``IsADirectoryError``).

Every failure is an ``OSError`` naming ``path`` as given. The command line's ``-o``
(:mod:`gasing.cli.output`) adds its usage checks (no empty name, never an input file) and
writes through this function.
"""

from __future__ import annotations

import contextlib
import errno
import os
import stat
import tempfile
from pathlib import Path

__all__ = ["write"]


def _replace_whole(path: Path, data: bytes) -> None:
    """``data`` into the regular (or new) file ``path``: a temporary file beside it, renamed."""
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # as an ordinary new file (mkstemp makes it 0600)
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


def write(path: str | os.PathLike[str], text: str) -> None:
    """Write generated text to ``path`` (UTF-8, ``\\n`` line ends) as the module docstring
    says: whole or not at all over a regular file, through a symbolic link, in place into a
    device or a FIFO."""
    given = os.fspath(path)
    data = text.encode("utf-8")  # before anything is created: an unencodable text writes nothing
    try:
        real = Path(os.path.realpath(given))  # through symbolic links, to the file itself
        try:
            mode: int | None = os.stat(real).st_mode
        except FileNotFoundError:
            mode = None
        if mode is not None and stat.S_ISDIR(mode):
            raise IsADirectoryError(errno.EISDIR, os.strerror(errno.EISDIR))
        if mode is not None and not stat.S_ISREG(mode):  # a device, a FIFO: written in place
            with open(real, "wb") as f:
                f.write(data)
            return
        _replace_whole(real, data)
    except ValueError:  # a NUL character in the name
        raise OSError(errno.EINVAL, "not a valid file name", given) from None
    except OSError as e:  # a loop of links, a missing folder, no space left
        raise OSError(e.errno, e.strerror, given) from None  # the subclass follows errno
