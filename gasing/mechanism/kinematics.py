"""Joint screws as polynomials: the chain's motors applied in the ring (Eqs. 2-10).

The action of each elementary motor on lines and points is the galgebra sandwich
``Q X Q†`` computed once on generic coefficients (:func:`gasing.algebra.pga.rotation_action`,
:func:`~gasing.algebra.pga.translation_action`, shipped as data by :mod:`gasing.algebra.tables`); here those matrices are instantiated
with ring elements and composed: ``Ad(Q1 Q2) = Ad(Q1) Ad(Q2)``. A joint screw of the
generating leg is its home axis moved by the motors before it; a platform-frame joint
of another leg is moved by the whole pose.
"""

from __future__ import annotations

import functools
from collections.abc import Callable, Iterable, Mapping, Sequence
from typing import Any, TypeAlias

import flint
import sympy as sp

from ..algebra import budget, tables
from ..algebra.ring import Poly, TrigRing
from ..errors import MechanismError
from .joints import BASE_AXES, JOINT_KINDS, Elementary
from .model import LEG, ChainElement, Cross, Joint, Leg, Mechanism, Prismatic, Revolute, Rotate, Translate, Vector

__all__ = ["Motion", "Kinematics", "ElementaryScrew", "constant_angles"]

#: A matrix of ring elements (or numbers), as rows.
Matrix: TypeAlias = list[list[Any]]
#: An entry of a shipped action matrix: ``[(exponents, coefficient)]`` over the generic symbols.
Terms: TypeAlias = list[tuple[tuple[int, ...], Any]]
#: A map from a platform-frame point or direction to its world coordinates.
PointMap: TypeAlias = Callable[[Vector], tuple[Any, ...]]


def _is_constant_trig(e: sp.Expr) -> bool:
    """Whether ``e`` is cos or sin of a constant."""
    return isinstance(e, (sp.cos, sp.sin)) and not e.args[0].free_symbols


def constant_angles(mechanism: Mechanism, values: Mapping[sp.Symbol, sp.Expr] | None = None) -> tuple[sp.Expr, ...]:
    """Constant angles α whose cos α, sin α stay symbolic (``cos(3/5)``, ``cos(pi/7)``).

    They become pairs of ring generators with cos² + sin² = 1 (docs/design.md §7): exact, and
    printed as they are. Angles whose cosine sympy writes with square roots (π/6, π/5)
    are not among them.
    """
    values = values or {}
    found: list[sp.Expr] = []

    def add(a: sp.Expr) -> None:
        if a not in found:
            found.append(a)

    for el in mechanism.chain:
        if isinstance(el, Rotate) and el.angle is not None:
            ang = sp.sympify(el.angle).xreplace(values)
            if not ang.free_symbols and (sp.cos(ang).atoms(sp.cos, sp.sin) or sp.sin(ang).atoms(sp.cos, sp.sin)):
                add(ang)
    for e in mechanism.expressions():
        for t in sp.sympify(e).xreplace(values).atoms(sp.cos, sp.sin):
            if _is_constant_trig(t):
                add(t.args[0])
    return tuple(sorted(found, key=sp.default_sort_key))


@functools.cache
def _generic_terms() -> dict[str, Any]:
    """Poly term lists of the galgebra action matrices: shipped as data
    (:mod:`gasing.algebra.tables`, tested equal to what galgebra computes)."""
    return tables.generic_terms()


_COMPILED: dict[int, tuple[Terms, flint.fmpq_mpoly]] = {}


def _compiled(terms: Terms, nvars: int) -> flint.fmpq_mpoly:
    """The term list as one python-flint polynomial in ``nvars`` generic generators (cached)."""
    hit = _COMPILED.get(id(terms))
    if hit is None:
        ctx = flint.fmpq_mpoly_ctx.get(("_g", nvars), "lex")
        poly = ctx.from_dict({tuple(m): flint.fmpq(int(c.p), int(c.q)) for m, c in terms}) if terms else ctx.constant(0)
        hit = _COMPILED[id(terms)] = (terms, poly)  # the terms are kept alive with their id
    return hit[1]


_RATIONAL: dict[int, tuple[Terms, list[tuple[tuple[int, ...], Any]]]] = {}


def _rational_terms(terms: Terms) -> list[tuple[tuple[int, ...], Any]]:
    """The term list with its coefficients converted to ``QQ`` once (cached, like :func:`_compiled`)."""
    hit = _RATIONAL.get(id(terms))
    if hit is None:
        hit = _RATIONAL[id(terms)] = (terms, [(tuple(m), sp.QQ.convert(c)) for m, c in terms])
    return hit[1]


def _instantiate(terms: Terms, values: Sequence[Any], one: Any) -> Any:
    """An entry of an action matrix at the given ring values (one composition in FLINT)."""
    ring = getattr(one, "R", None)
    if ring is not None and ring.ngens:
        images = [v.p if isinstance(v, Poly) else ring.ground(v).p for v in values]
        return Poly(_compiled(terms, len(values)).compose(*images, ctx=ring.ctx), ring)
    out = 0 * one
    for monom, coeff in _rational_terms(terms):
        term = one * coeff
        for v, e in zip(values, monom):
            if e:
                term = term * v**e
        out = out + term
    return out


def _element_label(i: int, el: ChainElement) -> str:
    """``chain[3] (1S2)``: 1-based, like spec-file key paths, with the joint's name."""
    name = getattr(el, "name", "") or getattr(el, "variable", "")
    return f"chain[{i + 1}]" + (f" ({name})" if name else "")


class Motion:
    """A rigid motion as its action on screws (6x6) and on points (3x3 rotation + offset)."""

    __slots__ = ("line", "rot", "trans")

    def __init__(self, line: Matrix, rot: Matrix, trans: list[Any]) -> None:
        self.line, self.rot, self.trans = line, rot, trans

    @classmethod
    def identity(cls, one: Any) -> Motion:
        """The identity motion, with entries ``one`` and zero."""
        zero = 0 * one
        eye = lambda n: [[one if i == j else zero for j in range(n)] for i in range(n)]  # noqa: E731
        return cls(eye(6), eye(3), [zero, zero, zero])

    def __matmul__(self, other: Motion) -> Motion:
        """``self @ other``: apply ``other`` first (the motor product ``Q_self Q_other``)."""
        return Motion(_matmul(self.line, other.line), _matmul(self.rot, other.rot),
                      [a + b for a, b in zip(_matvec(self.rot, other.trans), self.trans)])

    def screw(self, s: Sequence[Any]) -> tuple[Any, ...]:
        """The screw ``s`` moved by this motion."""
        return tuple(_matvec(self.line, s))

    def point(self, p: Sequence[Any]) -> tuple[Any, ...]:
        """The point ``p`` moved by this motion."""
        return tuple(a + b for a, b in zip(_matvec(self.rot, p), self.trans))

    def direction(self, d: Sequence[Any]) -> tuple[Any, ...]:
        """The direction ``d`` turned by this motion's rotation."""
        return tuple(_matvec(self.rot, d))


def _matmul(a: Matrix, b: Matrix) -> Matrix:
    n, m, k = len(a), len(b), len(b[0])
    out = []
    for i in range(n):
        row = []
        for j in range(k):
            total = 0 * a[0][0]
            for t in range(m):
                x, y = a[i][t], b[t][j]
                if x and y:
                    budget.product(x, y, "the pose chain's motions")
                    total = total + x * y
            row.append(budget.result(total, "the pose chain's motions"))
        out.append(row)
    return out


def _matvec(a: Matrix, v: Sequence[Any]) -> list[Any]:
    out = []
    for row in a:
        total = 0 * row[0]
        for x, y in zip(row, v):
            if x and y:
                budget.product(x, y, "a moved screw")
                total = total + x * y
        out.append(budget.result(total, "a moved screw"))
    return out


def _cross(u: Sequence[Any], v: Sequence[Any]) -> tuple[Any, Any, Any]:
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


class ElementaryScrew:
    """One elementary joint screw of a leg: a U gives two, an S three, a C two."""

    __slots__ = ("name", "joint", "role", "screw")

    def __init__(self, name: str, joint: str, role: str, screw: tuple[Any, ...]) -> None:
        self.name, self.joint, self.role, self.screw = name, joint, role, screw

    def __repr__(self) -> str:
        return f"ElementaryScrew({self.name!r}, {self.role})"



@functools.lru_cache(maxsize=1024)
def _unit(axis: tuple[sp.Expr, ...]) -> tuple[sp.Expr, ...] | str:
    """An axis (parameters substituted) normalised, radicals simplified; or what is wrong with
    it (a pure function of sympy values: kept, simplify and radsimp are slow)."""
    m = sp.Matrix(axis)
    norm2 = sp.simplify(m.dot(m))
    if norm2.free_symbols:
        return f"a rotation axis of the pose chain must be numeric, got {tuple(m)}"
    if norm2 == 0:
        return "zero rotation axis"
    n = m / sp.sqrt(norm2)
    return tuple(sp.radsimp(c) for c in n)

class Kinematics:
    """Joint screws of a mechanism in a :class:`~gasing.algebra.ring.TrigRing`.

    ``values`` maps parameters to the values substituted (numeric derivation); the
    parameters left out stay symbolic and must be generators of the ring.
    """

    def __init__(self, mechanism: Mechanism, ring: TrigRing, values: Mapping[sp.Symbol, sp.Expr] | None = None) -> None:
        self.mechanism = mechanism
        self.ring = ring
        self.values = dict(values or {})
        self.one = ring.one
        self._chain_motions: tuple[list[Motion], Motion] | None = None

    def convert(self, expr: Any, where: str) -> Poly:
        """An expression (parameters substituted) in the ring; ``where`` names it in errors."""
        expr = sp.sympify(expr)
        if self.values:
            expr = expr.xreplace(self.values)
        try:
            return self.ring.from_expr(expr, where)
        except ValueError as err:  # the ring knows nothing of mechanisms: say it as one
            raise MechanismError(str(err)) from None

    def vector(self, v: Iterable[Any] | None, where: str) -> tuple[Poly, ...]:
        """The components of a vector in the ring (one the model requires: None is an error)."""
        if v is None:
            raise MechanismError(f"{where}: missing")
        return tuple(self.convert(c, where) for c in v)

    # -- elementary motions ------------------------------------------------------
    def _unit_axis(self, axis: Iterable[Any] | None, where: str) -> tuple[Poly, ...]:
        """The axis normalised (it must be numeric once the parameters are substituted)."""
        if axis is None:
            raise MechanismError(f"{where}: missing axis")
        unit = _unit(tuple(sp.sympify(a).xreplace(self.values) for a in axis))
        if isinstance(unit, str):
            raise MechanismError(f"{where}: {unit}")
        return self.vector(unit, where)

    def rotation(self, axis: Iterable[Any], point: Iterable[Any], cos_sin: tuple[Poly, Poly], where: str) -> Motion:
        """The rotation about ``axis`` through ``point`` with the given cosine and sine."""
        g = _generic_terms()
        n = self._unit_axis(axis, where)
        c, s = cos_sin
        vals = n + (c, s)
        line = [[_instantiate(t, vals, self.one) for t in row] for row in g["rot_line"]]
        rot = [[_instantiate(t, vals, self.one) for t in row] for row in g["rot_point"]]
        zero = 0 * self.one
        m = Motion(line, rot, [zero, zero, zero])
        p = self.vector(point, where)
        if any(p):
            m = self.translation(p) @ m @ self.translation(tuple(-x for x in p))
        return m

    def translation(self, vec: Sequence[Any]) -> Motion:
        """The translation by ``vec`` (ring elements)."""
        g = _generic_terms()
        line = [[_instantiate(t, vec, self.one) for t in row] for row in g["tr_line"]]
        eye = Motion.identity(self.one)
        return Motion(line, eye.rot, list(vec))

    def element_motion(self, i: int, el: ChainElement) -> Motion:
        """The motion of the ``i``-th element of the pose chain."""
        where = _element_label(i, el)
        if isinstance(el, Revolute):
            th = el.variable
            return self.rotation(el.axis, el.point, (self.ring.cos[th], self.ring.sin[th]), where)
        if isinstance(el, Prismatic):
            d = self.ring.gen[el.variable] if el.variable in self.ring.gen else self.convert(el.variable, where)
            n = self._unit_axis(el.axis, where)
            return self.translation(tuple(d * x for x in n))
        if isinstance(el, Translate):
            if el.variable is not None:
                n = self._unit_axis(el.axis, where)
                return self.translation(tuple(self.ring.gen[el.variable] * x for x in n))
            return self.translation(self.vector(el.vector, where))
        if isinstance(el, Rotate):
            if el.variable is not None:
                th = el.variable
                return self.rotation(el.axis, (0, 0, 0), (self.ring.cos[th], self.ring.sin[th]), where)
            ang = sp.sympify(el.angle).xreplace(self.values)
            if ang in self.ring.constant_cos:
                cs = (self.ring.constant_cos[ang], self.ring.constant_sin[ang])
            else:
                cs = (self.convert(sp.cos(ang), where), self.convert(sp.sin(ang), where))
            return self.rotation(el.axis, (0, 0, 0), cs, where)
        raise MechanismError(f"{where}: unknown element {el!r}")

    def chain_motions(self) -> tuple[list[Motion], Motion]:
        """Prefix motions ``Q1 ... Q_{k-1}`` before each element, and the full pose."""
        if self._chain_motions is None:
            prefix = Motion.identity(self.one)
            prefixes = []
            for i, el in enumerate(self.mechanism.chain):
                prefixes.append(prefix)
                prefix = prefix @ self.element_motion(i, el)
            self._chain_motions = (prefixes, prefix)
        return self._chain_motions

    @property
    def platform(self) -> Motion:
        """The platform pose ``Q = Q1 Q2 ... Qn``."""
        return self.chain_motions()[1]

    # -- joint screws ------------------------------------------------------------
    def chain_screws(self) -> list[ElementaryScrew]:
        """Screws of the generating leg: each element's home axis moved by the motors before it."""
        prefixes, platform = self.chain_motions()
        out = []
        zero = 0 * self.one
        for i, el in enumerate(self.mechanism.chain):
            if isinstance(el, (Translate, Rotate)):
                continue
            where = _element_label(i, el)
            if isinstance(el, Revolute):
                n = self.vector(el.axis, where)
                p = self.vector(el.point, where)
                home = n + _cross(p, n)
            else:
                home = (zero, zero, zero) + self.vector(el.axis, where)
            name = el.name or str(el.variable)
            out.append(ElementaryScrew(name, name, el.role, prefixes[i].screw(home)))
        for d in self.mechanism.chain_dummies:
            out += self.joint_screws(d, None, platform)
        return out

    def free_screws(self) -> list[tuple[Any, ...]]:
        """The twists of the free pose's coordinates: each free element's home axis moved by
        the elements before it (a rotation's line through the frame's origin, a translation's
        direction). Empty without free elements."""
        prefixes, _ = self.chain_motions()
        out = []
        zero = 0 * self.one
        for i, el in enumerate(self.mechanism.chain):
            if not getattr(el, "free", False):
                continue
            n = self.vector(el.axis, _element_label(i, el))
            home = n + (zero, zero, zero) if isinstance(el, Rotate) else (zero, zero, zero) + n
            out.append(prefixes[i].screw(home))
        return out

    def leg_screws(
        self, leg: Leg, platform_point: PointMap | None = None, platform_direction: PointMap | None = None
    ) -> list[ElementaryScrew]:
        """Screws of an anchored leg, in world coordinates."""
        return [s for j in leg.joints for s in self.joint_screws(j, leg, self.platform, platform_point, platform_direction)]

    def leg_direction(self, leg: Leg, platform_point: PointMap | None = None) -> tuple[Any, ...]:
        """The world direction from the leg's base anchor to its platform anchor."""
        base = self.vector(leg.base_anchor, f"leg {leg.name!r}.base_anchor")
        if leg.platform_anchor is None:
            raise MechanismError(f"leg {leg.name!r}.platform_anchor: missing")
        if platform_point is None:
            top = self.platform.point(self.vector(leg.platform_anchor, f"leg {leg.name!r}.platform_anchor"))
        else:
            top = platform_point(leg.platform_anchor)
        return tuple(a - b for a, b in zip(top, base))

    def joint_screws(
        self,
        joint: Joint,
        leg: Leg | None,
        platform: Motion | None,
        platform_point: PointMap | None = None,
        platform_direction: PointMap | None = None,
    ) -> list[ElementaryScrew]:
        """The elementary screws of a joint in world coordinates, as its kind's entry of
        :data:`~gasing.mechanism.joints.JOINT_KINDS` lists them (U: two, S: three, C: two); a
        platform-frame joint moves with ``platform`` (or the maps given for its points and
        directions)."""
        where = f"leg {leg.name!r} joint {joint.name!r}" if leg is not None else f"joint {joint.name!r}"
        zero = 0 * self.one

        def in_world(
            v: Any, given: PointMap | None, move: Callable[[Motion, Sequence[Any]], tuple[Any, ...]]
        ) -> tuple[Any, ...]:
            # a base-frame vector as it is; a platform-frame one through the map given, or moved by the pose
            if joint.frame == "base":
                return self.vector(v, where)
            if given is not None:
                return given(v)
            assert platform is not None  # given unless both maps are
            return move(platform, self.vector(v, where))

        def to_world_point(p: Any) -> tuple[Any, ...]:  # a Vector (validated by Joint)
            return in_world(p, platform_point, Motion.point)

        def to_world_direction(a: Any) -> tuple[Any, ...]:  # an Axis (validated by Joint)
            if a is LEG:
                if leg is None:
                    raise MechanismError(f"{where}: an axis along the leg needs a leg")
                return self.leg_direction(leg, platform_point)
            if isinstance(a, Cross):
                return _cross(to_world_direction(a.first), to_world_direction(a.second))
            return in_world(a, platform_direction, Motion.direction)

        def direction(e: Elementary) -> tuple[Any, ...]:
            if e.axis in BASE_AXES:  # a base axis (a spherical joint's), whatever the joint's frame
                return self.vector(BASE_AXES[e.axis], where)
            if e.axis == "axis":
                return to_world_direction(joint.axis)
            return to_world_direction((joint.axes or ())[int(e.axis[5])])

        kind = JOINT_KINDS[joint.kind]
        p = to_world_point(joint.point) if kind.needs_point else None
        out = []
        for e, name, role in zip(kind.screws, kind.screw_names(joint.name), kind.screw_roles(joint.role)):
            u = direction(e)
            if e.motion == "rotation":
                assert p is not None  # a kind with a rotation requires a point (JointKind.needs_point)
                screw = u + _cross(p, u)
            else:
                screw = (zero, zero, zero) + tuple(u)
            out.append(ElementaryScrew(name, joint.name, role, screw))
        return out
