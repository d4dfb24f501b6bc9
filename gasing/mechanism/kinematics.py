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

import flint
import sympy as sp

from ..algebra import tables
from ..algebra.ring import Poly
from ..errors import MechanismError
from .model import LEG, Cross, Prismatic, Revolute, Rotate, Translate

__all__ = ["Motion", "Kinematics", "ElementaryScrew", "constant_angles"]


def _is_constant_trig(e):
    return isinstance(e, (sp.cos, sp.sin)) and not e.args[0].free_symbols


def constant_angles(mechanism, values=None):
    """Constant angles α whose cos α, sin α stay symbolic (``cos(3/5)``, ``cos(pi/7)``).

    They become pairs of ring generators with cos² + sin² = 1 (DESIGN §7): exact, and
    printed as they are. Angles whose cosine sympy writes with square roots (π/6, π/5)
    are not among them.
    """
    values = values or {}
    found = []

    def add(a):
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
def _generic_terms():
    """Poly term lists of the galgebra action matrices: shipped as data
    (:mod:`gasing.algebra.tables`, tested equal to what galgebra computes)."""
    return tables.generic_terms()


_COMPILED: dict[tuple, object] = {}


def _compiled(terms, nvars):
    """The term list as one python-flint polynomial in ``nvars`` generic generators (cached)."""
    hit = _COMPILED.get(id(terms))
    if hit is None:
        ctx = flint.fmpq_mpoly_ctx.get(("_g", nvars), "lex")
        poly = ctx.from_dict({tuple(m): flint.fmpq(int(c.p), int(c.q)) for m, c in terms}) if terms else ctx.constant(0)
        hit = _COMPILED[id(terms)] = (terms, poly)  # the terms are kept alive with their id
    return hit[1]


def _instantiate(terms, values, one):
    """An entry of an action matrix at the given ring values (one composition in FLINT)."""
    ring = getattr(one, "R", None)
    if ring is not None and ring.ngens:
        images = [v.p if isinstance(v, Poly) else ring.ground(v).p for v in values]
        return Poly(_compiled(terms, len(values)).compose(*images, ctx=ring.ctx), ring)
    out = 0 * one
    for monom, coeff in terms:
        term = one * sp.QQ.convert(coeff)
        for v, e in zip(values, monom):
            if e:
                term = term * v**e
        out = out + term
    return out


def _element_label(i, el):
    """``chain[3] (1S2)``: 1-based, like spec-file key paths, with the joint's name."""
    name = getattr(el, "name", "") or getattr(el, "variable", "")
    return f"chain[{i + 1}]" + (f" ({name})" if name else "")


class Motion:
    """A rigid motion as its action on screws (6x6) and on points (3x3 rotation + offset)."""

    __slots__ = ("line", "rot", "trans")

    def __init__(self, line, rot, trans):
        self.line, self.rot, self.trans = line, rot, trans

    @classmethod
    def identity(cls, one):
        zero = 0 * one
        eye = lambda n: [[one if i == j else zero for j in range(n)] for i in range(n)]  # noqa: E731
        return cls(eye(6), eye(3), [zero, zero, zero])

    def __matmul__(self, other):
        """``self @ other``: apply ``other`` first (the motor product ``Q_self Q_other``)."""
        return Motion(_matmul(self.line, other.line), _matmul(self.rot, other.rot),
                      [a + b for a, b in zip(_matvec(self.rot, other.trans), self.trans)])

    def screw(self, s):
        return tuple(_matvec(self.line, s))

    def point(self, p):
        return tuple(a + b for a, b in zip(_matvec(self.rot, p), self.trans))

    def direction(self, d):
        return tuple(_matvec(self.rot, d))


def _matmul(a, b):
    n, m, k = len(a), len(b), len(b[0])
    out = []
    for i in range(n):
        row = []
        for j in range(k):
            total = 0 * a[0][0]
            for t in range(m):
                x, y = a[i][t], b[t][j]
                if x and y:
                    total = total + x * y
            row.append(total)
        out.append(row)
    return out


def _matvec(a, v):
    out = []
    for row in a:
        total = 0 * row[0]
        for x, y in zip(row, v):
            if x and y:
                total = total + x * y
        out.append(total)
    return out


def _cross(u, v):
    return (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])


class ElementaryScrew:
    """One elementary joint screw of a leg: a U gives two, an S three."""

    __slots__ = ("name", "joint", "role", "screw")

    def __init__(self, name, joint, role, screw):
        self.name, self.joint, self.role, self.screw = name, joint, role, screw

    def __repr__(self):
        return f"ElementaryScrew({self.name!r}, {self.role})"


class Kinematics:
    """Joint screws of a mechanism in a :class:`~gasing.algebra.ring.TrigRing`.

    ``values`` maps parameters to the values substituted (numeric derivation); the
    parameters left out stay symbolic and must be generators of the ring.
    """

    def __init__(self, mechanism, ring, values=None):
        self.mechanism = mechanism
        self.ring = ring
        self.values = dict(values or {})
        self.one = ring.one
        self._chain_motions = None

    def convert(self, expr, where):
        expr = sp.sympify(expr)
        if self.values:
            expr = expr.xreplace(self.values)
        try:
            return self.ring.from_expr(expr, where)
        except ValueError as err:  # the ring knows nothing of mechanisms: say it as one
            raise MechanismError(str(err)) from None

    def vector(self, v, where):
        return tuple(self.convert(c, where) for c in v)

    # -- elementary motions ------------------------------------------------------
    def _unit_axis(self, axis, where):
        axis = sp.Matrix([sp.sympify(a).xreplace(self.values) for a in axis])
        norm2 = sp.simplify(axis.dot(axis))
        if norm2.free_symbols:
            raise MechanismError(f"{where}: a rotation axis of the pose chain must be numeric, got {tuple(axis)}")
        if norm2 == 0:
            raise MechanismError(f"{where}: zero rotation axis")
        n = axis / sp.sqrt(norm2)
        return self.vector(tuple(sp.radsimp(c) for c in n), where)

    def rotation(self, axis, point, cos_sin, where):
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

    def translation(self, vec):
        g = _generic_terms()
        line = [[_instantiate(t, vec, self.one) for t in row] for row in g["tr_line"]]
        eye = Motion.identity(self.one)
        return Motion(line, eye.rot, list(vec))

    def element_motion(self, i, el):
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

    def chain_motions(self):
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
    def platform(self):
        """The platform pose ``Q = Q1 Q2 ... Qn``."""
        return self.chain_motions()[1]

    # -- joint screws ------------------------------------------------------------
    def chain_screws(self):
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

    def free_screws(self):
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

    def leg_screws(self, leg, platform_point=None, platform_direction=None):
        """Screws of an anchored leg, in world coordinates."""
        return [s for j in leg.joints for s in self.joint_screws(j, leg, self.platform, platform_point, platform_direction)]

    def leg_direction(self, leg, platform_point=None):
        base = self.vector(leg.base_anchor, f"leg {leg.name!r}.base_anchor")
        if platform_point is None:
            top = self.platform.point(self.vector(leg.platform_anchor, f"leg {leg.name!r}.platform_anchor"))
        else:
            top = platform_point(leg.platform_anchor)
        return tuple(a - b for a, b in zip(top, base))

    def joint_screws(self, joint, leg, platform, platform_point=None, platform_direction=None):
        where = f"leg {leg.name!r} joint {joint.name!r}" if leg is not None else f"joint {joint.name!r}"
        zero = 0 * self.one

        def to_world_point(p):
            if joint.frame == "base":
                return self.vector(p, where)
            if platform_point is not None:
                return platform_point(p)
            return platform.point(self.vector(p, where))

        def to_world_direction(a):
            if a is LEG:
                if leg is None:
                    raise MechanismError(f"{where}: an axis along the leg needs a leg")
                return self.leg_direction(leg, platform_point)
            if isinstance(a, Cross):
                return _cross(to_world_direction(a.first), to_world_direction(a.second))
            if joint.frame == "base":
                return self.vector(a, where)
            if platform_direction is not None:
                return platform_direction(a)
            return platform.direction(self.vector(a, where))

        def revolute(axis, p):
            u = to_world_direction(axis)
            return u + _cross(p, u)

        if joint.kind == "R":
            return [ElementaryScrew(joint.name, joint.name, joint.role, revolute(joint.axis, to_world_point(joint.point)))]
        if joint.kind == "P":
            u = to_world_direction(joint.axis)
            return [ElementaryScrew(joint.name, joint.name, joint.role, (zero, zero, zero) + tuple(u))]
        p = to_world_point(joint.point)
        if joint.kind == "U":
            return [
                ElementaryScrew(f"{joint.name}.{k + 1}", joint.name, joint.role, revolute(a, p))
                for k, a in enumerate(joint.axes)
            ]
        # S: three revolutes through the centre along the base axes
        axes = ((1, 0, 0), (0, 1, 0), (0, 0, 1))
        out = []
        for k, a in enumerate(axes):
            u = self.vector(a, where)
            out.append(ElementaryScrew(f"{joint.name}.{k + 1}", joint.name, joint.role, u + _cross(p, u)))
        return out
