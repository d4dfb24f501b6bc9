"""The API validates its arguments at the boundary (issue #9, cases 5-9): gasing errors that
name what is wrong and what is allowed, subclassing the built-ins raised before."""

import math
import re
import warnings
from pathlib import Path

import independent
import numpy as np
import pytest
import sympy as sp

import gasing
from gasing import models, paper
from gasing.mechanism import Joint, Leg, Mechanism

DERIVATIONS = Path(__file__).resolve().parent.parent / "derivations"
FIG4A = {"theta1": 0.0, "theta2": 0.0, "d3": 1.5, "theta4": 0.0, "theta5": 0.0}


@pytest.fixture(autouse=True)
def no_warnings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # numpy RuntimeWarnings are failures here
        yield


@pytest.mark.parametrize("bad", [None, "four_bar", 3, ["four_bar"]])
def test_analyze_of_a_non_mechanism_is_a_type_error(bad):
    with pytest.raises(gasing.ArgumentTypeError) as err:
        gasing.analyze(bad)
    assert isinstance(err.value, TypeError) and isinstance(err.value, gasing.GasingError)
    assert "expected a gasing.Mechanism" in str(err.value) and "gasing.models.bundled" in str(err.value)
    if bad == "four_bar":
        assert "gasing.models.bundled('four_bar')" in str(err.value) and "read_spec" in str(err.value)


def test_analyze_of_a_spec_says_spec_mechanism():
    with pytest.raises(TypeError, match="spec.mechanism"):
        gasing.analyze(gasing.read_spec(DERIVATIONS / "four_bar.toml"))
    with pytest.raises(TypeError, match="numeric must be True or False"):
        gasing.analyze(models.four_bar(), numeric="yes")


def test_long_arguments_are_shortened():
    with pytest.raises(TypeError) as err:
        gasing.analyze("x" * 100_000)
    assert len(str(err.value)) < 500 and "more]" in str(err.value)


@pytest.fixture(scope="module")
def rr():
    return gasing.analyze(models.rrprr_3sps(), numeric=True)


@pytest.mark.parametrize("call", [
    lambda a: a.solve("nonexistent"),
    lambda a: a.solve_exact("zz"),
    lambda a: a.symbol("q"),
    lambda a: a.duals("9"),
])
def test_unknown_names_list_the_known_ones(rr, call):
    with pytest.raises(gasing.UnknownNameError) as err:
        call(rr)
    assert isinstance(err.value, KeyError)  # what was raised before
    message = str(err.value)
    assert not message.startswith("'")  # prints as it reads
    assert ("theta1, theta2, d3, theta4, theta5" in message) or ("legs: 1, 2, 3, 4" in message)


def test_configuration_values_take_the_command_lines_strings(rr):
    as_float = rr.evaluate({**FIG4A, "theta4": math.pi / 4})
    for value in ("pi/4", " pi/4 ", sp.pi / 4, np.float64(math.pi / 4), np.array(math.pi / 4)):
        assert rr.evaluate({**FIG4A, "theta4": value}) == as_float
    assert rr.evaluate({**FIG4A, "theta1": "0", "d3": 3 / 2}) == rr.evaluate(FIG4A)
    assert rr.evaluate({**FIG4A, "d3": "3/2"}) == rr.evaluate(FIG4A)


@pytest.mark.parametrize("value, error, match", [
    (float("nan"), gasing.ConfigurationError, "expected a finite number"),
    (float("inf"), gasing.ConfigurationError, "expected a finite number"),
    (1e200, gasing.ConfigurationError, "out of range"),
    (10**400, gasing.ConfigurationError, "finite"),
    ("1e200", gasing.ConfigurationError, "out of range"),
    ("__import__('os')", gasing.ConfigurationError, "unexpected character"),
    ("sqrt(-1)", gasing.ConfigurationError, "square root of a negative number"),
    ("sin(1)*sqrt(-2)", gasing.ConfigurationError, "square root of a negative"),
    ("x", gasing.ConfigurationError, "unknown name"),
    (None, gasing.ArgumentTypeError, "expected a number or an expression"),
    (True, gasing.ArgumentTypeError, "expected a number or an expression"),
    ([1.5], gasing.ArgumentTypeError, "expected a number or an expression"),
])
def test_bad_configuration_values(rr, value, error, match):
    with pytest.raises(error, match=match) as err:
        rr.evaluate({**FIG4A, "d3": value})
    assert "d3" in str(err.value) and "\n" not in str(err.value)
    assert isinstance(err.value, (ValueError, TypeError))


def test_solve_takes_the_same_values(rr):
    fixed = {"theta1": 0.3, "theta2": 0.2, "theta4": 0.2, "theta5": -0.3}
    as_strings = {"theta1": "0.3", "theta2": "1/5", "theta4": "0.2", "theta5": "-3/10"}
    assert rr.solve("d3", as_strings) == rr.solve("d3", fixed)
    with pytest.raises(gasing.ConfigurationError, match="out of range"):
        rr.solve("d3", {**fixed, "theta1": 1e300})
    with pytest.raises(gasing.ArgumentTypeError, match="expected a dict"):
        rr.solve("d3", [0.3])


def test_bad_configurations(rr):
    with pytest.raises(gasing.ArgumentTypeError, match="expected a dict"):
        rr.evaluate(None)
    with pytest.raises(gasing.UnknownNameError, match="variables are theta1") as err:
        rr.evaluate({**FIG4A, "zz": 1})
    assert isinstance(err.value, gasing.ConfigurationError)  # what it was before
    with pytest.raises(gasing.ConfigurationError, match="no value for theta5"):
        rr.evaluate({k: v for k, v in FIG4A.items() if k != "theta5"})


def test_the_largest_values_give_the_right_answer(rr):
    """Within the accepted range the verdict is right: Fig. 4a is singular for every d3 > 0."""
    for d3 in (1e-3, 1e3, 1e6):
        result = rr.evaluate({**FIG4A, "d3": d3})
        assert result["singular"] and result["leg_singular"] == []
    # and an independent rank test agrees away from it
    cfg = {"theta1": 0.3, "theta2": 0.2, "d3": 1e3, "theta4": 0.1, "theta5": 0.0}
    ours = rr.evaluate(cfg)["normalized"]
    theirs = independent.rrprr_scaled_gap(*cfg.values())  # the unit-free measure, by numpy alone
    assert math.isclose(ours, theirs, rel_tol=1e-5)


@pytest.mark.parametrize("tol", [-1, 0, 1, 2, float("nan"), "1e-7", 1e-300])
def test_tolerances_are_in_the_open_unit_interval(rr, tol):
    with pytest.raises(gasing.GasingError, match="between 1e-14 and 1"):
        rr.uncontrollable_twist(FIG4A, tol=tol)
    with pytest.raises(gasing.GasingError, match="between 1e-14 and 1"):
        rr.is_singular(FIG4A, tol=tol)


def test_read_spec_names_a_file_that_is_not_utf8(tmp_path):
    path = tmp_path / "latin1.toml"
    path.write_bytes('name = "Gosselin–Angeles"\ndescription = "é"\n'.encode().replace(b"\xc3\xa9", b"\xe9"))
    with pytest.raises(gasing.SpecError) as err:
        gasing.read_spec(path)
    assert str(err.value).startswith(f"{path}: not UTF-8 text (byte 0xe9 at offset ")
    assert "line 2" in str(err.value)
    bom = tmp_path / "bom.toml"
    bom.write_bytes(b"\xef\xbb\xbf" + (DERIVATIONS / "four_bar.toml").read_bytes())
    assert gasing.read_spec(bom).mechanism.name == "four_bar"


# -- joint rates -------------------------------------------------------------------


def _independent_leg1(cfg):
    return np.array(independent.rrprr_screws(*(cfg[k] for k in ("theta1", "theta2", "d3", "theta4", "theta5"))))


def test_joint_rates_take_the_twist_the_readme_shows(rr):
    """Fig. 4a: the uncontrollable twist as a Twist or as its 6-vector. The dummy of the
    RRPRR leg lies in its span there (D·S = 0), yet every leg can make this twist with its
    passive joints: the active and dummy rates are zero and the rates reproduce it."""
    twist = rr.uncontrollable_twist(FIG4A)
    rates = rr.joint_rates(FIG4A, twist)
    assert rates == rr.joint_rates(FIG4A, twist.screw) == rr.joint_rates(FIG4A, list(twist.screw))
    assert rr.evaluate(FIG4A)["leg_singular"] == []
    screws = _independent_leg1(FIG4A)
    leg1 = rates["1"]
    made = sum(leg1[f"1S{i + 1}"] * screws[i] for i in range(5))
    assert np.allclose(made, twist.screw, atol=1e-9)
    assert leg1["1S1"] == 0 and abs(leg1["1S3"]) < 1e-12 and leg1["1Sd"] == 0  # the actives rest
    for leg, joints in rates.items():
        screws_of = rr.screws_at(FIG4A)[leg]
        made = sum(r * np.asarray(screws_of[j]) for j, r in joints.items())
        assert np.allclose(made, twist.screw, atol=1e-9), leg


def test_a_twist_the_leg_cannot_make_where_its_dummy_is_in_its_span(rr):
    screws = _independent_leg1(FIG4A)
    outside = np.linalg.svd(screws)[2][-1]  # orthogonal to the five RRPRR screws
    with pytest.raises(gasing.DummyInSpanError) as err:
        rr.joint_rates(FIG4A, outside)
    assert isinstance(err.value, ZeroDivisionError) and isinstance(err.value, gasing.ConfigurationError)
    assert "1Sd" in str(err.value) and "leg '1'" in str(err.value) and err.value.leg == "1"


def test_joint_rates_at_a_leg_singularity_and_bad_twists(rr):
    cfg = {**FIG4A, "d3": 0.0}
    assert rr.evaluate(cfg)["leg_singular"]
    with pytest.raises(gasing.DegenerateLegError, match="leg '1' is itself singular"):
        rr.joint_rates(cfg, [1, 0, 0, 0, 0, 0])
    for bad, error in [("twist", gasing.ArgumentTypeError), ([1, 2, 3], gasing.ConfigurationError),
                       ([np.nan, 0, 0, 0, 0, 0], gasing.ConfigurationError), (None, gasing.ArgumentTypeError)]:
        with pytest.raises(error):
            rr.joint_rates(FIG4A, bad)


def test_joint_rates_agree_with_eq14_at_a_regular_configuration(rr):
    cfg = paper.fig4_configurations(rr)["b"]
    cfg = {**cfg, "d3": cfg["d3"] + 0.3}  # off the singularity
    screws = _independent_leg1(cfg)
    twist = np.array([0.3, -0.2, 0.5, 0.1, 0.4, -0.7])
    rates = rr.joint_rates(cfg, twist)["1"]
    full = np.vstack([screws, np.asarray(rr.screws_at(cfg)["1"]["1Sd"])])
    expected = np.linalg.solve(full.T, twist)  # independent: solve Σ ω_k S_k = V
    assert np.allclose([rates[n] for n in ("1S1", "1S2", "1S3", "1S4", "1S5", "1Sd")], expected, atol=1e-9)


# -- joint names -----------------------------------------------------------------------


def test_joint_names_are_unique_across_the_mechanism():
    fb = models.four_bar()
    rocker = fb.legs[0]
    clash = Leg("2", (Joint("R", "1S2", point=rocker.joints[0].point, axis=(0, 0, 1)),) + rocker.joints[1:])
    with pytest.raises(gasing.MechanismError) as err:
        Mechanism(**{**fb.__dict__, "legs": (clash,)})
    assert "'1S2'" in str(err.value) and "leg '1'" in str(err.value) and "leg '2'" in str(err.value)
    dummy = Joint("P", "1S1", role="dummy", axis=(1, 0, 0))
    with pytest.raises(gasing.MechanismError, match="'1S1' is used by leg '1' \\(twice\\)"):
        Mechanism(**{**fb.__dict__, "chain_dummies": (dummy,)})


def test_bundled_models_and_derivations_have_unique_joint_names():
    mechanisms = [models.bundled(n) for n in models.BUNDLED]
    mechanisms += [gasing.read_spec(p).mechanism for p in sorted(DERIVATIONS.glob("**/*.toml"))]
    for m in mechanisms:
        names = [el.name or el.variable.name for el in m.chain if getattr(el, "variable", None) is not None
                 and hasattr(el, "name")]  # joints (a free Translate/Rotate has a variable but no name)
        names += [j.name for j in m.chain_dummies] + [j.name for leg in m.legs for j in leg.joints]
        assert len(names) == len(set(names)), m.name


def test_a_spec_with_a_repeated_joint_name_names_both_legs(tmp_path):
    text = (DERIVATIONS / "four_bar.toml").read_text().replace('name = "2S2"', 'name = "1S2"')
    path = tmp_path / "clash.toml"
    path.write_text(text)
    with pytest.raises(gasing.SpecError) as err:
        gasing.read_spec(path)
    assert str(err.value) == (
        f"{path}: legs[1].joints[2].name: joint name '1S2' of leg '2' is already used by chain[3] (leg '1'); "
        "joint names must be unique across the mechanism"
    )


def test_out_of_range_parameters_and_geometry_are_refused_not_misdiagnosed(tmp_path):
    """r_b = 1e200 (or 1e20) used to read as a leg 'linearly dependent in every configuration'."""
    text = (DERIVATIONS / "rrprr_3sps.toml").read_text()
    from gasing.mechanism.spec import parse_spec

    for value in ("1e200", "1e20"):
        spec = parse_spec(re.sub(r"(?m)^r_b = .*$", f"r_b = {value}", text), "huge.toml")
        with pytest.raises(gasing.MechanismError, match="parameter r_b: .* is out of range"):
            gasing.analyze(spec.mechanism)
    fb = (DERIVATIONS / "four_bar.toml").read_text().replace('point = ["d", 0, 0]', 'point = ["1e9", 0, 0]', 1)
    with pytest.raises(gasing.MechanismError, match="the number 1000000000 in the geometry is out of range"):
        gasing.analyze(parse_spec(fb, "far.toml").mechanism)
    # the largest accepted scale, and a small one, still derive the paper's four-bar, scaled
    # (beyond ~1e5 the derivation's double-precision screening misread its dummies as dependent)
    small = gasing.analyze(models.four_bar(), numeric=True)
    for k in (10**4 // 3, sp.Rational(1, 10**5)):
        scaled = gasing.analyze(models.four_bar().with_parameters(a=2 * k, b=2 * k, c=2 * k, d=3 * k), numeric=True)
        ratio = sp.simplify(scaled.condition / small.condition.subs(dict(zip(small.variables, scaled.variables))))
        assert ratio.is_number and ratio != 0  # the same condition up to a constant factor


def test_lambdified_functions_raise_gasing_errors(rr):
    """Bad arguments to lambdify and to the function it returns are one-line gasing errors
    that still subclass the built-ins raised before (ValueError, TypeError)."""
    with pytest.raises(gasing.ConfigurationError, match="which must be") as info:
        rr.lambdify("bogus")
    assert isinstance(info.value, ValueError)
    f = rr.lambdify()
    with pytest.raises(gasing.GasingError, match="expected 5 configuration values") as info:
        f(0.1, 0.2)
    assert isinstance(info.value, TypeError)
    with pytest.raises(gasing.GasingError, match="substituted by numeric=True") as info:
        f(0.1, 0.2, 1.5, 0.3, 0.4, r_b=3)
    assert isinstance(info.value, TypeError)


# -- issue #18: every API entry point raises a gasing error of the right built-in -----------

BOX = {"theta1": (0.2, 0.3), "theta2": (0.2, 0.3), "d3": (1.0, 2.0), "theta4": (0.2, 0.3), "theta5": (0.2, 0.3)}
PATH = np.array([[0.3, 0.2, 1.5, 0.31, -0.2], [0.35, 0.2, 1.5, 0.31, -0.2]])


@pytest.fixture(scope="module")
def symbolic():
    return gasing.analyze(models.rrprr_3sps())


def _raises(call, builtin, match):
    """``call()`` raises a GasingError that is also ``builtin``, with ``match`` in its one-line message."""
    with pytest.raises(gasing.GasingError) as info:
        call()
    assert isinstance(info.value, builtin), (type(info.value).__mro__, info.value)
    message = str(info.value)
    assert re.search(match, message) and "\n" not in message, message
    return message


@pytest.mark.parametrize("call, builtin, match", [
    (lambda rr, s: rr.check_path(None), TypeError, "waypoints must be an array"),
    (lambda rr, s: rr.check_path(np.array([["a"] * 5] * 2)), TypeError, "expected numbers"),
    (lambda rr, s: rr.check_path([{"theta1": "a", "theta2": 0, "d3": 1, "theta4": 0, "theta5": 0}] * 2), TypeError,
     "expected a number"),
    (lambda rr, s: rr.check_path(PATH, resolution=0), ValueError, r"resolution: expected a number in \(0, 1\)"),
    (lambda rr, s: rr.check_path(PATH, resolution=math.nan), ValueError, "resolution"),
    (lambda rr, s: rr.check_path(PATH, resolution=True), TypeError, "resolution"),
    (lambda rr, s: rr.check_path(PATH * [1, 1, 1e300, 1, 1]), ValueError, r"waypoint 0: d3 = 1.5e\+300 is out of range"),
    (lambda rr, s: s.scan({"r_b": ["a"]}, BOX, samples=10), TypeError, "values of r_b must be numbers"),
    (lambda rr, s: s.scan({"r_b": [2.0]}, BOX, samples=1.5), TypeError, "samples: expected an integer"),
    (lambda rr, s: s.scan({"r_b": [2.0]}, BOX, samples=True), TypeError, "samples: expected an integer"),
    (lambda rr, s: s.scan({"r_b": [2.0]}, BOX, samples=0), ValueError, "samples"),
    (lambda rr, s: s.scan({"r_b": [2.0]}, BOX, samples=10, eps=math.nan), ValueError, "eps"),
    (lambda rr, s: s.scan({"r_b": [2.0]}, BOX, samples=10, eps=-1), ValueError, "eps"),
    (lambda rr, s: s.scan({"r_b": [1e9]}, BOX, samples=10), ValueError, r"r_b = 1e\+09 is out of range"),
    (lambda rr, s: s.scan({"r_b": [2.0]}, BOX, samples=10, scheduler="not a url"), ValueError, "not an address"),
    (lambda rr, s: s.scan({"r_b": np.linspace(1, 2, 10**5), "r_p": np.linspace(1, 2, 10**5)}, BOX, samples=10),
     ValueError, r"100000 × 100000 = 1e\+10 designs, more than the limit"),
    (lambda rr, s: rr.scan({"zz": [1.0]}, BOX, samples=10), ValueError, r"'zz' is not a design parameter .*\(r_b, r_p\)"),
    (lambda rr, s: rr.scan({"r_b": [1.0]}, BOX, samples=10), ValueError, "r_b was substituted .numeric=True."),
    (lambda rr, s: rr.certify(BOX, depth=True), TypeError, "depth: expected an integer"),
    (lambda rr, s: rr.certify(BOX, depth=-1), ValueError, "depth"),
    (lambda rr, s: rr.certify(BOX, depth=2.5), TypeError, "depth"),
    (lambda rr, s: rr.certify(BOX, max_boxes=0), ValueError, "max_boxes: expected an integer from 1"),
    (lambda rr, s: rr.certify(BOX, max_boxes=-5), ValueError, "max_boxes"),
    (lambda rr, s: rr.certify(BOX, max_boxes=10**12), ValueError, "max_boxes"),
    (lambda rr, s: rr.certify(BOX, kinds=()), ValueError, "kinds: none given"),
    (lambda rr, s: rr.certify({**BOX, "theta1": (-1e308, 1e308)}), ValueError, r"theta1: -1e\+308 is out of range"),
    (lambda rr, s: s.certify({**BOX, "r_b": (1, 1e5)}, depth=1), ValueError, r"r_b: 100000 is out of range"),
    (lambda rr, s: gasing.read_spec(None), TypeError, "expected a file name"),
    (lambda rr, s: gasing.read_spec(123), TypeError, "expected a file name"),
    (lambda rr, s: gasing.read_spec(b"four_bar.toml"), TypeError, "expected a file name"),
    (lambda rr, s: Leg("2", None), TypeError, "joints must be a sequence of Joint"),
])
def test_api_entry_points_raise_gasing_errors(rr, symbolic, call, builtin, match):
    _raises(lambda: call(rr, symbolic), builtin, match)


def test_a_constant_closure_is_refused():
    m = models.four_bar()
    for expression, holds in (("1", "nowhere"), ("0", "everywhere"), ("a - 2", "everywhere or nowhere")):
        text = (DERIVATIONS / "four_bar.toml").read_text()
        text += f'\n[[closures]]\nlabel = "k"\nexpression = "{expression}"\n'
        from gasing.mechanism.spec import parse_spec

        spec = parse_spec(text, "k.toml")
        with pytest.raises(gasing.MechanismError, match=f"involves no configuration variable, so it holds {holds};"):
            gasing.analyze(spec.mechanism)
    assert gasing.analyze(m).closures  # the four-bar's own closure relates the variables


def test_a_parameter_expression_is_checked_after_evaluation():
    """``vector = ["a**100", 0, 0]`` (a = 2: 1.27e30) used to read as 'dummy screw depends on the leg's joints'."""
    from gasing.mechanism.spec import parse_spec

    text = (DERIVATIONS / "four_bar.toml").read_text().replace('vector = ["a", 0, 0]', 'vector = ["a**100", 0, 0]')
    message = _raises(lambda: gasing.analyze(parse_spec(text, "p.toml").mechanism), ValueError,
                      r"the geometry value a\*\*100 is 1.27e\+30 at the parameters' values, out of range")
    assert "dummy" not in message


def test_every_error_type_subclasses_gasing_error_and_a_builtin():
    import inspect

    from gasing import errors
    from gasing.mechanism.expr import ExpressionError
    from gasing.regions.intervals import RegionError

    found = [c for _, c in inspect.getmembers(errors, inspect.isclass) if issubclass(c, errors.GasingError)]
    for cls in found + [ExpressionError, RegionError]:
        if cls is errors.GasingError:
            continue
        builtins = [b for b in cls.__mro__ if b.__module__ == "builtins" and b not in (Exception, BaseException, object)]
        assert builtins, f"{cls.__name__} subclasses no built-in error beside Exception"


@pytest.mark.parametrize("bad", ["a", None, b"1", ["a"], np.array(["a", "b"]), np.array([object()])])
def test_a_lambdified_function_refuses_what_is_no_number(rr, bad):
    f = rr.lambdify()
    _raises(lambda: f(bad, 0.2, 1.5, 0.3, 0.4), TypeError, "argument 1 must be a number or an array of numbers")
    _raises(lambda: f(0.1, 0.2, 1.5, 0.3, bad), TypeError, "argument 5 must be")
    assert np.isfinite(f(0.1, 0.2, 1.5, 0.3, np.array([0.4, 0.5]))).all()
