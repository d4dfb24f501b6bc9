"""The names and descriptions of the bundled mechanisms, as data.

``gasing list`` prints them without building a mechanism or importing sympy: the
mechanisms built in Python (:mod:`gasing.models`) are listed here, and every spec file
shipped in ``gasing/specs`` is read with :mod:`tomllib` for its ``name`` and
``description``. A test checks this list against :data:`gasing.models.BUNDLED`
(update :data:`BUILT_IN` when a Python-built model is added or redescribed).
"""

from __future__ import annotations

import os
import tomllib

__all__ = ["BUILT_IN", "bundled"]

#: (name, description) of the mechanisms built in gasing/models.py, in its order.
BUILT_IN = (
    ("four_bar", "Four-bar linkage as a 1-dof planar parallel manipulator (Tanev 2008, Sec. 3.1)"),
    ("rrprr_3sps", "5-dof parallel manipulator, one RRPRR leg and three SPS legs (Tanev 2008, Sec. 3.2)"),
    ("three_rps", "3-RPS parallel manipulator (3 dof: 2 rotations and a translation), P joints driven (Lee & Shah 1988)"),
)


def bundled() -> list[tuple[str, str]]:
    """``[(name, description)]``: the Python-built mechanisms, then the bundled spec files
    (sorted by file name)."""
    out = list(BUILT_IN)
    specs = os.path.join(os.path.dirname(__file__), "specs")
    names = sorted(f for f in os.listdir(specs) if f.endswith(".toml")) if os.path.isdir(specs) else []
    for name in names:
        with open(os.path.join(specs, name), "rb") as f:
            data = tomllib.load(f)
        out.append((name[: -len(".toml")], str(data.get("description", ""))))  # the name `derive` takes
    return out
