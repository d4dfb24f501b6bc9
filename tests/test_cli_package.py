"""The command line is the top layer: nothing else in gasing imports it, its modules share
only public names, and ``python -m gasing`` is the ``gasing`` command."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import gasing

PACKAGE = Path(gasing.__file__).resolve().parent
CLI = PACKAGE / "cli"


def _imports(path):
    """(module, names) of every import in ``path``, relative ones resolved to absolute names."""
    package = path.relative_to(PACKAGE.parent).with_suffix("").parts[:-1]  # __init__ or not
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, []
        elif isinstance(node, ast.ImportFrom):
            base = list(package[: len(package) - node.level + 1]) if node.level else []
            yield ".".join(base + ([node.module] if node.module else [])), [alias.name for alias in node.names]


def test_nothing_below_the_command_line_imports_it():
    for path in PACKAGE.rglob("*.py"):
        if CLI in path.parents or path.name == "__main__.py":
            continue
        for module, names in _imports(path):
            assert not module.startswith("gasing.cli"), (path, module)
            assert not (module == "gasing" and "cli" in names), (path, module)


def test_the_command_line_modules_import_no_private_names():
    for path in CLI.glob("*.py"):
        for module, names in _imports(path):
            if module.startswith("gasing"):
                private = [n for n in names if n.startswith("_") and n != "__version__"]
                assert not private, (path, module, private)


def test_python_m_gasing_is_the_command():
    done = subprocess.run([sys.executable, "-m", "gasing", "--version"], capture_output=True, text=True)
    assert done.returncode == 0 and done.stdout.startswith(f"gasing {gasing.__version__} ")
    done = subprocess.run([sys.executable, "-m", "gasing", "frobnicate"], capture_output=True, text=True)
    assert done.returncode == 2 and done.stderr.startswith("gasing: error: ") and done.stdout == ""
