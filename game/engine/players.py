"""The player as one side of an episode: a robot driven by key presses (race), so the engine
applies its usual rules (timing, the target's reply, capture) to a person exactly as to a
planner. The player's target is :class:`planners.targets.Steered`."""

from __future__ import annotations

from planners.events import Emit
from planners.maps.grid import Cell
from planners.protocol import Planner, SearchSteps, immediate


class HumanRobot(Planner):
    """A planner whose every decision is the direction the player last chose."""

    name = "you"
    summary = "the player at the keyboard"

    def __init__(self) -> None:
        super().__init__()
        self.direction: Cell = (0, 0)

    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        return (yield from immediate((robot[0] + self.direction[0], robot[1] + self.direction[1])))
