"""Course-style planners as planners of this project: a function ``robotplanner(envmap,
robotpos, targetpos)``, or a class built without arguments whose method of that signature
plans.

The course loop calls the function once per move, with ``envmap`` a float or int array indexed
[x, y] (non-zero = obstacle) and positions as numpy arrays, and expects the new robot position
back as a length-2 integer array. The answer is passed on as it is: the engine checks it as
strictly as the course does (game.engine.faults.answer_cell), so None or a float cell is
reported as such, not as an unpacking error of ours.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np

from planners.errors import InterceptError
from planners.events import Emit
from planners.maps.grid import Cell, Grid
from planners.protocol import Planner, SearchSteps

CourseFunction = Callable[[np.ndarray, Any, Any], Any]


def as_cell(position: Any) -> Cell:
    """A position the course gives (a numpy array or a pair) as a cell."""
    try:
        x, y = np.asarray(position, dtype=float).ravel()[:2]
    except (TypeError, ValueError):
        raise InterceptError(f"a position needs two numbers (x, y), got {position!r:.60}") \
            from None
    if not (np.isfinite(x) and np.isfinite(y)):
        raise InterceptError(f"a position needs two finite numbers (x, y), got {position!r:.60}")
    return (int(x), int(y))


def course_function_planner(function: CourseFunction, name: str) -> type[Planner]:
    """A Planner class that asks a course-style function for each move (no search events)."""
    return _course_planner(lambda: function, name,
                           f"course-style function {getattr(function, '__name__', name)}")


def course_method_planner(cls: type, method: str, name: str) -> type[Planner]:
    """A Planner class that builds ``cls()`` at each reset and asks ``instance.method`` for
    each move, as a course loop holding one instance per episode would."""
    return _course_planner(lambda: getattr(cls(), method), name,
                           f"course-style class {cls.__name__} (method {method})")


def _course_planner(make: Callable[[], CourseFunction], name: str,
                    summary: str) -> type[Planner]:
    class CoursePlanner(Planner):
        def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
            super().reset(grid, robot, target)
            self._envmap = grid.blocked.astype(float)
            self._function = make()

        def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
            yield from ()
            return self._function(self._envmap, np.array(robot), np.array(target))

    CoursePlanner.name = name
    CoursePlanner.summary = summary
    CoursePlanner.__doc__ = (
        f"Wraps the {summary}.\nEach move calls it with the course's arguments "
        "(envmap, robotpos, targetpos)."
    )
    return CoursePlanner
