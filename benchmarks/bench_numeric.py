"""Speed of the generated code for the 5-dof manipulator, beside its baselines, in one run.

    python benchmarks/bench_numeric.py [--n 1000000] [--repeat 5]

One process, N random configurations of rrprr_3sps (angles uniform in (-π, π), d3 in
(0.5, 3)). Every figure is the best of ``--repeat`` runs and is printed beside its
baseline, measured in the same run:

* the generated numpy module (derivations/rrprr_3sps.py) on arrays;
* a numpy pipeline that builds the numeric wrench matrix (a basis of the RRPRR leg's
  wrenches by SVD, the three SPS lines) and takes its determinant by SVD, batched;
* ``sympy.lambdify`` of the unexpanded determinant det[¹S_i ∘ ʲC] (trigonometric form);
* one configuration of Python floats per call;
* the C function of derivations/rrprr_3sps.h in a driver compiled with ``cc -O2`` (and
  with ``-O3 -march=native -ffast-math``, which lets GCC vectorise the loop, tan() included,
  with glibc's libmvec), and the floating-point operations per configuration after CSE.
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

TARGETS = {"numpy": 5e6, "svd_speedup": 30.0, "lambdify_speedup": 100.0, "float_us": 20.0, "c": 50e6}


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


# -- baseline 1: numeric wrench matrix, determinant by SVD (numpy, batched) --------------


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


def svd_pipeline(t1, t2, d3, t4, t5, chunk=100_000):
    """|det| of the 6x6 wrench matrix: the RRPRR leg's wrench space (complement of its
    passive screws ¹S2, ¹S4, ¹S5, by SVD) and the three SPS lines; |det| by SVD."""
    out = np.empty(t1.shape)
    ex, ey, ez = np.eye(3)
    for start in range(0, t1.size, chunk):
        sl = slice(start, start + chunk)
        R1 = _rot("z", t1[sl])
        R12 = R1 @ _rot("x", t2[sl])
        W = R12 @ ez * d3[sl, None]
        Rp = R12 @ _rot("x", t4[sl]) @ _rot("y", t5[sl])
        u2, u4, u5 = R1 @ ex, R12 @ ex, (R12 @ _rot("x", t4[sl])) @ ey
        passive = np.stack(
            [np.concatenate([u, np.cross(p, u)], -1) for u, p in ((u2, np.zeros_like(W)), (u4, W), (u5, W))], -2
        )
        leg1 = np.linalg.svd(passive, full_matrices=True)[2][:, 3:, :]  # twists ⟂ passive screws
        leg1 = np.concatenate([leg1[..., 3:], leg1[..., :3]], -1)  # their polars: wrenches
        lines = []
        for a in ALPHAS:
            e = np.array([np.cos(a), np.sin(a), 0.0])
            base = R_B * e
            top = W + Rp @ (R_P * e)
            u = top - base
            lines.append(np.concatenate([u, np.cross(base, u)], -1))
        matrix = np.concatenate([leg1, np.stack(lines, -2)], -2)
        out[sl] = np.prod(np.linalg.svd(matrix, compute_uv=False), -1)
    return out


# -- baseline 2: sympy.lambdify of the unexpanded determinant ----------------------------


def lambdified_determinant():
    """det[¹S_i ∘ ʲC] built in sympy from rotation matrices (trigonometric form), lambdified."""
    t1, t2, d3, t4, t5, rb, rp = sp.symbols("theta1 theta2 d3 theta4 theta5 r_b r_p", real=True)

    def rot(axis, a):
        c, s = sp.cos(a), sp.sin(a)
        return {
            "x": sp.Matrix([[1, 0, 0], [0, c, -s], [0, s, c]]),
            "y": sp.Matrix([[c, 0, s], [0, 1, 0], [-s, 0, c]]),
            "z": sp.Matrix([[c, -s, 0], [s, c, 0], [0, 0, 1]]),
        }[axis]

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
        m = base.cross(u)
        rows.append([v.dot(m) + b.dot(u) for v, b in screws])
    det = sp.Matrix(rows).det(method="berkowitz")
    return sp.lambdify((t1, t2, d3, t4, t5, rb, rp), det, "numpy"), sp.count_ops(det)


# -- C -----------------------------------------------------------------------------------

_DRIVER = r"""
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "rrprr_3sps.h"

static double now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + 1e-9 * t.tv_nsec;
}

int main(int argc, char **argv)
{
    long n = atol(argv[1]);
    int repeat = atoi(argv[2]);
    double *x = malloc(5 * n * sizeof(double)), *cs = malloc(8 * n * sizeof(double)), *out = malloc(n * sizeof(double));
    FILE *f = fopen(argv[3], "rb");
    if (fread(x, sizeof(double), 5 * n, f) != (size_t)(5 * n)) return 1;
    fclose(f);
    const double *t1 = x, *t2 = x + n, *d3 = x + 2 * n, *t4 = x + 3 * n, *t5 = x + 4 * n;
    double full = 1e30, kernel = 1e30;
    for (int r = 0; r < repeat; r++) {
        double t = now();
        for (long i = 0; i < n; i++)
            out[i] = rrprr_3sps_condition(t1[i], t2[i], d3[i], t4[i], t5[i], RRPRR_3SPS_DEFAULT_r_b, RRPRR_3SPS_DEFAULT_r_p);
        t = now() - t;
        if (t < full) full = t;
    }
    f = fopen(argv[4], "wb");
    fwrite(out, sizeof(double), n, f);
    fclose(f);
    double *c[8];  /* cosines and sines known already (a controller's case) */
    const double *angle[4] = {t1, t2, t4, t5};
    for (int k = 0; k < 8; k++) c[k] = cs + k * n;
    for (int k = 0; k < 4; k++)
        for (long i = 0; i < n; i++) { c[2 * k][i] = cos(angle[k][i]); c[2 * k + 1][i] = sin(angle[k][i]); }
    for (int r = 0; r < repeat; r++) {
        double t = now();
        for (long i = 0; i < n; i++)
            out[i] = rrprr_3sps_condition_trig(c[0][i], c[1][i], c[2][i], c[3][i], c[4][i], c[5][i], c[6][i], c[7][i],
                                               d3[i], RRPRR_3SPS_DEFAULT_r_b, RRPRR_3SPS_DEFAULT_r_p);
        t = now() - t;
        if (t < kernel) kernel = t;
    }
    printf("%.6e %.6e %.17g\n", full, kernel, out[n - 1]);
    return 0;
}
"""


def run_c(x, repeat, flags, workdir):
    cc = shutil.which("cc")
    if cc is None:
        return None
    exe = workdir / ("driver" + "".join(f.replace("-", "_").replace("=", "_") for f in flags))
    build = subprocess.run(
        [cc, "-std=c99", *flags, "-I", str(DERIVATIONS), str(workdir / "driver.c"), "-o", str(exe), "-lm"],
        capture_output=True, text=True,
    )
    if build.returncode:
        print(build.stderr, file=sys.stderr)
        return None
    done = subprocess.run(
        [str(exe), str(x[0].size), str(repeat), str(workdir / "x.bin"), str(workdir / "out.bin")],
        capture_output=True, text=True, check=True,
    )
    full, kernel, _ = done.stdout.split()
    return float(full), float(kernel), np.fromfile(workdir / "out.bin")


# -- report ------------------------------------------------------------------------------


def verdict(ok):
    return "meets the target" if ok else "BELOW the target"


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--n", type=int, default=1_000_000)
    parser.add_argument("--repeat", type=int, default=5)
    args = parser.parse_args(argv)
    n, repeat = args.n, args.repeat
    m = load_generated()
    x = configurations(n)
    print(f"gasing numeric benchmark: rrprr_3sps, {n:,} random configurations, one process")
    print(f"  {platform.processor() or platform.machine()}, {os.cpu_count()} cpus; python {platform.python_version()}, "
          f"numpy {np.__version__}, sympy {sp.__version__}")
    print()

    t_gen = best(lambda: m.condition(*x), repeat)
    rate = n / t_gen
    print(f"generated numpy module      {rate / 1e6:8.2f} M configurations/s   "
          f"(target >= {TARGETS['numpy'] / 1e6:.0f} M/s: {verdict(rate >= TARGETS['numpy'])})")

    t_svd = best(lambda: svd_pipeline(*x), max(1, repeat // 2))
    svd_rate = n / t_svd
    print(f"numpy SVD pipeline          {svd_rate / 1e6:8.2f} M configurations/s   "
          f"speed-up {t_svd / t_gen:6.1f}x (target >= {TARGETS['svd_speedup']:.0f}x: {verdict(t_svd / t_gen >= TARGETS['svd_speedup'])})")

    t0 = time.perf_counter()
    lam, lam_ops = lambdified_determinant()
    build = time.perf_counter() - t0
    t_lam = best(lambda: lam(*x, R_B, R_P), max(1, repeat // 2))
    print(f"sympy.lambdify of det       {n / t_lam / 1e6:8.2f} M configurations/s   "
          f"speed-up {t_lam / t_gen:6.1f}x (target >= {TARGETS['lambdify_speedup']:.0f}x: "
          f"{verdict(t_lam / t_gen >= TARGETS['lambdify_speedup'])}); "
          f"{lam_ops} operations, built in {build:.1f} s")

    one = [float(v[0]) for v in x]
    calls = 20000
    per_call = timeit.timeit(lambda: m.condition(*one), number=calls) / calls
    per_lam = timeit.timeit(lambda: lam(*one, R_B, R_P), number=calls // 10) / (calls // 10)
    per_svd = timeit.timeit(lambda: svd_pipeline(*(np.array([v]) for v in one)), number=200) / 200
    print(f"one configuration, floats   {per_call * 1e6:8.2f} us/call              "
          f"(target <= {TARGETS['float_us']:.0f} us: {verdict(per_call * 1e6 <= TARGETS['float_us'])}); "
          f"lambdify {per_lam * 1e6:.1f} us, SVD pipeline {per_svd * 1e6:.1f} us")

    # agreement: the generated condition is det[¹S_i ∘ ʲC] / d3 up to a constant (d3 is the leg factor)
    k = slice(0, 10_000)
    ratio = m.condition(*(v[k] for v in x)) * x[2][k] / lam(*(v[k] for v in x), R_B, R_P)
    print(f"  check: generated * d3 / lambdified det is constant to {np.ptp(ratio) / abs(ratio.mean()):.1e} (relative)")
    print()

    from gasing.export import codegen
    import gasing

    program = codegen.plan(gasing.analyze(gasing.models.rrprr_3sps()), which=("condition",))
    ops = program.operations("condition")
    flops = program.flops("condition")
    print(f"operations per configuration after CSE: {ops['add']} add + {ops['sub']} sub + {ops['mul']} mul "
          f"+ {ops['neg']} neg + {8 * ops['tan']} for cos/sin from {ops['tan']} tan(θ/2) = {flops} flops, "
          f"and {ops['tan']} tan calls")

    with tempfile.TemporaryDirectory() as tmp:
        work = Path(tmp)
        (work / "driver.c").write_text(_DRIVER)
        np.concatenate(x).tofile(work / "x.bin")
        for flags in (["-O2"], ["-O3", "-march=native", "-ffast-math"]):
            res = run_c(x, repeat, flags, work)
            if res is None:
                print(f"C ({' '.join(flags)}): no C compiler")
                continue
            full, kernel, values = res
            diff = np.max(np.abs(values - m.condition(*x))) / np.max(np.abs(values))
            c_rate = n / full
            print(f"C, cc {' '.join(flags):<28} {c_rate / 1e6:8.2f} M configurations/s  "
                  f"(target >= {TARGETS['c'] / 1e6:.0f} M/s: {verdict(c_rate >= TARGETS['c'])}); "
                  f"{c_rate * flops / 1e9:.1f} GFLOP/s; max rel. diff to numpy {diff:.1e}")
            print(f"    {full / n * 1e9:.1f} ns per configuration; the polynomial alone, from cos/sin "
                  f"(rrprr_3sps_condition_trig): {kernel / n * 1e9:.1f} ns, {n / kernel / 1e6:.1f} M configurations/s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
