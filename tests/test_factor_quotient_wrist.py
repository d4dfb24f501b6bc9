"""The 3-UPU spherical wrist (Karouia & Hervé 2000; Di Gregorio 2003), factored completely (issue 18).

With m_i = OA_i × A_iB_i (the leg force's moment about the centre O, and the direction of the
inner U axes n_i), each leg's wrench system is the constraint force through O along n_i and
the actuation force along A_iB_i, so Eq. (15) is det[n_i] · det[m_i]. gasing's reduced condition
is, exactly, a constant times det[m_i]² · Π |m_i|² (the issue's claim, proved here as a ring
identity and at exact rational poses, for the bundled wrist and for a 120° layout with √3):

* det[m_i]² is a square: one essential factor with multiplicity 2, which never changes sign;
* |m_i|² is leg i's own degeneracy (the leg through O: its outer axes and the leg on one line,
  the inner axis n_i = OA_i × LEG zero): a leg factor, never negative, whose real zeros are a
  codimension-2 set.

Everything is built here from rotation matrices written out (no gasing kinematics), and the
verdicts are compared with the independent numpy model (tests/independent_catalogue.py).
"""

from __future__ import annotations

from fractions import Fraction
from pathlib import Path

import numpy as np
import pytest
import sympy as sp
from catalogue_helpers import derived, function_of, model

import gasing
from gasing.singularity.factors import normalise

NAME = "three_upu_wrist"
E = [(1, 0, 0), (0, 1, 0), (0, 0, 1)]
#: The bundled wrist: A_i = a e_i, B_i⁰ = b (e_(i+1) + 2 e_(i+2)), a = 2, b = 1.
BUNDLED = ([[2 * x for x in E[i]] for i in range(3)],
           [[E[(i + 1) % 3][k] + 2 * E[(i + 2) % 3][k] for k in range(3)] for i in range(3)])


def _layout_120():
    """The 120° layout of tests/specs/three_upu_wrist_120.toml: A_i = 2 (cos α, sin α, 0),
    B_i⁰ = (-sin α, cos α, 1), α = 90°, 210°, 330° (sympy numbers, √3 exact)."""
    alphas = [sp.pi / 2, 7 * sp.pi / 6, 11 * sp.pi / 6]
    return ([[2 * sp.cos(a), 2 * sp.sin(a), 0] for a in alphas], [[-sp.sin(a), sp.cos(a), 1] for a in alphas])


def _rotation(c, s):
    """Rz(ψ) Ry(θ) Rx(φ) from (cos, sin) of ψ, θ, φ, in whatever arithmetic the entries have."""
    (cz, cy, cx), (sz, sy, sx) = c, s
    Rz = [[cz, -sz, 0 * cz], [sz, cz, 0 * cz], [0 * cz, 0 * cz, 0 * cz + 1]]
    Ry = [[cy, 0 * cy, sy], [0 * cy, 0 * cy + 1, 0 * cy], [-sy, 0 * cy, cy]]
    Rx = [[0 * cx + 1, 0 * cx, 0 * cx], [0 * cx, cx, -sx], [0 * cx, sx, cx]]

    def mul(P, Q):
        return [[sum((P[i][k] * Q[k][j] for k in range(3)), 0 * cz) for j in range(3)] for i in range(3)]

    return mul(mul(Rz, Ry), Rx)


def _cross(u, v):
    return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]


def _det(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


def _moments(layout, c, s, num):
    """m_i = OA_i × (R B_i⁰ - A_i), with the layout's numbers mapped by ``num``."""
    R = _rotation(c, s)
    out = []
    for A, B0 in zip(*layout):
        A = [num(x) for x in A]
        B = [sum((R[i][k] * num(B0[k]) for k in range(3)), 0 * c[0]) for i in range(3)]
        out.append(_cross(A, [B[i] - A[i] for i in range(3)]))
    return out


def _ring_moments(an, layout):
    """The m_i as ring elements of the analysis' ring (cos, sin of ψ, θ, φ; radicals exact)."""
    ring = an.derivation.ring
    c = [ring.from_expr(sp.cos(v)) for v in an.variables]
    s = [ring.from_expr(sp.sin(v)) for v in an.variables]
    m = _moments(layout, c, s, lambda x: ring.one * 0 + ring.from_expr(sp.sympify(x)))
    return ring, [[ring.reduce(x) for x in row] for row in m]


def _proportional(ring, p, q):
    """p = κ q exactly in the ring for a non-zero rational κ (the normalised forms agree)."""
    return bool(p) and bool(q) and normalise(ring, p) == normalise(ring, q)


def _check_identity(an, layout):
    ring, m = _ring_moments(an, layout)
    det = ring.reduce(_det(m))
    norms = [ring.reduce(sum((x * x for x in row), ring.zero)) for row in m]
    target = ring.reduce(det * det)
    for n in norms:
        target = ring.reduce(target * n)
    reduced = an.report.reduced_element
    assert _proportional(ring, reduced, target)  # reduced = κ · det[m_i]² · Π |m_i|², exactly
    ess = an.essential_factors
    assert len(ess) == 1 and ess[0].multiplicity == 2
    e = ring.from_expr(ess[0].expr)
    # the essential factor is det[m_i] up to a constant (3√3 for the 120° layout: compare squares)
    assert _proportional(ring, ring.reduce(e * e), ring.reduce(det * det))
    legs = an.leg_factors
    assert sorted(f.meaning.split()[1] for f in legs) == ["1", "2", "3"]
    for f in legs:
        i = int(f.meaning.split()[1]) - 1
        assert f.multiplicity == 1 and _proportional(ring, ring.from_expr(f.expr), norms[i])
        assert "never negative" in f.meaning


def test_the_wrist_is_const_det_squared_times_the_legs_norms_as_a_ring_identity():
    _check_identity(derived(NAME), BUNDLED)


@pytest.mark.slow
def test_the_120_degree_wrist_too_with_radicals():
    """With √3 in the layout the square hides across factors ((1 + sin θ) times a 48-term factor,
    each never negative) and two legs' norms are conjugates whose product is rational: all come
    back as det[m_i] with multiplicity 2 and three leg factors."""
    spec = Path(__file__).parent / "specs" / "three_upu_wrist_120.toml"
    an = gasing.analyze(gasing.read_spec(spec).mechanism, numeric=True)
    _check_identity(an, _layout_120())
    # √3 and the other numbers of the layout are never factors of a kind that can vanish (#18)
    assert all(not sp.sympify(e).is_number for e, _ in an.constraint_factors)
    assert all(f.kind == "constant" for f in an.factors if sp.sympify(f.expr).is_number)


def _circle(t):
    """An exact rational point on the unit circle: (cos, sin) of 2 atan(t)."""
    t = Fraction(t)
    return (1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)


@pytest.mark.slow
def test_the_identity_at_exact_rational_poses():
    """reduced / (det[m_i]² Π |m_i|²) is one and the same rational at exact rational poses
    (Fractions here; sympy's exact substitution into an.reduced)."""
    an = derived(NAME)
    reduced = sp.sympify(an.reduced)
    ratios = set()
    for ts in ((Fraction(1, 3), Fraction(-2, 5), Fraction(3, 7)), (Fraction(2), Fraction(1, 9), Fraction(-4, 3)),
               (Fraction(-1, 2), Fraction(5, 4), Fraction(1, 6))):
        cs = [_circle(t) for t in ts]
        c, s = [x for x, _ in cs], [y for _, y in cs]
        m = _moments(BUNDLED, c, s, Fraction)
        target = _det(m) ** 2
        for row in m:
            target *= sum(x * x for x in row)
        subs = {}
        for v, (cv, sv) in zip(an.variables, cs):
            subs[sp.cos(v)] = sp.Rational(cv.numerator, cv.denominator)
            subs[sp.sin(v)] = sp.Rational(sv.numerator, sv.denominator)
        value = reduced.xreplace(subs)
        assert value.is_Rational and target != 0
        ratios.add(value / sp.Rational(target.numerator, target.denominator))
    assert len(ratios) == 1 and 0 not in ratios


def _euler_zyx(R):
    """ψ, θ, φ with R = Rz(ψ) Ry(θ) Rx(φ)."""
    return np.array([np.arctan2(R[1, 0], R[0, 0]), -np.arcsin(np.clip(R[2, 0], -1, 1)), np.arctan2(R[2, 1], R[2, 2])])


def _rotation_onto(u, v, spin):
    """A rotation taking the unit vector u onto v, then ``spin`` radians about v."""
    u, v = u / np.linalg.norm(u), v / np.linalg.norm(v)
    w = np.cross(u, v)
    s, c = np.linalg.norm(w), float(u @ v)
    K = np.array([[0, -w[2], w[1]], [w[2], 0, -w[0]], [-w[1], w[0], 0]])
    R = np.eye(3) + K + K @ K * ((1 - c) / (s * s))
    k = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return (np.eye(3) + np.sin(spin) * k + (1 - np.cos(spin)) * k @ k) @ R


@pytest.mark.parametrize("leg", [0, 1, 2])
def test_a_leg_through_the_centre_is_the_legs_own_singularity(leg):
    """Where leg i's line passes through O (B_i on the ray OA_i: m_i = 0) its leg factor
    vanishes, the independent model's leg screws lose rank, and gasing's evaluate reports
    that leg singular; elsewhere the leg factor is positive."""
    an, m = derived(NAME), model(NAME)
    legs = sorted(an.leg_factors, key=lambda f: f.meaning)
    f = function_of(an, legs[leg].expr)
    for spin in (0.3, -1.1):
        q = _euler_zyx(_rotation_onto(m.B0[leg], m.A[leg], spin))
        assert np.linalg.norm(m.moments(q)[leg]) < 1e-12
        assert m.leg_gaps(q)[leg] < 1e-9
        assert abs(f(q)) < 1e-9
        ev = an.evaluate(dict(zip(m.names, q)))
        assert [name for name, _ in ev["leg_singular"]] == [str(leg + 1)]
    rng = np.random.default_rng(4)
    values = [f(m.sample(rng)) for _ in range(30)]
    assert all(v > 0 for v in values) or all(v < 0 for v in values)


def _singular_poses(m, count, seed=3):
    """Poses where det[m_i] changes sign along θ (bisection to 1e-14), from the numpy model."""
    rng = np.random.default_rng(seed)
    out = []
    while len(out) < count:
        q = m.sample(rng)
        ts = np.linspace(-np.pi, np.pi, 121)
        vals = [np.linalg.det(m.moments([q[0], t, q[2]])) for t in ts]
        for k in range(len(ts) - 1):
            if vals[k] * vals[k + 1] < 0:
                a, b = ts[k], ts[k + 1]
                for _ in range(60):
                    mid = 0.5 * (a + b)
                    if np.sign(np.linalg.det(m.moments([q[0], mid, q[2]]))) == np.sign(vals[k]):
                        a = mid
                    else:
                        b = mid
                out.append(np.array([q[0], 0.5 * (a + b), q[2]]))
                break
    return out


def test_gasing_and_the_independent_svd_agree_singular_and_regular():
    """At poses on det[m_i] = 0 the independent wrench stack loses rank and gasing says singular;
    at random poses neither does."""
    an, m = derived(NAME), model(NAME)
    for q in _singular_poses(m, 4):
        assert m.gap(q) < 1e-9
        ev = an.evaluate(dict(zip(m.names, q)))
        assert ev["singular"], q
    rng = np.random.default_rng(6)
    for _ in range(6):
        q = m.sample(rng)
        assert m.gap(q) > 1e-6
        ev = an.evaluate(dict(zip(m.names, q)))
        assert not ev["singular"], q


@pytest.mark.slow
def test_certify_finds_the_square_condition_singular_with_witnesses():
    """The condition det[m_i]² never changes sign, so a sign-change witness needs the square-free
    part (certify reads ``squarefree_poly``): a box about a singular pose has singular boxes,
    each witness singular for the independent model, and points of the free boxes are regular."""
    an, m = derived(NAME), model(NAME)
    q0 = _singular_poses(m, 1, seed=8)[0]
    box = {n: (float(v) - 0.05, float(v) + 0.05) for n, v in zip(m.names, q0)}
    cert = an.certify(box, depth=9)
    assert len(cert.singular) >= 1 and len(cert.witnesses) == len(cert.singular)
    for w in cert.witnesses:
        assert m.gap(np.array([w[n] for n in m.names])) < 1e-6
    rng = np.random.default_rng(2)
    for k in rng.choice(len(cert.free), size=min(20, len(cert.free)), replace=False):
        b = cert.free[k]
        x = np.array([b[n][0] + rng.random() * (b[n][1] - b[n][0]) for n in m.names])
        assert m.gap(x) > 0


def test_the_squarefree_product_has_the_zero_set_and_the_sign_changes():
    """squarefree_poly is det[m_i] (up to a constant): it changes sign across det = 0 where the
    condition (its square) does not."""
    an, m = derived(NAME), model(NAME)
    sq = an.squarefree_poly
    ring = an.derivation.ring
    assert _proportional(ring, ring.from_expr(sq.expr), ring.from_expr(an.essential_factors[0].expr))
    q = _singular_poses(m, 1, seed=9)[0]
    e = np.array([0.0, 1e-4, 0.0])
    vals = [sq.evaluate(dict(zip(an.variables, x))) for x in (q - e, q + e)]
    conds = [an.condition_poly.evaluate(dict(zip(an.variables, x))) for x in (q - e, q + e)]
    assert vals[0] * vals[1] < 0 and conds[0] * conds[1] > 0
