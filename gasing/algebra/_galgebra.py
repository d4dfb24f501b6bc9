"""The one place gasing talks to galgebra.

galgebra has two habits gasing must not inherit (docs/design.md §2):

* building the degenerate algebra G(3,0,1) prints
  ``!!!!If I**2 = 0, I cannot be normalized!!!!`` to stdout, and its ``I()``,
  ``i_inv`` and ``dual()`` are meaningless there;
* ``Format()`` patches ``print`` and ``Ga.dual_mode_value`` is global.

So the algebras are built once, lazily, with stdout captured; gasing never calls
``Format()`` nor ``dual()``: the G6 dual is the explicit product ``A * I6^{-1}``
(Eq. 13), and nothing in gasing needs a PGA dual.
"""

from __future__ import annotations

import contextlib
import functools
import io
from collections.abc import Iterable, Iterator
from dataclasses import dataclass
from typing import Any, TypeAlias

import sympy as sp

from .exterior import permutation_sign

__all__ = ["PGA", "G6", "pga", "g6", "Multivector"]

#: A galgebra multivector (``galgebra.mv.Mv``; galgebra ships no type information).
Multivector: TypeAlias = Any


@contextlib.contextmanager
def _quiet() -> Iterator[None]:
    """Swallow whatever galgebra prints while an algebra is built."""
    with contextlib.redirect_stdout(io.StringIO()):
        yield


@dataclass(frozen=True)
class PGA:
    """G(3,0,1) with basis e0 (null), e1, e2, e3 (Eq. 1)."""

    ga: Any  # galgebra's Ga
    e0: Multivector
    e1: Multivector
    e2: Multivector
    e3: Multivector

    @property
    def I3(self) -> Multivector:
        """Unit pseudoscalar of G3, ``e1 e2 e3``."""
        return self.e1 * self.e2 * self.e3

    def scalar(self, value: Any) -> Multivector:
        """The scalar ``value`` as a multivector."""
        return self.ga.mv(sp.sympify(value), "scalar")

    def blade(self, *indices: int) -> Multivector:
        """Basis blade ``e_i ^ e_j ^ ...`` for indices in 0..3 (any order)."""
        basis = (self.e0, self.e1, self.e2, self.e3)
        out = self.scalar(1)
        for i in indices:
            out = out ^ basis[i]
        return out

    def coefficient(self, mv: Multivector, *indices: int) -> sp.Expr:
        """Coefficient of ``mv`` on the blade ``e_{indices}`` (order-aware)."""
        return _coefficient(self.ga, mv, indices)


@dataclass(frozen=True)
class G6:
    """Euclidean G6 with basis e1..e6 (Eq. 10); screws are its vectors."""

    ga: Any  # galgebra's Ga
    basis: tuple[Multivector, ...]

    @property
    def I6(self) -> Multivector:
        """The unit pseudoscalar ``e1 e2 ... e6``."""
        out = self.basis[0]
        for e in self.basis[1:]:
            out = out * e
        return out

    @property
    def I6_inv(self) -> Multivector:
        """I6^{-1} = -I6, since I6^2 = -1 (docs/design.md §2)."""
        return -self.I6

    def scalar(self, value: Any) -> Multivector:
        """The scalar ``value`` as a multivector."""
        return self.ga.mv(sp.sympify(value), "scalar")

    def vector(self, coefficients: Iterable[Any]) -> Multivector:
        """The vector with the six given coefficients."""
        coefficients = [sp.sympify(c) for c in coefficients]
        out = self.scalar(0)
        for c, e in zip(coefficients, self.basis):
            if c != 0:
                out = out + c * e
        return out

    def blade(self, *indices: int) -> Multivector:
        """Basis blade for 1-based indices (e.g. ``blade(1, 2, 6)`` is e126)."""
        out = self.scalar(1)
        for i in indices:
            out = out ^ self.basis[i - 1]
        return out

    def coefficient(self, mv: Multivector, *indices: int) -> sp.Expr:
        """Coefficient on ``e_{indices}`` for 1-based indices (order-aware)."""
        return _coefficient(self.ga, mv, tuple(i - 1 for i in indices))


def _coefficient(ga: Any, mv: Multivector, indices: Iterable[int]) -> sp.Expr:
    """Coefficient of ``mv`` on the blade with the given 0-based basis indices."""
    indices = tuple(indices)
    sign = permutation_sign(indices)
    if sign == 0:
        raise ValueError(f"repeated basis index in {indices}")
    key = tuple(sorted(indices))
    grade = len(key)
    blades = ga.indexes[grade]
    position = blades.index(key)
    if grade == 0:
        return sp.expand(mv.scalar())
    coefs = mv.blade_coefs(list(ga.mv_blades[grade]))
    return sp.expand(sign * coefs[position])


@functools.cache
def pga() -> PGA:
    """The degenerate algebra G(3,0,1), built once and silently."""
    from galgebra.ga import Ga

    with _quiet():
        ga, e0, e1, e2, e3 = Ga.build("e0 e1 e2 e3", g=[0, 1, 1, 1])
    return PGA(ga, e0, e1, e2, e3)


@functools.cache
def g6() -> G6:
    """The Euclidean algebra G6 of screws, built once and silently."""
    from galgebra.ga import Ga

    with _quiet():
        ga, *basis = Ga.build("e1 e2 e3 e4 e5 e6", g=[1] * 6)
    return G6(ga, tuple(basis))
