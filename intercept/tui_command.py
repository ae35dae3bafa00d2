"""``intercept tui``: the terminal app on a world from the usual options, or a guided lesson."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from game.engine import planner_output
from game.engine.episode import UI_TIME_LIMIT
from game.engine.lessons.format import load_lesson
from game.engine.lessons.run import LessonRun
from intercept.lesson_files import find_lesson
from intercept.options import (
    OptionError,
    add_limit_arguments,
    add_world_arguments,
    limits_from_args,
    scenario_from_args,
)
from intercept.play import add_present_argument


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_world_arguments(parser)
    add_limit_arguments(parser, seconds=UI_TIME_LIMIT)
    parser.add_argument("--lesson", metavar="N|FILE",
                        help="play the course's lesson N (lessons/NN-*.md) or a lesson file")
    parser.add_argument("--root", type=Path, metavar="DIR",
                        help="load and save only inside DIR, never run a scenario's code and "
                        "show no file contents in errors (what intercept serve uses)")
    add_present_argument(parser)


def run(args: argparse.Namespace) -> int:
    if args.root is not None and not args.root.is_dir():
        raise OptionError(f"--root {args.root}: not a folder")
    log = planner_output.send_to_log()  # plug-ins' prints would garble the screen
    try:
        return _run_app(args)
    finally:
        if log.stat().st_size:
            print(f"intercept tui: plug-in planners' output is in {log}", file=sys.stderr)
        else:
            log.unlink()


def _run_app(args: argparse.Namespace) -> int:
    if args.lesson is not None:
        from tui.lesson_app import LessonApp

        lesson = LessonRun(load_lesson(find_lesson(args.lesson)), time_limit=UI_TIME_LIMIT)
        LessonApp(lesson, present=args.present, debug=args.debug).run()
        return 0
    from tui.app import InterceptApp

    InterceptApp(scenario_from_args(args), limits=limits_from_args(args), root=args.root,
                 present=args.present, debug=args.debug).run()
    return 0
