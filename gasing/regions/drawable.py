"""What the pictures of :mod:`.plot` read of the regional results, and their colours.

The results (:class:`~.report.Certification`, :class:`~.scan.Scan`,
:class:`~.path.PathCheck`) draw themselves through :mod:`.plot` (their ``plot()`` methods);
:mod:`.plot` names them here, as the protocols of what it reads, so that the results and the
pictures make no import circle (tests/test_layers.py forbids circles). Each result class
satisfies its protocol.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Protocol

import numpy as np

__all__ = ["COLOURS", "Certification", "Scan", "PathCheck"]

#: The colour of each kind of box, in pictures and tables.
COLOURS = {"free": "#4daf4a", "singular": "#e41a1c", "undecided": "#bbbbbb"}


class Certification(Protocol):
    """What :func:`~.plot.plot_certification` reads of a :class:`~.report.Certification`."""

    @property
    def box(self) -> Mapping[str, tuple[float, float]]: ...
    @property
    def dimensions(self) -> Sequence[str]: ...
    @property
    def fractions(self) -> Mapping[str, float]: ...
    @property
    def kinds(self) -> Sequence[str]: ...
    @property
    def analysis(self) -> Any: ...
    @property
    def fixed(self) -> Mapping[str, float]: ...
    @property
    def witnesses(self) -> Sequence[Mapping[str, float]]: ...
    @property
    def status(self) -> str: ...
    @property
    def depth(self) -> int: ...

    def arrays(self, which: str) -> tuple[np.ndarray, np.ndarray]: ...


class Scan(Protocol):
    """What :func:`~.plot.plot_scan` reads of a :class:`~.scan.Scan`."""

    @property
    def designs(self) -> Mapping[str, Any]: ...
    @property
    def axes(self) -> Mapping[str, Any]: ...
    @property
    def sign_change(self) -> Any: ...
    @property
    def samples(self) -> int: ...


class PathCheck(Protocol):
    """What :func:`~.plot.plot_path` reads of a :class:`~.path.PathCheck`."""

    @property
    def waypoints(self) -> Any: ...
    @property
    def analysis(self) -> Any: ...
    @property
    def crossings(self) -> Sequence[Any]: ...
    @property
    def status(self) -> str: ...
    @property
    def min_distance(self) -> float: ...
