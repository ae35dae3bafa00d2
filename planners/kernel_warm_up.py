"""Load every compiled kernel before measured episodes, so that neither their first timed call
nor their measured memory pays for numba (planners.kernel_choice)."""

from __future__ import annotations

from planners import astar_kernel, distances, joint_search


def warm_up() -> None:
    """Load the compiled loops of the breadth-first, joint-state and A* searches."""
    distances.warm_up()
    joint_search.warm_up()
    astar_kernel.warm_up()
