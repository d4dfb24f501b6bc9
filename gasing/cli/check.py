"""``gasing check``: is a configuration singular? The verdict (relative smallest singular
value of the legs' dual spaces against a tolerance, or a leg singularity), the closed-form
condition there, and the uncontrollable twist of a singular configuration."""

from __future__ import annotations

import argparse
import json
import math
from collections.abc import Iterable, Sequence
from typing import TYPE_CHECKING, Any, NamedTuple, TextIO

from .. import values
from ..errors import GasingError
from ..text import one_line, shorten
from ..tolerances import SINGULAR_TOL
from . import common

if TYPE_CHECKING:
    import sympy as sp

    from .. import Analysis, Twist

__all__ = ["DEFAULT_TOL", "tolerance", "add_parsers", "check_configuration", "Verdict", "configuration", "verdict_at",
           "verdict_text", "verdict_json", "twist_json"]

#: Default of ``check --tol``: the library's :data:`gasing.tolerances.SINGULAR_TOL`, so that a
#: verdict means the same from Python and from the shell (gasing.tolerances imports no numpy).
DEFAULT_TOL = SINGULAR_TOL


def tolerance(text: str) -> float:
    """argparse type of ``--tol``: a number in [1e-14, 1) (:data:`gasing.values.MIN_TOLERANCE`)."""
    try:
        return values.tolerance(float(text), "--tol")
    except (ValueError, GasingError):
        raise argparse.ArgumentTypeError(
            f"{shorten(repr(text))}: expected a number between {values.MIN_TOLERANCE:g} and 1, 1 excluded "
            f"(default {DEFAULT_TOL:g})"
        ) from None


def add_parsers(sub: common.Subcommands) -> None:
    """Add ``check`` to the ``gasing`` subparsers."""
    check = sub.add_parser(
        "check",
        help="is a configuration singular?",
        description="Evaluate a configuration: singular or not (relative smallest singular value of the "
        "legs' dual spaces against a tolerance), the closed-form condition there, and the "
        "uncontrollable twist of a singular configuration. In --json, a pitch of a pure translation "
        "(infinite) is null.",
        epilog=common.EXAMPLES,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    check.add_argument("target", metavar="TARGET", help="bundled mechanism name or spec file (.toml)")
    check.add_argument(
        "--at", nargs="+", action="extend", required=True, metavar="NAME=VALUE", type=common.assignment,
        help="every configuration variable, and optionally parameters",
    )
    check.add_argument("--json", action="store_true", help="print JSON")
    check.add_argument(
        "--tol", type=tolerance, default=DEFAULT_TOL,
        help=f"relative singular-value tolerance, in [1e-14, 1) (default {DEFAULT_TOL:g})",
    )
    check.add_argument(
        "--fail-if-singular", action="store_true",
        help=f"exit with status {common.EXIT_SINGULAR} if the configuration is singular",
    )


def check_configuration(args: argparse.Namespace, stdout: TextIO, stderr: TextIO) -> int:
    """``gasing check``: the verdict at ``--at``, as text or JSON; exit status 3 for a
    singular configuration with ``--fail-if-singular``."""
    target = common.Target(args.target)
    at = configuration(target, common.assignments(args.at, "--at"))
    analysis = common.analyze(target, True, stderr)
    with target.explained():
        verdict = verdict_at(analysis, at, args.tol)
    stdout.write(verdict_json(verdict) if args.json else verdict_text(analysis.name, verdict))
    return common.EXIT_SINGULAR if verdict.singular and args.fail_if_singular else common.EXIT_OK


def configuration(target: common.Target, given: dict[str, sp.Expr]) -> dict[str, float]:
    """Split ``--at``: the design parameters among ``given`` change the target's values, the
    rest is the configuration (variable name -> float)."""
    parameters = target.parameter_names()
    for k, v in given.items():
        if k in parameters:  # a parameter among --at: the geometry's range, a usage error like --param's
            try:
                values.number(v, k, values.GEOMETRY_LIMIT)
            except GasingError as e:
                raise common.UsageError(f"argument --at: {e}") from None
    target.with_parameters({k: v for k, v in given.items() if k in parameters})
    return {k: float(v) for k, v in given.items() if k not in parameters}


class Verdict(NamedTuple):
    """What ``gasing check`` found at a configuration (a named tuple: no dataclasses import
    on the command line's start-up path)."""

    #: The configuration, variable name -> value.
    configuration: dict[str, float]
    #: :meth:`Analysis.evaluate`'s figures there (``normalized``, ``condition``, ``conditions``, ``constraint``).
    evaluation: dict[str, Any]
    #: At a leg singularity, each singular leg with its dependent joints; else empty.
    legs: Sequence[tuple[str, Sequence[str]]]
    #: Singular: a leg singularity, or the relative smallest singular value within ``tolerance``.
    singular: bool
    #: The uncontrollable twist (Eq. 15) of a singular configuration; None when regular, and
    #: at a leg singularity (Eq. 15 does not apply: the leg itself gains or loses a freedom).
    twist: Twist | None
    #: The relative tolerance of the verdict (``--tol``).
    tolerance: float


def verdict_at(analysis: Analysis, at: dict[str, float], tol: float) -> Verdict:
    """The verdict of ``analysis`` at the configuration ``at`` against the relative tolerance ``tol``."""
    evaluation = analysis.evaluate(at)
    legs = evaluation.get("leg_singular") or []
    singular = bool(legs) or evaluation["normalized"] <= tol
    twist = analysis.uncontrollable_twist(at, tol=tol) if singular and not legs else None
    return Verdict(at, evaluation, legs, bool(singular), twist, tol)


# -- text ----------------------------------------------------------------------------------


def verdict_text(name: str, verdict: Verdict) -> str:
    """The verdict as text: the configuration, singular or not and why, the condition's value,
    and the uncontrollable twist with the wrench the legs do not resist."""
    at = ", ".join(f"{k}={v:.6g}" for k, v in verdict.configuration.items())
    lines = [f"{one_line(name)} at {at}", _verdict_line(verdict), _condition_line(verdict.evaluation)]
    if verdict.twist is not None:
        lines += _twist_lines(verdict.twist)
    return "\n".join(lines) + "\n"


def _verdict_line(verdict: Verdict) -> str:
    """Singular or not (naming each leg's dependent joints at a leg singularity), and the
    relative smallest singular value against the tolerance."""
    word = "singular" if verdict.singular else "not singular"
    if verdict.legs:
        word = "singular (leg singularity: " + "; ".join(
            f"leg {one_line(leg)} joints {', '.join(one_line(j) for j in joints)} dependent"
            for leg, joints in verdict.legs
        ) + ")"
    return (f"  {word}: relative smallest singular value {verdict.evaluation['normalized']:.3g} "
            f"(tolerance {verdict.tolerance:g})")


def _condition_line(evaluation: dict[str, Any]) -> str:
    """The closed-form condition's value, or the values of the conditions of redundant actuation."""
    if evaluation["condition"] is not None:
        return f"  condition: {evaluation['condition']:.6g}"
    return f"  conditions: {', '.join(f'{c:.6g}' for c in evaluation['conditions'])}"


def _twist_lines(twist: Twist) -> list[str]:
    """The uncontrollable twist (kind, pitch, axis) and the wrench not resisted."""
    pitch = "inf" if math.isinf(twist.pitch) else f"{twist.pitch:.6g}"
    through = "" if twist.point is None else f" through {_vector(twist.point)}"
    return [
        f"  uncontrollable twist: {twist.kind}, pitch {pitch}, axis {_vector(twist.direction)}{through}",
        f"  wrench not resisted: {_vector(twist.wrench)}",
    ]


def _vector(v: Iterable[float]) -> str:
    return "(" + ", ".join(f"{x + 0.0:.6g}" for x in v) + ")"  # + 0.0: no "-0"


# -- JSON ----------------------------------------------------------------------------------


def verdict_json(verdict: Verdict) -> str:
    """The verdict as JSON (a pure translation's infinite pitch is null)."""
    evaluation = verdict.evaluation
    data = {
        "singular": verdict.singular,
        "condition": evaluation["condition"],
        "conditions": evaluation["conditions"],
        "normalized": evaluation["normalized"],
        "tolerance": verdict.tolerance,
        "constraint": evaluation["constraint"],
        "leg_singular": [{"leg": leg, "joints": list(joints)} for leg, joints in verdict.legs],
        "twist": twist_json(verdict.twist),
    }
    return json.dumps(data, indent=2) + "\n"


def twist_json(twist: Twist | None) -> dict[str, Any] | None:
    """A twist as JSON data: kind, pitch (null for a translation), direction, point, wrench."""
    if twist is None:
        return None

    def floats(v: Iterable[float]) -> list[float]:
        return [x + 0.0 for x in v]  # + 0.0: no "-0.0"

    return {
        "kind": twist.kind,
        "pitch": None if math.isinf(twist.pitch) else twist.pitch + 0.0,
        "direction": floats(twist.direction),
        "point": None if twist.point is None else floats(twist.point),
        "wrench": floats(twist.wrench),
    }
