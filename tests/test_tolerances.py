"""The named tolerances: one value per question, and the old names still mean the same."""

import gasing.tolerances as tolerances
from gasing.singularity import numeric, solve, twist


def test_old_names_are_aliases():
    assert twist.SINGULAR_TOL == tolerances.SINGULAR_TOL == 1e-7
    assert solve.ACCEPT_GAP == tolerances.ACCEPT_GAP == 1e-6
    assert solve.SAME_ROOT == tolerances.SAME_ROOT == 1e-9


def test_every_tolerance_is_a_small_positive_float():
    for name in tolerances.__all__:
        value = getattr(tolerances, name)
        assert isinstance(value, float) and 0 < value < 1, name


def test_ordering_the_reasons_rely_on():
    # accepting a root is looser than calling a configuration singular, which is looser
    # than the noise of an identically dependent screw set
    assert tolerances.DEPENDENT < tolerances.SINGULAR_TOL <= tolerances.ACCEPT_GAP
    assert tolerances.DEPENDENT < tolerances.INDEPENDENT_DUMMY
    assert tolerances.COMPLEMENT_RANK < tolerances.SINGULAR_TOL


def test_defaults_use_the_names():
    assert numeric.complement_basis.__defaults__ == (tolerances.COMPLEMENT_RANK,)
    assert numeric.real_roots.__defaults__ == (tolerances.REAL_ROOT_IMAG,)
