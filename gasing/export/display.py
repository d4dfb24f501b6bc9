"""Rich display in Jupyter: HTML tables of results, a small drawing of a mechanism.

``Analysis._repr_html_`` and ``Analysis._repr_png_`` call the functions here; a
:class:`Factor <gasing.singularity.factors.Factor>` and a :class:`~gasing.Twist` render
their own tables (with :mod:`gasing.text`). An analysis is one display: the factored
condition, each factor named, in full and explained (:mod:`gasing.export.factored`), and a
drawing of the mechanism. Formulas are presentation MathML, which a browser reads without
MathJax (GitHub's notebook viewer, a static page); a factor of many terms is folded away in a
``<details>``. Every piece of text from a mechanism (its name, description, factor meanings) is
HTML-escaped. matplotlib is imported only by :func:`drawing_png`, and only when it is installed.

>>> import gasing
>>> html = analysis_html(gasing.analyze(gasing.models.four_bar()), picture=False)
>>> "<math" in html and "\\(" not in html and "design" in html
True
"""

from __future__ import annotations

import base64
import html
import io
import math
import random
import re
from collections.abc import Iterable, Mapping
from typing import TYPE_CHECKING

import numpy as np
import sympy as sp

from ..errors import GasingError
from ..singularity.factors import Factor
from ..singularity.results import Results
from ..singularity.twist import Twist
from ..text import html_row
from . import factored

if TYPE_CHECKING:
    from ..singularity.results import Results

__all__ = ["analysis_html", "factor_html", "factors_html", "product_mathml", "mathml", "twist_html",
           "mechanism_configuration", "drawing_png"]


#: Factors of more terms than this are folded away in a <details> the reader opens.
COLLAPSE_TERMS = 6
#: Factors of more terms than this are not written out (the cell says how to get them).
HTML_TERMS = 400


def mathml(expr: sp.Expr, display: bool = False) -> str:
    """Presentation MathML of an expression: it reads in a browser without MathJax."""
    body = sp.mathml(expr, printer="presentation")
    return f'<math display="{"block" if display else "inline"}">{body}</math>'


def _name_mathml(s: factored.Shown) -> str:
    m = re.fullmatch(r"([gF])(\d+)", s.name)
    if m:
        return f"<msub><mi>{m.group(1)}</mi><mn>{m.group(2)}</mn></msub>"
    if s.inline:
        return sp.mathml(s.expr, printer="presentation")
    return f"<mi>{html.escape(s.name)}</mi>"


def product_mathml(shown: list[factored.Shown]) -> str:
    """The factored condition ``= 0`` as MathML: short factors in full, the others by name."""
    parts, sign = [], ""
    for s in shown:
        if s.kind == "constant":
            if s.original == -1:
                sign = "<mo>-</mo>"
            elif s.original != 1:
                parts.append(sp.mathml(s.original, printer="presentation"))
            continue
        body = _name_mathml(s)
        if s.inline and len(sp.Add.make_args(s.expr)) > 1:
            body = f"<mrow><mo>(</mo>{body}<mo>)</mo></mrow>"
        if s.power > 1:
            body = f"<msup><mrow>{body}</mrow><mn>{s.power}</mn></msup>"
        parts.append(body)
    inner = sign + "<mo>&#x2062;</mo>".join(parts or ["<mn>1</mn>"]) + "<mo>=</mo><mn>0</mn>"
    return f'<math display="block"><mrow>{inner}</mrow></math>'


def _factor_cell(s: factored.Shown) -> str:
    """A factor in full (MathML), folded away beyond :data:`COLLAPSE_TERMS` terms."""
    if s.terms > HTML_TERMS:
        return f"<i>{s.terms} terms</i> (<code>an.factors</code>, or <code>gasing derive --format json</code>)"
    if s.terms <= COLLAPSE_TERMS:
        return mathml(s.expr)
    formula = f"<div style='overflow-x:auto;max-width:60em'>{mathml(s.expr, display=True)}</div>"
    return f"<details><summary>{s.terms} terms</summary>{formula}</details>"


def factors_html(factors: Iterable[Factor], summary: Iterable[tuple[str, str]] = ()) -> str:
    """The factors as a table: name, the factor in full (MathML), power, kind, meaning;
    equal factors in one row, their multiplicities added (:mod:`gasing.export.factored`);
    then the ``summary`` rows (name, HTML), their text across the other columns, so that one
    table's columns line up."""
    rows = []
    for s in factored.shown_factors(factors):
        if s.kind == "constant":
            what, cell = "a number", mathml(s.original)
        else:  # a short factor is its own name: nothing more to write out
            what = "; ".join(factored.meaning_html(m) for m in s.meanings)
            cell = "" if s.inline else _factor_cell(s)
        rows.append(f"<tr><td>{factored.name_html(s) if not s.inline or s.kind == 'constant' else mathml(s.expr)}</td>"
                    f"<td>{cell}</td><td>{s.power}</td><td>{html.escape(', '.join(s.kinds))}</td>"
                    f"<td style='text-align:left'>{what}</td></tr>")
    rows += [f"<tr><td>{name}</td><td colspan='4' style='text-align:left'>{text}</td></tr>" for name, text in summary]
    header = "".join(f"<th>{h}</th>" for h in ("factor", "in full", "power", "kind", "meaning"))
    return f"<table><tr>{header}</tr>{''.join(rows)}</table>"


def factor_html(factor: Factor) -> str:
    """One factor as a table (what ``Factor._repr_html_`` shows)."""
    return factors_html([factor])


def _picture(analysis: Results) -> str:
    """The drawing as an <img> (a data URI), with the configuration it shows; '' without one."""
    config = mechanism_configuration(analysis)
    try:
        png = drawing_png(analysis, config, size=(5.0, 4.0)) if config is not None else None
    except (GasingError, ValueError, ArithmeticError):
        png = None
    if png is None:
        return ""
    where = ", ".join(f"{html.escape(k)} = {_number(v)}" for k, v in config.items()) if config else ""
    data = base64.b64encode(png).decode("ascii")
    return (f"<figure style='margin:0'><img src='data:image/png;base64,{data}' alt='{html.escape(analysis.name)}'>"
            f"<figcaption>at {where}</figcaption></figure>")


def _number(x: float) -> str:
    """A float as a reader wants it: 4 significant digits, noise (|x| < 1e-12) as 0."""
    x = float(x)
    if abs(x) < 1e-12:
        return "0"
    return f"{x:.4g}"


def analysis_html(analysis: Results, picture: bool = True) -> str:
    """The analysis as one HTML display: the mechanism, its variables, the factored
    condition (MathML: it reads without MathJax), each factor named, in full and explained,
    the sizes of the essential, constraint and closure conditions, and a drawing."""
    m = analysis.mechanism
    title = html.escape(m.name) + (f" — {html.escape(m.description)}" if m.description else "")
    variables = ", ".join(html.escape(f"{v.name} ({v.kind})") for v in m.variables)
    if analysis.parameters:
        state = "substituted" if analysis.numeric else "symbolic"
        params = ", ".join(html.escape(f"{p} = {sp.sstr(v)}") for p, v in analysis.parameters.items())
        params = f"<br>parameters ({state}): {params}"
    else:
        params = ""
    constraint = (f"{len(analysis.constraint)} polynomials vanishing together"
                  if analysis.constraint and not analysis.constraint_free else html.escape(analysis.constraint_summary))
    closures = ", ".join(html.escape(label) for label, _ in analysis.closures) or "none"
    if analysis.condition_element is not None:
        summary = [("essential condition", f"{analysis.terms()} terms"),
                   ("constraint singularity (Eq. 22)", constraint), ("loop closures", closures)]
        condition = (f"<p>Singular where the reduced condition, factored, vanishes:</p>"
                     f"{product_mathml(factored.shown_factors(analysis.factors))}"
                     f"{factors_html(analysis.factors, summary)}")
    else:  # redundant actuation: no single condition
        essential = f"none single: {len(analysis.conditions)} polynomials vanish together"
        rows = [html_row(["essential condition", essential]), html_row(["constraint singularity (Eq. 22)", constraint]),
                html_row(["loop closures", closures])]
        condition = ("<p>Redundantly actuated: singular where all of these vanish together:</p><ol>"
                     + "".join(f"<li>{_factor_cell(_plain(c))}</li>" for c in analysis.conditions) + "</ol>"
                     + f"<table>{''.join(rows)}</table>")
    figure = _picture(analysis) if picture else ""
    return f"<div><p><b>{title}</b><br>variables: {variables}{params}</p>{condition}{figure}</div>"


def _plain(expr: sp.Expr) -> factored.Shown:
    return factored.Shown("P", "P", expr, expr, 1, ("condition",), (), False)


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


def working_side(analysis: Results, config: Mapping[str, float]) -> float:
    """How far the platform is on the working side of the base (> 0: above it, along z):
    the mean height of the legs' platform points over that of their base points (0 for a
    planar or spherical mechanism, which has no such side, counts as 1)."""
    if analysis.dimension == 3:
        return 1.0  # no side to be on
    from .plot import joint_points

    pts = joint_points(analysis, config)
    legs = analysis.mechanism.legs
    ends = [[j.name for j in leg.joints if j.name in pts] for leg in legs]
    base = [pts[e[0]][2] for e in ends if e]
    top = [pts[e[-1]][2] for e in ends if len(e) > 1]
    if not base or not top:
        return 1.0
    return float(np.mean(top) - np.mean(base))


def _singular(analysis: Results, config: Mapping[str, float]) -> bool:
    try:
        return bool(analysis.evaluate(config)["singular"])
    except (GasingError, ValueError, ArithmeticError):
        return True


def _projected(analysis: Results, start: Mapping[str, float]) -> dict[str, float] | None:
    """The configuration nearest ``start`` on the loop closures, every variable free: Gauss–
    Newton steps of least norm (numeric Jacobian), angles wrapped to (-π, π]; None if it does
    not reach the closures to :data:`PROJECTED` in :data:`PROJECTION_STEPS` steps."""
    names = [v.name for v in analysis.mechanism.variables]
    f = analysis.lambdify("closure")

    def residual(q: np.ndarray) -> np.ndarray:
        return np.array([float(x) for x in np.ravel(f(*q))])

    q = np.array([start[n] for n in names], dtype=float)
    for _ in range(PROJECTION_STEPS):
        r = residual(q)
        if not np.all(np.isfinite(r)):
            return None
        if np.max(np.abs(r)) < PROJECTED:
            angles = [v.kind == "angle" for v in analysis.mechanism.variables]
            q = np.where(angles, np.angle(np.exp(1j * q)), q)
            return {n: float(x) for n, x in zip(names, q)}
        J = np.empty((len(r), len(q)))
        for i in range(len(q)):
            e = np.zeros(len(q))
            e[i] = 1e-6
            J[:, i] = (residual(q + e) - residual(q - e)) / 2e-6
        q = q - np.linalg.lstsq(J, r, rcond=None)[0]
    return None


#: Steps and residual of :func:`_projected` (the closures' values are O(1) in the lengths).
PROJECTION_STEPS = 60
PROJECTED = 1e-11


def mechanism_configuration(analysis: Results) -> dict[str, float] | None:
    """A configuration to draw a mechanism at: the variables at small angles (then half
    of them, zero, then :data:`TRIES` random ones) and a length of 1.5, those the loop
    closures determine assembled from the others (the last ones, else the first), in the
    assembly nearest the start that is regular and has the platform on the working side of
    the base (:func:`working_side`; planar and spherical mechanisms: regular; any assembly
    if none is). Where no start assembles so (the 4-RRR: its pose chain's angles near 0
    leave the other legs out of reach), the starts are projected onto the closures with every
    variable free (:func:`_projected`). None if the mechanism assembles at none."""
    variables = analysis.mechanism.variables
    names = [v.name for v in variables]
    k = len(analysis.closures)
    starts = [[scale * _ANGLES[i % len(_ANGLES)] for i in range(len(variables))] for scale in (1.0, 0.5, 0.0)]
    rng = random.Random(13)  # then deterministic random angles
    starts += [[rng.uniform(-math.pi, math.pi) for _ in variables] for _ in range(TRIES)]
    fallback = None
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
            found = sorted(found, key=lambda c: sum((c[n] - start[n]) ** 2 for n in free))
            for c in found:
                if working_side(analysis, c) > 0.0 and not _singular(analysis, c):
                    return c
            if found and fallback is None:
                fallback = found[0]
    if fallback is None:
        for angles in starts:
            start = {v.name: a if v.kind == "angle" else _LENGTH for v, a in zip(variables, angles)}
            near = _projected(analysis, start)
            if near is not None and working_side(analysis, near) > 0.0 and not _singular(analysis, near):
                return near
    return fallback


def drawing_png(analysis: Results, config: Mapping[str, float] | None = None,
                size: tuple[float, float] = (4.0, 3.2), dpi: int = 80) -> bytes | None:
    """PNG bytes of the mechanism drawn at ``config`` (default
    :func:`mechanism_configuration`) by :mod:`gasing.export.plot` — planar in the plane,
    spherical in 3-D about its centre, spatial in 3-D — titled with its state and the
    configuration, with a legend; None when matplotlib is not installed or the mechanism
    does not assemble."""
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
    if analysis.mechanism.subspace == "planar":
        ax = fig.add_subplot(1, 1, 1)
        names = [n for n in plot.joint_points(analysis, config) if n != "platform"]
        few = len(names) <= 8 and all(len(n) <= 4 for n in names)  # more, or longer, names cover each other
        plot.draw_planar(analysis, config, ax=ax, forces=False, twist=None, labels=few, legend=False)
    elif analysis.mechanism.subspace == "spherical":
        ax = fig.add_subplot(1, 1, 1, projection="3d")
        plot.draw_spherical(analysis, config, ax=ax, labels=False, legend=False)
    else:
        ax = fig.add_subplot(1, 1, 1, projection="3d")
        plot.draw_spatial(analysis, config, ax=ax, twist=None, labels=False, legend=False)
    ax.title.set_fontsize(8)
    plot.figure_legend(fig, ncol=2, fontsize=7)  # below the drawing: it covers none of it
    out = io.BytesIO()
    fig.savefig(out, format="png", metadata={"Software": None})
    return out.getvalue()
