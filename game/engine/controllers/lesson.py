"""A lesson as both front ends play it: its runs paced and stepped with watch mode's actions
(play / pause, one event, one move, back a move, faster, slower, the step again), and every
step change, answer and learner's move. Speeds come from the one table of
:mod:`game.engine.playback`: a run to a search event is shown event by event, a run to a move
count or to the end move by move; projector mode is slower.

Nothing here waits for a planner: the runs' searches and a play step's replies run in the
Playback's background search, and going to a step or finishing a run (Next) opens the step in
a worker thread (:mod:`game.engine.lessons.opening`), polled by :meth:`tick`, with a line
saying what is being computed; Esc stops it."""

from __future__ import annotations

from game.engine import playback
from game.engine.controllers.actions import LESSON, applies
from game.engine.lessons.opening import Opening, open_in_background
from game.engine.lessons.page import Keys, page
from game.engine.lessons.progress import Verdict
from game.engine.lessons.run import LessonRun
from game.engine.speeds import SPEEDS, Speed
from planners.maps.grid import Cell

#: Where a lesson's runs start on the speed table (projector mode: slower, so a class can
#: follow what the teacher points at).
EVENT_SPEED = SPEEDS.index(Speed(250, "event"))
MOVE_SPEED = SPEEDS.index(Speed(10, "move"))
PRESENT_EVENT_SPEED = SPEEDS.index(Speed(50, "event"))
PRESENT_MOVE_SPEED = SPEEDS.index(Speed(5, "move"))
EVENT_SPEEDS = range(0, SPEEDS.index(Speed(2, "move")))
MOVE_SPEEDS = range(SPEEDS.index(Speed(2, "move")), len(SPEEDS))
#: What a front end may still do while a step is being opened.
WHILE_OPENING = frozenset({"cancel", "faster", "slower"})


class LessonController:
    """Turns the front end's clock, watch-mode actions, step changes, answers and moves into
    steps of the lesson's run."""

    mode = LESSON

    def __init__(self, run: LessonRun, present: bool = False) -> None:
        self.run = run
        self.paused = False
        self.event_speed = PRESENT_EVENT_SPEED if present else EVENT_SPEED
        self.move_speed = PRESENT_MOVE_SPEED if present else MOVE_SPEED
        #: The step being opened in the background, if any.
        self.opening: Opening | None = None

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
        return (self.run.running and not self.paused and self.run.play_mode is None
                and self.opening is None)

    def working(self) -> str | None:
        """What is being computed, for the page's status line (None: nothing): the step being
        opened, or the search of the move being planned."""
        if self.opening is not None:
            return self.opening.label.capitalize() + "…"
        run = self.run.playback
        return run.progress() if run is not None and run.busy else None

    def page(self, keys: Keys, choices: bool = True, theme: str = "light") -> str:
        """The panel's Markdown (:func:`game.engine.lessons.page.page`), its last line saying
        what is being computed, and that the cancel key stops it, except a learner's move."""
        return page(self.run, keys, choices, theme, self.working(),
                    stoppable=self.opening is not None or self.run.play_mode is None)

    def tick(self, seconds: float) -> bool:
        """Take over a step opened in the background once it is done, play the run on for
        ``seconds`` (through its Playback: a search never waits on the front end's thread),
        or go on with a move asked for; True when anything was shown (or is being computed:
        its progress line moves on)."""
        opened = self._poll()
        shown = self.run.tick(seconds, self._speed_index(), self.playing)
        return opened or shown or self.working() is not None

    def handle(self, action: str) -> bool:
        """Do an action of the table on the lesson; False when it does not apply (or waits
        for the step being opened)."""
        method = getattr(self, f"do_{action}", None)
        if not applies(action, LESSON) or method is None:
            return False
        if self.opening is not None and action not in WHILE_OPENING:
            return False
        method()
        return True

    # -- moving through the lesson: in the background --------------------------------------

    def do_next_step(self) -> None:
        """The end of the run being shown, or (its question answered) the next step."""
        target = self.run.next_target()
        if target == (self.run.index, True):
            self._open(*target)
        elif target is not None:
            self._go(*target)

    def do_previous_step(self) -> None:
        if self.run.index > 0:
            self._go(self.run.index - 1, reached=True)

    def answer(self, given: str | Cell) -> Verdict | None:
        """Check an answer; a right one opens the next step. None while a step is opened."""
        if self.opening is not None:
            return None
        run = self.run
        verdict = run.answer(given, move_on=False)
        if verdict.correct and not run.at_last:
            self._go(run.index + 1)
            run.feedback = verdict
        return verdict

    def press(self, direction: Cell | None) -> str | None:
        """A learner's move in a play step (the planner's reply planned in the background);
        returns why it was refused, to be told (None: played, started, or nothing to say)."""
        run = self.run
        if self.opening is not None:
            return f"Wait: {self.opening.label}"
        if run.play_mode is None:
            return None
        assert run.playback is not None
        if run.playback.finishing:
            return "Wait: the robot is still planning its move"
        if not run.press(direction, wait=False) and run.play_mode == "race":
            return "That way is blocked"
        return None

    def do_cancel(self) -> None:
        """Stop the step being opened (the lesson stays where it was), or the search of the
        run's move being planned (it is planned again when the run plays on)."""
        if self.opening is not None:
            self.opening.call.stop()
            self.opening = None
        elif self.run.running and self.run.play_mode is None and self.run.playback is not None:
            self.paused = True
            self.run.playback.cancel()

    def _go(self, index: int, reached: bool = False) -> None:
        self.run.feedback = None
        self._open(index, reached)

    def _open(self, index: int, reached: bool) -> None:
        """Open step ``index`` in the background; one opened within a moment is shown at once."""
        self.opening = open_in_background(self.run, index, reached)
        self._poll(playback.SETTLE_SECONDS)

    def _poll(self, timeout: float = 0.0) -> bool:
        """Take over the step opened, once done (waiting at most ``timeout`` seconds); True
        then. A failure in the worker is raised here, on the front end's thread."""
        opening = self.opening
        if opening is None:
            return False
        opening.call.wait(timeout)
        if not opening.call.ended:
            return False
        self.opening = None
        if opening.call.error is not None:
            raise opening.call.error
        self.run.adopt(opening.call.result)
        return True

    # -- the step's run: watch mode's actions ----------------------------------------------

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
        """The step again (a play step too: the learner's moves forgotten)."""
        self.paused = False
        if self.run.available:
            self._go(self.run.index)

    def speed_line(self) -> str:
        state = "paused" if self.paused and self.run.running else (
            "playing" if self.playing else "stopped")
        return f"Speed: {self.speed().label} ({state})"
