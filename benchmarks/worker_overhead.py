"""Why built-in planners stay in-process: the cost of a worker process per move.

    PYTHONPATH=. python benchmarks/worker_overhead.py

Plays course map3 (robot 249,249, target 399,399, minimax, logical clock) with each planner
twice, in-process and in a worker (game.engine.process_planner), and prints the mean planning
time per move as the engine measures it, after the first move (best of 3; a fresh worker's
first move also pays for importing and loading compiled kernels). The worker adds a pipe round
trip and a pickled answer to every move; the figure is in the README.
"""

from __future__ import annotations

import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from game.engine.episode import Episode  # noqa: E402
from game.engine.guard import planner_factory  # noqa: E402
from planners.maps.files import read_map  # noqa: E402
from planners.maps.grid import Grid  # noqa: E402
from planners.maps.world import World  # noqa: E402
from planners.registry import warm_up  # noqa: E402
from planners.targets import Minimax  # noqa: E402

MAP = ROOT.parent / "shared" / "maps" / "ece276b" / "map3.txt.gz"
PLANNERS = ("greedy", "limited-astar", "rtaa", "astar")


def ms_per_move(world: World, name: str, isolate: bool) -> tuple[float, int]:
    best = float("inf")
    for _ in range(3):
        planner = planner_factory(isolate=isolate)(name)
        episode = Episode(world, planner, Minimax(), rewindable=False)
        episode.run()
        later = episode.rounds[1:]  # the first move of a fresh worker loads its kernels
        best = min(best, sum(r.seconds for r in later) * 1000 / len(later))
    return best, episode.moves


def main() -> None:
    world = World(Grid(read_map(MAP)), (249, 249), (399, 399))
    print("| planner | moves | in-process ms/move | worker ms/move | worker / in-process |")
    print("|---|---|---|---|---|")
    for name in PLANNERS:
        warm_up(name)
        inside, moves = ms_per_move(world, name, isolate=False)
        worker, _ = ms_per_move(world, name, isolate=True)
        print(f"| {name} | {moves} | {inside:.3f} | {worker:.3f} | {worker / inside:.1f}x |")


if __name__ == "__main__":
    main()
