"""The interceptor on scenes nobody tuned for, beside astar (replanned every move), chase and the
oracle's optimum: moves, ms per call, peak memory.

    PYTHONPATH=. python benchmarks/interceptor_pairs.py [--per-map 4] [--random 10] [--seed 1]
        [--planners astar,chase,interceptor] [--episode-seconds 120] [--oracle-states 30000000]
        [--oracle-seconds 60] [--limit N] [--cold] [--out out/pairs.csv]

The suite: the course scenes but map7, ``--per-map`` seeded start pairs (more than two cells
apart, far and near as they fall) on each course map but map7 and each Moving AI map in
../shared/maps/movingai, and ``--random`` random maps at each of four sizes and densities. Every
episode follows the course protocol with the real-time clock (one target move per robot move
plus one per started 2 s of planning) against the minimax target, played by this script's own
loop, and gives up after ``--episode-seconds``. Each scene runs in a fresh process (peak
memory is that process's whole resident set after the interceptor's episode, map included;
the planners' kernels load from numba's cache before the first timed call; with --cold they
load as in a student's fresh process: not at all on maps under 10,000 cells, which then run the
kernels' Python loops, planners.kernel_choice). The oracle's
answers are cached in benchmarks/oracle_pairs.json, keyed by map and starts; a search that
gives up at its limits is cached as unknown.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import multiprocessing
import resource
import sys
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

CACHE = Path(__file__).with_name("oracle_pairs.json")
#: Random maps: (width, height, obstacle density), ``--random`` of each.
RANDOM_MAPS = ((16, 16, 0.1), (32, 32, 0.2), (48, 48, 0.3), (96, 96, 0.25))
MAX_MOVES = 20000
#: A near pair's target is at most this many robot moves away.
NEAR = 40


@dataclass
class Played:
    caught: bool
    moves: int
    p95_ms: float
    max_ms: float
    reason: str = ""


@dataclass
class Row:
    scene: str
    map: str
    robot: tuple[int, int]
    target: tuple[int, int]
    optimum: int | None = None
    played: dict[str, Played] = field(default_factory=dict)
    peak_mb: float = 0.0


def suite(per_map: int, random_count: int, seed: int) -> list:
    """The scenes: course scenes but map7, start pairs on the map files, random maps."""
    from intercept.suites import (
        BenchScene,
        course_scenes,
        default_pair_maps,
        random_scenes,
    )

    scenes = []  # the random maps first: quick, so a bounded run covers every density
    for number, (width, height, density) in enumerate(RANDOM_MAPS):
        for scene in random_scenes(width, height, density, random_count, seed + number):
            scenes.append(BenchScene(f"{scene.name}-{width}x{height}-{density:g}", scene.robot,
                                     scene.target, blocked=scene.blocked))
    scenes += [s for s in course_scenes() if s.name != "map7"]
    for number, path in enumerate(default_pair_maps()):
        rng = np.random.default_rng([seed, number])
        stem = path.name.split(".")[0]
        for pair in range(per_map):
            robot, target = start_pair(path, rng, near=pair % 2 == 1)
            scenes.append(BenchScene(f"{stem}-{pair}", robot, target, map_path=path))
    return scenes


def start_pair(path: Path, rng: np.random.Generator, near: bool) -> tuple:
    """A random free robot cell and a target it can reach, more than two cells away; a
    ``near`` one within NEAR robot moves."""
    from intercept.suites import _grid
    from planners.distances import Reach

    grid = _grid(path)
    free = np.argwhere(~grid.blocked)
    while True:
        robot = tuple(int(v) for v in free[rng.integers(len(free))])
        reach = Reach(grid)
        reach.start(robot)
        reach.extend()
        moves = reach.dist.reshape(grid.width + 2, -1)[1:-1, 1:-1] - 1  # -1: not reached
        region = np.argwhere((moves > 2) & ((moves <= NEAR) if near else True))
        if len(region):
            target = tuple(int(v) for v in region[rng.integers(len(region))])
            return robot, target


def scene_key(scene) -> str:
    where = scene.map_path.name if scene.map_path is not None else scene.name
    return f"{where} {scene.robot[0]},{scene.robot[1]} {scene.target[0]},{scene.target[1]}"


def play(world, planner, seconds: float) -> Played:
    """One episode by the course protocol, real-time clock, minimax target."""
    from planners.targets import minimax_step

    grid, robot, target = world.grid, world.robot, world.target
    planner.reset(grid, robot, target)
    calls: list[float] = []
    started = time.perf_counter()
    for moves in range(1, MAX_MOVES + 1):
        before = time.perf_counter()
        move = planner.next_move(robot, target)
        dt = time.perf_counter() - before
        calls.append(dt * 1000)
        if not grid.is_legal_robot_move(robot, move):
            return _played(False, moves, calls, f"illegal move {move}")
        for _ in range(max(1, math.ceil(dt / 2.0))):
            target = minimax_step(grid, target, robot)
        robot = move
        if max(abs(robot[0] - target[0]), abs(robot[1] - target[1])) <= 1:
            return _played(True, moves, calls)
        if time.perf_counter() - started > seconds:
            return _played(False, moves, calls, f"gave up after {seconds:g} s")
    return _played(False, MAX_MOVES, calls, "move limit")


def _played(caught: bool, moves: int, calls: list[float], reason: str = "") -> Played:
    ms = np.array(calls)
    return Played(caught, moves, float(np.percentile(ms, 95)), float(ms.max()), reason)


def measure(args: tuple) -> Row:
    scene, planners, seconds, oracle_states, oracle_seconds, cached, cold = args
    from planners.oracle import solve
    from planners.registry import create_planner, warm_up

    world = scene.world()
    row = Row(scene.name, scene_key(scene).split()[0], world.robot, world.target)
    for name in planners:  # the interceptor first: the peak memory is read after it
        if not cold:
            warm_up(name)
        row.played[name] = play(world, create_planner(name), seconds)
        if name == "interceptor":
            row.peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    if cached is not None:
        row.optimum = cached["optimum"]
    else:
        result = solve(world.grid, world.robot, world.target, oracle_states, oracle_seconds)
        row.optimum = result.optimal_moves
    return row


def _ratio(moves: Played, other: Played | int | None) -> float | None:
    if other is None or not moves.caught:
        return None
    if isinstance(other, Played):
        return moves.moves / other.moves if other.caught else None
    return moves.moves / other


def summary(rows: list[Row], name: str = "interceptor") -> list[str]:
    """The README's summary line of ``name`` against the optimum and the other planners."""
    mine = [(r, r.played[name]) for r in rows if name in r.played]
    known = [(r, p) for r, p in mine if r.optimum is not None]
    equal = sum(p.caught and p.moves == r.optimum for r, p in known)
    within = sum(p.caught and (p.moves <= r.optimum * 1.02 or p.moves <= r.optimum + 2)
                 for r, p in known)
    worst = max((_ratio(p, r.optimum) or math.inf for r, p in known), default=None)
    peers = {}
    for peer in ("astar", "chase"):
        ratios = [_ratio(p, r.played[peer]) for r, p in mine if peer in r.played]
        ratios = [x for x in ratios if x is not None]
        behind = sum(x > 1 for x in ratios)
        peers[peer] = (max(ratios, default=math.nan), behind, len(ratios))
    p95 = max(p.p95_ms for _, p in mine)
    largest = max(p.max_ms for _, p in mine)
    peak = max(r.peak_mb for r, _ in mine)
    return [
        "| scenes | with an optimum | equal to the optimum | within 2 % or 2 moves "
        "| worst moves/optimum | worst moves/astar (behind) | worst moves/chase (behind) "
        "| worst p95 ms | max ms | peak RSS MB |",
        "|---|---|---|---|---|---|---|---|---|---|",
        f"| {len(mine)} | {len(known)} | {equal} | {within} | {worst:.3f} "
        f"| {peers['astar'][0]:.3f} ({peers['astar'][1]} of {peers['astar'][2]}) "
        f"| {peers['chase'][0]:.3f} ({peers['chase'][1]} of {peers['chase'][2]}) "
        f"| {p95:.2f} | {largest:.0f} | {peak:.0f} |",
    ]


def _cell(played: Played | None) -> str:
    if played is None:
        return ""
    moves = str(played.moves) if played.caught else f"not caught ({played.reason})"
    return f"{moves} ({played.p95_ms:.2f} / {played.max_ms:.0f} ms)"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--per-map", type=int, default=4)
    parser.add_argument("--random", type=int, default=10)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--planners", default="interceptor,astar,chase")
    parser.add_argument("--episode-seconds", type=float, default=120.0)
    parser.add_argument("--oracle-states", type=int, default=30_000_000)
    parser.add_argument("--oracle-seconds", type=float, default=60.0)
    parser.add_argument("--limit", type=int, help="only the first N scenes (a quick sample)")
    parser.add_argument("--only", help="comma-separated scene names")
    parser.add_argument("--cold", action="store_true",
                        help="no warm-up: kernels load as in a fresh process")
    parser.add_argument("--out", type=Path, help="CSV of every episode")
    args = parser.parse_args()
    planners = args.planners.split(",")
    scenes = suite(args.per_map, args.random, args.seed)
    if args.only:
        scenes = [s for s in scenes if s.name in args.only.split(",")]
    scenes = scenes[:args.limit]
    cache = json.loads(CACHE.read_text()) if CACHE.is_file() else {}
    print("| scene | robot | target | optimum | " + " | ".join(planners)
          + " | peak MB |", flush=True)
    print("|---|---|---|---|" + "---|" * len(planners) + "---|", flush=True)
    context = multiprocessing.get_context("spawn")
    rows = []
    for scene in scenes:
        key = scene_key(scene)
        task = (scene, planners, args.episode_seconds, args.oracle_states, args.oracle_seconds,
                cache.get(key), args.cold)
        with context.Pool(1, maxtasksperchild=1) as pool:
            row = pool.apply(measure, (task,))
        rows.append(row)
        if key not in cache:
            cache[key] = {"optimum": row.optimum}
            CACHE.write_text(json.dumps(cache, indent=0, sort_keys=True) + "\n")
        cells = " | ".join(_cell(row.played.get(name)) for name in planners)
        print(f"| {row.scene} | {row.robot} | {row.target} | {row.optimum or '?'} | {cells} "
              f"| {row.peak_mb:.0f} |", flush=True)
    print()
    for line in summary(rows):
        print(line)
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        with args.out.open("w", newline="") as handle:
            writer = csv.writer(handle)
            writer.writerow(["scene", "map", "robot", "target", "optimum", "planner", "caught",
                             "moves", "p95_ms", "max_ms", "reason", "peak_mb"])
            for row in rows:
                for name, p in row.played.items():
                    writer.writerow([row.scene, row.map, row.robot, row.target, row.optimum,
                                     name, *asdict(p).values(), row.peak_mb])
    return 0


if __name__ == "__main__":
    sys.exit(main())
