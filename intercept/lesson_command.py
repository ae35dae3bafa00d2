"""``intercept lesson [N|FILE]``: a guided lesson in the desktop game."""

from __future__ import annotations

import argparse

from game.engine.episode import UI_TIME_LIMIT
from game.engine.lessons.format import load_lesson
from game.engine.lessons.run import LessonRun
from game.engine.session import Session
from intercept.lesson_files import find_lesson
from intercept.play import add_present_argument, open_app
from planners.maps.builtin import builtin_scenario


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("lesson", nargs="?", default="1", metavar="N|FILE",
                        help="the course's lesson N (lessons/NN-*.md) or a lesson file (1)")
    add_present_argument(parser)


def run(args: argparse.Namespace) -> int:
    lesson = LessonRun(load_lesson(find_lesson(args.lesson)), time_limit=UI_TIME_LIMIT)
    return open_app(Session(builtin_scenario()), args.present, lesson=lesson)
