"""External tools some tests need (pdflatex, octave-cli, a C compiler).

On a user's machine a missing tool skips the test, so the README's quick start passes
everywhere; in CI (``CI=true``, where ``.ci/run`` installs the tools) it fails, so a
missing install step can never pass as green.
"""

import os
import shutil

import pytest

__all__ = ["in_ci", "require_tool"]


def in_ci():
    return os.environ.get("CI", "").strip().lower() in ("1", "true", "yes")


def require_tool(name, why=""):
    """The path of ``name`` on PATH; skip the test without it (fail in CI)."""
    path = shutil.which(name)
    if path is None:
        message = f"{name} not found{' (' + why + ')' if why else ''}"
        if in_ci():
            pytest.fail(f"{message}: CI=true, so .ci/run must install it")
        pytest.skip(message)
    return path
