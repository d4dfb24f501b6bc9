"""Geometric algebra for gasing: G(3,0,1) motors (``pga``), G6 screws (``g6``),
their coordinate fast path (``exterior``) and the polynomial ring (``ring``).

Only :mod:`gasing.algebra._galgebra` imports galgebra.
"""

from . import exterior, g6, pga, ring

__all__ = ["pga", "g6", "exterior", "ring"]
