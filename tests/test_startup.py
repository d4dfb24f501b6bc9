"""Start-up: `gasing --help`, `--version` and `list` import nothing heavy; the lazy
package keeps its public names."""

from __future__ import annotations

import subprocess
import sys

import pytest

import gasing
from gasing import cli, listing, models

HEAVY = ("sympy", "numpy", "galgebra", "flint")


def _imported(code):
    out = subprocess.run([sys.executable, "-c", code + "\nimport sys\nprint(' '.join(sorted(sys.modules)))"],
                         capture_output=True, text=True, check=True)
    return set(out.stdout.split())


@pytest.mark.parametrize("argv", [["--help"], ["--version"], ["list"], ["derive", "--help"]])
def test_light_commands_import_nothing_heavy(argv):
    code = f"import contextlib, io\nfrom gasing import cli\nwith contextlib.redirect_stdout(io.StringIO()):\n    cli.main({argv!r})"
    modules = _imported(code)
    assert not [m for m in HEAVY if m in modules], sorted(m for m in modules if m.split('.')[0] in HEAVY)[:5]


def test_import_gasing_is_light_and_names_resolve():
    assert not [m for m in HEAVY if m in _imported("import gasing")]
    for name in gasing.__all__:
        assert getattr(gasing, name) is not None, name
    assert gasing.analyze is gasing.analysis.analyze
    assert isinstance(gasing.__version__, str) and gasing.__version__
    assert set(gasing.__all__) <= set(dir(gasing))
    with pytest.raises(AttributeError):
        gasing.no_such_name  # noqa: B018


def test_listing_is_the_bundled_mechanisms():
    """The data `gasing list` reads names every bundled mechanism with its description."""
    expected = {name: models.bundled(name).description for name in models.BUNDLED}
    assert dict(listing.bundled()) == expected, (
        "gasing/listing.py BUILT_IN (or a spec's description) is out of step with gasing.models: update it"
    )
    assert len(listing.bundled()) == len(models.BUNDLED)


def test_cli_default_tolerance_is_the_library_one():
    from gasing.singularity.twist import SINGULAR_TOL

    assert cli.DEFAULT_TOL == SINGULAR_TOL


def test_version_single_source_and_sympy_version_without_import():
    from importlib.metadata import version

    import sympy

    assert gasing.__version__ == version("gasing")
    assert cli.sympy_version() == sympy.__version__
