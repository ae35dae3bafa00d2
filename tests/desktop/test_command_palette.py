"""The desktop's command palette (Ctrl+P), by key presses: typing finds the current mode's
actions by what they do, each named with its keys as typed on the desktop; Enter runs the one
selected as its key would, Esc closes without running anything."""

from __future__ import annotations

import pygame
import pytest

from game.desktop.app import App
from tests.desktop.helpers import key, paused_lesson_window, type_text


def _open(app: App) -> list[str]:
    app.handle(key(pygame.K_p, pygame.KMOD_LCTRL))
    assert app.commands is not None
    app.frame(16)  # drawn over the window
    return [entry.title for entry in app.commands.matches]


def test_typing_finds_an_action_and_enter_runs_it_as_its_key_does(make_app):
    app = make_app(mode=1)
    _open(app)
    type_text(app, "next planner")
    assert [entry.title for entry in app.commands.matches] == ["next planner (P or .)"]
    app.handle(key(pygame.K_RETURN))
    assert app.commands is None
    assert app.session.planner_name == "lrta"  # the registry's order, after limited-astar
    assert app.mode.episode.planner.name == "lrta"


def test_up_and_down_choose_among_the_matches(make_app):
    app = make_app(mode=0)
    _open(app)
    type_text(app, "brush")
    assert [entry.title for entry in app.commands.matches] == ["bigger brush (])",
                                                                "smaller brush ([)"]
    app.handle(key(pygame.K_RETURN))  # the first is selected
    assert app.mode.controller.brush_size == 2
    _open(app)
    type_text(app, "brush")
    app.handle(key(pygame.K_DOWN))
    app.handle(key(pygame.K_RETURN))
    assert app.mode.controller.brush_size == 1
    _open(app)
    type_text(app, "BRUSHX")  # any case; Backspace takes the last letter back
    app.handle(key(pygame.K_BACKSPACE))
    app.handle(key(pygame.K_DOWN))
    app.handle(key(pygame.K_DOWN))  # past the last: the first again
    app.handle(key(pygame.K_RETURN))
    assert app.mode.controller.brush_size == 2


def test_the_windows_own_actions_run_from_it_too(make_app):
    app = make_app()
    zoom = app.view.zoom
    _open(app)
    type_text(app, "zoom in")
    app.handle(key(pygame.K_RETURN))
    assert app.view.zoom > zoom


def test_esc_closes_it_without_running_anything(make_app):
    app = make_app(mode=1)
    _open(app)
    type_text(app, "quit")
    app.handle(key(pygame.K_ESCAPE))
    assert app.commands is None and app.running
    assert app.mode.episode.moves == 0
    app.handle(key(pygame.K_m))  # keys are the mode's again
    assert app.mode.episode.moves == 1


def test_the_mode_waits_while_it_is_open(make_app):
    app = make_app(mode=1)
    app.handle(key(pygame.K_SPACE))  # play
    _open(app)
    version = app.mode.scene().version
    for _ in range(30):
        app.frame(16)
    assert app.mode.scene().version == version
    app.handle(key(pygame.K_ESCAPE))
    app.frame(16)
    assert app.mode.scene().version != version  # the search plays on once it is closed


def test_only_the_current_modes_actions_are_listed_with_their_keys_as_typed(make_app):
    app = make_app(mode=1)
    watch = _open(app)
    assert "one whole move (the rest of its search shown at once) (Shift+Right, M or N)" in watch
    assert "pan the map (Ctrl+Left)" in watch and "save a GIF of the episode (trails) (F6)" in watch
    assert not any(title.startswith(("undo", "stay put", "command palette")) for title in watch)
    app.handle(key(pygame.K_ESCAPE))
    app.handle(key(pygame.K_F1))
    edit = _open(app)
    assert "redo (Ctrl+Shift+Z, Ctrl+Y)" in edit and "undo (Ctrl+Z)" in edit
    assert not any(title.startswith(("next planner", "save a GIF", "play / pause"))
                   for title in edit)
    app.handle(key(pygame.K_ESCAPE))
    app.handle(key(pygame.K_F3))
    evade = _open(app)
    assert "stay put for one move (Space)" in evade
    assert not any(title.startswith(("undo", "next planner")) for title in evade)
    type_text(app, "no such action")
    assert app.commands.matches == []
    app.handle(key(pygame.K_RETURN))  # nothing to run: it stays open
    assert app.commands is not None
    app.frame(16)


@pytest.mark.usefixtures("compiled_kernels")
def test_a_lesson_window_lists_the_lessons_keys_and_runs_them():
    app, run = paused_lesson_window()
    moves = run.episode.moves
    titles = _open(app)
    assert "next step (or skip the run) (PageDown or Right)" in titles
    assert not any(title.startswith(("Edit mode", "next mode")) for title in titles)
    type_text(app, "whole move")
    app.handle(key(pygame.K_RETURN))
    assert run.episode.moves == moves + 1
