"""The maps and scenarios shipped in maps/ load and play."""

from dataclasses import replace
from pathlib import Path

import pytest

from game.engine.session import build_episode
from planners.maps.files import read_map
from planners.maps.scenario import load_scenario

MAPS = Path(__file__).resolve().parents[1] / "maps"


@pytest.mark.parametrize("path", sorted(MAPS.glob("*.toml")), ids=lambda p: p.name)
def test_shipped_scenarios_load_and_play(path):
    scenario = load_scenario(path)
    assert scenario.map_path is not None
    assert (read_map(scenario.map_path) == scenario.world.grid.blocked).all()
    episode = build_episode(replace(scenario, max_moves=30), rewindable=False)
    episode.run()
    assert episode.moves > 0 and "illegal" not in episode.ending.reason


def test_the_maze_makes_the_papers_planner_oscillate_but_not_rtaa():
    scenario = load_scenario(MAPS / "maze41.toml")  # n = 10
    stuck = build_episode(replace(scenario, max_moves=2000), rewindable=False)
    assert not stuck.run().caught
    learning = build_episode(scenario.with_planner("rtaa", scenario.planner_params),
                             rewindable=False)
    assert learning.run().caught
