"""Watching on the desktop as in the terminal: a search being planned paused and played on,
K going on after a key changed the planner, and a race afresh against a planner chosen in
Watch."""

import pygame

from game.desktop.modes.race import RaceMode
from tests.conftest import long_search
from tests.desktop.helpers import key


def test_space_pauses_a_search_being_planned_and_plays_on(make_app, monkeypatch):
    app = make_app(long_search(monkeypatch))
    watch = app.mode
    app.handle(key(pygame.K_n))
    for _ in range(100):
        app.run(frames=1)
        if watch.playback.overlay.expanded:
            break
    app.handle(key(pygame.K_SPACE))
    assert not watch.playing
    search = watch.playback.stepper.search
    shown = search.shown_expansions
    app.run(frames=10)
    assert search.shown_expansions == shown  # nothing more drawn: the worker waits
    assert "Speed: 500 events/s (paused)" in [text for text, _ in watch.panel()]
    assert watch.episode.pending is not None and watch.episode.moves == 0
    app.handle(key(pygame.K_SPACE))
    assert watch.playing
    for _ in range(100):
        app.run(frames=1)
        if search.shown_expansions > shown:
            break
    assert search.shown_expansions > shown
    app.handle(key(pygame.K_ESCAPE))


def test_after_a_key_changed_n_k_goes_on_from_where_the_chase_stood(make_app):
    app = make_app()
    watch = app.mode
    app.handle(key(pygame.K_n))
    app.handle(key(pygame.K_n))
    cells = (watch.episode.robot, watch.episode.target)
    app.handle(key(pygame.K_RIGHTBRACKET))
    assert watch.episode.moves == 0 and watch.episode.robot == app.session.world().robot
    app.handle(key(pygame.K_k))
    assert (watch.episode.robot, watch.episode.target) == cells
    assert watch.episode.planner.parameters()["n"] == 375


def test_a_planner_chosen_in_watch_during_a_race_starts_the_race_afresh(make_app):
    app = make_app(mode=3)
    racing = app.mode
    assert isinstance(racing, RaceMode)
    app.handle(key(pygame.K_d))
    assert racing.episode.moves == 1
    app.handle(key(pygame.K_F2))
    app.handle(key(pygame.K_PERIOD, unicode="."))
    app.handle(key(pygame.K_F4))
    assert app.mode is racing and app.session.planner_name == "lrta"
    assert racing.episode.moves == 0 and racing.episode.robot == app.session.world().robot
