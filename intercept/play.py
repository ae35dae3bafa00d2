"""``intercept play``: open the desktop game on a world (the built-in one by default)."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path
from typing import Any

from game.engine.episode import UI_TIME_LIMIT
from game.engine.guard import planner_factory
from game.engine.scores import ScoreBook
from game.engine.session import Session, build_planner
from intercept.options import (
    add_limit_arguments,
    add_world_arguments,
    limits_from_args,
    scenario_from_args,
)

MODES = ("edit", "watch", "evade", "race")
#: SDL drivers that draw nowhere. SDL falls back to "offscreen" when it finds no display; only
#: a user (or a test) who asks for one by SDL_VIDEODRIVER means to run without a window.
HEADLESS_DRIVERS = ("dummy", "offscreen")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_world_arguments(parser)
    parser.add_argument("--mode", choices=MODES, default="watch", help="mode to open in")
    parser.add_argument("--scores", type=Path, metavar="FILE",
                        help="best-scores file (default $INTERCEPT_SCORES or the data directory)")
    add_limit_arguments(parser, seconds=UI_TIME_LIMIT)
    add_present_argument(parser)


def add_present_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--present", action="store_true",
                        help="projector mode: large cells and text, high contrast, slower runs")


def run(args: argparse.Namespace) -> int:
    scenario = scenario_from_args(args)  # bad files and options are reported before a window opens
    limits = limits_from_args(args)
    make_planner = planner_factory(limits)
    build_planner(scenario, make_planner)  # a bad planner or parameter fails here, in one line
    session = Session(scenario, ScoreBook(args.scores), make_planner=make_planner,
                      time_limit=limits.seconds)
    return open_app(session, args.present, start_mode=MODES.index(args.mode),
                    debug=args.debug)


def open_app(session: Session, present: bool, **app_options: Any) -> int:
    """Open the window and run the desktop app in it until it quits; a missing display is
    reported in one line (exit status 2) with the terminal app as the way out."""
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    import pygame  # only now: a bad option is reported without loading SDL

    from game.desktop.app import PRESENT_WINDOW_SIZE, WINDOW_SIZE, App

    try:
        pygame.display.init()
        driver = pygame.display.get_driver()
        if driver in HEADLESS_DRIVERS and os.environ.get("SDL_VIDEODRIVER") != driver:
            raise pygame.error("no display found")
        size = PRESENT_WINDOW_SIZE if present else WINDOW_SIZE
        screen = pygame.display.set_mode(size, pygame.RESIZABLE)
    except pygame.error as error:
        pygame.display.quit()
        print(f"intercept: cannot open a window ({error}); "
              "try the terminal app: intercept tui", file=sys.stderr)
        return 2
    try:
        return App(session, screen, present=present, **app_options).run()
    finally:
        pygame.quit()
