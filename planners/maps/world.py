"""A world: the grid with the robot's and the target's starting cells, checked for sense."""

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
            if not self.grid.is_free(cell):
                raise WorldError(f"{who} start {cell} is on an obstacle")
        if self.robot == self.target:
            raise WorldError(f"robot and target both start on {self.robot}")

    def moved(self, robot: Cell | None = None, target: Cell | None = None) -> World:
        """The same grid with other starts (checked again)."""
        return World(self.grid, robot or self.robot, target or self.target)
