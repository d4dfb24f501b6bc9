"""Catalogue throughput: parroblib robots per minute through ``gasing.batch.run``, locally and
on a 2-worker dask LocalCluster, the same robots in the same run.

Each robot is read from the catalogue's tables, built and given its architecture verdict (ranks
at random assembled configurations; ``derive=False``, as ``gasing batch --no-derive``), each in
its own process with the batch budget (60 s, 4 GB). The baseline is the local run (one process
at a time); the figure is the 2-worker run. The robots are the ones the tests use
(tests/data/parroblib), or every robot of ``--class`` from a full checkout (``--data DIR``).

    python benchmarks/bench_batch.py [--data DIR --class 3T0R --limit 20]
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from gasing.batch import Task, run  # noqa: E402
from gasing.importers import parroblib  # noqa: E402

TEST_DATA = ROOT / "tests" / "data" / "parroblib"


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(TEST_DATA))
    ap.add_argument("--class", dest="dof_class", action="append", default=[])
    ap.add_argument("--limit", type=int, default=0)
    args = ap.parse_args()
    classes = args.dof_class or ["2T1R", "3T0R", "3T1R"]
    names = [n for c in classes for n in parroblib.robot_names(args.data, c)]
    if args.limit:
        names = names[: args.limit]
    tasks = [Task(n, "parroblib", args.data, derive=False) for n in names]
    figures = {}
    for label, workers in (("local (1 process at a time)", 0), ("dask LocalCluster, 2 workers", 2)):
        scheduler = None
        cluster = client = None
        if workers:  # the cluster is started first: its start-up is reported, not counted
            from dask.distributed import Client, LocalCluster

            t0 = time.perf_counter()
            cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
            client = Client(cluster)
            client.run(lambda: __import__("gasing.batch"))
            print(f"dask LocalCluster start-up: {time.perf_counter() - t0:.1f} s (not counted)")
            scheduler = cluster.scheduler_address
        start = time.perf_counter()
        rows = run(tasks, seconds=60, memory_mb=4096, scheduler=scheduler)
        elapsed = time.perf_counter() - start
        if client is not None and cluster is not None:
            client.close()
            cluster.close()
        per_minute = 60 * len(rows) / elapsed
        figures[label] = per_minute
        statuses = {s: sum(r.status == s for r in rows) for s in sorted({r.status for r in rows})}
        print(f"{label}: {len(rows)} robots in {elapsed:.1f} s = {per_minute:.1f} robots/min  {statuses}")
    import os

    print(f"machine load average (1, 5, 15 min) at the end: {', '.join(f'{x:.1f}' for x in os.getloadavg())}")
    base, fig = figures["local (1 process at a time)"], figures["dask LocalCluster, 2 workers"]
    print(f"2 workers / local: {fig / base:.2f}x (baseline {base:.1f} robots/min, figure {fig:.1f} robots/min)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
