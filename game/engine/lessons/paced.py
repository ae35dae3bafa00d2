"""A lesson's run played to the step's point: on by the front end's clock through its
:class:`Playback` (the one object watch mode plays too: the search in the background, paused
at the point), or at once (:meth:`PacedRun.finish`: replays, the check, handouts, and a step
opened in a worker thread). Mixed into :class:`game.engine.lessons.run.LessonRun` (``self`` is
the run)."""

from __future__ import annotations

import threading
from typing import Any

from game.engine.playback import Playback, Stepper


class PacedRun:
    """Needs the run's ``playback``, ``stepper``, ``episode``, ``running``, ``reached``,
    ``failure``, ``step`` and ``_record_score``."""

    playback: Playback | None
    stepper: Stepper | None
    episode: Any
    running: Any
    reached: bool
    failure: str | None
    step: Any
    _record_score: Any
    #: Set by whoever runs this in a worker thread to stop it (the twin of an opening).
    stop: threading.Event | None = None

    @property
    def stopped(self) -> bool:
        return self.stop is not None and self.stop.is_set()

    def tick(self, seconds: float, speed: int, play: bool) -> bool:
        """The front end's clock: the run plays on to its point at ``speed`` (of the one table)
        while ``play``, its search in the background, and a learner's move asked for in a play
        step goes on; True when anything was shown."""
        if self.playback is None:
            return False
        self.playback.speed = speed
        self.playback.playing = play and self.running and self.step.world.play is None
        shown = self.playback.advance(seconds)
        self._check_reached(None)
        if shown and self.step.world.play is not None:
            self._record_score()
        return shown

    def _halt(self, result: object) -> bool:
        """Playing on stops at the step's point (``result``: the event or move just shown)."""
        self._check_reached(result)
        return not self.running

    def finish(self) -> None:
        """Reach the step's point now, on this thread (every replay, the check, handouts)."""
        if not self.running or self.step.world.play is not None:
            return
        assert self.playback is not None and self.stepper is not None
        assert self.step.run is not None
        self.playback.playing = self.playback.finishing = False  # all of it happens here
        point = self.step.run
        if point.kind not in ("move", "end"):
            while self.running and not self.stopped:
                self._check_reached(self.stepper.step_event())
            return
        episode = self.episode
        if episode.pending is not None:
            self._check_reached(self.stepper.step_move())
        played = None
        while self.running and not episode.finished and not self.stopped and (
                point.kind == "end" or episode.moves < point.count):
            played = episode.play_round()  # unwatched: fast; None when the planner failed
        if played is not None:
            # Show the last move's search, and learned h values in step with the planner (not
            # after a fault: going back would undo the ending that says what went wrong).
            self.stepper.back()
            self.stepper.step_move()
        self._check_reached(None)

    def _check_reached(self, result: object) -> None:
        """Update ``reached``/``failure`` after one event or move (``result``) of the run."""
        point = self.step.run
        if point is None or self.stepper is None or self.reached:
            return
        episode = self.episode
        if point.kind == "next" and point.event is not None and isinstance(result, point.event):
            self.reached = True
        elif point.kind == "expansions":
            self.reached = (episode.pending is not None and self.stepper.all_shown
                            and len(self.stepper.overlay.expanded) >= point.count)
        elif point.kind == "move":
            self.reached = episode.moves >= point.count
        elif point.kind == "end":
            self.reached = episode.finished
        if not self.reached and episode.finished:
            assert episode.ending is not None
            self.failure = f"the episode ended ({episode.ending.reason}) before {self._goal()}"

    def _goal(self) -> str:
        point = self.step.run
        assert point is not None
        if point.kind == "next":
            assert point.event is not None
            return f"the next {point.event.__name__} event"
        return f"{point.count} {'expansions' if point.kind == 'expansions' else 'moves'}"
