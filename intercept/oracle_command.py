"""``intercept oracle``: the exact fewest moves to catch the minimax target, and the path.

When the search hits its limits it says so, with the proven lower bound and, as an upper bound,
the moves the paper's planner (limited-astar) needs on the same world.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

from game.engine.session import build_episode
from intercept.options import (
    add_world_arguments,
    check_planner,
    count_or_none,
    positive_float,
    positive_int,
    scenario_from_args,
)
from planners.course_rules import MOVE_LIMIT
from planners.maps.atomic import write_atomically
from planners.maps.grid import Cell
from planners.maps.scenario import Scenario
from planners.oracle import GAVE_UP, OracleResult, solve

UPPER_BOUND_PLANNER = "limited-astar"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_world_arguments(parser, require_world=True)
    parser.add_argument("--max-states", type=positive_int,
                        help="give up past this many joint states (about 50 bytes each; "
                        "default: as many as fit in half the available memory)")
    parser.add_argument("--max-seconds", type=positive_float,
                        help="give up after this many seconds")
    parser.add_argument("--upper-bound-moves", type=count_or_none, default=MOVE_LIMIT, metavar="N",
                        help=f"when giving up, play {UPPER_BOUND_PLANNER} for at most N moves "
                        "for an upper bound (0: do not)")
    parser.add_argument("--path-out", type=Path, metavar="FILE",
                        help="write the optimal robot path, one 'x,y' line per cell")
    parser.add_argument("--json", action="store_true", help="print one JSON object on stdout")


def run(args: argparse.Namespace) -> int:
    scenario = scenario_from_args(args)
    check_planner(scenario)  # the oracle plays no planner, but a bad [planner] table is an error
    world = scenario.world
    result = solve(world.grid, world.robot, world.target, args.max_states, args.max_seconds)
    upper = result.upper_bound
    if result.status == GAVE_UP and args.upper_bound_moves > 0:
        upper = episode_upper_bound(scenario, args.upper_bound_moves)
    if args.path_out is not None:
        text = "".join(f"{x},{y}\n" for x, y in result.robot_path)
        write_atomically(args.path_out, text.encode("ascii"))
    if args.json:
        print(json.dumps({
            "optimal_moves": result.optimal_moves,
            "lower_bound": result.lower_bound,
            "upper_bound": upper,
            "path": [list(cell) for cell in result.robot_path],
            "seconds": round(result.seconds, 4),
            "status": result.status,
            "states": result.states,
        }))
    else:
        print(summary(result, upper))
        if args.path_out is not None:
            print(f"path written to {args.path_out}")
    return 0


def episode_upper_bound(scenario: Scenario, max_moves: int) -> int | None:
    """Moves the upper-bound planner takes against the minimax target on the scenario's world,
    by the logical clock (None if it does not catch within max_moves)."""
    bound = Scenario(scenario.world, UPPER_BOUND_PLANNER, max_moves=max_moves)
    episode = build_episode(bound, rewindable=False)
    ending = episode.run()
    return episode.moves if ending.caught else None


def summary(result: OracleResult, upper: int | None) -> str:
    searched = f"{result.states} joint states, {result.seconds:.2f} s"
    if result.optimal_moves is not None:
        return (f"optimal: {result.optimal_moves} moves ({searched})\n"
                f"path: {_short_path(result.robot_path)}")
    lines = [f"{result.status}: {result.reason} ({searched})",
             f"lower bound: at least {result.lower_bound} moves"]
    if result.status == GAVE_UP:
        bound = "unknown" if upper is None else f"at most {upper} moves ({UPPER_BOUND_PLANNER})"
        lines.append(f"upper bound: {bound}")
    return "\n".join(lines)


def _short_path(path: list[Cell], ends: int = 3) -> str:
    shown = [f"({x}, {y})" for x, y in path]
    if len(shown) > 2 * ends + 1:
        shown = shown[:ends] + ["..."] + shown[-ends:]
    return " -> ".join(shown) + f"  ({len(path) - 1} moves)"
