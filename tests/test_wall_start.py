"""A robot start on an obstacle plays, as in the course (its map7 starts the robot on the
border wall): every planner's first move lands on a free cell."""

import numpy as np
import pytest

from game.engine.episode import Episode
from intercept.benchrun import EpisodeTask, run_episode
from intercept.cli import main
from intercept.suites import BenchScene
from planners.maps.grid import Grid
from planners.maps.world import World
from planners.registry import create_planner
from planners.targets import Minimax

PLANNERS = ["greedy", "astar", "dijkstra", "limited-astar", "rtaa", "lrta", "oracle"]


def walled(size: int = 12) -> np.ndarray:
    """An open room inside a one-cell border wall."""
    blocked = np.zeros((size, size), dtype=bool)
    blocked[0, :] = blocked[-1, :] = blocked[:, 0] = blocked[:, -1] = True
    return blocked


@pytest.mark.parametrize("name", PLANNERS)
def test_every_planner_leaves_a_wall_start_for_a_free_cell(name):
    world = World(Grid(walled()), (0, 0), (9, 9))
    episode = Episode(world, create_planner(name), Minimax(), max_moves=200)
    ending = episode.run()
    assert ending.caught, ending.reason
    assert world.grid.is_free(episode.rounds[0].robot_after)


def test_the_cli_runs_a_wall_start_with_a_one_line_notice(tmp_path, capsys):
    path = tmp_path / "walled.txt"
    path.write_text("\n".join(" ".join(str(int(v)) for v in row) for row in walled()) + "\n")
    assert main(["run", "--map", str(path), "--robot", "0,0", "--target", "9,9", "--json"]) == 0
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "notice: robot start (0, 0) is on an obstacle" in err[0]


def test_the_bench_plays_a_wall_start():
    result = run_episode(EpisodeTask(BenchScene("walled", (0, 0), (9, 9), blocked=walled()),
                                     "limited-astar"))
    assert result.caught and result.moves > 0


def test_editors_still_refuse_a_start_on_a_wall_placed_by_hand():
    from game.engine.editor import WorldEditor

    editor = WorldEditor(World(Grid(walled()), (0, 0), (9, 9)))
    assert editor.world().robot_on_obstacle  # a loaded wall start is kept as it is
    assert not editor.place("robot", (0, 5)) and not editor.place("target", (11, 11))
    assert editor.place("robot", (1, 1)) and not editor.world().notices
