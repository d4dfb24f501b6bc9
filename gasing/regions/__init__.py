"""Regional answers: certified singularity-free boxes, trajectory checks, design scans.

* :func:`certify` — subdivide a box of configuration variables (and design parameters) into
  sub-boxes proved free of singularities by interval arithmetic with outward rounding,
  boxes holding a verified singular configuration, and boxes left undecided at the depth
  limit (:class:`Certification`);
* :func:`check_path` — every crossing or touch of a singularity along a path, rigorously
  (:class:`PathCheck`);
* :func:`scan` — the sampled distance to singularity over a grid of designs, on numpy or on
  a dask cluster (:class:`Scan`).

They are also methods of :class:`~gasing.Analysis`: ``an.certify``, ``an.check_path``,
``an.scan``. The command line is ``gasing certify``, ``gasing path``, ``gasing scan``.
"""

from .certify import certify
from .intervals import Polynomial, RegionError
from .path import Crossing, PathCheck, check_path
from .report import Certification
from .scan import Scan, sample_configurations, scan

__all__ = [
    "certify", "check_path", "scan", "Certification", "PathCheck", "Crossing", "Scan",
    "Polynomial", "RegionError", "sample_configurations",
]
