"""A lesson's runs paced and stepped with watch mode's actions (play / pause, one event, one
move, back a move, faster, slower, the step again), the same in both front ends. Speeds come
from the one table of :mod:`game.engine.playback`: a run to a search event is shown event by
event, a run to a move count or to the end move by move; projector mode is slower."""

from __future__ import annotations

from game.engine.controllers.actions import LESSON, applies
from game.engine.lessons.run import LessonRun
from game.engine.speeds import SPEEDS, Speed

#: Where a lesson's runs start on the speed table (projector mode: slower, so a class can
#: follow what the teacher points at).
EVENT_SPEED = SPEEDS.index(Speed(250, "event"))
MOVE_SPEED = SPEEDS.index(Speed(10, "move"))
PRESENT_EVENT_SPEED = SPEEDS.index(Speed(50, "event"))
PRESENT_MOVE_SPEED = SPEEDS.index(Speed(5, "move"))
EVENT_SPEEDS = range(0, SPEEDS.index(Speed(2, "move")))
MOVE_SPEEDS = range(SPEEDS.index(Speed(2, "move")), len(SPEEDS))


class LessonController:
    """Turns the front end's clock and watch-mode actions into steps of the lesson's run."""

    mode = LESSON

    def __init__(self, run: LessonRun, present: bool = False) -> None:
        self.run = run
        self.paused = False
        self.event_speed = PRESENT_EVENT_SPEED if present else EVENT_SPEED
        self.move_speed = PRESENT_MOVE_SPEED if present else MOVE_SPEED

    def speed(self) -> Speed:
        """The speed the step's run is shown at."""
        return SPEEDS[self._speed_index()]

    def _speed_index(self) -> int:
        point = self.run.step.run
        by_moves = point is not None and point.kind in ("move", "end")
        return self.move_speed if by_moves else self.event_speed

    def rate(self) -> float:
        return self.speed().rate

    @property
    def playing(self) -> bool:
        return self.run.running and not self.paused and self.run.play_mode is None

    def tick(self, seconds: float) -> bool:
        """Play the run on for ``seconds`` (through its Playback: a search never waits on the
        front end's thread), or go on with a move asked for; True when anything was shown."""
        return self.run.tick(seconds, self._speed_index(), self.playing)

    def handle(self, action: str) -> bool:
        """Do a watch-mode action on the lesson's run; False when it does not apply."""
        method = getattr(self, f"do_{action}", None)
        if not applies(action, LESSON) or method is None:
            return False
        method()
        return True

    def do_play(self) -> None:
        """Start a run that waits, else pause or play on."""
        if not self.run.started:
            self.run.start()
            self.paused = False
        else:
            self.paused = not self.paused

    def do_step_event(self) -> None:
        self.paused = True
        self.run.step_event()

    def do_step_move(self) -> None:
        self.paused = True
        self.run.step_move()

    def do_back(self) -> None:
        self.paused = True
        self.run.back_move()

    def do_faster(self) -> None:
        self.event_speed = min(self.event_speed + 1, EVENT_SPEEDS[-1])
        self.move_speed = min(self.move_speed + 1, MOVE_SPEEDS[-1])

    def do_slower(self) -> None:
        self.event_speed = max(self.event_speed - 1, EVENT_SPEEDS[0])
        self.move_speed = max(self.move_speed - 1, MOVE_SPEEDS[0])

    def do_restart(self) -> None:
        self.paused = False
        self.run.replay_step()

    def speed_line(self) -> str:
        state = "paused" if self.paused and self.run.running else (
            "playing" if self.playing else "stopped")
        return f"Speed: {self.speed().label} ({state})"
