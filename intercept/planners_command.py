"""``intercept planners``: every planner the registry knows, with its parameters."""

from __future__ import annotations

import argparse

from game.engine.guard import planner_info
from intercept.options import add_limit_arguments, limits_from_args
from planners.registry import PlannerError, planner_names, planner_parameters


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("name", nargs="?", help="show only this planner")
    add_limit_arguments(parser)  # a plug-in's import in its worker gets --time-limit


def run(args: argparse.Namespace) -> int:
    names = [args.name] if args.name else planner_names()
    limits = limits_from_args(args)
    for name in names:
        try:
            cls = planner_info(name, limits)  # a plug-in is read in its worker: its code runs there
        except PlannerError as error:
            if args.name:  # the one planner asked for: an error, in one line
                raise
            print(f"{name:<15} (cannot load: {error})")  # must not hide the others
            continue
        params = ", ".join(f"{p.name}={p.default!r}" for p in planner_parameters(cls)) or "-"
        print(f"{name:<15} {cls.summary}")
        print(f"{'':<15} parameters: {params}")
    return 0
