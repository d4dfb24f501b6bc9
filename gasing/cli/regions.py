"""``gasing certify``, ``gasing path`` and ``gasing scan``: the regional commands.

Exit statuses (the project's one table, :data:`gasing.cli.EXIT_STATUSES`): 0 free, 3 a
singularity found (it wins over undecided), 4 undecided remains, 2 a malformed argument,
1 a runtime failure (a bad file, a box that does not fit the mechanism); errors are one line
on stderr. Progress goes to stderr.
"""

from __future__ import annotations

import argparse
import csv
import io
import json
import math
import re
import time
from collections.abc import Callable, Collection, Iterable, Iterator, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, TextIO

from ..errors import GasingError
from ..regions import DEFAULT_DEPTH, SCAN_EPS
from ..text import one_line, printable, shorten
from . import common, output

if TYPE_CHECKING:
    from .. import Analysis
    from ..regions import Certification, PathCheck, Scan

__all__ = ["STATUS_CODES", "add_parsers", "certify_box", "check_path", "scan_designs", "number", "positive", "threshold", "seed",
           "range_type", "read_waypoints", "certification_text", "path_text", "scan_status"]

#: Exit status of each verdict of a regional answer.
STATUS_CODES = {"free": common.EXIT_OK, "singular": common.EXIT_SINGULAR, "undecided": common.EXIT_UNDECIDED}

#: Witnesses of a singular box listed by ``certify`` in text (``--json`` lists them all).
WITNESSES_SHOWN = 5

_EXAMPLES = """\
examples:
  gasing certify rrprr_3sps --box theta1=-0.05:0.05 theta2=-0.05:0.05 theta4=-0.05:0.05 theta5=-0.05:0.05 d3=1.4:1.6 --depth 12
  gasing path rrprr_3sps --waypoints path.csv --json
  gasing scan rrprr_3sps --param r_b=1.5:3:11 --param r_p=0.5:1.5:11 --box theta1=-0.3:0.3 theta2=-0.3:0.3 \\
      theta4=-0.3:0.3 theta5=-0.3:0.3 d3=1:2 --samples 20000 -o scan.csv

Exit status: 0 free, 3 a singularity found, 4 undecided, other non-zero: an error.
"""


# -- arguments -------------------------------------------------------------------------------


def add_parsers(sub: common.Subcommands) -> None:
    """Add ``certify``, ``path`` and ``scan`` to the ``gasing`` subparsers."""
    _add_certify(sub)
    _add_path(sub)
    _add_scan(sub)


def _add_certify(sub: common.Subcommands) -> None:
    c = sub.add_parser(
        "certify", help="certify a box of configurations free of singularities",
        description="Subdivide a box into sub-boxes proved free of singularities (interval arithmetic with "
        "outward rounding), boxes holding a verified singular configuration, and boxes left undecided "
        "at the depth limit.", epilog=_EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    c.add_argument("target", metavar="TARGET", help="bundled mechanism name or spec file (.toml)")
    c.add_argument("--box", nargs="+", action="extend", required=True, metavar="NAME=LO:HI", type=range_type(2),
                   help="range of every configuration variable (a design parameter may be given a range too)")
    c.add_argument("--depth", type=depth, default=DEFAULT_DEPTH,
                   help=f"bisections along any branch, 0 to {MAX_DEPTH} (default {DEFAULT_DEPTH})")
    c.add_argument("--kinds", nargs="+", default=["essential"], choices=["essential", "leg", "constraint"],
                   help="kinds of singularity to certify against (default: essential)")
    c.add_argument("--param", action="append", default=[], metavar="NAME=VALUE", type=common.parameter,
                   help="change a parameter's value")
    c.add_argument("--json", action="store_true", help="print JSON (every box and witness)")


def _add_path(sub: common.Subcommands) -> None:
    p = sub.add_parser(
        "path", help="does a trajectory cross a singularity?",
        description="Check a piecewise-linear path through the configuration variables (a CSV file with a "
        "header row naming them) for crossings and touches of the singularity, rigorously.",
        epilog=_EXAMPLES, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("target", metavar="TARGET", help="bundled mechanism name or spec file (.toml)")
    p.add_argument("--waypoints", required=True, metavar="FILE.csv",
                   help="CSV: header of variable names, one waypoint a row")
    p.add_argument("--param", action="append", default=[], metavar="NAME=VALUE", type=common.parameter,
                   help="change a parameter's value")
    p.add_argument("--json", action="store_true", help="print JSON")


def _add_scan(sub: common.Subcommands) -> None:
    s = sub.add_parser(
        "scan", help="distance to singularity over a grid of designs",
        description="For every design on a grid of parameter values, the sampled minimum relative condition "
        "|F| / sum|terms| over a box of configurations, the share of samples closer than --eps, and whether "
        "the condition changes sign (a certain singularity). Runs on numpy, or on dask with --workers or "
        "--scheduler (pip install 'gasing[scale]').", epilog=_EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter)
    s.add_argument("target", metavar="TARGET", help="bundled mechanism name or spec file (.toml)")
    s.add_argument("--param", action="append", required=True, metavar="NAME=LO:HI:N", type=range_type(3),
                   help="a scanned parameter")
    s.add_argument("--box", nargs="+", action="extend", required=True, metavar="NAME=LO:HI", type=range_type(2),
                   help="range of every configuration variable")
    s.add_argument("--samples", type=positive, default=100_000, help="configurations per design (default 100000)")
    s.add_argument("--eps", type=threshold, default=SCAN_EPS, help=f"relative-condition threshold (default {SCAN_EPS:g})")
    s.add_argument("--seed", type=seed, default=0, help="seed of the samples (default 0)")
    where = s.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="ADDRESS", type=address, help="an existing dask scheduler (tcp://host:port)")
    where.add_argument("--workers", type=positive, metavar="K", help="a dask LocalCluster of K worker processes")
    s.add_argument("-o", "--output", metavar="FILE", help="write the CSV table to FILE (default: stdout)")


def number(text: str, what: str) -> float:
    """A real number in the safe expression language (``pi/4``); an error names ``what``."""
    from ..mechanism import expr as expressions

    try:
        v = expressions.parse(text.strip())
    except expressions.ExpressionError as e:
        raise GasingError(f"{what}: {e}") from None
    if not v.is_number or not v.is_real:
        raise GasingError(f"{what}: {shorten(repr(text))} is not a real number")
    try:
        return float(v)
    except OverflowError:
        return math.copysign(math.inf, 1 if v > 0 else -1)


def positive(text: str) -> int:
    """argparse type: an integer >= 1."""
    try:
        n = int(text)
    except ValueError:
        n = 0
    if n < 1:
        raise argparse.ArgumentTypeError(f"{text!r}: expected an integer of at least 1")
    return n


def depth(text: str) -> int:
    """argparse type of ``certify --depth``: an integer from 0 to :data:`gasing.regions.boxes.MAX_DEPTH`."""
    try:
        n = int(text)
    except ValueError:
        n = -1
    if not 0 <= n <= MAX_DEPTH:
        raise argparse.ArgumentTypeError(f"{shorten(repr(text))}: expected an integer from 0 to {MAX_DEPTH}")
    return n


def address(text: str) -> str:
    """argparse type of ``scan --scheduler``: a dask scheduler address, ``[protocol://]host[:port]``."""
    if not _ADDRESS.fullmatch(text):
        raise argparse.ArgumentTypeError(f"{shorten(repr(text))}: expected an address such as tcp://host:8786")
    return text


_ADDRESS = re.compile(r"[a-z][a-z0-9+.-]*://[^\s/][^\s]*|(?:\[[0-9A-Fa-f:.]+\]|[A-Za-z0-9_.-]+)(?::\d{1,5})?",
                      re.ASCII)  # tcp://host:8786, inproc://host/pid/n, host:port
#: certify's deepest subdivision (gasing.regions.boxes.MAX_DEPTH, without importing numpy here).
MAX_DEPTH = 200


def threshold(text: str) -> float:
    """argparse type of ``scan --eps``: a positive finite number. The relative condition
    |F| / sum|terms| is at least 0, so a threshold at or below 0 (or NaN) would count no sample
    as close and let a design pass as free."""
    try:
        eps = float(text)
    except ValueError:
        eps = math.nan
    if not (math.isfinite(eps) and eps > 0):
        raise argparse.ArgumentTypeError(f"{shorten(repr(text))}: expected a positive number")
    return eps


def seed(text: str) -> int:
    """argparse type of ``scan --seed``: an integer >= 0 (numpy's generators take no negative seed)."""
    try:
        n = int(text)
    except ValueError:
        n = -1
    if n < 0:
        raise argparse.ArgumentTypeError(f"{shorten(repr(text))}: expected an integer of at least 0")
    return n


def range_type(parts: int) -> Callable[[str], tuple[str, tuple[Any, ...]]]:
    """argparse type of ``NAME=LO:HI`` (parts 2) or ``NAME=LO:HI:N`` (parts 3): the name and
    ``(lo, hi)`` or ``(lo, hi, n)``."""
    form = "NAME=LO:HI" if parts == 2 else "NAME=LO:HI:N"

    from .. import values

    limit = values.VALUE_LIMIT if parts == 2 else values.GEOMETRY_LIMIT  # a box; a parameter's range

    def parse(item: str) -> tuple[str, tuple[Any, ...]]:
        name, sep, value = item.partition("=")
        name = name.strip()
        pieces = value.split(":")
        if not sep or not name.isidentifier() or len(pieces) != parts:
            raise argparse.ArgumentTypeError(f"{shorten(repr(item))}: expected {form}")
        lo, hi = _bounds(item, name, pieces[:2], limit)
        return (name, (lo, hi)) if parts == 2 else (name, (lo, hi, _count(item, pieces[2])))

    parse.__name__ = form
    return parse


def _bounds(item: str, name: str, pieces: Sequence[str], limit: float) -> tuple[float, float]:
    """``LO`` and ``HI`` of a range argument: finite, within ``limit`` in magnitude, LO <= HI
    (else a usage error)."""
    from .. import values

    try:
        lo, hi = (values.number(number(x, name), name, limit) for x in pieces)
    except GasingError as e:
        raise argparse.ArgumentTypeError(str(e)) from None
    if lo > hi:
        raise argparse.ArgumentTypeError(f"{shorten(repr(item))}: expected bounds LO <= HI")
    return lo, hi


#: Largest grid of a scan (gasing.regions.scan.MAX_DESIGNS, without importing numpy here).
MAX_DESIGNS = 1_000_000


def _count(item: str, text: str) -> int:
    """``N`` of a ``NAME=LO:HI:N`` argument: an integer from 1 to :data:`MAX_DESIGNS` (else a usage error)."""
    try:
        n = int(text)
    except ValueError:
        n = 0
    if not 1 <= n <= MAX_DESIGNS:
        raise argparse.ArgumentTypeError(f"{shorten(repr(item))}: N must be an integer from 1 to {MAX_DESIGNS}")
    return n


# -- the commands ------------------------------------------------------------------------------


def _prepare(args: argparse.Namespace, stderr: TextIO, ranged: Collection[str] = (),
             fixed: Iterable[common.Assignment] = ()) -> tuple[common.Target, Analysis]:
    """The target with its ``--param`` values, and its analysis: symbolic in the design
    parameters given a range (``ranged``), else numeric."""
    target = common.Target(args.target)
    target.with_parameters(common.assignments(fixed, "--param"))
    numeric = not any(n in target.parameter_names() for n in ranged)
    return target, common.analyze(target, numeric, stderr)


def _reporter(stderr: TextIO, what: str) -> Callable[[int, int, Any], None]:
    """A certification's progress callback: the level and the boxes left, on stderr (a
    terminal only), once it takes a while."""
    start = time.perf_counter()
    shown = common.on_terminal(stderr)

    def report(level: int, active: int, _: Any) -> None:
        if shown and time.perf_counter() - start > common.PROGRESS_DELAY:
            print(f"gasing: {what}: level {level}, {active} boxes to refine", file=stderr, flush=True)

    return report


def certify_box(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    """``gasing certify``: the box split into free, singular and undecided sub-boxes."""
    box = common.by_name(args.box, "--box")
    target, analysis = _prepare(args, stderr, box, args.param)
    # the levels are reported as they end; the witness search after the last one is a phase of its own
    with target.explained(), common.progress("certifying: the boxes, then a witness in each box left", stderr):
        result = analysis.certify(box, depth=args.depth, kinds=args.kinds, progress=_reporter(stderr, "certifying"))
    if args.json:
        stdout.write(json.dumps(result.as_dict(), indent=1) + "\n")
    else:
        stdout.write(certification_text(analysis.name, result))
    return STATUS_CODES[result.status]


def certification_text(name: str, result: Certification) -> str:
    """A certification as text: the box, the summary, the first witnesses."""
    ranges = ", ".join(f"{n} ∈ [{a:.6g}, {b:.6g}]" for n, (a, b) in result.box.items())
    lines = [f"{one_line(name)}: {ranges} ({', '.join(result.kinds)})", f"  {result.summary()}"]
    for kind, w in list(zip(result.witness_kinds, result.witnesses))[:WITNESSES_SHOWN]:
        lines.append(f"  witness ({kind}): " + ", ".join(f"{k}={v:.9g}" for k, v in w.items()))
    if len(result.witnesses) > WITNESSES_SHOWN:
        lines.append(f"  ... {len(result.witnesses) - WITNESSES_SHOWN} more witnesses (--json lists them all)")
    return "\n".join(lines) + "\n"


#: Largest waypoint file read (bytes), and most waypoints in it: the rigorous check costs
#: about 0.1 ms a waypoint, and each row is held in memory.
MAX_WAYPOINT_BYTES = 32 << 20
MAX_WAYPOINTS = 100_000

_PLAIN = re.compile(r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d{1,3})?", re.ASCII)


def read_waypoints(path: str | Path, names: Sequence[str], progress: TextIO | None = None) -> list[dict[str, float]]:
    """The waypoints of a CSV file (``"-"``: stdin): a header row naming every variable in
    ``names``, then one waypoint a row (values in the safe expression language, finite, at
    most :data:`gasing.values.VALUE_LIMIT` in magnitude), at least two; blank lines are
    skipped, and an error names the file's line. The file is read a line at a time: a
    regular file (not a FIFO or a device) of at most :data:`MAX_WAYPOINT_BYTES` and
    :data:`MAX_WAYPOINTS` rows; with ``progress`` (stderr, a terminal) the rows read so far
    are reported while it takes long."""
    from .. import values

    name = values.input_path(str(path) if isinstance(path, Path) else path, "--waypoints", GasingError)
    shown = printable(shorten(name))
    with values.open_input(name, MAX_WAYPOINT_BYTES, "waypoint file", GasingError) as stream:
        rows = _numbered(csv.reader(_lines(stream, shown)))
        try:
            first = next(((n, r) for n, r in rows if any(x.strip() for x in r)), None)
            if first is None:
                raise GasingError(f"{shown}: empty; expected a header row naming {', '.join(names)}")
            header = _header(shown, *first, names)
            out: list[dict[str, float]] = []
            start = last = time.perf_counter()
            for line, row in rows:
                if not any(x.strip() for x in row):
                    continue
                if len(out) >= MAX_WAYPOINTS:
                    raise GasingError(f"{shown}: line {line}: more than {MAX_WAYPOINTS} waypoints, the limit of "
                                      "a waypoint file; split the path")
                out.append(_waypoint(shown, line, header, row))
                if progress is not None and len(out) % 10_000 == 0:
                    now = time.perf_counter()
                    if now - start > common.PROGRESS_DELAY and now - last > common.PROGRESS_DELAY:
                        last = now
                        print(f"gasing: reading {shown}: {len(out)} waypoints", file=progress, flush=True)
        except csv.Error as e:
            raise GasingError(f"{shown}: {e}") from None
    if len(out) < 2:
        raise GasingError(f"{shown}: a path needs at least two waypoints, found {len(out)}")
    return out


def _lines(stream: Any, shown: str) -> Iterator[str]:
    """The lines of a UTF-8 byte stream (a leading byte-order mark dropped), decoded one at
    a time; bytes that are not UTF-8 are an error naming the offset and the line."""
    offset = 0
    for number, raw in enumerate(iter(stream.readline, b""), 1):
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError as e:
            raise GasingError(f"{shown}: not UTF-8 text (byte 0x{raw[e.start]:02x} at offset {offset + e.start}, "
                              f"line {number}); save the waypoints as UTF-8") from None
        yield text.removeprefix("\ufeff") if number == 1 else text
        offset += len(raw)


def _numbered(reader: Any) -> Iterator[tuple[int, list[str]]]:
    """``(line, row)`` of a csv reader's rows: the line a row starts on (rows may span lines)."""
    before = 0
    for row in reader:
        yield before + 1, row
        before = reader.line_num


def _header(path: str, line: int, row: Sequence[str], names: Sequence[str]) -> list[str]:
    """The column names of the header row: each a variable, named once, every variable present."""
    header = [h.strip() for h in row]
    unknown = [h for h in header if h not in names]
    if unknown:
        raise GasingError(f"{path}: line {line}: unknown column {shorten(repr(unknown[0]))}; "
                          f"variables are {', '.join(names)}")
    twice = sorted({h for h in header if header.count(h) > 1})
    if twice:
        raise GasingError(f"{path}: line {line}: column {', '.join(twice)} given twice")
    missing = [n for n in names if n not in header]
    if missing:
        raise GasingError(f"{path}: line {line}: no column for {', '.join(missing)}")
    return header


def _waypoint(path: str, line: int, header: Sequence[str], row: Sequence[str]) -> dict[str, float]:
    """One row of the file: a value for each column of the header, finite and within the
    configuration limit."""
    from .. import values

    if len(row) != len(header):
        raise GasingError(f"{path}: line {line}: {len(row)} values, the header has {len(header)}")
    out = {}
    for h, v in zip(header, row):
        what = f"{path}: line {line}, column {h}"
        text = v.strip()
        try:  # plain decimals without the expression parser: a million of them in seconds
            x = float(text) if len(text) < 40 and _PLAIN.fullmatch(text) else number(v, what)
            out[h] = values.number(x, what)
        except GasingError as e:
            raise GasingError(str(e)) from None
    return out


def check_path(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    """``gasing path``: the crossings and touches of the singularity along the waypoints."""
    target, analysis = _prepare(args, stderr, (), args.param)
    waypoints = read_waypoints(args.waypoints, [v.name for v in analysis.variables],
                               stderr if common.on_terminal(stderr) else None)
    with target.explained(), common.progress(f"checking {len(waypoints)} waypoints", stderr):
        result = analysis.check_path(waypoints)
    if args.json:
        stdout.write(json.dumps(result.as_dict(), indent=1) + "\n")
    else:
        stdout.write(path_text(analysis.name, result))
    return STATUS_CODES[result.status]


def path_text(name: str, result: PathCheck) -> str:
    """A path check as text: the verdict and minimum distance, then each crossing or touch."""
    lines = [f"{one_line(name)}: {result.segments} segments, {result.status}; minimum distance {result.min_distance:.3g}"]
    for c in result.crossings:
        cfg = ", ".join(f"{k}={v:.9g}" for k, v in c.configuration.items())
        tw = "" if c.twist is None else f"; uncontrollable {c.twist.kind}, pitch {c.twist.pitch:.6g}"
        lines.append(f"  {c.kind} at t={c.t:.12g}: {cfg} (distance {c.distance:.2g}{tw})")
    return "\n".join(lines) + "\n"


def scan_designs(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    """``gasing scan``: the CSV table of the design grid, to ``-o`` or stdout."""
    import numpy as np

    grid = common.by_name(args.param, "--param")
    box = common.by_name(args.box, "--box")
    designs = math.prod(n for _, _, n in grid.values())
    if designs > MAX_DESIGNS:
        raise common.UsageError(f"--param: a grid of {' × '.join(str(n) for _, _, n in grid.values())} = "
                                f"{designs:.3g} designs, more than the limit of {MAX_DESIGNS}")
    from .output import check_output

    target, analysis = _prepare(args, stderr, grid)
    check_output(args.output, [target.file])
    parameters = {n: np.linspace(lo, hi, k) for n, (lo, hi, k) in grid.items()}
    with target.explained():
        result = analysis.scan(parameters, box, samples=args.samples, eps=args.eps, seed=args.seed,
                               scheduler=args.scheduler, workers=args.workers,
                               progress=stderr if common.on_terminal(stderr) else False)
    table = io.StringIO()
    result.to_csv(table)
    output.emit(table.getvalue(), args.output, stdout, [target.file])
    print(f"gasing: scan of {result.min_distance.size} designs × {result.samples} samples on {result.backend} "
          f"in {result.seconds:.1f} s", file=stderr)
    return scan_status(result)


def scan_status(result: Scan) -> int:
    """A scan's exit status: singular if the condition changes sign for some design (a
    certain singularity), else undecided if samples came closer than ``eps``, else free."""
    if result.sign_change.any():
        return STATUS_CODES["singular"]
    return STATUS_CODES["undecided"] if (result.singular_fraction > 0).any() else STATUS_CODES["free"]
