"""Running benchmark work: one episode or one oracle search per task, in worker processes.

Every task runs in a fresh process (``max_tasks_per_child=1``), so a task's peak memory is the
process's RSS high-water mark during the task minus its RSS when the task started (after
loading the map), and ``--workers 1`` and ``--workers N`` run the same code the same way.
Results come back in task order whatever order they finish in. Nothing here prints.
"""

from __future__ import annotations

import multiprocessing
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, TypeVar

from game.engine.session import build_episode
from game.engine.stats import EpisodeStats
from intercept.options import OptionError
from intercept.suites import BenchScene
from planners.course_rules import MOVE_LIMIT
from planners.maps.scenario import Scenario
from planners.maps.world import WorldError
from planners.registry import warm_up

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
        unplayable = EpisodeStats(False, 0, f"scene not playable: {error}", 0.0, 0.0, 0.0, 0.0)
        return EpisodeResult.of_task(task, unplayable, 0.0)
    warm_up(task.planner, **task.params)  # imports and compiled kernels before the baseline
    memory = _Memory()
    scenario = Scenario(world, task.planner, task.params, clock=task.clock,
                        max_moves=task.max_moves)
    episode = build_episode(scenario, rewindable=False)
    started = time.perf_counter()
    reason = None
    while not episode.finished:
        episode.play_round()
        spent = time.perf_counter() - started
        if task.time_budget is not None and spent > task.time_budget and not episode.finished:
            reason = f"gave up after {spent:.0f} s at move {episode.moves}"
            break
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
) -> list[R]:
    """``function`` over ``tasks``, each in a fresh process, at most ``workers`` at a time."""
    if workers < 1:
        raise OptionError(f"--workers must be at least 1, got {workers}")
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(workers, mp_context=context, max_tasks_per_child=1) as pool:
        futures = [pool.submit(function, task) for task in tasks]
        if on_done is not None:
            for future in futures:
                future.add_done_callback(lambda _: on_done())
        return [future.result() for future in futures]
