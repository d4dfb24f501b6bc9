"""Regional answers: certified singularity-free boxes, trajectory checks, design scans.

* :func:`certify.certify <gasing.regions.certify.certify>` — subdivide a box of configuration variables (and design parameters) into
  sub-boxes proved free of singularities by interval arithmetic with outward rounding,
  boxes holding a verified singular configuration, and boxes left undecided at the depth
  limit (:class:`Certification`);
* :func:`check_path` — every crossing or touch of a singularity along a path, rigorously
  (:class:`PathCheck`);
* :func:`scan.scan <gasing.regions.scan.scan>` — the sampled distance to singularity over a grid of designs, on numpy or on
  a dask cluster (:class:`Scan`).

They are also methods of :class:`~gasing.Analysis`: ``an.certify``, ``an.check_path``,
``an.scan``. The command line is ``gasing certify``, ``gasing path``, ``gasing scan``.
The names are imported on first use (PEP 562): the command line's parser loads no numpy.
(``gasing.regions.certify`` and ``gasing.regions.scan`` are the modules; their functions of
the same names are reached as ``an.certify`` / ``an.scan`` or from the modules.)
"""

from importlib import import_module
from typing import Any

__all__ = [
    "DEFAULT_DEPTH", "SCAN_SAMPLES", "SCAN_EPS",
    "check_path", "Certification", "PathCheck", "Crossing", "Scan",
    "Polynomial", "RegionError", "sample_configurations",
    "Clearance",
]

#: The defaults the library, the façade and the command line share (one home for each):
#: bisections along any branch of a certification; configurations sampled per design and the
#: relative-condition threshold ρ = |F| / Σ|terms| of a scan.
DEFAULT_DEPTH = 12
SCAN_SAMPLES = 100_000
SCAN_EPS = 1e-3

#: Public name -> the module that defines it.
_LAZY = {
    "check_path": ".path", "PathCheck": ".path", "Crossing": ".path",
    "Scan": ".scan", "sample_configurations": ".scan",
    "Certification": ".report",
    "Polynomial": ".intervals", "RegionError": ".intervals",
    "Clearance": ".clearance",
}


def __getattr__(name: str) -> Any:
    """A public name, imported from its module on first use (PEP 562)."""
    if name not in _LAZY:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(import_module(_LAZY[name], __name__), name)
    globals()[name] = value
    return value
