"""The result of :func:`~gasing.regions.certify.certify`: boxes, witnesses, fractions, pictures."""

from __future__ import annotations

import base64
import html
import io
from typing import TYPE_CHECKING, Any

import numpy as np

from .drawable import COLOURS  # the colours' home, shared with the pictures

if TYPE_CHECKING:
    from ..singularity.results import Results
    from .boxes import Space

__all__ = ["Certification", "STATUS_CODES"]

#: Exit statuses of the command line (the project's one table).
STATUS_CODES = {"free": 0, "singular": 3, "undecided": 4}


def _volumes(lo: np.ndarray, hi: np.ndarray, dims: np.ndarray) -> np.ndarray:
    """The volumes of boxes over the dimensions that have a width."""
    if not len(lo):
        return np.zeros(0)
    w = (hi - lo)[:, dims]
    return np.prod(w, axis=1) if w.shape[1] else np.ones(len(lo))


class Certification:
    """Free, singular and undecided sub-boxes of a box (see :func:`~gasing.regions.certify.certify`).

    Attributes
    ----------
    free, singular, undecided : list of dict
        Boxes ``{name: (lo, hi)}``.
    witnesses : list of dict
        One verified singular configuration per singular box, in the same order.
    witness_kinds : list of str
        Which kind of singularity each witness is (essential, leg, constraint).
    fractions : dict
        Volume fractions ``{"free", "singular", "undecided"}`` of the box (summing to 1).
    box : dict
        The box certified (after the limits).
    status : str
        ``"singular"`` if a singular box was found, else ``"undecided"`` if any box is
        undecided, else ``"free"`` (the whole box is certified free).
    """

    def __init__(self, space: Space, kinds: tuple[str, ...], depth: int, free: tuple[np.ndarray, np.ndarray],
                 singular: tuple[np.ndarray, np.ndarray], undecided: tuple[np.ndarray, np.ndarray],
                 witnesses: list[tuple[str, np.ndarray]], truncated: bool, seconds: float, analysis: Results) -> None:
        self._space = space
        self.kinds = kinds
        self.depth = depth
        self.truncated = truncated
        self.seconds = seconds
        self.dimensions = space.names
        self.box = space.box(space.lo, space.hi)
        self._arrays = {"free": free, "singular": singular, "undecided": undecided}
        self.free = [space.box(a, b) for a, b in zip(*free)]
        self.singular = [space.box(a, b) for a, b in zip(*singular)]
        self.undecided = [space.box(a, b) for a, b in zip(*undecided)]
        self.witness_kinds = [k for k, _ in witnesses]
        self.witnesses = [space.point(x) for _, x in witnesses]
        self._analysis = analysis
        dims = space.volume_dims
        total = float(np.prod((space.hi - space.lo)[dims])) if dims.any() else 1.0
        vol = {k: float(_volumes(a, b, dims).sum()) for k, (a, b) in self._arrays.items()}
        if not dims.any():  # a single point: one box, all its volume in its class
            vol = {k: float(len(a)) for k, (a, b) in self._arrays.items()}
        total = sum(vol.values()) or total
        self.fractions = {k: v / total for k, v in vol.items()}

    @property
    def analysis(self) -> Any:
        """The analysis whose box this certifies."""
        return self._analysis

    @property
    def fixed(self) -> dict[str, float]:
        """The free parameters held fixed (not dimensions of the box) and their values."""
        return dict(self._space.fixed)

    @property
    def status(self) -> str:
        """``"singular"``, ``"undecided"`` or ``"free"`` (see the class docs)."""
        if self.singular:
            return "singular"
        if self.undecided:
            return "undecided"
        return "free"

    @property
    def is_free(self) -> bool:
        """True when the whole box is certified free."""
        return self.status == "free"

    def arrays(self, which: str) -> tuple[np.ndarray, np.ndarray]:
        """``(lo, hi)`` arrays (N, D) of the free, singular or undecided boxes."""
        return self._arrays[which]

    def contains(self, which: str, config: dict[str, float]) -> bool:
        """Whether a configuration lies in one of the ``which`` boxes (closed boxes)."""
        x = np.array([float(config[n]) for n in self.dimensions])
        lo, hi = self._arrays[which]
        return bool(np.any(np.all((lo <= x) & (x <= hi), axis=1))) if len(lo) else False

    def as_dict(self) -> dict[str, Any]:
        """JSON-ready summary: status, fractions, counts, the boxes and the witnesses."""
        return {
            "status": self.status,
            "box": {k: list(v) for k, v in self.box.items()},
            "kinds": list(self.kinds),
            "depth": self.depth,
            "truncated": self.truncated,
            "fractions": self.fractions,
            "counts": {k: len(getattr(self, k)) for k in ("free", "singular", "undecided")},
            "free": [{k: list(v) for k, v in b.items()} for b in self.free],
            "singular": [{k: list(v) for k, v in b.items()} for b in self.singular],
            "undecided": [{k: list(v) for k, v in b.items()} for b in self.undecided],
            "witnesses": [{"kind": k, "configuration": w} for k, w in zip(self.witness_kinds, self.witnesses)],
        }

    def summary(self) -> str:
        """One line: the status, the counts and volume fractions of each kind of box, the depth."""
        f = self.fractions
        return (
            f"{self.status}: {len(self.free)} free ({f['free']:.2%}), {len(self.singular)} singular "
            f"({f['singular']:.2%}), {len(self.undecided)} undecided ({f['undecided']:.2%}) boxes"
            f" at depth {self.depth}{' (stopped early: max_boxes)' if self.truncated else ''}"
        )

    def __repr__(self) -> str:
        return f"<Certification of {', '.join(self.dimensions)}: {self.summary()}>"

    def _repr_html_(self) -> str:
        rows = "".join(
            f"<tr><td style='color:{COLOURS[k]}'>■</td><td>{k}</td><td>{len(getattr(self, k))}</td>"
            f"<td>{self.fractions[k]:.2%}</td></tr>"
            for k in ("free", "singular", "undecided")
        )
        box = ", ".join(f"{html.escape(n)} ∈ [{a:.4g}, {b:.4g}]" for n, (a, b) in self.box.items())
        png = self._repr_png_()
        picture = img_tag(png)
        return (
            f"<p><b>Certification</b> ({html.escape(', '.join(self.kinds))}) of {box}, depth {self.depth}: "
            f"<b>{self.status}</b></p><table><tr><th></th><th>boxes</th><th>count</th><th>volume</th></tr>{rows}</table>"
            f"{picture}"
        )

    def _repr_latex_(self) -> str:
        f = self.fractions
        return (
            rf"$\text{{{self.status}}}:\ \text{{free}}\ {100 * f['free']:.2f}\%,\ "
            rf"\text{{singular}}\ {100 * f['singular']:.2f}\%,\ \text{{undecided}}\ {100 * f['undecided']:.2f}\%$"
        )

    def plot(self, x: str | None = None, y: str | None = None, ax: Any = None, curve: bool = True,
             witnesses: bool = True, at: dict[str, float] | None = None) -> Any:
        """The boxes on the slice through ``at`` (default the box's centre) in the (x, y)
        plane, coloured, with the singular curve of the condition on that slice, and a bar of
        the certified volume fractions (matplotlib; :func:`gasing.regions.plot.plot_certification`)."""
        from .plot import plot_certification

        return plot_certification(self, x, y, ax=ax, curve=curve, witnesses=witnesses, at=at)

    def _repr_png_(self) -> bytes | None:
        """The picture of :meth:`plot`, for Jupyter (None without matplotlib)."""
        return figure_png(lambda ax: self.plot(ax=ax)) if len(self.dimensions) >= 2 else None


def figure_png(draw: Any, size: tuple[float, float] = (5.5, 4.8), dpi: int = 80) -> bytes | None:
    """PNG bytes of a figure ``draw(ax)`` fills (None without matplotlib): the pictures of the
    regions' rich displays."""
    try:
        from matplotlib.figure import Figure
    except ImportError:
        return None
    fig = Figure(figsize=size, dpi=dpi)
    draw(fig.add_subplot(1, 1, 1))
    fig.tight_layout()
    out = io.BytesIO()
    fig.savefig(out, format="png", metadata={"Software": None})
    return out.getvalue()


def img_tag(png: bytes | None) -> str:
    """An ``<img>`` of PNG bytes (a data URI); '' for None."""
    return "" if png is None else f"<img src='data:image/png;base64,{base64.b64encode(png).decode('ascii')}'>"
