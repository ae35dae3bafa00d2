"""``intercept grade`` on a local Dask cluster: hostile submissions change only their own rows,
results are kept and a rerun runs only what changed, the reports say what happened."""

from __future__ import annotations

import csv
import os
from pathlib import Path

import pytest

from intercept.cli import main
from tests.data.grade_class import write_class, write_scenes

GOOD_ROWS = ("alice", "carol", "writes_elsewhere", "forks")
REASONS = {
    "hang": "too slow",
    "memory_bomb": "ran out of memory",
    "exits": "planner tried to end the program (sys.exit(0))",
    "hard_exit": "planner's process ended (exit code 0)",
    "reads_scenes": "planner raised RuntimeError: found nothing to read",
}


def grade(submissions: Path, scenes: Path, out: Path) -> int:
    return main(["grade", str(submissions), "--scene-file", str(scenes), "--out", str(out),
                 "--clock", "logical", "--move-seconds", "4", "--episode-seconds", "60",
                 "--memory-limit", "1024", "--workers", "2", "--quiet"])


@pytest.fixture(scope="module")
def graded(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    root = tmp_path_factory.mktemp("grade")
    paths = {"root": root, "pid": root / "fork.pid", "out": root / "out"}
    paths["class"] = write_class(root / "class", paths["pid"])
    paths["scenes"] = write_scenes(root / "hidden")
    assert grade(paths["class"], paths["scenes"], paths["out"]) == 0
    return paths


def rows(out: Path) -> dict[tuple[str, str], dict[str, str]]:
    with open(out / "results.csv", encoding="utf-8") as table:
        return {(row["student"], row["scene"]): row for row in csv.DictReader(table)}


def test_hostile_submissions_change_only_their_own_rows(graded: dict[str, Path]) -> None:
    table = rows(graded["out"])
    assert len(table) == 9 * 2
    for scene in ("open", "wall"):
        moves = {table[(student, scene)]["moves"] for student in GOOD_ROWS}
        assert len(moves) == 1 and all(table[(s, scene)]["caught"] == "True" for s in GOOD_ROWS)
        for student, reason in REASONS.items():
            row = table[(student, scene)]
            assert row["caught"] == "False" and reason in row["reason"], (student, row)


def test_nothing_is_written_outside_a_submissions_temporary_folder(
        graded: dict[str, Path]) -> None:
    for folder in (graded["root"], graded["class"], graded["scenes"].parent, graded["out"],
                   Path.cwd()):
        assert not (folder / "graffiti.txt").exists()


def test_a_lingering_fork_is_ended_with_its_episode(graded: dict[str, Path]) -> None:
    pid = int(graded["pid"].read_text())
    try:
        state = Path(f"/proc/{pid}/status").read_text()
    except FileNotFoundError:
        return  # gone and reaped
    assert "State:\tZ" in state  # ended; only its reaping is left to its new parent


def test_the_reports_show_every_student_with_the_scoring_rules(graded: dict[str, Path]) -> None:
    out = graded["out"]
    board = (out / "leaderboard.md").read_text()
    assert "60 points for a catch" in board and board.count("\n| ") == 9 + 1
    assert sorted(p.stem for p in (out / "feedback").iterdir()) == sorted(
        [*GOOD_ROWS, *REASONS])
    assert "sys.exit(0)" in (out / "feedback" / "exits.md").read_text()
    assert (out / "report.html").read_text().count("<img") == 3


def test_a_rerun_runs_only_what_changed(graded: dict[str, Path]) -> None:
    results = graded["out"] / "results.jsonl"
    before = results.read_text().splitlines()
    assert len(before) == 18
    assert grade(graded["class"], graded["scenes"], graded["out"]) == 0
    assert results.read_text().splitlines() == before
    with open(graded["class"] / "alice.py", "a", encoding="utf-8") as alice:
        alice.write("# resubmitted\n")
    with open(results, "a", encoding="utf-8") as torn:
        torn.write('{"key": "torn li')  # a line cut by a crash is ignored
    assert grade(graded["class"], graded["scenes"], graded["out"]) == 0
    after = results.read_text().splitlines()
    assert len(after) == 18 + 1 + 2 and after[:18] == before  # the torn line stays
    assert all('"student": "alice"' in line for line in after[-2:])
    assert os.path.getsize(graded["out"] / "leaderboard.csv") > 0
