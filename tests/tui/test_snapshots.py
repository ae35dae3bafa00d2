"""SVG snapshots of the terminal grid alone, in a small harness with fixed scenes (the panel's
text is checked as text elsewhere: tests/test_controllers.py); regenerate with
``pytest tests/tui/test_snapshots.py --snapshot-update``. Made with Textual 8.2 (pinned in
the test extra)."""

from __future__ import annotations

from textual.app import App, ComposeResult

from game.engine.session import build_episode
from game.engine.stepper import Stepper
from planners.maps.builtin import builtin_scenario
from tui.grid_view import GridView
from tui.render import TerminalScene

#: The built-in 40 x 24 world at one character per two cells, and a line to spare.
HARNESS_SIZE = (44, 14)


class GridHarness(App[None]):
    """Only the grid widget, showing one scene."""

    CSS = "GridView { width: 1fr; height: 1fr; }"

    def __init__(self, scene: TerminalScene) -> None:
        super().__init__()
        self.scene = scene

    def compose(self) -> ComposeResult:
        yield GridView(id="grid")

    def on_mount(self) -> None:
        self.query_one(GridView).show(self.scene)


def _scene(stepper: Stepper) -> TerminalScene:
    episode = stepper.episode
    return TerminalScene(episode.world.grid, episode.robot, episode.target, stepper.overlay,
                         episode.trail("robot"), episode.trail("target"))


def test_start(snap_compare) -> None:
    stepper = Stepper(build_episode(builtin_scenario()))
    assert snap_compare(GridHarness(_scene(stepper)), terminal_size=HARNESS_SIZE)


def test_mid_search(snap_compare) -> None:
    stepper = Stepper(build_episode(builtin_scenario()))
    stepper.step_events(740)  # the first search, past its node limit: OUTER shows
    assert snap_compare(GridHarness(_scene(stepper)), terminal_size=HARNESS_SIZE)


def test_caught(snap_compare) -> None:
    stepper = Stepper(build_episode(builtin_scenario()))
    while not stepper.finished:
        stepper.step_move()
    assert snap_compare(GridHarness(_scene(stepper)), terminal_size=HARNESS_SIZE)
