"""The paper's future work, map de-sizing: plan on a map m times smaller, walk it on the big one.

Every m x m block of the map becomes one cell of a small map (``planners.maps.coarse``: how a
block counts as blocked is a parameter). The inner planner, any registered one, plans there from
the robot's block to the target's; the robot then walks into the next block of that small path
with a local A* on the real cells of the blocks around it, so it never steps into a wall even
where a block the small map calls free is partly blocked. Within one block of the target the
local search heads for the target itself. Where the small map misleads (a block it calls free
cannot be crossed, or it has no path at all) the local search can end where the robot stands;
the robot then follows an A* path on the whole map towards the target instead of standing
still. The paper accepts a longer path for a much smaller
search; ``intercept sweep --planner desized --param m`` measures how much longer.
"""

from __future__ import annotations

import copy
import math
from collections import deque
from collections.abc import Callable, Generator
from dataclasses import replace

from planners.astar_kernel import compiled_astar, warm_up
from planners.bounded_astar import Heuristic, bounded_astar, check_choice
from planners.events import (
    CoarseMap,
    CoarsePath,
    Emit,
    Event,
    FrontierChosen,
    NodeExpanded,
    NodeOpened,
    OuterAdded,
    PathPlanned,
    SearchStarted,
)
from planners.maps.coarse import BLOCK_RULES, block_of, coarse_blocked
from planners.maps.grid import Cell, Grid, chebyshev
from planners.protocol import Planner, SearchSteps, immediate

CoarseStep = Generator[int | None, None, tuple[Cell, tuple[Cell, ...], Planner]]
LocalPath = Generator[int | None, None, tuple[list[Cell], bool]]

#: How many blocks away from the robot's the local search looks at most.
MAX_REACH = 4


class Desized(Planner):
    """An inner planner on a de-sized map, followed with a local search on the real one."""

    name = "desized"
    summary = "the paper's map de-sizing: plan on m x m blocks, walk with a local A*"

    def __init__(self, m: int = 10, inner: str = "astar", blocked: str = "passable") -> None:
        """``m``: the block size; ``inner``: the planner that plans on the small map;
        ``blocked``: when a block is blocked: "any" cell, the "majority" of its cells, or
        unless a path crosses it ("passable")."""
        # The registry resolves the inner name. Built-ins only: plug-in code runs in a guarded
        # worker process (game.engine.guard), never inside another planner.
        from planners.registry import BUILTIN, create_planner

        super().__init__()
        if m < 1:
            raise ValueError(f"m must be at least 1, got {m}")
        check_choice("blocked", blocked, BLOCK_RULES)
        if inner == self.name:
            raise ValueError("the inner planner of desized cannot be desized")
        if inner not in BUILTIN:
            raise ValueError(f"the inner planner of desized must be a built-in one "
                             f"({', '.join(sorted(set(BUILTIN) - {self.name}))}), got {inner!r}")
        self.m = int(m)
        self.inner = inner
        self.blocked = blocked
        self._inner = create_planner(inner)
        self._coarse: Grid | None = None
        self._step: tuple[Cell, Cell] | None = None  # (robot's block when asked, next block)
        self._coarse_path: tuple[Cell, ...] = ()
        self._walk: deque[Cell] = deque()  # the rest of the local path into ``_step[1]``
        self._detour: deque[Cell] = deque()  # the rest of a whole-map path, where it stalled

    def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
        super().reset(grid, robot, target)
        warm_up(grid)  # the whole-map detour's search, compiled on a large map
        small = coarse_blocked(grid.blocked, self.m, self.blocked, grid.corner_cutting)
        self._coarse = Grid(small, grid.corner_cutting)
        self._inner.reset(self._coarse, block_of(robot, self.m), block_of(target, self.m))
        self._step, self._coarse_path, self._walk = None, (), deque()
        self._detour = deque()

    @property
    def coarse_grid(self) -> Grid | None:
        """The small map the inner planner works on (None before reset)."""
        return self._coarse

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        assert self.grid is not None
        if self._detour and self.grid.is_legal_robot_move(robot, self._detour[0]):
            return (yield from immediate(self._detour.popleft()))
        self._detour.clear()
        move = yield from self._coarse_move(robot, target, emit)
        if move == robot and chebyshev(robot, target) > 1:
            move = self._start_detour(robot, target, emit)
        return move

    def _start_detour(self, robot: Cell, target: Cell, emit: Emit) -> Cell:
        """The first step of an A* path on the whole map towards the target, the rest kept
        for the next moves: where the small map's plan left the robot standing still."""
        assert self.grid is not None
        path, _ = compiled_astar(self.grid, robot, target, 1.0)
        if emit is not None:
            emit(PathPlanned(tuple(path)))
        self._detour = deque(path[2:])
        self._step, self._walk = None, deque()
        return path[1] if len(path) > 1 else robot

    def _coarse_move(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        """The move the small map's plan and the local search give."""
        assert self.grid is not None and self._coarse is not None
        here, there = block_of(robot, self.m), block_of(target, self.m)
        if emit is not None:
            emit(SearchStarted(robot, target, None))
            emit(CoarseMap(self.m, self._coarse.blocked))
        if chebyshev(here, there) <= 1:  # the target is in a block next to the robot's
            walk, _ = yield from self._local_path(robot, _around(target, 1), emit)
            self._step, self._coarse_path = None, (here, there)
            return self._take(walk, robot)
        # Follow the local path into the next block to its end, even where it crosses another
        # block on the way: planning afresh there can send the robot back the way it came.
        if self._step is not None and (self._step[0] == here or self._walk):
            following = self._walk and self.grid.is_legal_robot_move(robot, self._walk[0])
            if emit is not None:
                emit(CoarsePath(self._coarse_path))
            if following:
                return (yield from immediate(self._walk.popleft()))
            next_block, coarse_path, inner = self._step[1], self._coarse_path, self._inner
        else:
            next_block, coarse_path, inner = yield from self._coarse_step(here, there, emit)
        # Where the small map leads nowhere (the inner planner stays), head for the target.
        box = self._block_cells(next_block) if next_block != here else _around(target, 1)
        walk, arrives = yield from self._local_path(robot, box, emit)
        # Ask the inner planner again next move when this step cannot be walked.
        self._step = (here, next_block) if arrives and next_block != here else None
        self._coarse_path, self._inner = coarse_path, inner
        return self._take(walk, robot)

    def _coarse_step(self, here: Cell, there: Cell, emit: Emit) -> CoarseStep:
        """The inner planner's next block, its small path when it made one, and the inner
        planner after planning: a copy, so that this planner changes only after its last
        yield (the local search still yields after this one)."""
        assert self._coarse is not None
        inner = copy.deepcopy(self._inner, {id(self._coarse): self._coarse})
        paths: list[tuple[Cell, ...]] = []

        def keep_path(event: Event) -> None:
            if isinstance(event, PathPlanned):
                paths.append(event.cells)

        next_block = yield from inner.plan(here, there, None if emit is None else keep_path)
        coarse_path = paths[-1] if paths else (here, next_block)
        if emit is not None:
            emit(CoarsePath(coarse_path))
        return next_block, coarse_path, inner

    def _block_cells(self, block: Cell) -> tuple[Cell, Cell]:
        assert self.grid is not None
        m = self.m
        return ((block[0] * m, block[1] * m),
                (min(block[0] * m + m, self.grid.width) - 1,
                 min(block[1] * m + m, self.grid.height) - 1))

    def _local_path(self, robot: Cell, box: tuple[Cell, Cell], emit: Emit) -> LocalPath:
        """A* on the real cells of the blocks around the robot into ``box``: first the 3 x 3
        blocks, then twice as far each time the box cannot be reached within them (a block the
        small map calls free may be entered only from another side), up to ``MAX_REACH``
        blocks away, so that one move never searches the whole big map. Returns the path and
        whether it gets there (if not, the path leads to the searched cell nearest the box)."""
        assert self.grid is not None
        m, grid = self.m, self.grid
        bx, by = block_of(robot, m)
        reach = 1
        while True:
            x0, y0 = max(0, (bx - reach) * m), max(0, (by - reach) * m)
            x1, y1 = min(grid.width, (bx + reach + 1) * m), min(grid.height, (by + reach + 1) * m)
            window = Grid(grid.blocked[x0:x1, y0:y1], grid.corner_cutting)
            (lx, ly), (hx, hy) = box
            low = (min(max(lx - x0, 0), x1 - x0 - 1), min(max(ly - y0, 0), y1 - y0 - 1))
            high = (max(min(hx - x0, x1 - x0 - 1), 0), max(min(hy - y0, y1 - y0 - 1), 0))
            centre = ((low[0] + high[0]) // 2, (low[1] + high[1]) // 2)
            shown = None if emit is None else _shifting(emit, (x0, y0))
            tree = yield from bounded_astar(
                window, (robot[0] - x0, robot[1] - y0), centre, _to_box(window, low, high),
                shown, goal_box=(low, high),
            )
            whole_map = (x0, y0, x1, y1) == (0, 0, grid.width, grid.height)
            if tree.reached_goal or whole_map or reach >= MAX_REACH:
                return [(x + x0, y + y0) for x, y in tree.path], tree.reached_goal
            reach *= 2

    def _take(self, walk: list[Cell], robot: Cell) -> Cell:
        """The first step of a local path; the rest is kept for the next moves."""
        self._walk = deque(walk[2:])
        return walk[1] if len(walk) > 1 else robot


def _shifting(emit: Callable[[Event], None], offset: Cell) -> Callable[[Event], None]:
    """An emit that moves the local search's cells from its window to the map (its own
    SearchStarted is dropped: this call's began with the small map's events)."""
    dx, dy = offset

    def move(cell: Cell) -> Cell:
        return (cell[0] + dx, cell[1] + dy)

    def forward(event: Event) -> None:
        match event:
            case NodeOpened(cell=cell, parent=parent):
                emit(replace(event, cell=move(cell), parent=parent and move(parent)))
            case NodeExpanded(cell=cell) | OuterAdded(cell=cell) | FrontierChosen(cell=cell):
                emit(replace(event, cell=move(cell)))
            case PathPlanned(cells=cells):
                emit(PathPlanned(tuple(move(cell) for cell in cells)))
            case SearchStarted():
                pass
            case _:
                emit(event)

    return forward


def _around(cell: Cell, radius: int) -> tuple[Cell, Cell]:
    return ((cell[0] - radius, cell[1] - radius), (cell[0] + radius, cell[1] + radius))


def _to_box(grid: Grid, low: Cell, high: Cell) -> Heuristic:
    """Straight-line distance from a flat index to the nearest cell of the box (consistent)."""
    stride = grid.stride
    lx, ly, hx, hy = low[0] + 1, low[1] + 1, high[0] + 1, high[1] + 1  # padded

    def h(index: int) -> float:
        x, y = divmod(index, stride)
        return math.hypot(max(lx - x, 0, x - hx), max(ly - y, 0, y - hy))

    return h
