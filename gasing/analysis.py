"""The public result of a derivation: :func:`analyze` and :class:`Analysis`, a façade.

Each member of :class:`Analysis` delegates to one part with one job, in
:mod:`gasing.singularity`: the derivation (``derive.Derivation``, ring form), the
singularity polynomials and their factors (``conditions.Conditions``, Eqs. 15-27),
configurations checked and evaluated numerically (``diagnosis.Diagnosis``), the solver
(``solve.Solver``) and the legs' view (``legs.Legs``, Eqs. 12-14, 18, 26); documents,
drawings and regional answers go to :mod:`gasing.export` and :mod:`gasing.regions`.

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

import functools
from collections.abc import Callable, Iterable, Mapping
from typing import TYPE_CHECKING, Any

import numpy as np
import sympy as sp

from . import values
from .algebra.ring import Poly
from .algebra.trigpoly import TrigPoly
from .errors import ArchitectureSingularError, GasingError, MechanismError
from .mechanism.model import Mechanism
from .regions import DEFAULT_DEPTH, SCAN_EPS, SCAN_SAMPLES
from .singularity.conditions import Conditions
from .singularity.derive import Derivation, derive
from .singularity.diagnosis import Diagnosis
from .singularity.factors import Factor
from .singularity.legs import Legs
from .singularity.numeric import Evaluator
from .singularity.solve import Roots, Solver
from .singularity.twist import Twist
from .text import one_line
from .tolerances import SINGULAR_TOL

if TYPE_CHECKING:
    from .regions.clearance import Clearance
    from .regions.optimise import Optimisation
    from .regions.path import PathCheck
    from .regions.plan import PlannedPath
    from .regions.report import Certification
    from .regions.scan import Scan
    from .singularity.architecture import Verdict

# Documents, drawings and regional answers are imported where they are asked for (downward,
# as the layers allow): deriving a condition, the common case, loads none of them.

__all__ = ["analyze", "Analysis"]


def analyze(mechanism: Mechanism, numeric: bool = False) -> Analysis:
    """Derive the closed-form singularity conditions of a mechanism; ``numeric`` substitutes
    the default parameter values first (faster, smaller). Raises
    :class:`~gasing.errors.ArgumentTypeError` (a ``TypeError``) if ``mechanism`` is not a
    :class:`~gasing.mechanism.Mechanism`: a bundled one is ``gasing.models.bundled(name)``, a
    spec file's ``gasing.read_spec(path).mechanism``."""
    values.check_mechanism(mechanism, numeric)
    try:
        derivation = derive(mechanism, numeric=bool(numeric))
    except MechanismError as err:
        # the engine's "vanishes identically" / "the legs leave N degrees of freedom": a verdict
        # when the numeric one at assembled configurations agrees that this is the architecture
        raise _architecture_error(mechanism, err) from None
    return Analysis(derivation, numeric=bool(numeric))


#: How the engine words a mechanism singular everywhere (singularity/derive.py, redundancy.py).
_ARCHITECTURE_PHRASES = ("vanishes identically", "singular everywhere", "singular in every configuration",
                         "the legs leave", "active joints", "every maximal minor")


def _architecture_error(mechanism: Mechanism, err: MechanismError) -> MechanismError:
    """``err`` as an :class:`~gasing.errors.ArchitectureSingularError` when the mechanism is
    architecturally singular (:func:`gasing.singularity.architecture.generic_verdict`), else ``err`` itself."""
    from .singularity.architecture import generic_verdict

    if isinstance(err, ArchitectureSingularError):
        return err
    if not any(phrase in str(err) for phrase in _ARCHITECTURE_PHRASES):
        return err  # a modelling error (a dependent leg, too many joints): as the engine said it
    try:
        verdict = generic_verdict(mechanism, seed=mechanism.name)
    except GasingError:
        return err
    if not verdict.architecture_singular:
        return err
    return ArchitectureSingularError(f"mechanism {mechanism.name!r}: {verdict.summary()} (the engine: {err})", verdict)


class Analysis:
    """Closed-form singularity conditions of one mechanism (Eqs. 15-27).

    ``variables`` (the configuration's symbols, in the mechanism's order), ``parameters``
    (design parameter symbol -> default), ``factors`` (every factor of the reduced condition,
    with what it means) and ``closures`` (``(label, expr)``: loop closures ``expr = 0``) are
    attributes; :attr:`condition` is the essential polynomial — constant, design and leg
    factors removed, in sin/cos of single angles and the lengths, no cos squared.
    """

    def __init__(self, derivation: Derivation, numeric: bool = False):
        self.derivation = derivation  # the engine's record (ring form), for export and verification
        self.numeric = numeric
        self.mechanism: Mechanism = derivation.mechanism
        self.evaluator = Evaluator(derivation)  # the numeric evaluator of the derivation's ring elements
        self.report = Conditions(derivation, self.evaluator)
        self.diagnosis = Diagnosis(derivation, self.evaluator, self.report, numeric)
        self.solver = Solver(derivation, self.report, self.diagnosis)
        self.legs = Legs(derivation, self.diagnosis)
        self.variables: tuple[sp.Symbol, ...] = self.diagnosis.variables
        self.parameters: dict[sp.Symbol, sp.Expr] = dict(self.mechanism.parameters)
        self.redundancy: str = derivation.redundancy
        self.factors: tuple[Factor, ...] = self.report.factors
        self.closures: list[tuple[str, sp.Expr]] = self.report.closures

    def __reduce__(self) -> tuple[Any, ...]:
        # copy, deepcopy and pickle: the mechanism, derived again (deterministic) on the other
        # side — the ring's python-flint context cannot be pickled
        return (analyze, (self.mechanism, self.numeric))

    # -- the architecture verdict (singularity.architecture) ----------------------------------------
    @functools.cached_property
    def verdict(self) -> Verdict:
        """The architecture verdict at random assembled configurations (:func:`gasing.singularity.architecture.generic_verdict`)."""
        from .singularity.architecture import generic_verdict

        return generic_verdict(self.mechanism, seed=self.mechanism.name)

    @property
    def architecture_singular(self) -> bool:
        """Whether the mechanism is singular in every configuration it can be assembled in."""
        return self.verdict.architecture_singular

    @property
    def generic_rank_loss(self) -> int:
        """How many independent platform twists the drives leave uncontrolled in a generic
        assembled configuration (0 for a mechanism that is not architecturally singular)."""
        return self.verdict.generic_rank_loss

    @property
    def architecture_modes(self) -> tuple[Any, ...]:
        """The assembly modes the verdict's assemblies fall in, the regular-most first: each a
        :class:`~gasing.singularity.architecture.Mode` ``(generic_rank_loss, platform_rank_loss,
        mobility_ok, assemblies)``; more than one when the ranks depend on the assembly mode."""
        return self.verdict.modes

    # -- the conditions (Conditions) -------------------------------------------------
    @functools.cached_property
    def condition(self) -> sp.Expr:
        """The essential singularity polynomial; raises :class:`~gasing.errors.NoSingleConditionError`
        for redundant actuation without one (use :attr:`conditions`)."""
        return self.report.condition

    @property
    def condition_element(self) -> Poly | None:
        """The essential condition as a ring element (``None`` for redundant actuation)."""
        return self.report.element

    @functools.cached_property
    def conditions(self) -> list[sp.Expr]:
        """The polynomials vanishing together exactly at the singularities: ``[condition]``, or the
        maximal minors of the legs' stacked wrenches (:attr:`redundancy` ``"actuation"``, docs/design.md §7)."""
        # [self.condition], not the report's copy: what prints the analysis reads this, and a
        # condition set on the analysis (a cached property) must be what it prints
        return [self.condition] if self.condition_element is not None else self.report.conditions

    @functools.cached_property
    def reduced(self) -> sp.Expr:
        """The reduced condition itself (Eqs. 21/27), all factors, expanded."""
        return self.report.reduced

    @functools.cached_property
    def constraint(self) -> list[sp.Expr]:
        """Expressions vanishing together exactly at constraint singularities (Eq. 22)."""
        return self.report.constraint

    @property
    def constraint_free(self) -> bool:
        """Provably no constraint singularity: no dummy joints, or Eq. (22)'s conditions never vanish together."""
        return self.report.constraint_free

    @property
    def constraint_summary(self) -> str:
        """One line on the constraint singularities: none (and why), or where Eq. (22) vanishes."""
        return self.report.constraint_summary

    @functools.cached_property
    def constraint_factors(self) -> list[tuple[sp.Expr, str]]:
        """``(expr, leg)`` split off the legs' constraint wrenches: that leg degenerates where it vanishes."""
        return self.report.constraint_factors

    @functools.cached_property
    def leg_factors(self) -> tuple[Factor, ...]:
        """Every leg's own singularities: the ``Factor(kind="leg")`` of :attr:`factors`."""
        return self.report.of_kind("leg")

    @functools.cached_property
    def essential_factors(self) -> tuple[Factor, ...]:
        """The essential factors alone (those :attr:`condition` is the product of)."""
        return self.report.of_kind("essential")

    @functools.cached_property
    def dummy_scalar(self) -> sp.Expr:
        """Π σ_j det(S^j)^(a_j-1) Π g_j: Eq. (15) over the reduced condition, a *spurious*,
        dummy-dependent factor (see :mod:`gasing.singularity.verify`)."""
        return self.report.dummy_scalar

    # -- the exact polynomials (TrigPoly; the sympy members above are views of them) -----
    @property
    def condition_poly(self) -> TrigPoly:
        """:attr:`condition` as an exact :class:`~gasing.algebra.trigpoly.TrigPoly`."""
        return self.report.condition_poly

    @property
    def conditions_polys(self) -> list[TrigPoly]:
        """:attr:`conditions` as TrigPolys."""
        return self.report.conditions_polys

    @property
    def reduced_poly(self) -> TrigPoly:
        """:attr:`reduced` as a TrigPoly."""
        return self.report.reduced_poly

    @property
    def squarefree_poly(self) -> TrigPoly:
        """The distinct essential factors' product, each once (the condition's zero set, with
        sign changes where a square only touches zero; certify reads it)."""
        return self.report.squarefree_poly

    @property
    def constraint_polys(self) -> list[TrigPoly]:
        """:attr:`constraint` as TrigPolys."""
        return self.report.constraint_polys

    @property
    def closure_polys(self) -> list[tuple[str, TrigPoly]]:
        """:attr:`closures` as ``(label, TrigPoly)``."""
        return self.report.closure_polys

    def terms(self, which: str = "condition") -> int:
        """Number of terms of the expanded polynomial (``"condition"`` or ``"reduced"``)."""
        return self.report.terms(which)

    # -- descriptions ------------------------------------------------------------------
    @property
    def name(self) -> str:
        return self.mechanism.name

    @property
    def free_parameters(self) -> tuple[sp.Symbol, ...]:
        """Parameters left symbolic in the closed form (none when ``numeric``)."""
        return tuple(self.derivation.ring.parameters)

    @property
    def dimension(self) -> int:
        return self.derivation.dimension

    def symbol(self, name: str) -> sp.Symbol:
        """The sympy symbol of a variable or parameter by name (raises
        :class:`~gasing.errors.UnknownNameError`, a ``KeyError``, listing the names)."""
        return self.diagnosis.symbol(name)

    def __repr__(self) -> str:
        return (f"<Analysis of {one_line(self.name)}: condition with {self.terms()} terms in "
                f"{', '.join(v.name for v in self.variables)}; {len(self.factors)} factors>")

    def latex(self) -> str:
        """The factored condition, the essential polynomial and the constraint conditions in LaTeX."""
        from .export.latex import analysis_latex
        return analysis_latex(self)

    def _repr_latex_(self) -> str:
        return self.report._repr_latex_()

    def _repr_html_(self) -> str:
        from .export.display import analysis_html
        return analysis_html(self)

    def _repr_png_(self) -> bytes | None:
        """A small drawing for Jupyter (None without matplotlib, see :func:`gasing.export.display.drawing_png`)."""
        from .export.display import drawing_png
        return drawing_png(self)

    # -- numeric (Diagnosis) -----------------------------------------------------------
    def lambdify(self, which: str = "condition") -> Callable[..., np.ndarray]:
        """A numpy-vectorised function ``f(*variables, **parameters)``, defaults filled in, of
        ``"condition"``, ``"reduced"``, or (stacked along the first axis) ``"constraint"``,
        ``"conditions"``, ``"closure"``."""
        return self.diagnosis.lambdify(which)

    def evaluate(self, config: Mapping) -> dict[str, Any]:
        """The state at a configuration, numerically (SVD): ``singular``, ``condition``, ``normalized``
        and more (see :meth:`~gasing.singularity.diagnosis.Diagnosis.evaluate`)."""
        return self.diagnosis.evaluate(config)

    def is_singular(self, config: Mapping, tol: float = SINGULAR_TOL) -> bool:
        """Whether a configuration is singular (numeric rank of the legs' dual spaces);
        ``tol`` is the relative singular-value tolerance, in [1e-14, 1)."""
        return self.diagnosis.is_singular(config, tol)

    def uncontrollable_twist(self, config: Mapping, tol: float = SINGULAR_TOL) -> Twist:
        """The platform twist that runs away uncontrolled at a singular configuration;
        raises :class:`~gasing.errors.NotSingularError` at a regular configuration."""
        return self.diagnosis.uncontrollable_twist(config, tol)

    def screws_at(self, config: Mapping, closures: bool = True) -> dict[str, dict[str, np.ndarray]]:
        """Numeric joint screws of every leg, ``{leg: {joint: 6-vector}}``, on the loop closures
        (``closures=False``: at any joint values, each leg an open chain)."""
        return self.diagnosis.screws_at(config, closures)

    # -- where (Solver) ----------------------------------------------------------------
    def assemble(self, fixed: Mapping) -> list[dict[str, float]]:
        """Configurations satisfying the loop closures with the given variables fixed
        (regular or not): for the four-bar, ``assemble({"theta1": 0.5})`` gives both
        assembly modes. See :meth:`~gasing.singularity.solve.Solver.assemble`."""
        return self.solver.assemble(fixed)

    def solve(self, variable: str | sp.Symbol, fixed: Mapping | None = None) -> Roots:
        """Singular configurations along one variable, the others fixed (see
        :meth:`~gasing.singularity.solve.Solver.solve`)."""
        return self.solver.solve(variable, fixed)

    def solve_exact(self, variable: str | sp.Symbol) -> tuple[list[sp.Expr], sp.Expr]:
        """Closed-form singular values of a length variable: ``(roots, leading)`` (see
        :meth:`~gasing.singularity.solve.Solver.solve_exact`)."""
        return self.solver.solve_exact(variable)

    # -- per leg (Legs: Eqs. 12-14, 18, 26) --------------------------------------------
    def joint_names(self, leg: str) -> list[str]:
        """Names of a leg's elementary screws, in order (dummies last)."""
        return self.legs.joint_names(leg)

    def duals(self, leg: str) -> dict[str, tuple[sp.Expr, ...]]:
        """The duals ``D_k`` (Eqs. 12-13) of a leg's active and dummy joints (see :meth:`~gasing.singularity.legs.Legs.duals`)."""
        return self.legs.duals(leg)

    def blade_of_nonfreedom(self, leg: str) -> tuple[sp.Expr, dict[tuple[int, ...], sp.Expr]]:
        """``(scalar, blade)``: ``∧ D_k = scalar · (∧ passive S_i) I6^{-1}`` (Eqs. 18, 26; see
        :meth:`~gasing.singularity.legs.Legs.blade_of_nonfreedom`)."""
        return self.legs.blade_of_nonfreedom(leg)

    def wrenches_of_constraint(self, leg: str) -> dict[str, tuple[sp.Expr, ...]]:
        """The wrenches ``C = D~`` (polars) of a leg's dummy joints (Eq. 14), ``{joint: (f; m_O)}``."""
        return self.legs.wrenches_of_constraint(leg)

    def joint_rates(self, config: Mapping, twist: Twist | Iterable[float]) -> dict[str, dict[str, float]]:
        """Joint rates ``{leg: {joint: rate}}`` for a platform twist (a :class:`Twist` or 6 numbers
        (ω; v_O)) at a configuration (Eq. 14; see :meth:`~gasing.singularity.legs.Legs.joint_rates`)."""
        return self.legs.joint_rates(config, twist)

    # -- regional answers (gasing.regions) ---------------------------------------------
    def certify(self, box: Mapping, depth: int = DEFAULT_DEPTH, kinds: Iterable[str] = ("essential",),
                limits: Mapping | None = None, **options: Any) -> Certification:
        """Certified singularity-free, singular and undecided sub-boxes of a box
        (see :func:`gasing.regions.certify.certify`)."""
        from .regions.certify import certify
        return certify(self, box, depth=depth, kinds=kinds, limits=limits, **options)

    def check_path(self, waypoints: Any, **options: Any) -> PathCheck:
        """Every crossing and touch of the singularity along a path, rigorously
        (see :func:`gasing.regions.path.check_path`)."""
        from .regions.path import check_path
        return check_path(self, waypoints, **options)

    def scan(self, parameters: dict[str, Any], over: dict[str, Any], samples: int = SCAN_SAMPLES, eps: float = SCAN_EPS,
             certify: bool = False, scheduler: Any = None, **options: Any) -> Scan:
        """The sampled distance to singularity of every design on a parameter grid
        (see :func:`gasing.regions.scan.scan`)."""
        from .regions.scan import scan
        return scan(self, parameters, over, samples=samples, eps=eps, certify=certify, scheduler=scheduler,
                         **options)

    def clearance(self, config: Mapping, over: Iterable[str] | None = None, scale: Mapping | None = None,
                  shape: str = "box", **options: Any) -> Clearance:
        """Certified two-sided clearance of a configuration: ``r_in`` proved free, ``r_out`` a
        verified singular witness, gap <= ``tol`` (see :func:`gasing.regions.clearance.clearance`)."""
        from .regions.clearance import clearance
        return clearance(self, config, over=over, scale=scale, shape=shape, **options)

    def closest_singularity(self, config: Mapping, **options: Any) -> Clearance:
        """The closest singular configuration and the certificate that none lies nearer than
        ``(1 - tol)`` of its distance (see :func:`gasing.regions.clearance.closest_singularity`)."""
        from .regions.clearance import closest_singularity
        return closest_singularity(self, config, **options)

    def plan_path(self, start: Mapping, goal: Mapping, box: Mapping, **options: Any) -> PlannedPath:
        """Waypoints from ``start`` to ``goal`` whose whole path inside ``box`` is certified free, or
        why not (see :func:`gasing.regions.plan.plan_path`)."""
        from .regions.plan import plan_path
        return plan_path(self, start, goal, box, **options)

    def optimise(self, parameters: Mapping[str, Any], objective: str = "clearance", **options: Any) -> Optimisation:
        """The design in a box of parameters maximising a certified objective (clearance at home,
        certified free fraction, clearance along a path), with the sampled condition-number rule
        as baseline (see :func:`gasing.regions.optimise.optimise`)."""
        from .regions.optimise import optimise
        return optimise(self, parameters, objective=objective, **options)
