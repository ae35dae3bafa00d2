"""A lesson's run played on by the front end's clock through its :class:`Playback` (the one
object watch mode plays too): the search in the background, paused at the step's point.
Mixed into :class:`game.engine.lessons.run.LessonRun` (``self`` is the run)."""

from __future__ import annotations

from typing import Any

from game.engine.playback import Playback


class PacedRun:
    """Needs the run's ``playback``, ``running``, ``step`` and ``_check_reached``."""

    playback: Playback | None
    running: Any
    step: Any
    _check_reached: Any

    def tick(self, seconds: float, speed: int, play: bool) -> bool:
        """The front end's clock: the run plays on to its point at ``speed`` (of the one table)
        while ``play``, its search in the background; True when anything was shown."""
        if self.playback is None:
            return False
        self.playback.speed = speed
        self.playback.playing = play and self.running and self.step.world.play is None
        shown = self.playback.advance(seconds)
        self._check_reached(None)
        return shown

    def _halt(self, result: object) -> bool:
        """Playing on stops at the step's point (``result``: the event or move just shown)."""
        self._check_reached(result)
        return not self.running
