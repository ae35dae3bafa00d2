"""Stopping ``intercept grade`` with Ctrl+C loses no finished episode, and the next run runs
only the rest; the scenes, the submissions and the scoring rules it reads."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from intercept.grade.scenes import GradeScene, from_bench, read_scene_file
from intercept.grade.scoring import Scoring, ScoringError, load_scoring
from intercept.grade.submissions import find_submissions
from intercept.suites import SuiteError, random_scenes
from tests.data.grade_class import GOOD, write_scenes

REPOSITORY = Path(__file__).resolve().parents[1]


def test_ctrl_c_keeps_what_finished_and_a_rerun_does_the_rest(tmp_path: Path) -> None:
    slow = GOOD.replace("    best, best_distance", "    import time\n    time.sleep(0.05)\n"
                        "    best, best_distance", 1)
    (tmp_path / "class").mkdir()
    for number in range(4):
        (tmp_path / "class" / f"s{number}.py").write_text(slow + f"# {number}\n")
    scenes = write_scenes(tmp_path / "hidden")
    out = tmp_path / "out"
    command = [sys.executable, "-m", "intercept", "grade", str(tmp_path / "class"),
               "--scene-file", str(scenes), "--out", str(out), "--clock", "logical",
               "--workers", "2", "--batch", "1", "--quiet"]
    env = dict(os.environ, PYTHONPATH=str(REPOSITORY))
    grader = subprocess.Popen(command, env=env, stderr=subprocess.PIPE, text=True,
                              start_new_session=True)
    results = out / "results.jsonl"
    deadline = time.monotonic() + 120
    while not (results.is_file() and results.read_text().count("\n") >= 2):
        assert grader.poll() is None and time.monotonic() < deadline
        time.sleep(0.1)
    os.killpg(grader.pid, signal.SIGINT)  # as a terminal's Ctrl+C: the whole group
    _, err = grader.communicate(timeout=60)
    assert grader.returncode == 130 and "interrupted" in err and "Traceback" not in err
    kept = results.read_text().splitlines()
    assert 2 <= len(kept) < 8
    finished = subprocess.run(command, env=env, capture_output=True, text=True, timeout=300)
    assert finished.returncode == 0
    assert f"{8 - len(kept)} episodes run, {len(kept)} kept" in finished.stdout
    assert results.read_text().splitlines()[:len(kept)] == kept


def test_a_scenes_file_is_read_and_bad_ones_are_named(tmp_path: Path) -> None:
    path = write_scenes(tmp_path / "hidden")
    scenes = read_scene_file(path)
    assert [(s.name, s.robot, s.target) for s in scenes] == [("open", (0, 0), (7, 7)),
                                                            ("wall", (0, 0), (7, 0))]
    assert scenes[1].blocked[3, :6].all() and not scenes[1].blocked[3, 6:].any()
    path.write_text('[[scene]]\nmap = "open.txt"\nrobot = [0, 0]\ntarget = "7,7"\n')
    with pytest.raises(SuiteError, match=r"scene 1: a cell is \[x, y\], got '7,7'"):
        read_scene_file(path)


def test_the_same_seed_gives_the_same_hidden_scenes_and_digests() -> None:
    first = from_bench(random_scenes(12, 12, 0.2, 3, seed=5), named=False)
    again = from_bench(random_scenes(12, 12, 0.2, 3, seed=5), named=False)
    other = from_bench(random_scenes(12, 12, 0.2, 3, seed=6), named=False)
    assert [s.digest for s in first] == [s.digest for s in again]
    assert not {s.digest for s in first} & {s.digest for s in other}
    moved = GradeScene.of("x", first[0].blocked, first[0].target, first[0].robot)
    assert moved.digest != first[0].digest


def test_submissions_are_files_or_folders_with_an_entry(tmp_path: Path) -> None:
    (tmp_path / "ann.py").write_text(GOOD)
    (tmp_path / "bob").mkdir()
    (tmp_path / "bob" / "a.py").write_text(GOOD)
    (tmp_path / "bob" / "b.py").write_text(GOOD)
    (tmp_path / "cat").mkdir()
    (tmp_path / "cat" / "solver.py").write_text(GOOD.replace("robotplanner", "mine"))
    (tmp_path / "cat" / "b.py").write_text("")
    (tmp_path / "cat" / "entry.txt").write_text("solver.py:mine\n")
    found = {s.student: s for s in find_submissions(tmp_path)}
    assert found["ann"].entry == "ann.py" and not found["ann"].problem
    assert "no entry: name it in entry.txt (Python files: a.py, b.py" in found["bob"].problem
    assert found["cat"].entry == "solver.py:mine"
    assert found["cat"].spec(Path("/w")) == "/w/solver.py:mine"
    before = found["cat"].digest
    (tmp_path / "cat" / "b.py").write_text("# a helper changed\n")
    assert {s.student: s for s in find_submissions(tmp_path)}["cat"].digest != before


def test_scoring_rules_come_from_a_file_and_flags(tmp_path: Path) -> None:
    rules = tmp_path / "scoring.toml"
    rules.write_text("caught = 50\nmoves = 50\n")
    scoring = load_scoring(rules, "slow=0")
    assert scoring == Scoring(caught=50, moves=50, slow_ms=2000, slow=0)
    assert scoring.scene_points({"caught": True, "moves": 20, "ms_p95": 1.0}, 10) == 75
    assert scoring.scene_points({"caught": False, "moves": 3}, 3) == 0
    assert "50 points for a catch" in scoring.rules()
    with pytest.raises(ScoringError, match="unknown scoring key 'speed'"):
        load_scoring(None, "speed=3")
    assert np.isclose(Scoring().scene_points({"caught": True, "moves": 8, "ms_p95": 2500}, 4),
                      60 + 20 - 10)
