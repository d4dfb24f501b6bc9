"""``gasing import`` and URDF targets of ``gasing derive``: a URDF with its loop closures
(``--closures robot.yaml``) read by :mod:`gasing.importers.urdf`."""

from __future__ import annotations

import argparse
from pathlib import Path
from typing import TextIO

from ..errors import GasingError
from . import common

__all__ = ["add_urdf_options", "add_parsers", "is_urdf", "UrdfTarget", "import_urdf"]


def is_urdf(name: str) -> bool:
    """Whether a target names a URDF file (or a xacro one, which is refused when read)."""
    return name.endswith((".urdf", ".xacro"))


def _positive(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise common.UsageError(f"{text[:200]!r} is not a number") from None
    if not (0 < value < float("inf")):
        raise common.UsageError(f"{text[:200]!r} must be a positive number")
    return value


def _boolean(text: str) -> bool:
    if text.lower() in ("true", "1", "yes"):
        return True
    if text.lower() in ("false", "0", "no"):
        return False
    raise common.UsageError(f"--exact {text[:200]!r}: expected true or false")


def add_urdf_options(parser: argparse.ArgumentParser) -> None:
    """The options that read a URDF target (``derive`` and ``import``)."""
    parser.add_argument("--closures", metavar="YAML", help="URDF targets: the loop closures (robot.yaml)")
    parser.add_argument("--scale", type=_positive, default=1.0, help="URDF: multiply every length (1e-3 for mm)")
    parser.add_argument("--tolerance", type=_positive, default=1e-9, help="URDF: snapping tolerance (default 1e-9)")
    parser.add_argument("--exact", type=_boolean, default=True, metavar="true|false",
                        help="URDF: snap numbers to exact values (default true)")
    parser.add_argument("--group", metavar="NAME", help="URDF: the closed-loop group to use when there are several")


def _read(args: argparse.Namespace):  # -> UrdfImport
    from ..importers.urdf import read_urdf

    if not args.closures:
        raise common.UsageError(f"{args.target}: a URDF target needs --closures robot.yaml")
    return read_urdf(args.target, args.closures, tol=args.tolerance, scale=args.scale, exact=args.exact)


class UrdfTarget(common.Target):
    """A URDF target: one imported mechanism (``--group`` picks it when there are several)."""

    def __init__(self, args: argparse.Namespace, stderr: TextIO) -> None:  # noqa: D107 - no Target.__init__
        imported = _read(args)
        for name, reason in imported.refused:
            stderr.write(f"gasing: {args.target}: group {name} refused: {reason}\n")
        if args.group:
            self.mechanism = imported.get(args.group)
        elif len(imported.mechanisms) == 1:
            self.mechanism = imported.mechanisms[0].mechanism
        else:
            names = ", ".join(m.name for m in imported.mechanisms) or "none"
            raise GasingError(f"{args.target}: {len(imported.mechanisms)} mechanisms ({names}); choose one with --group")
        for m in imported.mechanisms:  # loops inside a leg: singular sets outside the condition, said aloud
            if m.mechanism is self.mechanism:
                for label, expr, _ in m.internal:
                    stderr.write(f"gasing: {args.target}: also singular where the {label}: {expr} = 0 (not in the "
                                 "condition below)\n")
        self.spec = None
        self.source = args.target
        self.file = args.target  # an input: -o may not name it


def add_parsers(sub: common.Subcommands) -> None:
    """Add ``import`` to the ``gasing`` subparsers."""
    parser = sub.add_parser(
        "import", help="write a URDF's closed-loop mechanisms as spec files",
        description="Read a URDF with its loop closures and write each closed-loop group as a gasing "
        "spec file (TOML) that gasing derive reads; the import report (groups, dropped joints, snaps) "
        "goes to stderr.",
    )
    parser.add_argument("target", metavar="URDF", help="the robot's URDF file")
    parser.add_argument("-o", "--output", metavar="FILE", required=True,
                        help="spec file to write (one group), or FILE's stem + _GROUP.toml for each of several")
    add_urdf_options(parser)


def import_urdf(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    """``gasing import``: one spec file per imported mechanism, the report on stderr."""
    from ..importers.urdf import to_toml
    from .output import check_output, emit

    check_output(args.output, [args.target, args.closures])  # before the work: never over an input
    imported = _read(args)
    stderr.write(imported.report() + "\n")
    chosen = [m for m in imported.mechanisms if not args.group or m.name == args.group]
    if not chosen:
        raise GasingError(f"{args.target}: no mechanism{' ' + args.group if args.group else ''} imported")
    out = Path(args.output)
    for m in chosen:
        path = out if len(chosen) == 1 else out.with_name(f"{out.stem}_{m.name}{out.suffix or '.toml'}")
        header = f"Imported by gasing import from {args.target} (closures {args.closures}).\n" + "\n".join(
            line for line in imported.report().splitlines() if m.name in line or "snapped" in line or "->" in line)
        emit(to_toml(m.mechanism, header), str(path), stdout, [args.target, args.closures])
        stdout.write(f"{path}\n")
    return common.EXIT_OK
