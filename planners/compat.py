"""Both ways between this project's planners and the course's ``robotplanner`` functions.

The course loop calls ``robotplanner(envmap, robotpos, targetpos)`` once per move, with
``envmap`` a float or int array indexed [x, y] (non-zero = obstacle) and positions as numpy
arrays, and expects the new robot position back as a length-2 numpy int array.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from planners.events import Emit
from planners.grid import Cell, Grid
from planners.protocol import Planner, SearchSteps
from planners.registry import create_planner

CourseFunction = Callable[[np.ndarray, Any, Any], Any]


def _as_cell(position: Any) -> Cell:
    x, y = np.asarray(position).ravel()[:2]
    return (int(x), int(y))


def course_planner(name: str, **params: Any) -> CourseFunction:
    """A course-style planner function backed by a registered planner, keeping its state
    between calls; a new map (another array object or other contents) starts it afresh."""
    planner = create_planner(name, **params)
    state: dict[str, Any] = {"envmap": None, "grid": None}

    def robotplanner(envmap: np.ndarray, robotpos: Any, targetpos: Any) -> np.ndarray:
        robot, target = _as_cell(robotpos), _as_cell(targetpos)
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


def course_function_planner(function: CourseFunction, name: str) -> type[Planner]:
    """A Planner class that asks a course-style function for each move (no search events)."""

    class CourseFunctionPlanner(Planner):
        summary = f"course-style function {getattr(function, '__name__', name)}"

        def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
            super().reset(grid, robot, target)
            self._envmap = grid.blocked.astype(float)

        def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
            yield from ()
            move = function(self._envmap, np.array(robot), np.array(target))
            return _as_cell(move)

    CourseFunctionPlanner.name = name
    CourseFunctionPlanner.__doc__ = (
        f"Wraps the course-style function {name!r}.\nEach move calls it with the course's "
        "arguments (envmap, robotpos, targetpos)."
    )
    return CourseFunctionPlanner
