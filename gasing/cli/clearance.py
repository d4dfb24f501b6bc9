"""``gasing clearance``: how far from a singularity is a configuration? Certified two-sided bounds.

Exit statuses (the project's one table, :data:`gasing.cli.EXIT_STATUSES`): with ``--radius R``,
0 when ``r_in >= R`` (proved free within R), 3 when a verified singular configuration lies
within R (``r_out <= R``), 4 when R falls between the bounds and tightening the gap did not
decide it; without ``--radius``, 0 when the gap reached ``--tol`` and 4 when it did not.
"""

from __future__ import annotations

import argparse
import json
import math
from typing import TYPE_CHECKING, Any, TextIO

from . import common

if TYPE_CHECKING:
    from ..regions.clearance import Clearance

__all__ = ["add_parsers", "clearance_command", "clearance_text", "clearance_status"]

_EXAMPLES = """\
examples:
  gasing clearance rrprr_3sps --at theta1=0 theta2=0.05 d3=1.5 theta4=0 theta5=0
  gasing clearance planar_3rpr --at x=1 y=1 phi=0.3 --over phi --radius 0.2
  gasing clearance octahedral_gough_stewart --at x=0 y=0 z=1.5 psi=0.1 theta=0.1 phi=0.1 \\
      --over psi theta phi --format json

Distances are scaled: angles in radians, lengths in units of the mechanism's span (the largest
distance between two revolute axes), unless --scale NAME=VALUE says otherwise.
Exit status: 0 free within --radius (or the gap reached --tol), 3 a singularity within
--radius, 4 undecided, other non-zero: an error.
"""

#: Tightenings of the gap tried when --radius falls between r_in and r_out.
REFINEMENTS = 3


def _tol(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        v = math.nan
    if not (0 < v < 1):
        raise argparse.ArgumentTypeError(f"{text!r}: expected a number in (0, 1)")
    return v


def _radius(text: str) -> float:
    try:
        v = float(text)
    except ValueError:
        v = math.nan
    if not (math.isfinite(v) and v > 0):
        raise argparse.ArgumentTypeError(f"{text!r}: expected a positive number")
    return v


def add_parsers(sub: common.Subcommands) -> None:
    """Add ``clearance`` to the ``gasing`` subparsers."""
    c = sub.add_parser(
        "clearance", help="certified distance to the nearest singularity",
        description="Two-sided clearance of a configuration: r_in, proved by interval arithmetic (no singular "
        "configuration nearer), and r_out, the distance of a singular configuration verified by the SVD test, "
        "with (r_out - r_in)/r_out at most --tol.", epilog=_EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter)
    c.add_argument("target", metavar="TARGET", help="bundled mechanism name or spec file (.toml)")
    c.add_argument("--at", nargs="+", action="extend", required=True, metavar="NAME=VALUE", type=common.assignment,
                   help="every configuration variable, and optionally parameters")
    c.add_argument("--over", nargs="+", metavar="NAME", help="the variables the distance is measured in (default all)")
    c.add_argument("--scale", nargs="+", action="extend", default=[], metavar="NAME=VALUE", type=common.assignment,
                   help="unit of distance of a variable (default: 1 rad, the span for lengths)")
    c.add_argument("--shape", choices=["box", "ball"], default="box",
                   help="box: the largest scaled difference; ball: the scaled Euclidean norm (default box)")
    c.add_argument("--radius", type=_radius, metavar="R", help="exit 0 only if no singularity is nearer than R")
    c.add_argument("--tol", type=_tol, default=0.01, help="relative gap (r_out - r_in)/r_out (default 0.01)")
    c.add_argument("--max-radius", type=_radius, default=math.pi, metavar="R",
                   help="largest radius searched (default pi)")
    c.add_argument("--kinds", nargs="+", default=["essential", "leg"], choices=["essential", "leg", "constraint"],
                   help="kinds of singularity (default: essential leg)")
    c.add_argument("--format", choices=["text", "json"], default="text", help="output format (default text)")


def clearance_command(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    """``gasing clearance``: the bounds as text or JSON, and the verdict against ``--radius``."""
    from .check import configuration

    target = common.Target(args.target)
    at = configuration(target, common.assignments(args.at, "--at"))
    scale = {k: float(v) for k, v in common.assignments(args.scale, "--scale").items()}
    analysis = common.analyze(target, True, stderr)
    options: dict[str, Any] = {"over": args.over, "scale": scale or None, "shape": args.shape,
                               "kinds": args.kinds, "max_radius": args.max_radius}
    tol = args.tol
    with target.explained():
        result = analysis.clearance(at, tol=tol, **options)
        for _ in range(REFINEMENTS):  # the radius between the bounds: tighten the gap to decide
            if args.radius is None or clearance_status(result, args.radius) != common.EXIT_UNDECIDED:
                break
            if result.status != "bounded" or not math.isfinite(result.r_out):
                break
            tol = max(1e-6, min(tol / 4, 0.5 * (result.r_out - args.radius) / result.r_out,
                                0.5 * (args.radius - result.r_in) / result.r_out if args.radius > result.r_in else tol))
            result = analysis.clearance(at, tol=tol, **options)
    if args.format == "json":
        data = result.as_dict()
        data["radius"] = args.radius
        stdout.write(json.dumps(data, indent=1) + "\n")
    else:
        stdout.write(clearance_text(analysis.name, result, args.radius))
    return clearance_status(result, args.radius)


def clearance_status(result: Clearance, radius: float | None) -> int:
    """The exit status of a clearance against a requested radius (see the module docs)."""
    if radius is None:
        return common.EXIT_OK if result.status in ("bounded", "free") else common.EXIT_UNDECIDED
    if result.r_in >= radius:
        return common.EXIT_OK
    if result.witness is not None and result.r_out <= radius:
        return common.EXIT_SINGULAR
    return common.EXIT_UNDECIDED


def clearance_text(name: str, result: Clearance, radius: float | None = None) -> str:
    """The bounds, the witness and the verdict as text."""
    at = ", ".join(f"{k}={v:.6g}" for k, v in result.center.items())
    scale = ", ".join(f"{k}: {v:.6g}" for k, v in result.scale.items())
    lines = [f"{name} at {at}",
             f"  {result.status}: r_in = {result.r_in:.6g} (proved), "
             + (f"r_out = {result.r_out:.6g} (witness), gap {result.gap:.2%}" if result.witness is not None
                else f"no singularity within {result.max_radius:g}"),
             f"  {result.shape} over {', '.join(result.over)}; units {scale}; kinds {', '.join(result.kinds)}"]
    if result.witness is not None:
        lines.append(f"  witness ({result.witness_kind}): " + ", ".join(f"{k}={v:.9g}" for k, v in result.witness.items()))
    if radius is not None:
        verdict = {common.EXIT_OK: "free", common.EXIT_SINGULAR: "singular", common.EXIT_UNDECIDED: "undecided"}
        lines.append(f"  within radius {radius:g}: {verdict[clearance_status(result, radius)]}")
    return "\n".join(lines) + "\n"
