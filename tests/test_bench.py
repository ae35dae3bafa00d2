"""The bench and the sweep: their tables, files and suites (no timing assertions)."""

from __future__ import annotations

import csv
from collections import deque
from pathlib import Path

import numpy as np
import pytest

from intercept.benchreport import COLUMNS
from intercept.benchrun import EpisodeTask, run_episode
from intercept.cli import main
from intercept.suites import (
    BenchScene,
    SuiteError,
    course_scenes,
    pair_scenes,
    random_scenes,
    reachable,
    start_pair,
)
from planners.maps.grid import Grid, chebyshev

RANDOM = ["--suite", "random", "--size", "7x6", "--count", "2", "--seed", "3"]
TIMING = {"ms/move mean", "ms/move p95", "ms/move max", "peak RSS delta MB"}


def bench(tmp_path: Path, *options: str) -> list[dict[str, str]]:
    assert main(["bench", *options, "--out", str(tmp_path)]) == 0
    with open(tmp_path / "bench.csv", encoding="utf-8", newline="") as handle:
        return list(csv.DictReader(handle))


def test_random_suite_table(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    rows = bench(tmp_path, *RANDOM, "--planners", "greedy,limited-astar")
    header = (tmp_path / "bench.csv").read_text(encoding="utf-8").splitlines()[0]
    assert header.split(",") == [name for name, _ in COLUMNS]
    assert [(r["scene"], r["planner"]) for r in rows] == [
        ("random0", "greedy"), ("random0", "limited-astar"),
        ("random1", "greedy"), ("random1", "limited-astar"),
    ]
    for row in rows:
        assert row["optimum"].isdigit()
        if row["caught"] == "yes":
            assert int(row["moves"]) >= int(row["optimum"])
            assert float(row["moves/optimum"]) == pytest.approx(
                int(row["moves"]) / int(row["optimum"]), abs=0.01)
    table, summary = (tmp_path / "bench.md").read_text(encoding="utf-8").split("\n\n")
    table = table.splitlines()
    assert len(table) == 2 + 4
    assert summary.splitlines()[0].startswith("| planner | scenes with an optimum |")
    assert [line.split(" | ")[0] for line in summary.splitlines()[2:]] == [
        "| greedy", "| limited-astar"]
    assert table[0].startswith("| scene | planner | caught | moves |")
    assert capsys.readouterr().out.startswith(table[0])


def test_workers_give_the_same_rows(tmp_path: Path) -> None:
    options = [*RANDOM, "--planners", "greedy,limited-astar,rtaa"]
    one = bench(tmp_path / "one", *options, "--workers", "1")
    two = bench(tmp_path / "two", *options, "--workers", "2")
    strip = [{k: v for k, v in row.items() if k not in TIMING} for row in one]
    assert strip == [{k: v for k, v in row.items() if k not in TIMING} for row in two]


def test_course_suite_columns(tmp_path: Path, course_maps: Path) -> None:
    rows = bench(tmp_path, "--maps", str(course_maps), "--scenes", "map0,map4",
                 "--planners", "limited-astar", "--figures")
    by_scene = {row["scene"]: row for row in rows}
    assert (by_scene["map0"]["paper moves"], by_scene["map0"]["optimum"]) == ("4", "4")
    assert (by_scene["map4"]["paper moves"], by_scene["map4"]["optimum"]) == ("9", "8")
    figures = sorted(p.name for p in (tmp_path / "figures").iterdir())
    assert figures == ["map0-limited-astar.png", "map4-limited-astar.png"]


def test_map7_plays_from_its_wall_start_for_every_planner_it_can_afford(course_maps: Path) -> None:
    scene = course_scenes(course_maps, ["map7"])[0]
    for planner in ("greedy", "limited-astar", "rtaa", "desized"):
        result = run_episode(EpisodeTask(scene, planner, max_moves=2, time_budget=600))
        assert (result.moves, result.reason) == (2, "move limit of 2 reached")


def test_course_scenes_come_from_scenes_md(course_maps: Path) -> None:
    scenes = course_scenes(course_maps)
    assert len(scenes) == 11
    assert scenes[0] == BenchScene("map0", (0, 2), (5, 3), course_maps / "map0.txt.gz", None, 4)
    assert {s.name: s.paper_moves for s in scenes}["map7"] is None


def test_sweep_writes_csv_and_png(tmp_path: Path) -> None:
    assert main(["sweep", *RANDOM, "--param", "n", "--values", "5,50", "--out", str(tmp_path)]) == 0
    with open(tmp_path / "sweep-n.csv", encoding="utf-8", newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert [(r["scene"], r["value"]) for r in rows] == [
        ("random0", "5"), ("random0", "50"), ("random1", "5"), ("random1", "50"),
    ]
    assert (tmp_path / "sweep-n.png").read_bytes().startswith(b"\x89PNG")


def test_sweep_compares_planners_with_other_parameters_held(tmp_path: Path) -> None:
    assert main(["sweep", *RANDOM, "--scenes", "random0", "--planner", "desized",
                 "--param", "m", "--values", "2,3", "--set", "inner=rtaa",
                 "--set", "blocked=passable", "--out", str(tmp_path)]) == 0
    with open(tmp_path / "sweep-m.csv", encoding="utf-8", newline="") as handle:
        rows = list(csv.DictReader(handle))
    assert [(r["planner"], r["fixed"], r["value"]) for r in rows] == [
        ("desized", "inner=rtaa blocked=passable", "2"),
        ("desized", "inner=rtaa blocked=passable", "3"),
    ]
    assert main(["sweep", *RANDOM, "--planner", "limited-astar,rtaa", "--values", "5",
                 "--out", str(tmp_path)]) == 0
    with open(tmp_path / "sweep-n.csv", encoding="utf-8", newline="") as handle:
        assert [r["planner"] for r in csv.DictReader(handle)] == [
            "limited-astar", "rtaa", "limited-astar", "rtaa"]


def test_random_scenes_are_seeded_and_connected() -> None:
    first, again = random_scenes(12, 9, 0.35, 3, seed=7), random_scenes(12, 9, 0.35, 3, seed=7)
    assert [(s.robot, s.target) for s in first] == [(s.robot, s.target) for s in again]
    for scene in first:
        assert scene.blocked is not None and np.array_equal(
            scene.blocked, again[first.index(scene)].blocked)
        assert reachable(Grid(scene.blocked), scene.robot)[scene.target]
    with pytest.raises(SuiteError, match="density"):
        random_scenes(8, 8, 1.5, 1, seed=0)


def test_reachable_follows_the_corner_rule() -> None:
    blocked = np.array([[False, True], [True, False]])
    assert reachable(Grid(blocked), (0, 0))[1, 1]
    assert not reachable(Grid(blocked, corner_cutting=False), (0, 0))[1, 1]


def _plain_bfs(grid: Grid, start: tuple[int, int]) -> np.ndarray:
    """The robot's region by the textbook search over Grid.robot_neighbours."""
    seen = np.zeros(grid.shape, dtype=bool)
    seen[start] = True
    queue = deque([start])
    while queue:
        for cell, _ in grid.robot_neighbours(queue.popleft()):
            if not seen[cell]:
                seen[cell] = True
                queue.append(cell)
    return seen


@pytest.mark.parametrize("corner_cutting", [True, False])
def test_reachable_is_the_robots_region(corner_cutting: bool) -> None:
    rng = np.random.default_rng(11)
    for _ in range(60):
        width, height = (int(v) for v in rng.integers(1, 25, size=2))
        grid = Grid(rng.random((width, height)) < rng.uniform(0.1, 0.6), corner_cutting)
        free = np.argwhere(~grid.blocked)
        if not len(free):
            continue
        start = tuple(int(v) for v in free[rng.integers(len(free))])
        assert np.array_equal(reachable(grid, start), _plain_bfs(grid, start))


def test_start_pairs_are_drawn_as_from_the_listed_cells() -> None:
    """Seeded pairs stay what they were when the cells were listed with np.argwhere (cached
    benchmark results are keyed by them): the same draws pick the same cells."""
    for seed in range(30):
        grid = Grid(np.random.default_rng(seed).random((9, 7)) < 0.45, seed % 2 == 0)
        rng = np.random.default_rng(seed)
        free = np.argwhere(~grid.blocked)
        expected = None
        for _ in range(20):
            robot = tuple(int(v) for v in free[rng.integers(len(free))])
            region = np.argwhere(_plain_bfs(grid, robot))
            if len(region) < 2:
                continue
            target = robot
            while target == robot:
                target = tuple(int(v) for v in region[rng.integers(len(region))])
            expected = (robot, target)
            break
        assert start_pair(grid, np.random.default_rng(seed)) == expected


def test_time_budget_ends_an_episode_as_given_up() -> None:
    # A wall splits the map: no robot ever catches, so only the budget ends the run early.
    blocked = np.zeros((9, 9), dtype=bool)
    blocked[4, :] = True
    scene = BenchScene("wall", (0, 0), (8, 0), blocked=blocked)
    result = run_episode(EpisodeTask(scene, "greedy", time_budget=0.05))
    assert not result.caught and result.reason.startswith("gave up after")


def test_bad_options_are_one_line_errors(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["bench", *RANDOM, "--workers", "0"]) == 2
    assert main(["bench", "--suite", "random", "--size", "x"]) == 2
    assert main(["sweep", *RANDOM, "--param", "nope", "--out", "unused"]) == 2
    errors = capsys.readouterr().err.strip().splitlines()
    assert len(errors) == 3 and all(line.startswith("intercept ") for line in errors)


def test_an_unplayable_scene_is_a_row_not_a_crash() -> None:
    blocked = np.zeros((5, 5), dtype=bool)
    blocked[4, 4] = True
    scene = BenchScene("walled", (0, 0), (4, 4), blocked=blocked)
    result = run_episode(EpisodeTask(scene, "greedy"))
    assert not result.caught and result.moves == 0
    assert result.reason == ("scene not playable: target start (4, 4) is on an obstacle "
                             "(only the robot may start on one)")


def test_pairs_suite_draws_seeded_pairs_on_map_files_and_random_maps(
        tmp_path: Path, movingai_maps: Path) -> None:
    options = ["--suite", "pairs", "--maps", str(movingai_maps / "arena.map"), "--count", "2",
               "--size", "12x12", "--seed", "4", "--planners", "chase,interceptor"]
    rows = bench(tmp_path, *options)
    assert sorted({r["scene"] for r in rows}) == ["arena-0", "arena-1", "random0", "random1"]
    for row in rows:
        assert row["caught"] == "yes" and int(row["moves"]) >= int(row["optimum"])
    again = pair_scenes([movingai_maps / "arena.map"], 2, 4, 2, (12, 12), 0.2)
    assert [(s.name, s.robot, s.target) for s in again[:2]] == [
        (s.name, s.robot, s.target) for s in pair_scenes([movingai_maps / "arena.map"], 2, 4, 0,
                                                         (12, 12), 0.2)]
    assert all(chebyshev(s.robot, s.target) > 2 for s in again[:2])
    summary = (tmp_path / "bench.md").read_text(encoding="utf-8").split("\n\n")[1]
    interceptor = next(line for line in summary.splitlines() if line.startswith("| interceptor"))
    assert interceptor.split(" | ")[1:3] == ["4", "4"]
