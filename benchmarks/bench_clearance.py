"""Clearance, closest singularities, planned paths and optimised designs: issue 21's goals, each beside a baseline.

    python benchmarks/bench_clearance.py [--quick]

One process, warm (each closed form derived and its interval tables built before timing):

* the 5-dof manipulator (rrprr_3sps) at a regular pose near Fig. 4a, all five variables, 1 % gap;
  baseline: a sampled estimate (the nearest of 10⁵ random configurations in the box of radius
  r_out where the condition has the other sign — an upper bound only, nothing proved);
* the octahedral Gough–Stewart platform, orientation clearance at a fixed position (psi, theta,
  phi; Jiang and Gosselin's question), 1 % gap; the same baseline;
* the planar 3-RPR of Innocenti and Parenti-Castelli: the non-singular assembly-mode change
  planned and certified; baseline: the straight line between the two modes (check_path
  counts its crossings);
* three_rps, 2 design parameters (r_b, r_p) optimised for clearance at home on a 2-worker dask
  LocalCluster; baseline in the same run: the sampled condition-number rule (reject a design
  where cond(J) > 1e5 at N samples about home), its pick and any design it calls safe that the
  certificate refutes.
"""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

import numpy as np

import gasing
from gasing.mechanism.spec import read_spec

ROOT = Path(__file__).resolve().parent.parent
RRPRR_HOME = {"theta1": 0.0, "theta2": 0.05, "d3": 1.5, "theta4": 0.0, "theta5": 0.0}
OCTA_HOME = {"x": 0.0, "y": 0.0, "z": 1.5, "psi": 0.1, "theta": 0.1, "phi": 0.1}
START = {"x": 14.67394366, "y": -3.01260312, "phi": math.atan2(0.846133465853, -0.532971066723)}
GOAL = {"x": -5.49566082, "y": -13.93549828, "phi": math.atan2(-0.0473136995614, 0.998880079806)}
PLAN_BOX = {"x": (-20, 20), "y": (-20, 20), "phi": (-0.5, 2.5)}


def timed(f):
    """f() with its wall time; the CPU time of this process is kept in timed.cpu (the machine
    may be shared: the wall time then counts other processes' turns too)."""
    t, c = time.perf_counter(), time.process_time()
    out = f()
    timed.cpu = time.process_time() - c
    return out, time.perf_counter() - t


def line(what, value, goal="", baseline=""):
    print(f"{what:<52} {value:<34} {goal:<10} {baseline}")


def sampled_estimate(an, result, n, rng):
    """The nearest sampled configuration (in the box of radius r_out) where the condition has
    the other sign than at the centre: an upper bound on the clearance, no certificate."""
    names = list(result.dimensions)
    f = an.lambdify("condition")
    c = np.array([result.center[k] for k in names])
    pts = np.repeat(c[None], n, 0)
    for k in result.over:
        i = names.index(k)
        pts[:, i] += rng.uniform(-1, 1, n) * result.r_out * result.scale[k]
    v = f(*(pts[:, i] for i in range(len(names))))
    v0 = f(*c)
    far = pts[np.sign(v) != np.sign(v0)]
    if not len(far):
        return math.inf
    return min(result.distance(dict(zip(names, p))) for p in far)


def clearance_goal(name, an, home, over, goal_seconds, rng, samples):
    an.clearance(home, over=over, max_radius=0.05)  # warm: interval tables and gradients built
    result, seconds = timed(lambda: an.clearance(home, over=over))
    cpu = timed.cpu
    est, est_s = timed(lambda: sampled_estimate(an, result, samples, rng))
    ok = "met" if seconds <= goal_seconds and result.gap <= 0.01 else "MISSED"
    line(f"{name}: clearance ({', '.join(result.over)})", f"{seconds:.2f} s (CPU {cpu:.2f} s), {result.boxes} boxes",
         f"<= {goal_seconds:g} s", ok)
    line("  r_in (proved) / r_out (witness) / gap", f"{result.r_in:.6g} / {result.r_out:.6g} / {result.gap:.2%}")
    shown = "none found (inf)" if math.isinf(est) else f"{est:.6g}"
    line(f"  baseline: sampled upper bound ({samples:.0e} samples)", f"{shown} in {est_s:.2f} s",
         "", "no certificate")
    return result


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="smaller optimisation grid")
    parser.add_argument("--only", choices=["clearance", "plan", "optimise"], help="one of the questions only")
    args = parser.parse_args(argv)
    rng = np.random.default_rng(0)
    print(f"gasing {gasing.__version__}; numpy {np.__version__}")
    line("question", "measured", "goal", "baseline / verdict")

    if args.only in (None, "clearance"):
        clearance_goals(rng)
    if args.only in (None, "plan"):
        plan_goal()
    if args.only in (None, "optimise"):
        optimise_goal(args.quick)


def clearance_goals(rng):
    rrprr = gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)
    clearance_goal("rrprr_3sps near Fig. 4a", rrprr, RRPRR_HOME, None, 2.0, rng, 100_000)
    octa = gasing.analyze(gasing.models.bundled("octahedral_gough_stewart"), numeric=True)
    clearance_goal("octahedral Gough-Stewart, orientation", octa, OCTA_HOME, ["psi", "theta", "phi"], 10.0, rng,
                   100_000)


def plan_goal():
    innocenti = gasing.analyze(read_spec(ROOT / "tests" / "specs" / "innocenti_3rpr.toml").mechanism, numeric=True)
    plan, seconds = timed(lambda: innocenti.plan_path(START, GOAL, PLAN_BOX))
    cpu = timed.cpu
    line("Innocenti 3-RPR assembly-mode change",
         f"{plan.status} in {seconds:.1f} s (CPU {cpu:.1f} s), {len(plan.waypoints)} waypoints",
         "<= 60 s", "met" if plan.free and seconds <= 60 else "MISSED")
    line("  certified free boxes searched / depth", f"{plan.boxes} / {plan.depth}")
    straight = innocenti.check_path([START, GOAL])
    line("  baseline: the straight line between the modes",
         f"{sum(c.kind == 'crossing' for c in straight.crossings)} crossing(s)", "", straight.status)


def optimise_goal(quick):
    three = gasing.analyze(gasing.models.bundled("three_rps"))
    grid, refine = (2, 0) if quick else (3, 1)
    opt, seconds = timed(lambda: three.optimise(
        {"r_b": (1.5, 2.5), "r_p": (0.75, 1.25)}, objective="clearance",
        at={"d1": 1.5, "phi1": 0.0, "phi3": 0.0}, near={"theta1": 0.0, "phi2": 0.0},
        grid=grid, refine=refine, radius=0.2, samples=200, tol=0.05, max_radius=1.0, workers=2))
    ok = "met" if seconds <= 60 and (opt.baseline_pick_value is None or opt.best_value >= opt.baseline_pick_value) \
        else "MISSED"
    line(f"three_rps optimise r_b, r_p ({len(opt.designs)} designs, {opt.backend})",
         f"{seconds:.1f} s (CPU: here {timed.cpu:.1f} s, designs {opt.cpu_seconds:.1f} s)", "<= 60 s", ok)
    best = ", ".join(f"{k}={v:.4g}" for k, v in opt.best.items())
    line("  certified optimum (r_in at home, 5 % gap)", f"{best}: {opt.best_value:.4g}")
    pick = "none safe" if opt.baseline_pick is None else ", ".join(f"{k}={v:.4g}" for k, v in opt.baseline_pick.items())
    line("  baseline: cond(J) <= 1e5 at 200 samples, its pick",
         f"{pick}: {opt.baseline_pick_value if opt.baseline_pick_value is None else round(opt.baseline_pick_value, 4)}",
         "", f"{sum(opt.baseline_safe)}/{len(opt.designs)} called safe")
    line("  designs the rule calls safe, the certificate refutes", f"{len(opt.refuted)}", "",
         "none found" if not opt.refuted else ", ".join(str(d) for d in opt.refuted))


if __name__ == "__main__":
    main()
