"""LaTeX of an analysis: the factored condition, the essential polynomial, the constraints."""

from __future__ import annotations

import sympy as sp

__all__ = ["analysis_latex", "factored_latex"]


def _printer_latex(expr):
    # a fresh call per expression, no global printing state
    return sp.latex(expr, order="lex")


def factored_latex(analysis):
    """``const · f1^m1 · f2^m2 ...`` as one LaTeX product."""
    parts = []
    sign = ""
    for f in analysis.factors:
        body = _printer_latex(f.expr)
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


def analysis_latex(analysis):
    """A LaTeX fragment (an ``align*`` environment) for the analysis' results."""
    lines = [r"\begin{align*}"]
    lines.append(r"\text{reduced condition:}\quad & " + factored_latex(analysis) + r" = 0 \\")
    lines.append(r"\text{singularity:}\quad & " + _printer_latex(analysis.condition) + r" = 0")
    for i, c in enumerate(analysis.constraint):
        lines[-1] += r" \\"
        label = r"\text{constraint singularity:}\quad" if i == 0 else r"\text{and}\quad"
        lines.append(label + " & " + _printer_latex(c) + " = 0")
    lines.append(r"\end{align*}")
    return "\n".join(lines)
