"""Geometric algebra for gasing: G(3,0,1) motors (``pga``), G6 screws (``g6``),
their coordinate fast path (``exterior``), the polynomial ring (``ring``) and the frozen exact
polynomial the layers hand each other (``trigpoly``).

Only :mod:`gasing.algebra._galgebra` imports galgebra.
"""

from . import exterior, g6, pga, ring, trigpoly

__all__ = ["pga", "g6", "exterior", "ring", "trigpoly"]
