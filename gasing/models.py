"""Canonical mechanisms shared by the tests, the notebooks, the CLI and the docs.

The paper's two mechanisms (geometry exactly docs/design.md §4's) and the 3-RPS are built here in
Python; the catalogue (:data:`CATALOGUE`: the 3-RRR, five-bar, 3-RPR, 4-RRR, Agile Eye,
3-PRS, Tsai 3-UPU, a 3-UPU spherical wrist, a 3T1R, a 3-CRR, two Gough–Stewart platforms, a Hexa-type 6-RUS) is shipped as spec files in
``gasing/specs``, each naming its literature reference. All go through the same engine;
nothing in it knows any of them.

>>> from gasing import models
>>> m = models.four_bar()
>>> [v.name for v in m.variables]
['theta1', 'theta2']
>>> sorted(p.name for p in m.parameters)
['a', 'b', 'c', 'd']
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from importlib import resources
from importlib.resources.abc import Traversable

import sympy as sp

from .errors import MechanismError
from .mechanism.model import (
    LEG,
    Distance,
    Joint,
    Leg,
    Mechanism,
    Plane,
    Prismatic,
    Revolute,
    Translate,
    symbol,
)

__all__ = ["four_bar", "rrprr_3sps", "three_rps", "CATALOGUE", "BUNDLED", "bundled", "spec_path"]


def four_bar(driven: str = "1S1") -> Mechanism:
    """The four-bar as a 1-dof planar parallel manipulator (Sec. 3.1, Figs. 1-2).

    Leg 1 is the crank ¹S1 at A = (0, 0) and the coupler joint ¹S2 at
    B = A + a(cos θ1, sin θ1); the coupler is the platform, with
    C = B + b(cos(θ1+θ2), sin(θ1+θ2)). Leg 2 is the rocker: ²S1 at D = (d, 0), ²S2 at C,
    with the closure ``|C - D| = c``. Each leg gets one dummy joint (a slider along x) to
    reach the planar mobility 3. ``driven`` is ``"1S1"`` (the paper) or ``"2S1"``.
    """
    if driven not in ("1S1", "2S1"):
        raise MechanismError(f"four_bar: driven must be '1S1' or '2S1', got {driven!r}")
    th1, th2 = symbol("theta1"), symbol("theta2")
    a, b, c, d = (symbol(n) for n in "abcd")
    z = (0, 0, 1)
    chain = (
        Revolute(th1, z, role="active" if driven == "1S1" else "passive", name="1S1"),
        Translate((a, 0, 0)),
        Revolute(th2, z, role="passive", name="1S2"),
    )
    rocker = Leg(
        "2",
        (
            Joint("R", "2S1", role="active" if driven == "2S1" else "passive", point=(d, 0, 0), axis=z),
            Joint("R", "2S2", point=(b, 0, 0), axis=z, frame="platform"),
            Joint("P", "2Sd", role="dummy", axis=(1, 0, 0)),
        ),
    )
    return Mechanism(
        name="four_bar",
        description="Four-bar linkage as a 1-dof planar parallel manipulator (Tanev 2008, Sec. 3.1)",
        chain=chain,
        chain_dummies=(Joint("P", "1Sd", role="dummy", axis=(1, 0, 0)),),
        legs=(rocker,),
        parameters={a: 2, b: 2, c: 2, d: 3},
        subspace="planar",
        closures=(Distance("|C - D| = c", (d, 0, 0), (b, 0, 0), c),),
    )


SPS_ANGLES = {"2": 90, "3": 210, "4": 330}


def rrprr_3sps() -> Mechanism:
    """The 5-dof manipulator with one RRPRR leg and three SPS legs (Sec. 3.2, Figs. 3-4).

    The platform pose is the RRPRR leg itself, Rz(θ1) Rx(θ2) Tz(d3) Rx(θ4) Ry(θ5);
    ¹S1 (R about z) and ¹S3 (P) are driven, and the leg is completed by a dummy revolute
    about the platform z axis through the wrist W (the rotation the wrist lacks). SPS leg
    j (j = 2, 3, 4 at α = 90°, 210°, 330°) runs from r_b (cos α, sin α, 0) in the base to
    r_p (cos α, sin α, 0) in the platform, modelled as UPS with its P driven.
    """
    th1, th2, d3, th4, th5 = (symbol(n) for n in ("theta1", "theta2", "d3", "theta4", "theta5"))
    r_b, r_p = symbol("r_b"), symbol("r_p")
    x, y, z = (1, 0, 0), (0, 1, 0), (0, 0, 1)
    chain = (
        Revolute(th1, z, role="active", name="1S1"),
        Revolute(th2, x, name="1S2"),
        Prismatic(d3, z, role="active", name="1S3"),
        Revolute(th4, x, name="1S4"),
        Revolute(th5, y, name="1S5"),
    )
    dummy = Joint("R", "1Sd", role="dummy", point=(0, 0, 0), axis=z, frame="platform")
    legs = []
    for j, deg in SPS_ANGLES.items():
        alpha = sp.pi * deg / 180
        ca, sa = sp.cos(alpha), sp.sin(alpha)
        legs.append(
            Leg(
                j,
                (
                    Joint("U", f"{j}U", point=(r_b * ca, r_b * sa, 0), axes=(x, y)),
                    Joint("P", f"{j}P", role="active", axis=LEG),
                    Joint("S", f"{j}S", point=(r_p * ca, r_p * sa, 0), frame="platform"),
                ),
            )
        )
    return Mechanism(
        name="rrprr_3sps",
        description="5-dof parallel manipulator, one RRPRR leg and three SPS legs (Tanev 2008, Sec. 3.2)",
        chain=chain,
        chain_dummies=(dummy,),
        legs=tuple(legs),
        parameters={r_b: 2, r_p: 1},
        subspace="spatial",
    )


def three_rps() -> Mechanism:
    """The 3-RPS parallel manipulator (Lee and Shah, IEEE J. Robotics and Automation 4(3),
    1988), a design the paper never saw.

    Three legs R-P-S, the P joints driven. Leg j's R joint sits on the base at
    B_j = r_b (cos α_j, sin α_j, 0), α_j = 90°, 210°, 330°, with its axis tangent to the base
    circle; the P joint runs along the leg; the S joint is at r_p (cos α_j, sin α_j, 0) in
    the platform frame. The platform pose is leg 1 itself — R(θ1) about its axis, P(d1)
    along the leg, the sphere as three revolutes φ1, φ2, φ3 — and legs 2 and 3 close the
    loops by keeping their sphere centres in the planes normal to their R axes (two
    closures: 5 variables, 3 dof). Every leg has 5 joints and gets one dummy
    automatically; each has two duals (its driven P and its dummy).
    """
    th1, d1, p1, p2, p3 = (symbol(n) for n in ("theta1", "d1", "phi1", "phi2", "phi3"))
    r_b, r_p = symbol("r_b"), symbol("r_p")
    alphas = [sp.pi / 2, sp.pi * 7 / 6, sp.pi * 11 / 6]
    base = [(r_b * sp.cos(a), r_b * sp.sin(a), 0) for a in alphas]
    top = [(r_p * sp.cos(a), r_p * sp.sin(a), 0) for a in alphas]
    axis = [(-sp.sin(a), sp.cos(a), 0) for a in alphas]
    chain = (
        Translate(base[0]),
        Revolute(th1, axis[0], name="1R"),
        Prismatic(d1, (0, 0, 1), role="active", name="1P"),
        Revolute(p1, (1, 0, 0), name="1S.1"),
        Revolute(p2, (0, 1, 0), name="1S.2"),
        Revolute(p3, (0, 0, 1), name="1S.3"),
        Translate((-top[0][0], -top[0][1], -top[0][2])),
    )
    legs, closures = [], []
    for j in (1, 2):
        name = str(j + 1)
        legs.append(
            Leg(
                name,
                (
                    Joint("R", f"{name}R", point=base[j], axis=axis[j]),
                    Joint("P", f"{name}P", role="active", axis=LEG),
                    Joint("S", f"{name}S", point=top[j], frame="platform"),
                ),
            )
        )
        closures.append(Plane(f"sphere {name} in the plane of leg {name}", base[j], top[j], axis[j]))
    return Mechanism(
        name="three_rps",
        description="3-RPS parallel manipulator (3 dof: 2 rotations and a translation), P joints driven (Lee & Shah 1988)",
        chain=chain,
        legs=tuple(legs),
        parameters={r_b: 2, r_p: 1},
        closures=tuple(closures),
    )


#: The catalogue: every spec file shipped in ``gasing/specs`` (each names its literature
#: reference in its description and gives its geometry in comments), by file name, sorted —
#: the order ``gasing list`` shows them in (:mod:`gasing.listing`). A new spec file there is
#: a new bundled mechanism; nothing else to register.
CATALOGUE: tuple[str, ...] = tuple(sorted(
    entry.name[: -len(".toml")] for entry in resources.files(__package__).joinpath("specs").iterdir()
    if entry.name.endswith(".toml")
))


def spec_path(name: str) -> Traversable:
    """The bundled spec file of a catalogue mechanism (a ``Traversable`` in the package)."""
    if name not in CATALOGUE:
        raise MechanismError(f"unknown catalogue mechanism {name!r}; known: {', '.join(CATALOGUE)}")
    return resources.files(__package__).joinpath("specs", f"{name}.toml")


def _catalogue_spec(name: str) -> Mechanism:
    from .mechanism.spec import parse_spec

    text = spec_path(name).read_text(encoding="utf-8")
    return parse_spec(text, f"{name}.toml").mechanism


BUNDLED: dict[str, Callable[[], Mechanism]] = {
    "four_bar": four_bar,
    "rrprr_3sps": rrprr_3sps,
    "three_rps": three_rps,
    **{name: functools.partial(_catalogue_spec, name) for name in CATALOGUE},
}


def bundled(name: str) -> Mechanism:
    """A bundled mechanism by name: the paper's, the 3-RPS, or one of :data:`CATALOGUE`.

    >>> bundled("planar_five_bar").subspace
    'planar'
    """
    try:
        factory = BUNDLED[name]
    except KeyError:
        raise MechanismError(
            f"unknown bundled mechanism {name!r}; known: {', '.join(sorted(BUNDLED))}"
        ) from None
    return factory()
