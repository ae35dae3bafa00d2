"""Running benchmark work: one episode or one oracle search per task, in worker processes.

Every task runs in a fresh process (``max_tasks_per_child=1``), so a task's peak memory is the
process's RSS high-water mark during the task minus its RSS when the task started (after
loading the map), and ``--workers 1`` and ``--workers N`` run the same code the same way.
Results come back in task order whatever order they finish in. Nothing here prints.
"""

from __future__ import annotations

import multiprocessing
import signal
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, TypeVar

from game.engine.guard import Limits, planner_factory
from game.engine.session import build_episode
from game.engine.stats import EpisodeStats
from game.engine.worker_processes import worker_context
from intercept.options import OptionError
from intercept.suites import BenchScene
from planners.course_rules import MOVE_LIMIT
from planners.errors import InterceptError
from planners.maps.scenario import Scenario
from planners.maps.world import WorldError
from planners.registry import is_builtin, warm_up

T = TypeVar("T")
R = TypeVar("R")


@dataclass(frozen=True)
class EpisodeTask:
    """One planner on one scene against the minimax target."""

    scene: BenchScene
    planner: str
    params: dict[str, Any] = field(default_factory=dict)
    clock: str = "logical"
    max_moves: int = MOVE_LIMIT
    time_budget: float | None = None  # seconds for the whole episode
    figure: Path | None = None  # write intercept.plots.plot_episode here
    limits: Limits = Limits()  # of one move; plug-ins run in a worker stopped past them


@dataclass(frozen=True)
class EpisodeResult(EpisodeStats):
    """An episode's figures with what was run and the memory it took."""

    scene: str
    planner: str
    params: dict[str, Any]
    peak_rss_mb: float

    @classmethod
    def of_task(cls, task: EpisodeTask, stats: EpisodeStats, peak_rss_mb: float) -> EpisodeResult:
        return cls(**asdict(stats), scene=task.scene.name, planner=task.planner,
                   params=dict(task.params), peak_rss_mb=peak_rss_mb)

    @classmethod
    def failed(cls, task: EpisodeTask, reason: str) -> EpisodeResult:
        """A row for an episode that could not be played, saying why."""
        return cls.of_task(task, EpisodeStats(False, 0, reason, 0.0, 0.0, 0.0, 0.0), 0.0)


@dataclass(frozen=True)
class OracleTask:
    scene: BenchScene
    max_states: int
    max_seconds: float


@dataclass(frozen=True)
class OracleSummary:
    """The oracle's answer for a scene: ``optimum`` is None unless proven."""

    scene: str
    status: str
    optimum: int | None
    lower_bound: int
    states: int
    seconds: float
    peak_rss_mb: float


class _Memory:
    """RSS above a baseline taken after setup: Linux's high-water mark (VmHWM) is reset at the
    baseline, so transients of loading the map (parsing map1 peaks far above its final size)
    do not count."""

    def __init__(self) -> None:
        with open("/proc/self/clear_refs", "w", encoding="ascii") as clear_refs:
            clear_refs.write("5")  # 5: reset the peak RSS to the current RSS
        self.baseline = self._status_mb("VmRSS")

    def peak_mb(self) -> float:
        return max(0.0, self._status_mb("VmHWM") - self.baseline)

    @staticmethod
    def _status_mb(field_name: str) -> float:
        with open("/proc/self/status", encoding="ascii") as status:
            for line in status:
                if line.startswith(field_name + ":"):
                    return int(line.split()[1]) / 1024  # kB
        raise OSError(f"/proc/self/status has no {field_name}")


def run_episode(task: EpisodeTask) -> EpisodeResult:
    """Play the task's episode; with a time budget, stop once it is spent (reported as such)."""
    try:
        world = task.scene.world()
    except WorldError as error:  # a listed scene that cannot be played: a row that says so
        return EpisodeResult.failed(task, f"scene not playable: {error}")
    if is_builtin(task.planner):
        warm_up(task.planner, **task.params)  # imports and compiled kernels before the baseline
    memory = _Memory()
    scenario = Scenario(world, task.planner, task.params, clock=task.clock,
                        max_moves=task.max_moves)
    try:
        episode = build_episode(scenario, rewindable=False, time_limit=task.limits.seconds,
                                make_planner=planner_factory(task.limits))
    except InterceptError as error:  # a plug-in that cannot be built: this row says why
        return EpisodeResult.failed(task, str(error))
    started = time.perf_counter()
    reason = None
    try:
        while not episode.finished:
            episode.play_round()
            spent = time.perf_counter() - started
            if task.time_budget is not None and spent > task.time_budget and not episode.finished:
                reason = f"gave up after {spent:.0f} s at move {episode.moves}"
                break
    finally:
        episode.close()  # before this process exits: it runs no atexit finalizers
    stats = EpisodeStats.of(episode)
    peak_mb = memory.peak_mb()  # before drawing: matplotlib is not the episode's memory
    if task.figure is not None:
        from intercept.plots import plot_episode

        plot_episode(episode, task.figure)
    if reason is not None:
        stats = replace(stats, reason=reason)
    return EpisodeResult.of_task(task, stats, peak_mb)


def run_oracle(task: OracleTask) -> OracleSummary:
    """The exact optimum of the scene, within the task's state and time limits."""
    from planners.oracle import solve, warm_up

    warm_up()
    try:
        world = task.scene.world()
    except WorldError as error:
        return OracleSummary(task.scene.name, f"scene not playable: {error}", None, 0, 0, 0.0, 0.0)
    memory = _Memory()
    result = solve(world.grid, world.robot, world.target, task.max_states, task.max_seconds)
    return OracleSummary(task.scene.name, result.status, result.optimal_moves, result.lower_bound,
                         result.states, result.seconds, memory.peak_mb())


def run_tasks(
    function: Callable[[T], R],
    tasks: Sequence[T],
    workers: int,
    on_done: Callable[[], None] | None = None,
    on_error: Callable[[T, BaseException], R] | None = None,
) -> list[R]:
    """``function`` over ``tasks``, each in a fresh process, at most ``workers`` at a time.

    A task whose process fails gives ``on_error(task, error)`` in its place (without it, the
    error is raised), so one bad episode does not lose the others. Ctrl+C stops every worker
    at once; the workers ignore it themselves, so none prints a traceback.
    """
    if workers < 1:
        raise OptionError(f"--workers must be at least 1, got {workers}")
    pool = ProcessPoolExecutor(workers, mp_context=worker_context(), max_tasks_per_child=1,
                               initializer=_ignore_interrupts)
    try:
        futures = [pool.submit(function, task) for task in tasks]
        if on_done is not None:
            for future in futures:
                future.add_done_callback(lambda _: on_done())
        results = []
        for task, future in zip(tasks, futures, strict=True):
            try:
                results.append(future.result())
            except Exception as error:  # a worker that died or raised: its row says so
                if on_error is None:
                    raise
                results.append(on_error(task, error))
        return results
    except KeyboardInterrupt:
        for child in multiprocessing.active_children():
            child.terminate()
        raise
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def _ignore_interrupts() -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)


def episode_failed(task: EpisodeTask, error: BaseException) -> EpisodeResult:
    """The row of an episode whose worker process failed."""
    return EpisodeResult.failed(task, f"failed: {type(error).__name__}: {error}")
