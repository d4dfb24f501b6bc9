"""Every numeric tolerance of the engine, named, with the reason for its value.

The derivation is exact; these numbers only decide questions asked of floating-point
values: is a configuration singular, is a screw dependent, is a root real, is a number
round-off. Relative tolerances are compared with a quantity divided by its natural scale
(σ_min/σ_max, a residual over the size of the coefficients); ``TINY`` guards those
divisions. Change a value here and every place that asks the same question follows.
"""

__all__ = [
    "TINY",
    "ROUNDOFF",
    "SINGULAR_TOL",
    "ACCEPT_GAP",
    "SAME_ROOT",
    "SAME_POINT",
    "DEPENDENT",
    "INDEPENDENT_DUMMY",
    "LEG_DEPENDENT",
    "NULL_SUPPORT",
    "COMPLEMENT_RANK",
    "REDUNDANCY_RANK",
    "REAL_ROOT_IMAG",
    "RESULTANT_ROOT_IMAG",
    "COMMON_ROOT_RESIDUAL",
    "ROOT_AT_PI",
    "NEWTON_CONVERGED",
    "NEWTON_STEP_FLOOR",
    "NEWTON_ACCEPT",
    "TRANSLATION",
    "ZERO_PITCH",
    "CLOSURE",
    "DRAWN_PITCH",
    "PROJECTED",
    "ON_CLOSURE",
    "DRAWN_SAME",
    "HIDDEN_FACTOR",
]

#: Guard for a scale that may be zero (``max(scale, TINY)``): the smallest normal double is
#: ~2e-308, so this never changes a non-zero scale and never divides by zero.
TINY = 1e-300
#: A value below this times its scale is round-off and shown or treated as 0: double
#: precision carries ~1e-16, and a few hundred operations on a screw lose at most ~1e-13.
ROUNDOFF = 1e-12

#: Relative smallest singular value (σ_min/σ_max) below which a configuration counts as
#: singular: the closed form's roots, evaluated in floating point, give ~1e-9 on the
#: reference mechanisms, while regular configurations of the bundled ones stay above 1e-3.
SINGULAR_TOL = 1e-7
#: ``solve()`` keeps a candidate root whose rank gap is at most this: roots of a resultant
#: are less accurate than the closed form itself, so it allows 10x ``SINGULAR_TOL``.
ACCEPT_GAP = max(SINGULAR_TOL, 1e-6)
#: Two roots closer than this in every variable are one (a double root found twice); the
#: polynomial roots are rounded to 12 digits, so 1e-9 is well above their noise.
SAME_ROOT = 1e-9
#: Two Newton solutions closer than this (relative, angles modulo 2π) are one: Newton stops
#: at residual 1e-13 and a simple root is then known to ~1e-7 or better.
SAME_POINT = 1e-6

#: Below this rank gap at random configurations, screws are dependent identically (not
#: only at a singularity): a random regular point stays far above it.
DEPENDENT = 1e-9
#: A dummy screw completes a leg only if it raises the leg's rank gap above this at a random
#: point: a clearly independent choice (1e3 times ``DEPENDENT``).
INDEPENDENT_DUMMY = 1e-6
#: On a sampled point of a factor's zero set (a root found numerically), a leg's joints are
#: dependent below this rank gap: looser than ``SINGULAR_TOL`` by the root's own error.
LEG_DEPENDENT = 1e-8
#: A component of a unit null vector larger than this names a joint that takes part in the
#: dependency; round-off leaves the others near 1e-12.
NULL_SUPPORT = 1e-6
#: Singular values below this relative to the largest are zero when a complement basis of a
#: set of screws is taken: exact zeros come out near 1e-15, genuine ones above 1e-6.
COMPLEMENT_RANK = 1e-10
#: The same rank decision for the stacked constraint wrenches of the redundancy check,
#: whose rows are already orthonormal bases (so their noise is ~1e-15).
REDUNDANCY_RANK = 1e-9

#: A root of a polynomial is real when its imaginary part is below this relative to its
#: size: ``numpy.roots`` of a well-scaled polynomial gives ~1e-12 on real roots.
REAL_ROOT_IMAG = 1e-9
#: The same for the roots of a resultant in ``solve()``, whose large degree makes double
#: roots split by ~√ε ≈ 1e-8, so a looser bound keeps them.
RESULTANT_ROOT_IMAG = 1e-7
#: A root of the resultant is a common root of both polynomials when the other one's value
#: there is below this relative to the size of its coefficients.
COMMON_ROOT_RESIDUAL = 1e-6
#: θ = π (a half-angle tangent at infinity) is a root of a trigonometric polynomial when its
#: value there is below this relative to the largest coefficient.
ROOT_AT_PI = 1e-9

#: The damped Newton iteration of ``assemble()`` (several loop closures) stops when every
#: residual is below this; each closure is divided by the size of its coefficients first, so
#: the residuals are relative and the same in any unit of length.
NEWTON_CONVERGED = 1e-13
#: Newton's step is damped to length 1; this floor keeps the damping factor finite.
NEWTON_STEP_FLOOR = 1e-12
#: A Newton end point whose residual is above this did not converge and is dropped.
NEWTON_ACCEPT = 1e-10

#: A twist with |ω| at most this times |v| is a pure translation (pitch infinite).
TRANSLATION = 1e-9
#: A pitch at most this times the twist's length scale is zero: the twist is a rotation.
ZERO_PITCH = 1e-7
#: A configuration satisfies a closure equation when its residual is below this: inputs are
#: given to ~7 significant digits in specs and on the command line.
CLOSURE = 1e-6

#: Gauss–Newton onto the loop closures (a singular box's witness points) has converged when
#: every closure residual is below this: unit-scale closures reach ~1e-16 in a few steps.
PROJECTED = 1e-14
#: A projected witness point lies on the closures when its residual is below this, three
#: orders of magnitude above ``PROJECTED`` for points where the iteration converged slowly.
ON_CLOSURE = 1e-11

#: A pitch above this (in model units) is drawn as a screw, not as a rotation, in figures.
DRAWN_PITCH = 1e-3
#: In figures, two lines closer than this (relative to the drawing's size) meet, and a
#: point found twice closer than this is one: far below what a picture can show.
DRAWN_SAME = 1e-9

#: A candidate factor g is tried as a hidden factor of f (exact division in the quotient ring)
#: only when |f| at points of g = 0 is below this relative to Σ|terms| there: an exact zero
#: leaves double-precision round-off (~1e-15 per term); a non-factor leaves O(1).
HIDDEN_FACTOR = 1e-9
