"""Files written by the API (``gasing.export.codegen.write``) follow the same policy as the
command line's ``-o`` (issue #18, "Output files written safely"): a regular file is replaced
whole or not at all, a symbolic link is written through, a device or a FIFO is written in
place and stays what it was. There is one home for that policy (``export/codegen/files.py``).
"""

from __future__ import annotations

import errno
import os
import stat
import threading
from pathlib import Path

import pytest

import gasing
from gasing.export import codegen

IS_ROOT = hasattr(os, "geteuid") and os.geteuid() == 0
PACKAGE = Path(gasing.__file__).parent


def test_write_goes_through_a_symlink_and_keeps_it(tmp_path):
    real = tmp_path / "real.py"
    real.write_text("old")
    link = tmp_path / "link.py"
    link.symlink_to(real)
    codegen.write(link, "new\n")
    assert link.is_symlink() and os.readlink(link) == str(real)
    assert real.read_text() == "new\n"
    chained = tmp_path / "chained.py"  # a link to a link
    chained.symlink_to(link)
    codegen.write(str(chained), "newer\n")
    assert chained.is_symlink() and link.is_symlink() and real.read_text() == "newer\n"
    dangling = tmp_path / "dangling.py"
    dangling.symlink_to(tmp_path / "made.py")
    codegen.write(dangling, "made\n")
    assert dangling.is_symlink() and (tmp_path / "made.py").read_text() == "made\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["chained.py", "dangling.py", "link.py", "made.py", "real.py"]


def test_write_into_a_fifo_leaves_it_a_fifo(tmp_path):
    fifo = tmp_path / "out.fifo"
    os.mkfifo(fifo)
    got: list[bytes] = []

    def read():
        with open(fifo, "rb") as f:
            got.append(f.read())

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    codegen.write(fifo, "through the pipe\n")
    reader.join(30)
    assert got == [b"through the pipe\n"]
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.fifo"]


@pytest.mark.skipif(not IS_ROOT, reason="device nodes: mknod needs root (a FIFO and a symlink cover the rest)")
def test_write_to_a_device_in_place(tmp_path):
    null, full = tmp_path / "null", tmp_path / "full"
    os.mknod(null, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    os.mknod(full, stat.S_IFCHR | 0o666, os.makedev(1, 7))
    link = tmp_path / "to_null"
    link.symlink_to(null)
    codegen.write(null, "x" * 10_000)
    codegen.write(link, "through a link to a device")
    with pytest.raises(OSError) as raised:
        codegen.write(full, "no room")
    assert raised.value.errno == errno.ENOSPC and raised.value.filename == str(full)
    for node in (null, full):
        assert stat.S_ISCHR(os.lstat(node).st_mode)  # still the device, not a regular file
    assert link.is_symlink()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["full", "null", "to_null"]


def test_a_regular_file_is_replaced_whole_or_not_at_all(tmp_path, monkeypatch):
    out = tmp_path / "m.py"
    out.write_text("previous")
    with pytest.raises(UnicodeEncodeError):
        codegen.write(out, "half \udcff")  # not encodable: nothing is created or touched
    assert out.read_text() == "previous"

    def refuse(src, dst):
        raise OSError(errno.EIO, "I/O error")

    monkeypatch.setattr(os, "replace", refuse)
    with pytest.raises(OSError) as raised:
        codegen.write(out, "new text")
    assert raised.value.filename == str(out)
    assert out.read_text() == "previous"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["m.py"]  # no temporary left beside it
    monkeypatch.undo()
    codegen.write(out, "new text")
    assert out.read_text() == "new text" and stat.S_ISREG(os.lstat(out).st_mode)


@pytest.mark.parametrize("bad, err", [("folder", errno.EISDIR), ("missing/x.py", errno.ENOENT), ("a\0b", errno.EINVAL)])
def test_bad_targets_are_an_oserror_naming_the_path(tmp_path, bad, err):
    (tmp_path / "folder").mkdir()
    target = str(tmp_path / bad)
    with pytest.raises(OSError) as raised:
        codegen.write(target, "x")
    assert raised.value.errno == err and raised.value.filename == target
    assert sorted(p.name for p in tmp_path.iterdir()) == ["folder"] and not list((tmp_path / "folder").iterdir())


def test_one_home_for_the_file_writing_policy():
    """Only export/codegen/files.py makes temporaries and renames them over a target; the
    command line's -o goes through it."""
    homes = sorted(str(p.relative_to(PACKAGE)) for p in PACKAGE.rglob("*.py")
                   if any(word in p.read_text(encoding="utf-8") for word in ("os.replace(", "mkstemp(")))
    assert homes == ["export/codegen/files.py"], homes
    assert "codegen.write(" in (PACKAGE / "cli" / "output.py").read_text(encoding="utf-8")


# -- gasing batch -o: the same policy (it wrote with open(..., "w"), before the spec was read) ----

def _batch(*argv):
    import io

    from gasing import cli

    out, err = io.StringIO(), io.StringIO()
    return cli.main(["batch", *argv, "--no-derive", "--quiet"], stdout=out, stderr=err), out.getvalue(), err.getvalue()


def test_batch_o_equal_to_a_spec_is_refused_and_the_spec_kept(tmp_path):
    from gasing import cli

    spec = tmp_path / "m.toml"
    text = (PACKAGE / "specs" / "planar_3rpr.toml").read_text(encoding="utf-8")
    spec.write_text(text, encoding="utf-8")
    code, out, err = _batch(str(spec), "-o", str(spec))
    assert code == cli.EXIT_USAGE and "input file" in err and out == ""
    assert spec.read_text(encoding="utf-8") == text
    code, out, err = _batch(str(tmp_path), "-o", str(tmp_path / "." / "m.toml"))  # a directory holding it
    assert code == cli.EXIT_USAGE and spec.read_text(encoding="utf-8") == text


@pytest.mark.slow
def test_batch_o_into_a_fifo_is_one_csv_and_through_a_symlink_keeps_the_link(tmp_path):
    fifo = tmp_path / "rows.fifo"
    os.mkfifo(fifo)
    got: list[bytes] = []

    def read():
        with open(fifo, "rb") as f:
            got.append(f.read())

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    assert _batch("planar_3rpr", "agile_eye", "-o", str(fifo))[0] == 0
    reader.join(60)
    lines = got[0].decode().splitlines()
    assert len(lines) == 3 and lines[0].startswith("name,") and lines[1].startswith("planar_3rpr,")
    assert stat.S_ISFIFO(os.lstat(fifo).st_mode)
    real, link = tmp_path / "rows.csv", tmp_path / "link.csv"
    real.write_text("old")
    link.symlink_to(real)
    assert _batch("planar_3rpr", "-o", str(link))[0] == 0
    assert link.is_symlink() and real.read_text().splitlines()[1].startswith("planar_3rpr,")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.csv", "rows.csv", "rows.fifo"]
