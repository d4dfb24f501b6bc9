"""Start-up of the `gasing` command, beside the interpreter's own, in one run.

    python benchmarks/bench_startup.py [--repeat 11]

Each command runs ``--repeat`` times as a fresh process; the median CPU time (user +
system, of the child, from ``wait4``) and the median wall time are printed, and each
ratio to its baseline:

* ``gasing --help``, ``gasing --version``, ``gasing list`` against ``python -c pass``
  (goal ≤ 3×): they import no sympy, numpy, galgebra or python-flint;
* a fresh ``gasing derive rrprr_3sps`` against ``python -c "import sympy, numpy"``
  (goal ≤ 1.5×): the libraries it cannot do without, against the whole derivation.

CPU time is the figure judged (the machine is shared; wall time is printed beside it).
"""

from __future__ import annotations

import argparse
import os
import platform
import shutil
import statistics
import subprocess
import sys
import time

GOALS = {"light": 3.0, "derive": 1.5}


def measure(argv, repeat):
    """Median (cpu, wall) seconds of ``argv`` run ``repeat`` times, output discarded."""
    cpu, wall = [], []
    for _ in range(repeat):
        t = time.perf_counter()
        p = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        _, status, usage = os.wait4(p.pid, 0)
        wall.append(time.perf_counter() - t)
        p.returncode = os.waitstatus_to_exitcode(status)
        if p.returncode:
            raise SystemExit(f"{' '.join(argv)} exited with {p.returncode}")
        cpu.append(usage.ru_utime + usage.ru_stime)
    return statistics.median(cpu), statistics.median(wall)


def verdict(ok):
    return "meets the goal" if ok else "MISSES the goal"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=11)
    args = ap.parse_args(argv)
    py = sys.executable
    gasing = shutil.which("gasing") or ""
    command = [gasing] if gasing else [py, "-m", "gasing.cli"]
    import numpy
    import sympy

    print(f"gasing start-up benchmark, median of {args.repeat} fresh processes")
    print(f"  {platform.processor() or platform.machine()}, {os.cpu_count()} cpus, load average {', '.join(f'{x:.1f}' for x in os.getloadavg())}; python {platform.python_version()}, "
          f"sympy {sympy.__version__}, numpy {numpy.__version__}; command {' '.join(command)}")
    base_cpu, base_wall = measure([py, "-c", "pass"], args.repeat)
    print(f"  python -c pass                           : {base_cpu * 1e3:7.1f} ms CPU  {base_wall * 1e3:7.1f} ms wall")
    for extra in (["--help"], ["--version"], ["list"]):
        cpu, wall = measure(command + extra, args.repeat)
        r = cpu / base_cpu
        print(f"  gasing {' '.join(extra):<34}: {cpu * 1e3:7.1f} ms CPU  {wall * 1e3:7.1f} ms wall  "
              f"{r:5.2f}x (wall {wall / base_wall:.2f}x)  goal <= {GOALS['light']:.0f}x: {verdict(r <= GOALS['light'])}")
    lib_cpu, lib_wall = measure([py, "-c", "import sympy, numpy"], args.repeat)
    print(f"  python -c 'import sympy, numpy'          : {lib_cpu * 1e3:7.1f} ms CPU  {lib_wall * 1e3:7.1f} ms wall")
    cpu, wall = measure(command + ["derive", "rrprr_3sps"], args.repeat)
    r = cpu / lib_cpu
    print(f"  gasing derive rrprr_3sps                 : {cpu * 1e3:7.1f} ms CPU  {wall * 1e3:7.1f} ms wall  "
          f"{r:5.2f}x (wall {wall / lib_wall:.2f}x)  goal <= {GOALS['derive']}x: {verdict(r <= GOALS['derive'])}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
