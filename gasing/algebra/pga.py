"""Rigid motions in the degenerate algebra G(3,0,1) (Tanev, Eqs. 2-9).

Conventions (docs/design.md §2, each one a test):

* point (Eq. 3): ``x = (1 + e0 x) I3 = e123 + x1 e023 + x2 e031 + x3 e012``;
* translator (Eq. 2): ``T = 1 + 1/2 e0 a`` moves a point by ``+a``;
* rotor (Eq. 4): ``R = cos(θ/2) - I3 n sin(θ/2)`` turns by ``+θ`` about the unit
  axis ``n`` (right-hand rule); motor ``Q = T R``, action ``Q X Q†`` (Eqs. 5, 9);
* line / screw (Eqs. 7-8): ``u1 e23 + u2 e31 + u3 e12 + m1 e1^e0 + m2 e2^e0 + m3 e3^e0``.

Besides the multivector functions, this module gives the *action matrices* of the
elementary motors, computed once by galgebra on generic coefficients: a sandwich is
linear in what it moves and quadratic in ``cos(θ/2), sin(θ/2)``, so with
``ch² = (1+c)/2, sh² = (1-c)/2, ch·sh = s/2`` (docs/design.md §3) it is a matrix whose
entries are polynomials in ``c = cos θ``, ``s = sin θ``. The derivation engine
composes those matrices in a polynomial ring instead of multiplying trigonometric
multivectors.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable
from typing import Any

import sympy as sp

from ._galgebra import Multivector, pga
from .g6 import coordinates, vector

__all__ = [
    "point",
    "point_coordinates",
    "line",
    "screw",
    "screw_coordinates",
    "translator",
    "rotor",
    "rotor_half",
    "motor",
    "motor_about_line",
    "revolute_motor",
    "prismatic_motor",
    "compose",
    "reverse",
    "sandwich",
    "to_g6",
    "from_g6",
    "rotation_action",
    "translation_action",
    "half_angle_to_full",
]

# Blades of the screw bivector in the order of Eq. 8: (e23, e31, e12, e10, e20, e30).
_SCREW_BLADES = ((2, 3), (3, 1), (1, 2), (1, 0), (2, 0), (3, 0))
# Blades of the point trivector (Eq. 3): weight e123, then e023, e031, e012.
_POINT_BLADES = ((1, 2, 3), (0, 2, 3), (0, 3, 1), (0, 1, 2))


def _vec3(values: Iterable[Any], what: str) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    values = tuple(sp.sympify(v) for v in values)
    if len(values) != 3:
        raise ValueError(f"{what}: expected 3 components, got {len(values)}")
    return values


def point(x: Iterable[Any]) -> Multivector:
    """The point ``x`` as the trivector ``(1 + e0 x) I3`` (Eq. 3)."""
    a = pga()
    x1, x2, x3 = _vec3(x, "point")
    out = a.blade(1, 2, 3)
    for c, b in zip((x1, x2, x3), _POINT_BLADES[1:]):
        out = out + c * a.blade(*b)
    return out


def point_coordinates(x_mv: Multivector) -> tuple[sp.Expr, ...]:
    """Euclidean coordinates of a point trivector (divides by its e123 weight)."""
    a = pga()
    weight = a.coefficient(x_mv, *_POINT_BLADES[0])
    if weight == 0:
        raise ValueError("not a finite point: its e123 weight is zero")
    return tuple(sp.simplify(a.coefficient(x_mv, *b) / weight) for b in _POINT_BLADES[1:])


def screw(v: Iterable[Any], b: Iterable[Any]) -> Multivector:
    """The general screw of Eq. 8 with primary part ``v`` and secondary part ``b``."""
    a = pga()
    coeffs = _vec3(v, "screw primary part") + _vec3(b, "screw secondary part")
    out = a.scalar(0)
    for c, bl in zip(coeffs, _SCREW_BLADES):
        if c != 0:
            out = out + c * a.blade(*bl)
    return out


def line(u: Iterable[Any], through: Iterable[Any] = (0, 0, 0)) -> Multivector:
    """The line with direction ``u`` through a point, ``(u + m e0) I3`` with m = r × u (Eq. 7)."""
    u = sp.Matrix(_vec3(u, "line direction"))
    r = sp.Matrix(_vec3(through, "line point"))
    return screw(tuple(u), tuple(r.cross(u)))


def screw_coordinates(s_mv: Multivector) -> tuple[sp.Expr, ...]:
    """The six coefficients (v1, v2, v3, b1, b2, b3) of a screw bivector (Eq. 8)."""
    a = pga()
    return tuple(a.coefficient(s_mv, *bl) for bl in _SCREW_BLADES)


def translator(t: Iterable[Any]) -> Multivector:
    """``T = 1 + 1/2 e0 t`` (Eq. 2)."""
    a = pga()
    t1, t2, t3 = _vec3(t, "translation")
    return a.scalar(1) + sp.Rational(1, 2) * a.e0 * (t1 * a.e1 + t2 * a.e2 + t3 * a.e3)


def rotor_half(n: Iterable[Any], ch: sp.Expr, sh: sp.Expr) -> Multivector:
    """``R = ch - I3 n sh`` with ``ch = cos(θ/2)``, ``sh = sin(θ/2)`` given directly."""
    a = pga()
    n1, n2, n3 = _vec3(n, "rotation axis")
    return ch * a.scalar(1) - a.I3 * (n1 * a.e1 + n2 * a.e2 + n3 * a.e3) * sh


def rotor(n: Iterable[Any], theta: Any) -> Multivector:
    """``R = cos(θ/2) - I3 n sin(θ/2)`` about the unit axis ``n`` (Eq. 4)."""
    theta = sp.sympify(theta)
    return rotor_half(n, sp.cos(theta / 2), sp.sin(theta / 2))


def motor(t: Iterable[Any], n: Iterable[Any], theta: Any) -> Multivector:
    """``Q = T R``: rotate by θ about ``n`` through the origin, then translate by ``t`` (Eq. 4)."""
    return translator(t) * rotor(n, theta)


def motor_about_line(n: Iterable[Any], through: Iterable[Any], theta: Any) -> Multivector:
    """Rotation by θ about the axis ``n`` through the point ``through``: ``T_p R T_{-p}``."""
    p = _vec3(through, "axis point")
    return translator(p) * rotor(n, theta) * translator(tuple(-c for c in p))


def revolute_motor(u: Iterable[Any], through: Iterable[Any], theta: Any) -> Multivector:
    """The motor of a revolute joint: rotation by θ about the line along ``u`` through a point.

    ``u`` is normalised (it may carry a square root), so any non-zero direction works.
    """
    axis = sp.Matrix(_vec3(u, "joint axis"))
    norm = sp.sqrt(axis.dot(axis))
    if norm == 0:
        raise ValueError("joint axis: zero direction")
    return motor_about_line(tuple(axis / norm), through, theta)


def prismatic_motor(u: Iterable[Any], distance: Any) -> Multivector:
    """The motor of a prismatic joint: translation by ``distance`` along ``u`` (normalised)."""
    axis = sp.Matrix(_vec3(u, "joint axis"))
    norm = sp.sqrt(axis.dot(axis))
    if norm == 0:
        raise ValueError("joint axis: zero direction")
    return translator(tuple(sp.sympify(distance) * axis / norm))


def compose(*motors: Multivector) -> Multivector:
    """The product ``Q1 Q2 ... Qn``: ``Qn`` acts first (Eq. 4: group composition is the geometric product)."""
    out = pga().scalar(1)
    for q in motors:
        out = out * q
    return out


def reverse(mv: Multivector) -> Multivector:
    """The reverse ``X†``."""
    return mv.rev()


def sandwich(q: Multivector, x: Multivector) -> Multivector:
    """``Q X Q†`` (Eqs. 5, 9)."""
    return q * x * q.rev()


def to_g6(s_mv: Multivector) -> Multivector:
    """The G6 vector of a screw bivector (Eq. 10): same six coefficients."""
    return vector(screw_coordinates(s_mv))


def from_g6(v_mv: Multivector) -> Multivector:
    """The screw bivector of a G6 vector (inverse of Eq. 10)."""
    c = coordinates(v_mv)
    return screw(c[:3], c[3:])


_CH, _SH = sp.symbols("ch sh")
C, S = sp.symbols("c s")


def half_angle_to_full(expr: Any, ch: sp.Symbol = _CH, sh: sp.Symbol = _SH, c: sp.Symbol = C, s: sp.Symbol = S) -> sp.Expr:
    """Rewrite a form quadratic in (ch, sh) in c = cos θ, s = sin θ (docs/design.md §3)."""
    poly = sp.Poly(sp.expand(expr), ch, sh)
    table = {
        (2, 0): (1 + c) / 2,
        (0, 2): (1 - c) / 2,
        (1, 1): s / 2,
        (0, 0): sp.Integer(1),
    }
    out = sp.Integer(0)
    for monom, coeff in poly.terms():
        if monom not in table:
            raise ValueError(f"not a quadratic form in the half angle: monomial {monom}")
        out += coeff * table[monom]
    return sp.expand(out)


_N = sp.symbols("n1:4")
_A = sp.symbols("a1:4")
_U = sp.symbols("u1:4")
_M = sp.symbols("m1:4")
_X = sp.symbols("x1:4")


def _action_matrices(q: Multivector) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix, sp.Expr]:
    """Line (6x6) and point (3x3 + 3) matrices of the sandwich by ``q``."""
    moved_line = screw_coordinates(sandwich(q, screw(_U, _M)))
    line_matrix = sp.Matrix(6, 6, lambda i, j: sp.diff(moved_line[i], (_U + _M)[j]))
    a = pga()
    moved_point = sandwich(q, point(_X))
    coords = [a.coefficient(moved_point, *b) for b in _POINT_BLADES]
    weight = sp.expand(coords[0])
    point_matrix = sp.Matrix(3, 3, lambda i, j: sp.diff(coords[i + 1], _X[j]))
    offset = sp.Matrix([coords[i + 1].subs(dict.fromkeys(_X, 0)) for i in range(3)])
    return line_matrix, point_matrix, offset, weight


@functools.cache
def rotation_action() -> tuple[tuple[sp.Symbol, ...], sp.Matrix, sp.Matrix]:
    """Action of the rotor about a unit axis n through the origin, from galgebra.

    Returns ``(symbols, line_matrix, point_matrix)`` with ``symbols = (n1, n2, n3, c, s)``;
    entries are polynomials in those symbols, exact for unit ``n``.
    """
    q = rotor_half(_N, _CH, _SH)
    line_m, point_m, offset, weight = _action_matrices(q)
    conv = lambda e: half_angle_to_full(e)  # noqa: E731
    line_m = line_m.applyfunc(conv)
    point_m = point_m.applyfunc(conv)
    if any(conv(o) != 0 for o in offset):
        raise AssertionError("a rotor about the origin moved the origin")
    n_sq = sum(n**2 for n in _N)
    if sp.expand(conv(weight) - n_sq * (1 - C) / 2 - (1 + C) / 2) != 0:
        raise AssertionError("unexpected rotor weight")
    return (_N + (C, S)), line_m, point_m


@functools.cache
def translation_action() -> tuple[tuple[sp.Symbol, ...], sp.Matrix, sp.Matrix, sp.Matrix]:
    """Action of the translator by (a1, a2, a3), from galgebra.

    Returns ``(symbols, line_matrix, point_matrix, offset)``.
    """
    q = translator(_A)
    line_m, point_m, offset, weight = _action_matrices(q)
    if weight != 1:
        raise AssertionError("translator changed a point's weight")
    return _A, line_m.applyfunc(sp.expand), point_m, offset.applyfunc(sp.expand)
