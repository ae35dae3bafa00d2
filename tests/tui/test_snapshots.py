"""SVG snapshots of three frames; regenerate with ``pytest tests/tui --snapshot-update``.

Deterministic: the built-in world, the logical clock, planning time frozen at 0 ms (conftest),
no timer running, a fixed terminal size.
"""

from __future__ import annotations

from textual.pilot import Pilot
from tui_helpers import SIZE

from planners.maps.builtin import builtin_scenario
from tui.app import InterceptApp


def test_start_screen(snap_compare) -> None:
    assert snap_compare(InterceptApp(builtin_scenario()), terminal_size=SIZE)


def test_mid_search(snap_compare) -> None:
    app = InterceptApp(builtin_scenario())

    async def half_way(pilot: Pilot) -> None:
        app.playback.stepper.step_events(740)  # the first search, past its node limit: OUTER shows
        app._refresh_view()
        await pilot.pause()

    assert snap_compare(app, terminal_size=SIZE, run_before=half_way)


def test_caught_screen(snap_compare) -> None:
    app = InterceptApp(builtin_scenario())

    async def chase(pilot: Pilot) -> None:
        while not app.episode.finished:
            app.playback.stepper.step_move()
        await pilot.press("m")  # the key after the end changes nothing

    assert snap_compare(app, terminal_size=SIZE, run_before=chase)
