"""Per-leg screw systems and their duals (Tanev, Eqs. 12-14, 18, 26).

For a leg with (dummy-completed) screws S_1..S_N, the paper's dual of joint k is
``D_k = (S_1 ^ .. ^ S_{k-1} ^ S_{k+1} ^ .. ^ S_N) I^{-1}`` (Eqs. 12-13). It satisfies
``S_i · D_k = δ_ik (-1)^(k-1) det S``, i.e. ``D_k = (-1)^(k-1) adj(S) e_k``.
By Jacobi's complementary-minor theorem the wedge of the duals of a set K of joints is

    D_K = σ_K · det(S)^(|K|-1) · (S_{not K}) I^{-1},      (Eq. 18, Eq. 26)

with a sign σ_K fixed by the positions of K (:func:`jacobi_sign`); the wedge of the
remaining (passive) screws, dualised, is the leg's *blade of non-freedom*.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from ..algebra import exterior

if TYPE_CHECKING:
    from ..mechanism.model import Leg

__all__ = ["LegSystem", "jacobi_sign", "duals", "joint_rates"]


def jacobi_sign(n: int, positions: Sequence[int]) -> int:
    """σ with ``D_{k1} ^ ... ^ D_{ka} = σ det(S)^(a-1) (∧_{i∉K} S_i) I^{-1}``.

    ``positions`` are the 0-based positions of the joints in K, in the order of the
    wedge. Derived at S = identity (both sides are polynomial identities).
    """
    positions = tuple(positions)
    # D_k = (-1)^k e_k (0-based) at S = I; the wedge of those in the given order:
    sign_duals = (-1) ** sum(positions) * exterior.permutation_sign(positions)
    rest = tuple(i for i in range(n) if i not in positions)
    s_dual, _ = exterior.dual_sign(n, rest)  # e_rest I^{-1} = s_dual e_{sorted K}
    return sign_duals * s_dual


@dataclass
class LegSystem:
    """The screws of one leg after expansion (U -> 2, S -> 3) and dummy completion.

    ``screws`` are in the twist space V (6-D, or 3-D for planar mechanisms);
    ``names`` and ``roles`` run alongside; ``auto_dummies`` counts dummies gasing added.
    """

    name: str
    names: list[str]
    roles: list[str]  # "active", "passive" or "dummy", one per screw
    screws: list[tuple[Any, ...]]  # tuples of ring elements (Poly), or of exact numbers
    auto_dummies: int = 0
    generating: bool = False
    leg: Leg | None = None  # the model's Leg for an anchored leg

    def indices(self, *roles: str) -> list[int]:
        """Positions of the joints with one of the given roles."""
        return [i for i, r in enumerate(self.roles) if r in roles]

    @property
    def passive(self) -> list[tuple[Any, ...]]:
        """The passive joints' screws."""
        return [self.screws[i] for i in self.indices("passive")]

    @property
    def actuated(self) -> list[int]:
        """Positions of the active and dummy joints: the duals of Eq. (15)."""
        return self.indices("active", "dummy")


def duals(screws: Sequence[Sequence[Any]], zero: Any = 0) -> list[tuple[Any, ...]]:
    """The paper's duals ``D_k`` of every joint of a full leg (Eq. 13), as coordinate tuples."""
    return [exterior.joint_dual(screws, k, zero) for k in range(len(screws))]


def joint_rates(screws: Sequence[Sequence[Any]], twist: Sequence[Any]) -> list[Any]:
    """Joint rates from a platform twist (Eq. 14): ``ω_k = (D_k · V_p) / (D_k · S_k)``."""
    ds = duals(screws)
    rates = []
    for k, (s, d) in enumerate(zip(screws, ds)):
        num = exterior.dot(d, twist)
        den = exterior.dot(d, s)
        if den == 0:
            raise ZeroDivisionError(f"joint {k}: D_k · S_k = 0, the leg's screws are dependent")
        rates.append(num / den)
    return rates
