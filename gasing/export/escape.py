"""Free text and names made safe for every generated format: text is data, never code.

A spec's ``name``, ``description``, closure labels, joint and leg names, a file name or a
command line reach generated files only through these functions:

* :func:`python_docstring` and :func:`python_comment` — text inside a Python module: the
  docstring is a literal that cannot close early (every backslash, every quote that could
  end it and every non-printable character is escaped), a comment cannot end its line nor
  declare an encoding (PEP 263); values (names, labels) go in with :func:`repr` instead;
* :func:`c_comment` — one line of a C block comment: printable ASCII only (anything else
  is written ``<U+XXXX>``), never ``*/``, ``/*``, a trigraph (``??``) or a backslash at the
  end of the line (line splicing);
* :func:`latex_text` and :func:`latex_comment` — text typeset by LaTeX: every character
  TeX treats specially (``\\ { } $ & # ^ _ ~ %``) is escaped, so no control sequence
  (``\\input``, ``\\write18``, ``\\catcode``), no ``^^`` notation and no math mode can come
  from the text;
* :func:`octave_comment` — one line of an Octave/MATLAB ``%`` comment;
* :func:`safe_names` — identifiers renamed deterministically (a trailing ``_``) where they
  collide with a reserved name of the target language: :data:`C_RESERVED` (keywords of C
  and C++, the macros and functions of ``<math.h>`` and the usual standard macros),
  :data:`PYTHON_RESERVED` (keywords and builtins);
* :func:`shorten`, :func:`printable`, :func:`one_line` — message helpers, defined in
  :mod:`gasing.text` (the lowest layer) and kept here for the formats' writers.

>>> import ast
>>> evil = "x" + '"' * 3 + "\\nimport os"
>>> ast.literal_eval(python_docstring(evil)) == evil
True
>>> c_comment("*/ evil(); /*")
'* / evil(); / *'
>>> print(latex_text("\\\\input{x} $"))
\\textbackslash{}input\\{x\\} \\$
>>> safe_names(["NAN", "theta", "NAN_"], C_RESERVED)
{'NAN': 'NAN__', 'theta': 'theta', 'NAN_': 'NAN_'}
"""

from __future__ import annotations

import keyword
import re
from collections.abc import Callable, Collection, Iterable

from ..text import MAX_ARGUMENT, escape_char, one_line, printable, shorten

__all__ = [
    "shorten",
    "one_line",
    "printable",
    "python_docstring",
    "python_comment",
    "c_comment",
    "latex_text",
    "latex_comment",
    "octave_comment",
    "safe_names",
    "C_KEYWORDS",
    "C_LIBRARY",
    "C_RESERVED",
    "PYTHON_RESERVED",
    "MAX_ARGUMENT",
]

# -- Python ----------------------------------------------------------------------


def python_docstring(text: object) -> str:
    """A triple-quoted Python literal whose value is exactly ``text``.

    Kept readable: newlines stay newlines and printable characters stay as they are;
    backslashes, any quote that could close the literal and non-printable characters
    (NUL, carriage returns, bidirectional overrides, lone surrogates) are escaped.
    """
    out = []
    text = str(text)
    for i, ch in enumerate(text):
        if ch == "\\":
            out.append("\\\\")
        elif ch == '"' and (i + 1 == len(text) or text[i + 1] == '"' or (i and text[i - 1] == '"')):
            out.append('\\"')
        elif ch == "\n" or ch.isprintable():
            out.append(ch)
        else:
            out.append(escape_char(ch))
    return '"""' + "".join(out) + '"""'


_CODING = re.compile(r"(coding)([:=])")


def python_comment(text: object) -> str:
    """Text for one ``#`` comment line: no line end, no non-printable character and no
    encoding declaration (``coding:`` or ``coding=`` is written ``coding\\x3a``)."""
    text = "".join(ch if ch.isprintable() else escape_char(ch) for ch in str(text))
    return _CODING.sub(lambda m: m.group(1) + escape_char(m.group(2)), text)


# -- C ---------------------------------------------------------------------------


def _ascii_only(text: object, keep: Callable[[str], bool] = lambda ch: True) -> str:
    return "".join(ch if " " <= ch <= "~" and keep(ch) else f"<U+{ord(ch):04X}>" for ch in str(text))


def _break_pairs(text: str, pairs: Collection[str]) -> str:
    out: list[str] = []
    for ch in text:
        if out and out[-1][-1] + ch in pairs:
            out.append(" ")
        out.append(ch)
    return "".join(out)


def c_comment(text: object) -> str:
    """Text for one line of a C block comment (``/* ... */``).

    Printable ASCII only (anything else is ``<U+XXXX>``), a space between ``*`` and
    ``/`` either way round and between two ``?`` (no comment end, no nested comment, no
    trigraph), and no backslash at the end (no line splicing).
    """
    text = _break_pairs(_ascii_only(text), {"*/", "/*", "??"}).rstrip()
    return text[:-1] + "<U+005C>" if text.endswith("\\") else text


#: Keywords of C99, C11, C23 and C++ (a header may be compiled as either).
C_KEYWORDS = frozenset(
    """auto break case char const continue default do double else enum extern float for goto if inline int
    long register restrict return short signed sizeof static struct switch typedef union unsigned void volatile
    while _Alignas _Alignof _Atomic _Bool _Complex _Generic _Imaginary _Noreturn _Static_assert _Thread_local
    alignas alignof bool constexpr false nullptr static_assert thread_local true typeof typeof_unqual
    and and_eq asm bitand bitor catch char8_t char16_t char32_t class compl concept consteval constinit
    const_cast co_await co_return co_yield decltype delete dynamic_cast explicit export friend mutable
    namespace new noexcept not not_eq operator or or_eq private protected public reflexpr reinterpret_cast
    requires static_cast template this throw try typeid typename using virtual wchar_t xor xor_eq""".split()
)

_MATH_FUNCTIONS = """acos asin atan atan2 cos sin tan acosh asinh atanh cosh sinh tanh exp exp2 expm1 frexp
    ilogb ldexp log log10 log1p log2 logb modf scalbn scalbln cbrt fabs hypot pow sqrt erf erfc lgamma tgamma
    ceil floor nearbyint rint lrint llrint round lround llround trunc fmod remainder remquo copysign nan
    nextafter nexttoward fdim fmax fmin fma""".split()

#: Macros, functions and types of ``<math.h>`` (C99 and the glibc/BSD extensions) and the
#: usual standard macros a program including the header may have defined.
C_LIBRARY = frozenset(
    _MATH_FUNCTIONS
    + [f + suffix for f in _MATH_FUNCTIONS for suffix in ("f", "l")]
    + """HUGE_VAL HUGE_VALF HUGE_VALL INFINITY NAN FP_INFINITE FP_NAN FP_NORMAL FP_SUBNORMAL FP_ZERO
    FP_FAST_FMA FP_FAST_FMAF FP_FAST_FMAL FP_ILOGB0 FP_ILOGBNAN MATH_ERRNO MATH_ERREXCEPT math_errhandling
    fpclassify isfinite isinf isnan isnormal signbit isgreater isgreaterequal isless islessequal
    islessgreater isunordered float_t double_t
    M_E M_LOG2E M_LOG10E M_LN2 M_LN10 M_PI M_PI_2 M_PI_4 M_1_PI M_2_PI M_2_SQRTPI M_SQRT2 M_SQRT1_2
    M_El M_PIl HUGE MAXFLOAT gamma gammaf gammal j0 j1 jn y0 y1 yn j0f j1f jnf y0f y1f ynf j0l j1l jnl y0l
    y1l ynl drem finite significand scalb exp10 pow10 sincos lgamma_r signgam isinff isnanf isinfl isnanl
    matherr exception DOMAIN SING OVERFLOW UNDERFLOW TLOSS PLOSS X_TLOSS FP_INT_UPWARD FP_INT_DOWNWARD
    FP_INT_TOWARDZERO FP_INT_TONEARESTFROMZERO FP_INT_TONEAREST
    NULL EOF errno assert stdin stdout stderr FILE BUFSIZ size_t ptrdiff_t offsetof complex imaginary I
    CHAR_BIT INT_MAX INT_MIN DBL_MAX DBL_MIN DBL_EPSILON FLT_MAX FLT_MIN EXIT_SUCCESS EXIT_FAILURE
    RAND_MAX main""".split()
)

#: Names a C argument must not take (renamed by :func:`safe_names`).
C_RESERVED = C_KEYWORDS | C_LIBRARY

#: The builtins of Python 3.11-3.13 (a fixed list, so that the generated text does not
#: depend on the Python that generates it, nor on whether ``site`` added ``exit``, ``help``...).
PYTHON_BUILTINS = frozenset(
    """ArithmeticError AssertionError AttributeError BaseException BaseExceptionGroup BlockingIOError
    BrokenPipeError BufferError BytesWarning ChildProcessError ConnectionAbortedError ConnectionError
    ConnectionRefusedError ConnectionResetError DeprecationWarning EOFError Ellipsis EncodingWarning
    EnvironmentError Exception ExceptionGroup False FileExistsError FileNotFoundError FloatingPointError
    FutureWarning GeneratorExit IOError ImportError ImportWarning IndentationError IndexError
    InterruptedError IsADirectoryError KeyError KeyboardInterrupt LookupError MemoryError
    ModuleNotFoundError NameError None NotADirectoryError NotImplemented NotImplementedError OSError
    OverflowError PendingDeprecationWarning PermissionError ProcessLookupError PythonFinalizationError
    RecursionError ReferenceError ResourceWarning RuntimeError RuntimeWarning StopAsyncIteration
    StopIteration SyntaxError SyntaxWarning SystemError SystemExit TabError TimeoutError True TypeError
    UnboundLocalError UnicodeDecodeError UnicodeEncodeError UnicodeError UnicodeTranslateError
    UnicodeWarning UserWarning ValueError Warning ZeroDivisionError abs aiter all anext any ascii bin bool
    breakpoint bytearray bytes callable chr classmethod compile complex copyright credits delattr dict dir
    divmod enumerate eval exec exit filter float format frozenset getattr globals hasattr hash help hex id
    input int isinstance issubclass iter len license list locals map max memoryview min next object oct
    open ord pow print property quit range repr reversed round set setattr slice sorted staticmethod str
    sum super tuple type vars zip""".split()
)
#: Python keywords (3.11-3.13, soft ones included) and builtins (renamed by :func:`safe_names`).
PYTHON_RESERVED = frozenset(keyword.kwlist) | frozenset({"match", "case", "type", "_"}) | PYTHON_BUILTINS


def safe_names(names: Iterable[str], reserved: Collection[str], taken: Collection[str] = ()) -> dict[str, str]:
    """``{name: identifier}``: each name itself unless it is in ``reserved`` or ``taken``,
    else the name with ``_`` appended until it is neither reserved nor another name.

    Deterministic (names in the given order) and injective.
    """
    names = list(names)
    used = set(taken) | set(names)
    out = {}
    for n in names:
        new = n
        if new in reserved or new in taken:
            new += "_"
            while new in reserved or new in taken or new in used:
                new += "_"
        used.add(new)
        out[n] = new
    return out


# -- LaTeX -----------------------------------------------------------------------

_TEXT_SPECIALS = {
    "\\": r"\textbackslash{}", "&": r"\&", "%": r"\%", "$": r"\$", "#": r"\#", "_": r"\_",
    "{": r"\{", "}": r"\}", "~": r"\textasciitilde{}", "^": r"\textasciicircum{}",
    "<": r"\textless{}", ">": r"\textgreater{}", "|": r"\textbar{}",
    # the straight quote of the typewriter font: \textquotedbl needs T1 fontenc, unavailable in OT1
    '"': r"{\ttfamily\char34}",
}
_TEXT_UNICODE = {
    "λ": r"$\lambda$", "θ": r"$\theta$", "σ": r"$\sigma$", "α": r"$\alpha$", "π": r"$\pi$",
    "φ": r"$\varphi$", "ω": r"$\omega$", "δ": r"$\delta$", "β": r"$\beta$", "γ": r"$\gamma$",
    "¹": r"\textsuperscript{1}", "²": r"\textsuperscript{2}", "³": r"\textsuperscript{3}",
    "⁴": r"\textsuperscript{4}", "ʲ": r"\textsuperscript{j}", "·": r"$\cdot$", "∘": r"$\circ$",
    "∧": r"$\wedge$", "−": "-", "–": "--", "—": "---", "°": r"$^\circ$", "≤": r"$\leq$",
    "≥": r"$\geq$", "×": r"$\times$", "§": r"\S{}", "’": "'", "‘": "`", "“": "``", "”": "''",
}
#: Latin-1 letters LaTeX's default (OT1, utf8) set-up typesets.
_LATIN1 = frozenset(chr(c) for c in range(0xC0, 0x100)) - set("×÷ÐðÞþ")


def latex_text(text: object) -> str:
    """Plain text as LaTeX text mode: the specials escaped, the usual symbols mapped,
    whitespace (newlines, tabs) a single space, any other character ``[U+XXXX]``."""
    out = []
    for ch in " ".join(str(text).split()):
        if ch in _TEXT_SPECIALS:
            out.append(_TEXT_SPECIALS[ch])
        elif ch in _TEXT_UNICODE:
            out.append(_TEXT_UNICODE[ch])
        elif " " <= ch <= "~" or ch in _LATIN1:
            out.append(ch)
        else:
            out.append(f"[U+{ord(ch):04X}]")
    # "--" and "``" ligatures are harmless; a "[" right after \item or \\ is not: keep it text
    return "".join(out).replace("[", "{[}").replace("]", "{]}")


def latex_comment(text: object) -> str:
    """Text for one ``%`` comment line: printable ASCII only (``<U+XXXX>`` otherwise)."""
    return _ascii_only(text)


# -- Octave ----------------------------------------------------------------------


def octave_comment(text: object) -> str:
    """Text for one ``%`` comment line of Octave/MATLAB code: printable ASCII only, no
    block-comment marker (``%{``, ``%}``, ``#{``, ``#}``)."""
    return _break_pairs(_ascii_only(text), {"%{", "%}", "#{", "#}"})
