"""Playing an episode at a person's pace: one search event, one move, back, restart, and
playing on at a chosen speed. Both front ends (their modes and a lesson's runs) drive their
episodes through a :class:`Playback`, so the speeds, what a step means and what "back" does
after the end are the same everywhere."""

from __future__ import annotations

import time
from collections.abc import Callable

from game.engine.episode import Episode, Round
from game.engine.overlay import SearchOverlay
from game.engine.speeds import DEFAULT_SPEED, SPEEDS
from game.engine.stepper import MAX_EVENTS_PER_REVEAL, Stepper
from planners.events import Event

#: However long the last frame took, one call of :meth:`Playback.advance` shows at most
#: ``MAX_EVENTS_PER_REVEAL`` events at a time, and plans for at most this long, so a huge
#: search spreads over many frames and the front end keeps answering keys.
MAX_SECONDS_PER_ADVANCE = 0.010
#: A key that shows one event waits this long for the search to supply it.
EVENT_WAIT_SECONDS = 0.25
#: A whole move (N, or a player's move in Evade) planned within this long is shown at once;
#: a longer search goes on in the background while the front end draws its events.
SETTLE_SECONDS = 0.2


class Playback:
    """A :class:`Stepper` with play/pause and a speed: what a front end's keys and timer call.

    The front end calls :meth:`advance` with the time since its last frame or tick, while
    :attr:`busy`; every other method is one key, and none waits longer than a moment: a long
    search goes on in the background, its events shown as they come (:attr:`halt` may stop it).
    """

    def __init__(self, episode: Episode, speed: int = DEFAULT_SPEED) -> None:
        self.stepper = Stepper(episode)
        self.playing = False
        #: One whole move was asked for (``step_move``: the step_move action, whatever key a
        #: front end gives it): the rest of this move's search is shown as fast as it comes,
        #: then the move is played.
        self.finishing = False
        self.speed = speed
        self.halt: Callable[[Event | Round | None], bool] | None = None  # a lesson's point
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
    def busy(self) -> bool:
        """Playing, finishing a move, or running a rewound-to move's search again: the front
        end must keep calling :meth:`advance`."""
        return self.playing or self.finishing or self.stepper.researching

    @property
    def speed_label(self) -> str:
        return SPEEDS[self.speed].label

    def progress(self) -> str | None:
        """While a search runs: how far it has got, for a progress line."""
        if self.stepper.stuck:
            return "stopping: the planner is inside one long expansion"
        search = self.stepper.search
        if search is None or not search.running:
            return None
        limit = search.pending.time_limit
        of = f" of {limit:g}" if limit is not None else ""
        state = "searching" if self.busy else "paused"  # paused: the worker waits for the display
        return (f"{state}: {search.shown_expansions:,} expansions, "
                f"{search.shown_seconds:.1f}{of} s")

    # -- keys --------------------------------------------------------------------------------

    def toggle_play(self) -> bool:
        """Play, or pause whatever runs (playing, or a move finishing after N: its search
        then waits too); an ended episode stays paused (returns False then)."""
        if self.playing or self.finishing:
            self.playing = self.finishing = False
        else:
            self.playing = not self.finished
        self._budget = 0.0
        return self.playing or not self.finished

    def step_event(self) -> Event | Round | None:
        """One more search event (waiting a moment for it), or the move once all are shown."""
        self.playing = self.finishing = False
        events, played = self.stepper.reveal(1, time.perf_counter() + EVENT_WAIT_SECONDS)
        return events[0] if events else played

    def step_move(self) -> Round | None:
        """Finish the move being planned, showing all of its search, and play it. A search
        that takes longer than ``SETTLE_SECONDS`` goes on in the background (returns None)."""
        self.playing = False
        self.finishing = True
        return self._finish(time.perf_counter() + SETTLE_SECONDS)[1]

    def wait(self) -> Round | None:
        """Finish what :meth:`step_move` started, however long the search takes."""
        return self._finish(None)[1] if self.finishing else None

    def cancel(self) -> bool:
        """Stop the search of the move being planned (Esc); True if there was one."""
        self.playing = self.finishing = False
        cancelled = self.stepper.cancel()
        self.stepper.poll(SETTLE_SECONDS)
        return cancelled

    def back(self) -> None:
        """Back one move; the overlay shows that move's search again (at once when it is
        quick to run again, else from a later :meth:`advance`)."""
        self.playing = self.finishing = False
        self.stepper.back()
        self.stepper.poll(SETTLE_SECONDS)

    def restart(self) -> None:
        self.playing = self.finishing = False
        self.stepper.restart()

    def faster(self) -> None:
        self.speed = min(self.speed + 1, len(SPEEDS) - 1)

    def slower(self) -> None:
        self.speed = max(self.speed - 1, 0)

    # -- the clock ---------------------------------------------------------------------------

    def _finish(self, deadline: float | None) -> tuple[bool, Round | None]:
        """Show the move's events as they come until it is played or ``deadline`` passes;
        returns whether anything was shown and the move played, if any."""
        changed = False
        while self.finishing:
            events, played = self.stepper.reveal(MAX_EVENTS_PER_REVEAL, deadline)
            changed = changed or bool(events) or played is not None
            if played is not None or self.finished:
                self.finishing = False
                return True, played
            if not events or (deadline is not None and time.perf_counter() >= deadline):
                break  # still searching: the next advance goes on
        return changed, None

    def advance(self, elapsed_seconds: float) -> bool:
        """Play on for ``elapsed_seconds`` at the current speed; True when anything was shown.

        Each call works for at most ``MAX_SECONDS_PER_ADVANCE`` (waiting for the search's
        events included), so the front end keeps drawing and answering keys; a search slower
        than the speed slows the animation, not the front end."""
        shown = self.stepper.poll()
        if self.finished:
            self.playing = self.finishing = False
            self._budget = 0.0
            return shown
        deadline = time.perf_counter() + MAX_SECONDS_PER_ADVANCE
        if self.finishing:
            return self._finish(deadline)[0] or shown
        if not self.playing:
            self._budget = 0.0
            return shown
        speed = SPEEDS[self.speed]
        self._budget += speed.rate * elapsed_seconds
        count = int(self._budget)
        if count <= 0:
            return shown
        self._budget -= count  # what the search cannot supply in time is dropped, not owed
        changed = shown
        while count > 0 and not self.finished and time.perf_counter() < deadline:
            limit = MAX_EVENTS_PER_REVEAL if speed.unit == "move" else 1 if self.halt else \
                min(count, MAX_EVENTS_PER_REVEAL)
            events, played = self.stepper.reveal(limit, deadline)
            changed = changed or bool(events) or played is not None
            if self.halt is not None and self.halt(played or (events[-1] if events else None)):
                self.playing = False
                break
            if speed.unit == "event":
                count -= len(events) + (played is not None)
            elif played is not None:
                count -= 1
            if not events and played is None:
                break  # the search has nothing more yet
        if self.finished:
            self.playing = False
        return changed
