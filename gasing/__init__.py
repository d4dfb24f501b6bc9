"""gasing — closed-form singularity conditions of parallel manipulators with limited
mobility, by geometric algebra (T. K. Tanev, ARK 2008).

>>> import gasing
>>> analysis = gasing.analyze(gasing.models.four_bar())
>>> analysis.condition
-a*sin(theta2) + d*sin(theta1)*cos(theta2) + d*sin(theta2)*cos(theta1)
"""

from importlib.metadata import PackageNotFoundError, version

from . import models
from .errors import (
    ArgumentTypeError,
    ConfigurationError,
    DummyInSpanError,
    DegenerateLegError,
    GasingError,
    MechanismError,
    NotSingularError,
    SpecError,
    UnknownNameError,
)
from .mechanism import (
    LEG,
    Cross,
    Distance,
    Plane,
    Joint,
    Leg,
    Mechanism,
    Prismatic,
    Revolute,
    Rotate,
    Translate,
    Variable,
    symbol,
)
from .mechanism.spec import read_spec
from .singularity.analysis import Analysis, analyze
from .singularity.twist import Twist

try:
    __version__ = version("gasing")
except PackageNotFoundError:  # pragma: no cover - running from a source tree
    __version__ = "0.1.0"

__all__ = [
    "analyze", "Analysis", "Twist", "models", "read_spec",
    "Mechanism", "Leg", "Joint", "Revolute", "Prismatic", "Translate", "Rotate",
    "Distance", "Plane", "Cross", "LEG", "Variable", "symbol",
    "GasingError", "MechanismError", "DegenerateLegError", "SpecError",
    "ConfigurationError", "NotSingularError", "ArgumentTypeError", "UnknownNameError", "DummyInSpanError",
]
