"""Course-style planner functions as planners of this project.

The course loop calls ``robotplanner(envmap, robotpos, targetpos)`` once per move, with
``envmap`` a float or int array indexed [x, y] (non-zero = obstacle) and positions as numpy
arrays, and expects the new robot position back as a length-2 numpy int array.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from planners.events import Emit
from planners.maps.grid import Cell, Grid
from planners.protocol import Planner, SearchSteps

CourseFunction = Callable[[np.ndarray, Any, Any], Any]


def as_cell(position: Any) -> Cell:
    x, y = np.asarray(position).ravel()[:2]
    return (int(x), int(y))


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
            return as_cell(move)

    CourseFunctionPlanner.name = name
    CourseFunctionPlanner.__doc__ = (
        f"Wraps the course-style function {name!r}.\nEach move calls it with the course's "
        "arguments (envmap, robotpos, targetpos)."
    )
    return CourseFunctionPlanner
