"""LaTeX of an analysis: the paper's equations, the factored and the expanded condition.

* :func:`factored_latex` — ``const · f1^m1 · f2^m2 ...`` as one product;
* :func:`analysis_latex` — an ``align*`` of the reduced, the essential and the
  constraint conditions (what :meth:`Analysis.latex` shows);
* :func:`equations_latex` — for a reference mechanism the paper's equations (16)-(22)
  or (23)-(27) as numbered displays (from :func:`gasing.paper.equations`), then the
  expanded polynomial with its factors; for any other mechanism the latter only;
* :func:`document` — the same as a standalone ``article``.

Every expression is printed by a fresh ``sympy.latex`` call; there is no printing state.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from typing import TYPE_CHECKING, Any

import sympy as sp

from .. import paper
from ..algebra.trigpoly import TrigPoly
from ..errors import GasingError
from ..singularity.results import Results, exact_polys
from . import escape, factored, linebreak, printing

if TYPE_CHECKING:
    from ..singularity.results import Results

__all__ = ["analysis_latex", "factored_latex", "polynomial_latex", "equations_latex", "document", "text"]

#: Terms of an expanded polynomial per displayed line (None: as many as fit the width).
TERMS_PER_LINE: int | None = None

#: Polynomials with more terms than this are not printed; the document says where they are.
MAX_TERMS = 400


def text(s: object) -> str:
    """Plain text made safe for LaTeX: every special escaped, the usual symbols mapped,
    nothing TeX could execute (see :func:`gasing.export.escape.latex_text`)."""
    return escape.latex_text(s)


_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")


def _printer_latex(expr):
    # a fresh call per expression, no global printing state; polynomials are printed term
    # by term (the same text as sympy's, without its cost per term)
    _check_names(expr)
    return printing.latex(expr)


def _check_names(expr):
    """sympy prints a symbol's name as it is, so a name must be a plain identifier (what a
    spec file allows)."""
    symbols = ([g.owner for g in expr.gens if not g.is_number] if isinstance(expr, TrigPoly)
               else sp.sympify(expr).free_symbols)
    for s in symbols:
        if not _NAME.match(s.name):
            raise GasingError(
                f"name {escape.shorten(repr(s.name))} cannot be printed in LaTeX: "
                "a name is a letter, then letters, digits or _"
            )


def factored_latex(analysis: Results) -> str:
    """``const · f1^m1 · f2^m2 ...`` as one LaTeX product, every factor in full, equal
    factors collected into one power (:func:`gasing.export.factored.product_latex`)."""
    return factored.product_latex(factored.shown_factors(analysis.factors), full=True)


def analysis_latex(analysis: Results) -> str:
    """A LaTeX fragment (an ``align*`` environment) for the analysis' results."""
    lines = [r"\begin{align*}"]
    lines.append(r"\text{reduced condition:}\quad & " + factored_latex(analysis) + r" = 0 \\")
    for i, c in enumerate(analysis.conditions):  # one, or the minors of redundant actuation
        if i:
            lines[-1] += r" \\"
        label = r"\text{singularity:}\quad" if i == 0 else r"\text{and}\quad"
        lines.append(label + " & " + _printer_latex(c) + " = 0")
    for i, c in enumerate(analysis.constraint):
        lines[-1] += r" \\"
        label = r"\text{constraint singularity:}\quad" if i == 0 else r"\text{and}\quad"
        lines.append(label + " & " + _printer_latex(c) + " = 0")
    lines.append(r"\end{align*}")
    return "\n".join(lines)


def _terms_latex(expr):
    """The LaTeX of each term of an expanded polynomial, signed, in sympy's order."""
    if printing.ordered_terms(expr) is None:  # not expanded yet
        expr = sp.expand(expr)
    _check_names(expr)
    out = []
    for i, body in enumerate(printing.latex_terms(expr)):
        out.append(body if not i or body.startswith("-") else "+ " + body)
    return out


def polynomial_latex(expr: sp.Expr, per_line: int | None = TERMS_PER_LINE) -> str:
    """An expanded polynomial ``= 0`` in sympy's lexicographic term order: a
    ``multline*`` of lines that fit the page (:mod:`gasing.export.linebreak`), or of
    ``per_line`` terms a line; an ``equation*`` if it is one line."""
    terms = _terms_latex(expr)
    if per_line is None:
        rows = linebreak.break_lines(" ".join(terms) + " = 0")
    else:
        rows = [" ".join(terms[i : i + per_line]) for i in range(0, len(terms), per_line)]
        rows[-1] += " = 0"
    if len(rows) == 1:  # one line: a multline* would stretch it over the whole width
        return "\\begin{equation*}\n" + rows[0] + "\n\\end{equation*}"
    if per_line is None:  # the middle lines flush left and indented, not centred
        rows = [rows[0]] + [rf"\shoveleft{{\qquad {row}}}" for row in rows[1:-1]] + [rows[-1]]
    return "\\begin{multline*}\n" + " \\\\\n".join(rows) + "\n\\end{multline*}"


def _exact(analysis: Results, which: str) -> list:
    """The exact TrigPolys of ``which`` (printed from their tables), else the sympy expressions."""
    exact = exact_polys(analysis, which)
    if exact is not None:
        return exact
    return [c for _, c in analysis.closures] if which == "closure" else list(getattr(analysis, which))


def _too_long(expr):
    # the engine's polynomials are expanded already: count first, expand only if short
    if isinstance(expr, TrigPoly):
        return len(expr) > MAX_TERMS
    return len(sp.Add.make_args(expr)) > MAX_TERMS or len(sp.Add.make_args(sp.expand(expr))) > MAX_TERMS


def _elsewhere(analysis: Results, expr: Any, what: str) -> str:
    n = len(expr) if isinstance(expr, TrigPoly) else len(sp.Add.make_args(expr))  # expanded already (see _too_long)
    return (
        rf"{what} has {n} terms, more than {MAX_TERMS}: it is not printed here. "
        # the command on a line of its own: a long mechanism name cannot overfill the line
        rf"\newline\texttt{{gasing derive {text(analysis.name)} --format json}} gives it as text, "
        r"\texttt{--format python}, \texttt{c} or \texttt{octave} as code."
    )


def _paper_equations(analysis):
    try:
        return paper.equations(analysis)
    except ValueError:  # not a reference mechanism: no paper equations
        return ()


def equations_latex(analysis: Results) -> str:
    """The paper's equations as numbered displays (reference mechanisms only), then the
    factored reduced condition, its factors, the expanded essential polynomial and the
    constraint-singularity conditions."""
    out = _paper_section(analysis)
    out.append(r"\section*{The singularity condition}")
    out += _factors_part(analysis) + _conditions_part(analysis) + _constraint_part(analysis)
    out += _closures_part(analysis)
    return "\n\n".join(out) + "\n"


def _paper_section(analysis: Results) -> list[str]:
    """The paper's equations, one subsection each (none for a mechanism not in the paper)."""
    eqs = _paper_equations(analysis)
    if not eqs:
        return []
    out = [r"\section*{The paper's equations, computed by gasing}"]
    for eq in eqs:
        out.append(rf"\subsection*{{Eq.~({eq.number}): {factored.meaning_latex(eq.title, text)}}}")
        out.append(linebreak.display(eq.latex, tag=eq.number))
    return out


def _factors_part(analysis: Results) -> list[str]:
    """The factored reduced condition, each distinct factor named (:mod:`gasing.export.factored`)
    and said once: what it means, and a long one in full under its name (none for a
    redundantly actuated mechanism without a single condition)."""
    if not analysis.factors:
        return []
    shown = factored.shown_factors(analysis.factors)
    paper_polys = _paper_polynomials(analysis)
    items, named = [], []
    for s in shown:
        if s.kind == "constant":
            continue
        power = f", to the power {s.power}" if s.power > 1 else ""
        what = "; ".join(factored.meaning_latex(m, text) for m in s.meanings)
        if s.inline:
            items.append(rf"\item[${s.name_latex}$] ({text(', '.join(s.kinds))}{power}) {what}")
        else:  # a display of its own, at the full width of the page (not indented as a list item)
            named += [rf"\noindent${s.name_latex}$ ({text(', '.join(s.kinds))}{power}): {what}",
                      _named_polynomial(analysis, s, paper_polys)]
    out = [
        "The reduced condition (passive joints only), factored:",
        linebreak.display(factored.product_latex(shown) + " = 0"),
    ]
    if items or named:
        out.append("where")
    if items:
        out.append("\n".join(["\\begin{description}", *items, "\\end{description}"]))
    return out + named


def _same_polynomial(a: sp.Expr, b: sp.Expr) -> bool:
    """a = ±b exactly (both expanded already: cheap)."""
    if len(sp.Add.make_args(a)) != len(sp.Add.make_args(b)):
        return False
    return sp.expand(a - b) == 0 or sp.expand(a + b) == 0


def _paper_polynomials(analysis: Results) -> list[tuple[str, sp.Expr]]:
    """(number, expression) of the paper's equations whose value is one polynomial."""
    out = []
    for eq in _paper_equations(analysis):
        value = eq.value.get("condition") if isinstance(eq.value, dict) else eq.value
        if isinstance(value, sp.Expr):
            out.append((eq.number, value))
    return out


def _named_polynomial(analysis: Results, s: factored.Shown, paper_polys: list[tuple[str, sp.Expr]]) -> str:
    """A named factor in full (``g_{1} = ...``), or where it is printed already / why not."""
    for number, value in paper_polys:
        if _same_polynomial(sp.expand(value), s.original):
            return rf"${s.name_latex}$ is the polynomial of Eq.~({number}) ({s.terms} terms)."
    if s.terms > MAX_TERMS:
        return _elsewhere(analysis, s.original, f"${s.name_latex}$")
    return linebreak.display(f"{s.name_latex} = {factored.expr_latex(s.expr)}")


def _essential_by_name(analysis: Results, condition: sp.Expr) -> str | None:
    """The essential condition as the product of the essential factors' names (``d_{4} F``)
    where it is that product (up to sign); None where it is not, or a factor is not named."""
    if not analysis.factors:
        return None
    shown = {s.original: s for s in factored.shown_factors(analysis.factors)}
    essential = [f for f in analysis.factors if f.kind == "essential"]
    if not essential or all(shown[factored.shown_key(f)].inline for f in essential):
        return None
    if any(isinstance(factored.shown_key(f), TrigPoly) for f in essential):
        # a factor too large for sympy: compared exactly, as polynomials, when it is the only one
        only = essential[0].poly
        if len(essential) > 1 or essential[0].multiplicity != 1 or not isinstance(condition, TrigPoly) \
                or only is None or condition.poly not in (only.poly, -only.poly):
            return None
    else:
        product = sp.Mul(*[f.expr ** f.multiplicity for f in essential])
        if isinstance(condition, TrigPoly) or not _same_polynomial(condition, sp.expand(product)):
            return None
    names = []
    for f in essential:
        s = shown[factored.shown_key(f)]
        base = s.name_latex if not (s.inline and len(sp.Add.make_args(s.expr)) > 1) else rf"\left({s.name_latex}\right)"
        names.append(base + (f"^{{{f.multiplicity}}}" if f.multiplicity > 1 else ""))
    return r" \, ".join(names)


def _conditions_part(analysis: Results) -> list[str]:
    """The essential condition (where it is a named factor printed above: its name), or the
    polynomials of redundant actuation."""
    exact = exact_polys(analysis, "conditions")
    if exact is not None and len(exact) == 1 and len(exact[0]) > factored.MAX_FOLD_TERMS:
        conditions: list[Any] = exact  # compared and counted from its table: no sympy expression of it
    else:
        conditions = list(analysis.conditions)
    if len(conditions) == 1:
        named = _essential_by_name(analysis, conditions[0])
        if named:
            return [rf"The essential condition is ${named} = 0$ ({analysis.terms()} terms, above)."]
        return [
            f"The essential condition, expanded ({analysis.terms()} terms):",
            _elsewhere(analysis, conditions[0], "The essential condition") if _too_long(conditions[0])
            else polynomial_latex(conditions[0]),
        ]
    out = [f"Redundant {text(analysis.redundancy)}: there is no single condition; the mechanism is singular "
           f"where all {len(conditions)} of these polynomials vanish together ({analysis.terms()} terms):"]
    out += _printed_block(conditions)
    return out + [_elsewhere(analysis, c, f"Condition {i + 1}") for i, c in enumerate(conditions) if _too_long(c)]


def _constraint_part(analysis: Results) -> list[str]:
    """The constraint-singularity conditions of Eq. (22), if there are dummy joints; a line
    saying why there are none where they provably never vanish together."""
    constraint = _exact(analysis, "constraint")
    if bool(constraint) == analysis.constraint_free:  # provably none, or Eq. (22) identically zero
        return [f"Constraint singularity (Eq.~(22)): {text(analysis.constraint_summary)}."]
    if not constraint:
        return []
    # the short ones as sympy expressions (folded), the long ones counted from their tables only
    short = [c for c in constraint if not _too_long(c)]
    out = ["Constraint singularity (Eq.~(22)): all of"] + _printed_block(short)
    return out + [_elsewhere(analysis, c, f"Constraint condition {i + 1}") for i, c in enumerate(constraint)
                  if _too_long(c)]


def _printed_block(polynomials: list[Any]) -> list[str]:
    """One block of the polynomials (sympy expressions or TrigPolys, counted from their tables)
    short enough to print, each ``= 0`` (none if none is)."""
    printed = [c for c in polynomials if not _too_long(c)]
    return [linebreak.block([_folded_latex(c) + " = 0" for c in printed])] if printed else []


#: Terms of a polynomial above which its angle sums are not folded (printed term by term).
FOLD_TERMS = 60


def _folded_latex(c: Any) -> str:
    """A polynomial (a sympy expression or a TrigPoly) with its angle sums folded
    (``\\cos(\\theta_2 + \\theta_4)``) where it has any, else term by term as it is (a long
    TrigPoly from its table, without its sympy expression)."""
    if isinstance(c, TrigPoly):
        if len(c) > FOLD_TERMS:
            return " ".join(_terms_latex(c))
        c = c.expr
    folded = factored.fold_trig(c) if len(sp.Add.make_args(c)) <= FOLD_TERMS else c
    if folded is c or folded == c:
        return " ".join(_terms_latex(c))
    _check_names(folded)
    return factored.expr_latex(folded)


def _closures_part(analysis: Results) -> list[str]:
    """The loop closures, each expanded under its label."""
    if not analysis.closures:
        return []
    out = ["Loop closures:"]
    for label, c in analysis.closures:
        out.append(rf"\noindent {factored.label_latex(label, text)}:")
        out.append(_elsewhere(analysis, c, "This closure") if _too_long(c) else polynomial_latex(c))
    return out


def document(analysis: Results, header: Iterable[str] = ()) -> str:
    """A standalone LaTeX document of :func:`equations_latex`; ``header`` lines become
    ``%`` comments at the top (provenance)."""
    m = analysis.mechanism
    variables = ", ".join(f"${_printer_latex(v)}$" for v in analysis.variables)
    if analysis.numeric or not analysis.parameters:
        params = ", ".join(f"${_printer_latex(p)} = {_printer_latex(v)}$" for p, v in analysis.parameters.items())
        params = f"Parameters substituted: {params}." if params else ""
    else:
        params = "Design parameters (symbolic; defaults " + ", ".join(
            f"${_printer_latex(p)} = {_printer_latex(v)}$" for p, v in analysis.parameters.items()
        ) + ")."
    lines = [f"% {escape.latex_comment(line)}" for line in header]
    lines += [
        r"\documentclass{article}",
        r"\usepackage{amsmath,amssymb}",
        r"\usepackage[a4paper,margin=2cm]{geometry}",
        r"\allowdisplaybreaks",
        rf"\title{{Singularity of {text(m.name)}}}",
        r"\author{gasing}",
        r"\date{}",
        r"\begin{document}",
        r"\maketitle",
        "",
        text(m.description) + ("." if m.description and not m.description.endswith(".") else ""),
        f"Configuration variables: {variables}. {params}",
        "",
        equations_latex(analysis).rstrip("\n"),
        "",
        r"\end{document}",
        "",
    ]
    return "\n".join(lines)
