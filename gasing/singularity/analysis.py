"""The public result of a derivation: :func:`analyze` and :class:`Analysis`.

>>> import gasing
>>> an = gasing.analyze(gasing.models.four_bar())
>>> an.variables
(theta1, theta2)
>>> an.condition
-a*sin(theta2) + d*sin(theta1)*cos(theta2) + d*sin(theta2)*cos(theta1)
>>> [(f.kind, f.expr) for f in an.factors][:2]
[('constant', -1), ('design', b)]
"""

from __future__ import annotations

import contextlib
import functools
from collections.abc import Mapping

import numpy as np
import sympy as sp

from .. import tolerances, values
from ..errors import (
    ArgumentTypeError,
    ConfigurationError,
    DummyInSpanError,
    MechanismError,
    NoSingleConditionError,
    UnknownNameError,
)
from ..export.escape import shorten
from ..mechanism.model import Mechanism
from .derive import derive
from .factors import factorise, normalise
from .numeric import Evaluator, relative_rank_gap
from .twist import SINGULAR_TOL, constraint_gap, leg_singularities, twist_at, wrench_matrix

__all__ = ["analyze", "Analysis"]


def analyze(mechanism: Mechanism, numeric: bool = False) -> Analysis:
    """Derive the closed-form singularity conditions of a mechanism.

    Parameters
    ----------
    mechanism : gasing.mechanism.Mechanism
    numeric : bool
        Substitute the default parameter values before deriving (faster, smaller).

    Raises
    ------
    ArgumentTypeError
        (a ``TypeError``) if ``mechanism`` is not a :class:`~gasing.mechanism.Mechanism`:
        a bundled one is ``gasing.models.bundled(name)``, a spec file's
        ``gasing.read_spec(path).mechanism``.
    """
    if not isinstance(mechanism, Mechanism):
        if isinstance(mechanism, str):
            name = repr(mechanism) if len(mechanism) <= 40 else "name"
            hint = f"; for a bundled mechanism use gasing.models.bundled({name}), for a spec file gasing.read_spec(path).mechanism"
        elif hasattr(mechanism, "mechanism") and isinstance(mechanism.mechanism, Mechanism):
            hint = "; a spec's mechanism is spec.mechanism"
        else:
            hint = "; see gasing.models.bundled(name) or gasing.read_spec(path)"
        raise ArgumentTypeError(f"analyze: expected a gasing.Mechanism, got {_kind(mechanism)}{hint}")
    if not isinstance(numeric, (bool, np.bool_)):
        raise ArgumentTypeError(f"analyze: numeric must be True or False, got {_kind(numeric)}")
    for what, names in (("variable", [v.name for v in mechanism.variables]),
                        ("parameter", [p.name for p in mechanism.parameters])):
        for n in names:
            if not n.isidentifier():
                raise MechanismError(
                    f"mechanism {shorten(repr(mechanism.name))}: {what} name {shorten(repr(n))} is not a name "
                    "(letters, digits and _, not starting with a digit)"
                )
    _check_magnitudes(mechanism)
    return Analysis(derive(mechanism, numeric=bool(numeric)), numeric=bool(numeric))


def _check_magnitudes(mechanism):
    """Parameter defaults and the numbers in the geometry within :data:`gasing.values.GEOMETRY_LIMIT`:
    beyond it the double-precision checks of the derivation (independent screws) and of a
    configuration cannot be trusted, and would give a wrong diagnosis instead of an error."""
    where = f"mechanism {shorten(repr(mechanism.name))}"
    for p, v in mechanism.parameters.items():
        try:
            values.number(sp.sympify(v), f"parameter {p.name}", values.GEOMETRY_LIMIT)
        except (ConfigurationError, ArgumentTypeError) as e:
            raise MechanismError(f"{where}: {e}") from None
    for expr in mechanism.expressions():
        for n in sp.sympify(expr).atoms(sp.Number):
            if not n.is_finite or abs(n) > values.GEOMETRY_LIMIT:
                raise MechanismError(
                    f"{where}: the number {shorten(sp.sstr(n), 40)} in the geometry is out of range; numbers are "
                    f"finite with magnitude at most {values.GEOMETRY_LIMIT:g} (scale the mechanism)"
                )


def _kind(value):
    """How an unexpected argument is named in a message: short, its type and value."""
    if value is None or isinstance(value, (bool, int, float)):
        return repr(value)
    if isinstance(value, str):
        return f"the string {shorten(repr(value))}"
    return f"a {type(value).__name__}"


@contextlib.contextmanager
def _numerics(where):
    """Floating-point trouble (overflow, invalid values, a failed SVD) as one clear
    ConfigurationError instead of numpy warnings and a wrong answer."""
    try:
        with np.errstate(over="raise", invalid="raise", divide="raise"):
            yield
    except (FloatingPointError, np.linalg.LinAlgError) as e:
        raise ConfigurationError(
            f"{where}: the numeric evaluation failed ({e}); the values are too large for double precision"
        ) from None


class Analysis:
    """Closed-form singularity conditions of one mechanism (Eqs. 15-27).

    Attributes
    ----------
    variables : tuple of sympy.Symbol
        Configuration variables, in the mechanism's order.
    parameters : dict
        Design parameter symbol -> default value.
    condition : sympy.Expr
        The essential singularity polynomial: constant, design and leg-singularity
        factors removed; in sin/cos of single variables and the prismatic variables,
        with no cos squared.
    factors : tuple of Factor
        Every factor of the reduced condition, with what it means.
    reduced : sympy.Expr
        The reduced condition itself (the wedge of the legs' blades of non-freedom, Eqs. 21/27).
    constraint : list of sympy.Expr
        Expressions vanishing together exactly at constraint singularities (Eq. 22).
    constraint_factors : list of (sympy.Expr, str)
        Where a leg's own constraint wrenches degenerate.
    closures : list of (str, sympy.Expr)
        Loop-closure equations ``expr = 0``.
    """

    def __init__(self, derivation, numeric=False):
        self._d = derivation
        self.numeric = numeric
        self.mechanism = derivation.mechanism
        ring = derivation.ring
        self.variables = tuple(v.symbol for v in self.mechanism.variables)
        self.parameters = dict(self.mechanism.parameters)
        self._evaluator = Evaluator(derivation)
        self.redundancy = derivation.redundancy
        if derivation.reduced:
            self.factors, essential = factorise(derivation, self._evaluator)
            product = ring.one
            for f, m in essential:
                product = product * f**m
            self._condition = ring.reduce(product) if essential else ring.one
            self._conditions = [self._condition]
        else:  # redundant actuation: no single polynomial, the minors vanish together
            self.factors = ()
            self._condition = None
            self._conditions = list(derivation.conditions)
        self.closures = [(label, ring.to_expr(c)) for label, c in derivation.closures]

    @functools.cached_property
    def condition(self):
        """The essential singularity polynomial (see the class docstring).

        Raises :class:`~gasing.errors.NoSingleConditionError` for a redundantly actuated
        mechanism whose singular set is no hypersurface: use :attr:`conditions`.
        """
        if self._condition is None:
            raise NoSingleConditionError(
                f"mechanism {self.name!r}: redundant {self.redundancy} — no single polynomial vanishes "
                f"exactly at the singularities; they are where all {len(self._conditions)} polynomials of "
                "Analysis.conditions vanish together"
            )
        return self._d.ring.to_expr(self._condition)

    @property
    def condition_element(self):
        """The essential condition as an element of the derivation's ring (what the solver
        works on), or ``None`` for redundant actuation without a single polynomial."""
        return self._condition

    @property
    def evaluator(self):
        """The numeric evaluator (:class:`~gasing.singularity.numeric.Evaluator`) of the derivation."""
        return self._evaluator

    @functools.cached_property
    def conditions(self):
        """The polynomials that vanish together exactly at the singularities: ``[condition]``,
        or, for redundant actuation without a single polynomial, the maximal minors of the
        legs' stacked wrenches (DESIGN §7). See :attr:`redundancy`: ``"none"``,
        ``"constraint"`` or ``"actuation"``."""
        if self._condition is not None:
            return [self.condition]
        return [self._d.ring.to_expr(c) for c in self._conditions]

    @functools.cached_property
    def reduced(self):
        """The reduced condition itself (Eqs. 21/27), all factors, expanded."""
        return self._d.ring.to_expr(self._d.reduced)

    @functools.cached_property
    def _constraint(self):
        """The constraint polynomials (ring elements), primitive, without repeats, sorted."""
        ring = self._d.ring
        constraint, seen = [], set()
        for c in self._d.constraint:
            if not c:
                continue
            c = normalise(ring, c)
            if c in seen:
                continue
            seen.add(c)
            constraint.append(c)
        constraint.sort(key=lambda c: (len(c), str(c)))
        return constraint

    @functools.cached_property
    def constraint(self):
        """Expressions vanishing together exactly at constraint singularities (Eq. 22).

        The coefficients of the wedge of the legs' primitive constraint wrenches; where a
        factor of :attr:`constraint_factors` vanishes, a leg's own constraint wrenches
        degenerate instead.
        """
        return [self._d.ring.to_expr(c) for c in self._constraint]

    @functools.cached_property
    def leg_factors(self):
        """Every leg's own singularities: the ``Factor(kind="leg")`` of :attr:`factors`, one
        for each factor of a leg's passive-blade content (split off every leg alike, e.g. a
        U joint whose axes turn coplanar with its leg, or two axes of a leg aligning)."""
        return tuple(f for f in self.factors if f.kind == "leg")

    @functools.cached_property
    def constraint_factors(self):
        """Factors split off the legs' constraint wrenches: ``(expr, leg)`` — where one
        vanishes that leg's constraint wrench system degenerates (a leg singularity)."""
        ring = self._d.ring
        out = []
        for j, h in sorted(self._d.constraint_contents.items()):
            if h.is_ground:
                continue
            out.append((ring.to_expr(normalise(ring, h)), self._d.legs[j].name))
        return out

    # -- descriptions ------------------------------------------------------------
    @property
    def name(self):
        return self.mechanism.name

    @functools.cached_property
    def dummy_scalar(self):
        """The scalar relating Eq. (15) to the reduced condition: Π σ_j det(S^j)^(a_j-1) Π g_j.

        It depends on the dummy screws (a *spurious* factor); another dummy choice changes
        only this scalar. See :mod:`gasing.singularity.verify`.
        """
        from .verify import spurious_scalar

        return spurious_scalar(self)

    @property
    def free_parameters(self):
        """Parameters left symbolic in the closed form (none when ``numeric``)."""
        return tuple(self._d.ring.parameters)

    @property
    def dimension(self):
        return self._d.dimension

    @property
    def derivation(self):
        """The engine's internal record (ring form), for export and verification."""
        return self._d

    def symbol(self, name):
        """The sympy symbol of a variable or parameter by name (raises
        :class:`~gasing.errors.UnknownNameError`, a ``KeyError``, listing the names)."""
        for s in self.variables + tuple(self.parameters):
            if s.name == name:
                return s
        raise UnknownNameError(f"{self.name}: unknown name {shorten(repr(name))}; {self._known_names()}")

    def _known_names(self):
        out = "variables are " + ", ".join(v.name for v in self.variables)
        if self.parameters:
            out += "; parameters are " + ", ".join(p.name for p in self.parameters)
        return out

    def terms(self, which="condition"):
        """Number of terms of the expanded polynomial."""
        p = {"condition": self._condition, "reduced": self._d.reduced}[which]
        if p is None:
            return sum(len(c) for c in self._conditions)
        return len(p)

    def __repr__(self):
        return (
            f"<Analysis of {self.name}: condition with {self.terms()} terms in "
            f"{', '.join(v.name for v in self.variables)}; {len(self.factors)} factors>"
        )

    def latex(self):
        """The factored condition, the essential polynomial and the constraint conditions in LaTeX."""
        from ..export.latex import analysis_latex

        return analysis_latex(self)

    def _repr_latex_(self):
        return "$" + sp.latex(sp.Eq(self.condition, 0)) + "$"

    def _repr_html_(self):
        from ..export.display import analysis_html

        return analysis_html(self)

    # -- numeric -----------------------------------------------------------------
    def lambdify(self, which="condition"):
        """A numpy-vectorised function ``f(*variables, **parameters)``, defaults filled in.

        ``which`` is ``"condition"``, ``"reduced"`` or ``"constraint"`` (returns an array
        stacked along the first axis) or ``"closure"``.
        """
        exprs = self._expressions(which)
        free = self.free_parameters
        args = list(self.variables) + list(free)
        fn = sp.lambdify(args, exprs, "numpy", cse=True)
        defaults = {p.name: float(self.parameters[p]) for p in free}
        names = [v.name for v in self.variables]
        stacked = which in ("constraint", "closure", "conditions")

        substituted = {p.name for p in self.parameters} - set(defaults)

        def f(*values, **params):
            if len(values) != len(names):
                raise ArgumentTypeError(
                    f"{f.__name__}: expected {len(names)} configuration values ({', '.join(names)}), got {len(values)}"
                )
            unknown = set(params) - set(defaults)
            if unknown:
                fixed = sorted(unknown & substituted)
                hint = f" ({', '.join(fixed)} substituted by numeric=True)" if fixed else ""
                raise ArgumentTypeError(
                    f"{f.__name__}: unknown parameter(s) {shorten(', '.join(sorted(unknown)))}{hint}; "
                    f"free: {', '.join(defaults) or 'none'}"
                )
            p = {**defaults, **params}
            out = fn(*values, *(p[q.name] for q in free))
            if stacked:
                return np.stack(np.broadcast_arrays(*[np.asarray(o, dtype=float) for o in out]))
            return np.asarray(out, dtype=float) + 0.0 * np.asarray(values[0] if values else 0.0, dtype=float)

        f.__name__ = f"{self.name}_{which}"
        f.__doc__ = f"{which} of {self.name}: f({', '.join(names)}, **parameters)"
        return f

    def _expressions(self, which):
        if which == "condition":
            return self.condition
        if which == "reduced":
            return self.reduced
        if which == "constraint":
            return list(self.constraint)
        if which == "conditions":
            return list(self.conditions)
        if which == "closure":
            return [c for _, c in self.closures]
        raise ConfigurationError(
            f"which must be 'condition', 'conditions', 'reduced', 'constraint' or 'closure', got {shorten(repr(which))}"
        )

    def _config(self, config):
        """``{symbol: float}`` from a configuration ``{name or symbol: value}``; values are
        numbers or strings of the safe expression language (``"pi/4"``), finite and at most
        :data:`gasing.values.VALUE_LIMIT` in magnitude."""
        if not isinstance(config, Mapping):
            raise ArgumentTypeError(
                f"configuration: expected a dict {{name: value}} of {', '.join(v.name for v in self.variables)}, "
                f"got {_kind(config)}"
            )
        out = {}
        names = {v.name: v for v in self.variables}
        for k, v in config.items():
            if not isinstance(k, (str, sp.Symbol)):
                raise ArgumentTypeError(f"configuration: a name is a string or a sympy Symbol, got {_kind(k)}")
            key = k.name if isinstance(k, sp.Symbol) else k
            if key in names:
                out[names[key]] = values.number(v, f"configuration {key}")
            elif key in {p.name for p in self.parameters}:
                if self.numeric:
                    raise ConfigurationError(f"configuration: parameter {key} was fixed by numeric=True")
                out[self.symbol(key)] = values.number(v, f"configuration {key}")
            else:
                raise UnknownNameError(f"configuration: unknown name {shorten(repr(key))}; {self._known_names()}")
        missing = [n for n in names if names[n] not in out]
        if missing:
            raise ConfigurationError(f"configuration: no value for {', '.join(missing)}")
        return out

    def _fixed(self, fixed, what):
        """Fixed values for solve/assemble: numbers or expression strings, checked like a
        configuration's (names are checked by the solver)."""
        if fixed is None:
            return None
        if not isinstance(fixed, Mapping):
            raise ArgumentTypeError(f"{what}: expected a dict {{name: value}}, got {_kind(fixed)}")
        return {k: values.number(v, f"{what} {k.name if isinstance(k, sp.Symbol) else k}") for k, v in fixed.items()}

    def _config_text(self, config):
        return ", ".join(f"{k.name}={v:.6g}" for k, v in config.items())

    def _check_closure(self, config, tol=tolerances.CLOSURE):
        if not self.closures:
            return
        vals = self._evaluator.generator_values(config)
        for label, c in self._d.closures:
            r = float(self._evaluator.function(("closure", label), c)(*vals))
            scale = max(1.0, sum(abs(float(x)) for x in c.coeffs()) )
            if abs(r) > tol * scale:
                raise ConfigurationError(
                    f"configuration {self._config_text(config)} violates the closure {label!r} (residual {r:.3g})"
                )

    def evaluate(self, config):
        """The state of the mechanism at a configuration, numerically (SVD).

        Returns a dict: ``singular`` (bool), ``condition`` (the closed form's value),
        ``normalized`` (relative smallest singular value of the legs' dual spaces, in
        [0, 1]: scale-aware), ``constraint`` (values of :attr:`constraint`),
        ``constraint_singular`` (bool: the legs' constraint wrenches are dependent),
        ``leg_singular`` (list of ``(leg, joints)`` whose own screws are dependent — a leg
        singularity, where the mechanism is singular too).
        """
        cfg = self._config(config)
        with _numerics(f"configuration {self._config_text(cfg)}"):
            self._check_closure(cfg)
            vals = self._evaluator.generator_values(cfg)
            conds = [
                float(self._evaluator.function(("conditions", i), c)(*vals)) for i, c in enumerate(self._conditions)
            ]
            cond = conds[0] if self._condition is not None else None
            screws = self._evaluator.screws(cfg)
            legs = leg_singularities(self._d, screws)
            gap = relative_rank_gap(wrench_matrix(self._d, screws))
            cgap = constraint_gap(self._d, screws)
            constraint = [
                float(self._evaluator.function(("constraint", i), c)(*vals)) for i, c in enumerate(self._constraint)
            ]
        return {
            "singular": gap <= SINGULAR_TOL or bool(legs),
            "condition": cond,
            "conditions": conds,
            "normalized": gap,
            "constraint": constraint,
            "constraint_singular": cgap is not None and cgap <= SINGULAR_TOL,
            "leg_singular": legs,
        }

    def is_singular(self, config, tol=SINGULAR_TOL):
        """Whether a configuration is singular (numeric rank of the legs' dual spaces);
        ``tol`` is the relative singular-value tolerance, in (0, 1)."""
        tol = values.tolerance(tol)
        return self.evaluate(config)["normalized"] <= tol

    def uncontrollable_twist(self, config, tol=SINGULAR_TOL):
        """The platform twist that runs away uncontrolled at a singular configuration.

        Returns a :class:`~gasing.singularity.twist.Twist`; raises
        :class:`~gasing.errors.NotSingularError` at a regular configuration.
        """
        tol = values.tolerance(tol)
        cfg = self._config(config)
        with _numerics(f"configuration {self._config_text(cfg)}"):
            self._check_closure(cfg)
            screws = self._evaluator.screws(cfg)
            return twist_at(self._d, screws, self._config_text(cfg), tol=tol)

    def assemble(self, fixed):
        """Configurations satisfying the loop closures with the given variables fixed
        (regular or not): for the four-bar, ``assemble({"theta1": 0.5})`` gives both
        assembly modes. See :func:`~gasing.singularity.solve.assemble`."""
        from .solve import assemble

        return assemble(self, self._fixed(fixed, "assemble"))

    def solve(self, variable, fixed=None):
        """Singular configurations along one variable, the others fixed (see :func:`~gasing.singularity.solve.solve`)."""
        from .solve import solve

        return solve(self, variable, self._fixed(fixed, "solve: fixed"))

    def solve_exact(self, variable):
        """Closed-form singular values of a length variable: ``(roots, leading)`` (see
        :func:`~gasing.singularity.solve.solve_exact`)."""
        from .solve import solve_exact

        return solve_exact(self, variable)

    def screws_at(self, config):
        """Numeric joint screws of every leg at a configuration: ``{leg: {joint: 6-vector}}``."""
        from .twist import embed

        cfg = self._config(config)
        out = {}
        with _numerics(f"configuration {self._config_text(cfg)}"):
            screws = self._evaluator.screws(cfg)
        for leg, s in zip(self._d.legs, screws):
            out[leg.name] = {n: embed(row, self.dimension) for n, row in zip(leg.names, s)}
        return out

    # -- per leg (Eqs. 12-14, 18, 26) ---------------------------------------------
    def _leg(self, leg):
        for j, sys_ in enumerate(self._d.legs):
            if sys_.name == str(leg):
                return j, sys_
        raise UnknownNameError(f"no leg {shorten(repr(leg))}; legs: {', '.join(s.name for s in self._d.legs)}")

    def _g6(self, v):
        """A twist-space vector as its 6 G6 coefficients (planar ones embedded in e3, e4, e5)."""
        from ..algebra import exterior

        ring = self._d.ring
        return exterior.embed([ring.to_expr(x) for x in v], self.dimension)

    def joint_names(self, leg):
        """Names of a leg's elementary screws, in order (dummies last)."""
        return list(self._leg(leg)[1].names)

    def duals(self, leg):
        """The paper's duals ``D_k = (∧_{i≠k} S_i) I6^{-1}`` (Eqs. 12-13) of a leg's active and
        dummy joints, ``{joint: 6 sympy coefficients}``. For a planar mechanism these are the
        6-D duals with e126 appended (Eq. 16), which coincide with the planar computation."""
        from ..algebra import exterior

        _, leg_ = self._leg(leg)
        ring = self._d.ring
        out = {}
        for k in leg_.actuated:
            out[leg_.names[k]] = self._g6([ring.reduce(x) for x in exterior.joint_dual(leg_.screws, k, ring.zero)])
        return out

    def blade_of_nonfreedom(self, leg):
        """``(scalar, blade)`` with ``∧ D_k = scalar · (∧ passive S_i) I6^{-1}`` (Eqs. 18, 26).

        ``scalar`` is σ det(S)^(a-1) (Jacobi); ``blade`` maps 1-based G6 index tuples to the
        coefficients of ``(∧ passive) I6^{-1}``.
        """
        from ..algebra import exterior
        from .legs import jacobi_sign

        _, leg_ = self._leg(leg)
        ring = self._d.ring
        n = self.dimension
        a = len(leg_.actuated)
        det = ring.reduce(exterior.det([list(s) for s in leg_.screws], ring.zero))
        scalar = ring.to_expr(ring.reduce(jacobi_sign(n, leg_.actuated) * det ** (a - 1)))
        blade = exterior.complement(exterior.wedge_vectors(leg_.passive, ring.zero), n)
        shift = 0 if n == 6 else 2  # planar: V = span(e3, e4, e5)
        out = {tuple(i + 1 + shift for i in k): ring.to_expr(ring.reduce(v)) for k, v in blade.items() if v}
        return scalar, out

    def wrenches_of_constraint(self, leg):
        """The wrenches ``C = D~`` (polars) of a leg's dummy joints (Eq. 14), ``{joint: (f; m_O)}``."""
        _, leg_ = self._leg(leg)
        duals = self.duals(leg)
        return {n: d[3:] + d[:3] for n, d in duals.items() if leg_.roles[leg_.names.index(n)] == "dummy"}

    def joint_rates(self, config, twist):
        """Joint rates of every leg for a platform twist at a configuration (Eq. 14).

        ``twist`` is a :class:`~gasing.singularity.twist.Twist` (what
        :meth:`uncontrollable_twist` returns) or 6 numbers (ω; v_O). Returns
        ``{leg: {joint: rate}}``; dummy joints get zero rate exactly when the twist is one
        the mechanism can make.

        Where a leg's dummy screws fall in the span of its joint screws (``D_k · S_k = 0``:
        the leg completed with dummies is degenerate though its real joints are not, so
        :meth:`evaluate` reports no leg singularity — Fig. 4a is such a configuration), a
        twist the leg can make gets the unique rates of its real joints and zero dummy
        rates; any other twist raises :class:`~gasing.errors.DummyInSpanError` (a
        ``ZeroDivisionError``): its rates are not defined for this choice of dummies.
        Where the leg's real joints are themselves dependent (a leg singularity, as
        ``evaluate()["leg_singular"]`` reports) :class:`~gasing.errors.DegenerateLegError`
        is raised.
        """
        from .legs import joint_rates as rates
        from .twist import check_legs

        cfg = self._config(config)
        twist = self._twist(twist)
        if self.dimension == 3:
            if np.any(np.abs(twist[[0, 1, 5]]) > tolerances.ROUNDOFF * max(1.0, np.abs(twist).max())):
                raise ConfigurationError("joint_rates: a planar twist has ω_x = ω_y = v_z = 0")
            twist = twist[[2, 3, 4]]
        text = self._config_text(cfg)
        out = {}
        with _numerics(f"configuration {text}"):
            screws = self._evaluator.screws(cfg)
            check_legs(self._d, screws, text)
            for leg_, s in zip(self._d.legs, screws):
                if relative_rank_gap(s) > SINGULAR_TOL:
                    leg_rates = [float(r) for r in rates([list(r) for r in s], list(twist))]
                else:
                    leg_rates = self._rates_dummy_in_span(leg_, s, twist, text)
                out[leg_.name] = dict(zip(leg_.names, leg_rates))
        return out

    def _twist(self, twist):
        from .twist import Twist

        if isinstance(twist, Twist):
            twist = twist.screw
        if twist is None or isinstance(twist, (str, bytes, dict)):
            raise ArgumentTypeError(f"joint_rates: the twist is a Twist or 6 numbers (ω; v_O), got {_kind(twist)}")
        try:
            t = np.asarray(twist, dtype=float)
        except (TypeError, ValueError):
            raise ArgumentTypeError(
                f"joint_rates: the twist is a Twist or 6 numbers (ω; v_O), got {_kind(twist)}"
            ) from None
        if t.shape != (6,):
            raise ConfigurationError(f"joint_rates: the twist needs 6 components (ω; v_O), got shape {t.shape}")
        if not np.all(np.isfinite(t)) or np.abs(t).max() > values.VALUE_LIMIT:
            raise ConfigurationError(
                f"joint_rates: the twist's components must be finite, magnitude at most {values.VALUE_LIMIT:g}"
            )
        return t

    @staticmethod
    def _rates_dummy_in_span(leg, s, twist, text):
        """Rates where the completed leg is degenerate but its real screws are not: the
        twist must be one the real joints make (unique rates), the dummies rest."""
        real = leg.indices("active", "passive")
        coeffs, *_ = np.linalg.lstsq(s[real].T, twist, rcond=None)
        residual = np.linalg.norm(s[real].T @ coeffs - twist)
        if residual > SINGULAR_TOL * max(np.linalg.norm(twist), tolerances.TINY) and np.linalg.norm(twist) > 0:
            dummies = [leg.names[i] for i in leg.indices("dummy")]
            raise DummyInSpanError(
                f"joint_rates: at {text} the dummy joint(s) {', '.join(dummies)} of leg {leg.name!r} lie in the "
                "span of its joint screws (D_k · S_k = 0) and the twist is not one the leg can make: its "
                "joint rates are not defined for these dummy screws",
                leg=leg.name,
            )
        out = [0.0] * len(leg.names)
        for i, c in zip(real, coeffs):
            out[i] = float(c) + 0.0
        return out

    @functools.cached_property
    def essential_factors(self):
        """The essential factors alone (those :attr:`condition` is the product of)."""
        return tuple(f for f in self.factors if f.kind == "essential")

    # -- regional answers (gasing.regions) -----------------------------------------
    def certify(self, box, depth=12, kinds=("essential",), limits=None, **options):
        """Certified singularity-free, singular and undecided sub-boxes of a box
        (see :func:`gasing.regions.certify.certify`)."""
        from ..regions.certify import certify

        return certify(self, box, depth=depth, kinds=kinds, limits=limits, **options)

    def check_path(self, waypoints, **options):
        """Every crossing and touch of the singularity along a path, rigorously
        (see :func:`gasing.regions.path.check_path`)."""
        from ..regions.path import check_path

        return check_path(self, waypoints, **options)

    def scan(self, parameters, over, samples=100_000, eps=1e-3, certify=False, scheduler=None, **options):
        """The sampled distance to singularity of every design on a parameter grid
        (see :func:`gasing.regions.scan.scan`)."""
        from ..regions.scan import scan

        return scan(self, parameters, over, samples=samples, eps=eps, certify=certify, scheduler=scheduler, **options)
