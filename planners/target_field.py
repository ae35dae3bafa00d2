"""Chase steps that stay cheap on any map: exact near the target, a reused field far from it.

A breadth-first search from the target's cell every move costs what the map holds between robot
and target: 0.1 s a move on the 5000 x 5000 course map. So far from the target the step follows
a *field*, the distances from a cell the target held recently (its error is at most the
distance the target has moved since). The field is rebuilt from the target's current cell a
bounded number of cells per move, and only once the target has moved away from the field's root
by more than a small share of the distance to the robot. Within ``near`` moves of the target the
step uses exact distances from a local search, exactly as :class:`planners.chase.Chase` does.
"""

from __future__ import annotations

from planners.chase import chase_step
from planners.distances import Reach, around
from planners.maps.grid import Cell, Grid

#: Rebuild once the target is farther from the field's root than 1 / STALE of the robot's
#: distance to that root.
STALE = 16


class TargetField:
    """Distances to the target for chase steps, exact near it, from a reused field far away."""

    def __init__(self, grid: Grid, near: int, rebuild_pops: int) -> None:
        self.grid = grid
        self.near = near
        self.rebuild_pops = rebuild_pops
        self._local = Reach(grid)
        self._field: Reach | None = None
        self._next: Reach | None = None  # a field being rebuilt, or a spare one
        self._next_busy = False

    def step(self, robot: Cell, target: Cell) -> Cell:
        """The chase's move for the robot at ``robot`` with the target at ``target``."""
        far = self._field_distance(robot)
        if far is None or far <= self.near:
            local = self._local
            local.start(target)
            cap = (2 * self.near + 3) ** 2
            if local.extend(cap, around(robot)) or local.complete:
                return chase_step(self.grid, robot, target, local.distance)
        return chase_step(self.grid, robot, target, self.field(target).distance)

    def field(self, target: Cell) -> Reach:
        """The field in use, built from ``target`` if there is none yet."""
        if self._field is None:
            self._field = Reach(self.grid)
            self._field.start(target)
            self._field.extend()
        return self._field

    def _field_distance(self, robot: Cell) -> int | None:
        if self._field is None:
            return None
        distances = [d for d in map(self._field.distance, around(robot)) if d is not None]
        return min(distances) if distances else None

    def refresh(self, robot: Cell, target: Cell) -> int:
        """Spend one move's share on rebuilding the field; returns the cells searched."""
        field = self._field
        if field is None:
            return 0
        if not self._next_busy:
            moved = field.distance(target)
            robot_far = self._field_distance(robot)
            if moved is None or robot_far is None or moved * STALE <= robot_far:
                return 0
            if self._next is None:
                self._next = Reach(self.grid)
            self._next.start(target)
            self._next_busy = True
        assert self._next is not None
        before = self._next.tail
        self._next.extend(self.rebuild_pops)
        searched = self._next.tail - before
        if self._next.complete:
            self._field, self._next = self._next, field
            self._next_busy = False
        return searched
