"""Playing an episode at a person's pace: one search event, one move, back, restart, and
playing on at a chosen speed. Both front ends (their modes and a lesson's runs) drive their
episodes through a :class:`Playback`, so the speeds, what a step means and what "back" does
after the end are the same everywhere."""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass

from game.engine.background import BackgroundCall, BackgroundSearch
from game.engine.episode import Episode, Round
from game.engine.overlay import SearchOverlay
from planners.events import Event, SearchStarted
from planners.protocol import Planner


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
#: A key that shows one event waits this long for the search to supply it.
EVENT_WAIT_SECONDS = 0.25
#: A whole move (N, or a player's move in Evade) planned within this long is shown at once;
#: a longer search goes on in the background while the front end draws its events.
SETTLE_SECONDS = 0.2


class Stepper:
    """Reveals an episode one search event at a time and keeps its overlay in step with it.

    The search of the move being planned runs in a :class:`BackgroundSearch` (started when its
    first event is asked for); the stepper folds its events into the overlay and plays the
    move once the search is over and all of it is shown. :meth:`reveal` waits at most until a
    deadline; ``step_event``, ``step_events`` and ``step_move`` wait as long as the search
    takes, for headless use and tests; the front ends (a lesson's runs too) go through
    :class:`Playback`, which never waits longer than a frame's budget.

    Going back shows the search of the move gone back to: it is run again on a copy of the
    planner as it was then (``Episode.planner_before``), in the background; :meth:`poll`
    folds it into the overlay once done.
    """

    def __init__(self, episode: Episode) -> None:
        self.episode = episode
        self.overlay = SearchOverlay()
        self.last_round: Round | None = None
        #: The played move whose search the overlay shows (a move that follows a path planned
        #: earlier expands nothing and leaves the overlay showing that earlier search).
        self.searched_round: Round | None = None
        self._search: BackgroundSearch | None = None
        self._stopping: BackgroundSearch | None = None  # cancelled, inside a long expansion
        self._shown_move: int | None = None  # the move whose SearchStarted the overlay shows
        #: After going back: the move whose search is being run again, and that run.
        self._research: tuple[Round, BackgroundCall] | None = None

    @property
    def finished(self) -> bool:
        return self.episode.finished

    @property
    def search(self) -> BackgroundSearch | None:
        """The search of the move being planned, once started."""
        return self._search

    @property
    def all_shown(self) -> bool:
        """Every event of the expansions taken from the search so far is shown: after
        ``step_event`` reached into an expansion, the overlay holds it and all the children it
        generated."""
        return self._search is None or self._search.step_shown

    def planning(self) -> tuple[int, float] | None:
        """Expansions and planning seconds of the move being planned, as far as its search is
        shown (the worker may have run ahead); None when no move is being planned."""
        if self._search is not None:
            return self._search.shown_expansions, self._search.shown_seconds
        return (0, 0.0) if self.episode.pending is not None else None

    @property
    def stuck(self) -> bool:
        """A cancelled search is still inside one expansion: nothing new starts until it
        ends, so two searches never touch the planner at once."""
        if self._stopping is not None and not self._stopping.running:
            self._stopping = None
        return self._stopping is not None

    def reveal(self, limit: int, deadline: float | None) -> tuple[list[Event], Round | None]:
        """Show up to ``limit`` events of the move being planned, waiting for the first until
        ``deadline`` (``time.perf_counter()``; None: as long as the search takes); once the
        search is over and all of it is shown, play the move. Returns the events shown and the
        move played, if any."""
        if self.episode.finished or self.stuck:
            return [], None
        if self._search is None:
            self._stop_research()  # the move rewound to is left: its search gives way
            self._search = BackgroundSearch(self.episode.begin(record=True))
        events = self._search.take(limit, deadline)
        for event in events:
            if isinstance(event, SearchStarted):
                self._shown_move = self.episode.moves + 1
            self.overlay.apply(event)
        if len(events) < limit and self._search.drained:
            return events, self._commit()
        return events, None

    def step_event(self) -> Event | Round | None:
        """Show the next search event, or play the move once the search is fully shown."""
        events, played = self.reveal(1, None)
        return events[0] if events else played

    def step_events(self, count: int) -> Round | None:
        """Show up to ``count`` events (stops at a played move); returns that move if any."""
        while count > 0:
            events, played = self.reveal(count, None)
            count -= len(events)
            if played is not None or not events:
                return played
        return None

    def step_move(self) -> Round | None:
        """Finish the current search (showing all of it) and play the move."""
        while True:
            events, played = self.reveal(MAX_EVENTS_PER_ADVANCE, None)
            if played is not None or not events:
                return played

    def _commit(self) -> Round | None:
        self._search = None
        played = self.episode.commit()
        self.last_round = played
        if played is not None and played.number == self._shown_move:
            self.searched_round = played
        return played

    def cancel(self) -> bool:
        """Stop planning the move being planned and forget it: the episode stays where it is,
        ready to plan that move again. False when nothing was being planned."""
        search, self._search = self._search, None
        if search is not None and not search.stop():
            self._stopping = search
        if self.episode.pending is None:
            return search is not None
        self.episode.rewind(self.episode.moves)
        self._reset_view()
        return True

    def back(self) -> None:
        """Back one move (or to the start of the move being planned)."""
        if not self.cancel():
            self.episode.rewind()
            self._reset_view()

    def restart(self) -> None:
        self.cancel()
        self.episode.restart()
        self._reset_view()

    def _reset_view(self) -> None:
        """After going back: the overlay shows the search of the last move that searched,
        run again on a copy of the planner as it was then (in the background; see
        :meth:`poll`), so a rewind shows exactly what that move saw."""
        self._stop_research()
        self.overlay.clear()
        self.overlay.learned.update(self.episode.planner.learned_heuristic())
        rounds = self.episode.rounds
        self.last_round = rounds[-1] if rounds else None
        self.searched_round = None
        self._shown_move = None
        searched = next((r for r in reversed(rounds) if r.expansions > 0), None)
        if searched is None or not self.episode.rewindable:
            return
        episode = self.episode
        self._research = (searched, BackgroundCall(
            lambda stop: _search_events(episode.planner_before(searched.number), searched)))

    @property
    def researching(self) -> bool:
        """A rewound-to move's search is being run again for the overlay."""
        return self._research is not None

    def poll(self, timeout: float | None = 0.0) -> bool:
        """Show the rewound-to move's search once it has been run again, waiting at most
        ``timeout`` seconds (None: however long it takes); True when the overlay changed."""
        if self._research is None:
            return False
        searched, call = self._research
        call.wait(timeout)
        if not call.ended:
            return False
        self._research = None
        if call.error is not None:
            return False  # a plug-in failing on its copy: the overlay stays empty
        self.overlay.clear_search()
        for event in call.result:
            self.overlay.apply(event)
        self.searched_round = searched
        return True

    def _stop_research(self) -> None:
        if self._research is not None:
            self._research[1].stop()
            self._research = None


def _search_events(planner: Planner, played: Round) -> list[Event]:
    """The events of ``played``'s search, run again by ``planner`` (as it was then)."""
    search = planner.search(played.robot_before, played.target_before, record=True)
    search.run()
    return search.take_events()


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
            events, played = self.stepper.reveal(MAX_EVENTS_PER_ADVANCE, deadline)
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
            limit = MAX_EVENTS_PER_ADVANCE if speed.unit == "move" else 1 if self.halt else \
                min(count, MAX_EVENTS_PER_ADVANCE)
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
