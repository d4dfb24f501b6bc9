"""The names of the ring's generators, in one place: cos_θ and sin_θ of an angle θ, sqrt_k of a
square root √k, cosk_i and sink_i of the i-th constant angle; lengths and parameters keep their
own names. The spec reader reserves the prefixes (a parameter may not be called ``cos_x``).

>>> angle_names("theta1"), radical_name(3), constant_names(0)
(('cos_theta1', 'sin_theta1'), 'sqrt_3', ('cosk_0', 'sink_0'))
"""

from __future__ import annotations

__all__ = ["GENERATOR_PREFIXES", "angle_names", "radical_name", "constant_names"]

#: Prefixes of the generator names the ring makes (user names may not begin with them).
GENERATOR_PREFIXES = ("cos_", "sin_", "sqrt_", "cosk_", "sink_")


def angle_names(name: str) -> tuple[str, str]:
    """The names of the cosine and sine generators of the angle called ``name``."""
    return f"cos_{name}", f"sin_{name}"


def radical_name(k: int) -> str:
    """The name of the generator √k."""
    return f"sqrt_{k}"


def constant_names(i: int) -> tuple[str, str]:
    """The names of the cosine and sine generators of the ``i``-th constant angle."""
    return f"cosk_{i}", f"sink_{i}"
