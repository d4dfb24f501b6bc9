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
    assert "The essential condition has 3 terms, more than 2" in text
    assert r"\texttt{gasing derive TARGET --format json}" in text
