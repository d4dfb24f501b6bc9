"""gasing — closed-form singularity conditions of parallel manipulators with limited
mobility, by geometric algebra (T. K. Tanev, ARK 2008).

>>> import gasing
>>> analysis = gasing.analyze(gasing.models.four_bar())
>>> analysis.condition
-a*sin(theta2) + d*sin(theta1)*cos(theta2) + d*sin(theta2)*cos(theta1)

The public names are imported on first use (PEP 562), so ``import gasing`` — and the
``gasing`` command's ``--help``, ``--version`` and ``list`` — load no sympy.
"""

from importlib import import_module
from typing import Any

from ._version import __version__ as __version__
from .errors import (
    ArgumentTypeError,
    ConfigurationError,
    DegenerateLegError,
    DummyInSpanError,
    GasingError,
    MechanismError,
    NotSingularError,
    SpecError,
    UnknownNameError,
)

__all__ = [
    "analyze", "Analysis", "Twist", "models", "read_spec", "read_urdf",
    "Mechanism", "Leg", "Joint", "Revolute", "Prismatic", "Translate", "Rotate",
    "Distance", "Plane", "Cross", "LEG", "Variable", "symbol",
    "GasingError", "MechanismError", "DegenerateLegError", "SpecError",
    "ConfigurationError", "NotSingularError", "ArgumentTypeError", "UnknownNameError", "DummyInSpanError",
]

#: Lazily imported public name -> the module that defines it.
_LAZY = {
    "analyze": ".analysis",
    "Analysis": ".analysis",
    "Twist": ".singularity.twist",
    "read_spec": ".mechanism.spec",
    "read_urdf": ".importers.urdf",
    **dict.fromkeys(
        ("Mechanism", "Leg", "Joint", "Revolute", "Prismatic", "Translate", "Rotate",
         "Distance", "Plane", "Cross", "LEG", "Variable", "symbol"),
        ".mechanism",
    ),
}
#: Lazily imported submodules.
_SUBMODULES = frozenset({"importers", "analysis", "text", "models", "paper", "algebra", "mechanism", "singularity", "export", "cli", "errors", "listing", "values", "regions"})


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        value = getattr(import_module(_LAZY[name], __name__), name)
    elif name in _SUBMODULES:
        value = import_module("." + name, __name__)
    else:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    globals()[name] = value  # once imported, an ordinary attribute
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
