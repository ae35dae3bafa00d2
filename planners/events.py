"""Plain values a planner's search emits while it works, for front ends to animate.

Front ends ``match`` on these; nothing here draws. A search that nobody records builds none of
them (see :class:`planners.protocol.Search`).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from planners.maps.grid import Cell


@dataclass(frozen=True, slots=True)
class SearchStarted:
    """A planning call began: the robot at ``start`` plans towards ``goal`` (the target)."""

    start: Cell
    goal: Cell
    budget: int | None


@dataclass(frozen=True, slots=True)
class NodeOpened:
    """``cell`` entered OPEN (or got a cheaper g there) with these g and h."""

    cell: Cell
    g: float
    h: float
    parent: Cell | None


@dataclass(frozen=True, slots=True)
class NodeExpanded:
    """``cell`` left OPEN and was expanded (the paper's crosses)."""

    cell: Cell
    g: float


@dataclass(frozen=True, slots=True)
class OuterAdded:
    """``cell`` was generated after OPEN stopped growing and went to OUTER with this f."""

    cell: Cell
    g: float
    f: float


@dataclass(frozen=True, slots=True)
class OpenFull:
    """The paper's flag Full became true: OPEN's length reached n (``length``, what the planner
    counts) after ``expanded`` expansions; from now on OPEN only drains and children go to
    OUTER."""

    length: int
    expanded: int


@dataclass(frozen=True, slots=True)
class FrontierChosen:
    """The node the robot heads for: the goal if reached, else the best frontier node."""

    cell: Cell
    f: float


@dataclass(frozen=True, slots=True)
class PathPlanned:
    """The path the robot will follow, from its cell (first) to the chosen node (last)."""

    cells: tuple[Cell, ...]


@dataclass(frozen=True, slots=True, eq=False)
class CoarseMap:
    """The de-sized planner's small map: cell (x, y) of ``blocked`` stands for the ``block`` x
    ``block`` cells from (x * block, y * block). The same array every call (not a copy)."""

    block: int
    blocked: np.ndarray

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, CoarseMap) and self.block == other.block
                and np.array_equal(self.blocked, other.blocked))

    __hash__ = object.__hash__


@dataclass(frozen=True, slots=True)
class CoarsePath:
    """The de-sized planner's path on its small map, in small-map cells, from the robot's block."""

    cells: tuple[Cell, ...]


@dataclass(frozen=True, slots=True)
class HeuristicUpdated:
    """A learning planner (RTAA*, LRTA*) raised the h value it keeps for ``cell``."""

    cell: Cell
    h: float


@dataclass(frozen=True, slots=True)
class TargetPredicted:
    """Where the planner's model of the target expects it to be, one cell per coming move
    (its current cell first): what the interceptor plans against."""

    cells: tuple[Cell, ...]


@dataclass(frozen=True, slots=True)
class InterceptionPlanned:
    """The robot's cell at the planned catch, ``moves`` moves from now, if the target moves as
    predicted."""

    cell: Cell
    moves: int


Event = (
    SearchStarted | NodeOpened | NodeExpanded | OuterAdded | OpenFull | FrontierChosen
    | PathPlanned | HeuristicUpdated | CoarseMap | CoarsePath | TargetPredicted
    | InterceptionPlanned
)

#: Where a search sends its events; ``None`` means nobody listens and no event is built.
Emit = Callable[[Event], None] | None
