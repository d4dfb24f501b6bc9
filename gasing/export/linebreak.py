"""Line breaking of long displayed formulas, so that generated LaTeX fits the page.

sympy prints a polynomial of 58 terms as one line of math; LaTeX cannot break a display,
so it runs off the page. :func:`break_lines` splits the LaTeX text of a formula into
lines no wider than a width (estimated from the glyph widths of Computer Modern at
10 pt), at the places a typesetter would: before a binary ``+``/``-``, before ``=``,
after a ``\\quad`` separator, and at the line breaks of a ``gathered`` block. A
``\\left( ... \\right)`` group too wide for one line is opened: its delimiters become
``\\bigl( ... \\bigr)`` (``\\Bigl``/``\\Bigr`` around fractions), which may end and
begin on different lines, and the breaking goes on inside it.

:func:`display` and :func:`block` write the lines as an ``align*`` (a formula that fits
stays an ``equation*``): the first line flush left, the continuation lines indented.
Everything here is a function of the text alone: the output is deterministic.

>>> break_lines("a + b + c", width=30)
['a + b', '{}+ c']
>>> break_lines(r"x = \\left(a + b\\right) e_{1}", width=45)
['x = \\\\bigl(a', '{}+ b\\\\bigr) e_{1}']
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from dataclasses import dataclass, field

__all__ = ["WIDTH", "INDENT", "break_lines", "display", "block", "width"]

#: Usable width of a display in points (A4, 2 cm margins: 483 pt, less room for a tag).
WIDTH = 430.0
#: Indentation of continuation lines (``\qquad``), points.
INDENT = 20.0

# -- widths (Computer Modern, 10 pt; a script is 0.7 of its base) ----------------------

_CHAR = 5.0
_NARROW = {"(": 3.9, ")": 3.9, "[": 2.8, "]": 2.8, ",": 2.8, ".": 2.8, ";": 2.8, "|": 2.8, "'": 2.8, " ": 0.0}
_COMMANDS = {
    "sin": 13.0, "cos": 14.0, "tan": 14.0, "det": 15.0, "sqrt": 8.3, "cdot": 7.8, "wedge": 11.1,
    "circ": 9.4, "times": 12.2, "propto": 13.3, "leq": 13.3, "geq": 13.3, "quad": 10.0, "qquad": 20.0,
    ",": 1.7, ";": 2.8, ":": 2.2, "!": -1.7, "{": 5.0, "}": 5.0, "|": 5.0, "lambda": 5.8, "pi": 5.7,
    "left": 0.0, "right": 0.0, "bigl": 0.0, "bigr": 0.0, "Bigl": 0.0, "Bigr": 0.0, "tag": 0.0,
    "theta": 4.7, "phi": 6.0, "varphi": 6.2, "psi": 6.5, "alpha": 6.4, "beta": 5.7, "gamma": 5.2,
    "delta": 4.5, "epsilon": 4.7, "zeta": 4.4, "eta": 4.9, "kappa": 5.8, "mu": 6.0, "nu": 5.2, "xi": 4.5,
    "rho": 5.2, "sigma": 5.7, "tau": 4.4, "chi": 6.3, "omega": 6.2, "Delta": 8.4, "Phi": 7.3, "Omega": 7.3,
    "langle": 3.9, "rangle": 3.9, "infty": 10.0, "partial": 5.7, "ell": 4.2, "prime": 2.8,
}
_BINARY = {"+": 12.2, "-": 12.2, "=": 13.3}
#: A control sequence: a backslash and a name, or one other character.
_COMMAND = re.compile(r"\\([A-Za-z]+|.)")


def width(text: str, scale: float = 1.0) -> float:
    """Estimated width in points of a LaTeX math text (an upper estimate, not TeX's)."""
    total, i, n = 0.0, 0, len(text)
    while i < n:
        c = text[i]
        if c == "\\":
            m = _COMMAND.match(text, i)
            assert m is not None  # a backslash, then at least the end of the text
            name = m.group(1)
            i += len(m.group(0))
            if name in ("text", "mathrm", "operatorname", "textrm"):
                body, i = _braced(text, i)
                total += scale * _CHAR * len(body)
            elif name == "frac":
                num, i = _braced(text, i)
                den, i = _braced(text, i)
                total += max(width(num, scale), width(den, scale)) + 2.0
            elif name == "tag":
                _, i = _braced(text, i)
            elif name in ("begin", "end"):
                _, i = _braced(text, i)
            else:
                total += scale * _COMMANDS.get(name, _CHAR)
        elif c in "^_":
            i += 1
            if i < n and text[i] == "{":
                body, i = _braced(text, i)
            else:
                body, i = text[i : i + 1], i + 1
            total += width(body, scale * 0.7)
        elif c in "{}":
            i += 1
        elif c in _BINARY:
            total += scale * _BINARY[c]
            i += 1
        elif c == "&":
            i += 1
        else:
            total += scale * _NARROW.get(c, _CHAR)
            i += 1
    return total


def _braced(text: str, i: int) -> tuple[str, int]:
    """The body of the brace group at ``text[i]`` (after spaces) and the index after it."""
    while i < len(text) and text[i] == " ":
        i += 1
    if i >= len(text) or text[i] != "{":
        return text[i : i + 1], i + 1
    depth, j = 0, i
    while j < len(text):
        if text[j] == "\\":
            j += 2
            continue
        if text[j] == "{":
            depth += 1
        elif text[j] == "}":
            depth -= 1
            if depth == 0:
                return text[i + 1 : j], j + 1
        j += 1
    raise ValueError(f"unbalanced braces in {text!r}")


# -- tokens -----------------------------------------------------------------------------


@dataclass
class _Tok:
    kind: str  # "atom", "op" (+ -), "rel" (=, \propto), "sep" (after \quad), "break" (\\), "group"
    text: str = ""
    inner: list[_Tok] = field(default_factory=list)
    open: str = ""
    close: str = ""

    def full(self) -> str:
        if self.kind == "group":
            return self.open + "".join(t.full() for t in self.inner) + self.close
        return self.text


_DELIM = re.compile(r"\\(left|right)\s*(\\\{|\\\}|\\\||\\langle|\\rangle|\\lvert|\\rvert|[()\[\]|.])")
_BREAKING_ENVS = ("gathered", "aligned", "split")


#: Commands whose brace arguments (one, two for a fraction) stay with them in one atom.
_WITH_ARGUMENTS = ("text", "frac", "sqrt", "mathrm", "operatorname")


def _tokens(text: str) -> list[_Tok]:
    """The tokens of a LaTeX math text (groups holding their own tokens)."""
    out: list[_Tok] = []
    i = 0
    while i < len(text):
        i = _read_token(text, i, out)
    return out


def _read_token(text: str, i: int, out: list[_Tok]) -> int:
    """Append the token at ``text[i]`` to ``out`` (or glue it to the last); the index after it."""
    c = text[i]
    if c == "\\":
        return _read_command(text, i, out)
    if c == "{":
        _, j = _braced(text, i)
        out.append(_Tok("atom", text[i:j]))
        return j
    if c in "^_":
        return _read_script(text, i, out)
    if c.isspace():
        _glue(out, c)
    elif c in "+-":
        out.append(_Tok("op", c))
    elif c == "=":
        out.append(_Tok("rel", c))
    else:
        out.append(_Tok("atom", c))
    return i + 1


def _read_script(text: str, i: int, out: list[_Tok]) -> int:
    """A superscript or subscript (braced, a command or one character), glued to the last token."""
    j = i + 1
    if j < len(text) and text[j] == "{":
        _, j = _braced(text, j)
    elif j < len(text) and text[j] == "\\":
        j += len(_COMMAND.match(text, j).group(0))  # type: ignore[union-attr]
    else:
        j += 1
    _glue(out, text[i:j])
    return j


def _read_command(text: str, i: int, out: list[_Tok]) -> int:
    """A control sequence at ``text[i]``: a \\left group, an environment, a line break, a command."""
    m = _DELIM.match(text, i)
    if m and m.group(1) == "left":
        return _read_group(text, i, m, out)
    command = _COMMAND.match(text, i)
    assert command is not None  # a backslash, then at least the end of the text
    name = command.group(1)
    if name == "begin":
        return _read_environment(text, i + len(command.group(0)), i, out)
    if name == "\\":
        out.append(_Tok("break", ""))
        return i + 2
    i += len(command.group(0))
    if name in _WITH_ARGUMENTS:
        j = i
        for _ in range(2 if name == "frac" else 1):
            _, j = _braced(text, j)
        out.append(_Tok("atom", command.group(0) + text[i:j]))
        return j
    if name == "propto":
        out.append(_Tok("rel", command.group(0)))
    elif name in ("quad", "qquad") and out and out[-1].kind == "atom" and out[-1].text.rstrip() in (",", ";"):
        out[-1] = _Tok("atom", out[-1].text + command.group(0))  # a separator: break after it
        out.append(_Tok("sep", ""))
    else:
        out.append(_Tok("atom", command.group(0)))
    return i


def _read_group(text: str, i: int, left: re.Match[str], out: list[_Tok]) -> int:
    """A ``\\left ... \\right`` group, its inside tokenised (it may be opened later)."""
    j = _matching_right(text, i)
    close = _DELIM.match(text, j)
    assert close is not None  # _matching_right found it there
    out.append(_Tok("group", inner=_tokens(text[left.end() : j]), open=left.group(0), close=close.group(0)))
    return close.end()


def _read_environment(text: str, after_begin: int, i: int, out: list[_Tok]) -> int:
    """``\\begin{env} ... \\end{env}``: the lines of a breaking environment become tokens
    (its line breaks break opportunities), any other stays one atom."""
    env, after = _braced(text, after_begin)
    end_tag = rf"\end{{{env}}}"
    end = text.index(end_tag, after)
    if env in _BREAKING_ENVS:
        out += _tokens(text[after:end].replace("&", ""))
    else:
        out.append(_Tok("atom", text[i : end + len(end_tag)]))
    return end + len(end_tag)


def _glue(out: list[_Tok], text: str) -> None:
    """Append text (a script, a space) to the previous token."""
    if out and out[-1].kind == "group":
        out[-1].close += text
    elif out and out[-1].kind in ("atom", "op", "rel"):
        out[-1].text += text
    else:
        out.append(_Tok("atom", text))


def _matching_right(text: str, i: int) -> int:
    depth = 0
    for m in _DELIM.finditer(text, i):
        depth += 1 if m.group(1) == "left" else -1
        if depth == 0:
            return m.start()
    raise ValueError(f"unbalanced \\left/\\right in {text[:60]!r}...")


# -- layout -----------------------------------------------------------------------------


def _opened(group: _Tok) -> list[_Tok]:
    """A group's tokens with breakable delimiters in place of ``\\left``/``\\right``."""
    size = "Big" if "\\frac" in group.full() else "big"
    open_ = re.sub(r"^\\left\s*", rf"\\{size}l", group.open)
    close = re.sub(r"^\\right\s*", rf"\\{size}r", group.close)
    return [_Tok("atom", open_), *group.inner, _Tok("atom", close)]


def _segments(tokens: Sequence[_Tok]) -> list[tuple[list[_Tok], bool]]:
    """Runs of tokens between break opportunities: ``[(tokens, forced)]``."""
    segs: list[tuple[list[_Tok], bool]] = []
    cur: list[_Tok] = []
    forced = False
    prev = None
    named = False  # after a \quad: the name a "name = value" clause starts with stays with its "="
    for t in tokens:
        if t.kind == "break":
            if cur:
                segs.append((cur, forced))
            cur, forced, prev, named = [], True, None, False
            continue
        binary = t.kind == "op" and prev is not None and prev.kind in ("atom", "group")
        if t.kind == "rel" and named:
            named = False
        elif (binary or t.kind == "rel") and cur:
            segs.append((cur, forced))
            cur, forced, named = [], False, False
        if t.kind == "sep":
            if cur:
                segs.append((cur, forced))
            cur, forced, prev, named = [], False, None, True
            continue
        cur.append(t)
        if t.text.strip() or t.kind == "group":
            prev = t
    if cur:
        segs.append((cur, forced))
    return segs


def _text(tokens: Sequence[_Tok]) -> str:
    return "".join(t.full() for t in tokens)


def break_lines(latex: str, width: float = WIDTH, indent: float = INDENT) -> list[str]:
    """The lines of a formula, each at most ``width`` points wide as estimated (the
    continuation lines ``indent`` less); a continuation line starting with a binary
    operator starts with ``{}`` so that TeX spaces it as binary."""
    tokens = _tokens(latex.strip())
    while True:
        groups = [t for seg, _ in _segments(tokens) if _width(seg) > width - indent for t in seg if t.kind == "group"]
        if not groups:
            break  # every segment fits, or a segment too wide has no group left to open
        tokens = _replace(tokens, max(groups, key=lambda g: _width([g])))
    lines: list[list[_Tok]] = []
    cur: list[_Tok] = []
    cur_width = 0.0
    for seg, forced in _segments(tokens):
        w = _width(seg)
        limit = width - (indent if lines else 0.0)
        if cur and (forced or cur_width + w > limit):
            lines.append(cur)
            cur, cur_width = [], 0.0
        cur += seg
        cur_width += w
    if cur:
        lines.append(cur)
    out = []
    for i, line in enumerate(lines):
        text = _text(line).strip()
        if i and line[0].kind in ("op", "rel"):
            text = "{}" + text
        out.append(text)
    return out


def _replace(tokens: Sequence[_Tok], group: _Tok) -> list[_Tok]:
    """``tokens`` with ``group`` (found at any depth of opened groups) opened."""
    out = []
    for t in tokens:
        if t is group:
            out += _opened(t)
        elif t.kind == "group":
            out.append(_Tok("group", inner=_replace(t.inner, group), open=t.open, close=t.close))
        else:
            out.append(t)
    return out


def _width(tokens: Sequence[_Tok]) -> float:
    return width(_text(tokens))


def _join(lines: Sequence[str], tag: str | None = None, first: str = "&") -> list[str]:
    rows = [f"{first}{lines[0]}"] + [rf"&\qquad {line}" for line in lines[1:]]
    if tag is not None:
        rows[-1] += rf" \tag{{{tag}}}"
    return rows


def display(latex: str, tag: str | None = None, width: float = WIDTH) -> str:
    """A displayed formula: an ``equation*`` when it fits on a line, else an ``align*``
    of its lines (``tag`` on the last)."""
    lines = break_lines(latex, width)
    if len(lines) == 1:
        tag_line = [rf"\tag{{{tag}}}"] if tag is not None else []
        return "\n".join([r"\begin{equation*}", latex.strip(), *tag_line, r"\end{equation*}"])
    return "\\begin{align*}\n" + " \\\\\n".join(_join(lines, tag)) + "\n\\end{align*}"


def block(formulas: Sequence[str], width: float = WIDTH) -> str:
    """Several formulas in one ``align*``, one after the other, each broken into lines:
    a compact list of equations (the constraint conditions of Eq. 22)."""
    rows: list[str] = []
    for k, latex in enumerate(formulas):
        lines = _join(break_lines(latex, width))
        if k:
            rows[-1] += r" \\[0.6ex]"
            rows += lines
        else:
            rows = lines
        # rows joined below with \\ between lines of one formula too
    body = []
    for i, row in enumerate(rows):
        end = "" if i == len(rows) - 1 or row.endswith(r"\\[0.6ex]") else r" \\"
        body.append(row + end)
    return "\\begin{align*}\n" + "\n".join(body) + "\n\\end{align*}"
