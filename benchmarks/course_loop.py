"""A registered planner through the course adapter (``course_planner(NAME)``) in the course's own
loop, on the course scenes: what a student running the course's code would see.

    PYTHONPATH=. python benchmarks/course_loop.py --planner desized [--scenes map3,map7]
        [--set blocked=passable] [--clock real|logical] [--limit 20000]

The loop follows ../shared/benchmark/course-protocol.md: plan, check the answer, the target
moves (once with the logical clock; max(1, ceil(dt / 2 s)) times with the real one, seeing the
robot before its move), caught when within one cell. Each scene runs in one process after the
others, with a new planner function; the map is read before the clock starts.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time

import numpy as np

from intercept.suites import course_scenes
from planners.maps.files import read_map
from planners.maps.grid import Grid
from planners.targets import minimax_step
from planners.to_course import course_planner


def course_loop(robotplanner, envmap: np.ndarray, robot: tuple, target: tuple, limit: int,
                real_clock: bool) -> dict:
    """One episode by the course's rules; its result and the planner's times."""
    grid = Grid(envmap != 0)
    robotpos, targetpos = np.array(robot), np.array(target)
    times = []
    for moves in range(1, limit + 1):
        started = time.perf_counter()
        new = robotplanner(envmap, robotpos, targetpos)
        dt = time.perf_counter() - started
        times.append(dt)
        if (np.abs(new - robotpos).max() > 1 or not grid.in_bounds(tuple(new))
                or envmap[new[0], new[1]] != 0):
            return {"error": f"illegal move {new.tolist()} at move {moves}", "moves": moves}
        for _ in range(max(1, math.ceil(dt / 2.0)) if real_clock else 1):
            targetpos = np.array(minimax_step(grid, tuple(targetpos), tuple(robotpos)))
        robotpos = new
        if np.abs(robotpos - targetpos).max() <= 1:
            break
    caught = bool(np.abs(robotpos - targetpos).max() <= 1)
    return {"caught": caught, "moves": moves, "seconds": round(sum(times), 1),
            "first_ms": round(1000 * times[0], 1), "max_ms": round(1000 * max(times), 1),
            "p95_ms": round(1000 * float(np.percentile(times, 95)), 2),
            "mean_ms": round(1000 * sum(times) / len(times), 2)}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--planner", required=True)
    parser.add_argument("--scenes", default="", help="comma-separated (default: all)")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="a planner parameter (JSON value, or a string)")
    parser.add_argument("--clock", choices=("real", "logical"), default="real")
    parser.add_argument("--limit", type=int, default=20_000)
    args = parser.parse_args()
    params = {}
    for item in args.set:
        key, _, value = item.partition("=")
        try:
            params[key] = json.loads(value)
        except json.JSONDecodeError:
            params[key] = value
    names = [s for s in args.scenes.split(",") if s] or None
    for scene in course_scenes(names=names):
        envmap = read_map(scene.map_path).astype(float)
        result = course_loop(course_planner(args.planner, **params), envmap, scene.robot,
                             scene.target, args.limit, args.clock == "real")
        print(json.dumps({"scene": scene.name, **result}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
