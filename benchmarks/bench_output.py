"""Writing every output format of every bundled mechanism, once derived, in one run.

    python benchmarks/bench_output.py [--only NAME ...] [--numeric]

For each mechanism of ``gasing.models.BUNDLED`` (mechanisms added later are included
automatically): the derivation (``gasing.analyze``, not part of the output figure), then
the first use of the analysis' sympy expressions (condition, factors, constraints,
closures — built lazily from the engine's ring), then each format as ``gasing derive
--format F`` writes it — text, json, latex (the standalone document of ``-o``), python, c —
with its size. Times are CPU seconds of this process (the machine may be shared; wall
time is longer under load). Goal: every format ≤ 3 s (expressions included: the worst format is
judged with them). Each output is checked: the JSON parses, the Python compiles, the
texts are non-empty. The formats are written before the sympy expressions are first used
(the printers read the exact polynomials' tables; ``exprs`` is what building the sympy views
costs afterwards, for a user who asks for them).

``--tables``: reading a closed form into a table, from the exact polynomial (``TrigPoly``)
against parsing its sympy expression, in the same run: the regions ``Polynomial``
(``from_trigpoly`` / ``from_expr``) and the codegen plan's monomial tables. Goal: ≥ 10×.

``--fresh``: ``gasing derive NAME --format F`` in a fresh process per format (CPU seconds of
the child), beside the floor of a process that only imports sympy and numpy. Goal (#19):
each ≤ 1.5 s.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time

GOAL = 3.0


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--only", nargs="*", default=None, help="mechanism names (default: all bundled)")
    ap.add_argument("--numeric", action="store_true", help="derive with numeric=True")
    ap.add_argument("--tables", action="store_true", help="table reading: TrigPoly against parsing sympy")
    ap.add_argument("--fresh", action="store_true", help="gasing derive in a fresh process per format")
    args = ap.parse_args(argv)
    if args.tables:
        return tables(args)
    if args.fresh:
        return fresh(args)
    import sympy

    import gasing
    from gasing import cli
    from gasing.export import codegen, latex

    names = args.only or list(gasing.models.BUNDLED)
    print(f"gasing output benchmark (numeric={args.numeric}); goal: each format <= {GOAL:.0f} s once derived")
    print(f"  {platform.processor() or platform.machine()}, {os.cpu_count()} cpus, load average {', '.join(f'{x:.1f}' for x in os.getloadavg())}; python {platform.python_version()}, "
          f"gasing {gasing.__version__}, sympy {sympy.__version__}")
    formats = {
        "text": lambda an, src: cli.derive.text_report(an),
        "json": lambda an, src: cli.derive.json_report(an, src),
        "latex": lambda an, src: latex.document(an, codegen.header_lines(src, "bench")),
        "python": lambda an, src: codegen.python_source(an, src, "bench"),
        "c": lambda an, src: codegen.c_source(an, src, "bench"),
    }
    checks = {
        "json": lambda s: bool(json.loads(s)),
        "python": lambda s: compile(s, "<generated>", "exec") is not None,
    }
    missed = []
    print(f"  {'mechanism':<24} {'derive':>8} {'exprs':>7}  " + "  ".join(f"{f:>15}" for f in formats) + "  verdict")
    for name in names:
        t = time.process_time()
        an = gasing.analyze(gasing.models.bundled(name), numeric=args.numeric)
        t_derive = time.process_time() - t
        cells, worst = [], 0.0
        for fmt, write in formats.items():
            t = time.process_time()
            text = write(an, name)
            dt = time.process_time() - t
            ok = bool(text) and checks.get(fmt, bool)(text)
            worst = max(worst, dt)
            cells.append(f"{dt:6.2f} s {len(text) / 1e3:6.0f}k" + ("" if ok else "!"))
            if not ok:
                missed.append(f"{name} {fmt}: output check failed")
        t = time.process_time()
        an.conditions, an.reduced, an.constraint, an.closures, [f.expr for f in an.factors]  # noqa: B018 - first use
        t_expr = time.process_time() - t
        good = worst <= GOAL
        if not good:
            missed.append(name)
        print(f"  {name:<24} {t_derive:6.2f} s {t_expr:5.2f} s  " + "  ".join(f"{c:>15}" for c in cells)
              + f"  {'meets the goal' if good else 'MISSES the goal'}")
    print("  (s: seconds to write the format; k: thousands of characters; exprs: first use of the sympy expressions, after)")
    return 1 if any("check failed" in m for m in missed) else 0


def _cpu(fn, repeat=1):
    best = float("inf")
    out = None
    for _ in range(repeat):
        t = time.process_time()
        out = fn()
        best = min(best, time.process_time() - t)
    return best, out


def tables(args):
    """Table reading from the TrigPoly against parsing sympy, same run, same analyses."""
    import importlib

    import gasing
    from gasing.regions.intervals import Polynomial

    plan = importlib.import_module("gasing.export.codegen.plan")
    names = args.only or list(gasing.models.BUNDLED)
    print("table reading: the exact polynomial's table against parsing the sympy expression (CPU s, the first call: what gasing derive makes)")
    print(f"  {'mechanism':<24} {'terms':>6} {'regions sympy':>14} {'regions table':>14} {'ratio':>7}"
          f" {'codegen sympy':>14} {'codegen table':>14} {'ratio':>7} {'best5':>7}")
    worst = worst_steady = float("inf")
    for name in names:
        an = gasing.analyze(gasing.models.bundled(name), numeric=args.numeric)
        try:
            polys, exprs = an.conditions_polys + an.constraint_polys, list(an.conditions) + list(an.constraint)
        except Exception as err:  # noqa: BLE001 - report and go on
            print(f"  {name:<24} skipped: {err}")
            continue
        dims = [v.name for v in an.variables] + [p.name for p in an.free_parameters]
        kinds = [v.kind for v in an.mechanism.variables] + ["length"] * len(an.free_parameters)
        r_sym, _ = _cpu(lambda: [Polynomial.from_expr(e, dims, kinds) for e in exprs])  # noqa: B023
        r_tab, _ = _cpu(lambda: [Polynomial.from_trigpoly(p, dims, kinds) for p in polys])  # noqa: B023
        gens = plan._generators(an.mechanism.variables, tuple(an.free_parameters))
        c_sym, _ = _cpu(lambda: [plan._terms(e, gens, "bench") for e in exprs])  # noqa: B023
        c_tab, _ = _cpu(lambda: [plan._terms(p, gens, "bench") for p in polys])  # noqa: B023
        # the same again, best of 5: the steady cost of a call, without the first call's warm-up
        b_sym, _ = _cpu(lambda: [plan._terms(e, gens, "bench") for e in exprs], 5)  # noqa: B023
        b_tab, _ = _cpu(lambda: [plan._terms(p, gens, "bench") for p in polys], 5)  # noqa: B023
        ratios = (r_sym / max(r_tab, 1e-9), c_sym / max(c_tab, 1e-9))
        steady = b_sym / max(b_tab, 1e-9)
        worst = min(worst, *ratios)
        worst_steady = min(worst_steady, ratios[0], steady)
        print(f"  {name:<24} {sum(len(p) for p in polys):>6} {r_sym:>12.4f} s {r_tab:>12.4f} s {ratios[0]:>6.1f}x"
              f" {c_sym:>12.4f} s {c_tab:>12.4f} s {ratios[1]:>6.1f}x {steady:>6.1f}x")
    print(f"  goal >= 10x, first calls: {'met' if worst >= 10 else 'MISSED'} (worst {worst:.1f}x); "
          f"codegen best of 5: {'met' if worst_steady >= 10 else 'MISSED'} (worst {worst_steady:.1f}x)")
    return 0


def fresh(args):
    """``gasing derive`` per format in a fresh process, beside the import floor."""
    import resource
    import subprocess

    import gasing

    names = args.only or ["three_rps"]
    env = dict(os.environ, PYTHONPATH=os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

    def child(cmd):
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t = time.perf_counter()
        proc = subprocess.run(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=600)
        wall = time.perf_counter() - t
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
        return cpu, wall, proc.returncode

    floor, floor_wall, _ = child([sys.executable, "-c", "import sympy, numpy"])
    print(f"fresh process per format, CPU s (wall s); floor: import sympy, numpy = {floor:.2f} s ({floor_wall:.2f}); goal <= 1.5 s")
    worst = 0.0
    for name in names:
        cells = []
        for fmt in ("text", "json", "latex", "python", "c"):
            extra = ["--numeric"] if args.numeric else []
            cpu, wall, rc = child([sys.executable, "-m", "gasing", "derive", name, "--format", fmt, *extra])
            worst = max(worst, cpu)
            cells.append(f"{fmt} {cpu:5.2f} ({wall:5.2f})" + ("" if rc == 0 else f" rc={rc}"))
        print(f"  {name:<20} " + "  ".join(cells))
    print(f"  goal <= 1.5 s each: {'met' if worst <= 1.5 else 'MISSED'} (worst {worst:.2f} s; gasing {gasing.__version__})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
