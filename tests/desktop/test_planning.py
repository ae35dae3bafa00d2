"""Planning in the window: a long search never stops the window and Esc stops it, the planner
and every parameter are set live (restarting or going on from here), what the panel says of a
move, and restarting an episode that ended on its first move."""

import pygame

from planners.events import Emit
from planners.protocol import Planner, SearchSteps
from planners.registry import planner_names
from tests.conftest import long_search
from tests.desktop.helpers import key, type_text


def panel_text(app) -> list[str]:
    return [text for text, _ in app.mode.panel()]


def test_a_long_search_keeps_the_window_drawing_and_esc_stops_it(make_app, monkeypatch):
    app = make_app(long_search(monkeypatch))
    watch = app.mode
    app.handle(key(pygame.K_n))
    for _ in range(100):  # frames go on while the worker searches two million cells
        app.run(frames=1)
        if watch.playback.overlay.expanded:
            break
    assert watch.episode.pending is not None and watch.episode.moves == 0
    assert any(line.startswith("searching: ") for line in panel_text(app))
    assert "Speed: 500 events/s (finishing this move)" in panel_text(app)
    assert watch.playback.overlay.expanded  # its events are drawn as they come
    app.handle(key(pygame.K_ESCAPE))
    assert watch.episode.pending is None and not watch.playback.busy
    assert not any(line.startswith("searching: ") for line in panel_text(app))
    assert "Search stopped" in app.toast[0]


class FailsAtOnce(Planner):
    name = "fails-at-once"

    def plan(self, robot, target, emit: Emit) -> SearchSteps:
        raise RuntimeError("no plan")
        yield


def test_r_restarts_an_episode_that_ended_on_its_first_move(make_app):
    app = make_app(make_planner=lambda name, **params: FailsAtOnce())
    watch = app.mode
    app.handle(key(pygame.K_n))
    watch.playback.wait()
    assert watch.episode.finished and watch.episode.moves == 0
    app.handle(key(pygame.K_r))
    assert not watch.episode.finished and watch.episode.moves == 0
    app.frame(16)


def _edit_planner(app, text: str, mod: int = 0) -> None:
    app.handle(key(pygame.K_e))
    assert app.prompting is not None
    app.prompting.text = ""
    type_text(app, text)
    app.handle(key(pygame.K_RETURN, mod))


def test_the_planner_editor_lists_every_planner_and_sets_any_parameter(make_app):
    app = make_app()
    watch = app.mode
    app.handle(key(pygame.K_e))
    listed = [line.split()[0] for line in app.prompting.choices]
    assert listed == planner_names()  # the registry's list, the oracle and plug-ins included
    app.handle(key(pygame.K_ESCAPE))
    _edit_planner(app, "limited-astar n=50 goal_test=target-cell")
    assert watch.episode.planner.parameters()["n"] == 50
    assert watch.episode.planner.parameters()["goal_test"] == "target-cell"
    _edit_planner(app, "astar epsilon=2.5")
    assert watch.episode.planner.name == "astar" and watch.episode.planner.epsilon == 2.5
    app.handle(key(pygame.K_e))  # limited-astar keeps what was set for it
    assert ("limited-astar n=50 open_limit_counts=heap-entries goal_test=target-cell "
            "ties=deeper-first") in app.prompting.choices


def test_a_bad_parameter_is_reported_and_changes_nothing(make_app):
    app = make_app()
    watch = app.mode
    _edit_planner(app, "limited-astar n=many")
    assert app.toast is not None and app.toast[1] and "must be int" in app.toast[0]
    assert watch.episode.planner.parameters()["n"] == 300


def test_enter_restarts_and_shift_enter_goes_on_from_the_current_cells(make_app):
    app = make_app()
    watch = app.mode
    for _ in range(3):
        app.handle(key(pygame.K_n))
    robot, target = watch.episode.robot, watch.episode.target
    _edit_planner(app, "astar", pygame.KMOD_LSHIFT)
    assert watch.episode.planner.name == "astar"
    assert (watch.episode.robot, watch.episode.target) == (robot, target)
    _edit_planner(app, "greedy")
    assert watch.episode.robot == app.session.world().robot


def test_a_move_that_follows_its_path_says_whose_search_is_drawn(make_app):
    """Defect 4: the panel said "This move: 0 expansions" beside EXPANDED 142."""
    app = make_app()
    watch = app.mode
    app.handle(key(pygame.K_n))
    searched = watch.episode.rounds[0]
    assert searched.expansions > 0
    app.handle(key(pygame.K_n))
    assert watch.episode.rounds[1].expansions == 0  # limited-astar follows its planned path
    lines = panel_text(app)
    assert any(line.startswith("Last move: 0 states searched") for line in lines)
    assert f"  drawn: move 1's search, {searched.expansions} states searched" in lines


PLUG_IN = """
from planners.protocol import Planner, immediate


class Tunable(Planner):
    name = "tunable"

    def __init__(self, n: int = 5, label=None) -> None:
        super().__init__()
        self.n, self.label = n, label

    def plan(self, robot, target, emit):
        return (yield from immediate(robot))
"""


def test_a_plug_in_parameter_defaulting_to_none_survives_the_editor(make_app, tmp_path):
    path = tmp_path / "tunable.py"
    path.write_text(PLUG_IN, encoding="utf-8")
    app = make_app()
    _edit_planner(app, f"{path}:Tunable n=7 label=None")  # None untouched: not text to convert
    planner = app.mode.episode.planner  # a plug-in: a proxy to its worker process (issue 13)
    assert planner.name == "tunable" and planner.parameters() == {"n": 7, "label": None}
