"""Load every compiled kernel before measured episodes, so that neither their first timed call
nor their measured memory pays for numba (planners.kernel_choice)."""

from __future__ import annotations

from planners import astar_kernel, distances, joint_search
from planners.kernel_choice import load_in_background


def warm_up() -> None:
    """Load the compiled loops of the breadth-first, joint-state and A* searches."""
    distances.warm_up()
    joint_search.warm_up()
    astar_kernel.warm_up()


def warm_up_in_background() -> None:
    """The same in a daemon thread, started once per process, for a small map whose searches
    go on over several calls: the calls do not wait, and the compiled loops take over once
    they are all warm (planners.kernel_choice.load_in_background)."""
    load_in_background(warm_up)
