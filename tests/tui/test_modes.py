"""Race and evade in the terminal app, driven by keys: moves, scores, the race's comparison."""

from __future__ import annotations

import json
from pathlib import Path

from textual.pilot import Pilot
from tui_helpers import (
    frozen_app,
    grid_position,
    messages,
    play,
    small_scenario,
    until,
    widget_text,
)

from game.engine import race
from planners.astar import AStar
from tui.app import InterceptApp
from tui.grid_view import GridView
from tui.render import ROUTE, paint_colour, palette_for

CORRIDOR = """
.....
.....
.....
"""


def test_race_moves_the_robot_and_compares_with_the_planner_afterwards(monkeypatch) -> None:
    monkeypatch.setattr(race, "planner_names", lambda: ["astar"])  # no oracle: left out quietly
    app = frozen_app(small_scenario(CORRIDOR, (0, 1), (4, 1)))

    async def script(pilot: Pilot) -> None:
        await pilot.press("c")
        assert app.mode == "race" and app.episode.planner.name == "you"
        await pilot.press("4")  # into the map's edge
        assert app.episode.moves == 0 and "That way is blocked" in messages(app)
        await pilot.press("6")
        assert app.episode.robot == (1, 1)
        await pilot.press("5")  # stays
        assert app.episode.robot == (1, 1) and app.episode.moves == 2
        await pilot.press("space")  # nothing to play in a race: the robot is yours
        assert not app.control.playing
        while not app.episode.finished:
            await pilot.press("right")
        await until(pilot, lambda: app.control.comparison is None)
        assert app.episode.ending.caught
        assert [r.label for r in app.control.results] == [app.session.planner_name]
        text = widget_text(app.query_one("#stats"))
        assert "you" in text and f"{app.episode.moves} moves" in text
        # The planner's route is drawn in the palette's route colour.
        route = app.control.results[0].trail
        view = app.query_one(GridView)
        x, y = grid_position(app, route[1])
        colour = paint_colour(palette_for(app.current_theme.dark), ROUTE)
        segment_colours = {seg.style.color.name for seg in view.render_line(y)}
        segment_colours |= {seg.style.bgcolor.name for seg in view.render_line(y)}
        assert colour in segment_colours
        await pilot.press("r")  # race again
        assert app.episode.moves == 0 and app.control.results == []

    play(app, script)


async def race_to_the_end(app: InterceptApp, pilot: Pilot) -> None:
    """Race mode, the robot run east until the episode ends, and the comparison runs done."""
    await pilot.press("c")
    while not app.episode.finished:
        await pilot.press("6")
    await until(pilot, lambda: app.control.comparison is None)
    await pilot.pause()


def test_race_shows_the_optimum_when_an_oracle_is_registered(monkeypatch) -> None:
    monkeypatch.setattr(race, "planner_names", lambda: ["astar", "oracle"])
    monkeypatch.setattr(race, "create_planner", lambda name: AStar())
    app = frozen_app(small_scenario(CORRIDOR, (0, 1), (4, 1)))

    async def script(pilot: Pilot) -> None:
        await race_to_the_end(app, pilot)
        assert [r.label for r in app.control.results][-1] == race.ORACLE_LABEL

    play(app, script)


def test_a_failing_oracle_is_reported_and_the_race_screen_stays(monkeypatch) -> None:
    def broken(name: str):
        raise RuntimeError("no optimum today")

    monkeypatch.setattr(race, "planner_names", lambda: ["astar", "oracle"])
    monkeypatch.setattr(race, "create_planner", broken)
    app = frozen_app(small_scenario(CORRIDOR, (0, 1), (4, 1)))

    async def script(pilot: Pilot) -> None:
        await race_to_the_end(app, pilot)
        assert [r.label for r in app.control.results] == [app.session.planner_name]
        assert any("no optimum today" in m for m in messages(app))

    play(app, script)


def test_evade_scores_the_moves_survived_and_keeps_the_best(tmp_path: Path) -> None:
    app = frozen_app(small_scenario(CORRIDOR, (0, 1), (4, 1), planner="astar"))

    async def script(pilot: Pilot) -> None:
        await pilot.press("v")
        await pilot.press("up")  # the target runs up, then waits (5) until caught
        assert app.episode.moves == 1
        await pilot.press("9")  # the target has no diagonal moves
        assert app.episode.moves == 1
        while not app.episode.finished:
            await pilot.press("5")
        score = app.episode.moves
        assert any(m.startswith(f"Caught after {score} moves: a new best!") for m in messages(app))
        stored = json.loads((tmp_path / "scores.json").read_text())
        assert list(stored.values()) == [score]
        text = widget_text(app.query_one("#stats"))
        assert f"Score (moves survived): {score}" in text
        await pilot.press("r")
        while not app.episode.finished:  # no better this time: the best stays
            await pilot.press("5")
        assert app.episode.moves <= score
        assert any(f"best on this map {score}" in m for m in messages(app))

    play(app, script)


def test_a_new_planner_during_a_race_races_on_and_keeps_the_watch_target(app) -> None:
    async def script(pilot: Pilot) -> None:
        app.query_one("#policy").value = "random"
        await pilot.pause()
        await pilot.press("c")
        await pilot.pause()
        assert app.query_one("#policy").value == "minimax"  # a race is against minimax
        app.query_one("#planner").value = "astar"
        await pilot.pause()
        assert app.mode == "race" and app.session.planner_name == "astar"
        await pilot.press("c")
        await pilot.pause()
        assert app.episode.policy.name == "random"

    play(app, script)
