"""Regional answers: certified singularity-free boxes, trajectory checks, design scans.

* :func:`~gasing.regions.certify.certify` — subdivide a box of configuration variables
  (and design parameters) into sub-boxes proved free of singularities by interval
  arithmetic with outward rounding, boxes holding a verified singular configuration,
  and boxes left undecided at the depth limit;
* :func:`~gasing.regions.path.check_path` — every crossing or touch of a singularity
  along a path, rigorously;
* :func:`~gasing.regions.scan.scan` — the sampled distance to singularity over a grid of
  designs, on numpy or on a dask cluster.

They are also methods of :class:`~gasing.Analysis`: ``an.certify``, ``an.check_path``,
``an.scan``.
"""

from .intervals import Polynomial, RegionError

__all__ = ["Polynomial", "RegionError"]
