"""A world: the grid with the robot's and the target's starting cells, checked for sense.

The course checks only where a move goes, never a start, and its map7 starts the robot at
(0, 0) on the map's border wall: a world accepts a robot start on an obstacle and says so in
``notices`` (the robot's first move must land on a free cell; the engine checks that). A target
start on an obstacle stays an error: the target's rule is defined for a target that moves
between free cells, no course scene has one, and a target inside a wall is a slip in the scene.
"""

from __future__ import annotations

from dataclasses import dataclass

from planners.errors import InterceptError
from planners.maps.grid import Cell, Grid


class WorldError(InterceptError):
    """A start that cannot be used; the message is one line for the user."""


@dataclass(frozen=True)
class World:
    grid: Grid
    robot: Cell
    target: Cell

    def __post_init__(self) -> None:
        object.__setattr__(self, "robot", (int(self.robot[0]), int(self.robot[1])))
        object.__setattr__(self, "target", (int(self.target[0]), int(self.target[1])))
        for who, cell in (("robot", self.robot), ("target", self.target)):
            if not self.grid.in_bounds(cell):
                raise WorldError(
                    f"{who} start {cell} is outside the {self.grid.width}x{self.grid.height} map"
                )
        if not self.grid.is_free(self.target):
            raise WorldError(
                f"target start {self.target} is on an obstacle (only the robot may start on one)"
            )
        if self.robot == self.target:
            raise WorldError(f"robot and target both start on {self.robot}")

    @property
    def robot_on_obstacle(self) -> bool:
        return not self.grid.is_free(self.robot)

    @property
    def notices(self) -> tuple[str, ...]:
        """One-line remarks a front end shows where the world is loaded."""
        if self.robot_on_obstacle:
            return (f"robot start {self.robot} is on an obstacle, as the course allows: "
                    "its first move must land on a free cell",)
        return ()

    def moved(self, robot: Cell | None = None, target: Cell | None = None) -> World:
        """The same grid with other starts (checked again)."""
        return World(self.grid, robot or self.robot, target or self.target)
