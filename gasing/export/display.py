"""Rich display in Jupyter: HTML tables of results, a small drawing of a mechanism.

``Analysis._repr_html_`` and ``Analysis._repr_png_`` call the functions here; a
:class:`Factor <gasing.singularity.factors.Factor>` and a :class:`~gasing.Twist` render
their own tables (with :mod:`gasing.text`), which :func:`factors_html` and
:func:`twist_html` reuse. Every piece of text from a mechanism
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
from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING

import sympy as sp

from ..errors import GasingError
from ..singularity.factors import Factor
from ..singularity.results import Results
from ..singularity.twist import Twist
from ..text import html_row, html_table

if TYPE_CHECKING:
    from ..singularity.results import Results

__all__ = ["analysis_html", "factor_html", "factors_html", "twist_html", "mechanism_configuration", "drawing_png"]


def factors_html(factors: Iterable[Factor]) -> str:
    """A table of factors: kind, expression, multiplicity, meaning."""
    return html_table([f.html_cells() for f in factors], header=Factor.HTML_HEADER)


def factor_html(factor: Factor) -> str:
    """One factor as a table (what ``Factor._repr_html_`` shows)."""
    return factors_html([factor])


def analysis_html(analysis: Results) -> str:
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
    if analysis.condition_element is not None:
        essential = f"{analysis.terms()} terms"
    else:  # redundant actuation: no single condition
        essential = f"none single: {len(analysis.conditions)} polynomials vanish together"
    summary = [
        html_row(["essential condition", essential]),
        html_row(["constraint singularity (Eq. 22)", f"{len(analysis.constraint)} polynomials vanishing together"
                  if analysis.constraint and not analysis.constraint_free else html.escape(analysis.constraint_summary)]),
        html_row(["loop closures", ", ".join(html.escape(label) for label, _ in analysis.closures) or "none"]),
    ]
    return (
        f"<div><p><b>{title}</b><br>variables: {variables}{params}</p>"
        f"<p>The reduced condition, factored:</p>{factors_html(analysis.factors)}"
        f"<table>{''.join(summary)}</table></div>"
    )


def twist_html(twist: Twist) -> str:
    """The uncontrollable twist as a table (what ``Twist._repr_html_`` shows): kind,
    pitch, axis direction and point, and the wrench the legs do not resist."""
    return twist._repr_html_()


# -- a drawing ----------------------------------------------------------------------------

#: Where :func:`mechanism_configuration` starts: angles, then lengths, in variable order.
_ANGLES = (0.4, -0.3, 0.25, 0.2, -0.2, 0.15, 0.1, -0.1)
_LENGTH = 1.5
#: Random starts tried after those.
TRIES = 8


def mechanism_configuration(analysis: Results) -> dict[str, float] | None:
    """A configuration to draw a mechanism at: the variables at small angles (then half
    of them, zero, then :data:`TRIES` random ones) and a length of 1.5, those the loop closures determine assembled
    from the others (the last ones, else the first); None if it assembles at none."""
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


def drawing_png(analysis: Results, config: Mapping[str, float] | None = None,
                size: tuple[float, float] = (4.0, 3.2), dpi: int = 80) -> bytes | None:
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
