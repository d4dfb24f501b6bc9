"""The motor-action tables, computed once with galgebra and shipped as data.

The derivation instantiates the action matrices of the elementary motors
(:func:`gasing.algebra.pga.rotation_action`, :func:`~gasing.algebra.pga.translation_action`)
as term lists — ``[(exponents, coefficient)]`` per matrix entry over the generic symbols.
Building them with galgebra takes about half a second, on every first derivation in a
process; the tables are constant, so they are computed here at development time and
written to :mod:`gasing.algebra._motor_tables` as Python literals. A test checks the
shipped tables equal what galgebra computes.

Regenerate (after a change of the conventions in :mod:`gasing.algebra.pga`) with::

    python -m gasing.algebra.tables            # rewrite gasing/algebra/_motor_tables.py
    python -m gasing.algebra.tables --check    # exit 1 if it is stale
"""

from __future__ import annotations

import functools
import sys
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import sympy as sp

from . import pga

__all__ = ["compute", "generic_terms", "render", "PATH"]

PATH = Path(__file__).with_name("_motor_tables.py")


def compute() -> dict[str, Any]:
    """The tables from galgebra: ``{name: entries}``, each entry a list of
    ``(exponents, (numerator, denominator))``; matrices as rows of entries, the offset as
    one list of entries."""
    rot_syms, rot_line, rot_point = pga.rotation_action()
    tr_syms, tr_line, _, tr_offset = pga.translation_action()

    def entry(e: sp.Expr, syms: tuple[sp.Symbol, ...]) -> list[tuple[tuple[int, ...], tuple[int, int]]]:
        return [(tuple(int(x) for x in m), (int(sp.Rational(c).p), int(sp.Rational(c).q)))
                for m, c in sp.Poly(e, *syms).terms()]

    def matrix(m: sp.Matrix, syms: tuple[sp.Symbol, ...]) -> list[list[list[tuple[tuple[int, ...], tuple[int, int]]]]]:
        return [[entry(m[i, j], syms) for j in range(m.cols)] for i in range(m.rows)]

    return {
        "rot_line": matrix(rot_line, rot_syms),
        "rot_point": matrix(rot_point, rot_syms),
        "tr_line": matrix(tr_line, tr_syms),
        "tr_offset": [entry(tr_offset[i, 0], tr_syms) for i in range(tr_offset.rows)],
    }


def render(tables: dict[str, Any]) -> str:
    """The text of :mod:`gasing.algebra._motor_tables` (deterministic)."""
    lines = [
        '"""Motor-action tables computed with galgebra by gasing.algebra.tables. Do not edit:',
        'regenerate with `python -m gasing.algebra.tables`.',
        "",
        "rot_*: symbols (n1, n2, n3, c, s); tr_*: symbols (a1, a2, a3). Each entry is a list of",
        "(exponents, (numerator, denominator)).",
        '"""',
        "",
        "# fmt: off",
    ]
    for name in ("rot_line", "rot_point", "tr_line", "tr_offset"):
        lines.append(f"{name.upper()} = {tables[name]!r}")
    return "\n".join(lines) + "\n"


@functools.cache
def generic_terms() -> dict[str, Any]:
    """The shipped tables with sympy coefficients, as ``sp.Poly(...).terms()`` gives them."""
    from . import _motor_tables as t  # the data, read on the first derivation (not at import)

    def entry(terms: Sequence[tuple[tuple[int, ...], tuple[int, int]]]) -> list[tuple[tuple[int, ...], sp.Rational]]:
        return [(monom, sp.Rational(p, q)) for monom, (p, q) in terms]

    return {
        "rot_line": [[entry(e) for e in row] for row in t.ROT_LINE],
        "rot_point": [[entry(e) for e in row] for row in t.ROT_POINT],
        "tr_line": [[entry(e) for e in row] for row in t.TR_LINE],
        "tr_offset": [entry(e) for e in t.TR_OFFSET],
    }


def main(argv: list[str] | None = None) -> int:
    """Rewrite the shipped tables, or with ``--check`` say whether they are stale (exit 1)."""
    argv = sys.argv[1:] if argv is None else argv
    text = render(compute())
    if "--check" in argv:
        stale = not PATH.exists() or PATH.read_text(encoding="utf-8") != text
        print(f"{PATH.name}: {'stale' if stale else 'up to date'}")
        return 1 if stale else 0
    PATH.write_text(text, encoding="utf-8", newline="\n")
    print(f"wrote {PATH}")
    return 0


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
