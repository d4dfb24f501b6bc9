"""G(3,0,1) conventions of docs/design.md §2, each checked with galgebra's products."""

import math
import subprocess
import sys

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from gasing.algebra import pga
from gasing.algebra.ring import unit_circle_point

rationals = st.fractions(min_value=-5, max_value=5, max_denominator=7).map(sp.Rational)
vec3 = st.tuples(rationals, rationals, rationals)
half_t = st.fractions(min_value=-3, max_value=3, max_denominator=9).map(sp.Rational)


def test_point_is_trivector_of_eq3():
    x = pga.point((2, -3, 5))
    assert pga.point_coordinates(x) == (2, -3, 5)
    # (1 + e0 x) I3 computed with the geometric product
    from gasing.algebra._galgebra import pga as build

    A = build()
    direct = (A.scalar(1) + A.e0 * (2 * A.e1 - 3 * A.e2 + 5 * A.e3)) * A.I3
    assert (direct - x).simplify() == A.scalar(0)


@given(vec3, vec3)
@settings(max_examples=20, deadline=None)
@pytest.mark.slow
def test_translator_moves_points_by_plus_a(x, a):
    moved = pga.sandwich(pga.translator(a), pga.point(x))
    assert pga.point_coordinates(moved) == tuple(xi + ai for xi, ai in zip(x, a))


def test_rotor_turns_by_plus_theta_right_hand():
    th = sp.Rational(3, 10)
    moved = pga.sandwich(pga.rotor((0, 0, 1), th), pga.point((1, 0, 0)))
    c = pga.point_coordinates(moved)
    assert [float(v) for v in c] == pytest.approx([math.cos(0.3), math.sin(0.3), 0.0])


def _rodrigues(n, c, s):
    n = np.asarray(n, float)
    K = np.array([[0, -n[2], n[1]], [n[2], 0, -n[0]], [-n[1], n[0], 0]])
    return np.eye(3) * c + s * K + (1 - c) * np.outer(n, n)


@given(half_t, st.sampled_from([(1, 0, 0), (0, 1, 0), (0, 0, 1), (sp.Rational(3, 5), 0, sp.Rational(4, 5))]))
@settings(max_examples=20, deadline=None)
@pytest.mark.slow
def test_rotation_action_matrices_match_rodrigues(t, n):
    """The galgebra-derived point matrix equals an independent rotation matrix."""
    syms, line_m, point_m = pga.rotation_action()
    c, s = unit_circle_point(t)
    subs = dict(zip(syms, list(n) + [c, s]))
    R = np.array(point_m.subs(subs), dtype=float)
    assert np.allclose(R, _rodrigues([float(v) for v in n], float(c), float(s)))
    # on lines: u' = R u and m' = R m (rotation about the origin)
    L = np.array(line_m.subs(subs), dtype=float)
    assert np.allclose(L[:3, :3], R) and np.allclose(L[3:, 3:], R)
    assert np.allclose(L[:3, 3:], 0) and np.allclose(L[3:, :3], 0)


@given(vec3, vec3, vec3)
@settings(max_examples=20, deadline=None)
@pytest.mark.slow
def test_translation_of_a_line_adds_t_cross_u(u, r, t):
    L = pga.line(u, r)
    moved = pga.screw_coordinates(pga.sandwich(pga.translator(t), L))
    U, R, T = (sp.Matrix(v) for v in (u, r, t))
    expected = tuple(U) + tuple(R.cross(U) + T.cross(U))
    assert all(sp.simplify(a - b) == 0 for a, b in zip(moved, expected))


def test_line_coefficients_follow_eq7():
    coords = pga.screw_coordinates(pga.line((0, 0, 1), (1, 2, 0)))
    assert coords == (0, 0, 1, 2, -1, 0)  # m = r × u


UNIT_AXES = [(1, 0, 0), (0, 1, 0), (0, 0, 1), (sp.Rational(3, 5), sp.Rational(4, 5), 0),
             (sp.Rational(2, 7), sp.Rational(3, 7), sp.Rational(6, 7))]


@given(half_t, st.sampled_from(UNIT_AXES), vec3, vec3)
@settings(max_examples=15, deadline=None)
@pytest.mark.slow
def test_motors_preserve_plucker_condition_and_incidence(t, n, p, r):
    """Q = T R moves a line to a line (u·m = 0) that passes through the moved point."""
    c, s = unit_circle_point(t)
    ch, sh = sp.sqrt((1 + c) / 2), sp.sign(s) * sp.sqrt((1 - c) / 2)
    q = pga.translator(r) * pga.rotor_half(n, ch, sh)
    line = pga.line((1, 2, 3), p)
    moved = pga.screw_coordinates(pga.sandwich(q, line))
    u, m = sp.Matrix(moved[:3]), sp.Matrix(moved[3:])
    assert sp.simplify(u.dot(m)) == 0
    x = pga.point_coordinates(pga.sandwich(q, pga.point(p)))
    assert all(sp.simplify(e) == 0 for e in (sp.Matrix(x).cross(u) - m))


def test_g6_round_trip_eq10():
    s = pga.screw((1, 2, 3), (4, 5, 6))
    v = pga.to_g6(s)
    from gasing.algebra import g6

    assert g6.coordinates(v) == (1, 2, 3, 4, 5, 6)
    assert pga.screw_coordinates(pga.from_g6(v)) == (1, 2, 3, 4, 5, 6)


def test_half_angle_rewrite():
    ch, sh, c, s = sp.symbols("ch sh c s")
    assert pga.half_angle_to_full(ch**2 - sh**2, ch, sh, c, s) == c
    assert pga.half_angle_to_full(2 * ch * sh, ch, sh, c, s) == s
    with pytest.raises(ValueError):
        pga.half_angle_to_full(ch**3, ch, sh, c, s)


@pytest.mark.slow
def test_galgebra_noise_never_reaches_stdout():
    code = (
        "import gasing\n"
        "an = gasing.analyze(gasing.models.four_bar())\n"
        "from gasing.algebra import pga\n"
        "pga.point((1, 2, 3))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert "normalized" not in out.stdout + out.stderr
    assert out.stdout == ""


@given(half_t, st.sampled_from(UNIT_AXES), vec3, vec3)
@settings(max_examples=10, deadline=None)
@pytest.mark.slow
def test_revolute_motor_fixes_its_axis_and_composition_is_the_product(t, n, p, x):
    c, s = unit_circle_point(t)
    th = sp.atan2(s, c)
    q = pga.revolute_motor(n, p, th)
    axis = pga.line(n, p)
    moved_axis = pga.screw_coordinates(pga.sandwich(q, axis))
    assert all(sp.simplify(a - b) == 0 for a, b in zip(moved_axis, pga.screw_coordinates(axis)))
    assert all(sp.simplify(a - b) == 0 for a, b in zip(pga.point_coordinates(pga.sandwich(q, pga.point(p))), p))
    # Q1 Q2 acts as Q2 first, then Q1
    q2 = pga.prismatic_motor((1, 2, 2), 3)
    seq = pga.sandwich(q, pga.sandwich(q2, pga.point(x)))
    both = pga.sandwich(pga.compose(q, q2), pga.point(x))
    assert all(sp.simplify(a - b) == 0 for a, b in zip(pga.point_coordinates(seq), pga.point_coordinates(both)))


def test_prismatic_motor_moves_along_its_axis():
    moved = pga.point_coordinates(pga.sandwich(pga.prismatic_motor((0, 3, 4), 10), pga.point((1, 1, 1))))
    assert moved == (1, 7, 9)


def test_shipped_motor_tables_equal_galgebra():
    """The motor-action tables shipped as data are what galgebra computes now."""
    from gasing.algebra import tables

    computed = tables.compute()
    shipped = tables.generic_terms()
    assert set(computed) == set(shipped)
    for name, value in computed.items():
        def exact(entries):
            return sorted((m, sp.Rational(p, q)) for m, (p, q) in entries)

        if name == "tr_offset":
            assert [sorted(e) for e in shipped[name]] == [exact(e) for e in value]
        else:
            assert [[sorted(e) for e in row] for row in shipped[name]] == [[exact(e) for e in row] for row in value]
    assert tables.render(computed) == tables.PATH.read_text(encoding="utf-8")
