"""Errors gasing raises. Each message is one line naming what is wrong and where."""

from __future__ import annotations

__all__ = [
    "GasingError",
    "MechanismError",
    "DegenerateLegError",
    "SpecError",
    "NotSingularError",
    "ConfigurationError",
]


class GasingError(Exception):
    """Base class: a user-facing, one-line error."""


class MechanismError(GasingError, ValueError):
    """A mechanism description that cannot be analysed (counts, kinds, frames)."""


class DegenerateLegError(MechanismError):
    """A leg whose joint screws are linearly dependent (identically or at a configuration)."""

    def __init__(self, message, leg=None, joints=()):
        super().__init__(message)
        self.leg = leg
        self.joints = tuple(joints)


class SpecError(GasingError, ValueError):
    """A spec file that is malformed; the message names the file and the key path."""


class ConfigurationError(GasingError, ValueError):
    """A configuration that is incomplete or outside what is asked of it."""


class NotSingularError(ConfigurationError):
    """Asked for the uncontrollable motion at a configuration that is not singular."""


class NoSingleConditionError(MechanismError):
    """A redundantly actuated mechanism has no single singularity polynomial: its singular
    set is where all of ``Analysis.conditions`` vanish together."""
