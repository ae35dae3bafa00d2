"""Evade and Race driven by synthetic keys."""

import pygame

from game.desktop.modes.evade import EvadeMode
from game.desktop.modes.race import RaceMode
from game.engine import race
from planners.astar import AStar
from tests.desktop.helpers import key, small_scenario

CORRIDOR = """
.....
.....
.....
"""


def test_evade_steers_the_target_and_keeps_the_best_score(make_app):
    app = make_app(mode=2)
    evade = app.mode
    assert isinstance(evade, EvadeMode)
    start = evade.episode.target
    app.handle(key(pygame.K_UP))
    assert evade.episode.rounds[0].target_after == (start[0], start[1] + 1)
    app.handle(key(pygame.K_a))
    assert evade.episode.rounds[1].target_after == (start[0] - 1, start[1] + 1)
    app.handle(key(pygame.K_SPACE))
    assert evade.score == 3
    while not evade.episode.finished:  # standing still: the planner catches the target
        app.handle(key(pygame.K_SPACE))
    best = app.session.scores.best_for(app.session.score_key())
    assert best == evade.score
    assert "Caught" in app.toast[0]
    app.handle(key(pygame.K_r))
    assert evade.score == 0 and not evade.episode.finished


def test_evade_chases_with_the_planner_chosen_in_watch(make_app):
    app = make_app(mode=1)
    while app.session.planner_name != "greedy":
        app.handle(key(pygame.K_p))
    app.handle(key(pygame.K_F3))
    assert app.mode.episode.planner.name == "greedy"


def test_a_planner_that_cannot_be_built_is_reported_and_the_mode_kept(make_app, tmp_path):
    scenario = tmp_path / "bad.toml"
    scenario.write_text('[map]\ninline = """\n....\n....\n"""\n[robot]\nstart = [0, 0]\n'
                        '[target]\nstart = [3, 1]\n[planner]\nname = "limited-astar"\nn = "many"\n')
    app = make_app(mode=0)
    app.mode.load(str(scenario))  # the world loads; its planner cannot be built
    assert app.toast[1] and "'n'" in app.toast[0] and "keeping the current planner" in app.toast[0]
    assert app.session.world().grid.shape == (4, 2)
    app.handle(key(pygame.K_F3))
    assert app.mode.episode.planner.name == app.session.planner_name
    app.handle(key(pygame.K_UP))
    app.frame(16)


def test_race_moves_the_robot_ignores_walls_and_compares_afterwards(make_app, monkeypatch):
    monkeypatch.setattr(race, "planner_names", lambda: ["astar"])  # no oracle: skipped quietly
    app = make_app(small_scenario(CORRIDOR, (0, 1), (4, 1)), mode=3)
    racing = app.mode
    assert isinstance(racing, RaceMode)
    app.handle(key(pygame.K_a))  # into the edge: ignored
    assert racing.episode.moves == 0 and "blocked" in app.toast[0]
    app.handle(key(pygame.K_KP6))
    assert racing.episode.robot == (1, 1)
    app.handle(key(pygame.K_s))  # stay
    assert racing.episode.robot == (1, 1) and racing.episode.moves == 2
    while not racing.episode.finished:
        app.handle(key(pygame.K_d))
    assert racing.episode.ending.caught
    assert any("same scene..." in text for text, _ in racing.panel())  # in a worker thread
    racing.comparison.wait()
    app.frame(16)
    labels = [r.label for r in racing.results]
    assert labels == [app.session.planner_name]
    assert racing.results[0].caught and racing.scene().other_trail
    assert any("you:" in text for text, _ in racing.panel())
    app.frame(16)


def test_race_shows_the_optimum_when_an_oracle_is_registered(make_app, monkeypatch):
    monkeypatch.setattr(race, "planner_names", lambda: ["astar", "oracle"])
    monkeypatch.setattr(race, "create_planner", lambda name: AStar())
    app = make_app(small_scenario(CORRIDOR, (0, 1), (4, 1)), mode=3)
    while not app.mode.episode.finished:
        app.handle(key(pygame.K_d))
    app.mode.comparison.wait()
    app.frame(16)
    assert [r.label for r in app.mode.results][-1] == "optimum (oracle)"
