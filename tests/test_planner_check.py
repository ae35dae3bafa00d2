"""``intercept check``: a student's planner played beside limited-astar, each mismatch reported
at the first milestone where the searches differ (lesson 11, and a teacher's grading)."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from intercept.check_command import specs
from intercept.cli import main
from intercept.planner_check import PROJECT_MAPS, CheckScene, check_planner, default_scenes
from planners.maps.scenario import load_scenario

REPO = Path(__file__).resolve().parents[1]
SOLUTIONS = REPO / "tests" / "data" / "planners" / "paper_solution.py"
SKELETON = REPO / "lessons" / "skeleton" / "my_planner.py"


@pytest.fixture(scope="module")
def room() -> list[CheckScene]:
    """Lesson 3's room, where n = 6 makes every search fill OPEN."""
    return [CheckScene("node-limit", load_scenario(PROJECT_MAPS / "node-limit.toml"))]


def test_the_papers_planner_written_from_the_skeleton_matches_every_search(room):
    report = check_planner(f"{SOLUTIONS}:Solution", room)
    assert report.ok
    assert [(r.scene, r.moves, r.searches) for r in report.results] == [("node-limit", 15, 7)]


def test_full_one_entry_late_is_reported_where_full_first_differs(room):
    result = check_planner(f"{SOLUTIONS}:LateFull", room).results[0]
    assert result.mismatch == ("move 9: Full became true after 2 expansions in limited-astar, "
                               "after 3 expansions in yours")


def test_a_wrong_choice_of_node_is_reported_at_the_first_search(room):
    result = check_planner(f"{SOLUTIONS}:GreatestF", room).results[0]
    assert result.mismatch == "move 1: the chosen node: limited-astar (4, 5), yours (0, 7)"


def test_the_unfinished_skeleton_says_what_to_write(room):
    result = check_planner(f"{SKELETON}:MyPlanner", room).results[0]
    assert "NotImplementedError: write is_full" in result.mismatch


def test_the_course_scenes_are_checked_too(course_maps):
    scenes, notes = default_scenes(course_maps)
    assert [scene.name for scene in scenes] == ["node-limit", "map0", "map2", "map5"] and not notes
    report = check_planner(f"{SOLUTIONS}:Solution", scenes[1:3])
    assert report.ok and [r.moves for r in report.results] == [4, 18]


def test_a_teacher_checks_a_folder_of_submissions(tmp_path, capsys):
    folder = tmp_path / "submissions"
    folder.mkdir()
    right, wrong = folder / "alice.py", folder / "bob.py"
    text = SOLUTIONS.read_text(encoding="utf-8")
    right.write_text(text + "\n\nclass MyPlanner(Solution):\n    pass\n", encoding="utf-8")
    shutil.copy(SKELETON, wrong)
    assert specs([str(folder)], "MyPlanner") == [f"{right}:MyPlanner", f"{wrong}:MyPlanner"]
    status = main(["check", str(folder), "--maps", str(tmp_path / "no-maps")])
    out = capsys.readouterr().out
    assert status == 1
    assert f"{right}:MyPlanner: node-limit: same as limited-astar" in out
    assert f"{wrong}:MyPlanner: node-limit: differs: move 1: your planner stopped" in out
    assert "note: map0, map2, map5 skipped" in out


def test_a_student_gets_the_skeleton_from_any_folder(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["check", "--skeleton"]) == 0
    written = tmp_path / "my_planner.py"
    assert written.read_text(encoding="utf-8") == SKELETON.read_text(encoding="utf-8")
    assert "intercept check my_planner.py:MyPlanner" in capsys.readouterr().out
    assert main(["check", "--skeleton"]) == 2  # never over the student's work
    assert "exists already" in capsys.readouterr().err
