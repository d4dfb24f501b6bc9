"""The paper's notation in LaTeX: joint labels (¹S₂, ¹D₁), vectors on e1..e6, wedges and
blades. Rendering only — every function takes values that were computed elsewhere.

>>> label("1S2"), label("2U.1"), dual_label("1Sd"), dual_label("2U.1")
('{}^{1}S_{2}', '{}^{2}U_{1}', '{}^{1}D_{d}', '{}^{2}D_{U1}')
>>> label("3C.2"), dual_label("3C.2")
('{}^{3}C_{2}', '{}^{3}D_{C2}')
>>> label("1crank"), label("1S\\\\input{x}")
('{}^{1}\\\\mathrm{crank}', '{}^{1}S_{?input?x?}')
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import sympy as sp

from ..mechanism.joints import JOINT_KINDS

if TYPE_CHECKING:
    from ..singularity.factors import Factor

__all__ = [
    "DISPLAY_TERMS",
    "E6",
    "WEDGE",
    "label",
    "dual_label",
    "expression",
    "vector",
    "wedge",
    "blade",
    "join_terms",
    "term",
    "factored",
]

#: A component of a displayed vector longer than this many terms is summarised.
DISPLAY_TERMS = 14

#: The basis of G6 (Eq. 10).
E6 = tuple(f"e_{{{i}}}" for i in range(1, 7))
WEDGE = r" \wedge "


#: Letters the paper writes with a subscript: its screws S (¹S₂) and duals D (¹D₁), and every
#: joint kind's letter (²U₁, ³C₂; :data:`~gasing.mechanism.joints.JOINT_KINDS`).
_PAPER_KINDS = "SD" + "".join(k for k in JOINT_KINDS if k not in "SD")


def _safe(text):
    """A name for math mode: ASCII letters, digits and ``.`` kept, ``_`` escaped,
    anything else (TeX specials, control sequences, unicode) shown as ``?``."""
    out = []
    for ch in text:
        if ch.isascii() and (ch.isalnum() or ch == "."):
            out.append(ch)
        elif ch == "_":
            out.append(r"\_")
        else:
            out.append("?")
    return "".join(out)


def _split(name):
    """(leg digits, kind letter or None, subscript) of a joint name like ``1S2``, ``2U.1``."""
    i = 0
    while i < len(name) and name[i].isascii() and name[i].isdigit():
        i += 1
    leg, rest = name[:i], name[i:]
    if rest[:1] and rest[0] in _PAPER_KINDS:
        kind, sub = (rest.split(".", 1) if "." in rest else (rest[:1], rest[1:]))
        if kind in _PAPER_KINDS:
            return leg, kind, sub
    return leg, None, rest


def label(name: str) -> str:
    """``'1S2'`` -> ``{}^{1}S_{2}``; ``'2U.1'`` -> ``{}^{2}U_{1}``; ``'1Sd'`` -> ``{}^{1}S_{d}``;
    any other name upright: ``'1crank'`` -> ``{}^{1}\\mathrm{crank}``."""
    leg, kind, sub = _split(name)
    if kind is None:
        return f"{{}}^{{{leg}}}\\mathrm{{{_safe(sub)}}}"
    return f"{{}}^{{{leg}}}{kind}_{{{_safe(sub)}}}" if sub else f"{{}}^{{{leg}}}{kind}"


def dual_label(name: str) -> str:
    """The label of the dual of a joint's screw: ``'1S1'`` -> ``{}^{1}D_{1}``,
    ``'1crank'`` -> ``{}^{1}D_{\\mathrm{crank}}``."""
    leg, kind, sub = _split(name)
    if kind is None:
        return f"{{}}^{{{leg}}}D_{{\\mathrm{{{_safe(sub)}}}}}"
    sub = _safe(sub) if kind == "S" else kind + _safe(sub)  # ¹S₁ -> ¹D₁, ²U₁ -> ²D_{U1}
    return f"{{}}^{{{leg}}}D_{{{sub}}}" if sub else f"{{}}^{{{leg}}}D"


def expression(expr: Any) -> str:
    """An expression, or ``⟨n terms⟩`` when it has more than :data:`DISPLAY_TERMS`."""
    expr = sp.sympify(expr)
    n = len(sp.Add.make_args(sp.expand(expr)))
    if n > DISPLAY_TERMS:
        return rf"\langle\text{{{n} terms}}\rangle"
    return sp.latex(expr)


def term(c: Any, unit: str) -> tuple[str, str]:
    """``c unit`` with the sign pulled out: (sign, body)."""
    c = sp.sympify(c)
    sign = "+"
    if c.could_extract_minus_sign():
        sign, c = "-", -c
    if c == 1:
        return sign, unit
    body = expression(c)
    if len(sp.Add.make_args(c)) > 1:
        body = r"\left(" + body + r"\right)"
    return sign, f"{body}\\,{unit}"


def join_terms(terms: Iterable[tuple[str, str]]) -> str:
    """Signed terms joined into a sum (``0`` when there are none)."""
    out = ""
    for sign, body in terms:
        if not out:
            out = ("-" if sign == "-" else "") + body
        else:
            out += f" {sign} {body}"
    return out or "0"


def vector(coeffs: Iterable[Any], basis: Sequence[str] = E6) -> str:
    """``Σ c_i e_i`` for the nonzero coefficients."""
    return join_terms([term(c, e) for c, e in zip(coeffs, basis) if sp.sympify(c) != 0])


def wedge(names: Iterable[str], extra: str = "") -> str:
    """``¹S2 ∧ ¹S4 ∧ ...`` of joint names, with an optional last factor (``e_{126}``)."""
    return WEDGE.join([label(n) for n in names] + ([extra] if extra else []))


def blade(coefficients: Mapping[tuple[int, ...], Any]) -> str:
    """A blade ``{(i, j, ...): c}`` (0-based indices) as ``Σ c e_{ij...}``."""
    return join_terms(
        [term(coefficients[k], "e_{" + "".join(str(i + 1) for i in k) + "}")
         for k in sorted(coefficients) if coefficients[k] != 0]
    )


def factored(factors: Iterable[Factor]) -> str:
    """``const · f1^m1 · f2^m2 ...`` as one LaTeX product, from :class:`Factor` objects."""
    parts = []
    sign = ""
    for f in factors:
        body = sp.latex(f.expr, order="lex")
        if f.kind == "constant":
            if f.expr == -1:
                sign = "-"
            elif f.expr != 1:
                parts.append(body)
            continue
        if len(f.expr.args) > 1 and not isinstance(f.expr, sp.Symbol) and not f.expr.is_Pow:
            body = r"\left(" + body + r"\right)"
        if f.multiplicity > 1:
            body = body + "^{" + str(f.multiplicity) + "}"
        parts.append(body)
    return sign + (r" \, ".join(parts) if parts else "1")
