import numpy as np
import pytest

from game.engine.episode import Episode
from planners.errors import InterceptError
from planners.maps.grid import Grid
from planners.maps.world import World
from planners.registry import create_planner, planner_class
from planners.targets import Minimax, minimax_step
from planners.to_course import course_planner


def course_loop(robotplanner, envmap, robotstart, targetstart, limit=500):
    """The course's own loop, reduced to the logical clock: plan, check, target moves, repeat."""
    robotpos, targetpos = np.array(robotstart), np.array(targetstart)
    grid = Grid(envmap != 0)
    for moves in range(1, limit + 1):
        new = robotplanner(envmap, robotpos, targetpos)
        assert isinstance(new, np.ndarray) and new.shape == (2,) and new.dtype.kind == "i"
        assert np.abs(new - robotpos).max() <= 1 and envmap[new[0], new[1]] == 0
        targetpos = np.array(minimax_step(grid, tuple(targetpos), tuple(robotpos)))
        robotpos = new
        if np.abs(robotpos - targetpos).max() <= 1:
            return moves
    return None


def random_envmap(seed=2, size=(25, 25)):
    envmap = (np.random.default_rng(seed).random(size) < 0.2).astype(float)
    envmap[0, 0] = envmap[-1, -1] = 0.0
    return envmap


def test_course_planner_drops_into_the_course_loop_and_matches_the_engine():
    envmap = random_envmap()
    moves = course_loop(course_planner("limited-astar", n=30), envmap, (0, 0), (24, 24))
    episode = Episode(World(Grid(envmap != 0), (0, 0), (24, 24)),
                      create_planner("limited-astar", n=30), Minimax())
    episode.run()
    assert moves == episode.moves


def test_course_planner_accepts_int_maps_and_tuples():
    robotplanner = course_planner("greedy")
    new = robotplanner(np.zeros((3, 3), dtype=int), (0, 0), (2, 2))
    assert new.tolist() == [1, 1]


def test_a_course_function_works_as_a_planner(tmp_path):
    plugin = tmp_path / "mine.py"
    plugin.write_text(
        "import numpy as np\n"
        "def robotplanner(envmap, robotpos, targetpos):\n"
        "    step = np.sign(targetpos - robotpos)\n"
        "    new = robotpos + step\n"
        "    return new if envmap[new[0], new[1]] == 0 else robotpos\n"
    )
    cls = planner_class(f"{plugin}:robotplanner")
    episode = Episode(World(Grid.empty(6, 6), (0, 0), (5, 5)), cls(), Minimax(), max_moves=50)
    episode.run()
    assert episode.rounds[0].robot_after == (1, 1)
    assert all(not r.expansions for r in episode.rounds)


def test_course_planner_starts_afresh_on_another_map_array_with_the_same_contents():
    envmap = random_envmap(1, (30, 30))
    fresh = course_loop(course_planner("rtaa", n=5), envmap, (0, 0), (29, 29), limit=2000)
    reused = course_planner("rtaa", n=5)
    first = course_loop(reused, envmap, (0, 0), (29, 29), limit=2000)
    again = course_loop(reused, envmap.copy(), (0, 0), (29, 29), limit=2000)
    assert fresh == first == again == 46


@pytest.mark.parametrize("name", ["chase", "interceptor", "astar"])
def test_a_position_off_the_map_is_refused_in_one_line_and_the_planner_goes_on(name):
    """Positions the course's loop could not give (off the map, not two numbers) get one line
    naming them, not a numpy IndexError from inside a planner; the next proper call plans."""
    envmap = np.zeros((5, 5))
    robotplanner = course_planner(name)
    with pytest.raises(InterceptError, match=r"^targetpos \(7, 7\) is outside the 5 x 5 map"):
        robotplanner(envmap, np.array([0, 0]), np.array([7, 7]))
    with pytest.raises(InterceptError, match=r"^robotpos \(-1, 0\) is outside"):
        robotplanner(envmap, np.array([-1, 0]), np.array([4, 4]))
    for bad in ([1], [np.nan, 2], "ab"):
        with pytest.raises(InterceptError, match="a position needs two"):
            robotplanner(envmap, bad, np.array([4, 4]))
    move = robotplanner(envmap, np.array([0, 0]), np.array([4, 4]))
    assert np.abs(move - [0, 0]).max() == 1
