"""Lesson 11: write the paper's planner. Fill in the three methods, then check your planner
against the project's ``limited-astar``, step by step:

    intercept check my_planner.py:MyPlanner

The search loop is in planners/paper_skeleton.py (read it: it calls these three methods).
An entry of OPEN or OUTER is (f, -g, insertion number, cell); ``heapq`` keeps the entry with
the least f first (then the larger g, then the earlier one).
"""

from __future__ import annotations

from planners.maps.grid import Cell
from planners.paper_skeleton import Entry, PaperPlannerSkeleton


class MyPlanner(PaperPlannerSkeleton):
    """My reading of the paper's node-limited A*."""

    name = "my-planner"
    summary = "my reading of the paper's planner"

    def is_full(self, open_length: int) -> bool:
        # When does the flag Full become true? self.n is the node limit.
        raise NotImplementedError("write is_full")

    def goes_to_outer(self, full: bool) -> bool:
        # Once Full is true, where does a new child go?
        raise NotImplementedError("write goes_to_outer")

    def choose_node(self, outer: list[Entry], expanded: set[Cell]) -> Cell | None:
        # OPEN is empty and the target was not reached: which OUTER node does the robot head
        # for? Skip entries whose cell was expanded (they are stale); None if there is none.
        raise NotImplementedError("write choose_node")
