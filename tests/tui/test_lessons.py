"""Every lesson played through in the terminal app, headless, by keys and clicks as a learner
would: each step's world loads, each run reaches its point, each quoted figure is what the
project computes, each question is answered wrongly once (and hinted) and then rightly."""

from __future__ import annotations

from pathlib import Path

import pytest
from textual.pilot import Pilot
from tui_helpers import play, until

from game.engine.lessons.format import load_lesson
from game.engine.lessons.run import LessonRun
from tests.lessons.held import held_lesson
from tests.lessons.play import evade_moves, race_moves, settled, wrong_answer
from tui.grid_view import GridView
from tui.lesson_app import ARROWS, NUMPAD, LessonApp

LESSONS = sorted((Path(__file__).resolve().parents[2] / "lessons").glob("[0-9]*.md"))
pytestmark = pytest.mark.usefixtures("compiled_kernels")  # no compile in a timed move
SIZE = (140, 44)


def grid_position(app: LessonApp, cell: tuple[int, int]) -> tuple[int, int]:
    """Where to click, relative to the grid, to hit ``cell`` (the view may be magnified)."""
    view = app.query_one(GridView).viewport
    col = (cell[0] - view.origin[0]) * view.magnify // view.zoom
    pixel = (cell[1] - view.origin[1]) * view.magnify // view.zoom
    return col, view.rows - 1 - pixel // 2


async def settle(pilot: Pilot, app: LessonApp) -> None:
    """Let the app tick until nothing of the lesson is being computed (a step opened in the
    background, a move planned)."""
    await until(pilot, lambda: settled(app.pace), pauses=6000)


async def give(pilot: Pilot, app: LessonApp, run: LessonRun, answer) -> None:
    question = run.step.question
    if question.kind == "choice":
        await pilot.press(str(question.choices.index(answer) + 1))
    elif question.kind == "number":
        await pilot.press(*str(answer), "enter")
    else:
        await pilot.click(GridView, offset=grid_position(app, answer))
    await settle(pilot, app)


async def play_step(pilot: Pilot, app: LessonApp, run: LessonRun) -> None:
    for _ in range(300):
        if run.play_mode == "evade":
            direction = evade_moves(run)
            key = "space" if direction is None else next(
                k for k, d in ARROWS.items() if d == direction)
            await pilot.press(key)
        elif run.play_mode == "race":
            move = race_moves(run)
            await pilot.press(next(k for k, d in NUMPAD.items() if d == move))
        else:
            return
        await settle(pilot, app)


def walk(app: LessonApp, present: bool = False):
    run = app.lesson

    async def script(pilot: Pilot) -> None:
        questions = asked = 0  # answered; asked by the steps whose world is here
        while True:
            asked += run.available and run.step.question is not None
            if run.available and not run.started:
                await pilot.press("space")  # a run that waits for the teacher
                assert run.started
            await play_step(pilot, app, run)
            if run.running:
                await pilot.press("pagedown")
                await settle(pilot, app)
            await pilot.pause()
            if run.available:
                assert run.reached, f"step {run.index + 1}: {run.failure}"
                assert [str(c) for c in run.check_figures() if not c.ok] == []
            if run.asking:
                index, questions = run.index, questions + 1
                await give(pilot, app, run, wrong_answer(run))
                assert run.index == index and not run.feedback.correct
                await give(pilot, app, run, run.right_answer())
                assert index in run.progress.solved
                if run.index == index:
                    break
                continue
            if run.at_last:
                break
            before = run.index
            await pilot.press("pagedown")
            await settle(pilot, app)
            assert run.index == before + 1
        assert questions == asked >= 1

    return script


#: One key-driven smoke walk per front end: the lesson with play steps (evade, race, typed
#: answers); every lesson is walked through the engine in tests/lessons/test_lessons.py.


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.stem)
def test_a_lesson_plays_through_by_keys_in_the_terminal(path):
    app = LessonApp(LessonRun(load_lesson(path)))
    play(app, walk(app), size=SIZE)


def test_projector_mode_magnifies_the_grid_and_still_takes_clicks():
    app = LessonApp(LessonRun(load_lesson(LESSONS[2])), present=True)  # lesson 3 asks a click

    async def script(pilot: Pilot) -> None:
        assert app.query_one(GridView).magnify == 2 and app.theme == "textual-light"
        await walk(app)(pilot)

    play(app, script, size=SIZE)


def test_the_page_shows_the_step_and_the_choices_to_pick():
    app = LessonApp(LessonRun(load_lesson(LESSONS[1])))

    async def script(pilot: Pilot) -> None:
        run = app.lesson
        await give(pilot, app, run, run.right_answer())  # step 1: click a cell
        await pilot.press("pagedown")  # step 2 asks a choice once its move is played
        await settle(pilot, app)
        assert run.index == 1 and run.asking
        page = app.query_one("#lesson-page").source
        assert run.step.title in page and "step 2 of" in page
        choices = app.query_one("#lesson-choices")
        assert choices.display and choices.option_count == len(run.step.question.choices)

    play(app, script, size=SIZE)


def test_next_and_back_are_also_buttons():
    app = LessonApp(LessonRun(load_lesson(LESSONS[6])))  # lesson 7: its first step runs

    async def script(pilot: Pilot) -> None:
        run = app.lesson
        await pilot.click("#lesson-next")  # skips the run shown
        await settle(pilot, app)
        assert run.reached and run.index == 0
        await give(pilot, app, run, run.right_answer())
        assert run.index == 1
        await pilot.click("#lesson-back")
        await settle(pilot, app)
        assert run.index == 0

    play(app, script, size=SIZE)


def test_a_steps_run_takes_watch_modes_keys():
    """Space pauses, m plays one move, b goes back one with its search, ] is faster."""
    app = LessonApp(LessonRun(load_lesson(LESSONS[3])))  # lesson 4: runs move by move

    async def script(pilot: Pilot) -> None:
        run = app.lesson
        if not run.started:
            await pilot.press("space")
        await pilot.press("space")  # pause
        assert app.pace.paused
        moves = run.episode.moves
        await pilot.press("m")
        assert run.episode.moves == moves + 1
        await pilot.press("m", "b")
        assert run.episode.moves == moves + 1 and run.running
        rate = app.pace.rate()
        await pilot.press("right_square_bracket")
        assert app.pace.rate() > rate and "Speed:" in app.sub_title

    play(app, script, size=SIZE)


# -- the terminal never waits for a lesson's computing (a planner the test holds) -----------


def _page(app: LessonApp) -> str:
    return app.query_one("#lesson-page").source


def test_next_on_a_run_hands_the_terminal_back_and_shows_the_run_finishing(
        tmp_path, monkeypatch):
    gate, run = held_lesson(tmp_path, monkeypatch)
    app = LessonApp(run)

    async def script(pilot: Pilot) -> None:
        await pilot.press("pagedown")  # the run's searches are held
        await pilot.pause()
        assert not run.reached and run.episode.moves == 0
        assert "*Finishing the run… Esc: stop.*" in _page(app)
        await pilot.press("question_mark")  # keys are answered meanwhile: the help
        assert len(app.screen_stack) == 2
        await pilot.press("escape", "escape")  # closes it; Esc then stops the run finishing
        await pilot.pause()
        assert app.pace.opening is None and not run.reached
        await pilot.press("pagedown")
        gate.opened.set()
        await settle(pilot, app)
        assert run.reached and run.episode.moves == 3

    play(app, script, size=SIZE)


def test_going_to_a_step_replays_the_earlier_steps_while_the_terminal_plays_on(
        tmp_path, monkeypatch):
    gate, run = held_lesson(tmp_path, monkeypatch)
    app = LessonApp(run)

    async def script(pilot: Pilot) -> None:
        gate.opened.set()
        await pilot.press("pagedown")
        await settle(pilot, app)
        gate.opened.clear()
        await pilot.press("pagedown")  # to step 2: step 1's run replayed, held
        await pilot.pause()
        assert run.index == 0 and "*Replaying step 1… Esc: stop.*" in _page(app)
        gate.opened.set()
        await settle(pilot, app)
        assert run.index == 1 and run.episode.moves == 3
        await until(pilot, lambda: "step 2 of 3" in _page(app))

    play(app, script, size=SIZE)


def test_a_play_steps_move_hands_the_terminal_back_while_the_robot_plans(
        tmp_path, monkeypatch):
    gate, run = held_lesson(tmp_path, monkeypatch)
    gate.opened.set()
    run.goto(2)  # the evade step
    gate.opened.clear()
    app = LessonApp(run)

    async def script(pilot: Pilot) -> None:
        await pilot.press("left")  # the robot's reply is held
        await pilot.pause()
        assert run.episode.moves == 0 and "*searching:" in _page(app)
        await pilot.press("left")  # one move at a time
        assert app.messages[-1] == ("Wait: the robot is still planning its move", False)
        gate.opened.set()
        await settle(pilot, app)
        assert run.episode.moves == 1 and run.progress.presses[2] == [(-1, 0)]

    play(app, script, size=SIZE)


# -- a bug is told, once, and the app plays on -----------------------------------------------

BUG = ("internal error (a bug in Intercept): ValueError: operands could not be broadcast — "
       "run with --debug for the traceback")


def _broken(*args: object) -> None:
    raise ValueError("operands could not be broadcast")


def test_a_bug_in_a_lesson_action_is_shown_as_a_bug_and_the_app_plays_on(monkeypatch):
    app = LessonApp(LessonRun(load_lesson(LESSONS[6])))  # lesson 7: its first step runs

    async def script(pilot: Pilot) -> None:
        monkeypatch.setattr(app.pace, "handle", _broken)
        await pilot.press("pagedown")
        await pilot.pause()
        assert app.messages[-1] == (BUG, True) and app.is_running
        monkeypatch.undo()
        await pilot.press("pagedown")  # and the app still takes keys
        await settle(pilot, app)
        assert app.lesson.reached

    play(app, script, size=SIZE)


def test_with_debug_a_bug_in_a_lesson_action_escapes_with_its_traceback(monkeypatch):
    app = LessonApp(LessonRun(load_lesson(LESSONS[6])), debug=True)
    escaped: list[BaseException] = []

    async def script(pilot: Pilot) -> None:
        monkeypatch.setattr(app.pace, "handle", _broken)
        try:
            app.action_next()
        except ValueError as error:
            escaped.append(error)
        assert app.messages == []

    play(app, script, size=SIZE)
    assert len(escaped) == 1


def test_a_bug_in_the_lesson_apps_tick_is_told_once_and_the_app_plays_on(monkeypatch):
    app = LessonApp(LessonRun(load_lesson(LESSONS[6])))

    async def script(pilot: Pilot) -> None:
        monkeypatch.setattr(app.pace, "tick", _broken)
        await until(pilot, lambda: len(app.messages) > 0)
        await pilot.pause(0.3)  # several more ticks, each raising
        assert app.messages == [(BUG, True)] and app.is_running
        monkeypatch.undo()
        await pilot.press("pagedown")
        await settle(pilot, app)
        assert app.lesson.reached

    play(app, script, size=SIZE)
