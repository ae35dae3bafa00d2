"""Load every compiled kernel before an episode on a large map, so that neither its first timed
call nor its measured memory pays for numba (a small map loads none: planners.kernel_choice)."""

from __future__ import annotations

from planners import astar_kernel, distances, joint_search
from planners.maps.grid import Grid


def warm_up(grid: Grid) -> None:
    """Load the compiled loops of the breadth-first, joint-state and A* searches when ``grid``
    is a large map; on a small one, nothing."""
    distances.warm_up(grid)
    joint_search.warm_up(grid)
    astar_kernel.warm_up(grid)
