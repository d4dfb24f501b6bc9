"""The catalogue against what the literature says of each mechanism: closed forms and
known singular sets, evaluated with the independent geometry of tests/independent_catalogue.py."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from catalogue_helpers import REGULAR, conditions_of, derived, function_of, model, slices
from independent_catalogue import relative_sigma, unit
from test_catalogue import NEEDS_ENGINE

from gasing.errors import ConfigurationError


def needs_engine(name):
    if name in NEEDS_ENGINE:
        return pytest.mark.xfail(strict=True, reason=NEEDS_ENGINE[name])
    return lambda f: f


def _cond(an):
    """gasing's (first) condition: a float for one configuration, an array for several."""
    f = conditions_of(an)

    def cond(q):
        q = np.asarray(q, float)
        out = f(np.atleast_2d(q))[0]
        return float(out[0]) if q.ndim == 1 else out

    return cond


def _roots_agree(an, m, signed, seed, tol=1e-7, minimum=2):
    """Sign changes of a literature function ``signed(q)`` and of gasing's condition along
    slices coincide: gasing vanishes at the literature's roots and vice versa."""
    cond = _cond(an)
    lit = lambda qs: np.array([signed(q) for q in np.atleast_2d(qs)])  # noqa: E731
    count = 0
    for s in slices(m, seed=seed, count=8, half=2.0):
        roots, vals = s.sign_roots(cond)
        scale = np.nanmax(np.abs(vals))
        lroots, lvals = s.sign_roots(lit)
        lscale = np.nanmax(np.abs(lvals))
        for t in lroots:
            assert abs(cond(s.q(t))) < REGULAR * scale
            count += 1
        for t in roots:
            assert abs(signed(s.q(t))) < tol * lscale
    assert count >= minimum, count


def _cross2(a, b):
    return a[0] * b[1] - a[1] * b[0]


def _concurrency(points_a, points_b):
    """det of the homogeneous coordinates of the lines a_j b_j: zero iff concurrent or parallel."""
    rows = []
    for a, b in zip(points_a, points_b):
        pa, pb = np.array([a[0], a[1], 1.0]), np.array([b[0], b[1], 1.0])
        rows.append(np.cross(pa, pb))
    return np.linalg.det(np.array(rows))


# -- planar -------------------------------------------------------------------------


def test_five_bar_type_ii_is_the_distal_links_aligned():
    """Gosselin & Angeles 1990 / Liu et al. 2006: B1, P, B2 collinear."""
    an, m = derived("planar_five_bar"), model("planar_five_bar")

    def aligned(q):
        _, B1, P, B2, _ = m.points(q)
        return _cross2(P - B1, B2 - P)

    _roots_agree(an, m, aligned, seed=1)


def test_planar_3rrr_type_ii_is_the_distal_lines_concurrent():
    """Gosselin & Angeles 1990: the three lines B_j C_j concurrent (or parallel)."""
    an, m = derived("planar_3rrr"), model("planar_3rrr")
    _roots_agree(an, m, lambda q: _concurrency(*m.distal_lines(q)), seed=2)


@needs_engine("planar_4rrr")
@pytest.mark.slow
def test_planar_4rrr_home_is_singular_and_a_three_leg_singularity_is_not():
    """Redundant actuation: singular only where all four distal lines are concurrent (the
    home pose, every line through the centre); where three of them meet but not the fourth
    — a type II singularity of the 3-RRR made of legs 1-3 — the 4-RRR stays regular."""
    an, m = derived("planar_4rrr"), model("planar_4rrr")
    f = conditions_of(an)
    home = m.home_configuration()
    assert np.max(np.abs(m.closure(home))) < 1e-12
    assert m.gap(home) < 1e-12
    rng = np.random.default_rng(4)
    qs = np.array([m.sample(rng) for _ in range(20)])
    scale = np.median(np.max(np.abs(f(qs)), axis=0))
    assert np.max(np.abs(f(home[None]))) < 1e-9 * scale
    three = lambda q: _concurrency(*(x[:3] for x in m.distal_lines(q)))  # noqa: E731
    found = 0
    for s in slices(m, seed=6, count=6, half=2.0):
        roots, _ = s.sign_roots(lambda qs: np.array([three(q) for q in qs]))
        for t in roots:
            q = s.q(t)
            sub = np.vstack(m.leg_wrenches(q)[:3])
            assert relative_sigma(sub, 3) < 1e-7  # the 3-RRR of legs 1-3 is singular ...
            if m.gap(q) > 1e-3:  # ... the 4-RRR is not, and gasing agrees
                assert np.max(np.abs(f(q[None]))) > 1e-6 * scale
                found += 1
    assert found >= 2, found


@needs_engine("planar_3rpr")
def test_planar_3rpr_singular_curve_is_a_conic_at_fixed_orientation():
    """Sefrioui & Gosselin 1995: for a fixed φ the singular set is quadratic in (x, y)."""
    an = derived("planar_3rpr")
    x, y, phi = (an.symbol(n) for n in ("x", "y", "phi"))
    for c, s in ((sp.Rational(3, 5), sp.Rational(4, 5)), (sp.Rational(-5, 13), sp.Rational(12, 13))):
        fixed = sp.expand(an.condition.subs({sp.cos(phi): c, sp.sin(phi): s}))
        assert sp.Poly(fixed, x, y).total_degree() == 2


@needs_engine("planar_3rpr")
def test_planar_3rpr_singular_iff_the_legs_are_concurrent():
    """Merlet 2006: type II iff the three leg lines A_j C_j are concurrent or parallel."""
    an, m = derived("planar_3rpr"), model("planar_3rpr")
    _roots_agree(an, m, lambda q: _concurrency(*m.points(q)), seed=3)


# -- spherical ----------------------------------------------------------------------


@needs_engine("agile_eye")
def test_agile_eye_home_is_isotropic_and_its_singularities_are_folded_legs():
    """Gosselin & Hamel 1994: the home orientation is isotropic (the rows w_i × v_i of the
    Gosselin–Angeles matrix are orthonormal). Away from the legs' own singularities
    (v_i ∥ u_i, a leg folded: a codimension-2 set, so no polynomial factor of its own) the
    determinant keeps its sign: the condition never changes sign; at a folded leg (a quarter
    turn about a base axis) it vanishes, gasing reports that leg singular, and so does the
    independent model."""
    an, m = derived("agile_eye"), model("agile_eye")
    home = np.zeros(3)
    A = np.array([np.cross(w, v) for _, w, v in m.axes(home)])
    assert np.allclose(A @ A.T, np.eye(3))
    assert m.gap(home) == pytest.approx(1.0)
    cond = _cond(an)
    rng = np.random.default_rng(8)
    qs = rng.uniform(-np.pi, np.pi, size=(200, 3))
    values = cond(qs)
    assert np.all(values > 0) or np.all(values < 0)
    scale = np.max(np.abs(values))
    for q in ([0.0, 0.0, np.pi / 2], [np.pi / 2, 0.0, 0.0], [0.3, 0.0, -np.pi / 2]):
        q = np.array(q)
        legs = m.leg_gaps(q)
        folded = str(int(np.argmin(legs)) + 1)
        assert min(legs) < 1e-12 and m.gap(q) < 1e-12
        assert abs(cond(q)) < 1e-12 * scale
        ev = an.evaluate(dict(zip(m.names, q)))
        assert ev["singular"] and [leg for leg, _ in ev["leg_singular"]] == [folded]


@needs_engine("agile_eye")
def test_agile_eye_reduced_condition_is_the_gosselin_angeles_determinant():
    an, m = derived("agile_eye"), model("agile_eye")
    reduced = function_of(an, an.reduced)
    rng = np.random.default_rng(9)
    ratios = []
    for q in rng.uniform(-np.pi, np.pi, size=(12, 3)):
        A = np.array([np.cross(w, v) for _, w, v in m.axes(q)])
        ratios.append(float(reduced(q)) / np.linalg.det(A))
    assert np.ptp(ratios) < 1e-8 * max(abs(r) for r in ratios)


# -- spatial ------------------------------------------------------------------------


def _tsai_det_d(m, q):
    return np.linalg.det(m.leg_directions(q))


def _tsai_det_c(m, q):
    return np.linalg.det(np.array([np.cross(s, n) for _, _, s, n, _ in m.geometry(q)]))


@needs_engine("tsai_3upu")
def test_tsai_3upu_condition_is_leg_directions_times_constraint_couples():
    """Tsai & Joshi 2000, Zlatanov et al. 2002: the actuation singularity (leg directions
    coplanar) and the constraint singularity (the couples s_i × n_i dependent)."""
    an, m = derived("tsai_3upu"), model("tsai_3upu")
    _roots_agree(an, m, lambda q: _tsai_det_d(m, q) * _tsai_det_c(m, q), seed=4)


@needs_engine("tsai_3upu")
def test_tsai_3upu_constraint_singularity_loses_a_constraint():
    """Where the couples are dependent (z ≠ 0: in this symmetric design the leg directions
    are coplanar only for z = 0) gasing's constraint conditions all vanish, gasing reports a
    constraint singularity and the independent constraint wrenches lose rank; at regular
    configurations no constraint is lost."""
    an, m = derived("tsai_3upu"), model("tsai_3upu")
    constraint = an.lambdify("constraint")
    rng = np.random.default_rng(10)
    qs = np.array([m.sample(rng) for _ in range(20)])
    values = np.max(np.abs(constraint(*qs.T)), axis=0)
    scale = np.median(values)
    assert np.all(values > 1e-6 * scale)
    assert all(m.constraint_gap(q) > 1e-4 for q in qs)
    assert not any(an.evaluate(dict(zip(m.names, q)))["constraint_singular"] for q in qs[:5])
    seen = 0
    for s in slices(m, seed=12, count=6, half=2.0):
        roots, _ = s.sign_roots(lambda qs: np.array([_tsai_det_c(m, q) for q in qs]))
        for t in roots:
            q = s.q(t)
            if abs(q[2]) < 1e-6:
                continue
            assert np.max(np.abs(constraint(*q))) < 1e-7 * scale
            assert m.constraint_gap(q) < 1e-7
            assert an.evaluate(dict(zip(m.names, q)))["constraint_singular"]
            seen += 1
    assert seen >= 2, seen


@needs_engine("octahedral_gough_stewart")
def test_octahedral_rotation_about_z_is_z_cubed_cos_psi():
    """Fichter 1986 / Merlet: x = y = θ = φ = 0 gives constant · z³ · cos ψ — singular at
    ψ = ±90° at every height."""
    an, m = derived("octahedral_gough_stewart"), model("octahedral_gough_stewart")
    s = {n: an.symbol(n) for n in ("x", "y", "z", "psi", "theta", "phi")}
    restricted = an.condition.subs({s["x"]: 0, s["y"]: 0}).subs(
        {sp.cos(s["theta"]): 1, sp.sin(s["theta"]): 0, sp.cos(s["phi"]): 1, sp.sin(s["phi"]): 0}
    )
    ratio = sp.simplify(restricted / (s["z"] ** 3 * sp.cos(s["psi"])))
    assert ratio.is_number and ratio != 0
    for z in (0.4, 1.0, 2.5):
        assert m.gap(np.array([0, 0, z, np.pi / 2, 0, 0])) < 1e-12
        assert m.gap(np.array([0, 0, z, 0.3, 0, 0])) > 1e-2


@needs_engine("general_gough_stewart")
def test_general_gough_stewart_condition_is_the_line_determinant():
    """Merlet 1989: singular iff the six leg lines are dependent; gasing's condition is
    the determinant of their Plücker coordinates up to a constant."""
    an, m = derived("general_gough_stewart"), model("general_gough_stewart")
    cond = _cond(an)
    rng = np.random.default_rng(13)
    ratios = [float(cond(q)) / np.linalg.det(m.lines(q)) for q in (m.sample(rng) for _ in range(12))]
    assert np.ptp(ratios) < 1e-7 * max(abs(r) for r in ratios)


def test_three_prs_constraint_wrenches_are_forces_through_the_spheres_along_the_r_axes():
    """Carretero et al. 2000 / Tsai 1999: a P-R-S leg's constraint is a force through its
    sphere centre parallel to its R axis."""
    an, m = derived("three_prs"), model("three_prs")
    rng = np.random.default_rng(14)
    q = m.sample(rng)
    subs = {an.symbol(n): v for n, v in zip(m.names, q)}
    T = m.spheres(q)
    for j, leg in enumerate(("1", "2", "3")):
        (w,) = an.wrenches_of_constraint(leg).values()
        w = np.array([float(sp.sympify(c).xreplace(subs)) for c in w])
        f, moment = w[:3], w[3:]
        assert np.linalg.norm(np.cross(unit(f), m.u[j])) < 1e-9
        assert np.allclose(moment, np.cross(T[j], f), atol=1e-9 * np.linalg.norm(f))


def test_schoenflies_leg_constraint_is_two_couples_normal_to_z():
    """Kong & Gosselin 2004: the R-R-R-P leg's wrench system of constraint is the two
    couples normal to the rotation axis z, which leaves three translations and the rotation
    about z."""
    an, m = derived("schoenflies_rrrp_3ups"), model("schoenflies_rrrp_3ups")
    rng = np.random.default_rng(15)
    q = m.sample(rng)
    subs = {an.symbol(n): v for n, v in zip(m.names, q)}
    wrenches = [np.array([float(sp.sympify(c).xreplace(subs)) for c in w]) for w in an.wrenches_of_constraint("1").values()]
    assert len(wrenches) == 2
    for w in wrenches:
        assert np.linalg.norm(w[:3]) < 1e-9 * np.linalg.norm(w)  # no force: a couple
        assert abs(w[5]) < 1e-9 * np.linalg.norm(w)  # normal to z
    assert relative_sigma(np.array(wrenches), 2) > 1e-3


@needs_engine("tsai_3upu")
def test_tsai_3upu_leg_factors_vanish_where_a_leg_is_along_its_first_u_axis():
    """A U-P-U leg of Tsai's design degenerates where its direction d_i is parallel to its
    first U axis s_i (then n_i = s_i × d_i = 0): a codimension-2 set, so its leg factor is a
    sum of squares (no sign change). There the factor vanishes, gasing reports that leg,
    and the leg's own screws are dependent in the independent model."""
    an, m = derived("tsai_3upu"), model("tsai_3upu")
    legs = [function_of(an, f.expr) for f in an.leg_factors]
    assert len(legs) == 3
    rng = np.random.default_rng(16)
    scale = max(abs(float(g(m.sample(rng)))) for g in legs)
    for i in range(3):
        for t in (0.7, -1.3):
            q = m.A[i] - m.B[i] + t * m.s[i]
            gaps = m.leg_gaps(q)
            assert gaps[i] < 1e-12 and min(np.delete(gaps, i)) > 1e-3
            assert sum(abs(float(g(q))) < 1e-12 * scale for g in legs) == 1
            ev = an.evaluate(dict(zip(m.names, q)))
            assert [leg for leg, _ in ev["leg_singular"]] == [str(i + 1)]


@needs_engine("agile_eye")
def test_agile_eye_joint_rates_are_the_spherical_chains_own():
    """A platform rotation ω about the centre: leg i's rates solve θ̇_u u + θ̇_w ŵ + θ̇_v v = ω
    (angular velocities of a spherical chain add), solved here with the model's own axes.
    (joint_rates refused every spherical twist before, and screws_at put ω where a planar twist
    goes: both took a 3-D space to be planar; an axis given as a cross product of directions
    gave a rate per |u × v| instead of per unit axis.)"""
    an, m = derived("agile_eye"), model("agile_eye")
    rng = np.random.default_rng(11)
    for q in rng.uniform(-1.0, 1.0, size=(6, 3)):
        omega = rng.normal(size=3)
        rates = an.joint_rates(dict(zip(m.names, q)), [*omega, 0.0, 0.0, 0.0])
        screws = an.screws_at(dict(zip(m.names, q)))
        for i, (u, w, v) in enumerate(m.axes(q)):
            # the joint screws are the model's lines through the centre (the origin): (axis; 0)
            for name, axis in ((f"{i + 1}u", u), (f"{i + 1}v", v)):
                np.testing.assert_allclose(screws[str(i + 1)][name], [*axis, 0.0, 0.0, 0.0], atol=1e-12)
            w = w / np.linalg.norm(w)
            expected = np.linalg.solve(np.column_stack([u, w, v]), omega)
            got = rates[str(i + 1)]
            leg = str(i + 1)
            assert got[f"{leg}u"] == pytest.approx(expected[0], abs=1e-9)
            assert got[f"{leg}v"] == pytest.approx(expected[2], abs=1e-9)
            assert got[f"{leg}w"] == pytest.approx(expected[1], abs=1e-9)
    # a twist that is not a rotation about the centre is refused, naming the centre
    with pytest.raises(ConfigurationError, match="rotation about its centre"):
        an.joint_rates(dict(zip(m.names, (0.1, 0.2, 0.3))), [0.1, 0.2, 0.3, 1.0, 0.0, 0.0])
