"""The paper's equations (16)-(27), reproduced from gasing's objects.

Each :class:`Equation` carries the paper's formula — built from the legs' joint names —
and the value gasing computed for it. The planar example is done literally in G6, with
the restricting subspace ``e126`` appended to each leg exactly as Eqs. (16)-(17) write it;
the chain of equalities of Eq. (20) is evaluated with galgebra's geometric product.

Two findings are made explicit rather than copied (DESIGN §3: "establish the sign"):

* Eq. (26): with the ordering (¹S1, …, ¹S5, ¹Sd) of Eqs. (23)-(25),
  ``D13d = -λ (¹S2 ^ ¹S4 ^ ¹S5) I6^{-1}`` for the paper's λ = (¹S1·¹D1)(¹Sd·¹Dd):
  ¹Sd·¹Dd = -det(¹S) since ¹Sd is the sixth screw, so λ = -det(¹S)², while the
  wedge of the duals is +det(¹S)² (¹S2 ^ ¹S4 ^ ¹S5) I6^{-1} (:func:`jacobi_sign`).
* Eq. (20): gasing evaluates each member of the chain and reports whether the equalities
  hold as printed (see :func:`four_bar_equations`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import sympy as sp

from .algebra import exterior
from .singularity.legs import jacobi_sign

__all__ = [
    "Equation",
    "equations",
    "four_bar_equations",
    "rrprr_equations",
    "fig1b_configuration",
    "fig2_configuration",
    "fig4_configurations",
]

#: A component of a displayed vector longer than this many terms is summarised.
DISPLAY_TERMS = 14


@dataclass(frozen=True)
class Equation:
    """One of the paper's equations: its number, what it says, and gasing's value."""

    number: str
    title: str
    latex: str
    value: object = field(default=None, compare=False, repr=False)
    holds: bool | None = None

    def _repr_latex_(self):
        return r"$$" + self.latex + r"\tag{" + self.number + "}$$"


# -- LaTeX helpers ------------------------------------------------------------------


def _label(name):
    """``'1S2'`` -> ``{}^{1}S_{2}``; ``'2U.1'`` -> ``{}^{2}U_{1}``; ``'1Sd'`` -> ``{}^{1}S_{d}``."""
    leg = ""
    i = 0
    while i < len(name) and name[i].isdigit():
        leg += name[i]
        i += 1
    rest = name[i:]
    if "." in rest:
        kind, sub = rest.split(".", 1)
    else:
        kind, sub = rest[:1], rest[1:]
    return f"{{}}^{{{leg}}}{kind}_{{{sub}}}" if sub else f"{{}}^{{{leg}}}{kind}"


def _dual_label(name):
    return _label(name).replace("S_", "D_", 1)


def _latex(expr):
    expr = sp.sympify(expr)
    n = len(sp.Add.make_args(sp.expand(expr)))
    if n > DISPLAY_TERMS:
        return rf"\langle\text{{{n} terms}}\rangle"
    return sp.latex(expr)


def _term_latex(c, unit):
    """``c unit`` with the sign pulled out: (sign, body)."""
    c = sp.sympify(c)
    sign = "+"
    if c.could_extract_minus_sign():
        sign, c = "-", -c
    if c == 1:
        return sign, unit
    body = _latex(c)
    if len(sp.Add.make_args(c)) > 1:
        body = r"\left(" + body + r"\right)"
    return sign, f"{body}\\,{unit}"


def _join_terms(terms):
    out = ""
    for sign, body in terms:
        if not out:
            out = ("-" if sign == "-" else "") + body
        else:
            out += f" {sign} {body}"
    return out or "0"


def _vector_latex(coeffs, basis):
    """``Σ c_i e_i`` for nonzero coefficients."""
    return _join_terms([_term_latex(c, e) for c, e in zip(coeffs, basis) if sp.sympify(c) != 0])


def _wedge_latex(names, extra=""):
    return r" \wedge ".join([_label(n) for n in names] + ([extra] if extra else []))


_E6 = tuple(f"e_{{{i}}}" for i in range(1, 7))
_WEDGE = r" \wedge "


# -- planar embedding (Eqs. 16-17) ----------------------------------------------------

_PLANAR = (2, 3, 4)  # V = span(e3, e4, e5)
_RESTRICT = (0, 1, 5)  # e1, e2, e6


def _embed(ring, s):
    zero = ring.zero
    out = [zero] * 6
    for v, i in zip(s, _PLANAR):
        out[i] = v
    return tuple(out)


def _basis6(ring, i):
    return tuple(ring.one if k == i else ring.zero for k in range(6))


def _leg6(ring, leg, planar):
    """A leg's screws in G6, with e1, e2, e6 appended for a planar mechanism (Eq. 16)."""
    screws = [_embed(ring, s) if planar else tuple(s) for s in leg.screws]
    names = list(leg.names)
    if planar:
        screws += [_basis6(ring, i) for i in _RESTRICT]
        names += ["e1", "e2", "e6"]
    return names, screws


def _paper_dual(ring, screws, k):
    """The paper's ``D_k = (S_1 ^ .. ^ S_{k-1} ^ S_{k+1} ^ .. ^ S_6) I6^{-1}`` (Eq. 13)."""
    rest = [s for i, s in enumerate(screws) if i != k]
    return tuple(ring.reduce(x) for x in exterior.cofactor_vector(rest, ring.zero))


def _expr_vec(ring, v):
    return tuple(ring.to_expr(x) for x in v)


def _dot(ring, u, v):
    return ring.reduce(exterior.dot(u, v, ring.zero))


def _blade_expr(ring, blade):
    return {k: ring.to_expr(ring.reduce(v)) for k, v in blade.items() if v}


def _blade_latex(blade):
    return _join_terms(
        [_term_latex(blade[k], "e_{" + "".join(str(i + 1) for i in k) + "}") for k in sorted(blade) if blade[k] != 0]
    )


def equations(analysis):
    """The paper's equations for a reference mechanism, in order.

    ``four_bar`` gives Eqs. (16)-(22), ``rrprr_3sps`` Eqs. (23)-(27).
    """
    name = analysis.mechanism.name
    if name == "four_bar":
        return four_bar_equations(analysis)
    if name == "rrprr_3sps":
        return rrprr_equations(analysis)
    raise ValueError(
        f"the paper's equations are those of four_bar (16-22) and rrprr_3sps (23-27), not {name!r}"
    )


def four_bar_equations(analysis):
    """Eqs. (16)-(22) for the four-bar (Sec. 3.1)."""
    d = analysis.derivation
    ring = d.ring
    leg1, leg2 = d.legs
    n1, s1 = _leg6(ring, leg1, True)
    n2, s2 = _leg6(ring, leg2, True)
    i1 = {n: i for i, n in enumerate(n1)}
    i2 = {n: i for i, n in enumerate(n2)}
    act1 = [n1[i] for i in leg1.actuated]  # ['1S1', '1Sd'] (driven and dummy)
    dummy1 = [n1[i] for i in leg1.indices("dummy")][0]
    driven1 = [n for n in act1 if n != dummy1]
    dummy2 = [n2[i] for i in leg2.indices("dummy")][0]
    driven2 = [n2[i] for i in leg2.indices("active")]
    e126 = "e_{126}"
    eqs = []

    def dual_eq(names, screws, k):
        others = [n for i, n in enumerate(names) if i != k and not n.startswith("e")]
        v = _paper_dual(ring, screws, k)
        tex = rf"{_dual_label(names[k])} = \left({_wedge_latex(others, e126)}\right) I_6^{{-1}} = {_vector_latex(_expr_vec(ring, v), _E6)}"
        return v, tex

    duals1 = {n: dual_eq(n1, s1, i1[n]) for n in act1}
    duals2 = {n: dual_eq(n2, s2, i2[n]) for n in [*driven2, dummy2]}
    eqs.append(
        Equation(
            "16",
            "duals of the driven and dummy joints of leg 1",
            r" ;\quad ".join(duals1[n][1] for n in act1),
            value={n: _expr_vec(ring, duals1[n][0]) for n in act1},
        )
    )
    eqs.append(
        Equation(
            "17",
            "dual of the dummy joint of leg 2",
            duals2[dummy2][1],
            value={dummy2: _expr_vec(ring, duals2[dummy2][0])},
        )
    )
    # Eq. (18): 1D1 ^ 1Dd = c (1S2 ^ e126) I^{-1}, c = 1D1 · 1S1
    blade_duals = {(): ring.one}
    for n in act1:
        blade_duals = exterior.wedge(blade_duals, {(i,): x for i, x in enumerate(duals1[n][0]) if x})
    passive1 = [n1[i] for i in leg1.indices("passive")]
    p_blade = exterior.wedge_vectors([s1[i1[n]] for n in passive1] + [s1[i1[e]] for e in ("e1", "e2", "e6")], ring.zero)
    nonfreedom = exterior.complement(p_blade, 6)
    if driven1:
        first = driven1[0]
        c = _dot(ring, duals1[first][0], s1[i1[first]])
        sigma = jacobi_sign(6, [i1[n] for n in act1])
        det1 = ring.reduce(exterior.det([list(x) for x in s1], ring.zero))
        rhs = {k: ring.reduce(v * c) for k, v in nonfreedom.items()}
        holds = all(ring.reduce(blade_duals.get(k, ring.zero) - rhs.get(k, ring.zero)) == 0 for k in set(blade_duals) | set(rhs))
        tex = (
            rf"{_WEDGE.join(_dual_label(n) for n in act1)} = c\,\left({_wedge_latex(passive1, e126)}\right) I_6^{{-1}}"
            rf" = {_blade_latex(_blade_expr(ring, blade_duals))},\quad c = {_dual_label(first)}\cdot{_label(first)} = {_latex(ring.to_expr(c))}"
        )
        eqs.append(
            Equation(
                "18",
                "blade of non-freedom of leg 1",
                tex,
                value={"blade": _blade_expr(ring, blade_duals), "c": ring.to_expr(c), "det": ring.to_expr(det1), "sigma": sigma},
                holds=holds,
            )
        )
    # Eq. (19): 1D1 ^ 1Dd ^ 2Dd
    all_duals = [duals1[n][0] for n in act1] + [duals2[n][0] for n in [*driven2, dummy2]]
    blade = {(): ring.one}
    for v in all_duals:
        blade = exterior.wedge(blade, {(i,): x for i, x in enumerate(v) if x})
    b19 = _blade_expr(ring, blade)
    names19 = [_dual_label(n) for n in act1] + [_dual_label(n) for n in [*driven2, dummy2]]
    eqs.append(
        Equation(
            "19",
            "condition for singularity",
            r" \wedge ".join(names19) + " = " + _blade_latex(b19) + " = 0",
            value=b19,
        )
    )
    # Eq. (20) with galgebra: the chain of equalities
    chain = _eq20_chain(analysis, duals1, duals2, act1, dummy2, n1, s1, n2, s2, passive1)
    if chain is not None:
        eqs.append(chain)
    # Eq. (21): 2S1 ^ 2S2 ^ 1S2 = 0
    passive2 = [n2[i] for i in leg2.indices("passive")]
    rows = [s2[i2[n]] for n in passive2] + [s1[i1[n]] for n in passive1]
    planar_rows = [[r[i] for i in _PLANAR] for r in rows]
    value21 = ring.reduce(exterior.det(planar_rows, ring.zero))
    eqs.append(
        Equation(
            "21",
            "the singularity condition in the passive joints only (D, C, B collinear)",
            rf"{_wedge_latex(passive2 + passive1)} = {_join_terms([_term_latex(ring.to_expr(value21), 'e_{345}')])} = 0",
            value=ring.to_expr(value21),
        )
    )
    # Eq. (22): 1Dd ^ 2Dd = 0
    b22 = exterior.wedge({(i,): x for i, x in enumerate(duals1[dummy1][0]) if x}, {(i,): x for i, x in enumerate(duals2[dummy2][0]) if x})
    b22 = _blade_expr(ring, b22)
    eqs.append(
        Equation(
            "22",
            "condition for constraint singularity (lines AB and DC coincide)",
            rf"{_dual_label(dummy1)} \wedge {_dual_label(dummy2)} = {_blade_latex(b22)} = 0",
            value=b22,
        )
    )
    return tuple(eqs)


def _eq20_chain(analysis, duals1, duals2, act1, dummy2, n1, s1, n2, s2, passive1):
    """Eq. (20): three members, each evaluated with galgebra's geometric product."""
    from .algebra import g6 as G

    ring = analysis.derivation.ring
    if len(passive1) != 1:
        return None
    first = [n for n in act1 if not n.endswith("d")]
    if not first:
        return None
    first = first[0]
    i1 = {n: i for i, n in enumerate(n1)}
    i2 = {n: i for i, n in enumerate(n2)}
    c = ring.to_expr(_dot(ring, duals1[first][0], s1[i1[first]]))
    vec = lambda s: G.vector(_expr_vec(ring, s))  # noqa: E731
    S12 = vec(s1[i1[passive1[0]]])
    p2 = [n for n in n2 if n in i2 and not n.startswith("e") and n != dummy2]
    S21, S22 = vec(s2[i2[p2[0]]]), vec(s2[i2[p2[1]]])
    e126 = G.restricting_subspace()
    I_inv = G.pseudoscalar_inverse()
    lhs = G.wedge(c * G.dual(G.wedge(S12, e126)), G.dual(G.wedge(S21, S22, e126)))
    middle = -c * (G.wedge(S21, S22, e126, S12) * I_inv * e126 * I_inv)
    right = c * (G.wedge(S21, S22, S12, e126) * e126)
    members = [G.blade_coefficients(m, 3) for m in (lhs, middle, right)]
    keys = sorted(set().union(*members))

    def same(a, b):
        return all(sp.expand(sp.expand_trig(a.get(k, 0) - b.get(k, 0))) == 0 for k in keys)

    holds_first = same(members[0], members[1])
    holds_second = same(members[1], members[2])
    fmt = lambda m: _blade_latex({tuple(i - 1 for i in k): sp.expand(v) for k, v in m.items()})  # noqa: E731
    L = _label
    tex = (
        rf"\left[c\left({L(passive1[0])}\wedge e_{{126}}\right)I_6^{{-1}}\right]\wedge"
        rf"\left[\left({L(p2[0])}\wedge {L(p2[1])}\wedge e_{{126}}\right)I_6^{{-1}}\right] = {fmt(members[0])}"
        rf"\\ -c\left({L(p2[0])}\wedge {L(p2[1])}\wedge e_{{126}}\wedge {L(passive1[0])}\right)I_6^{{-1}}e_{{126}}I_6^{{-1}} = {fmt(members[1])}"
        rf"\\ c\left({L(p2[0])}\wedge {L(p2[1])}\wedge {L(passive1[0])}\wedge e_{{126}}\right)e_{{126}} = {fmt(members[2])}"
    )
    return Equation(
        "20",
        "the chain of equalities reducing Eq. (19)"
        + ("" if holds_first and holds_second else " (gasing finds the printed chain does not hold exactly; see value)"),
        r"\begin{gathered}" + tex + r"\end{gathered}",
        value={"members": members, "first_equality": holds_first, "second_equality": holds_second, "c": c},
        holds=holds_first and holds_second,
    )


def rrprr_equations(analysis):
    """Eqs. (23)-(27) for the 5-dof manipulator (Sec. 3.2)."""
    d = analysis.derivation
    ring = d.ring
    leg1 = d.legs[0]
    names, screws = list(leg1.names), [tuple(s) for s in leg1.screws]
    idx = {n: i for i, n in enumerate(names)}
    act = [names[i] for i in leg1.actuated]
    eqs = []
    duals = {}
    for number, n in zip(("23", "24", "25"), act):
        k = idx[n]
        v = _paper_dual(ring, screws, k)
        duals[n] = v
        others = [m for i, m in enumerate(names) if i != k]
        sizes = [len(x) for x in v]
        tex = (
            rf"{_dual_label(n)} = \left({_wedge_latex(others)}\right) I_6^{{-1}} = {_vector_latex(_expr_vec(ring, v), _E6)}"
        )
        eqs.append(
            Equation(
                number,
                f"dual of the {'dummy' if n in [names[i] for i in leg1.indices('dummy')] else 'driven'} joint {n} of the RRPRR leg"
                + f" ({sum(sizes)} terms)",
                tex,
                value=_expr_vec(ring, v),
            )
        )
    # Eq. (26)
    positions = [idx[n] for n in act]
    sigma = jacobi_sign(6, positions)
    passive = [names[i] for i in leg1.indices("passive")]
    det = ring.reduce(exterior.det([list(s) for s in screws], ring.zero))
    dots = [_dot(ring, duals[n], screws[idx[n]]) for n in act]
    lam = ring.reduce(dots[0] * dots[-1])  # the paper's λ = (1S1·1D1)(1Sd·1Dd)
    factor = ring.reduce(sigma * det * det)  # D13d = factor · (1S2^1S4^1S5) I^{-1}
    ratio = -1 if ring.reduce(factor + lam) == 0 else (1 if ring.reduce(factor - lam) == 0 else None)
    nonfreedom = exterior.complement(exterior.wedge_vectors([screws[idx[n]] for n in passive], ring.zero), 6)
    tex = (
        rf"D_{{13d}} = {_WEDGE.join(_dual_label(n) for n in act)} = "
        + ("-" if ratio == -1 else "")
        + rf"\lambda\left({_wedge_latex(passive)}\right)I_6^{{-1}},\quad"
        rf"\lambda = \left({_label(act[0])}\cdot{_dual_label(act[0])}\right)\left({_label(act[-1])}\cdot{_dual_label(act[-1])}\right) = -\det\left({{}}^1S\right)^2"
    )
    eqs.append(
        Equation(
            "26",
            "blade of non-freedom of the RRPRR leg; the sign is gasing's, established by Jacobi's theorem"
            + ("" if ratio != -1 else " (the paper prints +λ)"),
            tex,
            value={
                "lambda": ring.to_expr(lam),
                "sigma": sigma,
                "ratio_to_paper": ratio,
                "det_terms": len(det),
                "blade_of_nonfreedom": {k: ring.to_expr(ring.reduce(v)) for k, v in nonfreedom.items() if v},
            },
            holds=ratio == 1,
        )
    )
    # Eq. (27): the reduced condition as det[1S_i ∘ jC]
    base = d.base
    rows = []
    legs = [j for j in range(len(d.legs)) if j != base]
    p_names = [names[i] for i in leg1.indices("passive")]
    for j in legs:
        dual = d.leg_duals[j]
        rows.append([ring.to_expr(_dot(ring, dual, screws[idx[n]])) for n in p_names])
    matrix = sp.Matrix(rows).T  # rows: 1S_i, columns: jC
    tex = (
        rf"\left\{{\left[\left({_wedge_latex(p_names)}\right)I_6^{{-1}}\right]\wedge "
        + r" \wedge ".join(f"{{}}^{{{d.legs[j].name}}}D" for j in legs)
        + rf"\right\}}I_6^{{-1}} \;\propto\; \det\left[{{}}^1S_i\circ{{}}^jC\right] = {_factored(analysis)} = 0"
    )
    eqs.append(
        Equation(
            "27",
            f"condition for singularity: the expanded polynomial the paper left out ({analysis.terms()} terms)",
            tex,
            value={"matrix": matrix, "condition": analysis.condition, "factors": analysis.factors},
        )
    )
    return tuple(eqs)


def _factored(analysis):
    from .export.latex import factored_latex

    return factored_latex(analysis)


# -- configurations of the figures ---------------------------------------------------


def fig1b_configuration(analysis):
    """A singular configuration of the four-bar on its closure curve (D, C, B collinear)."""
    sols = analysis.solve("theta1")
    if not sols:
        raise ValueError("this four-bar has no singular configuration on its closure curve")
    return max(sols, key=lambda c: c["theta1"])


def fig2_configuration(analysis):
    """A constraint-singular configuration: all four pivots on the x axis (θ1 = θ2 = 0).

    It lies on the closure curve only when a + b = c + d (e.g. c = 1 with a = b = 2, d = 3);
    the configuration is returned with the value of c that makes it so, so pass it to an
    analysis with symbolic parameters (``numeric=False``), or analyse
    ``four_bar().with_parameters(c=...)`` and drop ``"c"``.
    """
    p = {s.name: float(v) for s, v in analysis.parameters.items()}
    c = p["a"] + p["b"] - p["d"]
    if c <= 0:
        raise ValueError("no constraint-singular linkage of this kind: a + b - d <= 0")
    return {"theta1": 0.0, "theta2": 0.0, "c": c}


def fig4_configurations(analysis, d3=1.5):
    """Configurations of Fig. 4: ``"a"`` pure rotation, ``"b"`` a general screw.

    ``"a"`` is θ1 = θ2 = θ4 = θ5 = 0 with the given d3; ``"b"`` is found with
    :meth:`Analysis.solve` along d3 (d3 > 0) for fixed angles on a small grid, the first
    root whose uncontrollable twist has a finite non-zero pitch.
    """
    a = {"theta1": 0.0, "theta2": 0.0, "d3": float(d3), "theta4": 0.0, "theta5": 0.0}
    grid = [0.2, 0.4, -0.3, 0.6, -0.5]
    for t2 in grid:
        for t4 in grid:
            for t5 in grid:
                sols = analysis.solve("d3", {"theta1": 0.3, "theta2": t2, "theta4": t4, "theta5": t5})
                for s in sols:
                    if s["d3"] <= 0.2:
                        continue
                    tw = analysis.uncontrollable_twist(s)
                    if tw.kind == "screw" and np.isfinite(tw.pitch) and abs(tw.pitch) > 1e-3:
                        return {"a": a, "b": s}
    raise ValueError("no Fig. 4b configuration found on the search grid")
