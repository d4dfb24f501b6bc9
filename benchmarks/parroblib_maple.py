"""Every parroblib robot with a Maple inverse Jacobian (``*_Jinv.m``) compared with gasing.

For each ``*_Jinv.m`` in DIR/robsynth-parroblib (DIR holds the parroblib and serroblib
checkouts side by side), tests/jinv_support.py's :func:`compare` builds the robot, finds
``--want`` configurations on gasing's singular set and ``--want`` regular (or constraint-only)
ones, and checks Maple's inverse Jacobian there (singular exactly where gasing's intended
rank loss is >= 1; its entries equal to the actuated rates from gasing's screws). One row per
robot is appended to the CSV as soon as it is done (a re-run skips the robots already in it,
so the run can be chunked and resumed); the summary per class is printed and written beside it.

A benchmark, not a test: the whole run takes about an hour on one core (the 3T3R robots ~1-2
minutes each); the CI runs a seeded sample (tests/test_parroblib_jinv.py, slow).

    python benchmarks/parroblib_maple.py --data DIR [--want 10] [--budget 240] [--limit N] [--summary-only]
"""

from __future__ import annotations

import argparse
import csv
import sys
import time
from collections import Counter, defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "tests"))

import jinv_support  # noqa: E402

RESULTS = ROOT / "benchmarks" / "results" / "parroblib_maple.csv"
SUMMARY = ROOT / "benchmarks" / "results" / "parroblib_maple.md"
COLUMNS = ("robot", "class", "singular", "regular", "constraint_only", "constraint_jinv_singular", "leg_singular",
           "mobility_wrong", "disagreements", "mismatch", "seed", "skipped", "seconds", "first_disagreement")


def _class_of(path: Path) -> str:
    return path.parts[-4][len("sym_"):]


def names(data: Path) -> list[tuple[str, str]]:
    """(robot, class) of every shipped Jinv file, in the order of the run: 2T1R, 3T1R, then
    three 3T0R robots to one 3T3R one (the 3T3R ones cost the most), so that a partial run
    covers every class."""
    by_class: dict[str, list[str]] = defaultdict(list)
    for p in sorted((data / "robsynth-parroblib").glob("sym_*/*/hd_*/*_Jinv.m")):
        by_class[_class_of(p)].append(p.name[: -len("_Jinv.m")])
    out = [(n, c) for c in ("2T1R", "3T1R") for n in by_class.pop(c, [])]
    a, b = by_class.pop("3T0R", []), by_class.pop("3T3R", [])
    while a or b:
        out += [(n, "3T0R") for n in a[:3]] + [(n, "3T3R") for n in b[:1]]
        a, b = a[3:], b[1:]
    for c, ns in sorted(by_class.items()):
        out += [(n, c) for n in ns]
    return out


def passed(row: dict[str, str], want: int) -> bool:
    return (not row["skipped"] and int(row["disagreements"]) == 0 and int(row["singular"]) >= want
            and int(row["regular"]) + int(row["constraint_only"]) >= want)


def summary(rows: list[dict[str, str]], want: int) -> str:
    lines = [f"# parroblib's Maple inverse Jacobians against gasing ({want} singular + {want} regular wanted)", "",
             "| class | Jinv files | compared (passed) | singular configs | regular configs | constraint-only configs "
             "(Jinv singular there) | disagreements | unverifiable | max mismatch |",
             "|---|---|---|---|---|---|---|---|---|"]
    by: dict[str, list[dict[str, str]]] = defaultdict(list)
    for r in rows:
        by[r["class"]].append(r)
    for cls in sorted(by):
        rs = by[cls]
        ok = [r for r in rs if not r["skipped"] or int(r["singular"]) + int(r["regular"]) > 0]
        unver = [r for r in rs if r["skipped"] and int(r["singular"]) + int(r["regular"]) + int(r["constraint_only"]) == 0]
        lines.append(
            f"| {cls} | {len(rs)} | {len(ok)} ({sum(passed(r, want) for r in rs)}) | "
            f"{sum(int(r['singular']) for r in rs)} | {sum(int(r['regular']) for r in rs)} | "
            f"{sum(int(r['constraint_only']) for r in rs)} ({sum(int(r['constraint_jinv_singular']) for r in rs)}) | "
            f"{sum(int(r['disagreements']) for r in rs)} | {len(unver)} | "
            f"{max((float(r['mismatch']) for r in rs if r['mismatch'] and not int(r.get('mobility_wrong') or 0)), default=0.0):.1e} |")
    reasons = Counter(r["skipped"].split(":")[0] if "actuation.csv" not in r["skipped"] else "robot not in its actuation.csv"
                      for r in rows if r["skipped"])
    lines += ["", "Skipped or short (reason: robots):", ""]
    lines += [f"- {k}: {v}" for k, v in sorted(reasons.items())]
    wrong = [r["robot"] for r in rows if int(r.get("mobility_wrong") or 0)]
    if wrong:
        lines += ["", "gasing's mechanism cannot make the intended motion (no Jinv to compare; mobility wrong): "
                  + ", ".join(wrong)]
    bad = [r for r in rows if int(r["disagreements"])]
    if bad:
        lines += ["", "Disagreements (first of each robot):", ""]
        lines += [f"- {r['robot']}: {r['disagreements']} ({r['first_disagreement']})" for r in bad]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", type=Path, required=True)
    ap.add_argument("--out", type=Path, default=RESULTS)
    ap.add_argument("--want", type=int, default=10)
    ap.add_argument("--budget", type=float, default=240.0)
    ap.add_argument("--limit", type=int, default=0, help="stop after this many new robots (0: all)")
    ap.add_argument("--summary-only", action="store_true")
    args = ap.parse_args(argv)
    done: dict[str, dict[str, str]] = {}
    if args.out.exists():
        with args.out.open(encoding="utf-8") as fh:
            done = {r["robot"]: r for r in csv.DictReader(fh)}
    todo = [(n, c) for n, c in names(args.data) if n not in done]
    if not args.summary_only:
        new = not args.out.exists()
        with args.out.open("a", encoding="utf-8", newline="") as fh:
            w = csv.writer(fh)
            if new:
                w.writerow(COLUMNS)
            for k, (name, cls) in enumerate(todo):
                if args.limit and k >= args.limit:
                    break
                t = time.monotonic()
                r = jinv_support.compare(name, args.data, want=args.want, budget=args.budget)
                row = [name, r.dof_class or cls, r.singular, r.regular, r.constraint_only, r.constraint_jinv_singular,
                       r.leg_singular, r.mobility_wrong, len(r.disagreements) - (1 if r.mobility_wrong else 0), f"{r.mismatch:.2e}", r.seed, r.skipped,
                       f"{time.monotonic() - t:.1f}", r.disagreements[0] if r.disagreements else ""]
                w.writerow(row)
                fh.flush()
                done[name] = dict(zip(COLUMNS, map(str, row)))
                print(f"[{k + 1}/{len(todo)}] " + " ".join(map(str, row[:13])), flush=True)
    text = summary(list(done.values()), args.want)
    missing = Counter(c for n, c in names(args.data) if n not in done)
    if missing:
        text += ("\nNot run yet (the run is resumable): " + ", ".join(f"{c} {k}" for c, k in sorted(missing.items()))
                 + f" of {len(names(args.data))} shipped files.\n")
    print(text)
    if args.out == RESULTS:
        SUMMARY.write_text(text, encoding="utf-8")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
