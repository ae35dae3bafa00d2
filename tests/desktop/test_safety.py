"""The desktop game with untrusted files and planners: a scenario's code runs only when the
user types yes, faulty plug-ins end their episode with a reason while the window keeps
drawing, a huge resize is refused, an unusable scores file is reported."""

from pathlib import Path

import pygame

from game.desktop.modes.edit import EditMode
from game.desktop.modes.watch import WatchMode
from game.engine.guard import Limits, planner_factory
from planners.maps.builtin import builtin_scenario
from tests.data.planners import faulty
from tests.desktop.helpers import key, type_text

FAULTY = Path(faulty.__file__)
CTRL = pygame.KMOD_LCTRL
SCENARIO = ('[map]\ninline = """\n......\n......\n"""\n[robot]\nstart = [0, 0]\n'
            '[target]\nstart = [5, 1]\n[planner]\nname = "{spec}"\n')


def _load(app, path: Path) -> None:
    app.handle(key(pygame.K_o, CTRL))
    app.prompting.text = ""
    type_text(app, str(path))
    app.handle(key(pygame.K_RETURN))


def test_a_scenario_naming_code_asks_and_runs_only_after_yes(make_app, tmp_path):
    app = make_app(mode=0)
    assert isinstance(app.mode, EditMode)
    path = tmp_path / "s.toml"
    path.write_text(SCENARIO.format(spec=f"{FAULTY}:Good"))
    _load(app, path)
    assert app.prompting is not None and str(FAULTY) in app.prompting.label
    type_text(app, "no")
    app.handle(key(pygame.K_RETURN))
    assert app.session.planner_name != f"{FAULTY}:Good"
    _load(app, path)
    type_text(app, "yes")
    app.handle(key(pygame.K_RETURN))
    assert app.session.planner_name == f"{FAULTY}:Good"


def test_a_faulty_plug_in_ends_its_episode_and_the_window_keeps_drawing(make_app):
    scenario = builtin_scenario().with_planner(f"{FAULTY}:Sleeps")
    app = make_app(scenario, mode=1, make_planner=planner_factory(Limits(seconds=0.5)))
    assert isinstance(app.mode, WatchMode)
    app.handle(key(pygame.K_SPACE))  # play: every frame returns while the worker sleeps
    frames = 0
    while not app.mode.episode.finished and frames < 2000:
        app.run(frames=1)
        frames += 1
    assert "too slow: no answer within 0.5 s" in app.mode.episode.ending.reason
    assert "--time-limit SECONDS raises the limit" in app.mode.episode.ending.reason
    assert frames > 3  # frames went on while the planner did not answer


def test_a_huge_resize_is_refused(make_app):
    app = make_app(mode=0)
    app.handle(key(pygame.K_r, CTRL))
    app.prompting.text = ""
    type_text(app, "100000x100000")
    app.handle(key(pygame.K_RETURN))
    assert app.session.editor.shape != (100000, 100000)
    assert app.toast is not None and app.toast[1] and "at most 25,000,000" in app.toast[0]


def test_an_unusable_scores_file_is_set_aside_and_reported(make_app, tmp_path):
    (tmp_path / "scores.json").write_text("[not json")
    app = make_app(mode=2)
    assert "kept as scores.json.bad-" in app.session.scores.notice
    assert any("kept as scores.json.bad-" in text for text, _ in app.mode.panel())
    assert list(tmp_path.glob("scores.json.bad-*"))
    app.frame(16)  # drawn without trouble
