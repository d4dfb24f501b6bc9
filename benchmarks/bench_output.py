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
texts are non-empty.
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
    args = ap.parse_args(argv)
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
        t = time.process_time()
        an.conditions, an.reduced, an.constraint, an.closures, an.factors  # noqa: B018 - first use
        t_expr = time.process_time() - t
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
        good = worst + t_expr <= GOAL
        if not good:
            missed.append(name)
        print(f"  {name:<24} {t_derive:6.2f} s {t_expr:5.2f} s  " + "  ".join(f"{c:>15}" for c in cells)
              + f"  {'meets the goal' if good else 'MISSES the goal'}")
    print("  (s: seconds to write the format; k: thousands of characters; exprs: first use of the sympy expressions)")
    return 1 if any("check failed" in m for m in missed) else 0


if __name__ == "__main__":
    sys.exit(main())
