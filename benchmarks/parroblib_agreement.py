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


def agrees(row: dict[str, str]) -> bool:
    """The label against the row's modes, by :func:`gasing.batch.label_agrees`'s rule (a mode
    with the wrong mobility never agrees), recomputed from the stored ranks so that rows written
    before the rule are judged by it too: ``modes`` cells ``generic,platform[,wrong]×count``, or
    for rows without modes the row's own platform loss and mobility."""
    cells = [m for m in (row.get("modes") or "").split(";") if m]
    if not cells:
        own = row["platform_rank_loss"] if row["platform_rank_loss"] != "" else row["generic_rank_loss"]
        return row["mobility"] == "ok" and own == row["label"]
    for cell in cells:
        parts = cell.split("×")[0].split(",")
        loss = parts[0] if parts[1] == "-" else parts[1]
        if "wrong" not in parts[2:] and loss == row["label"]:
            return True
    return False


def _via_other_mode(row: dict[str, str]) -> bool:
    """Whether the label is matched only by a mode other than the regular-most (the first in the
    ``modes`` cell, ``generic,platform[,wrong]×count;...``)."""
    cells = [m for m in (row.get("modes") or "").split(";") if m]
    if len(cells) < 2:
        return False
    generic, platform = cells[0].split("×")[0].split(",")[:2]
    first = generic if platform == "-" else platform
    return row["label"] != first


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
