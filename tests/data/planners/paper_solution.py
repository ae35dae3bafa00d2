"""A student's right answer to lesson 11, and two wrong ones, for the checker's tests."""

from __future__ import annotations

from planners.maps.grid import Cell
from planners.paper_skeleton import Entry, PaperPlannerSkeleton


class Solution(PaperPlannerSkeleton):
    def is_full(self, open_length: int) -> bool:
        return open_length >= self.n

    def goes_to_outer(self, full: bool) -> bool:
        return full

    def choose_node(self, outer: list[Entry], expanded: set[Cell]) -> Cell | None:
        return next((entry[3] for entry in sorted(outer) if entry[3] not in expanded), None)


class LateFull(Solution):
    """Full one entry too late: OPEN's length must pass n."""

    def is_full(self, open_length: int) -> bool:
        return open_length > self.n


class GreatestF(Solution):
    """Heads for the OUTER node with the greatest f."""

    def choose_node(self, outer: list[Entry], expanded: set[Cell]) -> Cell | None:
        return next((entry[3] for entry in sorted(outer, reverse=True)
                     if entry[3] not in expanded), None)
