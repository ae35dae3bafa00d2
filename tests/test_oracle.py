"""The oracle is exact: it matches a plain brute-force search, no planner beats it, and its path
catches the minimax target in exactly the number of moves it reports."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from game.engine.episode import Episode
from intercept.cli import main
from planners.maps.files import read_map
from planners.maps.grid import Cell, Grid, is_caught
from planners.maps.world import World
from planners.oracle import GAVE_UP, OPTIMAL, UNCATCHABLE, OracleError, solve
from planners.registry import create_planner
from planners.targets import Minimax, minimax_step

PLANNERS = ("greedy", "astar", "limited-astar", "rtaa", "lrta")


def brute_force(grid: Grid, robot: Cell, target: Cell) -> int | None:
    """Fewest moves to catch by breadth-first search over (robot, target) pairs; None: never."""
    seen = {(robot, target)}
    frontier = [(robot, target)]
    moves = 0
    while frontier:
        moves += 1
        following = []
        for r, t in frontier:
            t_next = minimax_step(grid, t, r)
            for r_next in [r] + [cell for cell, _ in grid.robot_neighbours(r)]:
                if is_caught(r_next, t_next):
                    return moves
                if (r_next, t_next) not in seen:
                    seen.add((r_next, t_next))
                    following.append((r_next, t_next))
        frontier = following
    return None


@st.composite
def small_worlds(draw: st.DrawFn) -> World:
    width = draw(st.integers(4, 7))
    height = draw(st.integers(4, 7))
    density = draw(st.sampled_from([0.0, 0.15, 0.3, 0.45]))
    seed = draw(st.integers(0, 2**32 - 1))
    rng = np.random.default_rng(seed)
    blocked = rng.random((width, height)) < density
    free = [(int(x), int(y)) for x, y in np.argwhere(~blocked)]
    if len(free) < 2:
        blocked[:] = False
        free = [(x, y) for x in range(width) for y in range(height)]
    robot, target = draw(st.lists(st.sampled_from(free), min_size=2, max_size=2, unique=True))
    return World(Grid(blocked, corner_cutting=draw(st.booleans())), robot, target)


def play(world: World, planner: str, max_moves: int) -> Episode:
    episode = Episode(world, create_planner(planner), Minimax(), max_moves=max_moves)
    episode.run()
    return episode


@settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(small_worlds())
def test_oracle_matches_brute_force(world: World) -> None:
    result = solve(world.grid, world.robot, world.target)
    expected = brute_force(world.grid, world.robot, world.target)
    assert result.optimal_moves == expected
    assert result.status == (OPTIMAL if expected is not None else UNCATCHABLE)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(small_worlds())
def test_no_planner_beats_the_oracle_and_its_path_catches(world: World) -> None:
    result = solve(world.grid, world.robot, world.target)
    optimum = result.optimal_moves
    for name in PLANNERS:
        limit = 60 if optimum is None else max(optimum - 1, 1)
        episode = play(world, name, limit)
        caught = episode.ending is not None and episode.ending.caught
        assert not caught or (optimum is not None and episode.moves >= optimum), name
    if optimum is not None:
        episode = play(world, "oracle", optimum + 5)
        assert episode.ending is not None and episode.ending.caught
        assert episode.moves == optimum
        assert episode.trail("robot") == result.robot_path
        assert episode.trail("target") == result.target_path


def test_limits_give_up_with_honest_bounds() -> None:
    grid = Grid.empty(30, 30)
    exact = solve(grid, (0, 0), (29, 29))
    assert exact.status == OPTIMAL
    limited = solve(grid, (0, 0), (29, 29), max_states=50)
    assert limited.status == GAVE_UP and limited.optimal_moves is None
    assert 1 <= limited.lower_bound <= exact.lower_bound
    assert limited.upper_bound is None


def test_a_target_beyond_a_wall_is_proven_uncatchable() -> None:
    blocked = np.zeros((7, 5), dtype=bool)
    blocked[3, :] = True
    result = solve(Grid(blocked), (0, 0), (6, 4))
    assert result.status == UNCATCHABLE and result.optimal_moves is None
    assert result.robot_path == []


def test_the_planner_replans_when_the_target_leaves_the_minimax_line() -> None:
    grid = Grid.empty(12, 12)
    planner = create_planner("oracle")
    planner.reset(grid, (0, 0), (11, 11))
    planner.next_move((0, 0), (11, 11))
    # A target somewhere the minimax rule would not have sent it: the move is optimal from there.
    robot, target = (1, 1), (3, 9)
    move = planner.next_move(robot, target)
    assert move == solve(grid, robot, target).robot_path[1]


def test_the_planner_reports_a_search_that_gave_up() -> None:
    world = World(Grid.empty(30, 30), (0, 0), (29, 29))
    episode = Episode(world, create_planner("oracle", max_states=50), Minimax())
    ending = episode.run()
    assert not ending.caught and "state limit of 50" in ending.reason


def test_a_target_on_an_obstacle_is_rejected_and_a_robot_on_one_is_solved() -> None:
    blocked = np.zeros((4, 4), dtype=bool)
    blocked[2, 2] = True
    with pytest.raises(OracleError, match="not a free cell"):
        solve(Grid(blocked), (0, 0), (2, 2))
    result = solve(Grid(blocked), (2, 2), (0, 0))
    assert result.status == OPTIMAL and result.optimal_moves is not None
    episode = Episode(World(Grid(blocked), (2, 2), (0, 0)), create_planner("oracle"), Minimax())
    assert episode.run().caught and episode.moves == result.optimal_moves


@pytest.mark.parametrize(
    ("scene", "robot", "target", "optimum"),
    [("map0", (0, 2), (5, 3), 4), ("map4", (0, 0), (5, 6), 8), ("map6", (0, 0), (29, 36), 39)],
)
def test_course_optimum(course_maps, scene: str, robot: Cell, target: Cell, optimum: int) -> None:
    grid = Grid(read_map(course_maps / f"{scene}.txt.gz"))
    result = solve(grid, robot, target)
    assert result.optimal_moves == optimum
    assert brute_force(grid, robot, target) == optimum


def test_oracle_command_json(course_maps, capsys: pytest.CaptureFixture[str], tmp_path) -> None:
    path_out = tmp_path / "path.txt"
    argv = ["oracle", "--map", str(course_maps / "map0.txt.gz"), "--robot", "0,2",
            "--target", "5,3", "--json", "--path-out", str(path_out)]
    assert main(argv) == 0
    report = json.loads(capsys.readouterr().out)
    assert {"optimal_moves", "lower_bound", "upper_bound", "path", "seconds"} <= set(report)
    assert report["optimal_moves"] == report["lower_bound"] == report["upper_bound"] == 4
    assert len(report["path"]) == 5 and report["path"][0] == [0, 2]
    assert path_out.read_text().splitlines() == [f"{x},{y}" for x, y in report["path"]]


def test_oracle_command_that_gives_up_keeps_both_bounds(capsys: pytest.CaptureFixture[str],
                                                        tmp_path) -> None:
    scenario = tmp_path / "open.toml"
    scenario.write_text('[map]\ninline = """\n' + ("." * 30 + "\n") * 30 + '"""\n'
                        "[robot]\nstart = [0, 0]\n[target]\nstart = [29, 29]\n")
    assert main(["oracle", "--scenario", str(scenario), "--max-states", "200", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    exact = solve(Grid.empty(30, 30), (0, 0), (29, 29)).optimal_moves
    assert report["optimal_moves"] is None and report["path"] == []
    assert report["lower_bound"] <= exact <= report["upper_bound"]


def test_registering_the_oracle_loads_no_numba_and_no_ui() -> None:
    code = (
        "import sys\n"
        "from planners.registry import create_planner, planner_names\n"
        "assert 'oracle' in planner_names()\n"
        "create_planner('oracle')\n"
        "print(sorted(m for m in ('numba', 'pygame', 'textual', 'rich') if m in sys.modules))\n"
    )
    root = Path(__file__).resolve().parents[1]
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                          cwd=root, env={**os.environ, "PYTHONPATH": str(root)}, check=True)
    assert done.stdout.strip() == "[]"


def test_without_a_state_limit_the_search_gives_up_within_memory(monkeypatch):
    # As if little memory were available: the search stops with its bounds, not MemoryError.
    from planners import oracle

    monkeypatch.setattr(oracle, "_available_bytes", lambda: 2 * oracle.BYTES_PER_STATE * 5000)
    result = oracle.solve(Grid.empty(200, 200), (0, 0), (199, 199))
    assert result.status == oracle.GAVE_UP and "half the available memory" in result.reason
    assert result.lower_bound > 0 and result.states <= 5000


def test_running_out_of_memory_while_growing_gives_up(monkeypatch):
    from planners import joint_search, oracle

    def no_memory(self):
        raise MemoryError

    oracle.warm_up()  # the warm-up search grows its tables too
    monkeypatch.setattr(joint_search.JointSearch, "_grow", no_memory)
    result = oracle.solve(Grid.empty(200, 200), (0, 0), (199, 199))
    assert result.status == oracle.GAVE_UP and result.reason.startswith("out of memory at")
