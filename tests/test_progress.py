"""Progress is shown on a terminal only (issue #18: "Long phases show progress on a
terminal"): a file, a pipe or a captured stream gets the command's result lines alone."""

from __future__ import annotations

import io
import os
import pty
import re
import select
import subprocess
import sys
import time
from pathlib import Path

import pytest

from gasing import cli

ROOT = Path(__file__).parent.parent
BOX = ["theta1=-0.05:0.05", "theta2=-0.05:0.05", "theta4=-0.05:0.05", "theta5=-0.05:0.05", "d3=1.4:1.6"]


class Terminal(io.StringIO):
    """A captured stream that says it is a terminal."""

    def isatty(self) -> bool:
        return True


class Closed(io.StringIO):
    def isatty(self) -> bool:
        raise ValueError("I/O operation on closed file")


def test_on_terminal_asks_the_stream():
    assert cli.common.on_terminal(Terminal()) and not cli.common.on_terminal(io.StringIO())
    assert not cli.common.on_terminal(Closed()) and not cli.common.on_terminal(object())


@pytest.mark.parametrize("stream, shown", [(io.StringIO, False), (Terminal, True)])
def test_derive_reports_progress_on_a_terminal_only(monkeypatch, stream, shown):
    monkeypatch.setattr(cli.common, "PROGRESS_DELAY", 0.0)
    out, err = io.StringIO(), stream()
    assert cli.main(["derive", "four_bar"], stdout=out, stderr=err) == 0
    assert out.getvalue().startswith("four_bar: ")
    assert ("gasing: deriving four_bar" in err.getvalue()) is shown, err.getvalue()
    if not shown:
        assert err.getvalue() == ""


@pytest.mark.parametrize("stream, shown", [(io.StringIO, False), (Terminal, True)])
def test_certify_levels_are_reported_on_a_terminal_only(monkeypatch, stream, shown):
    monkeypatch.setattr(cli.common, "PROGRESS_DELAY", -1.0)  # every level, at once
    err = stream()
    report = cli.regions._reporter(err, "certifying")
    report(3, 40, None)
    assert (err.getvalue() == "gasing: certifying: level 3, 40 boxes to refine\n") is shown
    assert shown or err.getvalue() == ""


def _stderr_of(argv, on_terminal, seconds=120):
    """``python -m gasing ARGV``'s stderr, written to a pseudo-terminal or to a pipe."""
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    if not on_terminal:
        done = subprocess.run([sys.executable, "-m", "gasing", *argv], capture_output=True, text=True,
                              timeout=seconds, env=env, cwd=ROOT)
        return done.returncode, done.stderr
    leader, follower = pty.openpty()
    proc = subprocess.Popen([sys.executable, "-m", "gasing", *argv], stdout=subprocess.DEVNULL, stderr=follower,
                            env=env, cwd=ROOT)
    os.close(follower)
    chunks = []
    deadline = time.monotonic() + seconds
    try:
        while time.monotonic() < deadline:
            ready, _, _ = select.select([leader], [], [], 0.5)
            if ready:
                try:
                    data = os.read(leader, 4096)
                except OSError:  # the child closed the terminal
                    break
                if not data:
                    break
                chunks.append(data)
            elif proc.poll() is not None:
                break
        code = proc.wait(timeout=max(1.0, deadline - time.monotonic()))
    finally:
        proc.kill()
        os.close(leader)
    return code, b"".join(chunks).decode("utf-8", "replace").replace("\r\n", "\n")


@pytest.mark.slow
def test_a_real_terminal_gets_progress_and_a_pipe_does_not():
    """A certification of rrprr_3sps takes more than PROGRESS_DELAY: the terminal is told, the pipe is not."""
    # depth 12 (about 4.5 s of certification here): the vectorised enclosures finish depth 3 or 6
    # within PROGRESS_DELAY on an idle machine, and nothing is then announced
    argv = ["certify", "rrprr_3sps", "--box", *BOX, "--depth", "12"]
    code, err = _stderr_of(argv, on_terminal=True)
    assert code in (cli.EXIT_OK, cli.EXIT_SINGULAR, cli.EXIT_UNDECIDED)
    # the levels as they end, and the whole (boxes, then witnesses) once it takes a while
    assert re.search(r"^gasing: certifying: the boxes, then a witness in each box left: done in \d+\.\d s$", err, re.M), err
    code, err = _stderr_of(argv, on_terminal=False)
    assert code in (cli.EXIT_OK, cli.EXIT_SINGULAR, cli.EXIT_UNDECIDED)
    assert err == "", err
