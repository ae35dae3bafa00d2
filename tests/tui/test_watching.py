"""Watching in the terminal as on the desktop: a search being planned paused and played on,
a built-in planner not stopped by the time limit, restart, and the panel's live figures."""

from __future__ import annotations

import pytest
from textual.pilot import Pilot
from tui_helpers import frozen_app, play, until, widget_text

from game.engine.guard import Limits
from planners.maps.builtin import builtin_scenario
from tests.conftest import long_search
from tui.app import InterceptApp


def test_space_pauses_a_search_being_planned_and_plays_on(
        monkeypatch: pytest.MonkeyPatch) -> None:
    app = frozen_app(long_search(monkeypatch))

    async def script(pilot: Pilot) -> None:
        await pilot.press("m")
        await until(pilot, lambda: bool(app.playback.overlay.expanded))
        await pilot.press("space")
        assert not app.control.playing
        search = app.playback.stepper.search
        shown = search.shown_expansions
        await until(pilot, lambda: "paused: " in widget_text(app.query_one("#stats")))
        await pilot.pause(0.2)
        assert search.shown_expansions == shown  # nothing more drawn: the worker waits
        assert app.episode.pending is not None and app.episode.moves == 0
        await pilot.press("space")
        assert app.control.playing
        await until(pilot, lambda: search.shown_expansions > shown)
        await pilot.press("escape")

    play(app, script)


def test_a_built_in_planner_is_not_stopped_by_the_front_ends_time_limit() -> None:
    """The limit protects against plug-ins; a built-in the user chose finishes its move."""
    app = frozen_app(builtin_scenario(), limits=Limits(seconds=0.0))

    async def script(pilot: Pilot) -> None:
        assert app.episode.time_limit is None
        await pilot.press("m")
        assert app.episode.ending is None and app.episode.moves == 1

    play(app, script)


def test_r_restarts_the_episode_from_the_start(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("m", "m")
        assert app.episode.moves == 2
        await pilot.press("r")
        assert app.episode.moves == 0
        assert (app.episode.robot, app.episode.target) == (app.session.world().robot,
                                                           app.session.world().target)
        assert not app.playback.overlay.expanded

    play(app, script)


def test_the_stats_panel_shows_the_controllers_live_figures(app: InterceptApp) -> None:
    async def script(pilot: Pilot) -> None:
        await pilot.press("m")
        await pilot.pause()
        shown = " ".join(widget_text(app.query_one("#stats")).split())  # lines wrap
        rows = [text for text, _style in app.control.panel()]
        assert any(text.startswith("Last move: ") and text.endswith(" ms") for text in rows)
        assert any(text.startswith("Cells drawn: OPEN ") for text in rows)
        for text in rows:
            assert " ".join(text.split()) in shown
        sizes = app.playback.overlay.sizes()
        assert f"OPEN {sizes['open']} EXPANDED {sizes['expanded']} OUTER {sizes['outer']}" in shown
        assert f"{app.episode.rounds[-1].expansions} states searched" in shown

    play(app, script)


def test_r_restarts_an_episode_that_ended_on_its_first_move(tmp_path) -> None:
    plugin = tmp_path / "fails.py"
    plugin.write_text(
        "from planners.protocol import Planner\n"
        "class FailsAtOnce(Planner):\n"
        "    name = 'fails-at-once'\n"
        "    def plan(self, robot, target, emit):\n"
        "        raise RuntimeError('no plan')\n"
        "        yield\n"
    )
    app = frozen_app(builtin_scenario().with_planner(f"{plugin}:FailsAtOnce"))

    async def script(pilot: Pilot) -> None:
        await pilot.press("m")
        await until(pilot, lambda: app.episode.finished)
        assert app.episode.moves == 0 and "no plan" in app.episode.ending.reason
        await pilot.press("r")
        assert not app.episode.finished and app.episode.moves == 0

    play(app, script)
