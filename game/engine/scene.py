"""What a renderer is asked to draw: references to the engine's state, never copies of it."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from game.engine.overlay import SearchOverlay
from planners.maps.grid import Cell, Grid


@dataclass
class Scene:
    """The world, both agents, the search overlay and the trails of one frame. Each front end
    adds what only it draws (the desktop's race route, the edit cursor)."""

    grid: Grid
    robot: Cell
    target: Cell
    overlay: SearchOverlay | None = None
    robot_trail: Sequence[Cell] = ()
    target_trail: Sequence[Cell] = ()
