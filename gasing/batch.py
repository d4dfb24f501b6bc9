"""Catalogue runs (:func:`run`): each mechanism in its own process with a time and memory
budget, locally or on dask.distributed; one :class:`Row` per mechanism, with the architecture
verdict of :mod:`gasing.singularity.architecture` (re-exported here).
"""

from __future__ import annotations

import functools
import os
import random
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from typing import Any

import sympy as sp

from .errors import GasingError, MechanismError
from .mechanism.model import Mechanism
from .singularity.architecture import (
    Verdict,
    assemble_random,
    assembled,
    generic_verdict,
    rank,
    screws_at,
)

__all__ = ["Verdict", "generic_verdict", "assemble_random", "assembled", "worker_main", "screws_at", "rank", "Task", "Row", "COLUMNS",
           "STATUSES", "parroblib_verdict", "evaluate", "label_agrees", "run_one", "run", "write_csv", "sample"]


# -- catalogue runs -------------------------------------------------------------------------------
#: The statuses a row can have.
STATUSES = ("derived", "regular", "architecture singular", "refused", "over budget")

#: The CSV columns, in order.
COLUMNS = ("name", "status", "reason", "generic_rank_loss", "platform_rank_loss", "mobility", "terms",
           "factor_kinds", "seconds", "peak_mb", "label", "agrees", "modes")


@dataclass(frozen=True)
class Task:
    """One mechanism of a run: a parroblib robot (``kind="parroblib"``, ``source`` the data
    directory), a spec file (``kind="spec"``) or a bundled model (``kind="bundled"``).
    Plain data: it pickles, so it travels to dask workers."""

    name: str
    kind: str
    source: str = ""
    derive: bool = True


@dataclass(frozen=True)
class Row:
    """The result of one mechanism: plain data (it pickles), one CSV row."""

    name: str
    status: str
    reason: str = ""
    generic_rank_loss: int | None = None
    platform_rank_loss: int | None = None
    mobility: str = ""
    terms: int | None = None
    factor_kinds: str = ""
    seconds: float = 0.0
    peak_mb: float | None = None
    label: int | None = None
    agrees: bool | None = None
    modes: str = ""  # the verdict's assembly modes, "generic,platform×count;..." (Verdict.modes_cell)

    def cells(self) -> list[str]:
        """The row as CSV cells, in :data:`COLUMNS` order."""
        def cell(x: Any) -> str:
            if x is None:
                return ""
            if isinstance(x, bool):
                return "yes" if x else "no"
            if isinstance(x, float):
                return f"{x:.3f}"
            return str(x)
        return [cell(getattr(self, c)) for c in COLUMNS]


def _label_of(task: Task) -> int | None:
    """The task's label alone (parroblib's rank loss), read even where the robot cannot be built."""
    if task.kind != "parroblib":
        return None
    from .importers import parroblib

    try:
        return parroblib.read_robot(task.name, task.source).rank_loss
    except GasingError:
        return None


def _mechanism_of(task: Task) -> tuple[Mechanism, int | None]:
    """The task's mechanism and its label (parroblib's rank loss, else None)."""
    if task.kind == "parroblib":
        from .importers import parroblib

        robot = parroblib.read_robot(task.name, task.source)
        return parroblib.build(robot).mechanism, robot.rank_loss
    if task.kind == "spec":
        from .mechanism.spec import read_spec

        return read_spec(task.source).mechanism, None
    if task.kind == "bundled":
        from . import models

        return models.bundled(task.name), None
    raise MechanismError(f"task {task.name!r}: unknown kind {task.kind!r}")


def evaluate(task: Task) -> Row:
    """One mechanism, in this process: its verdict, then (when it is regular and the task asks)
    its derivation. Every gasing error becomes a ``refused`` row; nothing raises."""
    import time

    start = time.perf_counter()
    label: int | None = None
    note = ""
    try:
        label = _label_of(task)
        mech, label = _mechanism_of(task)
        if task.kind == "parroblib":
            mech, verdict, note = parroblib_verdict(task.name, task.source, mech, start)
            note = f"; {note}" if note else ""
        else:
            verdict = generic_verdict(mech, seed=task.name)
    except GasingError as err:
        return Row(task.name, "refused", _one_line(str(err)), seconds=time.perf_counter() - start, label=label)
    agrees = None if label is None else label_agrees(verdict, label)
    common: dict[str, Any] = dict(generic_rank_loss=verdict.generic_rank_loss,
                                  platform_rank_loss=verdict.platform_rank_loss, mobility=verdict.mobility,
                                  label=label, agrees=agrees, modes=verdict.modes_cell())
    if verdict.architecture_singular:
        return Row(task.name, "architecture singular", verdict.reason + note, seconds=time.perf_counter() - start,
                   **common)
    terms, kinds = None, ""
    if task.derive:
        from .analysis import analyze

        try:
            an = analyze(mech, numeric=True)
            terms = an.terms("condition") if an.redundancy != "actuation" else None
            kinds = " ".join(sorted({f.kind for f in an.factors}))
        except GasingError as err:
            return Row(task.name, "refused", _one_line(str(err)), seconds=time.perf_counter() - start, **common)
    return Row(task.name, "derived" if task.derive else "regular", note.lstrip("; "), terms=terms,
               factor_kinds=kinds, seconds=time.perf_counter() - start, **common)


def label_agrees(verdict: Verdict, label: int) -> bool:
    """Whether a rank-loss label is the platform rank loss (the generic one without a free pose)
    of one of the verdict's assembly modes in which the legs leave the platform its intended
    motion: parroblib labels the mode its synthesis assembled, and a robot singular in one mode
    and regular in another is both (the ``modes`` column says which modes were found). A mode
    with the wrong mobility never agrees: there the built robot does not have the class's
    degrees of freedom, so the label's rank loss (of those degrees of freedom) says nothing of
    it — label 0 against "the legs leave fewer degrees of freedom" is a disagreement."""
    def loss(m: Any) -> int:
        return m.platform_rank_loss if m.platform_rank_loss is not None else m.generic_rank_loss

    if not verdict.modes:  # a verdict made without modes: its own (regular-most) ranks
        own = verdict.platform_rank_loss if verdict.platform_rank_loss is not None else verdict.generic_rank_loss
        return verdict.mobility == "ok" and own == label
    return any(m.mobility_ok and loss(m) == label for m in verdict.modes)


#: Other parameter draws tried for a parroblib robot whose first draw cannot be assembled
#: (after the adjusted design, :func:`gasing.importers.parroblib.adjust_design`), and the time
#: after which no further draw is started (the budget is the task's own).
RESEEDS = 4
RESEED_SECONDS = 35.0


def parroblib_verdict(name: str, data: str, mechanism: Mechanism | None = None,
                      start: float | None = None) -> tuple[Mechanism, Verdict, str]:
    """A parroblib robot's mechanism and architecture verdict, at dimensions that assemble, and
    a note saying which dimensions those are (empty: the drawn ones); ``mechanism`` is the
    robot already built at the drawn dimensions, if it is. What ``gasing derive
    parroblib:NAME`` uses, the path of ``gasing batch``'s rows. Raises the first draw's
    :class:`~gasing.errors.MechanismError` when no dimensions were found that assemble."""
    import time

    from .importers import parroblib

    if start is None:
        start = time.perf_counter()
    mech = mechanism if mechanism is not None else parroblib.build(parroblib.read_robot(name, data)).mechanism
    try:
        mech, verdict, note = _free_angles_retry(name, data, mech, generic_verdict(mech, seed=name), start)
        return mech, verdict, note.lstrip("; ")
    except MechanismError as err:
        if "no configuration" not in str(err):
            raise
        mech, verdict, note = _reseeded(Task(name, "parroblib", data), start, err)
        mech, verdict, note = _free_angles_retry(name, data, mech, verdict, start, note)
        return mech, verdict, note.lstrip("; ")


#: Codes tried for a free structural angle (the tables' "p", 0, and "o", 90 degrees)
#: when the drawn angles leave the legs the wrong mobility, and how many designs at most.
FREE_ANGLE_CODES = ("p", "o")
FREE_ANGLE_DESIGNS = 6


def _free_angles_retry(name: str, data: str, mech: Mechanism, verdict: Verdict, start: float, note: str = ""
                       ) -> tuple[Mechanism, Verdict, str]:
    """The verdict with a parroblib robot's free structural angles (table code ``a``, "any",
    drawn at random) set to 0 or 90 degrees, when at the drawn angles every assembly mode has
    the wrong mobility. The structural synthesis lists a robot for a value of its free angles at
    which it has its class's degrees of freedom, and for some chains only special values give
    them (S5PRRRR8's α2: a P-U-U leg is translational only with its first and last revolute axes
    parallel, which with α2 drawn at random they are not; α2 = 0 makes P3PRRRR8G2P2A1 a working
    3T0R). One angle is changed at a time, then pairs, at most :data:`FREE_ANGLE_DESIGNS`
    designs within the re-draw time, each at the drawn dimensions or, when those do not
    assemble, adjusted (:func:`gasing.importers.parroblib.adjust_design`); the first whose
    verdict has a mode with the right mobility is taken and the note names it. Otherwise the
    verdict given (and its ``note``) stands."""
    import itertools
    import time

    from .importers import parroblib

    if not verdict.modes or any(m.mobility_ok for m in verdict.modes):
        return mech, verdict, note
    robot = parroblib.read_robot(name, data)
    angles = parroblib.drawn_angles(robot)
    designs = [dict(zip(combo, values)) for k in (1, 2) for combo in itertools.combinations(angles, k)
               for values in itertools.product(FREE_ANGLE_CODES, repeat=k)]
    for codes in designs[:FREE_ANGLE_DESIGNS]:
        if time.perf_counter() - start > RESEED_SECONDS:
            break
        coded = parroblib.with_angle_codes(robot, codes)
        said = ", ".join(f"{a} = {'0' if c == 'p' else '90°'}" for a, c in codes.items())
        extra = ""
        try:
            built = parroblib.build(coded)
            try:
                v = generic_verdict(built.mechanism, seed=name)
            except MechanismError:
                adjusted = parroblib.adjust_design(coded, seed=name)
                built, extra = adjusted.built, "; " + adjusted.note()
                v = generic_verdict(built.mechanism, seed=name)
        except MechanismError:
            continue
        if any(m.mobility_ok for m in v.modes):
            return built.mechanism, v, (f"; free angle {said} (at the drawn value every assembly had the "
                                        f"wrong mobility){extra}")
    return mech, verdict, note


def _reseeded(task: Task, start: float, first: MechanismError) -> tuple[Mechanism, Verdict, str]:
    """The verdict at other dimensions of a parroblib robot whose drawn dimensions admit no
    assembly found from random starts (the tables fix the architecture, not the dimensions,
    and parroblib itself labels a robot at dimensions where its inverse kinematics succeeds):
    first the drawn design adjusted until it assembles and snapped to small rationals
    (:func:`gasing.importers.parroblib.adjust_design`; the note lists the changed lengths),
    else other reproducible draws (seeds ``NAME#1`` ... ``NAME#4``, the odd ones with links in
    [1/16, 2]). Raises the first error, with why the adjustment failed, when none assembles."""
    import time

    from .importers import parroblib

    robot = parroblib.read_robot(task.name, task.source)
    why = ""
    try:
        adjusted = parroblib.adjust_design(robot, seed=task.name)
        if adjusted.built.adjusted:  # (unchanged: the drawn design, whose verdict just failed)
            return adjusted.built.mechanism, generic_verdict(adjusted.built.mechanism, seed=task.name), (
                "; " + adjusted.note())
    except MechanismError as err:
        why = str(err).split(": ", 1)[-1]
    for k in range(1, RESEEDS + 1):
        if time.perf_counter() - start > RESEED_SECONDS:
            break
        short = k % 2 == 1  # every other draw allows short links (offsets the reach cannot cover)
        mech = parroblib.build(robot, seed=f"{task.name}#{k}", short_links=short).mechanism
        try:
            return mech, generic_verdict(mech, seed=task.name), (
                f"; assembled at the dimensions of seed {task.name}#{k}" + (" (links in [1/16, 2])" if short else ""))
        except MechanismError:
            continue
    if why:
        raise MechanismError(f"{first}; adjusting the dimensions: {why}") from None
    raise first


def _one_line(text: str) -> str:
    return " ".join(text.split())[:300]


def _peak_mb() -> float:
    import resource
    import sys

    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    return rss / (1024 * 1024) if sys.platform == "darwin" else rss / 1024


def _child(task: Task, memory_mb: int, conn: Any) -> None:  # pragma: no cover - runs in a child process
    import resource

    if memory_mb > 0:
        limit = memory_mb * 1024 * 1024
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    try:
        row = evaluate(task)
    except MemoryError:
        row = Row(task.name, "over budget", f"memory over {memory_mb} MB")
    except Exception as err:  # noqa: BLE001 - a row, whatever happens: the run never dies
        text = f"{type(err).__name__}: {err}"
        if memory_mb > 0 and (isinstance(err, SystemError) or "alloc" in text.lower() or "memory" in text.lower()):
            # C extensions out of address space fail as SystemError or with their own messages
            row = Row(task.name, "over budget", _one_line(f"memory over {memory_mb} MB ({text})"))
        else:
            row = Row(task.name, "refused", _one_line(f"internal error {text}"))
    peak = _peak_mb()
    if memory_mb > 0 and peak > memory_mb and row.status != "over budget":
        # the limit binds only new allocations: a result found in what the fork inherited
        # (a cached derivation) still counts the memory it holds against the budget
        row = Row(task.name, "over budget", f"memory over {memory_mb} MB (peak {peak:.0f} MB)")
    row = Row(**{**row.__dict__, "peak_mb": peak})
    conn.send(row)
    conn.close()


@functools.cache
def _warm_up() -> None:
    """What every forked child would otherwise load again: numpy's namespace for lambdify and
    the importer (once per process, before forking)."""
    from .importers import parroblib  # noqa: F401

    sp.lambdify([], 0, modules="numpy", docstring_limit=0)


def worker_main() -> None:  # pragma: no cover - runs in a child process
    """The child of :func:`run_one` in a daemonic process (a dask worker): the task as JSON on
    stdin, the row as JSON on stdout."""
    import json
    import sys

    data = json.loads(sys.stdin.read())
    memory_mb = int(data.pop("memory_mb"))

    class _Conn:
        def send(self, row: Row) -> None:
            sys.stdout.write(json.dumps(row.__dict__))

        def close(self) -> None:
            sys.stdout.flush()

    _child(Task(**data), memory_mb, _Conn())


def _run_forked(task: Task, seconds: float, memory_mb: int) -> Row | None:
    """:func:`run_one` by ``os.fork`` and a pipe (a daemonic process may fork this way): the
    child evaluates and writes the row as JSON; killed at the timeout."""
    import json
    import select
    import signal
    import time

    read_end, write_end = os.pipe()
    pid = os.fork()
    if pid == 0:  # pragma: no cover - the child
        os.close(read_end)
        status = 0
        try:
            class _Conn:
                def send(self, row: Row) -> None:
                    data = json.dumps(row.__dict__).encode()
                    while data:
                        data = data[os.write(write_end, data):]

                def close(self) -> None:
                    os.close(write_end)

            _child(task, memory_mb, _Conn())
        except BaseException:  # noqa: BLE001 - the child must end here whatever happens
            status = 1
        os._exit(status)
    os.close(write_end)
    chunks: list[bytes] = []
    deadline = time.monotonic() + seconds
    try:
        while True:
            left = deadline - time.monotonic()
            if left <= 0:
                break
            ready, _, _ = select.select([read_end], [], [], left)
            if not ready:
                break
            chunk = os.read(read_end, 1 << 16)
            if not chunk:
                break
            chunks.append(chunk)
    finally:
        os.close(read_end)
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        os.waitpid(pid, 0)
    try:
        return Row(**json.loads(b"".join(chunks).decode()))
    except (ValueError, TypeError):
        return None


def _run_subprocess(task: Task, seconds: float, memory_mb: int) -> Row | None:
    """:func:`run_one` by a fresh interpreter (daemonic processes may not fork children)."""
    import json
    import subprocess
    import sys

    payload = json.dumps({**task.__dict__, "memory_mb": memory_mb})
    proc = subprocess.Popen([sys.executable, "-c", "from gasing.batch import worker_main; worker_main()"],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    try:
        out, _ = proc.communicate(payload, timeout=seconds)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.communicate()
        return None
    try:
        return Row(**json.loads(out))
    except (ValueError, TypeError):
        return None


def run_one(task: Task, seconds: float = 60.0, memory_mb: int = 4096) -> Row:
    """One mechanism in its own process with a time and memory budget (address space limited
    with ``RLIMIT_AS``, killed at the timeout): over budget is a row, never an exception."""
    import multiprocessing as mp
    import time

    if mp.current_process().daemon:  # a dask worker: multiprocessing may not fork here
        _warm_up()
        start = time.perf_counter()
        got = _run_forked(task, seconds, memory_mb) if hasattr(os, "fork") else _run_subprocess(task, seconds, memory_mb)
        elapsed = time.perf_counter() - start
        if got is None:
            reason = f"time over {seconds:g} s" if elapsed >= seconds else f"the process died (memory over {memory_mb} MB?)"
            return Row(task.name, "over budget", reason, seconds=elapsed)
        return Row(**{**got.__dict__, "seconds": elapsed})

    ctx = mp.get_context("fork")
    parent, child = ctx.Pipe(duplex=False)
    start = time.perf_counter()
    proc = ctx.Process(target=_child, args=(task, memory_mb, child), daemon=True)
    proc.start()
    child.close()
    row: Row | None = None
    if parent.poll(seconds):
        try:
            row = parent.recv()
        except EOFError:
            row = None
    proc.join(1.0)
    if proc.is_alive():
        proc.kill()
        proc.join()
    elapsed = time.perf_counter() - start
    if row is None:
        if elapsed >= seconds:
            return Row(task.name, "over budget", f"time over {seconds:g} s", seconds=elapsed)
        return Row(task.name, "over budget", f"the process ended with status {proc.exitcode} "
                   f"(memory over {memory_mb} MB?)", seconds=elapsed)
    return Row(**{**row.__dict__, "seconds": elapsed})


def run(tasks: Sequence[Task], seconds: float = 60.0, memory_mb: int = 4096, workers: int = 0,
        scheduler: str | None = None, progress: Callable[[int, int, Row], None] | None = None) -> list[Row]:
    """Every task with its budget, in order of the tasks: locally one after another
    (``workers=0``), on a dask LocalCluster of ``workers`` single-threaded workers, or on
    the dask scheduler at ``scheduler``. ``progress(done, total, row)`` after each."""
    total = len(tasks)
    rows: list[Row | None] = [None] * total
    _warm_up()
    if not workers and not scheduler:
        for i, t in enumerate(tasks):
            rows[i] = run_one(t, seconds, memory_mb)
            if progress:
                progress(i + 1, total, rows[i])  # type: ignore[arg-type]
        return [r for r in rows if r is not None]
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise MechanismError("a dask run needs dask.distributed (pip install 'gasing[scale]')") from None
    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    try:
        futures = {client.submit(run_one, t, seconds, memory_mb, pure=False): i for i, t in enumerate(tasks)}
        done = 0
        for fut in as_completed(futures):
            i = futures[fut]
            try:
                rows[i] = fut.result()
            except Exception as err:  # noqa: BLE001 - a worker lost: the row says so
                rows[i] = Row(tasks[i].name, "over budget", _one_line(f"worker failed: {err}"))
            done += 1
            if progress:
                progress(done, total, rows[i])  # type: ignore[arg-type]
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    return [r for r in rows if r is not None]


def write_csv(rows: Iterable[Row], stream: Any) -> None:
    """The rows as CSV, with a header of :data:`COLUMNS`."""
    import csv

    w = csv.writer(stream, lineterminator="\n")
    w.writerow(COLUMNS)
    for r in rows:
        w.writerow(r.cells())


def sample(names: Sequence[str], k: int, seed: int | str = 0) -> list[str]:
    """A reproducible random sample of ``k`` names (all of them when ``k`` is larger)."""
    if k >= len(names):
        return list(names)
    return sorted(random.Random(f"gasing-sample:{seed}").sample(list(names), k))
