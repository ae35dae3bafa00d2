"""The oracle on the course scenes: optimal moves, joint states visited, seconds, peak memory.

    PYTHONPATH=. python benchmarks/oracle_course.py [SCENE ...] [--maps DIR] [--max-seconds S]

Each scene runs in a fresh process after a warm-up solve (the compiled kernels come from numba's
disk cache), so its peak RSS is its own. map7 (5000 x 5000) is left out unless named.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from intercept.benchrun import OracleTask, run_oracle, run_tasks
from intercept.suites import course_scenes


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenes", nargs="*", help="scene names (default: all but map7)")
    parser.add_argument("--maps", type=Path, help="course map directory (default ../shared)")
    parser.add_argument("--max-states", type=int, default=400_000_000)
    parser.add_argument("--max-seconds", type=float, default=1800.0)
    args = parser.parse_args()
    scenes = course_scenes(args.maps, args.scenes or None)
    if not args.scenes:
        scenes = [scene for scene in scenes if scene.name != "map7"]
    print("| scene | status | optimal moves | lower bound | states visited | seconds "
          "| peak RSS above baseline (MB) |")
    print("|---|---|---|---|---|---|---|")
    for scene in scenes:
        [row] = run_tasks(run_oracle, [OracleTask(scene, args.max_states, args.max_seconds)], 1)
        optimum = "" if row.optimum is None else str(row.optimum)
        print(f"| {row.scene} | {row.status} | {optimum} | {row.lower_bound} | {row.states} "
              f"| {row.seconds:.3f} | {row.peak_rss_mb:.0f} |", flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
