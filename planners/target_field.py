"""Chase steps that stay cheap on any map: exact near the target, a reused field far from it.

A breadth-first search from the target's cell every move costs what the map holds between robot
and target: 0.1 s a move on the 5000 x 5000 course map. So far from the target the step follows
a *field*, the distances from a cell the target held recently (its error is at most the
distance the target has moved since). The field is rebuilt from the target's current cell a
bounded number of cells per move, and only once the target has moved away from the field's root
by more than a small share of the distance to the robot; a field goes only as far as the robot
(the robot comes nearer the target, so it stays inside). Within ``near`` cells of the target the
step uses exact distances from a local search, exactly as :class:`planners.chase.Chase` does.
"""

from __future__ import annotations

import time

from planners.chase import chase_step
from planners.distances import Reach, around
from planners.maps.grid import Cell, Grid, chebyshev

#: Rebuild once the target is farther from the field's root than 1 / STALE of the robot's
#: distance to that root.
STALE = 16
#: A rebuild with a deadline pops this many cells between looks at the clock.
_SLICE_POPS = 1024
#: The fewest cells a call's rebuild pops, however late: it always moves on.
_LEAST_POPS = 64


class TargetField:
    """Distances to the target for chase steps, exact near it, from a reused field far away.

    A field is a breadth-first search from the target's cell that went at least as far as the
    robot; it stays in use while the robot's neighbours have distances in it.
    """

    def __init__(self, grid: Grid, near: int, rebuild_pops: int) -> None:
        self.grid = grid
        self.near = near
        self.rebuild_pops = rebuild_pops
        self._local = Reach(grid)
        self._field: Reach | None = None
        self._next: Reach | None = None  # a field being rebuilt, or a spare one
        self._next_busy = False
        self._pop_seconds = 0.0  # per cell, in the last slice of a rebuild with a deadline

    def step(self, robot: Cell, target: Cell) -> Cell:
        """The chase's move for the robot at ``robot`` with the target at ``target``."""
        if chebyshev(robot, target) <= self.near:
            local = self._local
            local.start(target)
            if local.extend((2 * self.near + 3) ** 2, around(robot)) or local.complete:
                return chase_step(self.grid, robot, target, local.distance)
        return chase_step(self.grid, robot, target, self.field(robot, target).distance)

    def prepare(self, robot: Cell, target: Cell, max_cells: int) -> bool:
        """Build the first field at most ``max_cells`` cells at a time (a whole 5000 x 5000
        map takes over a second); True once chase steps from ``robot`` can be computed."""
        if chebyshev(robot, target) <= self.near:
            return True
        if self._field is None:
            self._field = Reach(self.grid)
        field = self._field
        if field.source is None:
            field.start(target)
        elif self._field_distance(robot) is not None or field.complete:
            return True
        return field.extend(max_cells, around(robot)) or field.complete

    def field(self, robot: Cell, target: Cell) -> Reach:
        """The field in use, searched from ``target`` out to ``robot`` if it does not reach the
        robot yet."""
        if self._field is None:
            self._field = Reach(self.grid)
        if self._field.source is None or self._field_distance(robot) is None:
            self._field.start(target)
            self._field.extend(wanted=around(robot))
        return self._field

    def _field_distance(self, robot: Cell) -> int | None:
        assert self._field is not None
        distances = [d for d in map(self._field.distance, around(robot)) if d is not None]
        return min(distances) if distances else None

    def refresh(self, robot: Cell, target: Cell, deadline: float | None = None) -> None:
        """Spend one move's share on rebuilding the field, if it has gone stale: at most
        ``rebuild_pops`` cells, and none after the ``deadline`` (perf_counter; it binds only
        where the breadth-first loops are slow, numpy's on small maps, and a rebuild cut short
        goes on in the next call, at least ``_LEAST_POPS`` cells a call). A slice pops no more
        cells than the last one's pace fits in the time left: in numpy a whole slice takes most
        of a millisecond."""
        field = self._field
        if field is None or field.source is None:
            return
        if not self._next_busy:
            robot_far = self._field_distance(robot)
            if robot_far is None:  # still being built (prepare), or left behind (step rebuilds)
                return
            moved = field.distance(target)
            if moved is not None and moved * STALE <= robot_far:
                return
            if self._next is None:
                self._next = Reach(self.grid)
            self._next.start(target)
            self._next_busy = True
        assert self._next is not None
        rebuild, wanted, left = self._next, around(robot), self.rebuild_pops
        while left > 0:
            began, pops = time.perf_counter(), min(left, _SLICE_POPS)
            if deadline is not None and self._pop_seconds:
                pops = min(pops, max(_LEAST_POPS, int((deadline - began) / self._pop_seconds)))
            head = rebuild.head
            if rebuild.extend(pops, wanted) or rebuild.complete:
                self._field, self._next = rebuild, field
                self._next_busy = False
                return
            left -= rebuild.head - head
            if deadline is not None:
                ended = time.perf_counter()
                self._pop_seconds = (ended - began) / max(rebuild.head - head, 1)
                if ended >= deadline:
                    return


def beyond(reach: Reach) -> int | None:
    """Moves from ``reach``'s source that every cell it has not reached yet is at least (its
    breadth-first frontier); None when it is complete (such cells cannot be reached)."""
    if reach.complete:
        return None
    return int(reach.dist[reach.queue[reach.head]]) - 1
