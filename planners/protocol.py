"""The one interface every planner implements and every front end drives.

A planner is reset on a world, then asked, once per robot move, for a :class:`Search`. The search
runs to completion (``run()``) or ``k`` expansions at a time (``step(k)``) so a UI can pace it; it
records events only when asked to. Its result is the robot's next cell.

Planners write their search as a generator that ``yield``s once after each expansion (or
``yield k`` after k expansions done at once, by a compiled search nobody watches; ``yield 0``
while waiting for work done elsewhere, such as a planner's worker process, hands control back
to a caller that asked for a number of expansions) and ``return``s the next cell; they must
change their own state only after the last ``yield``, so a search abandoned half-way (the user
restarted) leaves the planner as it was.
"""

from __future__ import annotations

import inspect
from abc import ABC, abstractmethod
from collections.abc import Callable, Generator
from typing import Any, ClassVar

from planners.events import Emit, Event
from planners.maps.grid import Cell, Grid

SearchSteps = Generator[int | None, None, Cell]


class Search:
    """One planning call, resumable: each ``step(k)`` runs at most k more expansions."""

    def __init__(self, start: Callable[[Emit], SearchSteps], record: bool) -> None:
        self._events: list[Event] | None = [] if record else None
        self._steps = start(None if self._events is None else self._events.append)
        self.expansions = 0
        #: The planner's generator has returned (``move`` holds what it returned).
        self.finished = False
        # What the planner returned: a cell if it keeps the protocol; the engine checks it.
        self.move: Cell | None = None

    def step(self, expansions: int | None = 1) -> list[Event]:
        """Run up to ``expansions`` more expansions (None: to the end); return the new events."""
        self._advance(expansions)
        return self.take_events()

    def run(self) -> Cell:
        """Finish the search and return the robot's next cell (events stay for take_events)."""
        self._advance(None)
        return self.move  # type: ignore[return-value]  # None only from a faulty planner

    def _advance(self, expansions: int | None) -> None:
        while not self.finished and (expansions is None or expansions > 0):
            try:
                batch = next(self._steps)
            except StopIteration as finished:
                self.move = finished.value
                self.finished = True
                break
            if batch == 0 and expansions is not None:
                break  # work done elsewhere: give the caller control back
            done = 1 if batch is None else batch
            self.expansions += done
            if expansions is not None:
                expansions -= done

    def take_events(self) -> list[Event]:
        """Events recorded since the last call (empty when not recording)."""
        if not self._events:
            return []
        events = self._events.copy()
        self._events.clear()  # in place: the planner's emit is bound to this list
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
        """Current parameter values, for side panels and reports: the keyword arguments of the
        constructor, read back from the attributes of the same names."""
        names = [
            p.name
            for p in inspect.signature(type(self).__init__).parameters.values()
            if p.name != "self" and p.default is not inspect.Parameter.empty
        ]
        return {name: getattr(self, name) for name in names if hasattr(self, name)}

    def learned_heuristic(self) -> dict[Cell, float]:
        """Learned h values (RTAA*, LRTA*), for the heat map; empty for other planners."""
        return {}


def immediate(move: Cell) -> SearchSteps:
    """A search that expands nothing and returns ``move`` (following a stored path)."""
    yield from ()
    return move
