"""``intercept run``: one episode without a window; prints the result, optionally as JSON."""

from __future__ import annotations

import argparse
import json
import sys
from dataclasses import replace

from game.engine.guard import planner_factory
from game.engine.session import build_episode
from game.engine.stats import EpisodeStats
from intercept.options import (
    add_limit_arguments,
    add_world_arguments,
    limits_from_args,
    positive_int,
    scenario_from_args,
)
from intercept.plots import figure_path
from intercept.progress import episode_progress
from planners.course_rules import MOVE_LIMIT
from planners.registry import is_builtin, warm_up


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_world_arguments(parser, require_world=True)
    add_limit_arguments(parser)
    parser.add_argument("--clock", choices=("logical", "realtime"),
                        help="logical: one target move per robot move (default); realtime: the "
                        "course's clock, one target move per started 2 s of planning")
    parser.add_argument("--max-moves", type=positive_int,
                        help=f"give up after this many moves ({MOVE_LIMIT})")
    parser.add_argument("--plot", type=figure_path, metavar="OUT.png",
                        help="write the final map and both trails (.png, .svg or .pdf)")
    parser.add_argument("--json", action="store_true", help="print one JSON object on stdout")


def run(args: argparse.Namespace) -> int:
    scenario = scenario_from_args(args)
    if args.clock is not None:
        scenario = replace(scenario, clock=args.clock)
    if args.max_moves is not None:
        scenario = replace(scenario, max_moves=args.max_moves)
    limits = limits_from_args(args)
    if is_builtin(scenario.planner):
        warm_up(scenario.planner, **scenario.planner_params)  # not timed as the first move
    episode = build_episode(scenario, rewindable=False, time_limit=limits.seconds,
                            make_planner=planner_factory(limits))
    with episode_progress(episode, enabled=not args.json and sys.stderr.isatty()) as on_round:
        episode.run(on_round)
    stats = EpisodeStats.of(episode)
    if args.debug and episode.ending is not None and episode.ending.traceback:
        print(episode.ending.traceback, file=sys.stderr, end="")
    if args.plot is not None:
        from intercept.plots import plot_episode

        plot_episode(episode, args.plot)
    if args.json:
        print(json.dumps(stats.as_json()))
    else:
        print(stats.summary())
        if args.plot is not None:
            print(f"plot written to {args.plot}")
    return 0
