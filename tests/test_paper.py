"""The seed paper's figures, by the course protocol: n = 300, logical clock, minimax target."""

import pytest

from game.engine.episode import Episode
from planners.maps.world import World
from planners.registry import create_planner
from planners.targets import Minimax

SCENES = {  # scene: (map, robot start, target start), from ../shared/maps/ece276b/SCENES.md
    "map0": ("map0", (0, 2), (5, 3)),
    "map3": ("map3", (249, 249), (399, 399)),
    "map4": ("map4", (0, 0), (5, 6)),
    "map5": ("map5", (0, 0), (29, 59)),
    "map6": ("map6", (0, 0), (29, 36)),
}


def moves_to_catch(course_grid, scene: str, **params) -> int:
    name, robot, target = SCENES[scene]
    planner = create_planner("limited-astar", n=300, **params)
    episode = Episode(World(course_grid(name), robot, target), planner, Minimax())
    ending = episode.run()
    assert ending.caught, ending.reason
    return episode.moves


@pytest.mark.parametrize(("scene", "paper"), [("map0", 4), ("map4", 9), ("map6", 39), ("map3", 223)])
def test_the_papers_planner_catches_in_the_papers_number_of_moves(course_grid, scene, paper):
    assert moves_to_catch(course_grid, scene) == paper


@pytest.mark.xfail(strict=True, reason=(
    "not reproduced: with n = 300 every reading of the paper we tried that expands at most n "
    "nodes per call catches map5 in more than 161 moves (254 with the default); see README"
))
def test_map5_within_the_papers_161_moves(course_grid):
    assert moves_to_catch(course_grid, "map5") <= 161
