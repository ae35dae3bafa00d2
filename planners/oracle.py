"""The exact fewest robot moves to catch the course's minimax target, and a planner that plays it.

The minimax target's next cell depends only on the (robot cell, target cell) pair before the
robot's move, so the chase is a deterministic graph over joint states: a breadth-first search
from the start pair finds the fewest moves after which the robot is within one cell of the
target. The search (planners.joint_search) runs level by level; a search cut short by a state or
time limit says so and keeps a proven lower bound, never a guess.
"""

from __future__ import annotations

import math
import os
import resource
import time
from collections.abc import Generator
from dataclasses import dataclass, field

from planners.errors import InterceptError
from planners.events import Emit, PathPlanned, SearchStarted
from planners.joint_search import GAVE_UP, OPTIMAL, UNCATCHABLE, JointSearch, MapTooLarge, warm_up
from planners.maps.grid import Cell, Grid
from planners.protocol import Planner, SearchSteps, immediate

__all__ = ["GAVE_UP", "OPTIMAL", "UNCATCHABLE", "Oracle", "OracleError", "OracleResult", "solve",
           "solve_steps", "warm_up"]

#: Peak bytes per visited state: two int32 cells, the int64 hash table at half load, and the
#: copies made while an array doubles (map7 measured 44).
BYTES_PER_STATE = 50


class OracleError(InterceptError):
    """The oracle cannot give a move: it gave up, or the target cannot be caught."""


@dataclass(frozen=True)
class OracleResult:
    """What a search proved. ``lower_bound <= optimum <= upper_bound`` whenever catchable.

    ``robot_path``/``target_path`` are the optimal joint trajectory (start first, one cell per
    move; empty unless ``status`` is optimal). ``states`` counts the joint states visited.
    """

    status: str
    lower_bound: int
    upper_bound: int | None
    states: int
    seconds: float
    reason: str
    robot_path: list[Cell] = field(default_factory=list)
    target_path: list[Cell] = field(default_factory=list)

    @property
    def optimal_moves(self) -> int | None:
        return self.lower_bound if self.status == OPTIMAL else None


def memory_state_limit() -> int:
    """As many states as fit in half the memory available now (and under this process's
    address-space limit), so a search without ``max_states`` gives up with its bounds instead
    of dying of MemoryError."""
    available = _available_bytes()
    soft, _ = resource.getrlimit(resource.RLIMIT_AS)
    if soft != resource.RLIM_INFINITY:
        available = min(available, soft)
    return max(1, available // 2 // BYTES_PER_STATE)


def _available_bytes() -> int:
    try:
        with open("/proc/meminfo", encoding="ascii") as meminfo:
            for line in meminfo:
                if line.startswith("MemAvailable:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE")


def solve_steps(
    grid: Grid,
    robot: Cell,
    target: Cell,
    max_states: int | None = None,
    max_seconds: float | None = None,
) -> Generator[int, None, OracleResult]:
    """The search as a generator: yields the depth after each BFS level, returns the result.

    ``max_states`` is capped by :func:`memory_state_limit`; reaching either limit, or running
    out of memory anyway, gives up with the proven lower bound.
    """
    memory_limit = memory_state_limit()
    why = ""
    if max_states is None or max_states > memory_limit:
        max_states, why = memory_limit, " (as many as fit in half the available memory)"
    if not grid.in_bounds(robot):
        raise OracleError(f"robot cell {robot} is outside the map")
    if not grid.is_free(target):  # the robot may start on a wall (map7); its moves are checked
        raise OracleError(f"target cell {target} is not a free cell of the map")
    try:
        search = JointSearch(grid, robot, target, "minimax", max_states)
    except MapTooLarge as error:
        raise OracleError(str(error)) from None
    warm_up(grid)
    started = time.perf_counter()
    while True:
        search.advance(one_level=True)
        seconds = time.perf_counter() - started
        if search.status == OPTIMAL:
            robot_path, target_path = search.trajectory()
            moves = search.lower_bound
            return OracleResult(OPTIMAL, moves, moves, search.count,
                                time.perf_counter() - started,
                                f"caught after {moves} moves at best", robot_path, target_path)
        if search.status == UNCATCHABLE:
            reason = "every reachable joint state was visited without a catch"
            return OracleResult(UNCATCHABLE, search.lower_bound, None, search.count, seconds,
                                reason)
        if search.status == GAVE_UP:
            reason = (f"out of memory at {search.count} states" if search.out_of_memory
                      else f"state limit of {max_states} reached{why}")
            return OracleResult(GAVE_UP, search.lower_bound, None, search.count, seconds, reason)
        yield search.depth
        if max_seconds is not None and seconds > max_seconds:
            return OracleResult(GAVE_UP, search.lower_bound, None, search.count, seconds,
                                f"time limit of {max_seconds:g} s reached")


def solve(
    grid: Grid,
    robot: Cell,
    target: Cell,
    max_states: int | None = None,
    max_seconds: float | None = None,
) -> OracleResult:
    """Run :func:`solve_steps` to the end."""
    steps = solve_steps(grid, robot, target, max_states, max_seconds)
    while True:
        try:
            next(steps)
        except StopIteration as finished:
            return finished.value


class Oracle(Planner):
    """The exact optimum against a known deterministic target: a breadth-first search over joint
    (robot cell, target cell) states against the course's minimax rule, then follow its path."""

    name = "oracle"
    summary = "exact fewest moves against the minimax target (joint-state BFS), then follow it"

    def __init__(self, max_states: int = 500_000_000, max_seconds: float = math.inf) -> None:
        """A search that would pass ``max_states`` states or ``max_seconds`` raises OracleError.
        The planner counts one expansion per BFS level."""
        super().__init__()
        if max_states <= 0 or max_seconds <= 0:
            raise ValueError("max_states and max_seconds must be positive")
        self.max_states = int(max_states)
        self.max_seconds = float(max_seconds)
        self._trajectory: list[tuple[Cell, Cell]] = []
        self._step = 0


    def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
        super().reset(grid, robot, target)
        warm_up(grid)  # a large map's compiled kernels load here, not in the first call
        self._trajectory, self._step = [], 0

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        assert self.grid is not None
        step = self._step
        if step + 1 < len(self._trajectory) and self._trajectory[step] == (robot, target):
            self._step = step + 1
            return (yield from immediate(self._trajectory[step + 1][0]))
        # First call, or the target left the minimax line: search from here.
        if emit is not None:
            emit(SearchStarted(robot, target, None))
        seconds = None if math.isinf(self.max_seconds) else self.max_seconds
        result = yield from solve_steps(self.grid, robot, target, self.max_states, seconds)
        if result.status != OPTIMAL:
            raise OracleError(f"oracle: {result.reason}")
        if emit is not None:
            emit(PathPlanned(tuple(result.robot_path)))
        self._trajectory = list(zip(result.robot_path, result.target_path, strict=True))
        self._step = 1
        return result.robot_path[1]
