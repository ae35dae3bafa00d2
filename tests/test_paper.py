"""The seed paper's figures, by the course protocol: n = 300, logical clock, minimax target.

The defaults of ``limited-astar`` are the reading of ../shared/benchmark/paper-planner.md; it
reproduces the paper's moves on these six scenes, and its final cells where that document lists
them as reproduced (map3's target ends one cell off the paper's, there as here).
"""

import pytest

from game.engine.episode import Episode
from planners.maps.world import World
from planners.registry import create_planner
from planners.targets import Minimax

SCENES = {  # scene: (map, robot start, target start), from ../shared/maps/ece276b/SCENES.md
    "map0": ("map0", (0, 2), (5, 3)),
    "map2": ("map2", (0, 2), (7, 9)),
    "map3": ("map3", (249, 249), (399, 399)),
    "map4": ("map4", (0, 0), (5, 6)),
    "map5": ("map5", (0, 0), (29, 59)),
    "map6": ("map6", (0, 0), (29, 36)),
}


def play(course_grid, scene: str, **params) -> Episode:
    name, robot, target = SCENES[scene]
    planner = create_planner("limited-astar", **params)
    episode = Episode(World(course_grid(name), robot, target), planner, Minimax(),
                      rewindable=False)
    ending = episode.run()
    assert ending.caught, ending.reason
    return episode


@pytest.mark.parametrize(("scene", "moves", "robot", "target"), [
    ("map0", 4, (4, 2), (5, 3)),
    ("map2", 18, (4, 4), (5, 3)),
    ("map3", 223, (435, 402), None),
    ("map4", 9, (5, 5), (5, 5)),
    ("map5", 161, (37, 36), (38, 37)),
    ("map6", 39, (33, 35), (32, 36)),
])
def test_the_papers_planner_catches_in_the_papers_moves_on_the_papers_cells(
    course_grid, scene, moves, robot, target
):
    episode = play(course_grid, scene)
    last = episode.rounds[-1]
    assert episode.moves == moves
    assert last.robot_after == robot
    if target is not None:
        assert last.target_after == target


@pytest.mark.parametrize(("params", "scene", "moves"), [
    ({"ties": "fifo"}, "map2", 13),
    ({"ties": "fifo"}, "map3", 224),
    ({"open_limit_counts": "distinct-nodes"}, "map3", 347),
    ({"goal_test": "target-generated"}, "map2", 21),
    ({"goal_test": "target-generated"}, "map5", 165),
    ({"open_limit_counts": "insertions"}, "map5", 183),
])
def test_the_other_readings_move_the_small_scenes_off_the_paper(course_grid, params, scene, moves):
    assert play(course_grid, scene, **params).moves == moves
