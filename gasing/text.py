"""Text for people: error messages and small HTML tables (the lowest layer, no imports of gasing).

* :func:`shorten` — a long argument cut to a bounded length for an error message;
* :func:`printable` and :func:`one_line` — text a terminal shows as it is (no line ends,
  no escape sequences);
* :func:`describe` — how an unexpected argument is named in a message;
* :func:`html_table` and :func:`html_math` — the tables of the results' ``_repr_html_``.

The escaping of *generated code* (Python, C, LaTeX, Octave) is :mod:`gasing.export.escape`.

>>> shorten("x" * 300, 40)
'xxxxxxxxxxxxxx...[276 more]...xxxxxxxxxx'
>>> describe("four bar")
"the string 'four bar'"
>>> html_table([["a", "1"]], header=["name", "value"])
'<table><tr><th>name</th><th>value</th></tr><tr><td>a</td><td>1</td></tr></table>'
"""

from __future__ import annotations

import html
from collections.abc import Callable, Iterable

__all__ = [
    "MAX_ARGUMENT",
    "CELL",
    "shorten",
    "escape_char",
    "printable",
    "one_line",
    "describe",
    "html_row",
    "html_table",
    "html_math",
]

#: Longest echo of an argument in a message (characters).
MAX_ARGUMENT = 200


def shorten(text: object, limit: int = MAX_ARGUMENT) -> str:
    """``text`` if at most ``limit`` characters, else its start and end around the count
    of characters left out (the result has at most ``limit`` characters)."""
    text = str(text)
    if len(text) <= limit:
        return text
    tail = max(limit // 4, 1)
    note = f"...[{len(text)} more]..."  # at least as long as the note written
    head = max(limit - tail - len(note), 1)
    return text[:head] + f"...[{len(text) - head - tail} more]..." + text[-tail:]


def escape_char(ch: str) -> str:
    """One character as a Python escape: ``\\xNN``, ``\\uNNNN`` or ``\\UNNNNNNNN``."""
    code = ord(ch)
    if code < 0x100:
        return f"\\x{code:02x}"
    if code < 0x10000:
        return f"\\u{code:04x}"
    return f"\\U{code:08x}"


def printable(text: object) -> str:
    """Text with every non-printable character (line ends, terminal escapes) written
    ``\\xNN`` / ``\\uNNNN``: one line, nothing a terminal acts on."""
    return "".join(ch if ch.isprintable() else escape_char(ch) for ch in str(text))


def one_line(text: object, limit: int | None = None) -> str:
    """Text for one line of a terminal: whitespace runs become one space, other
    non-printable characters (terminal escape sequences) are written ``\\xNN``; cut to
    ``limit`` characters if given."""
    joined = " ".join(str(text).split())
    joined = "".join(ch if ch.isprintable() else escape_char(ch) for ch in joined)
    return shorten(joined, limit) if limit else joined


def describe(value: object) -> str:
    """How an unexpected argument is named in a message: short, its type and value."""
    if value is None or isinstance(value, (bool, int, float)):
        return repr(value)
    if isinstance(value, str):
        return f"the string {shorten(repr(value))}"
    return f"a {type(value).__name__}"


# -- HTML ------------------------------------------------------------------------

#: Longest LaTeX of a formula shown in a table cell; longer ones are given by their number of terms.
CELL = 160


def html_row(cells: Iterable[str], header: bool = False) -> str:
    """One table row of cells given as HTML (escape text with :func:`html.escape` first)."""
    tag = "th" if header else "td"
    return "<tr>" + "".join(f"<{tag}>{c}</{tag}>" for c in cells) + "</tr>"


def html_table(rows: Iterable[Iterable[str]], header: Iterable[str] | None = None) -> str:
    """A ``<table>`` of rows of HTML cells, with an optional header row."""
    out = [] if header is None else [html_row(header, header=True)]
    out += [html_row(r) for r in rows]
    return "<table>" + "".join(out) + "</table>"


def html_math(latex: str, terms: Callable[[], int]) -> str:
    """A formula for a table cell: its LaTeX between ``\\(`` and ``\\)`` (for MathJax),
    escaped, or — longer than :data:`CELL` — its number of terms, ``terms()``."""
    if len(latex) > CELL:
        return f"<i>{terms()} terms</i>"
    return html.escape(rf"\({latex}\)")
