"""Eqs. (16)-(22): the four-bar as a 1-dof planar parallel manipulator (Sec. 3.1).

The planar example is done literally in G6: each leg's screws are embedded in
span(e3, e4, e5) and the restricting subspace ``e126 = e1 ^ e2 ^ e6`` is appended to the
leg exactly as Eqs. (16)-(17) write it. Each equation is computed first (ring
elements and galgebra multivectors), then rendered from the computed values with
:mod:`.notation`; which joint is driven, passive or dummy is read from the legs' roles.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import sympy as sp

from ..algebra import exterior
from ..algebra import g6 as G
from ..algebra.exterior import jacobi_sign
from ..algebra.space import MotionSpace
from . import notation as tex
from .equation import Equation, ring_dot

if TYPE_CHECKING:
    from ..singularity.results import Results

__all__ = ["four_bar_equations"]

#: The plane's motion space: twists (ω_z; v_x, v_y) in span(e3, e4, e5).
_PLANE = MotionSpace("planar")
#: The restricting subspace e126 (Eqs. 16-17): the G6 indices outside the plane's, e1, e2, e6.
_RESTRICTING = _PLANE.outside
_E126 = "e_{126}"


@dataclass(frozen=True)
class _Leg6:
    """A planar leg in G6 with e1, e2, e6 appended (Eq. 16): screws by joint name, roles."""

    names: tuple  # the leg's joints, in order (without the appended basis vectors)
    roles: dict  # joint name -> role
    screws: tuple  # the leg's screws then e1, e2, e6 (6 ring elements each)

    def index(self, name):
        return self.names.index(name)

    def with_role(self, *roles):
        return [n for n in self.names if self.roles[n] in roles]

    def screw(self, name):
        return self.screws[self.index(name)]


def _leg6(ring, leg):
    zero, one = ring.zero, ring.one
    screws = []
    for s in leg.screws:
        screws.append(_PLANE.embed(s, zero))
    screws += [tuple(one if k == i else zero for k in range(6)) for i in _RESTRICTING]
    return _Leg6(tuple(leg.names), dict(zip(leg.names, leg.roles)), tuple(screws))


def _paper_dual(ring, leg6, name):
    """The paper's ``D_k = (S_1 ^ .. ^ S_{k-1} ^ S_{k+1} ^ .. ^ e126) I6^{-1}`` (Eqs. 13, 16)."""
    k = leg6.index(name)
    return tuple(ring.reduce(x) for x in exterior.joint_dual(leg6.screws, k, ring.zero))


def _exprs(ring, v):
    return tuple(ring.to_expr(x) for x in v)


def _vector_blade(v):
    return {(i,): x for i, x in enumerate(v) if x}


def _blade_exprs(ring, blade):
    return {k: ring.to_expr(ring.reduce(v)) for k, v in blade.items() if v}


def _wedge_of(vectors, ring):
    blade: exterior.Blade = {(): ring.one}
    for v in vectors:
        blade = exterior.wedge(blade, _vector_blade(v))
    return blade


class _FourBar:
    """The computed quantities of Sec. 3.1, shared by the equations."""

    def __init__(self, analysis):
        d = analysis.derivation
        self.analysis = analysis
        self.ring = d.ring
        leg1, leg2 = d.legs
        self.leg1, self.leg2 = _leg6(self.ring, leg1), _leg6(self.ring, leg2)
        self.actuated1 = self.leg1.with_role("active", "dummy")  # ¹S1, ¹Sd
        self.driven1 = self.leg1.with_role("active")
        self.dummy1 = self.leg1.with_role("dummy")[0]
        self.actuated2 = self.leg2.with_role("active", "dummy")
        self.dummy2 = self.leg2.with_role("dummy")[0]
        self.passive1 = self.leg1.with_role("passive")
        self.passive2 = self.leg2.with_role("passive")
        self.duals1 = {n: _paper_dual(self.ring, self.leg1, n) for n in self.actuated1}
        self.duals2 = {n: _paper_dual(self.ring, self.leg2, n) for n in self.actuated2}

    def dual_latex(self, leg6, duals, name):
        others = [n for n in leg6.names if n != name]
        return (rf"{tex.dual_label(name)} = \left({tex.wedge(others, _E126)}\right) I_6^{{-1}} = "
                f"{tex.vector(_exprs(self.ring, duals[name]))}")


def _eq16(fb):
    return Equation(
        "16",
        "duals of the driven and dummy joints of leg 1",
        r" ;\quad ".join(fb.dual_latex(fb.leg1, fb.duals1, n) for n in fb.actuated1),
        value={n: _exprs(fb.ring, fb.duals1[n]) for n in fb.actuated1},
    )


def _eq17(fb):
    return Equation(
        "17",
        "dual of the dummy joint of leg 2",
        fb.dual_latex(fb.leg2, fb.duals2, fb.dummy2),
        value={fb.dummy2: _exprs(fb.ring, fb.duals2[fb.dummy2])},
    )


def _eq18(fb):
    """¹D1 ^ ¹Dd = c (¹S2 ^ e126) I6^{-1} with c = ¹D1 · ¹S1, checked term by term."""
    ring = fb.ring
    first = fb.driven1[0]
    blade_duals = _wedge_of([fb.duals1[n] for n in fb.actuated1], ring)
    restricting = [fb.leg1.screws[len(fb.leg1.names) + i] for i in range(3)]
    p_blade = exterior.wedge_vectors([fb.leg1.screw(n) for n in fb.passive1] + restricting, ring.zero)
    nonfreedom = exterior.complement(p_blade, 6)
    c = ring_dot(ring, fb.duals1[first], fb.leg1.screw(first))
    rhs = {k: ring.reduce(v * c) for k, v in nonfreedom.items()}
    holds = all(ring.reduce(blade_duals.get(k, ring.zero) - rhs.get(k, ring.zero)) == 0
                for k in set(blade_duals) | set(rhs))
    det1 = ring.reduce(exterior.det([list(x) for x in fb.leg1.screws], ring.zero))
    sigma = jacobi_sign(6, [fb.leg1.index(n) for n in fb.actuated1])
    latex = (
        rf"{tex.WEDGE.join(tex.dual_label(n) for n in fb.actuated1)} = c\,\left({tex.wedge(fb.passive1, _E126)}\right) I_6^{{-1}}"
        rf" = {tex.blade(_blade_exprs(ring, blade_duals))},\quad c = {tex.dual_label(first)}\cdot{tex.label(first)}"
        rf" = {tex.expression(ring.to_expr(c))}"
    )
    value = {"blade": _blade_exprs(ring, blade_duals), "c": ring.to_expr(c), "det": ring.to_expr(det1), "sigma": sigma}
    return Equation("18", "blade of non-freedom of leg 1", latex, value=value, holds=holds)


def _eq19(fb):
    duals = [fb.duals1[n] for n in fb.actuated1] + [fb.duals2[n] for n in fb.actuated2]
    b19 = _blade_exprs(fb.ring, _wedge_of(duals, fb.ring))
    names = [tex.dual_label(n) for n in fb.actuated1 + fb.actuated2]
    return Equation("19", "condition for singularity", r" \wedge ".join(names) + " = " + tex.blade(b19) + " = 0",
                    value=b19)


def _eq20(fb):
    """Eq. (20): three members, each evaluated with galgebra's geometric product."""
    ring = fb.ring
    if len(fb.passive1) != 1 or not fb.driven1 or len(fb.passive2) != 2:
        return None
    first = fb.driven1[0]
    c = ring.to_expr(ring_dot(ring, fb.duals1[first], fb.leg1.screw(first)))

    def vec(name, leg6):
        return G.vector(_exprs(ring, leg6.screw(name)))

    s12 = vec(fb.passive1[0], fb.leg1)
    s21, s22 = (vec(n, fb.leg2) for n in fb.passive2)
    e126 = G.restricting_subspace()
    i_inv = G.pseudoscalar_inverse()
    lhs = G.wedge(c * G.dual(G.wedge(s12, e126)), G.dual(G.wedge(s21, s22, e126)))
    middle = -c * (G.wedge(s21, s22, e126, s12) * i_inv * e126 * i_inv)
    right = c * (G.wedge(s21, s22, s12, e126) * e126)
    members = [G.blade_coefficients(m, 3) for m in (lhs, middle, right)]
    keys = sorted(set().union(*members))

    def same(a, b):
        return all(sp.expand(sp.expand_trig(a.get(k, 0) - b.get(k, 0))) == 0 for k in keys)

    holds_first, holds_second = same(members[0], members[1]), same(members[1], members[2])
    latex = _eq20_latex(fb, members, holds_first and holds_second)
    return Equation(
        "20",
        "the chain of equalities reducing Eq. (19)"
        + ("" if holds_first and holds_second else " (gasing finds the printed chain does not hold exactly; see value)"),
        r"\begin{gathered}" + latex + r"\end{gathered}",
        value={"members": members, "first_equality": holds_first, "second_equality": holds_second, "c": c},
        holds=holds_first and holds_second,
    )


def _eq20_latex(fb, members, chain=False):
    """The three members; a chain ``M1 = M2 = M3 = value`` (the value once) where they are
    equal, else each member ``= its own value``."""
    def fmt(m):
        return tex.blade({tuple(i - 1 for i in k): sp.expand(v) for k, v in m.items()})

    L = tex.label
    p1, (p21, p22) = fb.passive1[0], fb.passive2
    names = [
        rf"\left[c\left({L(p1)}\wedge e_{{126}}\right)I_6^{{-1}}\right]\wedge"
        rf"\left[\left({L(p21)}\wedge {L(p22)}\wedge e_{{126}}\right)I_6^{{-1}}\right]",
        rf"-c\left({L(p21)}\wedge {L(p22)}\wedge e_{{126}}\wedge {L(p1)}\right)I_6^{{-1}}e_{{126}}I_6^{{-1}}",
        rf"c\left({L(p21)}\wedge {L(p22)}\wedge {L(p1)}\wedge e_{{126}}\right)e_{{126}}",
    ]
    if chain:
        return rf"{names[0]} \\ = {names[1]} \\ = {names[2]} \\ = {fmt(members[2])}"
    return r" \\ ".join(f"{n} = {fmt(m)}" for n, m in zip(names, members))


def _eq21(fb):
    """²S1 ^ ²S2 ^ ¹S2 = 0, the 3x3 determinant of the passive screws in span(e3, e4, e5)."""
    ring = fb.ring
    rows = [fb.leg2.screw(n) for n in fb.passive2] + [fb.leg1.screw(n) for n in fb.passive1]
    value = ring.to_expr(ring.reduce(exterior.det([list(_PLANE.restrict(r)[0]) for r in rows], ring.zero)))
    latex = rf"{tex.wedge(fb.passive2 + fb.passive1)} = {tex.join_terms([tex.term(value, 'e_{345}')])} = 0"
    return Equation("21", "the singularity condition in the passive joints only (D, C, B collinear)", latex,
                    value=value)


def _eq22(fb):
    b22 = _blade_exprs(fb.ring, _wedge_of([fb.duals1[fb.dummy1], fb.duals2[fb.dummy2]], fb.ring))
    latex = rf"{tex.dual_label(fb.dummy1)} \wedge {tex.dual_label(fb.dummy2)} = {tex.blade(b22)} = 0"
    return Equation("22", "condition for constraint singularity (lines AB and DC coincide)", latex, value=b22)


def four_bar_equations(analysis: Results) -> tuple[Equation, ...]:
    """Eqs. (16)-(22) for the four-bar (Sec. 3.1)."""
    fb = _FourBar(analysis)
    eqs = [_eq16(fb), _eq17(fb)]
    if fb.driven1:
        eqs.append(_eq18(fb))
    eqs.append(_eq19(fb))
    chain = _eq20(fb)
    if chain is not None:
        eqs.append(chain)
    eqs += [_eq21(fb), _eq22(fb)]
    return tuple(eqs)
