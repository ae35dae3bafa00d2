import pytest

from intercept.cli import main
from planners.maps.builtin import builtin_scenario
from planners.maps.files import MapError
from planners.maps.scenario import Scenario, ScenarioError, load_scenario, save_scenario

GOOD = """
[map]
inline = '''
....
.#..
....
'''
[robot]
start = [0, 0]
[target]
start = [3, 2]
policy = "random"
[planner]
name = "rtaa"
n = 50
[episode]
seed = 7
"""


def test_a_scenario_file_sets_everything(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text(GOOD)
    scenario = load_scenario(path)
    assert scenario.world.grid.shape == (4, 3)
    assert scenario.world.grid.blocked[1, 1]  # drawn top row first: '#' is at x = 1, y = 1
    assert (scenario.planner, scenario.planner_params) == ("rtaa", {"n": 50})
    assert (scenario.target_policy, scenario.seed) == ("random", 7)


def test_save_then_load_is_identical(tmp_path):
    scenario = builtin_scenario()
    save_scenario(scenario, tmp_path / "s.toml")
    again = load_scenario(tmp_path / "s.toml")
    assert again.world == scenario.world and again.planner == scenario.planner


def test_a_scenario_can_point_at_a_map_file(tmp_path):
    (tmp_path / "maps").mkdir()
    (tmp_path / "maps" / "m.txt").write_text("0 0\n0 0\n0 0\n")
    (tmp_path / "s.toml").write_text(
        '[map]\npath = "maps/m.txt"\n[robot]\nstart = [0, 0]\n[target]\nstart = [2, 1]\n')
    assert load_scenario(tmp_path / "s.toml").world.grid.shape == (3, 2)


def test_a_robot_start_on_an_obstacle_loads_with_a_notice(tmp_path):
    path = tmp_path / "s.toml"
    path.write_text("[map]\ninline = '#..'\n[robot]\nstart = [0, 0]\n[target]\nstart = [2, 0]\n")
    world = load_scenario(path).world
    assert world.robot_on_obstacle and len(world.notices) == 1


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("[robot]\nstart = [0, 0]\n", "needs a [map] table"),
        ("[map]\ninline = '.'\n[robot]\nstart = [0, 0]\n[target]\nstart = [0, 0]\n", "both start"),
        ("[map]\ninline = '..'\n[robot]\nstart = [0]\n[target]\nstart = [1, 0]\n", "start must be"),
        ("[map]\ninline = '.#'\n[robot]\nstart = [0, 0]\n[target]\nstart = [1, 0]\n", "obstacle"),
        ("[map\n", "not valid TOML"),
        ("[map]\ninline = '.x'\n", "use '#' or '.'"),
    ],
)
def test_bad_scenarios_name_the_file_and_problem(tmp_path, text, message):
    path = tmp_path / "s.toml"
    path.write_text(text)
    with pytest.raises((ScenarioError, MapError), match=message.replace("[", r"\[")):
        load_scenario(path)


def test_cli_runs_a_scenario(tmp_path, capsys):
    path = tmp_path / "s.toml"
    path.write_text(GOOD)
    assert main(["run", "--scenario", str(path)]) == 0
    assert "caught:" in capsys.readouterr().out


def test_scenario_dataclass_defaults_are_the_papers_setup():
    scenario = Scenario(world=builtin_scenario().world)
    assert (scenario.planner, scenario.target_policy, scenario.clock) == (
        "limited-astar", "minimax", "logical")


def test_overrides_from_a_command_line_or_a_lesson_step():
    from planners.maps.builtin import builtin_scenario

    base = builtin_scenario()  # limited-astar, n = 300, minimax
    same = base.overridden(planner="limited-astar", params={"ties": "fifo"}, seed=3)
    assert same.planner_params == {"n": 300, "ties": "fifo"} and same.seed == 3
    other = base.overridden(planner="rtaa", robot=(3, 3), max_moves=10)
    assert other.planner_params == {} and other.world.robot == (3, 3) and other.max_moves == 10
    assert base.planner_params == {"n": 300} and base.world.robot != (3, 3)  # a value
