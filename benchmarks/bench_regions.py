"""Regional answers for the 5-dof manipulator: the issue's goals, each beside a baseline.

    python benchmarks/bench_regions.py [--quick]

One process, warm (the closed form derived and the interval tables built before timing):

* the Fig. 4a box (θ1, θ2, θ4, θ5 ∈ [−0.05, 0.05], d3 ∈ [1.4, 1.6]) certified to the first depth
  whose undecided volume is below 1 %; baseline: the plain interval extension (natural form)
  at the same depth — as rigorous, much looser;
* a box of the regular region certified free;
* a path of 10⁴ waypoints checked rigorously; baseline: sampling the generated numpy module at
  100 points per segment for sign changes (not rigorous: it misses double crossings and
  touches), and the SVD distance at every waypoint;
* a scan of 41 × 41 designs (r_b, r_p) × 10⁵ configurations on numpy; baseline: the generated
  numpy module evaluated at every (design, configuration); then the same scan on a 2-worker
  dask LocalCluster (process workers), with the cluster's start-up and per-task overhead
  measured separately.
"""

from __future__ import annotations

import argparse
import os
import time

import numpy as np

import gasing
from gasing import paper
from gasing.export import codegen

FIG4A = {"theta1": (-0.05, 0.05), "theta2": (-0.05, 0.05), "d3": (1.4, 1.6), "theta4": (-0.05, 0.05),
         "theta5": (-0.05, 0.05)}
REGULAR = {"theta1": (0.3, 0.4), "theta2": (0.5, 0.6), "d3": (1.4, 1.6), "theta4": (0.2, 0.3), "theta5": (0.1, 0.2)}
OVER = {"theta1": (0.2, 0.6), "theta2": (0.2, 0.6), "d3": (1.0, 2.0), "theta4": (0.2, 0.6), "theta5": (0.2, 0.6)}
NAMES = ["theta1", "theta2", "d3", "theta4", "theta5"]


def timed(f):
    t = time.perf_counter()
    out = f()
    return out, time.perf_counter() - t


def line(what, value, goal="", baseline=""):
    print(f"{what:<58} {value:<26} {goal:<12} {baseline}")


def generated(analysis):
    module = {}
    exec(compile(codegen.python_source(analysis), "<generated>", "exec"), module)
    return module


def certify_fig4a(an):
    an.certify(FIG4A, depth=4)  # warm: tables and gradients built
    for depth in range(12, 23):
        cert, seconds = timed(lambda d=depth: an.certify(FIG4A, depth=d))
        if cert.fractions["undecided"] < 0.01:
            break
    f = cert.fractions
    line("Fig. 4a box to undecided < 1 %", f"{seconds:.1f} s (depth {depth})", "<= 60 s")
    line("  free / singular / undecided volume", f"{f['free']:.2%} / {f['singular']:.2%} / {f['undecided']:.2%}")
    line("  boxes free / singular (each with a witness) / undecided",
         f"{len(cert.free)} / {len(cert.singular)} / {len(cert.undecided)}")
    base, bs = timed(lambda: an.certify(FIG4A, depth=depth, enclosure="natural"))
    line("  baseline: natural interval extension, same depth", f"{bs:.1f} s",
         "", f"undecided {base.fractions['undecided']:.2%}, free {base.fractions['free']:.2%}")


def certify_regular(an):
    cert, seconds = timed(lambda: an.certify(REGULAR))
    line("regular box certified free", f"{seconds * 1e3:.0f} ms ({cert.status})", "<= 5 s")


def path(an, module):
    b = paper.fig4_configurations(an)["b"]
    q = np.array([b[n] for n in NAMES])
    s = np.linspace(0, 1, 10_000)[:, None]
    P = q + (s - 0.5) * np.array([0.2, 0.1, 0.8, -0.1, 0.2]) + 0.05 * np.sin(40 * s) * np.array([0, 0, 1, 0, 0])
    an.check_path(P[:20])
    result, seconds = timed(lambda: an.check_path(P))
    line("path of 10^4 waypoints (rigorous)", f"{seconds:.2f} s ({len(result.crossings)} crossings)", "<= 1 s")
    _, rigorous = timed(lambda: an.check_path(P, distance_points=0))
    line("  of which the enclosures and roots (no SVD distance)", f"{rigorous:.2f} s")

    def sampled():
        t = np.linspace(0, 1, 101)[:-1]
        x = (P[:-1, None, :] + t[None, :, None] * (P[1:] - P[:-1])[:, None, :]).reshape(-1, 5)
        x = np.concatenate([x, P[-1:]])
        v = module["condition"](*x.T)
        return int(np.sum(np.sign(v[:-1]) * np.sign(v[1:]) < 0))

    n, bs = timed(sampled)
    line("  baseline: generated numpy, 100 samples a segment", f"{bs:.2f} s", "", f"{n} sign changes, not rigorous")
    _, svd = timed(lambda: [an.evaluate(dict(zip(NAMES, x)))["normalized"] for x in P[:1000]])
    line("  baseline: SVD distance at every waypoint", f"{svd * 10:.2f} s (10x the first 1000)")


def scan(symbolic, module, designs, samples):
    params = {"r_b": np.linspace(1.0, 3.0, designs), "r_p": np.linspace(0.5, 1.5, designs)}
    symbolic.scan({"r_b": [2.0], "r_p": [1.0]}, OVER, samples=1000)
    local, seconds = timed(lambda: symbolic.scan(params, OVER, samples=samples))
    line(f"scan {designs}x{designs} designs x {samples:.0e} configurations, numpy", f"{seconds:.1f} s", "<= 60 s")
    # baseline: the generated module at every (design, configuration) — a tenth of the samples, x10
    from gasing.regions.scan import sample_configurations

    x = sample_configurations(symbolic, OVER, samples // 10)
    grid = np.meshgrid(params["r_b"], params["r_p"], indexing="ij")

    def brute():
        for rb, rp in zip(grid[0].ravel(), grid[1].ravel()):
            np.abs(module["condition"](*x.T, r_b=rb, r_p=rp)).min()

    _, bs = timed(brute)
    line("  baseline: generated numpy at every design x sample", f"{bs * 10:.1f} s (10x a tenth)", "",
         f"{bs * 10 / seconds:.0f}x slower")
    try:
        from distributed import Client, LocalCluster
    except ImportError:
        line("  dask", "skipped: pip install 'gasing[scale]'")
        return
    (cluster, client), start = timed(lambda: (lambda c: (c, Client(c)))(
        LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)))
    try:
        client.submit(int, 0).result()
        _, rtt = timed(lambda: client.gather([client.submit(int, k, pure=False) for k in range(100)]))
        symbolic.scan({"r_b": [2.0], "r_p": [1.0]}, OVER, samples=1000, scheduler=client)  # warm the workers
        dask, ds = timed(lambda: symbolic.scan(params, OVER, samples=samples, scheduler=client))
        same = all(np.array_equal(getattr(local, k), getattr(dask, k)) for k in ("min_distance", "singular_fraction", "sign_change"))
        line("  the same scan on a 2-worker LocalCluster", f"{ds:.1f} s", "<= 60 s", f"identical to numpy: {same}")
        line("  LocalCluster start-up (2 processes)", f"{start:.1f} s")
        line("  per-task overhead (100 empty tasks)", f"{rtt / 100 * 1e3:.1f} ms a task")
    finally:
        client.close()
        cluster.close()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="smaller scan (11x11 designs x 10^4 samples)")
    args = parser.parse_args(argv)
    print(f"gasing {gasing.__version__}, numpy {np.__version__}, {os.cpu_count()} cores")
    an = gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)
    symbolic = gasing.analyze(gasing.models.rrprr_3sps())
    print(f"{'what':<58} {'gasing':<26} {'goal':<12} baseline (same run)")
    certify_fig4a(an)
    certify_regular(an)
    path(an, generated(an))
    designs, samples = (11, 10_000) if args.quick else (41, 100_000)
    scan(symbolic, generated(symbolic), designs, samples)


if __name__ == "__main__":
    main()
