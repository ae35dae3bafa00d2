"""Handouts: made from the lesson and its checked figures; the student copy asks, the
instructor copy answers and says why; a 50-minute timing; HTML with print styles, and PDF."""

from __future__ import annotations

from pathlib import Path

import pytest

from game.engine.lessons.format import LessonError, load_lesson, parse_lesson
from game.engine.lessons.handout import CLASS_MINUTES, CLOSING, OPENING, build_handout, handout_html
from intercept.cli import main

LESSONS = Path(__file__).resolve().parents[2] / "lessons"


@pytest.fixture(scope="module")
def handout():
    return build_handout(load_lesson(LESSONS / "03-node-limit.md"), "3")


def test_the_timing_fills_a_fifty_minute_class(handout):
    assert OPENING + sum(step.minutes for step in handout.steps) + CLOSING == CLASS_MINUTES
    assert all(step.minutes >= 1 for step in handout.steps)


def test_the_student_copy_asks_and_leaves_room_the_instructor_copy_answers(handout):
    student, instructor = handout_html(handout, False), handout_html(handout, True)
    ask = "The robot&#x27;s cell has been expanded. How many nodes wait in OPEN now?"
    assert ask in student and ask in instructor
    assert "Answer:" not in student and 'class="answer-space"' in student
    assert "All 8 neighbours entered OPEN after 1 expansion" not in student
    assert "<strong>Answer:</strong> 8</p>" in instructor
    assert "All 8 neighbours entered OPEN after 1 expansion" in instructor
    assert "<strong>Answer:</strong> (4, 5), or any cell of least f outer" in instructor
    assert "@media print" in student and "intercept lesson 3 --check" in student


def test_a_result_shown_after_the_run_is_in_the_instructor_copy_only(handout):
    result = "OPEN became full in 7 of them"
    assert result not in handout_html(handout, False) and result in handout_html(handout, True)


def test_no_handout_of_a_lesson_with_a_false_figure(tmp_path):
    text = (LESSONS / "03-node-limit.md").read_text(encoding="utf-8")
    wrong = tmp_path / "03-node-limit.md"
    wrong.write_text(text.replace("{{frontier = (4, 5)}}", "{{frontier = (5, 5)}}")
                     .replace("../maps/", f"{(LESSONS.parent / 'maps').as_posix()}/"),
                     encoding="utf-8")
    with pytest.raises(LessonError, match="whose check fails"):
        build_handout(parse_lesson(wrong.read_text(encoding="utf-8"), wrong), str(wrong))


def test_the_command_writes_html_and_pdf(tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert main(["handout", "11", "--instructor"]) == 0
    assert main(["handout", "11", "--pdf"]) == 0
    html = (tmp_path / "lesson-11-instructor.html").read_text(encoding="utf-8")
    assert "intercept check my_planner.py:MyPlanner" in html
    assert (tmp_path / "lesson-11-student.pdf").read_bytes().startswith(b"%PDF")
    assert "wrote lesson-11-student.pdf" in capsys.readouterr().out
