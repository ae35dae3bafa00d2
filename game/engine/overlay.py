"""What the front ends draw of a search, folded from its events, and the pacing of a UI.

:class:`SearchOverlay` is the single place events turn into sets of cells; pygame, Textual, the
PNG export and the plain-text renderer all read it. :class:`Stepper` drives an episode at a UI's
pace: one search event, one whole move, back one move.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

from game.engine.cell_sets import CellSet
from game.engine.episode import Episode, Round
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


class Stepper:
    """Paces an episode for a UI and keeps its overlay in step with it.

    ``step_event`` reveals one search event (pulling one expansion's events at a time from the
    planner); when the search is finished and everything is shown, the next call plays the move.
    """

    def __init__(self, episode: Episode) -> None:
        self.episode = episode
        self.overlay = SearchOverlay()
        self._queue: deque[Event] = deque()
        self.last_round: Round | None = None

    @property
    def finished(self) -> bool:
        return self.episode.finished

    @property
    def all_shown(self) -> bool:
        """Every event taken from the search so far is shown: after ``step_event`` pulled an
        expansion, the overlay holds that expansion and all the children it generated."""
        return not self._queue

    def step_event(self) -> Event | Round | None:
        """Show the next search event, or play the move once the search is fully shown."""
        if self.episode.finished:
            return None
        pending = self.episode.begin(record=True)
        while not self._queue and not pending.done:  # expansions may emit nothing
            self._queue.extend(pending.step(1))
        if self._queue:
            event = self._queue.popleft()
            self.overlay.apply(event)
            return event
        return self._commit()

    def step_move(self) -> Round | None:
        """Finish the current search (showing all of it) and play the move."""
        if self.episode.finished:
            return None
        pending = self.episode.begin(record=True)
        self._queue.extend(pending.step(None))
        while self._queue:
            self.overlay.apply(self._queue.popleft())
        return self._commit()

    def step_events(self, count: int) -> Round | None:
        """Show up to ``count`` events (stops at a played move); returns that move if any."""
        for _ in range(count):
            result = self.step_event()
            if result is None or isinstance(result, Round):
                return result
        return None

    def _commit(self) -> Round | None:
        played = self.episode.commit()
        self.last_round = played
        return played

    def back(self) -> None:
        """Back one move (or to the start of the move being planned)."""
        planning = self.episode.pending is not None
        self.episode.rewind(self.episode.moves if planning else None)
        self._reset_view()

    def restart(self) -> None:
        self.episode.restart()
        self._reset_view()

    def _reset_view(self) -> None:
        self._queue.clear()
        self.overlay.clear()
        self.overlay.learned.update(self.episode.planner.learned_heuristic())
        self.last_round = self.episode.rounds[-1] if self.episode.rounds else None
