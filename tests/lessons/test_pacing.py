"""A lesson's runs with watch mode's actions (the engine's LessonController, both front
ends): paced from the one speed table, paused, stepped by an event or a move, back a move
with its search drawn again, faster and slower, the step again."""

from pathlib import Path

import pytest

from game.engine.controllers.lesson import LessonController
from game.engine.lessons.format import load_lesson
from game.engine.lessons.page import Keys
from game.engine.lessons.run import LessonRun
from game.engine.speeds import SPEEDS
from tests.lessons.held import held_lesson

LESSONS = Path(__file__).resolve().parents[2] / "lessons"
KEYS = Keys(next="N", back="B", start="S", evade="arrows", race="digits", restart="R",
            cancel="Esc")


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
    for _ in range(1000):  # ticks of one move each: a slow search spreads over more ticks
        before = run.episode.moves
        pace.tick(1 / pace.rate())
        assert run.episode.moves - before <= 1
        if run.episode.moves == 3:
            break
    assert run.episode.moves == 3


def test_pause_step_back_and_speed_with_watch_modes_actions():
    run = LessonRun(load_lesson(LESSONS / "04-oscillation.md"))
    pace = LessonController(run)
    pace.handle("play")
    for _ in range(1000):
        pace.tick(1 / pace.rate())
        if run.episode.moves == 2:
            break
    pace.handle("play")  # pause
    assert not pace.tick(10.0) and run.episode.moves == 2
    pace.handle("step_move")
    _tick_until_still(pace, run)
    assert run.episode.moves == 3
    drawn = set(run.stepper.overlay.expanded)
    pace.handle("step_move")
    _tick_until_still(pace, run)
    pace.handle("back")
    _tick_until_still(pace, run)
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


def _tick_until_still(pace, run, ticks=2000):
    """The front end's timer: ticks of a twentieth of a second while anything goes on."""
    for _ in range(ticks):
        pace.tick(0.05)
        if not (pace.playing or run.playback.busy):
            return
    raise AssertionError("the run never came to rest")


def test_a_run_played_on_by_ticks_stops_exactly_at_its_point_mid_search():
    lesson = load_lesson(LESSONS / "03-node-limit.md")
    run = LessonRun(lesson)
    run.goto(1)  # "expansions 9", played on as soon as the step opens
    pace = LessonController(run)
    for _ in range(len(SPEEDS)):
        pace.handle("faster")  # the fastest event speed: thousands of events a tick
    _tick_until_still(pace, run)
    assert run.reached and not run.running
    assert len(run.stepper.overlay.expanded) == 9 and run.episode.pending is not None
    finished = LessonRun(lesson)
    finished.goto(1)
    finished.finish()  # the check's and handouts' synchronous way: the same point
    assert set(finished.stepper.overlay.expanded) == set(run.stepper.overlay.expanded)


def test_one_move_is_asked_by_the_key_and_played_by_the_ticks():
    run = LessonRun(load_lesson(LESSONS / "04-oscillation.md"))
    pace = LessonController(run)
    pace.handle("step_move")  # a search longer than a moment goes on in the background
    assert run.episode.moves == 1 or run.playback.finishing
    _tick_until_still(pace, run)
    assert run.episode.moves == 1 and pace.paused and run.running
    pace.handle("back")
    _tick_until_still(pace, run)  # the move gone back to: its search run again, drawn
    assert run.episode.moves == 0 and run.running


# -- nothing waits on the front end's thread: a planner the test holds shows it --------------

def _tick_until_settled(pace, ticks=2000):
    for _ in range(ticks):
        if pace.opening is None and not pace.run.playback.finishing:
            return
        if pace.opening is not None:
            pace.opening.call.wait(10)
        pace.tick(0.05)
    raise AssertionError("the lesson never came to rest")


def test_next_on_a_run_finishes_it_in_the_background_and_says_so(tmp_path, monkeypatch):
    gate, run = held_lesson(tmp_path, monkeypatch)
    pace = LessonController(run)
    assert pace.handle("next_step")  # the run to move 3, its searches held
    assert not run.reached and run.episode.moves == 0 and run.index == 0
    assert pace.working() == "Finishing the run…"
    assert "*Finishing the run… Esc: stop.*" in pace.page(KEYS)
    assert not pace.handle("play")  # the run shown waits for the one being finished
    gate.opened.set()
    _tick_until_settled(pace)
    assert run.reached and run.index == 0 and run.episode.moves == 3
    assert pace.working() is None


def test_going_to_a_step_replays_the_steps_before_in_the_background(tmp_path, monkeypatch):
    gate, run = held_lesson(tmp_path, monkeypatch)
    pace = LessonController(run)
    pace.handle("next_step")  # finish step 1's run (in the background)
    pace.handle("cancel")  # Esc: the lesson stays where it was
    assert pace.opening is None and run.index == 0 and not run.reached
    gate.opened.set()
    pace.handle("next_step")
    _tick_until_settled(pace)
    gate.opened.clear()
    assert pace.handle("next_step")  # to step 2: step 1's run replayed, held
    assert run.index == 0 and pace.working() == "Replaying step 1…"
    pace.tick(0.05)  # ticks go on meanwhile
    assert run.index == 0 and pace.opening is not None
    gate.opened.set()
    _tick_until_settled(pace)
    assert run.index == 1 and run.episode.moves == 3 and run.running
    pace.handle("next_step")  # finishing step 2: steps 1 and 2 replayed
    _tick_until_settled(pace)
    gate.opened.clear()
    pace.handle("previous_step")
    assert run.index == 1 and pace.working() == "Replaying step 1…"
    gate.opened.set()
    _tick_until_settled(pace)
    assert run.index == 0 and run.reached and run.episode.moves == 3


def test_a_play_steps_move_is_planned_in_the_background(tmp_path, monkeypatch):
    gate, run = held_lesson(tmp_path, monkeypatch)
    pace = LessonController(run)
    gate.opened.set()
    run.goto(2)  # the evade step
    gate.opened.clear()
    assert pace.press((-1, 0)) is None  # the target steps left; the robot's search is held
    assert run.episode.moves == 0 and run.playback.finishing
    assert pace.working().startswith("searching:")
    assert pace.page(KEYS).endswith(f"*{pace.working()}*")  # a learner's move is not stopped
    assert pace.press((-1, 0)) == "Wait: the robot is still planning its move"
    gate.opened.set()
    _tick_until_settled(pace)
    assert run.episode.moves == 1 and run.progress.presses[2] == [(-1, 0)]
    assert pace.press((-1, 0)) is None
    _tick_until_settled(pace)
    assert run.episode.moves == 2
    replayed = LessonRun(run.lesson)
    replayed.goto(2)
    for direction in run.progress.presses[2]:
        replayed.press(direction)
    assert (replayed.episode.robot, replayed.episode.target) == (run.episode.robot,
                                                                 run.episode.target)


def test_a_failure_opening_a_step_is_raised_on_the_front_ends_thread(monkeypatch):
    """There the front end's guard tells it (a bug notice); the lesson stays where it was."""
    run = LessonRun(load_lesson(LESSONS / "04-oscillation.md"))
    pace = LessonController(run)

    def broken(self, index, reached=False):
        raise ValueError("operands could not be broadcast")

    monkeypatch.setattr(LessonRun, "goto", broken)
    with pytest.raises(ValueError, match="broadcast"):
        pace.handle("next_step")
    assert pace.opening is None and run.index == 0 and not run.reached
    monkeypatch.undo()
    pace.handle("next_step")
    assert run.reached
