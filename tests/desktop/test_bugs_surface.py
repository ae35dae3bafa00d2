"""A bug inside a desktop action is not dressed up as a user's mistake: the controllers turn only
the project's own errors (InterceptError) into their messages; anything else reaching the window
is told as a bug in one line while the window plays on, and with --debug escapes with its
traceback."""

from pathlib import Path

import pygame
import pytest

from game.desktop.app import App
from game.desktop.modes.edit import EditMode
from game.engine.lessons.format import load_lesson
from game.engine.lessons.run import LessonRun
from game.engine.session import Session
from planners.errors import InterceptError
from planners.maps.builtin import builtin_scenario
from tests.desktop.helpers import FakeClock, key


def _edit_mode(make_app):
    app = make_app(mode=0)
    assert isinstance(app.mode, EditMode)
    return app


def test_a_bad_size_is_a_notice(make_app):
    app = _edit_mode(make_app)
    app.mode.resize("sixty")
    assert app.toast is not None and app.toast[1] and "WIDTHxHEIGHT" in app.toast[0]


def test_an_internal_value_error_while_resizing_is_not_a_notice(make_app, monkeypatch):
    app = _edit_mode(make_app)

    def broken(width: int, height: int) -> None:
        raise ValueError("bug: operands could not be broadcast")

    monkeypatch.setattr(app.session.editor, "resize", broken)
    with pytest.raises(ValueError, match="bug"):
        app.mode.resize("60x30")
    assert app.toast is None or "bug" not in app.toast[0]


def test_an_internal_value_error_while_rebuilding_is_not_a_notice(make_app, monkeypatch):
    app = make_app(mode=1)

    def broken(*args, **kwargs):
        raise ValueError("bug: too many values to unpack")

    monkeypatch.setattr(app.mode.controller, "_new_playback", broken)
    with pytest.raises(ValueError, match="bug"):
        app.mode.controller.rebuild()


def _broken_play(app, monkeypatch) -> None:
    def broken(action: str, *args: object) -> None:
        raise ValueError("operands could not be broadcast")

    monkeypatch.setattr(app.mode.controller, "handle", broken)


def test_a_bug_in_a_key_action_is_shown_as_a_bug_and_the_window_plays_on(make_app, monkeypatch):
    app = make_app(mode=1)
    _broken_play(app, monkeypatch)
    app.handle(key(pygame.K_SPACE))
    assert app.toast is not None and app.toast[1]
    assert app.toast[0] == ("internal error (a bug in Intercept): ValueError: operands could "
                            "not be broadcast — run with --debug for the traceback")
    assert app.running
    app.frame(16)  # and the next frame draws as usual


def test_with_debug_a_bug_in_a_key_action_escapes_with_its_traceback(make_app, monkeypatch):
    app = make_app(mode=1)
    app.bug_tracebacks = True
    _broken_play(app, monkeypatch)
    with pytest.raises(ValueError, match="broadcast"):
        app.handle(key(pygame.K_SPACE))


def test_a_user_error_through_a_key_keeps_its_own_message(make_app, monkeypatch):
    app = make_app(mode=1)

    def refused(action: str, *args: object) -> None:
        raise InterceptError("no planner named 'astra'")

    monkeypatch.setattr(app.mode.controller, "handle", refused)
    app.handle(key(pygame.K_SPACE))
    assert app.toast is not None and app.toast[:2] == ("no planner named 'astra'", True)


def _broken_tick(seconds: float) -> bool:
    raise ValueError("operands could not be broadcast")


def test_a_bug_in_a_frames_tick_is_told_once_and_the_window_plays_on(make_app, monkeypatch):
    app = make_app(mode=1)
    monkeypatch.setattr(app.mode.controller, "tick", _broken_tick)
    notices = []
    monkeypatch.setattr(app, "notify", lambda text, error=False: notices.append((text, error)))
    app.run(frames=5)  # five frames, each tick raising
    assert notices == [("internal error (a bug in Intercept): ValueError: operands could "
                        "not be broadcast — run with --debug for the traceback", True)]
    assert app.running
    monkeypatch.undo()
    app.handle(key(pygame.K_n))  # and the window still plays: one move
    assert app.mode.episode.moves == 1


def test_a_bug_in_a_lessons_tick_is_told_once_too(monkeypatch):
    pygame.display.init()
    screen = pygame.display.set_mode((1280, 800))
    lesson = load_lesson(Path(__file__).resolve().parents[2] / "lessons" / "01-astar.md")
    app = App(Session(builtin_scenario()), screen, clock=FakeClock(), lesson=LessonRun(lesson))
    monkeypatch.setattr(app.mode.pace, "tick", _broken_tick)
    notices = []
    monkeypatch.setattr(app, "notify", lambda text, error=False: notices.append((text, error)))
    app.run(frames=5)
    assert len(notices) == 1 and notices[0][1] and "ValueError" in notices[0][0]
    assert app.running


def test_with_debug_a_bug_in_a_frames_tick_escapes_with_its_traceback(make_app, monkeypatch):
    app = make_app(mode=1)
    app.bug_tracebacks = True
    monkeypatch.setattr(app.mode.controller, "tick", _broken_tick)
    with pytest.raises(ValueError, match="broadcast"):
        app.frame(16)
