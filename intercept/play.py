"""``intercept play``: open the desktop game on a world (the built-in one by default)."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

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


def run(args: argparse.Namespace) -> int:
    scenario = scenario_from_args(args)  # bad files and options are reported before a window opens
    os.environ.setdefault("PYGAME_HIDE_SUPPORT_PROMPT", "1")
    import pygame  # only now: a bad option is reported without loading SDL

    from game.desktop.app import WINDOW_SIZE, App

    limits = limits_from_args(args)
    make_planner = planner_factory(limits)
    build_planner(scenario, make_planner)  # a bad planner or parameter fails here, in one line
    try:
        pygame.display.init()
        driver = pygame.display.get_driver()
        if driver in HEADLESS_DRIVERS and os.environ.get("SDL_VIDEODRIVER") != driver:
            raise pygame.error("no display found")
        screen = pygame.display.set_mode(WINDOW_SIZE, pygame.RESIZABLE)
    except pygame.error as error:
        pygame.display.quit()
        print(f"intercept play: cannot open a window ({error}); "
              "try the terminal app: intercept tui", file=sys.stderr)
        return 2
    session = Session(scenario, ScoreBook(args.scores), make_planner=make_planner,
                      time_limit=limits.seconds)
    try:
        return App(session, screen, start_mode=MODES.index(args.mode)).run()
    finally:
        pygame.quit()
