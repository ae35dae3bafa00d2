"""Guided lessons: Markdown files of steps (narration, a world, a run, a question) and the
runner both front ends drive. See lessons/README.md for the file format."""

from game.engine.lessons.format import Lesson, LessonError, Question, RunPoint, Step, load_lesson
from game.engine.lessons.run import FigureCheck, LessonRun, Verdict

__all__ = ["FigureCheck", "Lesson", "LessonError", "LessonRun", "Question", "RunPoint", "Step",
           "Verdict", "load_lesson"]
