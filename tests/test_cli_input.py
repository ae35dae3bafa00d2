"""Command-line input that used to be misread or crash: each is one line with status 2, and a
scenario's planner code runs only with --allow-code."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from intercept.cli import main
from tests.data.planners import faulty

MAP = "0 0 0 0\n0 0 0 0\n0 0 1 0\n0 0 0 0\n0 0 0 0\n0 0 0 0\n"


@pytest.fixture
def world(tmp_path: Path) -> list[str]:
    (tmp_path / "m.txt").write_text(MAP)
    return ["--map", str(tmp_path / "m.txt"), "--robot", "0,2", "--target", "5,3"]


@pytest.mark.parametrize(
    ("command", "options", "message"),
    [
        ("run", ["--epsilon", "nan"], "argument --epsilon: expected a finite number, got 'nan'"),
        ("run", ["--max-moves", "0"], "argument --max-moves: expected a whole number of at least 1"),
        ("run", ["--time-limit", "-1"], "argument --time-limit: expected a number above 0"),
        ("run", ["--n", "many"], "argument --n: expected a whole number, got 'many'"),
        ("run", ["--param", "epsilon=nan", "--planner", "astar"], "must be a number, got NaN"),
        ("oracle", ["--max-seconds", "nan"], "argument --max-seconds: expected a finite number"),
        ("bench", ["--time-budget", "nan"], "argument --time-budget: expected a finite number"),
        ("bench", ["--workers", "0"], "argument --workers: expected a whole number of at least 1"),
        ("serve", ["--port", "70000"], "a port is 1 to 65535, got 70000"),
    ],
)
def test_bad_options_are_one_line(world, capsys, command, options, message) -> None:
    argv = [command, *(world if command in ("run", "oracle") else []), *options]
    assert main(argv) == 2
    (line,) = capsys.readouterr().err.splitlines()
    assert line.startswith(f"intercept {command}: error: ") and message in line


def test_a_negative_cell_is_read_as_a_cell(world, capsys) -> None:
    assert main(["run", *world[:2], "--robot", "-1,0", "--target", "5,3"]) == 2
    assert "robot start (-1, 0) is outside the 6x4 map" in capsys.readouterr().err


def test_max_moves_1_plays_exactly_one_move(world, capsys) -> None:
    assert main(["run", *world, "--max-moves", "1", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["moves"] == 1


def test_a_scenarios_code_runs_only_with_allow_code(tmp_path: Path, capsys) -> None:
    (tmp_path / "student.py").write_text(Path(faulty.__file__).read_text())
    scenario = tmp_path / "s.toml"
    scenario.write_text('[map]\ninline = "...."\n[robot]\nstart = [0, 0]\n[target]\n'
                        'start = [3, 0]\npolicy = "stationary"\n'
                        '[planner]\nname = "student.py:Good"\n')
    assert main(["run", "--scenario", str(scenario), "--json"]) == 2
    err = capsys.readouterr().err
    assert f"runs the Python file {tmp_path / 'student.py'}" in err and "--allow-code" in err
    # resolved against the scenario's folder, wherever the command runs
    assert main(["run", "--scenario", str(scenario), "--json", "--allow-code"]) == 0
    assert json.loads(capsys.readouterr().out)["caught"]
    # a planner named on the command line replaces the scenario's: nothing of it runs
    assert main(["run", "--scenario", str(scenario), "--json", "--planner", "greedy"]) == 0
