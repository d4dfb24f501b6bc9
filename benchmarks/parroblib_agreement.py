"""Agreement with parroblib's labels, per class, from the label run's CSV.

Reads ``benchmarks/results/parroblib_labels.csv`` (one row per robot: name, class, status,
label, platform_rank_loss, generic_rank_loss, mobility, agrees, seconds, reason, modes — the
verdict's assembly modes, ``generic,platform×count;...``, empty in rows run before it) and prints a
Markdown table per class: robots run, verdicts, agreeing verdicts, disagreements, over budget,
no assembly found, leg chain missing from serroblib; the agreeing share of the verdicts
(over budget counted as disagreeing) and of every robot that can be built from public data.
Optionally merges ``gasing batch`` output files (its own column order) into that CSV first: a
robot's newer row replaces its older one.

    python benchmarks/parroblib_agreement.py [--data DIR --merge batch.csv ...]
"""

from __future__ import annotations

import argparse
import csv
import sys
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

RESULTS = ROOT / "benchmarks" / "results" / "parroblib_labels.csv"
COLUMNS = ("name", "class", "status", "label", "platform_rank_loss", "generic_rank_loss", "mobility", "agrees",
           "seconds", "reason", "modes")
VERDICTS = ("regular", "derived", "architecture singular")


def _short_reason(row: dict[str, str]) -> str:
    reason = row.get("reason", "")
    if "no configuration satisfying" in reason:
        why = reason.split("; adjusting the dimensions: ", 1)
        return "no assembly found" + (f" (adjusting the dimensions: {why[1]})" if len(why) > 1 else "")
    if "no chain" in reason:
        return f"leg chain missing in serroblib ({reason.rsplit('no chain ', 1)[1].strip()})"
    if row["status"] in VERDICTS and "assembled after adjusting dimensions" in reason:
        return "assembled after adjusting dimensions" + reason.rsplit("assembled after adjusting dimensions", 1)[1]
    if row["status"] in VERDICTS and "assembled at the dimensions of seed" in reason:
        return "dimensions of seed " + reason.rsplit("seed ", 1)[1].strip()
    return "" if row["status"] in VERDICTS else reason[:160]


def merge(paths: list[str], data: str) -> None:
    from gasing.importers import parroblib

    rows = {r["name"]: r for r in csv.DictReader(RESULTS.open(encoding="utf-8"))}
    classes = {}
    for c in ("2T1R", "3T0R", "3T1R", "3T3R"):
        for n in parroblib.robot_names(data, c):
            classes[n] = c
    for p in paths:
        for r in csv.DictReader(open(p, encoding="utf-8")):
            rows[r["name"]] = {"name": r["name"], "class": classes.get(r["name"], ""), "status": r["status"],
                               "label": r["label"], "platform_rank_loss": r["platform_rank_loss"],
                               "generic_rank_loss": r["generic_rank_loss"], "mobility": r["mobility"],
                               "agrees": r["agrees"], "seconds": r["seconds"], "reason": _short_reason(r),
                               "modes": r.get("modes", "")}
    order = {c: i for i, c in enumerate(("2T1R", "3T0R", "3T1R", "3T3R"))}
    with RESULTS.open("w", encoding="utf-8", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(COLUMNS)
        for r in sorted(rows.values(), key=lambda r: (order.get(r["class"], 9), r["name"])):
            if r["status"] in VERDICTS and r["label"] != "":
                r["agrees"] = "yes" if agrees(r) else "no"  # every row by the one rule
            w.writerow([r.get(c) or "" for c in COLUMNS])  # rows from before the modes column: empty


def _modes(row: dict[str, str]) -> tuple:
    """The row's ``modes`` cells read back as :class:`~gasing.singularity.architecture.Mode`."""
    from gasing.singularity.architecture import Mode

    return tuple(Mode.from_cell(m) for m in (row.get("modes") or "").split(";") if m)


def agrees(row: dict[str, str]) -> bool:
    """The label against the row's stored ranks by :func:`gasing.batch.label_agrees` itself (a
    mode with the wrong mobility never agrees), so that rows written before that rule are judged
    by it too; rows without modes by their own platform loss and mobility."""
    from gasing.batch import label_agrees
    from gasing.singularity.architecture import Verdict

    def number(cell: str) -> int | None:
        return int(cell) if cell != "" else None

    generic, platform = number(row["generic_rank_loss"]), number(row["platform_rank_loss"])
    verdict = Verdict(False, generic or 0, platform, row["mobility"], 0, 0, "", _modes(row))
    return label_agrees(verdict, int(row["label"]))


def _via_other_mode(row: dict[str, str]) -> bool:
    """Whether the label is matched only by a mode other than the regular-most (the first one)."""
    modes = _modes(row)
    if len(modes) < 2:
        return False
    first = modes[0].platform_rank_loss if modes[0].platform_rank_loss is not None else modes[0].generic_rank_loss
    return int(row["label"]) != first


def table() -> str:
    rows = list(csv.DictReader(RESULTS.open(encoding="utf-8")))
    out = ["| class | run | verdicts | agree | of them via another mode | disagree | over budget | no assembly | chain missing "
           "| agree / (verdicts + over budget) | agree / buildable |",
           "|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in ("2T1R", "3T0R", "3T1R", "3T3R"):
        rs = [r for r in rows if r["class"] == c]
        n = Counter()
        for r in rs:
            if r["status"] in VERDICTS and r["label"] != "":
                n["verdicts"] += 1
                ok = agrees(r)
                n["agree" if ok else "disagree"] += 1
                n["via"] += ok and _via_other_mode(r)
            elif r["status"] == "over budget":
                n["over"] += 1
            elif "no assembly" in r["reason"]:
                n["noasm"] += 1
            elif "missing" in r["reason"]:
                n["missing"] += 1
        share = f"{100 * n['agree'] / (n['verdicts'] + n['over']):.1f} %" if n["verdicts"] + n["over"] else "-"
        buildable = len(rs) - n["missing"]
        whole = f"{100 * n['agree'] / buildable:.1f} %" if buildable else "-"
        out.append(f"| {c} | {len(rs)} | {n['verdicts']} | {n['agree']} | {n['via']} | {n['disagree']} | {n['over']} | "
                   f"{n['noasm']} | {n['missing']} | {share} | {whole} |")
    return "\n".join(out)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--merge", nargs="*", default=[], help="gasing batch CSV files to merge in first")
    ap.add_argument("--data", help="the checkout the batch ran on (to classify merged rows)")
    args = ap.parse_args()
    if args.merge:
        if not args.data:
            ap.error("--merge needs --data")
        merge(args.merge, args.data)
    print(table())
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
