"""Speed of the generated code for the 5-dof manipulator, beside fair baselines, in one run.

    python benchmarks/bench_numeric.py [--n 1000000] [--repeat 5] [--skip-naive]

One process, N random configurations of rrprr_3sps (angles uniform in (-π, π), d3 in
(0.5, 3)), r_b = 2, r_p = 1. Every figure is the best of ``--repeat`` runs and is printed
beside its baseline, measured in the same run:

* the generated numpy module (derivations/rrprr_3sps.py) on arrays (BLOCK-sized buffers);
* ``sympy.lambdify(..., cse=True)`` of the same 58-term essential condition
  (``Analysis.condition``, what a user of gasing's output would lambdify), timed on whole
  arrays and on the same BLOCK-sized blocks — the better of the two counts;
* the numeric Eq. (27): batched 3×3 reciprocal-product matrices det[¹S_i ∘ ʲC] from
  rotation matrices, ``np.linalg.det`` (LU), in chunks;
* the 6×6 wrench matrix (a basis of the RRPRR leg's wrenches by SVD, the three SPS lines)
  with its determinant by LU (``np.linalg.det``);
* NAIVE (labelled so): ``sympy.lambdify`` without cse of the unexpanded trigonometric
  determinant (the old baseline);
* one configuration of Python floats per call;
* C (best of max(repeat, 20) runs): the array entry points ``rrprr_3sps_condition_n`` (angles) and
  ``rrprr_3sps_condition_trig_n`` (cosines and sines given) of derivations/rrprr_3sps.h,
  compiled with ``cc -O2`` and with ``cc -O3 -march=native -ffast-math`` (no ``-std``
  option: GNU C, where FP contraction into FMA is on; ``-std=c99`` would turn it off), the
  one-core FMA peak measured in this run and the fraction of it reached, and the largest
  relative deviation of the fast-math C from numpy near singular configurations.

Every result is checked against the generated module in this run (same numbers, or the
same polynomial up to its known factors).
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import platform
import shutil
import subprocess
import sys
import tempfile
import time
import timeit
from pathlib import Path

import numpy as np
import sympy as sp

ROOT = Path(__file__).resolve().parent.parent
DERIVATIONS = ROOT / "derivations"
R_B, R_P = 2.0, 1.0
ALPHAS = np.radians([90.0, 210.0, 330.0])
GOALS = {"numpy": 15e6, "eq27": 25.0, "lambdify": 10.0, "c_angles": 60e6, "c_trig": 150e6}
FAST = ["-O3", "-march=native", "-ffast-math"]


def best(f, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        times.append(time.perf_counter() - t)
    return min(times)


def load_generated():
    spec = importlib.util.spec_from_file_location("rrprr_3sps_generated", DERIVATIONS / "rrprr_3sps.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def configurations(n, seed=2008):
    rng = np.random.default_rng(seed)
    t1, t2, t4, t5 = (rng.uniform(-np.pi, np.pi, n) for _ in range(4))
    d3 = rng.uniform(0.5, 3.0, n)
    return t1, t2, d3, t4, t5


def machine(cc):
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    ccv = subprocess.run([cc, "--version"], capture_output=True, text=True).stdout.splitlines()[0] if cc else "no C compiler"
    env = ", ".join(f"{k}={os.environ[k]}" for k in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE") if k in os.environ)
    load = ", ".join(f"{x:.1f}" for x in os.getloadavg())
    return (f"{cpu}, {os.cpu_count()} cpus, load average {load}; python {platform.python_version()}, "
            f"numpy {np.__version__}, sympy {sp.__version__}; {ccv}" + (f"; {env}" if env else ""))


# -- baseline: numeric Eq. (27) and the 6x6 wrench matrix, batched numpy -----------------


def _rot(axis, angle):
    """Batched rotation matrices (n, 3, 3) about a coordinate axis."""
    c, s = np.cos(angle), np.sin(angle)
    one, zero = np.ones_like(c), np.zeros_like(c)
    if axis == "x":
        rows = [[one, zero, zero], [zero, c, -s], [zero, s, c]]
    elif axis == "y":
        rows = [[c, zero, s], [zero, one, zero], [-s, zero, c]]
    else:
        rows = [[c, -s, zero], [s, c, zero], [zero, zero, one]]
    return np.stack([np.stack(r, -1) for r in rows], -2)


def _screws_and_lines(t1, t2, d3, t4, t5):
    """The passive screws ¹S2, ¹S4, ¹S5 (n, 3, 6) and the SPS lines ʲC (n, 3, 6) as (v; b)."""
    ex, ey, ez = np.eye(3)
    R1 = _rot("z", t1)
    R12 = R1 @ _rot("x", t2)
    W = R12 @ ez * d3[:, None]
    R4 = R12 @ _rot("x", t4)
    Rp = R4 @ _rot("y", t5)
    u2, u4, u5 = R1 @ ex, R12 @ ex, R4 @ ey
    passive = np.stack([np.concatenate([u, np.cross(p, u)], -1)
                        for u, p in ((u2, np.zeros_like(W)), (u4, W), (u5, W))], -2)
    lines = []
    for a in ALPHAS:
        e = np.array([np.cos(a), np.sin(a), 0.0])
        base = R_B * e
        u = W + Rp @ (R_P * e) - base
        lines.append(np.concatenate([u, np.cross(base, u)], -1))
    return passive, np.stack(lines, -2)


def eq27_numeric(t1, t2, d3, t4, t5, chunk=65536):
    """det[¹S_i ∘ ʲC]: S ∘ C = v·m + b·u for S = (v; b), C = (u; m); np.linalg.det."""
    out = np.empty(t1.shape)
    for start in range(0, t1.size, chunk):
        sl = slice(start, start + chunk)
        passive, lines = _screws_and_lines(t1[sl], t2[sl], d3[sl], t4[sl], t5[sl])
        polar = np.concatenate([lines[..., 3:], lines[..., :3]], -1)
        out[sl] = np.linalg.det(passive @ np.swapaxes(polar, -1, -2))
    return out


def wrench_lu(t1, t2, d3, t4, t5, chunk=65536):
    """det of the 6×6 wrench matrix: the RRPRR leg's wrenches (the polars of an orthonormal
    basis of the Euclidean complement of its passive screws, by SVD) and the three SPS lines;
    determinant by LU. Returns (det, the passive screws' Gram volume, the product of their
    singular values: |det| times it is |det[¹S_i ∘ ʲC]|)."""
    out, gram = np.empty(t1.shape), np.empty(t1.shape)
    for start in range(0, t1.size, chunk):
        sl = slice(start, start + chunk)
        passive, lines = _screws_and_lines(t1[sl], t2[sl], d3[sl], t4[sl], t5[sl])
        _, sv, vt = np.linalg.svd(passive, full_matrices=True)
        leg1 = vt[:, 3:, :]  # Euclidean complement of the passive screws
        leg1 = np.concatenate([leg1[..., 3:], leg1[..., :3]], -1)  # their polars: wrenches
        out[sl] = np.linalg.det(np.concatenate([leg1, lines], -2))
        gram[sl] = np.prod(sv, -1)
    return out, gram


def naive_lambdified_determinant():
    """NAIVE: det[¹S_i ∘ ʲC] built in sympy from rotation matrices (trigonometric, unexpanded),
    lambdified without cse."""
    t1, t2, d3, t4, t5, rb, rp = sp.symbols("theta1 theta2 d3 theta4 theta5 r_b r_p", real=True)

    def rot(axis, a):
        c, s = sp.cos(a), sp.sin(a)
        return {"x": sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]]),
                "y": sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
                "z": sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]])}[axis]

    ex, ey, ez = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1])
    R1 = rot("z", t1)
    R12 = R1 * rot("x", t2)
    W = R12 * ez * d3
    Rp = R12 * rot("x", t4) * rot("y", t5)
    u2, u4, u5 = R1 * ex, R12 * ex, R12 * rot("x", t4) * ey
    screws = [(u2, sp.zeros(3, 1)), (u4, W.cross(u4)), (u5, W.cross(u5))]
    rows = []
    for deg in (90, 210, 330):
        e = sp.Matrix([sp.cos(sp.pi * deg / 180), sp.sin(sp.pi * deg / 180), 0])
        base, top = rb * e, W + Rp * (rp * e)
        u = top - base
        rows.append([v.dot(base.cross(u)) + b.dot(u) for v, b in screws])
    det = sp.Matrix(rows).det(method="berkowitz")
    return sp.lambdify((t1, t2, d3, t4, t5, rb, rp), det, "numpy")


# -- C -----------------------------------------------------------------------------------

_DRIVER = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <math.h>
#include <time.h>
#include "rrprr_3sps.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

static double *load(const char *path, size_t count)
{
    double *x = malloc(count * sizeof(double));
    FILE *f = fopen(path, "rb");
    if (!f || fread(x, sizeof(double), count, f) != count) exit(1);
    fclose(f);
    return x;
}

int main(int argc, char **argv)
{
    size_t n = (size_t)atol(argv[1]), m = (size_t)atol(argv[3]);
    int repeat = atoi(argv[2]);
    double *x = load(argv[4], 5 * n), *near = load(argv[5], 5 * m);
    double *cs = malloc(8 * n * sizeof(double)), *out = malloc(n * sizeof(double)), *out_trig = malloc(n * sizeof(double));
    const double *t1 = x, *t2 = x + n, *d3 = x + 2 * n, *t4 = x + 3 * n, *t5 = x + 4 * n;
    double angles = 1e30, trig = 1e30;
    for (int r = 0; r < repeat; r++) {
        double t = now();
        rrprr_3sps_condition_n(n, t1, t2, d3, t4, t5, RRPRR_3SPS_DEFAULT_r_b, RRPRR_3SPS_DEFAULT_r_p, out);
        t = now() - t;
        if (t < angles) angles = t;
    }
    const double *angle[4] = {t1, t2, t4, t5};
    for (int k = 0; k < 4; k++)
        for (size_t i = 0; i < n; i++) { cs[2 * k * n + i] = cos(angle[k][i]); cs[(2 * k + 1) * n + i] = sin(angle[k][i]); }
    for (int r = 0; r < repeat; r++) {
        double t = now();
        rrprr_3sps_condition_trig_n(n, cs, cs + n, cs + 2 * n, cs + 3 * n, cs + 4 * n, cs + 5 * n, cs + 6 * n, cs + 7 * n,
                                    d3, RRPRR_3SPS_DEFAULT_r_b, RRPRR_3SPS_DEFAULT_r_p, out_trig);
        t = now() - t;
        if (t < trig) trig = t;
    }
    FILE *f = fopen(argv[6], "wb");
    fwrite(out, sizeof(double), n, f);
    fwrite(out_trig, sizeof(double), n, f);
    rrprr_3sps_condition_n(m, near, near + m, near + 2 * m, near + 3 * m, near + 4 * m,
                           RRPRR_3SPS_DEFAULT_r_b, RRPRR_3SPS_DEFAULT_r_p, out);
    fwrite(out, sizeof(double), m, f);
    fclose(f);
    printf("%.6e %.6e\n", angles, trig);
    return 0;
}
"""

_PEAK = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <time.h>
/* one core's FMA throughput: K independent chains acc = acc * m + a on W-wide vectors */
typedef double vec __attribute__((vector_size(8 * W)));
int main(void)
{
    vec acc[K], m, a;
    for (int j = 0; j < W; j++) { m[j] = 0.999999; a[j] = 1e-7; }
    for (int k = 0; k < K; k++) for (int j = 0; j < W; j++) acc[k][j] = k + j;
    long iters = 20000000;
    struct timespec t0, t1;
    clock_gettime(CLOCK_MONOTONIC, &t0);
    for (long i = 0; i < iters; i++)
        for (int k = 0; k < K; k++) acc[k] = acc[k] * m + a;
    clock_gettime(CLOCK_MONOTONIC, &t1);
    double s = 0;
    for (int k = 0; k < K; k++) for (int j = 0; j < W; j++) s += acc[k][j];
    double t = (t1.tv_sec - t0.tv_sec) + 1e-9 * (t1.tv_nsec - t0.tv_nsec);
    printf("%.6e %.17g\n", 2.0 * W * K * iters / t, s);
    return 0;
}
"""


def compile_c(cc, source, flags, workdir, name, defines=()):
    exe = workdir / name
    build = subprocess.run([cc, *flags, *defines, "-I", str(DERIVATIONS), str(source), "-o", str(exe), "-lm"],
                           capture_output=True, text=True)
    if build.returncode:
        print(build.stderr, file=sys.stderr)
        return None
    return exe


def fma_peak(cc, workdir):
    """Best flop/s of FMA chains on 4- and 8-wide vectors (one core, -O3 -march=native; an
    FMA counts 2 flops), best of 3 runs each."""
    (workdir / "peak.c").write_text(_PEAK)
    out = 0.0
    for w in (4, 8):
        exe = compile_c(cc, workdir / "peak.c", FAST, workdir, f"peak{w}", [f"-DW={w}", "-DK=16"])
        for _ in range(3) if exe else ():
            done = subprocess.run([str(exe)], capture_output=True, text=True, check=True)
            out = max(out, float(done.stdout.split()[0]))
    return out


def near_singular(m, rng, count):
    """Configurations within a relative 1e-6 of the singular set: the essential condition is
    linear in d3 (A d3 + B), so d3* = -B/A for random angles, kept in (0.5, 3), then perturbed."""
    t1, t2, t4, t5 = (rng.uniform(-np.pi, np.pi, 8 * count) for _ in range(4))
    b = m.condition(t1, t2, 0.0, t4, t5)
    a = m.condition(t1, t2, 1.0, t4, t5) - b
    d = -b / a
    keep = np.flatnonzero((d > 0.5) & (d < 3.0))[:count]
    d3 = d[keep] * (1 + 1e-6 * rng.uniform(-1, 1, keep.size))
    return t1[keep], t2[keep], d3, t4[keep], t5[keep]


# -- report ------------------------------------------------------------------------------


def verdict(ok):
    return "meets the goal" if ok else "MISSES the goal"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=1_000_000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--skip-naive", action="store_true")
    args = parser.parse_args(argv)
    n, repeat = args.n, args.repeat
    cc = shutil.which("cc")
    import gasing
    from gasing.export import codegen

    m = load_generated()
    x = configurations(n)
    print(f"gasing numeric benchmark: rrprr_3sps, {n:,} random configurations, one process")
    print(f"  {machine(cc)}")
    print()

    t_gen = best(lambda: m.condition(*x), repeat)
    gen = m.condition(*x)
    rate = n / t_gen
    print(f"generated numpy module (BLOCK {m.BLOCK})     {rate / 1e6:8.2f} M configurations/s   "
          f"(goal >= {GOALS['numpy'] / 1e6:.0f} M/s: {verdict(rate >= GOALS['numpy'])})")

    # the cost of one ufunc pass over the data in BLOCK-sized, cache-resident buffers
    blk = np.random.default_rng(1).uniform(0.1, 1.0, (3, m.BLOCK))
    per_pass = best(lambda: [np.multiply(blk[0], blk[1], blk[2]) for _ in range(n // m.BLOCK)], repeat) / n
    per_tan = best(lambda: [np.tan(blk[0], blk[2]) for _ in range(n // m.BLOCK)], repeat) / n
    program0 = codegen.plan(gasing.analyze(gasing.models.rrprr_3sps()), which=("condition",))
    ops0 = program0.operations("condition")
    passes = program0.flops("condition")
    floor = passes * per_pass + ops0["tan"] * per_tan
    print(f"  one ufunc pass in BLOCK buffers: {per_pass * 1e9:.2f} ns/value (tan {per_tan * 1e9:.2f} ns); the plan's "
          f"{passes} passes + {ops0['tan']} tan at that cost: {floor * 1e9:.0f} ns, a ceiling of {1 / floor / 1e6:.1f} M/s "
          f"(measured {t_gen / n * 1e9:.0f} ns)")

    an = gasing.analyze(gasing.models.rrprr_3sps())
    syms = an.variables + tuple(an.free_parameters)
    lam = sp.lambdify(syms, an.condition, "numpy", cse=True)
    t_whole = best(lambda: lam(*x, R_B, R_P), repeat)
    B = m.BLOCK

    def blocked():
        out = np.empty(n)
        for s in range(0, n, B):
            out[s:s + B] = lam(*(v[s:s + B] for v in x), R_B, R_P)
        return out

    t_block = best(blocked, repeat)
    t_lam = min(t_whole, t_block)
    lam_dev = np.max(np.abs(lam(*x, R_B, R_P) - gen)) / np.max(np.abs(gen))
    ratio = t_lam / t_gen
    print(f"lambdify(cse=True), {an.terms()}-term condition  {n / t_lam / 1e6:8.2f} M configurations/s   "
          f"speed-up {ratio:5.1f}x (goal >= {GOALS['lambdify']:.0f}x: {verdict(ratio >= GOALS['lambdify'])}); "
          f"whole arrays {t_whole * 1e3:.0f} ms, blocks of {B} {t_block * 1e3:.0f} ms; max rel. diff {lam_dev:.1e}")

    t_27 = best(lambda: eq27_numeric(*x), max(1, repeat // 2))
    det27 = eq27_numeric(*x)
    ratio = t_27 / t_gen
    # Eq. (27) = const * r_b * r_p^2 * d3 * condition
    k = det27 / (gen * x[2])
    ok = np.abs(gen) > 1e-6 * np.max(np.abs(gen))
    spread = np.ptp(k[ok]) / abs(np.median(k[ok]))
    print(f"numeric Eq. (27), batched np.linalg.det {n / t_27 / 1e6:8.2f} M configurations/s   "
          f"speed-up {ratio:5.1f}x (goal >= {GOALS['eq27']:.0f}x: {verdict(ratio >= GOALS['eq27'])}); "
          f"det / (d3 * generated) constant to {spread:.1e} (relative), = {np.median(k[ok]):.6f}")

    t_svd = best(lambda: wrench_lu(*x), max(1, repeat // 2))
    det6, gram = wrench_lu(*x)
    k6 = np.abs(det6) * gram / np.abs(gen * x[2])
    spread6 = np.ptp(k6[ok]) / np.median(k6[ok])
    print(f"6x6 wrench matrix, SVD basis + LU det   {n / t_svd / 1e6:8.2f} M configurations/s   "
          f"speed-up {t_svd / t_gen:5.1f}x; |det| * Gram volume / |d3 * generated| constant to {spread6:.1e}")

    if not args.skip_naive:
        naive = naive_lambdified_determinant()
        sub = slice(0, max(n // 10, 1))
        t_nv = best(lambda: naive(*(v[sub] for v in x), R_B, R_P), max(1, repeat // 2)) * n / (sub.stop - sub.start)
        kn = naive(*(v[sub] for v in x), R_B, R_P) / (gen[sub] * x[2][sub])
        okn = ok[sub]
        print(f"NAIVE lambdify of the trig det, no cse  {n / t_nv / 1e6:8.2f} M configurations/s   "
              f"speed-up {t_nv / t_gen:5.1f}x (measured on {sub.stop:,}); ratio to d3 * generated constant to "
              f"{np.ptp(kn[okn]) / abs(np.median(kn[okn])):.1e}")

    one = [float(v[0]) for v in x]
    calls = 20000
    per_call = timeit.timeit(lambda: m.condition(*one), number=calls) / calls
    per_lam = timeit.timeit(lambda: lam(*one, R_B, R_P), number=calls) / calls
    per_27 = timeit.timeit(lambda: eq27_numeric(*(np.array([v]) for v in one)), number=500) / 500
    print(f"one configuration, Python floats        {per_call * 1e6:8.2f} us/call   "
          f"lambdify(cse=True) {per_lam * 1e6:.2f} us, numeric Eq. (27) {per_27 * 1e6:.1f} us")
    print()

    program = codegen.plan(an, which=("condition",))
    ops = program.operations("condition")
    flops = program.flops("condition")
    print(f"operations per configuration after CSE: {ops['add']} add + {ops['sub']} sub + {ops['mul']} mul "
          f"+ {ops['neg']} neg + {8 * ops['tan']} for cos/sin from {ops['tan']} tan(θ/2) = {flops} flops "
          f"(the _trig variant: {flops - 8 * ops['tan']}), and {ops['tan']} tan calls")
    if cc is None:
        print("C: no C compiler")
        return 0
    rng = np.random.default_rng(27)
    near = near_singular(m, rng, 20000)
    near_np = m.condition(*near)
    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        peak = fma_peak(cc, work)
        print(f"one-core FMA peak measured now (-O3 -march=native, 16 vector chains, best of 3): {peak / 1e9:.1f} GFLOP/s;")
        print("  fractions below count the plan's flops (an FMA as 2); -ffast-math may also reassociate and fold")
        print("  constants, doing fewer operations than the plan, so a fraction can exceed 100 %")
        (work / "driver.c").write_text(_DRIVER)
        np.concatenate(x).tofile(work / "x.bin")
        np.concatenate(near).tofile(work / "near.bin")
        for flags in (["-O2"], FAST):
            exe = compile_c(cc, work / "driver.c", flags, work, "driver" + str(len(flags)))
            if exe is None:
                print(f"C {' '.join(flags)}: build failed")
                continue
            done = subprocess.run([str(exe), str(n), str(max(repeat, 20)), str(near[0].size), str(work / "x.bin"),
                                   str(work / "near.bin"), str(work / "out.bin")], capture_output=True, text=True, check=True)
            t_a, t_t = (float(v) for v in done.stdout.split())
            values = np.fromfile(work / "out.bin")
            c_ang, c_trig, c_near = values[:n], values[n:2 * n], values[2 * n:]
            dev = np.max(np.abs(c_ang - gen)) / np.max(np.abs(gen))
            dev_t = np.max(np.abs(c_trig - gen)) / np.max(np.abs(gen))
            near_rel = np.max(np.abs(c_near - near_np) / np.abs(near_np))
            near_scale = np.max(np.abs(c_near - near_np)) / np.max(np.abs(gen))
            ra, rt = n / t_a, n / t_t
            print(f"C, cc {' '.join(flags)}")
            print(f"  {m.NAME}_condition_n (angles)     {ra / 1e6:8.2f} M configurations/s  (goal >= "
                  f"{GOALS['c_angles'] / 1e6:.0f} M/s: {verdict(ra >= GOALS['c_angles'])}); {t_a / n * 1e9:.1f} ns each, "
                  f"{ra * flops / 1e9:.1f} GFLOP/s = {ra * flops / peak:.1%} of the FMA peak; max rel. diff to numpy {dev:.1e}")
            print(f"  {m.NAME}_condition_trig_n         {rt / 1e6:8.2f} M configurations/s  (goal >= "
                  f"{GOALS['c_trig'] / 1e6:.0f} M/s: {verdict(rt >= GOALS['c_trig'])}); {t_t / n * 1e9:.1f} ns each, "
                  f"{rt * (flops - 8 * ops['tan']) / 1e9:.1f} GFLOP/s = {rt * (flops - 8 * ops['tan']) / peak:.1%} of the "
                  f"peak; max rel. diff to numpy {dev_t:.1e}")
            print(f"  near singular ({near[0].size:,} configurations within 1e-6 of d3*): largest relative deviation "
                  f"from numpy {near_rel:.1e} of the value, {near_scale:.1e} of the condition's scale")
    return 0


if __name__ == "__main__":
    sys.exit(main())
