"""Peak memory and time with each planner on the 5000 x 5000 course map (map7).

Each planner runs in its own process for at most --moves moves or --seconds seconds (whichever
comes first); the figure is the process's peak resident memory. The robot starts at (1, 1), as
when the README's figures were measured (the scene's own (0, 0), on map7's border wall, plays too).
Usage: python benchmarks/map7_memory.py [--planners greedy,astar,...] [--moves 20] [--seconds 120]
"""

from __future__ import annotations

import argparse
import multiprocessing
import resource
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
MAP7 = ROOT.parent / "shared" / "maps" / "ece276b" / "map7.txt.gz"


def measure(planner_name: str, moves: int, seconds: float, queue) -> None:
    from game.engine.episode import Episode
    from planners.maps.files import read_map
    from planners.maps.grid import Grid
    from planners.maps.world import World
    from planners.registry import create_planner
    from planners.targets import Minimax

    started = time.perf_counter()
    grid = Grid(read_map(MAP7))
    loaded = time.perf_counter() - started
    episode = Episode(World(grid, (1, 1), (4998, 4998)), create_planner(planner_name), Minimax(),
                      max_moves=moves)
    deadline = time.perf_counter() + seconds
    while not episode.finished and time.perf_counter() < deadline:
        episode.play_round()
    peak_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    ms = [r.seconds * 1000 for r in episode.rounds] or [float("nan")]
    queue.put((planner_name, loaded, episode.moves, max(ms), peak_mb))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--planners", default="greedy,limited-astar,rtaa,lrta,astar,dijkstra")
    parser.add_argument("--moves", type=int, default=20)
    parser.add_argument("--seconds", type=float, default=120.0)
    args = parser.parse_args()
    if not MAP7.exists():
        raise SystemExit(f"{MAP7} is absent: this benchmark needs ../shared beside the repo")
    print("| planner | map load s | moves played | max ms/move | peak memory MB |")
    print("|---|---|---|---|---|")
    for name in args.planners.split(","):
        queue: multiprocessing.Queue = multiprocessing.Queue()
        process = multiprocessing.Process(
            target=measure, args=(name, args.moves, args.seconds, queue)
        )
        process.start()
        result = queue.get()
        process.join()
        planner, loaded, moves, max_ms, peak = result
        print(f"| {planner} | {loaded:.2f} | {moves} | {max_ms:.1f} | {peak:.0f} |", flush=True)


if __name__ == "__main__":
    main()
