"""``gasing certify``, ``gasing path`` and ``gasing scan``: the regional commands.

Exit statuses (the project's one table, :data:`gasing.cli.EXIT_STATUSES`): 0 free, 3 a
singularity found (it wins over undecided), 4 undecided remains, 2 a malformed argument,
1 a runtime failure (a bad file, a box that does not fit the mechanism); errors are one line
on stderr. Progress goes to stderr.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import time
from pathlib import Path

from ..errors import GasingError

#: Exit statuses of a verdict (gasing.cli.EXIT_STATUSES); kept here so that building the parser
#: imports no numpy.
STATUS_CODES = {"free": 0, "singular": 3, "undecided": 4}

__all__ = ["add_parsers", "COMMANDS"]

_EXAMPLES = """\
examples:
  gasing certify rrprr_3sps --box theta1=-0.05:0.05 theta2=-0.05:0.05 theta4=-0.05:0.05 theta5=-0.05:0.05 d3=1.4:1.6 --depth 12
  gasing path rrprr_3sps --waypoints path.csv --json
  gasing scan rrprr_3sps --param r_b=1.5:3:11 --param r_p=0.5:1.5:11 --box theta1=-0.3:0.3 theta2=-0.3:0.3 \\
      theta4=-0.3:0.3 theta5=-0.3:0.3 d3=1:2 --samples 20000 -o scan.csv

Exit status: 0 free, 3 a singularity found, 4 undecided, other non-zero: an error.
"""


def add_parsers(sub):
    """Add the three subcommands to the ``gasing`` subparsers."""
    from .. import cli as main_cli  # loaded by now: it calls this

    fmt = argparse.RawDescriptionHelpFormatter
    box_type, grid_type = _range_type(2), _range_type(3)
    c = sub.add_parser(
        "certify", help="certify a box of configurations free of singularities",
        description="Subdivide a box into sub-boxes proved free of singularities (interval arithmetic with "
        "outward rounding), boxes holding a verified singular configuration, and boxes left undecided "
        "at the depth limit.", epilog=_EXAMPLES, formatter_class=fmt)
    c.add_argument("target", metavar="TARGET", help="bundled mechanism name or spec file (.toml)")
    c.add_argument("--box", nargs="+", action="extend", required=True, metavar="NAME=LO:HI", type=box_type,
                   help="range of every configuration variable (a design parameter may be given a range too)")
    c.add_argument("--depth", type=int, default=12, help="bisections along any branch (default 12)")
    c.add_argument("--kinds", nargs="+", default=["essential"], choices=["essential", "leg", "constraint"],
                   help="kinds of singularity to certify against (default: essential)")
    c.add_argument("--param", action="append", default=[], metavar="NAME=VALUE", type=main_cli._parameter,
                   help="change a parameter's value")
    c.add_argument("--json", action="store_true", help="print JSON (every box and witness)")

    p = sub.add_parser(
        "path", help="does a trajectory cross a singularity?",
        description="Check a piecewise-linear path through the configuration variables (a CSV file with a "
        "header row naming them) for crossings and touches of the singularity, rigorously.",
        epilog=_EXAMPLES, formatter_class=fmt)
    p.add_argument("target", metavar="TARGET", help="bundled mechanism name or spec file (.toml)")
    p.add_argument("--waypoints", required=True, metavar="FILE.csv", help="CSV: header of variable names, one waypoint a row")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE", type=main_cli._parameter,
                   help="change a parameter's value")
    p.add_argument("--json", action="store_true", help="print JSON")

    s = sub.add_parser(
        "scan", help="distance to singularity over a grid of designs",
        description="For every design on a grid of parameter values, the sampled minimum relative condition "
        "|F| / sum|terms| over a box of configurations, the share of samples closer than --eps, and whether "
        "the condition changes sign (a certain singularity). Runs on numpy, or on dask with --workers or "
        "--scheduler (pip install 'gasing[scale]').", epilog=_EXAMPLES, formatter_class=fmt)
    s.add_argument("target", metavar="TARGET", help="bundled mechanism name or spec file (.toml)")
    s.add_argument("--param", action="append", required=True, metavar="NAME=LO:HI:N", type=grid_type,
                   help="a scanned parameter")
    s.add_argument("--box", nargs="+", action="extend", required=True, metavar="NAME=LO:HI", type=box_type,
                   help="range of every configuration variable")
    s.add_argument("--samples", type=_positive, default=100_000, help="configurations per design (default 100000)")
    s.add_argument("--eps", type=float, default=1e-3, help="relative-condition threshold (default 1e-3)")
    s.add_argument("--seed", type=int, default=0, help="seed of the samples (default 0)")
    where = s.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS", help="an existing dask scheduler (tcp://host:port)")
    where.add_argument("--workers", type=_positive, metavar="K", help="a dask LocalCluster of K worker processes")
    s.add_argument("-o", "--output", metavar="FILE", help="write the CSV table to FILE (default: stdout)")


def _number(text, what):
    from ..mechanism import expr as expressions

    try:
        v = expressions.parse(text.strip())
    except expressions.ExpressionError as e:
        raise GasingError(f"{what}: {e}") from None
    if not v.is_number or not v.is_real:
        raise GasingError(f"{what}: {text!r} is not a real number")
    return float(v)


def _positive(text):
    """argparse type: an integer >= 1."""
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        raise argparse.ArgumentTypeError(f"{text!r}: expected an integer of at least 1")
    return n


def _range_type(parts):
    """argparse type of ``NAME=LO:HI`` (parts 2) or ``NAME=LO:HI:N`` (parts 3)."""
    form = "NAME=LO:HI" if parts == 2 else "NAME=LO:HI:N"

    def parse(item):
        name, sep, value = item.partition("=")
        name = name.strip()
        pieces = value.split(":")
        if not sep or not name.isidentifier() or len(pieces) != parts:
            raise argparse.ArgumentTypeError(f"{item!r}: expected {form}")
        try:
            lo, hi = (_number(x, name) for x in pieces[:2])
        except GasingError as e:
            raise argparse.ArgumentTypeError(str(e)) from None
        if not (math.isfinite(lo) and math.isfinite(hi)) or lo > hi:
            raise argparse.ArgumentTypeError(f"{item!r}: expected finite bounds LO <= HI")
        if parts == 2:
            return name, (lo, hi)
        try:
            n = int(pieces[2])
        except ValueError:
            n = 0
        if n < 1:
            raise argparse.ArgumentTypeError(f"{item!r}: N must be an integer of at least 1")
        return name, (lo, hi, n)

    parse.__name__ = form
    return parse


def _ranges(items, what):
    """``[(name, range)]`` -> dict; a name given twice is a usage error."""
    from ..cli import _UsageError

    out = {}
    for name, value in items:
        if name in out:
            raise _UsageError(f"{what} {name} is given twice")
        out[name] = value
    return out


def _setup(args, stderr, symbolic_names=(), fixed=()):
    from ..cli import _analyze, _assignments, _Target

    target = _Target(args.target)
    target.with_parameters(_assignments(fixed, "--param"))
    params = {p.name for p in target.mechanism.parameters}
    numeric = not any(n in params for n in symbolic_names)
    return target, _analyze(target, numeric, stderr)


def _explain(target, call):
    try:
        return call()
    except GasingError as e:
        raise GasingError(target.explain(e)) from None


def _reporter(stderr, what):
    start = time.perf_counter()

    def report(level, active, _):
        if time.perf_counter() - start > 0.5:
            print(f"gasing: {what}: level {level}, {active} boxes to refine", file=stderr, flush=True)

    return report


def _certify(args, stdout, stderr):
    box = _ranges(args.box, "--box")
    target, analysis = _setup(args, stderr, box, args.param)
    result = _explain(target, lambda: analysis.certify(box, depth=args.depth, kinds=args.kinds,
                                                       progress=_reporter(stderr, "certifying")))
    if args.json:
        stdout.write(json.dumps(result.as_dict(), indent=1) + "\n")
    else:
        ranges = ", ".join(f"{n} ∈ [{a:.6g}, {b:.6g}]" for n, (a, b) in result.box.items())
        lines = [f"{analysis.name}: {ranges} ({', '.join(result.kinds)})", f"  {result.summary()}"]
        for kind, w in list(zip(result.witness_kinds, result.witnesses))[:5]:
            lines.append(f"  witness ({kind}): " + ", ".join(f"{k}={v:.9g}" for k, v in w.items()))
        if len(result.witnesses) > 5:
            lines.append(f"  ... {len(result.witnesses) - 5} more witnesses (--json lists them all)")
        stdout.write("\n".join(lines) + "\n")
    return STATUS_CODES[result.status]


def _read_waypoints(path, names):
    path = Path(path)
    with path.open(newline="") as fh:
        rows = list(csv.reader(fh))
    rows = [r for r in rows if any(x.strip() for x in r)]
    if not rows:
        raise GasingError(f"{path}: empty; expected a header row naming {', '.join(names)}")
    header = [h.strip() for h in rows[0]]
    unknown = [h for h in header if h not in names]
    if unknown:
        raise GasingError(f"{path}: line 1: unknown column {unknown[0]!r}; variables are {', '.join(names)}")
    missing = [n for n in names if n not in header]
    if missing:
        raise GasingError(f"{path}: line 1: no column for {', '.join(missing)}")
    out = []
    for k, row in enumerate(rows[1:], start=2):
        if len(row) != len(header):
            raise GasingError(f"{path}: line {k}: {len(row)} values, the header has {len(header)}")
        out.append({h: _number(v, f"{path}: line {k}, column {h}") for h, v in zip(header, row)})
    if len(out) < 2:
        raise GasingError(f"{path}: a path needs at least two waypoints, found {len(out)}")
    return out


def _path(args, stdout, stderr):
    target, analysis = _setup(args, stderr, (), args.param)
    names = [v.name for v in analysis.variables]
    waypoints = _read_waypoints(args.waypoints, names)
    result = _explain(target, lambda: analysis.check_path(waypoints))
    if args.json:
        stdout.write(json.dumps(result.as_dict(), indent=1) + "\n")
    else:
        lines = [f"{analysis.name}: {result.segments} segments, {result.status}; "
                 f"minimum distance {result.min_distance:.3g}"]
        for c in result.crossings:
            cfg = ", ".join(f"{k}={v:.9g}" for k, v in c.configuration.items())
            tw = "" if c.twist is None else f"; uncontrollable {c.twist.kind}, pitch {c.twist.pitch:.6g}"
            lines.append(f"  {c.kind} at t={c.t:.12g}: {cfg} (distance {c.distance:.2g}{tw})")
        stdout.write("\n".join(lines) + "\n")
    return STATUS_CODES[result.status]


def _scan(args, stdout, stderr):
    import numpy as np

    grid = _ranges(args.param, "--param")
    box = _ranges(args.box, "--box")
    target, analysis = _setup(args, stderr, grid)
    parameters = {n: np.linspace(lo, hi, k) for n, (lo, hi, k) in grid.items()}
    result = _explain(target, lambda: analysis.scan(
        parameters, box, samples=args.samples, eps=args.eps, seed=args.seed, scheduler=args.scheduler,
        workers=args.workers, progress=stderr))
    if args.output:
        with open(args.output, "w") as fh:
            result.to_csv(fh)
    else:
        result.to_csv(stdout)
    print(f"gasing: scan of {result.min_distance.size} designs × {result.samples} samples on {result.backend} "
          f"in {result.seconds:.1f} s", file=stderr)
    if result.sign_change.any():
        return STATUS_CODES["singular"]
    return STATUS_CODES["undecided"] if (result.singular_fraction > 0).any() else STATUS_CODES["free"]


COMMANDS = {"certify": _certify, "path": _path, "scan": _scan}
