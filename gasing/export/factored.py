"""The factored condition as a reader sees it: each factor named, printed once, in full.

Every presentation of a result — the catalogue pages, ``Analysis._repr_html_``, the LaTeX
document, the notebooks — shows the factors of the reduced condition the same way:

* each distinct factor **once**, its multiplicities added up (schoenflies' three legs and
  its essential part that are all d₄ make one row, d₄⁴);
* a **name** for each: the constant, a design factor by itself (``r_p``), ``g₁, g₂, …`` for
  the legs' and the pose's factors, ``F`` (``F₁, F₂``) for the essential ones;
* a **short** factor (one term, or a few characters) is printed inside the product, the
  others by their name there and in full below it;
* sums ``sin a cos b + cos a sin b`` folded into ``sin(a + b)`` (and the three other
  angle-sum identities) where a factor has them — exactly: :func:`fold_trig` expands the
  folded form back and keeps it only if it is the same polynomial;
* the joints a meaning names typeset as the paper does, ``2S.1`` as ¹S₂ → ²S₁
  (:func:`meaning_latex`, :func:`meaning_html`), and "r_p = 0" as math.

Nothing here changes a result: :func:`shown_factors` regroups ``analysis.factors``, and the
product of what it shows is the reduced condition (tests/test_latex.py checks it).

>>> import sympy as sp
>>> a, b, c = sp.symbols("theta2 theta4 d")
>>> fold_trig(c * sp.sin(a) * sp.cos(b) + c * sp.sin(b) * sp.cos(a) + 1)
d*sin(theta2 + theta4) + 1
>>> fold_trig(sp.cos(a) * sp.cos(b) + sp.sin(a) * sp.sin(b))
cos(theta2 - theta4)
"""

from __future__ import annotations

import html
import re
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import sympy as sp

from ..algebra.trigpoly import TrigPoly
from ..paper import notation
from ..singularity.factors import Factor
from ..text import JOINT_NAME, html_prose

__all__ = ["Shown", "fold_trig", "shown_factors", "product_latex", "product_text", "essential_text", "meaning_latex",
           "meaning_html", "meaning_text", "name_html", "subscript_name", "label_latex", "expr_latex", "INLINE_CHARS",
           "MAX_FOLD_TERMS", "shown_key"]

#: A factor of a single term whose text (``cos(theta)``, ``d3*r_b``) is at most this long is
#: printed in the product (the text, not the LaTeX: sympy's ``\cos{\left(\theta \right)}``
#: spends 24 characters on one cosine).
INLINE_CHARS = 24
#: Polynomials with more terms are shown unfolded (folding is quadratic in the terms at worst).
MAX_FOLD_TERMS = 3000

_SUBSCRIPT = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
_SUPERSCRIPT = str.maketrans("0123456789", "⁰¹²³⁴⁵⁶⁷⁸⁹")


# -- folding sin/cos sums ---------------------------------------------------------------------


def _split_term(term):
    """(coefficient, {trig arg: [sin exponent, cos exponent]}, other factors) of a monomial."""
    coeff, rest = term.as_coeff_Mul()
    trig: dict[sp.Expr, list[int]] = {}
    other = []
    for factor in sp.Mul.make_args(rest):
        base, exp = factor.as_base_exp()
        if isinstance(base, (sp.sin, sp.cos)) and exp.is_Integer and exp > 0:
            slot = trig.setdefault(base.args[0], [0, 0])
            slot[0 if isinstance(base, sp.sin) else 1] += int(exp)
        else:
            other.append(factor)
    return coeff, trig, tuple(sorted(other, key=sp.default_sort_key))


def _key(trig, other):
    return (frozenset((k, tuple(v)) for k, v in trig.items() if v != [0, 0]), other)


def _build(coeff, trig, other):
    out = coeff * sp.Mul(*other)
    for arg, (s, c) in trig.items():
        out *= sp.sin(arg) ** s * sp.cos(arg) ** c
    return out


def _fold_once(terms):
    """One pass of pairing; returns the new list of terms and whether any pair folded."""
    parts = [_split_term(t) for t in terms]
    index: dict[object, list[int]] = {}
    for i, (_, trig, other) in enumerate(parts):
        index.setdefault(_key(trig, other), []).append(i)
    used = [False] * len(parts)
    out = []
    changed = False
    for i, (coeff, trig, other) in enumerate(parts):
        if used[i]:
            continue
        done = False
        args = sorted(trig, key=sp.default_sort_key)
        for x in args:
            for y in args:
                if x == y or done:
                    continue
                sx, cx = trig[x]
                sy, cy = trig[y]
                # sin x cos y (+-) cos x sin y = sin(x +- y);  cos x cos y -+ sin x sin y = cos(x +- y)
                if (sx, cx, sy, cy) == (1, 0, 0, 1):
                    swap = {x: [0, 1], y: [1, 0]}
                    make = sp.sin
                elif (sx, cx, sy, cy) == (0, 1, 0, 1) and sp.default_sort_key(x) < sp.default_sort_key(y):
                    swap = {x: [1, 0], y: [1, 0]}
                    make = sp.cos
                else:
                    continue
                partner_trig = {**trig, **swap}
                for j in index.get(_key(partner_trig, other), []):
                    if used[j] or j == i:
                        continue
                    cj = parts[j][0]
                    if make is sp.sin and cj in (coeff, -coeff):
                        arg = x + y if cj == coeff else x - y
                    elif make is sp.cos and cj in (coeff, -coeff):
                        arg = x - y if cj == coeff else x + y
                    else:
                        continue
                    rest = {k: v for k, v in trig.items() if k not in (x, y)}
                    out.append(_build(coeff, rest, other) * make(arg))
                    used[i] = used[j] = done = changed = True
                    break
        if not done:
            used[i] = True
            out.append(_build(coeff, trig, other))
    return out, changed


def fold_trig(expr: sp.Expr) -> sp.Expr:
    """``expr`` with its angle-sum pairs folded (``sin a cos b + cos a sin b`` into
    ``sin(a + b)``, and ``sin(a − b)``, ``cos(a ± b)``), repeatedly, so that three angles
    fold too; exactly the same polynomial (checked here by expanding the result back: if
    that ever differed, ``expr`` is returned as it is)."""
    expr = sp.sympify(expr)
    terms = list(sp.Add.make_args(sp.expand(expr)))
    if len(terms) < 2 or len(terms) > MAX_FOLD_TERMS or not expr.has(sp.sin, sp.cos):
        return expr
    changed, any_change = True, False
    while changed:
        terms, changed = _fold_once(terms)
        any_change |= changed
    if not any_change:
        return expr
    folded = sp.Add(*terms)
    if sp.expand(sp.expand_trig(folded) - expr) != 0:  # never: the identities are exact
        return expr
    return folded


# -- naming and grouping ----------------------------------------------------------------------


@dataclass(frozen=True)
class Shown:
    """One distinct factor as shown: ``name`` (plain text, "g2"; ``name_latex``
    ``g_{2}``), ``expr`` (folded) and the factor's own ``original``, the total ``power``,
    the ``kinds`` and ``meanings`` of the factors it stands for, and whether it is
    ``inline`` (printed inside the product, not by name)."""

    name: str
    name_latex: str
    expr: sp.Expr
    original: sp.Expr
    power: int
    kinds: tuple[str, ...]
    meanings: tuple[str, ...]
    inline: bool

    @property
    def kind(self) -> str:
        return self.kinds[0]

    @property
    def terms(self) -> int:
        if isinstance(self.original, TrigPoly):
            return len(self.original)
        return len(sp.Add.make_args(self.original))


def expr_latex(expr: sp.Expr) -> str:
    """LaTeX of a factor (sympy's, lexicographic order)."""
    return sp.latex(expr, order="lex")


def shown_key(f: Factor) -> sp.Expr | TrigPoly:
    """What :func:`shown_factors` groups a factor by, and what its ``Shown.original`` is: its
    expression, or for a factor of more than :data:`MAX_FOLD_TERMS` terms its exact polynomial
    (its sympy expression is never built: the 6-RUS's essential factor has 328,409 terms)."""
    if f.poly is not None and len(f.poly) > MAX_FOLD_TERMS:
        return f.poly
    return f.expr


def shown_factors(factors: Iterable[Factor]) -> list[Shown]:
    """The factors of a reduced condition, grouped and named (see the module); a factor of more
    than :data:`MAX_FOLD_TERMS` terms is shown by its name only, its ``expr`` and ``original``
    the exact polynomial (a TrigPoly: printed, where at all, from its table)."""
    groups: dict[sp.Expr | TrigPoly, list[Factor]] = {}
    for f in factors:
        groups.setdefault(shown_key(f), []).append(f)
    prepared: list[tuple[Any, list[Factor], str, Any, str, bool]] = []
    for expr, fs in groups.items():
        lead = fs[0].kind
        if isinstance(expr, TrigPoly):
            prepared.append((expr, fs, lead, expr, "", False))
            continue
        folded = fold_trig(expr) if lead != "constant" else expr
        one_term = len(sp.Add.make_args(expr)) == 1
        text = expr_latex(folded) if one_term or lead in ("constant", "design") else ""
        short = lead in ("constant", "design") or (one_term and len(sp.sstr(folded)) <= INLINE_CHARS)
        prepared.append((expr, fs, lead, folded, text, short))
    essential = sum(1 for p in prepared if p[2] == "essential" and not p[5])
    counters = {"g": 0, "F": 0}
    out = []
    for expr, fs, lead, folded, text, short in prepared:
        kinds = tuple(dict.fromkeys(f.kind for f in fs))
        power = sum(f.multiplicity for f in fs)
        meanings = tuple(dict.fromkeys(f.meaning for f in fs))
        if lead == "constant":
            name, name_latex = "constant", text
        elif short:  # named by itself: a design parameter, d4, z
            name, name_latex = sp.sstr(expr), text
        elif lead == "essential":
            counters["F"] += 1
            name = "F" if essential == 1 else f"F{counters['F']}"
            name_latex = "F" if essential == 1 else f"F_{{{counters['F']}}}"
        else:  # leg, parametrisation
            counters["g"] += 1
            name, name_latex = f"g{counters['g']}", f"g_{{{counters['g']}}}"
        out.append(Shown(name, name_latex, folded, expr, power, kinds, meanings, short))
    return out


def name_html(s: Shown) -> str:
    """The name as HTML: ``g<sub>2</sub>``."""
    m = re.fullmatch(r"([gF])(\d+)", s.name)
    if m:
        return f"{m.group(1)}<sub>{m.group(2)}</sub>"
    return html.escape(s.name)


def _power(body: str, power: int) -> str:
    return body if power == 1 else body + "^{" + str(power) + "}"


def product_latex(shown: Sequence[Shown], full: bool = False) -> str:
    """``-\\frac{27}{16} r_p^{3} d_1 g_{1} F`` — the product, short factors in full, the
    others by name (every factor in full with ``full``); a constant ±1 as a sign, other
    constants as numbers."""
    def factor(s: Shown) -> str:
        if not (s.inline or full):
            return _power(s.name_latex, s.power)
        body = expr_latex(s.expr)
        return _power(r"\left(" + body + r"\right)" if _bracketed(s) else body, s.power)

    return _signed_product(shown, expr_latex, factor, r" \, ")


def _bracketed(s: Shown) -> bool:
    """Whether a factor written in full needs parentheses in a product: a sum, or a power of
    anything but a symbol or a function."""
    return len(sp.Add.make_args(s.expr)) > 1 or (s.power > 1 and not (s.expr.is_Symbol or s.expr.is_Function))


def _signed_product(shown: Sequence[Shown], number: Callable[[Any], str], factor: Callable[[Shown], str],
                    separator: str) -> str:
    """The product of the shown factors: a constant ±1 as a sign, other constants by
    ``number``, every other factor by ``factor``; ``1`` when nothing is left."""
    sign, parts = "", []
    for s in shown:
        if s.kind != "constant":
            parts.append(factor(s))
        elif s.original == -1:
            sign = "-"
        elif s.original != 1:
            parts.append(number(s.original))
    return sign + (separator.join(parts) if parts else "1")


def _text_factor(s: Shown, text: Callable[[sp.Expr], str]) -> str:
    if not s.inline:
        return subscript_name(s.name)
    body = text(s.expr)
    return f"({body})" if _bracketed(s) else body


def product_text(shown: Sequence[Shown], text: Callable[[sp.Expr], str] = sp.sstr) -> str:
    """The product as plain text, as :func:`product_latex` writes it: ``-3*sqrt(3)/32 *
    r_p**2 * r_b * d3 * g₁ * g₂ * g₃ * F`` (short factors in full by ``text``, the others
    by their names, subscripted)."""
    return _signed_product(shown, text, lambda s: _text_factor(s, text) + (f"**{s.power}" if s.power > 1 else ""),
                           " * ")


def essential_text(shown: Sequence[Shown], factors: Iterable[Factor],
                   text: Callable[[sp.Expr], str] = sp.sstr) -> str | None:
    """The essential condition as the product of its factors' names (``d4 * F``): the
    essential factors with their own multiplicities (a shown factor may also stand for leg
    factors, whose powers it adds); None if there is no essential factor."""
    by_expr = {s.original: s for s in shown}
    parts = []
    for f in factors:
        if f.kind != "essential":
            continue
        s = by_expr[shown_key(f)]
        parts.append(_text_factor(s, text) + (f"**{f.multiplicity}" if f.multiplicity > 1 else ""))
    return " * ".join(parts) if parts else None


# -- meanings ----------------------------------------------------------------------------------

#: A joint name in a meaning: leg digits, a kind letter, a subscript (``2S.1``, ``1S2``, ``1R``).
_JOINT = JOINT_NAME
#: "r_p = 0", "a - b = 0": the vanishing of a design factor.
_ZERO = re.compile(r"\bwhere (.+?) = 0\b")


def _joint_latex(m: re.Match[str]) -> str:
    return "$" + notation.label(m.group(1) + m.group(2) + (m.group(3) or "")) + "$"


def meaning_latex(meaning: str, text: Callable[[str], str]) -> str:
    """A factor's meaning for LaTeX: prose escaped by ``text``, joint names as ¹S₂ and
    "where x = 0" in math."""
    pieces, last = [], 0
    spans = [(m.start(), m.end(), _joint_latex(m)) for m in _JOINT.finditer(meaning)]
    z = _ZERO.search(meaning)
    if z:
        spans.append((z.start(1), z.end(), "$" + _symbolic_latex(z.group(1)) + " = 0$"))
    for start, end, rendered in sorted(spans):
        if start < last:
            continue
        pieces.append(_text_keeping_spaces(meaning[last:start], text))
        pieces.append(rendered)
        last = end
    pieces.append(_text_keeping_spaces(meaning[last:], text))
    return "".join(pieces)


def _text_keeping_spaces(s: str, text: Callable[[str], str]) -> str:
    core = s.strip()
    if not core:
        return " " if s else ""
    return (" " if s[:1].isspace() else "") + text(core) + (" " if s[-1:].isspace() else "")


def _symbolic_latex(source: str) -> str:
    """A factor's expression as the meaning spells it, in LaTeX (identifiers and + - only:
    nothing is parsed beyond that)."""
    if not re.fullmatch(r"[A-Za-z_][A-Za-z0-9_]*( [-+] [A-Za-z_][A-Za-z0-9_]*)*", source):
        return r"\text{" + source.replace("\\", "") + "}"
    return " ".join(part if part in "+-" else sp.latex(sp.Symbol(part)) for part in source.split(" "))


_DISTANCE = re.compile(r"\|([A-Z][A-Za-z0-9]*) - ([A-Z][A-Za-z0-9]*)\| = ([A-Za-z_][A-Za-z0-9_]*)")


def label_latex(label: str, text: Callable[[str], str]) -> str:
    """A loop closure's label for LaTeX: ``|C - D| = c`` in math, anything else as text."""
    m = _DISTANCE.fullmatch(label)
    if m is None:
        return meaning_latex(label, text)
    return rf"$\lvert {m.group(1)} - {m.group(2)}\rvert = {sp.latex(sp.Symbol(m.group(3)))}$"


def meaning_html(meaning: str) -> str:
    """A factor's meaning as HTML: escaped, joint names as <sup>2</sup>S<sub>1</sub>
    (:func:`gasing.text.html_prose`)."""
    return html_prose(meaning)


def _joint_text(m: re.Match[str]) -> str:
    sub = m.group(3) or ""
    return m.group(1).translate(_SUPERSCRIPT) + m.group(2) + (sub.translate(_SUBSCRIPT) if sub.isdigit() else sub)


def meaning_text(meaning: str) -> str:
    """A factor's meaning as plain text, joint names as the paper writes them: ``2S.1`` ->
    ²S₁, ``1S2`` -> ¹S₂ (a letter subscript, the dummy's ``d``, stays a letter: ¹Sd)."""
    return _JOINT.sub(_joint_text, meaning)


def subscript_name(name: str) -> str:
    """``g2`` -> ``g₂`` (plain text)."""
    m = re.fullmatch(r"([gF])(\d+)", name)
    return m.group(1) + m.group(2).translate(_SUBSCRIPT) if m else name

