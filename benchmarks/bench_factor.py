"""Factoring the reduced condition (``factors.factorise``): this tree's against a baseline's, in one run.

    python benchmarks/bench_factor.py [--repeat N] [--baseline REV] [--only NAME ...]

For each mechanism (by default the 3-UPU wrist, the 3-RUU of tests/specs, rrprr_3sps,
three_rps, the 120° wrist of tests/specs, and every other bundled mechanism) the derivation is
done once (``gasing.analyze(..., numeric=True)``; not timed), then ``factorise(derivation,
evaluator)`` is timed — CPU seconds of this process, the median of ``--repeat`` calls — with this
tree's ``gasing/singularity/factors.py`` and with the same file at git revision ``--baseline``
(default ``main``), imported as a module of this package from ``git show`` in the same process (so
both run against the same derivation). Each row prints both times, their ratio and the factor
kinds each finds (``leg×3`` ...). The baseline's factors may differ (that is the point of issue 18:
the wrist's legs' own factors were essential); both are checked to multiply to the reduced
condition, up to a non-zero constant, exactly in the ring.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import platform
import statistics
import subprocess
import sys
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SPECS = ROOT / "tests" / "specs"
FIRST = ["three_upu_wrist", "three_ruu", "rrprr_3sps", "three_rps", "three_upu_wrist_120"]


def _baseline_module(rev: str):
    """``gasing.singularity.factors`` as it is at ``rev``, imported as ``gasing.singularity._factors_baseline``
    (the file from ``git show``, written to a temporary directory and imported from there)."""
    import tempfile

    source = subprocess.run(["git", "show", f"{rev}:gasing/singularity/factors.py"], cwd=ROOT, check=True,
                            capture_output=True, text=True).stdout
    path = Path(tempfile.mkdtemp(prefix="gasing-bench-")) / "factors_baseline.py"
    path.write_text(source, encoding="utf-8")
    name = "gasing.singularity._factors_baseline"
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def _mechanism(gasing, name: str):
    if (SPECS / f"{name}.toml").exists() and name not in gasing.models.BUNDLED:
        return gasing.read_spec(SPECS / f"{name}.toml").mechanism
    return gasing.models.bundled(name)


def _time(fn, repeat: int) -> tuple[float, object]:
    times, out = [], None
    for _ in range(repeat):
        start = time.process_time()
        out = fn()
        times.append(time.process_time() - start)
    return statistics.median(times), out


def _kinds(factors) -> str:
    c = Counter(f.kind for f in factors)
    return ", ".join(f"{k}×{n}" if n > 1 else k for k, n in c.items())


def _check(an, factors) -> bool:
    """The factors (with multiplicities) multiply to the reduced condition up to a non-zero constant."""
    ring = an.derivation.ring
    product = ring.one
    for f in factors:
        if f.in_reduced:
            product = ring.reduce(product * ring.from_expr(f.expr) ** f.multiplicity)
    reduced = an.report.reduced_element
    if not product or not reduced:
        return False
    return ring.reduce(product * reduced.LC) == ring.reduce(reduced * product.LC)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--baseline", default="main")
    ap.add_argument("--only", nargs="*", default=None)
    args = ap.parse_args(argv)
    sys.path.insert(0, str(ROOT))
    import gasing
    from gasing.singularity import factors

    baseline = _baseline_module(args.baseline)
    names = args.only or FIRST + [n for n in gasing.models.BUNDLED if n not in FIRST]
    print(f"factorise: this tree against {args.baseline} (CPU s, median of {args.repeat}); "
          f"{platform.machine()}, {os.cpu_count()} cpus, load average {', '.join(f'{x:.1f}' for x in os.getloadavg())}")
    print("| mechanism | reduced terms | this tree | baseline | ratio | factors (this tree) | factors (baseline) | products exact |")
    print("|---|---|---|---|---|---|---|---|")
    for name in names:
        an = gasing.analyze(_mechanism(gasing, name), numeric=True)
        d, ev = an.derivation, an.evaluator
        new_t, (new, _) = _time(lambda d=d, ev=ev: factors.factorise(d, ev), args.repeat)
        old_t, (old, _) = _time(lambda d=d, ev=ev: baseline.factorise(d, ev), args.repeat)
        ok = "yes" if _check(an, new) and _check(an, old) else "NO"
        print(f"| `{name}` | {len(an.report.reduced_element)} | {new_t:.3f} s | {old_t:.3f} s | {new_t / max(old_t, 1e-9):.2f} "
              f"| {_kinds(new)} | {_kinds(old)} | {ok} |", flush=True)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
