"""Command-line options shared by every command that sets up a world and a planner."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path
from typing import Any

from game.engine.guard import (
    DEFAULT_MEMORY_MB,
    DEFAULT_TIME_LIMIT,
    MAX_MEMORY_MB,
    MAX_SECONDS,
    Limits,
    planner_factory,
)
from game.engine.session import build_planner
from planners.errors import InterceptError
from planners.maps.builtin import builtin_scenario
from planners.maps.files import read_map
from planners.maps.grid import Grid, GridError, parse_cell
from planners.maps.scenario import Scenario, load_scenario
from planners.maps.world import World
from planners.targets import POLICIES


def add_world_arguments(parser: argparse.ArgumentParser, require_world: bool = False) -> None:
    world = parser.add_argument_group("world")
    world.add_argument("--scenario", type=Path, help="scenario TOML file (map, starts, planner)")
    world.add_argument(
        "--allow-code", action="store_true",
        help="let the scenario's [planner] name = 'file.py:Class' run that file (off: a "
        "scenario from someone else must not run code unasked)",
    )
    world.add_argument("--map", type=Path, help="map: course .txt[.gz], Moving AI .map or .png")
    world.add_argument("--robot", type=cell_option, metavar="X,Y", help="robot start cell")
    world.add_argument("--target", type=cell_option, metavar="X,Y", help="target start cell")
    world.add_argument(
        "--no-corner-cutting",
        action="store_true",
        help="forbid diagonal moves between two blocked cells (the course allows them)",
    )
    plan = parser.add_argument_group("planner and target")
    plan.add_argument("--planner", help="planner name or path/to/file.py:ClassName")
    plan.add_argument("--n", type=positive_int, help="node limit of limited-astar, rtaa, lrta")
    plan.add_argument("--epsilon", type=finite_float, help="heuristic weight of astar")
    plan.add_argument(
        "--param", action="append", default=[], metavar="KEY=VALUE",
        help="any other planner parameter (repeatable)",
    )
    plan.add_argument("--target-policy", choices=sorted(POLICIES), help="how the target moves")
    plan.add_argument("--seed", type=seed_number, help="seed of the random target policies")
    parser.set_defaults(require_world=require_world)


class OptionError(InterceptError):
    """Options that do not fit together; the message is one line for the user."""


def cell_option(text: str) -> tuple[int, int]:
    """An argparse type: a cell X,Y (argparse names the option in front of the message)."""
    try:
        return parse_cell(text)
    except GridError as error:
        raise argparse.ArgumentTypeError(str(error)) from None


def finite_float(text: str) -> float:
    """An argparse type: a float that is a real number (NaN and infinity mean nothing here)."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"expected a finite number, got {text!r}")
    return value


def positive_float(text: str) -> float:
    """An argparse type: a finite float above zero (a limit or a budget)."""
    value = finite_float(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"expected a number above 0, got {text!r}")
    return value


def _whole_number(text: str, least: int) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text!r}") from None
    if value < least:
        raise argparse.ArgumentTypeError(f"expected a whole number of at least {least}, "
                                         f"got {text!r}")
    return value


def positive_int(text: str) -> int:
    """An argparse type: a whole number of at least 1 (a count or a limit)."""
    return _whole_number(text, 1)


def count_or_none(text: str) -> int:
    """An argparse type: a whole number of at least 0, where 0 means none (a move budget)."""
    return _whole_number(text, 0)


def seed_number(text: str) -> int:
    """An argparse type: a seed, a whole number of at least 0 (what random generators take)."""
    return _whole_number(text, 0)


def output_folder(text: str) -> Path:
    """An argparse type: a folder to write results into, made when missing; refused at once if
    it or a folder above it is a file, not after the run whose results it was to hold."""
    path = Path(text)
    for place in (path, *path.parents):
        if place.is_dir():
            break
        if place.exists():
            inside = "" if place == path else f", so {text} cannot be made"
            raise argparse.ArgumentTypeError(f"{place} is a file, not a folder{inside}")
    return path


def time_limit(text: str) -> float:
    """An argparse type: seconds above 0, at most a week (beyond, no wait can be set)."""
    value = positive_float(text)
    if value > MAX_SECONDS:
        raise argparse.ArgumentTypeError(f"expected at most {MAX_SECONDS:g} s (a week), "
                                         f"got {text!r}")
    return value


def memory_limit(text: str) -> int:
    """An argparse type: megabytes, at least 1 and at most what an address space can be."""
    value = positive_int(text)
    if value > MAX_MEMORY_MB:
        raise argparse.ArgumentTypeError(f"expected at most {MAX_MEMORY_MB} MB, got {text!r}")
    return value


def add_limit_arguments(parser: argparse.ArgumentParser,
                        seconds: float = DEFAULT_TIME_LIMIT) -> None:
    """The limits of one planning call: plug-in planners run in a worker process that is
    stopped past them (see game.engine.guard). The front ends pass a shorter default."""
    limits = parser.add_argument_group("planner limits")
    limits.add_argument(
        "--time-limit", type=time_limit, default=seconds, metavar="SECONDS",
        help=f"end the episode as too slow when one move takes longer ({seconds:g})",
    )
    limits.add_argument(
        "--memory-limit", type=memory_limit, default=DEFAULT_MEMORY_MB, metavar="MB",
        help=f"address space of a plug-in planner's worker process ({DEFAULT_MEMORY_MB})",
    )


def limits_from_args(args: argparse.Namespace) -> Limits:
    return Limits(seconds=args.time_limit, memory_mb=args.memory_limit)


def check_planner(scenario: Scenario, limits: Limits | None = None) -> None:
    """Build the scenario's planner once, so that a bad name or parameter fails in one line
    wherever they came from (options, a scenario's [planner] table), even in a command that
    does not play it; a plug-in's worker, started only for this, is stopped."""
    _close(build_planner(scenario, planner_factory(limits or Limits())))


def check_planner_settings(spec: str, params: dict[str, Any], limits: Limits) -> None:
    """Build ``spec`` with ``params`` once, so that a value the planner refuses (n = -5) fails
    in one line before a sweep runs every scene with it."""
    _close(planner_factory(limits)(spec, **params))


def _close(planner: object) -> None:
    """Stop a plug-in's worker, started only for a check."""
    close = getattr(planner, "close", None)
    if close is not None:
        close()


def scenario_from_args(args: argparse.Namespace) -> Scenario:
    """The scenario the options describe: a file, a map with starts, or the built-in world."""
    if args.scenario is not None:
        # A planner named with --planner replaces the scenario's, so its code would not run.
        allowed = args.allow_code or args.planner is not None
        scenario = load_scenario(args.scenario, allow_code=allowed)
    elif args.map is not None:
        if args.robot is None or args.target is None:
            raise OptionError("--map needs --robot X,Y and --target X,Y (or use --scenario)")
        grid = Grid(read_map(args.map), corner_cutting=not args.no_corner_cutting)
        scenario = Scenario(world=World(grid, args.robot, args.target), map_path=args.map)
    elif args.require_world:
        raise OptionError("give --map FILE --robot X,Y --target X,Y, or --scenario FILE")
    else:
        scenario = builtin_scenario()
    moved = args.map is None  # --map already placed its starts
    scenario = scenario.overridden(
        robot=args.robot if moved else None, target=args.target if moved else None,
        planner=args.planner, params=_planner_params(args), policy=args.target_policy,
        seed=args.seed)
    for notice in scenario.world.notices:
        print(f"intercept: notice: {notice}", file=sys.stderr)
    return scenario


def _planner_params(args: argparse.Namespace) -> dict[str, Any]:
    params: dict[str, Any] = {}
    if args.n is not None:
        params["n"] = args.n
    if args.epsilon is not None:
        params["epsilon"] = args.epsilon
    for item in args.param:
        key, sep, value = item.partition("=")
        if not sep or not key:
            raise OptionError(f"--param expects KEY=VALUE, got {item!r}")
        params[key.strip()] = value.strip()
    return params

