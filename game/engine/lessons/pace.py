"""How fast a lesson's runs are shown, the same in both front ends.

A run to a search event is shown event by event, a run to a move count or to the end move by
move. Projector mode is slower, so a class can follow what the teacher points at; Next always
skips to the end of a run.
"""

from __future__ import annotations

from dataclasses import dataclass

from game.engine.lessons.run import LessonRun

#: Search events per second, and whole moves per second.
EVENTS_PER_SECOND = 200.0
MOVES_PER_SECOND = 12.0
#: Projector mode shows runs this many times slower.
PRESENT_SLOWDOWN = 3.0


@dataclass
class Pace:
    """Turns the time since the last frame into steps of the lesson's current run."""

    present: bool = False
    _budget: float = 0.0

    def rate(self, run: LessonRun) -> float:
        point = run.step.run
        by_moves = point is not None and point.kind in ("move", "end")
        rate = MOVES_PER_SECOND if by_moves else EVENTS_PER_SECOND
        return rate / PRESENT_SLOWDOWN if self.present else rate

    def tick(self, run: LessonRun, elapsed_seconds: float) -> bool:
        """Advance the run by what ``elapsed_seconds`` allows; True when anything was shown."""
        if not run.running:
            self._budget = 0.0
            return False
        self._budget += self.rate(run) * elapsed_seconds
        count = int(self._budget)
        if count == 0:
            return False
        self._budget -= count
        return run.advance(count)
