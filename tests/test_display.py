"""Rich display in Jupyter: HTML tables that say what the results say, escaped; a PNG
drawing of an analysed mechanism, at a configuration on its loop closures."""

import html

import numpy as np
import pytest

import gasing
from gasing import models
from gasing.export import display


@pytest.fixture(scope="module")
def four_bar():
    return gasing.analyze(models.four_bar())


def test_analysis_html_lists_every_factor_by_name_in_mathml(four_bar):
    text = display.analysis_html(four_bar, picture=False)
    for f in four_bar.factors:
        assert html.escape(f.meaning) in text or f.kind == "constant"
    assert f"{four_bar.terms()} terms" in text
    assert "|C - D| = c" in text
    assert "3 polynomials" in text
    # the condition reads without MathJax: MathML, no TeX delimiters
    assert "<math" in text and "\\(" not in text and "\\[" not in text
    # -b F = 0, and F in full, folded: -a sin(θ2) + d sin(θ1 + θ2)
    assert "<mi>F</mi><mo>=</mo><mn>0</mn>" in text
    assert "<mrow><msub><mi>&#952;</mi><mi>1</mi></msub><mo>+</mo><msub><mi>&#952;</mi><mi>2</mi></msub></mrow>" in text
    # the sizes of the conditions are rows of the factor table: one table, its columns aligned
    assert text.count("<table>") == 1 and text.index("essential condition") < text.index("</table>")


@pytest.mark.slow
def test_the_analysis_is_one_display_with_its_drawing(four_bar):
    pytest.importorskip("matplotlib")
    text = four_bar._repr_html_()
    assert text.count("<img src='data:image/png;base64,") == 1
    config = display.mechanism_configuration(four_bar)
    caption = text.split("<figcaption>")[1].split("</figcaption>")[0]
    assert all(name in caption for name in config)  # the drawing says which configuration it shows


@pytest.mark.slow
def test_long_factors_are_folded_away_not_dropped():
    an = gasing.analyze(models.rrprr_3sps())
    text = display.analysis_html(an, picture=False)
    assert "<details><summary>58 terms</summary>" in text
    inside = text.split("<details><summary>58 terms</summary>")[1].split("</details>")[0]
    assert inside.count("<mo>+</mo>") + inside.count("<mo>-</mo>") >= 50  # the 58 terms, written out


@pytest.mark.slow
def test_repeated_factors_are_one_row_with_their_power():
    an = gasing.analyze(models.bundled("schoenflies_rrrp_3ups"))
    text = display.analysis_html(an, picture=False)
    assert "<msup><mrow><msub><mi>d</mi><mi>4</mi></msub></mrow><mn>4</mn></msup>" in text  # d4^4, not d4 d4 d4 d4
    assert "<sup>2</sup>S<sub>1</sub>" in text  # joint 2S.1 as the paper writes it


def test_free_text_is_escaped(four_bar):
    evil = models.four_bar()
    import dataclasses

    evil = dataclasses.replace(evil, description="<script>alert(1)</script> & co")
    text = display.analysis_html(gasing.analyze(evil), picture=False)
    assert "<script>" not in text and "&lt;script&gt;" in text and "&amp; co" in text


def test_factor_and_twist_tables(four_bar):
    f = four_bar.factors[1]
    assert f._repr_html_().count("<tr>") == 2 and "<mi>b</mi>" in display.factor_html(f)
    an = gasing.analyze(models.rrprr_3sps(), numeric=True)
    tw = an.uncontrollable_twist({"theta1": 0, "theta2": 0, "d3": 1.5, "theta4": 0, "theta5": 0})
    text = tw._repr_html_()
    assert "rotation" in text and "<td>0</td>" in text  # Fig. 4a: a pure rotation, pitch 0
    assert "(1, 0, 0)" in text or "(-1, 0, 0)" in text  # about a line parallel to x
    assert "(0, 0, 3)" in text  # through (0, 0, 2 d3)


@pytest.mark.parametrize("name", ["four_bar", "rrprr_3sps"])
def test_configuration_to_draw_is_on_the_closures(name):
    an = gasing.analyze(models.bundled(name), numeric=True)
    config = display.mechanism_configuration(an)
    assert config is not None and set(config) == {v.name for v in an.mechanism.variables}
    values = {v: config[v.name] for v in an.variables}
    for label, c in an.closures:
        assert abs(float(c.subs(values).subs(an.parameters))) < 1e-9, label


def test_analysis_renders_as_png():
    pytest.importorskip("matplotlib")
    png = gasing.analyze(models.four_bar(), numeric=True)._repr_png_()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 2000
    assert png == gasing.analyze(models.four_bar(), numeric=True)._repr_png_()  # deterministic


def test_no_png_without_matplotlib(monkeypatch):
    import builtins

    real = builtins.__import__

    def no_matplotlib(name, *args, **kwargs):
        if name == "matplotlib" or name.startswith("matplotlib."):
            raise ImportError(name)
        return real(name, *args, **kwargs)

    monkeypatch.setattr(builtins, "__import__", no_matplotlib)
    assert display.drawing_png(gasing.analyze(models.four_bar(), numeric=True)) is None
    assert gasing.analyze(models.four_bar(), numeric=True)._repr_png_() is None


@pytest.mark.slow  # about 1 s: the 3-RPS derived and drawn
def test_three_rps_draws():
    pytest.importorskip("matplotlib")
    png = gasing.analyze(models.three_rps(), numeric=True)._repr_png_()
    assert png is not None and png[:8] == b"\x89PNG\r\n\x1a\n"


# -- drawings: spherical about the centre, the working side, closed polygons, a legend ---------


@pytest.mark.slow
def test_a_spherical_mechanism_is_drawn_in_3d_about_its_centre():
    pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure

    from gasing.export import plot

    an = gasing.analyze(models.bundled("agile_eye"))
    config = display.mechanism_configuration(an)
    ax = Figure().add_subplot(projection="3d")
    plot.draw_spherical(an, config, ax=ax)
    axes = {line.get_gid(): line for line in ax.lines if (line.get_gid() or "").startswith("axis ")}
    assert len(axes) == 9  # three joints in each of three legs, none collapsed to a point
    screws = an.screws_at(config)
    for leg in screws.values():
        for name, s in leg.items():
            xs, ys, zs = axes[f"axis {name}"].get_data_3d()
            tip = np.array([xs[1], ys[1], zs[1]])
            u = np.asarray(s[:3], float) / np.linalg.norm(s[:3])
            assert abs(abs(tip @ u) - 1.15) < 1e-9  # along the joint's own axis, from the centre
    platform = next(line for line in ax.lines if line.get_gid() == "platform")
    xs, ys, zs = platform.get_data_3d()
    assert len(xs) == 4 and (xs[0], ys[0], zs[0]) == (xs[-1], ys[-1], zs[-1])  # a closed triangle


@pytest.mark.slow
@pytest.mark.parametrize("name", ["three_rps", "three_prs"])
def test_the_drawn_assembly_is_regular_with_the_platform_above_the_base(name):
    an = gasing.analyze(models.bundled(name))
    config = display.mechanism_configuration(an)
    assert display.working_side(an, config) > 0
    assert not an.evaluate(config)["singular"]


@pytest.mark.slow
def test_planar_platforms_are_closed_and_every_drawing_has_a_legend_and_its_configuration():
    pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure

    from gasing.export import plot

    an = gasing.analyze(models.bundled("planar_3rpr"))
    config = display.mechanism_configuration(an)
    ax = Figure().add_subplot()
    plot.draw_planar(an, config, ax=ax, forces=False, twist=None)
    assert sum(1 for line in ax.lines if line.get_gid() == "platform") == 3  # three sides, not two
    legend = plot.legend(ax)
    legs = {f"leg {leg.name}" for leg in an.mechanism.legs}  # each leg in its own colour, named
    assert {t.get_text() for t in legend.get_texts()} >= {"platform", "base joint"} | legs
    assert "x = 1.5" in ax.get_title()


# -- a Factor's and the Conditions' own tables read without MathJax (issue #20) ----------------


@pytest.mark.slow
def test_factor_and_conditions_tables_are_mathml_not_tex():
    an = gasing.analyze(models.rrprr_3sps())
    for text in [f._repr_html_() for f in an.factors] + [an.report._repr_html_()]:
        assert "\\(" not in text and "\\[" not in text and "\\frac" not in text and "<math" in text
    table = an.report._repr_html_()
    # every factor written out, the 58-term one folded away in a <details>, not counted only
    assert table.count("<math") == len(an.factors) and "<details><summary>58 terms</summary>" in table
    inside = table.split("<details><summary>58 terms</summary>")[1].split("</details>")[0]
    assert inside.count("<mo>+</mo>") + inside.count("<mo>-</mo>") >= 50
    assert "<sup>2</sup>S<sub>1</sub>" in table  # joint 2S.1 as the paper writes it


@pytest.mark.slow
def test_figures_of_several_panels_share_one_legend_below_equal_panels():
    """Fig. 1a, 1b, 2 side by side (notebook 01): the three panels the same size although
    Fig. 2's linkage is flat, one legend below them naming every kind of thing drawn, and
    none inside a panel (a legend there covers the drawing)."""
    pytest.importorskip("matplotlib")
    from matplotlib.figure import Figure

    from gasing import paper
    from gasing.export import plot

    an = gasing.analyze(models.four_bar())
    configs = [paper.fig1b_configuration(an), paper.fig2_configuration(an)]
    fig = Figure(figsize=(11, 4.4))
    axes = fig.subplots(1, 2)
    for ax, config in zip(axes, configs):
        plot.draw_planar(an, config, ax=ax)
        assert ax.get_legend() is not None
    legend = plot.figure_legend(fig)
    assert all(ax.get_legend() is None for ax in axes) and fig.legends == [legend]
    names = {t.get_text() for t in legend.get_texts()}
    assert {"leg 1", "leg 2", "platform", "base joint", "joint", "driven joint",
            "centre of the uncontrollable twist"} <= names
    assert any("wrench of constraint" in n for n in names)
    fig.draw_without_rendering()
    boxes = [ax.get_window_extent() for ax in axes]
    assert abs(boxes[0].width - boxes[1].width) < 1 and abs(boxes[0].height - boxes[1].height) < 1
    below = legend.get_window_extent()
    assert all(below.y1 <= b.y0 for b in boxes)  # under the panels, on none of them
    for ax in axes:  # equal scales: a unit is as long across as up
        (x0, x1), (y0, y1), b = ax.get_xlim(), ax.get_ylim(), ax.get_window_extent()
        assert abs(b.width / (x1 - x0) - b.height / (y1 - y0)) < 1e-6 * b.width


@pytest.mark.slow
def test_numbers_print_as_a_reader_wants_them():
    """Issue #20: no 3.0000000000000018, no 9.85e-16 in a twist's table, its text or a
    drawing's caption: 4 significant digits, rounding noise as 0."""
    import re

    an = gasing.analyze(models.rrprr_3sps(), numeric=True)
    tw = an.uncontrollable_twist({"theta1": 0, "theta2": 0, "d3": 1.5, "theta4": 0, "theta5": 0})
    for text in (tw._repr_html_(), str(tw), tw._repr_latex_()):
        assert not re.search(r"\d\.\d{5,}", text) and not re.search(r"\de-\d", text), text
    html_text = display.analysis_html(gasing.analyze(models.four_bar()))
    caption = html_text.split("<figcaption>")[1].split("</figcaption>")[0]
    assert not re.search(r"\d\.\d{5,}", caption), caption
