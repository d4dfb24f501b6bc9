"""Rich display in Jupyter: HTML tables of results, a small drawing of a mechanism.

The ``_repr_html_`` methods of :class:`~gasing.Analysis`, :class:`Factor
<gasing.singularity.factors.Factor>` and :class:`~gasing.Twist`, and
``Mechanism._repr_png_``, call the functions here. Every piece of text from a mechanism
(its name, description, factor meanings) is HTML-escaped; formulas are LaTeX between
``\\(`` and ``\\)`` for the notebook's MathJax, and a formula too long to read in a table
is given by its number of terms. matplotlib is imported only by :func:`drawing_png`, and
only when it is installed.

>>> import gasing
>>> html = analysis_html(gasing.analyze(gasing.models.four_bar()))
>>> html.count("<tr>") > 4 and "design" in html
True
"""

from __future__ import annotations

import html
import io
import math
import random

import sympy as sp

from ..errors import MechanismError

__all__ = ["analysis_html", "factor_html", "factors_html", "twist_html", "mechanism_configuration", "drawing_png"]

#: Longest LaTeX of a formula shown in a table cell; longer ones are given by their number of terms.
CELL = 160


def _math(expr):
    text = sp.latex(expr)
    if len(text) > CELL:
        return f"<i>{len(sp.Add.make_args(sp.expand(expr)))} terms</i>"
    return html.escape(rf"\({text}\)")


def _row(cells, header=False):
    tag = "th" if header else "td"
    return "<tr>" + "".join(f"<{tag}>{c}</{tag}>" for c in cells) + "</tr>"


def factor_row(factor):
    return _row([
        html.escape(factor.kind), _math(factor.expr), str(factor.multiplicity), html.escape(factor.meaning),
    ])


def factors_html(factors):
    """A table of factors: kind, expression, multiplicity, meaning."""
    rows = [_row(["kind", "factor", "multiplicity", "meaning"], header=True)]
    rows += [factor_row(f) for f in factors]
    return "<table>" + "".join(rows) + "</table>"


def factor_html(factor):
    return factors_html([factor])


def analysis_html(analysis):
    """The analysis as HTML: the mechanism, its variables, the factors of the reduced
    condition, the sizes of the essential, constraint and closure conditions."""
    m = analysis.mechanism
    title = html.escape(m.name) + (f" — {html.escape(m.description)}" if m.description else "")
    variables = ", ".join(html.escape(f"{v.name} ({v.kind})") for v in m.variables)
    if analysis.parameters:
        state = "substituted" if analysis.numeric else "symbolic"
        params = ", ".join(html.escape(f"{p} = {sp.sstr(v)}") for p, v in analysis.parameters.items())
        params = f"<br>parameters ({state}): {params}"
    else:
        params = ""
    try:
        analysis.condition
        essential = f"{analysis.terms()} terms"
    except MechanismError:  # redundant actuation: no single condition
        essential = f"none single: {len(analysis.conditions)} polynomials vanish together"
    summary = [
        _row(["essential condition", essential]),
        _row(["constraint singularity (Eq. 22)", f"{len(analysis.constraint)} polynomials vanishing together"
              if analysis.constraint else "none (no dummy joints)"]),
        _row(["loop closures", ", ".join(html.escape(label) for label, _ in analysis.closures) or "none"]),
    ]
    return (
        f"<div><p><b>{title}</b><br>variables: {variables}{params}</p>"
        f"<p>The reduced condition, factored:</p>{factors_html(analysis.factors)}"
        f"<table>{''.join(summary)}</table></div>"
    )


def _fmt(v):
    return "∞" if math.isinf(v) else f"{v + 0.0:.4g}"


def twist_html(twist):
    """The uncontrollable twist as a table: kind, pitch, axis direction and point, and
    the wrench the legs do not resist."""
    vec = lambda v: "(" + ", ".join(_fmt(x) for x in v) + ")"  # noqa: E731
    rows = [
        _row(["kind", html.escape(twist.kind)]),
        _row(["pitch", _fmt(twist.pitch)]),
        _row(["axis direction", vec(twist.direction)]),
        _row(["axis through", "—" if twist.point is None else vec(twist.point)]),
        _row(["screw (ω; v)", vec(twist.screw)]),
        _row(["wrench not resisted", vec(twist.wrench)]),
    ]
    return "<table>" + "".join(rows) + "</table>"


# -- a drawing ----------------------------------------------------------------------------

#: Where :func:`mechanism_configuration` starts: angles, then lengths, in variable order.
_ANGLES = (0.4, -0.3, 0.25, 0.2, -0.2, 0.15, 0.1, -0.1)
_LENGTH = 1.5
#: Random starts tried after those.
TRIES = 8


def mechanism_configuration(analysis):
    """A configuration to draw a mechanism at: the variables at small angles (then half
    of them, zero, then :data:`TRIES` random ones) and a length of 1.5, those the loop closures determine assembled
    from the others (the last ones, else the first); None if it assembles at none."""
    from ..errors import GasingError

    variables = analysis.mechanism.variables
    names = [v.name for v in variables]
    k = len(analysis.closures)
    starts = [[scale * _ANGLES[i % len(_ANGLES)] for i in range(len(variables))] for scale in (1.0, 0.5, 0.0)]
    rng = random.Random(13)  # then deterministic random angles
    starts += [[rng.uniform(-math.pi, math.pi) for _ in variables] for _ in range(TRIES)]
    for angles in starts:
        start = {v.name: a if v.kind == "angle" else _LENGTH for v, a in zip(variables, angles)}
        if not k:
            return start
        for free in (names[-k:], names[:k]):
            fixed = {n: x for n, x in start.items() if n not in free}
            try:
                found = analysis.assemble(fixed)
            except (GasingError, ValueError, ArithmeticError):
                continue
            if found:
                return min(found, key=lambda c: sum((c[n] - start[n]) ** 2 for n in free))
    return None


def drawing_png(analysis, config=None, size=(4.0, 3.2), dpi=80):
    """PNG bytes of the mechanism drawn at ``config`` (default
    :func:`mechanism_configuration`) by :mod:`gasing.export.plot`; None when matplotlib is
    not installed or the mechanism does not assemble."""
    try:
        import matplotlib
    except ImportError:
        return None
    from matplotlib.figure import Figure

    from . import plot

    config = mechanism_configuration(analysis) if config is None else config
    if config is None:
        return None
    del matplotlib
    fig = Figure(figsize=size, dpi=dpi)
    if analysis.dimension == 3:
        ax = fig.add_subplot(1, 1, 1)
        plot.draw_planar(analysis, config, ax=ax, forces=False, twist=None, labels=True, title=analysis.name)
    else:
        ax = fig.add_subplot(1, 1, 1, projection="3d")
        plot.draw_spatial(analysis, config, ax=ax, twist=None, labels=False, title=analysis.name)
    fig.tight_layout()
    out = io.BytesIO()
    fig.savefig(out, format="png", metadata={"Software": None})
    return out.getvalue()
