"""Memory and responsiveness of a watched search on map7 (5000 x 5000), stepped one move.

What the window does when the user presses N in Watch mode on map7 with the robot at (1, 1) and
the target at (4998, 4998): the search runs in the engine's background worker with the front
ends' 10 s planning limit, and a 60 Hz loop takes its events as a frame would (no drawing). Each
planner runs in its own process; the figures are the process's resident memory before the move
and at its peak, the longest single ``advance`` call (how long a frame waited for the search)
and how the move ended.
Usage: python benchmarks/watched_search_memory.py [--planners astar,dijkstra]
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
FRAME = 1 / 60


def rss_mb() -> float:
    with open("/proc/self/statm") as statm:
        return int(statm.read().split()[1]) * resource.getpagesize() / 2**20


def measure(planner_name: str, queue) -> None:
    from game.engine.episode import UI_TIME_LIMIT
    from game.engine.playback import Playback
    from game.engine.session import build_episode
    from planners.maps.files import read_map
    from planners.maps.grid import Grid
    from planners.maps.scenario import Scenario
    from planners.maps.world import World

    world = World(Grid(read_map(MAP7)), (1, 1), (4998, 4998))
    scenario = Scenario(world=world, planner=planner_name)
    playback = Playback(build_episode(scenario, time_limit=UI_TIME_LIMIT))
    before = rss_mb()
    peak, longest, frames = before, 0.0, 0
    started = time.perf_counter()
    playback.step_move()
    while playback.busy:
        frame_start = time.perf_counter()
        playback.advance(FRAME)
        longest = max(longest, time.perf_counter() - frame_start)
        peak = max(peak, rss_mb())
        frames += 1
        time.sleep(max(0.0, FRAME - (time.perf_counter() - frame_start)))
    wall = time.perf_counter() - started
    episode = playback.episode
    outcome = episode.ending.reason if episode.ending else f"moved to {episode.robot}"
    expanded = len(playback.overlay.expanded)
    peak = max(peak, resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
    queue.put((planner_name, before, peak, longest * 1000, frames, wall, expanded, outcome))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--planners", default="astar,dijkstra")
    args = parser.parse_args()
    if not MAP7.exists():
        raise SystemExit(f"{MAP7} is absent: this benchmark needs ../shared beside the repo")
    print("| planner | RSS before MB | peak RSS MB | longest frame wait ms | frames | wall s "
          "| cells expanded | outcome |")
    print("|---|---|---|---|---|---|---|---|")
    for name in args.planners.split(","):
        queue: multiprocessing.Queue = multiprocessing.Queue()
        process = multiprocessing.Process(target=measure, args=(name, queue))
        process.start()
        planner, before, peak, longest, frames, wall, expanded, outcome = queue.get()
        process.join()
        print(f"| {planner} | {before:.0f} | {peak:.0f} | {longest:.1f} | {frames} | {wall:.1f} "
              f"| {expanded:,} | {outcome} |", flush=True)


if __name__ == "__main__":
    main()
