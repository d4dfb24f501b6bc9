"""Trajectory checks and design scans (gasing.regions.path, .scan) against the independent model."""

import io
import json

import independent as ind
import numpy as np
import pytest
import sympy as sp

import gasing
from gasing import paper
from gasing.cli import main
from gasing.errors import ConfigurationError
from gasing.export import codegen
from gasing.regions import RegionError
from gasing.regions.scan import sample_configurations

NAMES = ["theta1", "theta2", "d3", "theta4", "theta5"]
SCAN_BOX = {"theta1": (-0.3, 0.3), "theta2": (-0.3, 0.3), "d3": (1.0, 2.0), "theta4": (-0.3, 0.3), "theta5": (-0.3, 0.3)}


def _fig4b(an):
    b = paper.fig4_configurations(an)["b"]
    return np.array([b[n] for n in NAMES])


def _independent_roots(a, b, n=4001):
    """Roots τ of det(q(τ)), q = a + τ (b - a), by sign changes on a grid then bisection."""
    f = lambda t: ind.rrprr_reciprocal_det(*(a[None] + np.atleast_1d(t)[:, None] * (b - a)[None]).T)  # noqa: E731
    ts = np.linspace(0, 1, n)
    v = f(ts)
    out = []
    for k in np.flatnonzero(np.sign(v[:-1]) * np.sign(v[1:]) < 0):
        lo, hi = ts[k], ts[k + 1]
        for _ in range(100):
            m = 0.5 * (lo + hi)
            if np.sign(f(m)[0]) == np.sign(v[k]):
                lo = m
            else:
                hi = m
        out.append(0.5 * (lo + hi))
    return out


@pytest.mark.slow
def test_crossings_agree_with_the_independent_root(rrprr_numeric):
    q = _fig4b(rrprr_numeric)
    rng = np.random.default_rng(0)
    for _ in range(6):
        d = rng.normal(size=5) * np.array([0.1, 0.1, 0.3, 0.1, 0.1])
        a, b = q - 0.37 * d, q + 0.63 * d
        result = rrprr_numeric.check_path([a, b])
        roots = _independent_roots(a, b)
        crossings = [c for c in result.crossings if c.kind == "crossing"]
        assert len(roots) >= 1 and len(crossings) == len(roots)
        for c, r in zip(crossings, roots):
            assert abs(c.t - r) < 1e-9
            assert ind.rrprr_gap(*(c.configuration[n] for n in NAMES)) < 1e-7
        assert not result.free and result.status == "singular" and result.min_distance < 1e-7


@pytest.mark.slow
def test_many_waypoints_every_crossing_and_its_twist(rrprr_numeric):
    q = _fig4b(rrprr_numeric)
    s = np.linspace(0, 1, 401)[:, None]
    path = q + 0.4 * np.sin(6 * np.pi * s) * np.array([0, 0, 1.0, 0, 0]) + (s - 0.5) * np.array([0.1, 0, 0, 0.05, 0])
    result = rrprr_numeric.check_path(path)
    expected = []
    for k in range(len(path) - 1):
        expected += [(k + r) / (len(path) - 1) for r in _independent_roots(path[k], path[k + 1], n=101)]
    got = [c.t for c in result.crossings if c.kind == "crossing"]
    assert len(got) == len(expected) >= 4
    assert np.max(np.abs(np.array(got) - np.array(expected))) < 1e-9
    # the uncontrollable twist at the crossings is a general screw (Fig. 4b), as evaluate says
    for c in result.crossings:
        assert c.twist is not None and c.twist.kind == "screw"
        assert c.twist == rrprr_numeric.uncontrollable_twist(c.configuration)


def test_a_free_path_has_no_sign_change_on_a_fine_grid(rrprr_numeric):
    a = np.array([0.3, 0.5, 1.4, 0.2, 0.1])
    b = np.array([0.4, 0.6, 1.6, 0.3, 0.2])
    result = rrprr_numeric.check_path([a, b])
    assert result.free and result.status == "free" and result.crossings == []
    t = np.linspace(0, 1, 100_000)[:, None]
    det = ind.rrprr_reciprocal_det(*(a + t * (b - a)).T)
    assert np.all(det > 0) or np.all(det < 0)
    gaps = [ind.rrprr_gap(*(a + s * (b - a))) for s in np.linspace(0, 1, 11)]
    assert result.min_distance == pytest.approx(min(gaps), rel=0.5)


def test_a_path_along_the_fig4a_family_touches_everywhere(rrprr_numeric):
    result = rrprr_numeric.check_path([[0, 0, 1.2, 0, 0], [0, 0, 1.8, 0, 0]])
    assert [c.kind for c in result.crossings] == ["touch"] and result.crossings[0].verified
    assert result.crossings[0].twist.kind == "rotation" and result.status == "singular"


@pytest.mark.slow
def test_a_callable_path_with_its_derivative(rrprr_numeric):
    q, d = _fig4b(rrprr_numeric), np.array([0.1, 0.05, 0.4, -0.05, 0.1])
    fn = lambda t: q + (t - 0.5) * d + 0.01 * np.sin(3 * t)  # noqa: E731
    dfn = lambda t: d + 0.03 * np.cos(3 * t)  # noqa: E731
    result = rrprr_numeric.check_path(fn, derivative=dfn, speed=np.abs(d) + 0.03)
    assert result.certified and len(result.crossings) == 1
    t = result.crossings[0].t
    assert ind.rrprr_gap(*fn(t)) < 1e-7
    dense = rrprr_numeric.check_path(np.array([fn(s) for s in np.linspace(0, 1, 4001)]))
    assert abs(dense.crossings[0].t - t) < 1e-6
    with pytest.raises(RegionError, match="derivative"):
        rrprr_numeric.check_path(fn)


def test_paths_leaving_the_closure_are_errors(four_bar_numeric):
    t1 = np.linspace(0.2, 1.2, 500)
    t2 = np.array([max(ind.four_bar_theta2(t)) for t in t1])
    ok = four_bar_numeric.check_path(np.stack([t1, t2], axis=1))
    assert ok.free  # the open assembly between θ1 = 0.2 and 1.2 has no dead position
    bad = np.stack([t1, t2], axis=1)
    bad[7, 1] += 0.01
    with pytest.raises(ConfigurationError, match=r"waypoint 7 .* leaves the closure '\|C - D\| = c'"):
        four_bar_numeric.check_path(bad)
    with pytest.raises(RegionError, match="at least two"):
        four_bar_numeric.check_path(bad[:1])


def test_scan_matches_the_generated_module_and_the_independent_model(rrprr):
    r_b, r_p = np.array([1.5, 2.0, 3.0]), np.array([0.5, 1.0])
    n = 3000
    result = rrprr.scan({"r_b": r_b, "r_p": r_p}, SCAN_BOX, samples=n, eps=1e-3)
    assert result.min_distance.shape == (3, 2) and result.designs["r_b"][2, 0] == 3.0
    x = sample_configurations(rrprr, SCAN_BOX, n)
    module = {}
    exec(compile(codegen.python_source(rrprr), "<generated>", "exec"), module)  # gasing's own generated code
    terms = sp.lambdify([*rrprr.variables, *rrprr.free_parameters],
                        sp.Add(*[abs(t) for t in sp.Add.make_args(sp.expand(rrprr.condition))]), "numpy")
    for i, rb in enumerate(r_b):
        for j, rp in enumerate(r_p):
            F = module["condition"](*x.T, r_b=rb, r_p=rp)
            A = terms(*x.T, rb, rp)
            rho = np.abs(F) / A
            assert result.min_distance[i, j] == pytest.approx(rho.min(), rel=1e-9)
            assert result.singular_fraction[i, j] == np.mean(rho < 1e-3)
            det = ind.rrprr_reciprocal_det(*x.T, r_b=rb, r_p=rp)  # = const · d3 · r_b r_p² · F, d3 > 0
            clear = np.abs(F) > 1e-9 * A
            assert result.sign_change[i, j] == (np.any(det[clear] > 0) and np.any(det[clear] < 0))


def _same_table(a: str, b: str) -> None:
    """Two scan CSVs: the same designs, counts and signs exactly, distances ρ = |F| / Σ|terms|
    (at most 1) to 1e-13 absolute: ρ's own rounding error is about terms × ε ≈ 1e-14, and a dask
    worker's ρ differed from this process's by up to 6e-17 (in CI with numpy 1.24)."""
    rows_a, rows_b = [r.split(",") for r in a.splitlines()], [r.split(",") for r in b.splitlines()]
    assert len(rows_a) == len(rows_b) > 1 and rows_a[0] == rows_b[0]
    for ra, rb in zip(rows_a[1:], rows_b[1:]):
        for head, x, y in zip(rows_a[0], ra, rb):
            if head == "min_distance":
                assert abs(float(x) - float(y)) <= 1e-13, head
            else:
                assert x == y, head


@pytest.mark.slow
def test_dask_and_numpy_scans_are_identical(rrprr):
    pytest.importorskip("distributed")
    params = {"r_b": np.linspace(1.5, 3.0, 7), "r_p": np.linspace(0.5, 1.5, 5)}
    local = rrprr.scan(params, SCAN_BOX, samples=20_000)
    dask = rrprr.scan(params, SCAN_BOX, samples=20_000, workers=2, processes=False)
    assert dask.backend == "dask" and local.backend == "numpy"
    for name in ("singular_fraction", "sign_change"):
        assert np.array_equal(getattr(local, name), getattr(dask, name)), name
    np.testing.assert_allclose(local.min_distance, dask.min_distance, rtol=0, atol=1e-13)
    out_l, out_d = io.StringIO(), io.StringIO()
    local.to_csv(out_l)
    dask.to_csv(out_d)
    _same_table(out_l.getvalue(), out_d.getvalue())
    # the command line on an existing cluster, by address
    from distributed import LocalCluster

    box = [f"{n}={a}:{b}" for n, (a, b) in SCAN_BOX.items()]
    with LocalCluster(n_workers=1, threads_per_worker=1, processes=False, dashboard_address=None) as cluster:
        code, out, _ = run("scan", "rrprr_3sps", "--param", "r_b=1.5:3:7", "--param", "r_p=0.5:1.5:5", "--box", *box,
                           "--samples", "20000", "--scheduler", cluster.scheduler_address)
    assert code == 3
    _same_table(out, out_l.getvalue())


def test_scan_with_certification(rrprr):
    over = {"theta1": (0.3, 0.4), "theta2": (0.5, 0.6), "d3": (1.4, 1.6), "theta4": (0.2, 0.3), "theta5": (0.1, 0.2)}
    result = rrprr.scan({"r_b": [2.0, 2.5]}, over, samples=500, certify=True, certify_depth=3)
    for k, rb in enumerate((2.0, 2.5)):
        direct = rrprr.certify(over, depth=3, parameters={"r_b": rb}).fractions["free"]
        assert result.certified_free[k] == direct
        assert not result.sign_change[k] or direct < 1.0


def test_scan_errors(rrprr, rrprr_numeric, four_bar):
    with pytest.raises(RegionError, match="r_b was substituted .numeric=True."):
        rrprr_numeric.scan({"r_b": [1, 2]}, SCAN_BOX)
    with pytest.raises(RegionError, match="loop closures"):
        four_bar.scan({"a": [1, 2]}, {"theta1": (0, 1), "theta2": (0, 1)})
    with pytest.raises(RegionError, match="no range for d3"):
        rrprr.scan({"r_b": [1, 2]}, {k: v for k, v in SCAN_BOX.items() if k != "d3"})


# -- command line ------------------------------------------------------------------------


def run(*argv):
    out, err = io.StringIO(), io.StringIO()
    return main(list(argv), stdout=out, stderr=err), out.getvalue(), err.getvalue()


BOX4A = ["theta1=-0.05:0.05", "theta2=-0.05:0.05", "theta4=-0.05:0.05", "theta5=-0.05:0.05", "d3=1.4:1.6"]


def test_cli_certify_statuses():
    code, out, _ = run("certify", "rrprr_3sps", "--box", *BOX4A, "--depth", "6")
    assert code == 3 and "singular" in out and "witness" in out
    code, out, _ = run("certify", "rrprr_3sps", "--box", "theta1=0.3:0.4", "theta2=0.5:0.6", "theta4=0.2:0.3",
                       "theta5=0.1:0.2", "d3=1.4:1.6", "--json")
    data = json.loads(out)
    assert code == 0 and data["status"] == "free" and data["fractions"]["free"] == 1.0
    code, out, _ = run("certify", "four_bar", "--box", "theta1=-0.1:0.1", "theta2=-0.1:0.1", "c=1.001:1.01",
                       "--kinds", "constraint", "--depth", "0")
    assert code == 4 and "undecided" in out
    code, _, err = run("certify", "rrprr_3sps", "--box", "theta1=0.3", "--depth", "2")
    assert code == 2 and err.count("\n") == 1 and "NAME=LO:HI" in err
    code, _, err = run("certify", "rrprr_3sps", "--box", *BOX4A[:4])  # a box that does not fit: a runtime failure
    assert code == 1 and "no range for d3" in err and err.count("\n") <= 3
    code, _, err = run("certify", "rrprr_3sps", "--box", *BOX4A, "theta1=0:1")
    assert code == 2 and "given twice" in err


def test_cli_path(tmp_path):
    f = tmp_path / "p.csv"
    f.write_text("theta1,theta2,d3,theta4,theta5\n0.3,0.2,0.6,0.2,-0.3\n0.3,0.2,1.2,0.2,-0.3\n")
    code, out, _ = run("path", "rrprr_3sps", "--waypoints", str(f), "--json")
    data = json.loads(out)
    assert code == 3 and data["crossings"][0]["kind"] == "crossing"
    assert abs(data["crossings"][0]["configuration"]["d3"] - paper.fig4_configurations(
        gasing.analyze(gasing.models.rrprr_3sps(), numeric=True))["b"]["d3"]) < 1e-9
    f.write_text("theta1,theta2,d3,theta4,theta5\n0.3,0.5,1.4,0.2,0.1\n0.4,0.6,1.6,0.3,pi/16\n")
    code, out, _ = run("path", "rrprr_3sps", "--waypoints", str(f))
    assert code == 0 and "free" in out
    f.write_text("theta1,theta2,d3,theta4,theta5\n0.3,0.5,1.4,0.2,0.1\n0.4,0.6,x1,0.3,0.2\n")
    code, _, err = run("path", "rrprr_3sps", "--waypoints", str(f))
    assert code == 1 and "line 3, column d3" in err and err.count("\n") == 1


def test_cli_scan(tmp_path):
    out_file = tmp_path / "scan.csv"
    box = ["theta1=-0.3:0.3", "theta2=-0.3:0.3", "theta4=-0.3:0.3", "theta5=-0.3:0.3", "d3=1:2"]
    code, out, err = run("scan", "rrprr_3sps", "--param", "r_b=1.5:3:3", "--param", "r_p=0.5:1.5:2", "--box", *box,
                         "--samples", "2000", "-o", str(out_file))
    lines = out_file.read_text().splitlines()
    assert code == 3 and lines[0] == "r_b,r_p,min_distance,singular_fraction,sign_change" and len(lines) == 7
    assert "scan of 6 designs" in err and out == ""
    code, _, err = run("scan", "rrprr_3sps", "--param", "r_b=1.5:3", "--box", *box)
    assert code == 2 and "NAME=LO:HI:N" in err


def _four_bar_by_rocker(psi, a=2.0, b=2.0, c=2.0, d=3.0, branch=1):
    """(θ1, θ2) on the closure for the rocker angle ψ (C = D + c(cos ψ, sin ψ)), independently."""
    C = np.array([d + c * np.cos(psi), c * np.sin(psi)])
    L = np.linalg.norm(C)
    beta = np.arccos((a * a + L * L - b * b) / (2 * a * L))
    t1 = np.arctan2(C[1], C[0]) + branch * beta
    B = a * np.array([np.cos(t1), np.sin(t1)])
    t2 = np.arctan2(*(C - B)[::-1]) - t1
    return t1, float(np.angle(np.exp(1j * t2)))


def test_a_four_bar_path_on_the_closure_through_a_dead_position(four_bar_numeric):
    """Along the closure (parametrised by the rocker), the crank reaches its dead position
    cos θ1 = -1/4 where D, C, B are collinear; the crossing agrees with the collinearity
    of the independent model's points on the same piecewise-linear path."""
    psi_dead = np.arctan2(*(np.array([2 * np.cos(np.arccos(-0.25)), 2 * np.sin(np.arccos(-0.25))]) - [3, 0])[::-1])
    psis = psi_dead + np.linspace(-0.3, 0.3, 301)
    P = np.array([_four_bar_by_rocker(p) for p in psis])
    result = four_bar_numeric.check_path(P)
    crossings = [c for c in result.crossings if c.kind == "crossing"]
    assert len(crossings) == 1

    def collinear(x):  # z of (C - B) × (D - C): zero iff D, C, B are collinear
        _, B, C, D = ind.four_bar_points(x[0], x[1])
        return float(np.cross(C - B, D - C)[2])

    k = crossings[0].segment
    lo, hi = 0.0, 1.0
    seg = lambda t: P[k] + t * (P[k + 1] - P[k])  # noqa: E731
    s0 = np.sign(collinear(seg(0.0)))
    for _ in range(100):
        m = 0.5 * (lo + hi)
        lo, hi = (m, hi) if np.sign(collinear(seg(m))) == s0 else (lo, m)
    assert abs(crossings[0].t - (k + 0.5 * (lo + hi)) / (len(P) - 1)) < 1e-9
    assert abs(np.cos(crossings[0].configuration["theta1"]) + 0.25) < 1e-5  # the polyline is near the closure


@pytest.mark.slow
def test_scan_pictures_have_an_honest_scale_and_cross_out_sign_changes(rrprr):
    """Issue #20: the share of free samples on 0..1 (a 98 % share is not the top of the scale),
    distances from 0, the unit said; the designs with a sign change (a certain singularity)
    crossed out where the data says so."""
    pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure

    result = rrprr.scan({"r_b": [1.0, 2.0, 3.0], "r_p": [0.5, 1.5]}, SCAN_BOX, samples=400, eps=1e-3)
    for values, top in (("free_fraction", 1.0), ("min_distance", float(np.nanmax(result.min_distance)))):
        ax = Figure().add_subplot()
        result.plot(values, ax=ax)
        mesh = ax.collections[0]
        assert mesh.get_clim() == (0.0, top)
        label = ax.figure.axes[-1].get_ylabel()  # the colour bar's
        assert ("share" in label) if values == "free_fraction" else ("unitless" in label)
        crossed = [line for line in ax.lines if line.get_marker() == "x"]
        changed = np.asarray(result.sign_change).astype(bool)
        assert (len(crossed[0].get_xdata()) if crossed else 0) == int(changed.sum())
