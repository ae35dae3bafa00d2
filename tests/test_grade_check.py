"""``intercept grade --check-paper``: each submission's planner is also compared with
limited-astar search by search (lesson 11's check), stored with the episodes, and its first
difference is shown in the leaderboard and the student's feedback."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from intercept.cli import main
from tests.data.grade_class import write_scenes

SOLUTION = '''
from planners.paper_skeleton import PaperPlannerSkeleton


class MyPlanner(PaperPlannerSkeleton):
    def is_full(self, open_length):
        return open_length {compare} self.n

    def goes_to_outer(self, full):
        return full

    def choose_node(self, outer, expanded):
        return next((entry[3] for entry in sorted(outer) if entry[3] not in expanded), None)
'''
COURSE_FUNCTION = '''
import numpy as np


def robotplanner(envmap, robotpos, targetpos):
    return robotpos + np.sign(targetpos - robotpos)
'''
FULL_LATE = ("First difference: scene node-limit, search 5: move 9: Full became true after 2 "
             "expansions in limited-astar, after 3 expansions in yours")
NOT_A_SKELETON = ("not checked: course-style function robotplanner is not a Planner class "
                  "with lesson 11's skeleton's node limit n")


def grade(submissions: Path, scenes: Path, out: Path) -> int:
    return main(["grade", str(submissions), "--scene-file", str(scenes), "--out", str(out),
                 "--clock", "logical", "--move-seconds", "4",
                 "--episode-seconds", "60", "--memory-limit", "1024", "--workers", "1",
                 "--quiet", "--check-paper", "node-limit"])


@pytest.fixture(scope="module")
def graded(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    root = tmp_path_factory.mktemp("grade-check")
    submissions = root / "class"
    submissions.mkdir()
    (submissions / "alice.py").write_text(SOLUTION.replace("{compare}", ">="))
    (submissions / "bob.py").write_text(SOLUTION.replace("{compare}", ">"))  # Full too late
    (submissions / "carol.py").write_text(COURSE_FUNCTION)
    paths = {"class": submissions, "scenes": write_scenes(root / "hidden"), "out": root / "out"}
    assert grade(paths["class"], paths["scenes"], paths["out"]) == 0
    return paths


def test_the_leaderboard_says_who_matches_the_papers_planner(graded):
    board = {line.split(" | ")[1]: line
             for line in (graded["out"] / "leaderboard.md").read_text().splitlines()
             if line.startswith("| ") and "---" not in line}
    assert board["student"].endswith("| paper check |")
    assert board["alice"].endswith("| same as limited-astar (1 scene) |")
    assert "| differs: node-limit, search 5: move 9: Full became true" in board["bob"]
    assert NOT_A_SKELETON in board["carol"]
    assert "<th>paper check</th>" in (graded["out"] / "report.html").read_text()


def test_the_first_difference_goes_into_the_students_feedback(graded):
    feedback = graded["out"] / "feedback"
    assert "- node-limit: same as limited-astar (moves: 15, searches compared: 7)" in (
        feedback / "alice.md").read_text()
    assert FULL_LATE in (feedback / "bob.md").read_text()
    assert NOT_A_SKELETON in (feedback / "carol.md").read_text()


def test_checks_are_stored_with_the_episodes_and_not_run_again(graded):
    results = graded["out"] / "results.jsonl"
    before = results.read_text().splitlines()
    checks = [json.loads(line) for line in before if json.loads(line)["kind"] == "check"]
    assert sorted(row["student"] for row in checks) == ["alice", "bob", "carol"]
    assert len(before) == 3 * 2 + 3  # two episodes and one check per student
    assert grade(graded["class"], graded["scenes"], graded["out"]) == 0
    assert results.read_text().splitlines() == before
