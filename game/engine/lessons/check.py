"""Checking a lesson the way a teacher needs before class: every step played to its point,
every quoted figure recomputed, every question's answer computable. Play steps are the
learner's to play: the check plays them as a learner who does nothing would (the target waits,
the robot stays), so the questions about their scores have an answer."""

from __future__ import annotations

from dataclasses import dataclass

from game.engine.lessons.format import Lesson
from game.engine.lessons.run import LessonRun
from planners.errors import InterceptError


@dataclass(frozen=True)
class Problem:
    step: int  # 1-based, as the learner counts
    title: str
    line: int
    text: str

    def __str__(self) -> str:
        return f"line {self.line}, step {self.step} ({self.title}): {self.text}"


def check_lesson(lesson: Lesson) -> tuple[list[Problem], list[str]]:
    """The problems found, and notes (steps skipped because their world is absent). No time
    limit: a check is about figures, and the first move after an install also compiles the
    numba kernels (over 10 s on a busy machine)."""
    run = LessonRun(lesson, time_limit=None)
    problems: list[Problem] = []
    notes: list[str] = []
    for index, step in enumerate(lesson.steps):
        run.goto(index)
        if not run.available:
            notes.append(f"step {index + 1} ({step.title}) skipped: {run.missing}")
            continue
        problems += [Problem(index + 1, step.title, step.line, text)
                     for text in _step_problems(run)]
    return problems, notes


def play_to_point(run: LessonRun) -> None:
    """Play the open step to its point without a learner: its run to the end, a play step as
    a learner who does nothing would (the target waits, the robot stays)."""
    run.start()
    run.finish()
    for _ in range(run.episode.max_moves + 1 if run.play_mode else 0):
        if run.play_mode is None or not run.press(None):
            break


def _step_problems(run: LessonRun) -> list[str]:
    """What is wrong with the open step, played to its point."""
    play_to_point(run)
    found = []
    if run.failure is not None:
        found.append(run.failure)
    elif not run.reached and run.play_mode is None:
        found.append("its run did not reach its point")
    found += [f"quotes {figure}" for figure in run.check_figures() if not figure.ok]
    if run.step.question is not None and run.reached:
        try:
            run.right_answer()
        except InterceptError as error:  # a quantity, a planner or a scenario it names
            found.append(f"its question has no answer here: {error}")
    return found
