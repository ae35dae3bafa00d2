"""One graded episode as a task a Dask worker runs: the submission's files are written to a
fresh temporary working folder, the episode runs in a child process there (its own session,
so the whole process group is killed when it ends: hung planners, lingering forks), and the
result comes back as a plain dict.

A result is the student's whatever their code did (crashed, hung, killed its own process).
Only a failure of this machinery itself (the child could not be started) raises, so the
grader can retry the episode elsewhere and never count it against the student.
"""

from __future__ import annotations

import json
import os
import pickle
import shutil
import signal
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

import intercept
from intercept.grade.settings import Settings

STARTUP_SECONDS = 60.0  # Python, numpy and the plug-in's imports, before the episode's clock
STDERR_CHARS = 1500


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


def run_job(job: EpisodeJob, blocked: np.ndarray) -> dict[str, Any]:
    """Play the job's episode in a child process in a temporary folder; the row's fields."""
    with tempfile.TemporaryDirectory(prefix="intercept-grade-") as temporary:
        folder = Path(temporary)
        work = folder / "work"
        _write_files(work, job.files)
        path, _, name = job.entry.partition(":")
        request = pickle.dumps((f"{work / path}:{name}", blocked, job.robot, job.target,
                                job.settings))
        result = _run_child(folder, work, request, job.settings)
        shutil.rmtree(work, ignore_errors=True)  # even files the planner made read-only
    return {"key": job.key, "student": job.student, "submission": job.submission,
            "scene": job.scene, "scene_digest": job.scene_digest,
            "settings": job.settings.digest(), **result}


def _write_files(work: Path, files: tuple[tuple[str, bytes], ...]) -> None:
    work.mkdir()
    for name, data in files:
        target = (work / name).resolve()
        if work.resolve() not in target.parents:
            continue  # a name like ../x: never written outside the folder
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_bytes(data)


def _run_child(folder: Path, work: Path, request: bytes, settings: Settings) -> dict[str, Any]:
    project = str(Path(intercept.__file__).resolve().parents[1])
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "HOME": str(folder),
           "TMPDIR": str(folder), "PYTHONPATH": project, "PYTHONDONTWRITEBYTECODE": "1",
           "MPLBACKEND": "Agg", "LANG": "C.UTF-8"}
    stderr_path = folder / "stderr.txt"
    with open(stderr_path, "wb") as stderr:
        child = subprocess.Popen(  # noqa: S603  # our own module, with the system's python
            [sys.executable, "-m", "intercept.grade.episode_child"], cwd=work, env=env,
            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=stderr,
            start_new_session=True)
    limit = STARTUP_SECONDS + settings.episode_seconds + settings.move_seconds
    try:
        out, _ = child.communicate(request, timeout=limit)
        timed_out = False
    except subprocess.TimeoutExpired:
        out, timed_out = b"", True
    finally:
        _kill_group(child)
    tail = stderr_path.read_bytes()[-STDERR_CHARS:].decode("utf-8", "replace")
    lines = out.decode("utf-8", "replace").strip().splitlines()
    if timed_out:
        result = {"kind": "played", "caught": False, "moves": 0,
                  "reason": f"episode time limit: no result within {limit:g} s (stopped)"}
    elif lines:
        try:
            result = json.loads(lines[-1])
        except json.JSONDecodeError:
            result = {"kind": "played", "caught": False, "moves": 0,
                      "reason": "the episode's process wrote no readable result"}
    else:
        result = {"kind": "played", "caught": False, "moves": 0,
                  "reason": f"the episode's process ended ({_how(child.returncode)}) before "
                  "its result: killed by the submission's code?"}
    result["stderr"] = tail
    return result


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
