"""The terminal app driven like a user: keys and clicks in, app and engine state checked."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from textual.pilot import Pilot
from tui_helpers import error_messages, frozen_app, grid_position, play, until

from game.engine.speeds import SPEEDS, Speed
from planners.maps.builtin import builtin_scenario
from planners.maps.scenario import Scenario
from tui.app import InterceptApp
from tui.grid_view import GridView
from tui.keys import help_markdown
from tui.render import PAINTS
from tui.screens import ConfirmQuitScreen, HelpScreen, PathScreen


def test_move_key_plays_one_move(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        start = app.episode.robot
        await pilot.press("m")
        assert app.episode.moves == 1
        assert app.episode.robot != start
        assert app.playback.overlay.expanded  # the search was shown

    play(app, script)


def test_event_key_reveals_the_search_one_event_at_a_time(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("s", "s", "s")
        assert app.episode.moves == 0
        assert app.episode.pending is not None
        shown = app.playback.overlay
        assert len(shown.open) + len(shown.expanded) > 0

    play(app, script)


def test_back_restores_the_previous_move(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("m", "m")
        before = (app.episode.robot, app.episode.target, app.episode.moves)
        await pilot.press("m")
        assert app.episode.moves == 3
        await pilot.press("b")
        assert (app.episode.robot, app.episode.target, app.episode.moves) == before

    play(app, script)


def test_play_runs_on_the_timer_and_space_pauses(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        app.playback.speed = SPEEDS.index(Speed(10, "move")) - 1
        await pilot.press("right_square_bracket")  # one faster: 10 moves a second
        assert app.playback.speed_label == "10 moves/s"
        await pilot.press("space")
        assert app.control.playing
        await pilot.pause(0.3)
        await pilot.press("space")
        assert not app.control.playing
        assert app.episode.moves > 0

    play(app, script)


def test_clicking_in_edit_mode_draws_a_wall(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e")
        cell = (5, 2)
        assert not app.editor.blocked[cell]
        x, y = grid_position(app, cell)
        await pilot.click(GridView, offset=(x, y))
        # One character holds two cells; the click hits the upper one of the pair.
        hit = app.query_one(GridView).viewport.cell_at(x, y)
        assert app.editor.blocked[hit]
        assert app.session.world().grid.blocked[hit]  # what the next episode plays on
        assert app.editor.dirty

    play(app, script)


def test_cursor_and_space_toggle_a_wall_and_undo_removes_it(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e", "right", "right", "space")
        cell = (app.episode.world.robot[0] + 2, app.episode.world.robot[1])
        assert app.controllers["edit"].cursor == cell
        assert app.editor.blocked[cell]
        await pilot.press("u")
        assert not app.editor.blocked[cell]

    play(app, script)


def test_generators_and_placing_the_robot(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        before = app.editor.blocked.copy()
        await pilot.press("e", "z")
        assert not np.array_equal(app.editor.blocked, before)
        await pilot.press("x", "up", "up", "r")
        assert app.session.world().robot == (2, 4)

    play(app, script)


def test_evade_arrow_moves_the_target(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("v")
        assert app.mode == "evade"
        target = app.episode.target
        await pilot.press("right")
        assert app.episode.moves == 1
        assert app.episode.target == (target[0] + 1, target[1])

    play(app, script)


def test_bad_map_path_notifies_and_keeps_the_world(app: InterceptApp, tmp_path: Path) -> None:
    async def script(pilot: Pilot) -> None:
        world = app.episode.world
        await pilot.press("e", "ctrl+o")
        assert isinstance(app.screen, PathScreen)
        app.screen.query_one("Input").value = str(tmp_path / "missing.txt")
        await pilot.press("enter")
        await pilot.pause()
        assert any("missing.txt" in m for m in error_messages(app))
        assert app.episode.world == world
        assert np.array_equal(app.editor.blocked, world.grid.blocked)

    play(app, script)


def test_save_then_load_round_trips_the_map(app: InterceptApp, tmp_path: Path) -> None:
    path = tmp_path / "edited.txt"
    async def script(pilot: Pilot) -> None:
        await pilot.press("e", "right", "space")
        edited = app.editor.blocked.copy()
        app.controllers["edit"].save(str(path))
        assert not app.editor.dirty
        await pilot.press("x")
        app.controllers["edit"].load(str(path))
        await pilot.pause()
        assert np.array_equal(app.editor.blocked, edited)

    play(app, script)


def test_quit_with_unsaved_edits_asks_first(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e", "right", "space", "q")
        assert isinstance(app.screen, ConfirmQuitScreen)
        await pilot.press("n")
        assert not isinstance(app.screen, ConfirmQuitScreen)
        assert app.is_running

    play(app, script)


def test_planner_exception_ends_the_episode_with_the_reason(tmp_path: Path) -> None:
    plugin = tmp_path / "boom.py"
    plugin.write_text(
        "from planners.protocol import Planner\n"
        "class Boom(Planner):\n"
        "    name = 'boom'\n"
        "    def plan(self, robot, target, emit):\n"
        "        raise RuntimeError('no plan today')\n"
        "        yield\n"
    )
    scenario = builtin_scenario().with_planner(f"{plugin}:Boom")
    app = frozen_app(scenario)
    async def script(pilot: Pilot) -> None:
        await pilot.press("m")
        assert app.episode.ending is not None and not app.episode.ending.caught
        assert "no plan today" in app.episode.ending.reason
        assert any("no plan today" in m for m in error_messages(app))
        await pilot.press("m")  # nothing more happens, nothing crashes
        assert app.episode.moves == 0

    play(app, script)


def test_bad_parameter_notifies_and_keeps_the_planner(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        planner = app.episode.planner
        app.query_one("#param-n").value = "lots"
        app.query_one("#param-n").focus()
        await pilot.press("enter")
        await pilot.pause()
        assert error_messages(app)
        assert app.episode.planner is planner

    play(app, script)


def test_choosing_a_planner_and_a_parameter(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        app.query_one("#planner").value = "astar"
        await pilot.pause()
        assert app.episode.planner.name == "astar"
        app.query_one("#param-epsilon").value = "2.5"
        app.query_one("#param-epsilon").focus()
        await pilot.press("enter")
        await pilot.pause()
        assert app.episode.planner.parameters() == {"epsilon": 2.5}
        assert app.session.scenario.planner_params == {"epsilon": 2.5}

    play(app, script)


def test_command_palette_runs_an_action(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("ctrl+p")
        await pilot.press(*"Move (m)")
        await pilot.pause(0.5)
        await pilot.press("enter")
        await pilot.pause()
        assert app.episode.moves == 1

    play(app, script)


def test_help_and_narration(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("question_mark")
        assert isinstance(app.screen, HelpScreen)
        await pilot.press("escape")
        narration = app.query_one("#narration")
        assert not narration.display
        await pilot.press("n")
        assert narration.display

    play(app, script)


def test_large_map_zooms_out_and_stays_small_in_time() -> None:
    from planners.maps.grid import Grid
    from planners.maps.world import World

    grid = Grid(np.zeros((3000, 2000), dtype=bool))
    app = frozen_app(Scenario(World(grid, (1, 1), (2900, 1900)), planner_params={"n": 50}))
    async def script(pilot: Pilot) -> None:
        view = app.query_one(GridView)
        await pilot.press("minus", "minus")
        assert view.viewport.zoom == 4
        await pilot.press("0")
        assert view.viewport.span[0] >= 3000 and view.viewport.span[1] >= 2000
        await pilot.press("f", "m")
        assert app.episode.moves == 1

    play(app, script)


def test_works_at_80_by_24(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        view = app.query_one(GridView)
        assert view.size.width >= 40 and view.size.height >= 20
        await pilot.press("m")
        assert app.episode.moves == 1

    play(app, script, size=(80, 24))


def test_evade_mode_shows_in_the_target_picker_and_back(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("v")
        await pilot.pause()
        assert app.query_one("#policy").is_blank()
        await pilot.press("v")
        await pilot.pause()
        assert app.query_one("#policy").value == "minimax"
        assert app.episode.policy.name == "minimax"

    play(app, script)


def test_dragging_paints_a_stroke_that_one_undo_removes(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("e")
        view = app.query_one(GridView)
        start, end = grid_position(app, (5, 2)), grid_position(app, (9, 2))
        await pilot.mouse_down(GridView, offset=start)
        for x in range(start[0] + 1, end[0] + 1):
            await pilot.hover(GridView, offset=(x, start[1]))
        await pilot.mouse_up(GridView, offset=end)
        painted = [view.viewport.cell_at(x, start[1]) for x in range(start[0], end[0] + 1)]
        assert all(app.editor.blocked[c] for c in painted)
        await pilot.press("u")
        assert not any(app.editor.blocked[c] for c in painted)

    play(app, script)


def test_light_theme_redraws_the_grid_in_light_colours(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        view = app.query_one(GridView)

        def colours() -> set[str]:
            return {segment.style.color.name for segment in view.render_line(0)}

        assert colours() <= set(PAINTS["dark"])
        app.theme = "textual-light"
        await pilot.pause()
        assert colours() <= set(PAINTS["light"])
        assert not colours() & set(PAINTS["dark"])

    play(app, script)


def test_builtin_narration_explains_the_planner_and_follows_the_picker(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        text = app.query_one("#narration-text")
        assert "limited-astar" in text.source and r"A\*" in text.source
        app.query_one("#planner").value = "rtaa"
        await pilot.pause()
        assert "# rtaa" in text.source

    play(app, script)


def test_hovering_a_searched_cell_shows_its_g_h_f(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("m")
        view = app.query_one(GridView)
        # The mouse points at a character; the readout is for its upper cell.
        cell = next(c for c in sorted(app.playback.overlay.g)
                    if view.viewport.cell_at(*grid_position(app, c)) == c)
        await pilot.hover(GridView, offset=grid_position(app, cell))
        await pilot.pause()
        assert f"{cell}  g=" in app.sub_title

    play(app, script)


def test_loading_a_scenario_shows_its_planner_and_target(app: InterceptApp, tmp_path: Path) -> None:
    path = tmp_path / "chase.toml"
    path.write_text(
        '[map]\ninline = """\n......\n..#...\n......\n"""\n'
        '[robot]\nstart = [0, 0]\n[target]\nstart = [5, 2]\npolicy = "stationary"\n'
        '[planner]\nname = "astar"\nepsilon = 2.0\n'
    )

    async def script(pilot: Pilot) -> None:
        app.controllers["edit"].load(str(path))
        await until(pilot, lambda: app.episode.world.grid.shape == (6, 3))
        assert app.episode.planner.name == "astar" and app.episode.policy.name == "stationary"
        await until(pilot, lambda: app.query_one("#planner").value == "astar"  # the pickers
                    and app.query_one("#policy").value == "stationary")  # follow by message
        await until(pilot, lambda: bool(app.query("#param-epsilon")))
        assert app.query_one("#param-epsilon").value == "2.0"

    play(app, script)


def test_help_names_keys_as_they_are_typed(app: InterceptApp) -> None:
    text = help_markdown()
    assert "`[`" in text and "`?`" in text and "`ctrl+s`" in text
    assert "square_bracket" not in text and "question_mark" not in text and "^s" not in text


def test_after_the_planner_drop_down_space_plays(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        picker = app.query_one("#planner")
        picker.scroll_visible(animate=False)  # the legend comes first in the side panel
        await pilot.pause()
        await pilot.click("#planner")
        await until(pilot, lambda: picker.expanded)
        await pilot.press("down", "enter")  # the next planner in the list
        await until(pilot, lambda: app.session.planner_name != "limited-astar")
        await until(pilot, lambda: app.query_one(GridView).has_focus)
        await pilot.press("space")
        assert app.control.playing

    play(app, script)


def test_clicking_a_parameter_box_selects_its_text(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        box = app.query_one("#param-n")
        app.query_one("#param-n").scroll_visible(animate=False)
        await pilot.pause()
        await pilot.click("#param-n")
        await pilot.pause()
        assert box.has_focus and box.selection == (0, len(box.value))
        await pilot.press(*"40", "enter")
        await pilot.pause()
        assert app.episode.planner.parameters()["n"] == 40

    play(app, script)


def test_an_illegal_move_ends_the_episode_with_the_reason(tmp_path: Path) -> None:
    plugin = tmp_path / "jump.py"
    plugin.write_text(
        "from planners.protocol import Planner, immediate\n"
        "class Jump(Planner):\n"
        "    name = 'jump'\n"
        "    def plan(self, robot, target, emit):\n"
        "        return (yield from immediate((robot[0] + 5, robot[1])))\n"
    )
    app = frozen_app(builtin_scenario().with_planner(f"{plugin}:Jump"))

    async def script(pilot: Pilot) -> None:
        await pilot.press("m")
        ending = app.episode.ending
        assert ending is not None and not ending.caught and "illegal" in ending.reason
        assert any(ending.reason in m for m in error_messages(app))

    play(app, script)


def test_the_file_prompt_offers_the_last_file_used(app: InterceptApp, tmp_path: Path) -> None:
    path = tmp_path / "recent.txt"

    async def script(pilot: Pilot) -> None:
        app.controllers["edit"].save(str(path))
        await pilot.press("e", "ctrl+o")
        assert isinstance(app.screen, PathScreen)
        assert app.screen.query_one("Input").value == str(path.resolve())

    play(app, script)


def test_after_a_change_of_planner_k_goes_on_from_where_the_chase_stood(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("m", "m", "m")
        stood = (app.episode.robot, app.episode.target)
        app.query_one("#planner").value = "astar"
        await pilot.pause()
        assert app.session.planner_name == "astar"
        assert app.episode.moves == 0 and app.episode.robot == app.session.scenario.world.robot
        await pilot.press("k")
        assert (app.episode.robot, app.episode.target) == stood
        assert app.episode.planner.name == "astar" and app.episode.moves == 0
        await pilot.press("m")
        assert app.episode.moves == 1

    play(app, script)


def test_switching_planner_and_back_keeps_the_values_set_for_each(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        box = app.query_one("#param-n")
        box.value = "40"
        box.focus()
        await pilot.press("enter")
        await pilot.pause()
        app.query_one("#planner").value = "astar"
        await until(pilot, lambda: bool(app.query("#param-epsilon")))
        app.query_one("#planner").value = "limited-astar"
        await until(pilot, lambda: bool(app.query("#param-n")))
        assert app.query_one("#param-n").value == "40"
        assert app.episode.planner.parameters()["n"] == 40

    play(app, script)


def test_a_robot_start_on_a_wall_is_a_notice_not_an_error() -> None:
    from planners.maps.grid import Grid
    from planners.maps.world import World

    blocked = np.zeros((8, 8), dtype=bool)
    blocked[0, 0] = True
    app = frozen_app(Scenario(world=World(Grid(blocked), (0, 0), (7, 7))))

    async def script(pilot: Pilot) -> None:
        messages = [text for text, _error in app.messages]
        assert any("is on an obstacle" in m for m in messages) and not error_messages(app)
        await pilot.press("m")
        assert app.episode.moves == 1 and app.episode.world.grid.is_free(app.episode.robot)

    play(app, script)


def test_the_stats_say_when_open_became_full() -> None:
    import io

    from rich.console import Console

    from planners.maps.scenario import load_scenario
    from tui.panels import StatsPanel

    app = frozen_app(load_scenario(Path(__file__).parents[2] / "maps" / "node-limit.toml"))

    def stats() -> str:
        console = Console(width=60, file=io.StringIO())
        console.print(app.query_one(StatsPanel).content)
        return console.file.getvalue()

    async def script(pilot: Pilot) -> None:
        await pilot.press("s")  # the search started: OPEN is not full yet
        await pilot.pause()
        assert app.playback.overlay.full_after is None and "OPEN full" not in stats()
        while app.playback.overlay.full_after is None:
            await pilot.press("s")
        await pilot.pause()
        assert "OPEN full after 1 expansion" in " ".join(stats().split())

    play(app, script)
