"""Students' planner files load as the course would run them, and anything else is refused with
what was found and what is expected, before an episode runs."""

from pathlib import Path

import pytest

from game.engine.episode import Episode
from game.engine.guard import Limits, planner_factory
from planners.maps.grid import Grid
from planners.maps.world import World
from planners.registry import PlannerError, planner_class
from planners.targets import Stationary

STEP = (
    "import numpy as np\n"
    "def step(robotpos, targetpos):\n"
    "    return robotpos + np.sign(targetpos - robotpos)\n"
)


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(text)
    return path


def play(spec: str, isolate: bool = False, moves: int = 20) -> Episode:
    planner = planner_factory(Limits(seconds=20), isolate=isolate)(spec)
    episode = Episode(World(Grid.empty(6, 6), (0, 0), (5, 5)), planner, Stationary(),
                      max_moves=moves)
    episode.run()
    return episode


@pytest.mark.parametrize("isolate", [False, True])
def test_a_sibling_module_imports_as_in_its_own_folder(tmp_path: Path, isolate: bool) -> None:
    write(tmp_path, "utils.py", STEP)
    main = write(tmp_path, "main.py", "from utils import step\n"
                 "def robotplanner(envmap, robotpos, targetpos):\n"
                 "    import helpers\n"  # a lazy sibling import, at the first move
                 "    return helpers.twice(step(robotpos, targetpos))\n")
    write(tmp_path, "helpers.py", "def twice(cell):\n    return cell\n")
    episode = play(f"{main}:robotplanner", isolate)
    assert episode.ending.caught and episode.moves == 4


def test_a_wrong_function_name_lists_what_the_file_defines(tmp_path: Path) -> None:
    path = write(tmp_path, "mine.py", STEP + "def robotplanner1(envmap, robotpos, targetpos):\n"
                 "    return step(robotpos, targetpos)\nclass Helper:\n    pass\n")
    with pytest.raises(PlannerError) as refused:
        planner_class(f"{path}:robotplanner")
    assert "has no 'robotplanner'; it defines functions robotplanner1, step and classes " \
           "Helper" in str(refused.value)
    assert play(f"{path}:").ending.caught  # with no name: the one robotplanner... function


def test_a_class_needing_arguments_is_refused_naming_them(tmp_path: Path) -> None:
    path = write(tmp_path, "env.py", "class environment:\n"
                 "    def __init__(self, envmap, robotpos, targetpos, algo):\n        pass\n"
                 "    def robotplanner(self, envmap, robotpos, targetpos):\n"
                 "        return robotpos\n")
    with pytest.raises(PlannerError) as refused:
        planner_class(f"{path}:")
    assert "building it needs environment(envmap, robotpos, " \
           "targetpos, algo)" in str(refused.value)


def test_a_class_built_without_arguments_plans_through_its_method(tmp_path: Path) -> None:
    path = write(tmp_path, "agent.py", STEP + "class Agent:\n"
                 "    def __init__(self):\n        self.calls = 0\n"
                 "    def robotplanner(self, envmap, robotpos, targetpos):\n"
                 "        self.calls += 1\n        return step(robotpos, targetpos)\n")
    assert play(f"{path}:Agent", isolate=True).ending.caught


def test_a_function_needing_extra_arguments_is_refused_before_any_episode(tmp_path: Path) -> None:
    path = write(tmp_path, "extra.py", "def robotplanner(envmap, robotpos, targetpos, algo, obj):\n"
                 "    return robotpos\n")
    with pytest.raises(PlannerError, match=r"robotplanner\(envmap, robotpos, targetpos, algo, "
                       r"obj\); the course calls robotplanner\(envmap, robotpos, targetpos\) "
                       "with three arguments"):
        planner_factory(Limits(seconds=20), isolate=True)(f"{path}:robotplanner")


@pytest.mark.parametrize(("answer", "shown"), [
    ("None", "None"),
    ("(robotpos + 1).astype(float)", "array([2., 2.])"),
    ("(1.0, 1.0)", "(1.0, 1.0)"),
    ("[(1, 1), (2, 2)]", "[(1, 1), (2, 2)]"),
    ("(1, 1, 0)", "(1, 1, 0)"),
    ("(True, True)", "(True, True)"),
])
def test_answers_the_course_loop_rejects_are_faults_naming_the_move(
        tmp_path: Path, answer: str, shown: str) -> None:
    path = write(tmp_path, "answers.py", "import numpy as np\n"
                 "def robotplanner(envmap, robotpos, targetpos):\n"
                 "    if robotpos[0] < 1:\n        return robotpos + 1\n"
                 f"    return {answer}\n")
    episode = play(f"{path}:robotplanner", isolate=True)
    assert episode.moves == 1
    assert episode.ending.reason == f"planner answered {shown}, not a cell (x, y) of two " \
                                    "integers at move 2"


def test_numpy_integers_are_cells(tmp_path: Path) -> None:
    path = write(tmp_path, "ints.py", "import numpy as np\n"
                 "def robotplanner(envmap, robotpos, targetpos):\n"
                 "    new = robotpos + np.sign(targetpos - robotpos)\n"
                 "    return (np.int32(new[0]), np.int64(new[1]))\n")
    assert play(f"{path}:robotplanner").ending.caught


def test_a_missing_third_party_module_is_named_as_the_submissions_dependency(
        tmp_path: Path) -> None:
    path = write(tmp_path, "needs.py", "import networkx_not_here\n"
                 "def robotplanner(envmap, robotpos, targetpos):\n    return robotpos\n")
    with pytest.raises(PlannerError, match="the submission imports 'networkx_not_here', which is "
                       "not installed here: a dependency of the submission, not of Intercept"):
        planner_factory(Limits(seconds=20), isolate=True)(f"{path}:robotplanner")
    lazy = write(tmp_path, "lazy.py", "def robotplanner(envmap, robotpos, targetpos):\n"
                 "    import scipy_not_here\n    return robotpos\n")
    assert "imports 'scipy_not_here', which is not installed here" in \
        play(f"{lazy}:robotplanner").ending.reason
