"""The maps lessons are written on are what their comments say they are."""

from pathlib import Path

import numpy as np

from game.engine.layers import pool_window
from planners.maps.scenario import load_scenario

MAPS = Path(__file__).resolve().parents[2] / "maps"


def test_the_coarse_map_is_the_fine_map_de_sized_by_two():
    fine = load_scenario(MAPS / "furnished.toml").world
    coarse = load_scenario(MAPS / "furnished-coarse.toml").world
    assert np.array_equal(coarse.grid.blocked, pool_window(fine.grid.blocked, 2))
    assert coarse.robot == (fine.robot[0] // 2, fine.robot[1] // 2)
    assert coarse.target == (fine.target[0] // 2, fine.target[1] // 2)


def test_the_coarse_map_is_what_the_desized_planner_searches_with_m_2():
    from planners.maps.coarse import coarse_blocked

    fine = load_scenario(MAPS / "furnished.toml").world.grid
    coarse = load_scenario(MAPS / "furnished-coarse.toml").world.grid
    assert np.array_equal(coarse_blocked(fine.blocked, 2, "any", fine.corner_cutting),
                          coarse.blocked)
