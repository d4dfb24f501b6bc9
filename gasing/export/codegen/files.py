"""Writing generated text to a file, atomically."""

from __future__ import annotations

import contextlib
import errno
import os
import tempfile
from pathlib import Path

__all__ = ["write"]


def write(path: str | os.PathLike[str], text: str) -> None:
    """Write generated text to ``path`` (UTF-8, ``\\n`` line ends), atomically: the file
    appears whole or not at all (a temporary file beside it, then renamed)."""
    path = Path(path)
    data = text.encode("utf-8")  # before anything is created: an unencodable text writes nothing
    try:
        fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    except OSError as e:
        raise OSError(e.errno, e.strerror, str(path)) from None
    except ValueError:  # a NUL character in the name
        raise OSError(errno.EINVAL, "not a valid file name", str(path)) from None
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # as an ordinary new file (mkstemp makes it 0600)
        os.replace(tmp, path)
    except BaseException as e:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        if isinstance(e, OSError):
            raise OSError(e.errno, e.strerror, str(path)) from None
        raise
