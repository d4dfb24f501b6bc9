"""Eqs. (23)-(27): the 5-dof manipulator with one RRPRR and three SPS legs (Sec. 3.2).

Each equation is computed first, then rendered from the computed values with
:mod:`.notation`. One finding is made explicit rather than copied (docs/design.md §3: "establish
the sign"): with the ordering (¹S1, …, ¹S5, ¹Sd) of Eqs. (23)-(25), the paper's
λ = (¹S1·¹D1)(¹Sd·¹Dd) relates to det(¹S) by a sign that gasing computes, and
``D13d = σ det(¹S)² (¹S2 ^ ¹S4 ^ ¹S5) I6^{-1}`` with σ from Jacobi's theorem
(:func:`~gasing.singularity.legs.jacobi_sign`); Eq. (26) is printed with the sign found.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import sympy as sp

from ..algebra import exterior
from ..singularity.legs import jacobi_sign
from . import notation as tex
from .equation import Equation, ring_dot

if TYPE_CHECKING:
    from ..singularity.results import Results

__all__ = ["rrprr_equations"]


def _sign_relation(ring, a, b):
    """+1 if a = b, -1 if a = -b (as ring elements), None otherwise."""
    if ring.reduce(a - b) == 0:
        return 1
    if ring.reduce(a + b) == 0:
        return -1
    return None


def _signed(sign, body):
    return ("-" if sign == -1 else "") + body if sign is not None else rf"\pm {body}"


class _RRPRR:
    """The RRPRR leg's screws, roles and the paper's duals of its actuated joints."""

    def __init__(self, analysis):
        d = analysis.derivation
        self.analysis = analysis
        self.derivation = d
        self.ring = d.ring
        leg = d.legs[0]
        self.leg = leg
        self.names = list(leg.names)
        self.screws = [tuple(s) for s in leg.screws]
        self.index = {n: i for i, n in enumerate(self.names)}
        self.actuated = [self.names[i] for i in leg.actuated]
        self.dummies = {self.names[i] for i in leg.indices("dummy")}
        self.passive = [self.names[i] for i in leg.indices("passive")]
        self.duals = {n: self._paper_dual(n) for n in self.actuated}

    def _paper_dual(self, name):
        """``D_k = (S_1 ^ .. ^ S_{k-1} ^ S_{k+1} ^ .. ^ S_6) I6^{-1}`` (Eqs. 12-13)."""
        k = self.index[name]
        return tuple(self.ring.reduce(x) for x in exterior.joint_dual(self.screws, k, self.ring.zero))

    def screw(self, name):
        return self.screws[self.index[name]]


def _eqs23_25(leg):
    eqs = []
    for number, n in zip(("23", "24", "25"), leg.actuated):
        v = leg.duals[n]
        others = [m for m in leg.names if m != n]
        values = tuple(leg.ring.to_expr(x) for x in v)
        latex = rf"{tex.dual_label(n)} = \left({tex.wedge(others)}\right) I_6^{{-1}} = {tex.vector(values)}"
        kind = "dummy" if n in leg.dummies else "driven"
        title = f"dual of the {kind} joint {n} of the RRPRR leg ({sum(len(x) for x in v)} terms)"
        eqs.append(Equation(number, title, latex, value=values))
    return eqs


def _eq26(leg):
    """D13d = ¹D1 ^ ¹D3 ^ ¹Dd against the paper's λ (¹S2 ^ ¹S4 ^ ¹S5) I6^{-1}."""
    ring, act = leg.ring, leg.actuated
    sigma = jacobi_sign(6, [leg.index[n] for n in act])
    det = ring.reduce(exterior.det([list(s) for s in leg.screws], ring.zero))
    dots = [ring_dot(ring, leg.duals[n], leg.screw(n)) for n in act]
    lam = ring.reduce(dots[0] * dots[-1])  # the paper's λ = (1S1·1D1)(1Sd·1Dd)
    det2 = ring.reduce(det * det)
    factor = ring.reduce(sigma * det2)  # D13d = factor · (1S2^1S4^1S5) I^{-1}
    ratio = _sign_relation(ring, factor, lam)  # D13d = ratio · λ (...) I^{-1}
    lam_vs_det = _sign_relation(ring, lam, det2)  # λ = lam_vs_det · det(1S)²
    nonfreedom = exterior.complement(exterior.wedge_vectors([leg.screw(n) for n in leg.passive], ring.zero), 6)
    latex = (
        rf"D_{{13d}} = {tex.WEDGE.join(tex.dual_label(n) for n in act)} = "
        + _signed(ratio, rf"\lambda\left({tex.wedge(leg.passive)}\right)I_6^{{-1}}")
        + r",\quad"
        + rf"\lambda = \left({tex.label(act[0])}\cdot{tex.dual_label(act[0])}\right)"
        + rf"\left({tex.label(act[-1])}\cdot{tex.dual_label(act[-1])}\right) = "
        + _signed(lam_vs_det, r"\det\left({}^1S\right)^2")
    )
    return Equation(
        "26",
        "blade of non-freedom of the RRPRR leg; the sign is gasing's, established by Jacobi's theorem"
        + ("" if ratio != -1 else " (the paper prints +λ)"),
        latex,
        value={
            "lambda": ring.to_expr(lam),
            "sigma": sigma,
            "ratio_to_paper": ratio,
            "lambda_to_det_squared": lam_vs_det,
            "det_terms": len(det),
            "blade_of_nonfreedom": {k: ring.to_expr(ring.reduce(v)) for k, v in nonfreedom.items() if v},
        },
        holds=ratio == 1,
    )


def _eq27(leg):
    """The reduced condition as det[¹S_i ∘ ʲC] (Eq. 27)."""
    analysis, d, ring = leg.analysis, leg.derivation, leg.ring
    others = [j for j in range(len(d.legs)) if j != d.base]
    rows = [[ring.to_expr(ring_dot(ring, d.leg_duals[j], leg.screw(n))) for n in leg.passive] for j in others]
    matrix = sp.Matrix(rows).T  # rows: 1S_i, columns: jC
    latex = (
        rf"\left\{{\left[\left({tex.wedge(leg.passive)}\right)I_6^{{-1}}\right]\wedge "
        + r" \wedge ".join(f"{{}}^{{{d.legs[j].name}}}D" for j in others)
        + rf"\right\}}I_6^{{-1}} \;\propto\; \det\left[{{}}^1S_i\circ{{}}^jC\right] = {tex.factored(analysis.factors)} = 0"
    )
    return Equation(
        "27",
        f"condition for singularity: the expanded polynomial the paper left out ({analysis.terms()} terms)",
        latex,
        value={"matrix": matrix, "condition": analysis.condition, "factors": analysis.factors},
    )


def rrprr_equations(analysis: Results) -> tuple[Equation, ...]:
    """Eqs. (23)-(27) for the 5-dof manipulator (Sec. 3.2)."""
    leg = _RRPRR(analysis)
    return tuple(_eqs23_25(leg) + [_eq26(leg), _eq27(leg)])
