"""This project's planners as course-style ``robotplanner(envmap, robotpos, targetpos)``
functions, for the course's own loop (see planners.from_course for the other way)."""

from __future__ import annotations

from typing import Any

import numpy as np

from planners.from_course import CourseFunction, as_cell
from planners.maps.grid import Grid
from planners.registry import create_planner


def course_planner(name: str, **params: Any) -> CourseFunction:
    """A course-style planner function backed by a registered planner, keeping its state
    between calls; a new map (another array object or other contents) starts it afresh."""
    planner = create_planner(name, **params)
    state: dict[str, Any] = {"envmap": None, "grid": None}

    def robotplanner(envmap: np.ndarray, robotpos: Any, targetpos: Any) -> np.ndarray:
        robot, target = as_cell(robotpos), as_cell(targetpos)
        if state["envmap"] is not envmap:
            grid = Grid(np.asarray(envmap) != 0)
            if grid != state["grid"]:
                planner.reset(grid, robot, target)
                state["grid"] = grid
            state["envmap"] = envmap
        return np.array(planner.next_move(robot, target), dtype=int)

    robotplanner.__name__ = f"robotplanner_{name.replace('-', '_')}"
    robotplanner.__doc__ = f"The {name!r} planner with the course's robotplanner signature."
    return robotplanner
