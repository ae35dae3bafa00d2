"""``intercept handout N [--instructor] [--pdf] [-o FILE]``: a lesson's printable handout."""

from __future__ import annotations

import argparse
from pathlib import Path

from game.engine.lessons.format import load_lesson
from game.engine.lessons.handout import build_handout, handout_html
from intercept.lesson_files import find_lesson
from planners.maps.atomic import write_atomically


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("lesson", metavar="N|FILE", help="the course's lesson N or a lesson file")
    parser.add_argument("--instructor", action="store_true",
                        help="the instructor copy: answers, and why each choice is right or wrong")
    parser.add_argument("--pdf", action="store_true", help="PDF instead of HTML")
    parser.add_argument("-o", "--output", type=Path, default=None, metavar="FILE",
                        help="where to write it (default: lesson-NN-student.html, "
                        "-instructor, .pdf, in the current folder)")


def run(args: argparse.Namespace) -> int:
    handout = build_handout(load_lesson(find_lesson(args.lesson)), args.lesson)
    copy = "instructor" if args.instructor else "student"
    path = args.output or Path(f"lesson-{handout.number}-{copy}.{'pdf' if args.pdf else 'html'}")
    if args.pdf:
        from intercept.handout_pdf import handout_pdf

        data = handout_pdf(handout, args.instructor)
    else:
        data = handout_html(handout, args.instructor).encode("utf-8")
    write_atomically(path, data)
    print(f"wrote {path}: lesson {handout.number}, {handout.title!r}, {copy} copy")
    return 0
