"""Every lesson played through in the desktop game, headless, by keys and clicks as a learner
would: each step's world loads, each run reaches its point, each quoted figure is what the
project computes, each question is answered wrongly once (and hinted) and then rightly."""

from __future__ import annotations

import pygame
import pytest

from game.desktop.app import App
from game.desktop.keys import ROBOT_KEYS, TARGET_KEYS
from game.engine.lessons.format import load_lesson
from game.engine.lessons.run import LessonRun
from game.engine.session import Session
from planners.maps.builtin import builtin_scenario
from tests.desktop.helpers import LESSONS, FakeClock, key, mouse, paused_lesson_window, type_text
from tests.lessons.held import held_lesson
from tests.lessons.play import evade_moves, race_moves, settled, wait_for_opening, wrong_answer

pytestmark = pytest.mark.usefixtures("compiled_kernels")  # no compile in a timed move


def key_for(table: dict[int, tuple[int, int]], direction) -> int:
    return next(code for code, move in table.items() if move == direction)


def give(app: App, run: LessonRun, answer) -> None:
    """Answer the open question the way a learner does in the window."""
    question = run.step.question
    if question.kind == "choice":
        number = question.choices.index(answer) + 1
        app.handle(key(pygame.K_0 + number, unicode=str(number)))
    elif question.kind == "number":
        type_text(app, str(answer))
        app.handle(key(pygame.K_RETURN))
    else:
        app.handle(mouse(pygame.MOUSEBUTTONDOWN, app.view.cell_centre(answer)))


def settle(app: App) -> None:
    """Frames until nothing of the lesson is being computed (a step opened, a move planned)."""
    pace = app.mode.pace
    for _ in range(5000):
        if settled(pace):
            return
        wait_for_opening(pace)
        app.frame(16)
    raise AssertionError("the lesson never came to rest")


def play(app: App, run: LessonRun) -> None:
    for _ in range(300):
        if run.play_mode == "evade":
            direction = evade_moves(run)
            app.handle(key(pygame.K_SPACE) if direction is None
                       else key(key_for(TARGET_KEYS, direction)))
        elif run.play_mode == "race":
            app.handle(key(key_for(ROBOT_KEYS, race_moves(run))))
        else:
            return
        settle(app)


#: One key-driven smoke walk per front end: the lesson with play steps (evade, race, typed
#: answers); every lesson is walked through the engine in tests/lessons/test_lessons.py.


@pytest.mark.parametrize("path", LESSONS, ids=lambda p: p.stem)
def test_a_lesson_plays_through_by_keys_in_the_window(path):
    pygame.display.init()
    screen = pygame.display.set_mode((1280, 800))
    run = LessonRun(load_lesson(path))
    app = App(Session(builtin_scenario()), screen, clock=FakeClock(), lesson=run)
    questions = asked = 0  # answered; asked by the steps whose world is here
    while True:
        app.frame(16)
        asked += run.available and run.step.question is not None
        if run.available and not run.started:
            app.handle(key(pygame.K_SPACE))  # a run that waits for the teacher
            assert run.started
        play(app, run)
        if run.running:
            app.handle(key(pygame.K_PAGEDOWN))  # skip to the end of the run
            settle(app)
        app.frame(16)
        if not run.available:
            assert "skipped" in run.narration()
        else:
            assert run.reached, f"{path.name}, step {run.index + 1}: {run.failure}"
            assert [str(c) for c in run.check_figures() if not c.ok] == []
        if run.asking:
            index, questions = run.index, questions + 1
            give(app, run, wrong_answer(run))
            assert run.index == index and not run.feedback.correct
            app.frame(16)
            give(app, run, run.right_answer())
            settle(app)
            assert index in run.progress.solved
            if run.index == index:  # the last step
                break
            continue
        if run.at_last:
            break
        before = run.index
        app.handle(key(pygame.K_PAGEDOWN))
        settle(app)
        assert run.index == before + 1
    assert questions == asked >= 1


def test_a_choice_is_answered_by_clicking_it():
    pygame.display.init()
    screen = pygame.display.set_mode((1280, 800))
    run = LessonRun(load_lesson(LESSONS[1]))  # lesson 2, step 2 asks a choice
    app = App(Session(builtin_scenario()), screen, clock=FakeClock(), lesson=run)
    run.goto(1)
    run.finish()
    app.frame(16)
    question = run.step.question
    number = question.choices.index(question.answer) + 1
    y = next(top for top, _, text in app.panel.drawn if text.startswith(f"{number}. "))
    app.handle(mouse(pygame.MOUSEBUTTONDOWN, (app.panel_rect.left + 20, y + 2)))
    settle(app)
    assert 1 in run.progress.solved and run.index == 2


def test_projector_mode_has_large_text_and_a_wide_panel():
    pygame.display.init()
    screen = pygame.display.set_mode((1920, 1080))
    run = LessonRun(load_lesson(LESSONS[0]))
    app = App(Session(builtin_scenario()), screen, clock=FakeClock(), lesson=run, present=True)
    app.frame(16)
    normal = App(Session(builtin_scenario()), screen, clock=FakeClock(),
                 lesson=LessonRun(load_lesson(LESSONS[0])))
    assert app.text.line_height > 1.5 * normal.text.line_height
    assert app.panel_rect.width > normal.panel_rect.width
    assert app.modes[0].pace.rate() < normal.modes[0].pace.rate()


def test_play_in_projector_mode_plays_slower():
    from game.engine.speeds import DEFAULT_SPEED, PRESENT_SPEED

    pygame.display.init()
    screen = pygame.display.set_mode((1920, 1080))
    app = App(Session(builtin_scenario()), screen, clock=FakeClock(), present=True)
    assert app.modes[1].playback.speed == PRESENT_SPEED != DEFAULT_SPEED


def test_next_and_back_are_also_clicked():
    pygame.display.init()
    screen = pygame.display.set_mode((1280, 800))
    run = LessonRun(load_lesson(LESSONS[6]))  # lesson 7: its first step runs to the end
    app = App(Session(builtin_scenario()), screen, clock=FakeClock(), lesson=run)
    app.frame(16)

    def click(label: str) -> None:
        y = next(top for top, _, text in app.panel.drawn if text == label)
        app.handle(mouse(pygame.MOUSEBUTTONDOWN, (app.panel_rect.left + 20, y + 2)))
        settle(app)
        app.frame(16)

    click("[ Next step > ]")  # skips the run shown
    assert run.reached and run.index == 0
    run.answer(run.right_answer())
    assert run.index == 1
    click("[ < Back ]")
    assert run.index == 0


def test_a_steps_run_takes_watch_modes_keys():
    """Space pauses, M plays one move, B goes back one with its search, Up is faster."""
    app, run = paused_lesson_window()
    mode = app.modes[0]
    assert mode.pace.paused
    moves = run.episode.moves
    app.handle(key(pygame.K_m))
    assert run.episode.moves == moves + 1
    app.handle(key(pygame.K_m))
    app.handle(key(pygame.K_b))
    assert run.episode.moves == moves + 1 and run.running
    rate = mode.pace.rate()
    app.handle(key(pygame.K_UP))
    assert mode.pace.rate() > rate
    app.frame(16)
    assert any(text.startswith("Speed:") for text, _ in mode.panel())


# -- the window never waits for a lesson's computing (a planner the test holds) -------------


def _held_window(tmp_path, monkeypatch):
    gate, run = held_lesson(tmp_path, monkeypatch)
    pygame.display.init()
    screen = pygame.display.set_mode((1280, 800))
    app = App(Session(builtin_scenario()), screen, clock=FakeClock(), lesson=run)
    return gate, run, app


def _panel(app: App) -> list[str]:
    """The lines the panel draws on the next frame."""
    app.frame(16)
    return [text for _, _, text in app.panel.drawn]


def test_next_on_a_run_hands_the_window_back_at_once_and_shows_the_run_finishing(
        tmp_path, monkeypatch):
    gate, run, app = _held_window(tmp_path, monkeypatch)
    app.handle(key(pygame.K_PAGEDOWN))  # the run's searches are held
    assert not run.reached and run.episode.moves == 0
    assert "Finishing the run… Esc: stop." in _panel(app)
    zoom = app.view.zoom
    app.handle(key(pygame.K_EQUALS))  # the window answers keys meanwhile
    assert app.view.zoom > zoom
    app.handle(key(pygame.K_ESCAPE))  # and Esc stops it: the lesson stays where it was
    assert not run.reached and app.mode.pace.opening is None
    app.handle(key(pygame.K_PAGEDOWN))
    gate.opened.set()
    settle(app)
    assert run.reached and run.episode.moves == 3 and run.index == 0


def test_going_to_a_step_replays_the_earlier_steps_while_the_window_plays_on(
        tmp_path, monkeypatch):
    gate, run, app = _held_window(tmp_path, monkeypatch)
    gate.opened.set()
    app.handle(key(pygame.K_PAGEDOWN))
    settle(app)
    gate.opened.clear()
    app.handle(key(pygame.K_PAGEDOWN))  # to step 2: step 1's run replayed, held
    assert run.index == 0 and "Replaying step 1… Esc: stop." in _panel(app)
    gate.opened.set()
    settle(app)
    assert run.index == 1 and run.episode.moves == 3
    assert any(line.startswith("Running...") for line in _panel(app))


def test_a_play_steps_move_hands_the_window_back_while_the_robot_plans(tmp_path, monkeypatch):
    gate, run, app = _held_window(tmp_path, monkeypatch)
    gate.opened.set()
    run.goto(2)  # the evade step
    gate.opened.clear()
    app.handle(key(key_for(TARGET_KEYS, (-1, 0))))  # the robot's reply is held
    assert run.episode.moves == 0
    assert any(line.startswith("searching:") for line in _panel(app))
    app.handle(key(key_for(TARGET_KEYS, (-1, 0))))  # one move at a time
    assert app.toast[0] == "Wait: the robot is still planning its move"
    gate.opened.set()
    settle(app)
    assert run.episode.moves == 1 and run.progress.presses[2] == [(-1, 0)]
