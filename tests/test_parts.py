"""The parts behind the Analysis façade: each result prints itself through sympy's printing
protocol, the façade only delegates, and the parts say clearly what they cannot do."""

from __future__ import annotations

import ast
import inspect
import textwrap

import pytest
import sympy as sp

import gasing
from gasing import analysis as facade
from gasing import models
from gasing.errors import NoSingleConditionError
from gasing.singularity.conditions import Conditions

FIG4A = {"theta1": 0, "theta2": 0, "d3": 1.5, "theta4": 0, "theta5": 0}


@pytest.fixture(scope="module")
def four_bar():
    return gasing.analyze(models.four_bar())


def test_conditions_print_as_equations(four_bar):
    """``sp.latex`` / ``sp.sstr`` of the factor report give the condition ``= 0``."""
    report = four_bar.report
    assert isinstance(report, Conditions)
    assert sp.latex(report) == sp.latex(sp.Eq(four_bar.condition, 0))
    assert sp.sstr(report) == sp.sstr(four_bar.condition) + " = 0"
    assert report._repr_latex_() == four_bar._repr_latex_()


def test_a_factor_prints_its_expression_and_meaning(four_bar):
    design = next(f for f in four_bar.factors if f.kind == "design")
    assert sp.latex(design) == rf"\left({sp.latex(design.expr)}\right)\ \text{{— design: {design.meaning}}}"
    assert sp.sstr(design) == f"({design.expr})  # design: {design.meaning}"
    assert design._repr_latex_() == "$" + sp.latex(design) + "$"


def test_the_fig4a_twist_prints_as_a_rotation():
    an = gasing.analyze(models.rrprr_3sps(), numeric=True)
    tw = an.uncontrollable_twist(FIG4A)
    assert sp.sstr(tw).startswith("rotation: pitch 0, axis (")  # Fig. 4a: a pure rotation
    assert "through (0, 0, 3)" in sp.sstr(tw)  # through (0, 0, 2 d3)
    assert sp.latex(tw).startswith(r"\text{rotation}:\ h = 0")


def test_the_facade_only_delegates():
    """Every member of Analysis is at most two statements (a part does the work)."""
    long = []
    for name, member in vars(facade.Analysis).items():
        func = getattr(member, "func", None) or getattr(member, "fget", None) or member
        if not inspect.isfunction(func) or name == "__init__":
            continue
        body = ast.parse(textwrap.dedent(inspect.getsource(func))).body[0].body
        statements = [s for s in body if not (isinstance(s, ast.Expr) and isinstance(s.value, ast.Constant))]
        if len(statements) > 2:
            long.append(name)
    assert not long, long


def test_solving_a_redundantly_actuated_mechanism_says_there_is_no_single_condition():
    an = gasing.analyze(models.bundled("planar_4rrr"), numeric=True)
    assert an.redundancy == "actuation" and an.condition_element is None
    with pytest.raises(NoSingleConditionError, match="conditions"):
        an.solve("theta1", {"theta2": 0.1, "theta3": 0.2})
