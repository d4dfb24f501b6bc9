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

import sympy as sp

from .. import paper
from ..errors import GasingError
from ..paper import notation
from . import escape, printing

__all__ = ["analysis_latex", "factored_latex", "polynomial_latex", "equations_latex", "document", "text"]

#: Terms of an expanded polynomial per displayed line.
TERMS_PER_LINE = 3

def text(s):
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
    for s in sp.sympify(expr).free_symbols:
        if not _NAME.match(s.name):
            raise GasingError(
                f"name {escape.shorten(repr(s.name))} cannot be printed in LaTeX: "
                "a name is a letter, then letters, digits or _"
            )


def factored_latex(analysis):
    """``const · f1^m1 · f2^m2 ...`` as one LaTeX product."""
    return notation.factored(analysis.factors)


def analysis_latex(analysis):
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


def polynomial_latex(expr, per_line=TERMS_PER_LINE):
    """An expanded polynomial ``= 0`` as a ``multline*``, ``per_line`` terms a line, in
    sympy's lexicographic term order."""
    if printing.ordered_terms(expr) is None:  # not expanded yet
        expr = sp.expand(expr)
    _check_names(expr)
    rows, row = [], []
    for i, body in enumerate(printing.latex_terms(expr)):
        if i and not body.startswith("-"):
            body = "+ " + body
        row.append(body)
        if len(row) == per_line:
            rows.append(" ".join(row))
            row = []
    if row:
        rows.append(" ".join(row))
    rows[-1] += " = 0"
    return "\\begin{multline*}\n" + " \\\\\n".join(rows) + "\n\\end{multline*}"


def _paper_equations(analysis):
    try:
        return paper.equations(analysis)
    except ValueError:  # not a reference mechanism: no paper equations
        return ()


def equations_latex(analysis):
    """The paper's equations as numbered displays (reference mechanisms only), then the
    factored reduced condition, its factors, the expanded essential polynomial and the
    constraint-singularity conditions."""
    out = []
    eqs = _paper_equations(analysis)
    if eqs:
        out.append(r"\section*{The paper's equations, computed by gasing}")
        for eq in eqs:
            out.append(rf"\subsection*{{Eq.~({eq.number}): {text(eq.title)}}}")
            out.append("\\begin{equation*}\n" + eq.latex + f"\n\\tag{{{eq.number}}}\n\\end{{equation*}}")
    out.append(r"\section*{The singularity condition}")
    out.append("The reduced condition (passive joints only), factored:")
    out.append("\\begin{equation*}\n" + factored_latex(analysis) + " = 0\n\\end{equation*}")
    items = []
    for f in analysis.factors:
        power = f"^{{{f.multiplicity}}}" if f.multiplicity > 1 else ""
        expr = _printer_latex(f.expr)
        if len(expr) > 120:
            expr = rf"\text{{({len(sp.Add.make_args(sp.expand(f.expr)))} terms, below)}}"
        items.append(rf"\item ${expr}{power}$ --- {text(f.kind)}: {text(f.meaning)}")
    out.append("\n".join(["\\begin{itemize}", *items, "\\end{itemize}"]))
    if len(analysis.conditions) == 1:
        out.append(f"The essential condition, expanded ({analysis.terms()} terms):")
    else:
        out.append(f"Redundant {text(analysis.redundancy)}: all of these vanish together ({analysis.terms()} terms):")
    out += [polynomial_latex(c) for c in analysis.conditions]
    if analysis.constraint:
        out.append("Constraint singularity (Eq.~(22)): all of")
        out += [polynomial_latex(c) for c in analysis.constraint]
    if analysis.closures:
        out.append("Loop closures:")
        for label, c in analysis.closures:
            out.append(rf"\noindent {text(label)}:")
            out.append(polynomial_latex(c))
    return "\n\n".join(out) + "\n"


def document(analysis, header=()):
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
        r"\usepackage[margin=2cm]{geometry}",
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
