"""Grading a class: which episodes are missing, running them on Dask, keeping each result the
moment it arrives, and the oracle's optimum per scene.

Nothing here decides scores or writes reports (intercept.grade.scoring, .report): a rerun with
other scoring rules only reads the results again.
"""

from __future__ import annotations

import time
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from intercept.grade.jobs import BatchJob, EpisodeJob, run_batch
from intercept.grade.oracle_cache import OracleCache, oracle_key, solve_scene
from intercept.grade.scenes import GradeScene
from intercept.grade.settings import Settings
from intercept.grade.store import ResultStore
from intercept.grade.submissions import Submission

BATCH = 10  # episodes of one submission per task: one Python start-up, streamed rows
POLL_SECONDS = 0.2


@dataclass
class Progress:
    """Episodes of this run: done (now or before), running (in batches that have begun on a
    worker and not ended), failed (the grader's failures: retried by the next run, never the
    student's row)."""

    total: int
    kept: int = 0  # done by an earlier run
    done: int = 0
    running: int = 0
    failed: int = 0
    errors: list[str] = field(default_factory=list)  # what the failures were, one line each


@dataclass(frozen=True)
class OracleLimits:
    max_states: int = 5_000_000
    max_seconds: float = 60.0


def plan_jobs(submissions: list[Submission], scenes: list[GradeScene],
              settings: Settings) -> list[EpisodeJob]:
    """Every (submission, scene) episode, submissions that cannot run at all excepted."""
    return [EpisodeJob(s.student, s.digest, s.entry, s.files, scene.name, scene.digest,
                       scene.robot, scene.target, settings)
            for s in submissions if not s.problem for scene in scenes]


def optima(client: Any, scenes: list[GradeScene], cache: OracleCache,
           limits: OracleLimits) -> dict[str, dict[str, Any]]:
    """The oracle's result per scene name, computed on the cluster where not cached (with
    nothing missing, ``client`` may be None)."""
    keys = {scene.name: oracle_key(scene.digest, limits.max_states, limits.max_seconds)
            for scene in scenes}
    missing = missing_optima(scenes, cache, limits)
    futures = {scene.name: client.submit(solve_scene, scene.blocked, scene.robot, scene.target,
                                         limits.max_states, limits.max_seconds, pure=False)
               for scene in missing}
    for name, future in futures.items():
        cache.put(keys[name], future.result())
    return {scene.name: cache.get(keys[scene.name]) or {} for scene in scenes}


def missing_optima(scenes: list[GradeScene], cache: OracleCache,
                   limits: OracleLimits) -> list[GradeScene]:
    return [scene for scene in scenes if cache.get(
        oracle_key(scene.digest, limits.max_states, limits.max_seconds)) is None]


def run_missing(client: Any, jobs: list[BatchJob], scenes: list[GradeScene],
                store: ResultStore, on_progress: Callable[[Progress], None],
                batch: int = BATCH) -> Progress:
    """Run every job whose key the store lacks, in batches of one submission's episodes; each
    row is stored the moment its episode ends (sent by the worker through a Dask queue), so
    Ctrl+C cancels what is left (raised on) and loses no finished episode."""
    from distributed import Queue

    todo = [job for job in jobs if job.key not in store]
    progress = Progress(total=len(jobs), kept=len(jobs) - len(todo), done=len(jobs) - len(todo))
    # A task, not scattered data: if the worker holding a grid is lost, the scheduler makes it
    # again from the task instead of failing every episode that needs it.
    grids = {scene.digest: client.submit(_grid, scene.blocked, key=f"grid-{scene.digest}")
             for scene in scenes}
    queue = Queue(f"grade-rows-{uuid.uuid4().hex}", client=client)
    pending = {}
    for chunk in _batches(todo, batch):
        needed = [grids.get(job.scene_digest) for job in chunk]  # None: a check's
        future = client.submit(run_batch_task, chunk, needed, queue.name, pure=False)
        pending[future] = chunk
    stored: set[str] = set()

    started = 0  # episodes of the batches that have begun

    def keep(row: dict[str, Any]) -> None:
        nonlocal started
        if "started" in row:
            started += int(row["started"])
            return
        if row["key"] not in stored:
            stored.add(row["key"])
            store.add(row)
            progress.done += 1

    try:
        while pending:
            for row in queue.get(batch=True):
                keep(row)
            for future in [f for f in pending if f.done()]:
                chunk = pending.pop(future)
                try:
                    for row in future.result():
                        keep(row)
                except Exception as error:  # the machinery's (a worker lost too often)
                    lost = [job for job in chunk if job.key not in stored]
                    progress.failed += len(lost)
                    progress.errors.append(f"{type(error).__name__}: {error}")
            finished = progress.done - progress.kept + progress.failed
            progress.running = max(0, min(started, len(todo)) - finished)
            on_progress(progress)
            time.sleep(POLL_SECONDS)
        for row in queue.get(batch=True):
            keep(row)
    except KeyboardInterrupt:
        client.cancel(list(pending))
        raise
    return progress


def run_batch_task(jobs: list[BatchJob], grids: list[np.ndarray | None],
                   queue_name: str) -> list[dict[str, Any]]:
    """The Dask task: a batch, its start and each row sent to the grader's queue."""
    from distributed import Queue

    queue = Queue(queue_name)
    queue.put({"started": len(jobs)})
    return run_batch(jobs, grids, on_row=queue.put)


def _batches(jobs: list[BatchJob], size: int) -> list[list[BatchJob]]:
    by_submission: dict[str, list[BatchJob]] = {}
    for job in jobs:
        by_submission.setdefault(job.submission, []).append(job)
    return [group[i:i + size] for group in by_submission.values()
            for i in range(0, len(group), size)]


def _grid(blocked: np.ndarray) -> np.ndarray:
    return blocked
