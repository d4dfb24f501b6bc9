"""Deriving every bundled mechanism, each in a fresh process: the catalogue table.

For each mechanism of ``gasing.models.BUNDLED`` a new Python process imports gasing and
times ``gasing.analyze(mechanism, numeric=True)`` (the design parameters substituted, as
``gasing derive NAME --numeric``) and, separately, the symbolic derivation (parameters kept
as symbols, as ``gasing derive NAME``) — cold: nothing cached, galgebra's motor actions
built in that process — and the whole process (interpreter start, import, derivation).
Median of ``--runs`` processes (default 3); a derivation that takes longer than
``--timeout`` seconds is reported as such. Prints a Markdown table: mechanism, dof,
subspace, derive times, terms of the condition(s), factor kinds, reference. The goal
(issue 8): every mechanism derives in ≤ 10 s in a fresh process on the 2-core machine.

    python benchmarks/bench_catalogue.py [--runs 3] [--timeout 120] [--only NAME ...]
"""

from __future__ import annotations

import argparse
import json
import re
import statistics
import subprocess
import sys
import time

CHILD = r"""
import json, sys, time
from collections import Counter
import gasing
name, numeric = sys.argv[1], sys.argv[2] == "1"
mechanism = gasing.models.bundled(name)
start, cpu = time.perf_counter(), time.process_time()
an = gasing.analyze(mechanism, numeric=numeric)
conditions = list(getattr(an, "conditions", None) or [an.condition])
if len(conditions) == 1:
    terms = [an.terms()]
else:
    from sympy import Add, expand
    terms = [len(Add.make_args(expand(c))) for c in conditions]
kinds = Counter(f.kind for f in an.factors)
legs = len(an.leg_factors)
elapsed, cpu = time.perf_counter() - start, time.process_time() - cpu
dof = len(mechanism.variables) - len(mechanism.closures)
print(json.dumps({
    "seconds": elapsed, "cpu": cpu, "dof": dof, "subspace": mechanism.subspace, "terms": terms,
    "kinds": dict(kinds), "leg_factors": legs, "description": mechanism.description,
    "redundancy": getattr(an, "redundancy", None),
}))
"""

ORDER = ("constant", "design", "parametrisation", "leg", "essential")


def run_once(name, numeric, timeout):
    import resource

    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    try:
        out = subprocess.run(
            [sys.executable, "-c", CHILD, name, "1" if numeric else "0"],
            capture_output=True, text=True, timeout=timeout, check=False,
        )
    except subprocess.TimeoutExpired:
        return {"timeout": True}
    if out.returncode != 0:
        last = (out.stderr.strip().splitlines() or ["?"])[-1]
        return {"error": last[:120] + ("…" if len(last) > 120 else "")}
    result = json.loads(out.stdout.strip().splitlines()[-1])
    result["process"] = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    result["process_cpu"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return result


def measure(name, numeric, runs, timeout):
    results = []
    for _ in range(runs):
        r = run_once(name, numeric, timeout)
        if "seconds" not in r:
            return r
        results.append(r)
    best = dict(results[0])
    best["seconds"] = statistics.median(r["seconds"] for r in results)
    best["process"] = statistics.median(r["process"] for r in results)
    best["cpu"] = statistics.median(r["cpu"] for r in results)
    best["process_cpu"] = statistics.median(r["process_cpu"] for r in results)
    return best


def fmt_time(r, timeout):
    if r.get("timeout"):
        return f"> {timeout:g} s"
    if "error" in r:
        return "error"
    return f"{r['seconds']:.2f} s ({r['cpu']:.2f})"


def _process(r):
    """The whole process's seconds (CPU), or why there are none (the numeric derivation failed)."""
    return f"{r['process']:.2f} s ({r['process_cpu']:.2f})" if "process" in r else r.get("error", "timeout")


def fmt_factors(r):
    kinds = r["kinds"]
    parts = []
    for k in ORDER + tuple(sorted(set(kinds) - set(ORDER))):
        if k in kinds:
            parts.append(k if kinds[k] == 1 else f"{k} ×{kinds[k]}")
    text = ", ".join(parts)
    if r.get("redundancy") not in (None, "none"):
        text = f"redundant {r['redundancy']}: the polynomials vanish together" + (f"; {text}" if text else "")
    if r["leg_factors"]:
        text += f" (leg_factors: {r['leg_factors']})"
    return text


def reference(description):
    m = re.search(r"\(([^()]*(?:19|20)\d\d[^()]*)\)\s*$", description)
    return m.group(1) if m else ""


def main(argv=None):
    import gasing

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--timeout", type=float, default=120.0)
    parser.add_argument("--only", nargs="+", default=None)
    args = parser.parse_args(argv)
    names = args.only or list(gasing.models.BUNDLED)
    print(f"gasing {gasing.__version__}; median of {args.runs} fresh processes per figure; "
          "derive = gasing.analyze alone, whole process = interpreter start, import, derive; wall seconds "
          "(CPU seconds in parentheses: the machine may be shared); goal ≤ 10 s\n")
    print("| mechanism | dof | subspace | derive (numeric) | whole process (numeric) | derive (symbolic) | terms | factors | reference |")
    print("|---|---|---|---|---|---|---|---|---|")
    worst = worst_cpu = 0.0  # the slowest whole fresh process, numeric (wall, CPU)
    for name in names:
        num = measure(name, True, args.runs, args.timeout)
        sym = measure(name, False, args.runs, args.timeout)
        base = num if "seconds" in num else sym
        if "seconds" not in base:
            why = base.get("error", f"> {args.timeout:g} s")
            print(f"| `{name}` | | | {fmt_time(num, args.timeout)} | | {fmt_time(sym, args.timeout)} | | {why} | |")
            worst = worst_cpu = float("inf")
            continue
        worst = max(worst, num.get("process", float("inf")))
        worst_cpu = max(worst_cpu, num.get("process_cpu", float("inf")))
        terms = " + ".join(str(t) for t in base["terms"])
        if len(base["terms"]) > 1:
            terms = f"{len(base['terms'])} polynomials: {terms}"
        print(
            f"| `{name}` | {base['dof']} | {base['subspace']} | {fmt_time(num, args.timeout)} | "
            f"{_process(num)} | {fmt_time(sym, args.timeout)} | {terms} | {fmt_factors(base)} | {reference(base['description'])} |"
        )
    print(f"\nslowest fresh process (numeric): {worst:.2f} s wall, {worst_cpu:.2f} s CPU (goal ≤ 10 s; issue 19: ≤ 1.5 s)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
