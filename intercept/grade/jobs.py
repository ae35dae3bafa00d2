"""A batch of one student's graded episodes as a task a Dask worker runs: the submission's
files are written to a fresh temporary working folder, the episodes run in one child process
there (its own session, so its whole process group is killed when the batch ends: hung
planners, lingering forks), and each episode's row is handed to ``on_row`` the moment the
child reports it, so the grader can keep it before the batch is over.

A row is the student's whatever their code did (crashed, hung, killed its own process). Only
a failure of this machinery itself raises, so the grader retries it and never counts it
against the student. A batch shares one Python start-up and one fork server between its
episodes; every episode still gets a fresh planner worker and import.
"""

from __future__ import annotations

import json
import os
import pickle
import selectors
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

import numpy as np

import intercept
from intercept.grade.settings import Settings

STARTUP_SECONDS = 60.0  # Python, numpy and the fork server, before the first episode's clock
STDERR_CHARS = 1500

Row = dict[str, Any]


class BatchJob(Protocol):
    """What a batch runs: an episode (EpisodeJob) or the paper check
    (intercept.grade.paper_check.CheckJob) of one submission."""

    student: str
    submission: str
    entry: str
    files: tuple[tuple[str, bytes], ...]
    scene_digest: str  # the grid it needs ("": none)

    @property
    def key(self) -> str: ...

    @property
    def budget_seconds(self) -> float: ...

    def row(self, result: dict[str, Any]) -> Row: ...

    def child_request(self, spec: str, grid: np.ndarray | None) -> tuple[Any, ...]: ...

    def lost(self, reason: str, stderr: str) -> dict[str, Any]: ...


@dataclass(frozen=True)
class EpisodeJob:
    """One student's submission on one scene with the settings; ``key`` identifies its
    result for good (content hashes, not names or paths)."""

    student: str
    submission: str  # content hash
    entry: str
    files: tuple[tuple[str, bytes], ...]
    scene: str
    scene_digest: str
    robot: tuple[int, int]
    target: tuple[int, int]
    settings: Settings

    @property
    def key(self) -> str:
        return f"{self.submission}-{self.scene_digest}-{self.settings.digest()}"

    def row(self, result: dict[str, Any]) -> Row:
        return {"key": self.key, "student": self.student, "submission": self.submission,
                "scene": self.scene, "scene_digest": self.scene_digest,
                "settings": self.settings.digest(), **result}

    @property
    def budget_seconds(self) -> float:
        """This job's share of its batch child's time limit."""
        return self.settings.episode_seconds + self.settings.move_seconds

    def child_request(self, spec: str, grid: np.ndarray | None) -> tuple[Any, ...]:
        """What the child (intercept.grade.episode_child) is sent to play this episode."""
        return ("episode", spec, grid, self.robot, self.target, self.settings)

    def lost(self, reason: str, stderr: str) -> dict[str, Any]:
        """The result when the child ended before reporting this episode."""
        return {"kind": "played", "caught": False, "moves": 0, "reason": reason,
                "stderr": stderr}


def run_batch(jobs: list[BatchJob], grids: list[np.ndarray | None],
              on_row: Callable[[Row], None] = lambda row: None) -> list[Row]:
    """Play the jobs (one submission's) in a child process in a temporary folder; their rows,
    each also given to ``on_row`` as soon as it is known."""
    if len({job.submission for job in jobs}) > 1:
        raise ValueError("a batch is one submission's episodes")
    rows: list[Row] = []

    def keep(result: dict[str, Any]) -> None:
        row = jobs[len(rows)].row(result)
        rows.append(row)
        on_row(row)

    with tempfile.TemporaryDirectory(prefix="intercept-grade-") as temporary:
        folder = Path(temporary)
        work = folder / "work"
        _write_files(work, jobs[0].files)
        path, _, name = jobs[0].entry.partition(":")
        spec = f"{work / path}:{name}"
        request = pickle.dumps([job.child_request(spec, grid)
                                for job, grid in zip(jobs, grids, strict=True)])
        _run_child(folder, work, request, jobs, keep)
        shutil.rmtree(work, ignore_errors=True)  # even files the planner made read-only
    return rows


def _write_files(work: Path, files: tuple[tuple[str, bytes], ...]) -> None:
    work.mkdir()
    for name, data in files:
        target = (work / name).resolve()
        if work.resolve() not in target.parents:
            continue  # a name like ../x: never written outside the folder
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)


def _run_child(folder: Path, work: Path, request: bytes, jobs: list[BatchJob],
               keep: Callable[[dict[str, Any]], None]) -> None:
    project = str(Path(intercept.__file__).resolve().parents[1])
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": str(folder),
           "TMPDIR": str(folder), "PYTHONPATH": project, "PYTHONDONTWRITEBYTECODE": "1",
           "MPLBACKEND": "Agg", "LANG": "C.UTF-8"}
    stderr_path = folder / "stderr.txt"
    limit = STARTUP_SECONDS + sum(job.budget_seconds for job in jobs)
    with open(stderr_path, "wb") as stderr:
        child = subprocess.Popen(  # noqa: S603  # our own module, with the system's python
            [sys.executable, "-m", "intercept.grade.episode_child"], cwd=work, env=env,
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=stderr,
            start_new_session=True)
    ended = None
    try:
        assert child.stdin is not None and child.stdout is not None
        try:
            child.stdin.write(request)
            child.stdin.close()
        except BrokenPipeError:
            pass  # it died at once: said below
        ended = _read_rows(child, time.monotonic() + limit, stderr_path, keep, len(jobs))
    finally:
        _kill_group(child)
    done = 0 if ended is None else ended
    if done < len(jobs):
        if ended is None:
            reason = f"episode time limit: no result within {limit:g} s (stopped)"
        else:
            reason = (f"the episode's process ended ({_how(child.returncode)}) before its "
                      "result: killed by the submission's code?")
        tail = _printed(stderr_path, 0)[0]
        for job in jobs[done:]:
            keep(job.lost(reason, tail))


def _read_rows(child: subprocess.Popen[bytes], deadline: float, stderr_path: Path,
               keep: Callable[[dict[str, Any]], None], expected: int) -> int | None:
    """Pass on each row the child writes; the number read, or None past the deadline."""
    assert child.stdout is not None
    selector = selectors.DefaultSelector()
    selector.register(child.stdout, selectors.EVENT_READ)
    buffer, count, offset = b"", 0, 0
    while count < expected:
        remaining = deadline - time.monotonic()
        if remaining <= 0:
            return None
        if not selector.select(timeout=min(remaining, 1.0)):
            continue
        chunk = os.read(child.stdout.fileno(), 65536)
        if not chunk:
            return count  # the child is gone
        buffer += chunk
        while b"\n" in buffer and count < expected:
            line, buffer = buffer.split(b"\n", 1)
            try:
                result = json.loads(line)
            except json.JSONDecodeError:
                result = {"kind": "played", "caught": False, "moves": 0,
                          "reason": "the episode's process wrote no readable result"}
            result["stderr"], offset = _printed(stderr_path, offset)
            keep(result)
            count += 1
    return count


def _printed(path: Path, since: int) -> tuple[str, int]:
    """The end of what the child printed after byte ``since``, and where it ends now."""
    try:
        size = os.path.getsize(path)
        with open(path, "rb") as text:
            text.seek(max(since, size - STDERR_CHARS))
            return text.read(size).decode("utf-8", "replace"), size
    except OSError:
        return "", since


def _kill_group(child: subprocess.Popen[bytes]) -> None:
    """End the child and everything it started that stayed in its group (forks)."""
    try:
        os.killpg(child.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
    child.wait()


def _how(code: int | None) -> str:
    if code is not None and code < 0 and -code in signal.valid_signals():
        return f"killed by {signal.Signals(-code).name}"
    return f"exit code {code}"
