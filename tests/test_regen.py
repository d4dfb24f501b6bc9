"""`python -m gasing.cli.regen` on bad input: one line on stderr, a non-zero exit, no traceback."""

import subprocess
import sys

import pytest

from gasing.cli import regen


@pytest.mark.parametrize(
    "text, needle",
    [
        ('name = "x"\n[[legs]\n', "Expected ']]'"),  # not TOML
        ('name = "x"\nfoo = 3\n', "foo: unknown key"),  # not a spec
    ],
)
@pytest.mark.parametrize("check", [False, True])
def test_a_bad_spec_is_one_line_and_exit_2(tmp_path, capsys, text, needle, check):
    (tmp_path / "bad.toml").write_text(text)
    status = regen.main([str(tmp_path)] + (["--check"] if check else []))
    err = capsys.readouterr().err
    assert status == regen.ERROR_STATUS != 0
    *progress, line = err.strip().splitlines()
    assert progress == ([] if check else ["deriving bad.toml"]), err
    assert line.startswith("python -m gasing.cli.regen: error: ")
    assert "bad.toml" in line and needle in line
    assert "Traceback" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.toml"]  # nothing written


def test_a_missing_directory_is_an_error(tmp_path, capsys):
    missing = tmp_path / "nowhere"
    assert regen.main([str(missing), "--check"]) == regen.ERROR_STATUS
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "nowhere" in err and "no such directory" in err
    assert not missing.exists()


def test_the_module_run_as_a_program_prints_no_traceback(tmp_path):
    (tmp_path / "bad.toml").write_text('name = "x"\nfoo = 3\n')
    done = subprocess.run([sys.executable, "-m", "gasing.cli.regen", str(tmp_path)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == regen.ERROR_STATUS
    assert "Traceback" not in done.stderr
    assert done.stderr.strip().splitlines() == ["deriving bad.toml", done.stderr.strip().splitlines()[-1]]
    assert "foo: unknown key" in done.stderr
    assert done.stdout == ""
