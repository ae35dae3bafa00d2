"""Revealing an episode one search event at a time, its search run in the engine's worker
thread, and after going back the search of the move gone back to drawn again. The front ends
pace it through :class:`game.engine.playback.Playback`; headless users (lessons' checks,
quantities, benchmarks) step it directly."""

from __future__ import annotations

from game.engine.background import BackgroundCall, BackgroundSearch
from game.engine.episode import Episode, Round
from game.engine.overlay import SearchOverlay
from planners.events import Event, SearchStarted
from planners.protocol import Planner

#: The most events one reveal shows (a whole move's search spreads over several calls, so a
#: front end's frame stays short).
MAX_EVENTS_PER_REVEAL = 20000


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
            events, played = self.reveal(MAX_EVENTS_PER_REVEAL, None)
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
