"""The engine's mode controllers, as both front ends drive them: action ids in, messages,
panel rows and scenes out."""

from __future__ import annotations

from pathlib import Path

from game.engine.controllers.base import Prompt
from game.engine.controllers.edit import EditController
from game.engine.controllers.race import RaceController
from game.engine.controllers.watch import WatchController
from game.engine.scores import ScoreBook
from game.engine.session import Session
from planners.maps.builtin import builtin_scenario
from planners.maps.grid import Grid
from planners.maps.scenario import Scenario, parse_inline_map
from planners.maps.world import World

FAULTY = Path(__file__).parent / "data" / "planners" / "faulty.py"


class Host:
    """Records what a controller tells the user."""

    present = False

    def __init__(self) -> None:
        self.messages: list[tuple[str, bool]] = []
        self.prompts: list[Prompt] = []

    def notify(self, text: str, error: bool = False) -> None:
        self.messages.append((text, error))

    def ask(self, prompt: Prompt) -> None:
        self.prompts.append(prompt)


def _session(scenario: Scenario | None = None, tmp_path: Path | None = None) -> Session:
    scores = ScoreBook(tmp_path / "scores.json") if tmp_path is not None else None
    return Session(scenario or builtin_scenario(), scores)


def _texts(rows: list[tuple[str, str]]) -> str:
    return "\n".join(text for text, _style in rows)


def test_the_speed_row_says_ended_once_the_episode_is_over() -> None:
    host = Host()
    watch = WatchController(_session(), host)
    watch.handle("play")
    assert "(playing)" in _texts(watch.panel())
    while not watch.episode.finished:
        watch.handle("step_move")
        watch.playback.wait()
        watch.changed()
    assert "(ended)" in _texts(watch.panel()) and "(playing)" not in _texts(watch.panel())
    assert not watch.playing
    assert sum("Caught!" in text for text, _ in host.messages) == 1  # said once


def test_going_back_shows_that_moves_search_in_the_panel() -> None:
    watch = WatchController(_session(), Host())
    watch.handle("step_move")
    watch.playback.wait()
    first = _texts(watch.search_rows())
    watch.handle("step_move")
    watch.playback.wait()
    watch.handle("back")
    watch.playback.stepper.poll(None)
    assert _texts(watch.search_rows()) == first and "OPEN 0 " not in first
    assert watch.episode.moves == 1


def test_space_on_a_planner_that_raises_at_once_says_why() -> None:
    scenario = builtin_scenario().with_planner(f"{FAULTY}:Raises")
    host = Host()
    watch = WatchController(_session(scenario), host)
    watch.handle("play")
    for _ in range(500):
        watch.tick(0.05)
        if watch.episode.finished:
            break
    assert watch.episode.finished and not watch.playing
    assert any(error and "Raises" in text or error and "error" in text.lower()
               for text, error in host.messages), host.messages
    before = len(host.messages)
    watch.handle("play")  # Space again: it says so, rather than nothing
    assert len(host.messages) == before + 1 and host.messages[-1][1]


def test_a_race_is_compared_in_the_background_and_polled_by_tick() -> None:
    grid = Grid(parse_inline_map(".....\n.....\n.....\n"))
    scenario = Scenario(world=World(grid, (0, 1), (4, 1)), planner="astar")
    race = RaceController(_session(scenario), Host())
    while not race.episode.finished:
        race.handle("move", (1, 0))
    assert race.comparison is not None
    race.comparison.wait()
    assert race.tick(0.05)
    assert race.results and race.results[0].label == "astar"
    assert race.scene().route == race.results[0].trail
    assert "astar:" in _texts(race.panel())


def test_editing_a_drop_on_a_wall_says_why(tmp_path: Path) -> None:
    host = Host()
    edit = EditController(_session(), host)
    robot = edit.editor.robot
    wall = next((x, y) for x in range(edit.editor.shape[0]) for y in range(edit.editor.shape[1])
                if edit.editor.blocked[x, y])
    edit.press(robot)
    edit.drag(wall)
    edit.release()
    assert edit.editor.robot == robot
    assert host.messages[-1][1] and "cannot stand on an obstacle" in host.messages[-1][0]


def test_a_planner_change_mid_chase_can_go_on_from_there() -> None:
    host = Host()
    watch = WatchController(_session(), host)
    for _ in range(3):
        watch.handle("step_move")
        watch.playback.wait()
    stood = (watch.episode.robot, watch.episode.target)
    watch.handle("larger_n")
    assert watch.episode.moves == 0
    watch.handle("resume")
    assert (watch.episode.world.robot, watch.episode.world.target) == stood
