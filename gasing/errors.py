"""Errors gasing raises. Each message is one line naming what is wrong and where."""

from __future__ import annotations

from collections.abc import Iterable

from .text import one_line

__all__ = [
    "GasingError",
    "MechanismError",
    "DegenerateLegError",
    "SpecError",
    "NotSingularError",
    "ConfigurationError",
    "ArgumentTypeError",
    "UnknownNameError",
    "DummyInSpanError",
    "ArchitectureSingularError",
]


class GasingError(Exception):
    """Base class: a user-facing, one-line error.

    Errors that replace a built-in one gasing used to let through also subclass it
    (:class:`ArgumentTypeError` is a ``TypeError``, :class:`UnknownNameError` a
    ``KeyError``, :class:`DummyInSpanError` a ``ZeroDivisionError``), so that code
    catching the built-in keeps working.

    The message prints as one line a terminal shows as it is: whatever it quotes from a
    spec (a name, a label), line ends and control characters — terminal escape sequences —
    are written ``\\xNN`` (:func:`gasing.text.one_line`, the one escaping policy of every
    text gasing prints).
    """

    def __str__(self) -> str:
        return one_line(super().__str__())


class MechanismError(GasingError, ValueError):
    """A mechanism description that cannot be analysed (counts, kinds, frames)."""


class DegenerateLegError(MechanismError):
    """A leg whose joint screws are linearly dependent (identically or at a configuration)."""

    def __init__(self, message: str, leg: str | None = None, joints: Iterable[str] = ()):
        super().__init__(message)
        self.leg = leg
        self.joints = tuple(joints)


class SpecError(GasingError, ValueError):
    """A spec file that is malformed; the message names the file and the key path."""


class ConfigurationError(GasingError, ValueError):
    """A configuration that is incomplete or outside what is asked of it."""


class NotSingularError(ConfigurationError):
    """Asked for the uncontrollable motion at a configuration that is not singular."""


class ArgumentTypeError(GasingError, TypeError):
    """An API argument of the wrong type; the message says what is expected."""


class UnknownNameError(ConfigurationError, KeyError):
    """A variable, parameter or leg name the mechanism does not have; the message lists
    the known ones. A ``KeyError`` (what gasing raised before) whose message prints as it
    reads, unquoted, and a :class:`ConfigurationError` (what a configuration with an
    unknown name raised before)."""

    def __str__(self) -> str:
        return one_line(self.args[0]) if self.args else ""


class DummyInSpanError(ConfigurationError, ZeroDivisionError):
    """At this configuration a leg's dummy screws fall in the span of its joint screws
    (``D_k · S_k = 0``, the completed leg is degenerate although its real joints are
    not) and the twist asked about is not one the leg can make: its joint rates are not
    defined for this choice of dummy screws."""

    def __init__(self, message: str, leg: str | None = None):
        super().__init__(message)
        self.leg = leg


class NoSingleConditionError(MechanismError):
    """A redundantly actuated mechanism has no single singularity polynomial: its singular
    set is where all of ``Analysis.conditions`` vanish together."""


class TooLargeError(MechanismError, MemoryError):
    """A derivation whose polynomials outgrow the budget (terms of one polynomial, the size of one
    product, the process's memory): stopped before it exhausts the machine; the message names the
    size and the limit (gasing.algebra.budget)."""


class ArchitectureSingularError(DegenerateLegError):
    """A mechanism singular in every configuration it can be assembled in (Eq. 15 vanishes on
    the whole closure set, or its legs leave the platform the wrong mobility): its verdict,
    :class:`gasing.batch.Verdict`, is the attribute ``verdict``. A :class:`DegenerateLegError`,
    what the engine raised for such a mechanism before."""

    def __init__(self, message: str, verdict: object = None):
        super().__init__(message)
        self.verdict = verdict
