"""An episode replayed for a picture of each move (a GIF), the same for every exporter.

The frames come from the episode's recorded rounds, so a planner's, a player's or a race's
episode replays without planning again. With the searches, a copy of the planner from before
the first move runs every move's search again (its state depends on all of them) and records
only those of the frames shown, so each frame can show the search that decided its move.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from dataclasses import dataclass

from game.engine.episode import Episode, Round
from game.engine.faults import PlannerFault
from game.engine.overlay import SearchOverlay
from game.engine.scene import Scene
from planners.maps.grid import Grid
from planners.protocol import Planner


@dataclass(frozen=True)
class Replay:
    """What a replay needs, taken from an episode at one moment (the episode may play on)."""

    grid: Grid
    rounds: tuple[Round, ...]
    start: tuple[tuple[int, int], tuple[int, int]]
    planner: Planner | None  # before the first move; None: trails only

    @classmethod
    def of(cls, episode: Episode, searches: bool = False) -> Replay:
        world = episode.world
        planner = episode.planner_at_start() if searches else None
        return cls(world.grid, tuple(episode.rounds), (world.robot, world.target), planner)


def replay_scenes(replay: Replay, max_frames: int) -> Iterator[tuple[int, Scene]]:
    """(move number, scene) of at most ``max_frames`` moves, the first and the last always
    included. The overlay of successive scenes is one object, updated in place."""
    robots = [replay.start[0], *(r.robot_after for r in replay.rounds)]
    targets = [replay.start[1], *(r.target_after for r in replay.rounds)]
    every = max(1, math.ceil(len(robots) / max_frames))
    shown = set(range(0, len(robots), every)) | {len(robots) - 1}
    planner = replay.planner
    overlay = SearchOverlay() if planner is not None else None
    for number in range(len(robots)):
        if planner is not None and overlay is not None and number > 0:
            _search_again(planner, replay.rounds[number - 1], overlay, number in shown)
        if number in shown:
            yield number, Scene(replay.grid, robots[number], targets[number], overlay,
                                robots[:number + 1], targets[:number + 1])


def _search_again(planner: Planner, played: Round, overlay: SearchOverlay,
                  record: bool) -> None:
    search = planner.search(played.robot_before, played.target_before, record=record)
    try:
        search.run()
    except Exception as error:  # plug-in code: the export fails, not the front end
        raise PlannerFault(f"the planner failed when its searches were run again: "
                         f"{type(error).__name__}: {error}") from error
    for event in search.take_events():
        overlay.apply(event)

