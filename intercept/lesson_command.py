"""``intercept lesson [N|FILE]``: a guided lesson in the desktop game."""

from __future__ import annotations

import argparse

from game.engine.episode import UI_TIME_LIMIT
from game.engine.lessons.check import check_lesson
from game.engine.lessons.format import Lesson, load_lesson
from game.engine.lessons.run import LessonRun
from game.engine.session import Session
from intercept.lesson_files import find_lesson
from intercept.play import add_present_argument, open_app
from planners.maps.builtin import builtin_scenario


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("lesson", nargs="?", default="1", metavar="N|FILE",
                        help="the course's lesson N (lessons/NN-*.md) or a lesson file (1)")
    add_present_argument(parser)
    parser.add_argument("--check", action="store_true",
                        help="no window: play the lesson through and report every figure that "
                        "differs, every run that cannot reach its point (exit 1 if any)")


def run(args: argparse.Namespace) -> int:
    lesson = load_lesson(find_lesson(args.lesson))
    if args.check:
        return report(lesson)
    return open_app(Session(builtin_scenario()), args.present,
                    lesson=LessonRun(lesson, time_limit=UI_TIME_LIMIT), debug=args.debug)


def report(lesson: Lesson) -> int:
    problems, notes = check_lesson(lesson)
    for note in notes:
        print(f"{lesson.path}: {note}")
    for problem in problems:
        print(f"{lesson.path}: {problem}")
    if not problems:
        print(f"{lesson.path}: {len(lesson.steps)} steps, every figure as quoted")
    return 1 if problems else 0
