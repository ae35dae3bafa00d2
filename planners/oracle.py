"""The exact fewest robot moves to catch the course's minimax target, and a planner that plays it.

The minimax target's next cell depends only on the (robot cell, target cell) pair before the
robot's move, so the chase is a deterministic graph over joint states: a breadth-first search
from the start pair finds the fewest moves after which the robot is within one cell of the
target. The search runs level by level (compiled loops in planners.oracle_kernel); a search cut
short by a state or time limit says so and keeps a proven lower bound, never a guess.
"""

from __future__ import annotations

import math
import os
import resource
import time
from collections.abc import Generator
from dataclasses import dataclass, field
from types import ModuleType

import numpy as np

from planners.errors import InterceptError
from planners.events import Emit, PathPlanned, SearchStarted
from planners.maps.grid import Cell, Grid
from planners.protocol import Planner, SearchSteps, immediate

OPTIMAL, UNCATCHABLE, GAVE_UP = "optimal", "uncatchable", "gave up"
_FIRST_CAPACITY = 1 << 12
_FIRST_TABLE_BITS = 13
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


class _States:
    """The visited states in BFS order plus the hash table over them, grown on demand."""

    def __init__(self, kernel: ModuleType, cells: int) -> None:
        self.kernel = kernel
        self.cells = cells
        self.robots = np.empty(_FIRST_CAPACITY, np.int32)
        self.targets = np.empty(_FIRST_CAPACITY, np.int32)
        self._set_table(_FIRST_TABLE_BITS)
        self.count = 0

    def _set_table(self, bits: int) -> None:
        self.table = np.full(1 << bits, self.kernel.EMPTY, np.int64)
        self.shift = np.uint64(64 - bits + 3)
        self.bits = bits

    def add_start(self, robot: int, target: int) -> None:
        self.robots[0], self.targets[0] = robot, target
        self.kernel.insert(self.table, self.shift, np.int64(target) * self.cells + robot)
        self.count = 1

    def room(self, max_states: int | None) -> int:
        """How many states fit before the arrays or the table must grow (or the limit)."""
        room = min(self.robots.size, self.table.size // 2)
        return room if max_states is None else min(room, max_states)

    def grow(self) -> None:
        """Make room for one more expansion (MAX_SUCCESSORS new states)."""
        need = self.count + self.kernel.MAX_SUCCESSORS
        if need > self.robots.size:
            size = 2 * self.robots.size
            self.robots = np.concatenate([self.robots, np.empty(size - self.robots.size, np.int32)])
            self.targets = np.concatenate(
                [self.targets, np.empty(size - self.targets.size, np.int32)]
            )
        if need > self.table.size // 2:
            old = self.table
            self._set_table(self.bits + 1)
            self.kernel.rehash(old, self.table, self.shift)


_warmed_up = False


def warm_up() -> None:
    """Load the compiled kernels (from numba's disk cache, or compile them) by one small search
    that grows the tables once, so that no timed search pays for it."""
    global _warmed_up
    if not _warmed_up:
        _warmed_up = True
        solve(Grid.empty(64, 64), (0, 0), (63, 63))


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


def _kernel() -> ModuleType:
    from planners import oracle_kernel

    warm_up()
    return oracle_kernel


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
    if (grid.width + 2) * (grid.height + 2) >= 2**31:  # cells are stored as int32
        raise OracleError(f"map {grid.width}x{grid.height} is too large for the oracle")
    kernel = _kernel()
    started = time.perf_counter()
    free = np.frombuffer(grid.padded_free(), dtype=np.uint8).copy()
    stride, corners = grid.stride, grid.corner_cutting
    states = _States(kernel, free.size)
    states.add_start(grid.index(robot), grid.index(target))
    bounds = [0, 1]  # level k is states[bounds[k]:bounds[k + 1]]

    def ended(status: str, reason: str) -> OracleResult:
        return OracleResult(status, len(bounds) - 1, None, states.count,
                            time.perf_counter() - started, reason)

    while bounds[-2] < bounds[-1]:
        index, stop = bounds[-2], bounds[-1]
        while True:
            status, index, states.count, catch = kernel.expand_level(
                free, stride, corners, states.robots, states.targets, index, stop, states.count,
                states.room(max_states), states.table, states.shift,
            )
            if status != kernel.LEVEL_FULL:
                break
            if states.count + kernel.MAX_SUCCESSORS > max_states:
                return ended(GAVE_UP, f"state limit of {max_states} reached{why}")
            try:
                states.grow()
            except MemoryError:
                return ended(GAVE_UP, f"out of memory at {states.count} states")
        if status == kernel.LEVEL_CAUGHT:
            return _optimal(grid, kernel, free, states, bounds, index, catch, started)
        bounds.append(states.count)
        yield len(bounds) - 2
        if max_seconds is not None and time.perf_counter() - started > max_seconds:
            return ended(GAVE_UP, f"time limit of {max_seconds:g} s reached")
    return ended(UNCATCHABLE, "every reachable joint state was visited without a catch")


def _optimal(grid: Grid, kernel: ModuleType, free: np.ndarray, states: _States, bounds: list[int],
             last: int, catch: int, started: float) -> OracleResult:
    """Rebuild the optimal trajectory backwards, level by level, ending with the catch."""
    stride, corners = grid.stride, grid.corner_cutting
    robots, targets = states.robots, states.targets
    depth = len(bounds) - 2
    reply = int(kernel.reply_of(free, stride, np.int64(robots[last]), np.int64(targets[last])))
    chain = [last]
    for level in range(depth - 1, -1, -1):
        current = chain[-1]
        found = kernel.find_predecessor(
            free, stride, corners, robots, targets, bounds[level], bounds[level + 1],
            np.int64(robots[current]), np.int64(targets[current]),
        )
        assert found >= 0, "a visited state has a parent one level up"
        chain.append(int(found))
    chain.reverse()
    robot_path = [grid.cell(int(robots[i])) for i in chain] + [grid.cell(int(catch))]
    target_path = [grid.cell(int(targets[i])) for i in chain] + [grid.cell(reply)]
    moves = depth + 1
    return OracleResult(OPTIMAL, moves, moves, states.count, time.perf_counter() - started,
                        f"caught after {moves} moves at best", robot_path, target_path)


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
