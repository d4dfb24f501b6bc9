"""Rich display in Jupyter: HTML tables that say what the results say, escaped; a PNG
drawing of an analysed mechanism, at a configuration on its loop closures."""

import html

import pytest

import gasing
from gasing import models
from gasing.export import display


@pytest.fixture(scope="module")
def four_bar():
    return gasing.analyze(models.four_bar())


def test_analysis_html_lists_every_factor_by_name_in_mathml(four_bar):
    text = four_bar._repr_html_()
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


def test_the_analysis_is_one_display_with_its_drawing(four_bar):
    pytest.importorskip("matplotlib")
    text = four_bar._repr_html_()
    assert text.count("<img src='data:image/png;base64,") == 1
    config = display.mechanism_configuration(four_bar)
    caption = text.split("<figcaption>")[1].split("</figcaption>")[0]
    assert all(name in caption for name in config)  # the drawing says which configuration it shows


def test_long_factors_are_folded_away_not_dropped():
    an = gasing.analyze(models.rrprr_3sps())
    text = an._repr_html_()
    assert "<details><summary>58 terms</summary>" in text
    inside = text.split("<details><summary>58 terms</summary>")[1].split("</details>")[0]
    assert inside.count("<mo>+</mo>") + inside.count("<mo>-</mo>") >= 50  # the 58 terms, written out


def test_repeated_factors_are_one_row_with_their_power():
    an = gasing.analyze(models.bundled("schoenflies_rrrp_3ups"))
    text = display.analysis_html(an, picture=False)
    assert "<msup><mrow><msub><mi>d</mi><mi>4</mi></msub></mrow><mn>4</mn></msup>" in text  # d4^4, not d4 d4 d4 d4
    assert "<sup>2</sup>S<sub>1</sub>" in text  # joint 2S.1 as the paper writes it


def test_free_text_is_escaped(four_bar):
    evil = models.four_bar()
    import dataclasses

    evil = dataclasses.replace(evil, description="<script>alert(1)</script> & co")
    text = display.analysis_html(gasing.analyze(evil))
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
