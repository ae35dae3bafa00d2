"""This project's planners as course-style ``robotplanner(envmap, robotpos, targetpos)``
functions, for the course's own loop (see planners.from_course for the other way)."""

from __future__ import annotations

from typing import Any

import numpy as np

from planners.errors import InterceptError
from planners.from_course import CourseFunction, as_cell
from planners.maps.grid import Cell, Grid
from planners.registry import create_planner


class PositionError(InterceptError):
    """A robot or target position the course's loop could not have given: off the map."""


def course_planner(name: str, **params: Any) -> CourseFunction:
    """A course-style planner function backed by a registered planner, keeping its state
    between calls on one map array. Another array starts it afresh, even with the same
    contents: a student looping over the course's scenes in one process gets each scene's
    fresh result (a learning planner would otherwise carry what it learnt on the last one)."""
    planner = create_planner(name, **params)
    state: dict[str, Any] = {"envmap": None}

    def robotplanner(envmap: np.ndarray, robotpos: Any, targetpos: Any) -> np.ndarray:
        robot, target = as_cell(robotpos), as_cell(targetpos)
        fresh = state["envmap"] is not envmap  # held, so no later array can take its id
        if fresh:
            state.update(envmap=None, grid=Grid(np.asarray(envmap) != 0))  # None: not reset yet
        _check_inside(state["grid"], robot, "robotpos")
        _check_inside(state["grid"], target, "targetpos")
        if fresh:
            planner.reset(state["grid"], robot, target)
            state["envmap"] = envmap
        return np.array(planner.next_move(robot, target), dtype=int)

    robotplanner.__name__ = f"robotplanner_{name.replace('-', '_')}"
    robotplanner.__doc__ = f"The {name!r} planner with the course's robotplanner signature."
    return robotplanner


def _check_inside(grid: Grid, cell: Cell, label: str) -> None:
    """Refuse a position off the map in one line (the planners index the map by it)."""
    if not grid.in_bounds(cell):
        raise PositionError(f"{label} {cell} is outside the {grid.width} x {grid.height} map "
                            f"(cells 0..{grid.width - 1}, 0..{grid.height - 1})")
