"""Mechanisms: joints, legs, the platform pose chain, and their joint screws."""

from .joints import JOINT_KINDS, JointKind
from .kinematics import ElementaryScrew, Kinematics, Motion
from .model import (
    FRAMES,
    KINDS,
    LEG,
    ROLES,
    Cross,
    Distance,
    Joint,
    Leg,
    Mechanism,
    Plane,
    Prismatic,
    Revolute,
    Rotate,
    Translate,
    Variable,
    symbol,
)

__all__ = [
    "FRAMES", "KINDS", "LEG", "ROLES", "Cross", "Distance", "Plane", "Joint", "Leg", "Mechanism",
    "Prismatic", "Revolute", "Rotate", "Translate", "Variable", "symbol",
    "ElementaryScrew", "Kinematics", "Motion", "JOINT_KINDS", "JointKind",
]
