"""The catalogue page of a redundantly actuated mechanism (planar_4rrr, issue #20): its
polynomials listed, each said what it is — the minor of the legs' wrenches without one leg's
drive — and that claim checked against the independent numpy model (tests/independent_catalogue.py):
each P_i is ± the 3×3 determinant of the other three legs' forces along their distal links."""

import numpy as np
import pytest
import sympy as sp
from independent_catalogue import Planar4RRR
from test_docs import docs_extension

import gasing

pytest.importorskip("sphinx")


def _forces(model, q):
    """Each leg's force along its distal link B_j C_j, planar (f_x, f_y, moment about the origin)."""
    bs, cs = model.distal_lines(q)
    rows = []
    for b, c in zip(bs, cs):
        u = (c - b) / np.linalg.norm(c - b)
        rows.append([u[0], u[1], c[0] * u[1] - c[1] * u[0]])
    return np.array(rows)


@pytest.mark.slow
def test_each_polynomial_of_the_4rrr_is_the_minor_its_page_says():
    docs = docs_extension()
    an = gasing.analyze(gasing.models.bundled("planar_4rrr"))
    page = "\n".join(docs.redundant_section(an, "planar_4rrr"))
    legs = [leg.name for leg in an.derivation.legs]
    left_out = [docs._left_out(an, c) for c in an.conditions]
    assert sorted(left_out) == sorted(legs)  # four minors, each without a different leg
    for i, leg in enumerate(left_out, 1):
        others = ", ".join(x for x in legs if x != leg)
        assert f"$P_{{{i}}}$, the minor of legs {others}: it vanishes where the mechanism with leg {leg}'s" in page
    assert "meet in one point, or are all parallel" in page
    model = Planar4RRR()
    rng = np.random.default_rng(3)
    functions = [sp.lambdify(an.variables, c, "numpy") for c in an.conditions]
    checked = 0
    while checked < 3:
        q = model.chart(model.home + rng.uniform(-0.3, 0.3, 3))
        if q is None:
            continue
        forces = _forces(model, q)
        for f, leg in zip(functions, left_out):
            det = np.linalg.det(np.delete(forces, legs.index(leg), axis=0))
            assert abs(abs(f(*q)) - abs(det)) < 1e-9 * max(1.0, abs(det)), leg
        checked += 1


@pytest.mark.slow
def test_every_polynomial_of_the_4rrr_is_on_its_page_in_full(tmp_path):
    # typeset on the page, or (beyond PAGE_TERMS) a text file beside it, linked: never left out
    import re

    docs = docs_extension()
    an = gasing.analyze(gasing.models.bundled("planar_4rrr"))
    page = "\n".join(docs.redundant_section(an, "planar_4rrr", tmp_path))
    assert "not printed here" not in page
    files = re.findall(r"\{download\}`in full, as text <([^>]+)>`", page)
    big = [c for c in an.conditions if len(sp.Add.make_args(c)) > docs.PAGE_TERMS]
    assert big and len(files) == len(big)  # P4 (1103 terms) is linked, the others typeset
    for name, c in zip(files, big):
        text = (tmp_path / name).read_text(encoding="utf-8")  # our own output, read back in a test
        symbols = {str(x): x for x in c.free_symbols}  # the analysis' symbols (real), not new ones
        assert sp.expand(sp.parse_expr(text, local_dict=symbols) - c) == 0
