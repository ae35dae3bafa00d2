"""Playing an episode at a person's pace: one search event, one move, back, restart, and
playing on at a chosen speed.

Both front ends drive their episodes through a :class:`Playback`, so the speeds, what a step
means and what "back" does after the end are the same in the window and in the terminal.
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass

from game.engine.episode import Episode, Round
from game.engine.overlay import SearchOverlay
from planners.events import Event


@dataclass(frozen=True)
class Speed:
    """How fast play runs: so many search events, or whole moves, per second."""

    rate: float
    unit: str  # "event" or "move"

    @property
    def label(self) -> str:
        return f"{self.rate:g} {self.unit}s/s"


#: The one speed table of both front ends, slowest first: search events for watching a search
#: grow, then whole moves for watching a chase on a big map.
SPEEDS = (
    *(Speed(rate, "event") for rate in (1, 2, 5, 10, 25, 50, 100, 250, 500, 1000, 2500, 5000,
                                         10000, 25000, 100000)),
    *(Speed(rate, "move") for rate in (2, 5, 10, 20, 50, 100)),
)
DEFAULT_SPEED = SPEEDS.index(Speed(500, "event"))
#: Slower for a class watching a projector.
PRESENT_SPEED = SPEEDS.index(Speed(10, "event"))
#: However long the last frame took, one call of :meth:`Playback.advance` shows at most this many
#: events, and plans for at most this long, so a huge search spreads over many frames and the
#: front end keeps answering keys.
MAX_EVENTS_PER_ADVANCE = 20000
MAX_SECONDS_PER_ADVANCE = 0.010


class Stepper:
    """Reveals an episode one search event at a time and keeps its overlay in step with it.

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


class Playback:
    """A :class:`Stepper` with play/pause and a speed: what a front end's keys and timer call.

    The front end calls :meth:`advance` with the time since its last frame or tick; every other
    method is one key.
    """

    def __init__(self, episode: Episode, speed: int = DEFAULT_SPEED) -> None:
        self.stepper = Stepper(episode)
        self.playing = False
        self.speed = speed
        self._budget = 0.0

    @property
    def episode(self) -> Episode:
        return self.stepper.episode

    @property
    def overlay(self) -> SearchOverlay:
        return self.stepper.overlay

    @property
    def finished(self) -> bool:
        return self.stepper.finished

    @property
    def speed_label(self) -> str:
        return SPEEDS[self.speed].label

    # -- keys --------------------------------------------------------------------------------

    def toggle_play(self) -> bool:
        """Play or pause; an ended episode stays paused (returns False then)."""
        self.playing = not self.playing and not self.finished
        self._budget = 0.0
        return self.playing or not self.finished

    def step_event(self) -> Event | Round | None:
        self.playing = False
        return self.stepper.step_event()

    def step_move(self) -> Round | None:
        self.playing = False
        return self.stepper.step_move()

    def back(self) -> None:
        self.playing = False
        self.stepper.back()

    def restart(self) -> None:
        self.playing = False
        self.stepper.restart()

    def faster(self) -> None:
        self.speed = min(self.speed + 1, len(SPEEDS) - 1)

    def slower(self) -> None:
        self.speed = max(self.speed - 1, 0)

    # -- the clock ---------------------------------------------------------------------------

    def advance(self, elapsed_seconds: float) -> bool:
        """Play on for ``elapsed_seconds`` at the current speed; True when anything was shown.

        A slow planner slows the animation, not the front end: past
        ``MAX_SECONDS_PER_ADVANCE`` of work the rest of the budget is dropped."""
        if not self.playing or self.finished:
            self._budget = 0.0
            self.playing = False
            return False
        speed = SPEEDS[self.speed]
        self._budget += speed.rate * elapsed_seconds
        count = int(self._budget)
        if count <= 0:
            return False
        self._budget -= count
        deadline = time.perf_counter() + MAX_SECONDS_PER_ADVANCE
        events = 0
        while count > 0 and events < MAX_EVENTS_PER_ADVANCE and not self.finished:
            if time.perf_counter() > deadline:
                self._budget = 0.0
                break
            result = self.stepper.step_event()
            events += 1
            if speed.unit == "event" or isinstance(result, Round):
                count -= 1
        if self.finished:
            self.playing = False
        return True
