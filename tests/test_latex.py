"""Generated LaTeX compiles with pdflatex, and nothing runs off the page: every committed
.tex and the standalone document of every bundled mechanism, the logs parsed for
Overfull boxes. The line breaker keeps every symbol of a formula."""

import re
import subprocess
from pathlib import Path

import pytest
import sympy as sp
from tools import require_tool

import gasing
from gasing import cli, models
from gasing.export import latex, linebreak

ROOT = Path(__file__).resolve().parent.parent
COMMITTED = sorted(p for p in ROOT.glob("**/*.tex") if not any(part.startswith(".") or part in ("_build", "build")
                                                                 for part in p.relative_to(ROOT).parts))
OVERFULL = re.compile(r"^Overfull \\hbox \(([0-9.]+)pt too wide\)", re.M)
TOLERANCE_PT = 1.0


def compile_tex(path, workdir):
    pdflatex = require_tool("pdflatex", "apt-get install texlive-latex-base texlive-latex-recommended")
    done = subprocess.run(
        [pdflatex, "-interaction=nonstopmode", "-halt-on-error", "-output-directory", str(workdir), str(path)],
        capture_output=True, text=True, timeout=300, cwd=workdir,
    )
    log = (workdir / (path.stem + ".log")).read_text(encoding="latin-1")
    assert done.returncode == 0, f"{path.name} does not compile:\n" + "\n".join(
        line for line in log.splitlines() if line.startswith("!")
    )
    return log


def overfull(log):
    return [float(x) for x in OVERFULL.findall(log) if float(x) > TOLERANCE_PT]


def test_committed_tex_files_were_found():
    assert {p.name for p in COMMITTED} >= {"four_bar.tex", "rrprr_3sps.tex", "planar_3rrr.tex"}


@pytest.mark.parametrize("path", COMMITTED, ids=lambda p: str(p.relative_to(ROOT)))
def test_committed_tex_compiles_within_the_margins(path, tmp_path):
    log = compile_tex(path, tmp_path)
    assert not overfull(log), f"{path.name}: Overfull \\hbox of {overfull(log)} pt"
    assert (tmp_path / (path.stem + ".pdf")).stat().st_size > 1000


@pytest.mark.slow
@pytest.mark.parametrize("name", list(models.BUNDLED))
def test_derive_latex_document_of_every_bundled_mechanism_compiles(name, tmp_path, capsys):
    path = tmp_path / f"{name}.tex"
    assert cli.main(["derive", name, "--format", "latex", "-o", str(path)]) == 0
    log = compile_tex(path, tmp_path)
    assert not overfull(log), f"{name}: Overfull \\hbox of {overfull(log)} pt"


def test_a_long_polynomial_breaks_into_lines_that_fit(tmp_path):
    x, y, z, w = sp.symbols("x y z w")
    t = sp.Symbol("theta_1")
    poly = sp.expand((x * sp.cos(t) + 3 * y * sp.sin(t) - 2 * z + w**2 + sp.Rational(7, 3)) ** 4)
    assert len(poly.args) > 60
    body = latex.polynomial_latex(poly)
    assert body.count(r"\\") > 10
    doc = "\n".join([r"\documentclass{article}", r"\usepackage{amsmath}", r"\usepackage[a4paper,margin=2cm]{geometry}",
                     r"\allowdisplaybreaks", r"\begin{document}", body,
                     linebreak.display(r"\left(" + sp.latex(poly) + r"\right) e_{12} = 0", tag="99"),
                     r"\end{document}"])
    path = tmp_path / "long.tex"
    path.write_text(doc)
    log = compile_tex(path, tmp_path)
    assert not overfull(log)


def _normal(text):
    text = re.sub(r"\\[bB]ig([lr])", lambda m: r"\left" if m.group(1) == "l" else r"\right", text)
    return re.sub(r"\s+|\{\}(?=[+=-])|&|\\qquad|\\\\", "", text)


@pytest.mark.parametrize("width", [60.0, 150.0, 440.0])
def test_line_breaking_keeps_every_symbol(width):
    an = gasing.analyze(models.four_bar())
    for source in [sp.latex(an.condition), latex.factored_latex(an), *(sp.latex(c) for c in an.constraint),
                   r"a \left(x + y\right) = \left(b + \frac{1}{2}\right) e_{3} ;\quad c = 1"]:
        lines = linebreak.break_lines(source, width)
        assert _normal("".join(lines)) == _normal(source)
        if width >= 150:
            assert all(linebreak.width(line) <= width for line in lines)


def test_constraint_equations_are_one_compact_block():
    an = gasing.analyze(models.four_bar())
    text = latex.equations_latex(an)
    section = text[text.index("Constraint singularity"):text.index("Loop closures")]
    assert section.count(r"\begin{align*}") == 1 and r"\begin{multline*}" not in section
    assert section.count("= 0") == len(an.constraint)


def test_a_polynomial_too_long_to_print_says_where_it_is(monkeypatch):
    monkeypatch.setattr(latex, "MAX_TERMS", 2)
    text = latex.equations_latex(gasing.analyze(models.four_bar()))
    assert "$F$ has 3 terms, more than 2" in text  # the essential factor, by its name
    assert r"\texttt{gasing derive four\_bar --format json}" in text and "TARGET" not in text


# -- every factor shown and named, once (gasing.export.factored) ---------------------------------

from hypothesis import given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

from gasing.export import factored  # noqa: E402

FAST = ["four_bar", "rrprr_3sps", "schoenflies_rrrp_3ups", "tsai_3upu", "three_rps", "planar_five_bar"]


def _at_rational_angles(expr, angles, seed, symbols):
    """expr with every sin/cos of a sum expanded, each angle at a rational point of the
    circle (tan(θ/2) = t) and every other symbol at a rational: an exact number."""
    import random

    rng = random.Random(seed)
    subs = {}
    for a in angles:
        t = sp.Rational(rng.randint(-9, 9), rng.randint(1, 9))
        subs[sp.sin(a)] = 2 * t / (1 + t**2)
        subs[sp.cos(a)] = (1 - t**2) / (1 + t**2)
    others = {s: sp.Rational(rng.randint(1, 9), rng.randint(1, 5)) for s in sorted(symbols, key=str) if s not in angles}
    return sp.expand(sp.expand(sp.expand_trig(expr)).xreplace(subs).xreplace(others))


@pytest.mark.slow
@pytest.mark.parametrize("name", FAST)
def test_the_shown_factors_multiply_to_the_factors_of_the_analysis(name):
    an = gasing.analyze(models.bundled(name))
    shown = factored.shown_factors(an.factors)
    product = sp.Mul(*[s.expr ** s.power for s in shown])  # the folded forms, as printed
    expected = sp.Mul(*[f.expr ** f.multiplicity for f in an.factors])
    angles = [v for v, var in zip(an.variables, an.mechanism.variables) if var.kind == "angle"]
    symbols = product.free_symbols | expected.free_symbols
    for seed in range(3):
        values = [_at_rational_angles(e, angles, seed, symbols) for e in (product, expected)]
        assert values[0] - values[1] == 0 and values[1].is_number and values[1] != 0, (name, seed)
    # each distinct factor once, and the powers add up to the multiplicities of an.factors
    assert len({s.original for s in shown}) == len(shown)
    assert sum(s.power for s in shown) == sum(f.multiplicity for f in an.factors)


@pytest.mark.slow
def test_repeated_factors_are_one_power_and_named_factors_are_printed_once():
    an = gasing.analyze(models.bundled("schoenflies_rrrp_3ups"))
    product = factored.product_latex(factored.shown_factors(an.factors))
    assert "d_{4}^{4}" in product and product.count("d_{4}") == 1  # three legs' d4 and the essential d4
    text = latex.equations_latex(an)
    import re

    assert len(re.findall(r"^&?F = ", text, flags=re.M)) == 1  # F defined once, in full
    assert "The essential condition is $d_{4} \\, F = 0$" in text  # and named, not printed again
    assert "constant: constant" not in text and "terms, below" not in text
    assert "$r_{p} = 0$" in text and "r\\_p = 0" not in text  # a design factor's zero in math
    assert "${}^{2}S_{1}$" in text  # joint 2S.1 as the paper writes it


@pytest.mark.slow
def test_the_paper_s_polynomial_is_printed_once():
    an = gasing.analyze(models.bundled("rrprr_3sps"))
    text = latex.equations_latex(an)
    assert "$F$ is the polynomial of Eq.~(27) (58 terms)." in text
    assert "The essential condition is $F = 0$ (58 terms, above)." in text
    # one 58-term block: Eq. (27)'s; a term of it appears once
    term = r"2 d_{3} r_{b} \sin^{2}{\left(\theta_{1} \right)} \sin{\left(\theta_{4} \right)} \sin^{2}{\left(\theta_{5} \right)}"
    assert text.count(term) == 1


def test_four_bar_equation_18_keeps_c_with_its_definition_and_20_is_a_chain():
    text = latex.equations_latex(gasing.analyze(models.four_bar()))
    eq18 = text[text.index("Eq.~(18)"):text.index("Eq.~(19)")]
    assert not any(line.rstrip(" \\").endswith("c") for line in eq18.splitlines())
    eq20 = text[text.index("Eq.~(20)"):text.index("Eq.~(21)")]
    assert eq20.count("\\\\ = ") + eq20.count("{}= ") >= 3 or eq20.count("= ") >= 3


angle_names = st.sampled_from(["theta1", "theta2", "theta3"])


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.integers(-3, 3), angle_names, angle_names, st.booleans(), st.sampled_from([0, 1, 2])),
                min_size=1, max_size=6))
def test_folding_sin_cos_sums_is_exact(terms):
    d = sp.Symbol("d")
    expr = 0
    for c, x, y, sine, k in terms:
        x, y = sp.Symbol(x), sp.Symbol(y)
        expr += c * d**k * (sp.sin(x) * sp.cos(y) if sine else sp.cos(x) * sp.cos(y))
        expr += c * d**k * (sp.cos(x) * sp.sin(y) if sine else -sp.sin(x) * sp.sin(y))
    expr = sp.expand(expr)
    folded = factored.fold_trig(expr)
    assert sp.expand(sp.expand_trig(folded) - expr) == 0
    assert len(sp.Add.make_args(folded)) <= max(1, len(sp.Add.make_args(expr)))


def test_the_four_bar_condition_folds_to_a_sine_of_a_sum():
    t1, t2, a, d = sp.symbols("theta1 theta2 a d")
    expr = -a * sp.sin(t2) + d * sp.sin(t1) * sp.cos(t2) + d * sp.sin(t2) * sp.cos(t1)
    assert factored.fold_trig(expr) == -a * sp.sin(t2) + d * sp.sin(t1 + t2)


@pytest.mark.slow
def test_meanings_and_labels_are_math_not_text():
    """Issue #20: "r_p = 0", "l2 = 0", "1S2" and "|C - D| = c" were printed as text."""
    text = latex.text
    assert factored.meaning_latex("degenerate design where r_p = 0", text) == "degenerate design where $r_{p} = 0$"
    assert factored.meaning_latex("degenerate design where l2 = 0", text) == "degenerate design where $l_{2} = 0$"
    assert factored.meaning_latex("leg 1 singular (joints 1S2, 2S.1 dependent)", text) == (
        "leg 1 singular (joints ${}^{1}S_{2}$, ${}^{2}S_{1}$ dependent)")
    assert factored.label_latex("|C - D| = c", text) == r"$\lvert C - D\rvert = c$"
    document = latex.equations_latex(gasing.analyze(models.four_bar()))
    assert "constant: constant" not in document and r"$\lvert C - D\rvert = c$" in document
