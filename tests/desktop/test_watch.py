"""Watch mode: stepping, playing, rewinding, switching planners, and planners that fail."""

import numpy as np
import pygame

from game.desktop.modes.watch import WatchMode
from planners.events import Emit
from planners.maps.grid import Grid
from planners.maps.scenario import Scenario
from planners.maps.world import World
from planners.protocol import Planner, SearchSteps, immediate
from tests.desktop.helpers import key


def _watch(make_app, **options):
    app = make_app(mode=1, **options)
    assert isinstance(app.mode, WatchMode)
    return app, app.mode


def test_right_shows_one_event_and_n_plays_one_move(make_app):
    app, watch = _watch(make_app)
    app.handle(key(pygame.K_RIGHT))
    app.handle(key(pygame.K_RIGHT))
    overlay = watch.playback.overlay
    assert overlay.goal == watch.episode.target  # SearchStarted, then the start node opened
    assert len(overlay.open) == 1 and watch.episode.moves == 0
    app.handle(key(pygame.K_n))
    assert watch.episode.moves == 1
    assert overlay.path and overlay.frontier is not None
    app.handle(key(pygame.K_RIGHT, pygame.KMOD_LSHIFT))
    assert watch.episode.moves == 2


def test_left_rewinds_a_move_exactly(make_app):
    app, watch = _watch(make_app)
    for _ in range(3):
        app.handle(key(pygame.K_n))
    robot_after_2 = watch.episode.rounds[1].robot_after
    app.handle(key(pygame.K_LEFT))
    assert watch.episode.moves == 2 and watch.episode.robot == robot_after_2
    app.handle(key(pygame.K_n))
    assert watch.episode.moves == 3


def test_space_plays_frames_until_paused_and_speed_changes(make_app):
    app, watch = _watch(make_app)
    app.handle(key(pygame.K_SPACE))  # 500 events a second: 1200 in 150 frames of 16 ms
    app.run(frames=150)
    moves = watch.episode.moves
    assert watch.playing and moves > 0
    app.handle(key(pygame.K_SPACE))
    app.run(frames=10)
    assert watch.episode.moves == moves
    app.handle(key(pygame.K_UP))
    assert watch.playback.speed_label == "1000 events/s"
    assert any(text.startswith("Speed: 1000 events/s") for text, _ in watch.panel())


def test_restart_goes_back_to_the_start(make_app):
    app, watch = _watch(make_app)
    app.handle(key(pygame.K_n))
    app.handle(key(pygame.K_r))
    assert watch.episode.moves == 0
    assert watch.episode.robot == app.session.world().robot


def test_switching_planner_and_n_rebuilds_the_episode(make_app):
    app, watch = _watch(make_app)
    app.handle(key(pygame.K_n))
    app.handle(key(pygame.K_RIGHTBRACKET))
    assert watch.episode.planner.parameters()["n"] == 375
    assert watch.episode.moves == 0
    for _ in range(len(app.session.choices())):
        app.handle(key(pygame.K_p))
        if app.session.planner_name == "rtaa":
            break
    assert watch.episode.planner.name == "rtaa"
    for _ in range(4):
        app.handle(key(pygame.K_n))
    assert watch.playback.overlay.learned  # the heat map has something to show
    app.frame(16)


def test_values_under_the_mouse_are_shown(make_app):
    app, watch = _watch(make_app)
    app.handle(key(pygame.K_n))
    cell = next(iter(watch.playback.overlay.expanded))
    app.handle(pygame.event.Event(pygame.MOUSEMOTION, pos=app.view.cell_centre(cell), rel=(0, 0),
                                  buttons=(0, 0, 0)))
    _, lines = app.hover(watch.episode.world.grid)
    assert any(text.strip().startswith("g ") for text, _ in lines)


class Raising(Planner):
    name = "raising"

    def plan(self, robot, target, emit: Emit) -> SearchSteps:
        raise RuntimeError("boom")
        yield


class WallWalker(Planner):
    name = "wall-walker"

    def plan(self, robot, target, emit: Emit) -> SearchSteps:
        return (yield from immediate((robot[0] + 5, robot[1])))


def test_a_planner_that_raises_ends_the_episode_with_the_reason(make_app):
    app, watch = _watch(make_app, make_planner=lambda name, **params: Raising())
    app.handle(key(pygame.K_n))
    assert watch.episode.ending is not None and "boom" in watch.episode.ending.reason
    assert app.toast is not None and "boom" in app.toast[0]
    app.handle(key(pygame.K_n))  # still usable
    app.frame(16)


def test_an_illegal_move_ends_the_episode(make_app):
    app, watch = _watch(make_app, make_planner=lambda name, **params: WallWalker())
    app.handle(key(pygame.K_n))
    assert "illegal robot move" in watch.episode.ending.reason


def test_a_built_in_planner_is_not_stopped_by_the_front_ends_time_limit(make_app):
    """The limit protects against plug-ins; a built-in the user chose finishes its move
    (the progress line and Esc are there for a long one)."""
    app, watch = _watch(make_app, time_limit=0.0)
    assert watch.episode.time_limit is None
    app.handle(key(pygame.K_n))
    assert watch.episode.ending is None and watch.episode.moves == 1


def test_the_panel_says_when_open_became_full(make_app):
    from pathlib import Path

    from planners.maps.scenario import load_scenario

    scenario = load_scenario(Path(__file__).parents[2] / "maps" / "node-limit.toml")
    app, watch = _watch(make_app, scenario=scenario)
    app.handle(key(pygame.K_RIGHT))
    assert not any(text.startswith("OPEN full") for text, _ in watch.panel())
    while watch.playback.overlay.full_after is None:
        app.handle(key(pygame.K_RIGHT))
    assert ("OPEN full after 1 expansion", "text") in watch.panel()
    app.frame(16)


def test_the_planner_prompt_is_laid_out_inside_the_map_area(make_app, monkeypatch):
    """E lists every planner with its parameters: long lines are wrapped or cut, so no text
    runs over the panel's legend or past the window's edge."""
    app, watch = _watch(make_app)
    app.handle(key(pygame.K_e))
    assert app.prompting is not None
    app.prompting.text += " " + "x" * 300  # a long word typed in, too
    drawn = []
    real_draw = app.text.draw

    def recording_draw(surface, text, colour, x, y):
        drawn.append((text, x, y, app.text.width(text)))
        return real_draw(surface, text, colour, x, y)

    monkeypatch.setattr(app.text, "draw", recording_draw)
    app.frame(16)
    from game.desktop.dialogs import PROMPT_PADDING

    prompt_rows = [row for row in drawn  # the status bar below also starts at the left
                   if row[1] == PROMPT_PADDING and row[2] < app.status_rect.top]
    assert any(text.startswith("Planner (") for text, *_ in prompt_rows)
    assert any(text.endswith("x_") for text, *_ in prompt_rows)  # the input line, at the end
    assert len(prompt_rows) > len(app.prompting.choices) + 2  # label and input wrapped
    for text, x, y, width in prompt_rows:
        assert x + width <= app.map_rect.width and y >= 0, text


def _legend_drawn(app, monkeypatch) -> list[str]:
    """The legend's lines as the panel drew them in one frame, top first."""
    drawn: list[tuple[int, int, str]] = []
    real_draw = app.text.draw

    def recording_draw(surface, text, colour, x, y):
        drawn.append((x, y, text))
        return real_draw(surface, text, colour, x, y)

    monkeypatch.setattr(app.text, "draw", recording_draw)
    app.frame(16)
    monkeypatch.setattr(app.text, "draw", real_draw)
    top = next(y for x, y, text in drawn if text == "Legend")
    return [text for x, y, text in sorted(drawn, key=lambda d: d[1])
            if y > top and x > app.panel_rect.left and y < app.status_rect.top]


def test_the_legend_lists_what_the_planner_draws_with_the_papers_sets_first(make_app,
                                                                            monkeypatch):
    app, watch = _watch(make_app)  # limited-astar on the built-in arena
    before = _legend_drawn(app, monkeypatch)
    assert [line.split(" (")[0] for line in before] == [
        "robot", "target", "robot trail", "target trail", "obstacle", "free"]
    app.handle(key(pygame.K_n))
    after = [line.split(" (")[0] for line in _legend_drawn(app, monkeypatch)]
    assert after[:5] == ["OPEN", "EXPANDED", "x: expanded, when zoomed in", "chosen frontier node",
                         "planned path"]
    assert not any("interceptor" in line or "de-sized" in line or "learned h" in line
                   or "race" in line for line in after)
    app.session.choose(planner="rtaa")
    watch.rebuild()
    app.handle(key(pygame.K_n))
    assert any(line.startswith("learned h") for line in _legend_drawn(app, monkeypatch))


def _stay(envmap, robotpos, targetpos):
    return robotpos  # a course-style robotplanner: no search events, it only answers


def test_a_planner_that_reports_no_search_says_so(make_app):
    from planners.from_course import course_function_planner

    course = course_function_planner(_stay, "stay")
    app, watch = _watch(make_app, make_planner=lambda name, **params: course())
    assert not any("reports no search" in text for text, _ in watch.panel())  # nothing yet
    app.handle(key(pygame.K_n))
    assert watch.episode.moves == 1
    lines = [text for text, _ in watch.panel()]
    assert "Cells drawn: OPEN 0   EXPANDED 0   OUTER 0" in lines
    assert "  (this planner reports no search)" in lines


def test_the_panel_says_what_each_count_counts(make_app):
    app, watch = _watch(make_app)
    app.handle(key(pygame.K_n))
    lines = [text for text, _ in watch.panel()]
    last = watch.playback.stepper.last_round
    sizes = watch.playback.overlay.sizes()
    assert any(line.startswith(f"Last move: {last.expansions} states searched, ")
               for line in lines)
    assert (f"Cells drawn: OPEN {sizes['open']}   EXPANDED {sizes['expanded']}   "
            f"OUTER {sizes['outer']}") in lines
    assert not any("reports no search" in line for line in lines)


def test_zoomed_out_the_legend_explains_the_wall_shades(make_app, monkeypatch):
    """Below a pixel a cell, walls are drawn by their block's share; the legend says so under
    the obstacles, and not once the view is back above a pixel a cell."""
    grid = Grid(np.random.default_rng(0).random((2000, 1500)) < 0.2)
    free = np.argwhere(~grid.blocked)
    app = make_app(Scenario(world=World(grid, tuple(free[0]), tuple(free[-1]))))
    app.frame(16)
    assert app.view.zoom < 1
    lines = [line.split(" (")[0] for line in _legend_drawn(app, monkeypatch)]
    assert lines[lines.index("obstacle") + 1] == "zoomed out: shade = share of walls"
    while app.view.zoom < 1:
        app.handle(key(pygame.K_EQUALS))
        app.frame(16)
    lines = [line.split(" (")[0] for line in _legend_drawn(app, monkeypatch)]
    assert "zoomed out: shade = share of walls" not in lines
