"""The architecture verdict's cost per robot: at 2 random assemblies (the baseline, the rule
before assembly modes) and with the assembly-mode rule of ``generic_verdict`` (24 assemblies,
or up to 32 attempts when they fall in more than one mode), the same robots in the same run.

Each robot is read from the catalogue's tables and built once; both verdicts build their own
numeric model (as a batch row does) and are timed whole. The robots are the ones the tests use
(tests/data/parroblib), or the named ones from a full checkout (``--data DIR NAME ...``).

    python benchmarks/verdict_modes.py [--data DIR NAME ...]
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from gasing.errors import MechanismError  # noqa: E402
from gasing.importers import parroblib  # noqa: E402
from gasing.singularity.architecture import generic_verdict  # noqa: E402

TEST_DATA = ROOT / "tests" / "data" / "parroblib"
DEFAULT = ("P3RRR1G1P1A1", "P3PRR1G1P1A1", "P3PRRR1G1P1A1", "P4PRRR1G1P1A1", "P4RRPRR8G1P1A1")


def _timed(mech: object, seed: str, **kw: int) -> tuple[float, str]:
    start = time.perf_counter()
    try:
        v = generic_verdict(mech, seed=seed, **kw)  # type: ignore[arg-type]
    except MechanismError:
        return time.perf_counter() - start, "no assembly"
    return time.perf_counter() - start, v.modes_cell()


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=str(TEST_DATA))
    ap.add_argument("names", nargs="*")
    args = ap.parse_args()
    names = args.names or list(DEFAULT)
    print("| robot | 2 assemblies (s) | modes rule (s) | modes |")
    print("|---|---|---|---|")
    before, after = [], []
    for name in names:
        mech = parroblib.build(parroblib.read_robot(name, args.data)).mechanism
        t0, _ = _timed(mech, name, points=2, agreeing=2)
        t1, modes = _timed(mech, name)
        before.append(t0)
        after.append(t1)
        print(f"| {name} | {t0:.2f} | {t1:.2f} | {modes} |", flush=True)
    print(f"\nmedian per robot: {statistics.median(before):.2f} s at 2 assemblies (baseline), "
          f"{statistics.median(after):.2f} s with the assembly-mode rule")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
