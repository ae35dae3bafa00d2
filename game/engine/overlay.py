"""What the front ends draw of a search, folded from its events.

:class:`SearchOverlay` is the single place events turn into sets of cells; pygame, Textual, the
PNG export and the plain-text renderer all read it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from game.engine.cell_sets import CellSet
from planners.events import (
    CoarseMap,
    CoarsePath,
    Event,
    FrontierChosen,
    HeuristicUpdated,
    InterceptionPlanned,
    NodeExpanded,
    NodeOpened,
    OpenFull,
    OuterAdded,
    PathPlanned,
    SearchStarted,
    TargetPredicted,
)
from planners.maps.grid import Cell


@dataclass
class SearchOverlay:
    """The visible state of the current (or last) planning call."""

    open: CellSet = field(default_factory=CellSet)
    expanded: CellSet = field(default_factory=CellSet)
    outer: CellSet = field(default_factory=CellSet)
    frontier: Cell | None = None
    path: tuple[Cell, ...] = ()
    g: dict[Cell, float] = field(default_factory=dict)
    h: dict[Cell, float] = field(default_factory=dict)
    learned: dict[Cell, float] = field(default_factory=dict)
    goal: Cell | None = None
    #: Expansions done when the paper's OPEN became full (None: not full, or no such cap).
    full_after: int | None = None
    #: The de-sized planner's small map (one cell per ``coarse_block`` x ``coarse_block``
    #: cells) and its path there, in small-map cells.
    coarse_block: int = 0
    coarse_blocked: np.ndarray | None = None
    coarse_path: tuple[Cell, ...] = ()
    #: The target's predicted cells (the interceptor's model), its current cell first.
    predicted: tuple[Cell, ...] = ()
    #: Where the robot plans to catch the target, and in how many moves.
    interception: Cell | None = None
    interception_moves: int | None = None
    #: The kinds of event applied since the overlay was made or cleared, kept from one search
    #: to the next: what this planner draws, for a legend that lists only that.
    seen: set[type] = field(default_factory=set)

    def clear_search(self) -> None:
        """Forget the search but keep learned h values (they persist across moves)."""
        self.open.clear()
        self.expanded.clear()
        self.outer.clear()
        self.g.clear()
        self.h.clear()
        self.frontier = None
        self.path = ()
        self.goal = None
        self.full_after = None
        self.coarse_block, self.coarse_blocked, self.coarse_path = 0, None, ()
        self.predicted = ()
        self.interception = None
        self.interception_moves = None

    def clear(self) -> None:
        self.clear_search()
        self.learned.clear()
        self.seen.clear()

    def apply(self, event: Event) -> None:
        self.seen.add(type(event))
        match event:
            case SearchStarted(goal=goal):
                self.clear_search()
                self.goal = goal
            case NodeOpened(cell=cell, g=g, h=h):
                self.open.add(cell)
                self.g[cell], self.h[cell] = g, h
            case NodeExpanded(cell=cell, g=g):
                self.open.discard(cell)
                self.expanded.add(cell)
                self.g[cell] = g
            case OuterAdded(cell=cell, g=g, f=f):
                self.outer.add(cell)
                self.g[cell], self.h[cell] = g, f - g
            case OpenFull(expanded=expanded):
                self.full_after = expanded
            case FrontierChosen(cell=cell):
                self.frontier = cell
            case PathPlanned(cells=cells):
                self.path = cells
            case HeuristicUpdated(cell=cell, h=h):
                self.learned[cell] = h
            case CoarseMap(block=block, blocked=blocked):
                self.coarse_block, self.coarse_blocked = block, blocked
            case CoarsePath(cells=cells):
                self.coarse_path = cells
            case TargetPredicted(cells=cells):
                self.predicted = cells
            case InterceptionPlanned(cell=cell, moves=moves):
                self.interception, self.interception_moves = cell, moves

    def sizes(self) -> dict[str, int]:
        return {"open": len(self.open), "expanded": len(self.expanded), "outer": len(self.outer)}

    def values_at(self, cell: Cell) -> tuple[float, float, float] | None:
        """(g, h, f) of a cell the search has seen, for the mouse-over readout."""
        if cell not in self.g:
            return None
        g = self.g[cell]
        h = self.learned.get(cell, self.h.get(cell, 0.0))
        return (g, h, g + h)
