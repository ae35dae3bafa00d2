"""Breadth-first search over joint (robot cell, target cell) states against a modelled target.

A deterministic target's next cell depends only on the (robot, target) pair before the robot's
move, so the chase is a graph over joint states: the first level at which the robot can move
next to the target's reply gives the fewest moves to catch it. The search can be run a budget of
states at a time (the interceptor spreads one over many moves) or level by level (the oracle);
the loops are in planners.oracle_kernel (compiled on large maps). Cells may be blocked at the
root: the course lets the robot start on a wall, and its moves are checked where they land.
"""

from __future__ import annotations

import time
from types import ModuleType

import numpy as np

from planners.errors import InterceptError
from planners.kernel_choice import WARM_UP_SIDE, keep_freed_blocks, needs_compiled
from planners.maps.grid import Cell, Grid, chebyshev, is_caught

SEARCHING, OPTIMAL, UNCATCHABLE, GAVE_UP = "searching", "optimal", "uncatchable", "gave up"
#: Models the compiled search can predict, by target policy name.
MODELS = ("minimax", "stationary")
#: Levels whose states put the children nearest the target first. The trajectory rebuilt is
#: the first optimal one in search order, which its first moves decide: ordered, they lean
#: towards the target as a chase does (what holds up when the model is wrong); later levels
#: keep the kernel's faster order.
ORDERED_LEVELS = 32
_FIRST_CAPACITY = 1 << 12
_FIRST_TABLE_BITS = 13
#: Seconds a growth takes per slot of the new table (filling it, rehashing, copying the state
#: arrays): measured on each large growth, so that a timed search grows only when the growth
#: fits in the time left (doubling a table of 2^26 slots takes about a second).
_grow_seconds_per_slot = 5e-9
_MEASURED_GROWTH = 1 << 20  # slots of the smallest growth timed
_GROWTH_MARGIN = 2.0  # a larger growth costs more per slot (page faults), and the load varies

_warmed_up = False


def warm_up(grid: Grid | None = None) -> None:
    """Before searching on ``grid`` (None: some large map), load the compiled kernels (from
    numba's disk cache, or compile them) by one search on a map just large enough for them
    that grows the tables, so that no timed search pays for it. A small map needs only the
    kernels' module imported (its numpy loops), which is left to no timed call either, and
    the allocator readied for those loops (kernel_choice.keep_freed_blocks)."""
    global _warmed_up
    _kernels()
    if not needs_compiled(grid):
        keep_freed_blocks()
    if not _warmed_up and needs_compiled(grid):
        _warmed_up = True
        side = WARM_UP_SIDE
        search = JointSearch(Grid.empty(side, side), (0, 0), (side - 1, side - 1))
        search.advance()
        search.trajectory()


def _kernels() -> ModuleType:
    """The kernel module, imported on first use (never stored: planners are deep-copied)."""
    from planners import oracle_kernel

    return oracle_kernel


class MapTooLarge(InterceptError):
    """A map whose cells do not fit the search's 32-bit cell numbers."""


class JointSearch:
    """One breadth-first search from a root state; :meth:`advance` continues it.

    States are stored in BFS order (level k is ``robots[bounds[k]:bounds[k + 1]]``) beside an
    open-addressing hash table over them, both grown on demand. ``status`` is SEARCHING until
    the search proves the optimum, proves the target uncatchable, or passes ``max_states``.
    """

    def __init__(self, grid: Grid, robot: Cell, target: Cell, model: str = "minimax",
                 max_states: int | None = None, preferred: Cell | None = None) -> None:
        """``preferred``: a robot move from the root to put first. States descending from the
        root's first successor come first in every level, and the trajectory is rebuilt from
        the first catch found through the first parents, so the optimal trajectory begins with
        the preferred move whenever some optimal trajectory does."""
        if model not in MODELS:
            raise ValueError(f"the joint search models {' or '.join(MODELS)}, not {model!r}")
        if (grid.width + 2) * (grid.height + 2) >= 2**31:  # cells are stored as int32
            raise MapTooLarge(f"map {grid.width}x{grid.height} is too large for a joint search")
        self.grid = grid
        self.root = (robot, target)
        self.model = _kernels().MINIMAX if model == "minimax" else _kernels().STATIONARY
        self.max_states = max_states
        self.free = np.frombuffer(grid.padded_free(), dtype=np.uint8)
        self.cells = self.free.size
        self.robots = np.empty(_FIRST_CAPACITY, np.int32)
        self.targets = np.empty(_FIRST_CAPACITY, np.int32)
        numpy = _kernels().runs_numpy(self.free, grid.stride)
        #: A search begun with the numpy loops (a small map, numba not loaded) keeps them to its
        #: end, and each state's parent index: a trajectory is then read back a step per level,
        #: not by scanning each level above (in numpy a tenth of a millisecond a level: 0.4 s on
        #: a corridor's 4000). Its visited set is a bitset where that is small enough.
        self.parents = np.empty(_FIRST_CAPACITY, np.int32) if numpy else None
        dense = _kernels().dense_table(self.cells) if numpy else None
        self.hashed = dense is None  # a hash table, grown with the states; else a fixed bitset
        if dense is None:
            self._set_table(_FIRST_TABLE_BITS)
        else:
            self.table, self.shift, self.bits = dense, np.uint64(0), 0
        self.robots[0], self.targets[0] = grid.index(robot), grid.index(target)
        root_key = np.int64(grid.index(target)) * self.cells + grid.index(robot)
        _kernels().insert(self.table, self.shift, root_key)
        self.count = 1
        self.bounds = [0, 1]  # level k is states[bounds[k]:bounds[k + 1]]
        self.index = 0  # next state to expand
        self.status = SEARCHING
        #: Moves the root's catch is known to take at most (a simulated peer's episode), if
        #: known: no state kept that cannot catch within them (see :meth:`tighten`).
        self.bound: int | None = None
        self.growth_deferred = False  # the last advance stopped before a growth it had no time for
        self.out_of_memory = False  # why it GAVE_UP, if not at max_states
        self._catch: tuple[int, int] | None = None  # (state index, robot cell) of the catch
        self._trajectory: tuple[list[Cell], list[Cell]] | None = None  # rebuilt once
        #: The least robot-target gap (Chebyshev) of level ``depth``, and of the level being
        #: built (None: no state yet), folded in as states are added: a pass over a whole level
        #: of 60,000 states in numpy takes most of a millisecond, an ordinary call's time.
        self._least_gap = chebyshev(robot, target)
        self._building_gap: int | None = None
        if preferred is not None:
            self._expand_root(preferred)

    def _expand_root(self, preferred: Cell) -> None:
        """Expand the root here rather than in the kernel, ``preferred`` move first."""
        grid, k = self.grid, _kernels()
        robot, target = self.root
        reply = grid.cell(int(k.reply_of(self.free, grid.stride, self.model,
                                          np.int64(grid.index(robot)),
                                          np.int64(grid.index(target)))))
        moves = [(robot[0] + dx, robot[1] + dy) for dx in (-1, 0, 1) for dy in (-1, 0, 1)]
        moves = [m for m in moves if grid.is_legal_robot_move(robot, m)]
        moves.sort(key=lambda m: m != preferred)  # stable: the kernel's order otherwise
        for move in moves:
            if is_caught(move, reply):
                self._catch = (0, grid.index(move))
                self.status = OPTIMAL
                return
        for move in moves:
            key = np.int64(grid.index(reply)) * self.cells + grid.index(move)
            if k.insert(self.table, self.shift, key):
                self.robots[self.count] = grid.index(move)
                self.targets[self.count] = grid.index(reply)
                if self.parents is not None:
                    self.parents[self.count] = 0
                self.count += 1
        self._added(1)
        self._close_level()
        self.index = 1
        if self.count == 1:
            self.status = UNCATCHABLE

    def __getstate__(self) -> dict:
        """A copy (the game keeps one every 50 moves to rewind) leaves out a bitset of visited
        states, megabytes mostly zero: it is rebuilt from the states, which are its keys."""
        state = self.__dict__.copy()
        if not self.hashed:
            del state["table"]
        return state

    def __setstate__(self, state: dict) -> None:
        self.__dict__.update(state)
        if not self.hashed:
            keys = (self.targets[:self.count].astype(np.int64) * self.cells
                    + self.robots[:self.count])
            self.table = _kernels().dense_table(self.cells, keys)

    @property
    def depth(self) -> int:
        """The level being expanded: no catch in fewer than ``depth + 1`` moves."""
        return len(self.bounds) - 2

    @property
    def lower_bound(self) -> int:
        """Proven fewest moves (the optimum once ``status`` is OPTIMAL): more than ``depth``,
        and at least ``depth`` plus half the least Chebyshev gap between a robot and its
        target in level ``depth``. An optimal trajectory's state after ``depth`` moves is in
        that level (had it been reached sooner, the trajectory could be cut shorter), and each
        move closes the gap by at most 2 (a catch leaves at most 1). Where the robot is far
        behind a fleeing target this is far more than ``depth + 1``: what lets the interceptor
        prove an episode long enough to hide its slow calls (planners.call_budget)."""
        if self.status == OPTIMAL:
            return self.depth + 1
        return self.depth + max(1, self._least_gap // 2)

    def _added(self, first: int) -> None:
        """Fold the gaps of the states from ``first`` on (of the level being built) in."""
        if self.count > first:
            least = int(self._gaps(first, self.count)[1].min())
            building = self._building_gap
            self._building_gap = least if building is None else min(building, least)

    def _close_level(self) -> None:
        """The level being built is complete: it becomes level ``depth``."""
        self.bounds.append(self.count)
        self._least_gap, self._building_gap = self._building_gap or 0, None

    def tighten(self, moves: int) -> None:
        """The root's catch takes at most ``moves`` moves (a peer's simulated episode under the
        same model catches in as many): from here on a successor at level j is kept only if it
        could still catch by move ``moves``, its robot within 2 (moves - j) + 1 cells of its
        target (Chebyshev: each move closes that gap by at most 2). Every state of an optimal
        trajectory, and the first parent of every state kept, passes that test, so the optimum
        and the trajectory found are those of the search without it, from fewer states."""
        if self.bound is None or moves < self.bound:
            self.bound = moves

    def _reach(self) -> int:
        """The farthest a successor of the level being expanded may be from its target."""
        if self.bound is None:
            return _kernels().UNBOUNDED
        return 2 * (self.bound - self.depth - 1) + 1

    def level_start(self) -> int:
        return self.bounds[-2]

    def _set_table(self, bits: int) -> None:
        self.table = np.full(1 << bits, _kernels().EMPTY, np.int64)
        self.shift = np.uint64(64 - bits + 3)
        self.bits = bits

    def _room(self, limit: int | None) -> int:
        room = min(self.robots.size, self.table.size // 2) if self.hashed else self.robots.size
        for bound in (limit, self.max_states):
            if bound is not None:
                room = min(room, bound)
        return room

    def _growth_slots(self) -> int:
        """Slots the next growth writes: the doubled table, and the state arrays if they grow."""
        need = self.count + _kernels().MAX_SUCCESSORS
        slots = 2 * self.table.size if self.hashed and need > self.table.size // 2 else 0
        return slots + (self.robots.size if need > self.robots.size else 0)

    def _grow(self) -> None:
        """Make room for one more expansion (MAX_SUCCESSORS new states), timing large growths."""
        global _grow_seconds_per_slot
        slots = self._growth_slots()
        started = time.perf_counter()
        need = self.count + _kernels().MAX_SUCCESSORS
        if need > self.robots.size:
            extra = self.robots.size
            self.robots = np.concatenate([self.robots, np.empty(extra, np.int32)])
            self.targets = np.concatenate([self.targets, np.empty(extra, np.int32)])
            if self.parents is not None:
                self.parents = np.concatenate([self.parents, np.empty(extra, np.int32)])
        if self.hashed and need > self.table.size // 2:
            old = self.table
            self._set_table(self.bits + 1)
            _kernels().rehash(old, self.table, self.shift)
        if slots >= _MEASURED_GROWTH:
            _grow_seconds_per_slot = (time.perf_counter() - started) / slots

    def advance(self, budget: int | None = None, one_level: bool = False,
                deadline: float | None = None, stop: float | None = None) -> None:
        """Visit up to ``budget`` more states (None: no limit), stopping early at the end of the
        current level when ``one_level``, or when the search ends. With a ``deadline``
        (perf_counter) it also stops before a growth of its tables that would not end by then
        (``growth_deferred``): that growth is the one step of a search that cannot be split.
        With ``stop`` (perf_counter) it stops at the end of a level once that time has passed:
        a budget of a few hundred states can span hundreds of levels in a corridor or a maze,
        and in numpy each level costs a tenth of a millisecond."""
        limit = None if budget is None else self.count + budget
        k = _kernels()
        self.growth_deferred = False
        while self.status == SEARCHING:
            added = self.count
            status, self.index, self.count, catch = k.expand_level(
                self.free, self.grid.stride, self.grid.corner_cutting, self.model, self.robots,
                self.targets, self.index, self.bounds[-1], self.count, self._room(limit),
                self.table, self.shift, self.depth < ORDERED_LEVELS, self._reach(),
                self.parents,
            )
            self._added(added)
            if status == k.LEVEL_CAUGHT:
                self._catch = (self.index, int(catch))
                self.status = OPTIMAL
                return
            if status == k.LEVEL_FULL:
                if self.max_states is not None and self.count + k.MAX_SUCCESSORS > self.max_states:
                    self.status = GAVE_UP
                    return
                if limit is not None and self.count + k.MAX_SUCCESSORS > limit:
                    return
                if deadline is not None and (time.perf_counter() + _GROWTH_MARGIN
                                             * _grow_seconds_per_slot * self._growth_slots()
                                             > deadline):
                    self.growth_deferred = True
                    return
                try:
                    self._grow()
                except MemoryError:
                    self.status, self.out_of_memory = GAVE_UP, True
                    return
                continue
            self._close_level()
            if self.count == self.bounds[-2]:
                # With a bound, no state left means none catches within it: the model that
                # bound came from was not this one.
                self.status = UNCATCHABLE if self.bound is None else GAVE_UP
                return
            if one_level or (stop is not None and time.perf_counter() >= stop):
                return

    def nearest_in_level(self, field: np.ndarray | None = None, beyond: int | None = None) -> int:
        """The state of the level being expanded (all of it is known) whose robot is nearest
        its target: where a search that could not finish in time roots the next one, the robot
        walking there meanwhile. Nearest by a lower bound on the robot's moves to the target:
        their Chebyshev distance, or, with a ``field`` (robot moves from some cell plus one,
        per padded cell, 0 where not reached), the difference of their distances in it when
        larger (a wall between them counts). A robot cell the field has not reached is at least
        ``beyond`` moves from its source (None: it cannot reach it). The first in search order
        on ties."""
        start = self.bounds[-2]
        robots, gap, targets = self._level_gaps()
        if field is not None:
            there, here = field[robots].astype(np.int64), field[targets].astype(np.int64)
            unknown = np.iinfo(np.int32).max if beyond is None else beyond + 1
            there[there == 0] = unknown
            gap = np.where(here > 0, np.maximum(gap, np.abs(there - here)), gap)
        return start + int(np.argmin(gap))

    def nearest_along(self, field: np.ndarray) -> int:
        """The state of the level being expanded whose robot has the fewest moves in ``field``
        (robot moves from the target's cell plus one, per padded cell, 0 where unknown), then
        the smallest Chebyshev distance to its target: on maps of walls and corridors, a robot
        near its target but on the wrong side of a wall follows the target round, while one
        heading for the target's cell by the shortest way cuts it off."""
        start = self.bounds[-2]
        robots, gap, _ = self._level_gaps()
        moves = field[robots].astype(np.int64)
        moves[moves == 0] = np.iinfo(np.int64).max
        return start + int(np.lexsort((np.arange(robots.size), gap, moves))[0])

    def _level_gaps(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The robots, gaps and targets of the level being expanded."""
        return self._gaps(self.bounds[-2], self.bounds[-1])

    def _gaps(self, start: int, stop: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The robots of states ``start`` to ``stop``, their Chebyshev gaps to their targets,
        and the targets."""
        stride = self.grid.stride
        robots, targets = self.robots[start:stop], self.targets[start:stop]
        gap = np.maximum(np.abs(robots // stride - targets // stride),
                         np.abs(robots % stride - targets % stride))
        return robots, gap, targets

    def robot_cells(self, start: int, stop: int) -> list[Cell]:
        """Robot cells of the states numbered ``start`` to ``stop``, each once, in the order
        first visited: what a front end shows of the search."""
        cells, first = np.unique(self.robots[start:stop], return_index=True)
        return [self.grid.cell(int(cells[i])) for i in np.argsort(first, kind="stable")]

    def trajectory(self) -> tuple[list[Cell], list[Cell]]:
        """The optimal joint trajectory (root first, the catch last) once OPTIMAL: rebuilt on
        the first call (a scan of the levels: tens of milliseconds on millions of states),
        copies of it afterwards."""
        assert self.status == OPTIMAL and self._catch is not None
        if self._trajectory is None:
            last, catch = self._catch
            reply = int(_kernels().reply_of(self.free, self.grid.stride, self.model,
                                            np.int64(self.robots[last]),
                                            np.int64(self.targets[last])))
            robots, targets = self.path_to(last, self.depth)
            self._trajectory = (robots + [self.grid.cell(catch)],
                                targets + [self.grid.cell(reply)])
        return list(self._trajectory[0]), list(self._trajectory[1])

    def path_to(self, index: int, level: int) -> tuple[list[Cell], list[Cell]]:
        """A shortest joint trajectory from the root to state ``index`` of ``level``.

        Rebuilt backwards level by level: each state's parent is read from ``parents`` or,
        where none are kept (a search in the compiled loops), found by scanning the level
        above."""
        k, grid = _kernels(), self.grid
        chain = [index]
        for above in range(level - 1, -1, -1):
            if self.parents is not None:
                chain.append(int(self.parents[chain[-1]]))
                continue
            current = chain[-1]
            found = k.find_predecessor(
                self.free, grid.stride, grid.corner_cutting, self.model, self.robots,
                self.targets, self.bounds[above], self.bounds[above + 1],
                np.int64(self.robots[current]), np.int64(self.targets[current]),
            )
            assert found >= 0, "a visited state has a parent one level up"
            chain.append(int(found))
        chain.reverse()
        return ([grid.cell(int(self.robots[i])) for i in chain],
                [grid.cell(int(self.targets[i])) for i in chain])
