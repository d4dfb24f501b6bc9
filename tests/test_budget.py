"""The derivation's budget (gasing.algebra.budget): term counts checked as they grow and a memory
ceiling in the process, so that an exploding derivation stops with a one-line "too large" error."""

from __future__ import annotations

import os
import resource
import subprocess
import sys
from pathlib import Path

import pytest

import gasing
from gasing.algebra import budget
from gasing.errors import GasingError, TooLargeError

ROOT = Path(__file__).resolve().parent.parent


def test_a_polynomial_over_the_term_limit_is_too_large(monkeypatch):
    ring = gasing.analyze(gasing.models.four_bar()).derivation.ring
    p = sum((g for g in ring.gens), ring.zero) ** 3
    monkeypatch.setattr(budget, "TERM_LIMIT", len(p) - 1)
    with pytest.raises(TooLargeError, match=rf"too large: here: a polynomial of {len(p)} terms .*use a free pose") as e:
        budget.result(p, "here")
    assert isinstance(e.value, MemoryError) and isinstance(e.value, GasingError) and "\n" not in str(e.value)
    monkeypatch.setattr(budget, "TERM_LIMIT", len(p))
    assert budget.result(p, "here") is p


def test_a_product_over_the_product_limit_is_refused_before_it_is_formed(monkeypatch):
    ring = gasing.analyze(gasing.models.four_bar()).derivation.ring
    p = sum((g for g in ring.gens), ring.zero)
    monkeypatch.setattr(budget, "PRODUCT_LIMIT", len(p) ** 2 - 1)
    with pytest.raises(TooLargeError, match="a product of polynomials of"):
        budget.product(p, p, "here")


def test_the_derivation_checks_its_polynomials_as_they_grow(monkeypatch):
    """With the term limit below the size of rrprr_3sps's polynomials its derivation stops."""
    monkeypatch.setattr(budget, "TERM_LIMIT", 40)
    with pytest.raises(TooLargeError, match="too large: .* terms \\(the limit is 40\\)"):
        gasing.analyze(gasing.models.rrprr_3sps())


def test_memory_limit_reads_the_environment(monkeypatch):
    monkeypatch.setenv("GASING_MEMORY_LIMIT", "123M")
    assert budget.memory_limit() <= 123 << 20
    monkeypatch.setenv("GASING_MEMORY_LIMIT", "not a size")
    assert budget.memory_limit() > 0
    monkeypatch.setenv("GASING_MEMORY_LIMIT", "1K")
    assert budget.memory_limit() == 1024
    with pytest.raises(TooLargeError, match=r"MiB of memory, over the limit of 0 MiB"):
        budget.check_memory("here")


def _exploding_spec() -> str:
    """A general 6-R generating leg with symbolic link geometry and five U-P-S legs: its
    polynomials grow to hundreds of megabytes (a free pose would keep them small)."""
    axes = ["[1, 0, 0]", "[0, 1, 0]", "[0, 0, 1]"]
    lines = ['name = "exploding"', "[parameters]"]
    lines += [f'a{i} = "{i}/7"\nb{i} = "{i + 1}/5"' for i in range(1, 7)]
    for i in range(1, 7):
        role = "active" if i == 1 else "passive"
        lines += ["[[chain]]", 'kind = "R"', f'name = "1R{i}"', f'variable = "t{i}"', f"axis = {axes[i % 3]}",
                  f'role = "{role}"', "[[chain]]", 'kind = "translate"', f'vector = ["a{i}", "b{i}", 0]']
    for k in range(2, 7):
        lines += ["[[legs]]", f'name = "{k}"', "joints = [",
                  f'  {{ kind = "U", name = "{k}U", point = [{k}, "{k * k}/3", 0], axes = [[1, 0, 0], [0, 1, 0]] }},',
                  f'  {{ kind = "P", name = "{k}P", role = "active", axis = "LEG" }},',
                  f'  {{ kind = "S", name = "{k}S", frame = "platform", point = ["{k * k}/5", 1, "{k}/2"] }},', "]"]
    return "\n".join(lines) + "\n"


def _cap(gib: float):
    def cap() -> None:  # pragma: no cover - runs in the child
        size = int(gib * (1 << 30))
        resource.setrlimit(resource.RLIMIT_AS, (size, size))

    return cap


@pytest.mark.slow
@pytest.mark.parametrize("ceiling, cap, said", [
    ("300M", 3.0, "over the limit of 300 MiB"),  # the ceiling the user sets
    (None, 1.2, "of the process's limit, ulimit -v"),  # only the address space capped: flint would abort there
])
def test_an_exploding_derivation_stops_with_one_line_instead_of_exhausting_memory(tmp_path, ceiling, cap, said):
    """In a child whose address space is capped, exit status 1 and one line on stderr saying "too
    large" and what to do, no traceback (on main the child grows until flint aborts, status 134)."""
    spec = tmp_path / "exploding.toml"
    spec.write_text(_exploding_spec(), encoding="utf-8")
    env = {k: v for k, v in os.environ.items() if k != "GASING_MEMORY_LIMIT"}
    env["PYTHONPATH"] = str(ROOT)
    if ceiling:
        env["GASING_MEMORY_LIMIT"] = ceiling
    run = subprocess.run([sys.executable, "-m", "gasing", "derive", str(spec)], capture_output=True, text=True,
                         env=env, timeout=300, preexec_fn=_cap(cap))
    lines = run.stderr.strip().splitlines()
    assert run.returncode == 1, run.stderr[-2000:]
    message = [line for line in lines if "too large" in line]
    assert message and "use a free pose" in message[0] and said in message[0], lines
    assert "Traceback" not in run.stderr and not run.stdout
