"""The planner and its node limit n changed from the keyboard in Watch (P / Shift+P or `.` `,`,
`[` `]` or `{` `}`, the terminal's `.` `,` `{` `}` too): the panel drawn shows the new choice
and the next episode plays it."""

import pygame

from game.desktop.modes.watch import WatchMode
from tests.desktop.helpers import key


def _watch(make_app):
    app = make_app(mode=1)
    assert isinstance(app.mode, WatchMode)
    return app, app.mode


def _drawn(app) -> list[str]:
    app.frame(16)
    return [text for _top, _bottom, text in app.panel.drawn]


def test_full_stop_and_comma_choose_the_next_and_previous_planner(make_app):
    app, watch = _watch(make_app)
    app.handle(key(pygame.K_n))
    app.handle(key(pygame.K_PERIOD, unicode="."))
    assert app.session.planner_name == "lrta"  # the registry's order, after limited-astar
    assert watch.episode.planner.name == "lrta" and watch.episode.moves == 0
    assert "Planner: lrta" in _drawn(app)
    app.handle(key(pygame.K_n))
    assert watch.episode.moves == 1 and watch.playback.overlay.learned
    app.handle(key(pygame.K_COMMA, unicode=","))
    app.handle(key(pygame.K_p, pygame.KMOD_LSHIFT, unicode="P"))
    assert app.session.planner_name == "interceptor"
    assert "Planner: interceptor" in _drawn(app)


def test_shifted_brackets_change_n_as_the_terminals_braces_do(make_app):
    app, watch = _watch(make_app)
    app.handle(key(pygame.K_RIGHTBRACKET, pygame.KMOD_LSHIFT, unicode="}"))
    assert watch.episode.planner.parameters()["n"] == 375  # 300 * 1.25
    assert "  n = 375" in _drawn(app)
    app.handle(key(pygame.K_LEFTBRACKET, unicode="["))
    app.handle(key(pygame.K_LEFTBRACKET, pygame.KMOD_LSHIFT, unicode="{"))
    assert watch.episode.planner.parameters()["n"] == 240  # 375 / 1.25 / 1.25
    assert app.session.scenario.planner_params == {"n": 240}
    assert "  n = 240" in _drawn(app)


def test_a_planner_without_n_says_so_and_keeps_its_episode(make_app):
    app, watch = _watch(make_app)
    app.handle(key(pygame.K_COMMA, unicode=","))
    app.handle(key(pygame.K_COMMA, unicode=","))
    assert app.session.planner_name == "greedy"
    app.handle(key(pygame.K_n))
    app.handle(key(pygame.K_RIGHTBRACKET, unicode="]"))
    assert app.toast is not None and app.toast[0] == "greedy has no node limit n"
    assert watch.episode.moves == 1


def test_in_edit_the_same_keys_set_the_density_not_the_planner(make_app):
    app = make_app(mode=0)
    density = app.mode.controller.density
    app.handle(key(pygame.K_PERIOD, unicode="."))
    assert app.session.planner_name == "limited-astar"
    assert app.mode.controller.density > density


def test_o_chooses_the_next_target_policy_for_the_next_episode(make_app):
    app, watch = _watch(make_app)
    assert app.session.target_policy == "minimax"
    app.handle(key(pygame.K_n))
    app.handle(key(pygame.K_o, unicode="o"))
    app.handle(key(pygame.K_o, unicode="o"))
    assert app.session.target_policy == "stationary" and watch.episode.moves == 0
    assert "Target: stationary" in _drawn(app)
    target = watch.episode.target
    app.handle(key(pygame.K_n))
    app.handle(key(pygame.K_n))
    assert watch.episode.moves == 2 and watch.episode.target == target


def test_i_explains_the_planner_in_the_panel_and_follows_a_new_one(make_app):
    from game.desktop.narration import markdown_lines
    from game.desktop.panel import PADDING, wrap
    from game.engine.explanation import planner_explanation
    from game.engine.guard import planner_info

    app, _watch_mode = _watch(make_app)
    app.handle(key(pygame.K_n))  # a move played: the panel's figures take their full height
    assert "Reading the picture" not in _drawn(app)
    app.handle(key(pygame.K_i, unicode="i"))
    drawn = _drawn(app)
    assert "limited-astar" in drawn and "Reading the picture" in drawn
    # the terminal's narration pane shows this same text, as Markdown
    explained = planner_explanation(planner_info("limited-astar", app.session.limits))
    notes = [text for text, _style in markdown_lines(explained) if text]
    assert notes[-1].startswith("Before every move the robot searches")
    assert all(line in drawn for line in notes)
    parts = wrap(notes[-1], app.panel_rect.width - 2 * PADDING, app.text.width)
    assert drawn.count(notes[-1]) == len(parts)  # the last paragraph whole: no legend below
    app.handle(key(pygame.K_PERIOD, unicode="."))
    assert "lrta" in _drawn(app)
    app.handle(key(pygame.K_i, unicode="i"))
    assert "Reading the picture" not in _drawn(app)
