"""``gasing batch``: many mechanisms, each with its own time and memory budget, one CSV row each.

The library (:mod:`gasing.batch`) is imported when the command runs, so that building the
parser stays light.
"""

from __future__ import annotations

import argparse
import io
import sys
from pathlib import Path
from typing import TYPE_CHECKING, TextIO

from ..text import shorten
from . import common, output

if TYPE_CHECKING:
    from ..batch import Row, Task

__all__ = ["add_parsers", "run_batch", "tasks_from"]

PARROBLIB = "parroblib:"


def add_parsers(sub: common.Subcommands) -> None:
    """Add ``batch`` to the ``gasing`` subparsers."""
    p = sub.add_parser(
        "batch",
        help="run many mechanisms, one CSV row each",
        description="Run the architecture verdict (and, for regular mechanisms, the derivation) over "
        "a directory of spec files, a list of names (bundled, spec files, parroblib:NAME) or a "
        "parroblib class, each mechanism in its own process with a time and memory budget, locally "
        "or on dask.distributed. Writes one CSV row per mechanism: name, status (derived / "
        "architecture singular / refused / over budget), reason, rank losses, terms, factor kinds, "
        "seconds, peak memory, the label and whether the verdict agrees with it.",
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("targets", nargs="*", metavar="TARGET",
                   help="a directory of .toml specs, a spec file, a bundled name or parroblib:NAME")
    p.add_argument("--class", dest="dof_class", action="append", default=[], metavar="CLASS",
                   help="every actuated parroblib robot of a class (2T1R, 3T0R, 3T1R, 3T3R; repeatable)")
    p.add_argument("--data", metavar="DIR", help="directory holding robsynth-parroblib/ and robsynth-serroblib/")
    p.add_argument("--sample", type=int, default=0, metavar="K",
                   help="a seeded random sample of K robots of each --class (default: all)")
    p.add_argument("--seed", default="0", help="seed of --sample (default 0)")
    p.add_argument("--timeout", type=float, default=60.0, metavar="SECONDS", help="time budget per mechanism (60)")
    p.add_argument("--memory", type=int, default=4096, metavar="MB", help="memory budget per mechanism (4096)")
    p.add_argument("--workers", type=int, default=0, metavar="K", help="run on a dask LocalCluster of K workers")
    p.add_argument("--scheduler", metavar="ADDRESS", help="run on the dask scheduler at ADDRESS")
    p.add_argument("--no-derive", action="store_true", help="the verdict only (skip the derivation)")
    p.add_argument("-o", "--output", metavar="FILE",
                   help="write the CSV to FILE: row by row as they finish, then whole in task order (a FIFO or "
                   "a device: once, at the end); never a spec file it reads (default: stdout)")
    p.add_argument("--quiet", action="store_true", help="no progress on stderr (shown on a terminal only)")


def tasks_from(args: argparse.Namespace) -> list[Task]:
    """The tasks the command line names, in order."""
    from .. import models
    from ..batch import Task, sample

    derive = not args.no_derive
    out: list[Task] = []
    for t in args.targets:
        if t.startswith(PARROBLIB):
            out.append(Task(t[len(PARROBLIB):], "parroblib", _data(args), derive))
        elif t in models.BUNDLED:
            out.append(Task(t, "bundled", "", derive))
        elif Path(t).is_dir():
            specs = sorted(Path(t).glob("*.toml"))
            if not specs:
                raise common.UsageError(f"{shorten(t)}: no .toml spec files in the directory")
            out += [Task(p.stem, "spec", str(p), derive) for p in specs]
        elif Path(t).is_file():
            out.append(Task(Path(t).stem, "spec", t, derive))
        else:
            raise common.UsageError(f"{shorten(t)}: neither a directory, a spec file, a bundled name "
                                    f"nor {PARROBLIB}NAME")
    if args.dof_class:
        from ..importers import parroblib

        for c in args.dof_class:
            names = parroblib.robot_names(_data(args), c)
            if args.sample:
                names = sample(names, args.sample, f"{args.seed}:{c}")
            out += [Task(n, "parroblib", _data(args), derive) for n in names]
    if not out:
        raise common.UsageError("batch: nothing to run (give TARGETs or --class)")
    return out


def _data(args: argparse.Namespace) -> str:
    if not args.data:
        raise common.UsageError("batch: parroblib robots need --data DIR (holding robsynth-parroblib/ and "
                                "robsynth-serroblib/)")
    return str(args.data)


def run_batch(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    """``gasing batch``: the rows as CSV; exit 0 (every row is a result, over budget included)."""
    from ..batch import run, write_csv

    if args.timeout <= 0 or args.memory < 0 or args.workers < 0 or args.sample < 0:
        raise common.UsageError("batch: --timeout must be positive; --memory, --workers and --sample not negative")
    output.check_output(args.output)  # -o '' refused before the work
    tasks = tasks_from(args)
    output.check_output(args.output, [t.source for t in tasks if t.kind == "spec"])  # never over a spec
    # a regular (or new) file gets the rows as they finish — a long run keeps what it did — and
    # is then replaced whole, in task order; a FIFO or a device is written once, at the end
    progressive = bool(args.output) and _regular_or_new(args.output)
    out = open(args.output, "w", encoding="utf-8") if progressive else None  # noqa: SIM115 - closed below

    def progress(done: int, total: int, row: Row) -> None:
        if out is not None:
            write_csv([row], _Appender(out, first=done == 1))
            out.flush()
        if not args.quiet and common.on_terminal(stderr):
            print(f"[{done}/{total}] {row.name}: {row.status} ({row.seconds:.1f} s)", file=stderr)
            sys.stderr.flush()

    try:
        rows = run(tasks, seconds=args.timeout, memory_mb=args.memory, workers=args.workers,
                   scheduler=args.scheduler, progress=progress)
    finally:
        if out is not None:
            out.close()
    if args.output:  # rewritten in task order, whole (export.codegen.write: the safe writer)
        buf = io.StringIO()
        write_csv(rows, buf)
        output.write_output(args.output, buf.getvalue())
    else:
        buf = io.StringIO()
        write_csv(rows, buf)
        stdout.write(buf.getvalue())
    return common.EXIT_OK


def _regular_or_new(path: str) -> bool:
    """Whether ``path`` (through links) is a regular file or names none yet."""
    import os
    import stat

    try:
        return stat.S_ISREG(os.stat(path).st_mode)
    except FileNotFoundError:
        return True
    except (OSError, ValueError):
        return False  # written at the end, where the writer names the problem


class _Appender:
    """A stream that drops the CSV header after the first row (progressive output)."""

    def __init__(self, stream: TextIO, first: bool) -> None:
        self.stream, self.first, self.lines = stream, first, 0

    def write(self, text: str) -> int:
        for line in text.splitlines(keepends=True):
            self.lines += 1
            if self.lines == 1 and not self.first:
                continue
            self.stream.write(line)
        return len(text)


# -- derive's parroblib targets and the architecture verdict -------------------------------------
class ParroblibTarget(common.Target):
    """``parroblib:NAME`` with ``--data DIR``: the robot read from the catalogue's tables."""

    def __init__(self, name: str, data: str | None) -> None:  # noqa: D107 - no super().__init__: not a file
        from ..importers import parroblib

        if not data:
            raise common.UsageError(f"{shorten(name)}: a parroblib robot needs --data DIR (holding "
                                    "robsynth-parroblib/ and robsynth-serroblib/)")
        robot = parroblib.read_robot(name[len(PARROBLIB):], data)
        self.robot = robot
        self.mechanism = parroblib.build(robot).mechanism
        self.spec = None
        self.source = name
        self.file = None  # read from the database's tables, not a file -o could name


def target(name: str, data: str | None) -> common.Target:
    """The target of ``gasing derive``: ``parroblib:NAME``, else a bundled name or a spec file."""
    if name.startswith(PARROBLIB):
        return ParroblibTarget(name, data)
    return common.Target(name)


def verdict_of(error: BaseException) -> object | None:
    """The architecture verdict carried by an error (or the error it re-words), else None."""
    from ..errors import ArchitectureSingularError

    e: BaseException | None = error
    while e is not None:
        if isinstance(e, ArchitectureSingularError):
            return e.verdict
        e = e.__context__
    return None


def verdict_data(verdict: object) -> dict[str, object]:
    """A verdict as JSON data."""
    from ..batch import Verdict

    assert isinstance(verdict, Verdict)
    return {"architecture_singular": verdict.architecture_singular, "generic_rank_loss": verdict.generic_rank_loss,
            "platform_rank_loss": verdict.platform_rank_loss, "mobility": verdict.mobility,
            "points": verdict.points, "summary": verdict.summary(),
            "mode_dependent": verdict.mode_dependent,
            "modes": [{"generic_rank_loss": m.generic_rank_loss, "platform_rank_loss": m.platform_rank_loss,
                       "mobility": "ok" if m.mobility_ok else "wrong", "singular": m.singular,
                       "assemblies": m.assemblies} for m in verdict.modes]}


def emit_verdict(tgt: common.Target, verdict: object, args: argparse.Namespace, stdout: TextIO) -> int:
    """An architecturally singular target: its verdict in one line (or JSON); exit 3."""
    import json

    data = verdict_data(verdict)
    if args.format == "json":
        doc: dict[str, object] = {"name": tgt.mechanism.name, "source": tgt.source, "architecture": data}
        if isinstance(tgt, ParroblibTarget):
            doc["label"] = tgt.robot.rank_loss
        text = json.dumps(doc, indent=2) + "\n"
    else:
        text = f"{tgt.source}: {data['summary']}\n"
    output.emit(text, args.output, stdout, [tgt.file])
    return common.EXIT_SINGULAR
