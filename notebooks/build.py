"""Write the notebooks from their cell sources, execute them, save the README pictures.

    python notebooks/build.py              # write + execute both notebooks, save figures/
    python notebooks/build.py --no-execute # write the sources only (outputs empty)
    python notebooks/build.py --check      # exit 1 if a committed notebook's sources differ
    python notebooks/build.py 03_regions.ipynb   # only the notebooks named

The notebooks are thin: every cell calls gasing (``gasing.paper``, ``gasing.export.plot``,
the :class:`~gasing.Analysis` API) and shows its results. The build is deterministic:
cell ids are fixed, execution timings are not recorded, and the pictures are the PNG
outputs of the cells tagged in their metadata (``{"gasing": {"figure": "<name>.png"}}``).
"""

from __future__ import annotations

import argparse
import base64
import os
import sys
from pathlib import Path

import nbformat

HERE = Path(__file__).resolve().parent
FIGURES = HERE / "figures"
KERNEL = {"display_name": "Python 3", "language": "python", "name": "python3"}


def md(text):
    return ("markdown", text.strip("\n"), None)


def code(text, figure=None, sized=False, volatile=False):
    """A code cell; ``sized``: its outputs depend on the CI=true sizes; ``volatile``: they vary by
    run (timings, addresses) and are left out of the staleness comparison."""
    meta = {}
    if figure:
        meta["figure"] = figure
    if sized:
        meta["sized"] = True
    if volatile:
        meta["volatile"] = True
    return ("code", text.strip("\n"), meta)


# -- 01: Sec. 3.1 -------------------------------------------------------------------------
FOUR_BAR = [
    md(r"""
# Sec. 3.1 — the four-bar mechanism as a one-dof parallel manipulator

T. K. Tanev, *Geometric Algebra Approach to Singularity of Parallel Manipulators with Limited
Mobility*, ARK 2008, Sec. 3.1, Figs. 1–2. The four-bar is a planar parallel manipulator with two
RR legs and the coupler as its moving platform; the crank joint ¹S1 is driven and each leg gets
one dummy joint so that it has full planar mobility. Every formula and number below is produced
by gasing — nothing is typed by hand.

Geometry (DESIGN §4): ¹S1 at A = (0, 0), ¹S2 at B = A + a(cos θ1, sin θ1), the coupler
BC = b at angle θ1 + θ2, ²S1 at D = (d, 0), ²S2 at C, closure |C − D| = c;
a = b = c = 2, d = 3 by default.
"""),
    code(r"""
import matplotlib.pyplot as plt
import sympy as sp
from IPython.display import HTML, display

import gasing
from gasing import paper
from gasing.export import plot
from gasing.export.display import factors_html

analysis = gasing.analyze(gasing.models.four_bar())
equations = {eq.number: eq for eq in paper.equations(analysis)}
for leg in analysis.derivation.legs:
    print(f"leg {leg.name}:", ", ".join(f"{n} ({r})" for n, r in zip(leg.names, leg.roles)))
analysis
"""),
    md(r"""
## The duals of the driven and dummy joints

**Eq. (16)** — the duals of the driven joint ¹S1 and the dummy joint ¹Sd of leg 1: each is the
dual (in G6) of the wedge of the leg's other screws with the restricting subspace
e126 = e1 ∧ e2 ∧ e6.
"""),
    code(r"""
equations["16"]
"""),
    md(r"""
**Eq. (17)** — the dual of the dummy joint ²Sd of leg 2 (its only actuated joint).
"""),
    code(r"""
equations["17"]
"""),
    md(r"""
The wrenches of constraint of the dummy joints are their polars, ¹Cd = ¹D̃d and ²Cd = ²D̃d
(`analysis.wrenches_of_constraint`): pure forces (f; m_O) with f along AB and along DC.
"""),
    code(r"""
{leg: analysis.wrenches_of_constraint(leg) for leg in ("1", "2")}
"""),
    md(r"""
## The blade of non-freedom of leg 1

**Eq. (18)** — the wedge of the two duals of leg 1 is a scalar c = ¹D1 · ¹S1 times the dual of
¹S2 ∧ e126. gasing computes both sides and compares them exactly.
"""),
    code(r"""
eq = equations["18"]
display(eq)
print(eq.title, "— holds exactly:", eq.holds)
"""),
    md(r"""
## The condition for singularity

**Eq. (19)** — the wedge of all three duals (¹D1, ¹Dd, ²Dd) vanishes at a singularity.
"""),
    code(r"""
equations["19"]
"""),
    md(r"""
**Eq. (20)** — the paper's chain of equalities reducing Eq. (19); gasing evaluates each member with
galgebra's geometric product in G6 and reports whether each equality holds.
"""),
    code(r"""
eq = equations["20"]
display(eq)
print("first equality:", eq.value["first_equality"], "| second equality:", eq.value["second_equality"])
"""),
    md(r"""
**Eq. (21)** — the condition in the passive joints only: ²S1 ∧ ²S2 ∧ ¹S2 = 0, the three parallel
axes at D, C, B lie in one plane, i.e. D, C and B are collinear (Fig. 1b). It is gasing's reduced
condition: up to the design factor b it is `analysis.condition`, whose factors are listed below.
"""),
    code(r"""
eq = equations["21"]
display(eq)
display(sp.factor(eq.value / analysis.condition))
display(HTML(factors_html(analysis.factors)))  # each factor named, once, its power and meaning
"""),
    md(r"""
## The condition for constraint singularity

**Eq. (22)** — the wedge of the dummy duals alone: ¹Dd ∧ ²Dd = 0 when the constraint forces
¹Cd (along AB) and ²Cd (along DC) coincide, i.e. all four pivots are collinear (Fig. 2). Its
coefficients are `analysis.constraint`, all vanishing together.
"""),
    code(r"""
display(equations["22"])
analysis.constraint
"""),
    md(r"""
## The singular set in the (θ1, θ2) plane

Red: the zero set of Eq. (21) (`analysis.lambdify("condition")`); blue: the loop closure
(`lambdify("closure")`); black dots: `analysis.solve("theta1")`, the singular configurations on the
closure curve — the crank's two dead positions, D, C, B collinear; purple squares: the
constraint-singular points of Eq. (22) (`lambdify("constraint")` all zero), where all four pivots lie
on the x axis (θ1, θ2 ∈ {0, π}).

For the default linkage (left) no constraint-singular point lies on the closure curve: four pivots on
one line need a ± b ± c ± d = 0 for some signs, and 2, 2, 2, 3 allow none. With c = 1 (right),
a + b = c + d and the closure curve passes through θ1 = θ2 = 0 — a double point of the curve,
where the linkage can change branch: the constraint singularity of Fig. 2.
"""),
    code(r"""
fig2 = paper.fig2_configuration(analysis)  # {"theta1": 0, "theta2": 0, "c": 1}
c1 = {"c": fig2["c"]}
fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
plot.plot_singular_set(analysis, points=analysis.solve("theta1"), ax=axes[0])
axes[0].set_title("a = b = c = 2, d = 3")
plot.plot_singular_set(analysis, fixed=c1, points=analysis.solve("theta1", fixed=c1), ax=axes[1])
axes[1].set_title("a = b = 2, c = 1, d = 3 (a + b = c + d)")
plot.figure_legend(fig)  # one legend below the panels: it covers no curve
analysis.solve("theta1")
"""),
    md(r"""
## Fig. 1a, Fig. 1b and Fig. 2

The linkage at a regular configuration (Fig. 1a: θ1 = 1 rad, the open assembly from
`plot.closure_configurations`), at the singular one of Fig. 1b (`paper.fig1b_configuration`: D, C, B
collinear) and at the constraint-singular one of Fig. 2 (`paper.fig2_configuration`: c = 1, all four
pivots collinear). Red lines: the wrenches of constraint ¹Cd = ¹D̃d and ²Cd = ²D̃d of the two legs
(`plot.polar_wrenches`: the polars of the dummy duals of Eqs. (16)–(17), evaluated) — pure forces
along the legs, unique in Fig. 1a and coincident in Fig. 2. Red ring: the driven joint. Star: the instantaneous centre of the
uncontrollable twist (`analysis.uncontrollable_twist`) — the platform can turn about B while the
crank is locked.
"""),
    code(r"""
fig1a = max(plot.closure_configurations(analysis, "theta2", {"theta1": 1.0}), key=lambda c: c["theta2"])
fig1b = paper.fig1b_configuration(analysis)
figures = {"Fig. 1a": fig1a, "Fig. 1b": fig1b, "Fig. 2": fig2}
fig, axes = plt.subplots(1, 3, figsize=(16, 4.6))
for ax, (name, config) in zip(axes, figures.items()):
    plot.draw_planar(analysis, config, ax=ax)
    ax.set_title(f"{name} — {ax.get_title()}", fontsize=10)
plot.figure_legend(fig);  # (the ; keeps the legend object out of the outputs)
""", figure="four_bar.png"),
    code(r"""
for name, config in figures.items():
    print(name, analysis.evaluate(config))
twist = analysis.uncontrollable_twist(fig1b)
display(twist)
print("B =", plot.paper_points(analysis, fig1b)["B"])
"""),
    md(r"""
## Driving ²S1 instead of ¹S1

Eq. (21) involves the passive joints only, so changing the driven joint changes the condition: with
²S1 driven, the passive joints are ¹S1, ¹S2, ²S2 and the mechanism is singular when A, B, C are
collinear (sin θ2 = 0). The Fig. 1b configuration is then no longer singular. The constraint
condition, Eq. (22), involves all the joint axes and does not change: Fig. 2 stays constraint
singular.
"""),
    code(r"""
driven2 = gasing.analyze(gasing.models.four_bar(driven="2S1"))
display(sp.Eq(driven2.condition, 0))
for name, an in (("1S1 driven", analysis), ("2S1 driven", driven2)):
    print(f"{name}, Fig. 1b:", an.evaluate(fig1b))
for name, an in (("1S1 driven", analysis), ("2S1 driven", driven2)):
    print(f"{name}, Fig. 2: ", an.evaluate(fig2))
print("same constraint conditions:", [sp.simplify(p - q) for p, q in zip(driven2.constraint, analysis.constraint)])
"""),
    code(r"""
fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
plot.draw_planar(driven2, fig1b, ax=axes[0])
axes[0].set_title("2S1 driven, Fig. 1b configuration: " + axes[0].get_title().split(": ", 1)[1], fontsize=10)
singular2 = paper.fig1b_configuration(driven2)  # the largest-θ1 root of driven2.solve("theta1")
plot.draw_planar(driven2, singular2, ax=axes[1])
axes[1].set_title("2S1 driven, A, B, C collinear: " + axes[1].get_title().split(": ", 1)[1], fontsize=10)
plot.figure_legend(fig);  # (the ; keeps the legend object out of the outputs)
"""),
]


# -- 02: Sec. 3.2 -------------------------------------------------------------------------
RRPRR = [
    md(r"""
# Sec. 3.2 — the 5-dof manipulator with one RRPRR leg and three SPS legs

T. K. Tanev, ARK 2008, Sec. 3.2, Figs. 3–4. Leg 1 is R ⟂ R ⟂ P ⟂ R ⟂ R with its base revolute
¹S1 and its prismatic joint ¹S3 driven, completed by one dummy joint ¹Sd; legs 2, 3, 4 are SPS
(modelled as UPS, as the paper does) with their P joints driven. The paper gives no dimensions;
gasing's are DESIGN §4: the platform pose is Rz(θ1) Rx(θ2) Tz(d3) Rx(θ4) Ry(θ5), the SPS legs run
from r_b(cos α, sin α, 0) to r_p(cos α, sin α, 0) in the platform frame at α = 90°, 210°, 330°, with
r_b = 2, r_p = 1 (kept symbolic in the formulas).
"""),
    code(r"""
import matplotlib.pyplot as plt
import numpy as np
import sympy as sp
from IPython.display import HTML, display

import gasing
from gasing import paper
from gasing.export import plot
from gasing.export.display import factors_html

analysis = gasing.analyze(gasing.models.rrprr_3sps())
equations = {eq.number: eq for eq in paper.equations(analysis)}
for leg in analysis.derivation.legs:
    print(f"leg {leg.name}:", ", ".join(f"{n} ({r})" for n, r in zip(leg.names, leg.roles)))
analysis
"""),
    md(r"""
## The duals of the RRPRR leg

**Eq. (23)** — the dual of the driven base revolute ¹S1.
"""),
    code(r"""
equations["23"]
"""),
    md(r"""
**Eq. (24)** — the dual of the driven prismatic joint ¹S3.
"""),
    code(r"""
equations["24"]
"""),
    md(r"""
**Eq. (25)** — the dual of the dummy joint ¹Sd; its polar is the wrench of constraint ¹Cd of the leg.
"""),
    code(r"""
equations["25"]
"""),
    md(r"""
## The blade of non-freedom of the RRPRR leg

**Eq. (26)** — D13d = ¹D1 ∧ ¹D3 ∧ ¹Dd is a scalar times the dual of ¹S2 ∧ ¹S4 ∧ ¹S5 (Jacobi's
complementary-minor theorem). gasing establishes the sign instead of copying it: with the paper's
ordering and λ = (¹S1·¹D1)(¹Sd·¹Dd), the scalar is −λ.
"""),
    code(r"""
eq = equations["26"]
display(eq)
print(eq.title)
print("D13d / (paper's λ blade):", eq.value["ratio_to_paper"])
"""),
    md(r"""
## The condition for singularity

**Eq. (27)** — the wedge of the RRPRR leg's blade of non-freedom with the duals ²D, ³D, ⁴D of the
SPS legs (the lines ʲC along the legs) collapses to the 3 × 3 determinant of reciprocal products
[¹S_i ∘ ʲC], i ∈ {2, 4, 5}, j ∈ {2, 3, 4}. It involves the passive joints only.
"""),
    code(r"""
equations["27"]
"""),
    md(r"""
### The expanded polynomial the paper left out

"The expanded equation is not listed here because of the limited space." Here it is: the factors of
the reduced condition, what each means, and the essential factor — the singularity proper — in full.
"""),
    code(r"""
print("terms of the essential condition:", analysis.terms(), "| of the reduced condition:", analysis.terms("reduced"))
print("with r_b = 2, r_p = 1 substituted:", gasing.analyze(gasing.models.rrprr_3sps(), numeric=True).terms(), "terms")
display(HTML(factors_html(analysis.factors)))  # each factor named, once, its power and meaning
"""),
    code(r"""
sp.Eq(analysis.condition, 0)
"""),
    md(r"""
## Slices of the singular set

The singular set lives in the five joint variables of the RRPRR leg; each panel fixes three of them
(`plot.plot_singular_set`, contours of `analysis.lambdify("condition")`).

* Left: (θ2, d3) with θ1 = θ4 = θ5 = 0. The vertical line θ2 = 0 is the family of Fig. 4a — singular
  for every d3.
* Middle: (θ2, d3) with the other angles of the Fig. 4b configuration (black dot).
* Right: (θ4, θ5) with θ1 = θ2 = 0, d3 = 1.5; the Fig. 4a configuration is the origin.
"""),
    code(r"""
configs = paper.fig4_configurations(analysis)
fig4a, fig4b = configs["a"], configs["b"]
fig, axes = plt.subplots(1, 3, figsize=(17, 4.8))
plot.plot_singular_set(analysis, "theta2", "d3", fixed=dict(theta1=0.0, theta4=0.0, theta5=0.0), ax=axes[0], points=[fig4a])
plot.plot_singular_set(analysis, "theta2", "d3", fixed={k: fig4b[k] for k in ("theta1", "theta4", "theta5")},
                       ax=axes[1], points=[fig4b])
plot.plot_singular_set(analysis, "theta4", "theta5", fixed=dict(theta1=0.0, theta2=0.0, d3=1.5), ax=axes[2], points=[fig4a])
plot.figure_legend(fig);  # (the ; keeps the legend object out of the outputs)
"""),
    md(r"""
## Fig. 4a and Fig. 4b

At θ1 = θ2 = θ4 = θ5 = 0 and any d3 > 0 the three SPS lines meet on the axis of the RRPRR leg; the
uncontrollable motion (`analysis.uncontrollable_twist`) is a **pure rotation** whose axis is parallel
to J2 and J4, perpendicular to the P joint, and meets all four legs (Fig. 4a). At the Fig. 4b
configuration (`paper.fig4_configurations`, a root of `analysis.solve("d3", ...)`) it is a
**general screw** of finite non-zero pitch. Red: the axis of the uncontrollable twist; dotted: the
lines of the legs (the wrenches ʲC = ʲD̃ along the SPS legs, `plot.polar_wrenches`, and the line of
the P joint); red ring: where the twist axis crosses them.
"""),
    code(r"""
fig = plt.figure(figsize=(13, 6.2))
for k, (name, config) in enumerate((("Fig. 4a", fig4a), ("Fig. 4b", fig4b))):
    ax = fig.add_subplot(1, 2, k + 1, projection="3d")
    plot.draw_spatial(analysis, config, ax=ax, extend_legs=True)
    ax.set_title(f"{name} — {ax.get_title()}", fontsize=9)
    ax.view_init(elev=18, azim=-62)
plot.figure_legend(fig);  # (the ; keeps the legend object out of the outputs)
""", figure="rrprr_3sps.png"),
    code(r"""
twist_a = analysis.uncontrollable_twist(fig4a)
display(twist_a)
u = np.array(twist_a.direction)
joint = plot.joint_axes(analysis, fig4a)
print("|axis · J2| =", abs(u @ joint["1S2"][1]), " |axis · J4| =", abs(u @ joint["1S4"][1]), " axis · P =", u @ joint["1S3"][1])
p = plot.paper_points(analysis, fig4a)
legs = {"1 (O-W)": (p["O"], p["W"])} | {f"{j} (B{j}-P{j})": (p[f"B{j}"], p[f"P{j}"]) for j in "234"}
for name, (a, b) in legs.items():
    d = plot.line_distance(twist_a.point, u, a, b - a)
    print(f"distance from the twist axis to leg {name}:", "0 (below 1e-12: rounding)" if d < 1e-12 else f"{d:.3g}")
"""),
    code(r"""
twist_b = analysis.uncontrollable_twist(fig4b)
display(twist_b)
print("Fig. 4b:", {k: round(v, 6) for k, v in fig4b.items()})
print("kind:", twist_b.kind, "| pitch:", twist_b.pitch, "| singular:", analysis.evaluate(fig4b)["singular"])
"""),
]


# -- 03: regional answers -----------------------------------------------------------------
REGIONS = [
    md(r"""
# Regional answers — certified singularity-free boxes, trajectories, design scans

Pointwise, gasing says whether *this* configuration is singular. A designer asks regional questions:
*is this whole box of configurations free of singularities? does this trajectory cross one? which link
lengths keep the workspace furthest from them?* The closed form is a polynomial in the cosines and sines
of single angles, linear in each cosine, so interval arithmetic with outward rounding encloses it
rigorously over a box (`gasing.regions`, DESIGN §8): an enclosure that excludes 0 **proves** the box free.
Everything below is the 5-dof manipulator of Sec. 3.2 (DESIGN §4: r_b = 2, r_p = 1).

Sizes are smaller when `CI=true` (the cells marked so are compared with the committed outputs only at
the same size).
"""),
    code(r"""
import os

import matplotlib.pyplot as plt
import numpy as np
from IPython.display import display

import gasing
from gasing import paper

SMALL = os.environ.get("CI") == "true"
analysis = gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)
fig4 = paper.fig4_configurations(analysis)
names = [v.name for v in analysis.variables]
analysis
"""),
    md(r"""
## The box around Fig. 4a

θ1, θ2, θ4, θ5 ∈ [−0.05, 0.05], d3 ∈ [1.4, 1.6]: it contains the whole Fig. 4a family (all angles zero,
every d3 singular) and the singular surface d3 = −B/A around it. `analysis.certify` bisects it; each leaf
is **free** (proved), **singular** (it holds a *witness*: a rigorous sign change of the condition between
two of its points, refined by bisection and checked by the independent SVD rank test), or **undecided**
at the depth limit.
"""),
    code(r"""
FIG4A_BOX = {"theta1": (-0.05, 0.05), "theta2": (-0.05, 0.05), "d3": (1.4, 1.6),
             "theta4": (-0.05, 0.05), "theta5": (-0.05, 0.05)}
cert = analysis.certify(FIG4A_BOX, depth=12 if SMALL else 16)
display(cert)
print({k: f"{v:.2%}" for k, v in cert.fractions.items()})
for w in cert.witnesses[:3]:
    print({k: round(v, 6) for k, v in w.items()}, "-> singular by the SVD test (relative smallest singular value < 1e-12):",
          analysis.evaluate(w)["normalized"] < 1e-12)
""", sized=True),
    md(r"""
The boxes on two slices through the box's centre (free green, singular red, undecided grey: the
boxes of the 5-D partition that the plane cuts, so what is free there shows free), with the singular
curve of the same slice, and under each the certified shares of the whole box's volume. The Fig. 4a
family is the line θ2 = θ4 = 0: never free.
"""),
    code(r"""
fig, axes = plt.subplots(1, 2, figsize=(12, 4.6))
cert.plot("theta2", "theta4", ax=axes[0])
cert.plot("theta4", "theta5", ax=axes[1])
fig.tight_layout()
""", figure="regions.png", sized=True),
    md(r"""
## A box certified free

In the regular region the enclosure excludes 0 at once — one interval evaluation proves that no
configuration in the box is singular.
"""),
    code(r"""
regular = {"theta1": (0.3, 0.4), "theta2": (0.5, 0.6), "d3": (1.4, 1.6), "theta4": (0.2, 0.3), "theta5": (0.1, 0.2)}
free = analysis.certify(regular)
print(free.summary())
free.is_free
"""),
    md(r"""
## Trajectories: crossing Fig. 4b, and missing it

`analysis.check_path` encloses the condition along each segment of a piecewise-linear path, bisects, and
reports every crossing (a rigorous sign change, root refined) with the uncontrollable twist there. The
first path moves d3 through the Fig. 4b configuration; the second stays in the regular box above.
"""),
    code(r"""
b = np.array([fig4["b"][n] for n in names])
crossing = analysis.check_path([b - [0, 0, 0.3, 0, 0], b + [0, 0, 0.3, 0, 0]])
print(crossing.status, "|", len(crossing.crossings), "crossing | minimum distance below 1e-12:", crossing.min_distance < 1e-12)
c = crossing.crossings[0]
print("t =", round(c.t, 9), "| d3 =", round(c.configuration["d3"], 9), "(Fig. 4b: d3 =", round(fig4["b"]["d3"], 9), ")")
print(f"uncontrollable twist: {c.twist.kind}, pitch {c.twist.pitch:.6f}, axis direction {np.round(c.twist.direction, 6)}")
missing = analysis.check_path([[0.3, 0.5, 1.4, 0.2, 0.1], [0.4, 0.6, 1.6, 0.3, 0.2]])
missing
"""),
    code(r"""
fig, axes = plt.subplots(1, 2, figsize=(12, 3.4))
crossing.plot(ax=axes[0])
missing.plot(ax=axes[1])
fig.tight_layout()
"""),
    md(r"""
## A design scan over (r_b, r_p)

For each design, `analysis.scan` draws the same configurations in a box and reports the minimum of the
relative condition |F| / Σ|terms| (scale-free, 0 at a singularity), the share of samples closer than
`eps`, and whether the condition changes sign (then the box certainly holds a singularity). Here the
workspace is θ1, θ2, θ4, θ5 ∈ [0.2, 0.6], d3 ∈ [1, 2] (away from the Fig. 4a family, which every design
has); left, the share of samples farther than eps = 10⁻³ from singularity (on a scale from 0 to 1);
right, the minimum relative distance (unitless); on both, the designs whose box certainly holds a
singularity (a sign change) are crossed out, whatever their share.
"""),
    code(r"""
symbolic = gasing.analyze(gasing.models.rrprr_3sps())
over = {"theta1": (0.2, 0.6), "theta2": (0.2, 0.6), "d3": (1.0, 2.0), "theta4": (0.2, 0.6), "theta5": (0.2, 0.6)}
n = 11 if SMALL else 21
designs = {"r_b": np.linspace(1.0, 3.0, n), "r_p": np.linspace(0.5, 1.5, n)}
samples = 5_000 if SMALL else 40_000
result = symbolic.scan(designs, over, samples=samples, eps=1e-3)
display(result)
fig, axes = plt.subplots(1, 2, figsize=(12, 4.4))
result.plot("free_fraction", ax=axes[0])
result.plot("min_distance", ax=axes[1])  # both mark the designs whose condition changes sign (x)
crossed = result.sign_change
fig.tight_layout()
print("designs whose box certainly holds a singularity:", int(crossed.sum()), "of", crossed.size)
print("best design (largest minimum distance):", result.best())
""", sized=True),
    md(r"""
## The same scan on a dask cluster

With the `scale` extra (`pip install 'gasing[scale]'`) the scan runs on `dask.distributed`: here a
`LocalCluster` of two workers, reached by its address as any existing cluster would be. The chunks of
designs × samples are the same as on numpy, so the tables are identical.
"""),
    code(r"""
import logging

from distributed import LocalCluster

logging.getLogger("distributed").setLevel(logging.ERROR)  # dask's shutdown chatter is not a result
with LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None,
                  silence_logs=logging.ERROR) as cluster:
    on_dask = symbolic.scan(designs, over, samples=samples, eps=1e-3, scheduler=cluster.scheduler_address)
print("backend:", on_dask.backend)
print("identical to numpy:", all(np.array_equal(getattr(result, k), getattr(on_dask, k))
                                 for k in ("min_distance", "singular_fraction", "sign_change")))
print(f"numpy {result.seconds:.2f} s, dask {on_dask.seconds:.2f} s")
""", volatile=True),
]

# -- 05: clearance (issue 21) ----------------------------------------------------------------
CLEARANCE = [
    md(r"""
# How far from a singularity? Certified clearance, planned paths, optimised designs

A robot designer asks "how far can I move from here before I meet a singularity, and which design
gives me the most room?" — and usually answers it with a hand-tuned threshold on the condition
number. `an.clearance(cfg)` answers it with two bounds: **r_in**, *proved* by interval arithmetic (no
singular configuration nearer, loop closures honoured), and **r_out**, the distance of a singular
configuration found and confirmed by the independent SVD rank test, with (r_out − r_in)/r_out at most 1 %.
Distances are scaled: angles in radians, lengths in units of the mechanism's span (the largest distance
between two revolute axes), unless `scale=` says otherwise; `shape="box"` measures the largest scaled
coordinate difference, `shape="ball"` the Euclidean norm.
"""),
    code(r"""
import math

import matplotlib.pyplot as plt
import numpy as np

import gasing
from gasing.mechanism.spec import read_spec

rpr = gasing.analyze(gasing.models.bundled("planar_3rpr"), numeric=True)
home = {"x": 1.0, "y": 1.0, "phi": 0.3}
box = rpr.clearance(home, over=["x", "y"], shape="box")
ball = rpr.clearance(home, over=["x", "y"], shape="ball")
for c in (box, ball):
    print(f"{c.shape}: r_in = {c.r_in:.5f} (proved), r_out = {c.r_out:.5f} (witness), gap {c.gap:.2%}, "
          f"units {c.scale['x']:.4f} per x, y; witness", {k: round(v, 5) for k, v in c.witness.items()})
""", volatile=True),  # the witness (so r_out) follows the search's rounding: numpy 1.26 and 2.x differ
    md(r"""
## The clearance box and ball on a slice of the singular set

At φ = 0.3 the singular set of the 3-RPR is a conic in (x, y) (Sefrioui and Gosselin). The certified box
and ball touch it — within the 1 % gap — at their witnesses; the green cells are the sub-boxes proved free.
"""),
    code(r"""
f = rpr.lambdify("condition")
X, Y = np.meshgrid(np.linspace(-0.5, 2.5, 400), np.linspace(-0.5, 2.5, 400))
fig, axes = plt.subplots(1, 2, figsize=(10, 4.6))
for ax, c in zip(axes, (box, ball)):
    ax.contour(X, Y, f(X, Y, 0.3 + 0 * X), levels=[0], colors="r")
    c.plot("x", "y", ax=ax)
    ax.set_title(f"{c.shape}: r_in = {c.r_in:.4f}, r_out = {c.r_out:.4f}")
    ax.set_xlim(-0.5, 2.5)
    ax.set_ylim(-0.5, 2.5)
    ax.set_aspect("equal")
fig.tight_layout()
""", figure="clearance_slice.png"),
    md(r"""
## The 5-dof manipulator near Fig. 4a, all five variables

At θ2 = 0.05 (the other angles 0, d3 = 1.5) the manipulator is regular; the closest singular
configuration, over all five variables, is a certified 1 % away from the true distance.
"""),
    code(r"""
rrprr = gasing.analyze(gasing.models.rrprr_3sps(), numeric=True)
near = rrprr.closest_singularity({"theta1": 0.0, "theta2": 0.05, "d3": 1.5, "theta4": 0.0, "theta5": 0.0})
print(f"r_in = {near.r_in:.5f}, r_out = {near.r_out:.5f}, gap {near.gap:.2%} ({near.witness_kind})")
print("closest singular configuration:", {k: round(v, 5) for k, v in near.witness.items()})
print("re-checked certificate:", near.recheck(rrprr))
"""),
    md(r"""
## The non-singular assembly-mode change of Innocenti and Parenti-Castelli

Their planar 3-RPR (ASME JMD 1998, Fig. 13; the numbers as in CuikSuite's `examples/SingFree/3RPR`) has
two assembly modes at the leg lengths (14.98, 15.38, 12.00) with the same sign of the Jacobian's
determinant. `an.plan_path` certifies the box, joins the certified-free sub-boxes that share a face, and
returns waypoints whose whole path `check_path` proves free. The straight line between the modes
crosses the singular set.
"""),
    code(r"""
innocenti = gasing.analyze(read_spec("../tests/specs/innocenti_3rpr.toml").mechanism, numeric=True)
start = {"x": 14.67394366, "y": -3.01260312, "phi": math.atan2(0.846133465853, -0.532971066723)}
goal = {"x": -5.49566082, "y": -13.93549828, "phi": math.atan2(-0.0473136995614, 0.998880079806)}
plan = innocenti.plan_path(start, goal, {"x": (-20, 20), "y": (-20, 20), "phi": (-0.5, 2.5)})
print(plan.status, "-", plan.reason)
for w in plan.waypoints:
    print({k: round(v, 4) for k, v in w.items()})
straight = innocenti.check_path([start, goal])
print("the straight line:", straight.status, "with", sum(c.kind == "crossing" for c in straight.crossings), "crossing(s)")
"""),
    code(r"""
P = np.array([[w[k] for k in ("x", "y", "phi")] for w in plan.waypoints])
t = np.linspace(0, 1, 200)[:, None]
dense = np.concatenate([a + t * (b - a) for a, b in zip(P, P[1:])])
g = innocenti.lambdify("condition")
fig, axes = plt.subplots(1, 2, figsize=(10, 4.2))
axes[0].plot(dense[:, 0], dense[:, 1], "b-", label="planned (certified)")
axes[0].plot([start["x"], goal["x"]], [start["y"], goal["y"]], "k--", label="straight line")
axes[0].plot(P[:, 0], P[:, 1], "b.")
axes[0].plot([start["x"]], [start["y"]], "go", label="mode 1")
axes[0].plot([goal["x"]], [goal["y"]], "rs", label="mode 2")
axes[0].set_xlabel("x")
axes[0].set_ylabel("y")
axes[0].legend(fontsize=8)
line = np.array([[start[k] + s * (goal[k] - start[k]) for k in ("x", "y", "phi")] for s in np.linspace(0, 1, 400)])
axes[1].plot(np.linspace(0, 1, len(dense)), np.sign(g(*dense.T)), "b-", label="planned path")
axes[1].plot(np.linspace(0, 1, len(line)), np.sign(g(*line.T)) * 0.9, "k--", label="straight line (×0.9)")
axes[1].set_xlabel("path parameter")
axes[1].set_ylabel("sign of the condition")
axes[1].legend(fontsize=8)
fig.tight_layout()
""", figure="clearance_innocenti.png"),
    md(r"""
## An optimised design against the sampled condition-number rule

The four-bar (crank a, frame d) optimised for the certified clearance at the crank angle θ1 = 1 on the
closure: a coarse grid, then a finer one around the best. The baseline, in the same run, is the rule of
design-synthesis tools — reject a design where cond(J) > 10⁵ at 200 sampled configurations within 0.3 of
home — and its pick is the design with the best sampled distance.
"""),
    code(r"""
four_bar = gasing.analyze(gasing.models.four_bar())
opt = four_bar.optimise({"a": (1.5, 2.5), "d": (2.5, 3.5)}, objective="clearance", at={"theta1": 1.0},
                        grid=3, refine=1, radius=0.3, samples=200)
print("certified optimum:", {k: round(v, 4) for k, v in opt.best.items()}, f"r_in = {opt.best_value:.4f}")
print("sampled rule's pick:", opt.baseline_pick and {k: round(v, 4) for k, v in opt.baseline_pick.items()},
      f"its certified r_in = {opt.baseline_pick_value:.4f}")
print("designs the rule calls safe that the certificate refutes:", list(opt.refuted) or "none found")
ax = opt.plot()
ax.figure.tight_layout()
""", figure="clearance_design.png"),
]

# -- 04: a robot from elsewhere ---------------------------------------------------------------
BRING = [
    md(r"""
# Bring your robot: a URDF with loop closures

A closed-loop robot in the pinocchio ecosystem is a URDF tree plus pairs of frames that must
coincide. `Gepetto/example-parallel-robots` keeps 19 of them; gasing reads each `robot.urdf`
with its `robot.yaml` (`closed_loop`, `type` 3d/6d, `name_mot`), snaps the CAD noise to exact
values and derives the singularity condition. Then pinocchio — code nobody here wrote — checks
the verdicts with its own kinematics of the unsnapped file.
"""),
    code(r"""
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pinocchio as pin

import gasing

ROBOTS = Path("..") / "tests" / "data" / "example-parallel-robots" / "robots"
imp = gasing.read_urdf(ROBOTS / "5bar_linkage" / "robot.urdf", ROBOTS / "5bar_linkage" / "robot.yaml")
report = imp.report().splitlines()
print("\n".join(report[:4]))
print(f"... {len(imp.snaps)} snaps, for instance:")
for snap in imp.snaps[:6]:
    print("  ", str(snap).split(": ", 1)[1])
"""),
    md(r"""
## The singularity condition

The five-bar's loop is cut into a pose chain (the driven `mot1`, then `free1`) and an anchored leg
(`mot2`, `free2` and the merged coaxial pair where the loop was closed). gasing's variables are the
URDF joint values.
"""),
    code(r"""
(im,) = imp.mechanisms
an = gasing.analyze(im.mechanism)
print(im.variables)
an
"""),
    md(r"""
The essential factor vanishes exactly where the two distal links are collinear, the bundled
`planar_five_bar`'s singular set. Below: along the curve where `mot1` is held and `mot2` turns,
the condition and pinocchio's smallest relevant singular value of the closure Jacobian in the
passive joints (the actuated joints locked) go to zero together.
"""),
    code(r"""
model = pin.buildModelFromUrdf(str(ROBOTS / "5bar_linkage" / "robot.urdf"))
data = model.createData()
fa, fb = (model.getFrameId(f) for f in ("closedloop1_A", "closedloop1_B"))
names = [n for n in im.joints if model.existJointName(n)]
iq = {n: model.joints[model.getJointId(n)].idx_q for n in names}
iv = {n: model.joints[model.getJointId(n)].idx_v for n in names}
passive = [n for n in names if n not in im.actuated]


def closure(values):
    q = pin.neutral(model)
    for n, v in values.items():
        q[iq[n]] = v
    pin.forwardKinematics(model, data, q)
    pin.updateFramePlacements(model, data)
    pin.computeJointJacobians(model, data, q)
    ma, mb = data.oMf[fa], data.oMf[fb]
    r = np.concatenate([mb.translation - ma.translation, ma.rotation @ pin.log3(ma.rotation.T @ mb.rotation)])
    j = pin.getFrameJacobian(model, data, fb, pin.LOCAL_WORLD_ALIGNED) - pin.getFrameJacobian(
        model, data, fa, pin.LOCAL_WORLD_ALIGNED)
    return r, j


def assemble(values, free):
    v = dict(values)
    for _ in range(100):
        r, j = closure(v)
        if np.linalg.norm(r) < 1e-13:
            return v
        step = np.linalg.lstsq(j[:, [iv[n] for n in free]], -r, rcond=1e-10)[0]
        for n, d in zip(free, step):
            v[n] += d
    return None


def pinocchio_ratio(values):
    s = np.linalg.svd(closure(values)[1][:, [iv[n] for n in passive]], compute_uv=False)
    return s[2] / s[0]  # a planar loop: rank 3 where regular


condition = an.lambdify()
order = [v.name for v in im.mechanism.variables]
start = assemble({n: 0.0 for n in names}, names)
curve, v = [], dict(start)
for t in np.arange(0, 2.85, 0.01):
    v["mot2"] = start["mot2"] + t
    v = assemble(v, passive)
    cfg = im.configuration(v)
    curve.append((t, float(condition(*[cfg[n] for n in order])), pinocchio_ratio(v),
                  an.evaluate(cfg)["normalized"]))
curve = np.array(curve)
fig, ax = plt.subplots(figsize=(7, 3.5))
ax.plot(curve[:, 0], curve[:, 1] / np.abs(curve[:, 1]).max(), label="gasing condition (scaled)")
ax.plot(curve[:, 0], curve[:, 2] / curve[:, 2].max(), "--", label="pinocchio: $\\sigma_3/\\sigma_1$ (scaled)")
ax.set_xlabel("mot2 turned from the file's pose (rad), mot1 held")
ax.legend()
ax.set_title("5bar_linkage: gasing's condition and pinocchio's rank test")
plt.show()
""", figure="bring_your_robot.png"),
    md(r"""
## Verdicts at random configurations

At configurations on the closures (pinocchio solves them), gasing's verdict and pinocchio's rank
test agree; `tests/test_urdf_pinocchio.py` does this for every derived mechanism, on gasing's
singular set as well.
"""),
    code(r"""
rng = np.random.default_rng(4)
agree = total = 0
ratios, normalized = [], []
while total < 40:
    v = dict(start)
    for n in im.actuated:
        v[n] += rng.uniform(-0.6, 0.6)
    v = assemble(v, passive)
    if v is None:
        continue
    ratio = pinocchio_ratio(v)
    result = an.evaluate(im.configuration(v))
    total += 1
    agree += (ratio < 1e-6) == result["singular"]
    ratios.append(ratio)
    normalized.append(result["normalized"])
print(f"{agree} of {total} verdicts agree")
fig, ax = plt.subplots(figsize=(4, 4))
ax.loglog(ratios, normalized, "o")
ax.set_xlabel("pinocchio $\\sigma_3/\\sigma_1$")
ax.set_ylabel("gasing: normalized smallest singular value")
plt.show()
"""),
    md(r"""
## Several loops: one mechanism each

`cassie_like` has a knee and an ankle loop; each becomes its own mechanism, named after its
closure. The hip joints outside every loop are dropped, and the report says so.
"""),
    code(r"""
cassie = gasing.read_urdf(ROBOTS / "cassie_like" / "robot.urdf", ROBOTS / "cassie_like" / "robot.yaml")
print([m.name for m in cassie.mechanisms], "dropped:", cassie.dropped)
for m in cassie.mechanisms:
    a = gasing.analyze(m.mechanism)
    print(m.name, "essential factor:", len(a.condition.as_ordered_terms()), "terms in", sorted(map(str, a.condition.free_symbols)))
"""),
]


NOTEBOOKS = {"01_four_bar.ipynb": FOUR_BAR, "02_rrprr_3sps.ipynb": RRPRR, "03_regions.ipynb": REGIONS,
             "04_bring_your_robot.ipynb": BRING, "05_clearance.ipynb": CLEARANCE}


def notebook(cells):
    """An unexecuted notebook with fixed cell ids."""
    nb = nbformat.v4.new_notebook()
    nb.metadata = {"kernelspec": dict(KERNEL), "language_info": {"name": "python"}}
    for i, (kind, source, meta) in enumerate(cells):
        if kind == "markdown":
            cell = nbformat.v4.new_markdown_cell(source)
        else:
            cell = nbformat.v4.new_code_cell(source)
            if meta:
                cell.metadata["gasing"] = dict(meta)
        cell.id = f"cell-{i:02d}"
        nb.cells.append(cell)
    return nb


def execute(nb, timeout=300):
    """Execute a notebook in this directory (in place) and return it."""
    from nbclient import NotebookClient

    client = NotebookClient(
        nb,
        timeout=timeout,
        kernel_name=KERNEL["name"],
        record_timing=False,
        coalesce_streams=True,
        resources={"metadata": {"path": str(HERE)}},
    )
    client.execute()
    nb.metadata["gasing"] = {"small": os.environ.get("CI") == "true"}  # the sizes it ran at
    return nb


def figures(nb):
    """``{file name: PNG bytes}`` of the cells tagged as README pictures."""
    out = {}
    for cell in nb.cells:
        name = cell.get("metadata", {}).get("gasing", {}).get("figure")
        if not name:
            continue
        pngs = [o["data"]["image/png"] for o in cell.get("outputs", ()) if "image/png" in o.get("data", {})]
        if not pngs:
            raise RuntimeError(f"cell {cell.id} is tagged with figure {name!r} but shows no PNG")
        out[name] = base64.b64decode(pngs[-1])
    return out


def sources(nb):
    return [(c.cell_type, c.source) for c in nb.cells]


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="compare the committed sources with this file")
    parser.add_argument("--no-execute", action="store_true", help="write the sources without executing")
    parser.add_argument("names", nargs="*", metavar="NOTEBOOK", help="only these notebooks (default: all)")
    args = parser.parse_args(argv)
    status = 0
    unknown = set(args.names) - set(NOTEBOOKS)
    if unknown:
        parser.error(f"unknown notebook(s): {', '.join(sorted(unknown))}")
    for name, cells in NOTEBOOKS.items():
        if args.names and name not in args.names:
            continue
        path = HERE / name
        nb = notebook(cells)
        if args.check:
            if not path.exists() or sources(nbformat.read(path, as_version=4)) != sources(nb):
                print(f"{name}: sources differ from notebooks/build.py; run python notebooks/build.py")
                status = 1
            continue
        if not args.no_execute:
            execute(nb)
            FIGURES.mkdir(exist_ok=True)
            for fig, data in figures(nb).items():
                (FIGURES / fig).write_bytes(data)
        nbformat.write(nb, path)
        print(f"wrote {path.relative_to(HERE.parent)}")
    return status


if __name__ == "__main__":
    sys.exit(main())
