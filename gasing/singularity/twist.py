"""At a configuration: singular or not, and the motion that runs away uncontrolled.

At a singular configuration the duals of the active and dummy joints (Eq. 15) span a
hyperplane of the twist space; the twist orthogonal to it — equivalently the twist every
leg can produce with its passive joints alone — is the uncontrollable motion of the
platform, and its polar is the wrench the manipulator cannot resist (Eq. 14: a dual's
polar is a reciprocal wrench). Everything here is numeric (numpy SVD) and independent of
the closed form.
"""

from __future__ import annotations

import html
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import ArrayLike

from .. import tolerances
from ..algebra.space import MotionSpace
from ..errors import DegenerateLegError, NotSingularError
from ..text import html_table
from .numeric import complement_basis, configuration_scale, null_support, relative_rank_gap, scale_free

if TYPE_CHECKING:
    from .record import Derivation

__all__ = ["Twist", "twist_at", "wrench_matrix", "embed", "embed_screw", "restrict_twist", "leg_singularities",
           "constraint_gap"]

#: Relative smallest singular value below which a configuration counts as singular
#: (an alias of :data:`gasing.tolerances.SINGULAR_TOL`).
SINGULAR_TOL = tolerances.SINGULAR_TOL


@dataclass(frozen=True)
class Twist:
    """A screw given as (ω; v_O), classified.

    ``kind`` is ``"rotation"`` (zero pitch), ``"translation"`` (ω = 0, pitch inf) or
    ``"screw"`` (finite non-zero pitch); ``direction`` is the unit axis direction,
    ``point`` the point of the axis nearest the origin (None for a translation).

    Attributes
    ----------
    kind : str
        ``"rotation"``, ``"translation"`` or ``"screw"``.
    pitch : float
        The pitch h = ω·v / ω·ω (length per radian); 0 for a rotation, inf for a translation.
    direction : tuple of 3 floats
        The unit direction of the axis (of ω; of v for a translation).
    point : tuple of 3 floats or None
        The point of the axis nearest the origin; None for a translation (no axis).
    screw : tuple of 6 floats
        (ω; v_O): the angular velocity and the velocity of the point at the origin.
    wrench : tuple of 6 floats
        Its polar: the wrench the legs do not resist at this configuration.
    gap : float
        σ_min / σ_max of the wrench matrix at the configuration: near 0, since a twist
        exists only at a singularity (at most the tolerance asked for).
    """

    kind: str
    pitch: float
    direction: tuple[float, ...]  # unit, 3 components
    point: tuple[float, ...] | None  # 3 components; None for a translation
    screw: tuple[float, ...]  # (ω; v_O), 6 components
    wrench: tuple[float, ...]  # its polar (the wrench the legs do not resist), 6 components
    gap: float

    def _latex(self, printer: Any = None) -> str:
        d = ", ".join(f"{_clean(x, 1.0):.4g}" for x in self.direction)
        scale = 1.0 if self.point is None else max(abs(x) for x in self.point)
        p = "" if self.point is None else r",\ \text{through } (" + ", ".join(f"{_clean(x, scale):.4g}" for x in self.point) + ")"
        h = r"\infty" if np.isinf(self.pitch) else f"{self.pitch:.4g}"
        return rf"\text{{{self.kind}}}:\ h = {h},\ \text{{axis }} ({d}){p}"

    def _sympystr(self, printer: Any = None) -> str:
        p = "" if self.point is None else f" through {_vector(self.point)}"
        return f"{self.kind}: pitch {_number(self.pitch)}, axis {_vector(self.direction)}{p}"

    def __str__(self) -> str:  # print(twist): the numbers as a reader wants them (repr keeps every digit)
        return self._sympystr()

    def _repr_latex_(self) -> str:
        return "$" + self._latex() + "$"

    def _repr_html_(self) -> str:
        """The twist as a table: kind, pitch, axis direction and point, and the wrench the
        legs do not resist."""
        rows = [
            ["kind", html.escape(self.kind)],
            ["pitch", _number(self.pitch)],
            ["axis direction", _vector(self.direction)],
            ["axis through", "—" if self.point is None else _vector(self.point)],
            ["screw (ω; v)", _vector(self.screw)],
            ["wrench not resisted", _vector(self.wrench)],
        ]
        return html_table(rows)


def _number(v: float) -> str:
    return "∞" if math.isinf(v) else f"{v + 0.0:.4g}"


def _vector(v: Sequence[float]) -> str:
    return "(" + ", ".join(_number(x) for x in v) + ")"


def embed(t: ArrayLike, n: int, subspace: str = "planar", center: ArrayLike | None = None) -> np.ndarray:
    """A twist-space vector as 6 floats (ω; v_O) (:meth:`~gasing.algebra.space.MotionSpace.embed_twist`):
    planar (ω_z; v_x, v_y) in the plane; spherical ω a rotation about ``center`` (v_O = c × ω;
    without a centre, the moved frame's (ω; 0)). ``n`` is the space's dimension (6: as it is)."""
    t = np.asarray(t, dtype=float)
    if n == 6:
        return t
    c = None if center is None else tuple(np.asarray(center, dtype=float).tolist())
    return np.array(MotionSpace(subspace, c).embed_twist(t.tolist(), 0.0), dtype=float)


def embed_screw(derivation: Derivation, t: ArrayLike) -> np.ndarray:
    """A screw of the derivation's motion space (restricted coordinates) as 6 world floats (ω; v_O)."""
    return np.array(derivation.space.embed_twist(np.asarray(t, dtype=float).tolist(), 0.0), dtype=float)


def restrict_twist(t: ArrayLike, subspace: str, center: ArrayLike | None = None) -> tuple[np.ndarray, np.ndarray]:
    """A world screw (ω; v_O) in a motion space's coordinates, and its components outside the
    space (zero for a screw of the space): the inverse of :func:`embed`
    (:meth:`~gasing.algebra.space.MotionSpace.restrict`; a spherical screw is moved to the centre
    first, v_c = v_O + ω × c, as the derivation moves the legs')."""
    s = np.asarray(t, dtype=float)
    c = None if center is None else tuple(np.asarray(center, dtype=float).tolist())
    inside, outside = MotionSpace(subspace, c).restrict(s.tolist())
    return np.array(inside, dtype=float), np.array(outside, dtype=float)


def _normalise_sign(vec, lead):
    k = int(np.argmax(np.abs(lead)))
    return -vec if lead[k] < 0 else vec


def classify(screw6: np.ndarray, scale: float = 1.0) -> tuple[str, float, np.ndarray, np.ndarray | None]:
    """(kind, pitch, direction, point) of a 6-vector (ω; v_O)."""
    w, v = screw6[:3], screw6[3:]
    nw = float(np.linalg.norm(w))
    nv = float(np.linalg.norm(v))
    if nw <= tolerances.TRANSLATION * max(nv, tolerances.TINY):
        d = v / nv
        return "translation", float("inf"), d, None
    pitch = float(w @ v / nw**2)
    point = np.cross(w, v) / nw**2
    d = w / nw
    kind = "rotation" if abs(pitch) <= tolerances.ZERO_PITCH * max(scale, float(np.linalg.norm(point)), 1.0) else "screw"
    return kind, (0.0 if kind == "rotation" else pitch), d, point


def wrench_matrix(derivation: Derivation, leg_screws: Sequence[np.ndarray]) -> np.ndarray:
    """Rows: an orthonormal basis of each leg's dual space (the complement of its passive screws),
    in scale-free coordinates (:mod:`.numeric`: moments over the configuration's length), so that
    its σ_min/σ_max does not depend on the unit of length."""
    rows = []
    for leg, s in zip(derivation.legs, scale_free(leg_screws, configuration_scale(derivation, leg_screws))):
        passive = s[leg.indices("passive")]
        rows.append(complement_basis(passive))
    return np.vstack(rows)


def leg_singularities(derivation: Derivation, leg_screws: Sequence[np.ndarray]) -> list[tuple[str, list[str]]]:
    """``[(leg, joints)]`` for every leg whose real joint screws are dependent here."""
    out = []
    for leg, s in zip(derivation.legs, scale_free(leg_screws, configuration_scale(derivation, leg_screws))):
        idx = leg.indices("active", "passive")
        real = s[idx]
        if real.shape[0] and real.shape[0] <= real.shape[1] and relative_rank_gap(real) < SINGULAR_TOL:
            out.append((leg.name, null_support(real, [leg.names[i] for i in idx])))
    return out


def check_legs(derivation: Derivation, leg_screws: Sequence[np.ndarray], config_text: str) -> None:
    """Raise if a leg's real joint screws are dependent at this configuration."""
    for name, joints in leg_singularities(derivation, leg_screws):
        raise DegenerateLegError(
            f"leg {name!r} is itself singular at {config_text}: joint screws "
            f"{', '.join(joints)} are dependent (a leg singularity; Eq. (15) does not apply)",
            leg=name,
            joints=joints,
        )


def constraint_gap(derivation: Derivation, leg_screws: Sequence[np.ndarray]) -> float | None:
    """σ_min/σ_max of the legs' constraint wrenches (duals of the dummies), or None if there are none."""
    rows = []
    for leg, s in zip(derivation.legs, scale_free(leg_screws, configuration_scale(derivation, leg_screws))):
        if leg.indices("dummy"):
            rows.append(complement_basis(s[leg.indices("active", "passive")]))
    if not rows:
        return None
    return relative_rank_gap(np.vstack(rows))


def _clean(x, scale):
    """Round numerical noise (relative ``ROUNDOFF``) to zero, for display."""
    return 0.0 if abs(x) <= tolerances.ROUNDOFF * max(scale, 1.0) else x


def twist_at(derivation: Derivation, leg_screws: Sequence[np.ndarray], config_text: str, tol: float = SINGULAR_TOL) -> Twist:
    """The uncontrollable twist at a configuration (raises :class:`NotSingularError` if regular)."""
    check_legs(derivation, leg_screws, config_text)
    w = wrench_matrix(derivation, leg_screws)
    gap = relative_rank_gap(w)
    if gap > tol:
        raise NotSingularError(
            f"not a singular configuration: {config_text} (relative smallest singular value {gap:.3g} > {tol:g})"
        )
    t = np.linalg.svd(w)[2][-1] / configuration_scale(derivation, leg_screws)  # back from scale-free coordinates
    s6 = embed_screw(derivation, t)
    kind, pitch, d, point = classify(s6)
    s6 = _normalise_sign(s6, d)
    kind, pitch, d, point = classify(s6)
    s6 = s6 / (np.linalg.norm(s6[:3]) if kind != "translation" else np.linalg.norm(s6[3:]))
    wrench = np.concatenate([s6[3:], s6[:3]])
    wrench = wrench / np.linalg.norm(wrench)

    def clean(v):  # round floating-point noise (relative 1e-12) to exact zeros
        scale = max(float(np.max(np.abs(v))), 1.0)
        return tuple(_clean(float(x), scale) + 0.0 for x in v)

    return Twist(
        kind=kind,
        pitch=_clean(pitch, 1.0) + 0.0 if np.isfinite(pitch) else pitch,
        direction=clean(d),
        point=None if point is None else clean(point),
        screw=clean(s6),
        wrench=clean(wrench),
        gap=gap,
    )
