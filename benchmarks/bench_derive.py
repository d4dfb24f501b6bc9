"""Derivation speed of the 5-dof manipulator's closed form, beside fair baselines, in one run.

    python benchmarks/bench_derive.py [--repeat N] [--skip-naive] [--skip-three-rps]

Every row is printed beside its baseline, measured in this run on this machine, warm
against warm (median of N calls in one process) and cold against cold (the first call in
a fresh process, imports excluded, sympy's caches empty):

* **like-for-like, the reduced condition** (``numeric=True``: r_b = 2, r_p = 1):
  gasing's engine (``gasing.singularity.derive.derive(...).reduced``: joint screws by
  motors, the legs' duals, Eq. (27) in gasing's ring) against

  - the best sympy pipeline a competent user would write for the same polynomial: the
    3×3 reciprocal-product matrix det[¹S_i ∘ ʲC] (i = 2, 4, 5; j = 2, 3, 4) built from
    rotation matrices directly in a sympy ``PolyRing`` over QQ[c1, s1, c2, s2, c4, s4, c5,
    s5, d3, √3] (lex), its determinant written out, and the normal form by ``rem`` on
    {c² + s² − 1, √3² − 3}; the same with a ``DomainMatrix`` over that ring and its ``det``;
  - the same determinant and reduction written by hand in python-flint (``fmpq_mpoly``,
    ``divmod`` by each relation);
* **full analysis**: ``gasing.analyze`` (reduced condition, factored, classified,
  constraints) of the 5-dof manipulator and of the 3-RPS;
* **naive** (labelled so): the old baseline — trigonometric sympy entries, Berkowitz
  determinant, ``expand``, ``reduced`` to the normal form;
* the literal Eq. (15) with galgebra at exact rational configurations (verification path).

Each result is checked to be the same polynomial as gasing's reduced condition in this
run: equal up to a rational constant and the leg factors ``analyze`` reports (the engine
splits a leg's content, d3 here, off the reduced condition; the determinant keeps it).
"""

from __future__ import annotations

import argparse
import os
import platform
import statistics
import subprocess
import sys
import time

import sympy as sp

NAMES = ("c1", "s1", "c2", "s2", "c4", "s4", "c5", "s5", "d3", "r3")  # r3 = sqrt(3)
GOALS = {"like_for_like": 10.0, "flint_ratio": 1.5, "analyze_5dof": 0.015, "analyze_3rps": 0.25}


def machine():
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    import numpy

    try:
        import flint

        fl = flint.__version__
    except ImportError:  # pragma: no cover
        fl = "absent"
    import gasing

    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    return (f"{cpu}, {os.cpu_count()} cpus, load average {load}; python {platform.python_version()}, gasing {gasing.__version__}, "
            f"sympy {sp.__version__}, numpy {numpy.__version__}, python-flint {fl}")


#: CPU seconds (median, ``time.process_time``) of the last measurement of each function timed,
#: by its label: the machine may be shared, and wall time then measures the others' load.
CPU: dict[str, float] = {}


def median_time(f, repeat, label=None):
    times, cpus, out = [], [], None
    for _ in range(repeat):
        t, c = time.perf_counter(), time.process_time()
        out = f()
        times.append(time.perf_counter() - t)
        cpus.append(time.process_time() - c)
    if label:
        CPU[label] = statistics.median(cpus)
    return statistics.median(times), out


def cold(statement, setup):
    """Seconds of ``statement`` as the first call in a fresh process (``setup`` not timed)."""
    code = f"{setup}\nimport time\nt = time.perf_counter()\n{statement}\nprint(time.perf_counter() - t)"
    path = os.path.abspath(__file__)
    run = subprocess.run([sys.executable, "-c", f"import sys; sys.path.insert(0, {os.path.dirname(path)!r})\n{code}"],
                         capture_output=True, text=True, check=True)
    return float(run.stdout.split()[-1])


# -- the geometry, written once for any ring -----------------------------------------------


def reciprocal_matrix(gens, one):
    """det[¹S_i ∘ ʲC] entries (i = 2, 4, 5; j = 2, 3, 4) from rotation matrices with entries in
    any commutative ring: ``gens`` = (c1, s1, c2, s2, c4, s4, c5, s5, d3, r3), r3 = √3;
    r_b = 2, r_p = 1 (docs/design.md §4)."""
    c1, s1, c2, s2, c4, s4, c5, s5, d3, r3 = gens
    zero = 0 * one

    def mat(a, b):
        return [[sum((a[i][k] * b[k][j] for k in range(3)), zero) for j in range(3)] for i in range(3)]

    def vec(a, v):
        return [sum((a[i][k] * v[k] for k in range(3)), zero) for i in range(3)]

    def cross(a, b):
        return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

    def dot(a, b):
        return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]

    rz = [[c1, -s1, zero], [s1, c1, zero], [zero, zero, one]]
    rx2 = [[one, zero, zero], [zero, c2, -s2], [zero, s2, c2]]
    rx4 = [[one, zero, zero], [zero, c4, -s4], [zero, s4, c4]]
    ry5 = [[c5, zero, s5], [zero, one, zero], [-s5, zero, c5]]
    r12 = mat(rz, rx2)
    r4 = mat(r12, rx4)
    rp = mat(r4, ry5)
    w = [r12[i][2] * d3 for i in range(3)]
    u2, u4, u5 = [rz[i][0] for i in range(3)], [r12[i][0] for i in range(3)], [r4[i][1] for i in range(3)]
    screws = [(u2, [zero] * 3), (u4, cross(w, u4)), (u5, cross(w, u5))]
    half = one / 2
    # (cos α, sin α) for α = 90°, 210°, 330°
    dirs = [(zero, one), (-r3 * half, -half), (r3 * half, -half)]
    lines = []
    for ca, sa in dirs:
        e = [ca, sa, zero]
        base = [2 * x for x in e]
        top = [a + b for a, b in zip(w, vec(rp, e))]
        f = [a - b for a, b in zip(top, base)]
        lines.append((f, cross(base, f)))
    return [[dot(v, m) + dot(b, f) for f, m in lines] for v, b in screws]


def det3(m):
    return (m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]))


# -- baselines -----------------------------------------------------------------------------


def sympy_ring():
    from sympy.polys.orderings import lex
    from sympy.polys.rings import ring

    R, *gens = ring(",".join(NAMES), sp.QQ, lex)
    relations = [gens[i] ** 2 + gens[i + 1] ** 2 - 1 for i in (0, 2, 4, 6)] + [gens[9] ** 2 - 3]
    return R, gens, relations


def sympy_polyring_pipeline(R, gens, relations):
    """PolyRing: the 3×3 determinant written out, then ``rem`` on the trig relations."""
    return det3(reciprocal_matrix(gens, R.one)).rem(relations)


def sympy_domainmatrix_pipeline(R, gens, relations):
    """DomainMatrix over QQ[c, s, ...]: ``det`` then ``rem``."""
    from sympy.polys.matrices import DomainMatrix

    m = DomainMatrix(reciprocal_matrix(gens, R.one), (3, 3), R.to_domain())
    return m.det().rem(relations)


def flint_ring():
    import flint

    ctx = flint.fmpq_mpoly_ctx.get(NAMES, "lex")
    gens = ctx.gens()
    relations = [gens[i] ** 2 + gens[i + 1] ** 2 - 1 for i in (0, 2, 4, 6)] + [gens[9] ** 2 - 3]
    return ctx, gens, relations


def flint_pipeline(ctx, gens, relations):
    """python-flint fmpq_mpoly: the same determinant, reduced by divmod on each relation
    (their leading monomials c², √3² are coprime, so one pass gives the normal form)."""
    p = det3(reciprocal_matrix(gens, ctx.from_dict({(0,) * len(NAMES): 1})))
    for g in relations:
        p = divmod(p, g)[1]
    return p


def naive_pipeline():
    """NAIVE: trigonometric sympy entries -> Berkowitz det -> expand -> reduced (lex)."""
    t1, t2, d3, t4, t5 = (sp.Symbol(n, real=True) for n in ("theta1", "theta2", "d3", "theta4", "theta5"))
    cs = {t: (sp.Symbol(f"c_{t.name}"), sp.Symbol(f"s_{t.name}")) for t in (t1, t2, t4, t5)}
    r = sp.Symbol("r")
    gens = [x for t in (t1, t2, t4, t5) for x in (sp.cos(t), sp.sin(t))] + [d3, sp.sqrt(3)]
    m = sp.Matrix(reciprocal_matrix(gens, sp.Integer(1)))
    det = sp.expand(m.det(method="berkowitz"))
    sub = {sp.cos(t): c for t, (c, _) in cs.items()} | {sp.sin(t): s for t, (_, s) in cs.items()}
    expr = sp.expand(det.xreplace(sub).subs(sp.sqrt(3), r))
    G = [c**2 + s**2 - 1 for c, s in cs.values()] + [r**2 - 3]
    symbols = [x for pair in cs.values() for x in pair] + [d3, r]
    _, rem = sp.reduced(expr, G, *symbols, order="lex")
    back = {c: sp.cos(t) for t, (c, _) in cs.items()} | {s: sp.sin(t) for t, (_, s) in cs.items()}
    return sp.expand(rem.xreplace(back).subs(r, sp.sqrt(3)))


# -- checks --------------------------------------------------------------------------------


def to_sympy_ring(expr, R):
    """A trigonometric expression of gasing's (cos(theta1), ..., sqrt(3)) in the baseline ring."""
    names = {"theta1": ("c1", "s1"), "theta2": ("c2", "s2"), "theta4": ("c4", "s4"), "theta5": ("c5", "s5")}
    sub = {}
    for f in expr.atoms(sp.cos, sp.sin):
        c, s = names[f.args[0].name]
        sub[f] = sp.Symbol(c if isinstance(f, sp.cos) else s)
    for s in expr.free_symbols:
        if s.name == "d3":
            sub[s] = sp.Symbol("d3")
    sub[sp.sqrt(3)] = sp.Symbol("r3")
    return R(sp.expand(expr.xreplace(sub)))


def same_up_to_constant(p, q):
    """p = k q for a non-zero rational k (ring elements of one ring)."""
    if not p or not q or len(p) != len(q):
        return False
    k = p.LC / q.LC
    return p == q * k


def same_up_to_factors(p, q, factors):
    """p = k · (a product of ``factors``) · q for a non-zero rational k: the determinant
    against gasing's reduced condition, whose leg contents (the factor d3, reported by
    ``analyze`` as a leg factor) the engine splits off."""
    if not p or not q:
        return False
    (quotient,), rest = p.div([q])
    if rest:
        return False
    for f in factors:
        while True:
            (qq,), rr = quotient.div([f])
            if rr or f.is_ground:
                break
            quotient = qq
    return quotient.is_ground and quotient != 0


def flint_to_sympy_ring(p, R):
    return R.from_dict({m: sp.QQ(int(c.numer()), int(c.denom())) for m, c in p.to_dict().items()})


# -- report --------------------------------------------------------------------------------


def verdict(ok):
    return "meets the goal" if ok else "MISSES the goal"


def solve_points(count, seed=1):
    """The 5-dof's singular d3 at ``count`` fixed angle sets: the exact, rigorous root isolation
    (``solve``'s: exact fixed values, flint) against the float univariate and numpy's roots
    (the numeric Eq. (27) root finding it replaced), and the whole ``solve`` with its rank test."""
    import numpy as np

    import gasing
    from gasing.singularity.factors import univariate_in
    from gasing.singularity.solve import exact_values, roots_of

    an = gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)
    ring, cond = an.derivation.ring, an.condition_element
    exact = cond.frozen()
    names = ("theta1", "theta2", "theta4", "theta5")
    points = [{an.symbol(n): float(v) for n, v in zip(names, p)}
              for p in np.random.default_rng(seed).uniform(-1, 1, size=(count, 4))]
    t = time.process_time()
    n_exact = sum(len(roots_of(exact.fix(exact_values(ring, an.diagnosis.parameters, f)), "d3", "length")) for f in points)
    t_exact = (time.process_time() - t) / count
    t = time.process_time()
    n_float = sum(len(univariate_in(ring, cond, an.symbol("d3"), ring.float_values(f))) for f in points)
    t_float = (time.process_time() - t) / count
    t = time.process_time()
    for f in points[: max(1, count // 10)]:
        an.solve("d3", {k.name: v for k, v in f.items()})
    t_solve = (time.process_time() - t) / max(1, count // 10)
    print(f"solve along d3 of rrprr_3sps at {count} fixed points (CPU ms per point; {machine()})")
    print(f"  exact, rigorous (flint)   {t_exact * 1e3:7.2f} ms   {n_exact} roots")
    print(f"  numeric (numpy roots)     {t_float * 1e3:7.2f} ms   {n_float} roots   (baseline)")
    print(f"  ratio {t_exact / t_float:.1f}x (goal <= 10x); whole solve() with the rank test {t_solve * 1e3:.2f} ms")
    return 0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--samples", type=int, default=10)
    ap.add_argument("--skip-naive", action="store_true")
    ap.add_argument("--skip-three-rps", action="store_true")
    ap.add_argument("--solve-points", type=int, default=0,
                    help="only time solve along d3 at this many fixed points: exact against numeric")
    args = ap.parse_args(argv)
    if args.solve_points:
        return solve_points(args.solve_points)
    import gasing
    from gasing.singularity.derive import derive

    print("gasing derivation benchmark: rrprr_3sps (5-dof), one process per cold figure")
    print(f"  {machine()}")
    print()

    # warm: one untimed call first in this process
    mech = gasing.models.rrprr_3sps()
    an = gasing.analyze(mech, numeric=True)
    R, gens, rel = sympy_ring()
    ctx, fgens, frel = flint_ring()
    flint_pipeline(ctx, fgens, frel), sympy_polyring_pipeline(R, gens, rel)

    t_gas, d = median_time(lambda: derive(gasing.models.rrprr_3sps(), numeric=True), args.repeat, "gasing")
    t_pr, p_pr = median_time(lambda: sympy_polyring_pipeline(R, gens, rel), args.repeat, "polyring")
    t_dm, p_dm = median_time(lambda: sympy_domainmatrix_pipeline(R, gens, rel), args.repeat, "domainmatrix")
    t_fl, p_fl = median_time(lambda: flint_pipeline(ctx, fgens, frel), args.repeat)
    reference = to_sympy_ring(d.ring.to_expr(d.reduced), R)
    known = [to_sympy_ring(f.expr, R) for f in an.factors if f.kind != "essential"]

    def same(p):
        return same_up_to_constant(p, reference) or same_up_to_factors(p, reference, known)

    checks = {
        "sympy PolyRing": same(p_pr),
        "sympy DomainMatrix": same(p_dm),
        "python-flint": same(flint_to_sympy_ring(p_fl, R)),
    }
    best_sympy = min(t_pr, t_dm)
    print(f"like-for-like: the reduced condition, numeric=True ({len(reference)} terms), warm, median of {args.repeat}")
    print(f"  gasing engine  derive(...).reduced            : {t_gas * 1e3:9.2f} ms")
    print(f"  sympy PolyRing, det written out + rem         : {t_pr * 1e3:9.2f} ms   same polynomial: {checks['sympy PolyRing']}")
    print(f"  sympy DomainMatrix det + rem                  : {t_dm * 1e3:9.2f} ms   same polynomial: {checks['sympy DomainMatrix']}")
    print(f"  python-flint by hand, det + divmod            : {t_fl * 1e3:9.2f} ms   same polynomial: {checks['python-flint']}")
    ratio = best_sympy / t_gas
    print(f"  gasing vs best sympy pipeline                 : {ratio:9.2f} x faster  (goal >= {GOALS['like_for_like']:.0f} x: "
          f"{verdict(ratio >= GOALS['like_for_like'])})")
    fr = t_gas / t_fl
    print(f"  gasing time / hand-written flint time         : {fr:9.2f}          (goal <= {GOALS['flint_ratio']} : "
          f"{verdict(fr <= GOALS['flint_ratio'])})")

    setup_g = "import gasing\nfrom gasing.singularity.derive import derive\nm = gasing.models.rrprr_3sps()"
    c_gas = cold("derive(m, numeric=True)", setup_g)
    setup_s = "import sympy\nfrom bench_derive import sympy_ring, sympy_polyring_pipeline\nR, g, rel = sympy_ring()"
    c_pr = cold("sympy_polyring_pipeline(R, g, rel)", setup_s)
    setup_f = "from bench_derive import flint_ring, flint_pipeline\nctx, g, rel = flint_ring()"
    c_fl = cold("flint_pipeline(ctx, g, rel)", setup_f)
    print("  cold (first call in a fresh process, imports excluded):")
    print(f"    gasing {c_gas * 1e3:.1f} ms; sympy PolyRing {c_pr * 1e3:.1f} ms ({c_pr / c_gas:.2f} x); "
          f"python-flint {c_fl * 1e3:.1f} ms (gasing / flint {c_gas / c_fl:.2f})")
    print()

    print(f"full analysis: gasing.analyze (reduced condition, factored, classified, constraints), warm, median of {args.repeat}")
    t_an, an = median_time(lambda: gasing.analyze(gasing.models.rrprr_3sps(), numeric=True), args.repeat, "analyze")
    t_sym, an_sym = median_time(lambda: gasing.analyze(gasing.models.rrprr_3sps()), args.repeat)
    print(f"  rrprr_3sps numeric=True                       : {t_an * 1e3:9.2f} ms   (goal <= {GOALS['analyze_5dof'] * 1e3:.0f} ms: "
          f"{verdict(t_an <= GOALS['analyze_5dof'])}); best sympy pipeline for the reduced condition alone "
          f"{best_sympy * 1e3:.2f} ms ({best_sympy / t_an:.2f} x)")
    cpu_best = min(CPU["polyring"], CPU["domainmatrix"])
    print(f"  CPU (process_time, median)                    : analyze {CPU['analyze'] * 1e3:.2f} ms, derive "
          f"{CPU['gasing'] * 1e3:.2f} ms, best sympy pipeline {cpu_best * 1e3:.2f} ms (analyze "
          f"{cpu_best / CPU['analyze']:.2f} x, derive {cpu_best / CPU['gasing']:.2f} x)")
    print(f"  rrprr_3sps symbolic r_b, r_p                  : {t_sym * 1e3:9.2f} ms   essential factor {an.terms()} terms "
          f"(numeric), {an_sym.terms()} (symbolic)")
    c_an = cold("gasing.analyze(m, numeric=True)", setup_g)
    print(f"  cold rrprr_3sps numeric=True                  : {c_an * 1e3:9.2f} ms")
    if not args.skip_three_rps:
        t_3, _ = median_time(lambda: gasing.analyze(gasing.models.three_rps()), max(1, args.repeat // 2))
        print(f"  three_rps (warm, median of {max(1, args.repeat // 2)})                  : {t_3:9.3f} s    (goal <= "
              f"{GOALS['analyze_3rps']} s: {verdict(t_3 <= GOALS['analyze_3rps'])})")
    print()

    if not args.skip_naive:
        naive_pipeline()  # warm
        t_nv, p_nv = median_time(naive_pipeline, max(1, args.repeat // 3))
        same_nv = same(to_sympy_ring(p_nv, R))
        print("NAIVE baseline (trig sympy entries -> Berkowitz det -> expand -> reduced), warm")
        print(f"  naive pipeline                                : {t_nv * 1e3:9.2f} ms   same polynomial: {same_nv}; "
              f"gasing engine {t_nv / t_gas:.1f} x faster, analyze {t_nv / t_an:.1f} x")
        print()

    from gasing.singularity import verify

    pts = verify.rational_points(an, args.samples)
    t0 = time.perf_counter()
    ok = sum(sp.expand(verify.literal_condition(an, pt, "galgebra") - verify.scalar_at(an, pt) * verify.reduced_at(an, pt)) == 0
             for pt in pts)
    per = (time.perf_counter() - t0) / args.samples
    print("verification path: literal Eq. (15) with galgebra at exact rational configurations")
    print(f"  per configuration                             : {per:9.3f} s    ({ok}/{args.samples} equal to scalar x Eq. (27))")
    return 0 if all(checks.values()) else 1


if __name__ == "__main__":
    sys.exit(main())
