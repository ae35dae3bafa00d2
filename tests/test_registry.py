from importlib.metadata import EntryPoint

import pytest

from game.engine.episode import Episode
from planners.maps.grid import Grid
from planners.maps.world import World
from planners.registry import PlannerError, create_planner, planner_class, planner_names
from planners.targets import Stationary

PLUGIN = '''
from planners.protocol import Planner

class StayPut(Planner):
    """A test plug-in that never moves.
    Written for the registry tests."""

    name = "stay-put"

    def __init__(self, patience: int = 3):
        super().__init__()
        self.patience = patience

    def plan(self, robot, target, emit):
        yield
        return robot
'''


def test_a_planner_from_a_file(tmp_path):
    path = tmp_path / "plugin.py"
    path.write_text(PLUGIN)
    planner = create_planner(f"{path}:StayPut", patience="7")
    assert planner.patience == 7
    episode = Episode(World(Grid.empty(3, 3), (0, 0), (2, 2)), planner, Stationary(), max_moves=3)
    assert episode.run().reason == "move limit of 3 reached"


def test_bad_plugin_files_give_one_line_errors(tmp_path):
    with pytest.raises(PlannerError, match="does not exist"):
        planner_class(f"{tmp_path}/absent.py:X")
    broken = tmp_path / "broken.py"
    broken.write_text("raise ImportError('no numpy here')\n")
    with pytest.raises(PlannerError, match="ImportError: no numpy here"):
        planner_class(f"{broken}:X")
    (tmp_path / "empty.py").write_text("")
    with pytest.raises(PlannerError, match="has no 'X'"):
        planner_class(f"{tmp_path}/empty.py:X")


def test_entry_point_plugins_are_listed_and_loaded(tmp_path, monkeypatch):
    (tmp_path / "myplugin.py").write_text(PLUGIN)
    monkeypatch.syspath_prepend(str(tmp_path))
    point = EntryPoint("stay-put", "myplugin:StayPut", "intercept.planners")
    monkeypatch.setattr("planners.registry.entry_points", lambda group: [point])
    assert "stay-put" in planner_names()
    assert planner_class("stay-put").__name__ == "StayPut"


def test_unknown_names_list_the_choices():
    with pytest.raises(PlannerError, match="unknown planner 'nope'; choose one of astar, chase, desized, dijkstra, greedy, interceptor"):
        planner_class("nope")
