"""Every API entry point, fed junk, answers or raises a gasing error that is also the right
built-in (issue #18, "Inputs: every documented error type on every API entry point,
subclassing both GasingError and the right built-in").

Hypothesis draws each argument from a grammar of hostile values (wrong types, non-finite and
huge numbers, unknown names, strings, bytes, nested containers) and calls the public methods of
an Analysis with them: whatever the value, the call returns or raises a GasingError whose
message is one line, and never a bare TypeError, KeyError, IndexError, ValueError, ZeroDivisionError,
AttributeError, OverflowError, RecursionError or numpy's LinAlgError.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import gasing
from gasing.errors import GasingError

NAMES = ["theta1", "theta2", "a", "b", "zz", "", "__class__", "theta1\x1b[2J"]

_SCALARS = st.one_of(
    st.none(), st.booleans(), st.integers(-10**30, 10**30),
    st.floats(allow_nan=True, allow_infinity=True), st.sampled_from([0.0, -0.0, 1e-300, 1e308, 0.3, 2.5]),
    st.text(max_size=8), st.binary(max_size=4), st.sampled_from(["0.3", "pi/4", "1e400", "1٠5", "a**100"]),
    st.just(object()), st.just(np.nan), st.just(np.float64(0.2)), st.just(np.array(["a"])),
)
_VALUES = st.recursive(_SCALARS, lambda kids: st.one_of(
    st.lists(kids, max_size=4), st.tuples(kids, kids),
    st.dictionaries(st.sampled_from(NAMES), kids, max_size=3)), max_leaves=6)
_CONFIGS = st.one_of(_VALUES, st.dictionaries(st.sampled_from(NAMES), _VALUES, max_size=4),
                     st.fixed_dictionaries({"theta1": _SCALARS, "theta2": _SCALARS}))

#: The public entry points that take values from outside, as (name, call(analysis, value)).
CALLS = [
    ("evaluate", lambda an, v: an.evaluate(v)),
    ("is_singular", lambda an, v: an.is_singular(v)),
    ("is_singular tol", lambda an, v: an.is_singular({"theta1": 0.3, "theta2": 2.0}, tol=v)),
    ("uncontrollable_twist", lambda an, v: an.uncontrollable_twist(v)),
    ("screws_at", lambda an, v: an.screws_at(v)),
    ("assemble", lambda an, v: an.assemble(v)),
    ("solve", lambda an, v: an.solve(v)),
    ("solve fixed", lambda an, v: an.solve("theta1", v)),
    ("joint_names", lambda an, v: an.joint_names(v)),
    ("duals", lambda an, v: an.duals(v)),
    ("blade_of_nonfreedom", lambda an, v: an.blade_of_nonfreedom(v)),
    ("wrenches_of_constraint", lambda an, v: an.wrenches_of_constraint(v)),
    ("joint_rates config", lambda an, v: an.joint_rates(v, [0, 0, 1, 0, 0, 0])),
    ("joint_rates twist", lambda an, v: an.joint_rates({"theta1": 0.3, "theta2": 2.0}, v)),
    ("lambdify which", lambda an, v: an.lambdify(v)),
    ("lambdified", lambda an, v: an.lambdify()(v, 0.2)),
    ("terms", lambda an, v: an.terms(v)),
    ("symbol", lambda an, v: an.symbol(v)),
    ("certify box", lambda an, v: an.certify(v, depth=1)),
    ("certify depth", lambda an, v: an.certify({"theta1": (0.2, 0.3), "theta2": (1.9, 2.0)}, depth=v)),
    ("certify kinds", lambda an, v: an.certify({"theta1": (0.2, 0.3), "theta2": (1.9, 2.0)}, depth=1, kinds=v)),
    ("check_path", lambda an, v: an.check_path(v)),
    ("check_path resolution", lambda an, v: an.check_path([[0.3, 2.0], [0.31, 2.0]], resolution=v)),
]

#: The errors a caller must never see bare.
RAW = (TypeError, KeyError, IndexError, ValueError, ZeroDivisionError, AttributeError, OverflowError, RecursionError,
       np.linalg.LinAlgError)


@pytest.fixture(scope="module")
def four_bar_numeric():
    return gasing.analyze(gasing.models.four_bar(), numeric=True)


def _check(call, an, value):
    try:
        call(an, value)
    except GasingError as e:
        builtins = [b for b in type(e).__mro__ if b.__module__ == "builtins"
                    and b not in (Exception, BaseException, object)]
        assert builtins, f"{type(e).__name__} subclasses no built-in error"
        assert "\n" not in str(e) and "\x1b" not in str(e), repr(str(e))
    except RAW as e:  # pragma: no cover - the failure being tested for
        raise AssertionError(f"{type(e).__name__} that is no GasingError: {e}") from e


@pytest.mark.slow
@pytest.mark.parametrize("name, call", CALLS, ids=[c[0] for c in CALLS])
@settings(max_examples=40, deadline=None, derandomize=True, database=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])
@given(value=_CONFIGS)
def test_junk_into_every_entry_point_is_a_gasing_error(four_bar_numeric, name, call, value):
    _check(call, four_bar_numeric, value)


@pytest.mark.parametrize("name, call", CALLS, ids=[c[0] for c in CALLS])
@pytest.mark.parametrize("value", [None, "zz", math.nan, {"theta1": "x", "theta2": 0}, [1, 2], b"\x00", 10**400],
                         ids=["None", "zz", "nan", "dict", "list", "bytes", "10**400"])
def test_a_few_junk_values_into_every_entry_point(four_bar_numeric, name, call, value):
    """The same check on fixed values, in the fast suite."""
    _check(call, four_bar_numeric, value)
