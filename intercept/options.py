"""Command-line options shared by every command that sets up a world and a planner."""

from __future__ import annotations

import argparse
from dataclasses import replace
from pathlib import Path
from typing import Any

from planners.errors import InterceptError
from planners.maps.builtin import builtin_scenario
from planners.maps.files import read_map
from planners.maps.grid import Grid, parse_cell
from planners.maps.scenario import Scenario, load_scenario
from planners.maps.world import World
from planners.targets import POLICIES


def add_world_arguments(parser: argparse.ArgumentParser, require_world: bool = False) -> None:
    world = parser.add_argument_group("world")
    world.add_argument("--scenario", type=Path, help="scenario TOML file (map, starts, planner)")
    world.add_argument("--map", type=Path, help="map: course .txt[.gz], Moving AI .map or .png")
    world.add_argument("--robot", type=parse_cell, metavar="X,Y", help="robot start cell")
    world.add_argument("--target", type=parse_cell, metavar="X,Y", help="target start cell")
    world.add_argument(
        "--no-corner-cutting",
        action="store_true",
        help="forbid diagonal moves between two blocked cells (the course allows them)",
    )
    plan = parser.add_argument_group("planner and target")
    plan.add_argument("--planner", help="planner name or path/to/file.py:ClassName")
    plan.add_argument("--n", type=int, help="node limit of limited-astar, rtaa, lrta")
    plan.add_argument("--epsilon", type=float, help="heuristic weight of astar")
    plan.add_argument(
        "--param", action="append", default=[], metavar="KEY=VALUE",
        help="any other planner parameter (repeatable)",
    )
    plan.add_argument("--target-policy", choices=sorted(POLICIES), help="how the target moves")
    plan.add_argument("--seed", type=int, help="seed of the random target policies")
    parser.set_defaults(require_world=require_world)


class OptionError(InterceptError):
    """Options that do not fit together; the message is one line for the user."""


def scenario_from_args(args: argparse.Namespace) -> Scenario:
    """The scenario the options describe: a file, a map with starts, or the built-in world."""
    if args.scenario is not None:
        scenario = load_scenario(args.scenario)
    elif args.map is not None:
        if args.robot is None or args.target is None:
            raise OptionError("--map needs --robot X,Y and --target X,Y (or use --scenario)")
        grid = Grid(read_map(args.map), corner_cutting=not args.no_corner_cutting)
        scenario = Scenario(world=World(grid, args.robot, args.target), map_path=args.map)
    elif args.require_world:
        raise OptionError("give --map FILE --robot X,Y --target X,Y, or --scenario FILE")
    else:
        scenario = builtin_scenario()
    if args.map is None and (args.robot or args.target):
        scenario = replace(scenario, world=scenario.world.moved(args.robot, args.target))
    if args.planner is not None and args.planner != scenario.planner:
        scenario = scenario.with_planner(args.planner)
    scenario = scenario.with_planner(scenario.planner,
                                     {**scenario.planner_params, **_planner_params(args)})
    if args.target_policy is not None:
        scenario = replace(scenario, target_policy=args.target_policy, policy_params={})
    if args.seed is not None:
        scenario = replace(scenario, seed=args.seed)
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

