"""The one interface every planner implements and every front end drives.

A planner is reset on a world, then asked, once per robot move, for a :class:`Search`. The search
runs to completion (``run()``) or ``k`` expansions at a time (``step(k)``) so a UI can pace it; it
records events only when asked to. Its result is the robot's next cell.

Planners write their search as a generator that ``yield``s once after each expansion and
``return``s the next cell; they must change their own state only after the last ``yield``, so a
search abandoned half-way (the user restarted) leaves the planner as it was.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Callable, Generator
from typing import Any, ClassVar

from planners.events import Emit, Event
from planners.grid import Cell, Grid

SearchSteps = Generator[None, None, Cell]


class Search:
    """One planning call, resumable: each ``step(k)`` runs at most k more expansions."""

    def __init__(self, start: Callable[[Emit], SearchSteps], record: bool) -> None:
        self._events: list[Event] | None = [] if record else None
        self._steps = start(None if self._events is None else self._events.append)
        self.expansions = 0
        self.move: Cell | None = None

    @property
    def done(self) -> bool:
        return self.move is not None

    def step(self, expansions: int | None = 1) -> list[Event]:
        """Run up to ``expansions`` more expansions (None: to the end); return the new events."""
        while not self.done and (expansions is None or expansions > 0):
            try:
                next(self._steps)
            except StopIteration as finished:
                self.move = finished.value
                break
            self.expansions += 1
            if expansions is not None:
                expansions -= 1
        return self.take_events()

    def run(self) -> Cell:
        """Finish the search and return the robot's next cell."""
        self.step(None)
        assert self.move is not None
        return self.move

    def take_events(self) -> list[Event]:
        """Events recorded since the last call (empty when not recording)."""
        if not self._events:
            return []
        # Emptied in place: the planner's emit callback is bound to this very list.
        events = list(self._events)
        self._events.clear()
        return events


class Planner(ABC):
    """Base of every planner: reset on a world, then one search per robot move.

    Subclasses set ``name`` (the registry key) and ``summary``, take their parameters as
    keyword arguments of ``__init__`` with type hints and defaults (the registry, the CLI and the
    UIs read them from there), and implement :meth:`plan`.
    """

    name: ClassVar[str]
    summary: ClassVar[str] = ""

    def __init__(self) -> None:
        self.grid: Grid | None = None

    def reset(self, grid: Grid, robot: Cell, target: Cell) -> None:
        """Forget everything learned and start on a (possibly new) world."""
        self.grid = grid

    @abstractmethod
    def plan(self, robot: Cell, target: Cell, emit: Emit) -> SearchSteps:
        """The search as a generator: yield after each expansion, return the next cell."""

    def search(self, robot: Cell, target: Cell, record: bool = False) -> Search:
        """Start one planning call for the robot at ``robot`` chasing ``target``."""
        if self.grid is None:
            raise RuntimeError(f"planner {self.name!r} was not reset on a grid")
        return Search(lambda emit: self.plan(robot, target, emit), record)

    def next_move(self, robot: Cell, target: Cell) -> Cell:
        """Plan to completion without recording events."""
        return self.search(robot, target).run()

    def parameters(self) -> dict[str, Any]:
        """Current parameter values, for side panels and reports."""
        return {}

    def learned_heuristic(self) -> dict[Cell, float]:
        """Learned h values (RTAA*, LRTA*), for the heat map; empty for other planners."""
        return {}


def immediate(move: Cell) -> SearchSteps:
    """A search that expands nothing and returns ``move`` (following a stored path)."""
    yield from ()
    return move
