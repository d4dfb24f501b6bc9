"""Derivation speed of the 5-dof manipulator's closed form, against the naive sympy pipeline.

    python benchmarks/bench_derive.py [--repeat N] [--skip-baseline]

Prints, measured in this run:

* gasing: derive the expanded, factored closed form (``gasing.analyze``) with
  ``numeric=True`` and with symbolic r_b, r_p — median over N runs in one process,
  plus the first (cold) run that builds galgebra's motor actions;
* baseline: the naive sympy pipeline on the same reciprocal-product matrix
  det[¹S_i ∘ ʲC] (i = 2, 4, 5; j = 2, 3, 4): the entries as trigonometric sympy
  expressions, Berkowitz determinant, expand, reduce to the same normal form
  (cos² -> 1 - sin²) — and the check that both give the same polynomial;
* the literal Eq. (15) (galgebra wedge of the six duals) on exact rational samples,
  the verification path.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

import sympy as sp


def gasing_timings(repeat):
    import gasing

    t0 = time.perf_counter()
    gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)
    cold = time.perf_counter() - t0
    out = {"cold": cold}
    for numeric in (True, False):
        times = []
        for _ in range(repeat):
            t0 = time.perf_counter()
            an = gasing.analyze(gasing.models.rrprr_3sps(), numeric=numeric)
            times.append(time.perf_counter() - t0)
        out[numeric] = (statistics.median(times), an)
    return out


def naive_matrix():
    """The reciprocal-product matrix in trigonometric sympy form, built directly."""
    t1, t2, d3, t4, t5 = (sp.Symbol(n, real=True) for n in ("theta1", "theta2", "d3", "theta4", "theta5"))
    c, s = sp.cos, sp.sin

    def rot(axis, t):
        if axis == "x":
            return sp.Matrix([[1, 0, 0], [0, c(t), -s(t)], [0, s(t), c(t)]])
        if axis == "y":
            return sp.Matrix([[c(t), 0, s(t)], [0, 1, 0], [-s(t), 0, c(t)]])
        return sp.Matrix([[c(t), -s(t), 0], [s(t), c(t), 0], [0, 0, 1]])

    R1 = rot("z", t1)
    R12 = R1 * rot("x", t2)
    W = R12 * sp.Matrix([0, 0, d3])
    R4 = R12 * rot("x", t4)
    Rp = R4 * rot("y", t5)
    x, y = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0])
    O = sp.zeros(3, 1)
    S = [
        (R1 * x, O.cross(R1 * x)),  # 1S2
        (R12 * x, W.cross(R12 * x)),  # 1S4
        (R4 * y, W.cross(R4 * y)),  # 1S5
    ]
    lines = []
    for deg in (90, 210, 330):
        a = sp.pi * deg / 180
        u = sp.Matrix([c(a), s(a), 0])
        base = 2 * u
        top = W + Rp * u
        f = top - base
        lines.append((f, base.cross(f)))
    # S ∘ C = v·(r×f) + b·f
    return sp.Matrix(3, 3, lambda i, j: S[i][0].dot(lines[j][1]) + S[i][1].dot(lines[j][0])), (t1, t2, d3, t4, t5)


def naive_pipeline():
    m, (t1, t2, d3, t4, t5) = naive_matrix()
    det = m.det(method="berkowitz")
    det = sp.expand(sp.expand_trig(det))
    angles = (t1, t2, t4, t5)
    cs = {sp.cos(t): sp.Symbol(f"c_{t.name}") for t in angles}
    ss = {sp.sin(t): sp.Symbol(f"s_{t.name}") for t in angles}
    poly = sp.Poly(det.xreplace({**cs, **ss}), *cs.values(), *ss.values(), d3, sp.sqrt(3))
    # normal form: c^2 -> 1 - s^2, sqrt(3)^2 -> 3
    G = [cs[sp.cos(t)] ** 2 + ss[sp.sin(t)] ** 2 - 1 for t in angles] + [sp.Symbol("r") ** 2 - 3]
    expr = poly.as_expr().subs(sp.sqrt(3), sp.Symbol("r"))
    _, reduced = sp.reduced(sp.expand(expr), G, *cs.values(), *ss.values(), d3, sp.Symbol("r"), order="lex")
    back = {v: k for k, v in {**cs, **ss}.items()}
    return sp.expand(reduced.xreplace(back).subs(sp.Symbol("r"), sp.sqrt(3)))


def literal_timing(samples):
    import gasing
    from gasing.singularity import verify

    an = gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)
    pts = verify.rational_points(an, samples)
    t0 = time.perf_counter()
    ok = 0
    for pt in pts:
        lit = verify.literal_condition(an, pt, "galgebra")
        ok += sp.expand(lit - verify.scalar_at(an, pt) * verify.reduced_at(an, pt)) == 0
    return (time.perf_counter() - t0) / samples, ok


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--repeat", type=int, default=7)
    ap.add_argument("--samples", type=int, default=20)
    ap.add_argument("--skip-baseline", action="store_true")
    args = ap.parse_args(argv)

    g = gasing_timings(args.repeat)
    med_num, an_num = g[True]
    med_sym, an_sym = g[False]
    print("5-dof RRPRR + 3 SPS: expanded closed form (gasing.analyze), median of", args.repeat)
    print(f"  cold first call (builds galgebra motor actions) : {g['cold']:8.3f} s")
    print(f"  numeric=True                                    : {med_num:8.3f} s   goal <= 0.5 s   {'OK' if med_num <= 0.5 else 'MISSED'}")
    print(f"  symbolic r_b, r_p                               : {med_sym:8.3f} s   goal <= 1.5 s   {'OK' if med_sym <= 1.5 else 'MISSED'}")
    print(f"  essential factor: {an_num.terms()} terms (numeric), {an_sym.terms()} terms (symbolic)")

    if not args.skip_baseline:
        t0 = time.perf_counter()
        naive = naive_pipeline()
        t_naive = time.perf_counter() - t0
        ratio = sp.simplify(naive / an_num.reduced) if naive != 0 else None
        same = ratio is not None and ratio.is_number and ratio != 0
        print("baseline: naive sympy pipeline (trig entries -> Berkowitz det -> expand -> reduce to normal form)")
        print(f"  naive pipeline                                  : {t_naive:8.3f} s")
        print(f"  speed-up (numeric=True vs naive)                : {t_naive / med_num:8.1f} x   goal >= 10 x   {'OK' if t_naive / med_num >= 10 else 'MISSED'}")
        print(f"  same polynomial up to a constant                : {same} (ratio {ratio})")

    per, ok = literal_timing(args.samples)
    print("verification path: literal Eq. (15) with galgebra at exact rational configurations")
    print(f"  per configuration                               : {per:8.3f} s   ({ok}/{args.samples} equal to scalar x Eq. (27))")
    return 0


if __name__ == "__main__":
    sys.exit(main())
