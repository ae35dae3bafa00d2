"""A lesson's runs with watch mode's actions (the engine's LessonController, both front
ends): paced from the one speed table, paused, stepped by an event or a move, back a move
with its search drawn again, faster and slower, the step again."""

from pathlib import Path

from game.engine.controllers.lesson import LessonController
from game.engine.lessons.format import load_lesson
from game.engine.lessons.run import LessonRun
from game.engine.playback import SPEEDS

LESSONS = Path(__file__).resolve().parents[2] / "lessons"


def test_a_run_to_an_event_is_shown_event_by_event_at_a_speed_of_the_table():
    run = LessonRun(load_lesson(LESSONS / "01-astar.md"))
    run.goto(2)  # "next path", waits for the teacher
    pace = LessonController(run)
    assert not pace.tick(1.0)  # not started: nothing shown
    pace.handle("play")
    assert pace.speed() in SPEEDS and pace.speed().unit == "event"
    pace.tick(10 / pace.rate())  # ten events
    shown = len(run.stepper.overlay.open) + len(run.stepper.overlay.expanded)
    assert 0 < shown and run.running


def test_a_run_to_a_move_goes_move_by_move_and_projector_mode_is_slower():
    run = LessonRun(load_lesson(LESSONS / "04-oscillation.md"))
    run.start()
    pace = LessonController(run)
    assert pace.speed().unit == "move"
    assert LessonController(run, present=True).rate() < pace.rate()
    pace.tick(3 / pace.rate())
    assert run.episode.moves == 3


def test_pause_step_back_and_speed_with_watch_modes_actions():
    run = LessonRun(load_lesson(LESSONS / "04-oscillation.md"))
    pace = LessonController(run)
    pace.handle("play")
    pace.tick(2 / pace.rate())
    assert run.episode.moves == 2
    pace.handle("play")  # pause
    assert not pace.tick(10.0) and run.episode.moves == 2
    pace.handle("step_move")
    assert run.episode.moves == 3
    drawn = set(run.stepper.overlay.expanded)
    pace.handle("step_move")
    pace.handle("back")
    assert run.episode.moves == 3 and run.running
    assert set(run.stepper.overlay.expanded) == drawn  # that move's search, drawn again
    pace.handle("step_event")  # one event (a move that follows its path has none: it plays)
    assert pace.paused and (run.episode.moves == 4 or run.episode.pending is not None)
    rate = pace.rate()
    pace.handle("faster")
    assert pace.rate() > rate
    pace.handle("slower")
    pace.handle("slower")
    assert pace.rate() < rate
    pace.handle("restart")  # the step again
    assert run.episode.moves == 0 and not pace.paused
