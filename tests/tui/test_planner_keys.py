"""The planner and its node limit n changed from the keyboard (`.` `,` `}` `{`, the desktop's
keys too): the settings panel and the stats panel show the new choice, and the next episode
plays it."""

from __future__ import annotations

from textual.pilot import Pilot
from textual.widgets import Input, Select
from tui_helpers import messages, play, until, widget_text

from tui.app import InterceptApp
from tui.panels import StatsPanel


def _picker(app: InterceptApp) -> str:
    return str(app.query_one("#planner", Select).value)


def _n_box(app: InterceptApp) -> str:
    return app.query_one("#param-n", Input).value


def test_full_stop_and_comma_choose_the_next_and_previous_planner(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        assert app.session.planner_name == "limited-astar"
        await pilot.press("m")
        await pilot.press("full_stop")
        assert app.session.planner_name == "lrta"  # the registry's order, after limited-astar
        assert app.episode.planner.name == "lrta" and app.episode.moves == 0
        await until(pilot, lambda: _picker(app) == "lrta")
        assert "Planner: lrta" in widget_text(app.query_one(StatsPanel))
        await pilot.press("m")
        assert app.episode.moves == 1
        assert app.playback.overlay.learned  # lrta's own search was played
        await pilot.press("comma", "comma")
        assert app.session.planner_name == "interceptor"
        await until(pilot, lambda: _picker(app) == "interceptor")

    play(app, script)


def test_braces_change_n_in_the_panel_and_the_next_episode(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("right_curly_bracket")
        assert app.episode.planner.parameters()["n"] == 375  # 300 * 1.25
        await until(pilot, lambda: _n_box(app) == "375")
        assert "n = 375" in widget_text(app.query_one(StatsPanel))
        await pilot.press("left_curly_bracket", "left_curly_bracket")
        assert app.episode.planner.parameters()["n"] == 240  # 375 / 1.25 / 1.25
        assert app.session.scenario.planner_params == {"n": 240}
        await until(pilot, lambda: _n_box(app) == "240")

    play(app, script)


def test_a_change_of_planner_by_key_mid_chase_can_go_on_with_k(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("m", "m")
        cells = (app.episode.robot, app.episode.target)
        await pilot.press("right_curly_bracket")
        assert app.episode.moves == 0 and app.episode.robot == app.session.world().robot
        await pilot.press("k")
        assert (app.episode.robot, app.episode.target) == cells
        assert app.episode.planner.parameters()["n"] == 375

    play(app, script)


def test_a_planner_without_n_says_so_and_keeps_its_episode(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("comma", "comma")  # limited-astar -> interceptor -> greedy
        name = app.session.planner_name
        assert name == "greedy"
        await pilot.press("m")
        await pilot.press("right_curly_bracket")
        assert messages(app)[-1] == "greedy has no node limit n"
        assert app.episode.moves == 1 and app.session.planner_name == name

    play(app, script)


def test_planner_keys_do_nothing_in_edit_mode(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e")
        edit = app.control
        density = edit.density
        await pilot.press("full_stop")  # in edit, `.` is "more random obstacles"
        assert app.session.planner_name == "limited-astar"
        assert edit.density > density

    play(app, script)


def test_o_chooses_the_next_target_policy_for_the_next_episode(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        assert app.session.target_policy == "minimax"
        await pilot.press("m", "o")
        assert app.session.target_policy == "random"
        assert app.episode.moves == 0
        await until(pilot, lambda: app.query_one("#policy", Select).value == "random")
        await pilot.press("o")
        assert app.session.target_policy == "stationary"
        await until(pilot, lambda: app.query_one("#policy", Select).value == "stationary")
        assert "Target: stationary" in widget_text(app.query_one(StatsPanel))
        target = app.episode.target
        await pilot.press("m", "m")
        assert app.episode.target == target  # a stationary target stays put

    play(app, script)


def test_i_or_n_shows_the_planners_explanation_and_it_follows_the_keys(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        pane = app.query_one("#narration")
        assert not pane.display
        await pilot.press("i")
        assert pane.display
        text = app.query_one("#narration-text")
        assert "# limited-astar" in text.source and "## Reading the picture" in text.source
        await pilot.press("full_stop")
        await until(pilot, lambda: "# lrta" in text.source)
        await pilot.press("n")
        assert not pane.display

    play(app, script)


def test_the_command_palette_offers_a_modes_actions_with_their_keys_as_typed(
        app: InterceptApp) -> None:
    from tui.palette_commands import InterceptCommands

    async def offered() -> list[str]:
        provider = InterceptCommands(app.screen)
        return [str(hit.text) async for hit in provider.discover()]

    async def script(pilot: Pilot) -> None:
        assert "next planner (.)" in await offered()
        assert "bigger brush (])" not in await offered()
        await pilot.press("ctrl+p")
        await pilot.press(*"next planner (.)")
        await pilot.pause(0.5)
        await pilot.press("enter")
        await until(pilot, lambda: app.session.planner_name == "lrta")
        await pilot.press("e")
        assert "bigger brush (])" in await offered()
        assert "next planner (.)" not in await offered()

    play(app, script)
