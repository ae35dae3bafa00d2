"""The interceptor in real time on the course scenes: moves, planning time per move, memory.

    PYTHONPATH=. python benchmarks/interceptor.py [SCENE ...] [--planner interceptor]
        [--param KEY=VALUE ...] [--maps DIR] [--robot-start X,Y]

By the course protocol with the real-time clock (one target move per started 2 s of planning)
against the minimax target. Each scene runs in a fresh process after a warm-up (imports,
compiled kernels from numba's disk cache), so its peak memory is its own: the figure is the
process's whole peak resident set, the map included. "first" is the first call, "p95 later" the
95th percentile of the later calls.

map7's listed robot start (0, 0) is on the map's border wall, which the course allows (only the
cells a move lands on are checked); --robot-start 1,1 starts from a free cell instead.
"""

from __future__ import annotations

import argparse
import multiprocessing
import resource
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np

#: The oracle's optimum of each course scene (README, benchmarks/oracle_course.py).
OPTIMUM = {"map0": 4, "map1": 1279, "map1b": 2682, "map2": 12, "map3": 223, "map3b": 398,
           "map3c": 637, "map4": 8, "map5": 74, "map6": 39}


@dataclass(frozen=True)
class Measured:
    scene: str
    robot: tuple[int, int]
    caught: bool
    moves: int
    first_ms: float
    p95_later_ms: float
    max_ms: float
    mean_ms: float
    peak_mb: float
    reason: str


def _world(scene, robot_start: tuple[int, int] | None):
    from planners.maps.files import read_map
    from planners.maps.grid import Grid
    from planners.maps.world import World

    return World(Grid(read_map(scene.map_path)), robot_start or scene.robot, scene.target)


def measure(args: tuple) -> Measured:
    name, maps, planner, params, robot_start = args
    from game.engine.episode import Episode, RealTimeClock
    from intercept.suites import course_scenes
    from planners.registry import create_planner, warm_up
    from planners.targets import Minimax

    [scene] = course_scenes(maps, [name])
    world = _world(scene, robot_start if name == "map7" else None)
    warm_up(planner, **params)
    episode = Episode(world, create_planner(planner, **params), Minimax(), clock=RealTimeClock(),
                      rewindable=False)
    episode.run()
    ms = np.array([r.seconds * 1000 for r in episode.rounds])
    later = ms[1:] if ms.size > 1 else ms
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    assert episode.ending is not None
    return Measured(name, world.robot, episode.ending.caught, episode.moves, float(ms[0]),
                    float(np.percentile(later, 95)), float(ms.max()), float(ms.mean()), peak_mb,
                    episode.ending.reason)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenes", nargs="*", help="scene names (default: all eleven)")
    parser.add_argument("--planner", default="interceptor")
    parser.add_argument("--param", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--maps", type=Path, help="course map directory (default ../shared)")
    parser.add_argument("--robot-start", metavar="X,Y",
                        help="map7 from this robot cell instead of its listed (0, 0)")
    args = parser.parse_args()
    from intercept.suites import course_scenes
    from planners.maps.grid import parse_cell

    params = dict(item.split("=", 1) for item in args.param)
    robot_start = parse_cell(args.robot_start) if args.robot_start else None
    names = args.scenes or [scene.name for scene in course_scenes(args.maps)]
    print("| scene | robot start | caught | moves | optimum | first call ms | p95 later ms "
          "| max ms | mean ms | peak RSS MB |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    context = multiprocessing.get_context("spawn")
    for name in names:
        with context.Pool(1, maxtasksperchild=1) as pool:
            row = pool.apply(measure, ((name, args.maps, args.planner, params, robot_start),))
        optimum = OPTIMUM.get(name, "")
        print(f"| {row.scene} | {row.robot} | {'yes' if row.caught else row.reason} "
              f"| {row.moves} | {optimum} | {row.first_ms:.0f} | {row.p95_later_ms:.2f} "
              f"| {row.max_ms:.0f} | {row.mean_ms:.2f} | {row.peak_mb:.0f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
