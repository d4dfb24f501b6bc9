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
import re
from collections.abc import Callable, Iterable

__all__ = [
    "MAX_ARGUMENT",
    "CELL",
    "COLLAPSE",
    "shorten",
    "escape_char",
    "printable",
    "one_line",
    "describe",
    "html_row",
    "html_table",
    "html_math",
    "html_prose",
    "JOINT_NAME",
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

#: Most terms of a formula written out in a table cell; longer ones are given by their number
#: of terms (and a formula of more than :data:`COLLAPSE` terms is folded away in a ``<details>``).
CELL = 400
#: Formulas of more terms than this are folded away in a ``<details>`` the reader opens.
COLLAPSE = 6


def html_row(cells: Iterable[str], header: bool = False) -> str:
    """One table row of cells given as HTML (escape text with :func:`html.escape` first)."""
    tag = "th" if header else "td"
    return "<tr>" + "".join(f"<{tag}>{c}</{tag}>" for c in cells) + "</tr>"


def html_table(rows: Iterable[Iterable[str]], header: Iterable[str] | None = None) -> str:
    """A ``<table>`` of rows of HTML cells, with an optional header row."""
    out = [] if header is None else [html_row(header, header=True)]
    out += [html_row(r) for r in rows]
    return "<table>" + "".join(out) + "</table>"


#: A joint's name in prose: leg digits, a kind letter, a subscript (``2S.1``, ``1S2``, ``1R``).
JOINT_NAME = re.compile(r"\b(\d+)([SUPR])(?:\.?(\d+|[a-z]))?\b")


def _joint_html(m: re.Match[str]) -> str:
    sub = m.group(3) or ""
    return f"<sup>{m.group(1)}</sup>{m.group(2)}" + (f"<sub>{html.escape(sub)}</sub>" if sub else "")


def html_prose(text: str) -> str:
    """Free text (a factor's meaning) as HTML: escaped, joint names as the paper writes them.

    >>> html_prose("leg 2 singular (joints 2S.1, 1S2 dependent) & more")
    'leg 2 singular (joints <sup>2</sup>S<sub>1</sub>, <sup>1</sup>S<sub>2</sub> dependent) &amp; more'
    """
    pieces, last = [], 0
    for m in JOINT_NAME.finditer(text):
        pieces.append(html.escape(text[last:m.start()]))
        pieces.append(_joint_html(m))
        last = m.end()
    pieces.append(html.escape(text[last:]))
    return "".join(pieces)


def html_math(mathml: Callable[[], str], terms: int) -> str:
    """A formula for a table cell as presentation MathML (``mathml()``: the content of a
    ``<math>`` element), which a browser reads without MathJax (GitHub's notebook viewer, a
    static page); folded away in a ``<details>`` beyond :data:`COLLAPSE` terms; beyond
    :data:`CELL` terms only its number of terms (``mathml`` is not called).

    >>> html_math(lambda: "<mi>x</mi>", 1)
    '<math display="inline"><mi>x</mi></math>'
    """
    if terms > CELL:
        return f"<i>{terms} terms</i>"
    if terms <= COLLAPSE:
        return f'<math display="inline">{mathml()}</math>'
    formula = f'<div style="overflow-x:auto;max-width:60em"><math display="block">{mathml()}</math></div>'
    return f"<details><summary>{terms} terms</summary>{formula}</details>"
