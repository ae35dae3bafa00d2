"""What the front ends draw of a search, folded from its events.

:class:`SearchOverlay` is the single place events turn into sets of cells; pygame, Textual, the
PNG export and the plain-text renderer all read it.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from game.engine.cell_sets import CellSet
from planners.events import (
    Event,
    FrontierChosen,
    HeuristicUpdated,
    NodeExpanded,
    NodeOpened,
    OuterAdded,
    PathPlanned,
    SearchStarted,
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

    def clear(self) -> None:
        self.clear_search()
        self.learned.clear()

    def apply(self, event: Event) -> None:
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
            case FrontierChosen(cell=cell):
                self.frontier = cell
            case PathPlanned(cells=cells):
                self.path = cells
            case HeuristicUpdated(cell=cell, h=h):
                self.learned[cell] = h

    def sizes(self) -> dict[str, int]:
        return {"open": len(self.open), "expanded": len(self.expanded), "outer": len(self.outer)}

    def values_at(self, cell: Cell) -> tuple[float, float, float] | None:
        """(g, h, f) of a cell the search has seen, for the mouse-over readout."""
        if cell not in self.g:
            return None
        g = self.g[cell]
        h = self.learned.get(cell, self.h.get(cell, 0.0))
        return (g, h, g + h)
