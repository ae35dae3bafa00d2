"""How fast lesson runs are shown: by events or by moves, slower for a projector."""

from pathlib import Path

from game.engine.lessons.format import load_lesson
from game.engine.lessons.pace import EVENTS_PER_SECOND, MOVES_PER_SECOND, Pace
from game.engine.lessons.run import LessonRun

LESSONS = Path(__file__).resolve().parents[2] / "lessons"


def test_a_run_to_an_event_is_shown_event_by_event_at_the_pace():
    run = LessonRun(load_lesson(LESSONS / "01-astar.md"))
    run.goto(2)  # "next path", waits for the teacher
    pace = Pace()
    assert not pace.tick(run, 1.0)  # not started: nothing shown
    run.start()
    assert pace.rate(run) == EVENTS_PER_SECOND
    pace.tick(run, 10 / EVENTS_PER_SECOND)  # ten events
    shown = len(run.stepper.overlay.open) + len(run.stepper.overlay.expanded)
    assert 0 < shown and run.running


def test_a_run_to_a_move_goes_move_by_move_and_projector_mode_is_slower():
    run = LessonRun(load_lesson(LESSONS / "04-oscillation.md"))
    run.start()
    assert Pace().rate(run) == MOVES_PER_SECOND
    assert Pace(present=True).rate(run) < MOVES_PER_SECOND
    Pace().tick(run, 3 / MOVES_PER_SECOND)
    assert run.episode.moves == 3
