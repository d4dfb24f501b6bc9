"""Free text (a mechanism's name, description, labels, factor meanings) made safe for
the comments of generated code.

Text from a spec file is never pasted into generated code as it is: a newline would end
the comment and start code. Each function returns text that stays a comment.

>>> octave_comment("line one\\nline two %{ x %} y...")
['line one', 'line two % { x % } y...']
"""

from __future__ import annotations

import re

__all__ = ["octave_comment"]

_BLOCK_MARKER = re.compile(r"%([{}])")


def octave_comment(text):
    """The lines of a MATLAB/Octave ``%`` comment saying ``text``: one per line of the
    text (any line break, including a lone carriage return), block-comment markers ``%{``
    and ``%}`` split apart, control characters dropped. ``...`` needs nothing: after
    ``%`` it is plain text."""
    out = []
    for line in re.split(r"\r\n|\r|\n|\u2028|\u2029|\x0b|\x0c|\x85", str(text)):
        line = "".join(ch for ch in line if ch == "\t" or ord(ch) >= 32 and ch != "\x7f")
        out.append(_BLOCK_MARKER.sub(r"% \1", line.replace("\t", " ")).rstrip())
    return out
