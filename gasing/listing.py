"""The names and descriptions of the bundled mechanisms, as data.

``gasing list`` prints them without building a mechanism or importing sympy: the
mechanisms built in Python (:mod:`gasing.models`) are listed here, and every spec file
shipped in ``gasing/specs`` is read with :mod:`tomllib` for its ``name`` and
``description``. A test checks this list against :data:`gasing.models.BUNDLED`
(update :data:`BUILT_IN` when a Python-built model is added or redescribed).
"""

from __future__ import annotations

import tomllib
from importlib import resources

__all__ = ["BUILT_IN", "bundled"]

#: (name, description) of the mechanisms built in gasing/models.py, in its order.
BUILT_IN = (
    ("four_bar", "Four-bar linkage as a 1-dof planar parallel manipulator (Tanev 2008, Sec. 3.1)"),
    ("rrprr_3sps", "5-dof parallel manipulator, one RRPRR leg and three SPS legs (Tanev 2008, Sec. 3.2)"),
    ("three_rps", "3-RPS parallel manipulator (3 dof: 2 rotations and a translation), P joints driven"),
)


def bundled():
    """``[(name, description)]``: the Python-built mechanisms, then the bundled spec files
    (sorted by file name)."""
    out = list(BUILT_IN)
    specs = resources.files(__package__).joinpath("specs")
    if specs.is_dir():
        for entry in sorted(specs.iterdir(), key=lambda e: e.name):
            if entry.name.endswith(".toml"):
                data = tomllib.loads(entry.read_text(encoding="utf-8"))
                out.append((str(data.get("name", entry.name[: -len(".toml")])), str(data.get("description", ""))))
    return out
